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
    return. A bin without returns is ``+inf`` when some beam looked that way without a
    return, else ``NaN`` (not covered). Returns ``(Scan, ScanTruth | None)``; the fused
    truth takes the truth of each bin's winning beam.
    """
    if len(scans) != len(mounts) or not scans:
        raise ValueError(f"fuse_scans: need one mount per scan, got {len(scans)} scans and {len(mounts)} mounts")
    if truths is not None and len(truths) != len(scans):
        raise ValueError(f"fuse_scans: got {len(truths)} truths for {len(scans)} scans")
    inc = 2 * np.pi / n_bins
    rng_all, bin_all, src_all, beam_all, noret_bins = [], [], [], [], []
    for s_i, (scan, m) in enumerate(zip(scans, mounts)):
        r = np.asarray(scan.ranges, np.float64)
        a = scan.angles + m.yaw
        hit_r = np.where(np.isneginf(r), scan.range_min, r)
        hit = np.isfinite(hit_r)
        px = m.x + hit_r[hit] * np.cos(a[hit])
        py = m.y + hit_r[hit] * np.sin(a[hit])
        beams = np.flatnonzero(hit)
        bins = _bin(np.arctan2(py, px), inc, n_bins)
        rng_all.append(np.hypot(px, py))
        bin_all.append(bins)
        src_all.append(np.full(len(beams), s_i))
        beam_all.append(beams)
        for r_f, b_f, beam_f in _fill_between(px, py, beams, bins, inc, n_bins):
            rng_all.append(r_f)
            bin_all.append(b_f)
            src_all.append(np.full(len(b_f), s_i))
            beam_all.append(beam_f)
        nr = np.isposinf(r)
        far_x = m.x + scan.range_max * np.cos(a[nr])
        far_y = m.y + scan.range_max * np.sin(a[nr])
        noret_bins.append(_bin(np.arctan2(far_y, far_x), inc, n_bins))
    rng, bins = np.concatenate(rng_all), np.concatenate(bin_all)
    src, beam = np.concatenate(src_all), np.concatenate(beam_all)
    order = np.lexsort((rng, bins))
    first = order[np.unique(bins[order], return_index=True)[1]]
    out = np.full(n_bins, np.nan)
    out[np.concatenate(noret_bins)] = np.inf
    out[bins[first]] = rng[first]
    range_max = max(s.range_max + np.hypot(m.x, m.y) for s, m in zip(scans, mounts))
    fused = Scan(frame_id, min(s.stamp for s in scans), -np.pi, inc, out.astype(np.float32),
                 0.0, float(range_max), 0.0, max(s.scan_time for s in scans))
    if truths is None:
        return fused, None
    kind = np.zeros(n_bins, np.int8)
    obj = np.full(n_bins, -1, np.int32)
    for s_i, t in enumerate(truths):
        sel = first[src[first] == s_i]
        kind[bins[sel]] = t.kind[beam[sel]]
        obj[bins[sel]] = t.object[beam[sel]]
    return fused, ScanTruth(frame_id, fused.stamp, kind, obj)


FILL_MAX_BINS = 4     # parallax leaves at most this many bins between neighbouring beams
FILL_MAX_GAP_M = 0.15  # ... and only between returns this close (the same surface)


def _fill_between(px, py, beams, bins, inc, n_bins):
    """Returns on the surface between neighbouring beams of one scanner, for the bins that
    the mount offset's parallax skipped: yields ``(range, bin, beam)`` arrays, the range
    being exact on the straight line joining both returns."""
    nb_pair = np.flatnonzero(np.diff(beams) == 1)
    if len(nb_pair) == 0:
        return
    i, j = nb_pair, nb_pair + 1
    ex, ey = px[j] - px[i], py[j] - py[i]
    close = np.hypot(ex, ey) <= FILL_MAX_GAP_M
    step = (bins[j] - bins[i] + n_bins // 2) % n_bins - n_bins // 2
    todo = close & (np.abs(step) >= 2) & (np.abs(step) <= FILL_MAX_BINS)
    i, j, ex, ey, step = i[todo], j[todo], ex[todo], ey[todo], step[todo]
    for k in range(1, FILL_MAX_BINS):
        sel = np.abs(step) > k
        b = (bins[i[sel]] + k * np.sign(step[sel])) % n_bins
        phi = -np.pi + b * inc
        dx, dy = np.cos(phi), np.sin(phi)
        den = dx * ey[sel] - dy * ex[sel]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (px[i[sel]] * ey[sel] - py[i[sel]] * ex[sel]) / den
        ok = np.isfinite(t) & (t > 0)
        yield t[ok], b[ok], beams[i[sel]][ok]


def _bin(bearing: np.ndarray, inc: float, n_bins: int) -> np.ndarray:
    return np.round((bearing + np.pi) / inc).astype(np.int64) % n_bins
