"""The fleet world: a pymunk space of static geometry, robots and moving obstacles.

Each :meth:`World.step` is one control period (one scan period): commands are applied,
physics advances in fixed sub-steps, odometry integrates, and every scanner of every
robot scans once (all beams in one ray-cast call). The same seed gives bit-identical
trajectories and scans.

Frames follow REP 105: poses are in ``map``; each robot has ``<name>/base_link`` and one
``<name>/<laser>`` frame per scanner; odometry integrates in ``<name>/odom``, which
coincides with ``map`` at reset.
"""
from __future__ import annotations

import time as wallclock
from typing import Callable, Mapping, Sequence

import numba as nb
import numpy as np
import pymunk

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim import worlds as worlds_pkg
from fleetsim.core.scan import HitKind, Scan, ScanTruth
from fleetsim.localization.consistency import pose_error
from fleetsim.worlds import WorldSpec
from fleetsim.worlds.geometry import polygon_edges, rectangle
from fleetsim.worlds.map_landmarks import map_landmarks
from fleetsim.worlds.raster import rasterize, with_shapes

from fleetsim.sim.bodies import Mover, ObjectInfo, Robot, static_shapes, validate_command
from fleetsim.sim.movers import ROBOT_TYPES, MoverType, obstacle_type, robot_type
from fleetsim.sim.config import SimConfig
from fleetsim.autopilot.navigation import Navigator, nearby_movers
from fleetsim.sim.field import RobotErrors, field_rng
from fleetsim.sim.odometry import compose, relative_pose
from fleetsim.sim.localizer import Localizer, PoseSource
from fleetsim.sim.observation import RobotObservation, StepTimes
from fleetsim.autopilot.planning import GridPlanner
from fleetsim.sim.raycast import DynamicGeometry, StaticIndex, cast_sweeps
from fleetsim.sim.scanner import Scanner, ScannerArray

PLANNING_MARGIN_M = 0.1       # clearance beyond the mean of inscribed and bounding radius
SPAWN_GAP_M = 0.3             # free space between movers placed at reset
UNMAPPED_PASSAGE_M = 0.8     # free gap kept around each unmapped object


class PlacementError(UsageError):
    """The world's rooms have no free spot for a mover or an unmapped object (the drawn
    objects do not fit the room; another seed or fewer objects may)."""


ObservationHook = Callable[["World", dict], None]


