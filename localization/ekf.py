"""Per-robot pose EKF on filterpy: odometry prediction, range-bearing landmark updates.

State ``x = (x, y, yaw)`` in ``map``. Prediction composes the odometry increment ``u``
(robot frame) onto the pose — ``predict_x`` is overridden because the motion model is
nonlinear; ``F`` is set to its Jacobian first, and ``Q = G Σ_u G^T`` maps the alpha
model's increment covariance (``fleetsim.localization.motion``) through ``G = ∂f/∂u``.

Measurements (the association in :mod:`fleetsim.localization.association`, the compiled
arithmetic in :mod:`fleetsim.localization.ekf_kernels`): features extracted from the robot's own scans (``fleetsim.localization.scan_landmarks``),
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

import numpy as np
from filterpy.kalman import ExtendedKalmanFilter
from scipy.stats import chi2

from fleetsim.localization.scan_landmarks import Features
from fleetsim.localization.association import _landmark_grid, _match
from fleetsim.localization.ekf_kernels import (_compose, _motion_jacobian_and_noise, _predict, _residual,
                                               _stacked_hx, _stacked_jacobian, _update)
from fleetsim.core.pose import wrap_angle
from fleetsim.localization.motion import OdometryNoise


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
