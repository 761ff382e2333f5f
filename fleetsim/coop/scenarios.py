"""Cooperative-localization scenarios: who drives where, whose error is the target.

Fixed parameters, chosen from the thesis' motivating picture and the robots' catalogue
before any result was seen, not tuned to one (docs/localization.md, "Scenarios").

``corridor`` — thesis Fig. 1.1. A plain corridor, 30 m long and 2.5 m wide (inner faces;
``x ∈ [0, 30]``, ``y ∈ [-1.25, 1.25]``, closed at ``x = 0``), opens into a 6 m x 10 m room
(``x ∈ [30, 36]``, ``y ∈ [-5, 5]``). The corridor walls carry no landmark at all: their
straight faces give the EKF's feature extractor (:mod:`fleetsim.localization.scan_landmarks`: poles and
convex corners) nothing, and the dead end's corners are concave. The room is feature-rich
where robot B stands: columns (r = 0.12 m) and cabinets against the wall beside the mouth,
placed out of the corridor's line of sight, so that A cannot re-localise through the mouth
before it reaches it (``tests/test_cooperative.py`` checks that A's EKF associates nothing
before x = 28 m). The rest of the room is plain.

* robot A, ``raw_0`` (Rob@Work-like), starts at (1.0, 0.5, 0) with the EKF's initial
  uncertainty, drives along the lane ``y = 0.5`` at 0.5 m/s to (28.0, 0.5) — 27 m, ~55 s —
  and waits there, 2 m short of the mouth, where the room's landmarks are still hidden
  from it (it would otherwise re-localise on its own and leave nothing to cooperate on);
* robot B, ``cob_1`` (Care-O-bot-like), stands in the room at (31.8, -1.6), facing the
  corridor (yaw π), and localises on the room's landmarks;
* the run lasts 78 s, the same for every seed. With the oracle's visibility (centre inside
  B's 11.2 m grid, >= 5 beams on A), B sees A from x ≈ 26.2 m on (t ≈ 50 s): A is in view
  over the last ~35% of the run (the scenario is built for at least the last third)
  (``tests/test_cooperative.py`` checks both: in view >= 1/3, no landmark for A ever).
  A detection range of 5.6 m (the grid) is what sets the waiting time: B cannot see
  further down the corridor, and in the corridor B would lose its landmarks.

``corridor-twins`` — the same with a second robot of A's class, ``raw_2``, starting at
(2.5, -0.5, 0) and driving the lane ``y = -0.5`` 1.5 m ahead of A at the same speed to
(29.5, -0.5), where it waits too: two drifting robots of one class side by side in B's
view, so that each detection must be told apart by the predicted positions.

``warehouse-mixed`` — the shipped warehouse under the ``field`` preset (:mod:`fleetsim.sim.field`)
with a fixed mixed fleet: three Care-O-bots (``cob_0``-``cob_2``) on map localization and two
Rob@Works (``raw_3``, ``raw_4``) on dead reckoning (odometry and gyro). All five work goals
on the autopilot in two shared work zones — the dock strip in front of the staging area
(``x ∈ [13, 29]``, ``y ∈ [4.0, 5.8]``) and the main aisle that meets it
(``x ∈ [19.3, 21.2]``, ``y ∈ [5.8, 18.5]``) — so they keep meeting. They start in the
zones. Only the Care-O-bots detect (observers); the target is the Rob@Works, for 120 s:
covariance intersection cannot take a robot's error below its detections' (~0.1 m with
the oracle), so the dead-reckoning drift must grow well past that for cooperation to
matter (in 60 s it pooled to ~0.19 m and the oracle's gain was 43%). The shipped learned
detector (CLS-POINTS) reports here the covariances of ``MIXED_CALIBRATION``, fitted on the
scenario's own detections of seeds 200-203, which no score uses (``fleetsim coop --scenario
warehouse-mixed --detector learned --fusion none --seeds 200-203 --calibrate FILE``): its
lab calibration is far tighter than its errors among the warehouse's shelves while robots
drive, whose tail (Rob@Works seen end-on, placed along their long axis; class mix-ups) made
covariance intersection overconfident.

Any shipped world (``worlds.available()``) — ``robots`` robots (3-6), alternating
Rob@Work and Care-O-bot types, drive to random goals on the autopilot for 60 s; the
target is the whole fleet.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim import worlds
from fleetsim.core.pose import wrap_angle
from fleetsim.sim.episode import Episode
from fleetsim.worlds import Box, Circle, Room, Spawn, Wall, WorldSpec

CORRIDOR_LENGTH_M = 30.0
CORRIDOR_WIDTH_M = 2.5
ROOM_DEPTH_M = 6.0
ROOM_WIDTH_M = 10.0
WALL_M = 0.2
SPEED_MPS = 0.5
CORRIDOR_SECONDS = 78.0
A_STOP_X_M = 28.0              # A waits here, 2 m short of the room's mouth
WORLD_SECONDS = 60.0
MIXED_CALIBRATION = "cls-points-ekf.warehouse-mixed.calibration.json"   # fitted on seeds 200-203 (module docstring)
MIXED_SECONDS = 120.0          # warehouse-mixed: long enough for dead reckoning to drift past the detections' noise
WORLD_FLEET = ("raw", "cob")          # alternated: raw, cob, raw, cob, ...
MIN_ROBOTS, MAX_ROBOTS = 3, 6

# The room's landmarks, mirrored to both sides of the corridor's axis (x, |y|):
COLUMNS = ((30.7, 2.7), (31.6, 3.7), (32.6, 4.5))     # r = 0.12 m
CABINETS = (((30.28, 4.2), (0.5, 1.2)), ((31.3, 4.72), (1.0, 0.5)))   # (centre, size) against walls


@dataclass(frozen=True)
class Route:
    """Drive through ``waypoints`` (K, 2) in ``map`` at ``speed_mps``, heading held at
    ``yaw``; the robot brakes over the last ``brake_m`` before the final waypoint."""

    waypoints: tuple[tuple[float, float], ...]
    speed_mps: float = SPEED_MPS
    yaw: float = 0.0
    brake_m: float = 0.5


class RouteFollower:
    """Steers one omnidirectional robot along a :class:`Route` on its *true* pose: the
    simulator drives, the robot's EKF only estimates (as in ``fleetsim.benchmarks.studies.localization``)."""

    YAW_GAIN = 2.0       # 1/s
    REACHED_M = 0.05

    def __init__(self, route: Route):
        self.route = route
        self.points = np.array(route.waypoints, float).reshape(-1, 2)
        self.next = 0

    @property
    def done(self) -> bool:
        return self.next >= len(self.points)

    def command(self, pose: np.ndarray) -> np.ndarray:
        """(vx, vy, omega) in the robot frame toward the next waypoint."""
        while not self.done:
            d = self.points[self.next] - pose[:2]
            dist = float(np.hypot(*d))
            last = self.next == len(self.points) - 1
            if dist > (self.REACHED_M if last else self.route.brake_m):
                break
            self.next += 1
        omega = -self.YAW_GAIN * float(wrap_angle(pose[2] - self.route.yaw))
        if self.done:
            return np.array([0.0, 0.0, omega])
        speed = self.route.speed_mps * (min(1.0, dist / self.route.brake_m) if last else 1.0)
        v = speed * d / dist
        c, s = np.cos(pose[2]), np.sin(pose[2])
        return np.array([c * v[0] + s * v[1], -s * v[0] + c * v[1], omega])


