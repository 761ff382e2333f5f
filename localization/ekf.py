"""Per-robot pose EKF on filterpy: odometry prediction, range-bearing landmark updates.

State ``x = (x, y, yaw)`` in ``map``. Prediction composes the odometry increment ``u``
(robot frame) onto the pose — ``predict_x`` is overridden because the motion model is
nonlinear; ``F`` is set to its Jacobian first, and ``Q = G Σ_u G^T`` maps the alpha
model's increment covariance (``fleetsim.localization.motion``) through ``G = ∂f/∂u``.

Measurements: features extracted from the robot's own scans (``fleetsim.localization.scan_landmarks``),
as range and bearing from the robot base to a map landmark of the same kind. Each feature
is associated with the landmark of smallest Mahalanobis distance inside the χ² gate; a
feature whose runner-up also passes the gate too closely is ambiguous and dropped. All
accepted pairs form one stacked update with an angle-wrapping residual (filterpy's
``update`` uses the Joseph form).

Backends (``EKFConfig.backend``): ``"filterpy"`` runs filterpy's ``ExtendedKalmanFilter``
``predict`` / ``update``; ``"compiled"`` (default) does the same arithmetic — the same
products in the same order, the same LAPACK inverse family — in one numba call each, which
cut the EKF's share of a 5-robot warehouse step from ~39% to ~27% (filterpy's Python
around 3x3 matrices cost ~100 us per robot and scan). The two agree to ~1e-15 m
(``tests/test_ekf.py::test_the_compiled_backend_equals_filterpys_filter``); filterpy's
object stays the state holder (``PoseEKF.kf.x``, ``.P``) either way. The filter never sees scan truth or landmark ids of
the scene; wrong associations can happen and are reported for scoring.

A robot that stands still sees the same features with the same fit errors scan after scan;
fusing them as independent measurements shrank a standing robot's covariance ~30x below
its real error within a minute (corridor scenario: 1.2 mm error, 0.1 mm std). As AMCL
does (``update_min_d`` / ``update_min_a``), the filter skips map updates until its
odometry has moved ``update_min_d_m`` or turned ``update_min_a_rad`` since the last one
(the first update always runs); a robot moving at >= 0.25 m/s at 12.5 Hz updates every scan.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numba as nb
import numpy as np
from filterpy.kalman import ExtendedKalmanFilter
from llvmlite import ir
from numba.core import types
from numba.extending import intrinsic
from scipy.stats import chi2

from fleetsim.localization.scan_landmarks import Features
from fleetsim.localization.motion import OdometryNoise, wrap_angle


BACKENDS = ("compiled", "filterpy")


@dataclass(frozen=True)
class EKFConfig:
    initial_std: tuple[float, float, float] = (0.05, 0.05, 0.02)   # m, m, rad at reset
    gate_prob: float = 0.99            # χ² gate of an association (2 dof)
    ambiguity_margin: float = 4.0      # runner-up must be this much farther (in d²) to be unambiguous
    max_range_m: float = 12.0          # features farther than this are not used
    max_features: int = 16             # at most this many (the closest) per update
    extra_odometry_std: tuple[float, float, float] = (0.0, 0.0, 0.0)  # added per step, robot frame (m, m, rad)
    update_min_d_m: float = 0.02       # no map update before the odometry moved this far since the last,
    update_min_a_rad: float = 0.02     # ... or turned this far (module docstring); 0 updates every scan
    backend: str = "compiled"          # "compiled": predict / update in one numba call each; "filterpy": its
                                       # ExtendedKalmanFilter (the reference; equal to ~1e-15, tests)

    def __post_init__(self):
        if self.backend not in BACKENDS:
            raise ValueError(f"EKFConfig.backend must be one of {', '.join(BACKENDS)}, got {self.backend!r}")

    @property
    def gate(self) -> float:
        return float(chi2.ppf(self.gate_prob, 2))


@dataclass
class UpdateReport:
    """What one update used: feature index -> landmark index pairs and the NIS."""

    n_features: int = 0
    pairs: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.int64))
    rejected_gate: int = 0
    rejected_ambiguous: int = 0
    standing: bool = False             # skipped: the robot has not moved since the last update
    nis: float = float("nan")          # normalised innovation squared of the stacked update
    dof: int = 0


def check_covariance(name: str, m: np.ndarray) -> np.ndarray:
    """``m`` as a finite, symmetric, positive-definite float array, or ValueError."""
    m = np.asarray(m, dtype=float)
    if m.ndim != 2 or m.shape[0] != m.shape[1] or not np.all(np.isfinite(m)):
        raise ValueError(f"{name}: must be a finite square matrix, got {m!r}")
    if not np.allclose(m, m.T, atol=1e-12):
        raise ValueError(f"{name}: must be symmetric")
    try:
        np.linalg.cholesky(m)
    except np.linalg.LinAlgError:
        raise ValueError(f"{name}: must be positive definite, eigenvalues {np.linalg.eigvalsh(m)}") from None
    return m


class PoseEKF:
    """EKF over one robot's pose (see the module docstring).

    Parameters
    ----------
    pose : initial estimate (x, y, yaw) in ``map``.
    odometry_noise : the alpha model the filter assumes for its odometry.
    landmarks : the map's landmarks: an object with ``kind (L,)`` and ``xy (L, 2)``
        (e.g. :class:`fleetsim.worlds.map_landmarks.MapLandmarks`). With none, the filter dead-reckons
        (prediction only) and warns once.
    P0 : initial covariance (3, 3); default from ``config.initial_std``.
    """

    def __init__(self, pose, odometry_noise: OdometryNoise, landmarks=None,
                 config: EKFConfig = EKFConfig(), P0=None, name: str = "robot"):
        self.name = name
        self.config = config
        self.noise = odometry_noise
        self.kf = ExtendedKalmanFilter(dim_x=3, dim_z=2)
        self.kf.x = np.array(pose, dtype=float).reshape(3)
        if not np.all(np.isfinite(self.kf.x)):
            raise ValueError(f"{name}: initial pose must be finite, got {self.kf.x.tolist()}")
        self.kf.P = check_covariance(f"{name}: P0", np.diag(np.square(config.initial_std)) if P0 is None else P0)
        self._extra_q = np.diag(np.square(config.extra_odometry_std))
        self._compiled = config.backend == "compiled"
        n = odometry_noise
        self._alphas = np.array([n.alpha1, n.alpha2, n.alpha3, n.alpha4], np.float64)
        self.lm_kind = np.ascontiguousarray(np.zeros(0) if landmarks is None else landmarks.kind, np.int8)
        self.lm_xy = np.ascontiguousarray(np.zeros((0, 2)) if landmarks is None else landmarks.xy, np.float64)
        self._gate = config.gate
        self._lm_grid = _landmark_grid(self.lm_xy)
        self._moved = np.array([np.inf, np.inf])     # distance, turn since the last map update
        self.dead_reckoning = len(self.lm_kind) == 0
        if self.dead_reckoning:
            warnings.warn(f"{name}: the map has no landmarks; the EKF dead-reckons on odometry alone",
                          RuntimeWarning, stacklevel=2)

    @property
    def backend(self) -> str:
        """``"compiled"`` or ``"filterpy"`` (``EKFConfig.backend``); may be switched between
        steps (env-speed times both in one run)."""
        return "compiled" if self._compiled else "filterpy"

    @backend.setter
    def backend(self, name: str) -> None:
        if name not in BACKENDS:
            raise ValueError(f"{self.name}: backend must be one of {', '.join(BACKENDS)}, got {name!r}")
        self._compiled = name == "compiled"

    @property
    def x(self) -> np.ndarray:
        return self.kf.x

    @property
    def P(self) -> np.ndarray:
        return self.kf.P

    # ------------------------------------------------------------------ predict --
    def predict(self, u, extra_var=None) -> None:
        """Propagate by the odometry increment ``u = (dx, dy, dyaw)`` in the robot frame;
        ``extra_var`` (3,): variances added to this increment's noise (robot frame), e.g.
        the chance of wheel slip at this step's acceleration and turn rate."""
        u = np.asarray(u, dtype=float)
        if u.shape != (3,) or not np.isfinite(u).all():
            raise ValueError(f"{self.name}: odometry increment must be 3 finite numbers, got {u!r}")
        extra_q = self._extra_q if extra_var is None else self._extra_q + np.diag(extra_var)
        if self._compiled:
            self.kf.x, self.kf.P = _predict(self.kf.x, self.kf.P, u, self._alphas, extra_q, self._moved)
            return
        self.kf.F, self.kf.Q = _motion_jacobian_and_noise(self.kf.x[2], u, self.noise.variances(u), extra_q)
        self._u = u
        self.kf.predict_x = self._predict_x
        self.kf.predict()
        self.kf.x[2] = float(wrap_angle(self.kf.x[2]))
        self._moved += (np.hypot(u[0], u[1]), abs(u[2]))

    def _predict_x(self, _u=0):
        self.kf.x = _compose(self.kf.x, self._u)

    # ------------------------------------------------------------------- update --
    def update(self, features: Features) -> UpdateReport:
        """Associate ``features`` (robot base frame) with landmarks and fuse the matches."""
        report = UpdateReport(n_features=len(features.kind))
        if self.dead_reckoning or report.n_features == 0:
            return report
        cfg = self.config
        if self._moved[0] < cfg.update_min_d_m and self._moved[1] < cfg.update_min_a_rad:
            report.standing = True
            return report
        pairs, gated, ambiguous, z, R, lm = _match(
            self.kf.x, self.kf.P, features.xy, features.cov, features.kind, self.lm_xy, self.lm_kind,
            *self._lm_grid, self._gate, float(cfg.ambiguity_margin), float(cfg.max_range_m), int(cfg.max_features))
        report.rejected_gate, report.rejected_ambiguous = gated, ambiguous
        if len(pairs) == 0:
            return report
        if self._compiled:
            self.kf.x, self.kf.P, y, SI = _update(self.kf.x, self.kf.P, z, R, lm)
            nis = y @ SI @ y                # in numpy, as below: equal bits
        else:
            self.kf.update(z, _stacked_jacobian, _stacked_hx, R=R, args=(lm,), hx_args=(lm,), residual=_residual)
            self.kf.x[2] = float(wrap_angle(self.kf.x[2]))
            self.kf.P = 0.5 * (self.kf.P + self.kf.P.T)
            nis = self.kf.y @ self.kf.SI @ self.kf.y      # filterpy keeps S^-1 of this update
        self._moved[:] = 0.0
        report.pairs = pairs
        report.nis = float(nis)
        report.dof = len(z)
        return report



