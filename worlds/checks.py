"""The checks every generated world passes: connected free space, roomy free spots, spawns.

The free space is the world rasterised at ``CHECK_RESOLUTION_M`` (:func:`fleetsim.worlds.raster.rasterize`)
with obstacles inflated by ``INFLATE_M``, half the 0.6 m width of the Rob@Work footprint
(thesis §6.2). :func:`check_connected` asks that the free cells of all rooms form one
component; :func:`free_spots` lists lattice points in it with room for a robot in any
heading; :func:`pick_spawns` draws spawns from them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from fleetsim.worlds.layout import _r
from fleetsim.core.occupancy import FREE, OccupancyGrid, OCCUPIED
from fleetsim.worlds.raster import rasterize
from fleetsim.worlds.spec import Room, Spawn, WorldSpec

INFLATE_M = 0.35          # half the robot width: the connectivity check's obstacle growth
CHECK_RESOLUTION_M = 0.1
SPOT_CLEARANCE_M = 0.6    # a 1.0 x 0.6 m robot (half-diagonal 0.58 m) fits in any heading
SPOT_SPACING_M = 1.2      # spots further apart than one robot length


@dataclass(frozen=True)
class FreeSpace:
    """Cells a robot centre may occupy: free, and >= ``inflate_m`` from occupied cells.

    ``labels`` numbers their 4-connected components (0 = not passable); ``main`` is the
    component holding most room cells.
    """

    grid: OccupancyGrid
    labels: np.ndarray
    main: int
    room_labels: dict[str, tuple[int, ...]]

    def label_at(self, xy) -> np.ndarray:
        rc = self.grid.world_to_cell(xy)
        return self.labels[rc[:, 0], rc[:, 1]]


def room_mask(grid: OccupancyGrid, room: Room) -> np.ndarray:
    """Boolean ``grid.shape`` mask of the cells whose centres lie in ``room``."""
    rr, cc = np.indices(grid.shape)
    inside = room.contains(grid.cell_centers(rr.ravel(), cc.ravel()))
    return inside.reshape(grid.shape)


def free_space(world: WorldSpec, inflate_m: float = INFLATE_M,
               resolution: float = CHECK_RESOLUTION_M) -> FreeSpace:
    """Rasterise ``world`` and label the passable free space (see :class:`FreeSpace`)."""
    grid = rasterize(world, resolution, margin=0.5)
    r = inflate_m / resolution
    k = int(math.ceil(r))
    yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
    blocked = ndimage.binary_dilation(grid.data == OCCUPIED, structure=xx ** 2 + yy ** 2 <= r * r)
    labels, _ = ndimage.label((grid.data == FREE) & ~blocked)
    room_labels, counts = {}, {}
    for room in world.rooms:
        lab = labels[room_mask(grid, room)]
        lab = lab[lab > 0]
        room_labels[room.name] = tuple(int(v) for v in np.unique(lab))
        for v, c in zip(*np.unique(lab, return_counts=True)):
            counts[int(v)] = counts.get(int(v), 0) + int(c)
    main = max(counts, key=lambda v: (counts[v], -v)) if counts else 0
    return FreeSpace(grid, labels, main, room_labels)


def check_connected(world: WorldSpec, space: FreeSpace | None = None) -> str | None:
    """None when the free space of all rooms is one component, else what is wrong."""
    space = space or free_space(world)
    for name, labels in space.room_labels.items():
        if not labels:
            return f"room {name!r} has no free space a robot fits in"
        if labels != (space.main,):
            return f"room {name!r} has free space cut off from the rest ({len(labels)} components)"
    return None


def free_spots(world: WorldSpec, clearance_m: float = SPOT_CLEARANCE_M,
               spacing_m: float = SPOT_SPACING_M,
               space: FreeSpace | None = None) -> list[tuple[float, float, str]]:
    """Lattice points ``spacing_m`` apart inside rooms, in the main free component, with
    clearance >= ``clearance_m`` to static geometry: ``[(x, y, room_name), ...]``."""
    space = space or free_space(world)
    out = []
    for room in world.rooms:
        poly = room.polygon()
        (x0, y0), (x1, y1) = poly.min(axis=0), poly.max(axis=0)
        gx = np.arange(x0 + 0.5 * ((x1 - x0) % spacing_m), x1, spacing_m)
        gy = np.arange(y0 + 0.5 * ((y1 - y0) % spacing_m), y1, spacing_m)
        # Rounded before testing, so a spawn made from a spot is exactly the tested point.
        pts = np.round(np.stack(np.meshgrid(gx, gy), axis=-1).reshape(-1, 2), 3)
        pts = pts[room.contains(pts)]
        if len(pts) == 0:
            continue
        pts = pts[(space.label_at(pts) == space.main) & (world.clearance(pts) >= clearance_m)]
        out += [(_r(x), _r(y), room.name) for x, y in pts]
    return out


def pick_spawns(rng: np.random.Generator, spots, n: int, per_room: int = 0) -> tuple[Spawn, ...]:
    """``n`` spawns on distinct spots (at least ``per_room`` in every room that has that
    many spots), headings uniform in [-pi, pi)."""
    order = [int(i) for i in rng.permutation(len(spots))]
    chosen: list[int] = []
    for room in dict.fromkeys(s[2] for s in spots):
        chosen += [i for i in order if spots[i][2] == room][:per_room]
    chosen += [i for i in order if i not in chosen][:max(0, n - len(chosen))]
    return tuple(Spawn((spots[i][0], spots[i][1], _r(rng.uniform(-math.pi, math.pi), 4)), spots[i][2])
                 for i in sorted(chosen))