class World:
    """A simulated fleet in a world.

    Parameters
    ----------
    world : a :class:`worlds.WorldSpec`, a shipped world name or a YAML path.
    fleet : robot types, one per robot (``"cob"``, ``"raw"``, ``"agv"``); robot ``i`` is
        named ``<prefix>_<i>`` (``cob_0``, ``raw_1``, ...).
    config : simulation settings (:class:`SimConfig`).
    obstacles : moving obstacle types (``"person"``, ``"cart"``), one per obstacle.
    unmapped_objects : static boxes and columns missing from the map (thesis STC-OBJ).
    parked_robots : robots that never move (thesis STC-ROB), of random types.
    room : confine goals and spawns to this room (thesis protocol); default all rooms.
    autopilot : robots without a command in :meth:`step` drive to random goals.
    localization : ``"ekf"`` (each robot's own filter on odometry and map landmarks),
        ``"grt"`` (the estimate is the true pose), thesis §6.4, or ``"dead-reckoning"``
        (odometry and gyro, no map: :mod:`fleetsim.localization.dead_reckoning`); or a mapping robot
        name -> mode (robots not named: ``"grt"``). The short form of ``pose_source``.
    pose_source : what publishes each robot's pose (:class:`~fleetsim.sim.localizer.PoseSource`);
        default the :class:`~fleetsim.sim.localizer.Localizer` of ``localization``. Give one or
        the other.
    seed : seed of the first :meth:`reset`.

    After each step's observations exist, the callables in ``observation_hooks`` run in
    order as ``hook(world, observations)`` — where a cooperative layer plugs in
    (:func:`fleetsim.coop.runner.run_coop`); an estimate a hook replaces is what the step returns.
    ``times`` (:class:`StepTimes`) sums the wall time of each phase of :meth:`step`.
    """

    def __init__(self, world: WorldSpec | str = "machine_room", fleet: Sequence[str] = ("cob", "raw"),
                 config: SimConfig | None = None, *, obstacles: Sequence[str] = (),
                 unmapped_objects: int = 0, parked_robots: int = 0, room: str | None = None,
                 autopilot: bool = True, localization: str | Mapping[str, str] | None = None,
                 pose_source: PoseSource | None = None, seed: int | None = None):
        self.spec = world if isinstance(world, WorldSpec) else worlds_pkg.load(world)
        self.config = config or SimConfig()
        self.fleet_types: tuple[MoverType, ...] = tuple(robot_type(t) for t in fleet)
        self.obstacle_types: tuple[MoverType, ...] = tuple(obstacle_type(t) for t in obstacles)
        for name, n in (("unmapped_objects", unmapped_objects), ("parked_robots", parked_robots)):
            if not (isinstance(n, (int, np.integer)) and n >= 0):
                raise ValueError(f"{name} must be an integer >= 0, got {n!r}")
        self.n_unmapped = int(unmapped_objects)
        self.n_parked = int(parked_robots)
        self.rooms = [self.spec.room(room)] if room else list(self.spec.rooms)
        self.autopilot = autopilot
        self.robot_names = [f"{t.prefix}_{i}" for i, t in enumerate(self.fleet_types)]
        self.map_grid = rasterize(self.spec)      # the static map: mapped geometry only (what SLAM knows)
        self.landmarks = map_landmarks(self.spec)
        self._map_planners: dict[float, GridPlanner] = {}
        self._map_index: StaticIndex | None = None
        if isinstance(localization, Mapping) and set(localization) - set(self.robot_names):
            raise UnknownName(f"localization names unknown robot(s) {sorted(set(localization) - set(self.robot_names))}; "
                             f"robots: {', '.join(self.robot_names)}")
        if pose_source is not None and localization is not None:
            raise ValueError("World: give localization (its short form) or pose_source, not both")
        if pose_source is None:
            localization = "ekf" if localization is None else localization
            pose_source = Localizer(dict(localization) if isinstance(localization, Mapping) else localization,
                                    self.landmarks, self.config)
        self.pose_source = pose_source
        self.observation_hooks: list[ObservationHook] = []
        self.times = StepTimes()
        self.reset(seed)

    # ------------------------------------------------------------------ reset ----
    def reset(self, seed: int | None = None) -> dict[str, RobotObservation]:
        """Rebuild the episode from ``seed``; returns the first observations (t = 0)."""
        self.rng = np.random.default_rng(seed)
        self.seed = seed
        self.time = 0.0
        self.steps = 0
        self.space = pymunk.Space()
        self.space.collision_slop = self.config.collision_slop_m
        self.space.iterations = 20
        self.objects: list[ObjectInfo] = []
        self.movers: list[Mover] = []
        self.robots: list[Robot] = []
        self._set_nav_shapes([], [])
        polys, circles = self._add_map_objects()
        extra_polys, extra_circles = self._add_unmapped_objects()
        self._set_nav_shapes(extra_polys, extra_circles)
        self._place_parked_robots(extra_polys, extra_circles)
        self._build_static_index(polys + extra_polys, circles + extra_circles)
        self._place_fleet()
        self._place_obstacles()
        self._dyn_local = self._collect_local_primitives()
        self.obj_kind = np.array([o.kind for o in self.objects], np.int8)
        self.obj_height = np.array([o.height_m for o in self.objects], np.float64)
        errors = self.config.field
        field_stream = field_rng(seed) if errors is not None else None
        for r in self.robots:
            r.odometry.reset(r.pose, RobotErrors(errors, field_stream) if errors is not None else None)
            for s in r.scanners:
                s.reset(self.rng)
        self._scanner_array = ScannerArray([s for r in self.robots for s in r.scanners], self.period_s)
        self._index = {m.name: i for i, m in enumerate(self.movers)}
        self._scanner_owner = np.array([self._index[r.name] for r in self.robots for _ in r.scanners], np.int64)
        self._last_poses = {m.name: m.pose for m in self.movers}
        self._estimates = self.pose_source.reset(self.robots, self.rng, field_stream)
        self.observations = self._observe({r.name: r.pose for r in self.robots}, first=True)
        return self.observations

    def _new_object(self, name, kind, category, robot_type="", height_m=1.0) -> int:
        oid = len(self.objects)
        self.objects.append(ObjectInfo(oid, name, HitKind(kind), category, robot_type, height_m))
        return oid

    def _add_map_objects(self):
        polys, circles = [], []
        for i, e in enumerate(self.spec.static_entries()):
            oid = self._new_object(f"map:{e.name or e.kind}_{i}", HitKind.MAP, e.kind, height_m=e.height_m)
            polys += [(p, oid) for p in e.outlines()]
            if hasattr(e, "radius"):
                circles.append(((np.array(e.center, float), e.radius), oid))
        return polys, circles

    def _add_unmapped_objects(self):
        """Random boxes and columns (STC-OBJ), not in the map. Each keeps a robot-wide
        passage (UNMAPPED_PASSAGE_M) to geometry and to the others, so no route closes."""
        polys, circles, placed = [], [], []
        for k in range(self.n_unmapped):
            room = self.rooms[k % len(self.rooms)]
            if self.rng.random() < 0.6:
                size = self.rng.uniform(0.3, 0.8, 2)
                radius = 0.5 * float(np.hypot(*size))
            else:
                size = None
                radius = float(self.rng.uniform(0.1, 0.25))
            xy = self._free_point(room, radius, placed)
            placed.append((xy, radius))
            if size is not None:
                oid = self._new_object(f"unmapped_{k}", HitKind.UNMAPPED, "box", height_m=0.8)
                polys.append((rectangle(xy, size, self.rng.uniform(-np.pi, np.pi)), oid))
            else:
                oid = self._new_object(f"unmapped_{k}", HitKind.UNMAPPED, "column", height_m=1.5)
                circles.append(((xy, radius), oid))
        return polys, circles

    def _free_point(self, room, radius: float, placed) -> np.ndarray:
        need = radius + UNMAPPED_PASSAGE_M
        for _ in range(500):
            xy = self._sample_free(room, 0.0)
            if self.spec.clearance(xy)[0] >= need and \
                    all(np.hypot(*(xy - q)) >= need + r for q, r in placed):
                return xy
        raise PlacementError(f"world {self.spec.name!r}: room {room.name!r} has no spot {need:.2f} m from "
                         "geometry and other unmapped objects for another unmapped object")

    def _sample_free(self, room, inflation_m: float) -> np.ndarray:
        try:
            return self.planner_for(inflation_m).sample_free(room, self.rng)
        except ValueError as err:          # not one free cell at this clearance
            raise PlacementError(f"world {self.spec.name!r}: {err}") from None

    def _set_nav_shapes(self, polys, circles) -> None:
        """Navigation plans on the true static geometry: the map plus unmapped objects
        and parked robots (the autopilot is the simulator's, not a robot's). Planners of
        the bare map survive resets; with extra shapes they are rebuilt."""
        if not polys and not circles:
            self._nav_grid = self.map_grid
            self._planners = self._map_planners
            return
        self._nav_grid = with_shapes(self.map_grid, [p for p, _ in polys], [c for c, _ in circles])
        self._planners: dict[float, GridPlanner] = {}

    def planner_for(self, inflation_m: float) -> GridPlanner:
        key = round(inflation_m, 3)
        if key not in self._planners:
            self._planners[key] = GridPlanner(self._nav_grid, key)
        return self._planners[key]

    def inflation(self, t: MoverType) -> float:
        """Planning clearance: halfway between a footprint's inscribed and bounding radius
        (long robots turn their corners beyond the inscribed disc), plus a margin."""
        fp = t.footprint
        return 0.5 * (fp.inscribed_radius() + fp.bounding_radius()) + PLANNING_MARGIN_M

    def _spot_for(self, t: MoverType, room=None, fixed=None) -> np.ndarray:
        """A start pose clear of static geometry and of the movers placed so far."""
        placed = [(m.pose[:2], m.type.footprint.bounding_radius()) for m in self.movers]
        r = t.footprint.bounding_radius()
        for attempt in range(300):
            if fixed is not None and attempt == 0:
                pose = np.array(fixed, float)
            else:
                rm = room or self.rooms[self.rng.integers(len(self.rooms))]
                xy = self._sample_free(rm, self.inflation(t))
                pose = np.array([xy[0], xy[1], self.rng.uniform(-np.pi, np.pi)])
            if all(np.hypot(*(pose[:2] - p)) >= r + q + SPAWN_GAP_M for p, q in placed) \
                    and self.planner_for(self.inflation(t)).is_free(pose[:2])[0]:
                return pose
        where = room.name if room is not None else ", ".join(r.name for r in self.rooms)
        raise PlacementError(f"world {self.spec.name!r}: no room to place a {t.name} in room(s) {where} "
                             f"(already {len(self.movers)} movers)")

    def _place_parked_robots(self, extra_polys, extra_circles) -> None:
        types = sorted(ROBOT_TYPES)
        for k in range(self.n_parked):
            t = robot_type(types[self.rng.integers(len(types))])
            pose = self._spot_for(t)
            oid = self._new_object(f"parked_{t.prefix}_{k}", HitKind.ROBOT, t.name, t.name, t.height_m)
            fp = t.footprint
            c, s = np.cos(pose[2]), np.sin(pose[2])
            if fp.is_circle:
                extra_circles.append(((pose[:2].copy(), fp.radius), oid))
            else:
                extra_polys.append((fp.vertices() @ np.array([[c, s], [-s, c]]) + pose[:2], oid))
            self._set_nav_shapes(extra_polys, extra_circles)

    def _build_static_index(self, polys, circles) -> None:
        for shape in static_shapes(self.space.static_body, [p for p, _ in polys], [c for c, _ in circles]):
            self.space.add(shape)
        # The index of the bare map is the same every episode: build it once.
        bare_map = not (self.n_unmapped or self.n_parked)
        if bare_map and self._map_index is not None:
            self.static_index = self._map_index
            return
        segs = np.vstack([polygon_edges(p) for p, _ in polys]) if polys else np.zeros((0, 4))
        seg_obj = np.concatenate([np.full(len(p), oid) for p, oid in polys]) if polys else np.zeros(0)
        circ = np.array([[c[0], c[1], r] for (c, r), _ in circles]).reshape(-1, 3)
        circ_obj = np.array([oid for _, oid in circles])
        self.static_index = StaticIndex.build(segs, seg_obj, circ, circ_obj)
        if bare_map:
            self._map_index = self.static_index

    def _add_mover(self, mover: Mover) -> None:
        self.space.add(mover.body, mover.shape)
        self.movers.append(mover)
        if self.autopilot or not isinstance(mover, Robot):
            mover.navigator = Navigator(self.planner_for(self.inflation(mover.type)),
                                        [r.polygon() for r in self.rooms], mover.type.max_speed_mps,
                                        mover.type.footprint.bounding_radius())

    def _place_fleet(self) -> None:
        room_names = {r.name for r in self.rooms}
        spawns = [s for s in self.spec.spawns if not s.room or s.room in room_names]
        for i, (t, name) in enumerate(zip(self.fleet_types, self.robot_names)):
            fixed = spawns[i].pose if i < len(spawns) else None
            pose = self._spot_for(t, fixed=fixed)
            oid = self._new_object(name, HitKind.ROBOT, t.name, t.name, t.height_m)
            timing = self.config.field.timing if self.config.field is not None else None
            scanners = [Scanner(f"{name}/{m.name}", m, oid, self.config.scanner, self.config.realism,
                                timing.sweep_s if timing is not None else None) for m in t.scanners]
            robot = Robot(oid, name, t, pose, oid + 1, scanners, self.config.odometry, self.autopilot)
            self._add_mover(robot)
            self.robots.append(robot)

    def _place_obstacles(self) -> None:
        for k, t in enumerate(self.obstacle_types):
            pose = self._spot_for(t)
            oid = self._new_object(f"{t.prefix}_{k}", HitKind.OBSTACLE, t.name, height_m=t.height_m)
            self._add_mover(Mover(oid, f"{t.prefix}_{k}", t, pose, oid + 1))

    def _collect_local_primitives(self):
        segs, seg_owner, circ, circ_owner = [], [], [], []
        for i, m in enumerate(self.movers):
            s, c = m.local_primitives()
            segs.append(s)
            seg_owner.append(np.full(len(s), i))
            circ.append(c)
            circ_owner.append(np.full(len(c), i))
        cat = lambda a, shape: np.concatenate(a) if a else np.zeros(shape)  # noqa: E731
        seg_owner, circ_owner = cat(seg_owner, 0).astype(np.int64), cat(circ_owner, 0).astype(np.int64)
        return dict(segs=cat(segs, (0, 4)), seg_owner=seg_owner, circ=cat(circ, (0, 3)), circ_owner=circ_owner,
                    seg_range=_ranges(seg_owner, len(self.movers)), circ_range=_ranges(circ_owner, len(self.movers)),
                    obj=np.array([m.id for m in self.movers], np.int32),
                    radius=np.array([m.type.footprint.bounding_radius() for m in self.movers]))

    # ------------------------------------------------------------------- step ----
    @property
    def period_s(self) -> float:
        return self.config.period_s

    @property
    def localizer(self) -> PoseSource:
        """The pose source (the name it had before ``pose_source``)."""
        return self.pose_source

    def robot(self, name: str) -> Robot:
        for r in self.robots:
            if r.name == name:
                return r
        raise UnknownName(f"no robot {name!r}; robots: {', '.join(self.robot_names)}")

    def step(self, commands: Mapping[str, Sequence[float]] | None = None) -> dict[str, RobotObservation]:
        """Advance one control period.

        ``commands`` maps robot names to (vx, vy, omega) in the robot frame (m/s, rad/s),
        limited to the robot's top speed and yaw rate; robots without a command follow
        the autopilot (or stop when ``autopilot=False``). NaN/inf or misshaped commands
        raise ValueError naming the robot.
        """
        t0 = wallclock.perf_counter()
        commands = dict(commands or {})
        unknown = set(commands) - set(self.robot_names)
        if unknown:
            raise UnknownName(f"unknown robot(s) {sorted(unknown)}; robots: {', '.join(self.robot_names)}")
        checked = {n: validate_command(n, c) for n, c in commands.items()}
        before = self.mover_poses()
        radii = self._dyn_local["radius"]
        # the movers the autopilot drives yield to those near them (none to find where all are commanded)
        driven = any(m.navigator is not None and m.name not in checked for m in self.movers)
        near = nearby_movers(before[:, :2], radii) if driven else None
        for i, m in enumerate(self.movers):
            if m.name in checked:
                m.set_command(checked[m.name])
            elif m.navigator is not None:
                m.set_command(m.navigator.command(before[i], self.time, self.rng, before[near[i], :2], radii[near[i]]))
            else:
                m.set_command(np.zeros(3))
        t_nav = wallclock.perf_counter()
        self.times.add("autopilot", t_nav - t0)
        start = {m.name: before[i] for i, m in enumerate(self.movers)}
        dt = self.period_s / self.config.substeps
        for _ in range(self.config.substeps):
            for m in self.movers:
                m.apply_drive(dt)
            self.space.step(dt)
        self.steps += 1
        self.time = self.steps * self.period_s
        self._last_poses = start
        self.times.add("physics", wallclock.perf_counter() - t_nav)
        self.observations = self._observe({r.name: start[r.name] for r in self.robots})
        t1 = wallclock.perf_counter()
        for hook in self.observation_hooks:
            hook(self, self.observations)
        t2 = wallclock.perf_counter()
        self.times.add("hooks", t2 - t1)
        self.times.add("step", t2 - t0)
        return self.observations

    def _observe(self, start_poses: Mapping[str, np.ndarray], first: bool = False) -> dict[str, RobotObservation]:
        now = self.mover_poses()
        t0 = wallclock.perf_counter()
        results = iter(self.scan(start_poses, now))
        self.times.add("scans", wallclock.perf_counter() - t0)
        out = {}
        for r in self.robots:
            scans, truths = zip(*[next(results) for _ in r.scanners])
            odo = r.odometry.measure(start_poses[r.name], now[self._index[r.name]], self.time, self.rng,
                                     self.period_s)
            obs = RobotObservation(r.name, scans, truths, r.mounts, odo)
            t0 = wallclock.perf_counter()
            obs.estimate = self._estimates[r.name] if first else self.pose_source.step(r, obs)
            self.times.add("pose", wallclock.perf_counter() - t0)
            out[r.name] = obs
        return out

    def scan(self, start_poses: Mapping[str, np.ndarray] | None = None,
             poses: np.ndarray | None = None) -> list[tuple[Scan, ScanTruth]]:
        """Every scanner of every robot scans once at the current instant (robot order,
        then mount order); ``start_poses`` (robot poses one period ago) matter only for
        motion distortion; ``poses`` are the movers' current poses if already known.
        Does not advance time or odometry."""
        if not self._scanner_array.scanners:
            return []
        start_poses = start_poses or self._last_poses
        now = self.mover_poses() if poses is None else poses
        dyn = self.dynamic_geometry(now)
        p0 = np.array([start_poses[r.name] for r in self.robots for _ in r.scanners])
        p1 = now[self._scanner_owner]
        return self._scanner_array.scan(p0, p1, lambda rays: cast_sweeps(self.static_index, dyn, self.obj_height, rays),
                                        self.obj_kind, self.time, self.rng)

    def dynamic_geometry(self, poses: np.ndarray | None = None) -> DynamicGeometry:
        """World-frame footprints of all movers at ``poses`` ((M, 3), default: now)."""
        d = self._dyn_local
        if poses is None:
            poses = np.array([m.pose for m in self.movers]).reshape(-1, 3)
        if len(self.movers) == 0:
            return DynamicGeometry.empty()
        poses = np.ascontiguousarray(poses, np.float64)
        ws, wc, bound = _place_primitives(poses, np.cos(poses[:, 2]), np.sin(poses[:, 2]), d["segs"], d["seg_owner"],
                                          d["circ"], d["circ_owner"], d["radius"])
        return DynamicGeometry(ws, wc, d["obj"], bound, d["seg_range"], d["circ_range"])

    # ---------------------------------------------------------------- queries ----
    def mover_poses(self) -> np.ndarray:
        """(M, 3) true poses of all movers in ``map``, in ``movers`` order."""
        out = np.empty((len(self.movers), 3))
        for i, m in enumerate(self.movers):
            p = m.body.position
            out[i, 0], out[i, 1] = p.x, p.y
            out[i, 2] = (m.body.angle + np.pi) % (2 * np.pi) - np.pi
        return out

    def true_pose_at(self, name: str, stamp: float) -> np.ndarray:
        """Robot ``name``'s true pose at ``stamp``, within the last period (constant
        velocity between its start and now): the truth for an estimate with a stamp."""
        now = self.robot(name).pose
        start = self._last_poses[name]
        frac = 1.0 - (self.time - stamp) / self.period_s
        if not -1e-9 <= frac <= 1.0 + 1e-9:
            raise ValueError(f"true_pose_at: stamp {stamp} is outside the last period "
                             f"[{self.time - self.period_s}, {self.time}]")
        return compose(start, frac * relative_pose(start, now))

    def estimate_error(self, name: str, estimate) -> np.ndarray:
        """``estimate``'s pose error (dx, dy, dyaw) against robot ``name``'s truth at its
        stamp (:meth:`true_pose_at`; now if it has none): for scoring only."""
        truth = self.robot(name).pose if estimate.stamp is None else self.true_pose_at(name, estimate.stamp)
        return pose_error(estimate.pose, truth)

    def poses(self) -> dict[str, np.ndarray]:
        """True poses (x, y, yaw) in ``map`` of every mover, by name."""
        return {m.name: m.pose for m in self.movers}


