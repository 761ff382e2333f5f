"""The fleet runner of cooperative localization: simulator, detectors and the cooperative layer.

Per control period (:func:`run_coop`): the world steps (every robot's EKF predicts on its
odometry and updates on its own map landmarks), every robot's detector turns its fused
360° scan into :class:`~localization.RelativeDetection` hypotheses, and
:class:`~fleetsim.localization.cooperative.CooperativeLocalizer` associates them with fleet members
and fuses the accepted ones into the detected robots' filters. Truth is logged beside the
estimates for scoring only (:mod:`fleetsim.coop_metrics`).

Detectors:

* ``"oracle"`` (:class:`OracleDetector`) — separates detector errors from fusion errors:
  the *true* relative position of every robot the observer can see, plus Gaussian noise of
  the covariance it reports (so the hypotheses are calibrated). Visible (the thesis'
  evaluation rule, docs/design.md): the centre inside the observer's 224 x 224 grid at 0.05 m
  (``|x|, |y| <= 5.6 m`` in its base frame) and at least 5 beams of its current fused scan
  on the robot (scan truth is used for this only). Noise std
  ``sigma(d) = 0.05 m + 0.01 d`` per axis at range ``d``: a mean error of ~0.1 m at 3 m,
  the thesis' CLS position error (0.088-0.105 m, §6.5). A visible robot is reported with
  probability ``detection_rate`` (0.9); ``false_positive_rate`` hypotheses per scan (Poisson
  mean, default 0) of a random fleet class appear uniformly inside the grid.
* ``"learned"`` — the best shipped learned detector, one per robot: CLS-POINTS
  (:func:`points_detector`: ``fleetsim.detector.points_detector.PointsDetector`` with its EKF weights
  behind a class tracker), chosen by ``fleetsim bench detection``, where it leads the gated
  CLS on every figure. Sources are decided, and the layer runs with reciprocity, as for
  ``"cls"``; ``weights`` are CLS-POINTS weights ('shipped': ``cls-points-ekf.pt``).
* ``"cls"`` — ``fleetsim.detector.online.OnlineDetector`` (thesis CLS network), one per robot,
  fed with the fused scan and the robot's EKF pose. A hypothesis *comes from* the fleet
  member with at least one beam of the observer's fused scan on it whose footprint's
  bounding circle, padded by ``SOURCE_MARGIN_M``, holds it (the nearest centre if
  several); else it is a false positive (scoring only). Identity, not accuracy: a
  hypothesis on the visible face of a 0.92 m long robot can lie 0.6 m from its centre and
  still comes from it; its position error shows in the RMSE and NEES. The oracle's
  visibility rule (5 beams, centre inside the grid) decides what the oracle reports, not
  where a learned hypothesis came from: the network answers to a robot's first beams and
  to the part of it inside the grid too (up to 2026-12-14 the rule was used here as well,
  and about half of the learned detector's "wrong" associations in ``corridor-twins``
  were hypotheses inside the padded footprint of the robot they were fused into, which the
  oracle's rule did not count as visible).
  The fleet's detectors run with the free-space check (:mod:`fleetsim.detector.free_space`): a
  hypothesis the observer's scan sees through is dropped before association and counted
  as rejected ``seen_through``; and the layer runs with ``CoopConfig(reciprocity=True)``
  (unless a ``coop`` config is given): two robots' detections of each other must agree.
  ``"shipped"`` weights are
  :data:`FLEET_CLASSIFIER`, the CLS trained on DYN-MAP-gated input and run behind that gate
  (thesis §6.10, §7.3): on the lab's validation episodes its F1 is 0.50 against 0.06 for the
  ungated shipped CLS (``detector/weights/*.operating.json``). Imported lazily.
* ``"geom"`` — the classical footprint-fit detector (``fleetsim.detector.geom``, points on the static
  map removed) behind a class tracker (``fleetsim.detector.tracking``), one per robot (:func:`geom_detector`):
  in ``fleetsim bench detection`` 93.65% precision, 97.35% recall, 0.027 m in the warehouse
  against the CLS's 43.43 / 96.15 / 0.251 m. Its covariance is geom's uncalibrated default
  (0.15 m per axis; its NEES there 0.23, conservative). Sources are decided, and the layer
  runs with reciprocity, as for ``"cls"``.

A scenario may name its observers (``warehouse-mixed``: the map-localized robots): only their
detectors run. Its world comes with the scenario's preset and pose sources
(:func:`make_world`).

The same seed gives the same run for every fusion rule: the world's random stream does not
depend on the estimates (robots steer on their true poses), and the oracle draws from its
own stream.
"""
from __future__ import annotations

