"""Multi-scanner fusion: several scans into the one 360° scan around the robot centre
(the layout of :mod:`fleetsim.core.scan`)."""
from __future__ import annotations

import functools
from dataclasses import dataclass

import numba as nb
import numpy as np

from fleetsim.core.scan import FUSED_ANGLE_MIN, FUSED_BINS, Mount, Scan, ScanTruth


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
    plan = _fusion_plan(tuple((s.angle_min + m.yaw, s.angle_increment, len(s.ranges), s.range_min, s.range_max,
                               m.x, m.y) for s, m in zip(scans, mounts)), n_bins)
    ranges = np.concatenate([s.ranges for s in scans]) if len(scans) > 1 else np.asarray(scans[0].ranges)
    if truths is None:
        t_kind, t_obj = _NO_TRUTH
    else:
        t_kind = np.concatenate([t.kind for t in truths]).astype(np.int8, copy=False)
        t_obj = np.concatenate([t.object for t in truths]).astype(np.int32, copy=False)
    out, kind, obj = _fuse_all(ranges, plan.starts, plan.params, plan.dirs, plan.noret_bin, plan.bins,
                               FILL_MAX_BINS, FILL_MAX_GAP_M, t_kind, t_obj)
    fused = Scan(frame_id, min(s.stamp for s in scans), FUSED_ANGLE_MIN, 2 * np.pi / n_bins, out,
                 0.0, plan.range_max, 0.0, max(s.scan_time for s in scans))
    if truths is None:
        return fused, None
    return fused, ScanTruth(frame_id, fused.stamp, kind, obj)


FILL_MAX_BINS = 4     # parallax leaves at most this many bins between neighbouring beams
FILL_MAX_GAP_M = 0.15  # ... and only between returns this close (the same surface)
_NO_TRUTH = (np.zeros(0, np.int8), np.zeros(0, np.int32))


@dataclass(frozen=True, eq=False)
class _FusionPlan:
    """What fusion needs of a scanner layout that does not depend on the ranges: each
    beam's base-frame direction and no-return bin, each bin's bearing and lower edge."""

    starts: np.ndarray      # (S + 1,) offsets of each scan's beams
    params: np.ndarray      # (S, 3) range_min, mount x, mount y
    dirs: np.ndarray        # (N, 2) cos, sin of each beam's direction in base_link
    noret_bin: np.ndarray   # (N,) the bin a beam without a return looked into
    bins: np.ndarray        # (n_bins, 4) cos, sin of bin i's bearing and of its lower edge
    range_max: float        # farthest base-frame range any scanner reaches


@functools.lru_cache(maxsize=256)
def _fusion_plan(layout: tuple, n_bins: int) -> _FusionPlan:
    """``layout``: per scan (angle_min in base, increment, beams, range_min, range_max,
    mount x, mount y); robots of one type share a plan."""
    starts = np.cumsum([0] + [n for _, _, n, *_ in layout]).astype(np.int64)
    geo = np.array([[a0, inc, rmax, mx, my] for a0, inc, _, _, rmax, mx, my in layout], np.float64)
    dirs, noret_bin, bins = _plan_tables(starts, geo, n_bins)
    params = np.array([[rmin, mx, my] for *_, rmin, _, mx, my in layout], np.float64)
    range_max = max(rmax + np.hypot(mx, my) for *_, rmax, mx, my in layout)
    return _FusionPlan(starts, params, dirs, noret_bin, bins, float(range_max))


@nb.njit(cache=True)
def _plan_tables(starts, geo, n_bins):
    """Beam directions and no-return bins of every scan (geo[k] = angle_min in base,
    increment, range_max, mount x, mount y), and the bins' bearings and lower edges."""
    n = starts[-1]
    dirs = np.empty((n, 2))
    noret_bin = np.empty(n, np.int64)
    binw = 2 * np.pi / n_bins
    for k in range(starts.shape[0] - 1):
        for i in range(starts[k + 1] - starts[k]):
            a = geo[k, 0] + i * geo[k, 1]
            j = starts[k] + i
            dirs[j, 0] = np.cos(a)
            dirs[j, 1] = np.sin(a)
            fx = geo[k, 3] + geo[k, 2] * dirs[j, 0]
            fy = geo[k, 4] + geo[k, 2] * dirs[j, 1]
            noret_bin[j] = _exact_bin(fx, fy, binw, n_bins)
    bins = np.empty((n_bins, 4))
    for b in range(n_bins):
        phi = -np.pi + b * binw
        bins[b, 0], bins[b, 1] = np.cos(phi), np.sin(phi)
        bins[b, 2], bins[b, 3] = np.cos(phi - 0.5 * binw), np.sin(phi - 0.5 * binw)
    return dirs, noret_bin, bins


