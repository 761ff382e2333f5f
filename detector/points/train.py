"""Training CLS-POINTS (:mod:`fleetsim.detector.points.features`) on endless generated rooms, on a CPU.

Data arrive *per room*: a source ``room_index -> iterable of samples`` (plain dicts, the
keys of :mod:`fleetsim.detector.featurizer`; ``fleetsim.data.stream.stream`` in practice, which
the detector never imports) is turned into the room's cutouts and targets by one
DataLoader worker process (:class:`RoomCutouts`), while the main process trains: data
generation and training run side by side on two cores. The trainer keeps the cutouts of
the last ``buffer_rooms`` rooms and makes ``updates_per_room`` Adam steps on mini-batches
drawn from them (seeded) each time a room arrives — deterministic for a seed, whatever the
timing; half of each batch is mirrored across the cutouts' centre ray (with the offsets'
tangential part negated: every footprint is symmetric about its long axis, so a mirrored
scan is a possible scan). Loss: class-weighted cross-entropy plus smooth-L1 on the centre
offsets of robot points. ``log.csv`` / ``log.json`` get one row per room (losses, point accuracy, the
worker's samples/s and the trainer's cutouts/s, the time the trainer waited for data);
``last.pt`` (every ``checkpoint_rooms``) resumes a run (the buffer is rebuilt by
re-generating its rooms).
"""
from __future__ import annotations

import csv
import dataclasses
import json
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from torch.nn import functional as F
from torch.utils.data import DataLoader, IterableDataset
from tqdm import tqdm

from fleetsim.core.errors import UsageError
from fleetsim.core.recording import LOCALIZATION_MODES
from fleetsim.detector import labels, weights
from fleetsim.detector.grids.robot_grid import THESIS
from fleetsim.detector.nets import build, config
from fleetsim.detector.points.features import PointsConfig, StaticMap, cutouts, point_targets

RoomSource = Callable[[int], Iterable[dict]]
POSE_NOISE_STREAM = 17           # the random stream of the map-lookup errors (RoomCutouts)


@dataclass(frozen=True)
class PointsTrainConfig:
    """The schedule of CLS-POINTS (ours; sized for 2 CPU cores)."""

    rooms: int = 150                 # generated rooms trained on
    steps_per_room: int = 100        # scans per room (10 s at 10 Hz): many short rooms, many scenes
    buffer_rooms: int = 12           # rooms whose cutouts mini-batches are drawn from
    updates_per_room: int = 40
    batch_size: int = 512
    lr: float = 2e-3                 # Adam, cosine-annealed to 5% over the run
    weight_decay: float = 1e-4
    robot_weight: float = 1.0        # cross-entropy weight of every robot class (background 1)
    offset_weight: float = 2.0       # smooth-L1 (beta 0.1 m) weight of the centre offsets
    checkpoint_rooms: int = 5
    mirror: bool = True              # flip half of each batch across its centre ray (offsets' y negated)
    map_pose_noise: tuple[float, float] = (0.0, 0.0)   # (m, rad): pose error std of the map lookup (:func:`room_arrays`)
    seed: int = 0

    def __post_init__(self):
        for name in ("rooms", "steps_per_room", "buffer_rooms", "updates_per_room", "batch_size", "checkpoint_rooms"):
            if getattr(self, name) < 1:
                raise ValueError(f"PointsTrainConfig.{name} must be >= 1, got {getattr(self, name)!r}")
        if not self.lr > 0:
            raise ValueError(f"PointsTrainConfig.lr must be > 0, got {self.lr!r}")
        try:
            noise = np.asarray(self.map_pose_noise, dtype=float) if np.ndim(self.map_pose_noise) == 1 else None
        except (TypeError, ValueError):
            noise = None
        if noise is None or noise.shape != (2,) or not np.all(np.isfinite(noise) & (noise >= 0)):
            raise ValueError("PointsTrainConfig.map_pose_noise must be two finite numbers >= 0 (m, rad), "
                             f"got {self.map_pose_noise!r}")


