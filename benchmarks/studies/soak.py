"""soak: does a long run hold its memory? The PettingZoo parallel env in the warehouse with
uniform random actions, one episode of ``steps`` steps (never reset), the process's resident
set size (RSS, ``/proc/self/statm``) read after ``warmup_steps`` and then ``samples`` times
at even intervals.

Keys: ``steps`` (measured steps, after the warm-up), ``rss_start_mib`` / ``rss_end_mib`` (RSS
at the first and last reading), ``rss_growth_mib_per_100k_steps`` (their difference scaled to
100,000 steps; target < 0.5 MiB), ``second_half_growth_mib_per_100k_steps`` (the same over the
second half only: a buffer that fills and stops shows growth in the first half only, a leak in
both), ``rss_samples_mib`` (every reading with its step), ``steps_per_s`` and ``setup``.
Linux only (``/proc``). One process, one cell, never reused from a cache. The quick
configuration is still >= 100k steps (minutes), so ``fleetsim bench all --quick`` leaves this
study out (:data:`benchmarks.QUICK_SUITE_SKIPS`); ``fleetsim bench all`` runs it.
Configuration: ``benchmarks/studies/soak.yaml``.
"""
from __future__ import annotations

import gc
import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fleetsim.core.errors import UsageError
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.report import Row, comparison
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.runner.sweep import Sweep

TARGET_MIB_PER_100K = 0.5
STATM = Path("/proc/self/statm")


@dataclass(frozen=True)
class SoakConfig:
    world: str
    fleet: tuple[str, ...]
    localization: str
    steps: int            # measured steps (after the warm-up)
    warmup_steps: int     # steps before the first reading (caches, allocator pools, buffers settle)
    samples: int          # RSS readings after the first, evenly spaced
    seed: int


def rss_mib() -> float:
    """This process's resident set size (MiB), after a full garbage collection."""
    if not STATM.is_file():
        raise ValueError("soak: the RSS is read from /proc/self/statm, which this system lacks (Linux only)")
    gc.collect()
    return int(STATM.read_text().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def cell(p: dict) -> dict:
    from fleetsim.envs import fleet_v0
    env = fleet_v0.parallel_env(world=p["world"], robots=tuple(p["fleet"]), max_cycles=10**12,
                                localization=p["localization"])
    env.reset(seed=p["seed"])
    rng = np.random.default_rng(p["seed"])
    agents = list(env.agents)

    def run(n: int) -> None:
        for _ in range(n):
            env.step({a: rng.uniform(-1.0, 1.0, 3).astype(np.float32) for a in agents})

    run(p["warmup_steps"])
    samples = [(0, rss_mib())]
    every = p["steps"] // p["samples"]
    t0 = time.perf_counter()
    for k in range(1, p["samples"] + 1):
        run(every if k < p["samples"] else p["steps"] - every * (p["samples"] - 1))
        samples.append((every * k if k < p["samples"] else p["steps"], rss_mib()))
    return {"seconds": time.perf_counter() - t0, "samples": samples}


def _sweeps(cfg: SoakConfig) -> list[Sweep]:
    if cfg.samples < 2 or cfg.steps < cfg.samples:
        raise UsageError(f"soak: need samples >= 2 and steps >= samples, got {cfg.samples} and {cfg.steps}")
    return [Sweep("soak", "fleetsim.benchmarks.studies.soak:cell", ({"world": cfg.world, "fleet": list(cfg.fleet),
                                                    "localization": cfg.localization, "steps": cfg.steps,
                                                    "warmup_steps": cfg.warmup_steps, "samples": cfg.samples,
                                                    "seed": cfg.seed},),
                  concurrent=False, cached=False)]


def _per_100k(a, b) -> float:
    return (b[1] - a[1]) / (b[0] - a[0]) * 1e5


def _summarize(cfg: SoakConfig, results: list[list[dict]], quick: bool) -> dict:
    r = results[0][0]
    samples = [tuple(s) for s in r["samples"]]
    middle = min(samples, key=lambda s: abs(s[0] - cfg.steps / 2))
    return {"study": "soak", "quick": quick, "machine": machine_info(), "steps": cfg.steps,
            "rss_start_mib": samples[0][1], "rss_end_mib": samples[-1][1],
            "rss_growth_mib_per_100k_steps": _per_100k(samples[0], samples[-1]),
            "second_half_growth_mib_per_100k_steps": _per_100k(middle, samples[-1]),
            "target_mib_per_100k_steps": TARGET_MIB_PER_100K,
            "rss_samples_mib": [{"step": s, "rss_mib": m} for s, m in samples],
            "steps_per_s": cfg.steps / r["seconds"],
            "setup": {"world": cfg.world, "robots": list(cfg.fleet), "localization": cfg.localization,
                      "warmup_steps": cfg.warmup_steps, "actions": "uniform random in [-1, 1]^3", "seed": cfg.seed}}


def _tables(r: dict):
    target = f"< {r['target_mib_per_100k_steps']}"
    rows = [Row("steps measured (after the warm-up)", r["steps"]),
            Row("RSS at the first reading", r["rss_start_mib"], fmt="{:.1f}", unit="MiB"),
            Row("RSS at the last reading", r["rss_end_mib"], fmt="{:.1f}", unit="MiB"),
            Row("RSS growth per 100k steps", r["rss_growth_mib_per_100k_steps"], target=target, fmt="{:.3f}",
                unit="MiB"),
            Row("same, second half only", r["second_half_growth_mib_per_100k_steps"], target=target, fmt="{:.3f}",
                unit="MiB"),
            Row("steps/s (with the readings)", r["steps_per_s"])]
    s = r["setup"]
    return [comparison("soak", rows, note=f"parallel env, {s['world']}, robots {', '.join(s['robots'])}, "
                                           f"{s['localization']} localization, {s['actions']}, one episode; RSS from "
                                           f"/proc/self/statm after gc.collect(), {s['warmup_steps']} warm-up steps.")]


def _plots(r: dict) -> dict:
    def draw(fig):
        ax = fig.add_subplot()
        ax.plot([s["step"] for s in r["rss_samples_mib"]], [s["rss_mib"] for s in r["rss_samples_mib"]], "o-")
        ax.set_xlabel("step (after the warm-up)")
        ax.set_ylabel("RSS (MiB)")
        ax.set_title(f"soak: {r['rss_growth_mib_per_100k_steps']:.3f} MiB per 100k steps")
    return {"rss": draw}


STUDY = Study("soak", SoakConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
