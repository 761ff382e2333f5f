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

from fleetsim import worlds
from fleetsim import __version__
from fleetsim.sim.config import preset as sim_preset
from fleetsim.sim.odometry import ODOMETRY_PROFILES
from fleetsim.data.scanlog import scanner_meta

if TYPE_CHECKING:
    from fleetsim.sim.world import World

FORMAT = "fleetsim-recording/1"
FLEET = ("agv", "cob", "raw")      # the ego scanner robot first (thesis §6.3)
VARIANTS = {
    "MR": dict(world="machine_room"),
    "MR+STC-OBJ": dict(world="machine_room", unmapped_objects=4),
    "MR+STC-ROB": dict(world="machine_room", parked_robots=2),
    "MR+DYN-OBJ": dict(world="machine_room", obstacles=("person", "cart", "person")),
    "WH": dict(world="warehouse"),
}
SCANNER_MODES = ("fused", "static-270")
MAP_FILE = "map.npz"


@dataclasses.dataclass(frozen=True)
class RecordSpec:
    """Everything that determines a recording (all of it goes into the manifest)."""

    world: str = "machine_room"
    minutes: float = 5.0
    seed: int = 0
    variant: str | None = None
    room: str | None = None
    localization: str = "ekf"
    preset: str = "thesis"
    scanner: str = "fused"
    obstacles: tuple[str, ...] = ()
    unmapped_objects: int = 0
    parked_robots: int = 0
    shard_size: int = 500
    odometry: str | None = None             # ODOMETRY_PROFILES name replacing the preset's (the EKF assumes it)
    range_noise_std_m: float | None = None  # scanners' Gaussian range noise replacing the preset's

    def __post_init__(self):
        if self.scanner not in SCANNER_MODES:
            raise ValueError(f"scanner must be one of {SCANNER_MODES}, got {self.scanner!r}")
        if not self.minutes > 0:
            raise ValueError(f"minutes must be > 0, got {self.minutes!r}")
        if self.shard_size < 1:
            raise ValueError(f"shard_size must be >= 1, got {self.shard_size!r}")
        if self.odometry is not None and self.odometry not in ODOMETRY_PROFILES:
            raise ValueError(f"unknown odometry profile {self.odometry!r}; profiles: {', '.join(ODOMETRY_PROFILES)}")
        if self.range_noise_std_m is not None and not self.range_noise_std_m >= 0:
            raise ValueError(f"range_noise_std_m must be >= 0, got {self.range_noise_std_m!r}")

    def sim_config(self):
        """The simulation preset with this spec's noise overrides."""
        cfg = sim_preset(self.preset)
        if self.odometry is not None:
            cfg = cfg.replace(odometry=ODOMETRY_PROFILES[self.odometry])
        if self.range_noise_std_m is not None:
            cfg = cfg.replace(scanner=dataclasses.replace(cfg.scanner, range_noise_std_m=self.range_noise_std_m))
        return cfg

    @classmethod
    def of_variant(cls, variant: str, **overrides) -> "RecordSpec":
        try:
            base = VARIANTS[variant]
        except KeyError:
            raise ValueError(f"unknown variant {variant!r}; variants: {', '.join(VARIANTS)}") from None
        return cls(variant=variant, **{**base, **overrides})


def world_hash(spec) -> str:
    """SHA-256 of a world description's content (not its file name)."""
    return hashlib.sha256(yaml.safe_dump(spec.to_dict(), sort_keys=True).encode()).hexdigest()


def make_world(spec: RecordSpec) -> World:
    """The thesis protocol's world for ``spec``: the ego scanner robot, a Care-O-bot and a
    Rob@Work in one room, with the spec's objects; only the ego localizes (its pose is
    what the data keep)."""
    from fleetsim.sim.world import World
    world_spec = worlds.load(spec.world)
    return World(world_spec, FLEET, spec.sim_config(), obstacles=spec.obstacles,
                 unmapped_objects=spec.unmapped_objects, parked_robots=spec.parked_robots,
                 room=spec.room or world_spec.rooms[0].name,
                 localization={f"{FLEET[0]}_0": spec.localization}, seed=spec.seed)