@dataclass(frozen=True)
class Scenario:
    """A cooperative-localization run: the episode (world and preset:
    :class:`~fleetsim.sim.episode.Episode`), the fleet and how it moves.

    ``routes`` maps robot names to scripted routes (robots without one stand still, or
    follow the autopilot when ``autopilot``); ``target`` names the robot (or robots) whose
    error the scenario is about (``None``: the whole fleet)."""

    name: str
    episode: Episode
    fleet: tuple[str, ...]
    seconds: float
    routes: dict[str, Route] = field(default_factory=dict)
    target: str | tuple[str, ...] | None = None
    autopilot: bool = False
    description: str = ""
    localization: str | dict = "ekf"       # World's localization: one mode or robot name -> mode
    observers: tuple[str, ...] | None = None   # robots whose detectors run (None: all)
    view: tuple[float, float, float, float] | None = None   # the part of the world its animation shows
    calibration: str | None = None         # the shipped learned detector's covariances here (detector/weights/)


def corridor_world() -> WorldSpec:
    """The corridor and its end room (module docstring), as a world description."""
    h = 0.5 * WALL_M
    c = 0.5 * CORRIDOR_WIDTH_M + h            # corridor walls' centre lines at y = ±c
    xr = CORRIDOR_LENGTH_M - h                # the room's mouth wall; its room face at x = 30
    x1, y1 = CORRIDOR_LENGTH_M + ROOM_DEPTH_M + h, 0.5 * ROOM_WIDTH_M + h
    outline = ((-h, -c), (xr, -c), (xr, -y1), (x1, -y1), (x1, y1), (xr, y1), (xr, c), (-h, c))
    obstacles = []
    for sign in (1.0, -1.0):
        obstacles += [Circle((x, sign * y), 0.12, "column", 1.5, name="column") for x, y in COLUMNS]
        obstacles += [Box((x, sign * y), size, 0.0, "cabinet", 1.8, name="cabinet") for (x, y), size in CABINETS]
    rooms = (Room("corridor", "corridor", ((0.3, -0.95), (29.7, -0.95), (29.7, 0.95), (0.3, 0.95))),
             Room("end_room", "machine_room", ((30.3, -4.7), (35.7, -4.7), (35.7, 4.7), (30.3, 4.7))))
    return WorldSpec("corridor", rooms, walls=(Wall(outline, WALL_M, closed=True, name="outer"),),
                     obstacles=tuple(obstacles),
                     description="thesis Fig. 1.1: a plain 30 m x 2.5 m corridor into a room that is "
                                 "feature-rich beside its mouth (fleetsim.coop.scenarios)")


