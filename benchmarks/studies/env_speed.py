"""env-speed: PettingZoo parallel-env steps per second, 5 robots in the warehouse with full
observations (fused scans, odometry, EKF pose and covariance, goals) and rewards.

Key: ``steps_per_s``, with the sweeps on the default number of threads
(``setup.scan_threads``, :mod:`fleetsim.sim.castpool`); ``one_thread_steps_per_s`` the same on
one thread and ``threads_speedup`` their ratio, ``filterpy_steps_per_s`` the same with the
EKFs' predict / update in filterpy (``EKFConfig.backend``) and ``compiled_ekf_speedup`` the
ratio, all measured in the same run (repeats alternating between the three);
``steps_per_s_loaded`` the same steps beside a competing load the cell starts and stops
itself (:func:`fleetsim.benchmarks.runner.load.competing_load`: ``load_processes`` busy, non-niced
processes, one per core), repeats alternating with the alone ones, with the library's
default thread settings, and ``loaded_ratio`` = ``steps_per_s_loaded / steps_per_s``, beside
``load_reference_ratio``: the same ratio of a plain Python loop in the same cell
(:func:`fleetsim.benchmarks.runner.load.reference_ratio`), the cap a shared machine sets. Also
``grt_steps_per_s`` (ground-truth poses, no EKF)
and ``ekf_share`` (fraction of step time spent in the five EKFs: predict, feature
extraction, association, update), measured in the same run, and ``breakdown``: the
fraction of step time in each stage — ``scans`` (12 sweeps: beams, ray casting, noise,
Scan messages), ``ekf``, ``observations`` (fusion to 360° and the observation dicts),
``world_rest`` (commands, physics sub-steps, odometry) and ``env_rest`` (action checks,
rewards, PettingZoo bookkeeping). Stages are timed by wrapping the methods that run them;
the wrappers cost well under 1% of a step. ``irsim_steps_per_s``: IR-SIM stepping the
same scene (robots, start poses, scanners, warehouse polygons, random actions; no EKF),
measured in the same run by :mod:`fleetsim.benchmarks.studies.irsim_baseline`, and ``speedup_vs_irsim``
(``steps_per_s / irsim_steps_per_s``; ``grt_speedup_vs_irsim`` the same for the GRT
cell); these None, and ``irsim_note`` saying why, when IR-SIM (the extra ``baselines``)
is not installed. ``vm_pymunk_scans_per_s``: the VM's speed in the same run, sim-speed's
naive pymunk loop on sim-speed's own scene, since this shared VM's speed swings ~2x.
Timings: one process, cells one after the other, never reused from a cache.
Configuration: ``benchmarks/studies/env-speed.yaml``.
"""
from __future__ import annotations

import time
from contextlib import nullcontext
from dataclasses import dataclass

import numpy as np

from fleetsim.sim import castpool
from fleetsim.envs import fleet_v0

from fleetsim.benchmarks.studies import irsim_baseline, sim_speed
from fleetsim.benchmarks.runner.config import load_config, load_targets
from fleetsim.benchmarks.runner.load import competing_load, reference_ratio
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.report import THESIS_SPEED_NOTE, Row, comparison
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.runner.sweep import Sweep

PROBE_REFERENCE = "the 2-core machine class fleetsim is measured on does ~680 scans/s in such a loop; compare runs by it"
STAGES = ("scans", "ekf", "observations", "world_rest", "env_rest")
LABELS = {"scans": "12 sweeps (ray casting, noise, messages)", "ekf": "the five EKFs",
          "observations": "fusion and observation dicts", "world_rest": "commands, physics, odometry",
          "env_rest": "action checks, rewards, bookkeeping"}


@dataclass(frozen=True)
class EnvSpeedConfig:
    world: str
    fleet: tuple[str, ...]
    steps: int          # timed steps per repeat (after 5 warm-up steps)
    repeats: int
    seed: int
    irsim_steps: int    # the same for the IR-SIM cell (its steps are ~100x slower)
    irsim_repeats: int
    probe_scans: int    # robot-scans of the VM speed probe


def cell(p: dict) -> dict:
    """Median steps/s over ``repeats`` runs of ``steps`` steps, and the median stage shares;
    with ``one_thread``, also ``one_thread_steps_per_s``: each repeat followed by one with
    the sweeps on one thread (alternating, so the VM's drift hits both alike). A cell with
    ``baseline: irsim`` is IR-SIM on the same scene (:func:`irsim_baseline.cell`), one with
    ``baseline: pymunk`` the VM speed probe (sim-speed's pymunk cell)."""
    if p.get("baseline") == "irsim":
        return irsim_baseline.cell(p)
    if p.get("baseline") == "pymunk":
        return sim_speed.cell({"measure": "pymunk", "world": p["world"], "fleet": p["fleet"], "scans": p["scans"]})
    before = castpool.scan_threads()
    try:
        return _steps(p, before)
    finally:
        castpool.set_scan_threads(before)


