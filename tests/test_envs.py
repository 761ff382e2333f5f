"""PettingZoo and Gymnasium conformance over every registered id and every shipped world."""
import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import api_test, max_cycles_test, parallel_api_test, parallel_seed_test, render_test, state_test

import fleetsim  # noqa: F401  (registers the Gymnasium ids)
from fleetsim import worlds
from fleetsim.envs import fleet_v0

FAST = dict(robots=("cob", "raw"), obstacles=("person",))


class _Module:
    """A module-like handle on fleet_v0 with a small world, for max_cycles_test."""

    @staticmethod
    def parallel_env(**kw):
        return fleet_v0.parallel_env(world="lab", **FAST, **kw)

    @staticmethod
    def env(**kw):
        return fleet_v0.env(world="lab", **FAST, **kw)


@pytest.mark.parametrize("world", worlds.available())
def test_pettingzoo_parallel_api_and_seed(world):
    parallel_api_test(fleet_v0.parallel_env(world=world, max_cycles=30, **FAST), num_cycles=30)
    parallel_seed_test(lambda: fleet_v0.parallel_env(world=world, max_cycles=20, **FAST), num_cycles=20)


@pytest.mark.parametrize("agents", [50, 200])
def test_pettingzoo_parallel_api_with_a_site_sized_fleet(agents):
    fleet = tuple("raw" if i % 2 else "cob" for i in range(agents))
    parallel_api_test(fleet_v0.parallel_env(world="fulfilment_hall", robots=fleet, max_cycles=3), num_cycles=3)


def test_pettingzoo_aec_api_max_cycles_render_state():
    api_test(fleet_v0.env(world="machine_room", max_cycles=30, **FAST), num_cycles=30)
    max_cycles_test(_Module)
    with pytest.warns(RuntimeWarning, match="cannot open a window"):
        render_test(lambda render_mode=None: fleet_v0.env(world="lab", max_cycles=5, render_mode=render_mode, **FAST))
    state_test(fleet_v0.env(world="lab", max_cycles=15, **FAST), fleet_v0.parallel_env(world="lab", max_cycles=15, **FAST))


def _registered():
    return [i for i in gym.registry if i.startswith("fleetsim/")]


@pytest.mark.parametrize("env_id", _registered())
@pytest.mark.parametrize("world", worlds.available())
def test_gymnasium_check_env(env_id, world):
    env = gym.make(env_id, world=world, robots=("raw", "cob"))
    check_env(env.unwrapped, skip_render_check=True)
    env.close()


@pytest.mark.parametrize("env_id", _registered())
def test_gymnasium_same_seed_same_episode(env_id):
    def rollout():
        env = gym.make(env_id, world="lab", robots=("cob", "raw"))
        obs, _ = env.reset(seed=5)
        env.action_space.seed(5)
        out = [obs["scan"]]
        for _ in range(10):
            obs, reward, *_ = env.step(env.action_space.sample())
            out += [obs["scan"], obs["pose"], np.array([reward])]
        return np.concatenate([o.ravel() for o in out])
    np.testing.assert_array_equal(rollout(), rollout())


def test_gymnasium_make_vec():
    envs = gym.make_vec("fleetsim/Fleet-v0", num_envs=2, vectorization_mode="sync", world="lab", robots=("cob",))
    obs, _ = envs.reset(seed=1)
    assert obs["scan"].shape == (2, 720)
    obs, rewards, *_ = envs.step(envs.action_space.sample())
    assert rewards.shape == (2,)
    envs.close()


def test_bad_actions_name_the_agent_and_space():
    env = fleet_v0.parallel_env(world="lab", **FAST)
    env.reset(seed=0)
    ok = {a: np.zeros(3, np.float32) for a in env.agents}
    for bad, match in [(np.zeros(2, np.float32), "shape"), (np.array([np.nan, 0, 0], np.float32), "finite"),
                       (np.zeros(3, np.int64), "float"), (np.array([2.0, 0, 0], np.float32), "outside")]:
        with pytest.raises(ValueError, match=f"raw_1.*{match}"):
            env.step({**ok, "raw_1": bad})
    with pytest.raises(ValueError, match="missing actions"):
        env.step({"cob_0": ok["cob_0"]})


