"""Map landmarks derived from a world description: what an EKF can recognise in a scan.

Two kinds, matching :mod:`fleetsim.localization.scan_landmarks`:

* **poles** (kind 0): circles up to ``POLE_MAX_RADIUS_M`` and boxes whose longer side is
  at most ``POLE_MAX_BOX_M`` (columns, rack posts, barrels) — at their centre;
* **corners** (kind 1): convex vertices of larger boxes, polygons and wall ends with an
  interior angle within ``CORNER_ANGLE_DEG`` — at the vertex, kept only where the
  outside of the vertex is free space (a vertex buried in a neighbouring shape, e.g.
  where wall pieces overlap, is no corner anyone can see).

Each landmark records the index of its entry in ``WorldSpec.static_entries()`` (the
world's object id), so an association can be scored against scan truth.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleetsim.worlds.geometry import points_in_polygon
from fleetsim.worlds.spec import Box, Circle, WorldSpec

POLE, CORNER = 0, 1
POLE_MAX_RADIUS_M = 0.35
POLE_MAX_BOX_M = 0.2
CORNER_ANGLE_DEG = (60.0, 120.0)
_PROBE_M = 0.02   # how far outside a vertex must be free


@dataclass(frozen=True)
class MapLandmarks:
    kind: np.ndarray     # (L,) int8, POLE or CORNER
    xy: np.ndarray       # (L, 2) map frame (m)
    entry: np.ndarray    # (L,) int index into WorldSpec.static_entries()

    def __len__(self) -> int:
        return len(self.kind)

    def count(self, kind: int) -> int:
        return int(np.sum(self.kind == kind))


def map_landmarks(world: WorldSpec) -> MapLandmarks:
    """All pole and corner landmarks of a world (see the module docstring)."""
    kinds, xys, entries = [], [], []
    candidates = []            # (vertex, outward bisector, entry, polygon number)
    static = world.static_entries()
    polys = [(pts, i) for i, e in enumerate(static) for pts in e.outlines()]
    for i, e in enumerate(static):
        if (isinstance(e, Circle) and e.radius <= POLE_MAX_RADIUS_M) or \
                (isinstance(e, Box) and max(e.size) <= POLE_MAX_BOX_M):
            kinds.append(POLE)
            xys.append(e.center)
            entries.append(i)
    for k, (pts, i) in enumerate(polys):
        e = static[i]
        if isinstance(e, Box) and max(e.size) <= POLE_MAX_BOX_M:
            continue
        candidates += [(v, bis, i, k) for v, bis in _convex_corners(pts)]
    if candidates:
        v = np.array([c[0] for c in candidates])
        probes = v + _PROBE_M * np.array([c[1] for c in candidates])
        owner = np.array([c[3] for c in candidates])
        free = _free(probes, owner, [p for p, _ in polys], world.circles())
        kinds += [CORNER] * int(free.sum())
        xys += list(v[free])
        entries += [c[2] for c, f in zip(candidates, free) if f]
    return MapLandmarks(np.array(kinds, np.int8), np.array(xys, float).reshape(-1, 2),
                        np.array(entries, np.int64))


def _convex_corners(pts: np.ndarray):
    """Convex vertices of a counter-clockwise polygon within the corner angle range, each
    with its outward bisector."""
    lo, hi = np.radians(CORNER_ANGLE_DEG)
    n = len(pts)
    for k in range(n):
        a, v, b = pts[k - 1], pts[k], pts[(k + 1) % n]
        e1, e2 = a - v, b - v
        cross = (v - a)[0] * (b - v)[1] - (v - a)[1] * (b - v)[0]
        if cross <= 0:          # reflex (concave) vertex of a CCW polygon
            continue
        angle = np.arccos(np.clip(np.dot(e1, e2) / (np.hypot(*e1) * np.hypot(*e2)), -1, 1))
        if lo <= angle <= hi:
            bis = -(e1 / np.hypot(*e1) + e2 / np.hypot(*e2))
            yield v, bis / np.hypot(*bis)


def _free(probes: np.ndarray, owner: np.ndarray, polys: list[np.ndarray], circles) -> np.ndarray:
    """Whether each probe point lies outside every shape except its own polygon."""
    free = np.ones(len(probes), bool)
    for k, pts in enumerate(polys):
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        near = np.flatnonzero(np.all((probes >= lo) & (probes <= hi), axis=1) & (owner != k) & free)
        if len(near):
            free[near[points_in_polygon(probes[near], pts)]] = False
    for c, r, _, _ in circles:
        free &= np.hypot(*(probes - c).T) > r
    return free
