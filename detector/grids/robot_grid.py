"""The robot-centred grid: its configuration, pixel convention, scan points and binary map.

Every grid map of the thesis (§4.2.2, §5.2) is an ``S x S`` image (S = 224 at 0.05 m per
pixel) centred on the robot in its *current* base frame (``<robot>/base_link``, x forward,
y left, REP 103). The thesis fixes neither the pixel orientation nor where exactly the
robot sits; our choice (one more decision where the thesis is silent, docs/design.md) is the
map seen from above with forward up:

* image row ``r`` grows backwards (-x), column ``c`` grows to the right (-y);
  row 0 is the forward (+x) edge, column 0 the left (+y) edge;
* the robot sits on the corner shared by the four central pixels, so the grid covers
  ``x, y in (-S*res/2, +S*res/2]`` (+-5.6 m) symmetrically, and image flips / 90° turns
  map pixel centres exactly onto pixel centres (``S`` must be even);
* pixel ``(r, c)`` covers ``x in ((S/2 - r - 1)*res, (S/2 - r)*res]`` and
  ``y in ((S/2 - c - 1)*res, (S/2 - c)*res]``; its centre is
  ``x = (S/2 - r - 0.5)*res``, ``y = (S/2 - c - 0.5)*res``;
* a point goes to ``r = floor(S/2 - x/res)``, ``c = floor(S/2 - y/res)``
  (:func:`points_to_pixels`); points outside the image are out of view, not an error.

Example (thesis grid, S = 224, res = 0.05 m): a point 1.02 m ahead and 0.01 m to the left
lands in row 91 (x in (1.00, 1.05]), column 111 (y in (0.00, 0.05], just left of the
centre line); the same point 0.01 m to the right lands in column 112.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numba as nb
import numpy as np

from fleetsim.core.scan import Mount, Scan


@dataclass(frozen=True)
class GridConfig:
    """Geometry and accumulation of the robot-centred grids (defaults: thesis §4.2.2).

    Parameters
    ----------
    size_px : int
        Edge length S of the square grid in pixels (224, §4.2.2); even, so the robot sits
        on a pixel corner.
    resolution_m : float
        Pixel edge length in metres (0.05, §4.2.2).
    k : int
        Scans in the accumulation window, the current one included (10, §4.2.2).
    current_weight : float
        Factor on the current scan in the accumulated map (10, §4.2.2).
    """

    size_px: int = 224
    resolution_m: float = 0.05
    k: int = 10
    current_weight: float = 10.0

    def __post_init__(self):
        if isinstance(self.size_px, bool) or not isinstance(self.size_px, (int, np.integer)) \
                or self.size_px < 2 or self.size_px % 2:
            raise ValueError(f"GridConfig.size_px must be an even integer >= 2, got {self.size_px!r}")
        if not (np.isfinite(self.resolution_m) and self.resolution_m > 0):
            raise ValueError(f"GridConfig.resolution_m must be finite and > 0, got {self.resolution_m!r}")
        if isinstance(self.k, bool) or not isinstance(self.k, (int, np.integer)) or self.k < 1:
            raise ValueError(f"GridConfig.k must be an integer >= 1, got {self.k!r}")
        if not (np.isfinite(self.current_weight) and self.current_weight > 0):
            raise ValueError(f"GridConfig.current_weight must be finite and > 0, got {self.current_weight!r}")

    @property
    def half_extent_m(self) -> float:
        """Distance from the robot to each image edge (m): 5.6 m for the thesis grid."""
        return self.size_px * self.resolution_m / 2


THESIS = GridConfig()


def points_to_pixels(xy, cfg: GridConfig = THESIS) -> np.ndarray:
    """Pixel ``(row, col)`` of base-frame points; may lie outside the image.

    Parameters
    ----------
    xy : array_like, shape (m, 2)
        Points (x forward, y left) in the grid's base frame, metres.
    cfg : GridConfig

    Returns
    -------
    ndarray, shape (m, 2), int64
        ``row = floor(S/2 - x/res)``, ``col = floor(S/2 - y/res)``.
    """
    xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
    half = cfg.size_px / 2
    return np.floor(half - xy / cfg.resolution_m).astype(np.int64)


def pixel_centers(cfg: GridConfig = THESIS) -> np.ndarray:
    """Base-frame centres of all pixels: ``(S, S, 2)`` float64 (x, y) in metres, read-only.

    ``out[r, c] = ((S/2 - r - 0.5)*res, (S/2 - c - 0.5)*res)``.
    """
    return _pixel_centers(cfg)


@lru_cache(maxsize=8)
def _pixel_centers(cfg: GridConfig) -> np.ndarray:
    half = cfg.size_px / 2
    idx = np.arange(cfg.size_px)
    x = (half - idx - 0.5) * cfg.resolution_m
    out = np.empty((cfg.size_px, cfg.size_px, 2))
    out[:, :, 0] = x[:, None]
    out[:, :, 1] = x[None, :]
    out.setflags(write=False)
    return out


def binary_grid(points_xy, cfg: GridConfig = THESIS) -> np.ndarray:
    """Binary occupancy grid of one scan (thesis §4.2.2, §5.2 "binary grid-map").

    Parameters
    ----------
    points_xy : array_like, shape (m, 2)
        Hit points in the grid's base frame (m), e.g. from :func:`scan_points`.
        Points outside the image are dropped (out of view, not an error).
    cfg : GridConfig

    Returns
    -------
    ndarray, shape (S, S), uint8
        1 where at least one point falls in the pixel, else 0.
    """
    xy = np.asarray(points_xy, dtype=np.float64)
    if xy.ndim != 2 or xy.shape[1] != 2:
        if xy.size:
            raise ValueError(f"binary_grid: points must have shape (m, 2), got {xy.shape}")
        xy = xy.reshape(0, 2)
    out = np.zeros((cfg.size_px, cfg.size_px), np.uint8)
    bad = _scatter_ones(xy, cfg.size_px, float(cfg.resolution_m), out)
    if bad >= 0:
        raise ValueError(f"binary_grid: point {bad} is not finite ({xy[bad]!r}); drop no-return / "
                         "invalid beams first")
    return out


def scan_grid(ranges, angles, cfg: GridConfig = THESIS, range_min: float = 0.0) -> np.ndarray:
    """Binary grid straight from REP 117 ranges in the grid's frame: equal, pixel for
    pixel, to ``binary_grid(polar_points(ranges, angles, range_min), cfg)`` (the same cos and
    sin values), in one pass without the intermediate point array."""
    r, a = check_polar(ranges, angles, "scan_grid")
    out = np.zeros((cfg.size_px, cfg.size_px), np.uint8)
    _scatter_ranges(r, np.cos(a), np.sin(a), float(range_min), cfg.size_px, float(cfg.resolution_m), out)
    return out


def scan_binary_grid(scan: Scan, cfg: GridConfig = THESIS) -> np.ndarray:
    """:func:`scan_grid` of a :class:`Scan` (uniform beams), with the beams' cos / sin
    cached per (angle_min, angle_increment, beam count): the fast path for streams."""
    r = np.asarray(scan.ranges, dtype=np.float64)
    ca, sa = _uniform_trig(float(scan.angle_min), float(scan.angle_increment), len(r))
    out = np.zeros((cfg.size_px, cfg.size_px), np.uint8)
    _scatter_ranges(r, ca, sa, float(scan.range_min), cfg.size_px, float(cfg.resolution_m), out)
    return out


@lru_cache(maxsize=16)
def _uniform_trig(angle_min: float, increment: float, n: int):
    # The very angles Scan.angles gives, so the pixels equal scan_grid()'s.
    a = angle_min + np.arange(n) * increment
    ca, sa = np.cos(a), np.sin(a)
    ca.setflags(write=False)
    sa.setflags(write=False)
    return ca, sa


@nb.njit(cache=True)
def _scatter_ranges(r, ca, sa, range_min, size, res, out):
    half = size / 2
    for i in range(r.shape[0]):
        ri = r[i]
        if ri == -np.inf:
            ri = range_min
        if not np.isfinite(ri):
            continue
        row = half - ri * ca[i] / res
        col = half - ri * sa[i] / res
        if row >= 0 and col >= 0 and row < size and col < size:
            out[int(row), int(col)] = 1


@nb.njit(cache=True)
def _scatter_ones(xy, size, res, out):
    """Set the pixel of every point (points_to_pixels); first non-finite point or -1."""
    half = size / 2
    for i in range(xy.shape[0]):
        if not (np.isfinite(xy[i, 0]) and np.isfinite(xy[i, 1])):
            return i
        row = half - xy[i, 0] / res                     # floor() of these is the pixel;
        col = half - xy[i, 1] / res                     # int() floors once they are >= 0
        if row >= 0 and col >= 0 and row < size and col < size:
            out[int(row), int(col)] = 1
    return -1


def check_polar(ranges, angles, who: str) -> tuple[np.ndarray, np.ndarray]:
    """Validated float64 copies of a plain ``(ranges, angles)`` pair (REP 117 ranges).

    Raises ValueError when they are not 1-D arrays of one length, when an angle is not
    finite, or when a finite range is negative (naming the beam; REP 117 writes ``-inf``
    for "closer than range_min").
    """
    r = np.asarray(ranges, dtype=np.float64)
    a = np.asarray(angles, dtype=np.float64)
    if r.ndim != 1 or a.ndim != 1:
        raise ValueError(f"{who}: ranges and angles must be 1-D, got shapes {r.shape} and {a.shape}")
    if r.shape != a.shape:
        raise ValueError(f"{who}: {len(r)} ranges but {len(a)} angles")
    bad_angle, negative = _first_bad(r, a)
    if bad_angle >= 0:
        raise ValueError(f"{who}: angle {bad_angle} is not finite")
    if negative >= 0:
        raise ValueError(f"{who}: negative range {r[negative]!r} at beam {negative}; REP 117 uses -inf "
                         "for 'closer than range_min'")
    return r, a


@nb.njit(cache=True)
def _first_bad(r, a):
    """(first non-finite angle, first negative finite range), -1 where none; one pass
    instead of numpy's several temporaries (this runs on every grid)."""
    bad_angle = negative = -1
    for i in range(r.shape[0]):
        if bad_angle < 0 and not np.isfinite(a[i]):
            bad_angle = i
        if negative < 0 and r[i] < 0 and r[i] != -np.inf:
            negative = i
    return bad_angle, negative


