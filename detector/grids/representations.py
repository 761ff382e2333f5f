"""The thesis' input representations built from scans and poses (thesis §4.2, §5.2).

* :func:`binary_grid` — one scan as a binary occupancy grid (§4.2.2, §5.2);
* :func:`raytraced_grid` — the "fully" grid, 0 free / 1 unknown / 2 occupied (§5.2),
  with :func:`raytraced_grid_reference`, the literal Bresenham method (see
  :mod:`fleetsim.detector.grids.raytrace` for the semantics);
* :func:`accumulated_grid` — k = 10 scans moved into the current frame, the current one
  weighted x10 (§4.2.2);
* :func:`stacked_scans` — k consecutive 1-D scans as a (k, n) array (§4.2.1);
* :func:`static_map_crop` — the static map around the robot, the second channel of the
  "scan + map" input (§4.2.3).

All grids share the pixel convention of :mod:`fleetsim.detector.grids.robot_grid` (robot-centred, current
base frame, forward up, left at the left): :func:`points_to_pixels`,
:func:`pixel_centers`. Inputs are plain arrays and ``fleetsim.core`` messages (the static map
is an ``OccupancyGrid``); this package never imports the simulator (docs/design.md).
"""
from __future__ import annotations

from functools import lru_cache

import numba as nb
import numpy as np

from fleetsim.core.occupancy import OccupancyGrid, require_grid

from fleetsim.detector.grids.robot_grid import (THESIS, GridConfig, binary_grid, pixel_centers, points_to_pixels, polar_points, scan_binary_grid,
                   scan_grid, scan_points)
from fleetsim.detector.grids.raytrace import FREE, OCCUPIED, UNKNOWN, border_lines, raytraced_grid, raytraced_grid_reference

__all__ = ["GridConfig", "THESIS", "points_to_pixels", "pixel_centers", "binary_grid", "scan_grid", "scan_binary_grid", "scan_points",
           "polar_points", "FREE", "UNKNOWN", "OCCUPIED", "border_lines", "raytraced_grid",
           "raytraced_grid_reference", "relative_poses", "accumulated_grid", "stacked_scans",
           "static_map_crop", "ROS_OCCUPIED_MIN"]


# --------------------------------------------------------------- accumulation ----
def relative_poses(poses) -> np.ndarray:
    """Poses of every frame in the last (current) one: ``(k, 3)`` (x, y, yaw), m and rad.

    Parameters
    ----------
    poses : array_like, shape (k, 3)
        Base-frame poses in ``map`` (GRT truth or EKF estimates), oldest first.

    Returns
    -------
    ndarray, shape (k, 3)
        Each pose in the last one's frame, yaw wrapped to [-pi, pi); the last row is 0.
    """
    p = np.asarray(poses, dtype=np.float64)
    cur = p[-1]
    c, s = np.cos(cur[2]), np.sin(cur[2])
    dx, dy = p[:, 0] - cur[0], p[:, 1] - cur[1]
    yaw = (p[:, 2] - cur[2] + np.pi) % (2 * np.pi) - np.pi
    return np.stack([c * dx + s * dy, -s * dx + c * dy, yaw], axis=1)