import dataclasses
import multiprocessing
from collections import Counter
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from fleetsim.localization.messages import RelativeDetection
from fleetsim.localization.cooperative import CoopConfig, CooperativeLocalizer
from fleetsim.localization.motion import ODOMETRY_PROFILES, relative_pose

from fleetsim.config import preset
from fleetsim.progress import steps as progress_steps
from fleetsim.scenarios import RouteFollower, Scenario
from fleetsim.world import World

DETECTORS = ("oracle", "learned", "cls", "geom")
GRID_HALF_M = 5.6            # half of the thesis' 224 x 0.05 m grid (§4.2)
MIN_BEAMS = 5                # beams on a robot for it to count as visible (docs/design.md)
SOURCE_MARGIN_M = 0.25       # a learned hypothesis comes from a robot whose footprint it lies in, padded by this
FLEET_CLASSIFIER = "cls-pre-dyn-map-ekf.pt"   # the learned detector's "shipped" weights (module docstring)
ORACLE_STREAM = 1            # the oracle's random stream: default_rng([seed, ORACLE_STREAM])


@dataclass(frozen=True)
class OracleConfig:
    """Noise, detection rate and false positives of the oracle detector (module docstring)."""

    sigma_m: float = 0.05               # position std per axis at zero range
    sigma_per_m: float = 0.01           # growth of the std with range (m per m)
    detection_rate: float = 0.9         # chance that a visible robot is reported in a scan
    false_positive_rate: float = 0.0    # mean false hypotheses per observer and scan
    grid_half_m: float = GRID_HALF_M
    min_beams: int = MIN_BEAMS

    def __post_init__(self):
        if not (self.sigma_m > 0 and self.sigma_per_m >= 0 and self.grid_half_m > 0):
            raise ValueError(f"OracleConfig: need sigma_m > 0, sigma_per_m >= 0, grid_half_m > 0, got {self}")
        if not 0 <= self.detection_rate <= 1:
            raise ValueError(f"OracleConfig: detection_rate must be in [0, 1], got {self.detection_rate!r}")
        if not self.false_positive_rate >= 0:
            raise ValueError(f"OracleConfig: false_positive_rate must be >= 0, got {self.false_positive_rate!r}")
        if self.min_beams < 1:
            raise ValueError(f"OracleConfig: min_beams must be >= 1, got {self.min_beams!r}")

    def covariance(self, rng_m: float) -> np.ndarray:
        return np.eye(2) * (self.sigma_m + self.sigma_per_m * rng_m) ** 2


def visible_robots(world: World, observer: str, grid_half_m: float = GRID_HALF_M,
                   min_beams: int = MIN_BEAMS) -> list[tuple[str, np.ndarray]]:
    """Fleet members ``observer`` can see now: ``(name, true position in its base frame)``,
    in fleet order (the rule of the module docstring; scan truth decides the beams)."""
    me = world.robot(observer)
    hits = world.observations[observer].fused_truth.object
    out = []
    for r in world.robots:
        if r.name == observer:
            continue
        rel = relative_pose(me.pose, r.pose)[:2]
        if np.all(np.abs(rel) <= grid_half_m) and int(np.sum(hits == r.id)) >= min_beams:
            out.append((r.name, rel))
    return out


class OracleDetector:
    """True relative positions of visible robots plus calibrated noise (module docstring)."""

    def __init__(self, world: World, config: OracleConfig, rng: np.random.Generator):
        self.world = world
        self.config = config
        self.rng = rng
        self.classes = sorted({r.type.name for r in world.robots})

    def step(self, observer: str) -> list[tuple[RelativeDetection, str | None]]:
        """Hypotheses of ``observer`` now, each with the robot it really came from (``None``
        for a false positive; for scoring only)."""
        cfg, rng, w = self.config, self.rng, self.world
        out = []
        for name, rel in visible_robots(w, observer, cfg.grid_half_m, cfg.min_beams):
            if rng.random() >= cfg.detection_rate:
                continue
            cov = cfg.covariance(float(np.hypot(*rel)))
            xy = rel + np.sqrt(cov[0, 0]) * rng.standard_normal(2)
            out.append((RelativeDetection(w.robot(name).type.name, xy, cov, 1.0, w.time, observer), name))
        for _ in range(rng.poisson(cfg.false_positive_rate)):
            xy = rng.uniform(-cfg.grid_half_m, cfg.grid_half_m, 2)
            cls = self.classes[rng.integers(len(self.classes))]
            out.append((RelativeDetection(cls, xy, cfg.covariance(float(np.hypot(*xy))), 1.0, w.time, observer), None))
        return out


