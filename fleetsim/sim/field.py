"""Localization error sources of a real fleet, named one by one (the ``field`` presets).

Without them (every preset but ``field``, ``thesis-field``, ``realistic`` and
``thesis-realistic``) the only odometry error is the zero-mean alpha noise of
:mod:`fleetsim.localization.motion` and the map's landmarks are exact: the EKF localizes to
millimetres, which no laser-localized platform does while driving (about 1 cm and 1
degree; millimetres only at taught-in spots with scan matching on top). Each source below
is off when its field of :class:`FieldErrors` is ``None``:

* :class:`OdometryCalibration` — **systematic odometry errors**, drawn per robot at reset
  and held over the episode: the effective wheel radius (tyre wear, load, the nominal
  value rounded) scales the forward distance, the rollers of an omnidirectional base
  scale the sideways distance, the effective track width scales the rotation. UMBmark
  (Borenstein & Feng 1996) calibrates exactly these (its E_d and E_b); uncalibrated
  platforms are off by a few tenths of a percent in distance and about a percent in
  rotation. They sit beside the zero-mean noise, which stays as it was.
* :class:`WheelSlip` — **wheel slip in bursts**: when a base accelerates hard or turns,
  wheels spin or skid for a few hundred milliseconds and the odometry over- or
  under-reports the motion by several percent; between bursts it does not. A burst
  starts with a rate that grows with the acceleration and the yaw rate; wheels spin
  (over-report) when speeding up and skid (under-report) when braking.
* :class:`ScanTiming` — **time**: a sweep takes ``sweep_s`` (40 ms) and ends at the
  control instant; every scan is stamped at its first beam and its beams are cast from
  the poses at their own times (where the scanner's realism profile models the mirror's
  motion distortion, its own timing stands: 60 ms for the S300's 270 degrees). The EKF
  updates with a scan only after it arrived (its features moved to the update's instant
  with the odometry between), and the pose published for the scan — what grids are
  placed with — is the estimate for the scan's stamp from before that update: odometry
  errors on fast turns shift the grids.
* :class:`LandmarkDetection` — **landmarks as a scanner finds them**: the map's landmark
  positions carry the survey error of the map they were built into (held per episode; the
  filter knows its size, not its draw), a landmark is used only within ``max_range_m``
  and with ``min_beams`` returns on it (a 9 cm post gets 5 beams at 2 m, 3 at 3.4 m, 1 at
  8 m; the default 3 is the extractor's own minimum for a pole — 4 or 5 left a Care-O-bot
  without any landmark along the warehouse's bare wall), and movers occlude it in the scan
  as anything does. Associations stay nearest-neighbour
  in the gate, so a wrong one can happen; they are counted (``PoseEstimate.correct``).
* :class:`Gyro` — the yaw-rate gyro of a robot on **dead reckoning**
  (``localization="dead-reckoning"``): odometry for translation, the gyro for heading,
  no map. Its turn-on bias (a MEMS part after its stand-still calibration) and scale
  error are drawn per robot; white angle noise is added per step. The dead-reckoning
  filter (:mod:`fleetsim.localization.dead_reckoning`) carries the calibration and gyro errors'
  sizes in its covariance, so it grows as the error does.

Filters know the sizes of these errors, never their draws: a map-localized EKF assumes
the calibration spread as white noise over a short horizon (:func:`filter_odometry`), and
both filters add, step by step, the variance of a slip burst at the acceleration and
turn rate their own odometry reports (:func:`slip_variance`), the same onset rule the
simulator draws bursts with.

Random draws come from a stream of their own (``default_rng([seed, FIELD_STREAM])``): the
world's stream, and so every trajectory and scan of a seed, is the same with and without
these errors.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np

from fleetsim.localization.dead_reckoning import DeadReckoningModel
from fleetsim.localization.motion import OdometryNoise

FIELD_STREAM = 2       # the field errors' random stream: default_rng([seed, FIELD_STREAM])


def _check(obj, names, lo=0.0, strict=False):
    for name in names:
        v = getattr(obj, name)
        if not (math.isfinite(v) and (v > lo if strict else v >= lo)):
            raise ValueError(f"{type(obj).__name__}: {name} must be finite and {'>' if strict else '>='} {lo}, "
                             f"got {v!r}")


@dataclass(frozen=True)
class OdometryCalibration:
    """Per-robot scale errors of the odometry (relative, standard deviations of the draw)."""

    forward_scale_std: float = 0.003     # effective wheel radius (UMBmark E_d)
    lateral_scale_std: float = 0.02      # roller scale of the sideways axis
    rotation_scale_std: float = 0.01     # effective track width (UMBmark E_b)

    def __post_init__(self):
        _check(self, ("forward_scale_std", "lateral_scale_std", "rotation_scale_std"))


@dataclass(frozen=True)
class WheelSlip:
    """Slip bursts: onset rate per second at ``accel_ref_mps2`` and at ``yaw_rate_ref_rps``
    (proportional below, capped at twice above), mean duration, and the std of the
    relative mis-report of translation and rotation drawn per burst."""


    rate_per_s: float = 0.5
    accel_ref_mps2: float = 1.0
    yaw_rate_ref_rps: float = 1.0
    duration_s: float = 0.3
    translation_std: float = 0.05
    rotation_std: float = 0.05

    def __post_init__(self):
        _check(self, ("rate_per_s", "translation_std", "rotation_std"))
        _check(self, ("accel_ref_mps2", "yaw_rate_ref_rps", "duration_s"), strict=True)


@dataclass(frozen=True)
class ScanTiming:
    sweep_s: float = 0.04                # first to last beam of a sweep

    def __post_init__(self):
        _check(self, ("sweep_s",), strict=True)


@dataclass(frozen=True)
class LandmarkDetection:
    map_error_std_m: float = 0.02        # per axis, per landmark: where the map put it
    max_range_m: float = 8.0
    min_beams: int = 3

    def __post_init__(self):
        _check(self, ("map_error_std_m",))
        _check(self, ("max_range_m",), strict=True)
        if not (isinstance(self.min_beams, int) and self.min_beams >= 1):
            raise ValueError(f"LandmarkDetection: min_beams must be an integer >= 1, got {self.min_beams!r}")


@dataclass(frozen=True)
class Gyro:
    bias_std_rps: float = math.radians(0.1)      # turn-on bias left after a stand-still calibration
    scale_std: float = 0.005
    noise_rad_per_sqrt_s: float = math.radians(0.01)   # angle random walk

    def __post_init__(self):
        _check(self, ("bias_std_rps", "scale_std", "noise_rad_per_sqrt_s"))


@dataclass(frozen=True)
class FieldErrors:
    """The error sources in use (module docstring); ``None`` turns one off."""

    calibration: OdometryCalibration | None = None
    slip: WheelSlip | None = None
    timing: ScanTiming | None = None
    landmarks: LandmarkDetection | None = None
    gyro: Gyro | None = None

    def __post_init__(self):
        kinds = {"calibration": OdometryCalibration, "slip": WheelSlip, "timing": ScanTiming,
                 "landmarks": LandmarkDetection, "gyro": Gyro}
        for f in fields(self):
            v = getattr(self, f.name)
            if v is not None and not isinstance(v, kinds[f.name]):
                raise ValueError(f"FieldErrors: {f.name} must be a {kinds[f.name].__name__} or None, got {v!r}")

    @property
    def any(self) -> bool:
        return any(getattr(self, f.name) is not None for f in fields(self))


FIELD = FieldErrors(OdometryCalibration(), WheelSlip(), ScanTiming(), LandmarkDetection(), Gyro())


def field_rng(seed) -> np.random.Generator:
    """The field errors' own stream for episode ``seed`` (module docstring)."""
    return np.random.default_rng(None if seed is None else [int(seed), FIELD_STREAM])