def _steps(p: dict, threads: int) -> dict:
    env = fleet_v0.parallel_env(world=p["world"], robots=tuple(p["fleet"]), max_cycles=10**9,
                                localization=p["localization"])
    env.reset(seed=p["seed"])
    rng = np.random.default_rng(p["seed"])
    actions = [{a: rng.uniform(-1, 1, 3).astype(np.float32) for a in env.agents} for _ in range(p["steps"])]
    for a in actions[:5]:
        env.step(a)
    world = env.episode.world
    times = world.times.seconds          # the world's and the environment's own phase timers
    rates, shares = [], []
    others = {"one_thread": [], "filterpy": [], "loaded": []}   # the comparison repeats, by what they change
    modes = [(threads, "compiled", None)] + ([(1, "compiled", "one_thread"), (threads, "filterpy", "filterpy")]
                                             if p.get("one_thread") else [])
    modes += [(threads, "compiled", "loaded")] if p.get("loaded") else []
    load_processes = None
    for _ in range(p["repeats"]):
        for n, backend, other in modes:
            castpool.set_scan_threads(n)
            for f in world.localizer.filters.values():
                f.backend = backend
            world.times.clear()
            with competing_load() if other == "loaded" else nullcontext() as load_processes_now:
                t0 = time.perf_counter()
                for a in actions:
                    env.step(a)
                dt = time.perf_counter() - t0
            load_processes = load_processes_now or load_processes
            if other:
                others[other].append(p["steps"] / dt)
                continue
            rates.append(p["steps"] / dt)
            world_rest = times["step"] - times["scans"] - times["pose"]
            env_rest = dt - times["step"] - times["observations"]
            shares.append([times["scans"] / dt, times["pose"] / dt, times["observations"] / dt, world_rest / dt,
                           env_rest / dt])
    share = np.median(np.array(shares), axis=0)
    out = {"steps_per_s": float(np.median(rates)), "breakdown": dict(zip(STAGES, (float(v) for v in share)))}
    if p.get("one_thread"):
        out["one_thread_steps_per_s"] = float(np.median(others["one_thread"]))
        out["filterpy_steps_per_s"] = float(np.median(others["filterpy"]))
    if p.get("loaded"):
        out["steps_per_s_loaded"] = float(np.median(others["loaded"]))
        out["load_processes"] = load_processes
        out["load_reference_ratio"] = reference_ratio()
    return out


def _sweeps(cfg: EnvSpeedConfig) -> list[Sweep]:
    base = {"world": cfg.world, "fleet": list(cfg.fleet), "steps": cfg.steps, "repeats": cfg.repeats, "seed": cfg.seed}
    irsim = {**base, "steps": cfg.irsim_steps, "repeats": cfg.irsim_repeats, "baseline": "irsim"}
    room = load_config(sim_speed.SimSpeedConfig, "sim-speed", False)      # the probe runs on sim-speed's scene
    probe = {"baseline": "pymunk", "world": room.room_world, "fleet": list(room.fleet_scan), "scans": cfg.probe_scans}
    return [Sweep("env-speed", "fleetsim.benchmarks.studies.env_speed:cell",
                  ({**base, "localization": "ekf", "one_thread": True, "loaded": True}, {**base, "localization": "grt"}, irsim, probe),
                  concurrent=False,
                  cached=False)]


def _summarize(cfg: EnvSpeedConfig, results: list[list[dict]], quick: bool) -> dict:
    ekf, grt, irsim, probe = results[0]
    measured = irsim["steps_per_s"] is not None
    return {"study": "env-speed", "quick": quick, "machine": machine_info(), "steps_per_s": ekf["steps_per_s"],
            "one_thread_steps_per_s": ekf["one_thread_steps_per_s"],
            "threads_speedup": ekf["steps_per_s"] / ekf["one_thread_steps_per_s"],
            "filterpy_steps_per_s": ekf["filterpy_steps_per_s"],
            "compiled_ekf_speedup": ekf["steps_per_s"] / ekf["filterpy_steps_per_s"],
            "steps_per_s_loaded": ekf["steps_per_s_loaded"], "load_processes": ekf["load_processes"],
            "loaded_ratio": ekf["steps_per_s_loaded"] / ekf["steps_per_s"],
            "load_reference_ratio": ekf["load_reference_ratio"],
            "grt_steps_per_s": grt["steps_per_s"], "ekf_share": ekf["breakdown"]["ekf"], "breakdown": ekf["breakdown"],
            "setup": {"world": cfg.world, "robots": list(cfg.fleet), "steps": cfg.steps, "repeats": cfg.repeats,
                      "actions": "uniform random in [-1, 1]^3", "scan_threads": castpool.scan_threads()},
            "irsim_steps_per_s": irsim["steps_per_s"],
            "speedup_vs_irsim": ekf["steps_per_s"] / irsim["steps_per_s"] if measured else None,
            "grt_speedup_vs_irsim": grt["steps_per_s"] / irsim["steps_per_s"] if measured else None,
            "irsim_note": None if measured else irsim["note"], "irsim_version": irsim["irsim_version"],
            "irsim_scene": irsim["scene"], "irsim_setup": {"steps": cfg.irsim_steps, "repeats": cfg.irsim_repeats},
            "vm_pymunk_scans_per_s": probe["rate"], "vm_pymunk_reference": PROBE_REFERENCE}