_OK, _GATED, _AMBIGUOUS = 0, 1, 2
LANDMARK_CELL_M = 2.0       # cell of the landmark grid that finds association candidates
_BRUTE_FORCE_CELLS = 64     # a search window of more cells tests every landmark instead


def _landmark_grid(lm_xy: np.ndarray):
    """Landmark indices bucketed in a uniform grid: (origin (2,), cell size, nx, ny, CSR
    offsets (nx*ny + 1,), indices ascending within each cell)."""
    lo = lm_xy.min(axis=0) if len(lm_xy) else np.zeros(2)
    n = np.floor((lm_xy.max(axis=0) - lo) / LANDMARK_CELL_M).astype(np.int64) + 1 if len(lm_xy) \
        else np.ones(2, np.int64)
    ij = np.floor((lm_xy - lo) / LANDMARK_CELL_M).astype(np.int64)
    cells = np.minimum(ij[:, 1], n[1] - 1) * n[0] + np.minimum(ij[:, 0], n[0] - 1)
    order = np.argsort(cells, kind="stable")
    start = np.searchsorted(cells[order], np.arange(n[0] * n[1] + 1)).astype(np.int64)
    return np.ascontiguousarray(lo, np.float64), LANDMARK_CELL_M, int(n[0]), int(n[1]), start, order.astype(np.int64)


