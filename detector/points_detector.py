"""CLS-POINTS as a robot runs it: fused scans and poses in, robot hypotheses out.

:class:`PointsDetector` has the interface of :class:`detector.online.OnlineDetector` for
classifiers (``step(scan, pose, stamp)``, ``reset()``, ``hypotheses(last_heatmap, stamp,
threshold=...)``), so ``fleetsim eval``, :class:`detector.tracking.TrackedDetector` and the
cooperative layer take it as they take the others. It needs the static map (the map
channel); the cutouts, votes and settings are :mod:`detector.points`'.
"""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import torch

from localization.messages import RelativeDetection

from . import weights
from .calibration import UNCALIBRATED, Calibration
from .grid import THESIS, GridConfig
from .nets.points import PointNet
from .points import PointsConfig, StaticMap, check_scan, cutouts, vote, vote_positions

MODEL = "cls-points"


@dataclasses.dataclass(frozen=True)
class PointOutputs:
    """One scan's per-candidate outputs (what :meth:`PointsDetector.hypotheses` votes on)."""

    votes_xy: np.ndarray       # (m, 2) predicted centres, base frame (m)
    probs: np.ndarray          # (m, C + 1) class probabilities


class PointsDetector:
    """A CLS-POINTS detector for one robot.

    Parameters
    ----------
    net : a trained :class:`~detector.nets.points.PointNet`.
    config : cutout and voting settings (the weights' own).
    occupancy : static map ``(data, origin, resolution)``; required.
    calibration : hypothesis covariances (default: :meth:`Calibration.default`).
    grid : when given, only hypotheses whose centre lies inside it are returned (the
        thesis' scoring area); None keeps every hypothesis.
    observer : name copied into every hypothesis.
    """

    def __init__(self, net: PointNet, config: PointsConfig, occupancy, calibration: Calibration | None = None,
                 grid: GridConfig | None = THESIS, observer: str = ""):
        if occupancy is None:
            raise ValueError("CLS-POINTS needs the static map (its map channel): pass occupancy / --map")
        self.net, self.config = net.eval(), config
        self.map = StaticMap(tuple(occupancy), config.map_dilate_cells)
        self.calibration, self.grid, self.observer = calibration, grid, observer
        self.classes = config.classes
        self.last_heatmap: PointOutputs | None = None

    @classmethod
    def load(cls, weights_path: str | Path = "shipped", localization: str = "ekf", **kwargs) -> "PointsDetector":
        """From a weights file (``"shipped"``: ``detector/weights/cls-points-<localization>.pt``),
        with its calibration and operating point beside it when they exist."""
        from .online import calibration_path, operating_path
        path = weights.resolve(weights_path, MODEL, localization)
        net, blob = weights.load(path, model=MODEL)
        cfg = PointsConfig(**{k: tuple(v) if isinstance(v, list) else v for k, v in blob["points"].items()})
        op = operating_path(path)
        if op.exists():
            cfg = dataclasses.replace(cfg, threshold=float(json.loads(op.read_text())["threshold"]))
        if "calibration" not in kwargs and calibration_path(path).exists():
            kwargs["calibration"] = Calibration.load(calibration_path(path))
        det = cls(net, cfg, **kwargs)
        det.weights_blob, det.localization = blob, blob["localization"]
        return det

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
            return PointOutputs(np.zeros((0, 2)), np.zeros((0, len(self.classes) + 1)))
        logits, offset = self.net(torch.from_numpy(x))
        return PointOutputs(vote_positions(idx, ranges, offset.numpy().astype(np.float64)),
                            self.net.probabilities(logits).numpy().astype(np.float64))

    def step(self, scan, pose=None, stamp: float | None = None, raw_scan=None) -> list[RelativeDetection]:
        """Push one scan; its robot hypotheses in the robot's base frame."""
        self.last_heatmap = self.outputs(scan, pose)
        if stamp is None:
            stamp = getattr(scan, "stamp", 0.0)
        return self.hypotheses(self.last_heatmap, stamp)

    def hypotheses(self, out: PointOutputs, stamp: float = 0.0, threshold: float | None = None):
        """The votes of ``out`` grouped into hypotheses (``threshold`` overrides the config's)."""
        groups = vote(out.votes_xy, out.probs, self.config, threshold)
        if self.grid is not None and groups:
            half = self.grid.size_px * self.grid.resolution_m / 2
            groups = [g for g in groups if np.all(np.abs(g[1]) < half)]
        cal = self.calibration if self.calibration is not None else UNCALIBRATED
        hyps = []
        for c, xy, conf, _ in groups:
            name = self.classes[c]
            xy = cal.correct(name, xy)[0] if name in cal.bias_rt else xy
            hyps.append(RelativeDetection(name, xy, cal.covariance(name, xy), min(conf, 1.0), stamp, self.observer))
        return hyps
