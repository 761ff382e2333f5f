"""fleet_v0: a heterogeneous robot fleet as a PettingZoo environment.

Every robot is an agent (``cob_0``, ``raw_1``, ...). The environment is a
:class:`pettingzoo.ParallelEnv` first; :func:`env` / :func:`raw_env` give the AEC form by
PettingZoo's conversion, with each action checked when it is given.

Action (per agent)
    ``Box(-1, 1, (3,), float32)``: (vx, vy, omega) in the robot frame as fractions of the
    robot's top speed and yaw rate (the planar speed is limited to the top speed, and
    accelerations to the robot's limits). Accepted: anything ``np.asarray`` makes a
    floating-point array of shape (3,) — a float32 or float64 (or float16) array, a list or
    tuple of Python floats — with finite values in [-1, 1]. A wrong shape, integer or
    boolean values (``[0, 0, 0]``: write ``[0.0, 0.0, 0.0]``), NaN, inf or out-of-range
    values raise ValueError naming the agent and the space, at once — in the AEC form at
    that agent's ``step``, not at the end of the cycle
    (:func:`fleetsim.envs.task.check_action`).

Observation (per agent)
    A Dict: ``scan`` (fused 720-bin 360° ranges), ``scan_valid``, ``odometry``
    increment, ``pose`` estimate and ``pose_cov`` (the robot's EKF, or truth in GRT
    mode), ``goal`` in the robot frame. See :mod:`fleetsim.envs.observations`.

State
    ``state()``: true pose, velocity and goal of every robot (``state_space``).

Reward
    ``reward="goals"`` (default): progress toward a randomly drawn goal, +10 on reaching
    it (a new one is drawn), -1 per step in contact, -0.01 per step.
    ``reward="localization"``: minus the EKF's position error (m), -1 per step in contact.
    See :class:`fleetsim.envs.task.RewardConfig`.

Episode end
    No terminal states; every agent is truncated after ``max_cycles`` steps.

Arguments
    ``world`` (shipped name, YAML path, WorldSpec, or generator arguments such as
    ``{"theme": "office", "seed": 3}``), ``robots`` (types, one per robot),
    ``max_cycles``, ``render_mode`` (``"human"`` or ``"rgb_array"``), ``obstacles``,
    ``preset`` (simulation preset), ``localization`` (``"ekf"`` or ``"grt"``),
    ``reward``, ``unmapped_objects``, ``parked_robots``, ``room``, ``grid_observation`` (adds
    the 224 x 224 binary grid map of the fused scan as ``grid``).
    ``reset(options={"world": ...})`` swaps the world for the same fleet (PettingZoo
    needs the agents and spaces fixed for an environment instance).

Version history
    v0: initial release.
"""
from __future__ import annotations

import copy

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv
from pettingzoo.utils.conversions import parallel_to_aec_wrapper
from pettingzoo.utils.wrappers import OrderEnforcingWrapper

from fleetsim.envs.task import FleetEpisode, RenderMixin, check_action

ACTION_SPACE = spaces.Box(-1.0, 1.0, (3,), np.float32)


def env(**kwargs):
    """The AEC environment: PettingZoo's conversion of :func:`parallel_env`, checking
    each live agent's action at its ``step`` (the conversion alone buffers actions and
    steps the parallel env only after the cycle's last agent)."""
    return OrderEnforcingWrapper(_CheckedAEC(parallel_env(**kwargs)))


class _CheckedAEC(parallel_to_aec_wrapper):
    def step(self, action):
        agent = self.agent_selection
        if not (self.terminations[agent] or self.truncations[agent]):
            check_action(agent, action, self.env.action_space(agent))
        super().step(action)


raw_env = env


def parallel_env(**kwargs) -> "FleetParallelEnv":
    return FleetParallelEnv(**kwargs)


class FleetParallelEnv(RenderMixin, ParallelEnv):
    metadata = {"name": "fleet_v0", "render_modes": ["human", "rgb_array"], "render_fps": 12.5,
                "is_parallelizable": True}

    def __init__(self, world="warehouse", robots=("cob", "raw"), max_cycles: int = 500,
                 render_mode: str | None = None, **episode_kwargs):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']}, got {render_mode!r}")
        if not (isinstance(max_cycles, (int, np.integer)) and max_cycles >= 1):
            raise ValueError(f"max_cycles must be an integer >= 1, got {max_cycles!r}")
        self.episode = FleetEpisode(world, robots, **episode_kwargs)
        self.possible_agents = list(self.episode.agents)
        self.agents: list[str] = []
        self.max_cycles = int(max_cycles)
        self.render_mode = render_mode
        self._title = self.metadata["name"]
        self.state_space = self.episode.state_space
        # One space object per agent and environment, so seeding one never moves another.
        self._observation_spaces = {a: copy.deepcopy(self.episode.obs_space) for a in self.possible_agents}
        self._action_spaces = {a: copy.deepcopy(ACTION_SPACE) for a in self.possible_agents}
        self._cycles = 0

    def observation_space(self, agent):
        return self._observation_spaces[agent]

    def action_space(self, agent):
        return self._action_spaces[agent]

    def reset(self, seed=None, options=None):
        obs = self.episode.reset(seed, options)
        self.agents = list(self.possible_agents)
        self._cycles = 0
        if self.render_mode == "human":
            self.render()
        return obs, {a: {} for a in self.agents}

    def step(self, actions):
        if not self.agents:
            raise RuntimeError("step() called on an environment whose episode has ended; call reset()")
        missing = set(self.agents) - set(actions)
        if missing:
            raise ValueError(f"missing actions for agent(s) {sorted(missing)}; every live agent needs one "
                             f"in {ACTION_SPACE}")
        commands = self.episode.commands(actions, ACTION_SPACE)
        obs, rewards, infos = self.episode.step(commands)
        self._cycles += 1
        done = self._cycles >= self.max_cycles
        terminations = {a: False for a in self.agents}
        truncations = {a: done for a in self.agents}
        if done:
            self.agents = []
        if self.render_mode == "human":
            self.render()
        return obs, rewards, terminations, truncations, infos

    def state(self) -> np.ndarray:
        return self.episode.state()
