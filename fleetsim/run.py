"""The main job: simulate a fleet, write a pose log, a manifest and a picture."""
from __future__ import annotations

import csv
import json
import platform
from pathlib import Path

import numpy as np
from tqdm import tqdm

from . import __version__
from .world import World

POSE_LOG_FIELDS = ("t", "robot", "x", "y", "yaw", "odom_x", "odom_y", "odom_yaw")


def run_fleet(world: World, seconds: float, out_dir: str | Path, progress: bool = True) -> dict:
    """Step ``world`` for ``seconds`` of simulated time (autopilot on every robot).

    Writes ``poses.csv`` (one row per robot per step: true pose in ``map`` and odometry
    pose in ``<robot>/odom``), ``manifest.json`` (world, seed, fleet, settings, summary)
    and ``final.png`` (footprints, trails, fused scans). Returns the summary.
    """
    if not seconds > 0:
        raise ValueError(f"seconds must be > 0, got {seconds!r}")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    n_steps = int(round(seconds / world.period_s))
    trails = {m.name: [m.pose] for m in world.movers}
    with open(out / "poses.csv", "w", newline="") as f:
        log = csv.writer(f)
        log.writerow(POSE_LOG_FIELDS)
        _log_step(log, world)
        for _ in tqdm(range(n_steps), desc=f"{world.spec.name}", unit="step", disable=not progress):
            world.step()
            _log_step(log, world)
            for m in world.movers:
                trails[m.name].append(m.pose)
    trails = {k: np.array(v) for k, v in trails.items()}
    summary = {
        "steps": n_steps, "sim_seconds": world.time,
        "distance_m": {k: float(np.sum(np.hypot(*np.diff(v[:, :2], axis=0).T))) for k, v in trails.items()},
        "goals_reached": {m.name: m.navigator.goals_reached for m in world.movers if m.navigator},
    }
    manifest = {"fleetsim_version": __version__, "world": world.spec.name, "world_source": world.spec.source,
                "seed": world.seed, "robots": world.robot_names,
                "obstacles": [m.name for m in world.movers if m not in world.robots],
                "scan_hz": world.config.scan_hz, "physics_hz": world.config.physics_hz,
                "realism": world.config.realism is not None, "python": platform.python_version(),
                "summary": summary}
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2))
    from .render import fleet_png
    fleet_png(world, out / "final.png", trails)
    return summary


def _log_step(log, world: World) -> None:
    for name, obs in world.observations.items():
        p = world.robot(name).pose
        o = obs.odometry.pose
        log.writerow([f"{world.time:.3f}", name, *(f"{v:.5f}" for v in p), *(f"{v:.5f}" for v in o)])
