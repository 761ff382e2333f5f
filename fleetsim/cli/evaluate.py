"""``fleetsim eval``: a detector on fresh simulated episodes, scored with the thesis' metrics."""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path

from fleetsim.core.errors import UsageError
from fleetsim.core.recording import LOCALIZATION_MODES
from fleetsim.cli.arguments import csv_list as _csv
from fleetsim.seeds import parse_seeds
from fleetsim.detector.model_kinds import names as model_names


def cmd_eval(args) -> int:
    from fleetsim import worlds
    worlds.load(args.world).select_rooms(args.room)         # a bad world or room fails before the heavy imports
    from fleetsim.data.evaluate import EvalSpec, evaluate
    from fleetsim.data.scan_rate import UNTRAINED_PRESET, trained_preset
    from fleetsim.sim.episode import Episode
    if args.calibrate and args.track:
        raise UsageError("--calibrate fits per-class covariances: run it without --track (a tracked hypothesis "
                         "may carry another class' estimate)")
    episode = Episode(args.world, args.room, args.preset or UNTRAINED_PRESET, obstacles=tuple(args.obstacles),
                      unmapped_objects=args.unmapped_objects, parked_robots=args.parked_robots)
    spec = EvalSpec(args.model, args.weights, episode, args.localization, tuple(int(x) for x in args.seeds),
                    args.minutes, preprocess=args.preprocess, free_space=args.free_space, classes=args.classes,
                    track=args.track, beyond_grid=args.beyond_grid, allow_rate_mismatch=args.allow_rate_mismatch)
    if args.preset is None:         # after the spec's checks: reading the weights loads torch
        preset = trained_preset(args.model, args.weights, args.localization)
        spec = dataclasses.replace(spec, episode=dataclasses.replace(episode, preset=preset))
    result = evaluate(spec, progress=not args.no_progress, collect_pairs=bool(args.calibrate),
                      sweep=bool(args.choose_threshold))
    if args.choose_threshold:
        op = dict(result["operating_point"], **({"classes": result["classes"]} if "classes" in result else {}),
                  chosen_on={"world": spec.episode.world_name, "preset": spec.episode.preset,
                             "seeds": list(spec.seeds), "minutes": spec.minutes,
                             "localization": spec.localization})
        Path(args.choose_threshold).write_text(json.dumps(op, indent=1))
        print(f"wrote {args.choose_threshold}: threshold {op['threshold']} (F1 {op['f1']:.3f})")
    if args.calibrate:
        from fleetsim.detector.grids.extract import fit_calibration, nees_report
        pairs = result.pop("pairs")
        bias = args.calibrate_bias or args.cover_bias
        cal = fit_calibration(pairs, bias=bias, cover_bias=args.cover_bias)
        cal.save(args.calibrate)
        result["calibration"] = {"path": args.calibrate, "pairs": len(pairs), "bias": bias,
                                 "cover_bias": args.cover_bias, "nees_before": nees_report(pairs)}
        print(f"wrote {args.calibrate} from {len(pairs)} matched pairs")
    keys = ("precision", "recall", "pos_error_m", "ap_0.3", "ap_0.5", "match_radius_m")
    print(" ".join(f"{k}={result[k]:.4g}" if isinstance(result.get(k), float) else f"{k}={result.get(k)}"
                   for k in keys if k in result), f"frames={result['frames']}")
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(result, indent=1, default=str))
        print(f"wrote {args.json}")
    return 0


def add_command(sub) -> None:
    e = sub.add_parser("eval", help="evaluate a detector on fresh simulated episodes (thesis §6.4 metrics)")
    e.add_argument("--model", required=True, choices=model_names())
    e.add_argument("--weights", default="shipped", help="'shipped' (detector/weights/MODEL-LOC.pt) or a weights file")
    e.add_argument("--world", default="warehouse", help="shipped world name or YAML file (default warehouse)")
    e.add_argument("--room", metavar="NAME|all", help="the room each episode runs in (default: the world's first "
                   "room); 'all': every seed in each room in turn, skipping rooms that cannot host the fleet")
    e.add_argument("--localization", default="ekf", choices=LOCALIZATION_MODES)
    e.add_argument("--preset", help="simulation preset of the episodes (default: the one the weights were trained "
                   "at, thesis for geom and DIF); weights whose input spans scans refuse another scan rate")
    e.add_argument("--allow-rate-mismatch", action="store_true", help="run weights whose input spans scans at "
                   "another scan rate than they were trained at (the result records both rates)")
    e.add_argument("--seeds", type=parse_seeds, default=[1000], help="episode seeds: 1000,1001 or 1000-1004 (default 1000)")
    e.add_argument("--minutes", type=float, default=1.0, help="simulated minutes per seed (default 1)")
    e.add_argument("--obstacles", type=_csv, default=[], help="moving obstacle types (DYN-OBJ), comma separated")
    e.add_argument("--unmapped-objects", type=int, default=0, help="static objects missing from the map (STC-OBJ)")
    e.add_argument("--parked-robots", type=int, default=0, help="robots that never move (STC-ROB)")
    e.add_argument("--preprocess", help="CLS: gate the input with a dynamic detector, MODEL[:WEIGHTS] "
                   "(dyn-lstm, dyn-map, dif; thesis §6.10)")
    e.add_argument("--free-space", action="store_true", help="CLS: drop the hypotheses the scan sees through "
                   "(no beam toward the robot's core stops before its centre; fleetsim.detector.free_space, not in the thesis)")
    e.add_argument("--choose-threshold", help="sweep the threshold on these episodes and write the best-F1 "
                   "operating point here (JSON; MODEL-LOC.operating.json beside the weights is used by default)")
    e.add_argument("--calibrate", help="fit the hypothesis covariance on these episodes and write it here (JSON)")
    e.add_argument("--calibrate-bias", action="store_true", help="with --calibrate: also fit the mean offset per "
                   "class and range bin, which the extraction then subtracts (radial/tangential; not in the thesis)")
    e.add_argument("--cover-bias", action="store_true", help="as --calibrate-bias, but the covariance stays the "
                   "second moment about zero, covering the offset where its removal does not carry over")
    e.add_argument("--classes", choices=["independent", "argmax", "blob", "nms"],
                   help="CLS: how pixels become classed hypotheses (fleetsim.detector.grids.extract.ExtractConfig.classes; "
                   "default: the weights' operating point, else independent, the thesis' rule)")
    e.add_argument("--track", action="store_true", help="CLS / geom: follow the hypotheses over frames and report "
                   "each robot once, with the class its track has most evidence for (fleetsim.detector.tracking, not in the thesis)")
    e.add_argument("--beyond-grid", action="store_true", help="cls-points: score every robot within the scanners' "
                   "range (30 m), not only those inside the 224 x 0.05 m grid (result key scoring_area)")
    e.add_argument("--json", help="write the result here")
    e.add_argument("--no-progress", action="store_true")
    e.set_defaults(func=cmd_eval)
