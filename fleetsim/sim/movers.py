"""The simulator's movers: the dynamics and scanners of each robot type (:data:`ROBOT_TYPES`)
and the moving obstacles (:data:`OBSTACLE_TYPES`).

A robot's shape (footprint, height, label class) is its entry of the robot catalogue,
:data:`fleetsim.core.robots.ROBOTS`; a new robot type is one entry there and one here.
Footprints are in the body frame (x forward, y left, metres); scanner mounts are REP 105
child frames of ``<robot>/base_link``. Both robots of thesis §6.2 are omnidirectional; the
exact values are ours.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleetsim.core.errors import UnknownName
from fleetsim.core.robots import ROBOTS, Footprint, rectangle


@dataclass(frozen=True)
class ScannerMount:
    """A scanner on a robot: frame name suffix, pose in base_link, height of the scan plane."""

    name: str            # e.g. "laser_front" -> frame "cob_0/laser_front"
    x: float
    y: float
    yaw: float
    height_m: float = 0.2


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


def _robot(name: str, max_speed_mps: float, max_yaw_rate_rps: float, max_accel_mps2: float,
           max_yaw_accel_rps2: float, mass_kg: float, scanners: tuple[ScannerMount, ...]) -> MoverType:
    """A robot's mover: its shape from the catalogue entry ``ROBOTS[name]``, dynamics and scanners given."""
    entry = ROBOTS[name]
    return MoverType(name, name, entry.footprint, entry.height_m, max_speed_mps, max_yaw_rate_rps,
                     max_accel_mps2, max_yaw_accel_rps2, mass_kg, scanners)


_DEG = np.pi / 180
ROBOT_TYPES: dict[str, MoverType] = {
    # Care-O-bot 4 base: three S300s at 120 degrees fused to 360 (thesis §6.2).
    "cob": _robot("cob", 1.1, 1.5, 1.0, 3.0, 90.0,
                  (ScannerMount("laser_front", 0.25, 0.0, 0.0, 0.18),
                   ScannerMount("laser_left", -0.17, 0.26, 120 * _DEG, 0.18),
                   ScannerMount("laser_right", -0.17, -0.26, -120 * _DEG, 0.18))),
    # Rob@Work 3: two S300s at opposite corners.
    "raw": _robot("raw", 1.2, 1.2, 1.0, 2.0, 150.0,
                  (ScannerMount("laser_front", 0.46, 0.26, 45 * _DEG, 0.2),
                   ScannerMount("laser_rear", -0.46, -0.26, -135 * _DEG, 0.2))),
    # The round AGV: one front and one rear scanner.
    "agv": _robot("agv", 1.0, 2.0, 1.0, 3.0, 40.0,
                  (ScannerMount("laser_front", 0.2, 0.0, 0.0, 0.15),
                   ScannerMount("laser_rear", -0.2, 0.0, np.pi, 0.15))),
}

# Moving non-robot obstacles (thesis §4.3.2: dynamic objects move at most ~2 m/s).
OBSTACLE_TYPES: dict[str, MoverType] = {
    "person": MoverType("person", "person", Footprint(radius=0.22), 1.8, 1.4, 3.0, 1.5, 6.0, 70.0),
    "cart": MoverType("cart", "cart", Footprint(rectangle(0.8, 0.5)), 0.9, 1.0, 1.0, 0.8, 2.0, 60.0),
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
