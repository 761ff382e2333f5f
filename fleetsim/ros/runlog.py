"""What a bag exporter needs from a ``fleetsim run`` or ``fleetsim record`` directory.

:func:`load_run` reads either into a :class:`RunData`: per robot with scanners its raw
scans, EKF estimate with covariance and odometry pose, and the true pose of every mover
the directory knows. A recording (manifest ``format``
:data:`fleetsim.core.recording.FORMAT`) holds the ego robot's scans and all movers' true
poses; a run holds every robot's poses (``poses.csv``) and, when run with
``--record-scans``, their scans (``scans.npz``).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fleetsim.core.errors import UsageError
from fleetsim.core.jsonfile import read_json
from fleetsim.core.occupancy import OccupancyGrid, load_map
from fleetsim.core.recording import FORMAT as RECORDING_FORMAT
from fleetsim.core.scan import Mount, Scan
from fleetsim.localization.log import read_csv
from fleetsim.core.pose import compose

from fleetsim.data.scanlog import read_scans



@dataclass(frozen=True, eq=False)
class ScannerTrack:
    """One scanner's scans: its ``sensor_msgs/LaserScan`` geometry and, per step, the
    stamp (s, first beam) and ranges ``(N, beams)`` float32 (REP 117)."""

    frame_id: str
    mount: Mount
    angle_min: float
    angle_increment: float
    range_min: float
    range_max: float
    time_increment: float
    scan_time: float
    stamps: np.ndarray
    ranges: np.ndarray

    @classmethod
    def of(cls, meta: dict, stamps, ranges) -> "ScannerTrack":
        return cls(meta["frame_id"], Mount(meta["x"], meta["y"], meta["yaw"]), meta["angle_min"],
                   meta["angle_increment"], meta["range_min"], meta["range_max"], meta["time_increment"],
                   meta["scan_time"], np.asarray(stamps, np.float64), np.asarray(ranges, np.float32))

    def scan(self, k: int, time_offset_s: float = 0.0) -> Scan:
        """Step ``k``'s scan, its stamp shifted by ``time_offset_s``."""
        return Scan(self.frame_id, float(self.stamps[k]) + time_offset_s, self.angle_min, self.angle_increment, self.ranges[k],
                    self.range_min, self.range_max, self.time_increment, self.scan_time)


@dataclass(frozen=True, eq=False)
class RobotTrack:
    """A robot's published data per step: ``estimate`` (N, 3) and ``covariance`` (N, 3, 3) in
    ``map``, ``odometry`` (N, 3) pose in ``<name>/odom``, and its scanners."""

    name: str
    estimate: np.ndarray
    covariance: np.ndarray
    odometry: np.ndarray
    scanners: tuple[ScannerTrack, ...]


@dataclass(frozen=True, eq=False)
class RunData:
    """A run or recording: step times ``t`` (N,), the robots with scans, ground truth
    ``truth``: mover name -> (N, 3) true pose in ``map``, and the static map where the
    directory keeps one."""

    source: str
    t: np.ndarray
    robots: tuple[RobotTrack, ...]
    truth: dict[str, np.ndarray]
    occupancy: OccupancyGrid | None = None


def load_run(path: str | Path) -> RunData:
    """Read a ``fleetsim run`` or ``fleetsim record`` directory (ValueError naming the
    directory if it is neither, or a run without scans)."""
    path = Path(path)
    mpath = path / "manifest.json"
    if not mpath.exists():
        raise UsageError(f"{path}: no manifest.json (not a directory written by fleetsim run or fleetsim record)")
    manifest = read_json(mpath)
    if manifest.get("format") == RECORDING_FORMAT:
        return _load_recording(path)
    if "scans" not in manifest:
        raise UsageError(f"{path}: this run kept no scans; run it again with `fleetsim run --record-scans` "
                         "(or export a `fleetsim record` directory)")
    return _load_fleet_run(path, manifest)


def _load_recording(path: Path) -> RunData:
    from fleetsim.detector.recording import Recording   # light: numpy only
    rec = Recording(path)
    a = rec.arrays()
    m = rec.manifest
    t = a["t"]
    scanners = []
    for k, meta in enumerate(m["scanners"]):
        missing = {"time_increment", "scan_time"} - set(meta)
        if missing:
            raise UsageError(f"{path}: manifest scanner {meta['frame_id']!r} lacks {sorted(missing)} "
                             "(recorded by an older fleetsim; record it again)")
        # The stamp of a LaserScan is its first beam: a motion-distorted sweep ends at t.
        stamps = t - (len(a["scans"][0, k]) - 1) * meta["time_increment"]
        scanners.append(ScannerTrack.of(meta, stamps, a["scans"][:, k]))
    odom = np.empty_like(a["odometry"])
    pose = a["pose_true"][0]
    for k, inc in enumerate(a["odometry"]):     # as fleetsim.sim.odometry integrates (odom == map at reset)
        pose = odom[k] = compose(pose, inc)
    ego = RobotTrack(m["ego"], a["pose_est"], a["pose_cov"], odom, tuple(scanners))
    names = {o["id"]: o["name"] for o in m["objects"]}
    truth = {names[i]: a["mover_poses"][:, j] for j, i in enumerate(m["movers"])}
    return RunData(str(path), t, (ego,), truth, rec.occupancy())


def _load_fleet_run(path: Path, manifest: dict) -> RunData:
    logs = read_csv(path / "poses.csv")
    entry = manifest["scans"]
    scans = read_scans(path, entry)
    robots, truth, t = [], {}, None
    for name in manifest["robots"]:
        if name not in logs:
            raise UsageError(f"{path}/poses.csv: no rows for robot {name!r} of the manifest")
        a = logs[name].arrays()
        if t is None:
            t = a["t"]
        if len(a["t"]) != entry["steps"]:
            raise UsageError(f"{path}: {name} has {len(a['t'])} pose rows but {entry['steps']} scan steps")
        truth[name] = a["truth"]
        tracks = tuple(ScannerTrack.of(meta, *scans[k]) for k, meta in enumerate(entry["scanners"])
                       if meta["robot"] == name)
        robots.append(RobotTrack(name, a["estimate"], a["covariance"], a["odometry"], tracks))
    return RunData(str(path), t, tuple(robots), truth, load_map(path, manifest.get("map")))
