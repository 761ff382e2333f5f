"""A classical, model-based robot detector: the baseline the thesis' future work asks for (§7.3).

It reads the same fused 360° scan as the networks (720 REP 117 ranges at
:data:`fleetsim.core.scan.FUSED_ANGLES` in ``<observer>/base_link``) and returns
:class:`~fleetsim.core.messages.RelativeDetection` s like :func:`fleetsim.detector.grids.extract.extract_hypotheses`:

1. **Points**: finite returns; ``+inf`` (no return), NaN (not covered) and ``-inf``
   (closer than range_min: no usable position) give none. With a static-map crop
   (``static_crop``, the map channel DYN-MAP also reads, :func:`fleetsim.detector.grids.representations.static_map_crop`)
   points on mapped geometry (dilated by ``static_margin_px``) are left out of the
   segments — a fair input, the DYN-MAP network gets it too.
2. **Segments**: points consecutive in bearing (up to ``max_gap_beams`` missing beams
   between them) join while they are at most ``jump_m + jump_ratio * range`` apart;
   segments with fewer than ``min_points`` points or wider than the largest footprint
   are dropped (a wall is longer than any robot).
3. **Fit**: every footprint (:class:`RobotShape`; convex polygons: the Care-O-bot's D —
   a circular front arc, a flat back — and the Rob@Work's rectangle) is fitted to every
   segment by robust Gauss–Newton (Huber weights) on the distances of the points to the
   footprint's outline, restricted to the edges that face the sensor, from 16 start
   poses (8 headings around the segment's principal direction, 2 depths behind it). For
   the D the arc fit *is* a fixed-radius circle fit whose centre is the robot's; for the
   rectangle it is an L-shape fit with the known side lengths. The estimate is the
   centre of the footprint (its body origin), not of the visible points.
4. **Score**: each fitted pose is ray-cast analytically against the beams around the
   segment. Beams that end on the footprint (within ``tol_m``) are hits; beams that go
   *through* it (a longer range or no return where the robot would be) and segment
   points the footprint does not explain count against it; shorter beams are occluders
   and neutral. ``score = hits / (hits + through + unexplained)``. A shape whose best
   pose reaches ``score >= min_score`` with an RMS residual ``<= max_rms_m`` is a
   hypothesis; when several shapes do within ``tie_margin`` of the best score, each
   becomes one with its score divided by their number (the confidence), else only the
   best does. Hypotheses of one class closer than ``nms_m`` keep the best one; with a
   ``grid``, only centres inside it are returned (as the networks').

The fit treats the fused scan as seen from the base origin; its rays really start at
scanners up to ~0.5 m off the centre, so edges up to ``view_margin_m`` behind the
sensor's line of sight still count as facing it.

Known limits (by design of a shape model): the D's flat back and the rectangle's short
end are the same 0.6 m line, so such views give one half-confidence hypothesis per class
(15–50 % of the visible robots on two 30 s MR recordings); unmapped static boxes or
columns of a robot's size are robots to it — the static crop removes only mapped ones.

Footprints (:class:`~fleetsim.detector.footprints.RobotShape`, the defaults ``COB`` and ``RAW``)
are parameters, in :mod:`fleetsim.detector.footprints`.

Main names: :class:`GeomConfig`, :func:`detect`, :func:`segment_scan`, :func:`fit_shape`,
:class:`GeomDetector`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np
from scipy import ndimage

from fleetsim.core.detector import Detector, DetectorInfo
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.occupancy import OccupancyGrid, require_grid
from fleetsim.core.scan import FUSED_ANGLES, Scan

from fleetsim.detector.calibration import UNCALIBRATED, Calibration
from fleetsim.detector.footprints import COB, RAW, RobotShape
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig, points_to_pixels


@dataclass(frozen=True)
class GeomConfig:
    """Settings of the geometric detector (ours; the thesis has no such baseline).

    Parameters
    ----------
    shapes : footprints to look for, one per class.
    jump_m, jump_ratio : consecutive points farther apart than ``jump_m + jump_ratio *
        range`` (m) start a new segment (0.15 m + 3 % of the range).
    max_gap_beams : missing beams bridged inside a segment (dropouts).
    min_points : fewest points of a segment, and fewest hits of a fit.
    tol_m : a beam agrees with a fitted footprint within this range difference (m); also
        the Huber threshold of the fit (5 cm = 5 sigma of the S300's simulated noise).
    min_score, max_rms_m : acceptance of a fit (score in [0, 1], RMS residual in m).
    iterations : Gauss–Newton iterations per start pose.
    static_margin_px : dilation of the static-map crop before points on it are dropped.
    nms_m : of two detections of one class closer than this (m) only the better one is kept.
    view_margin_m : an edge counts as facing the sensor while the sensor is less than
        this far behind the edge's line (m): the fused scan's rays start at scanners up
        to ~0.3–0.5 m off the centre (``fleetsim.sim.movers`` mounts), which see edges the
        centre cannot.
    tie_margin : shapes whose scores on a segment lie within this of the best one all
        become hypotheses, each with its score divided by their number (the D's back and
        the rectangle's short end are the same 0.6 m line: P = 1/2 each).
    """

    shapes: tuple[RobotShape, ...] = (COB, RAW)
    jump_m: float = 0.15
    jump_ratio: float = 0.03
    max_gap_beams: int = 2
    min_points: int = 5
    tol_m: float = 0.05
    min_score: float = 0.75
    max_rms_m: float = 0.03
    iterations: int = 15
    static_margin_px: int = 1
    nms_m: float = 0.4
    view_margin_m: float = 0.3
    tie_margin: float = 0.02

    def __post_init__(self):
        if not self.shapes or not all(isinstance(s, RobotShape) for s in self.shapes):
            raise ValueError("GeomConfig.shapes must be a non-empty tuple of RobotShape")
        if len({s.name for s in self.shapes}) != len(self.shapes):
            raise ValueError("GeomConfig.shapes must have distinct names")
        for name in ("jump_m", "tol_m", "max_rms_m", "nms_m"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"GeomConfig.{name} must be finite and > 0, got {v!r}")
        if not (np.isfinite(self.jump_ratio) and self.jump_ratio >= 0):
            raise ValueError(f"GeomConfig.jump_ratio must be finite and >= 0, got {self.jump_ratio!r}")
        for name in ("min_score", "tie_margin"):
            v = getattr(self, name)
            if not (0 <= v <= 1):
                raise ValueError(f"GeomConfig.{name} must be in [0, 1], got {v!r}")
        if not (np.isfinite(self.view_margin_m) and self.view_margin_m >= 0):
            raise ValueError(f"GeomConfig.view_margin_m must be finite and >= 0, got {self.view_margin_m!r}")
        for name, lo in (("max_gap_beams", 0), ("min_points", 3), ("iterations", 1), ("static_margin_px", 0)):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < lo:
                raise ValueError(f"GeomConfig.{name} must be an integer >= {lo}, got {v!r}")


# --------------------------------------------------------------------- segments --
def _check_ranges(ranges, angles) -> tuple[np.ndarray, np.ndarray]:
    r = np.asarray(ranges, np.float64)
    a = np.asarray(angles, np.float64)
    if r.ndim != 1 or r.shape != a.shape:
        raise ValueError(f"geom: ranges must be 1-D and match angles {a.shape}, got shape {r.shape}")
    if not np.all(np.isfinite(a)):
        raise ValueError("geom: angles must be finite")
    if np.any(np.diff(a) <= 0):
        raise ValueError("geom: angles must increase (one sweep in bearing order)")
    if np.any(r[np.isfinite(r)] < 0):
        raise ValueError("geom: ranges holds a negative finite range (REP 117 uses -inf)")
    return r, a


def segment_scan(ranges, angles=FUSED_ANGLES, config: GeomConfig = GeomConfig(),
                 keep=None) -> list[np.ndarray]:
    """Beam indices of each segment of a scan, in bearing order (step 2 of the module doc).

    Parameters
    ----------
    ranges : (n,) REP 117 ranges (m); angles : (n,) increasing bearings (rad).
    keep : (n,) bool, optional — beams allowed into segments (e.g. off the static map).

    Returns
    -------
    list of int arrays; a segment may wrap from the last beam to the first when the
    sweep covers 360°.
    """
    r, a = _check_ranges(ranges, angles)
    n = len(r)
    ok = np.isfinite(r) & (r > 0)
    if keep is not None:
        keep = np.asarray(keep, bool)
        if keep.shape != r.shape:
            raise ValueError(f"segment_scan: keep must have shape {r.shape}, got {keep.shape}")
        ok &= keep
    idx = np.flatnonzero(ok)
    if not len(idx):
        return []
    xy = np.c_[r[idx] * np.cos(a[idx]), r[idx] * np.sin(a[idx])]
    nxt = np.roll(np.arange(len(idx)), -1)
    full = a[-1] - a[0] + (a[1] - a[0] if n > 1 else 0) >= 2 * np.pi - 1e-9
    step = (idx[nxt] - idx) % n if full else idx[nxt] - idx
    gap = np.hypot(*(xy[nxt] - xy).T)
    link = (step >= 1) & (step <= config.max_gap_beams + 1) & \
        (gap <= config.jump_m + config.jump_ratio * np.minimum(r[idx], r[idx[nxt]]))
    if not full or len(idx) == 1:
        link[-1] = False
    if link.all():
        return [idx]
    start = int(np.flatnonzero(~link)[0]) + 1          # rotate so no segment wraps in the array
    order = np.roll(np.arange(len(idx)), -start)
    cuts = np.flatnonzero(~link[order])[:-1] + 1
    return [idx[s] for s in np.split(order, cuts)]


# -------------------------------------------------------------------------- fit --
def _edges(shape: RobotShape):
    v = shape.vertices
    b = np.roll(v, -1, axis=0)
    e = b - v
    n = np.c_[e[:, 1], -e[:, 0]] / np.hypot(*e.T)[:, None]      # outward (counter-clockwise)
    return v, b, n


def _rot(yaw):
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)      # (..., 2, 2)


@nb.njit(cache=True)
def _outline_residuals(P, x, y, yaw, A, B, N, J, tol, margin):
    """Point-to-outline residuals of one pose over the sensor-facing edges.

    Fills J (m, 3) with d r / d (x, y, yaw) and returns (r (m,), Huber weights (m,),
    whether the sensor lies outside the footprint).
    """
    c, s = np.cos(yaw), np.sin(yaw)
    E = A.shape[0]
    sx, sy = -(c * x + s * y), -(-s * x + c * y)              # the sensor in the body frame
    facing = np.empty(E, np.bool_)
    outside = False
    for e in range(E):
        side = N[e, 0] * (sx - A[e, 0]) + N[e, 1] * (sy - A[e, 1])   # sensor's distance off the edge's line
        facing[e] = side > -margin
        outside |= side > 0
    m = P.shape[0]
    r = np.zeros(m)
    w = np.zeros(m)
    if not outside:
        J[:] = 0.0
        return r, w, outside
    for i in range(m):
        dx, dy = P[i, 0] - x, P[i, 1] - y
        qx, qy = c * dx + s * dy, -s * dx + c * dy             # body frame
        best, bx, by, inner, be = np.inf, 0.0, 0.0, False, 0
        for e in range(E):
            if not facing[e]:
                continue
            ex, ey = B[e, 0] - A[e, 0], B[e, 1] - A[e, 1]
            t = ((qx - A[e, 0]) * ex + (qy - A[e, 1]) * ey) / (ex * ex + ey * ey)
            t = min(max(t, 0.0), 1.0)
            cx, cy = A[e, 0] + t * ex, A[e, 1] + t * ey
            d2 = (qx - cx) ** 2 + (qy - cy) ** 2
            if d2 < best:
                best, bx, by, inner, be = d2, qx - cx, qy - cy, 0.0 < t < 1.0, e
        dist = np.sqrt(best)
        if inner or dist < 1e-9:
            nx, ny = N[be, 0], N[be, 1]
        else:
            nx, ny = bx / dist, by / dist
        r[i] = nx * bx + ny * by
        w[i] = min(1.0, tol / max(abs(r[i]), 1e-12))           # Huber
        J[i, 0] = -(c * nx - s * ny)                            # -(R n)
        J[i, 1] = -(s * nx + c * ny)
        J[i, 2] = nx * qy - ny * qx
    return r, w, outside


@nb.njit(cache=True)
def _gauss_newton(P, starts, A, B, N, iterations, tol, margin):
    """Robust Gauss–Newton from each start pose (K, 3): refined poses (K, 3), RMS
    residuals (K,) and whether the sensor lies outside each footprint (K,)."""
    K, m = starts.shape[0], P.shape[0]
    pose = starts.copy()
    rms = np.zeros(K)
    outside = np.zeros(K, np.bool_)
    J = np.zeros((m, 3))
    for k in range(K):
        x, y, yaw = pose[k, 0], pose[k, 1], pose[k, 2]
        for _ in range(iterations):
            r, w, out = _outline_residuals(P, x, y, yaw, A, B, N, J, tol, margin)
            if not out:
                break
            H = np.zeros((3, 3))
            g = np.zeros(3)
            for i in range(m):
                for a in range(3):
                    g[a] += w[i] * J[i, a] * r[i]
                    for b in range(3):
                        H[a, b] += w[i] * J[i, a] * J[i, b]
            lam = 1e-3 * (H[0, 0] + H[1, 1] + H[2, 2]) / 3 + 1e-9
            for a in range(3):
                H[a, a] += lam
            d = -np.linalg.solve(H, g)
            step = np.sqrt(d[0] ** 2 + d[1] ** 2)
            f = min(1.0, 0.2 / max(step, 1e-12))               # at most 0.2 m and 0.3 rad a step
            x += f * d[0]
            y += f * d[1]
            yaw += min(max(d[2], -0.3), 0.3)
        r, w, out = _outline_residuals(P, x, y, yaw, A, B, N, J, tol, margin)
        pose[k, 0], pose[k, 1], pose[k, 2] = x, y, yaw
        rms[k] = np.sqrt(np.mean(r ** 2))
        outside[k] = out
    return pose, rms, outside


def _ray_ranges(u, pose, shape_edges):
    """(K, W) range from the sensor to each footprint along unit beams u (W, 2); inf on a miss."""
    A, B, _ = shape_edges
    R = _rot(pose[:, 2])
    Aw = np.einsum("kij,ej->kei", R, A) + pose[:, None, :2]           # (K, E, 2)
    Ew = np.einsum("kij,ej->kei", R, B - A)
    den = u[None, :, None, 0] * Ew[:, None, :, 1] - u[None, :, None, 1] * Ew[:, None, :, 0]   # u x e
    cae = Aw[..., 0] * Ew[..., 1] - Aw[..., 1] * Ew[..., 0]                                  # a x e
    cau = Aw[:, None, :, 0] * u[None, :, None, 1] - Aw[:, None, :, 1] * u[None, :, None, 0]   # a x u
    with np.errstate(divide="ignore", invalid="ignore"):
        s = cae[:, None, :] / den
        tau = cau / den
    ok = (np.abs(den) > 1e-12) & (s > 0) & (tau >= 0) & (tau <= 1)
    return np.min(np.where(ok, s, np.inf), axis=2)


def _starts(P, shape: RobotShape) -> np.ndarray:
    """16 start poses: 8 headings from the segment's principal direction, 2 depths."""
    c = P.mean(axis=0)
    u = c / max(np.hypot(*c), 1e-9)
    ev, evec = np.linalg.eigh(np.cov((P - c).T) if len(P) > 2 else np.eye(2))
    phi = np.arctan2(evec[1, -1], evec[0, -1])
    yaws = phi + np.arange(8) * np.pi / 4
    depths = [shape.inscribed_radius, (shape.inscribed_radius + shape.bounding_radius) / 2]
    return np.array([[*(c + d * u), y] for d in depths for y in yaws])


def _fit(seg, r, a, u, P, shape: RobotShape, config: GeomConfig):
    """Best pose (3,), score and RMS residual of one shape on one segment."""
    edges = _edges(shape)
    pose, rms, outside = _gauss_newton(P, _starts(P, shape), *edges, config.iterations, config.tol_m,
                                       config.view_margin_m)
    n = len(r)
    inc = a[1] - a[0]
    reach = np.arctan2(shape.bounding_radius * 2, max(np.min(r[seg]) - shape.bounding_radius, 0.05))
    w = min(int(np.ceil(reach / inc)), n // 2)
    win = np.arange(seg[0] - w, seg[-1] + w + 1) % n if seg[-1] >= seg[0] else \
        np.arange(seg[0] - w, seg[-1] + n + w + 1) % n
    win = np.unique(win)
    pred = _ray_ranges(u[win], pose, edges)                          # (K, W)
    meas = r[win]
    known = ~np.isnan(meas) & ~np.isneginf(meas)
    on = np.isfinite(pred) & known[None]
    with np.errstate(invalid="ignore"):                 # inf - inf off the footprint
        hit = on & (np.abs(meas[None] - pred) <= config.tol_m)
        through = on & (meas[None] > pred + config.tol_m)
    in_seg = np.isin(win, seg)
    unexplained = in_seg[None] & ~hit & ~through
    n_hit = hit.sum(axis=1)
    score = n_hit / np.maximum(n_hit + through.sum(axis=1) + unexplained.sum(axis=1), 1)
    valid = outside & (n_hit >= config.min_points)
    score = np.where(valid, score, -1.0)
    best = int(np.lexsort((rms, -score))[0])
    return pose[best], float(score[best]), float(rms[best])


def fit_shape(ranges, beams, shape: RobotShape, config: GeomConfig = GeomConfig(), angles=FUSED_ANGLES):
    """Fit ``shape`` to the returns ``beams`` (beam indices, ascending) of one fused scan, as
    :func:`detect` fits a segment: ``(pose (3,), score, rms)`` in the scan's base frame. For
    refining another detector's hypothesis on the points it was found on."""
    r, a = _check_ranges(ranges, angles)
    seg = np.asarray(beams, np.int64)
    u = np.c_[np.cos(a), np.sin(a)]
    return _fit(seg, r, a, u, r[seg, None] * u[seg], shape, config)


# ---------------------------------------------------------------------- detect --
def _span(P: np.ndarray, limit: float) -> float:
    """Largest distance between two points, exact where it matters (<= ``limit``): the
    bounding box bounds it from both sides before the O(m²) pairwise distances."""
    side = P.max(axis=0) - P.min(axis=0)
    if side.max() > limit:
        return float(side.max())
    return float(np.max(np.hypot(*(P[:, None] - P[None]).transpose(2, 0, 1))))


def detect(ranges, config: GeomConfig = GeomConfig(), *, angles=FUSED_ANGLES, static_crop=None,
           grid: GridConfig | None = THESIS, calibration: Calibration | None = None,
           stamp: float = 0.0, observer: str = "") -> list[RelativeDetection]:
    """Robots in one fused scan by footprint fits (module docstring).

    Parameters
    ----------
    ranges : (n,) REP 117 ranges (m) of a 360° scan in the observer's base frame
        (a sample's ``fused``).
    angles : (n,) their increasing bearings (rad); :data:`FUSED_ANGLES` by default.
    static_crop : (S, S) optional static-map crop on ``grid`` (1 = mapped obstacle),
        :func:`fleetsim.detector.grids.representations.static_map_crop`; points on it do not form segments.
    grid : only detections with centres inside this grid are returned; None: all.
    calibration : covariances per class and range (:class:`fleetsim.detector.grids.extract.Calibration`);
        None: its uncalibrated default.
    stamp, observer : copied into every detection.

    Returns
    -------
    list of RelativeDetection, best confidence first.
    """
    r, a = _check_ranges(ranges, angles)
    keep = None
    if static_crop is not None:
        if grid is None:
            raise ValueError("detect: static_crop needs the grid it was cropped on")
        crop = np.asarray(static_crop)
        if crop.shape != (grid.size_px, grid.size_px):
            raise ValueError(f"detect: static_crop must have shape {(grid.size_px, grid.size_px)}, got {crop.shape}")
        occ = crop > 0
        if config.static_margin_px:
            occ = ndimage.binary_dilation(occ, np.ones((3, 3), bool), iterations=config.static_margin_px)
        with np.errstate(invalid="ignore"):
            xy = np.c_[r * np.cos(a), r * np.sin(a)]
        fin = np.all(np.isfinite(xy), axis=1)
        rc = points_to_pixels(np.where(fin[:, None], xy, 0.0), grid)
        inside = fin & np.all((rc >= 0) & (rc < grid.size_px), axis=1)
        on_map = np.zeros(len(r), bool)
        on_map[inside] = occ[rc[inside, 0], rc[inside, 1]]
        keep = ~on_map
    u = np.c_[np.cos(a), np.sin(a)]
    widest = max(s.diameter for s in config.shapes) + 2 * config.tol_m
    found = []
    for seg in segment_scan(r, a, config, keep):
        if len(seg) < config.min_points:
            continue
        P = r[seg, None] * u[seg]
        span = _span(P, widest)
        fits = []
        for shape in config.shapes:
            if span > shape.diameter + 2 * config.tol_m:
                continue
            pose, score, rms = _fit(seg, r, a, u, P, shape, config)
            if score >= config.min_score and rms <= config.max_rms_m:
                fits.append((shape.name, pose, score, rms))
        if fits:
            top = max(f[2] for f in fits)
            tied = [f for f in fits if f[2] >= top - config.tie_margin]
            found += [(name, pose, score / len(tied), rms) for name, pose, score, rms in tied]
    found.sort(key=lambda f: (-f[2], f[3]))
    kept = []
    for f in found:
        if all(f[0] != k[0] or np.hypot(*(f[1][:2] - k[1][:2])) >= config.nms_m for k in kept):
            kept.append(f)
    if grid is not None:
        rc = points_to_pixels(np.array([f[1][:2] for f in kept]).reshape(-1, 2), grid)
        inside = np.all((rc >= 0) & (rc < grid.size_px), axis=1)
        kept = [f for f, ok in zip(kept, inside) if ok]
    cal = calibration if calibration is not None else UNCALIBRATED
    return [RelativeDetection(name, pose[:2].copy(), cal.covariance(name, pose[:2]), score, stamp, observer)
            for name, pose, score, _ in kept]


class GeomDetector(Detector):
    """:func:`detect` as a :class:`~fleetsim.core.detector.Detector`: ``step(scan, pose,
    stamp)`` for each fused scan as it arrives. With ``occupancy`` (the static map, an
    :class:`~fleetsim.core.occupancy.OccupancyGrid`), the map crop at ``pose`` removes points
    on mapped geometry; without it the fit sees every point. Its hypotheses carry no heading
    (the fit's is not reported) and the covariance of ``calibration`` (geom's uncalibrated
    default without one)."""

    def __init__(self, config: GeomConfig = GeomConfig(), occupancy: OccupancyGrid | None = None,
                 grid: GridConfig = THESIS, calibration: Calibration | None = None, observer: str = ""):
        self.config, self.grid = config, grid
        self.occupancy = None if occupancy is None else require_grid(occupancy, "GeomDetector")
        self.calibration, self.observer = calibration, observer

    @property
    def info(self) -> DetectorInfo:
        """One scan at a time (any scan rate), no weights; the map only where one was given."""
        return DetectorInfo(tuple(s.name for s in self.config.shapes), needs_map=self.occupancy is not None,
                            covariance="default" if self.calibration is None else "calibrated")

    def reset(self) -> None:
        """Nothing to forget: geom has no state."""

    def step(self, scan, pose=None, stamp: float | None = None, raw_scan=None) -> list[RelativeDetection]:
        from fleetsim.detector.grids.representations import static_map_crop
        ranges = scan.ranges if isinstance(scan, Scan) else scan
        crop = None
        if self.occupancy is not None:
            if pose is None:
                raise ValueError("GeomDetector: the static-map crop needs the robot's pose")
            crop = static_map_crop(self.occupancy, pose, self.grid)
        if stamp is None:
            stamp = scan.stamp if isinstance(scan, Scan) else 0.0
        return detect(ranges, self.config, static_crop=crop, grid=self.grid, calibration=self.calibration,
                      stamp=stamp, observer=self.observer)
