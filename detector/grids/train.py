"""Training the detector networks: stateful streams, checkpoints, resume, logs (thesis §4.4, §5.4).

A :class:`TrainConfig` preset (``thesis``: Tables 4.1/5.1; ``fast``: ours, for a 2-core CPU)
fixes the schedule. Data come from a *source factory* ``epoch -> source`` where a source is
``stream_index -> iterable of samples`` (:mod:`fleetsim.detector.grids.datasets`): the caller decides whether
epochs replay one recording set or draw fresh generated rooms. Every epoch runs
``streams`` parallel streams in windows of ``window`` steps (truncated back-propagation,
the ConvLSTM state carried across windows and reset at episode starts), logs a CSV row and
a JSON history, and writes ``last.pt`` (resumable: model, optimiser, scheduler, RNG, epoch)
into the output directory. CLS models train ``phase1_epochs`` on robot-only points first
(§5.4). Every (world, seed) pair seen is recorded for the weights' metadata.
"""
from __future__ import annotations

import csv
import dataclasses
import json
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

import torch
from tqdm import tqdm

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.core.recording import LOCALIZATION_MODES
from fleetsim.detector.grids import losses
from fleetsim.detector import weights
from fleetsim.detector.grids.datasets import SequenceDataset, stream_batches
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig
from fleetsim.detector.nets import SPECS, build, config
from fleetsim.detector.grids.preprocess import DynamicGate

SourceFactory = Callable[[int], Callable[[int], Iterable[dict]]]


@dataclass(frozen=True)
class TrainConfig:
    """Schedule and loss settings. Defaults: the thesis (Tables 4.1/5.1)."""

    epochs: int = 100
    phase1_epochs: int = 0               # CLS: epochs on robot-only points first (§5.4: 50 of 100)
    samples_per_stream: int = 3000       # per epoch and stream (3000 = 5 min at 10 Hz, §6.3)
    streams: int = 1                     # parallel stateful streams = batch size (thesis: 1)
    window: int = 10                     # truncated BPTT length (not in the thesis text)
    lr: float = 1e-4                     # Adam (Tables 4.1/5.1)
    decay: float = 1e-5                  # Keras lr decay per update (docs/design.md)
    class_weights: tuple[float, ...] = (1.0, 10.0, 10.0)   # eq. 5.1; not in the thesis text
    pos_weight: float = 1.0              # BCE weight of dynamic pixels (1 = plain BCE, §4.4)
    scan_pixels_only: bool = False       # DYN grid models: BCE over the current scan's pixels only
    seed: int = 0

    def __post_init__(self):
        for name in ("epochs", "samples_per_stream", "streams", "window"):
            if getattr(self, name) < 1:
                raise ValueError(f"TrainConfig.{name} must be >= 1, got {getattr(self, name)!r}")
        if not 0 <= self.phase1_epochs <= self.epochs:
            raise ValueError(f"TrainConfig.phase1_epochs must be in [0, epochs], got {self.phase1_epochs!r}")
        if not self.lr > 0:
            raise ValueError(f"TrainConfig.lr must be > 0, got {self.lr!r}")


def train_preset(model: str, preset: str) -> TrainConfig:
    """The schedule of ``model`` under ``preset``: ``thesis`` (Tables 4.1/5.1) or ``fast``
    (ours: 4 parallel streams, lr 1e-3, a short schedule, class weights 1 / 50 / 50 (robot
    discs cover ~0.2% of the pixels), the dynamic detectors' BCE over the
    current scan's pixels only — the only pixels that carry labels, and where
    :class:`~fleetsim.detector.grids.online.OnlineDetector` keeps their output — sized to train in well
    under an hour on 2 CPU cores)."""
    if model not in SPECS or model == "dif":
        raise UsageError(f"model {model!r} has no training; trainable: "
                         f"{', '.join(m for m in SPECS if m != 'dif')}")
    cls = SPECS[model].task == "cls"
    if preset == "thesis":
        table = {"dyn-stack": dict(epochs=100, streams=20), "dyn-map": dict(epochs=10, streams=10)}
        return TrainConfig(**table.get(model, dict(epochs=100, phase1_epochs=50 if cls else 0)))
    if preset == "fast":
        return TrainConfig(epochs=12, phase1_epochs=3 if cls else 0, samples_per_stream=500, streams=4,
                           lr=1e-3, scan_pixels_only=not cls, class_weights=(1.0, 50.0, 50.0))
    raise UnknownName(f"unknown preset {preset!r}; known: thesis, fast")


