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
``benchmarks/studies/localization.yaml``.

``preset`` (``--preset NAME``) is the simulator preset of every cell. Under a preset with
field errors (``field``, :mod:`fleetsim.sim.field`) the seeded runs are the warehouse with the
fleet of the ``warehouse-mixed`` scenario — three Care-O-bots on map localization, two
Rob@Works on dead reckoning — driving to random goals, ``field_runs`` x ``field_seconds``:
``mean_nees``, ``position_rmse_m`` and the heading errors pool the map-localized robots
(each robot of each run one Monte-Carlo run), ``dead_reckoning_rmse_m`` is the RMSE of the
dead-reckoning robots' position error at the end of each run, ``lost_robots`` counts
map-localized robots of a run that were ever more than 0.5 m off. Estimates with a stamp
(scan timing) are scored against the true pose at the stamp. ``heading_rmse_deg`` is
``heading_rmse_rad`` in degrees; ``dead_reckoning_rmse_m`` is None without such robots.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from fleetsim import World, preset
from fleetsim.coop.scenarios import MIXED_FLEET, MIXED_LOCALIZATION
from fleetsim.localization.consistency import monte_carlo_nees, nees
from fleetsim.worlds import Spawn
from fleetsim.worlds.generator import generate

from fleetsim.benchmarks.runner.config import load_targets
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.report import Row, comparison
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.runner.sweep import Sweep

CORRIDOR = dict(seed=0, theme="corridor", size=(34.0, 8.0), n_robots=2)
CORRIDOR_START = (1.5, 3.7, 0.0)
CORRIDOR_SPEED_MPS = 0.5
FIELD_WORLD = "warehouse"
LOST_M = 0.5


@dataclass(frozen=True)
class LocalizationConfig:
    world: str
    fleet: tuple[str, ...]     # the first robot is the judged one
    runs: int                  # seeds 0 .. runs-1
    seconds: float
    timing_seconds: float      # the run that times the EKF (seed 0)
    preset: str                # the simulator preset of every cell (``--preset``)
    field_runs: int            # under a preset with field errors: seeds 0 .. field_runs-1 ...
    field_seconds: float       # ... of this length (module docstring)


def machine_room_run(p: dict) -> dict:
    """One seeded autopilot run: the judged robots' NEES series, errors and associations
    (the first robot; with ``localization`` given, every robot on map localization), the
    final position errors of the dead-reckoning robots, and every EKF cycle's wall time."""
    modes = p.get("localization", "ekf")
    w = World(p["world"], tuple(p["fleet"]), preset(p.get("preset", "default")), localization=modes, seed=p["seed"])
    judged = [w.robot_names[0]] if modes == "ekf" else [n for n in w.robot_names if modes[n] == "ekf"]
    dead = [] if modes == "ekf" else [n for n in w.robot_names if modes[n] == "dead-reckoning"]
    series = {n: [] for n in judged}
    sq_pos, sq_yaw, assoc, correct, worst = 0.0, 0.0, 0, 0, dict.fromkeys(judged, 0.0)
    n = int(p["seconds"] / w.period_s)
    for _ in range(n):
        obs = w.step()
        for name in judged:
            est = obs[name].estimate
            e = w.estimate_error(name, est)
            series[name].append(float(nees(e, est.covariance)))
            sq_pos += float(e[0] ** 2 + e[1] ** 2)
            sq_yaw += float(e[2] ** 2)
            worst[name] = max(worst[name], float(np.hypot(e[0], e[1])))
            assoc += est.associated
            correct += est.correct
    final = [float(np.hypot(*w.estimate_error(name, obs[name].estimate)[:2])) for name in dead]
    out = {"nees": series[judged[0]], "sq_position_error_sum": sq_pos, "sq_heading_error_sum": sq_yaw,
           "samples": n * len(judged), "associations": int(assoc), "correct": int(correct),
           "filter_us": list(w.localizer.filter_us)}
    if modes != "ekf":
        out.update(nees_by_robot=series, worst_error_m=worst, dead_reckoning_final_m=final)
    return out


def corridor_run(seed: int = 0, preset_name: str = "default") -> dict:
    """One Rob@Work-like robot through the feature-poor corridor into the end room: it
    follows a planned path to a free goal in the room at 0.5 m/s (simulator-side
    steering on the true pose; the EKF only estimates)."""
    spec = generate(**CORRIDOR)
    spec = dataclasses.replace(spec, spawns=(Spawn(CORRIDOR_START),))
    w = World(spec, ("raw",), preset(preset_name), autopilot=False, localization="ekf", seed=seed)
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
            e = w.estimate_error(name, obs.estimate)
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
        return corridor_run(p["seed"], p.get("preset", "default"))
    if p["kind"] == "timing":
        return {"ekf_us_per_robot_scan": float(np.median(machine_room_run(p)["filter_us"]))}
    raise ValueError(f"localization: unknown cell kind {p['kind']!r}")


def _field(cfg: LocalizationConfig) -> bool:
    return preset(cfg.preset).field is not None


