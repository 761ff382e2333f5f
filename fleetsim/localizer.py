"""Each robot's pose source: ground truth (GRT) or its own EKF (thesis §6.4, §6.7).

In EKF mode a robot's filter predicts with its odometry increment and updates with the
pole and corner features of its own scans against the world's map landmarks. Fleet members
share their estimates (GRT robots their true pose), and with ``mask_teammates`` (default)
a feature that may lie on one of them is no landmark candidate
(:func:`localization.cooperative.on_teammates`): a round robot looks like a column to the
extractor, and a drifting robot that matched one locked onto a pose 1.5 m off (corridor
scenario, seed 6). Scan truth is used only afterwards, to score how many associations were
right.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numba as nb
import numpy as np

from localization.cooperative import on_teammates
from localization.ekf import EKFConfig, PoseEKF, UpdateReport
from localization.features import FeatureConfig, extract_features
from localization.motion import OdometryNoise

MODES = ("grt", "ekf")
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


class Localizer:
    """Pose sources of a fleet. ``mode`` is ``"grt"`` or ``"ekf"`` for every robot, or a
    mapping robot name -> mode (robots not named use ``"grt"``)."""

    def __init__(self, mode, landmarks, odometry_noise: OdometryNoise,
                 ekf: EKFConfig = EKFConfig(), features: FeatureConfig = FeatureConfig(),
                 mask_teammates: bool = True):
        modes = set(mode.values()) if isinstance(mode, dict) else {mode}
        bad = modes - set(MODES)
        if bad:
            raise ValueError(f"unknown localization mode(s) {sorted(bad)}; modes: {', '.join(MODES)}")
        self.mode = mode
        self.landmarks = landmarks
        self.noise = odometry_noise
        self.ekf_config = ekf
        self.feature_config = features
        self.mask_teammates = mask_teammates
        self.filters: dict[str, PoseEKF] = {}
        self.robots: list = []             # the fleet, whose shared estimates mask features
        self._radii = np.zeros(0)          # their footprints' bounding radii
        # wall time of predict + features + update per call, the latest FILTER_US_KEPT calls
        self.filter_us = RecentValues(FILTER_US_KEPT)

    def mode_of(self, robot: str) -> str:
        return self.mode.get(robot, "grt") if isinstance(self.mode, dict) else self.mode

    def reset(self, robots, rng: np.random.Generator) -> dict[str, PoseEstimate]:
        """Start every filter at the true pose perturbed by its initial uncertainty."""
        out = {}
        self.robots = list(robots)
        self._radii = np.array([r.type.footprint.bounding_radius() for r in self.robots])
        for r in robots:
            if self.mode_of(r.name) == "ekf":
                std = np.array(self.ekf_config.initial_std)
                start = r.pose + std * rng.standard_normal(3)
                self.filters[r.name] = PoseEKF(start, self.noise, self.landmarks, self.ekf_config, name=r.name)
                out[r.name] = PoseEstimate(self.filters[r.name].x.copy(), self.filters[r.name].P.copy())
            else:
                out[r.name] = PoseEstimate(r.pose, np.zeros((3, 3)))
        return out

    def step(self, robot, obs) -> PoseEstimate:
        """One cycle for ``robot`` given its new observation (scans + odometry)."""
        if self.mode_of(robot.name) == "grt":
            return PoseEstimate(robot.pose, np.zeros((3, 3)))
        f = self.filters[robot.name]
        t0 = time.perf_counter()
        f.predict(obs.odometry.increment)
        feats = extract_features(list(obs.scans), list(obs.mounts), self.feature_config)
        if self.mask_teammates and len(feats) and len(self.robots) > 1:
            feats = self._off_teammates(robot, f, feats)
        report = f.update(feats)
        self.filter_us.append((time.perf_counter() - t0) * 1e6)
        return PoseEstimate(f.x.copy(), f.P.copy(), report.n_features, len(report.pairs),
                            self._score(report, feats, obs), report.nis, report.dof)

    def _off_teammates(self, robot, f: PoseEKF, feats):
        """``feats`` without those that may lie on another fleet member (its shared estimate)."""
        others = [i for i, r in enumerate(self.robots) if r is not robot]
        poses = np.empty((len(others), 3))
        covs = np.zeros((len(others), 3, 3))
        for k, i in enumerate(others):
            r = self.robots[i]
            g = self.filters.get(r.name)
            if g is None:
                poses[k] = r.pose
            else:
                poses[k], covs[k] = g.x, g.P
        radii = self._radii[others]
        on = on_teammates(feats.xy, feats.cov, f.x, f.P, poses, covs, radii)
        return feats.select(~on) if on.any() else feats

    def _score(self, report: UpdateReport, feats, obs) -> int:
        """Associations whose feature's first, middle and last beams mostly hit the
        landmark's map object (scan truth; scoring only, after the update)."""
        if len(report.pairs) == 0:
            return 0
        return _count_correct(report.pairs, feats.scan, feats.beams, tuple(t.object for t in obs.truths),
                              self.landmarks.entry)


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
