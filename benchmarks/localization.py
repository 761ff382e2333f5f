"""localization: the per-robot EKF's consistency, accuracy, association quality and cost.

Keys: ``mean_nees`` and ``nees_band`` — the run-averaged NEES of one robot in
the ``machine_room`` over seeded runs, its time mean, and the 95% band of χ²(runs·3)/runs;
``position_rmse_m`` over those runs; ``room_rmse_m`` / ``corridor_rmse_m`` — one robot
driving a generated feature-poor corridor (theme ``corridor``) at 0.5 m/s into its
feature-rich end room, error while in the room / in the corridor; ``association_accuracy``
— associations whose feature beams hit the associated landmark's object (scan truth);
``ekf_us_per_robot_scan`` — feature extraction + association + predict + update, median
per robot per scan, timed in a run of its own (one process, nothing else of the study
running beside it).

Cells: one per seeded machine-room run and one for the corridor (these run in parallel
and are reused from the cache), and the timing cell. Configuration:
``benchmarks/localization.yaml``.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from fleetsim import World, preset
from localization.consistency import monte_carlo_nees, nees, pose_error
from worlds import Spawn
from worlds.generator import generate

from .config import load_targets
from .machine import machine_info
from .report import Row, comparison
from .suite import Study
from .sweep import Sweep

CORRIDOR = dict(seed=0, theme="corridor", size=(34.0, 8.0), n_robots=2)
CORRIDOR_START = (1.5, 3.7, 0.0)
CORRIDOR_SPEED_MPS = 0.5


@dataclass(frozen=True)
class LocalizationConfig:
    world: str
    fleet: tuple[str, ...]     # the first robot is the judged one
    runs: int                  # seeds 0 .. runs-1
    seconds: float
    timing_seconds: float      # the run that times the EKF (seed 0)


def machine_room_run(p: dict) -> dict:
    """One seeded autopilot run: the first robot's NEES series, errors and associations,
    and every EKF cycle's wall time."""
    w = World(p["world"], tuple(p["fleet"]), preset("default"), localization="ekf", seed=p["seed"])
    name = w.robot_names[0]
    series, sq_pos, sq_yaw, assoc, correct = [], 0.0, 0.0, 0, 0
    n = int(p["seconds"] / w.period_s)
    for _ in range(n):
        obs = w.step()[name]
        e = pose_error(obs.estimate.pose, w.robot(name).pose)
        series.append(float(nees(e, obs.estimate.covariance)))
        sq_pos += float(e[0] ** 2 + e[1] ** 2)
        sq_yaw += float(e[2] ** 2)
        assoc += obs.estimate.associated
        correct += obs.estimate.correct
    return {"nees": series, "sq_position_error_sum": sq_pos, "sq_heading_error_sum": sq_yaw, "samples": n,
            "associations": int(assoc), "correct": int(correct), "filter_us": list(w.localizer.filter_us)}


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


def cell(p: dict) -> dict:
    if p["kind"] == "machine_room":
        out = machine_room_run(p)
        del out["filter_us"]                     # timed only in the timing cell
        return out
    if p["kind"] == "corridor":
        return corridor_run(p["seed"])
    if p["kind"] == "timing":
        return {"ekf_us_per_robot_scan": float(np.median(machine_room_run(p)["filter_us"]))}
    raise ValueError(f"localization: unknown cell kind {p['kind']!r}")


def _sweeps(cfg: LocalizationConfig) -> list[Sweep]:
    base = {"world": cfg.world, "fleet": list(cfg.fleet)}
    runs = tuple({"kind": "machine_room", **base, "seconds": cfg.seconds, "seed": s} for s in range(cfg.runs))
    return [Sweep("localization", "benchmarks.localization:cell", runs + ({"kind": "corridor", "seed": 0},)),
            Sweep("localization-timing", "benchmarks.localization:cell",
                  ({"kind": "timing", **base, "seconds": cfg.timing_seconds, "seed": 0},), concurrent=False,
                  cached=False)]


