"""ROS messages to and from fleetsim data, for ROS 1 and ROS 2 alike.

:class:`Messages` builds ``sensor_msgs/LaserScan``, ``nav_msgs/Odometry``,
``geometry_msgs/PoseWithCovarianceStamped``, ``nav_msgs/OccupancyGrid`` and ``tf2_msgs/TFMessage`` objects of the
``rosbags`` type store of one ROS generation (ROS 1 headers carry ``seq``); the ``*_from_msg``
functions read any such message back, whichever generation it came from. Stamps are seconds
(float) here and ``(sec, nanosec)`` in messages, rounded to whole nanoseconds. Poses are
planar ``(x, y, yaw)``; a 3x3 pose covariance sits in the (x, y, yaw) rows and columns
(0, 1, 5) of the 6x6 ROS covariance.
"""
from __future__ import annotations

import math
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from fleetsim.core.errors import UsageError

if TYPE_CHECKING:
    from fleetsim.core.occupancy import OccupancyGrid
    from fleetsim.core.scan import Scan

LASER_SCAN = "sensor_msgs/msg/LaserScan"
ODOMETRY = "nav_msgs/msg/Odometry"
POSE_COV = "geometry_msgs/msg/PoseWithCovarianceStamped"
POSE = "geometry_msgs/msg/PoseStamped"
TF = "tf2_msgs/msg/TFMessage"
OCCUPANCY_GRID = "nav_msgs/msg/OccupancyGrid"
# A map message's cell values are occupancy probabilities in percent (-1 unknown); a cell at or
# above OCCUPIED_PERCENT is occupied, at or below FREE_PERCENT free, anything between unknown
# (ROS map_server's default thresholds, 0.65 and 0.25; a trinary map's 100 / 0 / -1 pass as they are).
OCCUPIED_PERCENT = 65
FREE_PERCENT = 25
POSE_TYPES = (POSE_COV, POSE, ODOMETRY)
_XYYAW = (0, 1, 5)   # rows/columns of x, y, yaw in a 6x6 ROS covariance
ANGLE_TOLERANCE = 0.5  # angle_max may miss angle_min + (n-1)*increment by this many increments


class BagError(UsageError):
    """A bag that cannot be used as it is; the message names the bag or topic and stamp."""


def require_rosbags():
    """The ``rosbags`` package, or an ImportError that names the extra to install."""
    try:
        import rosbags
    except ImportError:
        raise ImportError("ROS bag support needs the optional dependency 'rosbags': "
                          "pip install fleetsim[ros]") from None
    return rosbags


@lru_cache(maxsize=2)
def typestore(ros1: bool):
    """The message type store: ROS 1 noetic (plus ``tf2_msgs/TFMessage``) or ROS 2 humble."""
    require_rosbags()
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore
    if not ros1:
        return get_typestore(Stores.ROS2_HUMBLE)
    store = get_typestore(Stores.ROS1_NOETIC)
    store.register(get_types_from_msg("geometry_msgs/TransformStamped[] transforms", TF))
    return store


def to_ns(t: float) -> int:
    return int(round(t * 1e9))


def stamp_of(msg) -> float:
    """Header stamp of ``msg`` in seconds."""
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


