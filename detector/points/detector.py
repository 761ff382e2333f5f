"""CLS-POINTS as a robot runs it: fused scans and poses in, robot hypotheses out.

:class:`PointsDetector` is a :class:`~fleetsim.core.detector.Detector` and has the interface of
:class:`fleetsim.detector.grids.online.OnlineDetector` for classifiers (``hypotheses(last_heatmap,
stamp, threshold=...)`` too), so ``fleetsim eval``, :class:`fleetsim.detector.tracking.TrackedDetector`
and the cooperative layer take it as they take the others. It needs the static map (the map
channel); the cutouts, votes and settings are :mod:`fleetsim.detector.points.features`'.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import torch

from fleetsim.core.detector import Detector, DetectorInfo, weights_info
from fleetsim.core.messages import RelativeDetection

from fleetsim.detector import weights
from fleetsim.detector.calibration import UNCALIBRATED, Calibration
from fleetsim.detector.footprints import HEADING_MIN_PERIOD, SHAPES, wrap_heading
from fleetsim.detector.geom import GeomConfig, fit_shape
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig
from fleetsim.detector.nets.points import PointNet
from fleetsim.detector.grids.online import calibration_path, operating_point
from fleetsim.detector.threads import torch_threads
from fleetsim.detector.tracking import TrackerConfig
from fleetsim.detector.points.features import (PointsConfig, StaticMap, check_scan, cutouts, scan_points, supported, vote,
                                      vote_positions)

MODEL = "cls-points"
REFINE_MAX_M = 0.25            # a footprint fit farther than this from the votes is not trusted
GEOM = GeomConfig()            # geom's fit settings and acceptance limits, for the refinement and the class ties


@dataclasses.dataclass(frozen=True)
class PointOutputs:
    """One scan's per-candidate outputs (what :meth:`PointsDetector.hypotheses` votes on)."""

    votes_xy: np.ndarray       # (m, 2) predicted centres, base frame (m)
    probs: np.ndarray          # (m, C + 1) class probabilities
    beams: np.ndarray          # (m,) the candidates' beam indices
    ranges: np.ndarray         # (720,) the scan


@dataclasses.dataclass
class _Group:
    """One hypothesis' source: its votes, and the footprint fits made on its returns."""

    cls: str
    out: PointOutputs
    members: np.ndarray
    votes_xy: np.ndarray
    fits: dict = dataclasses.field(default_factory=dict)    # class -> (pose, score, rms)


