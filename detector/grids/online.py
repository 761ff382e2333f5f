"""The detector as a robot runs it: scans and poses in, robot hypotheses out (thesis §5.3).

:class:`OnlineDetector` consumes each fused 360° :class:`~fleetsim.core.scan.Scan` (720 bins
in ``<robot>/base_link``) with the pose the robot believes (its EKF estimate, or ground
truth in GRT experiments) as it arrives — never :class:`~fleetsim.core.scan.ScanTruth` —,
builds the model's input with the same code as training (:class:`fleetsim.detector.inputs.InputBuilder`),
keeps the ConvLSTM state between calls, and returns
:class:`~fleetsim.core.messages.RelativeDetection` hypotheses (CLS models) or the heatmap.

Optional pre-processing (thesis §6.10, §7.3): a dynamic detector (DYN-LSTM, DYN-MAP or
DIF) runs first; pixels with ``p_dyn`` above a threshold, dilated by the label disc radius,
are kept and every other input pixel is zeroed before the classifier sees the map. A
classifier *trained* on such input (``fleetsim train --preprocess``) records the stage in
its weights' metadata, and :meth:`OnlineDetector.load` rebuilds it unless told otherwise.

Dynamic grid detectors' probabilities are zeroed off the pixels the current scan hit: the
labels (and the thesis' per-pixel metrics) concern scan points only (docs/design.md).
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import torch

from fleetsim.core.detector import Detector, DetectorInfo, weights_info
from fleetsim.core.jsonfile import read_json
from fleetsim.core.provenance import portable_path
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.scan import FUSED_ANGLES, Scan

from fleetsim.detector import labels, weights
from fleetsim.detector.model_kinds import names
from fleetsim.detector.calibration import UNCALIBRATED, Calibration
from fleetsim.detector.grids.extract import ExtractConfig, extract_hypotheses
from fleetsim.detector.free_space import seen_through
from fleetsim.detector.grids.robot_grid import GridConfig
from fleetsim.detector.inputs import InputBuilder
from fleetsim.detector.nets import Network as Net
from fleetsim.detector.grids.preprocess import DynamicGate
from fleetsim.detector.threads import torch_threads


def calibration_path(weights_path: str | Path) -> Path:
    """Where the covariance calibration of a weights file lives."""
    p = Path(weights_path)
    return p.with_name(p.stem + ".calibration.json")


def operating_path(weights_path: str | Path) -> Path:
    """Where the operating point (threshold chosen on validation episodes) of a weights file
    lives: ``{"threshold": t, ...}`` — the extraction threshold of a classifier, the pixel
    threshold of a dynamic detector."""
    p = Path(weights_path)
    return p.with_name(p.stem + ".operating.json")


def operating_point(weights_path: str | Path) -> dict | None:
    """The operating point beside a weights file (:func:`operating_path`), or None."""
    op = operating_path(weights_path)
    return read_json(op) if op.exists() else None


def gate_path(weights_path: str | Path) -> Path:
    """Where the dynamic detector a classifier was trained behind lives (its weights, with
    their operating point beside them as ``<name>.gate.operating.json``). A classifier
    with one runs behind it whenever its stage is named without weights (``dyn-map``), so
    retraining the shipped dynamic detector does not change the input of a classifier
    trained behind the previous one."""
    p = Path(weights_path)
    return p.with_name(p.stem + ".gate.pt")


def pinned_stage(weights_path: str | Path, trained: str | None, text: str) -> str:
    """``text`` (a ``MODEL[:WEIGHTS]`` stage for the classifier at ``weights_path``, trained
    behind the stage ``trained``) with the classifier's pinned gate (:func:`gate_path`) as
    its weights when it names the trained stage's model without weights and the gate exists."""
    gate = gate_path(weights_path)
    if trained and text == trained.partition(":")[0] and gate.is_file():
        return f"{text}:{gate}"
    return text