def accumulated_grid(points_history, poses_history, cfg: GridConfig = THESIS) -> np.ndarray:
    """Accumulated grid map of the last k scans in the current frame (thesis §4.2.2).

    The points of every earlier scan are moved into the current base frame with the pose
    source's poses (moving points, not images, so nothing is resampled twice); each scan
    adds its binary grid, the current one ``cfg.current_weight`` times. With ``k = 10``
    and weight 10, a pixel hit by every scan reads ``9 + 10 = 19``: the thesis sums the
    scans from t-9 to t with the one at t multiplied by 10 (§4.2.2). Localization error
    in the poses smears static objects (the GRT/EKF effect of §6.7.1).

    Parameters
    ----------
    points_history : sequence of k arrays, shape (n_i, 2)
        Hit points of each scan in its own base frame (m), oldest first, current last
        (e.g. :func:`scan_points`). 1 <= k <= ``cfg.k``: fewer at the start of an episode.
    poses_history : array_like, shape (k, 3)
        The base-frame pose of each scan in ``map`` (x, y, yaw), same order.
    cfg : GridConfig

    Returns
    -------
    ndarray, shape (S, S), float32
        ``sum_{i<k-1} binary_i + current_weight * binary_{k-1}``, every grid in the current
        frame.

    Raises
    ------
    ValueError
        Lengths disagree, more than ``cfg.k`` scans, misshaped or non-finite input.
    """
    k = len(points_history)
    poses = np.asarray(poses_history, dtype=np.float64)
    if not 1 <= k <= cfg.k:
        raise ValueError(f"accumulated_grid: need 1..{cfg.k} scans (cfg.k), got {k}")
    if poses.shape != (k, 3):
        raise ValueError(f"accumulated_grid: poses_history must have shape ({k}, 3), got {poses.shape}")
    pts, ends, n = [], [0], 0
    for i, p in enumerate(points_history):
        if not (type(p) is np.ndarray and p.dtype == np.float64):
            p = np.asarray(p, dtype=np.float64)
        if p.ndim != 2 or p.shape[1] != 2:
            if p.size:
                raise ValueError(f"accumulated_grid: scan {i} points must have shape (n, 2), got {p.shape}")
            p = p.reshape(0, 2)
        pts.append(p)
        n += len(p)
        ends.append(n)
    offsets = np.array(ends, np.int64)
    S = cfg.size_px
    out = np.zeros(S * S, np.float32)
    last = np.zeros(S * S, np.uint8 if k < 255 else np.int32)
    bad_pose, bad_point = _accumulate(np.concatenate(pts), offsets, poses, np.float32(cfg.current_weight), S,
                                      float(cfg.resolution_m), out, last)
    if bad_pose >= 0:
        raise ValueError(f"accumulated_grid: pose {bad_pose} is not finite: {poses[bad_pose]!r}")
    if bad_point >= 0:
        scan = int(np.searchsorted(offsets, bad_point, side="right")) - 1
        raise ValueError(f"accumulated_grid: point {bad_point - offsets[scan]} of scan {scan} is not finite")
    return out.reshape(S, S)


@nb.njit(cache=True)
def _accumulate(xy, offsets, poses, current_weight, size, res, out, last):
    """Scatter-add every scan's binary grid into ``out``; ``last[p]`` (the last scan that
    counted in pixel p, plus one) makes each scan count once per pixel. Returns the first
    non-finite pose and point index (-1 when none); the grid is then unusable.

    Three passes (split x/y + checks, transform to pixel indices, scatter): the middle
    one then vectorizes; fused, the loop ran ~2x slower."""
    k, n = offsets.shape[0] - 1, xy.shape[0]
    for s in range(k):
        for j in range(3):
            if not np.isfinite(poses[s, j]):
                return s, -1
    px, py = np.empty(n), np.empty(n)
    for i in range(n):
        px[i], py[i] = xy[i, 0], xy[i, 1]
        if not (np.isfinite(px[i]) and np.isfinite(py[i])):
            return -1, i
    half = size / 2
    pixel = np.empty(n, np.int64)
    cur_c, cur_s = np.cos(poses[k - 1, 2]), np.sin(poses[k - 1, 2])
    for s in range(k):
        # pose of scan s in the current frame (see relative_poses); identity for the current
        dx, dy = poses[s, 0] - poses[k - 1, 0], poses[s, 1] - poses[k - 1, 1]
        tx, ty = cur_c * dx + cur_s * dy, -cur_s * dx + cur_c * dy
        yaw = poses[s, 2] - poses[k - 1, 2]
        c, sn = np.cos(yaw), np.sin(yaw)
        for i in range(offsets[s], offsets[s + 1]):
            row = half - (c * px[i] - sn * py[i] + tx) / res     # floor() of these is the
            col = half - (sn * px[i] + c * py[i] + ty) / res     # pixel (points_to_pixels);
            inside = (row >= 0) & (col >= 0) & (row < size) & (col < size)  # int() floors >= 0
            pixel[i] = int(row) * size + int(col) if inside else -1
    for s in range(k):
        w = current_weight if s == k - 1 else np.float32(1.0)
        for i in range(offsets[s], offsets[s + 1]):
            p = pixel[i]
            if p >= 0 and last[p] != s + 1:
                last[p] = s + 1
                out[p] += w
    return -1, -1


