"""env-speed: PettingZoo parallel-env steps per second, 5 robots in the warehouse with full
observations (fused scans, odometry, EKF pose and covariance, goals) and rewards.

Key (issue 4): ``steps_per_s``. Also ``grt_steps_per_s`` (ground-truth poses, no EKF)
and ``ekf_share`` (fraction of step time spent in the five EKFs), measured in the same run.
"""
from __future__ import annotations

import time

import numpy as np

from fleetsim.envs import fleet_v0

from .machine import machine_info

FLEET = ("cob", "raw", "cob", "raw", "agv")


def _rate(localization: str, steps: int, repeats: int, seed: int = 0):
    env = fleet_v0.parallel_env(world="warehouse", robots=FLEET, max_cycles=10**9, localization=localization)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    actions = [{a: rng.uniform(-1, 1, 3).astype(np.float32) for a in env.agents} for _ in range(steps)]
    for a in actions[:5]:
        env.step(a)
    loc = env.episode.world.localizer
    inner = loc.step
    spent = [0.0]

    def timed(robot, obs):
        t0 = time.perf_counter()
        out = inner(robot, obs)
        spent[0] += time.perf_counter() - t0
        return out
    loc.step = timed
    rates, shares = [], []
    for _ in range(repeats):
        spent[0] = 0.0
        t0 = time.perf_counter()
        for a in actions:
            env.step(a)
        dt = time.perf_counter() - t0
        rates.append(steps / dt)
        shares.append(spent[0] / dt)
    return float(np.median(rates)), float(np.median(shares))


def run(quick: bool = False) -> dict:
    steps, repeats = (40, 3) if quick else (300, 5)
    ekf, share = _rate("ekf", steps, repeats)
    grt, _ = _rate("grt", steps, repeats)
    return {"study": "env-speed", "quick": quick, "machine": machine_info(), "steps_per_s": ekf,
            "grt_steps_per_s": grt, "ekf_share": share,
            "setup": {"world": "warehouse", "robots": list(FLEET), "steps": steps, "repeats": repeats,
                      "actions": "uniform random in [-1, 1]^3"}}


def table(r: dict) -> str:
    return "\n".join(["| measure | value |", "|---|---:|",
                      f"| parallel-env steps/s, 5 robots, warehouse, EKF | {r['steps_per_s']:.0f} |",
                      f"| same with ground-truth poses (no EKF) | {r['grt_steps_per_s']:.0f} |",
                      f"| share of step time in the EKFs | {100 * r['ekf_share']:.0f}% |"])
