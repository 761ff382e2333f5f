"""Reading recordings written by ``fleetsim record`` (a manifest plus compressed shards).

The reader checks everything it can before handing out data: the format tag, that
every shard exists, is readable, has the SHA-256 and sample count the manifest states,
and that all arrays of a shard agree on the number of samples. Any mismatch raises
:class:`RecordingError` naming the file and the problem; nothing is skipped.
"""
from __future__ import annotations

import hashlib
import json
import zipfile
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from fleetsim.core.errors import UsageError
from fleetsim.core.occupancy import load_map
from fleetsim.core.recording import FORMAT, SAMPLE_KEYS


class RecordingError(UsageError):
    """A recording that cannot be used as it is."""


class Recording:
    """A recorded sequence: ``manifest`` (dict), ``len()`` samples, arrays per shard.

    Parameters
    ----------
    path : the recording directory.
    verify : check every shard's SHA-256 against the manifest on open (default True).
    """

    def __init__(self, path: str | Path, verify: bool = True):
        self.path = Path(path)
        mpath = self.path / "manifest.json"
        if not mpath.exists():
            raise RecordingError(f"{self.path}: no manifest.json (not a fleetsim recording)")
        try:
            self.manifest = json.loads(mpath.read_text())
        except json.JSONDecodeError as err:
            raise RecordingError(f"{mpath}: not valid JSON: {err}") from None
        if self.manifest.get("format") != FORMAT:
            raise RecordingError(f"{mpath}: format {self.manifest.get('format')!r}, expected {FORMAT!r}")
        self.shards = self.manifest.get("shards") or []
        total = sum(s["samples"] for s in self.shards)
        if total != self.manifest.get("samples"):
            raise RecordingError(f"{mpath}: shards hold {total} samples but the manifest says "
                                 f"{self.manifest.get('samples')}")
        for s in self.shards:
            f = self.path / s["file"]
            if not f.exists():
                raise RecordingError(f"{f}: shard listed in the manifest is missing")
            if verify and hashlib.sha256(f.read_bytes()).hexdigest() != s["sha256"]:
                raise RecordingError(f"{f}: SHA-256 differs from the manifest (corrupt or truncated shard)")

    def occupancy(self):
        """The static map (:class:`~fleetsim.core.occupancy.OccupancyGrid`), or None for
        recordings without one."""
        try:
            return load_map(self.path, self.manifest.get("map"))
        except FileNotFoundError as err:
            raise RecordingError(str(err)) from None

    def __len__(self) -> int:
        return int(self.manifest["samples"])

    @property
    def objects(self) -> list[dict]:
        return self.manifest["objects"]

    def shard(self, index: int) -> dict[str, np.ndarray]:
        """All arrays of one shard, checked for a consistent sample count."""
        meta = self.shards[index]
        f = self.path / meta["file"]
        try:
            with np.load(f) as z:
                arrays = {k: z[k] for k in z.files}
        except (OSError, ValueError, zipfile.BadZipFile, EOFError) as err:
            raise RecordingError(f"{f}: cannot read shard ({err}); corrupt or truncated") from None
        missing = set(SAMPLE_KEYS) - set(arrays)
        if missing:
            raise RecordingError(f"{f}: shard lacks arrays {sorted(missing)}")
        for k, v in arrays.items():
            if len(v) != meta["samples"]:
                raise RecordingError(f"{f}: array {k!r} has {len(v)} samples, the manifest says {meta['samples']}")
        return arrays

    def arrays(self) -> dict[str, np.ndarray]:
        """Every array over the whole recording (concatenated shards)."""
        parts = [self.shard(i) for i in range(len(self.shards))]
        return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}

    def samples(self) -> Iterator[dict[str, np.ndarray]]:
        """One dict of arrays per time step, in order."""
        for i in range(len(self.shards)):
            arrays = self.shard(i)
            for j in range(len(arrays["t"])):
                yield {k: v[j] for k, v in arrays.items()}
