"""The ray-traced ("fully") occupancy grid of thesis §5.2: 0 free, 1 unknown, 2 occupied.

The thesis ray-traces "a beam from the center of the image to every single pixel on the
border of the image" with Bresenham's line algorithm and classifies each pixel on the
line. It does not say how a line is matched to the scan; our rules (docs/design.md,
"Choices where the thesis is silent") are:

* **lines**: from the robot (the corner shared by the four central pixels, see
  :mod:`fleetsim.detector.grids.robot_grid`) to the centre of each of the ``4S - 4`` border pixels,
  rasterized Bresenham-style — one pixel per step along the major axis, the pixel that
  contains the exact line at that step's pixel centre (integer arithmetic, no ties for
  even S). The lines cover every pixel of the image.
* **the deciding beam** of a line is the beam nearest in angle to the line's direction;
  a line farther than half a beam increment from every beam is outside the field of
  view and marks nothing.
* **free** (0): a pixel on a line whose centre is strictly nearer than the deciding
  beam's reach — its hit range, ``range_min`` for ``-inf``, ``range_max`` for a
  no-return ``+inf`` (finite ranges beyond ``range_max`` count as no return). A pixel on
  several lines is free when any of them frees it.
* **occupied** (2): every pixel that contains a hit point (exactly the binary grid of
  the scan; it overrides free).
* **unknown** (1): everything else — behind hits, outside the field of view, beyond
  ``range_max``, and along NaN (invalid) beams.

What the line method implies (measured on fused machine-room scans, 224 px grid): it
frees ~0.5% of the pixels more than deciding each pixel by its own nearest beam would —
at shadow edges, where a line of a neighbouring beam passes; and 4 of the 720 fused beams
(near the axes, where border pixels lie 0.51° apart) decide no line — their hits are
still occupied, only their free space comes from the neighbours.

:func:`raytraced_grid_reference` walks the lines one by one, as the thesis describes.
:func:`raytraced_grid` computes the same grid from tables built once per configuration
and beam layout: for every beam, the distinct pixels of all lines it decides, sorted by
distance, so a scan frees a prefix of each beam's list. The two are equal pixel for pixel
(same lines, same beam choice, same floating-point distances); ``tests/test_gridmap.py``
checks it on hand-made and simulated scans.
"""
from __future__ import annotations

from functools import lru_cache

import numba as nb
import numpy as np

from fleetsim.detector.grids.robot_grid import THESIS, GridConfig, binary_grid, check_polar, pixel_centers

FREE, UNKNOWN, OCCUPIED = 0, 1, 2
_UNIFORM_RTOL = 1e-3   # beam spacing may vary this much (relative) around its median
_COVER_RTOL = 1e-9     # slack on "within half an increment", for rounding only


# ------------------------------------------------------------------ the lines ----
def border_lines(cfg: GridConfig = THESIS) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """The thesis' ray-tracing lines, one per border pixel, each ordered outward.

    Returns
    -------
    list of (rows (L,) int64, cols (L,) int64, direction float)
        Pixels of the line from the robot to the border pixel (the last entry), and the
        line's direction in the base frame (rad, counter-clockwise from +x).
    """
    return _border_lines(cfg)


@lru_cache(maxsize=4)
def _border_lines(cfg: GridConfig):
    S = cfg.size_px
    edge = np.arange(S)
    border = np.unique(np.concatenate([
        np.stack([np.zeros(S, np.int64), edge], 1), np.stack([np.full(S, S - 1), edge], 1),
        np.stack([edge, np.zeros(S, np.int64)], 1), np.stack([edge, np.full(S, S - 1)], 1)]), axis=0)
    lines = []
    for rb, cb in border:
        # Half-pixel units relative to the robot: u along +x, v along +y; pixel centres odd.
        U, V = S - 2 * int(rb) - 1, S - 2 * int(cb) - 1
        if abs(U) >= abs(V):
            u = np.arange(1, abs(U) + 1, 2) * np.sign(U)
            rows = (S - u) // 2
            cols = (S * U - u * V) // (2 * U)          # floor((S - v)/2) with v = u V / U
        else:
            v = np.arange(1, abs(V) + 1, 2) * np.sign(V)
            cols = (S - v) // 2
            rows = (S * V - v * U) // (2 * V)
        lines.append((rows.astype(np.int64), cols.astype(np.int64), float(np.arctan2(V, U))))
    return lines


