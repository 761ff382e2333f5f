"""The fleet runner of cooperative localization: simulator, detectors and the cooperative layer.

Per control period (:func:`run_coop`): the world steps (every robot's EKF predicts on its
odometry and updates on its own map landmarks), every robot's detector turns its fused
360° scan into :class:`~fleetsim.core.messages.RelativeDetection` hypotheses, and
:class:`~fleetsim.localization.cooperative.CooperativeLocalizer` associates them with fleet members
and fuses the accepted ones into the detected robots' filters. Truth is logged beside the
estimates for scoring only (:mod:`fleetsim.coop.metrics`).

Detectors (``DETECTORS``): ``"oracle"`` (:mod:`fleetsim.coop.oracle`), and ``"learned"``,
``"cls"`` and ``"geom"``, which read each robot's scans (:mod:`fleetsim.coop.detectors`).

A scenario may name its observers (``warehouse-mixed``: the map-localized robots): only their
detectors run. Its world comes with the scenario's preset and pose sources
(:func:`make_world`); a learned detector whose input spans several scans
(:mod:`fleetsim.data.scan_rate`) gets its world at the scan rate it was trained at (read from
its info, :func:`fleetsim.coop.detectors.detector_info`, before the world is built), and the
run records both rates (``CoopRun.scan_hz``, ``CoopRun.trained_scan_hz``).

The same seed gives the same run for every fusion rule: the world's random stream does not
depend on the estimates (robots steer on their true poses), and the oracle draws from its
own stream.
"""
from __future__ import annotations

import dataclasses
from collections import Counter
from concurrent.futures import as_completed
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from tqdm import tqdm

from fleetsim.coop import DETECTORS  # noqa: F401  (re-exported)
from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.coop.detectors import ScanDetectors, detector_info
from fleetsim.coop.oracle import ORACLE_STREAM, OracleConfig
from fleetsim.coop.scenarios import RouteFollower, Scenario
from fleetsim.localization.cooperative import CoopConfig, CooperativeLocalizer
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.pose import relative_pose
from fleetsim.data.scan_rate import trained_rate
from fleetsim.pool import spawn_pool
from fleetsim.progress import steps as progress_steps
from fleetsim.sim.world import World

GIF_SPEEDUP = 4.0            # animations play at 4x real time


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
    accepted_into: Counter = field(default_factory=Counter)   # accepted hypotheses per robot fused into
    wrong_into: Counter = field(default_factory=Counter)      # of them, wrong ones, per robot fused into
    in_view_steps: dict[str, int] = field(default_factory=dict)   # steps in which someone saw each robot
    first_view_step: dict[str, int] = field(default_factory=dict)  # the first such step (robots ever seen)
    pairs: list = field(default_factory=list)   # with ``collect_pairs``: (hypothesis, true xy) for calibration
    localization: dict[str, str] = field(default_factory=dict)   # each robot's pose source (PoseSource.mode_of)
    scan_hz: float | None = None          # the world's scan rate (its config's)
    trained_scan_hz: float | None = None  # the rate the learned detector's weights were trained at (None: no weights)


def make_world(scn: Scenario, seed: int, odometry: str = "nominal", range_noise_std_m: float | None = None,
               scan_hz: float | None = None) -> World:
    """The scenario's episode (its world under its preset), every robot on the scenario's pose
    source (its own EKF unless the scenario says otherwise), the odometry noise of profile
    ``odometry``, the scanners' range noise replaced when ``range_noise_std_m`` is given, and
    the scan rate when ``scan_hz`` is (the rate a detector was trained at)."""
    episode = dataclasses.replace(scn.episode, odometry=odometry, range_noise_std_m=range_noise_std_m)
    config = episode.sim_config()
    if scan_hz is not None:
        config = config.replace(scan_hz=scan_hz)
    return episode.build(scn.fleet, seed, localization=scn.localization, autopilot=scn.autopilot, config=config)


