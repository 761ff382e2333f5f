"""The oracle detector of cooperative localization: the true relative positions of the robots
an observer can see, plus calibrated noise.

``"oracle"`` (:class:`OracleDetector`) — separates detector errors from fusion errors:
the *true* relative position of every robot the observer can see, plus Gaussian noise of
the covariance it reports (so the hypotheses are calibrated). Visible (the thesis'
evaluation rule, docs/design.md, the one of :func:`fleetsim.detector.evaluation.metrics.visible_robots`): the
centre inside the observer's 224 x 224 grid at 0.05 m (a pixel of it, about
``|x|, |y| <= 5.6 m`` in its base frame) and at least 5 beams of its current fused scan
on the robot (scan truth is used for this only). Noise std
``sigma(d) = 0.05 m + 0.01 d`` per axis at range ``d``: a mean error of ~0.1 m at 3 m,
the thesis' CLS position error (0.088-0.105 m, §6.5). A visible robot is reported with
probability ``detection_rate`` (0.9); ``false_positive_rate`` hypotheses per scan (Poisson
mean, default 0) of a random fleet class appear uniformly inside the grid.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleetsim.core.errors import UsageError
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig
from fleetsim.detector.evaluation.metrics import MIN_BEAMS
from fleetsim.detector.evaluation.metrics import visible_robots as detector_visible
from fleetsim.core.detector import Detector, DetectorInfo
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.pose import relative_pose
from fleetsim.sim.world import World

GRID_HALF_M = THESIS.half_extent_m   # 5.6 m: where the oracle's false positives lie
ORACLE_STREAM = 1            # the oracle's random stream: default_rng([seed, ORACLE_STREAM])


@dataclass(frozen=True)
class OracleConfig:
    """Noise, detection rate and false positives of the oracle detector (module docstring)."""

    sigma_m: float = 0.05               # position std per axis at zero range
    sigma_per_m: float = 0.01           # growth of the std with range (m per m)
    detection_rate: float = 0.9         # chance that a visible robot is reported in a scan
    false_positive_rate: float = 0.0    # mean false hypotheses per observer and scan
    min_beams: int = MIN_BEAMS

    def __post_init__(self):
        if not (self.sigma_m > 0 and self.sigma_per_m >= 0):
            raise UsageError(f"OracleConfig: need sigma_m > 0 and sigma_per_m >= 0, got {self}")
        if not 0 <= self.detection_rate <= 1:
            raise UsageError(f"OracleConfig: detection_rate must be in [0, 1], got {self.detection_rate!r}")
        if not self.false_positive_rate >= 0:
            raise UsageError(f"OracleConfig: false_positive_rate must be >= 0, got {self.false_positive_rate!r}")
        if self.min_beams < 1:
            raise UsageError(f"OracleConfig: min_beams must be >= 1, got {self.min_beams!r}")

    def covariance(self, rng_m: float) -> np.ndarray:
        return np.eye(2) * (self.sigma_m + self.sigma_per_m * rng_m) ** 2


def visible_robots(world: World, observer: str, grid: GridConfig | None = THESIS,
                   min_beams: int = MIN_BEAMS) -> list[tuple[str, np.ndarray]]:
    """Fleet members ``observer`` can see now: ``(name, true position in its base frame)``,
    in fleet order, by the metrics' visibility rule (:func:`fleetsim.detector.evaluation.metrics.visible_robots`:
    the centre inside ``grid``, at least ``min_beams`` beams of the current fused scan on
    the robot; scan truth decides the beams)."""
    me = world.robot(observer)
    others = [r for r in world.robots if r.name != observer]
    rel = np.array([relative_pose(me.pose, r.pose)[:2] for r in others]).reshape(-1, 2)
    seen = detector_visible(world.observations[observer].fused_truth.object, [r.id for r in others], rel,
                            grid, min_beams)
    return [(r.name, xy) for r, xy, ok in zip(others, rel, seen) if ok]


class OracleDetector(Detector):
    """The oracle of one observer: true relative positions of the robots it can see plus
    calibrated noise (module docstring), as a :class:`~fleetsim.core.detector.Detector`.
    It reads the world's truth, not the scan or the pose it is given; the observers of one
    fleet share ``rng``, so a run draws the same numbers as long as they step in the same
    order. ``last_sources``: the robot each hypothesis of the last step really came from
    (``None`` for a false positive; for scoring only)."""

    def __init__(self, world: World, observer: str, config: OracleConfig, rng: np.random.Generator):
        self.world, self.observer = world, observer
        self.config = config
        self.rng = rng
        self.classes = sorted({r.type.name for r in world.robots})
        self.last_sources: list[str | None] = []

    @property
    def info(self) -> DetectorInfo:
        """The fleet's classes; no map, one scan at a time, no weights; covariances the
        noise's own."""
        return DetectorInfo(tuple(self.classes), covariance="true")

    def reset(self) -> None:
        """Nothing to forget: the oracle has no state."""

    def step(self, scan=None, pose=None, stamp: float | None = None) -> list[RelativeDetection]:
        """Hypotheses of the observer now, stamped with the world's time."""
        cfg, rng, w, observer = self.config, self.rng, self.world, self.observer
        out, self.last_sources = [], []
        for name, rel in visible_robots(w, observer, min_beams=cfg.min_beams):
            if rng.random() >= cfg.detection_rate:
                continue
            cov = cfg.covariance(float(np.hypot(*rel)))
            xy = rel + np.sqrt(cov[0, 0]) * rng.standard_normal(2)
            out.append(RelativeDetection(w.robot(name).type.name, xy, cov, 1.0, w.time, observer))
            self.last_sources.append(name)
        for _ in range(rng.poisson(cfg.false_positive_rate)):
            xy = rng.uniform(-GRID_HALF_M, GRID_HALF_M, 2)
            cls = self.classes[rng.integers(len(self.classes))]
            out.append(RelativeDetection(cls, xy, cfg.covariance(float(np.hypot(*xy))), 1.0, w.time, observer))
            self.last_sources.append(None)
        return out


def seen_robots(world: World, observer: str) -> list[tuple[str, np.ndarray]]:
    """Fleet members with at least one beam of ``observer``'s current fused scan on them:
    ``(name, true position in its base frame)``, in fleet order (scan truth)."""
    return visible_robots(world, observer, grid=None, min_beams=1)
