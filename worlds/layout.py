"""Building blocks of a world under construction: rectangles, the :class:`Layout` that the
builders fill, and the geometry they assemble (walls with doors, boxes, machine outlines).

Frame ``map``, metres, radians. Lengths are rounded to millimetres (``_r``) so that a
world survives a YAML round trip exactly. Nothing here draws random numbers; the random
placement and furnishing live in :mod:`fleetsim.worlds.furnish`, whole-floor plans and
:func:`~fleetsim.worlds.generator.generate` in :mod:`fleetsim.worlds.generator`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from fleetsim.worlds.spec import Box, Circle, Polygon, Room, Shape, Wall, WorldSpec

WALL_T_M = 0.2            # outer wall thickness
PARTITION_T_M = 0.1       # interior partition walls
ROOM_INSET_M = 0.3        # goal regions stay this far inside the walls
FLUSH_M = 0.1             # an item this close to a wall counts as standing against it
WALL_GAP_M = 0.03         # how far items "against the wall" really stand off it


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
    by half their thickness at each end (:func:`fleetsim.worlds.geometry.thick_polyline`), so the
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
