"""The ``detector`` and ``coop`` columns of the noise sweep (:mod:`fleetsim.benchmarks.studies.noise_sweep`).

* ``detector`` — the shipped EKF-mode detectors (``detector_models``, e.g. DYN-MAP and CLS)
  evaluated (:func:`fleetsim.data.evaluate.evaluate`, the thesis protocol: ego, Care-O-bot,
  Rob@Work in ``world`` at 10 Hz) under the grid point's odometry and range noise: the ego's
  EKF pose (which assumes the true odometry noise) builds the maps, so localization error
  smears them (thesis §6.7). Per model: ``precision``, ``recall`` (per pixel for DYN-*,
  class means within 0.5 m for CLS; pooled over seeds), ``pos_error_m`` (CLS), ``frames``.
  Its feature extractor keeps the default range-noise assumption.
* ``coop`` — cooperative gain: :func:`fleetsim.coop.runner.run_coop` on ``coop_scenario`` with
  the oracle detector, fusion ``none`` and ``ci`` on the same seeds, under the grid point's
  noise: ``fleet_rmse_none_m`` / ``fleet_rmse_ci_m`` (every robot, every step, every seed),
  ``gain`` (1 - ci / none), the scenario target's ``target_rmse_none_m`` /
  ``target_rmse_ci_m`` / ``target_gain`` (the corridor's robot A), ``accepted`` and
  ``wrong`` hypotheses of the CI runs, ``runs``.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from fleetsim.core.thesis import THESIS_FIGURES

from fleetsim.benchmarks.runner.report import NONE, Table

DETECTOR_SEED0 = 3100        # detector episodes: seeds 3100 + seed (never training seeds)
# Thesis, 360 SIM-MR EKF rows of its EKF-trained models (its noise levels are not stated): figures and table
THESIS_DETECTOR = {m: (*THESIS_FIGURES[(m, "MR", "ekf")].values, THESIS_FIGURES[(m, "MR", "ekf")].source)
                   for m in ("dyn-lstm", "dyn-map", "cls")}
FUSIONS = ("none", "ci")


def detector_column(p: dict) -> dict:
    """Every model of ``p["models"]`` on one seeded episode under the cell's noise: counts to pool."""
    from fleetsim.detector.weights import WeightsError
    from fleetsim.data.evaluate import EvalSpec, evaluate
    from fleetsim.sim.episode import Episode
    out = {}
    for model in p["models"]:
        episode = Episode(p["world"], preset="thesis", odometry=p["odometry"], range_noise_std_m=p["sensor_std_m"])
        spec = EvalSpec(model, "shipped", episode, "ekf", (DETECTOR_SEED0 + p["seed"],), p["seconds"] / 60)
        try:
            r = evaluate(spec, progress=False)
        except WeightsError as err:
            out[model] = {"missing": str(err)}
            continue
        d = r["details"]
        per = d.get("per_class") or {"dynamic": d}
        counts = {c: [int(v["tp"]), int(v["fp"]), int(v["fn"])] for c, v in per.items()}
        matched = sum(c[0] for c in counts.values()) if "per_class" in d else 0
        out[model] = {"counts": counts, "frames": r["frames"], "matched": matched,
                      "error_sum_m": (r["pos_error_m"] or 0.0) * matched}
    return out


def _count_row(counts: list) -> dict:
    """A class' [tp, fp, fn] of several runs -> a row of pooled counts and their ratios."""
    tp, fp, fn = (int(sum(c[i] for c in counts)) for i in range(3))
    return {"tp": tp, "fp": fp, "fn": fn, "precision": tp / (tp + fp) if tp + fp else None,
            "recall": tp / (tp + fn) if tp + fn else None}


def summarize_detector(results: list[dict]) -> dict:
    """A grid point's runs (seeds) -> per model precision and recall from the pooled counts
    (class means of :func:`fleetsim.detector.evaluation.metrics.class_means` for CLS, the seeds being
    one run), position error over all matched pairs, frames and runs."""
    from fleetsim.detector.evaluation.metrics import class_means
    out = {}
    for model in results[0]:
        runs = [r[model] for r in results]
        if any("missing" in r for r in runs):
            out[model] = {"missing": next(r["missing"] for r in runs if "missing" in r)}
            continue
        means = class_means({c: _count_row([r["counts"][c] for r in runs]) for c in runs[0]["counts"]},
                            ("precision", "recall"))
        matched = sum(r["matched"] for r in runs)
        out[model] = {"precision": means["precision"], "recall": means["recall"],
                      "pos_error_m": sum(r["error_sum_m"] for r in runs) / matched if matched else None,
                      "frames": sum(r["frames"] for r in runs), "runs": len(runs)}
    return out


