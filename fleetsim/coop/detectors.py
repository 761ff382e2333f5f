"""The detectors the fleet runs on its scans in cooperative localization, one per robot.

* ``"learned"`` — the best shipped learned detector, one per robot: CLS-POINTS
  (:func:`points_detector`: ``fleetsim.detector.points.detector.PointsDetector`` with its EKF weights
  behind a class tracker), chosen by ``fleetsim bench detection``, where it leads the gated
  CLS on every figure. Sources are decided, and the layer runs with reciprocity, as for
  ``"cls"``; ``weights`` are CLS-POINTS weights ('shipped': ``cls-points-ekf.pt``).
* ``"cls"`` — ``fleetsim.detector.grids.online.OnlineDetector`` (thesis CLS network), one per robot,
  fed with the fused scan and the robot's EKF pose. A hypothesis *comes from* the fleet
  member with at least one beam of the observer's fused scan on it whose footprint's
  bounding circle, padded by ``SOURCE_MARGIN_M``, holds it (the nearest centre if
  several); else it is a false positive (scoring only). Identity, not accuracy: a
  hypothesis on the visible face of a 1 m long robot can lie 0.6 m from its centre and
  still comes from it; its position error shows in the RMSE and NEES. The oracle's
  visibility rule (5 beams, centre inside the grid) decides what the oracle reports, not
  where a learned hypothesis came from: the network answers to a robot's first beams and
  to the part of it inside the grid too (judged by the oracle's rule, about half of the
  learned detector's "wrong" associations in ``corridor-twins`` were hypotheses inside the
  padded footprint of the robot they were fused into).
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
  ``fleetsim bench detection`` scores it beside the learned detectors (docs/results.md). Its
  covariance is geom's uncalibrated default (0.15 m per axis, conservative there: NEES well
  under 2). Sources are decided, and the layer runs with reciprocity, as for ``"cls"``.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from fleetsim.coop import DETECTORS
from fleetsim.coop.oracle import OracleConfig, OracleDetector, seen_robots
from fleetsim.core.detector import DetectorInfo
from fleetsim.core.messages import RelativeDetection
from fleetsim.sim.world import World

SOURCE_MARGIN_M = 0.25       # a learned hypothesis comes from a robot whose footprint it lies in, padded by this
FLEET_CLASSIFIER = "cls-pre-dyn-map-ekf.pt"   # the learned detector's "shipped" weights (module docstring)


def fleet_weights(weights: str | Path = "shipped") -> Path:
    """The learned CLS's weights file: ``weights``, or :data:`FLEET_CLASSIFIER` for ``"shipped"``."""
    if str(weights) == "shipped":
        from fleetsim.detector.weights import SHIPPED_DIR
        return SHIPPED_DIR / FLEET_CLASSIFIER
    return Path(weights)


def detector_info(kind: str, weights: str | Path = "shipped", calibration: str | Path | None = None,
                  online=None) -> DetectorInfo:
    """What the fleet's detectors of ``kind`` (``"learned"``, ``"cls"`` or ``"geom"``) need and
    give, read from their weights without a world (so a world can be built at the rate they
    ask for); ``online``: the ``OnlineDetector`` class, as for :func:`fleet_detector`."""
    if kind == "learned":
        from fleetsim.detector.points.detector import PointsDetector
        return PointsDetector.read_info(weights, "ekf", calibration=calibration)
    if kind == "cls":
        if online is None:
            from fleetsim.detector.grids.online import OnlineDetector as online
        return online.read_info(fleet_weights(weights), model="cls", localization="ekf", free_space=True)
    if kind == "geom":
        from fleetsim.detector.geom import GeomDetector
        return dataclasses.replace(GeomDetector().info, needs_map=True)     # the fleet's reads the world's map
    raise ValueError(f"detector_info: kind must be 'learned', 'cls' or 'geom', got {kind!r}")


