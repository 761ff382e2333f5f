"""Things in the world: the object table, pymunk bodies and the omnidirectional drive.

Every object (a static map entry, an unmapped box, a robot, a cart) has an integer id
that indexes :attr:`World.objects`; scans report these ids in their truth.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pymunk
import pymunk.autogeometry

from fleetsim.core.scan import HitKind, Mount

from fleetsim.sim.movers import MoverType
from fleetsim.sim.odometry import Odometry


@dataclass(frozen=True)
class ObjectInfo:
    """One row of the object table."""

    id: int
    name: str                 # "map:rack_12", "unmapped_3", "cob_0", "person_1", ...
    kind: HitKind             # what a beam that hits it reports
    category: str             # the world entry's kind ("rack", "column") or the mover type
    robot_type: str = ""      # robots only: the catalogue name ("cob", "raw", ...)
    height_m: float = 1.0


def validate_command(name: str, cmd) -> np.ndarray:
    """A velocity command (vx, vy, omega) in the robot frame as float64 (3,), or ValueError."""
    a = np.asarray(cmd)
    if a.shape != (3,):
        raise ValueError(f"{name}: command must have shape (3,) = (vx, vy, omega), got shape {a.shape}")
    if not np.issubdtype(a.dtype, np.number) or np.issubdtype(a.dtype, np.complexfloating):
        raise ValueError(f"{name}: command must be real numbers, got dtype {a.dtype}")
    a = a.astype(np.float64)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: command must be finite, got {a.tolist()}")
    return a


class Mover:
    """A self-driving body with omnidirectional velocity control.

    Commands (robot frame) are limited to the type's top speed (norm of vx, vy) and yaw
    rate — the documented limits, the only clipping anywhere — and reached under its
    linear and angular acceleration limits.
    """

    def __init__(self, obj_id: int, name: str, mtype: MoverType, pose, group: int):
        self.id = obj_id
        self.name = name
        self.type = mtype
        fp = mtype.footprint
        if fp.is_circle:
            moment = pymunk.moment_for_circle(mtype.mass_kg, 0, fp.radius)
        else:
            moment = pymunk.moment_for_poly(mtype.mass_kg, fp.polygon)
        self.body = pymunk.Body(mtype.mass_kg, moment)
        self.body.position = (float(pose[0]), float(pose[1]))
        self.body.angle = float(pose[2])
        shape = pymunk.Circle(self.body, fp.radius) if fp.is_circle else pymunk.Poly(self.body, fp.polygon)
        shape.friction = 0.3
        shape.elasticity = 0.0
        shape.filter = pymunk.ShapeFilter(group=group)
        self.shape = shape
        self.command = (0.0, 0.0, 0.0)
        self.navigator = None

    @property
    def pose(self) -> np.ndarray:
        p = self.body.position
        return np.array([p.x, p.y, (self.body.angle + math.pi) % (2 * math.pi) - math.pi])

    def set_command(self, cmd: np.ndarray) -> None:
        t = self.type
        vx, vy, w = float(cmd[0]), float(cmd[1]), float(cmd[2])
        v = math.hypot(vx, vy)
        scale = min(1.0, t.max_speed_mps / v) if v > 0 else 1.0
        self.command = (vx * scale, vy * scale, min(max(w, -t.max_yaw_rate_rps), t.max_yaw_rate_rps))

    def apply_drive(self, dt: float) -> None:
        """Move the body's velocity toward the command within the acceleration limits.

        Called every physics sub-step; plain floats, since numpy's per-call overhead
        dominates on 2-vectors."""
        t = self.type
        b = self.body
        c, s = math.cos(b.angle), math.sin(b.angle)
        vx, vy, w = self.command
        vel = b.velocity
        dvx = c * vx - s * vy - vel.x
        dvy = s * vx + c * vy - vel.y
        n = math.hypot(dvx, dvy)
        limit = t.max_accel_mps2 * dt
        if n > limit:
            dvx *= limit / n
            dvy *= limit / n
        b.velocity = (vel.x + dvx, vel.y + dvy)
        dw_max = t.max_yaw_accel_rps2 * dt
        b.angular_velocity += min(max(w - b.angular_velocity, -dw_max), dw_max)

    def local_primitives(self) -> tuple[np.ndarray, np.ndarray]:
        """Footprint in the body frame: segments (k, 4) and circles (j, 3)."""
        fp = self.type.footprint
        if fp.is_circle:
            return np.zeros((0, 4)), np.array([[0.0, 0.0, fp.radius]])
        v = fp.vertices()
        return np.hstack([v, np.roll(v, -1, axis=0)]), np.zeros((0, 3))


class Robot(Mover):
    """A fleet member: a mover with scanners and odometry."""

    def __init__(self, obj_id, name, mtype, pose, group, scanners, odometry_noise, autopilot):
        super().__init__(obj_id, name, mtype, pose, group)
        self.scanners = scanners
        self.odometry = Odometry(odometry_noise)
        self.autopilot = autopilot
        self.mounts = tuple(Mount(s.mount.x, s.mount.y, s.mount.yaw) for s in scanners)

    def frame(self, child: str = "base_link") -> str:
        """REP 105 frame name, e.g. ``cob_0/base_link``."""
        return f"{self.name}/{child}"


def static_shapes(space_body: pymunk.Body, polygons, circles) -> list[pymunk.Shape]:
    """pymunk shapes for static outlines (non-convex polygons are decomposed)."""
    shapes = []
    for pts in polygons:
        pieces = [pts] if _is_convex(pts) else [np.array(p)[:-1] for p in pymunk.autogeometry.convex_decomposition(
            [tuple(p) for p in pts] + [tuple(pts[0])], 1e-6)]
        for piece in pieces:
            shapes.append(pymunk.Poly(space_body, [tuple(map(float, p)) for p in piece]))
    for c, r in circles:
        shapes.append(pymunk.Circle(space_body, float(r), (float(c[0]), float(c[1]))))
    for s in shapes:
        s.friction = 0.3
    return shapes


def _is_convex(pts: np.ndarray) -> bool:
    d = np.roll(pts, -1, axis=0) - pts
    cross = d[:, 0] * np.roll(d[:, 1], -1) - d[:, 1] * np.roll(d[:, 0], -1)
    return bool(np.all(cross >= -1e-12) or np.all(cross <= 1e-12))
