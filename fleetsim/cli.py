"""The ``fleetsim`` command.

    fleetsim run --world warehouse --seconds 60 --out runs/warehouse
    fleetsim worlds list | show NAME | export-map NAME --out MAP.yaml | import-ros-map MAP.yaml --out WORLD.yaml
    fleetsim export-bag RUN --format ros2-mcap --out BAG   |   fleetsim detect --bag BAG --scan-topics T1,T2 --out H.json
    fleetsim generate --theme office --seed 3 --out office.yaml
    fleetsim bench STUDY [--quick] [--json PATH] [--out [DIR]] [--ray ADDRESS|auto|local]   |   fleetsim bench --list
    fleetsim bench all [--quick] [--out DIR]      (every study, timed: DIR/suite.json)
    fleetsim bench report [--check]               (docs/results.md and README's headline from benchmarks/results/)
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from fleetsim.detector.catalogue import names as model_names

from fleetsim import arguments
from fleetsim.arguments import csv_list as _csv
from fleetsim.coop_cli import parse_seeds


def _size(text: str) -> tuple[float, float]:
    try:
        w, h = (float(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 20x15 (metres), got {text!r}") from None
    return w, h


def cmd_run(args) -> int:
    from fleetsim.config import preset
    from fleetsim.run import run_fleet
    from fleetsim.world import World
    if args.format == "mp4" and not args.no_gif:
        from fleetsim.video import require_video
        try:
            require_video()
        except ImportError as err:
            raise ValueError(str(err)) from None
    world = World(args.world, _csv(args.fleet), preset(args.preset), obstacles=_csv(args.obstacles),
                  unmapped_objects=args.unmapped_objects, parked_robots=args.parked_robots,
                  room=args.room, localization=args.localization, seed=args.seed)
    summary = run_fleet(world, args.seconds, args.out, progress=not args.no_progress, gif=not args.no_gif,
                        gif_every=args.gif_every, record_scans=args.record_scans, video_format=args.format)
    print(f"wrote {args.out}/poses.csv, manifest.json, final.png" + ("" if args.no_gif else f", run.{args.format}")
          + (", scans.npz" if args.record_scans else ""))
    print(json.dumps({"goals_reached": summary["goals_reached"]}))
    return 0


def cmd_record(args) -> int:
    from fleetsim.record import RecordSpec, record
    kw = dict(minutes=args.minutes, seed=args.seed, localization=args.localization, preset=args.preset,
              scanner=args.scanner, shard_size=args.shard_size, room=args.room)
    if args.variant:
        spec = RecordSpec.of_variant(args.variant, **kw)
    else:
        spec = RecordSpec(world=args.world, obstacles=tuple(_csv(args.obstacles)),
                          unmapped_objects=args.unmapped_objects, parked_robots=args.parked_robots, **kw)
    m = record(spec, args.out, progress=not args.no_progress)
    print(f"wrote {m['samples']} samples in {len(m['shards'])} shard(s) to {args.out} "
          f"({m['samples_per_s']:.0f} samples/s)")
    return 0


def cmd_worlds(args) -> int:
    from fleetsim import worlds
    if args.action == "list":
        print("\n".join(worlds.available()))
        return 0
    if not args.name:
        raise SystemExit(f"fleetsim worlds {args.action}: give a world name or file")
    if args.action == "import-ros-map":
        from fleetsim.worlds.ros_map import import_ros_map
        spec = import_ros_map(args.name)
        out = spec.save(args.out or f"{spec.name}.yaml")
        print(f"wrote {out} ({len(spec.obstacles)} boxes, {len(spec.rooms)} room(s))")
        return 0
    spec = worlds.load(args.name)
    if args.action == "show":
        from fleetsim.render import world_png
        out = Path(args.out or f"{spec.name}.png")
        world_png(spec, out)
        print(f"wrote {out}")
    else:
        from fleetsim.worlds.raster import rasterize, save_ros_map
        out = Path(args.out or f"{spec.name}_map.yaml")
        y, p = save_ros_map(rasterize(spec, args.resolution), out)
        print(f"wrote {y} and {p}")
    return 0


def cmd_generate(args) -> int:
    from fleetsim.worlds.generator import generate
    spec = generate(args.seed, args.theme, args.size, args.robots)   # checks its arguments first
    from fleetsim.render import world_png
    out = Path(args.out or f"{spec.name}.yaml")
    spec.save(out)
    png = world_png(spec, out.with_suffix(".png"))
    print(f"wrote {out} and {png} ({spec.segment_count()} segments, {len(spec.rooms)} rooms)")
    return 0


def cmd_bench(args) -> int:
    from fleetsim import benchmarks
    if args.list or not args.study:
        print("\n".join(benchmarks.STUDIES))
        return 0
    if args.study == "report":
        return _bench_report(args.check)
    from fleetsim.benchmarks.suite import default_out, run_all, run_named
    if args.study == "all":
        if args.config or args.preset:
            raise ValueError("--config and --preset set one study's configuration; 'all' runs each study on its own "
                             "YAML")
        suite = run_all(args.quick, args.out or None, args.ray, args.workers, args.fresh, not args.no_progress)
        if args.json:
            Path(args.json).parent.mkdir(parents=True, exist_ok=True)
            Path(args.json).write_text(json.dumps(suite, indent=2))
        failed = [r["study"] for r in suite["studies"] if r["status"] != "ok"]
        print(f"suite: {len(suite['studies']) - len(failed)}/{len(suite['studies'])} studies ok in "
              f"{suite['total_seconds'] / 60:.1f} min" + (f"; failed: {', '.join(failed)}" if failed else ""))
        return 1 if failed else 0
    out = None if args.out is None else (Path(args.out) if args.out else default_out(args.study))
    try:
        res = run_named(args.study, quick=args.quick, out=out, ray=args.ray, workers=args.workers, fresh=args.fresh,
                        progress=not args.no_progress, config=args.config, preset=args.preset)
    except ImportError as err:                 # an optional extra (ray) is missing
        raise ValueError(str(err)) from None
    print(res.markdown)
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(res.summary, indent=2))
        print(f"wrote {args.json}")
    if res.written:
        print(f"wrote {', '.join(str(p) for p in res.written)}")
    return 0


def _bench_report(check: bool) -> int:
    from fleetsim.benchmarks.results_page import ROOT, write_report
    stale = write_report(check=check)
    names = ", ".join(str(p.relative_to(ROOT)) for p in stale)
    if check:
        print(f"out of date: {names}" if stale else "docs/results.md, README.md and the study pages are up to date")
        return 1 if stale else 0
    print(f"wrote {names}" if stale else "nothing to write: every generated file is up to date")
    return 0


def cmd_train(args) -> int:
    from fleetsim import training
    return training.run(args)


def cmd_eval(args) -> int:
    from fleetsim import worlds
    worlds.load(args.world).select_rooms(args.room)         # a bad world or room fails before the heavy imports
    from fleetsim.evaluate import EvalSpec, evaluate
    if args.calibrate and args.track:
        raise ValueError("--calibrate fits per-class covariances: run it without --track (a tracked hypothesis "
                         "may carry another class' estimate)")
    spec = EvalSpec(args.model, args.weights, args.world, args.localization, tuple(int(x) for x in args.seeds),
                    args.minutes, obstacles=tuple(args.obstacles), unmapped_objects=args.unmapped_objects,
                    parked_robots=args.parked_robots, preprocess=args.preprocess, free_space=args.free_space,
                    classes=args.classes, track=args.track, beyond_grid=args.beyond_grid, room=args.room)
    result = evaluate(spec, progress=not args.no_progress, collect_pairs=bool(args.calibrate),
                      sweep=bool(args.choose_threshold))
    if args.choose_threshold:
        op = dict(result["operating_point"], **({"classes": result["classes"]} if "classes" in result else {}),
                  chosen_on={"world": spec.world, "seeds": list(spec.seeds), "minutes": spec.minutes,
                             "localization": spec.localization})
        Path(args.choose_threshold).write_text(json.dumps(op, indent=1))
        print(f"wrote {args.choose_threshold}: threshold {op['threshold']} (F1 {op['f1']:.3f})")
    if args.calibrate:
        from fleetsim.detector.extract import fit_calibration, nees_report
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


def _add_eval(sub) -> None:
    e = sub.add_parser("eval", help="evaluate a detector on fresh simulated episodes (thesis §6.4 metrics)")
    e.add_argument("--model", required=True, choices=model_names())
    e.add_argument("--weights", default="shipped", help="'shipped' (detector/weights/MODEL-LOC.pt) or a weights file")
    e.add_argument("--world", default="warehouse", help="shipped world name or YAML file (default warehouse)")
    e.add_argument("--room", metavar="NAME|all", help="the room each episode runs in (default: the world's first "
                   "room); 'all': every seed in each room in turn, skipping rooms that cannot host the fleet")
    e.add_argument("--localization", default="ekf", choices=["grt", "ekf"])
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
                   help="CLS: how pixels become classed hypotheses (fleetsim.detector.extract.ExtractConfig.classes; "
                   "default: the weights' operating point, else independent, the thesis' rule)")
    e.add_argument("--track", action="store_true", help="CLS / geom: follow the hypotheses over frames and report "
                   "each robot once, with the class its track has most evidence for (fleetsim.detector.tracking, not in the thesis)")
    e.add_argument("--beyond-grid", action="store_true", help="cls-points: score every robot within the scanners' "
                   "range (30 m), not only those inside the 224 x 0.05 m grid (result key scoring_area)")
    e.add_argument("--json", help="write the result here")
    e.add_argument("--no-progress", action="store_true")
    e.set_defaults(func=cmd_eval)


def _add_train(sub) -> None:
    t = sub.add_parser("train", help="train a detector network (thesis §4.4, §5.4) on generated rooms or recordings")
    t.add_argument("--model", required=True, choices=model_names(network=True))
    t.add_argument("--preset", default="fast", choices=["fast", "thesis"],
                   help="architecture and schedule (default fast; thesis = §4.3/§5.3, Tables 4.1/5.1)")
    t.add_argument("--localization", default="ekf", choices=["grt", "ekf"],
                   help="pose source that builds inputs and targets (default ekf)")
    t.add_argument("--out", required=True, help="output directory: last.pt (resumable), log.csv, log.json, model.pt")
    t.add_argument("--resume", action="store_true", help="continue from OUT/last.pt")
    t.add_argument("--epochs", type=int, help="override the preset's epochs")
    t.add_argument("--rooms", type=int, help="cls-points: generated rooms to train on (default 60)")
    t.add_argument("--phase1-epochs", type=int, help="CLS: epochs on robot-only points first")
    t.add_argument("--samples-per-stream", type=int, help="samples per stream and epoch")
    t.add_argument("--streams", type=int, help="parallel stateful streams (batch size)")
    t.add_argument("--window", type=int, help="truncated back-propagation window (steps)")
    t.add_argument("--lr", type=float, help="Adam learning rate")
    t.add_argument("--pos-weight", type=float, help="BCE weight of dynamic pixels / beams (1 = plain BCE)")
    t.add_argument("--seed", type=int, help="data and initialisation seed (default 0)")
    t.add_argument("--data", type=_csv, help="train on these recordings (comma separated) instead of generated rooms")
    t.add_argument("--sim-preset", default="thesis",
                   help="simulation preset of generated rooms: thesis, thesis-field (field localization errors) or "
                        "thesis-realistic (realism profile + field errors)")
    t.add_argument("--init-from", help="fine-tune from this weights file (thesis CTD)")
    t.add_argument("--export", help="also write the final weights here (e.g. detector/weights/cls-ekf.pt)")
    t.add_argument("--preprocess", help="CLS: train on a dynamic detector's gated output, MODEL[:WEIGHTS] "
                   "with MODEL dyn-lstm, dyn-map or dif (thesis §6.10; weights default to the shipped ones)")
    t.add_argument("--arch", help="replace fields of the preset's architecture, KEY=VALUE,... with tuples "
                   "colon-joined (e.g. stem=8,encoder=16:32); the weights file stores the result")
    t.add_argument("--no-progress", action="store_true")
    t.set_defaults(func=cmd_train, command_line=None)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fleetsim", description="Simulate heterogeneous robot fleets with "
                                "S300-style LIDAR; generate worlds; run benchmarks.")
    sub = p.add_subparsers(dest="command", required=True)

    r = sub.add_parser("run", help="simulate a fleet; write poses.csv, manifest.json and final.png")
    r.add_argument("--world", default="warehouse", help="shipped world name or YAML file (default warehouse)")
    r.add_argument("--fleet", default="cob,raw,cob,raw,agv", help="robot types, comma separated")
    r.add_argument("--obstacles", default="person,person,cart", help="moving obstacle types, comma separated")
    r.add_argument("--unmapped-objects", type=int, default=0, help="static objects missing from the map")
    r.add_argument("--parked-robots", type=int, default=0, help="robots that never move")
    r.add_argument("--room", default=None, help="confine the fleet to this room")
    r.add_argument("--seconds", type=float, default=60.0, help="simulated seconds (default 60)")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--preset", default="default", help="simulation preset: default, thesis, field, thesis-field, "
                   "realistic, thesis-realistic")
    r.add_argument("--out", default="runs/latest", help="output directory")
    r.add_argument("--localization", default="ekf", choices=["ekf", "grt", "dead-reckoning"],
                   help="pose source: each robot's EKF (default), ground truth, or dead reckoning (odometry + gyro)")
    r.add_argument("--no-gif", action="store_true", help="write no animation (run.gif / run.mp4)")
    r.add_argument("--gif-every", type=int, default=5, help="one animation frame every N steps (default 5)")
    r.add_argument("--format", default="gif", choices=["gif", "mp4"],
                   help="animation format: run.gif (default) or run.mp4 (H.264; optional extra: pip install "
                   "fleetsim[video])")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.add_argument("--record-scans", action="store_true", help="also keep every robot's raw scans (scans.npz, "
                   "for fleetsim export-bag)")
    r.set_defaults(func=cmd_run)

    rec = sub.add_parser("record", help="record a dataset (thesis protocol): manifest + compressed shards")
    rec.add_argument("--world", default="machine_room", help="shipped world name or YAML file")
    rec.add_argument("--variant", choices=["MR", "MR+STC-OBJ", "MR+STC-ROB", "MR+DYN-OBJ", "WH"],
                     help="a thesis evaluation variant (sets world and objects)")
    rec.add_argument("--minutes", type=float, default=5.0, help="simulated minutes (5 = 3000 samples at 10 Hz)")
    rec.add_argument("--seed", type=int, default=0)
    rec.add_argument("--room", default=None, help="room the robots stay in (default: the world's first)")
    rec.add_argument("--localization", default="ekf", choices=["ekf", "grt"])
    rec.add_argument("--preset", default="thesis", help="simulation preset: thesis (10 Hz), thesis-field (10 Hz + field "
                     "localization errors), thesis-realistic (10 Hz + realism profile + field errors), default, field, "
                     "realistic")
    rec.add_argument("--scanner", default="fused", choices=["fused", "static-270"],
                     help="fused 360 degree scans, or one S300 on a standing ego robot (DYN-STACK data)")
    rec.add_argument("--obstacles", default="", help="moving obstacle types, comma separated")
    rec.add_argument("--unmapped-objects", type=int, default=0)
    rec.add_argument("--parked-robots", type=int, default=0)
    rec.add_argument("--shard-size", type=int, default=500, help="samples per shard")
    rec.add_argument("--out", required=True, help="output directory (new or empty)")
    rec.add_argument("--no-progress", action="store_true")
    rec.set_defaults(func=cmd_record)

    w = sub.add_parser("worlds", help="list, show or export shipped worlds; import a ROS map")
    w.add_argument("action", choices=["list", "show", "export-map", "import-ros-map"])
    w.add_argument("name", nargs="?", help="world name or YAML file (import-ros-map: a map_server YAML)")
    w.add_argument("--out", help="output file (PNG for show, map YAML for export-map, world YAML for import-ros-map)")
    w.add_argument("--resolution", type=float, default=0.05, help="export-map cell size (m)")
    w.set_defaults(func=cmd_worlds)

    g = sub.add_parser("generate", help="procedural world to YAML + PNG")
    g.add_argument("--theme", required=True, help="warehouse, machine_room, office or corridor")
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--size", type=_size, default=(20.0, 15.0), help="WxH in metres (default 20x15)")
    g.add_argument("--robots", type=int, default=4, help="robots the world must have room for")
    g.add_argument("--out", help="output YAML (default gen_THEME_SEED.yaml)")
    g.set_defaults(func=cmd_generate)

    b = sub.add_parser("bench", help="run a benchmark study (configuration: benchmarks/STUDY.yaml)")
    b.add_argument("study", nargs="?", help="study name (see --list), or 'all': every study in turn, timed, "
                   "each into DIR/STUDY/, the timings into DIR/suite.json (DIR: --out, "
                   "default benchmarks/results); or 'report': render docs/results.md, each "
                   "benchmarks/results/STUDY/results.md and README's headline table from the result files")
    b.add_argument("--list", action="store_true", help="list the studies")
    b.add_argument("--quick", action="store_true", help="tiny configuration for smoke tests (the YAML's quick section)")
    b.add_argument("--json", help="write the summary JSON here")
    b.add_argument("--out", nargs="?", const="", metavar="DIR",
                   help="write results.json (raw cells, machine, versions), results.md and PNG plots to DIR "
                   "(default benchmarks/results/STUDY/); finished cells are kept in DIR/cells and not recomputed")
    b.add_argument("--ray", metavar="ADDRESS", help="run the cells on Ray: a cluster address, 'auto' (the running "
                   "cluster) or 'local' (start a local instance); optional extra: pip install fleetsim[ray]")
    b.add_argument("--config", metavar="YAML", help="the study's configuration (default benchmarks/STUDY.yaml)")
    b.add_argument("--preset", metavar="NAME", help="simulator preset of the study's runs (studies with a preset "
                   "key: localization), e.g. field")
    b.add_argument("--workers", type=int, help="local worker processes (default: one per CPU core)")
    b.add_argument("--fresh", action="store_true", help="recompute cells even if a finished result is stored")
    b.add_argument("--no-progress", action="store_true", help="no progress bar")
    b.add_argument("--check", action="store_true", help="with 'report': write nothing, list the generated files "
                   "that are out of date and exit 1 if there are any")
    b.set_defaults(func=cmd_bench)
    _add_train(sub)
    _add_eval(sub)
    from fleetsim.coop_cli import add_command as add_coop_command
    add_coop_command(sub)
    from fleetsim.ros.cli import add_commands as add_ros_commands
    add_ros_commands(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        arguments.check(args)                  # before the simulator and torch load
        return args.func(args)
    except (ValueError, KeyError, FileExistsError) as err:
        print(f"fleetsim {args.command}: error: {err.args[0] if err.args else err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
