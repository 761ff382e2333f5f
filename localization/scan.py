"""Laser scans as a driver publishes them, their ground truth, and multi-scanner fusion.

:class:`Scan` mirrors ``sensor_msgs/LaserScan``; ranges follow ROS REP 117: ``+inf`` no
return within ``range_max``, ``-inf`` a hit closer than ``range_min``, ``NaN`` an invalid
measurement. :class:`ScanTruth` travels beside it and says what each beam hit; it feeds
labels and scoring only, never an estimator or a detector input (DESIGN.md).

These are message types that cross layers, so they live here (``localization`` imports
neither ``fleetsim`` nor ``detector``).
"""
from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numba as nb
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


FUSED_BINS = 720  # 360 degrees at 0.5 degrees (thesis §6.4)


def fuse_scans(scans: list[Scan], mounts: list[Mount], frame_id: str,
               truths: list[ScanTruth] | None = None, n_bins: int = FUSED_BINS):
    """Fuse several scanners into one 360° scan around the robot centre.

    Every return is moved into the base frame and falls into the bin of its bearing
    (bin ``i`` covers ``-pi + i*2pi/n_bins`` +- half a bin); a bin keeps its closest
    return. The mount offsets' parallax can skip bins between neighbouring beams of one
    surface; those bins get the exact range of the straight line between both returns
    (at most ``FILL_MAX_BINS`` bins, returns at most ``FILL_MAX_GAP_M`` apart). A bin
    without returns is ``+inf`` when some beam looked that way without a return, else
    ``NaN`` (not covered). Returns ``(Scan, ScanTruth | None)``; the fused truth takes the
    truth of each bin's winning beam.
    """
    if len(scans) != len(mounts) or not scans:
        raise ValueError(f"fuse_scans: need one mount per scan, got {len(scans)} scans and {len(mounts)} mounts")
    if truths is not None and len(truths) != len(scans):
        raise ValueError(f"fuse_scans: got {len(truths)} truths for {len(scans)} scans")
    best = np.full(n_bins, np.inf)
    src = np.full(n_bins, -1, np.int64)
    beam = np.full(n_bins, -1, np.int64)
    noret = np.zeros(n_bins, np.bool_)
    ranges = np.concatenate([np.asarray(s.ranges, np.float64) for s in scans])
    starts = np.cumsum([0] + [len(s.ranges) for s in scans])
    params = np.array([[s.angle_min + m.yaw, s.angle_increment, s.range_min, s.range_max, m.x, m.y]
                       for s, m in zip(scans, mounts)], np.float64)
    _fuse_all(ranges, starts, params, n_bins, FILL_MAX_BINS, FILL_MAX_GAP_M, best, src, beam, noret)
    out = np.where(src >= 0, best, np.where(noret, np.inf, np.nan))
    range_max = max(s.range_max + np.hypot(m.x, m.y) for s, m in zip(scans, mounts))
    fused = Scan(frame_id, min(s.stamp for s in scans), -np.pi, 2 * np.pi / n_bins, out.astype(np.float32),
                 0.0, float(range_max), 0.0, max(s.scan_time for s in scans))
    if truths is None:
        return fused, None
    won = src >= 0
    at = starts[src[won]] + beam[won]
    kind = np.zeros(n_bins, np.int8)
    obj = np.full(n_bins, -1, np.int32)
    kind[won] = np.concatenate([t.kind for t in truths])[at]
    obj[won] = np.concatenate([t.object for t in truths])[at]
    return fused, ScanTruth(frame_id, fused.stamp, kind, obj)


FILL_MAX_BINS = 4     # parallax leaves at most this many bins between neighbouring beams
FILL_MAX_GAP_M = 0.15  # ... and only between returns this close (the same surface)


@nb.njit(cache=True)
def _fuse_all(ranges, starts, params, n_bins, fill_max, fill_gap, best, src, beam, noret):
    """All scanners of one robot: scanner k's beams are ranges[starts[k]:starts[k+1]] and
    params[k] = (angle_min in base, increment, range_min, range_max, mount x, mount y)."""
    for k in range(starts.shape[0] - 1):
        p = params[k]
        _fuse_one(ranges[starts[k]:starts[k + 1]], p[0], p[1], p[2], p[3], p[4], p[5], k, n_bins,
                  fill_max, fill_gap, best, src, beam, noret)


@nb.njit(cache=True)
def _fuse_one(r, angle0, inc, range_min, range_max, mx, my, s_i, n_bins, fill_max, fill_gap,
              best, src, beam, noret):
    """Bin one scanner's returns into the base-frame bins (see :func:`fuse_scans`)."""
    binw = 2 * np.pi / n_bins
    have_prev = False
    prev_x = prev_y = 0.0
    prev_bin = 0
    for i in range(r.shape[0]):
        ri = r[i]
        a = angle0 + i * inc
        if ri == -np.inf:
            ri = range_min
        if np.isnan(ri):
            have_prev = False
            continue
        if ri == np.inf:
            fx = mx + range_max * np.cos(a)
            fy = my + range_max * np.sin(a)
            noret[int(np.round((np.arctan2(fy, fx) + np.pi) / binw)) % n_bins] = True
            have_prev = False
            continue
        px = mx + ri * np.cos(a)
        py = my + ri * np.sin(a)
        b = int(np.round((np.arctan2(py, px) + np.pi) / binw)) % n_bins
        rr = np.sqrt(px * px + py * py)
        if rr < best[b]:
            best[b] = rr
            src[b] = s_i
            beam[b] = i
        if have_prev:
            step = (b - prev_bin + n_bins // 2) % n_bins - n_bins // 2
            ex = px - prev_x
            ey = py - prev_y
            if 2 <= abs(step) <= fill_max and ex * ex + ey * ey <= fill_gap * fill_gap:
                sign = 1 if step > 0 else -1
                for k in range(1, abs(step)):
                    fb = (prev_bin + sign * k) % n_bins
                    phi = -np.pi + fb * binw
                    dx = np.cos(phi)
                    dy = np.sin(phi)
                    den = dx * ey - dy * ex
                    if den == 0.0:
                        continue
                    t = (prev_x * ey - prev_y * ex) / den
                    if t > 0.0 and t < best[fb]:
                        best[fb] = t
                        src[fb] = s_i
                        beam[fb] = i - 1
        have_prev = True
        prev_x = px
        prev_y = py
        prev_bin = b
