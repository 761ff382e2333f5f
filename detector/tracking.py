"""Class tracking: one robot, one class, decided over frames (ours; the thesis decides each
scan on its own).

A single scan often cannot tell the robot classes apart: the Care-O-bot's flat back and the
Rob@Work's short end are the same 0.6 m line, so :mod:`fleetsim.detector.geom` reports such a view
as one half-confident hypothesis of each class, and the CLS network fires both classes on
most robots. Seen over a few frames, the robot shows a side that settles it. A
:class:`ClassTracker` follows a detector's hypotheses in the frame of the observer's pose
(the pose the detector was given: the EKF estimate, the truth under GRT) and

1. **groups** one frame's hypotheses closer than ``group_m`` into one robot (greedy, most
   confident first; every class keeps its most confident member's confidence as evidence);
2. **associates** the robots with the live tracks one-to-one within each track's gate:
   ``gate_m``, plus ``gate_growth_m`` for every frame after the first that the track went
   unseen (how far a robot may have driven meanwhile); the most pairs, then the least total
   distance (Hungarian, :func:`fleetsim.detector.evaluation.matching.match`); an unmatched robot starts a
   track;
3. **accumulates** each track's evidence per class, every frame multiplied by ``forget``
   (< 1: old views fade, so a misclassified start can be outvoted), and drops tracks unseen
   for more than ``max_missed`` frames. A hypothesis gives its confidence to its class,
   unless the detector weighs its views itself (``evidence``: CLS-POINTS gives every class
   its share, and little to views its footprints cannot tell apart);
4. **reports** one hypothesis per robot of this frame: the class with the most evidence on
   its track, at the position of the group's hypothesis of that class (or, if the group has
   none, its most confident one's — another shape's estimate of the same robot), with that
   hypothesis' covariance and the group's largest confidence.

Causal (a frame's output uses no later frame) and deterministic (ties go to the earlier
hypothesis, then the earlier class). It cannot fix a class that every view gets wrong, and
two robots passing within the gate can swap tracks.

Main names: :class:`TrackerConfig`, :class:`ClassTracker`, :class:`TrackedDetector`.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Callable, Sequence

import numpy as np
from fleetsim.core.detector import Detector, DetectorInfo
from fleetsim.core.messages import RelativeDetection

from fleetsim.detector.labels import CLASSES
from fleetsim.detector.evaluation.matching import match
from fleetsim.detector.threads import torch_threads


@dataclass(frozen=True)
class TrackerConfig:
    """Settings of :class:`ClassTracker` (ours; chosen on the lab validation rooms, seeds
    3000–3001, with ``geom``: forgetting 0.8–1.0 all gave 93.5–94.4% precision there).

    Parameters
    ----------
    group_m : hypotheses of one frame closer than this are one robot (m, > 0; the 0.5 m
        match radius).
    gate_m : a robot joins a track no farther than this from the track's last position
        (m, > 0; a robot at 2 m/s moves 0.2 m per 10 Hz frame).
    gate_growth_m : the gate widens by this for every frame after the first that a track
        went unseen (m per frame, >= 0; 0.1: a robot at 1 m/s, 10 Hz), so a robot found again
        after an occlusion keeps its track and its class evidence.
    forget : per-frame factor on a track's class evidence, in (0, 1].
    max_missed : frames a track survives without a robot (integer >= 0).
    """

    group_m: float = 0.5
    gate_m: float = 0.6
    gate_growth_m: float = 0.0
    forget: float = 0.95
    max_missed: int = 10

    def __post_init__(self):
        for name in ("group_m", "gate_m", "gate_growth_m", "forget"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
                raise ValueError(f"TrackerConfig.{name} must be a number, got {v!r}")
        for name in ("group_m", "gate_m"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"TrackerConfig.{name} must be finite and > 0, got {v!r}")
        if not (np.isfinite(self.gate_growth_m) and self.gate_growth_m >= 0):
            raise ValueError(f"TrackerConfig.gate_growth_m must be finite and >= 0, got {self.gate_growth_m!r}")
        if not (np.isfinite(self.forget) and 0 < self.forget <= 1):
            raise ValueError(f"TrackerConfig.forget must be in (0, 1], got {self.forget!r}")
        if isinstance(self.max_missed, bool) or not isinstance(self.max_missed, (int, np.integer)) \
                or self.max_missed < 0:
            raise ValueError(f"TrackerConfig.max_missed must be an integer >= 0, got {self.max_missed!r}")


@dataclass
class _Track:
    xy: np.ndarray          # last position, pose frame (m)
    evidence: np.ndarray    # (C,) accumulated confidence per class
    missed: int = 0


class ClassTracker:
    """Per-robot class decisions over frames (module docstring). One tracker per observer;
    :meth:`reset` at a new episode."""

    def __init__(self, config: TrackerConfig = TrackerConfig(), classes: Sequence[str] = CLASSES,
                 evidence: Callable[[RelativeDetection], np.ndarray | None] | None = None):
        """``evidence``: a hypothesis' evidence per class (a (C,) array over ``classes``), or
        None for its confidence on its class alone (the default for every hypothesis)."""
        if not isinstance(config, TrackerConfig):
            raise ValueError(f"ClassTracker: config must be a TrackerConfig, got {config!r}")
        if isinstance(classes, str):
            raise ValueError(f"ClassTracker: classes must be a sequence of names, not the string {classes!r}")
        self.config, self.classes = config, tuple(classes)
        if not self.classes or len(set(self.classes)) != len(self.classes):
            raise ValueError(f"ClassTracker: classes must be distinct names, got {self.classes!r}")
        self.evidence = evidence
        self.tracks: list[_Track] = []

    def reset(self) -> None:
        """Forget every track."""
        self.tracks = []

    def step(self, hypotheses: Sequence[RelativeDetection], pose) -> list[RelativeDetection]:
        """One frame: ``hypotheses`` in the observer's base frame and the observer's
        ``pose`` (x, y, yaw) in the frame the tracks live in; returns one hypothesis per
        robot, in the order of the groups (most confident first)."""
        pose = np.asarray(pose, np.float64)
        if pose.shape != (3,) or not np.all(np.isfinite(pose)):
            raise ValueError(f"ClassTracker.step: pose must be 3 finite numbers (x, y, yaw), got {pose!r}")
        for i, h in enumerate(hypotheses):
            if h.cls not in self.classes:
                raise ValueError(f"ClassTracker.step: hypothesis {i}: class {h.cls!r} is not one of {self.classes}")
            if (why := h.problem()) is not None:
                raise ValueError(f"ClassTracker.step: hypothesis {i}: {why}")
        groups = self._groups(hypotheses)
        c, s = np.cos(pose[2]), np.sin(pose[2])
        turn = np.array([[c, -s], [s, c]])
        at = np.array([pose[:2] + turn @ g[0].xy for g in groups]).reshape(-1, 2)
        for t in self.tracks:
            t.evidence = t.evidence * self.config.forget
            t.missed += 1
        owner = self._associate(at)
        out = []
        for k, group in enumerate(groups):
            track = owner.get(k)
            if track is None:
                track = _Track(at[k], np.zeros(len(self.classes)))
                self.tracks.append(track)
            track.xy, track.missed = at[k], 0
            track.evidence = track.evidence + self._evidence(group)
            cls = self.classes[int(np.argmax(track.evidence))]
            chosen = next((h for h in group if h.cls == cls), group[0])
            out.append(dataclasses.replace(chosen, cls=cls, confidence=float(group[0].confidence)))
        self.tracks = [t for t in self.tracks if t.missed <= self.config.max_missed]
        return out

    def _groups(self, hypotheses) -> list[list[RelativeDetection]]:
        """A hypothesis joins the first group whose first (most confident) member is at most
        ``group_m`` away, else starts one."""
        groups: list[list[RelativeDetection]] = []
        for h in sorted(hypotheses, key=lambda h: -h.confidence):
            for g in groups:
                if np.hypot(*(h.xy - g[0].xy)) <= self.config.group_m:
                    g.append(h)
                    break
            else:
                groups.append([h])
        return groups

    def _evidence(self, group) -> np.ndarray:
        """A group's evidence: per class, the largest of its members'."""
        e = np.zeros(len(self.classes))
        for h in group:
            v = None if self.evidence is None else self.evidence(h)
            if v is None:
                v = np.zeros(len(self.classes))
                v[self.classes.index(h.cls)] = float(h.confidence)
            elif np.shape(v) != (len(self.classes),) or not np.all(np.isfinite(v)):
                raise ValueError(f"ClassTracker: evidence must give {len(self.classes)} finite numbers (one per "
                                 f"class of {self.classes}), got {v!r}")
            e = np.maximum(e, v)
        return e

    def _associate(self, at: np.ndarray) -> dict[int, _Track]:
        """Group index -> its track (module docstring, step 2); every track's ``missed``
        already counts this frame."""
        live = np.array([t.xy for t in self.tracks]).reshape(-1, 2)
        unseen = np.array([t.missed - 1 for t in self.tracks], np.float64)
        rows, cols = match(at, live, self.config.gate_m + self.config.gate_growth_m * unseen)
        return {int(r): self.tracks[c] for r, c in zip(rows, cols)}


class TrackedDetector(Detector):
    """A :class:`~fleetsim.core.detector.Detector` whose hypotheses pass through a
    :class:`ClassTracker`; itself a Detector with the wrapped one's ``info``. The detector's
    ``relabel`` places the hypotheses whose class the tracker changed (CLS-POINTS fits that
    class' footprint; the default keeps the position they were found at), and its
    ``class_evidence`` gives the tracker its evidence, read from ``.detector`` at every
    frame: a detector swapped in later gives its own. Without ``config``, the detector's
    ``tracker_config`` (the settings chosen for it), else :class:`TrackerConfig`'s defaults;
    ``classes`` default to the detector's."""

    def __init__(self, detector: Detector, config: TrackerConfig | None = None,
                 classes: Sequence[str] | None = None):
        self.detector = detector
        if config is None:
            config = detector.tracker_config or TrackerConfig()
        self.tracker = ClassTracker(config, detector.info.classes if classes is None else classes,
                                    evidence=self._class_evidence)

    def _class_evidence(self, h: RelativeDetection) -> np.ndarray | None:
        """The current detector's evidence from ``h``; None where it gives none."""
        return self.detector.class_evidence(h)

    @property
    def info(self) -> DetectorInfo:
        return self.detector.info

    @property
    def tracker_config(self) -> TrackerConfig:
        return self.tracker.config

    @property
    def torch_threads(self) -> int | None:
        return self.detector.torch_threads

    @property
    def grid(self):
        return self.detector.grid

    @property
    def last_seen_through(self) -> list[RelativeDetection]:
        return self.detector.last_seen_through

    def preprocess_stage(self) -> dict | None:
        return self.detector.preprocess_stage()

    def class_evidence(self, h: RelativeDetection) -> np.ndarray | None:
        """None: a tracked hypothesis' class is already decided."""
        return None

    def reset(self) -> None:
        """A new episode: the detector's state and every track forgotten."""
        self.detector.reset()
        self.tracker.reset()

    def step(self, scan, pose=None, stamp: float | None = None, **kwargs) -> list[RelativeDetection]:
        """The detector's hypotheses of ``scan``, one per robot with its track's class."""
        if pose is None:
            raise ValueError("TrackedDetector.step: class tracking needs the observer's pose")
        with torch_threads(self.detector.torch_threads):     # the detector's frame threads
            out = self.tracker.step(self.detector.step(scan, pose, stamp, **kwargs), pose)
            return [self.detector.relabel(h) for h in out]