def coop_column(p: dict) -> dict:
    """One seed of the coop scenario with fusion none and ci: squared-error sums to pool."""
    from fleetsim.benchmarks.studies.coop import under_preset
    from fleetsim.coop.runner import run_coop
    from fleetsim.coop.scenarios import scenario
    from fleetsim.localization.consistency import pose_error
    scn = under_preset(dataclasses.replace(scenario(p["scenario"]), seconds=p["seconds"]), p.get("preset"))
    out = {}
    for fusion in FUSIONS:
        run = run_coop(scn, "oracle", fusion, p["seed"], odometry=p["odometry"], range_noise_std_m=p["sensor_std_m"])
        e = pose_error(run.estimate, run.truth)
        sq = e[..., 0] ** 2 + e[..., 1] ** 2                      # (robots, T)
        k = run.robots.index(run.target) if run.target in run.robots else None
        out[fusion] = {"sq_sum": float(sq.sum()), "n": int(sq.size), "accepted": run.accepted, "wrong": run.wrong,
                       "target_sq_sum": None if k is None else float(sq[k].sum()),
                       "target_n": None if k is None else int(sq[k].size)}
    return out


def summarize_coop(results: list[dict]) -> dict:
    def rmse(fusion, key="sq_sum", n="n"):
        if any(r[fusion][key] is None for r in results):
            return None
        return float(np.sqrt(sum(r[fusion][key] for r in results) / sum(r[fusion][n] for r in results)))

    none, ci = rmse("none"), rmse("ci")
    t_none, t_ci = rmse("none", "target_sq_sum", "target_n"), rmse("ci", "target_sq_sum", "target_n")
    return {"fleet_rmse_none_m": none, "fleet_rmse_ci_m": ci, "gain": 1 - ci / none if none else None,
            "target_rmse_none_m": t_none, "target_rmse_ci_m": t_ci,
            "target_gain": 1 - t_ci / t_none if t_none else None,
            "accepted": sum(r["ci"]["accepted"] for r in results), "wrong": sum(r["ci"]["wrong"] for r in results),
            "runs": len(results)}


def _point(g) -> tuple[str, str]:
    return f"{g['odometry']} (x{g['odometry_std_factor']:g})", f"{g['sensor_std_m']:g}"


def detector_table(r: dict, col: str) -> Table:
    models = list(r["grid"][0][col])
    cols, rows = ["odometry noise", "range noise (m)"], []
    for m in models:
        cols += [f"{m} precision %", f"{m} recall %"] + ([f"{m} pos. error m"] if m.startswith("cls") else [])
    for g in r["grid"]:
        row = list(_point(g))
        for m in models:
            v = g[col][m]
            cls = m.startswith("cls")
            if "missing" in v:
                row += [NONE] * (3 if cls else 2)
                continue
            row += [_pct(v["precision"]), _pct(v["recall"])] + ([_m(v["pos_error_m"])] if cls else [])
        rows.append(tuple(row))
    thesis = "; ".join(f"{m} {p:.2f} / {q:.2f}{'' if e is None else f' / {e:.3f} m'} ({src})"
                       for m, (p, q, e, src) in THESIS_DETECTOR.items() if m in models)
    s = r["setup"]
    return Table(f"detector: shipped EKF models under the grid's noise ({s['world']}, {s['seeds']} seeds x "
                 f"{s['seconds']:g} s, thesis protocol at 10 Hz)", tuple(cols), tuple(rows),
                 note=f"Thesis, 360 SIM-MR EKF rows of its EKF-trained models, at its own (unstated) noise — compare "
                      f"with our nominal row (nominal odometry, 0.01 m): {thesis}. Per-pixel precision/recall for "
                      "DYN-*, class means within 0.5 m for CLS; shipped operating points.")


def coop_table(r: dict, col: str) -> Table:
    rows = []
    for g in r["grid"]:
        v = g[col]
        rows.append(_point(g) + (_m(v["fleet_rmse_none_m"]), _m(v["fleet_rmse_ci_m"]), _gain(v["gain"]),
                                 _m(v["target_rmse_none_m"]), _m(v["target_rmse_ci_m"]), _gain(v["target_gain"]),
                                 str(v["accepted"]), str(v["wrong"]), NONE))
    s = r["setup"]
    under = f", preset {s['preset']}" if "preset" in s else ""          # older files: the scenario's own
    return Table(f"coop: cooperative gain, oracle detector, CI fusion vs none ({s['coop_scenario']}, "
                 f"{s['seeds']} seeds x {s['coop_seconds']:g} s{under})",
                 ("odometry noise", "range noise (m)", "fleet RMSE none (m)", "fleet RMSE CI (m)", "fleet gain",
                  "target RMSE none (m)", "target RMSE CI (m)", "target gain", "accepted", "wrong", "thesis"),
                 tuple(rows), note="Gain = 1 - RMSE(CI) / RMSE(none), same seeds. The thesis hands cooperative "
                                   "localization off as future work (§1.3, §7.2): no figure to compare.")


def heat_values(r: dict, col: str, get) -> np.ndarray:
    """(odometry levels, sensor levels) of ``get(point[col])`` for a heat map (NaN for None)."""
    odo = list(dict.fromkeys(g["odometry"] for g in r["grid"]))
    sens = list(dict.fromkeys(g["sensor_std_m"] for g in r["grid"]))
    by = {(g["odometry"], g["sensor_std_m"]): get(g[col]) for g in r["grid"]}
    return np.array([[np.nan if by[(o, s)] is None else by[(o, s)] for s in sens] for o in odo], float)


def _pct(v) -> str:
    return NONE if v is None else f"{100 * v:.2f}"


def _m(v) -> str:
    return NONE if v is None else f"{v:.3f}"


def _gain(v) -> str:
    return NONE if v is None else f"{100 * v:+.1f}%"
