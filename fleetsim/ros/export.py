"""``fleetsim export-bag``: a run or recording as a ROS bag (REP 103/105/117).

Per robot ``R`` with scanners (every robot of a ``run --record-scans``; the ego of a
recording), at every step:

============================== ========================================== =====================
topic                          type                                       frame -> child
============================== ========================================== =====================
``/R/<laser>/scan``            ``sensor_msgs/LaserScan`` (one per scanner) ``R/<laser>``
``/R/odom``                    ``nav_msgs/Odometry``                      ``R/odom`` -> ``R/base_link``
``/R/ekf_pose``                ``geometry_msgs/PoseWithCovarianceStamped`` ``map``
``/M/base_pose_ground_truth``  ``nav_msgs/Odometry`` (every mover ``M``)  ``map`` -> ``M/base_link``
``/tf``                        ``map`` -> ``R/odom`` -> ``R/base_link``
``/tf_static``                 ``R/base_link`` -> ``R/<laser>`` (once, latched)
``/map``                       ``nav_msgs/OccupancyGrid`` (once, latched)  ``map``
============================== ========================================== =====================

``/map`` is the robots' static map (the mapped static geometry), written where the directory
keeps one (every recording; a run with ``--record-scans``).

LaserScan stamps are the first beam's time (a motion-distorted sweep ends at the step
time); ``time_increment`` is the beam spacing in time (0 for the ideal, instantaneous
sweep) and ``scan_time`` the S300's 80 ms cycle; ranges keep the REP 117 values (``+inf``
no return, ``-inf`` closer than range_min, ``NaN`` invalid). ``ekf_pose`` is the robot's
published pose (its EKF, or ground truth with zero covariance in GRT mode); the ``map`` ->
``R/odom`` transform is that estimate composed with the inverse odometry pose. Twists are
the mean velocity over the last period, in the child frame; odometry and ground-truth
covariances are zero (not estimated). Bag time is simulation time plus ``time_offset_s``.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from fleetsim.core.errors import UsageError
from fleetsim.core.pose import compose, relative_pose

from fleetsim.ros.bagio import BagWriter
from fleetsim.ros.msgs import LASER_SCAN, OCCUPANCY_GRID, ODOMETRY, POSE_COV, TF
from fleetsim.ros.runlog import RunData, load_run


MAP_TOPIC = "/map"     # the static map (nav_msgs/OccupancyGrid, latched), as map_server publishes it


def scan_topic(frame_id: str) -> str:
    return f"/{frame_id}/scan"


def export_bag(run_dir: str | Path, out: str | Path, fmt: str = "ros2-sqlite3", time_offset_s: float = 0.0) -> dict:
    """Write the run or recording in ``run_dir`` as a bag at ``out`` (a new path) in ``fmt``
    (``ros2-sqlite3``, ``ros2-mcap`` or ``ros1``); returns ``{"path", "messages": {topic: n}}``."""
    run = load_run(run_dir)
    _check_origin(run, time_offset_s)
    counts: dict[str, int] = {}
    with BagWriter(out, fmt) as bag:
        m = bag.messages
        topics = [("/tf", TF, False), ("/tf_static", TF, True)]
        for r in run.robots:
            topics += [(scan_topic(s.frame_id), LASER_SCAN, False) for s in r.scanners]
            topics += [(f"/{r.name}/odom", ODOMETRY, False), (f"/{r.name}/ekf_pose", POSE_COV, False)]
        topics += [(f"/{name}/base_pose_ground_truth", ODOMETRY, False) for name in run.truth]
        if run.occupancy is not None:
            topics.append((MAP_TOPIC, OCCUPANCY_GRID, True))
        for topic, msgtype, latched in topics:
            bag.add_topic(topic, msgtype, latched)

        def put(topic, t, msg):
            bag.write(topic, t, msg)
            counts[topic] = counts.get(topic, 0) + 1

        t = run.t + time_offset_s
        t0 = min([t[0]] + [s.stamps[0] + time_offset_s for r in run.robots for s in r.scanners])
        if run.occupancy is not None:
            put(MAP_TOPIC, t0, m.occupancy_grid(t0, "map", run.occupancy))
        put("/tf_static", t0, m.tf([(t0, f"{r.name}/base_link", s.frame_id, (s.mount.x, s.mount.y, s.mount.yaw))
                                    for r in run.robots for s in r.scanners]))
        for k in range(len(t)):
            tf = []
            for r in run.robots:
                for s in r.scanners:
                    scan = s.scan(k, time_offset_s)
                    put(scan_topic(s.frame_id), scan.stamp, m.laser_scan(scan, k))
                base, odom = f"{r.name}/base_link", f"{r.name}/odom"
                put(f"/{r.name}/odom", t[k], m.odometry(t[k], odom, base, r.odometry[k], _twist(t, r.odometry, k), k))
                put(f"/{r.name}/ekf_pose", t[k], m.pose_with_covariance(t[k], "map", r.estimate[k], r.covariance[k], k))
                tf += [(t[k], "map", odom, compose(r.estimate[k], _inverse(r.odometry[k]))),
                       (t[k], odom, base, r.odometry[k])]
            put("/tf", t[k], m.tf(tf))
            for name, poses in run.truth.items():
                put(f"/{name}/base_pose_ground_truth", t[k],
                    m.odometry(t[k], "map", f"{name}/base_link", poses[k], _twist(t, poses, k), k))
    return {"path": str(out), "messages": counts}


def _check_origin(run: RunData, offset: float) -> None:
    for r in run.robots:
        for s in r.scanners:
            if s.stamps[0] + offset < 0:
                raise UsageError(f"{scan_topic(s.frame_id)}: the first scan's stamp {s.stamps[0] + offset:.6f} s "
                                 f"(first beam of a sweep that ends at t = {run.t[0]:.3f} s) is before the bag's "
                                 "time origin; shift all stamps with a time offset (--time-offset 1)")
    if run.t[0] + offset < 0:
        raise UsageError(f"{run.source}: the first step at {run.t[0] + offset:.6f} s is before the time origin")


def _inverse(p: np.ndarray) -> np.ndarray:
    c, s = np.cos(p[2]), np.sin(p[2])
    return np.array([-(c * p[0] + s * p[1]), s * p[0] - c * p[1], -p[2]])


def _twist(t: np.ndarray, poses: np.ndarray, k: int) -> np.ndarray:
    """Mean (vx, vy, omega) over the period before step ``k``, in the frame at its start."""
    if k == 0 or t[k] <= t[k - 1]:
        return np.zeros(3)
    return relative_pose(poses[k - 1], poses[k]) / (t[k] - t[k - 1])
