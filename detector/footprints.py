"""Robot footprints for the classical detector and the refinement of CLS-POINTS: convex
polygons in the body frame (x forward, y left, m) around the robot's centre.

Footprints are parameters; the defaults are the robot catalogue's
(:data:`fleetsim.core.robots.ROBOTS`): :data:`SHAPES` holds one per robot type, :data:`COB`
(a D of radius 0.30 m, its back 0.22 m behind the centre) and :data:`RAW` (a 1.0 x 0.6 m
rectangle) the two classes, and :data:`AGV` the AGV's 0.25 m circle as a 24-gon.

A footprint fitted to a robot's returns gives its heading up to the footprint's symmetry
(:attr:`RobotShape.heading_period`): the D's in full, the rectangle's modulo a half turn, a
circle's not at all (:data:`HEADING_MIN_PERIOD`); :func:`heading_error` compares headings
with that in mind.
"""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from fleetsim.core.robots import ROBOTS, circle, d_shape, rectangle  # noqa: F401  (re-exported)


@dataclass(frozen=True)
class RobotShape:
    """The footprint of one robot class: a convex polygon in the body frame (x forward,
    y left, m) around the robot's centre; clockwise input is reversed."""

    name: str
    polygon: tuple[tuple[float, float], ...]

    def __post_init__(self):
        v = np.asarray(self.polygon, np.float64)
        if v.ndim != 2 or v.shape[1] != 2 or len(v) < 3 or not np.all(np.isfinite(v)):
            raise ValueError(f"RobotShape {self.name!r}: polygon must be >= 3 finite (x, y) vertices")
        e = np.roll(v, -1, axis=0) - v
        area = np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1]) / 2
        if area < 0:
            v, area = v[::-1], -area
            e = np.roll(v, -1, axis=0) - v
        turn = e[:, 0] * np.roll(e[:, 1], -1) - e[:, 1] * np.roll(e[:, 0], -1)
        if area <= 0 or np.any(turn < -1e-12):
            raise ValueError(f"RobotShape {self.name!r}: polygon must be convex with a positive area")
        if np.any(v[:, 0] * e[:, 1] - v[:, 1] * e[:, 0] <= 0):
            raise ValueError(f"RobotShape {self.name!r}: the centre (0, 0) must lie inside the polygon")
        object.__setattr__(self, "polygon", tuple(map(tuple, v.tolist())))

    @property
    def vertices(self) -> np.ndarray:
        return np.array(self.polygon)

    @property
    def diameter(self) -> float:
        """Largest distance between two vertices (m)."""
        v = self.vertices
        return float(np.max(np.hypot(*(v[:, None] - v[None]).transpose(2, 0, 1))))

    @property
    def inscribed_radius(self) -> float:
        """Distance from the centre to the nearest edge line (m)."""
        v = self.vertices
        e = np.roll(v, -1, axis=0) - v
        return float(np.min((v[:, 0] * e[:, 1] - v[:, 1] * e[:, 0]) / np.hypot(*e.T)))

    @property
    def bounding_radius(self) -> float:
        return float(np.max(np.hypot(*self.vertices.T)))

    @functools.cached_property
    def heading_period(self) -> float:
        """The smallest turn about the centre that maps the footprint onto itself (rad):
        2 pi for the D, pi for a rectangle, 2 pi / n for a regular n-gon (computed once)."""
        v = self.vertices
        for n in range(len(v), 1, -1):
            a = 2 * np.pi / n
            c, s = np.cos(a), np.sin(a)
            turned = v @ np.array([[c, s], [-s, c]])
            if np.max(np.min(np.hypot(*(turned[:, None] - v[None]).transpose(2, 0, 1)), axis=1)) < 1e-9:
                return a
        return 2 * np.pi


SHAPES = {name: RobotShape(name, entry.footprint.outline()) for name, entry in ROBOTS.items()}
COB, RAW, AGV = SHAPES["cob"], SHAPES["raw"], SHAPES["agv"]

HEADING_MIN_PERIOD = np.pi - 1e-9     # a footprint symmetric under a smaller turn gives no heading


def wrap_heading(a) -> np.ndarray:
    """Headings (rad) wrapped to [-pi, pi)."""
    return np.mod(np.asarray(a, np.float64) + np.pi, 2 * np.pi) - np.pi


def heading_error(estimate, truth, period: float = 2 * np.pi) -> np.ndarray:
    """|estimate - truth| (rad) modulo ``period`` (a footprint's :attr:`RobotShape.heading_period`),
    in [0, period / 2]."""
    d = np.mod(np.asarray(estimate, np.float64) - np.asarray(truth, np.float64), period)
    return np.minimum(d, period - d)
