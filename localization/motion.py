"""The odometry motion model shared by the simulator (to corrupt) and the EKF (to predict).

An odometry increment ``(dx, dy, dyaw)`` is expressed in the robot frame at the start of the
period (what an omnidirectional base's odometry driver integrates). Noise follows the
usual alpha1–alpha4 model, written for an omnidirectional base (our decision)::

    var(dx)   = alpha3 * dx**2 + alpha4 * dyaw**2
    var(dy)   = alpha3 * dy**2 + alpha4 * dyaw**2
    var(dyaw) = alpha1 * dyaw**2 + alpha2 * (dx**2 + dy**2)

alpha1: rotation from rotation, alpha2: rotation from translation (rad^2/m^2),
alpha3: translation from translation, alpha4: translation from rotation (m^2/rad^2).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class OdometryNoise:
    alpha1: float = 0.0025   # 5% std of rotation from rotation
    alpha2: float = 1e-4     # 0.01 rad per metre
    alpha3: float = 4e-4     # 2% std of translation
    alpha4: float = 1e-4     # 0.01 m per radian

    def __post_init__(self):
        for name in ("alpha1", "alpha2", "alpha3", "alpha4"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v >= 0):
                raise ValueError(f"OdometryNoise: {name} must be finite and >= 0, got {v!r}")

    def variances(self, d) -> np.ndarray:
        """Variances (3,) of the noise on increment ``d = (dx, dy, dyaw)``."""
        dx, dy, dyaw = d
        return np.array([self.alpha3 * dx * dx + self.alpha4 * dyaw * dyaw,
                         self.alpha3 * dy * dy + self.alpha4 * dyaw * dyaw,
                         self.alpha1 * dyaw * dyaw + self.alpha2 * (dx * dx + dy * dy)])

    def covariance(self, d) -> np.ndarray:
        """Diagonal covariance (3, 3) of the noise on increment ``d``."""
        return np.diag(self.variances(d))

    def scaled(self, std_factor: float) -> "OdometryNoise":
        """The same model with every standard deviation multiplied by ``std_factor``."""
        k = std_factor ** 2
        return OdometryNoise(self.alpha1 * k, self.alpha2 * k, self.alpha3 * k, self.alpha4 * k)


# Named profiles for sweeps: standard deviations x0.5, x1, x2, x4 of nominal.
ODOMETRY_PROFILES = {name: OdometryNoise().scaled(f) for name, f in
                     (("low", 0.5), ("nominal", 1.0), ("high", 2.0), ("extreme", 4.0))}
ODOMETRY_PROFILES["none"] = OdometryNoise(0.0, 0.0, 0.0, 0.0)
