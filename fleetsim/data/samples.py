"""One step of the ego robot as plain arrays: the sample every data path stores or yields.

:func:`ego_sample` is the one sample builder: the recorder (:mod:`fleetsim.data.record`) stores
its arrays in shards, the generated stream (:mod:`fleetsim.data.stream`) and the evaluator
(:mod:`fleetsim.data.evaluate`) pass them on with the per-room constants of
:func:`object_table`, so that :mod:`fleetsim.detector` reads recorded and generated data alike.
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from fleetsim.sim.observation import RobotObservation
    from fleetsim.sim.world import World


def ego_sample(world: World, obs: RobotObservation, scanners: Sequence[int] | None = None, fused: bool = True) -> dict:
    """The ego's (``world.robots[0]``) step: ``t``; per scanner of ``scanners`` (default all)
    ``scans``, ``hit_kind``, ``hit_object``; with ``fused`` the fused scan and its truth
    (``fused``, ``fused_kind``, ``fused_object``); ``pose_true``, ``pose_est``, ``pose_cov``,
    ``odometry`` (the step's increment) and ``mover_poses`` (every mover's true pose): the keys
    :data:`fleetsim.core.recording.SAMPLE_KEYS` and, with ``fused``, ``FUSED_KEYS``."""
    idx = range(len(obs.scans)) if scanners is None else scanners
    out = {"t": world.time,
           "scans": np.stack([obs.scans[i].ranges for i in idx]),
           "hit_kind": np.stack([obs.truths[i].kind for i in idx]),
           "hit_object": np.stack([obs.truths[i].object for i in idx])}
    if fused:
        out.update(fused=obs.fused.ranges, fused_kind=obs.fused_truth.kind, fused_object=obs.fused_truth.object)
    out.update(pose_true=world.robots[0].pose, pose_est=obs.estimate.pose, pose_cov=obs.estimate.covariance,
               odometry=obs.odometry.increment, mover_poses=np.array([m.pose for m in world.movers]))
    return out


def object_table(world: World) -> dict[str, np.ndarray]:
    """The per-object constants the labels need: ``object_kind`` and ``object_robot_type``."""
    return {"object_kind": np.array([o.kind for o in world.objects], np.int8),
            "object_robot_type": np.array([o.robot_type for o in world.objects])}