# ------------------------------------------------------------- 1-D scan stack ----
def stacked_scans(ranges_history, range_max: float, range_min: float = 0.0,
                  invalid_value: float = 0.0) -> np.ndarray:
    """k consecutive scans stacked as the 1-D detectors' input (thesis §4.2.1).

    Each row is one scan as the sensor gave it (no ego-motion compensation, as in the
    thesis). REP 117 values become numbers a network can read (ours; the thesis is
    silent): ``+inf`` (no return) -> ``range_max``, the farthest it could have seen;
    ``-inf`` (closer than range_min) -> ``range_min``, where it hit; NaN (invalid) ->
    ``invalid_value`` (0 by default: "no information", a value no real return takes
    when range_min > 0); finite ranges beyond ``range_max`` are clipped to it.

    Parameters
    ----------
    ranges_history : array_like, shape (k, n)
        Ranges in metres, oldest scan first, current last.
    range_max, range_min : float
        The scanner's limits (m).
    invalid_value : float

    Returns
    -------
    ndarray, shape (k, n), float32
    """
    r = np.asarray(ranges_history, dtype=np.float64)
    if r.ndim != 2 or r.size == 0:
        raise ValueError(f"stacked_scans: need a non-empty (k, n) array, got shape {r.shape}")
    if not (np.isfinite(range_max) and 0 <= range_min < range_max):
        raise ValueError(f"stacked_scans: need 0 <= range_min < range_max (finite), got {range_min!r}, {range_max!r}")
    negative = (r < 0) & np.isfinite(r)
    if negative.any():
        k, i = np.argwhere(negative)[0]
        raise ValueError(f"stacked_scans: negative range {r[k, i]!r} in scan {k} at beam {i}; REP 117 uses "
                         "-inf for 'closer than range_min'")
    out = np.where(np.isneginf(r), range_min, np.minimum(r, range_max))
    return np.where(np.isnan(out), invalid_value, out).astype(np.float32)


# ------------------------------------------------------------ static map crop ----
ROS_OCCUPIED_MIN = 65   # map_server's occupied_thresh 0.65 on the 0..100 scale


