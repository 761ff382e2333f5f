"""Dead reckoning: a robot without map localization, on wheel odometry and a yaw gyro.

The pose ``(x, y, yaw)`` is predicted with the odometry's translation and the gyro's
heading increment (the odometry's own rotation where the robot has no gyro). What makes
such a pose drift is mostly *systematic*: a wheel-radius or roller-scale error, a gyro
bias, a gyro scale error — each constant over an episode, so the position error grows
with the distance driven and with the square of time, not with its square root. White
noise alone would let the covariance fall far behind the error. The filter therefore
carries those four calibration errors as hidden states beside the pose
(``h = (forward scale, lateral scale, gyro bias, heading scale)``, mean zero, prior std
from :class:`DeadReckoningModel`): predicting propagates the pose's correlation with
them, so the published covariance grows as the error does.

The pose (``kf.x``, ``kf.P``) can be fused from outside (the cooperative layer writes
them). The next :meth:`DeadReckoningFilter.predict` sees the change and carries it into
the hidden states through their regression on the pose — the Gaussian update of the
joint state for any linear fusion of the pose alone: with ``C`` the pose–hidden cross
covariance, ``h += C^T P^-1 (x' - x)``, ``C' = P' P^-1 C``,
``B' = B - C^T P^-1 (P - P') P^-1 C``.

Wheel slip comes in bursts of a few steps; :meth:`DeadReckoningFilter.predict` takes the
variance its caller expects for this step (``extra_var``; the simulator's
``fleetsim.sim.field.slip_variance``, from the odometry's acceleration and turn rate).
"""
from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np

from fleetsim.core.pose import wrap_angle
from fleetsim.localization.motion import OdometryNoise


@dataclass(frozen=True)
class DeadReckoningModel:
    """What a dead-reckoning filter assumes (standard deviations of the calibration
    errors' spread over a fleet; the robot's own draw is unknown to it)."""

    forward_scale_std: float = 0.0
    lateral_scale_std: float = 0.0
    heading_scale_std: float = 0.0     # the gyro's scale error, or the odometry's rotation scale
    gyro_bias_std_rps: float = 0.0
    gyro_noise_rad_per_sqrt_s: float = 0.0

    def __post_init__(self):
        for name, v in vars(self).items():
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"DeadReckoningModel: {name} must be finite and >= 0, got {v!r}")


class DeadReckoningFilter:
    """Pose plus hidden calibration errors (module docstring); ``kf.x`` (3,), ``kf.P``
    (3, 3) are the pose's mean and covariance, as :class:`fleetsim.localization.ekf.PoseEKF` has."""

    dead_reckoning = True

    def __init__(self, pose, odometry_noise: OdometryNoise, model: DeadReckoningModel,
                 initial_std=(0.05, 0.05, 0.02), name: str = "robot"):
        self.name = name
        self.noise = odometry_noise
        self.model = model
        m = model
        self.h = np.zeros(4)
        self.S = np.zeros((7, 7))           # joint covariance of (pose, h)
        self.S[:3, :3] = np.diag(np.square(initial_std))
        self.S[3:, 3:] = np.diag(np.square([m.forward_scale_std, m.lateral_scale_std, m.gyro_bias_std_rps,
                                            m.heading_scale_std]))
        x = np.array(pose, dtype=float).reshape(3)
        if not np.all(np.isfinite(x)):
            raise ValueError(f"{name}: initial pose must be finite, got {x.tolist()}")
        self.kf = SimpleNamespace(x=x, P=self.S[:3, :3].copy())
        self._written = (x.copy(), self.kf.P.copy())

    @property
    def x(self) -> np.ndarray:
        return self.kf.x

    @property
    def P(self) -> np.ndarray:
        return self.kf.P

    def predict(self, u, gyro: float, dt: float, extra_var=None) -> None:
        """Propagate by the odometry increment ``u = (dx, dy, dyaw)`` (robot frame) and the
        gyro's heading increment ``gyro`` over ``dt`` (NaN: no gyro, use ``u``'s);
        ``extra_var`` (3,): variances added to the increment's noise (the heading's is
        ignored with a gyro, which sees the true turn)."""
        u = np.asarray(u, dtype=float)
        if u.shape != (3,) or not np.isfinite(u).all():
            raise ValueError(f"{self.name}: odometry increment must be 3 finite numbers, got {u!r}")
        self._absorb_outside_fusion()
        m, n = self.model, self.noise
        has_gyro = np.isfinite(gyro)
        turn = float(gyro) if has_gyro else float(u[2])
        sf, sl, b, sg = self.h
        d = np.array([u[0] * (1 - sf), u[1] * (1 - sl), turn - b * dt * has_gyro - sg * turn])
        x = self.kf.x
        c, s = np.cos(x[2]), np.sin(x[2])
        G = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        F = np.eye(7)
        F[0, 2] = -s * d[0] - c * d[1]
        F[1, 2] = c * d[0] - s * d[1]
        D = np.zeros((3, 4))
        D[0, 0], D[1, 1], D[2, 2], D[2, 3] = -u[0], -u[1], -dt * has_gyro, -turn
        F[:3, 3:] = G @ D
        dist2 = u[0] ** 2 + u[1] ** 2
        var = np.array([n.alpha3 * u[0] ** 2 + n.alpha4 * u[2] ** 2, n.alpha3 * u[1] ** 2 + n.alpha4 * u[2] ** 2,
                        m.gyro_noise_rad_per_sqrt_s ** 2 * dt if has_gyro
                        else n.alpha1 * u[2] ** 2 + n.alpha2 * dist2])
        if extra_var is not None:
            var = var + np.asarray(extra_var, float) * [1.0, 1.0, 0.0 if has_gyro else 1.0]
        Q = np.zeros((7, 7))
        Q[:3, :3] = G @ np.diag(var) @ G.T
        self.S = F @ self.S @ F.T + Q
        self.S = 0.5 * (self.S + self.S.T)
        xn = x + G @ d
        xn[2] = float(wrap_angle(xn[2]))
        self.kf.x, self.kf.P = xn, self.S[:3, :3].copy()
        self._written = (xn.copy(), self.kf.P.copy())

    def update(self, features):
        """No map: nothing to fuse (the map-localized robots' interface)."""
        return None

    def _absorb_outside_fusion(self) -> None:
        """Carry a fusion written into ``kf`` from outside into the hidden states (module docstring)."""
        x0, P0 = self._written
        x1, P1 = np.asarray(self.kf.x, float), np.asarray(self.kf.P, float)
        if np.array_equal(x0, x1) and np.array_equal(P0, P1):
            return
        C, B = self.S[:3, 3:], self.S[3:, 3:]
        A = np.linalg.solve(P0, C)                 # P^-1 C
        dx = x1 - x0
        dx[2] = float(wrap_angle(dx[2]))
        self.h = self.h + A.T @ dx
        C1 = P1 @ A
        B1 = B - A.T @ (P0 - P1) @ A
        self.S = np.block([[P1, C1], [C1.T, B1]])
        self.S = 0.5 * (self.S + self.S.T)
        self.kf.x = x1.copy()
        self._written = (x1.copy(), P1.copy())
