"""noise-sweep: localization over a grid of odometry noise x range noise.

Grid: the odometry profiles of ``fleetsim.localization.motion.ODOMETRY_PROFILES`` (alpha model,
standard deviations x0.5 ``low``, x1 ``nominal``, x2 ``high``, x4 ``extreme``) times the
scanners' Gaussian range noise (``ScannerConfig.range_noise_std_m``; the S300 default is
0.01 m). Every grid point runs ``seeds`` seeded episodes of the fleet on the autopilot in
``world`` for ``seconds``; the EKFs assume the true odometry noise, and with
``extractor_knows_noise`` the feature extractor assumes the true range noise.

A cell is one (column, grid point, seed); a *column* is one measurement under the grid
point's noise, computed by a function of the cell's parameters listed in :data:`COLUMNS`:
``ekf`` — each robot's own EKF (odometry + map landmarks); ``detector`` — the shipped
``detector_models`` evaluated under that noise; ``coop`` — the cooperative gain (fleet RMSE
with CI fusion vs none, oracle detector, ``coop_scenario`` for ``coop_seconds``). The last
two live in :mod:`fleetsim.benchmarks.studies.noise_columns`, which lists their keys.

``preset`` (``--preset NAME``) is the simulator preset of the localization columns (``ekf``
and ``coop``; their noise is the grid point's in place of the preset's; with ``default`` the
coop scenario keeps its own preset); the ``detector``
column keeps the thesis protocol its weights were trained on (10 Hz). Under a preset with
field errors (``field``, :mod:`fleetsim.sim.field`) they come on top of the grid's noise, and
estimates with a stamp (scan timing) are scored against the true pose at the stamp.

Summary keys: ``grid`` — one entry per grid point (``odometry``, ``odometry_std_factor``,
``sensor_std_m``) holding per column: ``position_rmse_m`` and ``heading_rmse_rad`` (all
robots, all steps, all seeds), ``mean_nees`` with ``nees_band`` and ``nees_fraction_in_band``
(Monte-Carlo NEES: each robot of each seed is one run, the run-averaged NEES per step
against the 95% band of χ²(3·runs)/runs), ``lost_fraction`` (steps with a position error
above ``LOST_M``), ``association_accuracy`` (scored with scan truth) and ``runs``; the
``detector`` and ``coop`` entries hold the keys of :mod:`fleetsim.benchmarks.studies.noise_columns`.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim import World, preset
from fleetsim.sim.scanner import ScannerConfig
from fleetsim.localization.consistency import monte_carlo_nees, nees
from fleetsim.localization.scan_landmarks import FeatureConfig
from fleetsim.localization.motion import ODOMETRY_PROFILES

from fleetsim.benchmarks.studies import noise_columns as nc
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.report import NONE, Row, Table, comparison
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.runner.sweep import Sweep

LOST_M = 0.5      # a robot whose position error exceeds this is "lost"
DEFAULT_PRESET = "default"


@dataclass(frozen=True)
class NoiseSweepConfig:
    world: str
    fleet: tuple[str, ...]
    seconds: float
    seeds: int
    odometry: tuple[str, ...]          # ODOMETRY_PROFILES names
    sensor_std_m: tuple[float, ...]    # range noise of every scanner (m)
    columns: tuple[str, ...]           # COLUMNS names
    extractor_knows_noise: bool
    detector_models: tuple[str, ...]   # column "detector": shipped EKF models (dyn-map, cls, ...)
    coop_scenario: str                 # column "coop": fleetsim.coop.scenarios name (corridor, a world)
    coop_seconds: float
    preset: str                        # the localization columns' simulator preset (``--preset``)

    def __post_init__(self):
        bad = [o for o in self.odometry if o not in ODOMETRY_PROFILES]
        if bad:
            raise UnknownName(f"noise-sweep: unknown odometry profile(s) {bad}; profiles: {', '.join(ODOMETRY_PROFILES)}")
        bad = [c for c in self.columns if c not in COLUMNS]
        if bad:
            raise UnknownName(f"noise-sweep: unknown column(s) {bad}; columns: {', '.join(COLUMNS)}")
        if not all(s >= 0 for s in self.sensor_std_m) or not self.sensor_std_m:
            raise UsageError(f"noise-sweep: sensor_std_m must be a non-empty list of values >= 0, got {self.sensor_std_m}")
        if self.seeds < 1 or not self.seconds > 0 or not self.fleet:
            raise UsageError("noise-sweep: need seeds >= 1, seconds > 0 and a non-empty fleet")


def ekf_column(p: dict) -> dict:
    """Each robot's own EKF over one seeded episode: errors, NEES series, associations."""
    sigma = p["sensor_std_m"]
    # the extractor takes the scanner's noise unless the study says it does not know it
    known = None if p["extractor_knows_noise"] else FeatureConfig()
    cfg = preset(p.get("preset", DEFAULT_PRESET), odometry=ODOMETRY_PROFILES[p["odometry"]],
                 scanner=ScannerConfig(range_noise_std_m=sigma), features=known)
    w = World(p["world"], tuple(p["fleet"]), cfg, localization="ekf", seed=p["seed"])
    errors, series, assoc, correct = [], [], 0, 0
    for _ in range(int(round(p["seconds"] / w.period_s))):
        obs = w.step()
        e = np.array([w.estimate_error(n, obs[n].estimate) for n in w.robot_names])
        series.append([float(nees(e[i], obs[n].estimate.covariance)) for i, n in enumerate(w.robot_names)])
        errors.append(e)
        assoc += sum(obs[n].estimate.associated for n in w.robot_names)
        correct += sum(obs[n].estimate.correct for n in w.robot_names)
    e = np.array(errors)                                   # (T, robots, 3)
    dist = np.hypot(e[..., 0], e[..., 1])
    return {"sq_position_error_sum": float(np.sum(dist ** 2)), "sq_heading_error_sum": float(np.sum(e[..., 2] ** 2)),
            "samples": int(dist.size), "lost_steps": int(np.sum(dist > LOST_M)),
            "nees": [[float(f"{v:.6g}") for v in run] for run in np.array(series).T],   # (robots, T)
            "associations": int(assoc), "correct": int(correct)}


