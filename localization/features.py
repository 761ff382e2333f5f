"""Point landmarks from laser scans: poles and convex corners, for the EKF's map updates.

Two kinds of landmark (:data:`POLE`, :data:`CORNER`):

* **pole** — a free-standing small object, reported at its centre: a column (circle of
  radius 0.03-0.35 m), a rack post or a small box (<= ~0.2 m);
* **corner** — the vertex of a convex corner of a larger box or machine, seen as two
  straight faces meeting at 60-120 degrees.

Each scan is processed in its own sensor frame; features are moved to the robot base
frame with the scanner's :class:`~localization.Mount`. The pipeline per scan:

1. **Returns**: finite ranges only (``+inf``, ``NaN`` and ``-inf`` give no point, REP 117).
2. **Clusters**: consecutive returns stay together while their distance is below the
   adaptive breakpoint threshold of Borges & Aldon (2004),
   ``jump_min_m + r sin(dphi) / sin(lambda - dphi)``: a surface seen at an incidence
   shallower than ``lambda`` from the beam breaks apart, anything steeper holds together.
   Up to ``max_gap_beams`` beams without a return may sit inside a cluster (a dropout
   does not cut a column in two).
3. **Poles**: a cluster with >= ``pole_min_points`` returns, not at the field-of-view
   edge (nor at a 360-degree scan's seam), whose neighbouring returns on both sides are farther away (a nearer neighbour
   means the cluster may be the visible tip of a longer, occluded surface). Centre:

   * the **circle fit** when it passes a chi-square test against the configured range
     noise and its radius is in range: geometric least squares (Kasa start, Gauss-Newton)
     plus one pseudo-observation from the silhouette, ``R = |c| sin(width / 2)`` (the
     end beams lie within one increment of the tangents), which pins the radius that a
     short noisy arc leaves free;
   * else, for clusters no wider than ``pole_max_extent_m``, the **support rule**: the
     nearest face of a circle or a square lies half the visible width in front of the
     centre (a shape with 90-degree symmetry has equal support and half-width in
     perpendicular directions). In bearings, with the silhouette ``width`` and the
     front depth ``f`` along the mid bearing, ``centre = f / (1 - sin(width / 2))``
     there (exact for circles, second order in width/range for squares).

   A cluster no wider than ``pole_max_extent_m`` is taken for a circle only if the circle
   explains it better than the best outline of one or two straight faces (what a square
   post or small box shows), so posts get the support rule; small columns do well either
   way. Columns wider than that (r > ~0.18 m) must pass the circle fit. A cluster no
   wider than ``2 * circle_radius_max_m`` that is no pole may still give corners.
4. **Corners**: split-and-merge (iterative end-point fit, then merging of collinear
   neighbours) of the larger clusters into segments; two consecutive segments, each >=
   ``corner_min_segment_m`` long with >= ``corner_min_points`` returns, at 60-120 degrees,
   convex toward the sensor (the sensor outside both faces, so the vertex is nearer than
   the chord of the far ends; a room corner is concave), and with the vertex between the
   bearings of the beams next to the junction (the corner itself was seen, not
   extrapolated across a hidden part; clusters hold no range jump, so a junction is never
   an occlusion edge). Corner = intersection of the two total-least-squares lines (the
   junction return is left out of both fits).

Covariances propagate each fit's uncertainty. The point noise perpendicular to a surface
is the range noise times the cosine of the incidence; its variance is estimated from the
residuals, pooled with that prior as ``noise_prior_weight`` pseudo-residuals (so a
5-point fit cannot claim millimetres). The support rule adds the quantization of the
silhouette and front by the beam spacing, and ``box_model_std_m`` for boxes that are not
square. No covariance has an eigenvalue below ``cov_floor_m2``. A landmark seen by two
scanners gives two features with independent range noise.

The extractor cannot tell a column from a round robot, or a machine corner from a
rectangular robot's: associating features with mapped landmarks (and gating the rest) is
the EKF's job. It assumes ``range_noise_std_m`` matches the scanner: with much more noise
the circle test rejects columns.

All loops run in one numba kernel over all scans of a robot (``cache=True``), with
reused buffers. Measured on this project's 2-core machine, real fleetsim scans of 541
beams (machine room and warehouse; 5-40 features per call): median 35-42 us per call
for 2 scans and 56-67 us for 3 (25-50 us in quieter periods of that shared machine).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from statistics import NormalDist
from typing import Sequence

import numba as nb
import numpy as np

from .scan import Mount, Scan

POLE, CORNER = 0, 1

# Compiled kernels: numpy's error model (no ZeroDivisionError checks on every division;
# every division here is guarded or harmless), cached on disk. The corner path is inlined
# into the kernel (its call overhead per cluster cost ~15%); inlining everything would
# double the first-run compile time for a few percent more.
_jit = nb.njit(cache=True, error_model="numpy")
_jit_inline = nb.njit(cache=True, error_model="numpy", inline="always")


@dataclass(frozen=True)
class FeatureConfig:
    """Thresholds of the pole and corner extractor (metres, degrees). Defaults suit the
    S300 of the thesis (0.5 degree beams, 1 cm Gaussian range noise, §6.2)."""

    range_noise_std_m: float = 0.01      # range noise of the scanner (prior of every fit)
    noise_prior_weight: float = 5.0      # pseudo-residuals of that prior pooled into each fit's noise
    jump_min_m: float = 0.06             # breakpoint threshold at zero range (~6 sigma of noise)
    jump_incidence_deg: float = 10.0     # lambda: shallowest beam-to-surface angle kept in one cluster
    max_gap_beams: int = 1               # beams without a return allowed inside a cluster
    # poles
    pole_min_points: int = 3
    pole_max_extent_m: float = 0.35      # widest cluster for the support rule (posts, small boxes)
    occlusion_margin_m: float = 0.05     # neighbouring returns must be this much farther
    circle_min_points: int = 8          # fewer returns cannot tell a circle from a small box
    circle_radius_min_m: float = 0.03
    circle_radius_max_m: float = 0.35
    fit_confidence: float = 0.9999       # chi-square acceptance of circle and face residuals
    circle_max_rms_m: float = 0.03       # and an absolute cap on their RMS
    box_model_std_m: float = 0.01        # support-rule error for boxes that are not square
    # corners
    split_dist_m: float = 0.05           # split a segment where a return is farther from its chord
    corner_min_segment_m: float = 0.25
    corner_min_points: int = 5
    corner_angle_min_deg: float = 60.0
    corner_angle_max_deg: float = 120.0
    cov_floor_m2: float = 4e-6           # smallest covariance eigenvalue (2 mm std)

    def __post_init__(self):
        positive = ("range_noise_std_m", "jump_min_m", "pole_max_extent_m", "circle_radius_min_m",
                    "circle_max_rms_m", "split_dist_m", "corner_min_segment_m")
        for name in positive:
            if not getattr(self, name) > 0:
                raise ValueError(f"FeatureConfig: {name} must be > 0, got {getattr(self, name)!r}")
        for name in ("noise_prior_weight", "occlusion_margin_m", "box_model_std_m", "cov_floor_m2"):
            if not getattr(self, name) >= 0:
                raise ValueError(f"FeatureConfig: {name} must be >= 0, got {getattr(self, name)!r}")
        if not 0 < self.jump_incidence_deg < 90:
            raise ValueError("FeatureConfig: jump_incidence_deg must be in (0, 90)")
        if not 0.5 <= self.fit_confidence < 1:
            raise ValueError("FeatureConfig: fit_confidence must be in [0.5, 1)")
        if self.max_gap_beams < 0 or self.pole_min_points < 3 or self.circle_min_points < 4 \
                or self.corner_min_points < 3:
            raise ValueError("FeatureConfig: need max_gap_beams >= 0, pole_min_points >= 3, "
                             "circle_min_points >= 4, corner_min_points >= 3")
        if not self.circle_radius_min_m < self.circle_radius_max_m:
            raise ValueError("FeatureConfig: need circle_radius_min_m < circle_radius_max_m")
        if not 0 < self.corner_angle_min_deg < self.corner_angle_max_deg < 180:
            raise ValueError("FeatureConfig: need 0 < corner_angle_min_deg < corner_angle_max_deg < 180")

    @cached_property
    def _params(self) -> np.ndarray:
        """The thresholds as the flat array the kernel reads (order: ``_P_*`` below)."""
        return np.array([
            self.range_noise_std_m, self.noise_prior_weight, self.jump_min_m,
            math.radians(self.jump_incidence_deg), self.max_gap_beams, self.pole_min_points,
            self.pole_max_extent_m, self.occlusion_margin_m, self.circle_min_points,
            self.circle_radius_min_m, self.circle_radius_max_m, self.circle_max_rms_m,
            self.box_model_std_m, self.split_dist_m, self.corner_min_segment_m, self.corner_min_points,
            math.cos(math.radians(self.corner_angle_max_deg)), math.cos(math.radians(self.corner_angle_min_deg)),
            self.cov_floor_m2, NormalDist().inv_cdf(self.fit_confidence)], np.float64)


(_P_SIGMA, _P_PRIOR_W, _P_JUMP_MIN, _P_LAMBDA, _P_GAP, _P_POLE_MIN_PTS, _P_POLE_EXTENT, _P_OCCL,
 _P_CIRC_MIN_PTS, _P_R_MIN, _P_R_MAX, _P_RMS_MAX, _P_BOX_STD, _P_SPLIT, _P_SEG_LEN, _P_SEG_PTS,
 _P_COS_MIN, _P_COS_MAX, _P_FLOOR, _P_CHI2_Z) = range(20)


@dataclass(frozen=True, eq=False)
class Features:
    """Landmark measurements of one robot at one step, in its ``base_link`` frame.

    ``kind`` (m,) int8 :data:`POLE` or :data:`CORNER`; ``xy`` (m, 2) float64 position (m);
    ``cov`` (m, 2, 2) position covariance (m^2), the extraction error (noise and model
    error) to use as measurement noise; ``scan`` (m,) index of the source scan in the
    input list; ``beams`` (m, 2) first and last beam index (inclusive) of the supporting
    returns in that scan (for labels and scoring against ``ScanTruth``).
    """

    kind: np.ndarray
    xy: np.ndarray
    cov: np.ndarray
    scan: np.ndarray
    beams: np.ndarray

    def __len__(self) -> int:
        return len(self.kind)


def _empty() -> Features:
    return Features(np.zeros(0, np.int8), np.zeros((0, 2)), np.zeros((0, 2, 2)),
                    np.zeros(0, np.int64), np.zeros((0, 2), np.int64))


def extract_features(scans: Sequence[Scan], mounts: Sequence[Mount],
                     config: FeatureConfig = FeatureConfig()) -> Features:
    """Poles and convex corners of all ``scans`` of one robot, in its base frame.

    Parameters
    ----------
    scans : the robot's scans (any number, any beam counts); REP 117 ranges.
    mounts : one :class:`Mount` per scan, the scanner pose in ``base_link``.
    config : extractor thresholds.

    Returns
    -------
    Features with ``m`` rows, ordered by scan, then by beam.
    """
    if len(scans) != len(mounts):
        raise ValueError(f"extract_features: need one mount per scan, got {len(scans)} scans "
                         f"and {len(mounts)} mounts")
    if not scans:
        return _empty()
    ranges = np.concatenate([s.ranges for s in scans]) if len(scans) > 1 else \
        np.ascontiguousarray(scans[0].ranges)
    if ranges.dtype != np.float32 and ranges.dtype != np.float64:
        ranges = ranges.astype(np.float64)
    meta = np.array([v for s, m in zip(scans, mounts)
                     for v in (s.angle_min, s.angle_increment, m.x, m.y, m.yaw, len(s.ranges))],
                    np.float64).reshape(-1, 6)
    return Features(*_extract_kernel(ranges, meta, config._params, *_workspace(len(ranges), len(scans))))


_WORKSPACES: dict[tuple[int, int], tuple[np.ndarray, np.ndarray]] = {}


def _workspace(n_total: int, n_scans: int) -> tuple[np.ndarray, np.ndarray]:
    """Scratch and output buffers of the kernel for ``n_total`` beams, made once per size.

    Reusing them keeps a call free of large allocations. The kernel holds the GIL, so two
    calls never share a workspace at the same time."""
    key = (n_total, n_scans)
    ws = _WORKSPACES.get(key)
    if ws is None:
        cap = _capacity(n_total, n_scans)
        ws = _WORKSPACES[key] = (np.empty(3 * n_total + 6 * cap + 6),
                                 np.empty(3 * n_total + 4 * cap + 130, np.int64))
    return ws


def _capacity(n_total: int, n_scans: int) -> int:
    """Most features the scans can give: each needs >= 3 returns of its own (a pole's
    cluster, or a corner's face of which two corners share at most one)."""
    return n_total // 3 + 2 * n_scans + 2


# ----------------------------------------------------------------------------- kernel ----
@_jit
def _extract_kernel(ranges, meta, p, wf, wi):
    """All scans -> feature arrays in the base frame (see :func:`extract_features`).

    ``ranges``: the scans' ranges back to back; ``meta`` (S, 6): angle_min, angle_increment,
    mount x, y, yaw and beam count of each scan; ``wf``, ``wi``: float and int workspace
    (:func:`_workspace`)."""
    N = len(ranges)
    cap = N // 3 + 2 * len(meta) + 2          # _capacity
    px, py, pr = wf[:N], wf[N:2 * N], wf[2 * N:3 * N]
    o = 3 * N
    xy = wf[o:o + 2 * cap].reshape((cap, 2))
    cov = wf[o + 2 * cap:o + 6 * cap].reshape((cap, 2, 2))
    fx = wf[o + 6 * cap:o + 6 * cap + 2]
    fc = wf[o + 6 * cap + 2:o + 6 * cap + 6].reshape((2, 2))
    vidx, cl_start, work = wi[:N], wi[N:2 * N + 1], wi[2 * N + 1:3 * N + 2]
    o = 3 * N + 2
    stack = wi[o:o + 128].reshape((64, 2))
    kind = wi[o + 128:o + 128 + cap]
    scan = wi[o + 128 + cap:o + 128 + 2 * cap]
    beams = wi[o + 128 + 2 * cap:o + 128 + 4 * cap].reshape((cap, 2))
    m = 0
    start = 0
    for s in range(len(meta)):
        r = ranges[start:start + int(meta[s, 5])]
        start += len(r)
        a0, inc = meta[s, 0], meta[s, 1]
        nv = _returns(r, a0, inc, px, py, pr, vidx)
        n_cl = _clusters(px, py, pr, vidx, nv, inc, p, cl_start)
        for c in range(n_cl):
            lo, hi = cl_start[c], cl_start[c + 1] - 1
            npts = hi - lo + 1
            extent = math.hypot(px[hi] - px[lo], py[hi] - py[lo])
            is_pole = False
            # Pole candidates: up to the widest column (plus slack), free-standing.
            if npts >= p[_P_POLE_MIN_PTS] and extent <= 2.0 * p[_P_R_MAX] + 2.0 * p[_P_JUMP_MIN] \
                    and _free_standing(r, vidx[lo], vidx[hi], pr[lo], pr[hi], p):
                small = extent <= p[_P_POLE_EXTENT]
                ok = False
                if npts >= p[_P_CIRC_MIN_PTS]:
                    width = (vidx[hi] - vidx[lo] + 1) * inc
                    rss = _circle(px, py, lo, hi, width, inc, p, fx, fc)
                    # A small cluster is a circle only if no square explains it as well.
                    ok = rss >= 0.0 and (not small or rss < _polyline_rss(px, py, lo, hi))
                if not ok and small:
                    _support_centre(px, py, lo, hi, a0 + vidx[lo] * inc, a0 + vidx[hi] * inc, inc, p, fx, fc)
                    ok = True
                if ok:
                    is_pole = True
                    _emit(kind, xy, cov, scan, beams, m, POLE, fx, fc, s, vidx[lo], vidx[hi], meta[s], p)
                    m += 1
            if not is_pole and npts >= 2 * p[_P_SEG_PTS] + 1 and extent >= p[_P_SEG_LEN]:
                m = _corners(px, py, vidx, lo, hi, a0, inc, p, work, stack, fx, fc,
                             kind, xy, cov, scan, beams, m, s, meta[s])
    return kind[:m].astype(np.int8), xy[:m].copy(), cov[:m].copy(), scan[:m].copy(), beams[:m].copy()


@_jit
def _returns(r, a0, inc, px, py, pr, vidx):
    """Finite returns in the sensor frame.

    The beam directions come from four interleaved rotation recurrences (no trigonometry
    per beam, and four independent dependency chains instead of one)."""
    n = len(r)
    c0, s0 = math.cos(a0), math.sin(a0)
    c1, s1 = math.cos(a0 + inc), math.sin(a0 + inc)
    c2, s2 = math.cos(a0 + 2 * inc), math.sin(a0 + 2 * inc)
    c3, s3 = math.cos(a0 + 3 * inc), math.sin(a0 + 3 * inc)
    cs, ss = math.cos(4 * inc), math.sin(4 * inc)
    for i in range(0, n - 3, 4):               # directions first, into px, py
        px[i], py[i] = c0, s0
        px[i + 1], py[i + 1] = c1, s1
        px[i + 2], py[i + 2] = c2, s2
        px[i + 3], py[i + 3] = c3, s3
        c0, s0 = c0 * cs - s0 * ss, s0 * cs + c0 * ss
        c1, s1 = c1 * cs - s1 * ss, s1 * cs + c1 * ss
        c2, s2 = c2 * cs - s2 * ss, s2 * cs + c2 * ss
        c3, s3 = c3 * cs - s3 * ss, s3 * cs + c3 * ss
    for i in range(n - n % 4, n):
        px[i], py[i] = math.cos(a0 + i * inc), math.sin(a0 + i * inc)
    nv = 0
    for i in range(n):                         # then the returns, compacted in place
        ri = r[i]
        if np.isfinite(ri):
            px[nv] = ri * px[i]
            py[nv] = ri * py[i]
            pr[nv] = ri
            vidx[nv] = i
            nv += 1
    return nv


@_jit
def _clusters(px, py, pr, vidx, nv, inc, p, cl_start):
    """Adaptive-breakpoint segmentation; cluster c is returns ``cl_start[c] .. cl_start[c+1]-1``."""
    if nv == 0:
        return 0
    lam = p[_P_LAMBDA]
    gap_max = int(p[_P_GAP])
    # sin(dphi) / sin(lambda - dphi) for the few possible beam steps; -1: always split.
    fac = np.empty(gap_max + 2)
    for d in range(1, gap_max + 2):
        fac[d] = math.sin(d * inc) / math.sin(lam - d * inc) if d * inc < lam else -1.0
    jump = p[_P_JUMP_MIN]
    n_cl = 0
    cl_start[0] = 0
    for k in range(1, nv):
        dbeam = vidx[k] - vidx[k - 1]
        split = True
        if dbeam <= gap_max + 1 and fac[dbeam] >= 0.0:
            thr = jump + max(pr[k], pr[k - 1]) * fac[dbeam]
            dx, dy = px[k] - px[k - 1], py[k] - py[k - 1]
            split = dx * dx + dy * dy > thr * thr
        if split:
            n_cl += 1
            cl_start[n_cl] = k
    n_cl += 1
    cl_start[n_cl] = nv
    return n_cl


@_jit
def _neighbour_far(r, b, step, r_end, p):
    """Is the first return beyond beam ``b`` (direction ``step``) farther than ``r_end``?

    Looks past up to ``max_gap_beams`` beams without a return; a run of ``+inf`` (nothing
    within range) counts as far, the field-of-view edge or only ``NaN`` as unknown (no)."""
    gap_max = int(p[_P_GAP])
    saw_inf = False
    j = b + step
    for _ in range(gap_max + 1):
        if j < 0 or j >= len(r):
            return False
        rj = r[j]
        if rj == -np.inf:
            return False
        if np.isfinite(rj):
            return rj > r_end + p[_P_OCCL]
        if rj == np.inf:
            saw_inf = True
        j += step
    return saw_inf


@_jit
def _free_standing(r, b_first, b_last, r_first, r_last, p):
    return _neighbour_far(r, b_first, -1, r_first, p) and _neighbour_far(r, b_last, 1, r_last, p)


@_jit
def _noise_var(rss, dof, prior_var, p):
    """Residual variance pooled with ``noise_prior_weight`` pseudo-residuals of ``prior_var``."""
    w = p[_P_PRIOR_W]
    return (rss + w * prior_var) / max(dof + w, 1e-9)


@_jit
def _chi2_quantile(dof, z):
    """Wilson-Hilferty approximation of the chi-square quantile at normal score ``z``."""
    k = max(dof, 1.0)
    return k * (1.0 - 2.0 / (9.0 * k) + z * math.sqrt(2.0 / (9.0 * k))) ** 3


@_jit
def _circle(px, py, lo, hi, width_rad, inc, p, fx, fc):
    """Circle fit of returns lo..hi, whose silhouette spans ``width_rad`` of bearing.

    Geometric residuals |p_i - c| - R plus the silhouette row R - |c| sin(width / 2),
    weighted by their variances (see the module docstring). On acceptance writes the
    centre to ``fx`` and its covariance to ``fc`` and returns the residual sum of squares
    of the returns; -1 if rejected."""
    n = hi - lo + 1
    mx = 0.0
    my = 0.0
    for i in range(lo, hi + 1):
        mx += px[i]
        my += py[i]
    mx /= n
    my /= n
    suu = suv = svv = suuu = svvv = suvv = svuu = 0.0
    for i in range(lo, hi + 1):
        u, v = px[i] - mx, py[i] - my
        suu += u * u
        suv += u * v
        svv += v * v
        suuu += u * u * u
        svvv += v * v * v
        suvv += u * v * v
        svuu += v * u * u
    det = suu * svv - suv * suv
    if det <= 1e-12 * (suu + svv) ** 2:
        return -1.0                        # collinear: no circle
    bu = 0.5 * (suuu + suvv)
    bv = 0.5 * (svvv + svuu)
    uc = (svv * bu - suv * bv) / det
    vc = (suu * bv - suv * bu) / det
    cx, cy = mx + uc, my + vc
    rad = math.sqrt(uc * uc + vc * vc + (suu + svv) / n)
    if not (0.5 * p[_P_R_MIN] <= rad <= 2.0 * p[_P_R_MAX]) or cx * mx + cy * my <= mx * mx + my * my:
        return -1.0                         # no plausible column (or its centre not behind the arc)
    sigma2 = p[_P_SIGMA] ** 2
    var_p = sigma2 * (2.0 / 3.0)            # mean cos^2 of the incidence over a visible half circle
    sh, ch = math.sin(0.5 * width_rad), math.cos(0.5 * width_rad)
    # a.. is the information matrix in units of the point variance; the silhouette row
    # enters with weight k = var_p / var_w.
    a11 = a12 = a13 = a22 = a23 = a33 = 0.0
    w1 = w2 = 0.0
    k = 0.0
    for _ in range(8):
        a11 = a12 = a13 = a22 = a23 = a33 = 0.0
        g1 = g2 = g3 = 0.0
        for i in range(lo, hi + 1):
            dx, dy = px[i] - cx, py[i] - cy
            d = math.sqrt(dx * dx + dy * dy)
            if d < 1e-12:
                return -1.0
            j1, j2 = -dx / d, -dy / d       # d(residual)/d(cx, cy); d/dR = -1
            res = d - rad
            a11 += j1 * j1
            a12 += j1 * j2
            a13 -= j1
            a22 += j2 * j2
            a23 -= j2
            a33 += 1.0
            g1 += j1 * res
            g2 += j2 * res
            g3 -= res
        dc = math.hypot(cx, cy)
        var_w = (0.5 * dc * ch) ** 2 * inc * inc / 6.0   # each tangent uniform within one increment
        k = var_p / var_w
        w1, w2 = -cx / dc * sh, -cy / dc * sh            # silhouette row (w1, w2, 1)
        rw = rad - dc * sh
        a11 += k * w1 * w1
        a12 += k * w1 * w2
        a13 += k * w1
        a22 += k * w2 * w2
        a23 += k * w2
        a33 += k
        ok, d1, d2, d3 = _solve3(a11, a12, a13, a22, a23, a33,
                                 -(g1 + k * w1 * rw), -(g2 + k * w2 * rw), -(g3 + k * rw))
        if not ok:
            return -1.0
        cx += d1
        cy += d2
        rad += d3
        if abs(d1) + abs(d2) + abs(d3) < 1e-6:
            break
    if not (p[_P_R_MIN] <= rad <= p[_P_R_MAX]):
        return -1.0
    rss = 0.0
    r_pts = 0.0
    cos2 = 0.0
    for i in range(lo, hi + 1):
        dx, dy = px[i] - cx, py[i] - cy
        d = math.hypot(dx, dy)
        rp = math.hypot(px[i], py[i])
        rss += (d - rad) ** 2
        r_pts += rp
        cos2 += ((dx * px[i] + dy * py[i]) / (d * rp)) ** 2
    dc = math.hypot(cx, cy)
    if dc <= r_pts / n:                     # the arc must bulge toward the sensor
        return -1.0
    prior = sigma2 * max(cos2 / n, 0.05)
    if math.sqrt(rss / n) > p[_P_RMS_MAX] or rss / prior > _chi2_quantile(n - 2.0, p[_P_CHI2_Z]):
        return -1.0                        # residuals too large for a circle: a box
    var_pt = _noise_var(rss, n - 3.0, prior, p)
    dk = var_pt / var_w - k                 # re-weight the silhouette row to the pooled noise
    a11 += dk * w1 * w1
    a12 += dk * w1 * w2
    a13 += dk * w1
    a22 += dk * w2 * w2
    a23 += dk * w2
    a33 += dk
    # Centre block of the inverse: Schur complement of the radius row.
    b11 = a11 - a13 * a13 / a33
    b12 = a12 - a13 * a23 / a33
    b22 = a22 - a23 * a23 / a33
    det = b11 * b22 - b12 * b12
    if det <= 0.0:
        return -1.0
    fx[0], fx[1] = cx, cy
    fc[0, 0] = var_pt * b22 / det
    fc[0, 1] = fc[1, 0] = -var_pt * b12 / det
    fc[1, 1] = var_pt * b11 / det
    return rss


@_jit
def _solve3(a11, a12, a13, a22, a23, a33, b1, b2, b3):
    """Symmetric 3x3 solve by Cramer's rule."""
    c11 = a22 * a33 - a23 * a23
    c12 = a13 * a23 - a12 * a33
    c13 = a12 * a23 - a13 * a22
    det = a11 * c11 + a12 * c12 + a13 * c13
    if abs(det) < 1e-300:
        return False, 0.0, 0.0, 0.0
    c22 = a11 * a33 - a13 * a13
    c23 = a12 * a13 - a11 * a23
    c33 = a11 * a22 - a12 * a12
    return (True, (c11 * b1 + c12 * b2 + c13 * b3) / det, (c12 * b1 + c22 * b2 + c23 * b3) / det,
            (c13 * b1 + c23 * b2 + c33 * b3) / det)


@_jit
def _line_rss(n, sx, sy, sxx, sxy, syy):
    """Residual sum of squares of the total-least-squares line through n points, from sums."""
    cxx = sxx - sx * sx / n
    cyy = syy - sy * sy / n
    cxy = sxy - sx * sy / n
    return max(0.5 * (cxx + cyy) - math.sqrt(0.25 * (cxx - cyy) ** 2 + cxy * cxy), 0.0)


@_jit
def _polyline_rss(px, py, lo, hi):
    """Smallest residual sum of squares of returns lo..hi as one straight face or two
    faces meeting at a return (the outline a square post or small box shows)."""
    n = hi - lo + 1
    acc = np.zeros((n + 1, 5))                # prefix sums of x, y, xx, xy, yy
    for i in range(n):
        x, y = px[lo + i], py[lo + i]
        acc[i + 1, 0] = acc[i, 0] + x
        acc[i + 1, 1] = acc[i, 1] + y
        acc[i + 1, 2] = acc[i, 2] + x * x
        acc[i + 1, 3] = acc[i, 3] + x * y
        acc[i + 1, 4] = acc[i, 4] + y * y
    best = _line_rss(n, acc[n, 0], acc[n, 1], acc[n, 2], acc[n, 3], acc[n, 4])
    for k in range(2, n - 2):                 # faces 0..k and k..n-1, each >= 3 returns
        a = _line_rss(k + 1, acc[k + 1, 0], acc[k + 1, 1], acc[k + 1, 2], acc[k + 1, 3], acc[k + 1, 4])
        b = _line_rss(n - k, acc[n, 0] - acc[k, 0], acc[n, 1] - acc[k, 1], acc[n, 2] - acc[k, 2],
                      acc[n, 3] - acc[k, 3], acc[n, 4] - acc[k, 4])
        best = min(best, a + b)
    return best


@_jit
def _support_centre(px, py, lo, hi, th_first, th_last, inc, p, fx, fc):
    """Centre of a post or small box from its silhouette (bearings of the end beams
    ``th_first``, ``th_last``) and its front depth: see the module docstring."""
    half = 0.5 * (th_last - th_first + inc)   # the tangents lie within one increment outside
    th = 0.5 * (th_first + th_last)
    ux, uy = math.cos(th), math.sin(th)
    n = hi - lo + 1
    dmin = np.inf
    for i in range(lo, hi + 1):
        dmin = min(dmin, px[i] * ux + py[i] * uy)
    sigma = p[_P_SIGMA]
    front = 0.0
    n_front = 0
    for i in range(lo, hi + 1):               # the returns on the front face
        dep = px[i] * ux + py[i] * uy
        if dep <= dmin + 2.0 * sigma:
            front += dep
            n_front += 1
    front /= n_front
    sh = math.sin(half)
    depth = front / (1.0 - sh)
    fx[0] = depth * ux
    fx[1] = depth * uy
    spacing = front * inc                     # beam spacing at the object
    q = spacing * spacing / 12.0              # variance of a position uniform within one spacing
    box = p[_P_BOX_STD] ** 2
    var_u = sigma * sigma / n_front + 0.5 * q + q + box   # front noise, half width, front between beams
    var_v = 0.5 * q + 0.25 * box                           # mid bearing: two ends, each within a spacing
    vx, vy = -uy, ux
    fc[0, 0] = var_u * ux * ux + var_v * vx * vx
    fc[0, 1] = fc[1, 0] = var_u * ux * uy + var_v * vx * vy
    fc[1, 1] = var_u * uy * uy + var_v * vy * vy


@_jit_inline
def _split(px, py, lo, hi, thr, min_len, min_pts, work, stack):
    """Iterative end-point fit, then merge: breakpoints (indices into returns) in ``work``,
    ascending, first = lo, last = hi; returns their count. ``stack`` (64, 2) is scratch.

    A segment too short (chord < ``min_len``) or too sparse (< ``min_pts`` returns) to
    hold a face is not split further: its pieces could not be faces either, and its end
    points, shared with its neighbours, stay the same."""
    # Depth first with the left half on top, so final segments come out left to right.
    work[0] = lo
    nb_ = 1
    stack[0, 0], stack[0, 1] = lo, hi
    top = 1
    min_len2 = min_len * min_len
    while top > 0:
        top -= 1
        a, b = stack[top, 0], stack[top, 1]
        ex, ey = px[b] - px[a], py[b] - py[a]
        if b - a < min_pts or ex * ex + ey * ey < min_len2 or top + 2 > len(stack):
            work[nb_] = b
            nb_ += 1
            continue
        k, dmax = _farthest(px, py, a, b)
        if dmax > thr:
            stack[top, 0], stack[top, 1] = k, b
            stack[top + 1, 0], stack[top + 1, 1] = a, k
            top += 2
        else:
            work[nb_] = b
            nb_ += 1
    # Merge: drop a breakpoint whose two segments together stay within the threshold
    # (tested only where the chords are within ~30 degrees of collinear).
    i = 1
    while i < nb_ - 1:
        a, j, b = work[i - 1], work[i], work[i + 1]
        ux, uy = px[j] - px[a], py[j] - py[a]
        vx, vy = px[b] - px[j], py[b] - py[j]
        dot = ux * vx + uy * vy
        merge = False
        if dot > 0.0 and dot * dot > 0.75 * (ux * ux + uy * uy) * (vx * vx + vy * vy):
            k, dmax = _farthest(px, py, a, b)
            merge = dmax <= thr
        if merge:
            for j in range(i, nb_ - 1):
                work[j] = work[j + 1]
            nb_ -= 1
        else:
            i += 1
    return nb_


@_jit_inline
def _farthest(px, py, a, b):
    """Return strictly between a and b farthest from the chord a-b, and its distance."""
    ex, ey = px[b] - px[a], py[b] - py[a]
    L = math.hypot(ex, ey)
    if L < 1e-12:
        ex, ey, L = 1.0, 0.0, 1.0
    best, kbest = -1.0, a
    for k in range(a + 1, b):
        d = abs((px[k] - px[a]) * ey - (py[k] - py[a]) * ex)
        if d > best:
            best, kbest = d, k
    return kbest, best / L


@_jit_inline
def _tls(px, py, a, b):
    """Total-least-squares line of returns a..b: (centroid x, y, direction x, y, residual
    sum of squares, sum of squared along-line offsets, length, count, squared cosine of
    the incidence at the centroid)."""
    n = b - a + 1
    ox, oy = px[a], py[a]                     # sums about the first return, for precision
    sx = sy = sxx = sxy = syy = 0.0
    for i in range(a, b + 1):
        u, v = px[i] - ox, py[i] - oy
        sx += u
        sy += v
        sxx += u * u
        sxy += u * v
        syy += v * v
    mu, mv = sx / n, sy / n
    cxx = sxx - sx * mu
    cxy = sxy - sx * mv
    cyy = syy - sy * mv
    th = 0.5 * math.atan2(2.0 * cxy, cxx - cyy)
    dx, dy = math.cos(th), math.sin(th)
    half = 0.5 * (cxx + cyy)
    root = math.sqrt(0.25 * (cxx - cyy) ** 2 + cxy * cxy)
    mx, my = ox + mu, oy + mv
    length = abs((px[b] - px[a]) * dx + (py[b] - py[a]) * dy)
    cos2 = (mx * dy - my * dx) ** 2 / (mx * mx + my * my)
    return mx, my, dx, dy, max(half - root, 0.0), half + root, length, n, cos2


@_jit_inline
def _corners(px, py, vidx, lo, hi, a0, inc, p, work, stack, fx, fc, kind, xy, cov, scan, beams,
             m, s, mount):
    """Convex corners of cluster lo..hi, appended to the outputs; returns the new count."""
    nbk = _split(px, py, lo, hi, p[_P_SPLIT], 0.8 * p[_P_SEG_LEN], p[_P_SEG_PTS], work, stack)
    for i in range(1, nbk - 1):
        a, j, b = work[i - 1], work[i], work[i + 1]
        if j - a < p[_P_SEG_PTS] or b - j < p[_P_SEG_PTS]:
            continue                         # each side: >= min points without the junction
        # Cheap screen on the chords before any fit: long enough, convex, roughly square.
        ux, uy = px[a] - px[j], py[a] - py[j]
        vx, vy = px[b] - px[j], py[b] - py[j]
        lu, lv = math.hypot(ux, uy), math.hypot(vx, vy)
        if lu < 0.8 * p[_P_SEG_LEN] or lv < 0.8 * p[_P_SEG_LEN]:
            continue
        cosc = (ux * vx + uy * vy) / (lu * lv)
        if not (p[_P_COS_MIN] - 0.3 <= cosc <= p[_P_COS_MAX] + 0.3):
            continue
        # A junction beyond the chord of the far ends (seen from the sensor) is concave.
        ex, ey = px[b] - px[a], py[b] - py[a]
        if (ex * (py[j] - py[a]) - ey * (px[j] - px[a])) * (ex * -py[a] - ey * -px[a]) < 0.0:
            continue
        c1x, c1y, d1x, d1y, rss1, stt1, len1, n1, cos1 = _tls(px, py, a, j - 1)
        c2x, c2y, d2x, d2y, rss2, stt2, len2, n2, cos2 = _tls(px, py, j + 1, b)
        if len1 < p[_P_SEG_LEN] or len2 < p[_P_SEG_LEN]:
            continue
        # Both faces straight within the noise (an arc split in two is no corner).
        sigma2 = p[_P_SIGMA] ** 2
        prior1 = sigma2 * max(cos1, 0.05)
        prior2 = sigma2 * max(cos2, 0.05)
        if rss1 > prior1 * _chi2_quantile(n1 - 2.0, p[_P_CHI2_Z]) or \
                rss2 > prior2 * _chi2_quantile(n2 - 2.0, p[_P_CHI2_Z]):
            continue
        n1x, n1y, n2x, n2y = -d1y, d1x, -d2y, d2x
        det = n1x * n2y - n1y * n2x
        if abs(det) < 1e-9:
            continue
        r1 = n1x * c1x + n1y * c1y
        r2 = n2x * c2x + n2y * c2y
        vx = (r1 * n2y - r2 * n1y) / det
        vy = (n1x * r2 - n2x * r1) / det
        # Directions from the vertex toward the far ends; their angle is the corner's.
        if d1x * (px[a] - vx) + d1y * (py[a] - vy) < 0:
            d1x, d1y = -d1x, -d1y
        if d2x * (px[b] - vx) + d2y * (py[b] - vy) < 0:
            d2x, d2y = -d2x, -d2y
        cosang = d1x * d2x + d1y * d2y
        if not (p[_P_COS_MIN] <= cosang <= p[_P_COS_MAX]):
            continue
        # Convex toward the sensor: the sensor lies in the wedge opposite the faces,
        # O - V = alpha d1 + beta d2 with alpha, beta < 0 (inside the faces' wedge, both
        # > 0, is a concave corner such as a room's; then the vertex is beyond the chord).
        dd = d1x * d2y - d1y * d2x
        alpha = (-vx * d2y + vy * d2x) / dd
        beta = (d1x * -vy + d1y * vx) / dd
        if not (alpha < 0.0 and beta < 0.0):
            continue
        # The vertex must lie between the beams next to the junction (it was seen).
        th_v = math.atan2(vy, vx)
        th_j = a0 + vidx[j] * inc
        dth = (th_v - th_j + math.pi) % (2.0 * math.pi) - math.pi
        if not ((vidx[j - 1] - vidx[j] - 0.5) * inc <= dth <= (vidx[j + 1] - vidx[j] + 0.5) * inc):
            continue
        # Intersection covariance: N dx = [delta1 + theta1 t1, delta2 + theta2 t2].
        t1 = d1x * (vx - c1x) + d1y * (vy - c1y)
        t2 = d2x * (vx - c2x) + d2y * (vy - c2y)
        # Perpendicular noise: range noise times the cosine of the incidence.
        w1 = _noise_var(rss1, n1 - 2.0, prior1, p) * (1.0 / n1 + t1 * t1 / max(stt1, 1e-12))
        w2 = _noise_var(rss2, n2 - 2.0, prior2, p) * (1.0 / n2 + t2 * t2 / max(stt2, 1e-12))
        # inv(N) = [[n2y, -n1y], [-n2x, n1x]] / det, with N = [[n1x, n1y], [n2x, n2y]].
        i11, i12, i21, i22 = n2y / det, -n1y / det, -n2x / det, n1x / det
        fx[0], fx[1] = vx, vy
        fc[0, 0] = i11 * i11 * w1 + i12 * i12 * w2
        fc[0, 1] = fc[1, 0] = i11 * i21 * w1 + i12 * i22 * w2
        fc[1, 1] = i21 * i21 * w1 + i22 * i22 * w2
        _emit(kind, xy, cov, scan, beams, m, CORNER, fx, fc, s, vidx[a], vidx[b], mount, p)
        m += 1
    return m


@_jit_inline
def _emit(kind, xy, cov, scan, beams, m, k, fx, fc, s, b0, b1, mount, p):
    """Write feature m, moved from the sensor frame to base_link by ``mount`` (x, y, yaw)."""
    c, sn = math.cos(mount[4]), math.sin(mount[4])
    kind[m] = k
    xy[m, 0] = mount[2] + c * fx[0] - sn * fx[1]
    xy[m, 1] = mount[3] + sn * fx[0] + c * fx[1]
    a, b, d = _floored(fc[0, 0], fc[0, 1], fc[1, 1], p[_P_FLOOR])
    # R C R^T for the rotation R = [[c, -s], [s, c]].
    cov[m, 0, 0] = c * c * a - 2 * c * sn * b + sn * sn * d
    cov[m, 0, 1] = cov[m, 1, 0] = c * sn * (a - d) + (c * c - sn * sn) * b
    cov[m, 1, 1] = sn * sn * a + 2 * c * sn * b + c * c * d
    scan[m] = s
    beams[m, 0] = b0
    beams[m, 1] = b1


@_jit
def _floored(a, b, d, floor):
    """The symmetric 2x2 matrix [[a, b], [b, d]] with its eigenvalues raised to >= ``floor``."""
    half, diff = 0.5 * (a + d), 0.5 * (a - d)
    root = math.sqrt(diff * diff + b * b)
    lo, hi = half - root, half + root
    if hi <= floor:
        return floor, 0.0, floor
    if lo >= floor:
        return a, b, d
    # Raise the small eigenvalue along its eigenvector v: C + (floor - lo) v v^T.
    if abs(b) > 1e-30:
        vx, vy = b, lo - a
    elif a <= d:
        vx, vy = 1.0, 0.0
    else:
        vx, vy = 0.0, 1.0
    k = (floor - lo) / (vx * vx + vy * vy)
    return a + k * vx * vx, b + k * vx * vy, d + k * vy * vy