# ------------------------------------------------------------ beams and reach ----
def _beam_increment(angles: np.ndarray, who: str) -> float:
    """Median beam spacing (rad) after checking the beams are increasing, uniform, < 1 turn."""
    if len(angles) < 2:
        raise ValueError(f"{who}: need at least 2 beams, got {len(angles)}")
    step = np.diff(angles)
    inc = float(np.median(step))
    if not (step > 0).all():
        raise ValueError(f"{who}: beam angles must increase; beam {int(np.argmin(step > 0)) + 1} does not")
    if np.abs(step - inc).max() > _UNIFORM_RTOL * inc:
        raise ValueError(f"{who}: beam angles must be uniformly spaced (as in sensor_msgs/LaserScan)")
    if angles[-1] - angles[0] > 2 * np.pi - 0.5 * inc:
        raise ValueError(f"{who}: beams span more than one turn")
    return inc


def _deciding_beam(direction: np.ndarray, angles: np.ndarray, inc: float) -> np.ndarray:
    """Beam nearest in angle to each direction, -1 outside the field of view."""
    gap = np.abs((angles[None, :] - direction[:, None] + np.pi) % (2 * np.pi) - np.pi)
    beam = np.argmin(gap, axis=1)
    covered = gap[np.arange(len(direction)), beam] <= 0.5 * inc * (1 + _COVER_RTOL)
    return np.where(covered, beam, -1)


def _reach(ranges: np.ndarray, range_min: float, range_max: float) -> np.ndarray:
    """How far each beam frees space (m); -inf for NaN beams (they free nothing)."""
    r = np.where(np.isneginf(ranges), range_min, ranges)
    r = np.where(r > range_max, range_max, r)       # +inf (and beyond-range values): no return
    return np.where(np.isnan(r), -np.inf, r)


def _hit_points(ranges, angles, range_min, range_max) -> np.ndarray:
    r = np.where(np.isneginf(ranges), range_min, ranges)
    keep = np.isfinite(r) & (r <= range_max)
    return np.stack([r[keep] * np.cos(angles)[keep], r[keep] * np.sin(angles)[keep]], axis=1)


def _check_limits(range_min, range_max, who):
    if not (np.isfinite(range_max) and 0 <= range_min < range_max):
        raise ValueError(f"{who}: need 0 <= range_min < range_max (finite), got {range_min!r}, {range_max!r}")


# ------------------------------------------------------------- the reference ----
def raytraced_grid_reference(ranges, angles, cfg: GridConfig, range_max: float,
                             range_min: float = 0.0) -> np.ndarray:
    """The thesis' method (§5.2): walk a Bresenham line to every border pixel.

    Slow (~tens of ms) but literal; :func:`raytraced_grid` is the fast equal. Arguments
    and result as in :func:`raytraced_grid`.
    """
    who = "raytraced_grid_reference"
    r, a = check_polar(ranges, angles, who)
    _check_limits(range_min, range_max, who)
    inc = _beam_increment(a, who)
    reach = _reach(r, range_min, range_max)
    centres = pixel_centers(cfg)
    grid = np.full((cfg.size_px, cfg.size_px), UNKNOWN, np.uint8)
    for rows, cols, direction in border_lines(cfg):
        beam = _deciding_beam(np.array([direction]), a, inc)[0]
        if beam < 0:
            continue                                        # outside the field of view
        dist = np.hypot(centres[rows, cols, 0], centres[rows, cols, 1])
        before_hit = dist < reach[beam]
        n_free = len(dist) if before_hit.all() else int(np.argmin(before_hit))  # walk until the hit
        grid[rows[:n_free], cols[:n_free]] = FREE
    grid[binary_grid(_hit_points(r, a, range_min, range_max), cfg) == 1] = OCCUPIED
    return grid


