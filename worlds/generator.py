"""Seeded procedural worlds: warehouses, machine rooms, offices, corridors, labs, storage.

``generate(seed, theme, size, n_robots)`` draws everything from
``numpy.random.default_rng`` and nothing else, so the same arguments give an identical
:class:`~worlds.spec.WorldSpec` (equal dataclasses) on every machine. Frame ``map``, metres,
radians: the outer wall's centre line is the rectangle ``(0, 0)-(width, height)``; the
usable floor starts half a wall thickness inside it.

Every world is checked before it is returned (the thesis is silent on both; ours):

* **connected** -- rasterised at 0.1 m (:func:`worlds.raster.rasterize`), obstacles inflated
  by 0.35 m (half the 0.6 m width of the Rob@Work footprint, DESIGN.md "Robots"): the
  free cells of all room regions are one connected component (:func:`check_connected`);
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

The building blocks (:class:`Area`, :class:`Layout`, the ``furnish_*`` and ``plan_*``
functions) are public because the shipped worlds (:mod:`worlds.shipped`) reuse them with
fixed seeds.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Callable, NamedTuple

import numpy as np
from scipy import ndimage

from .raster import FREE, OCCUPIED, OccupancyGrid, rasterize
from .spec import Box, Circle, Polygon, Room, Shape, Spawn, Wall, WorldSpec

WALL_T_M = 0.2            # outer wall thickness
PARTITION_T_M = 0.1       # interior partition walls
ROOM_INSET_M = 0.3        # goal regions stay this far inside the walls
INFLATE_M = 0.35          # half the robot width: the connectivity check's obstacle growth
CHECK_RESOLUTION_M = 0.1
SPOT_CLEARANCE_M = 0.6    # a 1.0 x 0.6 m robot (half-diagonal 0.58 m) fits in any heading
SPOT_SPACING_M = 1.2      # spots further apart than one robot length
FLUSH_M = 0.1             # an item this close to a wall counts as standing against it
WALL_GAP_M = 0.03         # how far items "against the wall" really stand off it
AISLE_MIN_M = 1.6
DOOR_MIN_M = 1.2
MAX_ATTEMPTS = 16
MIN_SIZE_M = {"warehouse": (10.0, 8.0), "machine_room": (6.0, 5.0), "office": (8.0, 6.0),
              "corridor": (12.0, 5.0), "lab": (6.0, 5.0), "storage": (6.0, 5.0)}


class GenerationError(RuntimeError):
    """No attempt produced a world that passed the connectivity and room checks."""


def _r(v: float, digits: int = 3) -> float:
    # Millimetre rounding keeps YAML round trips exact (the file format keeps 4 digits)
    # and turns numpy scalars into plain floats that yaml.safe_dump accepts.
    return round(float(v), digits)


# ---------------------------------------------------------------------------------------
# Rectangles and the mutable layout that the builders fill.
# ---------------------------------------------------------------------------------------
class Area(NamedTuple):
    """Axis-aligned rectangle ``[x0, x1] x [y0, y1]`` in metres (map frame)."""

    x0: float
    y0: float
    x1: float
    y1: float

    @property
    def w(self) -> float:
        return self.x1 - self.x0

    @property
    def h(self) -> float:
        return self.y1 - self.y0

    def inset(self, d: float) -> "Area":
        return Area(self.x0 + d, self.y0 + d, self.x1 - d, self.y1 - d)

    def contains(self, other: "Area") -> bool:
        eps = 1e-9
        return (other.x0 >= self.x0 - eps and other.y0 >= self.y0 - eps
                and other.x1 <= self.x1 + eps and other.y1 <= self.y1 + eps)

    def near(self, other: "Area", gap: float) -> bool:
        """True when ``other`` comes closer than ``gap`` along both axes (or overlaps)."""
        return (other.x0 < self.x1 + gap and self.x0 < other.x1 + gap
                and other.y0 < self.y1 + gap and self.y0 < other.y1 + gap)

    def corners(self) -> tuple[tuple[float, float], ...]:
        return ((_r(self.x0), _r(self.y0)), (_r(self.x1), _r(self.y0)),
                (_r(self.x1), _r(self.y1)), (_r(self.x0), _r(self.y1)))


def footprint(shape: Shape) -> Area:
    """Axis-aligned bounding box of an obstacle."""
    if isinstance(shape, Circle):
        (cx, cy), r = shape.center, shape.radius
        return Area(cx - r, cy - r, cx + r, cy + r)
    pts = shape.outlines()[0]
    return Area(*pts.min(axis=0), *pts.max(axis=0))


@dataclass
class Layout:
    """A world under construction: geometry, rooms, and what placement must avoid.

    ``taken`` holds the footprints that new items keep their gap to; ``keep_clear`` holds
    zones (door approaches, corridor mouths) that nothing may enter.
    """

    walls: list[Wall] = field(default_factory=list)
    obstacles: list[Shape] = field(default_factory=list)
    rooms: list[Room] = field(default_factory=list)
    taken: list[Area] = field(default_factory=list)
    keep_clear: list[Area] = field(default_factory=list)

    def fits(self, box: Area, area: Area, gap: float) -> bool:
        """Whether ``box`` may go into ``area`` keeping ``gap`` (m) to everything.

        Against each side of ``area`` an item either stands flush (<= FLUSH_M) or leaves at
        least ``gap``: a slot narrower than the robot between an item and a wall would be a
        dead pocket that the connectivity check rejects.
        """
        if not area.contains(box):
            return False
        for side in (box.x0 - area.x0, area.x1 - box.x1, box.y0 - area.y0, area.y1 - box.y1):
            if FLUSH_M < side < gap:
                return False
        return not (any(t.near(box, gap) for t in self.taken)
                    or any(k.near(box, 0.0) for k in self.keep_clear))

    def place(self, shapes: Shape | list[Shape], area: Area, gap: float) -> bool:
        """Add ``shapes`` (one item, or a group that touches itself) if their joint
        footprint fits (:meth:`fits`); returns whether they were added."""
        shapes = shapes if isinstance(shapes, list) else [shapes]
        boxes = [footprint(s) for s in shapes]
        box = Area(min(b.x0 for b in boxes), min(b.y0 for b in boxes),
                   max(b.x1 for b in boxes), max(b.y1 for b in boxes))
        if not self.fits(box, area, gap):
            return False
        self.add(shapes, box)
        return True

    def add(self, shapes: list[Shape], box: Area | None = None) -> None:
        self.obstacles.extend(shapes)
        if box is not None:
            self.taken.append(box)

    def add_room(self, name: str, theme: str, area: Area, inset: float = ROOM_INSET_M) -> None:
        self.rooms.append(Room(name, theme, area.inset(inset).corners()))

    def world(self, name: str, description: str, spawns=()) -> WorldSpec:
        return WorldSpec(name=name, rooms=tuple(self.rooms), walls=tuple(self.walls),
                         obstacles=tuple(self.obstacles), spawns=tuple(spawns),
                         description=description)


# ---------------------------------------------------------------------------------------
# Geometry assembly: walls, boxes, machine outlines.
# ---------------------------------------------------------------------------------------
def box(center, size, kind: str = "box", height_m: float = 1.0, yaw: float = 0.0,
        name: str = "") -> Box:
    """A :class:`Box` with lengths rounded to millimetres (yaw to 1e-4 rad)."""
    return Box((_r(center[0]), _r(center[1])), (_r(size[0]), _r(size[1])), _r(yaw, 4),
               kind, _r(height_m), name)


def outer_wall(width: float, height: float, thickness: float = WALL_T_M) -> Wall:
    """Closed wall whose centre line is the rectangle (0, 0)-(width, height)."""
    pts = ((0.0, 0.0), (_r(width), 0.0), (_r(width), _r(height)), (0.0, _r(height)))
    return Wall(pts, thickness, closed=True, name="outer")


def wall_with_doors(a, b, doors, thickness: float = PARTITION_T_M, name: str = "") -> list[Wall]:
    """A straight wall from ``a`` to ``b`` broken by doors.

    ``doors`` lists ``(distance_from_a, clear_width)`` in metres. Wall pieces are extended
    by half their thickness at each end (:func:`worlds.geometry.thick_polyline`), so the
    piece ends sit ``clear_width / 2 + thickness / 2`` from the door centre.
    """
    a, b = np.asarray(a, float), np.asarray(b, float)
    length = float(np.hypot(*(b - a)))
    u = (b - a) / length
    cuts = sorted((c - 0.5 * (w + thickness), c + 0.5 * (w + thickness)) for c, w in doors)
    walls, start = [], 0.0
    for lo, hi in cuts + [(length, length)]:
        if lo - start > 1e-6:
            p, q = a + start * u, a + lo * u
            walls.append(Wall(((_r(p[0]), _r(p[1])), (_r(q[0]), _r(q[1]))), thickness, name=name))
        start = max(start, hi)
    return walls


def _rot90(pts: np.ndarray, k: int) -> np.ndarray:
    # Exact quarter turns keep machines axis-aligned without trigonometric round-off.
    for _ in range(k % 4):
        pts = np.stack([-pts[:, 1], pts[:, 0]], axis=1)
    return pts


def machine_outline(style: str, w: float, h: float, a: float = 0.5, b: float = 0.5) -> np.ndarray:
    """Local outline ``(n, 2)`` of a machine of extent ``w x h`` centred at the origin.

    ``style``: ``chamfer`` (8 edges, corners cut by ``a * min(w, h) / 2``), ``hex`` (6,
    elongated hexagon, points ``a * w / 2`` deep), ``L`` (6, arm widths ``a * h`` and
    ``b * w``), ``U`` (8, a slot ``a`` m wide and ``b * h`` deep; the slot stays narrower than
    a robot so it never becomes a pocket), ``T`` (8, bar ``a * h`` thick, stem ``b * w`` wide).
    """
    x, y = 0.5 * w, 0.5 * h
    if style == "chamfer":
        c = a * min(x, y)
        pts = [(-x + c, -y), (x - c, -y), (x, -y + c), (x, y - c), (x - c, y), (-x + c, y),
               (-x, y - c), (-x, -y + c)]
    elif style == "hex":
        c = a * x
        pts = [(-x, 0), (-x + c, -y), (x - c, -y), (x, 0), (x - c, y), (-x + c, y)]
    elif style == "L":
        pts = [(-x, -y), (x, -y), (x, -y + a * h), (-x + b * w, -y + a * h), (-x + b * w, y), (-x, y)]
    elif style == "U":
        s, d = 0.5 * a, b * h
        pts = [(-x, -y), (x, -y), (x, y), (s, y), (s, y - d), (-s, y - d), (-s, y), (-x, y)]
    elif style == "T":
        t, s = a * h, 0.5 * b * w
        pts = [(-s, -y), (s, -y), (s, y - t), (x, y - t), (x, y), (-x, y), (-x, y - t), (-s, y - t)]
    else:
        raise ValueError(f"style must be chamfer, hex, L, U or T, got {style!r}")
    return np.array(pts, dtype=float)


def machine(style: str, center, w: float, h: float, quarter_turns: int = 0, a: float = 0.5,
            b: float = 0.5, kind: str = "machine", height_m: float = 1.5, name: str = "") -> Shape:
    """A machine at ``center``: a :class:`Box` for ``style='box'``, else a :class:`Polygon`
    from :func:`machine_outline` turned by ``quarter_turns * 90`` degrees."""
    if style == "box":
        size = (w, h) if quarter_turns % 2 == 0 else (h, w)
        return box(center, size, kind, height_m, name=name)
    pts = _rot90(machine_outline(style, w, h, a, b), quarter_turns) + np.asarray(center, float)
    return Polygon(tuple((_r(p[0]), _r(p[1])) for p in pts), kind, height_m, name)


def random_machine(rng: np.random.Generator, center, max_w: float = 3.2, max_h: float = 2.4) -> Shape:
    """A machine of random style (box, convex or non-convex polygon) and size."""
    style = ("box", "box", "chamfer", "hex", "L", "U", "T")[rng.integers(7)]
    w, h = rng.uniform(1.2, max_w), rng.uniform(1.0, max_h)
    if style == "U":
        a, b = rng.uniform(0.3, 0.5), rng.uniform(0.35, 0.6)   # slot width (m), depth ratio
    else:
        a, b = rng.uniform(0.3, 0.6), rng.uniform(0.3, 0.6)
    return machine(style, center, w, h, int(rng.integers(4)), a, b)


# ---------------------------------------------------------------------------------------
# Random placement.
# ---------------------------------------------------------------------------------------
def scatter(lay: Layout, rng: np.random.Generator, area: Area, n: int,
            make: Callable[[np.ndarray], Shape | list[Shape]], gap: float, tries: int = 40) -> int:
    """Place up to ``n`` items ``make(center)`` at uniform random centres in ``area``;
    ``tries * n`` draws at most. Returns how many were placed."""
    placed = 0
    for _ in range(tries * n):
        if placed >= n:
            break
        c = rng.uniform((area.x0, area.y0), (area.x1, area.y1))
        placed += lay.place(make(c), area, gap)
    return placed


def against_walls(lay: Layout, rng: np.random.Generator, area: Area, n: int, length_m, depth_m,
                  kind: str, height_m: float, gap: float, tries: int = 40) -> int:
    """Place up to ``n`` boxes with their back ``WALL_GAP_M`` off a side of ``area``
    (long side along the wall); lengths/depths drawn uniformly from the given ranges."""
    placed = 0
    for _ in range(tries * n):
        if placed >= n:
            break
        side, length, depth = int(rng.integers(4)), rng.uniform(*length_m), rng.uniform(*depth_m)
        along = (area.x0, area.x1) if side < 2 else (area.y0, area.y1)
        if along[1] - along[0] < length:
            continue
        t = rng.uniform(along[0] + 0.5 * length, along[1] - 0.5 * length)
        off = WALL_GAP_M + 0.5 * depth
        if side < 2:
            c, size = (t, area.y0 + off if side == 0 else area.y1 - off), (length, depth)
        else:
            c, size = (area.x0 + off if side == 2 else area.x1 - off, t), (depth, length)
        placed += lay.place(box(c, size, kind, height_m), area, gap)
    return placed


def _oriented(rng: np.random.Generator, long_m, short_m, p_along_x: float) -> tuple[float, float]:
    """A (size_x, size_y) with the long side along x with probability ``p_along_x``."""
    a, b = rng.uniform(*long_m), rng.uniform(*short_m)
    return (a, b) if rng.random() < p_along_x else (b, a)


def small_box(rng: np.random.Generator, center, kind: str = "box", lo: float = 0.35,
              hi: float = 0.9, height_m: float = 0.8, turn: bool = True) -> Box:
    yaw = rng.uniform(-math.pi, math.pi) if turn and rng.random() < 0.4 else 0.0
    return box(center, rng.uniform(lo, hi, size=2), kind, height_m, yaw)


# ---------------------------------------------------------------------------------------
# Furnishing one rectangular room (``area`` = its free floor, inside the walls).
# ---------------------------------------------------------------------------------------
def place_columns(lay: Layout, rng: np.random.Generator, area: Area, spacing_m=(5.0, 7.0),
                  radius_m=(0.15, 0.3)) -> None:
    """Building columns (circles) on a regular grid roughly ``spacing_m`` apart."""
    s, r = rng.uniform(*spacing_m), _r(rng.uniform(*radius_m))
    nx, ny = int(area.w // s), int(area.h // s)
    for i in range(nx):
        for j in range(ny):
            c = (_r(area.x0 + (i + 0.5) * area.w / nx), _r(area.y0 + (j + 0.5) * area.h / ny))
            lay.place(Circle(c, r, "column", 3.0), area, 1.2)


def furnish_machine_room(lay: Layout, rng: np.random.Generator, area: Area, machine_m=(3.2, 2.4),
                         m2_per_machine: float = 14.0, m2_per_box: float = 25.0) -> None:
    """Columns, machines (boxes, convex and non-convex polygons, at most ``machine_m``),
    cabinets against the walls and loose boxes; one machine per ``m2_per_machine`` and one
    box per ``m2_per_box`` square metres of floor, as far as they fit."""
    place_columns(lay, rng, area)
    m2 = area.w * area.h
    scatter(lay, rng, area, max(1, int(m2 / m2_per_machine)),
            lambda c: random_machine(rng, c, *machine_m), gap=1.4)
    against_walls(lay, rng, area, max(1, int(m2 / 60)), (0.6, 1.2), (0.4, 0.6), "cabinet", 1.9, 1.2)
    scatter(lay, rng, area, max(1, int(m2 / m2_per_box)), lambda c: small_box(rng, c), gap=1.2)


@dataclass(frozen=True)
class RackStyle:
    """Parameters of a warehouse floor (metres). ``fill`` is the chance that a rack slot
    holds a pallet; ``block_m`` the longest rack before a cross aisle."""

    bay_m: float = 1.35
    post_m: float = 0.09
    depth_m: float = 1.1
    aisle_m: float = 2.2
    cross_aisle_m: float = 2.6
    block_m: float = 16.0
    staging_m: float = 3.5
    fill: float = 0.6

    def __post_init__(self):
        if self.aisle_m < AISLE_MIN_M or self.cross_aisle_m < AISLE_MIN_M:
            raise ValueError(f"aisle_m and cross_aisle_m must be >= {AISLE_MIN_M} m (a robot must "
                             f"pass), got {self.aisle_m}, {self.cross_aisle_m}")
        if min(self.bay_m, self.post_m, self.depth_m, self.block_m) <= 0 or not 0 <= self.fill <= 1:
            raise ValueError(f"RackStyle needs positive lengths and 0 <= fill <= 1, got {self}")

    @staticmethod
    def draw(rng: np.random.Generator) -> "RackStyle":
        return RackStyle(bay_m=_r(rng.uniform(1.2, 1.5), 2), post_m=_r(rng.uniform(0.08, 0.1), 2),
                         depth_m=_r(rng.uniform(0.9, 1.2), 2), aisle_m=_r(rng.uniform(1.8, 2.6), 2),
                         cross_aisle_m=_r(rng.uniform(2.0, 3.0), 2), block_m=_r(rng.uniform(8, 16), 1),
                         staging_m=_r(rng.uniform(2.5, 4.0), 2), fill=_r(rng.uniform(0.4, 0.8), 2))


def _free_intervals(lay: Layout, x0: float, x1: float, y0: float, y1: float) -> list[tuple[float, float]]:
    """Parts of ``[x0, x1]`` that no keep-clear zone overlapping ``[y0, y1]`` covers."""
    out = [(x0, x1)]
    for k in lay.keep_clear:
        if k.y0 < y1 + 0.2 and y0 - 0.2 < k.y1:
            lo, hi = k.x0 - 0.2, k.x1 + 0.2
            out = [p for a, b in out for p in ((a, min(b, lo)), (max(a, hi), b)) if p[1] - p[0] > 1e-6]
    return out


def rack(lay: Layout, rng: np.random.Generator, x0: float, x1: float, y_top: float, slots: int,
         style: RackStyle) -> None:
    """One rack ``[x0, x1]`` wide whose back (``slots == 1``) or top face is at ``y_top``:
    ``slots + 1`` rows of square posts ``style.post_m`` wide, bays about ``style.bay_m``
    long, and a pallet in each slot with probability ``style.fill``."""
    s, d = style.post_m, style.depth_m
    nbays = max(1, round((x1 - x0 - s) / style.bay_m))
    xs = x0 + 0.5 * s + np.arange(nbays + 1) * (x1 - x0 - s) / nbays
    ys = y_top - 0.5 * s - np.arange(slots + 1) * (slots * d - s) / slots
    posts = [box((x, y), (s, s), "rack", 2.5) for y in ys for x in xs]
    pallets = []
    for j in range(slots):
        for i in range(nbays):
            if rng.random() < style.fill:
                size = (xs[i + 1] - xs[i] - s - rng.uniform(0.1, 0.2),
                        ys[j] - ys[j + 1] - s - rng.uniform(0.08, 0.15))
                c = (0.5 * (xs[i] + xs[i + 1]), 0.5 * (ys[j] + ys[j + 1]))
                pallets.append(box(c, size, "pallet", rng.uniform(0.2, 1.4)))
    lay.add(posts + pallets, Area(x0, y_top - slots * d, x1, y_top))


def furnish_warehouse(lay: Layout, rng: np.random.Generator, area: Area,
                      style: RackStyle | None = None) -> None:
    """Rows of racks along x with aisles between them, cross aisles at both ends (and every
    ``style.block_m``), and a staging zone of loose pallets and boxes along the bottom wall
    (when the room is at least 9 m deep). The rack against the top wall is single-sided;
    the others are back-to-back double racks so every slot opens onto an aisle."""
    style = style or RackStyle.draw(rng)
    staging = area.h >= 9.0 and style.staging_m > 0
    floor_y = area.y0 + (style.staging_m if staging else 0.0) + style.aisle_m
    ca = style.cross_aisle_m
    span = area.w - 2 * ca
    nb = max(1, math.ceil((span + ca) / (style.block_m + ca)))
    blen = (span - (nb - 1) * ca) / nb
    y, slots = area.y1 - WALL_GAP_M, 1
    while y - slots * style.depth_m >= floor_y:
        for k in range(nb):
            bx0 = area.x0 + ca + k * (blen + ca)
            for a, b in _free_intervals(lay, bx0, bx0 + blen, y - slots * style.depth_m, y):
                if b - a >= 1.5 * style.bay_m:
                    rack(lay, rng, a, b, y, slots, style)
        y -= slots * style.depth_m + style.aisle_m
        slots = 2 if y - 2 * style.depth_m >= floor_y else 1
    if staging:
        zone = Area(area.x0, area.y0, area.x1, area.y0 + style.staging_m)
        scatter(lay, rng, zone, max(1, int(zone.w / 2.0)),
                lambda c: small_box(rng, c, "pallet", 0.8, 1.2, 1.2, turn=False), gap=1.2)
        scatter(lay, rng, zone, max(1, int(zone.w / 5)), lambda c: small_box(rng, c), gap=1.2)


def furnish_office_room(lay: Layout, rng: np.random.Generator, area: Area) -> None:
    """Desks and cabinets against the walls, desk islands, a round table."""
    m2 = area.w * area.h
    against_walls(lay, rng, area, max(1, int(m2 / 7)), (1.2, 1.8), (0.7, 0.8), "desk", 0.75, 1.2)
    against_walls(lay, rng, area, max(1, int(m2 / 10)), (0.8, 1.2), (0.4, 0.5), "cabinet", 1.9, 1.2)

    def island(c):
        w, d = rng.uniform(1.4, 1.8), rng.uniform(0.7, 0.8)
        return [box((c[0], c[1] - 0.5 * d), (w, d), "desk", 0.75),
                box((c[0], c[1] + 0.5 * d), (w, d), "desk", 0.75)]

    scatter(lay, rng, area, int(m2 / 20), island, gap=1.3)
    scatter(lay, rng, area, 1,
            lambda c: Circle((_r(c[0]), _r(c[1])), _r(rng.uniform(0.4, 0.6)), "table", 0.75), gap=1.3)


def furnish_lab(lay: Layout, rng: np.random.Generator, area: Area) -> None:
    """Lab benches, cabinets against the walls, and many small rectangular objects
    (carts, instruments, crates)."""
    m2 = area.w * area.h
    scatter(lay, rng, area, max(1, int(m2 / 12)),
            lambda c: box(c, _oriented(rng, (1.6, 2.4), (0.75, 0.9), 0.7), "table", 0.9), gap=1.3)
    against_walls(lay, rng, area, max(1, int(m2 / 15)), (0.6, 2.4), (0.5, 0.6), "cabinet", 1.9, 1.2)
    scatter(lay, rng, area, max(2, int(m2 / 8)), lambda c: small_box(rng, c, "box", 0.3, 0.8), gap=1.2)


def furnish_storage(lay: Layout, rng: np.random.Generator, area: Area) -> None:
    """Shelves against the walls, free-standing shelf rows, stacked boxes and pallets."""
    m2 = area.w * area.h
    against_walls(lay, rng, area, max(1, int(m2 / 12)), (1.5, 3.5), (0.4, 0.6), "shelf", 2.0, 1.2)
    scatter(lay, rng, area, max(1, int(m2 / 30)),
            lambda c: box(c, _oriented(rng, (2.5, 5.0), (0.5, 1.0), 0.5), "shelf", 2.0), gap=1.6)
    scatter(lay, rng, area, max(1, int(m2 / 15)), lambda c: small_box(rng, c, "box", 0.4, 1.0), gap=1.2)
    scatter(lay, rng, area, max(1, int(m2 / 40)),
            lambda c: small_box(rng, c, "pallet", 0.8, 1.2, 1.0, turn=False), gap=1.2)


FURNISH = {"warehouse": furnish_warehouse, "machine_room": furnish_machine_room,
           "office": furnish_office_room, "lab": furnish_lab, "storage": furnish_storage}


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
    plan.__doc__ = f"One {theme} room filling the floor (:func:`furnish_{theme}`)."
    return plan


PLANS = {"warehouse": _single_room("warehouse"), "machine_room": _single_room("machine_room"),
         "office": plan_office, "corridor": plan_corridor, "lab": _single_room("lab"),
         "storage": _single_room("storage")}
THEMES = tuple(PLANS)


# ---------------------------------------------------------------------------------------
# Checks: connectivity of the free space, free spots, spawns.
# ---------------------------------------------------------------------------------------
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


# ---------------------------------------------------------------------------------------
# The public entry point.
# ---------------------------------------------------------------------------------------
def _check_args(seed, theme, size, n_robots) -> tuple[int, float, float, int]:
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    if theme not in PLANS:
        raise ValueError(f"theme must be one of {', '.join(PLANS)}; got {theme!r}")
    try:
        width, height = (float(v) for v in size)
    except (TypeError, ValueError):
        raise ValueError(f"size must be (width, height) in metres, got {size!r}") from None
    if not (math.isfinite(width) and math.isfinite(height) and width > 0 and height > 0):
        raise ValueError(f"size must be two positive finite numbers (m), got {size!r}")
    mw, mh = MIN_SIZE_M[theme]
    if width < mw or height < mh:
        raise ValueError(f"size {size!r} is too small for theme {theme!r}: needs at least "
                         f"{mw:g} x {mh:g} m")
    if isinstance(n_robots, bool) or not isinstance(n_robots, (int, np.integer)) or n_robots < 0:
        raise ValueError(f"n_robots must be an integer >= 0, got {n_robots!r}")
    # Fail fast when even an empty floor has too few lattice spots: retrying cannot help.
    most = (int((width - 2 * ROOM_INSET_M) // SPOT_SPACING_M + 1)
            * int((height - 2 * ROOM_INSET_M) // SPOT_SPACING_M + 1))
    if 3 * n_robots > most:
        raise ValueError(f"n_robots={n_robots} needs {3 * n_robots} free spots; a {width:g} x {height:g} m "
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
