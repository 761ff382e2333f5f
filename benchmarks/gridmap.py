"""gridmap: how fast the thesis' input grids are built, one core, 224 x 224 at 0.05 m.

Keys (maps per second, median over repeats, single process, numba kernels single-threaded):
``binary_per_s`` — ``scan_points`` + ``binary_grid`` of one fused 720-bin scan;
``raytraced_per_s`` — ``raytraced_grid`` (its per-beam-layout tables are built once
before timing, as in any stream); ``raytraced_reference_per_s`` — the literal
Bresenham walk of thesis §5.2 (``raytraced_grid_reference``) on the same scans, for
comparison; ``accumulated_per_s`` — ``accumulated_grid`` of k = 10 scans' points moved
into the current frame with the robots' EKF poses (§4.2.2); ``static_crop_per_s`` —
``static_map_crop`` of the rasterized machine-room map at the EKF poses (§4.2.3).

Data: the fused scans and poses of a Care-O-bot and a Rob@Work driving the
``machine_room`` (seed 0), cycled through so every call sees a different scan.
"""
from __future__ import annotations

import itertools

import numpy as np

import worlds
from detector.gridmap import (THESIS, accumulated_grid, raytraced_grid, raytraced_grid_reference, scan_binary_grid,
                              scan_points, static_map_crop)
from fleetsim import World
from worlds.raster import rasterize

from .machine import machine_info, median_rate

WORLD, FLEET, SEED = "machine_room", ("cob", "raw"), 0


def _samples(steps: int) -> list[dict]:
    w = World(WORLD, FLEET, localization="ekf", seed=SEED)
    out = []
    for _ in range(steps):
        for name, obs in w.step().items():
            out.append({"robot": name, "scan": obs.fused, "pose": obs.estimate.pose.copy()})
    return out


def _cycling(fn, items):
    """A no-argument callable applying ``fn`` to the next item each call."""
    it = itertools.cycle(items)
    return lambda: fn(next(it))


def run(quick: bool = False) -> dict:
    steps, calls, repeats = (15, 200, 3) if quick else (60, 1000, 7)
    samples = _samples(steps)
    cfg, k = THESIS, THESIS.k
    histories = []
    for name in dict.fromkeys(s["robot"] for s in samples):
        mine = [s for s in samples if s["robot"] == name]
        pts = [scan_points(s["scan"]) for s in mine]
        poses = np.array([s["pose"] for s in mine])
        histories += [(pts[i - k:i], poses[i - k:i]) for i in range(k, len(mine) + 1)]
    grid = rasterize(worlds.load(WORLD))

    def binary(s):
        return scan_binary_grid(s["scan"], cfg)

    def raytraced(s):
        sc = s["scan"]
        return raytraced_grid(sc.ranges, sc.angles, cfg, sc.range_max, sc.range_min)

    def reference(s):
        sc = s["scan"]
        return raytraced_grid_reference(sc.ranges, sc.angles, cfg, sc.range_max, sc.range_min)

    def crop(s):
        return static_map_crop(grid.data, grid.origin, grid.resolution, s["pose"], cfg)

    def accumulated(h):
        return accumulated_grid(h[0], h[1], cfg)

    for fn in (binary, raytraced, crop):                 # compile, build the tables
        fn(samples[0])
    accumulated(histories[0])
    return {
        "study": "gridmap", "quick": quick, "machine": machine_info(),
        "binary_per_s": median_rate(_cycling(binary, samples), 1, calls, repeats),
        "raytraced_per_s": median_rate(_cycling(raytraced, samples), 1, calls, repeats),
        "raytraced_reference_per_s": median_rate(_cycling(reference, samples), 1, max(calls // 100, 3), repeats),
        "accumulated_per_s": median_rate(_cycling(accumulated, histories), 1, calls, repeats),
        "static_crop_per_s": median_rate(_cycling(crop, samples), 1, calls, repeats),
        "record_samples_per_s": _record_rate(0.2 if quick else 1.0),
        "setup": {"world": WORLD, "fleet": list(FLEET), "seed": SEED, "scans": len(samples),
                  "beams_per_scan": len(samples[0]["scan"].ranges), "grid_px": cfg.size_px,
                  "resolution_m": cfg.resolution_m, "k": k, "current_weight": cfg.current_weight,
                  "pose_source": "ekf", "map_cells": list(grid.shape), "calls": calls, "repeats": repeats},
    }


def _record_rate(minutes: float) -> float:
    """``fleetsim record`` throughput (thesis preset, MR+DYN-OBJ, EKF), samples per second
    of wall time, compression and writing included."""
    import tempfile

    from fleetsim.record import RecordSpec, record
    with tempfile.TemporaryDirectory() as tmp:
        m = record(RecordSpec.of_variant("MR+DYN-OBJ", minutes=minutes), f"{tmp}/rec", progress=False)
    return m["samples_per_s"]


def table(result: dict) -> str:
    """Markdown summary of a result."""
    rows = [("binary grid (scan_binary_grid: ranges straight to pixels)", result["binary_per_s"]),
            ("ray-traced grid (table-driven)", result["raytraced_per_s"]),
            ("ray-traced grid, Bresenham reference (§5.2)", result["raytraced_reference_per_s"]),
            (f"accumulated grid, k = {result['setup']['k']}", result["accumulated_per_s"]),
            ("static-map crop", result["static_crop_per_s"])]
    lines = ["| 224 x 224 maps per second, one core | value |", "|---|---:|"]
    lines += [f"| {name} | {value:,.0f} |" for name, value in rows]
    lines.append(f"| recording, samples/s (thesis protocol, 10 Hz) | {result['record_samples_per_s']:,.0f} |")
    lines.append(f"| ray tracing speed-up over the reference | "
                 f"{result['raytraced_per_s'] / result['raytraced_reference_per_s']:,.0f}x |")
    return "\n".join(lines)