def _corridor(twins: bool) -> Scenario:
    spec = corridor_world()
    a_start, a_end = (1.0, 0.5), (A_STOP_X_M, 0.5)
    spawns = [Spawn((*a_start, 0.0)), Spawn((31.8, -1.6, float(np.pi)))]
    fleet = ["raw", "cob"]
    routes = {"raw_0": Route((a_end,))}
    if twins:
        spawns.append(Spawn((2.5, -0.5, 0.0)))
        fleet.append("raw")
        routes["raw_2"] = Route(((A_STOP_X_M + 1.5, -0.5),))
    spec = WorldSpec(spec.name, spec.rooms, spec.walls, spec.obstacles, tuple(spawns), spec.description)
    name = "corridor-twins" if twins else "corridor"
    return Scenario(name, Episode(spec), tuple(fleet), CORRIDOR_SECONDS, routes, target="raw_0",
                    description=("A drives the corridor to B's room and waits in B's view" +
                                 (", its twin 1.5 m ahead on the other lane" if twins else "")))


MIXED_FLEET = ("cob", "cob", "cob", "raw", "raw")
MIXED_LOCALIZATION = {"cob_0": "ekf", "cob_1": "ekf", "cob_2": "ekf", "raw_3": "dead-reckoning",
                      "raw_4": "dead-reckoning"}
MIXED_ZONES = (("dock", ((13.0, 4.0), (29.0, 4.0), (29.0, 5.8), (13.0, 5.8))),
               ("main_aisle", ((19.3, 5.8), (21.2, 5.8), (21.2, 18.5), (19.3, 18.5))))
MIXED_SPAWNS = ((16.5, 5.0, 0.0), (20.2, 9.8, -1.5708), (25.5, 5.0, 3.1416), (18.5, 4.9, 0.0), (23.5, 4.9, 3.1416))


def _warehouse_mixed() -> Scenario:
    base = worlds.load("warehouse")
    zones = tuple(Room(name, "warehouse", region) for name, region in MIXED_ZONES)
    spec = WorldSpec(base.name, zones, base.walls, base.obstacles, tuple(Spawn(p) for p in MIXED_SPAWNS),
                     base.description)
    dead = tuple(n for n, m in MIXED_LOCALIZATION.items() if m == "dead-reckoning")
    return Scenario("warehouse-mixed", Episode(spec, preset="field"), MIXED_FLEET, MIXED_SECONDS, target=dead,
                    autopilot=True,
                    description="three map-localized Care-O-bots and two dead-reckoning Rob@Works working "
                                "goals in shared zones of the warehouse, field errors on",
                    localization=dict(MIXED_LOCALIZATION),
                    observers=tuple(n for n in MIXED_LOCALIZATION if n not in dead), view=_around(zones, 2.0),
                    calibration=MIXED_CALIBRATION)


def _around(rooms, margin_m: float) -> tuple[float, float, float, float]:
    """The bounding box of ``rooms``' regions, ``margin_m`` wider on every side."""
    pts = np.concatenate([r.polygon() for r in rooms])
    (x0, y0), (x1, y1) = pts.min(axis=0) - margin_m, pts.max(axis=0) + margin_m
    return float(x0), float(y0), float(x1), float(y1)


SCENARIOS = ("corridor", "corridor-twins", "warehouse-mixed")


def scenario(name: str, robots: int | None = None) -> Scenario:
    """``"corridor"``, ``"corridor-twins"``, ``"warehouse-mixed"`` (fixed fleets: ``robots``
    must be None) or a shipped world with ``robots`` robots (default 4)."""
    if name == "warehouse-mixed":
        if robots is not None:
            raise UsageError("scenario 'warehouse-mixed' has a fixed fleet (3 cob on map localization, 2 raw on "
                             "dead reckoning); --robots does not apply")
        return _warehouse_mixed()
    if name in SCENARIOS:
        if robots is not None:
            raise UsageError(f"scenario {name!r} has a fixed fleet (its scripted robots); --robots does not apply")
        return _corridor(twins=name == "corridor-twins")
    if name not in worlds.available():
        raise UnknownName(f"unknown scenario {name!r}; scenarios: {', '.join(SCENARIOS)} or a shipped world "
                         f"({', '.join(worlds.available())})")
    robots = 4 if robots is None else robots
    if not (isinstance(robots, (int, np.integer)) and MIN_ROBOTS <= robots <= MAX_ROBOTS):
        raise UsageError(f"robots must be an integer in [{MIN_ROBOTS}, {MAX_ROBOTS}], got {robots!r}")
    fleet = tuple(WORLD_FLEET[i % len(WORLD_FLEET)] for i in range(robots))
    return Scenario(name, Episode(worlds.load(name)), fleet, WORLD_SECONDS, autopilot=True,
                    description=f"{robots} robots on the autopilot in {name}")
