"""coop: cooperative localization with the oracle detector, with vs without cooperation.

Runs the ``corridor`` and ``corridor-twins`` scenarios (:mod:`fleetsim.coop.scenarios`) with
fusion ``none`` (baseline), ``ekf`` (naive update) and ``ci`` (covariance intersection) on
the same seeds (20; ``--quick``: 3, corridor only) and scores each with
:func:`fleetsim.coop.metrics.summarize`: ``target_rmse_m`` (robot A), ``rmse_m`` (fleet
mean), ``mean_nees`` against ``nees_band``, ``lost_fraction``, ``wrong_associations``,
``diverged_runs``. ``checks`` compares them with the study's targets (corridor, CI: A's
RMSE >= 50% below the baseline, mean NEES below the band's upper bound, no diverged run;
twins: no diverged run, < 1% wrong associations); they are reported, never tuned to.

The full run adds ``sweep``: every shipped world with 4 robots (raw, cob, raw, cob) on
the autopilot for 60 s, odometry noise x0.5, x1, x2, x4 (``ODOMETRY_PROFILES`` low,
nominal, high, extreme; the EKFs assume the true noise), 3 seeds, the three fusion rules:
the fleet RMSE per world, level and rule, its relative change against ``none``, and
whether cooperation lowered it by more than ``LOWER_BY`` (0.1%: smaller changes are
rounding, not an effect).

``preset`` (``fleetsim bench coop --preset NAME``; None: each scenario's own, ``default``
for the corridors and worlds) is the simulator preset of every run; the summary records it
under ``preset``. Under a preset with field errors (``field``, :mod:`fleetsim.sim.field`) a
map-localized robot is good to about a centimetre, which leaves cooperation little to
correct, so the sweep's fleet is the one of a real mixed fleet, as in ``warehouse-mixed``:
the Rob@Works (raw, cheap members) drive on dead reckoning (odometry and gyro), the
Care-O-bots localize on the map and are the only robots whose detectors run. The fleet RMSE
stays the sweep's measure; ``sweep.rmse_by_localization`` splits it into the mean RMSE of
the map-localized and of the dead-reckoning robots per world, level and rule.
"""
from __future__ import annotations

import dataclasses

from fleetsim import worlds
from fleetsim.coop.metrics import summarize
from fleetsim.coop.oracle import OracleConfig
from fleetsim.coop.runner import run_coop
from fleetsim.coop.scenarios import Scenario, scenario
from fleetsim.sim.movers import robot_type

from fleetsim.benchmarks.runner.config import load_targets, meets
from fleetsim.benchmarks.runner.machine import machine_info

FUSIONS = ("none", "ekf", "ci")
SWEEP_LEVELS = ("low", "nominal", "high", "extreme")     # odometry std x0.5, x1, x2, x4
SWEEP_SEEDS = (0, 1, 2)
SWEEP_ROBOTS = 4
SWEEP_DEAD_RECKONING = ("raw",)     # under field errors: the robot types on dead reckoning (module docstring)
LOWER_BY = 1e-3


def run(quick: bool = False, preset: str | None = None) -> dict:
    """The summary (module docstring); ``preset`` replaces every scenario's simulator preset."""
    seeds = list(range(3 if quick else 20))
    names = ("corridor",) if quick else ("corridor", "corridor-twins")
    results = {}
    for name in names:
        scn = under_preset(scenario(name), preset)
        results[name] = {f: summarize([run_coop(scn, "oracle", f, s) for s in seeds]) for f in FUSIONS}
    out = {"study": "coop", "quick": quick, "machine": machine_info(), "preset": preset, "scenarios": results,
           "checks": checks(results),
           "setup": {"seeds": seeds, "detector": "oracle", "oracle": vars(OracleConfig()), "odometry": "nominal",
                     "scan_hz": under_preset(scenario("corridor"), preset).episode.sim_config().scan_hz}}
    if not quick:
        out["sweep"] = sweep(preset)
        out["checks"].update(sweep_checks(out["sweep"]))
    return out


