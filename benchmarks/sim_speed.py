"""sim-speed: ray casting and world stepping, single process, one thread.

Keys (issue 2): ``scans_per_s`` — 541-beam robot-scans per second through the world's
scan path (beam generation, casting, noise, REP 117, Scan objects) in the ~150-segment
``machine_room`` with a 5-robot fleet; ``pymunk_scans_per_s`` — the naive per-beam
``segment_query_first`` loop on the same scene in the same run; ``warehouse_scans_per_s`` —
the same scan in the ~3,000-segment ``warehouse``; ``steps_per_s`` — full world steps
(autopilot, physics, odometry, every scanner once; ground-truth poses, so no EKF)
with 5 robots of 2 scanners each.
"""
from __future__ import annotations

import time

import numpy as np
import pymunk

from fleetsim import World
from fleetsim.config import preset

from .machine import machine_info, median_rate

FLEET_MIXED = ("cob", "raw", "agv", "cob", "raw")
FLEET_TWO_SCANNERS = ("raw", "agv", "raw", "agv", "raw")


def _scan_rate(world: World, calls: int, repeats: int) -> float:
    n = sum(len(r.scanners) for r in world.robots)
    return median_rate(world.scan, n, calls, repeats)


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


def run(quick: bool = False) -> dict:
    calls, repeats = (20, 3) if quick else (200, 7)
    cfg = preset("default")
    room = World("machine_room", FLEET_MIXED, cfg, localization="grt", seed=0)
    for _ in range(5):
        room.step()
    warehouse = World("warehouse", FLEET_MIXED, cfg, localization="grt", seed=0)
    for _ in range(5):
        warehouse.step()
    room.scan()  # compile
    scans = _scan_rate(room, calls, repeats)
    pym = _pymunk_rate(room, 10 if quick else 60)
    wh = _scan_rate(warehouse, calls, repeats)
    stepper = World("machine_room", FLEET_TWO_SCANNERS, cfg, localization="grt", seed=0)
    wh_stepper = World("warehouse", FLEET_TWO_SCANNERS, cfg, localization="grt", seed=0)
    steps = median_rate(stepper.step, 1, calls, repeats)
    wh_steps = median_rate(wh_stepper.step, 1, calls, repeats)
    return {
        "study": "sim-speed", "quick": quick, "machine": machine_info(),
        "scans_per_s": scans, "pymunk_scans_per_s": pym, "speedup_vs_pymunk": scans / pym,
        "warehouse_scans_per_s": wh, "warehouse_cost_ratio": scans / wh,
        "steps_per_s": steps, "warehouse_steps_per_s": wh_steps,
        "scene": {"room_world": "machine_room", "room_segments": room.spec.segment_count(),
                  "warehouse_segments": warehouse.spec.segment_count(), "fleet_scan": list(FLEET_MIXED),
                  "fleet_step": list(FLEET_TWO_SCANNERS), "beams_per_scan": cfg.scanner.beams,
                  "scan_hz": cfg.scan_hz, "physics_hz": cfg.physics_hz},
    }


def table(result: dict) -> str:
    """Markdown summary of a result."""
    rows = [("robot-scans/s, machine_room", result["scans_per_s"]),
            ("pymunk segment_query_first loop, same scene", result["pymunk_scans_per_s"]),
            ("robot-scans/s, warehouse", result["warehouse_scans_per_s"]),
            ("world steps/s, 5 robots x 2 scanners, machine_room", result["steps_per_s"]),
            ("world steps/s, 5 robots x 2 scanners, warehouse", result["warehouse_steps_per_s"])]
    s = result["scene"]
    lines = ["| measure | value |", "|---|---:|"] + [f"| {k} | {v:,.0f} |" for k, v in rows]
    lines.append(f"| speed-up over pymunk | {result['speedup_vs_pymunk']:.1f}x |")
    lines.append(f"| cost growth {s['room_segments']} -> {s['warehouse_segments']} segments | "
                 f"{result['warehouse_cost_ratio']:.2f}x |")
    return "\n".join(lines)