class RobotErrors:
    """One robot's draws (scales, gyro bias) and its slip state, for one episode."""

    def __init__(self, errors: FieldErrors, rng: np.random.Generator):
        self.errors = errors
        self.rng = rng
        cal, gyro = errors.calibration, errors.gyro
        std = np.zeros(3) if cal is None else np.array([cal.forward_scale_std, cal.lateral_scale_std,
                                                        cal.rotation_scale_std])
        self.scale = 1.0 + std * rng.standard_normal(3)
        self.gyro_scale, self.gyro_bias = 1.0, 0.0
        if gyro is not None:
            self.gyro_scale = 1.0 + gyro.scale_std * rng.standard_normal()
            self.gyro_bias = gyro.bias_std_rps * rng.standard_normal()
        self.slip_left_s = 0.0
        self.slip_gain = np.zeros(3)
        self.slipping_steps = 0
        self._last = np.zeros(3)

    def corrupt(self, d: np.ndarray, dt: float) -> np.ndarray:
        """The true increment ``d`` as the wheels report it: scaled, and slipping in a burst."""
        out = d * self.scale
        slip = self.errors.slip
        if slip is not None:
            level = slip_level(slip, d, self._last, dt)
            if self.slip_left_s <= 0 and self.rng.random() < 1.0 - math.exp(-slip.rate_per_s * level * dt):
                self.slip_left_s = self.rng.exponential(slip.duration_s)
                # wheels spin when speeding up (report more than was driven) and skid when
                # braking (report less); a turn slips either way
                speeding_up = np.hypot(*d[:2]) >= np.hypot(*self._last[:2])
                sign = np.array([1.0 if speeding_up else -1.0] * 2 + [self.rng.choice((-1.0, 1.0))])
                self.slip_gain = sign * np.array([slip.translation_std, slip.translation_std, slip.rotation_std]) \
                    * np.abs(self.rng.standard_normal(3))
            if self.slip_left_s > 0:
                out = out * (1.0 + self.slip_gain)
                self.slip_left_s -= dt
                self.slipping_steps += 1
        self._last = d
        return out

    def gyro_increment(self, dyaw: float, dt: float) -> float:
        """The heading increment the gyro integrates over ``dt`` (true ``dyaw``)."""
        g = self.errors.gyro
        return float(self.gyro_scale * dyaw + self.gyro_bias * dt
                     + g.noise_rad_per_sqrt_s * math.sqrt(dt) * self.rng.standard_normal())


