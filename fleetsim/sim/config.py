"""Simulation configuration: frozen dataclasses (the scanner model, its realism profile, the
simulation as a whole), named presets, unknown keys rejected. Light: no numba, no pymunk."""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field as dataclass_field

import numpy as np

from typing import TYPE_CHECKING

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.sim.field import FIELD, FieldErrors
from fleetsim.sim.odometry import ODOMETRY_PROFILES, OdometryNoise

if TYPE_CHECKING:            # the extractor compiles numba kernels: imported where it is used
    from fleetsim.localization.scan_landmarks import FeatureConfig


@dataclass(frozen=True)
class ScannerConfig:
    """Sensor model; defaults are the SICK S300 (thesis §6.2, §4.3.2)."""

    fov_deg: float = 270.0
    beams: int = 541                   # 0.5 degree increment over 270 degrees
    range_min_m: float = 0.05
    range_max_m: float = 30.0
    range_noise_std_m: float = 0.01    # Gaussian, as in the thesis' simulation
    rotation_time_s: float = 0.08      # S300 scan cycle: one mirror turn of 360 degrees

    def __post_init__(self):
        if not (0 < self.fov_deg <= 360 and self.beams >= 2):
            raise ValueError(f"ScannerConfig: need 0 < fov_deg <= 360 and beams >= 2, got {self.fov_deg}, {self.beams}")
        if not 0 <= self.range_min_m < self.range_max_m:
            raise ValueError("ScannerConfig: need 0 <= range_min_m < range_max_m")
        if self.range_noise_std_m < 0:
            raise ValueError("ScannerConfig: range_noise_std_m must be >= 0")

    @property
    def angle_increment(self) -> float:
        return math.radians(self.fov_deg) / (self.beams - 1)

    @property
    def beam_time_s(self) -> float:
        """Time between consecutive beams (the mirror sweeps 360 degrees per rotation)."""
        return self.rotation_time_s * self.angle_increment / (2 * math.pi)

    def local_angles(self) -> np.ndarray:
        return -0.5 * math.radians(self.fov_deg) + np.arange(self.beams) * self.angle_increment


S300 = ScannerConfig()


@dataclass(frozen=True)
class RealismProfile:
    """Real-world corruptions on top of Gaussian noise (all probabilities per beam)."""

    dropout_prob: float = 0.01          # no echo (dark or specular surface): +inf
    mixed_pixel_prob: float = 0.5       # at a depth edge, the edge beam lands in between
    mixed_pixel_jump_m: float = 0.3     # range jump between neighbours that counts as an edge
    motion_distortion: bool = True      # each beam from the pose at its own time
    tilt_std_deg: float = 0.6           # scan-plane pitch and roll per scanner, drawn per episode

    def __post_init__(self):
        for f in ("dropout_prob", "mixed_pixel_prob"):
            if not 0 <= getattr(self, f) <= 1:
                raise ValueError(f"RealismProfile: {f} must be in [0, 1]")


REALISM_PROFILES: dict[str, RealismProfile | None] = {"ideal": None, "realistic": RealismProfile()}


@dataclass(frozen=True)
class SimConfig:
    """How the world is simulated.

    ``scan_hz`` is also the control rate: each :meth:`World.step` advances one scan period
    in ``physics_hz`` sub-steps, then every scanner scans once. The S300 publishes at
    12.5 Hz (80 ms cycle); the ``thesis`` preset samples at 10 Hz, the rate of the
    thesis' datasets (3000 samples per 5 minutes, §6.3), so its k = 10 window is 1 s.

    ``field`` holds the localization error sources of a real fleet (:mod:`fleetsim.sim.field`);
    ``None`` (the ``default`` and ``thesis`` presets) simulates none of them. The ``field``
    and ``thesis-field`` presets turn all of them on, and so do ``realistic`` and
    ``thesis-realistic`` beside the scanner's realism profile.

    ``features`` configures the EKF's landmark extractor; ``None`` (every preset) gives it
    the scanner's range noise as its prior (:meth:`feature_config`), so a noisier scanner
    is never fitted as if it were the S300.
    """

    scan_hz: float = 12.5
    physics_hz: float = 50.0
    collision_slop_m: float = 1e-3          # pymunk's default 0.1 would allow 10 cm overlap
    scanner: ScannerConfig = S300
    realism: RealismProfile | None = None
    odometry: OdometryNoise = dataclass_field(default_factory=lambda: ODOMETRY_PROFILES["nominal"])
    field: FieldErrors | None = None
    features: "FeatureConfig | None" = None

    def __post_init__(self):
        if not (self.scan_hz > 0 and self.physics_hz > 0):
            raise ValueError("SimConfig: scan_hz and physics_hz must be > 0")
        ratio = self.physics_hz / self.scan_hz
        if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
            raise ValueError(f"SimConfig: physics_hz ({self.physics_hz}) must be an integer multiple "
                             f"of scan_hz ({self.scan_hz})")
        if not self.collision_slop_m > 0:
            raise ValueError("SimConfig: collision_slop_m must be > 0")
        if self.features is not None and type(self.features).__name__ != "FeatureConfig":
            raise ValueError(f"SimConfig: features must be a FeatureConfig or None, got {self.features!r}")
        if self.field is not None and not isinstance(self.field, FieldErrors):
            raise ValueError(f"SimConfig: field must be a FieldErrors or None, got {self.field!r}")

    def feature_config(self) -> "FeatureConfig":
        """The extractor's settings: ``features`` if set, else its defaults with the scanner's
        range noise (a noiseless scanner keeps the default prior, which must be positive)."""
        from fleetsim.localization.scan_landmarks import FeatureConfig
        if self.features is not None:
            return self.features
        sigma = self.scanner.range_noise_std_m
        return FeatureConfig(range_noise_std_m=sigma) if sigma > 0 else FeatureConfig()

    @property
    def period_s(self) -> float:
        return 1.0 / self.scan_hz

    @property
    def substeps(self) -> int:
        return int(round(self.physics_hz / self.scan_hz))

    def replace(self, **changes) -> "SimConfig":
        return dataclasses.replace(self, **changes)


PRESETS: dict[str, SimConfig] = {
    "default": SimConfig(),
    "thesis": SimConfig(scan_hz=10.0),
    "field": SimConfig(field=FIELD),
    # The field errors at the thesis' dataset rate (10 Hz): for recordings and training.
    "thesis-field": SimConfig(scan_hz=10.0, field=FIELD),
    "realistic": SimConfig(realism=REALISM_PROFILES["realistic"], field=FIELD),
    # The thesis' real-world stand-in at its dataset rate (10 Hz): for `fleetsim record`.
    "thesis-realistic": SimConfig(scan_hz=10.0, realism=REALISM_PROFILES["realistic"], field=FIELD),
}


def preset(name: str, **overrides) -> SimConfig:
    """A named preset, optionally with fields replaced; unknown names or fields raise."""
    try:
        base = PRESETS[name]
    except KeyError:
        raise UnknownName(f"unknown SimConfig preset {name!r}; known: {', '.join(PRESETS)}") from None
    known = {f.name for f in dataclasses.fields(SimConfig)}
    unknown = set(overrides) - known
    if unknown:
        raise UsageError(f"unknown SimConfig field(s) {sorted(unknown)}; known: {sorted(known)}")
    return base.replace(**overrides)