def fleet_detector(world: World, observer: str, weights: str | Path = "shipped", online=None):
    """The learned detector of ``observer``: the CLS of ``weights`` ('shipped':
    :data:`FLEET_CLASSIFIER`) behind the gate it was trained behind, reading ``world``'s static
    map, with the free-space check; reset. ``online``: the ``OnlineDetector`` class (imported
    here by default). ``WeightsError`` (a ValueError) names a bad file."""
    if online is None:
        from fleetsim.detector.grids.online import OnlineDetector as online
    grid = world.map_grid         # the static map, for a pre-processing stage that reads it (DYN-MAP)
    d = online.load(fleet_weights(weights), model="cls", localization="ekf", observer=observer, free_space=True,
                    occupancy=grid,
                    range_max=world.robots[0].scanners[0].config.range_max_m)
    d.reset()
    return d


def geom_detector(world: World, observer: str):
    """The classical detector of ``observer``: ``fleetsim.detector.geom``'s footprint fits on its fused
    scan, points on ``world``'s static map removed, behind a ``fleetsim.detector.tracking`` class tracker."""
    from fleetsim.detector.geom import GeomDetector
    from fleetsim.detector.tracking import TrackedDetector
    return TrackedDetector(GeomDetector(occupancy=world.map_grid, observer=observer))


def points_detector(world: World, observer: str, weights: str | Path = "shipped",
                    calibration: str | Path | None = None):
    """CLS-POINTS for ``observer`` (EKF weights, ``world``'s static map for its map channel)
    behind a ``fleetsim.detector.tracking`` class tracker with its class list; ``calibration``: a
    calibration file instead of the weights' own."""
    from fleetsim.detector.calibration import Calibration
    from fleetsim.detector.points.detector import PointsDetector
    from fleetsim.detector.tracking import TrackedDetector
    extra = {} if calibration is None else {"calibration": Calibration.load(calibration)}
    det = PointsDetector.load(weights, "ekf", occupancy=world.map_grid, observer=observer, **extra)
    return TrackedDetector(det)


class ScanDetectors:
    """One :class:`~fleetsim.core.detector.Detector` per robot, stepped on its fused scan and
    pose: ``"learned"`` (:func:`points_detector`, CLS-POINTS), ``"cls"`` (:func:`fleet_detector`,
    the gated thesis CLS), ``"geom"`` (:func:`geom_detector`), or ``"oracle"``
    (:class:`fleetsim.coop.oracle.OracleDetector` with ``oracle`` settings, drawing from
    ``rng``; its hypotheses' sources are the truth it read); ``weights`` are the learned model's."""

    def __init__(self, world: World, weights: str | Path = "shipped", kind: str = "learned", observers=None,
                 calibration: str | Path | None = None, oracle=None, rng: np.random.Generator | None = None):
        if kind not in DETECTORS:
            raise ValueError(f"ScanDetectors: kind must be 'learned', 'cls' or 'geom' (or 'oracle'), got {kind!r}")
        if calibration is not None and kind != "learned":
            raise ValueError(f"ScanDetectors: a calibration file replaces the learned detector's covariances; "
                             f"kind {kind!r} takes none")
        self.world, self.kind = world, kind
        self.seen_through = 0        # hypotheses the detectors dropped: the scan sees through them
        self._reach = {r.name: r.type.footprint.bounding_radius() + SOURCE_MARGIN_M for r in world.robots}
        if kind == "oracle":
            oracle, rng = oracle or OracleConfig(), rng if rng is not None else np.random.default_rng()
        make = {"oracle": lambda name: OracleDetector(world, name, oracle, rng),
                "geom": lambda name: geom_detector(world, name),
                "learned": lambda name: points_detector(world, name, weights, calibration),
                "cls": lambda name: fleet_detector(world, name, weights)}[kind]
        self.detectors = {name: make(name) for name in (world.robot_names if observers is None else observers)}

    def step(self, observer: str) -> list[tuple[RelativeDetection, str | None]]:
        w = self.world
        obs = w.observations[observer]
        d = self.detectors[observer]
        hyps = d.step(obs.fused, pose=obs.estimate.pose, stamp=w.time)
        self.seen_through += len(d.last_seen_through)      # geom and the oracle have no free-space check
        if self.kind == "oracle":          # it knows where its hypotheses came from
            return list(zip(hyps, d.last_sources))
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