CALIBRATION_HORIZON_S = 1.0   # a map-localized EKF models the held calibration as white over this long


def filter_odometry(noise: OdometryNoise, errors: FieldErrors | None, period_s: float) -> OdometryNoise:
    """The alpha model a map-localized EKF assumes under ``errors``: the zero-mean noise
    plus the calibration spread as white variances per increment, inflated by the steps of
    ``CALIBRATION_HORIZON_S`` (a held scale error adds up over n steps as n d, white noise
    of n times the variance does too); the map updates bound it beyond that. Slip is
    modelled step by step (:func:`slip_variance`)."""
    if errors is None or errors.calibration is None:
        return noise
    cal = errors.calibration
    n = CALIBRATION_HORIZON_S / period_s
    extra_t = n * max(cal.forward_scale_std, cal.lateral_scale_std) ** 2
    extra_r = n * cal.rotation_scale_std ** 2
    return OdometryNoise(noise.alpha1 + extra_r, noise.alpha2, noise.alpha3 + extra_t, noise.alpha4)


def slip_level(slip: WheelSlip, d: np.ndarray, last: np.ndarray, dt: float) -> float:
    """How hard a base accelerates and turns, as the slip onset rate's multiplier: the
    increments ``d`` and ``last`` of this and the previous period (true ones in the
    simulator, the odometry's in a filter)."""
    accel = float(np.hypot(*(d[:2] - last[:2]))) / (dt * dt)
    return min(accel / slip.accel_ref_mps2, 2.0) + min(abs(d[2]) / dt / slip.yaw_rate_ref_rps, 2.0)


def slip_variance(slip: WheelSlip | None, u: np.ndarray, last: np.ndarray, dt: float) -> np.ndarray | None:
    """Variances (3,) a filter adds to the odometry increment ``u`` for the chance of a slip
    burst now: the probability that one started within a burst's duration at this step's
    level, times the burst's steps (its error is held over them), times the squared
    relative mis-report. None without slip."""
    if slip is None:
        return None
    p = 1.0 - math.exp(-slip.rate_per_s * slip_level(slip, u, last, dt) * slip.duration_s)
    k = p * slip.duration_s / dt
    return k * np.square([slip.translation_std * u[0], slip.translation_std * u[1], slip.rotation_std * u[2]])


def dead_reckoning_model(errors: FieldErrors | None) -> DeadReckoningModel:
    """What a dead-reckoning filter assumes under ``errors`` (the spreads, not the draws)."""
    if errors is None:
        return DeadReckoningModel()
    cal, gyro = errors.calibration, errors.gyro
    kw = {}
    if cal is not None:
        kw.update(forward_scale_std=cal.forward_scale_std, lateral_scale_std=cal.lateral_scale_std,
                  heading_scale_std=cal.rotation_scale_std)
    if gyro is not None:
        kw.update(heading_scale_std=gyro.scale_std, gyro_bias_std_rps=gyro.bias_std_rps,
                  gyro_noise_rad_per_sqrt_s=gyro.noise_rad_per_sqrt_s)
    return DeadReckoningModel(**kw)