def calibration_for(scn: Scenario, detector: str, weights: str | Path = "shipped",
                    calibration: str | Path | None = None) -> Path | None:
    """The calibration file the learned detector runs with: ``calibration`` if given, else
    the scenario's for the shipped weights (``Scenario.calibration``), else None (the
    weights' own). A scenario whose file is missing is refused by name (``fleetsim coop
    --calibration`` runs it with another, and ``--calibrate`` fits the file again)."""
    if calibration is not None:
        return Path(calibration)
    if detector == "learned" and str(weights) == "shipped" and scn.calibration:
        from fleetsim.detector.weights import SHIPPED_DIR
        path = SHIPPED_DIR / scn.calibration
        if not path.is_file():
            raise UsageError(f"scenario {scn.name!r}: its detector calibration {path} is missing; run with "
                             f"--calibration FILE (e.g. the one beside the weights) and --calibrate {path} to fit "
                             "it again")
        return path
    return None


def run_coop(scn: Scenario, detector: str = "oracle", fusion: str = "ci", seed: int = 0, *,
             odometry: str = "nominal", range_noise_std_m: float | None = None,
             oracle: OracleConfig = OracleConfig(), coop: CoopConfig | None = None,
             weights: str | Path = "shipped", calibration: str | Path | None = None,
             gif: str | Path | None = None, gif_every: int = 10, collect_pairs: bool = False,
             progress: bool = False) -> CoopRun:
    """Run ``scn`` once (see the module docstring); ``weights`` are the learned detector's
    (``"shipped"`` or a file), ``calibration`` a file that replaces its hypotheses'
    covariances (:class:`fleetsim.detector.calibration.Calibration`; by default the scenario's for
    the shipped weights where it has one, else the weights' own).
    With ``collect_pairs``, ``CoopRun.pairs`` holds every hypothesis that came from a
    fleet member with that member's true position in the observer's base frame: the pairs
    :func:`fleetsim.detector.calibration.fit_calibration` fits (``fleetsim coop --calibrate``).
    With ``gif``, write an animation (every ``gif_every``-th step, playing at
    :data:`GIF_SPEEDUP` times real time) with every robot's 2-sigma
    covariance ellipse and the step's hypotheses (accepted: line from the observer's
    estimate; rejected: red cross)."""
    if detector not in DETECTORS:
        raise UnknownName(f"unknown detector {detector!r}; detectors: {', '.join(DETECTORS)}")
    if coop is None:        # a real detector's clutter: mutual detections must agree (module docstring)
        coop = CoopConfig(reciprocity=detector != "oracle")
    coop = dataclasses.replace(coop, fusion=fusion)
    cal = None if detector == "oracle" else calibration_for(scn, detector, weights, calibration)
    trained = None if detector == "oracle" else detector_info(detector, weights, cal)
    trained_hz = None if trained is None else trained_rate(trained)
    # a detector that reads several scans gets its world at its trained rate; the others any
    world = make_world(scn, seed, odometry, range_noise_std_m,
                       scan_hz=trained_hz if trained is not None and trained.multi_scan else None)
    observers = list(scn.observers) if scn.observers is not None else world.robot_names
    det = ScanDetectors(world, weights, detector, observers, cal, oracle=oracle,
                        rng=np.random.default_rng([seed, ORACLE_STREAM]))
    layer = CooperativeLocalizer({r.name: r.type.name for r in world.robots}, coop)
    followers = {name: RouteFollower(route) for name, route in scn.routes.items()}
    names = world.robot_names
    n = int(round(scn.seconds / world.period_s))
    truth, est, cov = np.empty((len(names), n, 3)), np.empty((len(names), n, 3)), np.empty((len(names), n, 3, 3))
    run = CoopRun(scn.name, detector, fusion, seed, names, scn.target, np.empty(n), truth, est, cov,
                  np.zeros((len(names), n), np.int64), in_view_steps=dict.fromkeys(names, 0),
                  localization={name: world.pose_source.mode_of(name) for name in names},
                  scan_hz=world.config.scan_hz, trained_scan_hz=trained_hz)
    step = CoopStep(det, layer, observers, run, collect_pairs)
    world.observation_hooks.append(step)
    frames = []
    for k in progress_steps(n, f"{scn.name} {fusion} seed {seed}", progress):
        world.step({name: f.command(world.robot(name).pose) for name, f in followers.items()})
        if gif and k % gif_every == 0:
            frames.append(_frame(world, *step.last, scn.view))
    if detector != "oracle":     # what the detectors' free-space check dropped
        run.hypotheses += det.seen_through
        run.rejected["seen_through"] += det.seen_through
    if gif:
        from fleetsim.render.pictures import write_gif
        write_gif(frames, gif, GIF_SPEEDUP / (gif_every * world.period_s))
    return run


