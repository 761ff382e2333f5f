"""Point landmarks from laser scans: poles and convex corners, for the EKF's map updates.

Two kinds of landmark (:data:`POLE`, :data:`CORNER`):

* **pole** — a free-standing small object, reported at its centre: a column (circle of
  radius 0.03-0.35 m), a rack post or a small box (<= ~0.2 m);
* **corner** — the vertex of a convex corner of a larger box or machine, seen as two
  straight faces meeting at 60-120 degrees.

Each scan is processed in its own sensor frame; features are moved to the robot base
frame with the scanner's :class:`~fleetsim.core.scan.Mount`. The pipeline per scan:

1. **Returns**: finite ranges only (``+inf``, ``NaN`` and ``-inf`` give no point, REP 117).
2. **Clusters**: consecutive returns stay together while their distance is below the
   adaptive breakpoint threshold of Borges & Aldon (2004),
   ``jump_min_m + r sin(dphi) / sin(lambda - dphi)``: a surface seen at an incidence
   shallower than ``lambda`` from the beam breaks apart, anything steeper holds together.
   Up to ``max_gap_beams`` beams without a return may sit inside a cluster (a dropout
   does not cut a column in two).
3. **Poles**: a cluster with >= ``pole_min_points`` returns, not at the field-of-view
   edge (nor at a 360-degree scan's seam), whose neighbouring returns on both sides are farther away (a nearer neighbour
   means the cluster may be the visible tip of a longer, occluded surface). Centre: the
   **circle fit** when it passes a chi-square test against the configured range
   noise and its radius is in range, else, for clusters no wider than
   ``pole_max_extent_m``, the **support rule** (both in :mod:`fleetsim.localization.landmark_fits`).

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

Covariances propagate each fit's uncertainty (see :mod:`fleetsim.localization.landmark_fits`); no covariance
has an eigenvalue below ``cov_floor_m2``. A landmark seen by two scanners gives two
features with independent range noise.

The extractor cannot tell a column from a round robot, or a machine corner from a
rectangular robot's: associating features with mapped landmarks (and gating the rest) is
the EKF's job. It assumes ``range_noise_std_m`` matches the scanner: with much more noise
the circle test rejects columns.

This module holds the public API and the driver kernel (returns, clusters, pole and
corner decisions); the geometric fits it calls are in :mod:`fleetsim.localization.landmark_fits`.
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

import numpy as np

from fleetsim.localization.landmark_fits import (_jit, _jit_inline, _P_CHI2_Z, _P_CIRC_MIN_PTS, _P_COS_MAX, _P_COS_MIN,
                    _P_GAP, _P_JUMP_MIN, _P_LAMBDA, _P_OCCL, _P_POLE_EXTENT, _P_POLE_MIN_PTS,
                    _P_R_MAX, _P_SEG_LEN, _P_SEG_PTS, _P_SIGMA, _P_SPLIT, _chi2_quantile,
                    _circle, _emit, _noise_var, _polyline_rss, _split, _support_centre, _tls)
from fleetsim.core.scan import Mount, Scan

POLE, CORNER = 0, 1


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
        """The thresholds as the flat array the kernel reads (order: ``fits._P_*``)."""
        return np.array([
            self.range_noise_std_m, self.noise_prior_weight, self.jump_min_m,
            math.radians(self.jump_incidence_deg), self.max_gap_beams, self.pole_min_points,
            self.pole_max_extent_m, self.occlusion_margin_m, self.circle_min_points,
            self.circle_radius_min_m, self.circle_radius_max_m, self.circle_max_rms_m,
            self.box_model_std_m, self.split_dist_m, self.corner_min_segment_m, self.corner_min_points,
            math.cos(math.radians(self.corner_angle_max_deg)), math.cos(math.radians(self.corner_angle_min_deg)),
            self.cov_floor_m2, NormalDist().inv_cdf(self.fit_confidence)], np.float64)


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

    def select(self, keep: np.ndarray) -> "Features":
        """The features where ``keep`` (m,) bool is True, in order."""
        return Features(self.kind[keep], self.xy[keep], self.cov[keep], self.scan[keep], self.beams[keep])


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
