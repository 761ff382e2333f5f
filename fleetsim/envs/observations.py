"""Observation and state spaces of the fleet environments, and their construction.

Per agent (a Dict):

=============  ==========================  =============================================
key            space                       meaning
=============  ==========================  =============================================
scan           Box(0, range_max, (720,))   fused 360° ranges in ``<robot>/base_link``;
                                           no return -> range_max, invalid -> range_max
scan_valid     MultiBinary(720)            1 where the bin holds a real return
odometry       Box(-inf, inf, (3,))        noisy increment (dx, dy, dyaw) since the last
                                           step, robot frame (m, m, rad)
pose           Box(-inf, inf, (3,))        the robot's own estimate (x, y, yaw) in ``map``
pose_cov       Box(-inf, inf, (3, 3))      its covariance (zeros in GRT mode)
goal           Box(-inf, inf, (2,))        the current goal in the robot frame, computed
                                           from the estimate (what the robot believes)
=============  ==========================  =============================================

With ``grid_observation=True`` the Dict also holds ``grid``: Box(0, 1, (224, 224), uint8), the
binary grid map of the fused scan (thesis §4.2.2; ``fleetsim.detector.grids.representations``, loaded lazily).

State (``state()``): per robot, in agent order, the true pose, true velocity (vx, vy,
omega in ``map``) and goal (x, y): 8 numbers each.
"""
from __future__ import annotations

import numba as nb
import numpy as np
from gymnasium import spaces

from fleetsim.core.scan import FUSED_BINS

STATE_PER_ROBOT = 8


def observation_space(range_max: float, grid_px: int | None = None) -> spaces.Dict:
    f = np.float32
    extra = {} if grid_px is None else {"grid": spaces.Box(0, 1, (grid_px, grid_px), np.uint8)}
    return spaces.Dict({**extra,
        "scan": spaces.Box(0.0, range_max, (FUSED_BINS,), f),
        "scan_valid": spaces.MultiBinary(FUSED_BINS),
        "odometry": spaces.Box(-np.inf, np.inf, (3,), f),
        "pose": spaces.Box(-np.inf, np.inf, (3,), f),
        "pose_cov": spaces.Box(-np.inf, np.inf, (3, 3), f),
        "goal": spaces.Box(-np.inf, np.inf, (2,), f),
    })


def state_space(n_robots: int) -> spaces.Box:
    return spaces.Box(-np.inf, np.inf, (n_robots * STATE_PER_ROBOT,), np.float32)


def observe(obs, goal_xy: np.ndarray, range_max: float, grid=None) -> dict[str, np.ndarray]:
    """A robot's observation dict from its :class:`~fleetsim.sim.observation.RobotObservation`;
    ``grid`` is a ``fleetsim.detector.grids.representations.GridConfig`` when the grid observation is on."""
    r = np.asarray(obs.fused.ranges)
    scan, valid = _scan_fields(r, r.dtype.type(range_max))
    pose = obs.estimate.pose
    c, s = np.cos(pose[2]), np.sin(pose[2])
    d = goal_xy - pose[:2]
    out = {}
    if grid is not None:
        from fleetsim.detector.grids.representations import scan_binary_grid
        out["grid"] = scan_binary_grid(obs.fused, grid)
    return {**out, "scan": scan, "scan_valid": valid,
            "odometry": obs.odometry.increment.astype(np.float32), "pose": pose.astype(np.float32),
            "pose_cov": obs.estimate.covariance.astype(np.float32),
            "goal": np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]], np.float32)}


@nb.njit(cache=True)
def _scan_fields(r, range_max):
    """``scan`` (float32: returns clipped to ``range_max``, no return and invalid ->
    ``range_max``, too close -> 0) and ``scan_valid`` (int8) of REP 117 ranges;
    ``range_max`` in the ranges' dtype."""
    scan = np.empty(r.shape[0], np.float32)
    valid = np.zeros(r.shape[0], np.int8)
    for i in range(r.shape[0]):
        v = r[i]
        if np.isfinite(v):
            scan[i] = min(v, range_max)
            valid[i] = 1
        else:
            scan[i] = 0.0 if v == -np.inf else range_max
    return scan, valid


def world_state(world, goals: dict[str, np.ndarray]) -> np.ndarray:
    rows = []
    for r in world.robots:
        v = r.body.velocity
        rows.append([*r.pose, v.x, v.y, r.body.angular_velocity, *goals[r.name]])
    return np.array(rows, np.float32).ravel()