class CoopStep:
    """The cooperative step, plugged into the world as an observation hook
    (``World.observation_hooks``): the observers' detectors on their fused scans, the
    layer's association and fusion into the robots' filters, and the step's scores into
    ``run`` (its next step); every robot's published estimate becomes its filter's state
    after fusion. ``last`` holds the step's hypotheses and the layer's report."""

    def __init__(self, detectors, layer: CooperativeLocalizer, observers, run: CoopRun, collect_pairs: bool = False):
        self.detectors, self.layer, self.observers, self.run = detectors, layer, list(observers), run
        self.collect_pairs = collect_pairs
        self.k = -1
        self.last: tuple[list, object] = ([], None)

    def __call__(self, world: World, observations: dict) -> None:
        self.k += 1
        k, run = self.k, self.run
        filters = world.pose_source.filters
        pairs = [p for name in self.observers for p in self.detectors.step(name)]
        hyps = [h for h, _ in pairs]
        if self.collect_pairs:
            run.pairs += [(h, relative_pose(world.robot(h.observer).pose, world.robot(src).pose)[:2])
                          for h, src in pairs if src is not None]
        report = self.layer.step(filters, hyps, world.time)
        for seen in {s for _, s in pairs if s is not None}:
            run.in_view_steps[seen] += 1
            run.first_view_step.setdefault(seen, k)
        run.hypotheses += len(hyps)
        run.accepted += len(report.accepted)
        sources = [pairs[a.index][1] for a in report.accepted]
        run.wrong += sum(src != a.target for src, a in zip(sources, report.accepted))
        run.accepted_into.update(a.target for a in report.accepted)
        run.wrong_into.update(a.target for src, a in zip(sources, report.accepted) if src != a.target)
        run.wrong_false_positive += sum(src is None for src in sources)
        run.rejected.update(report.counts())
        run.t[k] = world.time
        for i, name in enumerate(run.robots):
            f = filters[name]
            run.truth[i, k], run.estimate[i, k], run.covariance[i, k] = world.robot(name).pose, f.x, f.P
            obs = observations[name]
            run.associated[i, k] = obs.estimate.associated
            obs.estimate = dataclasses.replace(obs.estimate, pose=f.x.copy(), covariance=f.P.copy(), stamp=None)
        self.last = (hyps, report)


def run_seeds(scn: Scenario, detector: str, fusion: str, seeds, workers: int = 1, progress: bool = False,
              gif: str | Path | None = None, **kw) -> list[CoopRun]:
    """:func:`run_coop` for each seed (keywords passed on; ``gif`` animates the first), in
    seed order; with ``workers > 1`` on a pool of spawned processes that end with this one
    (:func:`fleetsim.pool.spawn_pool`; a run depends on its seed only, so the runs are the same
    either way)."""
    seeds = list(seeds)
    if workers < 1:
        raise UsageError(f"workers must be >= 1, got {workers}")
    jobs = [dict(kw, seed=s, gif=gif if i == 0 else None) for i, s in enumerate(seeds)]
    if workers == 1 or len(seeds) == 1:
        return [run_coop(scn, detector, fusion, progress=progress, **j) for j in jobs]
    with spawn_pool(min(workers, len(seeds))) as pool:
        futures = [pool.submit(run_coop, scn, detector, fusion, **j) for j in jobs]
        for _ in tqdm(as_completed(futures), total=len(futures), desc=f"{scn.name} {fusion}",
                      unit="run", disable=not progress):
            pass
        return [f.result() for f in futures]


def _frame(world: World, hyps: list[RelativeDetection], report, view=None) -> np.ndarray:
    from fleetsim.render.pictures import fleet_frame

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

    modes = {"ekf": "map (EKF)", "grt": "ground truth", "dead-reckoning": "dead reckoning"}
    mode = world.pose_source.mode_of
    legend = {name: modes.get(mode(name), mode(name)) for name in world.robot_names}
    return fleet_frame(world, overlay=overlay, legend=legend, view=view,
                       overlay_legend=(("detection fused", "tab:green", "o", "-"),
                                       ("hypothesis rejected", "tab:red", "x", "")))
