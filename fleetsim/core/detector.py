"""What a robot detector is: the :class:`Detector` protocol every detector implements, and the
:class:`DetectorInfo` record that says what it needs and what it gives.

A detector turns one robot's fused 360° scans (with the pose the robot believes) into
:class:`~fleetsim.core.messages.RelativeDetection` hypotheses in that robot's base frame,
one call per scan. Callers read what it needs (a static map, several scans at one rate) and
what it gives (classes, headings, how its covariances are made) from ``info``; the optional
capabilities are protocol members with defaults, so no caller has to probe for them.
Subclassing :class:`Detector` explicitly inherits those defaults (PEP 544).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np

from fleetsim.core.messages import RelativeDetection

COVARIANCES = ("calibrated", "default", "true", None)


@dataclass(frozen=True)
class DetectorInfo:
    """What a detector needs and gives.

    classes : the class names its hypotheses carry, in the order of its class evidence;
        empty for a detector of dynamic pixels (it gives no robot hypotheses).
    needs_map : it reads the static map (an :class:`~fleetsim.core.occupancy.OccupancyGrid`).
    scans_per_input : consecutive scans one input spans (1: a single-scan detector; the
        window k of an accumulated map or a scan stack).
    recurrent : it carries a state from scan to scan (a ConvLSTM) until ``reset()``.
    trained_scan_hz : the scan rate its weights were trained at, where the weights record it
        (metadata ``scan_hz``); None without weights or where only ``trained_preset`` is
        recorded (the simulator side looks up that preset's rate).
    trained_preset : the simulation preset its weights were trained at (metadata
        ``sim_preset``); None without weights.
    estimates_heading : its hypotheses carry a ``heading``.
    covariance : how its hypotheses' covariances are made: ``"calibrated"`` (fitted on
        hypotheses against the truth, per class and range), ``"default"`` (isotropic, not
        fitted), ``"true"`` (the covariance of the noise it adds to the truth: the oracle);
        None for a detector of dynamic pixels.
    """

    classes: tuple[str, ...]
    needs_map: bool = False
    scans_per_input: int = 1
    recurrent: bool = False
    trained_scan_hz: float | None = None
    trained_preset: str | None = None
    estimates_heading: bool = False
    covariance: str | None = "default"

    def __post_init__(self):
        if isinstance(self.classes, str) or not all(isinstance(c, str) and c for c in self.classes):
            raise ValueError(f"DetectorInfo.classes must be a tuple of class names, got {self.classes!r}")
        object.__setattr__(self, "classes", tuple(self.classes))
        if isinstance(self.scans_per_input, bool) or not isinstance(self.scans_per_input, int) \
                or self.scans_per_input < 1:
            raise ValueError(f"DetectorInfo.scans_per_input must be an integer >= 1, got {self.scans_per_input!r}")
        if self.trained_scan_hz is not None and not (np.isfinite(self.trained_scan_hz) and self.trained_scan_hz > 0):
            raise ValueError(f"DetectorInfo.trained_scan_hz must be > 0 or None, got {self.trained_scan_hz!r}")
        if self.covariance not in COVARIANCES:
            raise ValueError(f"DetectorInfo.covariance must be one of {COVARIANCES}, got {self.covariance!r}")

    @property
    def multi_scan(self) -> bool:
        """Whether its output depends on several scans (a window or a state): such a
        detector has learned the motion between scans at its trained rate, and runs only
        at that rate."""
        return self.scans_per_input > 1 or self.recurrent


def weights_info(metadata: dict | None) -> dict:
    """``trained_scan_hz`` and ``trained_preset`` of :class:`DetectorInfo` from weights
    metadata (None for both without metadata)."""
    metadata = metadata or {}
    hz = metadata.get("scan_hz")
    return {"trained_scan_hz": None if hz is None else float(hz), "trained_preset": metadata.get("sim_preset")}


@runtime_checkable
class Detector(Protocol):
    """A robot detector for one observer (module docstring).

    Required: ``info``, :meth:`reset` and :meth:`step`. The other members have defaults
    here, which an implementation inherits by subclassing :class:`Detector`:

    * :meth:`class_evidence` / :meth:`relabel` / ``tracker_config``: what a class tracker
      (``fleetsim.detector.tracking``) takes from the detector it follows;
    * ``last_seen_through``: the hypotheses the last step dropped because the scan sees
      through them (a free-space check);
    * ``torch_threads``: torch's intra-op threads while a frame runs (None: torch's own);
    * ``grid``: the robot-centred grid (a ``fleetsim.detector`` ``GridConfig``) its input
      lives on, or that bounds its hypotheses; None for none;
    * :meth:`preprocess_stage`: the dynamic stage that gates its input.
    """

    tracker_config: Any = None                  # the class tracker's settings chosen for it; None: the defaults
    torch_threads: int | None = None
    grid: Any = None
    last_seen_through: tuple | list = ()        # a detector with a free-space check sets its own list

    @property
    def info(self) -> DetectorInfo:
        """What it needs and gives (:class:`DetectorInfo`)."""
        ...

    def reset(self) -> None:
        """Forget the past: a new episode, or a relocalised robot."""
        ...

    def step(self, scan, pose=None, stamp: float | None = None) -> list[RelativeDetection]:
        """One fused scan (a :class:`~fleetsim.core.scan.Scan` or its 720 ranges) with the
        observer's pose ``(x, y, yaw)`` in ``map`` (None where the detector needs none) and
        its time (s; None: the scan's stamp): the hypotheses, in the observer's base frame."""
        ...

    def class_evidence(self, h: RelativeDetection) -> np.ndarray | None:
        """A class tracker's evidence from ``h`` (one of the last step's hypotheses), per
        class of ``info.classes``; None: ``h``'s confidence on its own class."""
        return None

    def relabel(self, h: RelativeDetection) -> RelativeDetection:
        """``h`` placed for its class after a class tracker changed it; by default as found."""
        return h

    def preprocess_stage(self) -> dict | None:
        """The dynamic stage that gates its input (``model``, ``weights``, ``threshold``), or None."""
        return None