COLUMNS = {"ekf": ekf_column, "detector": nc.detector_column, "coop": nc.coop_column}


def cell(p: dict) -> dict:
    return COLUMNS[p["column"]](p)


def _column_params(cfg: NoiseSweepConfig, column: str) -> dict:
    """What a column's cells depend on besides the grid point and the seed."""
    if column == "detector":
        return {"world": cfg.world, "seconds": cfg.seconds, "models": list(cfg.detector_models)}
    # the preset only where it is not the default: the default's cells keep their keys (and their cache)
    on = {"preset": cfg.preset} if cfg.preset != DEFAULT_PRESET else {}
    if column == "coop":
        return {"scenario": cfg.coop_scenario, "seconds": cfg.coop_seconds, **on}
    return {"world": cfg.world, "fleet": list(cfg.fleet), "seconds": cfg.seconds,
            "extractor_knows_noise": cfg.extractor_knows_noise, **on}


def _sweeps(cfg: NoiseSweepConfig) -> list[Sweep]:
    cells = [{"column": c, "odometry": o, "sensor_std_m": s, "seed": seed, **_column_params(cfg, c)}
             for c in cfg.columns for o in cfg.odometry for s in cfg.sensor_std_m for seed in range(cfg.seeds)]
    return [Sweep("noise-sweep", "fleetsim.benchmarks.studies.noise_sweep:cell", tuple(cells))]


def _summarize_localization(results: list[dict]) -> dict:
    """One grid point's runs (seeds) of a localization column -> its metrics."""
    n = sum(r["samples"] for r in results)
    judged = monte_carlo_nees(np.array([run for r in results for run in r["nees"]]))
    assoc = sum(r["associations"] for r in results)
    return {"position_rmse_m": float(np.sqrt(sum(r["sq_position_error_sum"] for r in results) / n)),
            "heading_rmse_rad": float(np.sqrt(sum(r["sq_heading_error_sum"] for r in results) / n)),
            "mean_nees": judged["mean_nees"], "nees_band": judged["nees_band"],
            "nees_fraction_in_band": judged["fraction_in_band"], "runs": judged["runs"],
            "lost_fraction": sum(r["lost_steps"] for r in results) / n,
            "association_accuracy": sum(r["correct"] for r in results) / assoc if assoc else None}


SUMMARIZERS = {"ekf": _summarize_localization, "detector": nc.summarize_detector, "coop": nc.summarize_coop}


def _summarize(cfg: NoiseSweepConfig, results: list[list[dict]], quick: bool) -> dict:
    cells, res = _sweeps(cfg)[0].cells, results[0]
    grid = []
    for o in cfg.odometry:
        for s in cfg.sensor_std_m:
            point = {"odometry": o, "odometry_std_factor": _std_factor(o), "sensor_std_m": s}
            for col in cfg.columns:
                mine = [r for c, r in zip(cells, res) if (c["column"], c["odometry"], c["sensor_std_m"]) == (col, o, s)]
                point[col] = SUMMARIZERS[col](mine)
            grid.append(point)
    return {"study": "noise-sweep", "quick": quick, "machine": machine_info(), "columns": list(cfg.columns),
            "grid": grid, "setup": {"world": cfg.world, "fleet": list(cfg.fleet), "seconds": cfg.seconds,
                                    "seeds": cfg.seeds, "extractor_knows_noise": cfg.extractor_knows_noise,
                                    "lost_m": LOST_M, "runs_per_point": "seeds x robots",
                                    "detector_models": list(cfg.detector_models), "detector_seed0": nc.DETECTOR_SEED0,
                                    "coop_scenario": cfg.coop_scenario, "coop_seconds": cfg.coop_seconds,
                                    "preset": cfg.preset}}


def _std_factor(profile: str) -> float:
    return float(np.sqrt(ODOMETRY_PROFILES[profile].alpha1 / ODOMETRY_PROFILES["nominal"].alpha1))


