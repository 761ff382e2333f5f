"""From raw samples to network inputs and targets, step by step along one stream.

A sample is a dict of arrays with the keys of a recording's shards (:mod:`fleetsim.detector.recording`)
or of :func:`fleetsim.data.stream.stream`: ``fused`` (720 ranges, ``<ego>/base_link``),
``fused_kind`` / ``fused_object`` (truth, labels only), ``scans`` / ``hit_object``
(raw scanners), ``pose_true`` / ``pose_est`` (ego in ``map``), ``mover_poses``. The
per-stream constants (``movers``, ``object_kind``, ``object_robot_type``, optionally a
static ``occupancy`` map) come with the stream.

:class:`Featurizer` keeps the last k samples of one stream (reset at episode starts) and
turns the current one into the representations of thesis §4.2/§5.2 in GRT or EKF pose.
Inputs are built from the scan and the chosen pose alone; truth only makes targets.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from fleetsim.core.occupancy import OccupancyGrid
from fleetsim.core.recording import LOCALIZATION_MODES
from fleetsim.core.scan import FUSED_ANGLES, HitKind  # noqa: F401  (FUSED_ANGLES re-exported)

from fleetsim.detector import labels
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig, binary_grid
from fleetsim.detector.inputs import REPRESENTATIONS, InputBuilder  # noqa: F401  (re-exported)


@dataclass(frozen=True)
class StreamInfo:
    """Constants of one stream (one recording, or one generated room)."""

    movers: np.ndarray             # (M,) object ids of the movers, in mover_poses order
    object_kind: np.ndarray        # (N,) HitKind per object id
    object_robot_type: np.ndarray  # (N,) robot type per object id ('' for non-robots)
    ego: int                       # object id of the ego robot
    range_max: float = 30.0
    occupancy: OccupancyGrid | None = None  # the static map, for static crops

    @classmethod
    def from_manifest(cls, manifest: dict, occupancy=None) -> "StreamInfo":
        objs = manifest["objects"]
        ego = next(o["id"] for o in objs if o["name"] == manifest["ego"])
        return cls(np.array(manifest["movers"]), np.array([o["kind"] for o in objs], np.int8),
                   np.array([o["robot_type"] for o in objs]), ego,
                   max(s["range_max"] for s in manifest["scanners"]), occupancy)


class Featurizer:
    """Inputs and targets for consecutive samples of one stream.

    Parameters
    ----------
    info : the stream's constants.
    localization : ``"grt"`` (true ego poses move past scans into the current frame and
        place the class discs) or ``"ekf"`` (the ego's estimates do).
    robot_only : keep only the beams that hit a robot (the others read "no return") — the
        first CLS training phase of §5.4. It reads scan truth, so it is a training-time
        option only; detectors never see it online.
    """

    def __init__(self, info: StreamInfo, cfg: GridConfig = THESIS, localization: str = "grt",
                 classes=labels.CLASSES, disc_radius_m: float = labels.DISC_RADIUS_M,
                 robot_only: bool = False):
        if localization not in LOCALIZATION_MODES:
            raise ValueError(f"localization must be 'grt' or 'ekf', got {localization!r}")
        self.info, self.cfg, self.localization = info, cfg, localization
        self.classes, self.radius = tuple(classes), disc_radius_m
        self.robot_only = robot_only
        self.history: deque = deque(maxlen=cfg.k + 1)
        self.builder = InputBuilder(cfg, info.range_max, info.occupancy)
        self.first_xy: np.ndarray | None = None
        self.ever_moved: np.ndarray | None = None      # (M,) fully-dynamic flags

    def reset(self) -> None:
        self.history.clear()
        self.builder.reset()
        self.first_xy = self.ever_moved = None

    def _pose(self, sample) -> np.ndarray:
        return np.asarray(sample["pose_true" if self.localization == "grt" else "pose_est"], float)

    def push(self, sample: dict) -> None:
        """Add the next sample (resets first when it starts an episode)."""
        if sample.get("episode_start", False):
            self.reset()
        r = np.asarray(sample["fused"], np.float64)
        if r.shape != FUSED_ANGLES.shape:
            raise ValueError(f"sample 'fused' must have shape {FUSED_ANGLES.shape}, got {r.shape}")
        if self.robot_only:
            r = np.where(labels.robot_only(sample["fused_kind"]), r, np.inf)
            sample = {**sample, "fused": r.astype(np.float32),
                      "scans": np.where(labels.robot_only(sample["hit_kind"]), sample["scans"], np.inf)}
        pose = self._pose(sample)
        self.builder.push(sample["fused"], pose, np.asarray(sample["scans"])[0] if "scans" in sample else None)
        self.history.append({"sample": sample, "points": self.builder.history[-1]["points"], "pose": pose})
        xy = np.asarray(sample["mover_poses"])[:, :2]
        if self.first_xy is None:
            self.first_xy = xy.copy()
            self.ever_moved = np.zeros(len(xy), bool)
        self.ever_moved |= np.hypot(*(xy - self.first_xy).T) > labels.THRESHOLD_M

    # ------------------------------------------------------------------ inputs --
    def inputs(self, kinds=("binary",)) -> dict[str, np.ndarray]:
        return self.builder.build(kinds)

    # ----------------------------------------------------------------- targets --
    def _dynamic_objects(self, semi: bool) -> np.ndarray:
        """Object-id lookup of semi-dynamic (moved > threshold within the last k periods)
        or fully-dynamic (moved since the episode began) movers."""
        if semi:
            recent = np.array([np.asarray(h["sample"]["mover_poses"])[:, :2] for h in self.history])
            flags = np.max(np.hypot(*(recent - recent[-1]).transpose(2, 0, 1)), axis=0) > labels.THRESHOLD_M
        else:
            flags = self.ever_moved
        return labels.object_lookup(len(self.info.object_kind), self.info.movers, flags)

    def targets(self, kinds=("semi_pixels",)) -> dict[str, np.ndarray]:
        """``semi_pixels`` / ``fully_pixels`` (H, W), ``semi_beams`` (scanner 0's beams),
        ``classes`` (C + 1, H, W), ``robot_points`` (H, W) robot-only input,
        ``scan_pixels`` (H, W) the pixels the current scan hit (where pixel labels live)."""
        cur = self.history[-1]
        s = cur["sample"]
        out = {}
        fused_obj = np.asarray(s["fused_object"])
        finite = np.isfinite(np.where(np.isneginf(s["fused"]), 0.0, s["fused"]))
        for kind in kinds:
            if kind in ("semi_pixels", "fully_pixels"):
                dyn = self._dynamic_objects(semi=kind == "semi_pixels")
                beam = labels.beam_labels(fused_obj, dyn)[finite]
                out[kind] = labels.pixel_labels(cur["points"], beam, self.cfg)
            elif kind == "semi_beams":
                out[kind] = labels.beam_labels(np.asarray(s["hit_object"])[0], self._dynamic_objects(semi=True))
            elif kind == "classes":
                xy, ch, _ = labels.robots_in_frame(s["mover_poses"], self.info.movers, self.info.object_robot_type,
                                                   cur["pose"] if self.localization == "ekf" else s["pose_true"],
                                                   self.info.ego, self.classes)
                out[kind] = labels.class_targets(xy, ch, self.cfg, len(self.classes), self.radius)
            elif kind == "scan_pixels":
                out[kind] = binary_grid(cur["points"], self.cfg)
            elif kind == "robot_points":
                mask = (np.asarray(s["fused_kind"]) == HitKind.ROBOT)[finite]
                out[kind] = binary_grid(cur["points"][mask], self.cfg)
            else:
                raise ValueError(f"unknown target {kind!r}")
        return out