def room_arrays(samples: Iterable[dict], cfg: PointsConfig, localization: str,
                pose_noise: tuple[float, float] = (0.0, 0.0), rng: np.random.Generator | None = None) -> dict:
    """Cutouts and targets of every scan of one room: ``x`` (n, C, N) float32, ``cls`` (n,)
    int64, ``offset`` (n, 2) float32, plus ``world`` / ``world_seed`` and ``samples``.

    ``pose_noise`` (m, rad), with ``rng``: every scan's map lookup uses the pose the robot
    believes plus a Gaussian error of these standard deviations (x and y, yaw), so the
    network learns a map channel that is off by as much as a robot's localization can be;
    the depths and the targets stay exact."""
    noisy = pose_noise[0] > 0 or pose_noise[1] > 0
    if noisy and rng is None:
        raise ValueError("room_arrays: pose_noise needs an rng")
    scale = np.array([pose_noise[0], pose_noise[0], pose_noise[1]], float)
    xs, ys, offs, n, smap, world = [], [], [], 0, None, None
    for s in samples:
        if smap is None:
            smap = StaticMap(s["occupancy"], cfg.map_dilate_cells)
            world = (str(s.get("world", "")), int(s.get("world_seed", -1)))
        pose = np.asarray(s["pose_true"] if localization == "grt" else s["pose_est"], float)
        if noisy:
            pose = pose + rng.normal(0.0, 1.0, 3) * scale
        idx, x = cutouts(s["fused"], pose, smap, cfg)
        xy, ch, ids = labels.robots_in_frame(s["mover_poses"], s["movers"], s["object_robot_type"],
                                             np.asarray(s["pose_true"], float), int(s["ego"]), cfg.classes)
        cls, off = point_targets(idx, s["fused"], s["fused_object"], dict(zip(ids.tolist(), ch.tolist())),
                                 dict(zip(ids.tolist(), xy)))
        xs.append(x), ys.append(cls), offs.append(off)
        n += 1
    return {"x": np.concatenate(xs), "cls": np.concatenate(ys), "offset": np.concatenate(offs),
            "world": world, "samples": n}


class RoomCutouts(IterableDataset):
    """Rooms ``start .. stop - 1`` of ``source`` as :func:`room_arrays` dicts (with the
    worker's ``gen_seconds``), in order; room ``k``'s map-lookup errors (``pose_noise``) come
    from ``numpy.random.default_rng([seed, k, POSE_NOISE_STREAM])``."""

    def __init__(self, source: RoomSource, start: int, stop: int, steps: int, cfg: PointsConfig, localization: str,
                 pose_noise: tuple[float, float] = (0.0, 0.0), seed: int = 0):
        self.source, self.start, self.stop, self.steps = source, start, stop, steps
        self.cfg, self.localization = cfg, localization
        self.pose_noise, self.seed = tuple(pose_noise), seed

    def __iter__(self):
        torch.set_num_threads(1)
        for k in range(self.start, self.stop):
            t0 = time.perf_counter()
            it = iter(self.source(k))
            room = room_arrays((next(it) for _ in range(self.steps)), self.cfg, self.localization, self.pose_noise,
                               np.random.default_rng([self.seed, k, POSE_NOISE_STREAM]))
            yield {**room, "index": k, "gen_seconds": time.perf_counter() - t0}


