"""What the PettingZoo and Gymnasium fleet environments share: building the world from
the keyword arguments, goals, rewards, actions and observations for one episode."""
from __future__ import annotations

import time
import warnings
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fleetsim.core.errors import UnknownName
from fleetsim import worlds
from fleetsim.worlds import WorldSpec

from fleetsim.sim.config import preset as sim_preset
from fleetsim.sim.world import World
from fleetsim.envs.observations import observation_space, observe, state_space, world_state

REWARDS = ("goals", "localization")


def check_action(agent: str, action, space) -> np.ndarray:
    """``action`` as an array if it is one of ``space`` (a ``Box``): anything ``np.asarray``
    turns into a floating-point array of the space's shape — a list or tuple of Python
    floats, a float16/32/64 array — with every value finite and inside the bounds. Integer
    or boolean values, a wrong shape, NaN, inf or an out-of-range value raise ValueError
    naming the agent and the space."""
    a = np.asarray(action)
    if a.shape != space.shape or a.dtype.kind != "f":
        raise ValueError(f"{agent}: action must be a float array of shape {space.shape} in {space}, "
                         f"got {a.dtype} array of shape {a.shape}")
    if not ((a >= space.low) & (a <= space.high)).all():     # also false for NaN
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{agent}: action must be finite, got {a.tolist()} (expected {space})")
        raise ValueError(f"{agent}: action {a.tolist()} is outside {space}")
    return a


@dataclass(frozen=True)
class RewardConfig:
    """Reward terms (per robot per step).

    ``goals``: ``progress_gain`` x metres of progress toward the goal, ``goal_bonus`` on
    reaching it (then a new goal is drawn), minus ``collision_penalty`` while touching
    anything, minus ``step_penalty``. ``localization``: minus ``error_gain`` x the EKF's
    position error (m), minus the collision penalty.
    """

    kind: str = "goals"
    goal_bonus: float = 10.0
    progress_gain: float = 1.0
    collision_penalty: float = 1.0
    step_penalty: float = 0.01
    goal_radius_m: float = 0.3
    error_gain: float = 1.0

    def __post_init__(self):
        if self.kind not in REWARDS:
            raise UnknownName(f"unknown reward {self.kind!r}; rewards: {', '.join(REWARDS)}")


def resolve_world(world) -> WorldSpec:
    """A world given by shipped name, YAML path, WorldSpec, or generator arguments
    (a mapping like ``{"theme": "office", "seed": 3}``)."""
    if isinstance(world, WorldSpec):
        return world
    if isinstance(world, Mapping):
        from fleetsim.worlds.generator import generate
        return generate(**world)
    if isinstance(world, (str, Path)):
        return worlds.load(world)
    raise ValueError(f"world must be a shipped name, a YAML path, a WorldSpec or generator arguments, got {world!r}")


