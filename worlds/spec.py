"""The world description: static geometry, rooms and spawn poses, loaded from YAML.

File format (``fleetsim_world: 1``), all lengths in metres, angles in radians, frame ``map``::

    fleetsim_world: 1
    name: machine_room
    description: free text
    wall_ends: extended         # optional default for every wall: extended | drawn
    walls:                      # thick polylines; each segment becomes a rectangle
      - {points: [[0, 0], [20, 0], [20, 15], [0, 15]], closed: true, thickness: 0.2}
      - {points: [[8, 0], [8, 6.55]], ends: drawn}     # plan-style: ends where drawn
    obstacles:                  # mapped static objects
      - {type: box, center: [4, 3], size: [2.0, 1.0], yaw: 0.0, kind: machine}
      - {type: circle, center: [8, 6], radius: 0.2, kind: column}
      - {type: polygon, points: [[...], ...], kind: machine}
    rooms:                      # regions that navigation goals are drawn from
      - {name: machine_room, theme: machine_room, region: [[0.5, 0.5], [19.5, 0.5], ...]}
    spawns:                     # optional fixed start poses
      - {pose: [2.0, 2.0, 0.0], room: machine_room}

Walls: ``points`` is the centre line; ``thickness`` (> 0, default 0.2) is the full width,
half on each side of it. By default (``ends: extended``) every segment is extended by half
the thickness past both ends, so corners close and a wall drawn to another wall's centre
line meets it without a gap — but a free end also reaches half a thickness past its last
point: a 0.9 m door drawn between two 0.2 m walls is 0.7 m clear. ``ends: drawn`` (per wall,
or ``wall_ends: drawn`` at the top level for every wall without its own ``ends``) keeps the
free ends of an open polyline where they are drawn, as on a floor plan of centre lines and
door widths; inner corners still close, and a closed polyline has no free ends, so it is
the same either way. Files without these keys load exactly as before.

Every entry may carry ``name`` (free text) and ``height_m`` (default: walls 2.0, others
1.0; the height matters only for a tilted scan plane). Unknown keys, malformed numbers,
self-intersecting polygons, spawns inside geometry and worlds without a room are errors
(:class:`MapError`) that name the file, the entry and the problem.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.worlds.geometry import (points_in_polygon, polygon_edges, rectangle, self_intersection,
                       signed_area, thick_polyline)

FORMAT_VERSION = 1
THEMES = ("warehouse", "machine_room", "office", "lab", "corridor", "storage")
KINDS = ("wall", "rack", "pallet", "machine", "column", "box", "desk", "cabinet", "table",
         "shelf", "conveyor", "door_frame")
WALL_ENDS = ("extended", "drawn")
SPAWN_CLEARANCE_M = 0.35  # a spawn closer than this to geometry would start a robot inside it


class MapError(UsageError):
    """A world description that cannot be used; the message names file, entry and problem."""


@dataclass(frozen=True)
class Wall:
    points: tuple[tuple[float, float], ...]
    thickness: float = 0.2
    closed: bool = False
    height_m: float = 2.0
    name: str = ""
    kind: str = "wall"
    ends: str = "extended"       # WALL_ENDS: free ends extended by half the thickness, or as drawn

    def outlines(self) -> list[np.ndarray]:
        return thick_polyline(np.array(self.points), self.thickness, self.closed,
                              extend_ends=self.ends == "extended")


@dataclass(frozen=True)
class Box:
    center: tuple[float, float]
    size: tuple[float, float]
    yaw: float = 0.0
    kind: str = "box"
    height_m: float = 1.0
    name: str = ""

    def outlines(self) -> list[np.ndarray]:
        return [rectangle(self.center, self.size, self.yaw)]


@dataclass(frozen=True)
class Circle:
    center: tuple[float, float]
    radius: float
    kind: str = "column"
    height_m: float = 1.0
    name: str = ""

    def outlines(self) -> list[np.ndarray]:
        return []


@dataclass(frozen=True)
class Polygon:
    points: tuple[tuple[float, float], ...]
    kind: str = "machine"
    height_m: float = 1.0
    name: str = ""

    def outlines(self) -> list[np.ndarray]:
        pts = np.array(self.points, dtype=float)
        return [pts if signed_area(pts) > 0 else pts[::-1].copy()]


Shape = Box | Circle | Polygon


@dataclass(frozen=True)
class Room:
    name: str
    theme: str
    region: tuple[tuple[float, float], ...]

    def polygon(self) -> np.ndarray:
        return np.array(self.region, dtype=float)

    def contains(self, xy) -> np.ndarray:
        return points_in_polygon(np.atleast_2d(np.asarray(xy, dtype=float)), self.polygon())


@dataclass(frozen=True)
class Spawn:
    pose: tuple[float, float, float]
    room: str = ""
    name: str = ""


@dataclass(frozen=True)
class WorldSpec:
    """An immutable, validated world description (see the module docstring)."""

    name: str
    rooms: tuple[Room, ...]
    walls: tuple[Wall, ...] = ()
    obstacles: tuple[Shape, ...] = ()
    spawns: tuple[Spawn, ...] = ()
    description: str = ""
    source: str = field(default="<memory>", compare=False)

    def __post_init__(self):
        _validate_world(self)

    # -- geometry views -------------------------------------------------------------
    def static_entries(self) -> tuple[Wall | Shape, ...]:
        return self.walls + self.obstacles

    def polygons(self) -> list[tuple[np.ndarray, str, float]]:
        """Every static polygon (walls expanded), counter-clockwise: (points, kind, height_m)."""
        return [(pts, e.kind, e.height_m) for e in self.static_entries() for pts in e.outlines()]

    def circles(self) -> list[tuple[np.ndarray, float, str, float]]:
        return [(np.array(e.center, float), e.radius, e.kind, e.height_m)
                for e in self.obstacles if isinstance(e, Circle)]

    def segment_count(self) -> int:
        return sum(len(p) for p, _, _ in self.polygons())

    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) over all geometry and rooms."""
        pts = [p for p, _, _ in self.polygons()] + [r.polygon() for r in self.rooms]
        pts += [np.array([c - r, c + r]) for c, r, _, _ in self.circles()]
        allp = np.vstack(pts)
        return (*allp.min(axis=0), *allp.max(axis=0))

    def room(self, name: str) -> Room:
        for r in self.rooms:
            if r.name == name:
                return r
        raise UnknownName(f"world {self.name!r} has no room {name!r}; rooms: "
                       f"{', '.join(r.name for r in self.rooms)}")

    def select_rooms(self, choice: str | None = None) -> tuple[str, ...]:
        """The room names ``choice`` selects: None -> the first room (the thesis protocol's
        room), ``"all"`` -> every room in file order, a room name -> that room. An unknown
        name raises ValueError listing the world's rooms."""
        names = tuple(r.name for r in self.rooms)
        if choice is None:
            return names[:1]
        if choice == "all":
            return names
        if choice not in names:
            raise UnknownName(f"world {self.name!r} has no room {choice!r}; rooms: {', '.join(names)} (or 'all')")
        return (choice,)

    def clearance(self, xy) -> np.ndarray:
        """Distance (m) from each point ``(m, 2)`` to the nearest static geometry; 0 inside."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        best = np.full(len(xy), np.inf)
        for pts, _, _ in self.polygons():
            inside = points_in_polygon(xy, pts)
            d = _point_segment_distance(xy, polygon_edges(pts))
            best = np.minimum(best, np.where(inside, 0.0, d))
        for c, r, _, _ in self.circles():
            best = np.minimum(best, np.maximum(np.hypot(*(xy - c).T) - r, 0.0))
        return best

    # -- (de)serialisation ----------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        def shape(e):
            d: dict[str, Any] = {}
            if isinstance(e, Box):
                d = {"type": "box", "center": list(e.center), "size": list(e.size), "yaw": e.yaw}
            elif isinstance(e, Circle):
                d = {"type": "circle", "center": list(e.center), "radius": e.radius}
            else:
                d = {"type": "polygon", "points": [list(p) for p in e.points]}
            d.update(kind=e.kind, height_m=e.height_m)
            if e.name:
                d["name"] = e.name
            return d

        out: dict[str, Any] = {"fleetsim_world": FORMAT_VERSION, "name": self.name,
                               "description": self.description}
        out["walls"] = [{"points": [list(p) for p in w.points], "thickness": w.thickness,
                         "closed": w.closed, "height_m": w.height_m, **({"name": w.name} if w.name else {}),
                         **({"ends": w.ends} if w.ends != "extended" else {})}
                        for w in self.walls]
        out["obstacles"] = [shape(e) for e in self.obstacles]
        out["rooms"] = [{"name": r.name, "theme": r.theme, "region": [list(p) for p in r.region]}
                        for r in self.rooms]
        out["spawns"] = [{"pose": list(s.pose), **({"room": s.room} if s.room else {}),
                          **({"name": s.name} if s.name else {})} for s in self.spawns]
        return out

    def save(self, path: str | Path) -> Path:
        path = Path(path)
        path.write_text(yaml.safe_dump(_round_floats(self.to_dict()), sort_keys=False,
                                       default_flow_style=None, width=100))
        return path


def _round_floats(obj, digits: int = 4):
    if isinstance(obj, float):
        return round(obj, digits)
    if isinstance(obj, dict):
        return {k: _round_floats(v, digits) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_round_floats(v, digits) for v in obj]
    return obj


def _point_segment_distance(xy: np.ndarray, segs: np.ndarray) -> np.ndarray:
    a, b = segs[None, :, 0:2], segs[None, :, 2:4]
    p = xy[:, None, :]
    ab = b - a
    t = np.clip(np.sum((p - a) * ab, axis=2) / np.maximum(np.sum(ab * ab, axis=2), 1e-18), 0, 1)
    d = p - (a + t[..., None] * ab)
    return np.sqrt(np.min(np.sum(d * d, axis=2), axis=1))


# ---------------------------------------------------------------------------------------
# Parsing: dict (from YAML) -> WorldSpec, with errors that name file, entry and problem.
# ---------------------------------------------------------------------------------------
class _Ctx:
    def __init__(self, source: str):
        self.source = source

    def fail(self, entry: str, problem: str):
        raise MapError(f"{self.source}: {entry}: {problem}")

    def number(self, entry, key, value, positive=False):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            self.fail(entry, f"{key!r} must be a finite number, got {value!r}")
        if positive and value <= 0:
            self.fail(entry, f"{key!r} must be > 0, got {value!r}")
        return float(value)

    def point(self, entry, key, value, n=2):
        if not isinstance(value, (list, tuple)) or len(value) != n:
            self.fail(entry, f"{key!r} must be a list of {n} numbers, got {value!r}")
        return tuple(self.number(entry, key, v) for v in value)

    def points(self, entry, key, value, minimum):
        if not isinstance(value, (list, tuple)) or len(value) < minimum:
            self.fail(entry, f"{key!r} must be a list of at least {minimum} [x, y] points")
        return tuple(self.point(entry, key, p) for p in value)

    def choice(self, entry, key, value, allowed):
        if value not in allowed:
            self.fail(entry, f"{key!r} must be one of {', '.join(allowed)}; got {value!r}")
        return value

    def keys(self, entry, d, required, optional):
        if not isinstance(d, dict):
            self.fail(entry, f"must be a mapping, got {type(d).__name__}")
        unknown = set(d) - set(required) - set(optional)
        if unknown:
            self.fail(entry, f"unknown key(s) {sorted(unknown)}; allowed: "
                             f"{sorted(set(required) | set(optional))}")
        missing = [k for k in required if k not in d]
        if missing:
            self.fail(entry, f"missing key(s) {missing}")

    def kind(self, entry, d, default):
        kind = d.get("kind", default)
        if kind not in KINDS:
            self.fail(entry, f"unknown kind {kind!r}; known: {', '.join(KINDS)}")
        return kind

    def common(self, entry, d, default_kind, default_height):
        return dict(kind=self.kind(entry, d, default_kind),
                    height_m=self.number(entry, "height_m", d.get("height_m", default_height), True),
                    name=str(d.get("name", "")))


_COMMON = ("kind", "height_m", "name")


def _parse_obstacle(ctx: _Ctx, entry: str, d) -> Shape:
    if not isinstance(d, dict) or "type" not in d:
        ctx.fail(entry, "needs 'type' (box, circle or polygon)")
    t = d["type"]
    if t == "box":
        ctx.keys(entry, d, ("type", "center", "size"), ("yaw",) + _COMMON)
        size = ctx.point(entry, "size", d["size"])
        if min(size) <= 0:
            ctx.fail(entry, f"'size' must be positive, got {list(size)}")
        return Box(ctx.point(entry, "center", d["center"]), size,
                   ctx.number(entry, "yaw", d.get("yaw", 0.0)), **ctx.common(entry, d, "box", 1.0))
    if t == "circle":
        ctx.keys(entry, d, ("type", "center", "radius"), _COMMON)
        return Circle(ctx.point(entry, "center", d["center"]),
                      ctx.number(entry, "radius", d["radius"], positive=True),
                      **ctx.common(entry, d, "column", 1.0))
    if t == "polygon":
        ctx.keys(entry, d, ("type", "points"), _COMMON)
        return Polygon(ctx.points(entry, "points", d["points"], 3), **ctx.common(entry, d, "machine", 1.0))
    ctx.fail(entry, f"unknown type {t!r}; expected box, circle or polygon")


def world_from_dict(d: dict, source: str = "<memory>") -> WorldSpec:
    """Parse and validate a world description (the YAML document as a dict)."""
    ctx = _Ctx(source)
    ctx.keys("top level", d, ("name", "rooms"),
             ("fleetsim_world", "description", "wall_ends", "walls", "obstacles", "spawns"))
    version = d.get("fleetsim_world", FORMAT_VERSION)
    if version != FORMAT_VERSION:
        ctx.fail("fleetsim_world", f"unsupported format version {version!r} (this is {FORMAT_VERSION})")
    default_ends = ctx.choice("top level", "wall_ends", d.get("wall_ends", "extended"), WALL_ENDS)
    walls = []
    for i, w in enumerate(d.get("walls") or []):
        e = f"walls[{i}]"
        ctx.keys(e, w, ("points",), ("thickness", "closed", "height_m", "name", "ends"))
        walls.append(Wall(ctx.points(e, "points", w["points"], 2),
                          ctx.number(e, "thickness", w.get("thickness", 0.2), positive=True),
                          bool(w.get("closed", False)),
                          ctx.number(e, "height_m", w.get("height_m", 2.0), positive=True),
                          str(w.get("name", "")), ends=ctx.choice(e, "ends", w.get("ends", default_ends), WALL_ENDS)))
    obstacles = [_parse_obstacle(ctx, f"obstacles[{i}]", o) for i, o in enumerate(d.get("obstacles") or [])]
    rooms = []
    for i, r in enumerate(d.get("rooms") or []):
        e = f"rooms[{i}]"
        ctx.keys(e, r, ("name", "theme", "region"), ())
        rooms.append(Room(str(r["name"]), r["theme"], ctx.points(e, "region", r["region"], 3)))
    spawns = []
    for i, s in enumerate(d.get("spawns") or []):
        e = f"spawns[{i}]"
        ctx.keys(e, s, ("pose",), ("room", "name"))
        spawns.append(Spawn(ctx.point(e, "pose", s["pose"], 3), str(s.get("room", "")), str(s.get("name", ""))))
    return WorldSpec(name=str(d["name"]), rooms=tuple(rooms), walls=tuple(walls),
                     obstacles=tuple(obstacles), spawns=tuple(spawns),
                     description=str(d.get("description", "")), source=source)


# libyaml's loader where PyYAML was built with it (6x faster on the warehouse), else the pure-Python one
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_world_file(path: str | Path) -> WorldSpec:
    path = Path(path)
    try:
        d = yaml.load(path.read_text(), Loader=_YAML_LOADER)
    except FileNotFoundError:
        raise MapError(f"{path}: no such world file") from None
    except yaml.YAMLError as err:
        raise MapError(f"{path}: not valid YAML: {err}") from None
    if not isinstance(d, dict):
        raise MapError(f"{path}: top level: must be a mapping, got {type(d).__name__}")
    return world_from_dict(d, source=str(path))


def _validate_world(w: WorldSpec) -> None:
    ctx = _Ctx(w.source)
    if not w.rooms:
        ctx.fail("rooms", "a world needs at least one room (goal region)")
    names = [r.name for r in w.rooms]
    if len(set(names)) != len(names):
        ctx.fail("rooms", f"duplicate room names in {names}")
    for i, r in enumerate(w.rooms):
        if r.theme not in THEMES:
            ctx.fail(f"rooms[{i}] ({r.name})", f"unknown theme {r.theme!r}; known: {', '.join(THEMES)}")
        _check_simple(ctx, f"rooms[{i}] ({r.name}) region", np.array(r.region))
    for i, e in enumerate(w.obstacles):
        if isinstance(e, Polygon):
            _check_simple(ctx, f"obstacles[{i}]" + (f" ({e.name})" if e.name else ""), np.array(e.points))
    for i, wall in enumerate(w.walls):
        pts = np.array(wall.points)
        if np.any(np.hypot(*np.diff(pts, axis=0).T) == 0):
            ctx.fail(f"walls[{i}]", "repeated consecutive point (zero-length segment)")
        ctx.choice(f"walls[{i}]", "ends", wall.ends, WALL_ENDS)
    gaps = w.clearance([s.pose[:2] for s in w.spawns]) if w.spawns else []   # one pass over the geometry
    for i, (s, gap) in enumerate(zip(w.spawns, gaps)):
        e = f"spawns[{i}]" + (f" ({s.name})" if s.name else "")
        if s.room:
            try:
                room = w.room(s.room)
            except KeyError as err:
                ctx.fail(e, str(err.args[0]))
            if not room.contains(s.pose[:2])[0]:
                ctx.fail(e, f"pose {list(s.pose[:2])} is outside room {s.room!r}")
        if gap < SPAWN_CLEARANCE_M:
            ctx.fail(e, f"robot spawn inside geometry: {list(s.pose[:2])} is {gap:.3f} m from "
                        f"static geometry (needs >= {SPAWN_CLEARANCE_M} m)")


def _check_simple(ctx: _Ctx, entry: str, pts: np.ndarray) -> None:
    if abs(signed_area(pts)) < 1e-9:
        ctx.fail(entry, "polygon has zero area")
    crossing = self_intersection(pts)
    if crossing is not None:
        ctx.fail(entry, f"self-intersecting polygon (edges {crossing[0]} and {crossing[1]} cross)")
