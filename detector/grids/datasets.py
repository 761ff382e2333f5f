"""PyTorch datasets for stateful (ConvLSTM) training: B continuous streams, truncated
back-propagation windows, state resets at episode boundaries.

A *source* is any callable ``source(stream_index) -> iterable of samples`` (plain dicts,
see :mod:`fleetsim.detector.featurizer`): a recording (:func:`recording_source`) or the simulator's
generated rooms (``fleetsim.data.stream.stream``; the detector never imports the simulator,
the caller passes it in). Stream ``b`` always fills batch slot ``b``: worker processes own
whole streams (``b % num_workers``), and :func:`stream_batches` regroups the DataLoader's
round-robin output into batches ordered by stream — so the data do not depend on the
number of workers (each stream is keyed by ``(seed, stream index)`` at its source).
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import DataLoader, IterableDataset, get_worker_info

from fleetsim.detector.featurizer import Featurizer, StreamInfo
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig
from fleetsim.detector.recording import Recording

STREAM_KEYS = ("movers", "object_kind", "object_robot_type", "ego", "occupancy")


def recording_source(paths: list[str | Path]) -> Callable[[int], Iterator[dict]]:
    """Stream ``b`` plays recording ``paths[b % len(paths)]`` once, start to end, with its
    constants attached to the first sample."""
    paths = [Path(p) for p in paths]
    if not paths:
        raise ValueError("recording_source: no recordings given")

    def source(b: int) -> Iterator[dict]:
        rec = Recording(paths[b % len(paths)])
        info = StreamInfo.from_manifest(rec.manifest, rec.occupancy())
        for k, sample in enumerate(rec.samples()):
            yield {**sample, "episode_start": k == 0, "stream_info": info}
    return source


def _info(sample: dict) -> StreamInfo:
    if "stream_info" in sample:
        return sample["stream_info"]
    missing = [k for k in STREAM_KEYS[:4] if k not in sample]
    if missing:
        raise ValueError(f"a stream's first sample needs 'stream_info' or the keys {missing}")
    return StreamInfo(np.asarray(sample["movers"]), np.asarray(sample["object_kind"]),
                      np.asarray(sample["object_robot_type"]), int(sample["ego"]),
                      occupancy=sample.get("occupancy"))


class SequenceDataset(IterableDataset):
    """Windows of ``window`` consecutive examples from ``streams`` parallel streams.

    Each item is ``(stream_index, example)`` where ``example`` holds float32 arrays
    ``inputs`` (L, C, H, W) (the requested representations as channels), one array per
    target kind (L, ...), and ``reset`` (L,) bool — True where an episode starts (reset the
    recurrent state before that step). A stream that ends stops the iteration.
    """

    def __init__(self, source: Callable[[int], Iterable[dict]], streams: int, window: int,
                 inputs=("accumulated",), targets=("semi_pixels",), cfg: GridConfig = THESIS,
                 localization: str = "grt", windows_per_stream: int | None = None, robot_only: bool = False):
        if streams < 1 or window < 1:
            raise ValueError(f"streams and window must be >= 1, got {streams}, {window}")
        self.source, self.streams, self.window = source, int(streams), int(window)
        self.input_kinds, self.target_kinds = tuple(inputs), tuple(targets)
        self.cfg, self.localization = cfg, localization
        self.windows_per_stream = windows_per_stream
        self.robot_only = robot_only

    def owned_streams(self) -> list[int]:
        w = get_worker_info()
        if w is None:
            return list(range(self.streams))
        if self.streams % w.num_workers:
            raise ValueError(f"streams ({self.streams}) must be a multiple of num_workers ({w.num_workers})")
        return [b for b in range(self.streams) if b % w.num_workers == w.id]

    def __iter__(self):
        owned = self.owned_streams()
        its = {b: iter(self.source(b)) for b in owned}
        feats: dict[int, Featurizer] = {}
        produced = 0
        while self.windows_per_stream is None or produced < self.windows_per_stream:
            for b in owned:
                example = self._window(its[b], feats, b)
                if example is None:
                    return
                yield b, example
            produced += 1

    def _window(self, it, feats: dict, b: int):
        steps = []
        for _ in range(self.window):
            try:
                sample = next(it)
            except StopIteration:
                return None
            if sample.get("episode_start", False) or b not in feats:
                feats[b] = Featurizer(_info(sample), self.cfg, self.localization, robot_only=self.robot_only)
                sample = {**sample, "episode_start": True}
            f = feats[b]
            f.push(sample)
            x = f.inputs(self.input_kinds)
            y = f.targets(self.target_kinds)
            steps.append((np.stack([x[k].astype(np.float32) for k in self.input_kinds]), y,
                          bool(sample["episode_start"])))
        return {"inputs": np.stack([s[0] for s in steps]), "reset": np.array([s[2] for s in steps]),
                **{k: np.stack([s[1][k] for s in steps]) for k in self.target_kinds}}


def stream_batches(dataset: SequenceDataset, num_workers: int = 0) -> Iterator[dict[str, torch.Tensor]]:
    """Batches (B, L, ...) with batch slot b = stream b, for any number of workers."""
    loader = DataLoader(dataset, batch_size=None, num_workers=num_workers,
                        collate_fn=lambda item: item, persistent_workers=False)
    group: dict[int, dict] = {}
    for b, example in loader:
        if b in group:
            raise RuntimeError(f"stream {b} delivered twice before the batch was complete")
        group[b] = example
        if len(group) == dataset.streams:
            yield {k: torch.from_numpy(np.stack([group[i][k] for i in range(dataset.streams)]))
                   for k in group[0]}
            group = {}
