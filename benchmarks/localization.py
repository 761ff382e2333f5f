"""localization: the per-robot EKF's consistency, accuracy, association quality and cost.

Keys (issue 3): ``mean_nees`` and ``nees_band`` — the run-averaged NEES of one robot in
the ``machine_room`` over seeded runs, its time mean, and the 95% band of χ²(runs·3)/runs;
``position_rmse_m`` over those runs; ``room_rmse_m`` / ``corridor_rmse_m`` — one robot
driving a generated feature-poor corridor (theme ``corridor``) at 0.5 m/s into its
feature-rich end room, error while in the room / in the corridor; ``association_accuracy``
— associations whose feature beams hit the associated landmark's object (scan truth);
``ekf_us_per_robot_scan`` — feature extraction + association + predict + update, median
per robot per scan.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from fleetsim import World, preset
from localization.consistency import monte_carlo_nees, nees, pose_error
from worlds import Spawn
from worlds.generator import generate

from .machine import machine_info

CORRIDOR = dict(seed=0, theme="corridor", size=(34.0, 8.0), n_robots=2)
CORRIDOR_START = (1.5, 3.7, 0.0)
CORRIDOR_SPEED_MPS = 0.5


def machine_room_runs(runs: int, seconds: float, fleet=("raw", "cob")) -> dict:
    """Seeded autopilot runs; the first robot's NEES, errors and associations."""
    nees_runs, errors, assoc, correct, timings = [], [], 0, 0, []
    for seed in range(runs):
        w = World("machine_room", fleet, preset("default"), localization="ekf", seed=seed)
        name = w.robot_names[0]
        series = []
        for _ in range(int(seconds / w.period_s)):
            obs = w.step()[name]
            e = pose_error(obs.estimate.pose, w.robot(name).pose)
            series.append(float(nees(e, obs.estimate.covariance)))
            errors.append(e)
            assoc += obs.estimate.associated
            correct += obs.estimate.correct
        nees_runs.append(series)
        timings += w.localizer.filter_us
    judged = monte_carlo_nees(np.array(nees_runs))
    errors = np.array(errors)
    return {"judged": judged, "position_rmse_m": float(np.sqrt(np.mean(np.sum(errors[:, :2] ** 2, axis=1)))),
            "heading_rmse_rad": float(np.sqrt(np.mean(errors[:, 2] ** 2))),
            "association_accuracy": correct / max(assoc, 1), "associations": assoc,
            "ekf_us_per_robot_scan": float(np.median(timings))}


def corridor_run(seed: int = 0) -> dict:
    """One Rob@Work-like robot through the feature-poor corridor into the end room: it
    follows a planned path to a free goal in the room at 0.5 m/s (simulator-side
    steering on the true pose; the EKF only estimates)."""
    spec = generate(**CORRIDOR)
    spec = dataclasses.replace(spec, spawns=(Spawn(CORRIDOR_START),))
    w = World(spec, ("raw",), preset("default"), autopilot=False, localization="ekf", seed=seed)
    name = w.robot_names[0]
    corridor, room = spec.room("corridor"), spec.room("end_room")
    planner = w.planner_for(0.45)
    goal = planner.sample_free(room, np.random.default_rng(CORRIDOR["seed"]))
    path = planner.plan(CORRIDOR_START[:2], goal)
    track = {"t": [], "x_m": [], "error_m": [], "std_m": [], "where": []}
    for waypoint in path[1:]:
        while np.hypot(*(waypoint - w.robot(name).pose[:2])) > 0.15 and w.time < 200:
            p = w.robot(name).pose
            d = waypoint - p[:2]
            v = CORRIDOR_SPEED_MPS * d / np.hypot(*d)
            c, s = np.cos(p[2]), np.sin(p[2])
            obs = w.step({name: (c * v[0] + s * v[1], -s * v[0] + c * v[1], -p[2])})[name]
            e = pose_error(obs.estimate.pose, w.robot(name).pose)
            xy = w.robot(name).pose[:2]
            track["t"].append(w.time)
            track["x_m"].append(float(xy[0]))
            track["error_m"].append(float(np.hypot(*e[:2])))
            track["std_m"].append(float(np.sqrt(np.trace(obs.estimate.covariance[:2, :2]))))
            track["where"].append("room" if room.contains(xy)[0] else "corridor" if corridor.contains(xy)[0] else "door")
    err, std = np.array(track["error_m"]), np.array(track["std_m"])
    where = np.array(track["where"])
    return {"room_rmse_m": float(np.sqrt(np.mean(err[where == "room"] ** 2))),
            "corridor_rmse_m": float(np.sqrt(np.mean(err[where == "corridor"] ** 2))),
            "corridor_peak_std_m": float(std[where == "corridor"].max()),
            "start_std_m": float(std[0]), "room_final_std_m": float(std[-1]), "track": track}


def run(quick: bool = False) -> dict:
    runs, seconds = (10, 10.0) if quick else (20, 60.0)
    mr = machine_room_runs(runs, seconds)
    cor = corridor_run()
    judged = mr["judged"]
    return {"study": "localization", "quick": quick, "machine": machine_info(),
            "mean_nees": judged["mean_nees"], "nees_band": judged["nees_band"],
            "nees_fraction_in_band": judged["fraction_in_band"],
            "position_rmse_m": mr["position_rmse_m"], "heading_rmse_rad": mr["heading_rmse_rad"],
            "room_rmse_m": cor["room_rmse_m"], "corridor_rmse_m": cor["corridor_rmse_m"],
            "corridor_peak_std_m": cor["corridor_peak_std_m"], "room_final_std_m": cor["room_final_std_m"],
            "association_accuracy": mr["association_accuracy"], "associations": mr["associations"],
            "ekf_us_per_robot_scan": mr["ekf_us_per_robot_scan"],
            "setup": {"runs": runs, "seconds": seconds, "world": "machine_room", "fleet": ["raw", "cob"],
                      "judged_robot": "raw_0", "corridor": {k: list(v) if isinstance(v, tuple) else v
                                                            for k, v in CORRIDOR.items()},
                      "odometry": "nominal", "scan_hz": 12.5},
            "nees_per_step": judged["per_step"].tolist(), "corridor_track": cor["track"]}


def table(r: dict) -> str:
    lo, hi = r["nees_band"]
    rows = [("mean NEES (machine room, %d runs)" % r["setup"]["runs"], f"{r['mean_nees']:.2f}"),
            ("95% band", f"[{lo:.2f}, {hi:.2f}]"),
            ("steps with run-averaged NEES in band", f"{100 * r['nees_fraction_in_band']:.0f}%"),
            ("position RMSE, machine room", f"{r['position_rmse_m']:.3f} m"),
            ("RMSE in the feature-rich end room", f"{r['room_rmse_m']:.3f} m"),
            ("RMSE in the feature-poor corridor", f"{r['corridor_rmse_m']:.3f} m"),
            ("association accuracy", f"{100 * r['association_accuracy']:.2f}% of {r['associations']}"),
            ("EKF cost per robot per scan", f"{r['ekf_us_per_robot_scan']:.0f} µs")]
    return "\n".join(["| measure | value |", "|---|---:|"] + [f"| {k} | {v} |" for k, v in rows])