@nb.njit(cache=True)
def _candidates(gx, gy, radius, origin, cell, nx, ny, start, items, out):
    """Ascending indices of the landmarks in the grid cells that meet the square of
    half-width ``radius`` (padded against rounding) around (gx, gy), written to ``out``;
    returns their count, or -1 if the window spans more than ``_BRUTE_FORCE_CELLS`` cells."""
    pad = radius + 1e-6 * (1.0 + radius)
    i0 = max(int(np.floor((gx - pad - origin[0]) / cell)), 0)
    i1 = min(int(np.floor((gx + pad - origin[0]) / cell)), nx - 1)
    j0 = max(int(np.floor((gy - pad - origin[1]) / cell)), 0)
    j1 = min(int(np.floor((gy + pad - origin[1]) / cell)), ny - 1)
    if (i1 - i0 + 1) * (j1 - j0 + 1) > _BRUTE_FORCE_CELLS:
        return -1
    n = 0
    for j in range(j0, j1 + 1):
        for i in range(i0, i1 + 1):
            c = j * nx + i
            for q in range(start[c], start[c + 1]):
                v = items[q]              # insertion sort: the window holds a few dozen at most
                k = n
                while k > 0 and out[k - 1] > v:
                    out[k] = out[k - 1]
                    k -= 1
                out[k] = v
                n += 1
    return n


