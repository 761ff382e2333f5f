"""``fleetsim detect``: the online detector on the LaserScan topics of a ROS bag.

The scan topics are read and checked (one frame and one beam geometry per topic, stamps
strictly increasing, no gap over ``max_gap_s``), the scanners' static transforms come from
``/tf_static`` (the base frame is the root of their static chains; an upside-down scanner
is mirrored), and the scans of the first topic are joined by the nearest scan of every
other topic (within ``max_skew_s``) and fused into the 360° scan of the simulator
(:func:`fleetsim.localization.fuse_scans`, 720 bins in the base frame). Scans of the first topic
before or after the span all topics cover are skipped; a missing partner inside it is an
error. The observer's map pose at each fused stamp comes from a pose topic
(PoseWithCovarianceStamped, PoseStamped or Odometry; interpolated, taken as the base
frame's pose) or from tf (``map`` -> base frame), or is None; scans before the first or
after the last pose are skipped too. Each fused scan goes to ``detector.step(scan, pose, stamp)``.

The detector is CLS-POINTS where the robot's static map is known (``--map``, or the bag's
``nav_msgs/OccupancyGrid`` topic) and geom without a map where none is, unless a model is
named; one line says which and why. A detector that reads one scan at a time runs at any scan
rate; one whose input spans several scans is refused at a rate its weights were not trained at
(:mod:`fleetsim.data.scan_rate`).

Hypotheses are written as JSON (a list of ``{stamp, frame_id, class, x, y, covariance,
confidence}``, positions in metres in the base frame, covariance 2x2 in m²) and, on request,
as a bag with one ``geometry_msgs/PoseWithCovarianceStamped`` per hypothesis on
``/detections/<class>`` (position only: a hypothesis' heading, where the detector gives one,
is not written, and the yaw variance is ``UNKNOWN_YAW_VARIANCE``; the confidence has no field
there and stays in the JSON).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fleetsim.core.errors import OutputExists, UsageError
from fleetsim.data.scan_rate import BAG_RATE_TOLERANCE, check_scan_rate
from fleetsim.core.scan import Scan
from fleetsim.localization import fuse_scans
from fleetsim.core.pose import wrap_angle

from fleetsim.ros.bagio import BagReader, BagWriter
from fleetsim.ros.model_choice import check_model, choose_model
from fleetsim.ros.msgs import (LASER_SCAN, OCCUPANCY_GRID, POSE_COV, POSE_TYPES, TF, BagError, grid_from_msg,
                               pose_from_msg, scan_from_msg, stamp_of, transforms_from_msg)
from fleetsim.ros.tf import SensorMount, TfTree

UNKNOWN_YAW_VARIANCE = 1e6   # rad², the written pose carries no heading


@dataclass(frozen=True)
class DetectConfig:
    """Checks on the input streams.

    max_gap_s : a larger step between consecutive stamps of one topic is a time jump (s).
    max_skew_s : how far another scanner's stamp may be from the first topic's (s);
        None: half the first topic's median scan period.
    tf_target : the fixed frame of poses looked up in tf (REP 105 ``map``).
    """

    max_gap_s: float = 1.0
    max_skew_s: float | None = None
    tf_target: str = "map"

    def __post_init__(self):
        if not self.max_gap_s > 0:
            raise UsageError(f"max_gap_s must be > 0, got {self.max_gap_s!r}")
        if self.max_skew_s is not None and not self.max_skew_s >= 0:
            raise UsageError(f"max_skew_s must be >= 0, got {self.max_skew_s!r}")


def find_map(bag: BagReader, map_yaml: str | Path | None = None, map_topic: str | None = None):
    """The robot's static map and where it came from: ``(grid, source)``, ``(None, None)``
    where there is none. ``map_yaml`` (a ROS map_server YAML) first; else ``map_topic``; else
    the bag's one ``nav_msgs/OccupancyGrid`` topic (``/map`` among several). A topic's last
    message is the map (a SLAM map grows while it is recorded)."""
    if map_yaml is not None:
        from fleetsim.worlds.ros_map import load_ros_map
        ros = load_ros_map(map_yaml)
        if ros.yaw != 0:
            raise UsageError(f"--map {map_yaml}: a rotated map origin (yaw {ros.yaw:g} rad) is not supported")
        return ros.grid, f"--map {map_yaml}"
    if map_topic is None:
        found = sorted(topic for topic, msgtype in bag.topics.items() if msgtype == OCCUPANCY_GRID)
        if not found:
            return None, None
        if len(found) > 1 and "/map" not in found:
            raise BagError(f"{bag.path}: several map topics ({', '.join(found)}); choose one with --map-topic")
        map_topic = "/map" if len(found) > 1 else found[0]
    bag.require(map_topic, (OCCUPANCY_GRID,))
    msgs = bag.messages(map_topic)
    if not msgs:
        raise BagError(f"{bag.path}: topic {map_topic!r} has no messages")
    return grid_from_msg(msgs[-1], map_topic), f"topic {map_topic}"


def load_detector(model: str, weights: str, grid=None):
    """The online detector ``model`` with ``weights`` (EKF-trained by default) and the static
    map ``grid`` (an :class:`~fleetsim.core.occupancy.OccupancyGrid` or None) where the model
    reads one (the arguments passed :func:`~fleetsim.ros.model_choice.check_model`)."""
    if model == "cls-points":
        if grid is None:
            raise UsageError("detect --model cls-points needs the robot's map (--map MAP.yaml, or a "
                             "nav_msgs/OccupancyGrid topic in the bag): its map channel marks the returns on "
                             "mapped structure")
        from fleetsim.detector.points.detector import PointsDetector
        return PointsDetector.load(weights, "ekf", occupancy=grid)
    if model == "geom":
        from fleetsim.detector.geom import GeomDetector
        return GeomDetector(occupancy=grid)
    from fleetsim.detector.grids.online import OnlineDetector
    return OnlineDetector.load(weights, model=model, localization="ekf")


def detect_bag(bag_path: str | Path, scan_topics: list[str], out_json: str | Path, *, pose_topic: str | None = None,
               use_tf: bool = False, out_bag: str | Path | None = None, out_format: str = "ros2-sqlite3",
               detector=None, weights: str = "shipped", model: str | None = None,
               map_yaml: str | Path | None = None, map_topic: str | None = None,
               config: DetectConfig = DetectConfig(), allow_rate_mismatch: bool = False, say=None) -> dict:
    """Run a detector over a bag; write the hypotheses (see the module docstring).

    Parameters
    ----------
    bag_path : the input bag (ROS 1 ``.bag`` file or ROS 2 directory).
    scan_topics : LaserScan topics of one robot; the first sets the fused scans' rate.
    out_json : the JSON file to write.
    pose_topic, use_tf : where the observer's map pose comes from (at most one of them).
    out_bag, out_format : also write the hypotheses as a bag at this new path.
    detector : a :class:`~fleetsim.core.detector.Detector`; None loads ``model`` with ``weights``
        (:func:`load_detector`; ``model`` None: :func:`choose_model`, CLS-POINTS where a map is
        known, else geom without a map).
    map_yaml, map_topic : the robot's static map (:func:`find_map`): a ROS map_server YAML, or
        a ``nav_msgs/OccupancyGrid`` topic of the bag (default: its only one, or ``/map``).
    say : called with the one line that names the model chosen and why (when it is loaded here).
    config : :class:`DetectConfig`.
    allow_rate_mismatch : run a detector whose input spans several scans on a bag whose scan
        rate (the fused scans' median stamp step) differs by more than 5% from the rate its
        weights were trained at (:mod:`fleetsim.data.scan_rate`); refused otherwise.

    Returns a summary: fused scans, skipped scans, hypotheses written, malformed ones
    dropped, the base frame, the output paths, the bag's scan rate (``scan_hz``) and the
    weights' (``trained_scan_hz``), the ``model`` run (None for a given ``detector``) and
    where its ``map`` came from (None: no map). Raises :class:`~fleetsim.ros.msgs.BagError`
    naming the topic and stamp for missing topics, wrong message types, inconsistent scan
    geometry, time jumps and missing poses or transforms.
    """
    if not scan_topics:
        raise UsageError("detect: give at least one scan topic")
    if pose_topic and use_tf:
        raise UsageError("detect: take the pose from a pose topic or from tf, not both")
    if out_bag is not None and Path(out_bag).exists():
        raise OutputExists(f"{out_bag}: exists already (bags are never overwritten)")
    has_pose = pose_topic is not None or use_tf
    if detector is None:
        check_model(model, weights, map_yaml is not None or map_topic is not None, has_pose)
    with BagReader(bag_path) as bag:
        for topic in scan_topics:
            bag.require(topic, (LASER_SCAN,))
        map_source = None
        if detector is None:
            grid, map_source = find_map(bag, map_yaml, map_topic)
            model, reads_map, line = choose_model(model, grid, has_pose)
            if not reads_map:
                grid, map_source = None, None
            detector = load_detector(model, weights, grid)
            if say is not None:
                say(line)
        else:
            model = None
        streams = [read_scan_stream(bag, topic, config) for topic in scan_topics]
        tree = read_tf(bag, dynamic=use_tf)
        poses = read_pose_stream(bag, pose_topic, config) if pose_topic else None
    base, mounts = scanner_mounts(tree, scan_topics, streams)
    if poses is not None:
        within = (poses.stamps[0], poses.stamps[-1])
    else:
        within = tree.span(config.tf_target, base) if use_tf else (-math.inf, math.inf)
    fused, skipped = fuse_streams(streams, scan_topics, mounts, base, config, within)
    if not fused:
        raise BagError(f"{bag_path}: no scan of {scan_topics[0]!r} (stamps {streams[0][0].stamp:.9f} to "
                       f"{streams[0][-1].stamp:.9f}) lies where every scan topic and the pose are known "
                       f"(poses from {within[0]:.9f} to {within[1]:.9f})")
    steps = np.diff([s.stamp for s in fused])
    rates = check_scan_rate(detector, 1.0 / float(np.median(steps)) if len(steps) else None, allow_rate_mismatch,
                            rel_tol=BAG_RATE_TOLERANCE, where=f"the bag's {scan_topics[0]!r} scans")
    detector.reset()
    records, malformed = [], 0
    for scan in fused:
        if poses is not None:
            pose = poses.at(scan.stamp)
        elif use_tf:
            pose = tree.planar_pose(config.tf_target, base, scan.stamp)
        else:
            pose = None
        for d in detector.step(scan, pose, scan.stamp):
            if d.problem() is not None:
                malformed += 1
                continue
            records.append({"stamp": scan.stamp, "frame_id": d.frame_id or base, "class": d.cls,
                            "x": float(d.xy[0]), "y": float(d.xy[1]), "covariance": d.covariance.tolist(),
                            "confidence": float(d.confidence),
                            "heading": None if d.heading is None else float(d.heading)})
    Path(out_json).parent.mkdir(parents=True, exist_ok=True)
    Path(out_json).write_text(json.dumps(records, indent=1))
    if out_bag is not None:
        write_detections(records, out_bag, out_format)
    return {"fused_scans": len(fused), "skipped_scans": skipped, "hypotheses": len(records), "malformed": malformed,
            "base_frame": base, "json": str(out_json), "bag": None if out_bag is None else str(out_bag), **rates,
            "model": model, "map": map_source}


def read_scan_stream(bag: BagReader, topic: str, config: DetectConfig) -> list[Scan]:
    """The scans of one topic, checked: one frame and beam geometry, stamps increasing
    without gaps over ``config.max_gap_s``."""
    scans = [scan_from_msg(msg, topic) for msg in bag.messages(topic)]
    if not scans:
        raise BagError(f"{bag.path}: topic {topic!r} has no messages")
    first = scans[0]
    ref = _geometry(first)
    for prev, s in zip(scans, scans[1:]):
        _check_step(topic, prev.stamp, s.stamp, config.max_gap_s)
        geo = _geometry(s)
        if geo != ref:
            diff = [f"{k} {geo[k]!r} (was {ref[k]!r})" for k in ref if geo[k] != ref[k]]
            raise BagError(f"topic {topic!r}, stamp {s.stamp:.9f}: inconsistent scan geometry against the first "
                           f"scan at stamp {first.stamp:.9f}: {', '.join(diff)}")
    return scans


def _geometry(s: Scan) -> dict:
    return {"frame_id": s.frame_id, "beams": len(s.ranges), "angle_min": s.angle_min,
            "angle_increment": s.angle_increment, "range_min": s.range_min, "range_max": s.range_max}


def _check_step(topic: str, t0: float, t1: float, max_gap_s: float) -> None:
    if t1 <= t0:
        raise BagError(f"topic {topic!r}, stamp {t1:.9f}: time jump backwards (the previous message has stamp {t0:.9f})")
    if t1 - t0 > max_gap_s:
        raise BagError(f"topic {topic!r}, stamp {t1:.9f}: time jump of {t1 - t0:.3f} s since the previous message "
                       f"(stamp {t0:.9f}); at most {max_gap_s} s allowed")


def read_tf(bag: BagReader, dynamic: bool) -> TfTree:
    """The bag's ``/tf_static`` (and, with ``dynamic``, ``/tf``) transforms."""
    tree = TfTree(str(bag.path))
    if "/tf_static" in bag.topics:
        bag.require("/tf_static", (TF,))
        for msg in bag.messages("/tf_static"):
            for stamp, parent, child, R, t in transforms_from_msg(msg):
                tree.add(stamp, parent, child, R, t, static=True)
    if dynamic:
        bag.require("/tf", (TF,))
        for msg in bag.messages("/tf"):
            for stamp, parent, child, R, t in transforms_from_msg(msg):
                tree.add(stamp, parent, child, R, t, static=False)
    return tree


def scanner_mounts(tree: TfTree, topics: list[str], streams: list[list[Scan]]) -> tuple[str, list[SensorMount]]:
    """The common base frame of the scanners and each scanner's mount in it."""
    found = [tree.mount(scans[0].frame_id) for scans in streams]
    bases = {b for b, _ in found}
    if len(bases) > 1:
        chains = ", ".join(f"{t} ({s[0].frame_id}) -> {b}" for t, s, (b, _) in zip(topics, streams, found))
        raise BagError(f"the scanners' frames reach different base frames through /tf_static: {chains}; fusing "
                       "them needs their static transforms to one base frame")
    return found[0][0], [m for _, m in found]


def fuse_streams(streams: list[list[Scan]], topics: list[str], mounts: list[SensorMount], base: str,
                 config: DetectConfig, within: tuple[float, float] = (-math.inf, math.inf)) -> tuple[list[Scan], int]:
    """Fused 360° scans at the first topic's rate, and how many of its scans were skipped
    outside the span every topic covers (and outside ``within``: where poses are known)."""
    ref = streams[0]
    stamps = [np.array([s.stamp for s in scans]) for scans in streams]
    tol = config.max_skew_s
    if tol is None:
        tol = 0.5 * float(np.median(np.diff(stamps[0]))) if len(ref) > 1 else math.inf
    lo = max(max(s[0] for s in stamps) - tol, within[0])
    hi = min(min(s[-1] for s in stamps) + tol, within[1])
    out, skipped = [], 0
    for scan in ref:
        if not lo <= scan.stamp <= hi:
            skipped += 1
            continue
        group = [scan]
        for j in range(1, len(streams)):
            i = int(np.argmin(np.abs(stamps[j] - scan.stamp)))
            if abs(stamps[j][i] - scan.stamp) > tol:
                raise BagError(f"topic {topics[j]!r} has no scan within {tol:.4f} s of stamp {scan.stamp:.9f} of "
                               f"{topics[0]!r} (nearest: {stamps[j][i]:.9f})")
            group.append(streams[j][i])
        oriented = [_mirrored(s) if m.flipped else s for s, m in zip(group, mounts)]
        out.append(fuse_scans(oriented, [m.mount for m in mounts], base)[0])
    return out, skipped


def _mirrored(s: Scan) -> Scan:
    """An upside-down scanner's scan as a level one would report it: beam ``i`` at angle
    ``a`` points at ``-a``, so the reversed ranges start at ``-angle_max``."""
    return Scan(s.frame_id, s.stamp, -s.angle_max, s.angle_increment, np.asarray(s.ranges)[::-1].copy(),
                s.range_min, s.range_max, s.time_increment, s.scan_time)


@dataclass(frozen=True, eq=False)
class PoseStream:
    """Poses of one topic: stamps (N,) and (x, y, yaw) (N, 3), interpolated by :meth:`at`."""

    topic: str
    stamps: np.ndarray
    poses: np.ndarray

    def at(self, stamp: float) -> np.ndarray:
        if not self.stamps[0] <= stamp <= self.stamps[-1]:
            raise BagError(f"topic {self.topic!r} has no pose at scan stamp {stamp:.9f} (poses from "
                           f"{self.stamps[0]:.9f} to {self.stamps[-1]:.9f})")
        yaw = np.unwrap(self.poses[:, 2])
        return np.array([np.interp(stamp, self.stamps, self.poses[:, 0]), np.interp(stamp, self.stamps, self.poses[:, 1]),
                         float(wrap_angle(np.interp(stamp, self.stamps, yaw)))])


def read_pose_stream(bag: BagReader, topic: str, config: DetectConfig) -> PoseStream:
    msgtype = bag.require(topic, POSE_TYPES)
    msgs = bag.messages(topic)
    if not msgs:
        raise BagError(f"{bag.path}: topic {topic!r} has no messages")
    stamps = np.array([stamp_of(m) for m in msgs])
    for t0, t1 in zip(stamps, stamps[1:]):
        _check_step(topic, t0, t1, config.max_gap_s)
    return PoseStream(topic, stamps, np.array([pose_from_msg(m, msgtype)[0] for m in msgs]))


def write_detections(records: list[dict], path: str | Path, fmt: str) -> None:
    """One PoseWithCovarianceStamped per hypothesis on ``/detections/<class>``."""
    with BagWriter(path, fmt) as bag:
        for cls in sorted({r["class"] for r in records}):
            bag.add_topic(f"/detections/{cls}", POSE_COV)
        for seq, r in enumerate(records):
            cov = np.zeros((3, 3))
            cov[:2, :2] = r["covariance"]
            cov[2, 2] = UNKNOWN_YAW_VARIANCE
            bag.write(f"/detections/{r['class']}", r["stamp"],
                      bag.messages.pose_with_covariance(r["stamp"], r["frame_id"], (r["x"], r["y"], 0.0), cov, seq))