def stage_weights(text: str, localization: str) -> tuple[str, Path | None]:
    """``MODEL[:WEIGHTS]`` of a pre-processing stage -> (model, its weights file; None for
    DIF, which has none); weights default to the shipped ones of ``localization``."""
    model, _, path = text.partition(":")
    if model not in names(gate=True):
        raise ValueError(f"preprocess: {model!r} is not a grid dynamic detector ({', '.join(names(gate=True))})")
    return model, None if model == "dif" else weights.resolve(path or "shipped", model, localization)


def dynamic_preprocessor(text: str, localization: str, **kwargs) -> "OnlineDetector":
    """The dynamic detector named by ``MODEL[:WEIGHTS]`` (``dyn-lstm``, ``dyn-map`` or ``dif``;
    weights default to the shipped ones of ``localization``) as a pre-processing stage."""
    from fleetsim.detector.grids.robot_grid import THESIS
    from fleetsim.detector.nets import build
    model, path = stage_weights(text, localization)
    if path is None:
        return OnlineDetector(build("dif"), THESIS, localization, **kwargs)
    return OnlineDetector.load(path, model, localization, **kwargs)


class OnlineDetector(Detector):
    """A stateful detector for one robot (a :class:`~fleetsim.core.detector.Detector`).

    Parameters
    ----------
    net : a :class:`~fleetsim.detector.nets.Network` (in eval mode).
    grid : the grid it was trained on.
    localization : ``"grt"`` or ``"ekf"`` — what it was trained with (informative; the caller
        passes the poses).
    extract : position-extraction settings (CLS models).
    calibration : hypothesis covariances (CLS models); default :meth:`Calibration.default`.
    occupancy : the static map (:class:`~fleetsim.core.occupancy.OccupancyGrid`) for
        DYN-MAP / DIF / their pre-processing.
    range_max : the scanners' range_max (m).
    preprocess : an optional dynamic :class:`OnlineDetector` run first (§6.10).
    preprocess_threshold : ``p_dyn`` above which a pixel is kept; default the dynamic
        detector's own operating point (its ``.operating.json``; 0.5 without one) — the
        shipped DYN-MAP's probabilities stay below 0.5, so a fixed 0.5 kept nothing.
    observer : name copied into every hypothesis.
    free_space : drop the hypotheses the scan sees through (:mod:`fleetsim.detector.free_space`; not
        in the thesis, so off by default); :meth:`step` keeps them in ``last_seen_through``.

    ``torch_threads`` (attribute, default 1): torch's intra-op threads while a frame runs,
    restored after it; None leaves torch's own setting. One frame of one robot is too small
    to share out, and each parallel region waits for the core another process holds: on a
    busy 2-core machine, beside one busy process per core, the fast CLS took 926 ms a frame
    on torch's default two threads and 92 ms on one (README.md, "detector-speed").
    """

    torch_threads: int | None = 1

    def __init__(self, net: Net, grid: GridConfig, localization: str = "ekf",
                 extract: ExtractConfig = ExtractConfig(), calibration: Calibration | None = None,
                 occupancy=None, range_max: float = 30.0, preprocess: "OnlineDetector | None" = None,
                 preprocess_threshold: float | None = None, observer: str = "", classes=labels.CLASSES,
                 free_space: bool = False):
        self.net, self.grid, self.localization = net.eval(), grid, localization
        self.spec = net.spec
        self.extract, self.calibration, self.observer, self.classes = extract, calibration, observer, tuple(classes)
        self.inputs = InputBuilder(grid, range_max, occupancy)
        self.preprocess = preprocess
        if preprocess is not None:
            if self.spec.task != "cls":
                raise ValueError(f"pre-processing feeds a classifier, not {self.spec.name}")
            threshold = preprocess.threshold if preprocess_threshold is None else preprocess_threshold
            self.gate = DynamicGate(preprocess.net, grid, threshold)
        self.state = None
        self.threshold = 0.5               # dynamic detectors: p_dyn above which a pixel is dynamic
        self.last_heatmap = None
        self.free_space = free_space
        self.last_seen_through: list[RelativeDetection] = []

    @classmethod
    def load(cls, weights_path: str | Path = "shipped", model: str = "cls", localization: str = "ekf",
             **kwargs) -> "OnlineDetector":
        """From a weights file (``"shipped"``: ``detector/weights/<model>-<localization>.pt``).
        A calibration file beside it (``<name>.calibration.json``, written by ``fleetsim eval
        --calibrate``) is used unless ``calibration`` is given; a classifier trained on
        pre-processed input gets its stage (metadata ``preprocess``) unless ``preprocess``
        is given: an :class:`OnlineDetector`, or ``MODEL[:WEIGHTS]`` text; the stage it was
        trained behind (:func:`gate_path`) stands in for a model named without weights."""
        path = weights.resolve(weights_path, model, localization)
        net, blob = weights.load(path, model=model)
        stage = blob["metadata"].get("preprocess")
        text = kwargs.get("preprocess", stage)
        if isinstance(text, str):
            text = pinned_stage(path, stage, text)
            shared = {k: kwargs[k] for k in ("occupancy", "range_max") if k in kwargs}
            kwargs["preprocess"] = dynamic_preprocessor(text, blob["localization"], **shared)
        cal = calibration_path(path)
        if "calibration" not in kwargs and cal.exists():
            kwargs["calibration"] = Calibration.load(cal)
        point = operating_point(path)
        threshold = None
        if point is not None:
            threshold = float(point["threshold"])
            if net.spec.task == "cls" and "extract" not in kwargs:
                kwargs["extract"] = ExtractConfig(threshold=threshold, classes=point.get("classes", "independent"))
        det = cls(net, weights.grid_of(blob), blob["localization"], **kwargs)
        det.weights_blob, det.weights_path = blob, path
        if threshold is not None and net.spec.task == "dyn":
            det.threshold = threshold
        return det

    weights_path: Path | None = None       # the file :meth:`load` read (None: built in memory)
    weights_blob: dict | None = None       # its contents (None: built in memory)

    @classmethod
    def read_info(cls, weights_path: str | Path = "shipped", model: str = "cls", localization: str = "ekf",
                  **kwargs) -> DetectorInfo:
        """The :attr:`info` of the detector :meth:`load` makes of these weights (and
        keywords), without a map or a world: the weights (and its gate's) are loaded, not run."""
        return cls.load(weights_path, model, localization, **kwargs).info

    @property
    def info(self) -> DetectorInfo:
        """Classes (none for a dynamic detector), the map where DYN-MAP / DIF or the gate
        read it, the window of an accumulated map or a scan stack, the recurrent state (the
        gate's count too), its weights' training rate and preset."""
        gate = None if self.preprocess is None else self.preprocess.info
        robots = self.spec.task == "cls"
        window = self.grid.k if any(k in ("accumulated", "stack") for k in self.spec.inputs) else 1
        recurrent = bool(getattr(getattr(self.net, "config", None), "lstm", None))   # DIF, DYN-MAP: no config
        trained = weights_info(None if self.weights_blob is None else self.weights_blob["metadata"])
        covariance = None if not robots else "default" if self.calibration is None else "calibrated"
        if gate is not None:
            return DetectorInfo(self.classes, "static_crop" in self.spec.inputs or gate.needs_map,
                                max(window, gate.scans_per_input), recurrent or gate.recurrent,
                                covariance=covariance, **trained)
        return DetectorInfo(self.classes if robots else (), "static_crop" in self.spec.inputs, window, recurrent,
                            covariance=covariance, **trained)

    def preprocess_stage(self) -> dict | None:
        """The dynamic stage that gates this classifier's input, as it runs: ``model``,
        ``weights`` (the file it was loaded from, as text; None for DIF or a stage built in
        memory) and ``threshold`` (``p_dyn`` above which a pixel is kept); None without one."""
        if self.preprocess is None:
            return None
        path = self.preprocess.weights_path
        return {"model": self.preprocess.spec.name, "weights": portable_path(path),
                "threshold": float(self.gate.threshold)}

    def reset(self) -> None:
        """Forget the past (a new episode, or a relocalised robot)."""
        self.inputs.reset()
        self.state = None
        if self.preprocess is not None:
            self.preprocess.reset()

    def _push(self, scan, pose, raw_scan) -> None:
        ranges = scan.ranges if isinstance(scan, Scan) else np.asarray(scan)
        if isinstance(scan, Scan) and len(ranges) != len(FUSED_ANGLES):
            raise ValueError(f"OnlineDetector: scan {scan.frame_id!r} has {len(ranges)} beams; "
                             f"it needs the fused 360° scan ({len(FUSED_ANGLES)} bins)")
        self.inputs.push(ranges, pose, raw_scan)

    def heatmap(self, scan, pose=None, raw_scan=None) -> np.ndarray:
        """Push one scan and return the model's probabilities for it: ``(C + 1, S, S)``
        (classifiers), ``(S, S)`` (dynamic grid detectors) or ``(n,)`` (DYN-STACK)."""
        with torch_threads(self.torch_threads):
            return self._heatmap(scan, pose, raw_scan)

    def _heatmap(self, scan, pose, raw_scan) -> np.ndarray:
        self._push(scan, pose, raw_scan)
        x = self._input()
        if self.preprocess is not None:
            p_dyn = self.preprocess.heatmap(scan, pose, raw_scan)      # already on the scan's pixels
            x = x * self.gate.dilate(torch.from_numpy(p_dyn > self.gate.threshold)).numpy()
        p = self._forward(x)
        if self.spec.task == "dyn" and p.ndim == 2:
            p = p * self.inputs.build(("binary",))["binary"]     # labels live on the current scan's pixels
        return p

    def _input(self) -> np.ndarray:
        built = self.inputs.build(self.spec.inputs)
        return np.stack([built[k].astype(np.float32) for k in self.spec.inputs])

    @torch.no_grad()
    def _forward(self, x: np.ndarray) -> np.ndarray:
        logits, self.state = self.net(torch.from_numpy(x)[None, None], self.state)
        p = self.net.probabilities(logits)[0, 0].numpy()
        return p[0] if self.spec.task == "dyn" and p.ndim == 3 else p

    def step(self, scan, pose=None, stamp: float | None = None, raw_scan=None) -> list[RelativeDetection]:
        """Push one scan; the classifier's robot hypotheses in the robot's base frame."""
        if self.spec.task != "cls":
            raise ValueError(f"{self.spec.name} detects dynamic pixels, not robots: use heatmap()")
        self.last_heatmap = self.heatmap(scan, pose, raw_scan)
        if stamp is None:
            stamp = scan.stamp if isinstance(scan, Scan) else 0.0
        self.last_seen_through = []
        if not self.free_space:
            return self.hypotheses(self.last_heatmap, stamp)
        # The scan is evidence about where the clusters are, before the calibration moves
        # them (a classifier that places robots on their near face is corrected backwards).
        hyps = self.hypotheses(self.last_heatmap, stamp, corrected=False)
        if not hyps:
            return hyps
        ranges = scan.ranges if isinstance(scan, Scan) else scan
        through = seen_through(np.array([h.xy for h in hyps]), ranges, FUSED_ANGLES)
        self.last_seen_through = [self._corrected(h) for h, t in zip(hyps, through) if t]
        return [self._corrected(h) for h, t in zip(hyps, through) if not t]

    def _corrected(self, h: RelativeDetection) -> RelativeDetection:
        cal = self.calibration if self.calibration is not None else UNCALIBRATED
        return dataclasses.replace(h, xy=cal.correct(h.cls, h.xy)[0]) if h.cls in cal.bias_rt else h

    def hypotheses(self, probs: np.ndarray, stamp: float = 0.0, threshold: float | None = None,
                   corrected: bool = True):
        """Extraction of a heatmap with this detector's settings (``threshold`` overrides;
        ``corrected``: :func:`~fleetsim.detector.grids.extract.extract_hypotheses`')."""
        cfg = self.extract if threshold is None else dataclasses.replace(self.extract, threshold=threshold)
        return extract_hypotheses(probs, cfg, grid=self.grid, classes=self.classes, calibration=self.calibration,
                                  stamp=stamp, observer=self.observer, corrected=corrected)