def fleet_detector(world: World, observer: str, weights: str | Path = "shipped", online=None):
    """The learned detector of ``observer``: the CLS of ``weights`` ('shipped':
    :data:`FLEET_CLASSIFIER`) behind the gate it was trained behind, reading ``world``'s static
    map, with the free-space check; reset. ``online``: the ``OnlineDetector`` class (imported
    here by default). ``WeightsError`` (a ValueError) names a bad file."""
    if online is None:
        from fleetsim.detector.online import OnlineDetector as online
    grid = world.map_grid         # the static map, for a pre-processing stage that reads it (DYN-MAP)
    if str(weights) == "shipped":
        from fleetsim.detector.weights import SHIPPED_DIR
        weights = SHIPPED_DIR / FLEET_CLASSIFIER
    d = online.load(weights, model="cls", localization="ekf", observer=observer, free_space=True,
                    occupancy=(grid.data, grid.origin, grid.resolution),
                    range_max=world.robots[0].scanners[0].config.range_max_m)
    d.reset()
    return d


def geom_detector(world: World, observer: str):
    """The classical detector of ``observer``: ``fleetsim.detector.geom``'s footprint fits on its fused
    scan, points on ``world``'s static map removed, behind a ``fleetsim.detector.tracking`` class tracker."""
    from fleetsim.detector.geom import GeomDetector
    from fleetsim.detector.tracking import TrackedDetector
    grid = world.map_grid
    return TrackedDetector(GeomDetector(occupancy=(grid.data, grid.origin, grid.resolution), observer=observer))


def points_detector(world: World, observer: str, weights: str | Path = "shipped"):
    """CLS-POINTS for ``observer`` (EKF weights, ``world``'s static map for its map channel)
    behind a ``fleetsim.detector.tracking`` class tracker with its class list."""
    from fleetsim.detector.points_detector import PointsDetector
    from fleetsim.detector.tracking import TrackedDetector
    grid = world.map_grid
    det = PointsDetector.load(weights, "ekf", occupancy=(grid.data, grid.origin, grid.resolution), observer=observer)
    return TrackedDetector(det, classes=det.classes)


class ScanDetectors:
    """One detector per robot reading its fused scan: ``"learned"`` (:func:`points_detector`,
    CLS-POINTS), ``"cls"`` (:func:`fleet_detector`, the gated thesis CLS) or ``"geom"``
    (:func:`geom_detector`); ``weights`` are the learned model's."""

    def __init__(self, world: World, weights: str | Path = "shipped", kind: str = "learned", observers=None):
        if kind not in ("learned", "cls", "geom"):
            raise ValueError(f"ScanDetectors: kind must be 'learned', 'cls' or 'geom', got {kind!r}")
        self.world = world
        self.seen_through = 0        # hypotheses the detectors dropped: the scan sees through them
        self._reach = {r.name: r.type.footprint.bounding_radius() + SOURCE_MARGIN_M for r in world.robots}
        make = {"geom": lambda name: geom_detector(world, name),
                "learned": lambda name: points_detector(world, name, weights),
                "cls": lambda name: fleet_detector(world, name, weights)}[kind]
        self.detectors = {name: make(name) for name in (world.robot_names if observers is None else observers)}

    def step(self, observer: str) -> list[tuple[RelativeDetection, str | None]]:
        w = self.world
        obs = w.observations[observer]
        d = self.detectors[observer]
        hyps = d.step(obs.fused, pose=obs.estimate.pose, stamp=w.time)
        self.seen_through += len(getattr(d, "last_seen_through", ()))      # geom has no free-space check
        out = []
        for det in hyps:
            if not det.observer:
                det = dataclasses.replace(det, observer=observer, frame_id="")
            out.append((det, self._source(observer, det)))
        return out

    def _source(self, observer: str, det: RelativeDetection) -> str | None:
        """The robot ``det`` comes from (module docstring; scoring only), or None."""
        if det.xy.shape != (2,) or not np.all(np.isfinite(det.xy)):
            return None
        best, best_d = None, np.inf
        for name, rel in seen_robots(self.world, observer):
            d = float(np.hypot(*(rel - det.xy)))
            if d <= self._reach[name] and d < best_d:
                best, best_d = name, d
        return best