@nb.njit(cache=True)
def _match(x, P, fxy, fcov, fkind, lm_xy, lm_kind, g_origin, g_cell, g_nx, g_ny, g_start, g_items,
           gate, margin, max_range, max_features):
    """Features -> the stacked update's inputs, in one compiled call.

    The features within ``max_range`` (at most ``max_features``, the closest: they carry
    the most information) are associated by Mahalanobis nearest neighbour over all
    landmarks of the feature's kind within a Euclidean pre-filter radius; a landmark
    claimed twice goes to the closer feature. Returns (pairs (k, 2) feature -> landmark,
    gated-out count, ambiguous count, z (2k,), block-diagonal R (2k, 2k), landmarks (k, 2)).
    """
    z_all, R_all = _range_bearing(fxy, fcov)
    use = np.flatnonzero(z_all[:, 0] <= max_range)
    if use.shape[0] > max_features:
        use = np.sort(use[np.argsort(z_all[use, 0], kind="mergesort")[:max_features]])
    best_l, best_d2, status = _associate_kernel(x, P, fxy[use], fkind[use], z_all[use], R_all[use],
                                                lm_xy, lm_kind, g_origin, g_cell, g_nx, g_ny, g_start, g_items,
                                                gate, margin)
    pairs, duplicates = _unique_pairs(use, best_l, best_d2, status)
    gated = np.sum(status == _GATED)
    ambiguous = np.sum(status == _AMBIGUOUS) + duplicates
    fi = pairs[:, 0]
    z = np.empty(2 * fi.shape[0])
    lm = np.empty((fi.shape[0], 2))
    for k in range(fi.shape[0]):
        z[2 * k], z[2 * k + 1] = z_all[fi[k], 0], z_all[fi[k], 1]
        lm[k] = lm_xy[pairs[k, 1]]
    return pairs, gated, ambiguous, z, _block_diag(R_all[fi]), lm


@nb.njit(cache=True)
def _unique_pairs(candidates, best_l, best_d2, status):
    """Accepted (feature, landmark) pairs, a landmark going to its closest feature (by
    d², ties by feature order); returns (pairs sorted by feature, duplicates dropped)."""
    ok = np.flatnonzero(status == _OK)
    order = ok[np.argsort(best_d2[ok], kind="mergesort")]
    taken = np.zeros(order.shape[0], np.int64)
    n = 0
    dup = 0
    for k in order:
        lm = best_l[k]
        seen = False
        for j in range(n):
            if best_l[taken[j]] == lm:
                seen = True
                break
        if seen:
            dup += 1
        else:
            taken[n] = k
            n += 1
    keep = np.sort(taken[:n])
    pairs = np.empty((n, 2), np.int64)
    for j in range(n):
        pairs[j, 0] = candidates[keep[j]]
        pairs[j, 1] = best_l[keep[j]]
    return pairs, dup