class FleetEpisode:
    """One fleet, its world, goals and reward bookkeeping."""

    def __init__(self, world="warehouse", robots=("cob", "raw"), obstacles=(), preset: str = "default",
                 localization: str = "ekf", reward: str | RewardConfig = "goals", autopilot: bool = False,
                 unmapped_objects: int = 0, parked_robots: int = 0, room: str | None = None,
                 grid_observation: bool = False):
        self.reward = reward if isinstance(reward, RewardConfig) else RewardConfig(kind=reward)
        self._world_kwargs = dict(config=sim_preset(preset), obstacles=tuple(obstacles), autopilot=autopilot,
                                  localization=localization, unmapped_objects=unmapped_objects,
                                  parked_robots=parked_robots, room=room)
        self.fleet = tuple(robots)
        if not self.fleet:
            raise ValueError("robots: the fleet needs at least one robot")
        self.world = World(resolve_world(world), self.fleet, **self._world_kwargs)
        self.agents = list(self.world.robot_names)
        self.range_max = float(self.world.observations[self.agents[0]].fused.range_max)
        if grid_observation:
            from fleetsim.detector.grids.representations import THESIS
            self.grid = THESIS
        else:
            self.grid = None
        self.obs_space = observation_space(self.range_max, None if self.grid is None else self.grid.size_px)
        self.state_space = state_space(len(self.agents))
        self.goals: dict[str, np.ndarray] = {}
        self._dist: dict[str, float] = {}
        self._limits: dict[str, np.ndarray] = {}   # per agent; the fleet's types never change

    # ---------------------------------------------------------------- episode --
    def reset(self, seed=None, options: Mapping | None = None):
        options = dict(options or {})
        if "world" in options:
            self.world = World(resolve_world(options.pop("world")), self.fleet, **self._world_kwargs)
        if options:
            # PettingZoo's own API test passes arbitrary options and expects them ignored.
            warnings.warn(f"ignoring unknown reset option(s) {sorted(options)}; known: ['world']", stacklevel=3)
        self.world.reset(seed)
        self.goals = {a: self._draw_goal(a) for a in self.agents}
        self._dist = {a: self._goal_distance(a) for a in self.agents}
        return self.observations()

    def _draw_goal(self, agent: str) -> np.ndarray:
        r = self.world.robot(agent)
        planner = self.world.planner_for(self.world.inflation(r.type))
        room = self.world.rooms[self.world.rng.integers(len(self.world.rooms))]
        return planner.sample_free(room, self.world.rng)

    def _goal_distance(self, agent: str) -> float:
        return float(np.hypot(*(self.goals[agent] - self.world.robot(agent).pose[:2])))

    def observations(self) -> dict[str, dict]:
        """Every agent's observation; its wall time goes to the world's ``times`` as ``observations``."""
        t0 = time.perf_counter()
        out = {a: observe(self.world.observations[a], self.goals[a], self.range_max, self.grid) for a in self.agents}
        self.world.times.add("observations", time.perf_counter() - t0)
        return out

    def state(self) -> np.ndarray:
        return world_state(self.world, self.goals)

    # ------------------------------------------------------------------- step --
    def commands(self, actions: Mapping, space) -> dict[str, np.ndarray]:
        """Validated normalised actions -> velocity commands at each robot's limits."""
        out = {}
        for agent, action in actions.items():
            if agent not in self.agents:
                raise ValueError(f"unknown agent {agent!r}; agents: {self.agents}")
            out[agent] = check_action(agent, action, space).astype(np.float64) * self._top_speeds(agent)
        return out

    def _top_speeds(self, agent: str) -> np.ndarray:
        """(vx, vy, omega) limits of the agent's robot type (m/s, m/s, rad/s)."""
        if agent not in self._limits:
            t = self.world.robot(agent).type
            self._limits[agent] = np.array([t.max_speed_mps, t.max_speed_mps, t.max_yaw_rate_rps])
        return self._limits[agent]

    def step(self, commands: Mapping[str, np.ndarray]):
        """Advance the world; returns (observations, rewards, infos)."""
        self.world.step(commands)
        rewards, infos = {}, {}
        for a in self.agents:
            rewards[a], infos[a] = self._reward(a)
        return self.observations(), rewards, infos

    def _reward(self, agent: str) -> tuple[float, dict]:
        cfg = self.reward
        robot = self.world.robot(agent)
        contact = in_contact(robot.body)
        info = {"collision": contact, "goal_reached": False}
        if cfg.kind == "localization":
            err = float(np.hypot(*(self.world.observations[agent].estimate.pose[:2] - robot.pose[:2])))
            info["position_error_m"] = err
            return -cfg.error_gain * err - cfg.collision_penalty * contact, info
        dist = self._goal_distance(agent)
        reward = cfg.progress_gain * (self._dist[agent] - dist) - cfg.step_penalty - cfg.collision_penalty * contact
        if dist < cfg.goal_radius_m:
            reward += cfg.goal_bonus
            info["goal_reached"] = True
            self.goals[agent] = self._draw_goal(agent)
            dist = self._goal_distance(agent)
        self._dist[agent] = dist
        return float(reward), info

    def render_frame(self) -> np.ndarray:
        from fleetsim.render.pictures import fleet_frame
        return fleet_frame(self.world, goals=self.goals)


class RenderMixin:
    """``render`` / ``close`` for an environment holding ``episode``, ``render_mode`` and a
    window title ``_title``: rgb_array returns the frame, human shows it in a window."""

    _viewer = None

    def render(self):
        if self.render_mode is None:
            return None
        frame = self.episode.render_frame()
        if self.render_mode == "rgb_array":
            return frame
        from fleetsim.render.pictures import HumanViewer
        self._viewer = self._viewer or HumanViewer(self._title)
        self._viewer.show(frame)
        return None

    def close(self):
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None


def in_contact(body) -> bool:
    """Whether a pymunk body touches anything after the last step."""
    touching = []
    body.each_arbiter(lambda arb: touching.append(True))
    return bool(touching)
