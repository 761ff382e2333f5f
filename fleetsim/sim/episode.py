"""The recipe of one simulated episode: which world, what else is in it, under which conditions.

Recording (:class:`fleetsim.data.record.RecordSpec`), evaluation
(:class:`fleetsim.data.evaluate.EvalSpec`) and the cooperative scenarios
(:class:`fleetsim.coop.scenarios.Scenario`) each hold one :class:`Episode`. It is the one place
where a preset and its noise overrides become a :class:`~fleetsim.sim.config.SimConfig`
(:meth:`Episode.sim_config`) and where a :class:`~fleetsim.sim.world.World` is built from them
(:meth:`Episode.build`); who drives (the fleet), how the robots localize and for how long stay
with the spec that owns the episode.
"""
from __future__ import annotations

import dataclasses
import math
import numbers
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim import worlds
from fleetsim.sim.config import PRESETS, SimConfig, preset
from fleetsim.sim.odometry import ODOMETRY_PROFILES
from fleetsim.worlds import WorldSpec

if TYPE_CHECKING:
    from fleetsim.sim.world import World


@dataclass(frozen=True)
class Episode:
    """Where an episode runs and under which conditions.

    world : a shipped world's name, a world file's path or a :class:`~fleetsim.worlds.WorldSpec`.
    room : the room the movers are placed in (None: any room of the world; the recording and
        evaluation protocols read None as the world's first room).
    preset : the :data:`~fleetsim.sim.config.PRESETS` name.
    odometry : an :data:`~fleetsim.sim.odometry.ODOMETRY_PROFILES` name replacing the preset's
        odometry noise (the EKFs assume the true noise); None keeps the preset's.
    range_noise_std_m : the scanners' Gaussian range noise replacing the preset's (the EKF's
        feature extractor follows it, :meth:`SimConfig.feature_config`); None keeps the preset's.
    obstacles, unmapped_objects, parked_robots : what else is in the room (:class:`World`).
    """

    world: str | WorldSpec = "machine_room"
    room: str | None = None
    preset: str = "default"
    odometry: str | None = None
    range_noise_std_m: float | None = None
    obstacles: tuple[str, ...] = ()
    unmapped_objects: int = 0
    parked_robots: int = 0

    def __post_init__(self):
        object.__setattr__(self, "obstacles", tuple(self.obstacles))
        if self.preset not in PRESETS:
            raise UnknownName(f"unknown preset {self.preset!r}; presets: {', '.join(PRESETS)}")
        if self.odometry is not None and self.odometry not in ODOMETRY_PROFILES:
            raise UnknownName(f"unknown odometry profile {self.odometry!r}; profiles: {', '.join(ODOMETRY_PROFILES)}")
        if self.range_noise_std_m is not None and not (math.isfinite(self.range_noise_std_m)
                                                       and self.range_noise_std_m >= 0):
            raise UsageError(f"range_noise_std_m must be a finite number >= 0, got {self.range_noise_std_m!r}")
        for name in ("unmapped_objects", "parked_robots"):
            n = getattr(self, name)
            if not (isinstance(n, numbers.Integral) and not isinstance(n, bool) and n >= 0):
                raise UsageError(f"{name} must be an integer >= 0, got {n!r}")

    @property
    def world_name(self) -> str:
        """The world's name: a description's own, a world file's stem, a shipped world's name."""
        if isinstance(self.world, WorldSpec):
            return self.world.name
        path = Path(self.world)
        return path.stem if path.suffix in (".yaml", ".yml") else str(self.world)

    def to_dict(self) -> dict:
        """The fields as JSON-ready values (the world by name)."""
        return {**{f.name: getattr(self, f.name) for f in dataclasses.fields(self)}, "world": self.world_name,
                "obstacles": list(self.obstacles)}

    def world_spec(self) -> WorldSpec:
        return self.world if isinstance(self.world, WorldSpec) else worlds.load(self.world)

    def sim_config(self) -> SimConfig:
        """The preset with this episode's noise overrides."""
        cfg = preset(self.preset)
        if self.odometry is not None:
            cfg = cfg.replace(odometry=ODOMETRY_PROFILES[self.odometry])
        if self.range_noise_std_m is not None:
            cfg = cfg.replace(scanner=dataclasses.replace(cfg.scanner, range_noise_std_m=self.range_noise_std_m))
        return cfg

    def build(self, fleet: Sequence[str], seed: int, *, localization: str | Mapping[str, str] | None = None,
              autopilot: bool = True, config: SimConfig | None = None) -> World:
        """The episode's world with ``fleet`` (robot types) on ``localization`` (World's
        short form of the pose source); ``config`` replaces :meth:`sim_config` where a caller
        has adjusted it (the scan rate a detector was trained at)."""
        from fleetsim.sim.world import World
        return World(self.world_spec(), fleet, config or self.sim_config(), obstacles=self.obstacles,
                     unmapped_objects=self.unmapped_objects, parked_robots=self.parked_robots, room=self.room,
                     autopilot=autopilot, localization=localization, seed=seed)
