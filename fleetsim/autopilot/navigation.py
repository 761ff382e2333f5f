"""Autopilot for data collection: drive to random goals inside a room (thesis §6.3).

A :class:`Navigator` draws a goal in one of its rooms, plans around static geometry
with :class:`~fleetsim.autopilot.planning.GridPlanner`, follows the waypoints, slows for movers
ahead (keeping right to pass), and draws a new goal when blocked.
"""
from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from fleetsim.worlds.geometry import signed_area

from fleetsim.sim.odometry import wrap_angle
from fleetsim.autopilot.planning import GridPlanner

WAYPOINT_REACHED_M = 0.25
GOAL_REACHED_M = 0.3
STUCK_WINDOW_S = 1.5      # progress below STUCK_PROGRESS_M over this window means blocked
STUCK_PROGRESS_M = 0.15
YAW_GAIN = 2.0            # 1/s, heading controller
RECOVERY_S = 1.0          # backing off after a blocked window
RECOVERY_SPEED_MPS = 0.3
SLOWDOWN_GAP_M = 0.8      # movers ahead closer than this (beyond both radii) slow us down


class Navigator:
    """Random-goal navigation for one mover.

    Parameters
    ----------
    planner : shared planner whose inflation suits this mover's footprint.
    rooms : polygons goals are drawn from, chosen with probability proportional to area.
    max_speed : cruise speed (m/s).
    radius : the mover's bounding radius (m), for keeping distance from others.
    """

    def __init__(self, planner: GridPlanner, rooms: list[np.ndarray], max_speed: float, radius: float):
        self.planner = planner
        self.rooms = rooms
        areas = np.array([abs(signed_area(r)) for r in rooms])
        self.room_p = areas / areas.sum()
        self.max_speed = max_speed
        self.radius = radius
        self.path: np.ndarray | None = None
        self.waypoint = 0
        self.goals_reached = 0
        self.blocked = 0          # times it gave up a goal because it made no progress
        self._progress_ref: tuple[float, np.ndarray] | None = None
        self._recover_until = -np.inf
        self._recover_dir: np.ndarray | None = None
        self._last_dir: np.ndarray | None = None

    @property
    def goal(self) -> np.ndarray | None:
        return None if self.path is None else self.path[-1]

    def new_goal(self, pose: np.ndarray, rng: np.random.Generator, tries: int = 8) -> None:
        self.path = None
        for _ in range(tries):
            room = self.rooms[rng.choice(len(self.rooms), p=self.room_p)]
            try:
                goal = self.planner.sample_free(room, rng)
            except ValueError:
                continue
            path = self.planner.plan(pose[:2], goal)
            if path is not None and len(path) >= 2:
                self.path, self.waypoint = path, 1
                return

    def _check_progress(self, pose: np.ndarray, t: float, rng: np.random.Generator) -> None:
        """Blocked (by a mover, or wedged by a footprint corner) when the last window
        brought less than STUCK_PROGRESS_M: back off for RECOVERY_S, then drive somewhere
        else."""
        if self._progress_ref is None or self.path is None:
            self._progress_ref = (t, pose[:2].copy())
            return
        t0, p0 = self._progress_ref
        if t - t0 >= STUCK_WINDOW_S:
            if np.hypot(*(pose[:2] - p0)) < STUCK_PROGRESS_M:
                self.blocked += 1
                self._recover_until = t + RECOVERY_S
                self._recover_dir = -self._last_dir if self._last_dir is not None else None
                self.new_goal(pose, rng)
            self._progress_ref = (t, pose[:2].copy())

    def _recovery(self, pose: np.ndarray, t: float) -> np.ndarray | None:
        """While recovering: back away from where it was heading, without turning."""
        if t >= self._recover_until or self._recover_dir is None:
            return None
        v = RECOVERY_SPEED_MPS * self._recover_dir
        c, s = np.cos(pose[2]), np.sin(pose[2])
        return np.array([c * v[0] + s * v[1], -s * v[0] + c * v[1], 0.0])

    def command(self, pose: np.ndarray, t: float, rng: np.random.Generator,
                others_xy: np.ndarray, others_r: np.ndarray) -> np.ndarray:
        """Velocity command (vx, vy, omega) in the robot frame."""
        if self.path is None:
            self.new_goal(pose, rng)
            if self.path is None:
                return np.zeros(3)
        self._check_progress(pose, t, rng)
        backing = self._recovery(pose, t)
        if backing is not None:
            return backing
        if self.path is None:
            return np.zeros(3)
        pos = pose[:2]
        while self.waypoint < len(self.path) - 1 and np.hypot(*(self.path[self.waypoint] - pos)) < WAYPOINT_REACHED_M:
            self.waypoint += 1
        to_goal = np.hypot(*(self.path[-1] - pos))
        if to_goal < GOAL_REACHED_M:
            self.goals_reached += 1
            self.new_goal(pose, rng)
            return np.zeros(3)
        delta = self.path[self.waypoint] - pos
        dist = np.hypot(*delta)
        direction = delta / max(dist, 1e-9)
        self._last_dir = direction
        speed = min(self.max_speed, 0.8 * to_goal + 0.1)
        v = speed * direction + self._yield_to_others(pos, direction, speed, others_xy, others_r)
        yaw_err = float(wrap_angle(np.arctan2(direction[1], direction[0]) - pose[2]))
        c, s = np.cos(pose[2]), np.sin(pose[2])
        return np.array([c * v[0] + s * v[1], -s * v[0] + c * v[1], YAW_GAIN * yaw_err])

    def _yield_to_others(self, pos, direction, speed, others_xy, others_r) -> np.ndarray:
        """Velocity change: brake for movers ahead and sidestep to the right of them."""
        if len(others_xy) == 0:
            return np.zeros(2)
        rel = others_xy - pos
        dist = np.hypot(rel[:, 0], rel[:, 1])
        gap = dist - others_r - self.radius
        ahead = rel @ direction > 0.5 * dist
        close = ahead & (gap < SLOWDOWN_GAP_M)
        if not np.any(close):
            return np.zeros(2)
        factor = float(np.clip(np.min(gap[close]) / SLOWDOWN_GAP_M, 0.0, 1.0))
        right = np.array([direction[1], -direction[0]])
        return -(1.0 - factor) * speed * direction + 0.3 * speed * (1.0 - factor) * right



def nearby_movers(xy: np.ndarray, radii: np.ndarray, gap_m: float = SLOWDOWN_GAP_M) -> list[np.ndarray]:
    """For each mover ``i`` of ``xy`` (M, 2) with bounding radii ``radii`` (M,), the indices
    (ascending, ``i`` left out) of the movers whose bounding circles come closer than
    ``gap_m`` (plus 1e-6 m) to its own: every mover :meth:`Navigator.command` can yield to,
    found with a k-d tree instead of testing all pairs in Python."""
    if len(xy) == 0:
        return []
    tree = cKDTree(xy)
    reach = gap_m + 2 * float(np.max(radii)) + 1e-6
    out = []
    for i, js in enumerate(tree.query_ball_point(xy, reach, return_sorted=True)):
        js = np.asarray(js, np.int64)
        out.append(js[js != i])
    return out
