"""Endless labelled data from procedurally generated rooms (thesis §7.3 asks for 10–20k
samples from several rooms).

:func:`stream` is one continuous stream keyed by ``(seed, stream_index)``: it draws a
theme and a generator seed, generates the room, runs the thesis protocol in it (ego
scanner robot, one Care-O-bot, one Rob@Work, obstacles, random goals) for
``steps_per_room`` steps, then moves on to a new room. It yields plain dicts of arrays
— the same keys as a recorded sample (:mod:`fleetsim.data.record`) plus ``episode_start``
(True on a room's first step, where recurrent state must reset) and the per-step object
table the labels need — so :mod:`fleetsim.detector.grids.datasets` consumes it without importing fleetsim.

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

from fleetsim.data.record import FLEET
from fleetsim.data.samples import ego_sample, object_table
from fleetsim.sim.episode import Episode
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
            world = Episode(spec, preset=preset, obstacles=obstacles, unmapped_objects=unmapped).build(
                fleet, world_seed, localization={f"{fleet[0]}_0": localization})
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
        objects["occupancy"] = world.map_grid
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
    """One step of the ego robot as a stream sample: :func:`fleetsim.data.samples.ego_sample`'s
    arrays (a recording's shard keys) with the room's name, ``episode_start``, the movers'
    ids and the room's constants ``objects``."""
    return {"world": world_name, "episode_start": episode_start, **ego_sample(world, obs), "movers": movers,
            **objects}


def ego_frames(world: World, n: int, objects: dict, movers: np.ndarray, actions=None):
    """The ego's (first robot's) observation and :func:`sample` for ``n`` scans of ``world``:
    the current one, then one per ``world.step(actions)``."""
    ego = world.robots[0].name
    obs = world.observations
    for k in range(n):
        if k:
            obs = world.step(actions)
        yield obs[ego], sample(world, obs[ego], episode_start=k == 0, objects=objects, movers=movers,
                               world_name=world.spec.name)
