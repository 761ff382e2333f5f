"""sim-speed: ray casting and world stepping, single process, one thread.

Keys: ``scans_per_s`` — 541-beam robot-scans per second through the world's
scan path (beam generation, casting, noise, REP 117, Scan objects) in the ~150-segment
``machine_room`` with a 5-robot fleet; ``pymunk_scans_per_s`` — the naive per-beam
``segment_query_first`` loop on the same scene in the same run; ``warehouse_scans_per_s`` —
the same scan in the ~3,000-segment ``warehouse``; ``steps_per_s`` — full world steps
(autopilot, physics, odometry, every scanner once; ground-truth poses, so no EKF)
with 5 robots of 2 scanners each. Each measure is one cell; the cells run one after the
other in one process and are never reused from a cache. Configuration:
``benchmarks/studies/sim-speed.yaml``.
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import pymunk

from fleetsim import World
from fleetsim.sim.config import preset

from fleetsim.benchmarks.runner.config import load_targets
from fleetsim.benchmarks.runner.machine import machine_info, median_rate
from fleetsim.benchmarks.runner.report import THESIS_SPEED_NOTE, Row, comparison
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.runner.sweep import Sweep


@dataclass(frozen=True)
class SimSpeedConfig:
    room_world: str
    warehouse_world: str
    fleet_scan: tuple[str, ...]       # mixed fleet for the scan rates
    fleet_step: tuple[str, ...]       # 5 robots x 2 scanners for the step rates
    calls: int
    repeats: int
    pymunk_scans: int


def _world(name: str, fleet) -> World:
    w = World(name, tuple(fleet), preset("default"), localization="grt", seed=0)
    for _ in range(5):
        w.step()
    return w


def _pymunk_rate(world: World, scans: int) -> float:
    """Per-beam ``segment_query_first`` from each scanner, own robot filtered by group."""
    cfg = world.config.scanner
    local = cfg.local_angles()
    robots = world.robots
    done = 0
    t0 = time.perf_counter()
    while done < scans:
        r = robots[done % len(robots)]
        for s in r.scanners:
            p = r.pose
            c, si = np.cos(p[2]), np.sin(p[2])
            o = (p[0] + c * s.mount.x - si * s.mount.y, p[1] + si * s.mount.x + c * s.mount.y)
            filt = pymunk.ShapeFilter(group=r.shape.filter.group)
            for a in p[2] + s.mount.yaw + local:
                end = (o[0] + cfg.range_max_m * np.cos(a), o[1] + cfg.range_max_m * np.sin(a))
                world.space.segment_query_first(o, end, 0.0, filt)
            done += 1
    return done / (time.perf_counter() - t0)


def cell(p: dict) -> dict:
    """One measure: ``scans`` or ``pymunk`` (robot-scans/s) or ``steps`` (world steps/s)."""
    w = _world(p["world"], p["fleet"])
    if p["measure"] == "scans":
        w.scan()                              # compile
        n = sum(len(r.scanners) for r in w.robots)
        return {"rate": median_rate(w.scan, n, p["calls"], p["repeats"]), "segments": w.spec.segment_count()}
    if p["measure"] == "pymunk":
        return {"rate": _pymunk_rate(w, p["scans"])}
    if p["measure"] == "steps":
        return {"rate": median_rate(w.step, 1, p["calls"], p["repeats"])}
    raise ValueError(f"sim-speed: unknown measure {p['measure']!r}")


def _sweeps(cfg: SimSpeedConfig) -> list[Sweep]:
    t = {"calls": cfg.calls, "repeats": cfg.repeats}
    cells = ({"measure": "scans", "world": cfg.room_world, "fleet": list(cfg.fleet_scan), **t},
             {"measure": "pymunk", "world": cfg.room_world, "fleet": list(cfg.fleet_scan), "scans": cfg.pymunk_scans},
             {"measure": "scans", "world": cfg.warehouse_world, "fleet": list(cfg.fleet_scan), **t},
             {"measure": "steps", "world": cfg.room_world, "fleet": list(cfg.fleet_step), **t},
             {"measure": "steps", "world": cfg.warehouse_world, "fleet": list(cfg.fleet_step), **t})
    return [Sweep("sim-speed", "fleetsim.benchmarks.studies.sim_speed:cell", cells, concurrent=False, cached=False)]


def _summarize(cfg: SimSpeedConfig, results: list[list[dict]], quick: bool) -> dict:
    scans, pym, wh, steps, wh_steps = results[0]
    c = preset("default")
    return {
        "study": "sim-speed", "quick": quick, "machine": machine_info(),
        "scans_per_s": scans["rate"], "pymunk_scans_per_s": pym["rate"], "speedup_vs_pymunk": scans["rate"] / pym["rate"],
        "warehouse_scans_per_s": wh["rate"], "warehouse_cost_ratio": scans["rate"] / wh["rate"],
        "steps_per_s": steps["rate"], "warehouse_steps_per_s": wh_steps["rate"],
        "scene": {"room_world": cfg.room_world, "room_segments": scans["segments"],
                  "warehouse_segments": wh["segments"], "fleet_scan": list(cfg.fleet_scan),
                  "fleet_step": list(cfg.fleet_step), "beams_per_scan": c.scanner.beams,
                  "scan_hz": c.scan_hz, "physics_hz": c.physics_hz},
    }


def _tables(r: dict):
    s, t = r["scene"], load_targets("sim-speed")
    rows = [Row("robot-scans/s, machine_room", r["scans_per_s"], target=t["scans_per_s"]),
            Row("pymunk segment_query_first loop, same scene", r["pymunk_scans_per_s"]),
            Row("robot-scans/s, warehouse", r["warehouse_scans_per_s"]),
            Row("world steps/s, 5 robots x 2 scanners, machine_room", r["steps_per_s"], target=t["steps_per_s"]),
            Row("world steps/s, 5 robots x 2 scanners, warehouse", r["warehouse_steps_per_s"]),
            Row("speed-up over pymunk", r["speedup_vs_pymunk"], fmt="{:.1f}", unit="x", target=t["speedup_vs_pymunk"]),
            Row(f"cost growth {s['room_segments']} -> {s['warehouse_segments']} segments", r["warehouse_cost_ratio"],
                fmt="{:.2f}", unit="x", target=t["warehouse_cost_ratio"])]
    return [comparison("sim-speed", rows, note=THESIS_SPEED_NOTE)]


def _plots(r: dict) -> dict:
    def draw(fig):
        ax = fig.add_subplot()
        names = ["ours, machine_room", "pymunk loop, machine_room", "ours, warehouse"]
        vals = [r["scans_per_s"], r["pymunk_scans_per_s"], r["warehouse_scans_per_s"]]
        ax.barh(names, vals, color=["tab:blue", "tab:gray", "tab:blue"])
        ax.set_xscale("log")
        ax.set_xlabel("541-beam robot-scans per second (log)")
        ax.set_title("scan throughput, one thread")
    return {"scans": draw}


STUDY = Study("sim-speed", SimSpeedConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