def under_preset(scn: Scenario, preset: str | None) -> Scenario:
    """``scn`` under simulator preset ``preset`` (None: its own)."""
    return scn if preset is None else dataclasses.replace(scn, episode=dataclasses.replace(scn.episode, preset=preset))


def sweep_scenario(world: str, preset: str | None = None) -> Scenario:
    """The sweep's run in ``world`` under ``preset``; with field errors, its fleet mixes
    map localization and dead reckoning (module docstring)."""
    scn = under_preset(scenario(world, SWEEP_ROBOTS), preset)
    if scn.episode.sim_config().field is None:
        return scn
    modes = {f"{robot_type(t).prefix}_{i}": "dead-reckoning" if t in SWEEP_DEAD_RECKONING else "ekf"
             for i, t in enumerate(scn.fleet)}
    return dataclasses.replace(scn, localization=modes, observers=tuple(n for n, m in modes.items() if m == "ekf"),
                               description=scn.description + "; Rob@Works on dead reckoning, Care-O-bots observe")


def sweep(preset: str | None = None) -> dict:
    """Fleet RMSE over shipped worlds x odometry levels x fusion rules (module docstring)."""
    rmse, nees, by_loc = {}, {}, {}
    for world in worlds.available():
        scn = sweep_scenario(world, preset)
        mixed = isinstance(scn.localization, dict)
        for level in SWEEP_LEVELS:
            key = f"{world}/{level}"
            s = {f: summarize([run_coop(scn, "oracle", f, seed, odometry=level) for seed in SWEEP_SEEDS])
                 for f in FUSIONS}
            rmse[key] = {f: s[f]["rmse_m"] for f in FUSIONS}
            nees[key] = {f: s[f]["mean_nees"] for f in FUSIONS}
            if mixed:
                by_loc[key] = {f: {mode: _mean([r["rmse_m"] for n, r in s[f]["robots"].items()
                                                if scn.localization[n] == mode]) for mode in ("ekf", "dead-reckoning")}
                               for f in FUSIONS}
    out = {"rmse_m": rmse, "mean_nees": nees, "seeds": list(SWEEP_SEEDS), "robots": SWEEP_ROBOTS,
           "levels": list(SWEEP_LEVELS)}
    if by_loc:
        out.update(rmse_by_localization=by_loc, localization=dict(scn.localization))
    return out


def _mean(values: list[float]) -> float:
    return sum(values) / len(values)


def sweep_checks(sw: dict) -> dict:
    """Relative change of the fleet RMSE against ``none``, and in how many world/level
    cells each rule lowered it by more than ``LOWER_BY``."""
    change = {key: {f: v[f] / v["none"] - 1 for f in ("ekf", "ci")} for key, v in sw["rmse_m"].items()}
    sw["relative_change"] = change
    out = {}
    for rule in ("ekf", "ci"):
        n = sum(c[rule] < -LOWER_BY for c in change.values())
        out[f"sweep_{rule}_fleet_rmse_lower"] = {"value": n, "target": f"{len(change)} of {len(change)}",
                                                 "met": n == len(change)}
    return out


def checks(results: dict) -> dict:
    """The study's targets (``benchmarks/studies/coop.yaml``; the NEES bound is the χ² band's), each
    with the measured value beside the verdict."""
    t = load_targets("coop")

    def check(value, name):
        return {"value": value, "target": t[name], "met": meets(value, t[name])}

    out = {}
    if "corridor" in results:
        none, ci = results["corridor"]["none"], results["corridor"]["ci"]
        out["corridor_ci_rmse_reduction"] = check(1 - ci["target_rmse_m"] / none["target_rmse_m"],
                                                  "corridor_ci_rmse_reduction")
        after = {f: results["corridor"][f].get("target_rmse_after_first_view_m") for f in ("none", "ci")}
        if None not in after.values():       # no target: where cooperation can act, for comparison
            out["corridor_ci_rmse_reduction_after_first_view"] = {
                "value": 1 - after["ci"] / after["none"], "target": "(none: for comparison)", "met": None}
        out["corridor_ci_nees_below_upper"] = {"value": ci["mean_nees"], "target": f"< {ci['nees_band'][1]:.3f}",
                                               "met": ci["mean_nees"] < ci["nees_band"][1]}
        out["corridor_ci_no_diverged"] = check(ci["diverged_runs"], "corridor_ci_no_diverged")
    if "corridor-twins" in results:
        ci = results["corridor-twins"]["ci"]
        out["twins_ci_no_diverged"] = check(ci["diverged_runs"], "twins_ci_no_diverged")
        out["twins_ci_wrong_below_1pct"] = check(ci["wrong_association_fraction"], "twins_ci_wrong_below_1pct")
    return out