def static_map_crop(grid: OccupancyGrid, pose, cfg: GridConfig = THESIS,
                    occupied_min: int = ROS_OCCUPIED_MIN, unknown_value: int = 0) -> np.ndarray:
    """The static map seen from the robot, on the scan grid (the map channel of §4.2.3).

    Every grid pixel centre (:func:`pixel_centers`) is moved into ``map`` with the pose
    and reads the map cell it falls in (nearest neighbour, no interpolation; a centre
    within ~1e-12 m of a cell edge may read either side). With the
    robot's EKF pose the crop carries its localization error, as on a real robot.

    Parameters
    ----------
    grid : :class:`~fleetsim.core.occupancy.OccupancyGrid`
        The static map. ``grid.data``: shape (rows, cols), int8 (other integers are
        saturated), ``nav_msgs/OccupancyGrid`` values: 0..100 occupancy probability in
        percent, -1 unknown; row i covers ``y in [origin_y + i*res, origin_y + (i+1)*res)``
        (row 0 at the bottom, as ROS and ``fleetsim.worlds.raster`` store it), column j
        likewise in x. ``grid.origin``: map-frame position of the lower-left corner of cell
        (0, 0) (m); a ROS ``(x, y, yaw)`` origin is accepted with yaw 0.
        ``grid.resolution``: map cell size (m); need not equal the scan grid's.
    pose : (x, y, yaw)
        The robot's base-frame pose in ``map`` (m, rad): GRT or an estimate.
    cfg : GridConfig
    occupied_min : int
        Cells with value >= this are occupied (65, map_server's default threshold).
    unknown_value : {0, 1}
        What unknown cells (-1) and pixels outside the map become: 0 (the default, the
        thesis' map channel is binary and unknown space holds no static obstacle the
        scan could be compared with) or 1 (treat as occupied).

    Returns
    -------
    ndarray, shape (S, S), uint8
        1 occupied, 0 otherwise.
    """
    require_grid(grid, "static_map_crop")
    data, origin_xy, resolution = np.ascontiguousarray(grid.data), grid.origin, grid.resolution
    if data.ndim != 2 or data.size == 0:
        raise ValueError(f"static_map_crop: the map data must be a non-empty 2-D array, got shape {data.shape}")
    if not np.issubdtype(data.dtype, np.integer):
        raise ValueError(f"static_map_crop: the map data must hold integers (ROS 0..100, -1), got {data.dtype}")
    if data.dtype != np.int8:                           # ROS maps are int8; saturate the others
        data = np.clip(data, -128, 127).astype(np.int8)
    if not (np.isfinite(resolution) and resolution > 0):
        raise ValueError(f"static_map_crop: the map resolution must be finite and > 0, got {resolution!r}")
    pose = np.asarray(pose, dtype=np.float64)
    origin = np.asarray(origin_xy, dtype=np.float64)
    if pose.shape != (3,) or not np.isfinite(pose).all():
        raise ValueError(f"static_map_crop: pose must be finite (x, y, yaw), got {pose!r}")
    if origin.shape not in ((2,), (3,)) or not np.isfinite(origin).all():
        raise ValueError(f"static_map_crop: the map origin must be a finite (x, y), got {origin_xy!r}")
    if origin.shape == (3,) and origin[2] != 0:
        raise ValueError(f"static_map_crop: rotated map origins (yaw {origin[2]!r}) are not supported")
    if unknown_value not in (0, 1):
        raise ValueError(f"static_map_crop: unknown_value must be 0 or 1, got {unknown_value!r}")
    out = np.empty((cfg.size_px, cfg.size_px), np.uint8)
    _crop(data, float(origin[0]), float(origin[1]), float(resolution), pose[0], pose[1], pose[2],
          _centre_coords(cfg), int(occupied_min), int(unknown_value), out)
    return out


@lru_cache(maxsize=8)
def _centre_coords(cfg: GridConfig) -> np.ndarray:
    """Pixel-centre coordinate of each row (x) and column (y); the same for both (m)."""
    return np.ascontiguousarray(pixel_centers(cfg)[:, 0, 0])


@nb.njit(cache=True)
def _crop(data, ox, oy, mres, px, py, yaw, xs, occupied_min, unknown_value, out):
    """Nearest-neighbour gather. A pixel centre's map cell coordinates are linear in its
    row and column (two adds per pixel). Cell indices are computed in a first pass and
    gathered in a second: fused into one loop, the gathers ran ~2x slower here."""
    c, s = np.cos(yaw), np.sin(yaw)
    rows, cols = data.shape
    size = xs.shape[0]
    inv = 1.0 / mres
    ur, vr = c * xs * inv, s * xs * inv                 # map (x, y) in cells: the row's part
    uc, vc = -s * xs * inv, c * xs * inv                # ... the column's part
    u00, v00 = (px - ox) * inv, (py - oy) * inv
    outside = rows * cols                               # index of a virtual "unknown" cell
    cell = np.empty(size * size, np.int64)
    for r in range(size):
        for col in range(size):
            u = u00 + ur[r] + uc[col]
            v = v00 + vr[r] + vc[col]
            inside = u >= 0 and v >= 0 and u < cols and v < rows   # then int() is floor()
            cell[r * size + col] = int(v) * cols + int(u) if inside else outside
    lut = np.empty(256, np.uint8)                       # cell value (as uint8) -> output
    for i in range(256):
        signed = i - 256 if i > 127 else i
        lut[i] = 1 if signed >= occupied_min else (unknown_value if signed < 0 else 0)
    flat, o = data.ravel(), out.ravel()
    for p in range(size * size):
        o[p] = unknown_value if cell[p] == outside else lut[np.uint8(flat[cell[p]])]
