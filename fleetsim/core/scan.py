"""Laser scans as a driver publishes them, their ground truth, scanner mounts, and the layout
of the fused 360° scan every consumer reads.

:class:`Scan` mirrors ``sensor_msgs/LaserScan``; ranges follow ROS REP 117: ``+inf`` no
return within ``range_max``, ``-inf`` a hit closer than ``range_min``, ``NaN`` an invalid
measurement. :class:`ScanTruth` travels beside it and says what each beam hit; it feeds
labels and scoring only, never an estimator or a detector input (docs/design.md).

These message types cross every layer (simulator, localization, detector, ROS), so they
live in the bottom layer. Fusing several scans into the 360° layout is
:func:`fleetsim.localization.fusion.fuse_scans`.
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np


class HitKind(IntEnum):
    """What a beam hit (``ScanTruth.kind``)."""

    NONE = 0       # no return
    MAP = 1        # static geometry that is in the map
    UNMAPPED = 2   # static object missing from the map (thesis STC-OBJ)
    OBSTACLE = 3   # moving non-robot object (cart, person)
    ROBOT = 4      # a robot, moving or parked
    FLOOR = 5      # the floor, seen by a tilted scan plane


@dataclass(frozen=True, eq=False)
class Scan:
    """One laser scan in the sensor frame (fields of ``sensor_msgs/LaserScan``).

    ``stamp`` is the acquisition time of the first beam (s); beam ``i`` points at
    ``angle_min + i * angle_increment`` (rad, counter-clockwise, x forward) and was taken
    at ``stamp + i * time_increment``.
    """

    frame_id: str
    stamp: float
    angle_min: float
    angle_increment: float
    ranges: np.ndarray          # (n,) float32, metres, REP 117 special values
    range_min: float
    range_max: float
    time_increment: float = 0.0
    scan_time: float = 0.0

    def __post_init__(self):
        r = np.asarray(self.ranges)
        if r.ndim != 1 or len(r) == 0:
            raise ValueError(f"Scan {self.frame_id!r}: ranges must be a non-empty 1-D array, got shape {r.shape}")
        if not self.angle_increment > 0:
            raise ValueError(f"Scan {self.frame_id!r}: angle_increment must be > 0, got {self.angle_increment!r}")
        if not 0 <= self.range_min < self.range_max:
            raise ValueError(f"Scan {self.frame_id!r}: need 0 <= range_min < range_max, got "
                             f"{self.range_min!r}, {self.range_max!r}")
        if np.fmin.reduce(r) >= 0:            # the common case in one pass (fmin skips NaN)
            return
        negative = (r < 0) & (r > -np.inf)
        if negative.any():
            raise ValueError(f"Scan {self.frame_id!r}: negative range {r[negative][0]!r} at beam "
                             f"{int(np.argmax(negative))}; REP 117 uses -inf for 'closer than range_min'")

    @property
    def angle_max(self) -> float:
        return self.angle_min + (len(self.ranges) - 1) * self.angle_increment

    @property
    def angles(self) -> np.ndarray:
        return self.angle_min + np.arange(len(self.ranges)) * self.angle_increment

    def points(self, keep_too_close: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """Cartesian hits in the sensor frame: ``(xy (m, 2), beam index (m,))``.

        ``-inf`` beams count as hits at ``range_min`` (REP 117) unless ``keep_too_close``
        is False; ``+inf`` and ``NaN`` give no point.
        """
        r = np.asarray(self.ranges, np.float64)
        r = np.where(np.isneginf(r), self.range_min if keep_too_close else np.nan, r)
        idx = np.flatnonzero(np.isfinite(r))
        a = self.angles[idx]
        return np.stack([r[idx] * np.cos(a), r[idx] * np.sin(a)], axis=1), idx


@dataclass(frozen=True, eq=False)
class ScanTruth:
    """Per-beam ground truth of a :class:`Scan`: ``kind`` (:class:`HitKind`) and the hit
    ``object`` id (index into the world's object table; -1 for none or the floor)."""

    frame_id: str
    stamp: float
    kind: np.ndarray     # (n,) int8
    object: np.ndarray   # (n,) int32


@dataclass(frozen=True)
class Mount:
    """A scanner's pose in the robot base frame (m, m, rad)."""

    x: float
    y: float
    yaw: float


# The fused 360° scan around the robot centre (thesis §6.4): FUSED_BINS bins of
# FUSED_INCREMENT rad, bin i centred on FUSED_ANGLES[i] = FUSED_ANGLE_MIN + i * FUSED_INCREMENT.
FUSED_BINS = 720
FUSED_ANGLE_MIN = -np.pi
FUSED_INCREMENT = 2 * np.pi / FUSED_BINS
FUSED_ANGLES = FUSED_ANGLE_MIN + np.arange(FUSED_BINS) * FUSED_INCREMENT
FUSED_ANGLES.flags.writeable = False