class PointsDetector(Detector):
    """A CLS-POINTS detector for one robot.

    Parameters
    ----------
    net : a trained :class:`~fleetsim.detector.nets.points.PointNet`.
    config : cutout and voting settings (the weights' own).
    occupancy : the static map (:class:`~fleetsim.core.occupancy.OccupancyGrid`); required.
    calibration : hypothesis covariances (default: :meth:`Calibration.default`).
    grid : when given, only hypotheses whose centre lies inside it are returned (the
        thesis' scoring area); None keeps every hypothesis.
    observer : name copied into every hypothesis.
    refine : move each hypothesis to the centre of its class' footprint fitted to the
        returns that voted for it (:meth:`_refined`), where the fit holds; the fit's
        heading becomes the hypothesis' ``heading`` (Care-O-bot in full, Rob@Work modulo
        pi, none for the AGV's circle).

    ``torch_threads`` (attribute, default 1): torch's intra-op threads while a frame runs, as
    :class:`~fleetsim.detector.grids.online.OnlineDetector` (a frame is too small to share out).

    ``tracker_config`` (attribute): the class tracker's settings behind this detector
    (:class:`~fleetsim.detector.tracking.TrackedDetector` takes them): a track lives 100
    frames unseen and its gate widens 0.1 m per frame unseen, so a robot found again after an
    occlusion keeps its class evidence. Chosen on the lab validation episodes (seeds
    3000–3001, 1.5 min, EKF) with the shipped EKF weights.
    """

    torch_threads: int | None = 1
    tracker_config = TrackerConfig(gate_growth_m=0.1, max_missed=100)

    def __init__(self, net: PointNet, config: PointsConfig, occupancy, calibration: Calibration | None = None,
                 grid: GridConfig | None = THESIS, observer: str = "", refine: bool = False):
        if occupancy is None:
            raise ValueError("CLS-POINTS needs the static map (its map channel): pass occupancy / --map")
        self.net, self.config = net.eval(), config
        self.map = StaticMap(occupancy, config.map_dilate_cells)
        self.calibration, self.grid, self.observer = calibration, grid, observer
        self.classes = config.classes
        self.last_heatmap: PointOutputs | None = None
        self._sources: dict[tuple, _Group] = {}     # last step: hypothesis xy -> its group
        self.refine = refine
        self.shapes = dict(SHAPES)

    def _fit(self, group: _Group, name: str):
        """``name``'s footprint fitted to the group's returns (:func:`fleetsim.detector.geom.fit_shape`),
        once per group and class: ``(pose, score, rms)``, or None on fewer than 3 returns."""
        if name not in group.fits:
            beams = np.sort(group.out.beams[group.members])
            group.fits[name] = fit_shape(group.out.ranges, beams, self.shapes[name], GEOM) if len(beams) >= 3 else None
        return group.fits[name]

    def _refined(self, group: _Group, name: str) -> tuple[np.ndarray, float | None]:
        """The centre and heading of ``name``'s footprint fitted to the group's returns where
        the fit explains them (geom's score and RMS limits, at least ``GEOM.min_points``
        returns) within ``REFINE_MAX_M`` of the votes; else the votes' centre and no heading.
        A footprint without a heading (a circle: ``HEADING_MIN_PERIOD``) gives none."""
        xy = group.votes_xy
        if len(group.members) < GEOM.min_points:
            return xy, None
        pose, score, rms = self._fit(group, name)
        if not (score >= GEOM.min_score and rms <= GEOM.max_rms_m and np.hypot(*(pose[:2] - xy)) <= REFINE_MAX_M):
            return xy, None
        heading = float(wrap_heading(pose[2]))
        return pose[:2].copy(), heading if self.shapes[name].heading_period >= HEADING_MIN_PERIOD else None

    def class_evidence(self, h: RelativeDetection) -> np.ndarray | None:
        """The class tracker's evidence from ``h`` (one of the last step's hypotheses), per
        class of :attr:`classes`. Where the footprints settle the view (:meth:`settled`), all
        of ``h``'s confidence goes to the class whose footprint fits best — times
        ``config.disagree_weight`` where the network's likeliest class is another; elsewhere
        (a view of a Care-O-bot's flat back says little about which robot it is, whatever the
        network says) the group's class probability mass, normalised, times ``h``'s
        confidence and ``config.ambiguous_weight``. None for a hypothesis this detector did
        not make."""
        group = self._sources.get(tuple(h.xy))
        if group is None:
            return None
        mass = group.out.probs[group.members, 1:].sum(0)
        settled = self._settled(group)
        if settled is None:
            return mass / mass.sum() * h.confidence * self.config.ambiguous_weight
        evidence = np.zeros(len(self.classes))
        evidence[settled] = h.confidence * (1.0 if int(np.argmax(mass)) == settled else self.config.disagree_weight)
        return evidence

    def settled(self, h: RelativeDetection) -> str | None:
        """The class whose footprint settles the view ``h`` (one of the last step's
        hypotheses): the one whose footprint fits the group's returns best of every class
        with a footprint, within geom's acceptance limits (score and RMS), ahead of the
        runner-up by at least ``config.ambiguity_margin``; None for a view no footprint
        settles, and for a hypothesis this detector did not make (see :meth:`tied`). With one
        class, that class."""
        group = self._sources.get(tuple(h.xy))
        settled = None if group is None else self._settled(group)
        return None if settled is None else self.classes[settled]

    def tied(self, h: RelativeDetection) -> bool | None:
        """Whether no footprint settles the view ``h`` (:meth:`settled`); None for a
        hypothesis this detector did not make."""
        group = self._sources.get(tuple(h.xy))
        return None if group is None else self._settled(group) is None

    def _settled(self, group: _Group) -> int | None:
        """Index in :attr:`classes` of the footprint that settles the group's view, or None
        (:meth:`settled`); with one class, always it. A fit over geom's RMS limit, or one geom
        rejects, scores 0."""
        if len(self.classes) == 1:
            return 0
        score = np.zeros(len(self.classes))
        for i, name in enumerate(self.classes):
            fit = self._fit(group, name) if name in self.shapes else None
            if fit is not None and fit[2] <= GEOM.max_rms_m:
                score[i] = max(float(fit[1]), 0.0)
        runner_up, best = np.argsort(score, kind="stable")[-2:]
        lead = score[best] - score[runner_up]
        ok = score[best] >= GEOM.min_score and lead > 0 and lead >= self.config.ambiguity_margin
        return int(best) if ok else None

    @classmethod
    def load(cls, weights_path: str | Path = "shipped", localization: str = "ekf", **kwargs) -> "PointsDetector":
        """From a weights file (``"shipped"``: ``detector/weights/cls-points-<localization>.pt``),
        with its calibration and operating point beside it when they exist (the operating
        point's ``threshold`` and ``refine``, unless ``refine`` is given)."""
        path = weights.resolve(weights_path, MODEL, localization)
        net, blob = weights.load(path, model=MODEL)
        cfg = _config(blob)
        point = operating_point(path)
        if point is not None:
            cfg = dataclasses.replace(cfg, threshold=float(point["threshold"]))
            kwargs.setdefault("refine", bool(point.get("refine", False)))
        if "calibration" not in kwargs and calibration_path(path).exists():
            kwargs["calibration"] = Calibration.load(calibration_path(path))
        det = cls(net, cfg, **kwargs)
        det.weights_blob, det.localization = blob, blob["localization"]
        return det

    weights_blob: dict | None = None        # the weights file :meth:`load` read (None: built in memory)

    @classmethod
    def read_info(cls, weights_path: str | Path = "shipped", localization: str = "ekf", **kwargs) -> DetectorInfo:
        """The :attr:`info` of the detector :meth:`load` makes of these weights (and
        keywords: ``refine``, ``calibration``), read from the files alone: no map, no network."""
        path = weights.resolve(weights_path, MODEL, localization)
        blob = weights.read(path)
        point = operating_point(path)
        refine = kwargs.get("refine", point is not None and bool(point.get("refine", False)))
        calibrated = kwargs.get("calibration") is not None or calibration_path(path).exists()
        return _info(_config(blob).classes, blob["metadata"], refine, calibrated)

    @property
    def info(self) -> DetectorInfo:
        """One scan at a time (tracking adds the frames: any scan rate), the static map, the
        weights' training rate; headings where the footprint refinement is on."""
        return _info(self.classes, None if self.weights_blob is None else self.weights_blob["metadata"],
                     self.refine, self.calibration is not None)

    @property
    def extract(self) -> PointsConfig:
        return self.config

    def reset(self) -> None:
        """Nothing to forget: one scan at a time (temporal evidence comes from tracking)."""
        self.last_heatmap = None

    @torch.no_grad()
    def outputs(self, scan, pose) -> PointOutputs:
        """The network's per-candidate outputs for one fused scan."""
        ranges, pose = check_scan(getattr(scan, "ranges", scan), pose)
        idx, x = cutouts(ranges, pose, self.map, self.config)
        if len(idx) == 0:
            return PointOutputs(np.zeros((0, 2)), np.zeros((0, len(self.classes) + 1)), idx, ranges)
        with torch_threads(self.torch_threads):
            logits, offset = self.net(torch.from_numpy(x))
        return PointOutputs(vote_positions(idx, ranges, offset.numpy().astype(np.float64)),
                            self.net.probabilities(logits).numpy().astype(np.float64), idx, ranges)

    def step(self, scan, pose=None, stamp: float | None = None, raw_scan=None) -> list[RelativeDetection]:
        """Push one scan; its robot hypotheses in the robot's base frame."""
        with torch_threads(self.torch_threads):
            self.last_heatmap = self.outputs(scan, pose)
            if stamp is None:
                stamp = getattr(scan, "stamp", 0.0)
            return self.hypotheses(self.last_heatmap, stamp)

    def hypotheses(self, out: PointOutputs, stamp: float = 0.0, threshold: float | None = None):
        """The votes of ``out`` grouped into hypotheses (``threshold`` overrides the config's)."""
        groups = vote(out.votes_xy, out.probs, self.config, threshold)
        if self.grid is not None and groups:
            groups = [g for g in groups if np.all(np.abs(g[1]) < self.grid.half_extent_m)]
        if groups:
            groups = supported(groups, scan_points(out.ranges)[out.beams], self.config)
        hyps, self._sources = [], {}
        for c, xy, conf, members in groups:
            group = _Group(self.classes[c], out, members, xy)
            h = self._placed(group, group.cls, min(conf, 1.0), stamp)
            self._sources[tuple(h.xy)] = group
            hyps.append(h)
        return hyps

    def _placed(self, group: _Group, name: str, conf: float, stamp: float):
        """The hypothesis of class ``name`` for a group: at its votes' centre, refined with
        that class' footprint (which gives the heading), bias-corrected and with that class'
        covariance."""
        cal = self.calibration if self.calibration is not None else UNCALIBRATED
        xy, heading = group.votes_xy, None
        if self.refine and name in self.shapes:
            xy, heading = self._refined(group, name)
        xy = cal.correct(name, xy)[0] if name in cal.bias_rt else xy
        return RelativeDetection(name, xy, cal.covariance(name, xy), conf, stamp, self.observer, heading=heading)

    def relabel(self, h: RelativeDetection) -> RelativeDetection:
        """``h`` (one of the last step's hypotheses, its class possibly changed by a class
        tracker) placed for its class: a group found as a Rob@Work and tracked as a
        Care-O-bot gets the Care-O-bot's footprint fit and covariance, not the rectangle's."""
        group = self._sources.get(tuple(h.xy))
        if group is None or group.cls == h.cls:
            return h
        return self._placed(group, h.cls, h.confidence, h.stamp)


def _config(blob: dict) -> PointsConfig:
    """The cutout and voting settings a weights file was trained with."""
    return PointsConfig(**{k: tuple(v) if isinstance(v, list) else v for k, v in blob["points"].items()})


def _info(classes, metadata: dict | None, refine: bool, calibrated: bool) -> DetectorInfo:
    """CLS-POINTS' :class:`~fleetsim.core.detector.DetectorInfo` (:attr:`PointsDetector.info`)."""
    return DetectorInfo(tuple(classes), needs_map=True, estimates_heading=bool(refine),
                        covariance="calibrated" if calibrated else "default", **weights_info(metadata))
