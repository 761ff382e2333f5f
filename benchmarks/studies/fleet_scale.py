"""fleet-scale: the cost of a world step as the fleet grows to the size of a real site.

One row per fleet size (``robots``) and pose source (``grt``: ground-truth poses, ``ekf``:
every robot's own filter) in a large world (``world``, the 100 x 60 m ``fulfilment_hall``),
robots alternating Rob@Work / Care-O-bot on the autopilot, ``default`` preset. Each row:
``ms_per_step`` (median wall time of :meth:`World.step` over ``steps`` steps after
``warmup``), ``realtime`` (x real time at the scan rate, 12.5 Hz), ``robot_scans_per_s``
and ``beams_per_s`` (the fair unit across simulators: two or three 541-beam S300s per
robot), ``per_robot_ms`` and ``per_robot_ratio`` (per-robot cost against the smallest
fleet of the same pose source), ``shares`` of the step by stage (from ``World.times``:
``casting`` (sweeps, noise, messages), ``physics``, ``autopilot``, ``localization`` (the
pose source), ``observation`` (odometry and the observation records: the rest of the
step)), and ``rss_per_robot_kib`` (the growth of the process' resident set from before
the world was built to after the warm-up, per robot; cells run one after another in one
process, so a later cell may reuse memory an earlier one freed). The ``env`` rows step
the PettingZoo environment (:func:`fleetsim.envs.fleet_v0.parallel_env`, EKF, full
observations) with ``env_agents`` agents and random actions, measured as ``env-speed`` measures
it (:func:`fleetsim.benchmarks.studies.env_speed.cell`, one repeat): ``steps_per_s``.

Summary keys the targets check: ``per_robot_ratio_<n>_<grt|ekf>``, ``realtime_<n>_<grt|ekf>``
for every fleet size measured. Timings: one process, cells one after the other, never
reused from a cache. Configuration: ``benchmarks/studies/fleet-scale.yaml``.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from fleetsim import World
from fleetsim.sim.config import preset

from fleetsim.benchmarks.runner.config import load_targets
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.report import THESIS_SPEED_NOTE, Row, comparison
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.runner.sweep import Sweep
from fleetsim.benchmarks.studies.soak import rss_mib

SHARES = ("casting", "physics", "autopilot", "localization", "observation")


@dataclass(frozen=True)
class FleetScaleConfig:
    world: str
    fleet_types: tuple[str, ...]    # robot i is fleet_types[i % len(fleet_types)]
    robots: tuple[int, ...]         # fleet sizes, smallest first (the per-robot reference)
    localization: tuple[str, ...]   # pose sources: grt, ekf
    warmup: int                     # steps before timing
    steps: int                      # timed steps
    env_agents: tuple[int, ...]     # PettingZoo fleet sizes
    env_steps: int
    seed: int


def _fleet(types, n: int) -> tuple[str, ...]:
    return tuple(types[i % len(types)] for i in range(n))


def cell(p: dict) -> dict:
    """One row: a World (``measure: world``) or the parallel env (``measure: env``)."""
    if p["measure"] == "env":
        return _env_cell(p)
    rss0 = rss_mib()
    w = World(p["world"], _fleet(p["fleet_types"], p["robots"]), preset("default"),
              localization=p["localization"], seed=p["seed"])
    for _ in range(p["warmup"]):
        w.step()
    rss = 1024 * (rss_mib() - rss0)
    w.times.clear()
    per_step = []
    for _ in range(p["steps"]):
        t0 = time.perf_counter()
        w.step()
        per_step.append(time.perf_counter() - t0)
    t = w.times.seconds
    total = t["step"]
    rest = total - t["scans"] - t["physics"] - t["autopilot"] - t["pose"] - t["hooks"]
    shares = dict(zip(SHARES, (v / total for v in (t["scans"], t["physics"], t["autopilot"], t["pose"], rest))))
    return {"ms_per_step": 1e3 * float(np.median(per_step)), "scanners": sum(len(r.scanners) for r in w.robots),
            "beams": int(w._scanner_array.beam_start[-1]), "rss_kib": rss, "shares": shares}


def _env_cell(p: dict) -> dict:
    """env-speed's measurement (random actions, one repeat) with ``agents`` agents."""
    from fleetsim.benchmarks.studies import env_speed      # lazily: pettingzoo is only needed for these rows
    r = env_speed.cell({"world": p["world"], "fleet": list(_fleet(p["fleet_types"], p["agents"])),
                        "localization": "ekf", "steps": p["steps"], "repeats": 1, "seed": p["seed"]})
    return {"steps_per_s": r["steps_per_s"]}