def table(r: dict) -> str:
    head = [f"All runs under simulator preset `{r['preset']}`.", ""] if r.get("preset") else []
    rows = head + ["| scenario | fusion | A RMSE (m) | fleet RMSE (m) | mean NEES [95% band] | lost | accepted | "
            "wrong | diverged | A RMSE, runs not diverged (m) | their mean NEES [band] |",
            "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for name, by_fusion in r["scenarios"].items():
        for fusion, s in by_fusion.items():
            lo, hi = s["nees_band"]
            ex = s["excluding_diverged"]
            kept = (f"{ex['target_rmse_m']:.3f} | {ex['mean_nees']:.2f} [{ex['nees_band'][0]:.2f}, "
                    f"{ex['nees_band'][1]:.2f}]") if ex["runs"] else "- | -"
            rows.append(f"| {name} | {fusion} | {s['target_rmse_m']:.3f} | {s['rmse_m']:.3f} | "
                        f"{s['mean_nees']:.2f} [{lo:.2f}, {hi:.2f}] | {100 * s['lost_fraction']:.1f}% | "
                        f"{s['accepted']} | {s['wrong_associations']} | {s['diverged_runs']}/{len(s['seeds'])} | "
                        f"{kept} |")
    if "sweep" in r:
        rows += ["", "| world / odometry | fleet RMSE none (m) | ekf | ci | change ekf | change ci |",
                 "|---|---:|---:|---:|---:|---:|"]
        for key, v in r["sweep"]["rmse_m"].items():
            c = r["sweep"]["relative_change"][key]
            rows.append(f"| {key} | {v['none']:.4f} | {v['ekf']:.4f} | {v['ci']:.4f} | "
                        f"{100 * c['ekf']:+.1f}% | {100 * c['ci']:+.2f}% |")
        if "rmse_by_localization" in r["sweep"]:
            rows += _by_localization_table(r["sweep"])
    rows += ["", "| target | measured | wanted | met |", "|---|---:|---:|---|"]
    for key, c in r["checks"].items():
        value = f"{c['value']:.3f}" if isinstance(c["value"], float) else str(c["value"])
        met = "-" if c["met"] is None else "yes" if c["met"] else "no"
        rows.append(f"| {key} | {value} | {c['target']} | {met} |")
    return "\n".join(rows)


def _by_localization_table(sw: dict) -> list[str]:
    """The sweep's mean RMSE of the map-localized and of the dead-reckoning robots, none vs CI."""
    dead = ", ".join(n for n, m in sw["localization"].items() if m == "dead-reckoning")
    rows = ["", f"Dead reckoning: {dead}; the others localize on the map and detect.", "",
            "| world / odometry | map-localized none (m) | ci | change | dead reckoning none (m) | ci | change |",
            "|---|---:|---:|---:|---:|---:|---:|"]
    for key, v in sw["rmse_by_localization"].items():
        cells = []
        for mode in ("ekf", "dead-reckoning"):
            none, ci = v["none"][mode], v["ci"][mode]
            cells.append(f"{none:.4f} | {ci:.4f} | {100 * (ci / none - 1):+.1f}%")
        rows.append(f"| {key} | " + " | ".join(cells) + " |")
    return rows
