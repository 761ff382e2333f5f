"""Each robot's pose source: ground truth (GRT), its own EKF (thesis §6.4, §6.7), or dead
reckoning on odometry and gyro (:mod:`fleetsim.localization.dead_reckoning`).

In EKF mode a robot's filter predicts with its odometry increment and updates with the
pole and corner features of its own scans against the world's map landmarks. Fleet members
share their estimates (GRT robots their true pose), and with ``mask_teammates`` (default)
a feature that may lie on one of them is no landmark candidate
(:func:`fleetsim.localization.cooperative.on_teammates`): a round robot looks like a column to the
extractor, and a drifting robot that matched one locked onto a pose 1.5 m off (corridor
scenario, seed 6). Scan truth is used only afterwards, to score how many associations were
right.

Under field errors (:mod:`fleetsim.sim.field`) the EKF's map is the world's landmarks moved by
their survey error, it uses landmarks within range and with enough returns only, it
assumes the odometry model widened by the calibration spread (:func:`fleetsim.sim.field.
filter_odometry`) and, step by step, by the chance of a slip burst at the odometry's
acceleration and turn rate (:func:`fleetsim.sim.field.slip_variance`); with scan timing it
moves each feature from the time of its beams to the update's instant with the odometry
between, and publishes for the scan the estimate for its stamp from before the update
with it (``PoseEstimate.stamp``). Its covariance never drops below what the map's survey
error alone leaves (:func:`map_floor`).
"""
from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numba as nb
import numpy as np

from fleetsim.core.errors import UnknownName
from fleetsim.core.recording import POSE_SOURCES
from fleetsim.localization.cooperative import on_teammates
from fleetsim.localization.dead_reckoning import DeadReckoningFilter
from fleetsim.localization.ekf import EKFConfig, PoseEKF, UpdateReport
from fleetsim.localization.scan_landmarks import FeatureConfig, Features, extract_features
from fleetsim.core.pose import compose
from fleetsim.localization.motion import OdometryNoise

from fleetsim.sim.field import FieldErrors, dead_reckoning_model, filter_odometry, slip_variance

if TYPE_CHECKING:
    from fleetsim.sim.config import SimConfig

MODES = POSE_SOURCES
FILTER_US_KEPT = 10_000    # timings a Localizer keeps (80 kB, allocated once: a long run must not grow)


class RecentValues:
    """The latest ``capacity`` floats appended, in a float64 ring buffer allocated (and
    written, so its pages are resident) at construction: appending never allocates, so a
    run of any length holds the same memory. ``len()`` counts the kept values;
    :meth:`values` (and iteration) gives them oldest first."""

    def __init__(self, capacity: int):
        if capacity < 1:
            raise ValueError(f"capacity must be >= 1, got {capacity!r}")
        self._buf = np.full(capacity, np.nan)
        self._appended = 0

    @property
    def capacity(self) -> int:
        return len(self._buf)

    def append(self, value: float) -> None:
        self._buf[self._appended % len(self._buf)] = value
        self._appended += 1

    def __len__(self) -> int:
        return min(self._appended, len(self._buf))

    def values(self) -> np.ndarray:
        if self._appended <= len(self._buf):
            return self._buf[:self._appended].copy()
        k = self._appended % len(self._buf)
        return np.concatenate((self._buf[k:], self._buf[:k]))

    def __iter__(self):
        return iter(self.values().tolist())


@dataclass(frozen=True)
class PoseEstimate:
    """A robot's published pose: estimate and covariance in ``map`` plus, in EKF mode,
    what the update used (``correct`` associations scored with scan truth)."""

    pose: np.ndarray          # (3,)
    covariance: np.ndarray    # (3, 3); zeros in GRT mode
    features: int = 0
    associated: int = 0
    correct: int = 0
    nis: float = float("nan")
    nis_dof: int = 0
    stamp: float | None = None    # the time the pose is for (None: the observation's instant)


class PoseSource(Protocol):
    """What publishes each robot's pose in a :class:`~fleetsim.sim.world.World`: at reset, the
    first estimate of every robot; each step, one robot's estimate from its observation
    (odometry, scans; never their truth). ``filters`` holds the per-robot filters a
    cooperative layer may fuse into (empty for a source without any); ``mode_of`` names
    what a robot runs on. :class:`Localizer` is the built-in one (EKF, ground truth, dead
    reckoning; ``World(localization=...)`` is its short form)."""

    filters: dict

    def reset(self, robots, rng: np.random.Generator,
              field_rng: np.random.Generator | None = None) -> dict[str, PoseEstimate]: ...

    def step(self, robot, obs) -> PoseEstimate: ...

    def mode_of(self, robot: str) -> str: ...


