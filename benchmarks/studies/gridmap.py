"""gridmap: how fast the thesis' input grids are built, one core, 224 x 224 at 0.05 m.

Keys (maps per second, median over repeats, single process, numba kernels single-threaded):
``binary_per_s`` — ``scan_points`` + ``binary_grid`` of one fused 720-bin scan;
``raytraced_per_s`` — ``raytraced_grid`` (its per-beam-layout tables are built once
before timing, as in any stream); ``raytraced_reference_per_s`` — the literal
Bresenham walk of thesis §5.2 (``raytraced_grid_reference``) on the same scans, for
comparison; ``accumulated_per_s`` — ``accumulated_grid`` of k = 10 scans' points moved
into the current frame with the robots' EKF poses (§4.2.2); ``static_crop_per_s`` —
``static_map_crop`` of the rasterized machine-room map at the EKF poses (§4.2.3);
``record_samples_per_s`` — ``fleetsim record`` throughput (thesis preset, MR+DYN-OBJ).

Data: the fused scans and poses of a Care-O-bot and a Rob@Work driving the
``machine_room`` (seed 0), cycled through so every call sees a different scan. Each
measure is one cell; the cells run one after the other in one process and are never
reused from a cache. Configuration: ``benchmarks/studies/gridmap.yaml``.
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from fleetsim import worlds
from fleetsim.detector.grids.representations import (THESIS, accumulated_grid, raytraced_grid, raytraced_grid_reference, scan_binary_grid,
                              scan_points, static_map_crop)
from fleetsim import World
from fleetsim.worlds.raster import rasterize

from fleetsim.benchmarks.runner.config import load_targets
from fleetsim.benchmarks.runner.machine import machine_info, median_rate
from fleetsim.benchmarks.runner.report import THESIS_SPEED_NOTE, Row, comparison
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.runner.sweep import Sweep

MEASURES = ("binary", "raytraced", "raytraced_reference", "accumulated", "static_crop")


@dataclass(frozen=True)
class GridmapConfig:
    world: str
    fleet: tuple[str, ...]
    seed: int
    steps: int              # simulated steps whose fused scans are cycled through
    calls: int
    repeats: int
    record_minutes: float


@lru_cache(maxsize=2)
def _samples(world: str, fleet: tuple, seed: int, steps: int) -> tuple:
    """Fused scans and EKF poses of every robot over ``steps`` (shared by the cells of one
    process, which run one after the other)."""
    w = World(world, fleet, localization="ekf", seed=seed)
    out = []
    for _ in range(steps):
        for name, obs in w.step().items():
            out.append({"robot": name, "scan": obs.fused, "pose": obs.estimate.pose.copy()})
    return tuple(out)


def _histories(samples, k):
    out = []
    for name in dict.fromkeys(s["robot"] for s in samples):
        mine = [s for s in samples if s["robot"] == name]
        pts = [scan_points(s["scan"]) for s in mine]
        poses = np.array([s["pose"] for s in mine])
        out += [(pts[i - k:i], poses[i - k:i]) for i in range(k, len(mine) + 1)]
    return out


def _grid_fn(measure: str, world: str):
    cfg = THESIS
    if measure == "binary":
        return lambda s: scan_binary_grid(s["scan"], cfg)
    if measure in ("raytraced", "raytraced_reference"):
        fn = raytraced_grid if measure == "raytraced" else raytraced_grid_reference
        return lambda s: fn(s["scan"].ranges, s["scan"].angles, cfg, s["scan"].range_max, s["scan"].range_min)
    if measure == "static_crop":
        grid = rasterize(worlds.load(world))
        return lambda s: static_map_crop(grid, s["pose"], cfg)
    if measure == "accumulated":
        return lambda h: accumulated_grid(h[0], h[1], cfg)
    raise ValueError(f"gridmap: unknown measure {measure!r}; measures: {', '.join(MEASURES)}, record")


def cell(p: dict) -> dict:
    """Maps (or recorded samples) per second of one measure."""
    if p["measure"] == "record":
        return {"rate": _record_rate(p["minutes"])}
    samples = _samples(p["world"], tuple(p["fleet"]), p["seed"], p["steps"])
    items = _histories(samples, THESIS.k) if p["measure"] == "accumulated" else samples
    fn = _grid_fn(p["measure"], p["world"])
    fn(items[0])                                   # compile, build the tables
    it = itertools.cycle(items)
    return {"rate": median_rate(lambda: fn(next(it)), 1, p["calls"], p["repeats"]), "scans": len(samples),
            "beams_per_scan": len(samples[0]["scan"].ranges)}


def _record_rate(minutes: float) -> float:
    """``fleetsim record`` throughput (thesis preset, MR+DYN-OBJ, EKF), samples per second
    of wall time, compression and writing included."""
    import tempfile

    from fleetsim.data.record import RecordSpec, record
    with tempfile.TemporaryDirectory() as tmp:
        m = record(RecordSpec.of_variant("MR+DYN-OBJ", minutes=minutes), f"{tmp}/rec", progress=False)
    return m["samples_per_s"]


def _sweeps(cfg: GridmapConfig) -> list[Sweep]:
    base = {"world": cfg.world, "fleet": list(cfg.fleet), "seed": cfg.seed, "steps": cfg.steps,
            "repeats": cfg.repeats}
    cells = [{**base, "measure": m, "calls": max(cfg.calls // 100, 3) if m == "raytraced_reference" else cfg.calls}
             for m in MEASURES] + [{"measure": "record", "minutes": cfg.record_minutes}]
    return [Sweep("gridmap", "fleetsim.benchmarks.studies.gridmap:cell", tuple(cells), concurrent=False, cached=False)]


def _summarize(cfg: GridmapConfig, results: list[list[dict]], quick: bool) -> dict:
    by = dict(zip(MEASURES + ("record",), results[0]))
    c = THESIS
    grid = rasterize(worlds.load(cfg.world))
    return {"study": "gridmap", "quick": quick, "machine": machine_info(),
            **{f"{m}_per_s": by[m]["rate"] for m in MEASURES}, "record_samples_per_s": by["record"]["rate"],
            "setup": {"world": cfg.world, "fleet": list(cfg.fleet), "seed": cfg.seed, "scans": by["binary"]["scans"],
                      "beams_per_scan": by["binary"]["beams_per_scan"], "grid_px": c.size_px,
                      "resolution_m": c.resolution_m, "k": c.k, "current_weight": c.current_weight,
                      "pose_source": "ekf", "map_cells": list(grid.shape), "calls": cfg.calls, "repeats": cfg.repeats}}


def _tables(r: dict):
    t = load_targets("gridmap")
    rows = [Row("binary grid (scan_binary_grid: ranges straight to pixels)", r["binary_per_s"],
                target=t["binary_per_s"]),
            Row("ray-traced grid (table-driven)", r["raytraced_per_s"], target=t["raytraced_per_s"]),
            Row("ray-traced grid, Bresenham reference (§5.2)", r["raytraced_reference_per_s"]),
            Row(f"accumulated grid, k = {r['setup']['k']}", r["accumulated_per_s"], target=t["accumulated_per_s"]),
            Row("static-map crop", r["static_crop_per_s"], target=t["static_crop_per_s"]),
            Row("recording, samples/s (thesis protocol, 10 Hz)", r["record_samples_per_s"],
                target=t["record_samples_per_s"]),
            Row("ray tracing speed-up over the reference", r["raytraced_per_s"] / r["raytraced_reference_per_s"],
                unit="x")]
    return [comparison("224 x 224 maps per second, one core", rows,
                       note=THESIS_SPEED_NOTE)]


def _plots(r: dict) -> dict:
    def draw(fig):
        ax = fig.add_subplot()
        names = ["binary", "ray-traced", "Bresenham reference", "accumulated (k=10)", "static crop"]
        ax.barh(names, [r[f"{m}_per_s"] for m in MEASURES], color="tab:blue")
        ax.set_xscale("log")
        ax.set_xlabel("224 x 224 grids per second, one core (log)")
        ax.set_title("grid building")
    return {"grids": draw}


STUDY = Study("gridmap", GridmapConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
