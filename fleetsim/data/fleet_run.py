"""The main job: simulate a fleet, write a pose log, a manifest and a picture."""
from __future__ import annotations

import json
import platform
from pathlib import Path

import numpy as np

from fleetsim.core.errors import UsageError
from fleetsim.core.occupancy import save_map
from fleetsim.localization.log import PoseLog, write_csv

from fleetsim import __version__
from fleetsim.progress import steps as progress_steps
from fleetsim.data.scanlog import ScanLog
from fleetsim.sim.world import World


def run_fleet(world: World, seconds: float, out_dir: str | Path, progress: bool = True,
              gif: bool = True, gif_every: int = 5, gif_fps: float = 5.0, record_scans: bool = False,
              video_format: str = "gif") -> dict:
    """Step ``world`` for ``seconds`` of simulated time (autopilot on every robot).

    Writes ``poses.csv`` (one row per robot per step: true pose and estimate with its
    covariance in ``map``, odometry pose in ``<robot>/odom``, features and associations;
    see :mod:`fleetsim.localization.log`), ``manifest.json`` (world, seed, fleet, settings, summary)
    and ``final.png`` (footprints, trails, fused scans); with ``gif``, an animation holds
    every ``gif_every``-th step (map, footprints, scans, goals, EKF covariance ellipses) at
    ``gif_fps``: ``run.gif``, or ``run.mp4`` with ``video_format="mp4"`` (:mod:`fleetsim.render.video`);
    with ``record_scans``, ``scans.npz`` holds every robot's raw scans (:mod:`fleetsim.data.scanlog`,
    listed under ``scans`` in the manifest). Returns the summary.
    """
    if not seconds > 0:
        raise UsageError(f"seconds must be > 0, got {seconds!r}")
    from fleetsim.render.video import FORMATS, require_video
    if video_format not in FORMATS:
        raise UsageError(f"video_format must be one of {', '.join(FORMATS)}, got {video_format!r}")
    if gif and video_format == "mp4":
        require_video()                       # fail before simulating, not after
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    n_steps = int(round(seconds / world.period_s))
    trails = {m.name: [m.pose] for m in world.movers}
    logs = {name: PoseLog(name) for name in world.robot_names}
    log_step(logs, world)
    scan_log = ScanLog(world) if record_scans else None
    if scan_log is not None:
        scan_log.add(world)
    frames = []
    for k in progress_steps(n_steps, world.spec.name, progress):
        world.step()
        log_step(logs, world)
        if scan_log is not None:
            scan_log.add(world)
        for m in world.movers:
            trails[m.name].append(m.pose)
        if gif and k % gif_every == 0:
            from fleetsim.render.pictures import fleet_frame
            frames.append(fleet_frame(world))
    if frames:
        from fleetsim.render.video import write_animation
        write_animation(frames, out / f"run.{video_format}", gif_fps)
    write_csv(list(logs.values()), out / "poses.csv")
    trails = {k: np.array(v) for k, v in trails.items()}
    errors = {k: log.errors() for k, log in logs.items()}
    summary = {
        "steps": n_steps, "sim_seconds": world.time,
        "distance_m": {k: float(np.sum(np.hypot(*np.diff(v[:, :2], axis=0).T))) for k, v in trails.items()},
        "goals_reached": {m.name: m.navigator.goals_reached for m in world.movers if m.navigator},
        "localization": {name: world.localizer.mode_of(name) for name in world.robot_names},
        "position_rmse_m": {k: float(np.sqrt(np.mean(np.sum(e[:, :2] ** 2, axis=1)))) for k, e in errors.items()},
    }
    manifest = {"fleetsim_version": __version__, "world": world.spec.name, "world_source": world.spec.source,
                "seed": world.seed, "robots": world.robot_names,
                "obstacles": [m.name for m in world.movers if m not in world.robots],
                "scan_hz": world.config.scan_hz, "physics_hz": world.config.physics_hz,
                "realism": world.config.realism is not None, "python": platform.python_version(),
                "summary": summary}
    if scan_log is not None:
        manifest["scans"] = scan_log.write(out)
        manifest["map"] = save_map(out, world.map_grid)     # the robots' static map, for export-bag's /map
    (out / "manifest.json").write_text(json.dumps(manifest, indent=2))
    from fleetsim.render.pictures import fleet_png
    fleet_png(world, out / "final.png", trails)
    return summary


def log_step(logs: dict[str, PoseLog], world: World) -> None:
    """Append the current step of every robot to its pose log."""
    for name, obs in world.observations.items():
        e = obs.estimate
        logs[name].add(world.time, world.robot(name).pose, e.pose, e.covariance, obs.odometry.pose,
                       e.features, e.associated, e.correct, e.nis, e.nis_dof)