def polar_points(ranges, angles, range_min: float = 0.0) -> np.ndarray:
    """Cartesian hits ``(m, 2)`` of REP 117 ranges in their own frame (m).

    ``-inf`` is a hit at ``range_min``; ``+inf`` (no return) and NaN (invalid) give no point.
    """
    r, a = check_polar(ranges, angles, "polar_points")
    r = np.where(np.isneginf(r), float(range_min), r)
    keep = np.isfinite(r)
    # cos/sin of the whole angle array, then the subset: the ray tracer uses the very
    # same values, so its occupied pixels equal binary_grid() bit for bit.
    return np.stack([r[keep] * np.cos(a)[keep], r[keep] * np.sin(a)[keep]], axis=1)


def scan_points(scan, mount: Mount | None = None, range_min: float = 0.0) -> np.ndarray:
    """Hit points of a scan in the robot's base frame.

    Parameters
    ----------
    scan : Scan or tuple (ranges (n,), angles (n,))
        A :class:`fleetsim.core.scan.Scan` (a fused 360° scan is already in
        ``base_link``; a single scanner's is in its laser frame), or plain REP 117 ranges
        (m) and their beam angles (rad, counter-clockwise, x forward).
    mount : Mount, optional
        Pose of the scanner in the base frame; None when the scan is in the base frame.
    range_min : float
        Where a ``-inf`` beam of a plain ``(ranges, angles)`` pair hits (m); a Scan uses
        its own ``range_min``.

    Returns
    -------
    ndarray, shape (m, 2), float64
        ``-inf`` beams hit at ``range_min`` (REP 117); ``+inf`` and NaN beams give no point.

    Raises
    ------
    ValueError
        Mismatched lengths, non-1-D input, non-finite angles or a negative finite range.
    """
    if isinstance(scan, Scan):
        xy = polar_points(scan.ranges, scan.angles, scan.range_min)
    elif isinstance(scan, tuple) and len(scan) == 2:
        xy = polar_points(scan[0], scan[1], range_min)
    else:
        raise TypeError(f"scan_points: expected a Scan or a (ranges, angles) tuple, got {type(scan).__name__}")
    if mount is not None:
        c, s = np.cos(mount.yaw), np.sin(mount.yaw)
        xy = np.stack([mount.x + c * xy[:, 0] - s * xy[:, 1], mount.y + s * xy[:, 0] + c * xy[:, 1]], axis=1)
    return xy
