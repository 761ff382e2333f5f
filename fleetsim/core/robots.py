"""The robot catalogue: one entry per robot type, read by the simulator, the labels and the
footprint fits alike, so a new robot type is one entry in :data:`ROBOTS` (and its dynamics
and scanners in ``fleetsim.sim.movers``).

Footprints are in the body frame (x forward, y left, metres, counter-clockwise) around the
robot's centre. Dimensions follow thesis §6.2 (Care-O-bot 4 base roughly round, ~0.6 m
across; Rob@Work 3 rectangular, ~1.0 m x 0.6 m); the exact values are ours.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

CIRCLE_SIDES = 24      # a round footprint, where a polygon is needed, is a regular 24-gon


def d_shape(radius: float, back: float, n_arc: int = 12) -> tuple[tuple[float, float], ...]:
    """Care-O-bot-like D: a semicircle of ``radius`` in front (``n_arc`` pieces), the flat
    back ``back`` metres behind the centre; vertices rounded to the micrometre."""
    a = np.linspace(-np.pi / 2, np.pi / 2, n_arc + 1)
    arc = np.c_[radius * np.cos(a), radius * np.sin(a)]
    rear = np.array([[-back, radius], [-back, -radius]])
    return tuple(map(tuple, np.round(np.vstack([arc, rear]), 6).tolist()))


def rectangle(length: float, width: float) -> tuple[tuple[float, float], ...]:
    """Rectangle ``length`` (x) by ``width`` (y) about the centre."""
    hx, hy = length / 2, width / 2
    return ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))


def circle(radius: float, n: int = CIRCLE_SIDES) -> tuple[tuple[float, float], ...]:
    """A round footprint as a regular ``n``-gon through points of the circle."""
    a = np.arange(n) * 2 * np.pi / n
    return tuple(map(tuple, np.c_[radius * np.cos(a), radius * np.sin(a)].tolist()))


@dataclass(frozen=True)
class Footprint:
    """A convex polygon ``(n, 2)`` or, when ``radius`` is set, a circle (body frame, m)."""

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

    def outline(self) -> tuple[tuple[float, float], ...]:
        """The footprint as a polygon: its own, or a circle's :data:`CIRCLE_SIDES`-gon."""
        return circle(self.radius) if self.is_circle else self.polygon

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
class RobotEntry:
    """One robot type: its name (also its label class), footprint, body height, and whether
    the learned detectors have a class channel for it (``detected``)."""

    name: str
    footprint: Footprint
    height_m: float       # top of the body (m); beams above it pass over
    detected: bool        # a class of :data:`DETECTOR_CLASSES`


ROBOTS: dict[str, RobotEntry] = {e.name: e for e in (
    # Care-O-bot 4 base: D of radius 0.30 m, its flat back 0.22 m behind the centre.
    RobotEntry("cob", Footprint(d_shape(0.30, 0.22)), 0.45, detected=True),
    # Rob@Work 3: rectangular 1.0 x 0.6 m.
    RobotEntry("raw", Footprint(rectangle(1.0, 0.6)), 0.40, detected=True),
    # A generic small round AGV: the thesis' scanner robot, never a class of its detectors.
    RobotEntry("agv", Footprint(radius=0.25), 0.35, detected=False),
)}

# The detectors' classes in channel order (channel i + 1; channel 0 is background). The
# shipped weights were trained with this order.
DETECTOR_CLASSES: tuple[str, ...] = tuple(name for name, e in ROBOTS.items() if e.detected)
