"""Per-robot pose EKF on filterpy: odometry prediction, range-bearing landmark updates.

State ``x = (x, y, yaw)`` in ``map``. Prediction composes the odometry increment ``u``
(robot frame) onto the pose — ``predict_x`` is overridden because the motion model is
nonlinear; ``F`` is set to its Jacobian first, and ``Q = G Σ_u G^T`` maps the alpha
model's increment covariance (``localization.motion``) through ``G = ∂f/∂u``.

Measurements: features extracted from the robot's own scans (``localization.features``),
as range and bearing from the robot base to a map landmark of the same kind. Each feature
is associated with the landmark of smallest Mahalanobis distance inside the χ² gate; a
feature whose runner-up also passes the gate too closely is ambiguous and dropped. All
accepted pairs form one stacked update with an angle-wrapping residual (filterpy's
``update`` uses the Joseph form). The filter never sees scan truth or landmark ids of
the scene; wrong associations can happen and are reported for scoring.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field

import numpy as np
from filterpy.kalman import ExtendedKalmanFilter
from scipy.spatial import cKDTree
from scipy.stats import chi2

from .features import Features
from .motion import OdometryNoise, wrap_angle


@dataclass(frozen=True)
class EKFConfig:
    initial_std: tuple[float, float, float] = (0.05, 0.05, 0.02)   # m, m, rad at reset
    gate_prob: float = 0.99            # χ² gate of an association (2 dof)
    ambiguity_margin: float = 4.0      # runner-up must be this much farther (in d²) to be unambiguous
    max_range_m: float = 12.0          # features farther than this are not used
    max_features: int = 16             # at most this many (the closest) per update
    extra_odometry_std: tuple[float, float, float] = (0.0, 0.0, 0.0)  # added per step, robot frame (m, m, rad)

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
        (e.g. :class:`worlds.features.MapLandmarks`). With none, the filter dead-reckons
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
        self.lm_kind = np.zeros(0, np.int8) if landmarks is None else np.asarray(landmarks.kind)
        self.lm_xy = np.zeros((0, 2)) if landmarks is None else np.asarray(landmarks.xy, float)
        self._gate = config.gate
        self.dead_reckoning = len(self.lm_kind) == 0
        self._tree = None if self.dead_reckoning else cKDTree(self.lm_xy)
        if self.dead_reckoning:
            warnings.warn(f"{name}: the map has no landmarks; the EKF dead-reckons on odometry alone",
                          RuntimeWarning, stacklevel=2)

    @property
    def x(self) -> np.ndarray:
        return self.kf.x

    @property
    def P(self) -> np.ndarray:
        return self.kf.P

    # ------------------------------------------------------------------ predict --
    def predict(self, u) -> None:
        """Propagate by the odometry increment ``u = (dx, dy, dyaw)`` in the robot frame."""
        u = np.asarray(u, dtype=float)
        if u.shape != (3,) or not np.all(np.isfinite(u)):
            raise ValueError(f"{self.name}: odometry increment must be 3 finite numbers, got {u!r}")
        c, s = np.cos(self.kf.x[2]), np.sin(self.kf.x[2])
        self.kf.F = np.array([[1.0, 0.0, -s * u[0] - c * u[1]],
                              [0.0, 1.0, c * u[0] - s * u[1]],
                              [0.0, 0.0, 1.0]])
        G = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        self.kf.Q = G @ (np.diag(self.noise.variances(u)) + self._extra_q) @ G.T
        self._u = u
        self.kf.predict_x = self._predict_x
        self.kf.predict()
        self.kf.x[2] = float(wrap_angle(self.kf.x[2]))

    def _predict_x(self, _u=0):
        u = self._u
        c, s = np.cos(self.kf.x[2]), np.sin(self.kf.x[2])
        self.kf.x = self.kf.x + np.array([c * u[0] - s * u[1], s * u[0] + c * u[1], u[2]])

    # ------------------------------------------------------------------- update --
    def update(self, features: Features) -> UpdateReport:
        """Associate ``features`` (robot base frame) with landmarks and fuse the matches."""
        report = UpdateReport(n_features=len(features.kind))
        if self.dead_reckoning or report.n_features == 0:
            return report
        z_all, R_all = _range_bearing(features.xy, features.cov)
        # The closest features carry the most information; cap the stacked update's size.
        use = np.argsort(z_all[:, 0], kind="stable")[:self.config.max_features]
        use = np.sort(use[z_all[use, 0] <= self.config.max_range_m])
        pairs, gated, ambiguous = self._associate(use, features, z_all, R_all)
        report.rejected_gate, report.rejected_ambiguous = gated, ambiguous
        if len(pairs) == 0:
            return report
        fi, li = pairs[:, 0], pairs[:, 1]
        z = z_all[fi].ravel()
        R = _block_diag(R_all[fi])
        lm = self.lm_xy[li]
        self.kf.update(z, _stacked_jacobian, _stacked_hx, R=R, args=(lm,), hx_args=(lm,), residual=_residual)
        self.kf.x[2] = float(wrap_angle(self.kf.x[2]))
        self.kf.P = 0.5 * (self.kf.P + self.kf.P.T)
        y = self.kf.y
        report.pairs = pairs
        report.nis = float(y @ np.linalg.solve(self.kf.S, y))
        report.dof = len(z)
        return report

    def _associate(self, candidates: np.ndarray, features: Features, z_all, R_all):
        """Mahalanobis nearest-neighbour association, vectorised over all feature-landmark
        candidate pairs; a landmark claimed twice goes to the closer feature."""
        x, P = self.kf.x, self.kf.P
        c, s = np.cos(x[2]), np.sin(x[2])
        fxy = features.xy[candidates]
        guess = np.stack([x[0] + c * fxy[:, 0] - s * fxy[:, 1], x[1] + s * fxy[:, 0] + c * fxy[:, 1]], axis=1)
        # Euclidean pre-filter (k-d tree): a radius that grows with the pose uncertainty
        # and the range; the χ² gate decides.
        radius = 1.0 + 3.0 * np.sqrt(P[0, 0] + P[1, 1]) + 3.0 * np.sqrt(P[2, 2]) * z_all[candidates, 0]
        hits = self._tree.query_ball_point(guess, radius)
        fi = np.repeat(np.arange(len(candidates)), [len(h) for h in hits])
        li = np.fromiter((j for h in hits for j in h), np.int64, count=len(fi))
        same = features.kind[candidates][fi] == self.lm_kind[li]
        fi, li = fi[same], li[same]
        gate = self._gate
        has_any = np.zeros(len(candidates), bool)
        has_any[fi] = True
        if len(fi) == 0:
            return np.zeros((0, 2), np.int64), len(candidates), 0
        f_abs = candidates[fi]
        d2 = _mahalanobis_pairs(x, P, self.lm_xy[li], z_all[f_abs], R_all[f_abs])
        order = np.lexsort((d2, fi))
        fi, li, d2 = fi[order], li[order], d2[order]
        first = np.flatnonzero(np.r_[True, fi[1:] != fi[:-1]])
        best_d2, best_f, best_l = d2[first], fi[first], li[first]
        count = np.diff(np.r_[first, len(fi)])
        runner_up = np.where(count > 1, d2[np.minimum(first + 1, len(d2) - 1)], np.inf)
        in_gate = best_d2 <= gate
        clear = runner_up >= best_d2 + self.config.ambiguity_margin
        gated = int(np.sum(~has_any) + np.sum(~in_gate))
        ambiguous = int(np.sum(in_gate & ~clear))
        ok = np.flatnonzero(in_gate & clear)
        chosen: dict[int, tuple[float, int]] = {}
        for k in ok[np.argsort(best_d2[ok])]:
            lm = int(best_l[k])
            if lm in chosen:
                ambiguous += 1
                continue
            chosen[lm] = (float(best_d2[k]), int(candidates[best_f[k]]))
        pairs = np.array(sorted((f, lm) for lm, (_, f) in chosen.items()), np.int64).reshape(-1, 2)
        return pairs, gated, ambiguous


def _range_bearing(xy: np.ndarray, cov: np.ndarray):
    """Base-frame positions (m, 2) with covariances (m, 2, 2) -> (range, bearing) and their
    covariances through the polar Jacobian."""
    r = np.hypot(xy[:, 0], xy[:, 1])
    b = np.arctan2(xy[:, 1], xy[:, 0])
    J = np.empty((len(r), 2, 2))
    J[:, 0, 0], J[:, 0, 1] = xy[:, 0] / r, xy[:, 1] / r
    J[:, 1, 0], J[:, 1, 1] = -xy[:, 1] / r ** 2, xy[:, 0] / r ** 2
    return np.stack([r, b], axis=1), J @ cov @ np.transpose(J, (0, 2, 1))


def _predicted(x, lm: np.ndarray):
    dx, dy = lm[:, 0] - x[0], lm[:, 1] - x[1]
    q = dx * dx + dy * dy
    return dx, dy, q


def _jacobians(x, lm: np.ndarray) -> np.ndarray:
    """(L, 2, 3) Jacobians of (range, bearing) to each landmark w.r.t. the pose."""
    dx, dy, q = _predicted(x, lm)
    r = np.sqrt(q)
    H = np.zeros((len(lm), 2, 3))
    H[:, 0, 0], H[:, 0, 1] = -dx / r, -dy / r
    H[:, 1, 0], H[:, 1, 1], H[:, 1, 2] = dy / q, -dx / q, -1.0
    return H


def _mahalanobis_pairs(x, P, lm: np.ndarray, z: np.ndarray, R: np.ndarray) -> np.ndarray:
    """d² of each (landmark, measurement, noise) pair, rows aligned; 2x2 inverses closed-form."""
    dx, dy, q = _predicted(x, lm)
    nu0 = z[:, 0] - np.sqrt(q)
    nu1 = wrap_angle(z[:, 1] - (np.arctan2(dy, dx) - x[2]))
    H = _jacobians(x, lm)
    S = H @ P @ H.transpose(0, 2, 1) + R
    a, b, d = S[:, 0, 0], S[:, 0, 1], S[:, 1, 1]
    det = a * d - b * b
    return (d * nu0 * nu0 - 2 * b * nu0 * nu1 + a * nu1 * nu1) / det


def _stacked_hx(x, lm: np.ndarray) -> np.ndarray:
    dx, dy, q = _predicted(x, lm)
    return np.stack([np.sqrt(q), wrap_angle(np.arctan2(dy, dx) - x[2])], axis=1).ravel()


def _stacked_jacobian(x, lm: np.ndarray) -> np.ndarray:
    return _jacobians(x, lm).reshape(-1, 3)


def _residual(z, hx) -> np.ndarray:
    y = z - hx
    y[1::2] = wrap_angle(y[1::2])
    return y


def _block_diag(blocks: np.ndarray) -> np.ndarray:
    n = len(blocks)
    out = np.zeros((2 * n, 2 * n))
    for k in range(n):
        out[2 * k:2 * k + 2, 2 * k:2 * k + 2] = blocks[k]
    return out
