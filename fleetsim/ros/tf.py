"""The transform tree of a bag: fixed transforms from ``/tf_static``, time series from ``/tf``.

Enough of tf2 for planar robots: :meth:`TfTree.mount` composes the static chain above a
sensor frame (in 3-D, so an upside-down scanner is recognised), :meth:`TfTree.planar_pose`
looks a frame up in an ancestor (e.g. ``cob_0/base_link`` in ``map``) at a stamp,
interpolating each ``/tf`` edge linearly in x, y and along the shorter arc in yaw, as tf2
does. A stamp outside an edge's time span is an error, never an extrapolation.
"""
from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import numpy as np

from fleetsim.core.scan import Mount
from fleetsim.core.pose import compose

from fleetsim.ros.msgs import BagError

LEVEL_TOLERANCE_DEG = 10.0   # a scanner's z axis may tilt this far from the base's +z or -z


@dataclass(frozen=True)
class SensorMount:
    """A scanner's planar pose in the base frame; ``flipped``: mounted upside down (its
    beams run clockwise seen from above)."""

    mount: Mount
    flipped: bool


@dataclass
class _Series:
    parent: str
    stamps: list = field(default_factory=list)
    poses: list = field(default_factory=list)   # (x, y, yaw)


class TfTree:
    """Transforms of one bag; ``source`` names it in errors."""

    def __init__(self, source: str = "bag"):
        self.source = source
        self.static: dict[str, tuple[str, np.ndarray, np.ndarray]] = {}   # child -> (parent, R, t)
        self.dynamic: dict[str, _Series] = {}

    def add(self, stamp: float, parent: str, child: str, R: np.ndarray, t: np.ndarray, static: bool) -> None:
        """One transform (``R``, ``t``: the child frame's rotation and origin in ``parent``)."""
        parent, child = parent.lstrip("/"), child.lstrip("/")   # tf2 drops leading slashes
        known = self.static[child][0] if child in self.static else \
            self.dynamic[child].parent if child in self.dynamic else parent
        if known != parent:
            raise BagError(f"{self.source}: frame {child!r} has two parents, {known!r} and {parent!r} "
                           f"(at stamp {stamp:.9f})")
        if static:
            self.static[child] = (parent, R, t)
            return
        series = self.dynamic.setdefault(child, _Series(parent))
        if series.stamps and stamp < series.stamps[-1]:
            raise BagError(f"{self.source}: /tf: transform {parent!r} -> {child!r} jumps back in time from stamp "
                           f"{series.stamps[-1]:.9f} to {stamp:.9f}")
        series.stamps.append(stamp)
        series.poses.append((t[0], t[1], math.atan2(R[1, 0], R[0, 0])))

    def mount(self, frame: str) -> tuple[str, SensorMount]:
        """``(base frame, mount)`` of sensor ``frame``: the root of its static chain and the
        frame's planar pose there. A frame without static parents is its own base.

        Raises BagError if the sensor's scan plane is not level (within
        ``LEVEL_TOLERANCE_DEG`` of the base's x-y plane, either side up)."""
        frame = frame.lstrip("/")
        R, t = np.eye(3), np.zeros(3)
        node = frame
        while node in self.static:
            parent, Rp, tp = self.static[node]
            R, t = Rp @ R, Rp @ t + tp
            node = parent
        up = R[2, 2]
        if abs(up) < math.cos(math.radians(LEVEL_TOLERANCE_DEG)):
            raise BagError(f"{self.source}: scanner frame {frame!r} is tilted {math.degrees(math.acos(min(abs(up), 1.0))):.1f}° "
                           f"from the plane of {node!r}; only level (or upside-down) scanners can be fused")
        return node, SensorMount(Mount(float(t[0]), float(t[1]), math.atan2(R[1, 0], R[0, 0])), bool(up < 0))

    def planar_pose(self, target: str, frame: str, stamp: float) -> np.ndarray:
        """(x, y, yaw) of ``frame`` in its ancestor ``target`` at ``stamp``."""
        target, frame = target.lstrip("/"), frame.lstrip("/")
        pose = np.zeros(3)
        node, chain = frame, [frame]
        while node != target:
            if node in self.static:
                parent, R, t = self.static[node]
                step = np.array([t[0], t[1], math.atan2(R[1, 0], R[0, 0])])
            elif node in self.dynamic:
                parent, step = self.dynamic[node].parent, self._interpolate(node, stamp)
            else:
                raise BagError(f"{self.source}: no transform from {target!r} to {frame!r} at stamp {stamp:.9f}: "
                               f"the chain {' -> '.join(reversed(chain))} has no parent in /tf or /tf_static")
            pose = compose(step, pose)
            node = parent
            chain.append(node)
        return pose

    def span(self, target: str, frame: str) -> tuple[float, float]:
        """The stamps between which :meth:`planar_pose` of ``frame`` in ``target`` is known
        (the overlap of the ``/tf`` edges on the way; unbounded for a static chain)."""
        lo, hi = -math.inf, math.inf
        node, target = frame.lstrip("/"), target.lstrip("/")
        while node != target:
            if node in self.static:
                node = self.static[node][0]
            elif node in self.dynamic:
                series = self.dynamic[node]
                lo, hi = max(lo, series.stamps[0]), min(hi, series.stamps[-1])
                node = series.parent
            else:
                break       # planar_pose names the missing link
        return lo, hi

    def _interpolate(self, child: str, stamp: float) -> np.ndarray:
        s = self.dynamic[child]
        i = bisect.bisect_left(s.stamps, stamp)
        if i < len(s.stamps) and s.stamps[i] == stamp:
            return np.array(s.poses[i])
        if i == 0 or i == len(s.stamps):
            raise BagError(f"{self.source}: /tf: no transform {s.parent!r} -> {child!r} at stamp {stamp:.9f} "
                           f"(known from {s.stamps[0]:.9f} to {s.stamps[-1]:.9f}; tf does not extrapolate)")
        t0, t1 = s.stamps[i - 1], s.stamps[i]
        a, b = np.array(s.poses[i - 1]), np.array(s.poses[i])
        w = (stamp - t0) / (t1 - t0)
        dyaw = (b[2] - a[2] + math.pi) % (2 * math.pi) - math.pi
        return np.array([a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), a[2] + w * dyaw])

