"""``fleetsim coop``: cooperative localization over seeds, one scenario, detector and fusion rule.

    fleetsim coop --scenario corridor --detector oracle --fusion ci --seeds 0-19 --json coop.json
    fleetsim coop --scenario warehouse --robots 5 --fusion ekf --seeds 0,1 --gif coop.gif
    fleetsim coop --scenario corridor --detector learned --fusion none,ci --seeds 0-19 --workers 2
    fleetsim coop --scenario warehouse-mixed --detector learned --fusion none,ci --out runs/warehouse-mixed

Imports the simulator only when the command runs, so ``fleetsim --help`` stays fast.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

from fleetsim.coop import DETECTORS, WEIGHTED_DETECTORS
from fleetsim.core.errors import UsageError
from fleetsim.core.provenance import portable_path
from fleetsim.seeds import parse_seeds

SUMMARY_KEYS = ("target_rmse_m", "rmse_m", "mean_nees", "nees_band", "lost_fraction", "accepted",
                "wrong_associations", "wrong_false_positives", "wrong_confusions", "diverged_runs")


FUSIONS = ("none", "ekf", "ci")


def parse_fusions(text: str) -> list[str]:
    """``ci`` or a comparison ``none,ci``."""
    rules = [t.strip() for t in text.split(",") if t.strip()]
    bad = [r for r in rules if r not in FUSIONS]
    if not rules or bad or len(set(rules)) != len(rules):
        raise argparse.ArgumentTypeError(f"fusion must be one or more of {', '.join(FUSIONS)} (comma separated), "
                                         f"got {text!r}")
    return rules


def _run_rule(args, scn, oracle, fusion: str, gif: str | None) -> tuple[dict, list]:
    from fleetsim.coop.metrics import summarize
    from fleetsim.coop.runner import calibration_for, run_seeds
    runs = run_seeds(scn, args.detector, fusion, args.seeds, args.workers, not args.no_progress,
                     gif=gif, odometry=args.odometry, oracle=oracle, weights=args.weights,
                     calibration=args.calibration, collect_pairs=args.calibrate is not None)
    result = summarize(runs)
    result["setup"] = {"scenario": scn.name, "robots": list(runs[0].robots), "seconds": scn.seconds,
                       "fusion": fusion, "odometry": args.odometry, "preset": scn.episode.preset,
                       "scan_hz": runs[0].scan_hz, "trained_scan_hz": runs[0].trained_scan_hz,
                       "localization": runs[0].localization,
                       "oracle": vars(oracle) if args.detector == "oracle" else None,
                       "weights": portable_path(args.weights) if args.detector in WEIGHTED_DETECTORS else None,
                       "calibration": _name(calibration_for(scn, args.detector, args.weights, args.calibration))}
    return result, [p for r in runs for p in r.pairs]


def _name(path) -> str | None:
    """A shipped file by its name, another by its path."""
    from fleetsim.detector.weights import SHIPPED_DIR
    if path is None:
        return None
    return path.name if path.parent == SHIPPED_DIR else str(path)


def _calibrate(path: str, pairs: list) -> None:
    """Fit the learned detector's covariances from the run's (hypothesis, truth) pairs; write them."""
    import dataclasses

    from fleetsim.detector.calibration import fit_calibration, nees_report
    if not pairs:
        raise UsageError("--calibrate: the run's detectors found no fleet member; nothing to fit")
    cal = fit_calibration(pairs)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    cal.save(path)
    fit = nees_report([(dataclasses.replace(h, covariance=cal.covariance(h.cls, h.xy)), xy) for h, xy in pairs])
    print(f"wrote {path}: covariances per class and 1 m range bin from {len(pairs)} hypotheses "
          f"(mean NEES on them {fit['mean_nees']:.2f}, 2 expected)")


def _gif(path, fusion: str, rules: list[str]):
    if not path or len(rules) == 1:
        return path
    p = Path(path)
    return str(p.with_name(f"{p.stem}_{fusion}{p.suffix}"))


def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    if isinstance(v, list):
        return "[" + ", ".join(_fmt(x) for x in v) + "]"
    return str(v)


def cmd_coop(args) -> int:
    from fleetsim.coop.oracle import OracleConfig
    from fleetsim.coop.scenarios import scenario
    scn = scenario(args.scenario, args.robots)
    oracle = OracleConfig(false_positive_rate=args.fp_rate)
    out = Path(args.out) if args.out else None
    json_path = args.json or (out / "coop.json" if out else None)
    gif_path = args.gif or (out / "coop.gif" if out else None)
    results, pairs = {}, None
    for rule in args.fusion:
        results[rule], rule_pairs = _run_rule(args, scn, oracle, rule, _gif(gif_path, rule, args.fusion))
        pairs = rule_pairs if pairs is None else pairs
    if len(results) == 1:
        result = next(iter(results.values()))
        print(" ".join(f"{k}={_fmt(result[k])}" for k in SUMMARY_KEYS))
    else:                                      # the with / without table
        from fleetsim.coop.report import robot_table
        print(f"{scn.name}, {args.detector} detector, seeds {args.seeds}, {scn.seconds:g} s each")
        print("\n".join(robot_table(results, next(iter(results.values()))["setup"]["localization"])))
        result = {"comparison": results}
    if gif_path:
        print(f"wrote {gif_path if len(results) == 1 else ', '.join(str(_gif(gif_path, r, args.fusion)) for r in results)}"
              f" (seed {args.seeds[0]})")
    if out:
        from fleetsim.coop.report import coop_png
        print(f"wrote {coop_png(results, out / 'coop.png')}")
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        Path(json_path).write_text(json.dumps(result, indent=1))
        print(f"wrote {json_path}")
    if args.calibrate:
        _calibrate(args.calibrate, pairs)
    return 0


def add_command(sub) -> None:
    c = sub.add_parser("coop", help="cooperative localization: a scenario over seeds, with one fusion rule",
                       description="Run a cooperative-localization scenario over seeds and score it: "
                                   "target_rmse_m (robot A in the corridor; the mean of the dead-reckoning robots in "
                                   "warehouse-mixed; fleet mean elsewhere), rmse_m "
                                   "(fleet mean), Monte-Carlo mean_nees against nees_band, lost_fraction "
                                   "(error > 0.5 m), wrong_associations (split into wrong_false_positives, from no "
                                   "robot, and wrong_confusions, from another fleet member), diverged_runs.")
    c.add_argument("--scenario", default="corridor",
                   help="corridor, corridor-twins, warehouse-mixed or a shipped world name (default corridor)")
    c.add_argument("--robots", type=int, default=None, help="robots in a shipped world, 3-6 (default 4); refused "
                   "by warehouse-mixed, whose fleet is fixed")
    c.add_argument("--detector", default="oracle", choices=DETECTORS,
                   help="oracle: true relative positions + calibrated noise; learned: the best shipped learned "
                   "detector, CLS-POINTS behind a class tracker (fleetsim.detector.points); cls: the thesis' CLS network "
                   "behind its DYN-MAP gate, hypotheses its scan sees through dropped (rejected seen_through; "
                   "fleetsim.detector.free_space); "
                   "geom: footprint fits behind a class tracker (fleetsim.detector.geom, fleetsim.detector.tracking)")
    c.add_argument("--weights", default="shipped",
                   help="learned / cls detector weights: 'shipped' (detector/weights/cls-points-ekf.pt; for cls "
                        "cls-pre-dyn-map-ekf.pt, the CLS behind its DYN-MAP gate) or a file")
    c.add_argument("--fusion", default=["ci"], type=parse_fusions,
                   help="none (baseline), ekf (naive update) or ci (covariance intersection); default ci. "
                        "Several, comma separated (e.g. none,ci), run each on the same seeds and print the "
                        "with/without table; the JSON then holds {'comparison': {rule: summary}}")
    c.add_argument("--seeds", type=parse_seeds, default=[0], help="seeds: 0,1,2 or 0-19 (default 0)")
    c.add_argument("--odometry", default="nominal", help="odometry noise profile: none, low (x0.5), nominal, "
                   "high (x2), extreme (x4)")
    c.add_argument("--fp-rate", type=float, default=0.0,
                   help="oracle false positives per robot and scan (Poisson mean, default 0)")
    c.add_argument("--workers", type=int, default=1,
                   help="processes that run the seeds (default 1; the runs do not depend on it)")
    c.add_argument("--calibration", help="learned: a covariance calibration file (written by --calibrate) "
                   "instead of the weights' own")
    c.add_argument("--calibrate", metavar="PATH", help="learned: fit the detector's covariances per class and "
                   "range bin from this run's hypotheses and the true positions of the robots they came from "
                   "(run it on seeds you do not score), write them to PATH")
    c.add_argument("--json", help="write the summary JSON here")
    c.add_argument("--gif", help="write an animation of the first seed (true and estimated poses, covariance "
                   "ellipses, detections); with several fusion rules one per rule (NAME_RULE.gif)")
    c.add_argument("--out", metavar="DIR", help="write DIR/coop.json, DIR/coop.png (RMSE and 2-sigma bound over "
                   "time of the target robots, per fusion rule) and DIR/coop.gif (or coop_RULE.gif), unless "
                   "--json / --gif name other files")
    c.add_argument("--no-progress", action="store_true", help="no progress bar")
    c.set_defaults(func=cmd_coop)