def yaw_quaternion(yaw: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of a rotation by ``yaw`` about z."""
    return 0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw)


def rotation_matrix(q) -> np.ndarray:
    """3x3 rotation of a (possibly unnormalised) ``geometry_msgs/Quaternion``."""
    x, y, z, w = q.x, q.y, q.z, q.w
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if not n > 0:
        raise ValueError(f"zero quaternion {(x, y, z, w)}")
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def quaternion_yaw(q) -> float:
    """Heading of a quaternion: the angle of its rotated x axis in the x-y plane."""
    x, y, z, w = q.x, q.y, q.z, q.w
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


class Messages:
    """Message objects of one ROS generation (``ros1`` True: noetic, else ROS 2 humble)."""

    def __init__(self, ros1: bool):
        self.ros1 = ros1
        self.store = typestore(ros1)
        self.T = self.store.types

    def serialize(self, msg, msgtype: str) -> bytes:
        return self.store.serialize_ros1(msg, msgtype) if self.ros1 else self.store.serialize_cdr(msg, msgtype)

    def time(self, t: float):
        ns = to_ns(t)
        if ns < 0:
            raise ValueError(f"stamp {t!r} s is before the time origin (ROS times are >= 0)")
        return self.T["builtin_interfaces/msg/Time"](sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)

    def header(self, t: float, frame_id: str, seq: int = 0):
        H = self.T["std_msgs/msg/Header"]
        return H(seq=seq, stamp=self.time(t), frame_id=frame_id) if self.ros1 else \
            H(stamp=self.time(t), frame_id=frame_id)

    def laser_scan(self, scan: Scan, seq: int = 0):
        """``sensor_msgs/LaserScan`` of ``scan`` (no intensities)."""
        return self.T[LASER_SCAN](
            header=self.header(scan.stamp, scan.frame_id, seq), angle_min=float(scan.angle_min),
            angle_max=float(scan.angle_max), angle_increment=float(scan.angle_increment),
            time_increment=float(scan.time_increment), scan_time=float(scan.scan_time),
            range_min=float(scan.range_min), range_max=float(scan.range_max),
            ranges=np.asarray(scan.ranges, np.float32), intensities=np.zeros(0, np.float32))

    def pose(self, x: float, y: float, yaw: float):
        T = self.T
        return T["geometry_msgs/msg/Pose"](position=T["geometry_msgs/msg/Point"](x=float(x), y=float(y), z=0.0),
                                           orientation=T["geometry_msgs/msg/Quaternion"](*yaw_quaternion(yaw)))

    def pose_with_covariance(self, t: float, frame_id: str, pose, covariance, seq: int = 0):
        """``geometry_msgs/PoseWithCovarianceStamped``; ``covariance`` (3, 3) over (x, y, yaw)."""
        return self.T[POSE_COV](header=self.header(t, frame_id, seq), pose=self.T["geometry_msgs/msg/PoseWithCovariance"](
            pose=self.pose(*pose), covariance=embed_covariance(covariance)))

    def odometry(self, t: float, frame_id: str, child_frame_id: str, pose, twist, seq: int = 0):
        """``nav_msgs/Odometry``: ``pose`` (x, y, yaw) in ``frame_id``, ``twist`` (vx, vy, omega)
        in ``child_frame_id``; covariances zero (not estimated)."""
        T = self.T
        v = T["geometry_msgs/msg/Vector3"]
        twist_msg = T["geometry_msgs/msg/Twist"](linear=v(x=float(twist[0]), y=float(twist[1]), z=0.0),
                                                 angular=v(x=0.0, y=0.0, z=float(twist[2])))
        return T[ODOMETRY](header=self.header(t, frame_id, seq), child_frame_id=child_frame_id,
                           pose=T["geometry_msgs/msg/PoseWithCovariance"](pose=self.pose(*pose),
                                                                          covariance=np.zeros(36)),
                           twist=T["geometry_msgs/msg/TwistWithCovariance"](twist=twist_msg, covariance=np.zeros(36)))

    def occupancy_grid(self, t: float, frame_id: str, grid: "OccupancyGrid"):
        """``nav_msgs/OccupancyGrid`` of ``grid`` (rows along y from its origin, no rotation)."""
        T = self.T
        rows, cols = grid.shape
        info = T["nav_msgs/msg/MapMetaData"](map_load_time=self.time(t), resolution=float(grid.resolution),
                                             width=int(cols), height=int(rows), origin=self.pose(*grid.origin, 0.0))
        return T[OCCUPANCY_GRID](header=self.header(t, frame_id), info=info,
                                 data=np.ascontiguousarray(grid.data, np.int8).ravel())

    def tf(self, transforms) -> object:
        """``tf2_msgs/TFMessage`` of ``(t, parent, child, (x, y, yaw))`` planar transforms."""
        T = self.T
        out = []
        for t, parent, child, (x, y, yaw) in transforms:
            tr = T["geometry_msgs/msg/Transform"](translation=T["geometry_msgs/msg/Vector3"](x=float(x), y=float(y), z=0.0),
                                                  rotation=T["geometry_msgs/msg/Quaternion"](*yaw_quaternion(yaw)))
            out.append(T["geometry_msgs/msg/TransformStamped"](header=self.header(t, parent), child_frame_id=child,
                                                               transform=tr))
        return T[TF](transforms=out)


def embed_covariance(cov3) -> np.ndarray:
    """A (3, 3) (x, y, yaw) covariance as the row-major 6x6 ROS covariance (36,)."""
    out = np.zeros((6, 6))
    out[np.ix_(_XYYAW, _XYYAW)] = np.asarray(cov3, float)
    return out.ravel()


def scan_from_msg(msg, topic: str) -> Scan:
    """A :class:`~fleetsim.core.scan.Scan` of a ``sensor_msgs/LaserScan``, beams counter-clockwise.

    A clockwise scanner (negative ``angle_increment``) is reversed. Raises :class:`BagError`
    naming ``topic`` and the stamp when ``angle_max`` disagrees with ``angle_min + (n - 1) *
    angle_increment`` by more than half an increment, or the fields are otherwise unusable.
    """
    from fleetsim.core.scan import Scan   # its numba kernels load with the first scan, not with the CLI
    t = stamp_of(msg)
    r = np.asarray(msg.ranges, np.float32)
    inc, a0 = float(msg.angle_increment), float(msg.angle_min)
    where = f"topic {topic!r}, stamp {t:.9f}"
    if len(r) == 0:
        raise BagError(f"{where}: LaserScan with no ranges")
    if inc == 0 or not math.isfinite(inc):
        raise BagError(f"{where}: angle_increment is {inc!r}")
    expected = a0 + (len(r) - 1) * inc
    if abs(float(msg.angle_max) - expected) > ANGLE_TOLERANCE * abs(inc):
        raise BagError(f"{where}: inconsistent scan geometry: {len(r)} ranges from angle_min {a0:.6f} in steps "
                       f"of {inc:.6f} end at {expected:.6f} rad, but angle_max is {float(msg.angle_max):.6f}")
    if inc < 0:
        r, a0, inc = r[::-1].copy(), expected, -inc
    try:
        return Scan(msg.header.frame_id, t, a0, inc, r, float(msg.range_min), float(msg.range_max),
                    float(msg.time_increment), float(msg.scan_time))
    except ValueError as err:
        raise BagError(f"{where}: {err}") from None


def pose_from_msg(msg, msgtype: str) -> tuple[np.ndarray, np.ndarray | None, str]:
    """``(x, y, yaw)``, its (3, 3) covariance (None for PoseStamped) and the frame of a
    PoseWithCovarianceStamped, PoseStamped or Odometry message."""
    if msgtype == POSE:
        pose, cov = msg.pose, None
    else:
        pose = msg.pose.pose
        cov = np.asarray(msg.pose.covariance, float).reshape(6, 6)[np.ix_(_XYYAW, _XYYAW)]
    xy = np.array([pose.position.x, pose.position.y, quaternion_yaw(pose.orientation)])
    return xy, cov, msg.header.frame_id


def transforms_from_msg(msg):
    """``(stamp, parent, child, R (3, 3), t (3,))`` per transform of a TFMessage."""
    for tr in msg.transforms:
        v = tr.transform.translation
        try:
            R = rotation_matrix(tr.transform.rotation)
        except ValueError as err:
            raise BagError(f"transform {tr.header.frame_id!r} -> {tr.child_frame_id!r} at stamp "
                           f"{stamp_of(tr):.9f}: {err}") from None
        yield stamp_of(tr), tr.header.frame_id, tr.child_frame_id, R, np.array([v.x, v.y, v.z])


def grid_from_msg(msg, topic: str) -> "OccupancyGrid":
    """The :class:`~fleetsim.core.occupancy.OccupancyGrid` of a ``nav_msgs/OccupancyGrid``
    (values by :data:`OCCUPIED_PERCENT` / :data:`FREE_PERCENT`; the float32 resolution as its
    shortest decimal, 0.05 for 0.05). Raises :class:`BagError` naming ``topic`` for a rotated
    origin, a size that disagrees with the data, or values outside -1..100."""
    from fleetsim.core.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
    info = msg.info
    where = f"topic {topic!r}, stamp {stamp_of(msg):.9f}"
    yaw = quaternion_yaw(info.origin.orientation)
    if abs(yaw) > 1e-9:
        raise BagError(f"{where}: a map with a rotated origin (yaw {yaw:g} rad) is not supported")
    data = np.asarray(msg.data, np.int8)
    if info.width == 0 or info.height == 0 or data.size != info.width * info.height:
        raise BagError(f"{where}: the map is {info.width} x {info.height} cells but holds {data.size} values")
    if ((data < -1) | (data > 100)).any():
        raise BagError(f"{where}: map values must lie in -1..100 (unknown, occupancy in percent)")
    resolution = float(np.format_float_positional(np.float32(info.resolution), unique=True, trim="0"))
    if not resolution > 0:
        raise BagError(f"{where}: map resolution {resolution!r} must be > 0")
    cells = np.full(data.shape, UNKNOWN, np.int8)
    cells[(data >= 0) & (data <= FREE_PERCENT)] = FREE
    cells[data >= OCCUPIED_PERCENT] = OCCUPIED
    return OccupancyGrid(cells.reshape(info.height, info.width), resolution,
                         (float(info.origin.position.x), float(info.origin.position.y)))