def _sweeps(cfg: LocalizationConfig) -> list[Sweep]:
    base = {"world": cfg.world, "fleet": list(cfg.fleet)}
    runs, seconds, extra = cfg.runs, cfg.seconds, {}
    if _field(cfg):
        base = {"world": FIELD_WORLD, "fleet": list(MIXED_FLEET)}
        runs, seconds, extra = cfg.field_runs, cfg.field_seconds, {"localization": dict(MIXED_LOCALIZATION)}
    if cfg.preset != "default":
        extra["preset"] = cfg.preset
    base.update(extra)
    runs = tuple({"kind": "machine_room", **base, "seconds": seconds, "seed": s} for s in range(runs))
    corridor = {"kind": "corridor", "seed": 0, **({"preset": cfg.preset} if cfg.preset != "default" else {})}
    return [Sweep("localization", "fleetsim.benchmarks.studies.localization:cell", runs + (corridor,)),
            Sweep("localization-timing", "fleetsim.benchmarks.studies.localization:cell",
                  ({"kind": "timing", **base, "seconds": cfg.timing_seconds, "seed": 0},), concurrent=False,
                  cached=False)]


def _summarize(cfg: LocalizationConfig, results: list[list[dict]], quick: bool) -> dict:
    *runs, cor = results[0]
    field = _field(cfg)
    series = [s for r in runs for s in r["nees_by_robot"].values()] if field else [r["nees"] for r in runs]
    judged = monte_carlo_nees(np.array(series))
    n = sum(r["samples"] for r in runs)
    assoc = sum(r["associations"] for r in runs)
    heading = float(np.sqrt(sum(r["sq_heading_error_sum"] for r in runs) / n))
    final = [d for r in runs for d in r.get("dead_reckoning_final_m", [])]
    world, fleet = (FIELD_WORLD, list(MIXED_FLEET)) if field else (cfg.world, list(cfg.fleet))
    judged_robots = [k for k, m in MIXED_LOCALIZATION.items() if m == "ekf"] if field else f"{cfg.fleet[0]}_0"
    return {"study": "localization", "quick": quick, "machine": machine_info(),
            "mean_nees": judged["mean_nees"], "nees_band": judged["nees_band"],
            "nees_fraction_in_band": judged["fraction_in_band"],
            "position_rmse_m": float(np.sqrt(sum(r["sq_position_error_sum"] for r in runs) / n)),
            "heading_rmse_rad": heading, "heading_rmse_deg": float(np.degrees(heading)),
            "dead_reckoning_rmse_m": float(np.sqrt(np.mean(np.square(final)))) if final else None,
            "lost_robots": sum(v > LOST_M for r in runs for v in r.get("worst_error_m", {}).values()),
            "room_rmse_m": cor["room_rmse_m"], "corridor_rmse_m": cor["corridor_rmse_m"],
            "corridor_peak_std_m": cor["corridor_peak_std_m"], "room_final_std_m": cor["room_final_std_m"],
            "association_accuracy": sum(r["correct"] for r in runs) / max(assoc, 1), "associations": assoc,
            "ekf_us_per_robot_scan": results[1][0]["ekf_us_per_robot_scan"],
            "setup": {"runs": cfg.field_runs if field else cfg.runs,
                      "seconds": cfg.field_seconds if field else cfg.seconds, "world": world, "fleet": fleet,
                      "judged_robot": judged_robots, "timing_seconds": cfg.timing_seconds,
                      "localization": dict(MIXED_LOCALIZATION) if field else "ekf",
                      "corridor": {k: list(v) if isinstance(v, tuple) else v for k, v in CORRIDOR.items()},
                      "odometry": "nominal", "scan_hz": preset(cfg.preset).scan_hz, "preset": cfg.preset},
            "nees_per_step": judged["per_step"].tolist(), "corridor_track": cor["track"]}


def _tables(r: dict):
    lo, hi = r["nees_band"]
    judged = r["setup"]["judged_robot"]
    runs = f"{r['setup']['runs']} runs" + (f" x {len(judged)} robots" if isinstance(judged, list) else "")
    rows = [Row(f"mean NEES ({r['setup']['world']}, {runs})", r["mean_nees"], fmt="{:.2f}",
                target=f"in [{lo:.2f}, {hi:.2f}]"),
            Row("steps with run-averaged NEES in the 95% band", 100 * r["nees_fraction_in_band"], fmt="{:.0f}",
                unit="%"),
            Row(f"position RMSE, {r['setup']['world']}", r["position_rmse_m"], fmt="{:.3f}", unit="m"),
            Row(f"heading RMSE, {r['setup']['world']}", r["heading_rmse_deg"], fmt="{:.2f}", unit="deg"),
            Row("RMSE in the feature-rich end room", r["room_rmse_m"], fmt="{:.3f}", unit="m"),
            Row("RMSE in the feature-poor corridor", r["corridor_rmse_m"], fmt="{:.3f}", unit="m"),
            Row(f"association accuracy ({r['associations']} associations)", 100 * r["association_accuracy"],
                fmt="{:.2f}", unit="%"),
            Row("EKF cost per robot per scan", r["ekf_us_per_robot_scan"], unit="µs",
                target=load_targets("localization")["ekf_us_per_robot_scan"])]
    if r.get("dead_reckoning_rmse_m") is not None:
        rows += [Row(f"dead reckoning: position RMSE after {r['setup']['seconds']:g} s", r["dead_reckoning_rmse_m"],
                     fmt="{:.3f}", unit="m", target="> 0.3"),
                 Row("map-localized robots lost (> 0.5 m off)", r["lost_robots"], fmt="{:.0f}", target="0")]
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