@nb.njit(cache=True, inline="always")
def _exact_bin(px, py, binw, n_bins):
    """The bin of the bearing of (px, py): bin i covers -pi + i * binw +- binw / 2."""
    return int(np.round((np.arctan2(py, px) + np.pi) / binw)) % n_bins


BIN_EDGE_MARGIN = 1e-9   # rad: a bearing this close to a bin edge is binned with atan2


@nb.njit(cache=True, inline="always")
def _bin(px, py, rr, guess, bins, binw, n_bins):
    """:func:`_exact_bin` without the arctangent (~37 ns here): walk from bin ``guess``
    (the previous return's bin) until (px, py) lies strictly inside a bin by cross products
    with the bin edges; a point within ``BIN_EDGE_MARGIN`` of an edge, far beyond rounding,
    or a walk of over 8 bins falls back to the exact rule, so the bin is always the same."""
    k = guess
    m = BIN_EDGE_MARGIN * rr
    for _ in range(8):
        k1 = k + 1 if k + 1 < n_bins else 0
        c_lo = bins[k, 2] * py - bins[k, 3] * px       # rr sin(bearing - lower edge)
        c_hi = bins[k1, 2] * py - bins[k1, 3] * px     # rr sin(bearing - upper edge)
        if c_lo > m and c_hi < -m:
            return k
        if abs(c_lo) <= m or abs(c_hi) <= m:
            break
        k = (k - 1 if k > 0 else n_bins - 1) if c_lo < 0 else k1
    return _exact_bin(px, py, binw, n_bins)


@nb.njit(cache=True)
def _fuse_all(ranges, starts, params, dirs, noret_bin, bins, fill_max, fill_gap, t_kind, t_obj):
    """All scanners of one robot (scanner k's beams are ranges[starts[k]:starts[k+1]])
    -> fused ranges (float32, REP 117) and, if ``t_kind`` is not empty, the truth of each
    bin's winning beam."""
    n_bins = bins.shape[0]
    binw = 2 * np.pi / n_bins
    best = np.full(n_bins, np.inf)
    src = np.full(n_bins, -1, np.int64)   # winning beam, an index into ranges
    noret = np.zeros(n_bins, np.bool_)
    for k in range(starts.shape[0] - 1):
        range_min, mx, my = params[k, 0], params[k, 1], params[k, 2]
        have_prev = False
        prev_x = prev_y = 0.0
        prev_bin = 0
        for j in range(starts[k], starts[k + 1]):
            ri = np.float64(ranges[j])
            if ri == -np.inf:
                ri = range_min
            if np.isnan(ri):
                have_prev = False
                continue
            if ri == np.inf:
                noret[noret_bin[j]] = True
                have_prev = False
                continue
            px = mx + ri * dirs[j, 0]
            py = my + ri * dirs[j, 1]
            rr = np.sqrt(px * px + py * py)
            b = _bin(px, py, rr, prev_bin if have_prev else noret_bin[j], bins, binw, n_bins)
            if rr < best[b]:
                best[b] = rr
                src[b] = j
            if have_prev:
                step = (b - prev_bin + n_bins // 2) % n_bins - n_bins // 2
                ex = px - prev_x
                ey = py - prev_y
                if 2 <= abs(step) <= fill_max and ex * ex + ey * ey <= fill_gap * fill_gap:
                    sign = 1 if step > 0 else -1
                    for q in range(1, abs(step)):
                        fb = (prev_bin + sign * q) % n_bins
                        den = bins[fb, 0] * ey - bins[fb, 1] * ex
                        if den == 0.0:
                            continue
                        t = (prev_x * ey - prev_y * ex) / den
                        if t > 0.0 and t < best[fb]:
                            best[fb] = t
                            src[fb] = j - 1
            have_prev = True
            prev_x = px
            prev_y = py
            prev_bin = b
    out = np.empty(n_bins, np.float32)
    kind = np.zeros(n_bins, np.int8)
    obj = np.full(n_bins, -1, np.int32)
    for b in range(n_bins):
        if src[b] >= 0:
            out[b] = best[b]
            if t_kind.shape[0] > 0:
                kind[b] = t_kind[src[b]]
                obj[b] = t_obj[src[b]]
        else:
            out[b] = np.inf if noret[b] else np.nan
    return out, kind, obj
