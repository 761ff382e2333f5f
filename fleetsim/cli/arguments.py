"""Checks of the ``fleetsim`` command's arguments that run before anything heavy loads.

argparse checks the form of each argument; this module checks what they name — worlds and
their rooms, robot and obstacle types, presets, files, studies, models — and flags given
where they do not apply, from light tables (no numba, pymunk or torch), so a wrong argument
costs a fraction of a second instead of the imports and compilation of a run. Each check
raises :class:`~fleetsim.core.errors.UsageError` (an unknown name
:class:`~fleetsim.core.errors.UnknownName`) with the message the user sees; ``fleetsim.cli``
prints it and exits with status 2, while any other exception keeps its traceback. Checks that
need the built objects (a world's free space, a weights file's contents) stay where those
objects are made, and raise the same errors there.
"""
from __future__ import annotations

from pathlib import Path

from fleetsim.coop import WEIGHTED_DETECTORS
from fleetsim.core.errors import OutputExists, UsageError
from fleetsim.ros.model_choice import check_model


def check(args) -> None:
    """Run the checks of ``args.command`` (a no-op for a command without any)."""
    fn = CHECKS.get(args.command)
    if fn is not None:
        fn(args)


def csv_list(text: str) -> list[str]:
    """``"a, b,,c"`` -> ``["a", "b", "c"]`` (the form of every comma-separated argument)."""
    return [t.strip() for t in text.split(",") if t.strip()]


def _names(value) -> list[str]:
    return csv_list(value) if isinstance(value, str) else list(value)


def _world(name: str, room: str | None = None) -> None:
    from fleetsim import worlds
    spec = worlds.load(name)
    if room:
        spec.select_rooms(room)


def _movers(robots=(), obstacles=()) -> None:
    from fleetsim.sim.movers import obstacle_type, robot_type
    for name in _names(robots):
        robot_type(name)
    for name in _names(obstacles):
        obstacle_type(name)


def _preset(name: str) -> None:
    from fleetsim.sim.config import preset
    preset(name)


def _file(flag: str, path: str | None) -> None:
    if path is not None and not Path(path).is_file():
        raise UsageError(f"{flag} {path}: no such file")


def _weights(flag: str, path: str | None) -> None:
    """A weights file named by the user ('shipped' resolves when the model loads)."""
    if path is not None and path != "shipped" and not Path(path).is_file():
        raise UsageError(f"{flag}: weights file {path} does not exist")


def _positive(**values) -> None:
    for flag, v in values.items():
        if v is not None and not v > 0:
            raise UsageError(f"--{flag.replace('_', '-')} must be > 0, got {v!r}")


def _not_negative(**values) -> None:
    for flag, v in values.items():
        if v is not None and v < 0:
            raise UsageError(f"--{flag.replace('_', '-')} must be >= 0, got {v!r}")


def _stage(text: str | None) -> None:
    """``--preprocess MODEL[:WEIGHTS]``: a gating model and, when named, an existing file."""
    if not text:
        return
    from fleetsim.detector.model_kinds import names
    model, _, path = text.partition(":")
    if model not in names(gate=True):
        raise UsageError(f"--preprocess {text}: {model!r} cannot gate a classifier; use one of "
                         f"{', '.join(names(gate=True))}")
    _weights("--preprocess", path or None)


def _classifier_flags(model: str, **flags) -> None:
    from fleetsim.detector.model_kinds import MODELS, names
    for flag, given in flags.items():
        if given and not MODELS[model].classifier:
            raise UsageError(f"--{flag.replace('_', '-')} applies to the classifiers "
                             f"({', '.join(names(classifier=True))}), not to {model}")


def _run(args) -> None:
    _movers(args.fleet, args.obstacles)
    _preset(args.preset)
    _positive(seconds=args.seconds, gif_every=args.gif_every)
    _not_negative(unmapped_objects=args.unmapped_objects, parked_robots=args.parked_robots, seed=args.seed)
    _world(args.world, args.room)


def _record(args) -> None:
    given = [f for f, v in (("--obstacles", args.obstacles), ("--unmapped-objects", args.unmapped_objects),
                            ("--parked-robots", args.parked_robots)) if v]
    if args.variant and given:
        raise UsageError(f"--variant {args.variant} sets the world and its objects; drop {', '.join(given)}")
    if not args.variant:
        _world(args.world, args.room)
        _movers(obstacles=args.obstacles)
    elif args.room:
        from fleetsim.data.record import VARIANTS
        _world(VARIANTS[args.variant]["world"], args.room)
    _preset(args.preset)
    _positive(minutes=args.minutes, shard_size=args.shard_size)
    _not_negative(unmapped_objects=args.unmapped_objects, parked_robots=args.parked_robots, seed=args.seed)