def test_aec_env_rejects_a_bad_action_at_its_step():
    env = fleet_v0.env(world="lab", **FAST)
    env.reset(seed=0)
    first = env.agent_selection
    for bad in ([np.nan, 0.0, 0.0], [0, 0, 0], [2.0, 0.0, 0.0]):
        with pytest.raises(ValueError, match=first):
            env.step(np.array(bad) if bad[0] != 0 else bad)
    assert env.agent_selection == first                      # nothing buffered
    env.step([0.0, 0.1, 0.0])
    assert env.agent_selection != first


ACCEPTED_ACTIONS = [[0.1, 0.0, -0.2], (0.1, 0.0, -0.2), np.array([0.1, 0.0, -0.2]),
                    np.array([0.1, 0.0, -0.2], np.float32), np.array([0.1, 0.0, -0.2], np.float16)]


@pytest.mark.parametrize("action", ACCEPTED_ACTIONS, ids=["list", "tuple", "float64", "float32", "float16"])
def test_accepted_action_types_drive_by_their_values(action):
    par, aec = fleet_v0.parallel_env(world="lab", **FAST), fleet_v0.env(world="lab", **FAST)
    ref = fleet_v0.parallel_env(world="lab", **FAST)
    gym_env = gym.make("fleetsim/Fleet-v0", world="lab", **FAST)
    for e in (par, aec, ref):
        e.reset(seed=3)
    gym_env.reset(seed=3)
    want = np.asarray(action).astype(np.float64)
    par.step({a: action for a in par.agents})
    ref.step({a: want for a in ref.agents})
    for _ in aec.agents:
        aec.step(action)
    gym_env.step(action)
    assert np.array_equal(par.state(), ref.state()) and np.array_equal(aec.state(), ref.state())


def test_step_after_the_end_and_unknown_world():
    env = fleet_v0.parallel_env(world="lab", max_cycles=2, **FAST)
    env.reset(seed=0)
    for _ in range(2):
        env.step({a: np.zeros(3, np.float32) for a in env.agents})
    assert env.agents == []
    with pytest.raises(RuntimeError, match="reset"):
        env.step({})
    with pytest.raises(worlds.MapError, match="warehouse"):
        fleet_v0.parallel_env(world="atlantis")


def test_reset_can_swap_the_world_for_the_same_fleet():
    env = fleet_v0.parallel_env(world="lab", **FAST)
    env.reset(seed=0)
    spaces_before = env.observation_space("cob_0")
    obs, _ = env.reset(seed=0, options={"world": {"theme": "office", "seed": 2}})
    assert env.episode.world.spec.name == "gen_office_2"
    assert env.possible_agents == ["cob_0", "raw_1"] and env.observation_space("cob_0") is spaces_before
    with pytest.warns(UserWarning, match="unknown reset option"):
        env.reset(options={"fleet": ("cob",)})


def test_goal_reward_pays_for_progress():
    env = fleet_v0.parallel_env(world="lab", robots=("agv",), localization="grt")
    obs, _ = env.reset(seed=3)
    total = 0.0
    for _ in range(40):
        g = obs["agv_0"]["goal"]
        a = np.zeros(3, np.float32)
        a[:2] = np.clip(g / max(np.hypot(*g), 1e-6), -1, 1)
        obs, r, *_ = env.step({"agv_0": a})
        total += r["agv_0"]
    assert total > 1.0


def test_import_fleetsim_does_not_import_torch():
    import subprocess
    import sys
    code = "import sys, fleetsim; print('torch' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True).stdout.strip() == "False"


def test_grid_map_observation():
    env = fleet_v0.parallel_env(world="lab", robots=("cob",), grid_observation=True)
    obs, _ = env.reset(seed=0)
    g = obs["cob_0"]["grid"]
    assert g.shape == (224, 224) and g.dtype == np.uint8 and g.sum() > 50
    assert env.observation_space("cob_0").contains(obs["cob_0"])
    parallel_api_test(fleet_v0.parallel_env(world="lab", robots=("cob",), grid_observation=True, max_cycles=5),
                      num_cycles=5)
    check_env(gym.make("fleetsim/Fleet-v0", world="lab", robots=("cob",), grid_observation=True).unwrapped,
              skip_render_check=True)