def _tables(r: dict):
    rows = [Row("parallel-env steps/s, 5 robots, warehouse, EKF", r["steps_per_s"],
                target=load_targets("env-speed")["steps_per_s"]),
            Row("same with ground-truth poses (no EKF)", r["grt_steps_per_s"])]
    if "one_thread_steps_per_s" in r:         # results from before the cast threads have no such keys
        rows.insert(1, Row("same, sweeps on one thread (FLEETSIM_SCAN_THREADS=1)", r["one_thread_steps_per_s"]))
        rows.insert(2, Row(f"speed-up of {r['setup']['scan_threads']} cast threads over one (same run)",
                           r["threads_speedup"], fmt="{:.2f}", unit="x"))
    if "filterpy_steps_per_s" in r:          # nor from before the compiled EKF
        rows.insert(3, Row("same, EKF predict / update in filterpy (EKFConfig.backend='filterpy')",
                           r["filterpy_steps_per_s"]))
        rows.insert(4, Row("speed-up of the compiled EKF over filterpy's (same run)", r["compiled_ekf_speedup"],
                           fmt="{:.2f}", unit="x"))
    if "steps_per_s_loaded" in r:            # nor from before the loaded one
        rows.insert(5, Row(f"same, beside {r['load_processes']} busy processes (one per core; same run)",
                           r["steps_per_s_loaded"], target=">= 0.4x alone"))
        rows.insert(6, Row("loaded / alone (same run)", r["loaded_ratio"], fmt="{:.2f}", unit="x", target=">= 0.4"))
        rows.insert(7, Row("the same for a plain Python loop: the share the machine leaves (same run)",
                           r["load_reference_ratio"], fmt="{:.2f}", unit="x"))
    rows += [Row(f"share of step time: {LABELS[k]}", 100 * v, fmt="{:.0f}", unit="%")
             for k, v in r.get("breakdown", {"ekf": r["ekf_share"]}).items()]
    if "vm_pymunk_scans_per_s" in r:         # results from before the probe have no such key
        rows.append(Row("VM speed probe, this run: pymunk per-beam loop, machine_room (scans/s)",
                        r["vm_pymunk_scans_per_s"], fmt="{:,.0f}"))
    if "irsim_steps_per_s" in r:             # results from before the baseline have no such keys
        rows += [Row("IR-SIM, same scene, no EKF (this run)", r["irsim_steps_per_s"], fmt="{:,.1f}"),
                 Row("speed-up over IR-SIM (EKF steps/s / IR-SIM steps/s)", r["speedup_vs_irsim"], fmt="{:,.0f}",
                     unit="x"),
                 Row("same, ground-truth poses (no EKF, as IR-SIM)", r["grt_speedup_vs_irsim"], fmt="{:,.0f}", unit="x")]
    return [comparison("env-speed", rows, note=_note(r))]


def _note(r: dict) -> str:
    if "irsim_steps_per_s" not in r:
        return THESIS_SPEED_NOTE
    if r["irsim_steps_per_s"] is None:
        irsim = f"IR-SIM {r['irsim_note']}"
    else:
        s = r["irsim_scene"]
        agree = s["scan_agreement_at_start"]
        irsim = (f"IR-SIM {r['irsim_version']}: {len(s['robots'])} robots at our start poses with {s['sweeps']} lidars "
                 f"({s['beams_per_sweep']} beams, {s['fov_deg']:.0f} deg, {s['range_m'][1]:.0f} m), the warehouse as "
                 f"{s['obstacles']['polygons']} polygon obstacles ({s['obstacles']['segments']} edges), "
                 f"{s['collision_mode']} collisions, headless; its sweeps at the start lie "
                 f"{100 * agree['median_abs_m']:.1f} cm (median) from ours. Differences: "
                 + "; ".join(s["differences"]) + ".")
    probe = (f" The VM speed probe is sim-speed's pymunk baseline; {PROBE_REFERENCE}."
             if "vm_pymunk_scans_per_s" in r else "")
    return (f"{THESIS_SPEED_NOTE}{probe} IR-SIM has been quoted at ~44-76 steps/s and VMAS at ~48 steps/s (batch 1) for a "
            f"5-robot scene on this machine class, both without EKF; the IR-SIM row is measured here, in the same "
            f"run. {irsim}")


def _plots(r: dict) -> dict:
    def draw(fig):
        ax = fig.add_subplot()
        ms = 1e3 / r["steps_per_s"]
        left = 0.0
        for k, v in r["breakdown"].items():
            ax.barh(0, v * ms, left=left, label=LABELS[k])
            left += v * ms
        goal = float(load_targets("env-speed")["steps_per_s"].split()[-1].replace(",", ""))
        ax.axvline(1e3 / goal, color="k", ls="--", lw=1, label=f"target ({goal:.0f} steps/s)")
        ax.set_yticks([])
        ax.set_xlabel("ms per parallel-env step")
        ax.set_title(f"where a step's time goes ({r['steps_per_s']:.0f} steps/s)")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2)
    return {"breakdown": draw} if "breakdown" in r else {}


STUDY = Study("env-speed", EnvSpeedConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