@nb.njit(cache=True)
def _place_primitives(poses, c, s, segs, seg_owner, circ, circ_owner, radius):
    """Body-frame segments and circles of the movers -> ``map`` at ``poses`` (cos and sin
    of the yaws given), and each mover's bounding circle (padded by 1e-9 m)."""
    ws = np.empty_like(segs)
    for k in range(segs.shape[0]):
        o = seg_owner[k]
        for a in (0, 2):
            ws[k, a] = poses[o, 0] + c[o] * segs[k, a] - s[o] * segs[k, a + 1]
            ws[k, a + 1] = poses[o, 1] + s[o] * segs[k, a] + c[o] * segs[k, a + 1]
    wc = np.empty_like(circ)
    for k in range(circ.shape[0]):
        o = circ_owner[k]
        wc[k, 0] = poses[o, 0] + c[o] * circ[k, 0] - s[o] * circ[k, 1]
        wc[k, 1] = poses[o, 1] + s[o] * circ[k, 0] + c[o] * circ[k, 1]
        wc[k, 2] = circ[k, 2]
    bound = np.empty((poses.shape[0], 3))
    for o in range(poses.shape[0]):
        bound[o, 0], bound[o, 1], bound[o, 2] = poses[o, 0], poses[o, 1], radius[o] + 1e-9
    return ws, wc, bound


def _ranges(owner: np.ndarray, n: int) -> np.ndarray:
    """[start, end) of each owner's rows in an owner-sorted array -> (n, 2) int64."""
    start = np.searchsorted(owner, np.arange(n), side="left")
    end = np.searchsorted(owner, np.arange(n), side="right")
    return np.stack([start, end], axis=1).astype(np.int64)
