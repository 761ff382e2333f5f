"""Seeded furnishing of rectangular rooms: random placement, machines, racks, desks.

Every function takes a :class:`~fleetsim.worlds.layout.Layout`, a ``numpy.random.Generator`` (the
only source of randomness) and an :class:`~fleetsim.worlds.layout.Area`, the room's free floor
inside its walls, and adds what fits (:meth:`Layout.place <fleetsim.worlds.layout.Layout.place>`).
:data:`FURNISH` maps each single-room theme to its ``furnish_*`` function; the generator's
theme planners (:mod:`fleetsim.worlds.generator`) and the shipped worlds (:mod:`fleetsim.worlds.shipped`)
both use them.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np

from fleetsim.worlds.layout import WALL_GAP_M, Area, Layout, _r, box, machine
from fleetsim.worlds.spec import Box, Circle, Shape

AISLE_MIN_M = 1.6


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