class Localizer:
    """Pose sources of a fleet. ``mode`` is ``"grt"``, ``"ekf"`` or ``"dead-reckoning"`` for
    every robot, or a mapping robot name -> mode (robots not named use ``"grt"``).
    ``config`` (the world's :class:`~fleetsim.sim.config.SimConfig`) gives the odometry noise,
    the landmark features, the field errors the filters face (module docstring) and the
    control period, one scan period (dead reckoning integrates the gyro over it)."""

    def __init__(self, mode, landmarks, config: SimConfig, ekf: EKFConfig = EKFConfig(),
                 mask_teammates: bool = True):
        modes = set(mode.values()) if isinstance(mode, dict) else {mode}
        bad = modes - set(MODES)
        if bad:
            raise UnknownName(f"unknown localization mode(s) {sorted(bad)}; modes: {', '.join(MODES)}")
        self.mode = mode
        self.landmarks = landmarks        # the world's (scoring); filters use ``map_landmarks``
        self.map_landmarks = landmarks
        self.noise: OdometryNoise = config.odometry
        self.field: FieldErrors | None = config.field
        self.period_s = config.period_s
        lm = config.field.landmarks if config.field is not None else None
        self.ekf_config = ekf if lm is None else dataclasses.replace(ekf, max_range_m=min(ekf.max_range_m,
                                                                                           lm.max_range_m))
        self.feature_config: FeatureConfig = config.feature_config()
        self.mask_teammates = mask_teammates
        self.filters: dict[str, PoseEKF | DeadReckoningFilter] = {}
        self.robots: list = []             # the fleet, whose shared estimates mask features
        self._radii = np.zeros(0)          # their footprints' bounding radii
        # The estimates the fleet shares, one row per robot (:meth:`_share`): refreshed from the
        # filters and true poses when a pass over the fleet begins, a robot's row after its step.
        self._index: dict[str, int] = {}
        self._shared_x, self._shared_P = np.zeros((0, 3)), np.zeros((0, 3, 3))
        self._last_index = 0
        # wall time of predict + features + update per call, the latest FILTER_US_KEPT calls
        self.filter_us = RecentValues(FILTER_US_KEPT)

    def mode_of(self, robot: str) -> str:
        return self.mode.get(robot, "grt") if isinstance(self.mode, dict) else self.mode

    def reset(self, robots, rng: np.random.Generator,
              field_rng: np.random.Generator | None = None) -> dict[str, PoseEstimate]:
        """Start every filter at the true pose perturbed by its initial uncertainty;
        ``field_rng`` (with field errors) draws this episode's map error."""
        out = {}
        self.robots = list(robots)
        self._radii = np.array([r.type.footprint.bounding_radius() for r in self.robots])
        # shared rows only where a filter masks its teammates
        masks = self.mask_teammates and len(self.robots) > 1 and any(self.mode_of(r.name) == "ekf"
                                                                      for r in self.robots)
        self._index = {r.name: i for i, r in enumerate(self.robots)} if masks else {}
        self._shared_x, self._shared_P = np.zeros((len(self.robots), 3)), np.zeros((len(self.robots), 3, 3))
        self._last_index = len(self.robots)
        self.filters = {}
        self._last_u: dict[str, np.ndarray] = {}       # each filter's previous odometry increment (slip model)
        lm = self.field.landmarks if self.field is not None else None
        if lm is not None and lm.map_error_std_m > 0:
            moved = self.landmarks.xy + lm.map_error_std_m * field_rng.standard_normal(self.landmarks.xy.shape)
            self.map_landmarks = dataclasses.replace(self.landmarks, xy=moved)
        for r in robots:
            mode = self.mode_of(r.name)
            if mode in ("ekf", "dead-reckoning"):
                std = np.array(self.ekf_config.initial_std)
                start = r.pose + std * rng.standard_normal(3)
                if mode == "ekf":
                    f = PoseEKF(start, filter_odometry(self.noise, self.field, self.period_s), self.map_landmarks,
                                self.ekf_config, name=r.name)
                else:
                    f = DeadReckoningFilter(start, self.noise, dead_reckoning_model(self.field), std, name=r.name)
                self.filters[r.name] = f
                out[r.name] = PoseEstimate(f.x.copy(), f.P.copy())
            else:
                out[r.name] = PoseEstimate(r.pose, np.zeros((3, 3)))
        return out

    def step(self, robot, obs) -> PoseEstimate:
        """One cycle for ``robot`` given its new observation (scans + odometry)."""
        mode = self.mode_of(robot.name)
        i = self._index.get(robot.name)
        if i is not None:
            if i <= self._last_index:
                self._share(range(len(self.robots)))
            self._last_index = i
        if mode == "grt":
            return PoseEstimate(robot.pose, np.zeros((3, 3)))
        f = self.filters[robot.name]
        u = obs.odometry.increment
        slip = self.field.slip if self.field is not None else None
        extra = None if slip is None else slip_variance(slip, u, self._last_u.get(robot.name, u), self.period_s)
        self._last_u[robot.name] = u
        if mode == "dead-reckoning":
            f.predict(u, obs.odometry.gyro, self.period_s, extra)
            if i is not None:
                self._share((i,))
            return PoseEstimate(f.x.copy(), f.P.copy())
        t0 = time.perf_counter()
        if extra is None:
            f.predict(u)
        else:
            f.predict(u, extra)
        timing = self.field.timing if self.field is not None else None
        published = None
        if timing is not None:       # the scan's stamp: the prediction, before the update with it
            back = _since(u, obs.odometry.stamp - obs.scans[0].stamp, self.period_s)
            published = PoseEstimate(compose(f.x, _inverse(back)), f.P.copy(), stamp=obs.scans[0].stamp)
        feats = extract_features(list(obs.scans), list(obs.mounts), self.feature_config)
        if len(feats) and self.field is not None:
            feats = self._as_found(feats, obs, u)
        if self.mask_teammates and len(feats) and len(self.robots) > 1:
            feats = self._off_teammates(robot, f, feats)
        report = f.update(feats)
        lm = self.field.landmarks if self.field is not None else None
        if lm is not None and lm.map_error_std_m > 0 and len(report.pairs) >= 2:
            f.kf.P = map_floor(f.x, f.P, np.ascontiguousarray(self.map_landmarks.xy[report.pairs[:, 1]]),
                               float(lm.map_error_std_m))
        if i is not None:
            self._share((i,))
        self.filter_us.append((time.perf_counter() - t0) * 1e6)
        est = PoseEstimate(f.x.copy(), f.P.copy(), report.n_features, len(report.pairs),
                           self._score(report, feats, obs), report.nis, report.dof)
        if published is None:
            return est
        return dataclasses.replace(est, pose=published.pose, covariance=published.covariance, stamp=published.stamp)

    def _as_found(self, feats: Features, obs, u: np.ndarray) -> Features:
        """Field errors on the features: too few returns dropped, the map's survey error
        added to each covariance, and with scan timing each moved from its scan's
        time of its middle beam to the update's instant (module docstring)."""
        lm, timing = self.field.landmarks, self.field.timing
        if lm is not None:
            feats = feats.select(feats.beams[:, 1] - feats.beams[:, 0] + 1 >= lm.min_beams)
            feats = dataclasses.replace(feats, cov=feats.cov + lm.map_error_std_m ** 2 * np.eye(2))
        if timing is None or not len(feats):
            return feats
        stamp = np.array([sc.stamp for sc in obs.scans])[feats.scan]
        step = np.array([sc.time_increment for sc in obs.scans])[feats.scan]
        seen = stamp + 0.5 * (feats.beams[:, 0] + feats.beams[:, 1]) * step
        d = _since(u, obs.odometry.stamp - seen, self.period_s)           # (m, 3)
        c, s = np.cos(d[:, 2]), np.sin(d[:, 2])
        rot = np.stack([np.stack([c, s], -1), np.stack([-s, c], -1)], -2)   # R(-d_yaw) per feature
        xy = np.einsum("mij,mj->mi", rot, feats.xy - d[:, :2])
        cov = rot @ feats.cov @ np.swapaxes(rot, 1, 2)
        return dataclasses.replace(feats, xy=xy, cov=cov)

    def _share(self, rows) -> None:
        """Copy the estimates of robots ``rows`` (indices) into the shared rows (a robot's
        filter's, or its true pose where it has none). A World steps the fleet's
        pose sources in robot order after the physics and runs its hooks (which may fuse into
        the filters) after the pass, so refreshing every row when a pass begins (a robot's
        index not above the last one stepped) and a robot's row after its step gives every
        call the estimates the fleet holds at that moment."""
        for k in rows:
            r = self.robots[k]
            g = self.filters.get(r.name)
            if g is None:
                self._shared_x[k], self._shared_P[k] = r.pose, 0.0
            else:
                self._shared_x[k], self._shared_P[k] = g.x, g.P

    def _off_teammates(self, robot, f: PoseEKF, feats):
        """``feats`` without those that may lie on another fleet member (its shared estimate)."""
        others = np.arange(len(self.robots)) != self._index.get(robot.name, -1)
        on = on_teammates(feats.xy, feats.cov, f.x, f.P, self._shared_x[others], self._shared_P[others],
                          self._radii[others])
        return feats.select(~on) if on.any() else feats

    def _score(self, report: UpdateReport, feats, obs) -> int:
        """Associations whose feature's first, middle and last beams mostly hit the
        landmark's map object (scan truth; scoring only, after the update)."""
        if len(report.pairs) == 0:
            return 0
        return _count_correct(report.pairs, feats.scan, feats.beams, tuple(t.object for t in obs.truths),
                              self.landmarks.entry)


