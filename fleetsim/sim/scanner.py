"""The SICK S300 model and its realism profile.

A :class:`Scanner` turns the poses of its robot over one control period into beams
(:meth:`Scanner.rays`) and the cast results into a :class:`~fleetsim.core.scan.Scan` with its
:class:`~fleetsim.core.scan.ScanTruth` (:meth:`Scanner.finish`). The world casts the beams of
every scanner in one call, so the per-scanner work is array bookkeeping only.

Ideal mode (the thesis' simulation, §6.2): the sweep is instantaneous at the end of the
period and the only corruption is Gaussian range noise. The realism profile stands in
for the thesis' real-world domain (§6.7.2, §7.1): beam dropouts, mixed pixels at depth
edges, ego-motion distortion across the sweep, and a tilted scan plane that sees the
floor and passes over low objects.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numba as nb
import numpy as np

from fleetsim.core.scan import HitKind, Scan, ScanTruth

from fleetsim.sim.movers import ScannerMount
from fleetsim.sim.config import REALISM_PROFILES, S300, RealismProfile, ScannerConfig  # noqa: F401 (re-exported)
from fleetsim.sim.raycast import FLOOR, NO_HIT


class Scanner:
    """One S300 on one robot.

    Parameters
    ----------
    frame_id : REP 105 frame, e.g. ``"cob_0/laser_front"``.
    mount : pose in the robot's base_link and scan-plane height.
    owner : object id of the carrying robot (its own footprint is masked, as a real
        driver's footprint filter would).
    """

    def __init__(self, frame_id: str, mount: ScannerMount, owner: int,
                 config: ScannerConfig = S300, realism: RealismProfile | None = None,
                 sweep_s: float | None = None):
        self.frame_id = frame_id
        self.sweep_s = sweep_s       # field scan timing: the sweep's duration (first to last beam)
        self.mount = mount
        self.owner = owner
        self.config = config
        self.realism = realism
        self.pitch = 0.0
        self.roll = 0.0
        self._angles = config.local_angles()

    def reset(self, rng: np.random.Generator) -> None:
        """Draw this episode's scan-plane tilt (realism profile only)."""
        if self.realism is not None and self.realism.tilt_std_deg > 0:
            self.pitch, self.roll = np.radians(self.realism.tilt_std_deg) * rng.standard_normal(2)
        else:
            self.pitch = self.roll = 0.0

    @property
    def distorted(self) -> bool:
        return self.sweep_s is not None or (self.realism is not None and self.realism.motion_distortion)

    @property
    def beam_time_s(self) -> float:
        """Time between consecutive beams: the mirror's where the realism profile models it,
        else ``sweep_s`` spread over the beams (field scan timing)."""
        if self.sweep_s is None or (self.realism is not None and self.realism.motion_distortion):
            return self.config.beam_time_s
        return self.sweep_s / (self.config.beams - 1)

    def stamp(self, t_end: float) -> float:
        """Time of the first beam: the sweep ends at ``t_end`` (instantaneous if ideal)."""
        return t_end - (self.config.beams - 1) * self.beam_time_s if self.distorted else t_end


class ScannerArray:
    """All scanners of a fleet as flat arrays, built once per episode (after
    :meth:`Scanner.reset` drew the tilts), so each step only fills in poses."""

    def __init__(self, scanners: list[Scanner], period_s: float):
        self.scanners = scanners
        f = lambda vals, dt=np.float64: np.ascontiguousarray(vals, dt)  # noqa: E731
        self.mount = f([[s.mount.x, s.mount.y, s.mount.yaw, s.mount.height_m] for s in scanners]).reshape(-1, 4)
        self.tilt = f([[s.pitch, s.roll] for s in scanners]).reshape(-1, 2)
        self.exclude = f([s.owner for s in scanners], np.int32)
        self.beam_start = np.concatenate([[0], np.cumsum([s.config.beams for s in scanners])]).astype(np.int64)
        self.angle_min = f([s._angles[0] for s in scanners])
        self.angle_inc = f([s.config.angle_increment for s in scanners])
        self.lag_frac = f([s.beam_time_s / period_s if s.distorted else 0.0 for s in scanners])
        self.range_min = f([s.config.range_min_m for s in scanners])
        self.range_max = f([s.config.range_max_m for s in scanners])
        self.noise_std = f([s.config.range_noise_std_m for s in scanners])
        self.realistic = [k for k, s in enumerate(scanners) if s.realism is not None]

    def rays(self, pose_start: np.ndarray, pose_end: np.ndarray) -> "Rays":
        return Rays(np.ascontiguousarray(pose_start, np.float64), np.ascontiguousarray(pose_end, np.float64),
                    self.mount, self.tilt, self.exclude, self.beam_start, self.angle_min, self.angle_inc,
                    self.lag_frac, self.range_max)

    def scan(self, pose_start: np.ndarray, pose_end: np.ndarray, cast_fn, obj_kind: np.ndarray,
             t_end: float, rng: np.random.Generator) -> list[tuple[Scan, ScanTruth]]:
        """Scan with every scanner at once.

        ``pose_start`` / ``pose_end`` (S, 3): each scanner's robot pose in ``map`` at the
        start and end of the control period. ``cast_fn(rays)`` casts a :class:`Rays` batch
        and returns per-beam ``(distance, object id)``.
        """
        t, obj = cast_fn(self.rays(pose_start, pose_end))
        bounds = self.beam_start
        for k in self.realistic:
            sl = slice(bounds[k], bounds[k + 1])
            t[sl] = _corrupt(t[sl], self.scanners[k].realism, rng)
        r = np.empty(len(t), np.float32)
        kind = np.empty(len(t), np.int8)
        hit = np.empty(len(t), np.int32)
        _finish_kernel(t, obj, rng.standard_normal(len(t)), bounds, self.noise_std, self.range_min,
                       self.range_max, np.ascontiguousarray(obj_kind, np.int8), r, kind, hit)
        out = []
        for k, s in enumerate(self.scanners):
            sl = slice(bounds[k], bounds[k + 1])
            cfg = s.config
            stamp = s.stamp(t_end)
            scan = Scan(s.frame_id, stamp, float(self.angle_min[k]), cfg.angle_increment, r[sl],
                        cfg.range_min_m, cfg.range_max_m, s.beam_time_s if s.distorted else 0.0,
                        cfg.rotation_time_s)
            out.append((scan, ScanTruth(s.frame_id, stamp, kind[sl], hit[sl])))
        return out


@nb.njit(cache=True)
def _finish_kernel(t, obj, noise, bounds, std, range_min, range_max, obj_kind, r_out, kind_out, obj_out):
    """Gaussian noise on returns, REP 117 special values, and each beam's hit kind."""
    for k in range(len(bounds) - 1):
        for j in range(bounds[k], bounds[k + 1]):
            r = t[j]
            if np.isfinite(r):
                r += std[k] * noise[j]
                if r > range_max[k]:
                    r = np.inf
                elif r < range_min[k]:
                    r = -np.inf
            r_out[j] = r
            o = obj[j]
            if o >= 0:
                kind_out[j] = obj_kind[o]
                obj_out[j] = o
            else:
                kind_out[j] = HitKind.FLOOR if o == FLOOR else HitKind.NONE
                obj_out[j] = NO_HIT


@dataclass(frozen=True)
class Rays:
    """One step's sweeps: poses of this step plus the static per-scanner arrays (see
    :class:`ScannerArray`); the beams themselves are generated inside the kernel."""

    pose_start: np.ndarray   # (S, 3) robot pose at the period start (map)
    pose_end: np.ndarray     # (S, 3) robot pose at the period end
    mount: np.ndarray        # (S, 4) x, y, yaw in base_link, scan-plane height
    tilt: np.ndarray         # (S, 2) pitch, roll (rad)
    exclude: np.ndarray      # (S,) object id whose shapes the beams ignore
    beam_start: np.ndarray   # (S + 1,) offsets of each scanner's beams
    angle_min: np.ndarray    # (S,)
    angle_inc: np.ndarray    # (S,)
    lag_frac: np.ndarray     # (S,) beam time / period if motion-distorted, else 0
    range_max: np.ndarray    # (S,)


def _corrupt(t: np.ndarray, realism: RealismProfile, rng: np.random.Generator) -> np.ndarray:
    """Realism effects on one sweep's true distances: mixed pixels, then dropouts."""
    t = _mixed_pixels(t, realism, rng)
    if realism.dropout_prob > 0:
        t[rng.random(len(t)) < realism.dropout_prob] = np.inf
    return t


def _mixed_pixels(r: np.ndarray, realism: RealismProfile, rng: np.random.Generator) -> np.ndarray:
    """At depth edges, move the edge beam to a random range between both surfaces."""
    a, b = r[:-1], r[1:]
    both = np.isfinite(a) & np.isfinite(b)
    jump = np.abs(np.subtract(a, b, out=np.zeros_like(a), where=both))    # no inf - inf
    edge = np.flatnonzero(both & (jump > realism.mixed_pixel_jump_m))
    if len(edge) == 0:
        return r
    pick = edge[rng.random(len(edge)) < realism.mixed_pixel_prob]
    if len(pick) == 0:
        return r
    beam = pick + (rng.random(len(pick)) < 0.5)      # the beam left or right of the edge
    near = np.minimum(r[pick], r[pick + 1])
    far = np.maximum(r[pick], r[pick + 1])
    out = r.copy()
    out[beam] = near + rng.random(len(pick)) * (far - near)
    return out