def _summarize(cfg: LocalizationConfig, results: list[list[dict]], quick: bool) -> dict:
    *runs, cor = results[0]
    judged = monte_carlo_nees(np.array([r["nees"] for r in runs]))
    n = sum(r["samples"] for r in runs)
    assoc = sum(r["associations"] for r in runs)
    return {"study": "localization", "quick": quick, "machine": machine_info(),
            "mean_nees": judged["mean_nees"], "nees_band": judged["nees_band"],
            "nees_fraction_in_band": judged["fraction_in_band"],
            "position_rmse_m": float(np.sqrt(sum(r["sq_position_error_sum"] for r in runs) / n)),
            "heading_rmse_rad": float(np.sqrt(sum(r["sq_heading_error_sum"] for r in runs) / n)),
            "room_rmse_m": cor["room_rmse_m"], "corridor_rmse_m": cor["corridor_rmse_m"],
            "corridor_peak_std_m": cor["corridor_peak_std_m"], "room_final_std_m": cor["room_final_std_m"],
            "association_accuracy": sum(r["correct"] for r in runs) / max(assoc, 1), "associations": assoc,
            "ekf_us_per_robot_scan": results[1][0]["ekf_us_per_robot_scan"],
            "setup": {"runs": cfg.runs, "seconds": cfg.seconds, "world": cfg.world, "fleet": list(cfg.fleet),
                      "judged_robot": f"{cfg.fleet[0]}_0", "timing_seconds": cfg.timing_seconds,
                      "corridor": {k: list(v) if isinstance(v, tuple) else v for k, v in CORRIDOR.items()},
                      "odometry": "nominal", "scan_hz": 12.5},
            "nees_per_step": judged["per_step"].tolist(), "corridor_track": cor["track"]}


def _tables(r: dict):
    lo, hi = r["nees_band"]
    rows = [Row(f"mean NEES ({r['setup']['world']}, {r['setup']['runs']} runs)", r["mean_nees"], fmt="{:.2f}",
                target=f"in [{lo:.2f}, {hi:.2f}]"),
            Row("steps with run-averaged NEES in the 95% band", 100 * r["nees_fraction_in_band"], fmt="{:.0f}",
                unit="%"),
            Row(f"position RMSE, {r['setup']['world']}", r["position_rmse_m"], fmt="{:.3f}", unit="m"),
            Row("RMSE in the feature-rich end room", r["room_rmse_m"], fmt="{:.3f}", unit="m"),
            Row("RMSE in the feature-poor corridor", r["corridor_rmse_m"], fmt="{:.3f}", unit="m"),
            Row(f"association accuracy ({r['associations']} associations)", 100 * r["association_accuracy"],
                fmt="{:.2f}", unit="%"),
            Row("EKF cost per robot per scan", r["ekf_us_per_robot_scan"], unit="µs",
                target=load_targets("localization")["ekf_us_per_robot_scan"])]
    return [comparison("localization", rows, note="The thesis reports no localization error or filter cost: its EKF "
                                                  "(§6.4) only supplies the EKF-mode inputs of §6.7.")]


def _plots(r: dict) -> dict:
    lo, hi = r["nees_band"]

    def nees_plot(fig):
        ax = fig.add_subplot()
        avg = np.array(r["nees_per_step"])
        ax.plot(np.arange(len(avg)) / r["setup"]["scan_hz"], avg, lw=0.8, label="run-averaged NEES")
        ax.axhspan(lo, hi, color="tab:green", alpha=0.2, label="95% band")
        ax.set_xlabel("time (s)")
        ax.set_ylabel(f"NEES, mean of {r['setup']['runs']} runs")
        ax.set_title(f"EKF consistency, {r['setup']['world']}")
        ax.legend(fontsize=8)

    def corridor_plot(fig):
        ax = fig.add_subplot()
        t = r["corridor_track"]
        ax.plot(t["x_m"], t["error_m"], lw=0.8, label="position error")
        ax.plot(t["x_m"], t["std_m"], lw=0.8, label="EKF position std")
        ax.set_xlabel("x along the corridor (m)")
        ax.set_ylabel("m")
        ax.set_title("feature-poor corridor into the end room")
        ax.legend(fontsize=8)
    return {"nees": nees_plot, "corridor": corridor_plot}


STUDY = Study("localization", LocalizationConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
