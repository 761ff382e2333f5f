"""Endless labelled data from procedurally generated rooms (thesis §7.3 asks for 10–20k
samples from several rooms).

:func:`stream` is one continuous stream keyed by ``(seed, stream_index)``: it draws a
theme and a generator seed, generates the room, runs the thesis protocol in it (ego
scanner robot, one Care-O-bot, one Rob@Work, obstacles, random goals) for
``steps_per_room`` steps, then moves on to a new room. It yields plain dicts of arrays
— the same keys as a recorded sample (:mod:`fleetsim.data.record`) plus ``episode_start``
(True on a room's first step, where recurrent state must reset) and the per-step object
table the labels need — so :mod:`fleetsim.detector.data` consumes it without importing fleetsim.

A drawn room that cannot be built — the generator finds no valid layout
(:class:`fleetsim.worlds.generator.GenerationError`) or the room has no spot for a robot or an
unmapped object (:class:`fleetsim.sim.world.PlacementError`) — is skipped: the stream moves on
to the next draw, logs a warning on the ``fleetsim.data.stream`` logger (theme, size, seeds and
the reason) and counts it in every later sample's ``rooms_skipped``. The draws of a skipped
room are consumed as if it had run, so the same ``(seed, stream_index)`` gives the same
stream, skipped rooms included. ``max_skips_in_a_row`` consecutive skips raise
``RuntimeError`` (the parameters, not bad luck, are at fault).
"""
from __future__ import annotations

import logging
from collections.abc import Iterator

import numpy as np

from fleetsim.worlds.generator import GenerationError, generate

from fleetsim.sim.config import preset as sim_preset
from fleetsim.data.record import FLEET
from fleetsim.sim.world import PlacementError, World

TRAINING_THEMES = ("machine_room", "office", "lab", "storage")   # no warehouse: it is the unseen room (§6.3)
ROOM_SIZES = ((16.0, 12.0), (20.0, 15.0), (24.0, 16.0))
OBSTACLE_SETS = ((), ("person",), ("person", "cart"))
POINTS_FLEET = FLEET + ("agv",)   # a moving AGV besides the ego: CLS-POINTS learns the AGV class too
MAX_SKIPS_IN_A_ROW = 100

log = logging.getLogger(__name__)


def stream(seed: int, stream_index: int, themes=TRAINING_THEMES, steps_per_room: int = 600,
           preset: str = "thesis", localization: str = "ekf", standing_ego: bool = False,
           fleet: tuple[str, ...] = FLEET, max_skips_in_a_row: int = MAX_SKIPS_IN_A_ROW) -> Iterator[dict]:
    """An endless stream of samples; the same ``(seed, stream_index)`` gives the same data,
    whatever process runs it. ``standing_ego``: the ego stands still (the static-scanner data
    of DYN-STACK, thesis §4.2.1). Each sample names its room (``world``, the generator seed is
    part of the name), the simulation seed (``world_seed``) and ``rooms_skipped`` (rooms of
    this stream so far that could not be built, module docstring), so a model can record
    what it was trained on. ``fleet``: the robot types, the ego first (default the thesis
    protocol's :data:`fleetsim.data.record.FLEET`; CLS-POINTS adds a moving AGV, :data:`POINTS_FLEET`)."""
    if not themes:
        raise ValueError("themes: need at least one theme")
    if steps_per_room < 1:
        raise ValueError(f"steps_per_room must be >= 1, got {steps_per_room!r}")
    if max_skips_in_a_row < 0:
        raise ValueError(f"max_skips_in_a_row must be >= 0, got {max_skips_in_a_row!r}")
    rng = np.random.default_rng([seed, stream_index])
    skipped = in_a_row = 0
    while True:
        theme = themes[rng.integers(len(themes))]
        size = ROOM_SIZES[rng.integers(len(ROOM_SIZES))]
        room_seed = int(rng.integers(2**31 - 1))
        obstacles = OBSTACLE_SETS[rng.integers(len(OBSTACLE_SETS))]
        world_seed = int(rng.integers(2**31 - 1))
        unmapped = int(rng.integers(0, 3))
        try:
            spec = generate(room_seed, theme, size, n_robots=len(fleet) + len(obstacles))
            world = World(spec, fleet, sim_preset(preset), obstacles=obstacles, unmapped_objects=unmapped,
                          localization={f"{fleet[0]}_0": localization}, seed=world_seed)
        except (GenerationError, PlacementError) as e:
            skipped += 1
            in_a_row += 1
            log.warning("stream (%d, %d): skipped room %d (theme %s, %g x %g m, room seed %d, world seed %d, "
                        "%d unmapped, obstacles %s): %s", seed, stream_index, skipped, theme, *size, room_seed,
                        world_seed, unmapped, list(obstacles), e)
            if in_a_row > max_skips_in_a_row:
                raise RuntimeError(f"stream ({seed}, {stream_index}): {in_a_row} generated rooms in a row could "
                                   f"not be built (themes {list(themes)}); last: {e}") from e
            continue
        in_a_row = 0
        objects = object_table(world)
        grid = world.map_grid
        objects["occupancy"] = (grid.data, grid.origin, grid.resolution)
        objects["ego"] = world.robots[0].id
        objects["world_seed"] = world_seed
        objects["rooms_skipped"] = skipped
        movers = np.array([m.id for m in world.movers])
        ego = world.robots[0].name
        for k in range(steps_per_room):
            obs = world.observations if k == 0 else world.step({ego: (0.0, 0.0, 0.0)} if standing_ego else None)
            yield sample(world, obs[ego], episode_start=k == 0,
                         objects=objects, movers=movers, world_name=spec.name)


def sample(world: World, obs, episode_start: bool, objects: dict, movers: np.ndarray, world_name: str) -> dict:
    """One step of the ego robot as plain arrays (keys as in a recording's shards)."""
    return {
        "world": world_name, "episode_start": episode_start, "t": world.time,
        "scans": np.stack([s.ranges for s in obs.scans]), "hit_kind": np.stack([t.kind for t in obs.truths]),
        "hit_object": np.stack([t.object for t in obs.truths]),
        "fused": obs.fused.ranges, "fused_kind": obs.fused_truth.kind, "fused_object": obs.fused_truth.object,
        "pose_true": world.robots[0].pose, "pose_est": obs.estimate.pose, "pose_cov": obs.estimate.covariance,
        "odometry": obs.odometry.increment, "mover_poses": np.array([m.pose for m in world.movers]),
        "movers": movers, **objects,
    }


def object_table(world: World) -> dict[str, np.ndarray]:
    """The per-object constants the labels need: ``object_kind`` and ``object_robot_type``."""
    return {"object_kind": np.array([o.kind for o in world.objects], np.int8),
            "object_robot_type": np.array([o.robot_type for o in world.objects])}
