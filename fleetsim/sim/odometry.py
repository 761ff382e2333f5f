"""Wheel odometry: the true motion of each control period, corrupted by the alpha model
of :mod:`fleetsim.localization.motion`, reported as increments the way an odometry driver would.
With field errors (:mod:`fleetsim.sim.field`) the wheels' calibration and slip come first,
and a robot with a gyro also reports its heading increment."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleetsim.core.pose import compose, relative_pose, wrap_angle
from fleetsim.localization.motion import ODOMETRY_PROFILES, OdometryNoise

__all__ = ["ODOMETRY_PROFILES", "Odometry", "OdometryNoise", "OdometryReading", "compose", "relative_pose",
           "wrap_angle"]


@dataclass(frozen=True)
class OdometryReading:
    stamp: float
    increment: np.ndarray   # (3,) noisy (dx, dy, dyaw) in the robot frame at the period start
    pose: np.ndarray        # (3,) integrated pose in the robot's ``odom`` frame
    gyro: float = float("nan")   # heading increment of the gyro over the period (robots with one)


class Odometry:
    """Integrates noisy increments into the ``odom`` frame (which starts at the spawn pose's
    origin, i.e. ``odom`` == ``map`` at t = 0)."""

    def __init__(self, noise: OdometryNoise):
        self.noise = noise
        self.pose = np.zeros(3)
        self.errors = None           # a fleetsim.sim.field.RobotErrors, set at reset with field errors

    def reset(self, true_pose: np.ndarray, errors=None) -> None:
        self.pose = np.array(true_pose, dtype=float)
        self.errors = errors

    def measure(self, true_prev: np.ndarray, true_now: np.ndarray, stamp: float,
                rng: np.random.Generator, dt: float | None = None) -> OdometryReading:
        """The increment from ``true_prev`` to ``true_now`` as reported; ``dt`` (the
        period) is needed with field errors only."""
        d = relative_pose(true_prev, true_now)
        std = np.sqrt(self.noise.variances(d))
        e = self.errors
        noisy = (d if e is None else e.corrupt(d, dt)) + std * rng.standard_normal(3)
        noisy[2] = float(wrap_angle(noisy[2]))
        self.pose = compose(self.pose, noisy)
        gyro = e.gyro_increment(float(d[2]), dt) if e is not None and e.errors.gyro is not None else float("nan")
        return OdometryReading(stamp, noisy, self.pose.copy(), gyro)