@nb.njit(cache=True)
def _associate_kernel(x, P, fxy, fkind, z, R, lm_xy, lm_kind, g_origin, g_cell, g_nx, g_ny, g_start, g_items,
                      gate, margin):
    """Per feature: the landmark of least d² (range-bearing innovation against S = H P H^T
    + R), its d², and whether it is accepted, gated out or ambiguous (runner-up within
    ``margin``). Landmarks are visited in index order (ties go to the lower index); the
    grid (:func:`_landmark_grid`) only skips those outside the pre-filter radius."""
    m = fxy.shape[0]
    best_l = np.full(m, -1, np.int64)
    best_d2 = np.full(m, np.inf)
    status = np.full(m, _GATED, np.int64)
    c, s = np.cos(x[2]), np.sin(x[2])
    near = np.empty(lm_xy.shape[0], np.int64)
    for i in range(m):
        gx = x[0] + c * fxy[i, 0] - s * fxy[i, 1]
        gy = x[1] + s * fxy[i, 0] + c * fxy[i, 1]
        radius = 1.0 + 3.0 * np.sqrt(P[0, 0] + P[1, 1]) + 3.0 * np.sqrt(P[2, 2]) * z[i, 0]
        d_first = np.inf
        d_second = np.inf
        l_first = -1
        n_near = _candidates(gx, gy, radius, g_origin, g_cell, g_nx, g_ny, g_start, g_items, near)
        for q in range(n_near if n_near >= 0 else lm_xy.shape[0]):
            j = near[q] if n_near >= 0 else q
            if lm_kind[j] != fkind[i]:
                continue
            dx = lm_xy[j, 0] - x[0]
            dy = lm_xy[j, 1] - x[1]
            ex = lm_xy[j, 0] - gx
            ey = lm_xy[j, 1] - gy
            if ex * ex + ey * ey >= radius * radius:
                continue
            q = dx * dx + dy * dy
            r = np.sqrt(q)
            nu0 = z[i, 0] - r
            nu1 = (z[i, 1] - (np.arctan2(dy, dx) - x[2]) + np.pi) % (2 * np.pi) - np.pi
            # H rows: d(range)/d(x, y, yaw), d(bearing)/d(x, y, yaw)
            h00, h01 = -dx / r, -dy / r
            h10, h11, h12 = dy / q, -dx / q, -1.0
            # S = H P H^T + R (2 x 2)
            a0 = h00 * P[0, 0] + h01 * P[1, 0]
            a1 = h00 * P[0, 1] + h01 * P[1, 1]
            a2 = h00 * P[0, 2] + h01 * P[1, 2]
            b0 = h10 * P[0, 0] + h11 * P[1, 0] + h12 * P[2, 0]
            b1 = h10 * P[0, 1] + h11 * P[1, 1] + h12 * P[2, 1]
            b2 = h10 * P[0, 2] + h11 * P[1, 2] + h12 * P[2, 2]
            s00 = a0 * h00 + a1 * h01 + R[i, 0, 0]
            s01 = a0 * h10 + a1 * h11 + a2 * h12 + R[i, 0, 1]
            s11 = b0 * h10 + b1 * h11 + b2 * h12 + R[i, 1, 1]
            det = s00 * s11 - s01 * s01
            d2 = (s11 * nu0 * nu0 - 2.0 * s01 * nu0 * nu1 + s00 * nu1 * nu1) / det
            if d2 < d_first:
                d_second = d_first
                d_first = d2
                l_first = j
            elif d2 < d_second:
                d_second = d2
        best_l[i] = l_first
        best_d2[i] = d_first
        if l_first >= 0 and d_first <= gate:
            status[i] = _OK if d_second >= d_first + margin else _AMBIGUOUS
    return best_l, best_d2, status


@nb.njit(cache=True)
def _motion_jacobian_and_noise(yaw, u, variances, extra_q):
    """F = ∂f/∂x and Q = G (Σ_u + extra) G^T of the odometry composition f(x, u)."""
    c, s = np.cos(yaw), np.sin(yaw)
    F = np.eye(3)
    F[0, 2] = -s * u[0] - c * u[1]
    F[1, 2] = c * u[0] - s * u[1]
    G = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    Q = G @ (np.diag(variances) + extra_q) @ G.T
    return F, Q


@nb.njit(cache=True)
def _predict(x, P, u, alphas, extra_q, moved):
    """The compiled predict: the pose composed with ``u`` (heading wrapped), ``F P F^T + Q``
    as :meth:`PoseEKF.predict`'s filterpy path computes them, and ``moved`` (distance,
    turn since the last map update) advanced in place."""
    a1, a2, a3, a4 = alphas[0], alphas[1], alphas[2], alphas[3]
    dx, dy, dyaw = u[0], u[1], u[2]
    variances = np.array([a3 * dx * dx + a4 * dyaw * dyaw, a3 * dy * dy + a4 * dyaw * dyaw,
                          a1 * dyaw * dyaw + a2 * (dx * dx + dy * dy)])
    F, Q = _motion_jacobian_and_noise(x[2], u, variances, extra_q)
    xn = _compose(x, u)
    xn[2] = (xn[2] + np.pi) % (2 * np.pi) - np.pi
    moved[0] += np.hypot(dx, dy)
    moved[1] += abs(dyaw)
    return xn, F @ P @ F.T + Q


@nb.njit(cache=True)
def _update(x, P, z, R, lm):
    """The compiled stacked update (filterpy's ``update`` with the Joseph form, the heading
    wrapped, ``P`` symmetrised): returns ``(x, P, y, S^-1)``, the residual and inverse
    innovation covariance."""
    H = _stacked_jacobian(x, lm)
    PHT = P @ H.T
    S = H @ PHT + R
    SI = np.linalg.inv(S)
    K = PHT @ SI
    y = _residual(z, _stacked_hx(x, lm))
    xn = x + K @ y
    xn[2] = (xn[2] + np.pi) % (2 * np.pi) - np.pi
    I_KH = np.eye(3) - K @ H
    Pn = I_KH @ P @ I_KH.T + K @ R @ K.T
    return xn, 0.5 * (Pn + Pn.T), y, SI