def _tables(r: dict) -> list[Table]:
    out = []
    nominal = [g for g in r["grid"] if g["odometry"] == "nominal" and g["sensor_std_m"] == 0.01]
    if nominal and "ekf" in r["columns"]:
        e = nominal[0]["ekf"]
        lo, hi = e["nees_band"]
        out.append(comparison("EKF at nominal odometry noise, 0.01 m range noise", [
            Row("position RMSE", e["position_rmse_m"], fmt="{:.3f}", unit="m"),
            Row("heading RMSE", e["heading_rmse_rad"], fmt="{:.4f}", unit="rad"),
            Row(f"mean NEES ({e['runs']} runs; band [{lo:.2f}, {hi:.2f}])", e["mean_nees"], fmt="{:.2f}"),
            Row("time lost (error > 0.5 m)", 100 * e["lost_fraction"], fmt="{:.1f}", unit="%")],
            note="The thesis reports no localization error: §6.7 only compares detectors trained on ground-truth "
                 "and on EKF poses, so its column stays empty."))
    return out + [TABLES[col](r, col) for col in r["columns"]]


def _ekf_table(r: dict, col: str) -> Table:
    rows = []
    for g in r["grid"]:
        m = g[col]
        lo, hi = m["nees_band"]
        acc = NONE if m["association_accuracy"] is None else f"{100 * m['association_accuracy']:.1f}%"
        rows.append((f"{g['odometry']} (x{g['odometry_std_factor']:g})", f"{g['sensor_std_m']:g}",
                     f"{m['position_rmse_m']:.3f}", f"{m['heading_rmse_rad']:.4f}", f"{m['mean_nees']:.2f}",
                     f"[{lo:.2f}, {hi:.2f}]", f"{100 * m['nees_fraction_in_band']:.0f}%",
                     f"{100 * m['lost_fraction']:.1f}%", acc, NONE))
    under = f", preset {r['setup']['preset']}" if "preset" in r["setup"] else ""   # older files: default
    return Table(f"{col}: the grid ({r['setup']['world']}, {r['setup']['seeds']} seeds x "
                 f"{len(r['setup']['fleet'])} robots, {r['setup']['seconds']:g} s{under})",
                 ("odometry noise", "range noise (m)", "position RMSE (m)", "heading RMSE (rad)", "mean NEES",
                  "95% band", "steps in band", "time lost", "associations right", "thesis"), tuple(rows))


TABLES = {"ekf": _ekf_table, "detector": nc.detector_table, "coop": nc.coop_table}


def _plots(r: dict) -> dict:
    """Heat maps over the grid: EKF RMSE and NEES, each detector's precision and recall, the
    cooperative gain — for the columns that ran."""
    odo = list(dict.fromkeys(g["odometry"] for g in r["grid"]))
    sens = list(dict.fromkeys(g["sensor_std_m"] for g in r["grid"]))

    def heat(col: str, get, label: str, fmt: str, title: str, limits=(None, None)):
        def draw(fig):
            ax = fig.add_subplot()
            m = nc.heat_values(r, col, get)
            im = ax.imshow(m, cmap="viridis", origin="lower", aspect="auto", vmin=limits[0], vmax=limits[1])
            bright = im.norm(m) > 0.6                         # dark text on the light end of viridis
            for i in range(len(odo)):
                for j in range(len(sens)):
                    ax.text(j, i, "—" if np.isnan(m[i, j]) else fmt.format(m[i, j]), ha="center", va="center",
                            fontsize=8, color="k" if bright[i, j] else "w")
            ax.set_xticks(range(len(sens)), [f"{s:g}" for s in sens])
            ax.set_yticks(range(len(odo)), odo)
            ax.set_xlabel("range noise std (m)")
            ax.set_ylabel("odometry noise profile")
            ax.set_title(title, fontsize=9)
            fig.colorbar(im, ax=ax, label=label)
        return draw
    out, s = {}, r["setup"]
    if "ekf" in r["columns"]:
        out["position_rmse"] = heat("ekf", lambda v: v["position_rmse_m"], "position RMSE (m)", "{:.3f}",
                                    f"EKF position RMSE (m), {s['world']}")
        out["mean_nees"] = heat("ekf", lambda v: v["mean_nees"], "mean NEES (3 dof)", "{:.2f}",
                                f"EKF mean NEES (3 dof), {s['world']}")
    if "detector" in r["columns"]:
        for model in s["detector_models"]:
            for key in ("precision", "recall"):
                out[f"detector_{model}_{key}"] = heat(
                    "detector", lambda v, m=model, k=key: None if v[m].get(k) is None else 100 * v[m][k],
                    f"{key} %", "{:.1f}", f"shipped {model} (EKF) {key} % under the noise, {s['world']}", (0, 100))
    if "coop" in r["columns"]:
        out["coop_gain"] = heat("coop", lambda v: None if v["gain"] is None else 100 * v["gain"], "gain %",
                                "{:+.1f}", f"cooperative gain: 1 - fleet RMSE CI / none (%), {s['coop_scenario']}")
    return out


STUDY = Study("noise-sweep", NoiseSweepConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