@nb.njit(cache=True)
def map_floor(x: np.ndarray, P: np.ndarray, lm_xy: np.ndarray, map_std_m: float) -> np.ndarray:
    """``P`` raised to at least the pose covariance that the map's survey error alone leaves
    after an update on the landmarks ``lm_xy`` (K >= 2, map frame): that error is the same
    in every scan of them, so averaging scans cannot take the estimate below it. A landmark
    moved by ``map_std_m`` per axis moves its (range, bearing) by ``A`` of its pose Jacobian
    ``H = [A | b]``; the floor is ``(sum_k H_k^T R_k^-1 H_k)^-1`` with ``R_k = map_std_m^2
    A_k A_k^T``, i.e. ``M_k = A_k^-1 H_k = [I | (-dy_k, dx_k)]`` (landmark offset from the
    robot), and ``P`` grows by the positive part of floor - P."""
    k = lm_xy.shape[0]
    info = np.zeros((3, 3))
    info[0, 0] = info[1, 1] = k
    for j in range(k):
        m0, m1 = x[1] - lm_xy[j, 1], lm_xy[j, 0] - x[0]           # A^-1 b = (-dy, dx)
        info[0, 2] += m0
        info[1, 2] += m1
        info[2, 2] += m0 * m0 + m1 * m1
    info[2, 0], info[2, 1] = info[0, 2], info[1, 2]
    if not np.linalg.det(info) > 1e-9 * k ** 3:
        return P
    w, v = np.linalg.eigh(map_std_m ** 2 * np.linalg.inv(info) - P)
    if w.max() <= 0:
        return P
    out = P + (v * np.maximum(w, 0.0)) @ v.T
    return 0.5 * (out + out.T)