@nb.njit(cache=True)
def _compose(x, u):
    c, s = np.cos(x[2]), np.sin(x[2])
    return np.array([x[0] + c * u[0] - s * u[1], x[1] + s * u[0] + c * u[1], x[2] + u[2]])


@intrinsic
def _fma(typingctx, a, b, c):
    """a * b + c with a single rounding (LLVM's fma)."""
    def codegen(context, builder, signature, args):
        return builder.call(builder.module.declare_intrinsic("llvm.fma", [ir.DoubleType()] * 3), args)
    return types.float64(types.float64, types.float64, types.float64), codegen


@nb.njit(cache=True, inline="always")
def _dot2(a0, a1, b0, b1):
    """a0 * b0 + a1 * b1 rounded as a BLAS kernel does it: the second product fused."""
    return _fma(a1, b1, a0 * b0)


@nb.njit(cache=True)
def _range_bearing(xy, cov):
    """Base-frame positions (m, 2) with covariances (m, 2, 2) -> (range, bearing) (m, 2)
    and their covariances R = J cov J^T (m, 2, 2) through the polar Jacobian J.

    The 2 x 2 products are written out (a BLAS call per product cost ~1 us) with the
    rounding of the BLAS kernel they replace, so the results are unchanged."""
    m = xy.shape[0]
    z = np.empty((m, 2))
    R = np.empty((m, 2, 2))
    for i in range(m):
        x, y = xy[i, 0], xy[i, 1]
        q = x * x + y * y
        r = np.sqrt(q)
        z[i, 0], z[i, 1] = r, np.arctan2(y, x)
        j00, j01, j10, j11 = x / r, y / r, -y / q, x / q
        c = cov[i]
        a00, a01 = _dot2(j00, j01, c[0, 0], c[1, 0]), _dot2(j00, j01, c[0, 1], c[1, 1])
        a10, a11 = _dot2(j10, j11, c[0, 0], c[1, 0]), _dot2(j10, j11, c[0, 1], c[1, 1])
        R[i, 0, 0], R[i, 0, 1] = _dot2(a00, a01, j00, j01), _dot2(a00, a01, j10, j11)
        R[i, 1, 0], R[i, 1, 1] = _dot2(a10, a11, j00, j01), _dot2(a10, a11, j10, j11)
    return z, R


@nb.njit(cache=True)
def _block_diag(blocks):
    n = blocks.shape[0]
    out = np.zeros((2 * n, 2 * n))
    for k in range(n):
        out[2 * k:2 * k + 2, 2 * k:2 * k + 2] = blocks[k]
    return out


@nb.njit(cache=True)
def _jacobians(x, lm):
    """(L, 2, 3) Jacobians of (range, bearing) to each landmark w.r.t. the pose."""
    H = np.zeros((lm.shape[0], 2, 3))
    for k in range(lm.shape[0]):
        dx, dy = lm[k, 0] - x[0], lm[k, 1] - x[1]
        q = dx * dx + dy * dy
        r = np.sqrt(q)
        H[k, 0, 0], H[k, 0, 1] = -dx / r, -dy / r
        H[k, 1, 0], H[k, 1, 1], H[k, 1, 2] = dy / q, -dx / q, -1.0
    return H


@nb.njit(cache=True)
def _stacked_hx(x, lm):
    """Predicted (range, bearing) to each landmark, stacked (2L,)."""
    out = np.empty(2 * lm.shape[0])
    for k in range(lm.shape[0]):
        dx, dy = lm[k, 0] - x[0], lm[k, 1] - x[1]
        out[2 * k] = np.sqrt(dx * dx + dy * dy)
        out[2 * k + 1] = (np.arctan2(dy, dx) - x[2] + np.pi) % (2 * np.pi) - np.pi
    return out


@nb.njit(cache=True)
def _stacked_jacobian(x, lm):
    return _jacobians(x, lm).reshape(-1, 3)


@nb.njit(cache=True)
def _residual(z, hx):
    """z - h(x) with every bearing wrapped to [-pi, pi)."""
    y = z - hx
    for k in range(1, y.shape[0], 2):
        y[k] = (y[k] + np.pi) % (2 * np.pi) - np.pi
    return y