def _detach(state):
    if isinstance(state, torch.Tensor):
        return state.detach()
    if isinstance(state, (list, tuple)):
        return type(state)(_detach(s) for s in state)
    return state


class Trainer:
    """Train one model into ``out_dir`` (``last.pt``, ``log.csv``, ``log.json``).

    Parameters
    ----------
    model, preset : a trainable model (``fleetsim.detector.nets.SPECS``) and architecture preset.
    localization : ``"grt"`` or ``"ekf"`` pose source for inputs and targets.
    source_factory : ``epoch -> source`` for training data.
    val_source : optional source for a small validation pass after every epoch (stream 0).
    cfg : the schedule (default: :func:`train_preset`).
    init_from : a weights file to fine-tune from (thesis CTD).
    preprocess : a :class:`~fleetsim.detector.grids.preprocess.DynamicGate` (CLS models): train on the
        dynamic detector's gated output (thesis §6.10, §7.3), as the online stage feeds it.
    arch : fields of the preset's architecture config replaced (e.g. ``{"lstm": (16,)}``,
        the ablations of thesis Tables 6.1/6.2); the weights file stores the result.
    """

    def __init__(self, model: str, preset: str, localization: str, out_dir: str | Path,
                 source_factory: SourceFactory, cfg: TrainConfig | None = None,
                 grid: GridConfig = THESIS, val_source=None, val_samples: int = 200,
                 init_from: str | Path | None = None, metadata: dict | None = None,
                 preprocess: "DynamicGate | None" = None, arch: dict | None = None):
        if localization not in LOCALIZATION_MODES:
            raise UsageError(f"localization must be 'grt' or 'ekf', got {localization!r}")
        self.cfg = cfg or train_preset(model, preset)
        self.model_name, self.preset, self.localization, self.grid = model, preset, localization, grid
        self.out = Path(out_dir)
        self.source_factory, self.val_source, self.val_samples = source_factory, val_source, val_samples
        torch.manual_seed(self.cfg.seed)
        base = blob = None
        if init_from is not None:        # fine-tuning keeps the base model's own architecture
            if arch:
                raise UsageError("arch cannot be changed when fine-tuning (init_from): the base model fixes it")
            base, blob = weights.load(init_from, model=model)
        known = {f.name for f in dataclasses.fields(config(model, preset))}
        if arch and set(arch) - known:
            raise UsageError(f"arch: unknown field(s) {', '.join(sorted(set(arch) - known))} of {model}; "
                             f"known: {', '.join(sorted(known))}")
        self.net = base if base is not None else \
            build(model, preset, arch={**dataclasses.asdict(config(model, preset)), **arch} if arch else None)
        self.spec = self.net.spec
        self.opt = torch.optim.Adam(self.net.parameters(), lr=self.cfg.lr)
        self.sched = losses.keras_decay(self.opt, self.cfg.decay)
        self.epoch, self.history, self.seen = 0, [], set()
        self.metadata = dict(metadata or {})
        if preprocess is not None and self.spec.task != "cls":
            raise UsageError(f"pre-processing feeds a classifier, not {model}")
        self.preprocess = preprocess
        if blob is not None:
            self.preset = blob["preset"]
            self.metadata["fine_tuned_from"] = {"path": str(init_from), "metadata": blob["metadata"]}
            self.seen |= {tuple(p) for p in blob["metadata"].get("trained_on", [])}

    # -------------------------------------------------------------- checkpoints --
    @property
    def checkpoint(self) -> Path:
        return self.out / "last.pt"

    def resume(self) -> bool:
        """Continue from ``last.pt`` if it exists; returns whether it did."""
        if not self.checkpoint.exists():
            return False
        blob = weights.restore(self.checkpoint, self.model_name, self.localization, self.net, self.opt, self.sched)
        self.epoch, self.history = blob["epoch"], blob["history"]
        self.seen = {tuple(p) for p in blob["metadata"]["trained_on"]}
        return True

    @property
    def progress_text(self) -> str:
        return f"epoch {self.epoch}"

    def _meta(self) -> dict:
        return {**self.metadata, "train_config": dataclasses.asdict(self.cfg),
                "trained_on": sorted(self.seen), "epochs_done": self.epoch}

    def save(self, path: Path | None = None, with_state: bool = True) -> Path:
        path = path or self.checkpoint
        extra = {"optimizer": self.opt.state_dict(), "scheduler": self.sched.state_dict(),
                 "torch_rng": torch.get_rng_state(), "epoch": self.epoch,
                 "history": self.history} if with_state else None
        weights.save(path, self.net, self.preset, self.grid, self.localization, self._meta(), extra)
        return path

    # ----------------------------------------------------------------- training --
    @property
    def _masked(self) -> bool:
        return self.cfg.scan_pixels_only and self.spec.task == "dyn" and self.spec.target != "semi_beams"

    @property
    def _input_kinds(self) -> tuple[str, ...]:
        return self.spec.inputs + (self.preprocess.inputs if self.preprocess is not None else ())

    def loss(self, logits: torch.Tensor, batch: dict) -> torch.Tensor:
        y = batch[self.spec.target]
        if self.spec.task == "cls":
            return losses.weighted_categorical_cross_entropy(logits, y, self.cfg.class_weights)
        if self.spec.target == "semi_beams":
            return losses.binary_cross_entropy(logits, y, self.cfg.pos_weight)
        mask = batch["scan_pixels"][:, :, None] if self.cfg.scan_pixels_only else None
        return losses.binary_cross_entropy(logits, y[:, :, None], self.cfg.pos_weight, mask)

    def _dataset(self, source, streams: int, samples: int, robot_only: bool) -> SequenceDataset:
        targets = (self.spec.target,) + (("scan_pixels",) if self._masked or self.preprocess else ())
        return SequenceDataset(source, streams, self.cfg.window, self._input_kinds, targets,
                               self.grid, self.localization, max(1, samples // self.cfg.window),
                               robot_only=robot_only)

    def _run(self, dataset: SequenceDataset, train: bool, bar: str | None) -> float:
        self.net.train(train)
        state, gate_state, total, n = None, None, 0.0, 0
        batches = stream_batches(dataset)
        if bar:
            batches = tqdm(batches, total=dataset.windows_per_stream, desc=bar, leave=False, unit="win")
        with torch.set_grad_enabled(train):
            for batch in batches:
                x = batch["inputs"]
                if self.preprocess is not None:
                    k = len(self.spec.inputs)
                    keep, gate_state = self.preprocess(x[:, :, k:], batch["scan_pixels"], gate_state, batch["reset"])
                    x = x[:, :, :k] * keep
                logits, state = self.net(x, state, batch["reset"])
                loss = self.loss(logits, batch)
                if train:
                    self.opt.zero_grad()
                    loss.backward()
                    self.opt.step()
                    self.sched.step()
                state = _detach(state)
                total, n = total + loss.item(), n + 1
        return total / max(n, 1)

    def _tracking(self, source):
        """Wrap a source so every sample's (world, seed) lands in ``self.seen``."""
        def tracked(b):
            for sample in source(b):
                if sample.get("episode_start", False) and "world" in sample:
                    self.seen.add((str(sample["world"]), int(sample.get("world_seed", -1))))
                yield sample
        return tracked

    def fit(self, progress: bool = True) -> list[dict]:
        """Train the remaining epochs; returns the history (one dict per epoch)."""
        self.out.mkdir(parents=True, exist_ok=True)
        for epoch in range(self.epoch, self.cfg.epochs):
            t0 = time.perf_counter()
            phase = "robot-only" if epoch < self.cfg.phase1_epochs else "full"
            data = self._dataset(self._tracking(self.source_factory(epoch)), self.cfg.streams,
                                 self.cfg.samples_per_stream, phase == "robot-only")
            train_loss = self._run(data, True, f"epoch {epoch + 1}/{self.cfg.epochs}" if progress else None)
            row = {"epoch": epoch + 1, "phase": phase, "train_loss": train_loss,
                   "lr": self.opt.param_groups[0]["lr"], "seconds": time.perf_counter() - t0}
            if self.val_source is not None:
                row["val_loss"] = self._run(self._dataset(self.val_source, 1, self.val_samples, False), False, None)
            self.epoch = epoch + 1
            self.history.append(row)
            self.save()
            self._log(row)
            if progress:
                tqdm.write(" ".join(f"{k}={v:.4g}" if isinstance(v, float) else f"{k}={v}" for k, v in row.items()))
        return self.history

    def _log(self, row: dict) -> None:
        path = self.out / "log.csv"
        fields = ["epoch", "phase", "train_loss", "val_loss", "lr", "seconds"]
        new = not path.exists()
        with path.open("a", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
            if new:
                w.writeheader()
            w.writerow(row)
        (self.out / "log.json").write_text(json.dumps({"history": self.history, "metadata": self._meta()},
                                                      indent=1, default=str))

    def export(self, path: str | Path) -> Path:
        """Write the weights without optimiser state (a shippable file)."""
        return self.save(Path(path), with_state=False)
