"""Builds the shipped world files ``worlds/data/*.yaml`` from hand-chosen layouts.

Run ``python -m fleetsim.worlds.shipped`` after changing a layout; ``tests/test_worlds.py`` fails
while the files differ from what this module builds. Everything is deterministic: the
loose boxes and the rack fill come from the generator's building blocks with fixed seeds
(``numpy.random.default_rng(seed)``).

* ``machine_room`` (18 x 14 m) -- the thesis' machine room (MR, §6.3): machines of many
  shapes, columns, cabinets, boxes; about 150 edges, the scene sim-speed
  times.
* ``warehouse`` (40 x 30 m) -- the unseen evaluation room (WH, §6.3) at full size: racks
  built of ~0.09 m posts with pallets, ~3,000 segments.
* ``lab`` (12 x 10 m) -- benches, cabinets and many small rectangular objects.
* ``training_hall`` (46 x 30 m) -- one building with five themed rooms joined by 1.6 m
  doors, after thesis Fig. 6.2: machine room (upper left, the same layout as
  ``machine_room``), lab, office, warehouse (the unseen evaluation room) and storage.
* ``fulfilment_hall`` (100 x 60 m) -- a hall at the size of a real fulfilment site, for
  fleets of hundreds of robots: rack rows in 3 m aisles, building columns, a dock with
  levellers, conveyors and staging pallets, a row of charging bays.

Frame ``map``; the outer wall's centre line runs along ``(0, 0)-(width, height)``.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from fleetsim.worlds import DATA_DIR
from fleetsim.worlds.checks import check_connected, free_space, free_spots, pick_spawns
from fleetsim.worlds.furnish import (RackStyle, furnish_lab, furnish_office_room, furnish_storage, furnish_warehouse,
                      scatter, small_box)
from fleetsim.worlds.layout import WALL_T_M, Area, Layout, box, machine, outer_wall, wall_with_doors
from fleetsim.worlds.spec import Circle, WorldSpec

DOOR_M = 1.6              # clear door width in the training hall (>= 1.4 m asked for)
SPAWN_CLEARANCE_M = 0.7   # twice the loader's minimum, so spawns survive small edits
N_SPAWNS = 8
HALF = 0.5 * WALL_T_M

# Machine room, local frame (outer wall centre line (0, 0)-(18, 14)):
# (style, centre, w, h, quarter turns, a, b, kind, name) -- see layout.machine().
MR_MACHINES = (
    ("L", (2.8, 2.3), 3.2, 2.2, 0, 0.45, 0.4, "machine", "lathe_1"),
    ("box", (9.0, 1.6), 4.4, 0.7, 0, 0, 0, "conveyor", "conveyor_1"),
    ("U", (15.0, 2.6), 2.8, 2.2, 1, 0.4, 0.5, "machine", "press_1"),
    ("hex", (3.0, 7.0), 2.6, 1.6, 0, 0.35, 0, "machine", "mill_1"),
    ("T", (9.0, 7.0), 3.0, 2.0, 2, 0.45, 0.4, "machine", "assembly_1"),
    ("box", (15.2, 7.0), 2.4, 1.6, 0, 0, 0, "machine", "cnc_1"),
    ("chamfer", (3.0, 11.6), 2.8, 1.8, 0, 0.3, 0, "machine", "welder_1"),
    ("L", (9.0, 11.6), 3.0, 2.0, 2, 0.5, 0.45, "machine", "lathe_2"),
    ("box", (15.0, 11.8), 2.2, 1.6, 0, 0, 0, "machine", "oven_1"),
)
MR_COLUMNS = ((6.0, 4.7), (12.0, 4.7), (6.0, 9.3), (12.0, 9.3))
MR_BARRELS = ((12.8, 2.2), (5.2, 12.9))
# (centre, size, kind): cabinets against the walls and one bench; all stand 0.03 m off.
MR_FURNITURE = (
    ((0.38, 4.8), (0.5, 1.2), "cabinet"), ((0.38, 9.4), (0.5, 1.0), "cabinet"),
    ((17.62, 9.4), (0.5, 1.2), "cabinet"), ((6.0, 13.62), (1.2, 0.5), "cabinet"),
    ((12.0, 13.62), (1.6, 0.5), "cabinet"), ((15.5, 0.38), (1.0, 0.5), "cabinet"),
    ((12.6, 7.0), (0.7, 1.6), "table"),
)


def _shift(p, origin) -> tuple[float, float]:
    return (round(p[0] + origin[0], 3), round(p[1] + origin[1], 3))


def _fixed(lay: Layout, shape, area: Area) -> None:
    # A hand-placed item must land: overlapping another one or a door approach is a typo.
    if not lay.place(shape, area, 0.0):
        raise ValueError(f"hand-placed {shape!r} overlaps other geometry or a door approach")


def machine_room_layout(lay: Layout, origin=(0.0, 0.0), seed: int = 11) -> Area:
    """Add the 18 x 14 m machine room with its wall centre lines' lower-left corner at
    ``origin`` (walls not included); returns its free floor. Loose boxes are scattered
    with ``default_rng(seed)`` around the hand-placed machines, clear of ``lay.keep_clear``."""
    area = Area(origin[0] + HALF, origin[1] + HALF, origin[0] + 18 - HALF, origin[1] + 14 - HALF)
    for style, c, w, h, k, a, b, kind, name in MR_MACHINES:
        _fixed(lay, machine(style, _shift(c, origin), w, h, k, a, b, kind, name=name), area)
    for c in MR_COLUMNS:
        _fixed(lay, Circle(_shift(c, origin), 0.25, "column", 3.0), area)
    for c in MR_BARRELS:
        _fixed(lay, Circle(_shift(c, origin), 0.3, "box", 0.9, "barrel"), area)
    for c, size, kind in MR_FURNITURE:
        _fixed(lay, box(_shift(c, origin), size, kind, 1.9 if kind == "cabinet" else 0.9), area)
    rng = np.random.default_rng(seed)
    scatter(lay, rng, area, 11, lambda c: small_box(rng, c, "box", 0.4, 0.8), gap=1.0, tries=200)
    return area


def _spawned(lay: Layout, name: str, description: str, seed: int, per_room: int = 0,
             n: int = N_SPAWNS) -> WorldSpec:
    """The finished world with ``n`` spawns on free spots (clearance >= 0.7 m)."""
    world = lay.world(name, description)
    space = free_space(world)
    problem = check_connected(world, space)
    if problem:
        raise RuntimeError(f"shipped world {name!r} is not connected: {problem}")
    spots = free_spots(world, SPAWN_CLEARANCE_M, space=space)
    spawns = pick_spawns(np.random.default_rng(seed), spots, n, per_room)
    return WorldSpec(name, world.rooms, world.walls, world.obstacles, spawns, description)


def machine_room() -> WorldSpec:
    """The 18 x 14 m machine room (thesis MR): ~140 polygon edges plus 6 circles."""
    lay = Layout(walls=[outer_wall(18.0, 14.0)])
    area = machine_room_layout(lay)
    lay.add_room("machine_room", "machine_room", area)
    return _spawned(lay, "machine_room",
                    "Machine room (thesis sec. 6.3, MR), 18 x 14 m: nine machines (boxes, convex and "
                    "non-convex polygons), four columns, cabinets and loose boxes.", 1)


WAREHOUSE_STYLE = RackStyle(bay_m=1.0, post_m=0.09, depth_m=1.2, aisle_m=2.0, cross_aisle_m=2.6,
                            block_m=16.0, staging_m=3.6, fill=0.45)


def warehouse() -> WorldSpec:
    """The 40 x 30 m warehouse (thesis WH): ~580 rack posts, ~190 pallets, ~3,100 segments."""
    lay = Layout(walls=[outer_wall(40.0, 30.0)])
    area = Area(HALF, HALF, 40 - HALF, 30 - HALF)
    furnish_warehouse(lay, np.random.default_rng(21), area, WAREHOUSE_STYLE)
    lay.add_room("warehouse", "warehouse", area)
    return _spawned(lay, "warehouse",
                    "Warehouse (thesis sec. 6.3, WH: the unseen evaluation room), 40 x 30 m: rows of "
                    "racks built from 0.09 m posts holding pallets, 2 m aisles, cross aisles, "
                    "a staging zone with loose pallets along the bottom wall.", 2)


# Lab, local frame (outer wall centre line (0, 0)-(12, 10)): (centre, size, kind).
LAB_FURNITURE = (
    ((3.0, 3.4), (2.4, 0.8), "table"), ((6.8, 3.4), (2.4, 0.8), "table"),
    ((3.0, 6.4), (2.4, 0.8), "table"), ((6.8, 6.4), (2.4, 0.8), "table"),
    ((11.52, 7.6), (0.7, 1.6), "cabinet"),            # fume hood
    ((1.6, 9.62), (3.0, 0.5), "cabinet"), ((7.0, 9.62), (2.0, 0.5), "cabinet"),
    ((0.38, 5.0), (0.5, 2.0), "shelf"), ((9.2, 0.53), (2.0, 0.8), "table"),
    ((4.6, 0.38), (1.0, 0.5), "cabinet"), ((10.0, 4.2), (0.7, 0.7), "machine"),  # robot arm base
)


def lab() -> WorldSpec:
    """The 12 x 10 m lab: benches, cabinets, a robot arm base and small objects."""
    lay = Layout(walls=[outer_wall(12.0, 10.0)])
    area = Area(HALF, HALF, 12 - HALF, 10 - HALF)
    for c, size, kind in LAB_FURNITURE:
        _fixed(lay, box(c, size, kind, {"table": 0.9, "machine": 1.2}.get(kind, 1.9)), area)
    rng = np.random.default_rng(31)
    scatter(lay, rng, area, 14, lambda c: small_box(rng, c, "box", 0.35, 0.8), gap=1.0, tries=200)
    lay.add_room("lab", "lab", area)
    return _spawned(lay, "lab",
                    "Lab, 12 x 10 m: two rows of benches, cabinets and shelves against the walls, "
                    "a robot arm base, carts, instruments and crates.", 3)


def _door(lay: Layout, center, vertical_wall: bool, depth: float = 1.5) -> None:
    """Keep both approaches of a door at ``center`` (map frame) clear of furniture."""
    x, y = center
    s, d = 0.5 * DOOR_M + 0.3, depth + HALF
    zone = Area(x - d, y - s, x + d, y + s) if vertical_wall else Area(x - s, y - d, x + s, y + d)
    lay.keep_clear.append(zone)


# Training hall: wall centre lines. The bottom row (y 0-16) holds warehouse | storage,
# the top row (y 16-30) machine room | lab | office; doors as (distance from the wall's
# start, width).
HALL_W, HALL_H = 46.0, 30.0
HALL_WALLS = (
    ((0.0, 16.0), (46.0, 16.0), ((5.6, DOOR_M), (24.0, DOOR_M), (40.0, DOOR_M))),
    ((18.0, 16.0), (18.0, 30.0), ((5.0, DOOR_M),)),
    ((32.0, 16.0), (32.0, 30.0), ((7.0, DOOR_M),)),
    ((28.0, 0.0), (28.0, 16.0), ((8.0, DOOR_M),)),
)
HALL_ROOMS = {  # name: (theme, wall centre-line rectangle, furnishing seed)
    "warehouse": ("warehouse", (0.0, 0.0, 28.0, 16.0), 41),
    "storage": ("storage", (28.0, 0.0, 46.0, 16.0), 42),
    "machine_room": ("machine_room", (0.0, 16.0, 18.0, 30.0), 43),
    "lab": ("lab", (18.0, 16.0, 32.0, 30.0), 44),
    "office": ("office", (32.0, 16.0, 46.0, 30.0), 45),
}
HALL_WAREHOUSE_STYLE = RackStyle(bay_m=1.2, post_m=0.09, depth_m=1.1, aisle_m=2.0, cross_aisle_m=2.6,
                                 block_m=12.0, staging_m=3.0, fill=0.6)
HALL_FURNISH = {"warehouse": lambda lay, rng, a: furnish_warehouse(lay, rng, a, HALL_WAREHOUSE_STYLE),
                "storage": furnish_storage, "lab": furnish_lab, "office": furnish_office_room}


def training_hall() -> WorldSpec:
    """The 46 x 30 m five-room building of thesis Fig. 6.2 (module docstring)."""
    lay = Layout(walls=[outer_wall(HALL_W, HALL_H)])
    for a, b, doors in HALL_WALLS:
        lay.walls += wall_with_doors(a, b, doors, WALL_T_M, "interior")
        u = np.subtract(b, a) / np.hypot(*np.subtract(b, a))
        for dist, _ in doors:
            _door(lay, tuple(np.add(a, dist * u)), vertical_wall=a[0] == b[0])
    for name, (theme, (x0, y0, x1, y1), seed) in HALL_ROOMS.items():
        area = Area(x0 + HALF, y0 + HALF, x1 - HALF, y1 - HALF)
        if name == "machine_room":
            machine_room_layout(lay, (x0, y0), seed)
        else:
            HALL_FURNISH[name](lay, np.random.default_rng(seed), area)
        lay.add_room(name, theme, area)
    return _spawned(lay, "training_hall",
                    "Training hall after thesis Fig. 6.2, 46 x 30 m: five themed rooms joined by "
                    f"{DOOR_M:g} m doors -- machine room (upper left, as machine_room), lab, office, "
                    "warehouse (the unseen evaluation room) and storage.", 4, per_room=2, n=10)


# Fulfilment hall: wall centre lines (0, 0)-(100, 60); the dock zone is the bottom
# FH_DOCK_M, the racks fill the rest.
FH_W, FH_H, FH_DOCK_M = 100.0, 60.0, 10.0
FH_RACKS = RackStyle(bay_m=2.7, post_m=0.1, depth_m=1.1, aisle_m=3.0, cross_aisle_m=3.4,
                     block_m=20.0, staging_m=0.0, fill=0.6)
FH_COLUMNS_X = tuple(range(10, 100, 20))      # building columns (m), in the dock and on the cross aisles
FH_COLUMNS_Y = (FH_DOCK_M, 35.0)
FH_LEVELLERS_X = tuple(range(36, 96, 6))       # dock levellers against the bottom wall
FH_CHARGERS_X = tuple(range(2, 26, 2))         # charging bays, bottom left
FH_SPAWNS = 24


def fulfilment_hall() -> WorldSpec:
    """The 100 x 60 m fulfilment hall (module docstring): ~1,400 obstacles, ~5,500 segments."""
    lay = Layout(walls=[outer_wall(FH_W, FH_H)])
    dock = Area(HALF, HALF, FH_W - HALF, FH_DOCK_M)
    racks = Area(HALF, FH_DOCK_M, FH_W - HALF, FH_H - HALF)
    hall = Area(HALF, HALF, FH_W - HALF, FH_H - HALF)
    for x in FH_COLUMNS_X:
        for y in FH_COLUMNS_Y:
            _fixed(lay, Circle((float(x), y), 0.3, "column", 6.0), hall)
    for x in FH_LEVELLERS_X:
        _fixed(lay, box((float(x), HALF + 0.03 + 0.6), (2.2, 1.2), "machine", 0.4, name="dock_leveller"), dock)
    for x in FH_CHARGERS_X:
        _fixed(lay, box((float(x), HALF + 0.03 + 0.15), (0.5, 0.3), "machine", 0.5, name="charger"), dock)
    for x in (30.0, 70.0):
        _fixed(lay, box((x, 5.0), (0.8, 5.0), "conveyor", 0.9, name="conveyor"), dock)
    lay.keep_clear.append(Area(HALF, HALF, 27.0, 3.0))            # the charging bays' approach
    rng = np.random.default_rng(51)
    staging = Area(32.0, 2.5, FH_W - HALF, FH_DOCK_M - 2.0)
    scatter(lay, rng, staging, 30, lambda c: small_box(rng, c, "pallet", 0.8, 1.2, 1.2, turn=False), gap=1.5)
    furnish_warehouse(lay, rng, racks, FH_RACKS)
    lay.add_room("racks", "warehouse", racks)
    lay.add_room("dock", "storage", dock)
    return _spawned(lay, "fulfilment_hall",
                    "Fulfilment hall, 100 x 60 m, for fleets of hundreds of robots: rows of racks "
                    "(0.1 m posts, 2.7 m bays, pallets) along 3 m aisles with cross aisles, building "
                    "columns, a dock along the bottom wall with levellers, two conveyors and staging "
                    "pallets, and twelve charging bays at its left end.", 5, per_room=4, n=FH_SPAWNS)


WORLDS = {"machine_room": machine_room, "warehouse": warehouse, "lab": lab,
          "training_hall": training_hall, "fulfilment_hall": fulfilment_hall}


def build_all(out_dir: str | Path = DATA_DIR) -> dict[str, Path]:
    """Write every shipped world to ``out_dir/<name>.yaml``; returns the paths by name."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    return {name: make().save(out_dir / f"{name}.yaml") for name, make in WORLDS.items()}


if __name__ == "__main__":
    for name, path in build_all().items():
        print(f"{path}: {path.stat().st_size / 1024:.0f} KB")