def _since(u: np.ndarray, dt, period_s: float) -> np.ndarray:
    """The motion over the last ``dt`` (a number, or (m,) of them) of a period whose odometry
    increment is ``u`` (constant velocity): the period's end pose in the frame of the pose
    ``dt`` before it, (3,) or (m, 3)."""
    frac = np.clip(np.asarray(dt, float) / period_s, 0.0, 1.0)
    p0 = (1.0 - frac)[..., None] * u
    c, s = np.cos(p0[..., 2]), np.sin(p0[..., 2])
    dx, dy = u[0] - p0[..., 0], u[1] - p0[..., 1]
    return np.stack([c * dx + s * dy, -s * dx + c * dy, frac * u[2]], axis=-1)


def _inverse(d: np.ndarray) -> np.ndarray:
    c, s = np.cos(d[2]), np.sin(d[2])
    return np.array([-c * d[0] - s * d[1], s * d[0] - c * d[1], -d[2]])


@nb.njit(cache=True)
def _count_correct(pairs, scan, beams, objects, entry) -> int:
    """Pairs (feature, landmark) where >= 2 of the feature's first, middle and last beams
    hit the landmark's map object (``objects``: per scan, the hit object id of each beam)."""
    n = 0
    for k in range(pairs.shape[0]):
        f, lm = pairs[k, 0], pairs[k, 1]
        hit = objects[scan[f]]
        lo, hi = beams[f, 0], beams[f, 1]
        n += (hit[lo] == entry[lm]) + (hit[(lo + hi) // 2] == entry[lm]) + (hit[hi] == entry[lm]) >= 2
    return n