def _sweeps(cfg: FleetScaleConfig) -> list[Sweep]:
    base = {"world": cfg.world, "fleet_types": list(cfg.fleet_types), "seed": cfg.seed}
    cells = [{**base, "measure": "world", "robots": n, "localization": loc, "warmup": cfg.warmup, "steps": cfg.steps}
             for loc in cfg.localization for n in cfg.robots]
    cells += [{**base, "measure": "env", "agents": n, "steps": cfg.env_steps} for n in cfg.env_agents]
    return [Sweep("fleet-scale", "fleetsim.benchmarks.studies.fleet_scale:cell", cells, concurrent=False,
                  cached=False)]


def _summarize(cfg: FleetScaleConfig, results: list[list[dict]], quick: bool) -> dict:
    res = iter(results[0])
    c = preset("default")
    rows, out = [], {}
    for loc in cfg.localization:
        ref = None
        for n in cfg.robots:
            r = next(res)
            ms = r["ms_per_step"]
            per_robot = ms / n
            ref = ref or per_robot
            steps_per_s = 1e3 / ms
            row = {"robots": n, "localization": loc, "ms_per_step": ms, "realtime": steps_per_s / c.scan_hz,
                   "robot_scans_per_s": steps_per_s * r["scanners"], "beams_per_s": steps_per_s * r["beams"],
                   "per_robot_ms": per_robot, "per_robot_ratio": per_robot / ref, "shares": r["shares"],
                   "rss_per_robot_kib": r["rss_kib"] / n}
            rows.append(row)
            out[f"per_robot_ratio_{n}_{loc}"] = row["per_robot_ratio"]
            out[f"realtime_{n}_{loc}"] = row["realtime"]
    env = {n: next(res)["steps_per_s"] for n in cfg.env_agents}
    return {"study": "fleet-scale", "quick": quick, "machine": machine_info(), "rows": rows, **out,
            "env_steps_per_s": {str(n): v for n, v in env.items()},
            "setup": {"world": cfg.world, "fleet_types": list(cfg.fleet_types), "warmup": cfg.warmup,
                      "steps": cfg.steps, "env_steps": cfg.env_steps, "scan_hz": c.scan_hz,
                      "beams_per_scan": c.scanner.beams}}


def _tables(r: dict):
    targets = load_targets("fleet-scale")
    rows = []
    for row in r["rows"]:
        n, loc = row["robots"], row["localization"]
        s = row["shares"]
        split = ", ".join(f"{k} {100 * s[k]:.0f}%" for k in SHARES)
        name = f"{n} robots, {loc.upper()}"
        rows += [Row(f"{name}: ms per step ({split})", row["ms_per_step"], fmt="{:,.1f}", unit=" ms"),
                 Row(f"{name}: x real time ({r['setup']['scan_hz']:g} Hz)", row["realtime"], fmt="{:,.2f}", unit="x",
                     target=targets.get(f"realtime_{n}_{loc}", "")),
                 Row(f"{name}: robot-scans/s, beams/s", f"{row['robot_scans_per_s']:,.0f}, {row['beams_per_s']:,.0f}"),
                 Row(f"{name}: per-robot cost vs the smallest fleet; RSS per robot",
                     f"{row['per_robot_ratio']:.2f}x; {row['rss_per_robot_kib']:,.0f} KiB",
                     target=targets.get(f"per_robot_ratio_{n}_{loc}", ""))]
    rows += [Row(f"PettingZoo parallel env, {n} agents, EKF: steps/s", v, fmt="{:,.1f}")
             for n, v in r["env_steps_per_s"].items()]
    note = (f"{THESIS_SPEED_NOTE} World: {r['setup']['world']}; robots alternate "
            f"{' / '.join(r['setup']['fleet_types'])} on the autopilot; {r['setup']['steps']} timed steps after "
            f"{r['setup']['warmup']} warm-up steps, median. Per-robot cost moves with where the robots stand (a beam "
            "down an open aisle costs more than one stopped by a rack), so compare rows of one run.")
    return [comparison("fleet-scale", rows, note=note)]


def _plots(r: dict) -> dict:
    def draw(fig):
        ax = fig.add_subplot()
        for loc in dict.fromkeys(row["localization"] for row in r["rows"]):
            rows = [row for row in r["rows"] if row["localization"] == loc]
            n = np.array([row["robots"] for row in rows])
            ms = np.array([row["ms_per_step"] for row in rows])
            ax.loglog(n, ms, "o-", label=loc.upper())
            ax.loglog(n, ms[0] * n / n[0], ":", color=ax.lines[-1].get_color(), lw=1, label=f"linear from {n[0]}")
        ax.axhline(1e3 / r["setup"]["scan_hz"], color="k", ls="--", lw=1, label="real time")
        ax.set_xlabel("robots")
        ax.set_ylabel("ms per world step")
        ax.set_title(f"world step against fleet size, {r['setup']['world']}")
        ax.legend(fontsize=8)
    return {"ms_per_step": draw}


STUDY = Study("fleet-scale", FleetScaleConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
