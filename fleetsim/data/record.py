"""Recording datasets the way the thesis collected them (§6.3, §6.4).

A moving scanner robot (the ego, ``agv_0``), one Care-O-bot and one Rob@Work drive to
random goals inside one room, with the variant's obstacles; every step (10 Hz in the
``thesis`` preset: 5 minutes = 3000 samples) the ego's raw scans, per-beam truth, true
and estimated poses, odometry and the poses of every mover are stored. Representations
(grids, labels) are derived on load by :mod:`detector`.

Output: ``manifest.json``, compressed shards ``shard_00000.npz``, ... and ``map.npz``
(the occupancy grid of the mapped static geometry: the static map DYN-MAP crops). Every shard's
sample count and SHA-256 are in the manifest, with world (name and content hash), seed
and all settings, so a model can prove its evaluation data were never its training data.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import time
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import yaml
from tqdm import tqdm

from fleetsim.core.errors import OutputExists, UnknownName, UsageError
from fleetsim.core.occupancy import save_map
from fleetsim import __version__
from fleetsim.core.recording import FORMAT, SCANNER_MODES
from fleetsim.sim.episode import Episode
from fleetsim.data.samples import ego_sample
from fleetsim.data.scanlog import scanner_meta

if TYPE_CHECKING:
    from fleetsim.sim.world import World

FLEET = ("agv", "cob", "raw")      # the ego scanner robot first (thesis §6.3)
VARIANTS = {
    "MR": dict(world="machine_room"),
    "MR+STC-OBJ": dict(world="machine_room", unmapped_objects=4),
    "MR+STC-ROB": dict(world="machine_room", parked_robots=2),
    "MR+DYN-OBJ": dict(world="machine_room", obstacles=("person", "cart", "person")),
    "WH": dict(world="warehouse"),
}


@dataclasses.dataclass(frozen=True)
class RecordSpec:
    """Everything that determines a recording (all of it goes into the manifest): the
    episode (world, room, preset, noise, objects: :class:`~fleetsim.sim.episode.Episode`; its
    ``room`` None is the world's first room), its length and seed, the ego's localization
    mode and what is stored."""

    episode: Episode = Episode(preset="thesis")
    minutes: float = 5.0
    seed: int = 0
    variant: str | None = None
    localization: str = "ekf"
    scanner: str = "fused"
    shard_size: int = 500

    def __post_init__(self):
        if self.scanner not in SCANNER_MODES:
            raise UsageError(f"scanner must be one of {SCANNER_MODES}, got {self.scanner!r}")
        if not self.minutes > 0:
            raise UsageError(f"minutes must be > 0, got {self.minutes!r}")
        if self.shard_size < 1:
            raise UsageError(f"shard_size must be >= 1, got {self.shard_size!r}")

    @classmethod
    def of_variant(cls, variant: str, episode: dict | None = None, **fields) -> "RecordSpec":
        """The recording of a thesis dataset variant (:data:`VARIANTS`); ``episode`` holds
        :class:`~fleetsim.sim.episode.Episode` fields that replace the variant's."""
        try:
            base = VARIANTS[variant]
        except KeyError:
            raise UnknownName(f"unknown variant {variant!r}; variants: {', '.join(VARIANTS)}") from None
        return cls(Episode(**{"preset": "thesis", **base, **(episode or {})}), variant=variant, **fields)


def world_hash(spec) -> str:
    """SHA-256 of a world description's content (not its file name)."""
    return hashlib.sha256(yaml.safe_dump(spec.to_dict(), sort_keys=True).encode()).hexdigest()


def make_world(spec: RecordSpec) -> World:
    """The thesis protocol's world for ``spec``: the ego scanner robot, a Care-O-bot and a
    Rob@Work in one room (the episode's, else the world's first), with the episode's objects;
    only the ego localizes (its pose is what the data keep)."""
    episode = spec.episode
    if episode.room is None:
        episode = dataclasses.replace(episode, room=episode.world_spec().rooms[0].name)
    return episode.build(FLEET, spec.seed, localization={f"{FLEET[0]}_0": spec.localization})


def record(spec: RecordSpec, out_dir: str | Path, progress: bool = True) -> dict:
    """Record ``spec`` into ``out_dir`` (must not exist or be empty); returns the manifest."""
    out = Path(out_dir)
    if out.exists() and any(out.iterdir()):
        raise OutputExists(f"{out}: output directory is not empty")
    out.mkdir(parents=True, exist_ok=True)
    world = make_world(spec)
    ego = world.robots[0]
    scanners = [0] if spec.scanner == "static-270" else list(range(len(ego.scanners)))
    n = int(round(spec.minutes * 60 * world.config.scan_hz))
    buf: dict[str, list] = {}
    shards = []
    t0 = time.perf_counter()
    obs = world.observations
    for step in tqdm(range(n + 1), desc=f"record {spec.variant or spec.episode.world_name}", unit="sample",
                     disable=not progress):
        if step > 0:
            # The static-270 ego stands still (thesis §4.2.1): a zero command, not the autopilot.
            obs = world.step({ego.name: (0.0, 0.0, 0.0)} if spec.scanner == "static-270" else None)
        for key, value in ego_sample(world, obs[ego.name], scanners, spec.scanner == "fused").items():
            buf.setdefault(key, []).append(value)
        if len(buf["t"]) == spec.shard_size or step == n:
            shards.append(_write_shard(out, len(shards), buf))
            buf = {}
    elapsed = time.perf_counter() - t0
    manifest = {
        "format": FORMAT, "fleetsim_version": __version__, "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "spec": {**dataclasses.asdict(spec), "episode": spec.episode.to_dict()},
        "world": {"name": world.spec.name, "source": world.spec.source, "sha256": world_hash(world.spec),
                  "room": world.rooms[0].name},
        "seed": spec.seed, "samples": n + 1, "scan_hz": world.config.scan_hz,
        "sim_config": {"preset": spec.episode.preset, "physics_hz": world.config.physics_hz,
                       "realism": world.config.realism is not None,
                       "range_noise_std_m": world.config.scanner.range_noise_std_m},
        "ego": ego.name, "robots": world.robot_names,
        "scanners": [scanner_meta(ego.scanners[i]) for i in scanners],
        "objects": [{"id": o.id, "name": o.name, "kind": int(o.kind), "category": o.category,
                     "robot_type": o.robot_type} for o in world.objects],
        "movers": [m.id for m in world.movers],
        "shards": shards, "record_seconds": elapsed, "samples_per_s": (n + 1) / elapsed,
    }
    manifest["map"] = save_map(out, world.map_grid)
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1))
    return manifest


def _write_shard(out: Path, index: int, buf: dict) -> dict:
    path = out / f"shard_{index:05d}.npz"
    np.savez_compressed(path, **{k: np.asarray(v) for k, v in buf.items()})
    return {"file": path.name, "samples": len(buf["t"]), "sha256": hashlib.sha256(path.read_bytes()).hexdigest()}
