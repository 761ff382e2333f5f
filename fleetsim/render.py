"""Pictures of worlds and fleets (matplotlib, headless).

Colours: static map geometry grey, unmapped objects brown, rooms dashed; each robot
type has its own colour, used for its footprint, heading, trail and scan points.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle as CirclePatch  # noqa: E402
from matplotlib.patches import Polygon as PolygonPatch  # noqa: E402

from localization import HitKind  # noqa: E402
from worlds import WorldSpec  # noqa: E402

if TYPE_CHECKING:
    from .world import World

TYPE_COLORS = {"cob": "tab:blue", "raw": "tab:red", "agv": "tab:green",
               "person": "tab:purple", "cart": "tab:orange"}
KIND_COLORS = {HitKind.MAP: "0.45", HitKind.UNMAPPED: "saddlebrown", HitKind.ROBOT: "0.3"}


def _axes(spec: WorldSpec, scale: float = 0.35):
    xmin, ymin, xmax, ymax = spec.bounds()
    w, h = xmax - xmin, ymax - ymin
    fig, ax = plt.subplots(figsize=(max(4.0, w * scale), max(3.0, h * scale)), dpi=110)
    ax.set_xlim(xmin - 0.5, xmax + 0.5)
    ax.set_ylim(ymin - 0.5, ymax + 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, map)")
    ax.set_ylabel("y (m, map)")
    return fig, ax


def draw_world(ax, spec: WorldSpec, rooms: bool = True) -> None:
    for pts, _, _ in spec.polygons():
        ax.add_patch(PolygonPatch(pts, closed=True, fc="0.55", ec="0.3", lw=0.4))
    for c, r, _, _ in spec.circles():
        ax.add_patch(CirclePatch(c, r, fc="0.55", ec="0.3", lw=0.4))
    if rooms:
        for room in spec.rooms:
            poly = room.polygon()
            ax.add_patch(PolygonPatch(poly, closed=True, fill=False, ec="tab:cyan", ls="--", lw=0.8))
            ax.text(*poly.mean(axis=0), f"{room.name}\n({room.theme})", ha="center", va="center",
                    fontsize=7, color="tab:cyan", alpha=0.8)


def world_png(spec: WorldSpec, path: str | Path) -> Path:
    """Write a picture of a world description (geometry, rooms, spawns)."""
    fig, ax = _axes(spec)
    draw_world(ax, spec)
    for s in spec.spawns:
        ax.plot(*s.pose[:2], "k^", ms=4)
    ax.set_title(f"{spec.name}: {spec.segment_count()} segments, {len(spec.circles())} circles")
    return _save(fig, path)


def draw_fleet(ax, world: "World", trails: dict[str, np.ndarray] | None = None, scans: bool = True) -> None:
    """Footprints, headings, goals, optional trails and fused scans of every mover."""
    _draw_static_extras(ax, world)
    for m in world.movers:
        color = TYPE_COLORS.get(m.type.name, "k")
        pose = m.pose
        if trails and m.name in trails and len(trails[m.name]) > 1:
            ax.plot(*trails[m.name][:, :2].T, "-", color=color, lw=0.6, alpha=0.6)
        _footprint(ax, m.type.footprint, pose, color)
        ax.annotate(m.name, pose[:2], fontsize=6, xytext=(3, 3), textcoords="offset points")
        if m.navigator is not None and m.navigator.goal is not None:
            ax.plot(*m.navigator.goal, "x", color=color, ms=5)
    if scans:
        for name, obs in world.observations.items():
            r = world.robot(name)
            xy, _ = obs.fused.points()
            c, s = np.cos(r.pose[2]), np.sin(r.pose[2])
            wxy = xy @ np.array([[c, s], [-s, c]]) + r.pose[:2]
            ax.plot(wxy[:, 0], wxy[:, 1], ".", ms=1.0, color=TYPE_COLORS.get(r.type.name, "k"), alpha=0.7)


def _draw_static_extras(ax, world: "World") -> None:
    """Unmapped objects and parked robots, which are not in the world description."""
    idx = world.static_index
    extra = {o.id for o in world.objects if o.kind != HitKind.MAP}
    for k, (x1, y1, x2, y2) in enumerate(idx.segs):
        if idx.seg_obj[k] in extra:
            kind = world.objects[idx.seg_obj[k]].kind
            ax.plot([x1, x2], [y1, y2], "-", color=KIND_COLORS[kind], lw=1.5)
    for k, (cx, cy, r) in enumerate(idx.circles):
        if idx.circ_obj[k] in extra:
            kind = world.objects[idx.circ_obj[k]].kind
            ax.add_patch(CirclePatch((cx, cy), r, fc=KIND_COLORS[kind], ec="k", lw=0.4))


def _footprint(ax, fp, pose, color) -> None:
    c, s = np.cos(pose[2]), np.sin(pose[2])
    if fp.is_circle:
        ax.add_patch(CirclePatch(pose[:2], fp.radius, fc=color, ec="k", lw=0.5, alpha=0.8))
        size = fp.radius
    else:
        pts = fp.vertices() @ np.array([[c, s], [-s, c]]) + pose[:2]
        ax.add_patch(PolygonPatch(pts, closed=True, fc=color, ec="k", lw=0.5, alpha=0.8))
        size = fp.bounding_radius()
    ax.plot([pose[0], pose[0] + size * c], [pose[1], pose[1] + size * s], "k-", lw=0.8)


def fleet_png(world: "World", path: str | Path, trails=None, title: str = "") -> Path:
    fig, ax = _axes(world.spec)
    draw_world(ax, world.spec, rooms=False)
    draw_fleet(ax, world, trails)
    ax.set_title(title or f"{world.spec.name}, t = {world.time:.1f} s")
    return _save(fig, path)


def _save(fig, path) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
