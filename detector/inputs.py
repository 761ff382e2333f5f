"""Network inputs from scans and poses alone — the one code path shared by training
(:class:`fleetsim.detector.featurizer.Featurizer`) and online use (:class:`fleetsim.detector.grids.online.OnlineDetector`).

:class:`InputBuilder` keeps the last k fused scans of one stream with the poses chosen as
pose source (true in GRT mode, estimated in EKF mode) and builds the representations of
thesis §4.2/§5.2 for the current one. It never sees scan truth.
"""
from __future__ import annotations

from collections import deque

import numpy as np

from fleetsim.core.occupancy import require_grid
from fleetsim.core.scan import FUSED_ANGLES

from fleetsim.detector.grids.robot_grid import THESIS, GridConfig, polar_points, scan_grid
from fleetsim.detector.grids.raytrace import raytraced_grid

REPRESENTATIONS = ("binary", "raytraced", "accumulated", "stack", "static_crop")


class InputBuilder:
    """Representations of the current scan of one stream.

    Parameters
    ----------
    cfg : the grid.
    range_max : the scanners' range_max (m), for ray tracing and 1-D stacks.
    occupancy : the static map (:class:`~fleetsim.core.occupancy.OccupancyGrid`), needed
        for ``static_crop``.
    """

    def __init__(self, cfg: GridConfig = THESIS, range_max: float = 30.0, occupancy=None):
        self.cfg, self.range_max = cfg, float(range_max)
        self.occupancy = None if occupancy is None else require_grid(occupancy, "InputBuilder")
        self.history: deque = deque(maxlen=cfg.k)

    def reset(self) -> None:
        self.history.clear()

    def push(self, fused, pose, raw_scan=None) -> None:
        """Add the next scan: ``fused`` (720,) ranges in ``base_link`` (REP 117), ``pose``
        (x, y, yaw) in ``map`` (may be None for single-scan representations), ``raw_scan``
        (n,) ranges of scanner 0 (for ``stack``)."""
        r = np.asarray(fused)
        if r.shape != FUSED_ANGLES.shape:
            raise ValueError(f"fused scan must have shape {FUSED_ANGLES.shape}, got {r.shape}")
        pose = None if pose is None else np.asarray(pose, np.float64)
        if pose is not None and (pose.shape != (3,) or not np.all(np.isfinite(pose))):
            raise ValueError(f"pose must be a finite (x, y, yaw), got {pose!r}")
        self.history.append({"fused": r, "points": polar_points(np.asarray(r, np.float64), FUSED_ANGLES),
                             "pose": pose, "raw": None if raw_scan is None else np.asarray(raw_scan)})

    def build(self, kinds=("binary",)) -> dict[str, np.ndarray]:
        if not self.history:
            raise ValueError("InputBuilder.build: push a scan first")
        cur = self.history[-1]
        out = {}
        for kind in kinds:
            if kind == "binary":
                out[kind] = scan_grid(cur["fused"], FUSED_ANGLES, self.cfg)
            elif kind == "raytraced":
                out[kind] = raytraced_grid(cur["fused"], FUSED_ANGLES, self.cfg, self.range_max)
            elif kind == "accumulated":
                out[kind] = self._accumulated()
            elif kind == "stack":
                out[kind] = self._stack()
            elif kind == "static_crop":
                out[kind] = self._static_crop(cur["pose"])
            else:
                raise ValueError(f"unknown representation {kind!r}; known: {', '.join(REPRESENTATIONS)}")
        return out

    def _poses(self) -> np.ndarray:
        poses = [h["pose"] for h in self.history]
        if any(p is None for p in poses):
            raise ValueError("the accumulated map needs a pose with every scan")
        return np.array(poses)

    def _accumulated(self) -> np.ndarray:
        from fleetsim.detector.grids.representations import accumulated_grid
        return accumulated_grid([h["points"] for h in self.history], self._poses(), self.cfg)

    def _stack(self) -> np.ndarray:
        from fleetsim.detector.grids.representations import stacked_scans
        rows = [h["raw"] for h in self.history]
        if any(r is None for r in rows):
            raise ValueError("the 1-D stack needs scanner 0's raw ranges with every scan")
        rows = [rows[0]] * (self.cfg.k - len(rows)) + rows      # pad the window's start
        return stacked_scans(np.array(rows), self.range_max)

    def _static_crop(self, pose) -> np.ndarray:
        from fleetsim.detector.grids.representations import static_map_crop
        if self.occupancy is None:
            raise ValueError("static_crop needs the static map (occupancy)")
        if pose is None:
            raise ValueError("static_crop needs the robot's pose")
        return static_map_crop(self.occupancy, pose, self.cfg)
