"""The robot and obstacle catalogue: a new type is one entry in :data:`ROBOT_TYPES`.

Footprints are in the body frame (x forward, y left, metres); scanner mounts are REP 105
child frames of ``<robot>/base_link``. Dimensions follow thesis §6.2 (Care-O-bot 4 base
roughly round, ~0.6 m across; Rob@Work 3 rectangular, ~1.0 m x 0.6 m; both
omnidirectional); the exact values are ours.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleetsim.core.errors import UnknownName


@dataclass(frozen=True)
class ScannerMount:
    """A scanner on a robot: frame name suffix, pose in base_link, height of the scan plane."""

    name: str            # e.g. "laser_front" -> frame "cob_0/laser_front"
    x: float
    y: float
    yaw: float
    height_m: float = 0.2


@dataclass(frozen=True)
class Footprint:
    """A convex polygon ``(n, 2)`` or, when ``radius`` is set, a circle."""

    polygon: tuple[tuple[float, float], ...] = ()
    radius: float = 0.0

    def __post_init__(self):
        if (self.radius > 0) == bool(self.polygon):
            raise ValueError("Footprint: give exactly one of polygon or radius > 0")

    @property
    def is_circle(self) -> bool:
        return self.radius > 0

    def vertices(self) -> np.ndarray:
        return np.array(self.polygon, dtype=float)

    def bounding_radius(self) -> float:
        return self.radius if self.is_circle else float(np.max(np.hypot(*self.vertices().T)))

    def inscribed_radius(self) -> float:
        """Radius of the largest centred disc inside the footprint (planning inflation)."""
        if self.is_circle:
            return self.radius
        v = self.vertices()
        e = np.roll(v, -1, axis=0) - v
        # Distance from the origin to each edge's line.
        return float(np.min(np.abs(v[:, 0] * e[:, 1] - v[:, 1] * e[:, 0]) / np.hypot(*e.T)))


@dataclass(frozen=True)
class MoverType:
    """Anything that drives itself: robots (with scanners) and moving obstacles."""

    name: str                 # catalogue key, also the class label of robots
    prefix: str               # agent name prefix: "cob" -> "cob_0"
    footprint: Footprint
    height_m: float           # top of the body (m); beams above it pass over
    max_speed_mps: float
    max_yaw_rate_rps: float
    max_accel_mps2: float
    max_yaw_accel_rps2: float
    mass_kg: float
    scanners: tuple[ScannerMount, ...] = ()


def _d_shape(radius: float, back: float, n_arc: int = 12) -> tuple[tuple[float, float], ...]:
    """Semicircle of ``radius`` in front, flat back ``back`` metres behind the centre."""
    a = np.linspace(-np.pi / 2, np.pi / 2, n_arc + 1)
    arc = np.c_[radius * np.cos(a), radius * np.sin(a)]
    rear = np.array([[-back, radius], [-back, -radius]])
    return tuple(map(tuple, np.round(np.vstack([arc, rear]), 6)))


def _rect(length: float, width: float) -> tuple[tuple[float, float], ...]:
    hx, hy = length / 2, width / 2
    return ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))


_DEG = np.pi / 180
ROBOT_TYPES: dict[str, MoverType] = {
    # Care-O-bot 4 base: D-shaped, three S300s at 120 degrees fused to 360 (thesis §6.2).
    "cob": MoverType("cob", "cob", Footprint(_d_shape(0.30, 0.22)), 0.45, 1.1, 1.5, 1.0, 3.0, 90.0,
                     (ScannerMount("laser_front", 0.25, 0.0, 0.0, 0.18),
                      ScannerMount("laser_left", -0.17, 0.26, 120 * _DEG, 0.18),
                      ScannerMount("laser_right", -0.17, -0.26, -120 * _DEG, 0.18))),
    # Rob@Work 3: rectangular 1.0 x 0.6 m, two S300s at opposite corners.
    "raw": MoverType("raw", "raw", Footprint(_rect(1.0, 0.6)), 0.40, 1.2, 1.2, 1.0, 2.0, 150.0,
                     (ScannerMount("laser_front", 0.46, 0.26, 45 * _DEG, 0.2),
                      ScannerMount("laser_rear", -0.46, -0.26, -135 * _DEG, 0.2))),
    # A generic small round AGV with one front and one rear scanner.
    "agv": MoverType("agv", "agv", Footprint(radius=0.25), 0.35, 1.0, 2.0, 1.0, 3.0, 40.0,
                     (ScannerMount("laser_front", 0.2, 0.0, 0.0, 0.15),
                      ScannerMount("laser_rear", -0.2, 0.0, np.pi, 0.15))),
}

# Moving non-robot obstacles (thesis §4.3.2: dynamic objects move at most ~2 m/s).
OBSTACLE_TYPES: dict[str, MoverType] = {
    "person": MoverType("person", "person", Footprint(radius=0.22), 1.8, 1.4, 3.0, 1.5, 6.0, 70.0),
    "cart": MoverType("cart", "cart", Footprint(_rect(0.8, 0.5)), 0.9, 1.0, 1.0, 0.8, 2.0, 60.0),
}


def robot_type(name: str) -> MoverType:
    try:
        return ROBOT_TYPES[name]
    except KeyError:
        raise UnknownName(f"unknown robot type {name!r}; known: {', '.join(ROBOT_TYPES)}") from None


def obstacle_type(name: str) -> MoverType:
    try:
        return OBSTACLE_TYPES[name]
    except KeyError:
        raise UnknownName(f"unknown obstacle type {name!r}; known: {', '.join(OBSTACLE_TYPES)}") from None