# ---------------------------------------------------------- the fast version ----
@lru_cache(maxsize=16)
def _tables(cfg: GridConfig, angle_bytes: bytes):
    """Tables for one beam layout: for every beam the pixels of the lines it decides,
    distinct and sorted by distance (CSR ``ptr``, ``pixel``, ``dist``), plus cos/sin."""
    a = np.frombuffer(angle_bytes, np.float64)
    inc = _beam_increment(a, "raytraced_grid")
    lines = border_lines(cfg)
    beam = _deciding_beam(np.array([d for _, _, d in lines]), a, inc)
    S, n = cfg.size_px, len(a)
    used = [(rows * S + cols, b) for (rows, cols, _), b in zip(lines, beam) if b >= 0]
    pix = np.concatenate([p for p, _ in used] + [np.zeros(0, np.int64)])
    bm = np.concatenate([np.full(len(p), b) for p, b in used] + [np.zeros(0, np.int64)])
    c = pixel_centers(cfg)
    dist_px = np.hypot(c[:, :, 0], c[:, :, 1]).ravel()
    pairs = np.unique(bm * (S * S) + pix)               # distinct (beam, pixel)
    bm, pix = pairs // (S * S), pairs % (S * S)
    order = np.lexsort((dist_px[pix], bm))              # by beam, then outward
    bm, pix = bm[order], pix[order]
    ptr = np.zeros(n + 1, np.int64)
    np.cumsum(np.bincount(bm, minlength=n), out=ptr[1:])
    return ptr, pix.astype(np.int32), dist_px[pix], np.cos(a), np.sin(a)


def raytraced_grid(ranges, angles, cfg: GridConfig, range_max: float,
                   range_min: float = 0.0) -> np.ndarray:
    """Ray-traced ("fully") occupancy grid of one scan seen from the grid centre (§5.2).

    Parameters
    ----------
    ranges : array_like, shape (n,)
        REP 117 ranges (m) measured from the robot's base origin: a fused 360° scan
        (``Scan.ranges``), or one scanner fused alone (``fuse_scans``) so its beams
        start at the base origin. ``+inf`` no return, ``-inf`` a hit at ``range_min``,
        NaN invalid.
    angles : array_like, shape (n,)
        Beam bearings in the base frame (rad), increasing and uniformly spaced, less than
        one turn (``Scan.angles``).
    cfg : GridConfig
    range_max, range_min : float
        The scan's limits (m): no-return beams free space up to ``range_max``; ``-inf``
        beams hit at ``range_min``.

    Returns
    -------
    ndarray, shape (S, S), uint8
        0 free, 1 unknown, 2 occupied; pixel convention of :mod:`fleetsim.detector.grids.robot_grid`.

    Raises
    ------
    ValueError
        Mismatched or non-1-D arrays, a negative finite range (named), non-uniform or
        non-increasing angles, bad limits.

    Notes
    -----
    The per-layout tables (built once per ``cfg`` and angle array, cached) list for every
    beam the distinct pixels of the Bresenham lines it decides, sorted by distance; a
    scan then frees each beam's prefix nearer than its reach and marks the hits.
    """
    who = "raytraced_grid"
    r, a = check_polar(ranges, angles, who)
    _check_limits(range_min, range_max, who)
    ptr, pixel, dist, cos_a, sin_a = _tables(cfg, a.tobytes())
    out = np.empty((cfg.size_px, cfg.size_px), np.uint8)
    _trace(r, float(range_min), float(range_max), ptr, pixel, dist, cos_a, sin_a,
           cfg.size_px, float(cfg.resolution_m), out.reshape(-1))
    return out


@nb.njit(cache=True)
def _trace(ranges, range_min, range_max, ptr, pixel, dist, cos_a, sin_a, size, res, out):
    out[:] = UNKNOWN
    half = size / 2
    for b in range(ranges.shape[0]):
        v = ranges[b]
        if np.isnan(v):
            continue                                    # invalid: frees nothing, no hit
        if v == -np.inf:
            v = range_min
        reach = min(v, range_max)                       # +inf and beyond range: no return
        lo, hi = ptr[b], ptr[b + 1]
        while lo < hi:                                  # first of the beam's pixels at >= reach
            mid = (lo + hi) >> 1
            if dist[mid] < reach:
                lo = mid + 1
            else:
                hi = mid
        for j in range(ptr[b], lo):
            out[pixel[j]] = FREE
    for b in range(ranges.shape[0]):                    # hits, as binary_grid() places them
        v = ranges[b]
        if v == -np.inf:
            v = range_min
        if not (np.isfinite(v) and v <= range_max):
            continue
        row = np.floor(half - v * cos_a[b] / res)
        col = np.floor(half - v * sin_a[b] / res)
        if 0 <= row < size and 0 <= col < size:
            out[int(row) * size + int(col)] = OCCUPIED
