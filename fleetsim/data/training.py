"""Wiring for ``fleetsim train``: simulator data sources for :class:`fleetsim.detector.grids.train.Trainer`.

Training data are procedurally generated rooms (:func:`fleetsim.data.stream.stream`, themes
without the warehouse — the thesis' unseen room, §6.3) or recordings (``fleetsim record``).
Generated epochs draw fresh rooms (stream index ``epoch * streams + b``), so a model never
sees a room twice; validation uses a held-out seed. Imports torch (via ``detector``), so the
CLI imports this module lazily.
"""
from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

from fleetsim.core.errors import OutputExists, UsageError
from fleetsim.core.provenance import checkout_root, command_line
from fleetsim.detector.grids.datasets import recording_source
from fleetsim.detector.recording import Recording
from fleetsim.detector.grids.train import Trainer, TrainConfig, train_preset

from fleetsim import __version__
from fleetsim.data.scan_rate import recordings_trained_at, trained_at
from fleetsim.data.stream import POINTS_FLEET, TRAINING_THEMES, stream

VAL_SEED_OFFSET = 7919            # validation rooms come from seed + this (never trained on)


def code_version() -> str:
    """Package version plus the git commit (and ``-dirty``) when run from a checkout (an
    installed package records its version only: the repository around it is not its own)."""
    root = checkout_root()
    if root is None:
        return __version__
    try:
        rev = subprocess.run(["git", "-C", str(root), "describe", "--always", "--dirty"],
                             capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        rev = ""
    return f"{__version__}+{rev}" if rev else __version__


def generated_factory(seed: int, streams: int, sim_preset: str, standing_ego: bool, steps_per_room: int = 600):
    def factory(epoch: int):
        return lambda b: stream(seed, epoch * streams + b, steps_per_room=steps_per_room,
                                preset=sim_preset, standing_ego=standing_ego)
    return factory


def recordings_factory(paths: list[str]):
    recs = [Recording(p) for p in paths]
    for p, r in zip(paths, recs):
        if r.manifest.get("world", {}).get("name", "").startswith("warehouse"):
            raise UsageError(f"--data {p}: a warehouse recording cannot be training data "
                             "(the warehouse is the unseen evaluation room, thesis §6.3)")
    source = recording_source(paths)

    def factory(epoch: int):
        def tagged(b):
            rec = recs[b % len(recs)]
            for sample in source(b):
                yield {**sample, "world": rec.manifest["world"]["name"], "world_seed": rec.manifest["seed"]}
        return tagged
    return factory


def preprocess_gate(text: str | None, localization: str, threshold: float | None = None):
    """``--preprocess MODEL[:WEIGHTS]`` -> a :class:`~fleetsim.detector.grids.preprocess.DynamicGate` (None
    without the flag); weights default to the shipped ones of that localization, the
    threshold to the detector's operating point, as online
    (:func:`fleetsim.detector.grids.online.dynamic_preprocessor`)."""
    if not text:
        return None
    from fleetsim.detector.grids.online import dynamic_preprocessor
    from fleetsim.detector.grids.preprocess import DynamicGate
    det = dynamic_preprocessor(text, localization)
    return DynamicGate(det.net, det.grid, det.threshold if threshold is None else threshold)


def parse_arch(text: str | None) -> dict:
    """``--arch stem=8,encoder=16:32,norm=true`` -> fields of the preset's architecture
    config replaced (``Trainer(arch=...)``): integers, floats, ``true``/``false``, colon-joined
    integer tuples (``16:32``; ``:`` alone is empty), else the text itself. The weights file stores the
    result, so such a model loads like any other."""
    if not text:
        return {}
    out = {}
    for item in text.split(","):
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise UsageError(f"--arch: expected KEY=VALUE items separated by commas, got {item!r}")
        out[key.strip()] = _arch_value(value.strip())
    return out


def _arch_value(value: str):
    if value.lower() in ("true", "false"):
        return value.lower() == "true"
    if ":" in value:
        return tuple(int(v) for v in value.split(":") if v)
    for kind in (int, float):
        try:
            return kind(value)
        except ValueError:
            pass
    return value


def make_trainer(args) -> Trainer:
    cfg = train_preset(args.model, args.preset)
    overrides = {k: v for k, v in (("epochs", args.epochs), ("samples_per_stream", args.samples_per_stream),
                                   ("streams", args.streams), ("seed", args.seed), ("window", args.window),
                                   ("lr", args.lr), ("pos_weight", args.pos_weight)) if v is not None}
    if args.phase1_epochs is not None:
        overrides["phase1_epochs"] = args.phase1_epochs
    elif "epochs" in overrides:
        overrides["phase1_epochs"] = min(cfg.phase1_epochs, overrides["epochs"])
    cfg = TrainConfig(**{**cfg.__dict__, **overrides})
    standing = args.model == "dyn-stack"
    if args.data:
        factory = recordings_factory(args.data)
    else:
        factory = generated_factory(cfg.seed, cfg.streams, args.sim_preset, standing)
    val = None if args.data else (lambda b: stream(cfg.seed + VAL_SEED_OFFSET, b, preset=args.sim_preset,
                                                   standing_ego=standing))
    meta = {"command": command_line() if args.command_line is None else args.command_line, "code_version": code_version(),
            **(recordings_trained_at(args.data) if args.data else trained_at(args.sim_preset)),
            "data": "recordings: " + ", ".join(args.data) if args.data else
            f"generated rooms (fleetsim.data.stream.stream, seed {cfg.seed})"}
    if args.preprocess:
        meta["preprocess"] = args.preprocess
    return Trainer(args.model, args.preset, args.localization, args.out, factory, cfg,
                   val_source=val, init_from=args.init_from, metadata=meta,
                   preprocess=preprocess_gate(args.preprocess, args.localization),
                   arch=parse_arch(getattr(args, "arch", None)) or None)


POINTS_THEMES = tuple(t for t in TRAINING_THEMES if t != "storage")   # storage held out: an unseen theme


def make_points_trainer(args):
    """CLS-POINTS' trainer: each room a fresh generated room with a moving AGV besides the
    ego (:data:`fleetsim.data.stream.POINTS_FLEET`), of the training themes less ``storage``
    (held out, so the model can be measured in a theme it never saw); validation rooms from
    a held-out seed."""
    from fleetsim.detector.points.train import PointsTrainConfig, PointsTrainer
    overrides = {k: v for k, v in (("rooms", args.rooms), ("seed", args.seed), ("lr", args.lr),
                                   ("map_pose_noise", getattr(args, "map_pose_noise", None))) if v is not None}
    cfg = PointsTrainConfig(**overrides)
    sim = args.sim_preset

    def rooms(seed):
        return lambda k: stream(seed, k, POINTS_THEMES, steps_per_room=cfg.steps_per_room, preset=sim,
                                fleet=POINTS_FLEET)
    meta = {"command": command_line() if args.command_line is None else args.command_line, "code_version": code_version(), **trained_at(sim),
            "data": f"generated rooms (fleetsim.data.stream.stream, seed {cfg.seed}, fleet {'/'.join(POINTS_FLEET)}, "
                    f"themes {'/'.join(POINTS_THEMES)})", "themes": list(POINTS_THEMES)}
    return PointsTrainer(args.localization, args.out, rooms(cfg.seed), cfg, val_source=rooms(cfg.seed + VAL_SEED_OFFSET),
                         metadata=meta, arch=parse_arch(getattr(args, "arch", None)) or None)


def run(args) -> int:
    trainer = make_points_trainer(args) if args.model == "cls-points" else make_trainer(args)
    if args.resume and trainer.resume():
        print(f"resumed {trainer.checkpoint} at {trainer.progress_text}")
    elif trainer.checkpoint.exists() and not args.resume:
        raise OutputExists(f"{trainer.checkpoint} exists: pass --resume to continue, or another --out")
    trainer.fit(progress=not args.no_progress)
    for path in [Path(args.out) / "model.pt"] + ([Path(args.export)] if args.export else []):
        print(f"wrote {trainer.export(path)}")
        if args.preprocess:
            pin_gate(args.preprocess, args.localization, path)
    return 0


def pin_gate(text: str, localization: str, weights_path: Path) -> None:
    """Copy the dynamic detector ``text`` (``MODEL[:WEIGHTS]``) and its operating point beside
    ``weights_path`` (:func:`fleetsim.detector.grids.online.gate_path`): the classifier trained behind it
    keeps running behind it when the shipped one is retrained. DIF has no weights."""
    from fleetsim.detector.grids.online import gate_path, operating_path, stage_weights
    _, src = stage_weights(text, localization)
    if src is None:
        return
    dst = gate_path(weights_path)
    shutil.copyfile(src, dst)
    if operating_path(src).exists():
        shutil.copyfile(operating_path(src), operating_path(dst))
