"""Seeded procedural worlds: warehouses, machine rooms, offices, corridors, labs, storage.

``generate(seed, theme, size, n_robots)`` draws everything from
``numpy.random.default_rng`` and nothing else, so the same arguments give an identical
:class:`~fleetsim.worlds.spec.WorldSpec` (equal dataclasses) on every machine. Frame ``map``, metres,
radians: the outer wall's centre line is the rectangle ``(0, 0)-(width, height)``; the
usable floor starts half a wall thickness inside it.

Every world is checked before it is returned (the thesis is silent on both; ours):

* **connected** -- rasterised at 0.1 m (:func:`fleetsim.worlds.raster.rasterize`), obstacles inflated
  by 0.35 m (half the 0.6 m width of the Rob@Work footprint, thesis §6.2): the
  free cells of all room regions are one connected component
  (:func:`fleetsim.worlds.checks.check_connected`);
* **roomy** -- at least ``3 * n_robots`` lattice spots (1.2 m apart, inside rooms, in that
  component) with clearance >= 0.6 m, enough for a 1.0 m x 0.6 m robot in any heading;
  ``3 * n_robots`` of them become the world's spawns, so an episode can pick its starts.

=============  =============================================================  ==============
theme          layout                                                         rooms (theme)
=============  =============================================================  ==============
warehouse      rows of racks (0.08-0.1 m posts, pallets in the bays), aisles  1 (warehouse)
               >= 1.6 m, cross aisles, a staging zone of loose pallets
machine_room   columns on a grid, machines (boxes, convex and non-convex      1 (machine_room)
               polygons), cabinets against the walls, loose boxes
office         a hallway with office rooms on one or both sides, partition    n + 1 (office)
               walls, one door >= 1.2 m per room, desks, cabinets, a table
corridor       a plain ~2.5 m corridor along x, nothing in it, opening into   corridor +
               a small feature-rich machine room at the far end               machine_room
lab            benches, cabinets against the walls, many small objects        1 (lab)
storage        shelves against the walls and in rows, boxes, pallets          1 (storage)
=============  =============================================================  ==============

An attempt that fails is redrawn from ``default_rng([seed, attempt])``; after
``MAX_ATTEMPTS`` failures :class:`GenerationError` is raised.

The building blocks are public because the shipped worlds (:mod:`fleetsim.worlds.shipped`) reuse
them with fixed seeds: :mod:`fleetsim.worlds.layout` (:class:`~fleetsim.worlds.layout.Area`,
:class:`~fleetsim.worlds.layout.Layout`, walls, boxes, machines), :mod:`fleetsim.worlds.furnish` (random
placement and the ``furnish_*`` functions) and :mod:`fleetsim.worlds.checks` (free space,
connectivity, spots, spawns). This module holds the whole-floor ``plan_*`` functions, one
per theme, and :func:`generate`.
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.worlds.checks import SPOT_SPACING_M, check_connected, free_space, free_spots, pick_spawns
from fleetsim.worlds.furnish import FURNISH, furnish_machine_room, furnish_office_room
from fleetsim.worlds.layout import PARTITION_T_M, ROOM_INSET_M, WALL_T_M, Area, Layout, _r, outer_wall, wall_with_doors
from fleetsim.worlds.spec import Wall, WorldSpec

DOOR_MIN_M = 1.2
MAX_ATTEMPTS = 16
MIN_SIZE_M = {"warehouse": (10.0, 8.0), "machine_room": (6.0, 5.0), "office": (8.0, 6.0),
              "corridor": (12.0, 5.0), "lab": (6.0, 5.0), "storage": (6.0, 5.0)}


class GenerationError(UsageError):
    """No attempt produced a world that passed the connectivity and room checks (for the
    size, theme and fleet asked for: an input the user can change)."""


# ---------------------------------------------------------------------------------------
# Whole-floor plans: one per theme.
# ---------------------------------------------------------------------------------------
def split_lengths(rng: np.random.Generator, total: float, lo: float, hi: float) -> list[float]:
    """Cut ``total`` into pieces in ``[lo, hi]`` (the last one may reach ``lo + hi``)."""
    pieces = []
    while total - sum(pieces) > hi + lo:
        pieces.append(rng.uniform(lo, hi))
    return pieces + [total - sum(pieces)]


def _office_row(lay: Layout, rng: np.random.Generator, area: Area, wall_y: float, up: bool,
                first_index: int) -> int:
    """Rooms between the hallway wall at ``wall_y`` (centre line) and the outer wall,
    above (``up``) or below it; one door each. Returns the number of rooms made."""
    t = PARTITION_T_M
    ry0, ry1 = (wall_y + 0.5 * t, area.y1) if up else (area.y0, wall_y - 0.5 * t)
    xs = np.cumsum([area.x0] + split_lengths(rng, area.w, 3.0, 5.0))
    doors = []
    for k, (a, b) in enumerate(zip(xs[:-1], xs[1:])):
        if k > 0:
            lay.walls.append(Wall(((_r(a), _r(ry0)), (_r(a), _r(ry1))), t, name="partition"))
        room = Area(a + (0.5 * t if k > 0 else 0.0), ry0, b - (0.5 * t if k + 1 < len(xs) - 1 else 0.0), ry1)
        dw = rng.uniform(DOOR_MIN_M, 1.5)
        dc = rng.uniform(room.x0 + 0.4 + 0.5 * dw, room.x1 - 0.4 - 0.5 * dw)
        doors.append((dc - area.x0, dw))
        zone_y = (ry0, ry0 + 1.5) if up else (ry1 - 1.5, ry1)
        lay.keep_clear.append(Area(dc - 0.5 * dw - 0.3, zone_y[0], dc + 0.5 * dw + 0.3, zone_y[1]))
        furnish_office_room(lay, rng, room)
        lay.add_room(f"office_{first_index + k}", "office", room)
    lay.walls += wall_with_doors((area.x0, wall_y), (area.x1, wall_y), doors, t, "hallway")
    return len(xs) - 1


def plan_office(lay: Layout, rng: np.random.Generator, area: Area) -> None:
    """A hallway along x with office rooms on one side (floors < 9 m deep) or both,
    partition walls between them and a door >= 1.2 m wide from every room."""
    t, cw = PARTITION_T_M, rng.uniform(1.8, 2.4)
    if area.h >= 9.0:
        hy0 = area.y0 + 0.5 * (area.h - cw) + rng.uniform(-0.5, 0.5)
    else:
        hy0 = area.y0
    hall = Area(area.x0, hy0, area.x1, hy0 + cw)
    n = _office_row(lay, rng, area, hall.y1 + 0.5 * t, True, 1)
    if area.h >= 9.0:
        _office_row(lay, rng, area, hall.y0 - 0.5 * t, False, n + 1)
    lay.add_room("hallway", "office", hall)


def plan_corridor(lay: Layout, rng: np.random.Generator, area: Area) -> None:
    """A feature-poor corridor about 2.5 m wide along x (plain walls, nothing in it)
    opening into a small feature-rich machine room at the far end -- the situation of
    thesis Fig. 1.1, where a robot in the corridor drifts."""
    t = WALL_T_M
    width, height = area.x1 + 0.5 * t, area.y1 + 0.5 * t   # area = floor inside the outer wall
    cw = rng.uniform(2.3, 2.7)
    room_len = min(max(0.3 * width, 5.0), 8.0)
    xr = width - room_len                      # centre line of the end room's left wall
    yc = 0.5 * height + rng.uniform(-0.2, 0.2) * max(0.0, height - cw - 2.0)
    c0, c1 = yc - 0.5 * cw - 0.5 * t, yc + 0.5 * cw + 0.5 * t  # corridor wall centre lines
    outline = ((0.0, c0), (xr, c0), (xr, 0.0), (width, 0.0), (width, height), (xr, height),
               (xr, c1), (0.0, c1))
    lay.walls[:] = [Wall(tuple((_r(x), _r(y)) for x, y in outline), t, closed=True, name="outer")]
    corridor = Area(0.5 * t, c0 + 0.5 * t, xr - 0.5 * t, c1 - 0.5 * t)
    room = Area(xr + 0.5 * t, 0.5 * t, width - 0.5 * t, height - 0.5 * t)
    lay.keep_clear.append(Area(room.x0, corridor.y0 - 0.5, room.x0 + 2.0, corridor.y1 + 0.5))
    furnish_machine_room(lay, rng, room, (2.4, 1.8), 8.0, 8.0)   # feature-rich on purpose
    lay.add_room("corridor", "corridor", corridor)
    lay.add_room("end_room", "machine_room", room)


def _single_room(theme: str):
    def plan(lay: Layout, rng: np.random.Generator, area: Area) -> None:
        FURNISH[theme](lay, rng, area)
        lay.add_room(theme, theme, area)
    plan.__doc__ = f"One {theme} room filling the floor (:func:`fleetsim.worlds.furnish.furnish_{theme}`)."
    return plan


PLANS = {"warehouse": _single_room("warehouse"), "machine_room": _single_room("machine_room"),
         "office": plan_office, "corridor": plan_corridor, "lab": _single_room("lab"),
         "storage": _single_room("storage")}
THEMES = tuple(PLANS)


# ---------------------------------------------------------------------------------------
# The public entry point.
# ---------------------------------------------------------------------------------------
def _check_args(seed, theme, size, n_robots) -> tuple[int, float, float, int]:
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise UsageError(f"seed must be a non-negative integer, got {seed!r}")
    if theme not in PLANS:
        raise UnknownName(f"theme must be one of {', '.join(PLANS)}; got {theme!r}")
    try:
        width, height = (float(v) for v in size)
    except (TypeError, ValueError):
        raise UsageError(f"size must be (width, height) in metres, got {size!r}") from None
    if not (math.isfinite(width) and math.isfinite(height) and width > 0 and height > 0):
        raise UsageError(f"size must be two positive finite numbers (m), got {size!r}")
    mw, mh = MIN_SIZE_M[theme]
    if width < mw or height < mh:
        raise UsageError(f"size {size!r} is too small for theme {theme!r}: needs at least "
                         f"{mw:g} x {mh:g} m")
    if isinstance(n_robots, bool) or not isinstance(n_robots, (int, np.integer)) or n_robots < 0:
        raise UsageError(f"n_robots must be an integer >= 0, got {n_robots!r}")
    # Fail fast when even an empty floor has too few lattice spots: retrying cannot help.
    most = (int((width - 2 * ROOM_INSET_M) // SPOT_SPACING_M + 1)
            * int((height - 2 * ROOM_INSET_M) // SPOT_SPACING_M + 1))
    if 3 * n_robots > most:
        raise UsageError(f"n_robots={n_robots} needs {3 * n_robots} free spots; a {width:g} x {height:g} m "
                         f"floor has at most {most}")
    return int(seed), width, height, int(n_robots)


def _attempt(rng: np.random.Generator, theme: str, width: float, height: float, n_robots: int,
             name: str, description: str) -> tuple[WorldSpec | None, str]:
    lay = Layout(walls=[outer_wall(width, height)])
    half = 0.5 * WALL_T_M
    PLANS[theme](lay, rng, Area(half, half, width - half, height - half))
    world = lay.world(name, description)
    space = free_space(world)
    problem = check_connected(world, space)
    if problem:
        return None, problem
    spots = free_spots(world, space=space)
    if len(spots) < 3 * n_robots:
        return None, f"only {len(spots)} free spots for {n_robots} robots (needs {3 * n_robots})"
    return replace(world, spawns=pick_spawns(rng, spots, 3 * n_robots)), ""


def generate(seed: int, theme: str, size: tuple[float, float] = (20.0, 15.0),
             n_robots: int = 4) -> WorldSpec:
    """A procedurally generated, connected world.

    Parameters
    ----------
    seed : int >= 0
        All randomness comes from ``numpy.random.default_rng([seed, attempt])``.
    theme : str
        One of :data:`THEMES`: ``warehouse``, ``machine_room``, ``office``, ``corridor``,
        ``lab``, ``storage``.
    size : (float, float)
        Outer wall extent (width along x, height along y) in metres, at least
        :data:`MIN_SIZE_M` for the theme.
    n_robots : int >= 0
        Robots the world must hold: it gets ``3 * n_robots`` spawns on spots with clearance
        >= 0.6 m.

    Returns
    -------
    WorldSpec
        Named ``gen_{theme}_{seed}``, in the ``map`` frame with the outer wall's centre line
        on ``(0, 0)-size``; identical for identical arguments.

    Raises
    ------
    ValueError
        For a bad argument (the message names it).
    GenerationError
        When none of ``MAX_ATTEMPTS`` attempts passes the checks (module docstring).
    """
    seed, width, height, n_robots = _check_args(seed, theme, size, n_robots)
    problems = []
    for attempt in range(MAX_ATTEMPTS):
        rng = np.random.default_rng([seed, attempt])
        description = (f"Generated {theme} world: seed {seed}, attempt {attempt}, "
                       f"{width:g} x {height:g} m, room for {n_robots} robots.")
        world, problem = _attempt(rng, theme, width, height, n_robots, f"gen_{theme}_{seed}", description)
        if world is not None:
            return world
        problems.append(f"attempt {attempt}: {problem}")
    raise GenerationError(f"generate(seed={seed}, theme={theme!r}, size={size!r}, n_robots={n_robots}) "
                          f"found no valid world in {MAX_ATTEMPTS} attempts: " + "; ".join(problems[-3:]))