def seen_robots(world: World, observer: str) -> list[tuple[str, np.ndarray]]:
    """Fleet members with at least one beam of ``observer``'s current fused scan on them:
    ``(name, true position in its base frame)``, in fleet order (scan truth)."""
    return visible_robots(world, observer, grid_half_m=np.inf, min_beams=1)


@dataclass
class CoopRun:
    """One seeded run: per step ``t`` (T,), and per robot (R = ``robots``) the true pose
    ``truth`` (R, T, 3), the estimate ``estimate`` (R, T, 3) and its covariance ``covariance``
    (R, T, 3, 3) in ``map`` after fusion, and the map landmarks its own EKF associated
    ``associated`` (R, T); hypothesis and association counts over the run (``wrong``: accepted
    into another robot than the one they came from; ``wrong_false_positive`` of them came from
    no robot at all, the rest from another fleet member)."""

    scenario: str
    detector: str
    fusion: str
    seed: int
    robots: list[str]
    target: str | tuple[str, ...] | None
    t: np.ndarray
    truth: np.ndarray
    estimate: np.ndarray
    covariance: np.ndarray
    associated: np.ndarray
    hypotheses: int = 0
    accepted: int = 0
    wrong: int = 0
    wrong_false_positive: int = 0    # of ``wrong``: hypotheses that came from no fleet member
    rejected: Counter = field(default_factory=Counter)
    in_view_steps: dict[str, int] = field(default_factory=dict)   # steps in which someone saw each robot
    first_view_step: dict[str, int] = field(default_factory=dict)  # the first such step (robots ever seen)


def make_world(scn: Scenario, seed: int, odometry: str = "nominal", range_noise_std_m: float | None = None) -> World:
    """The scenario's world under its preset, every robot on the scenario's pose source (its
    own EKF unless the scenario says otherwise), odometry noise by profile name, the
    scanners' range noise replaced when ``range_noise_std_m`` is given."""
    if odometry not in ODOMETRY_PROFILES:
        raise ValueError(f"unknown odometry profile {odometry!r}; profiles: {', '.join(ODOMETRY_PROFILES)}")
    config = preset(scn.preset, odometry=ODOMETRY_PROFILES[odometry])
    if range_noise_std_m is not None:
        config = config.replace(scanner=dataclasses.replace(config.scanner, range_noise_std_m=range_noise_std_m))
    return World(scn.world, scn.fleet, config, autopilot=scn.autopilot, localization=scn.localization, seed=seed)