def _eval(args) -> None:
    _weights("--weights", args.weights)
    from fleetsim.detector.model_kinds import MODELS
    if args.weights != "shipped" and not MODELS[args.model].network:
        raise UsageError(f"--weights: {args.model} has no weights file")
    _stage(args.preprocess)
    _classifier_flags(args.model, preprocess=args.preprocess)
    if (args.calibrate_bias or args.cover_bias) and not args.calibrate:
        raise UsageError("--calibrate-bias / --cover-bias shape the fit of --calibrate: give --calibrate FILE too")
    if args.calibrate and not MODELS[args.model].robots:
        raise UsageError(f"--calibrate fits the covariance of robot hypotheses, which {args.model} does not give")
    if args.beyond_grid and args.model != "cls-points":
        raise UsageError(f"--beyond-grid: {args.model} reports only robots inside its grid; cls-points reads the "
                         "whole scan")
    if args.preset is not None:
        _preset(args.preset)
    _not_negative(unmapped_objects=args.unmapped_objects, parked_robots=args.parked_robots)
    _movers(obstacles=args.obstacles)
    _world(args.world, args.room)       # last: the only check that reads a file of some size


def _train(args) -> None:
    for path in args.data or ():
        if not Path(path).is_dir():
            raise UsageError(f"--data {path}: no such recording (a directory written by fleetsim record)")
    _weights("--init-from", args.init_from)
    _stage(args.preprocess)
    _classifier_flags(args.model, preprocess=args.preprocess, phase1_epochs=args.phase1_epochs is not None)
    _points_train_flags(args)
    if args.resume:
        _file("--resume: checkpoint", str(Path(args.out) / "last.pt"))
    if args.data is None:
        _preset(args.sim_preset)
    _positive(rooms=args.rooms, epochs=args.epochs, phase1_epochs=args.phase1_epochs, samples_per_stream=args.samples_per_stream,
              streams=args.streams, window=args.window, lr=args.lr, pos_weight=args.pos_weight)
    _not_negative(seed=args.seed)


POINTS_TRAIN_REFUSED = ("data", "init_from", "window", "streams", "phase1_epochs", "pos_weight",
                        "samples_per_stream", "epochs")


def _points_train_flags(args) -> None:
    """cls-points trains one generated room at a time: epoch/stream flags do not apply, and
    ``--rooms`` applies to it alone."""
    if args.model != "cls-points":
        if args.rooms is not None:
            raise UsageError(f"--rooms: a cls-points setting; {args.model} trains in epochs (--epochs)")
        if getattr(args, "map_pose_noise", None) is not None:
            raise UsageError(f"--map-pose-noise: a cls-points setting; {args.model} has no map channel")
        return
    if args.preset != "fast":
        raise UsageError(f"--preset {args.preset}: cls-points has the fast preset only (the thesis has no point "
                         "detector)")
    given = [f"--{k.replace('_', '-')}" for k in POINTS_TRAIN_REFUSED if getattr(args, k, None) not in (None, False)]
    if given:
        raise UsageError(f"{', '.join(given)}: not used by cls-points (it trains on generated rooms, one room at a "
                         "time: see --rooms)")


def _bench(args) -> None:
    from fleetsim import benchmarks
    if args.list or not args.study or args.study == "report":
        return
    if args.study != "all":
        benchmarks.check_name(args.study)
    elif args.config:
        raise UsageError("--config names one study's configuration; 'all' runs each study on its own YAML")
    _file("--config", args.config)
    _positive(workers=args.workers)


def _coop(args) -> None:
    from fleetsim.localization.motion import ODOMETRY_PROFILES

    from fleetsim.coop.scenarios import scenario
    scenario(args.scenario, args.robots)
    if args.odometry not in ODOMETRY_PROFILES:
        raise UsageError(f"unknown odometry profile {args.odometry!r}; profiles: {', '.join(ODOMETRY_PROFILES)}")
    if args.weights != "shipped" and args.detector not in WEIGHTED_DETECTORS:
        raise UsageError(f"--weights: the {args.detector} detector has no weights (only --detector "
                         f"{' or '.join(WEIGHTED_DETECTORS)})")
    _weights("--weights", args.weights)
    if args.fp_rate and args.detector != "oracle":
        raise UsageError(f"--fp-rate sets the oracle's false positives; the {args.detector} detector makes its own")
    for flag, value in (("--calibration", args.calibration), ("--calibrate", args.calibrate)):
        if value is not None and args.detector != "learned":
            raise UsageError(f"{flag}: only the learned detector's covariances are calibrated (--detector learned)")
    if args.calibration is not None and args.calibrate is not None:
        raise UsageError("--calibrate fits the covariances from the run's own detections; it takes no --calibration")
    _file("--calibration", args.calibration)
    _not_negative(fp_rate=args.fp_rate)
    _positive(workers=args.workers)


def _export_bag(args) -> None:
    if not Path(args.run).is_dir():
        raise UsageError(f"{args.run}: no such run directory (written by fleetsim run --record-scans or fleetsim record)")
    if Path(args.out).exists():
        raise OutputExists(f"{args.out}: exists already (bags are never overwritten)")


def _detect(args) -> None:
    if not Path(args.bag).exists():
        raise UsageError(f"--bag {args.bag}: no such bag")
    _weights("--weights", args.weights)
    check_model(args.model, args.weights, args.map is not None or args.map_topic is not None,
                has_pose=args.pose_topic is not None or args.tf)
    _file("--map", args.map)


CHECKS = {"run": _run, "record": _record, "eval": _eval, "train": _train, "bench": _bench, "coop": _coop,
          "export-bag": _export_bag, "detect": _detect}