class PointsTrainer:
    """Train CLS-POINTS into ``out_dir`` (``last.pt``, ``log.csv``, ``log.json``).

    ``source``: ``room_index -> samples`` (each room a fresh generated room); ``val_source``:
    the same for held-out rooms (one validation pass over ``val_rooms`` of them at the end).
    """

    model_name = "cls-points"

    def __init__(self, localization: str, out_dir: str | Path, source: RoomSource,
                 cfg: PointsTrainConfig = PointsTrainConfig(), points: PointsConfig = PointsConfig(),
                 val_source: RoomSource | None = None, val_rooms: int = 2, metadata: dict | None = None,
                 arch: dict | None = None, workers: int = 1):
        if localization not in LOCALIZATION_MODES:
            raise UsageError(f"localization must be 'grt' or 'ekf', got {localization!r}")
        self.localization, self.out, self.source, self.cfg, self.points = localization, Path(out_dir), source, cfg, points
        self.val_source, self.val_rooms, self.workers = val_source, val_rooms, workers
        torch.manual_seed(cfg.seed)
        base = dataclasses.asdict(config(self.model_name, "fast"))
        known = set(base)
        if arch and set(arch) - known:
            raise UsageError(f"arch: unknown field(s) {', '.join(sorted(set(arch) - known))} of cls-points; "
                             f"known: {', '.join(sorted(known))}")
        self.net = build(self.model_name, "fast", arch={**base, **(arch or {}), "n_classes": len(points.classes)})
        self.opt = torch.optim.Adam(self.net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
        total = cfg.rooms * cfg.updates_per_room
        self.sched = torch.optim.lr_scheduler.LambdaLR(
            self.opt, lambda t: 0.05 + 0.95 * 0.5 * (1 + np.cos(np.pi * min(t, total) / total)))
        self.rooms_done, self.history, self.seen, self.seconds = 0, [], set(), 0.0
        self.metadata = dict(metadata or {})
        self.class_weights = torch.tensor([1.0] + [cfg.robot_weight] * len(points.classes))

    @property
    def checkpoint(self) -> Path:
        return self.out / "last.pt"

    @property
    def progress_text(self) -> str:
        return f"room {self.rooms_done}"

    def _meta(self) -> dict:
        return {**self.metadata, "train_config": dataclasses.asdict(self.cfg), "trained_on": sorted(self.seen),
                "epochs_done": self.rooms_done, "rooms_done": self.rooms_done, "train_seconds": self.seconds}

    def save(self, path: Path | None = None, with_state: bool = True) -> Path:
        path = path or self.checkpoint
        extra = {"points": dataclasses.asdict(self.points)}
        if with_state:
            extra.update(optimizer=self.opt.state_dict(), scheduler=self.sched.state_dict(),
                         torch_rng=torch.get_rng_state(), history=self.history)
        weights.save(path, self.net, "fast", THESIS, self.localization, self._meta(), extra)
        return path

    def export(self, path: str | Path) -> Path:
        """Write the weights without optimiser state (a shippable file)."""
        return self.save(Path(path), with_state=False)

    def resume(self) -> bool:
        """Continue from ``last.pt`` if it exists; returns whether it did."""
        if not self.checkpoint.exists():
            return False
        meta = weights.read(self.checkpoint)["metadata"]
        before = tuple(meta["train_config"].get("map_pose_noise", (0.0, 0.0)))
        if before != tuple(self.cfg.map_pose_noise):
            raise UsageError(f"{self.checkpoint} was trained with map_pose_noise {before}, this run asks for "
                             f"{tuple(self.cfg.map_pose_noise)}: resume with the same --map-pose-noise")
        blob = weights.restore(self.checkpoint, self.model_name, self.localization, self.net, self.opt, self.sched)
        self.history = blob["history"]
        self.rooms_done, self.seconds = meta["rooms_done"], meta["train_seconds"]
        self.seen = {tuple(p) for p in meta["trained_on"]}
        return True

    def loss(self, x, cls, offset):
        logits, pred = self.net(x)
        ce = F.cross_entropy(logits, cls, weight=self.class_weights)
        robot = cls > 0
        off = F.smooth_l1_loss(pred[robot], offset[robot], beta=0.1) if robot.any() else pred.sum() * 0.0
        return ce + self.cfg.offset_weight * off, ce, off, logits

    def _rooms(self, start: int, stop: int, source: RoomSource, workers: int, with_pose_noise: bool = True):
        noise = self.cfg.map_pose_noise if with_pose_noise else (0.0, 0.0)
        data = RoomCutouts(source, start, stop, self.cfg.steps_per_room, self.points, self.localization, noise,
                           self.cfg.seed)
        # Its own generator: the loader's base seed must not come from (and move) the global
        # RNG that dropout draws from, or a resumed run would differ from an uninterrupted one.
        return DataLoader(data, batch_size=None, num_workers=workers, collate_fn=lambda r: r,
                          generator=torch.Generator().manual_seed(self.cfg.seed))

    def fit(self, progress: bool = True) -> list[dict]:
        """Train the remaining rooms; returns the history (one dict per room)."""
        torch.set_num_threads(1)
        self.out.mkdir(parents=True, exist_ok=True)
        first = max(0, self.rooms_done - self.cfg.buffer_rooms + 1)   # the buffer is rebuilt on resume
        buffer: list[dict] = []
        bar = tqdm(total=self.cfg.rooms, initial=self.rooms_done, desc="train cls-points", unit="room",
                   disable=not progress)
        t_wait = time.perf_counter()
        for room in self._rooms(first, self.cfg.rooms, self.source, self.workers):
            wait = time.perf_counter() - t_wait
            buffer = (buffer + [room])[-self.cfg.buffer_rooms:]
            if room["index"] < self.rooms_done:
                t_wait = time.perf_counter()
                continue
            t0 = time.perf_counter()
            row = self._train_room(buffer, room["index"])
            train_s = time.perf_counter() - t0
            self.seen.add(room["world"])
            self.rooms_done = room["index"] + 1
            self.seconds += wait + train_s
            row.update(room=self.rooms_done, cutouts=len(room["cls"]), robot_fraction=float((room["cls"] > 0).mean()),
                       gen_samples_per_s=room["samples"] / room["gen_seconds"],
                       train_cutouts_per_s=self.cfg.updates_per_room * self.cfg.batch_size / train_s,
                       wait_s=wait, lr=self.opt.param_groups[0]["lr"])
            self.history.append(row)
            if self.rooms_done % self.cfg.checkpoint_rooms == 0 or self.rooms_done == self.cfg.rooms:
                self.save()
            self._log(row)
            bar.update(1)
            bar.set_postfix(loss=f"{row['loss']:.3f}", acc=f"{row['accuracy']:.3f}", wait=f"{wait:.1f}s")
            t_wait = time.perf_counter()
        bar.close()
        if self.val_source is not None:
            self.metadata["validation"] = self.validate()
            self.save()
        return self.history

    def _train_room(self, buffer: list[dict], index: int) -> dict:
        self.net.train()
        x = torch.from_numpy(np.concatenate([r["x"] for r in buffer]))
        cls = torch.from_numpy(np.concatenate([r["cls"] for r in buffer]))
        off = torch.from_numpy(np.concatenate([r["offset"] for r in buffer]))
        rng = np.random.default_rng([self.cfg.seed, index])
        sums = np.zeros(4)
        for _ in range(self.cfg.updates_per_room):
            b = torch.from_numpy(rng.integers(0, len(cls), self.cfg.batch_size))
            xb, ob = x[b], off[b]
            if self.cfg.mirror:          # every footprint is symmetric about its axis: a mirrored scan is a scan
                flip = torch.from_numpy(rng.random(len(b)) < 0.5)
                xb = torch.where(flip[:, None, None], xb.flip(-1), xb)
                ob = torch.where(flip[:, None], ob * torch.tensor([1.0, -1.0]), ob)
            loss, ce, o, logits = self.loss(xb, cls[b], ob)
            self.opt.zero_grad()
            loss.backward()
            self.opt.step()
            self.sched.step()
            sums += (loss.item(), ce.item(), o.item(), (logits.argmax(1) == cls[b]).float().mean().item())
        m = sums / self.cfg.updates_per_room
        return {"loss": m[0], "ce": m[1], "offset_loss": m[2], "accuracy": m[3]}

    @torch.no_grad()
    def validate(self) -> dict:
        """Point accuracy, robot-point recall and mean offset error on the held-out rooms, their
        map looked up with the pose the robot believes (no ``map_pose_noise``: as deployed)."""
        self.net.eval()
        rooms = list(self._rooms(0, self.val_rooms, self.val_source, 0, with_pose_noise=False))
        x = torch.from_numpy(np.concatenate([r["x"] for r in rooms]))
        cls = torch.from_numpy(np.concatenate([r["cls"] for r in rooms]))
        off = torch.from_numpy(np.concatenate([r["offset"] for r in rooms]))
        logits, pred = self.net(x)
        guess, robot = logits.argmax(1), cls > 0
        return {"rooms": self.val_rooms, "cutouts": len(cls), "accuracy": float((guess == cls).float().mean()),
                "robot_recall": float((guess[robot] > 0).float().mean()) if robot.any() else None,
                "robot_class_accuracy": float((guess[robot] == cls[robot]).float().mean()) if robot.any() else None,
                "offset_error_m": float((pred[robot] - off[robot]).norm(dim=1).mean()) if robot.any() else None}

    def _log(self, row: dict) -> None:
        path = self.out / "log.csv"
        new = not path.exists()
        with path.open("a", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(row))
            if new:
                w.writeheader()
            w.writerow(row)
        (self.out / "log.json").write_text(json.dumps({"history": self.history, "metadata": self._meta()},
                                                      indent=1, default=str))