def run_coop(scn: Scenario, detector: str = "oracle", fusion: str = "ci", seed: int = 0, *,
             odometry: str = "nominal", range_noise_std_m: float | None = None,
             oracle: OracleConfig = OracleConfig(), coop: CoopConfig | None = None,
             weights: str | Path = "shipped", gif: str | Path | None = None, gif_every: int = 5,
             progress: bool = False) -> CoopRun:
    """Run ``scn`` once (see the module docstring); ``weights`` are the learned detector's
    (``"shipped"`` or a file). With ``gif``, write an animation with every robot's 2-sigma
    covariance ellipse and the step's hypotheses (accepted: line from the observer's
    estimate; rejected: red cross)."""
    if detector not in DETECTORS:
        raise ValueError(f"unknown detector {detector!r}; detectors: {', '.join(DETECTORS)}")
    if coop is None:        # a real detector's clutter: mutual detections must agree (module docstring)
        coop = CoopConfig(reciprocity=detector != "oracle")
    coop = dataclasses.replace(coop, fusion=fusion)
    world = make_world(scn, seed, odometry, range_noise_std_m)
    observers = list(scn.observers) if scn.observers is not None else world.robot_names
    if detector == "oracle":
        det = OracleDetector(world, oracle, np.random.default_rng([seed, ORACLE_STREAM]))
    else:
        det = ScanDetectors(world, weights, detector, observers)
    layer = CooperativeLocalizer({r.name: r.type.name for r in world.robots}, coop)
    followers = {name: RouteFollower(route) for name, route in scn.routes.items()}
    filters = world.localizer.filters
    names = world.robot_names
    n = int(round(scn.seconds / world.period_s))
    truth, est, cov = np.empty((len(names), n, 3)), np.empty((len(names), n, 3)), np.empty((len(names), n, 3, 3))
    run = CoopRun(scn.name, detector, fusion, seed, names, scn.target, np.empty(n), truth, est, cov,
                  np.zeros((len(names), n), np.int64), in_view_steps=dict.fromkeys(names, 0))
    frames = []
    for k in progress_steps(n, f"{scn.name} {fusion} seed {seed}", progress):
        commands = {name: f.command(world.robot(name).pose) for name, f in followers.items()}
        world.step(commands)
        pairs = [p for name in observers for p in det.step(name)]
        hyps = [h for h, _ in pairs]
        report = layer.step(filters, hyps, world.time)
        for seen in {s for _, s in pairs if s is not None}:
            run.in_view_steps[seen] += 1
            run.first_view_step.setdefault(seen, k)
        run.hypotheses += len(hyps)
        run.accepted += len(report.accepted)
        sources = [pairs[a.index][1] for a in report.accepted]
        run.wrong += sum(src != a.target for src, a in zip(sources, report.accepted))
        run.wrong_false_positive += sum(src is None for src in sources)
        run.rejected.update(report.counts())
        run.t[k] = world.time
        for i, name in enumerate(names):
            f = filters[name]
            truth[i, k], est[i, k], cov[i, k] = world.robot(name).pose, f.x, f.P
            obs = world.observations[name]
            run.associated[i, k] = obs.estimate.associated
            obs.estimate = dataclasses.replace(obs.estimate, pose=f.x.copy(), covariance=f.P.copy(), stamp=None)
        if gif and k % gif_every == 0:
            frames.append(_frame(world, hyps, report))
    if isinstance(det, ScanDetectors):     # what the detectors' free-space check dropped
        run.hypotheses += det.seen_through
        run.rejected["seen_through"] += det.seen_through
    if gif:
        from fleetsim.render import write_gif
        write_gif(frames, gif, 1.0 / (gif_every * world.period_s))
    return run


def run_seeds(scn: Scenario, detector: str, fusion: str, seeds, workers: int = 1, progress: bool = False,
              gif: str | Path | None = None, **kw) -> list[CoopRun]:
    """:func:`run_coop` for each seed (keywords passed on; ``gif`` animates the first), in
    seed order; with ``workers > 1`` on a pool of spawned processes (a run depends on its
    seed only, so the runs are the same either way)."""
    seeds = list(seeds)
    if workers < 1:
        raise ValueError(f"workers must be >= 1, got {workers}")
    jobs = [dict(kw, seed=s, gif=gif if i == 0 else None) for i, s in enumerate(seeds)]
    if workers == 1 or len(seeds) == 1:
        return [run_coop(scn, detector, fusion, progress=progress, **j) for j in jobs]
    with ProcessPoolExecutor(min(workers, len(seeds)), mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = [pool.submit(run_coop, scn, detector, fusion, **j) for j in jobs]
        for _ in tqdm(as_completed(futures), total=len(futures), desc=f"{scn.name} {fusion}",
                      unit="run", disable=not progress):
            pass
        return [f.result() for f in futures]


def _frame(world: World, hyps: list[RelativeDetection], report) -> np.ndarray:
    from fleetsim.render import fleet_frame

    accepted = {a.index for a in report.accepted}

    def overlay(ax):
        for i, h in enumerate(hyps):
            if h.problem() is not None or h.observer not in world.observations:
                continue
            o = world.observations[h.observer].estimate.pose
            c, s = np.cos(o[2]), np.sin(o[2])
            p = o[:2] + np.array([c * h.xy[0] - s * h.xy[1], s * h.xy[0] + c * h.xy[1]])
            if i in accepted:
                ax.plot([o[0], p[0]], [o[1], p[1]], "-", color="tab:green", lw=0.8)
                ax.plot(*p, "o", color="tab:green", ms=3)
            else:
                ax.plot(*p, "x", color="tab:red", ms=5)

    return fleet_frame(world, overlay=overlay)
