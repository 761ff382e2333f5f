"""``fleetsim/Fleet-v0``: one controlled robot among scripted fleet members (Gymnasium).

The first robot of ``robots`` is controlled; the others (and any obstacles) drive to
random goals on the simulator's autopilot. Action, observation, reward and arguments are
those of :mod:`fleetsim.envs.fleet_v0` for the controlled robot; the episode is truncated
after ``max_episode_steps`` (default 500, set at registration) and never terminates.
"""
from __future__ import annotations

import copy

import gymnasium as gym

from fleetsim.envs.task import FleetEpisode, RenderMixin
from fleetsim.envs.fleet_v0 import ACTION_SPACE


class FleetEnv(RenderMixin, gym.Env):
    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 12.5}

    def __init__(self, world="warehouse", robots=("cob", "raw", "agv"), render_mode: str | None = None,
                 **episode_kwargs):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']}, got {render_mode!r}")
        self.episode = FleetEpisode(world, robots, autopilot=True, **episode_kwargs)
        self.agent = self.episode.agents[0]
        self.episode.agents = [self.agent]          # goals, rewards, observations for it alone
        self.observation_space = self.episode.obs_space
        self.action_space = copy.deepcopy(ACTION_SPACE)
        self.render_mode = render_mode
        self._title = "fleetsim/Fleet-v0"

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        if seed is None:
            seed = int(self.np_random.integers(2**31 - 1))
        obs = self.episode.reset(seed, options)
        if self.render_mode == "human":
            self.render()
        return obs[self.agent], {}

    def step(self, action):
        commands = self.episode.commands({self.agent: action}, ACTION_SPACE)
        obs, rewards, infos = self.episode.step(commands)
        if self.render_mode == "human":
            self.render()
        return obs[self.agent], rewards[self.agent], False, False, infos[self.agent]