def record(spec: RecordSpec, out_dir: str | Path, progress: bool = True) -> dict:
    """Record ``spec`` into ``out_dir`` (must not exist or be empty); returns the manifest."""
    out = Path(out_dir)
    if out.exists() and any(out.iterdir()):
        raise FileExistsError(f"{out}: output directory is not empty")
    out.mkdir(parents=True, exist_ok=True)
    world = make_world(spec)
    ego = world.robots[0]
    scanners = [0] if spec.scanner == "static-270" else list(range(len(ego.scanners)))
    n = int(round(spec.minutes * 60 * world.config.scan_hz))
    buf: dict[str, list] = {}
    shards = []
    t0 = time.perf_counter()
    obs = world.observations
    for step in tqdm(range(n + 1), desc=f"record {spec.variant or spec.world}", unit="sample", disable=not progress):
        if step > 0:
            # The static-270 ego stands still (thesis §4.2.1): a zero command, not the autopilot.
            obs = world.step({ego.name: (0.0, 0.0, 0.0)} if spec.scanner == "static-270" else None)
        _append(buf, world, obs[ego.name], scanners, spec.scanner == "fused")
        if len(buf["t"]) == spec.shard_size or step == n:
            shards.append(_write_shard(out, len(shards), buf))
            buf = {}
    elapsed = time.perf_counter() - t0
    manifest = {
        "format": FORMAT, "fleetsim_version": __version__, "created": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "spec": dataclasses.asdict(spec), "world": {"name": world.spec.name, "source": world.spec.source,
                                                    "sha256": world_hash(world.spec), "room": world.rooms[0].name},
        "seed": spec.seed, "samples": n + 1, "scan_hz": world.config.scan_hz,
        "sim_config": {"preset": spec.preset, "physics_hz": world.config.physics_hz,
                       "realism": world.config.realism is not None,
                       "range_noise_std_m": world.config.scanner.range_noise_std_m},
        "ego": ego.name, "robots": world.robot_names,
        "scanners": [scanner_meta(ego.scanners[i]) for i in scanners],
        "objects": [{"id": o.id, "name": o.name, "kind": int(o.kind), "category": o.category,
                     "robot_type": o.robot_type} for o in world.objects],
        "movers": [m.id for m in world.movers],
        "shards": shards, "record_seconds": elapsed, "samples_per_s": (n + 1) / elapsed,
    }
    grid = world.map_grid
    np.savez_compressed(out / MAP_FILE, data=grid.data, origin=np.array(grid.origin), resolution=grid.resolution)
    manifest["map"] = {"file": MAP_FILE, "sha256": hashlib.sha256((out / MAP_FILE).read_bytes()).hexdigest(),
                       "note": "occupancy grid of the mapped static geometry (no unmapped objects, no "
                               "parked robots): the robot's SLAM map; 0 free, 100 occupied, -1 unknown"}
    (out / "manifest.json").write_text(json.dumps(manifest, indent=1))
    return manifest


def _append(buf, world: World, obs, scanners, fused: bool) -> None:
    add = lambda k, v: buf.setdefault(k, []).append(v)  # noqa: E731
    add("t", world.time)
    add("scans", np.stack([obs.scans[i].ranges for i in scanners]))
    add("hit_kind", np.stack([obs.truths[i].kind for i in scanners]))
    add("hit_object", np.stack([obs.truths[i].object for i in scanners]))
    if fused:
        add("fused", obs.fused.ranges)
        add("fused_kind", obs.fused_truth.kind)
        add("fused_object", obs.fused_truth.object)
    add("pose_true", world.robots[0].pose)
    add("pose_est", obs.estimate.pose)
    add("pose_cov", obs.estimate.covariance)
    add("odometry", obs.odometry.increment)
    add("mover_poses", np.array([m.pose for m in world.movers]))


def _write_shard(out: Path, index: int, buf: dict) -> dict:
    path = out / f"shard_{index:05d}.npz"
    np.savez_compressed(path, **{k: np.asarray(v) for k, v in buf.items()})
    return {"file": path.name, "samples": len(buf["t"]), "sha256": hashlib.sha256(path.read_bytes()).hexdigest()}
