"""ROS interop: bag export (three formats), detection on bags, bad input (maps: test_ros_maps)."""
import json
import math
import re

import numpy as np
import pytest

from fleetsim.detector.recording import Recording
from fleetsim.cli import main
from fleetsim.sim.config import preset
from fleetsim.data.record import RecordSpec, record
from fleetsim.sim.episode import Episode
from fleetsim.ros.bagio import FORMATS, BagReader, BagWriter
from fleetsim.ros.detect import UNKNOWN_YAW_VARIANCE, DetectConfig, detect_bag
from fleetsim.ros.export import export_bag
from fleetsim.ros.msgs import (LASER_SCAN, OCCUPANCY_GRID, ODOMETRY, POSE_COV, TF, BagError, grid_from_msg,
                               pose_from_msg, scan_from_msg, stamp_of, transforms_from_msg)
from fleetsim.ros.tf import TfTree
from fleetsim.data.fleet_run import run_fleet
from fleetsim.sim.world import World
from fleetsim.core.detector import Detector, DetectorInfo
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.scan import Mount, Scan
from fleetsim.localization import fuse_scans
from fleetsim.core.pose import compose
from fleetsim.core.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid

SCANS = ["/agv_0/laser_front/scan", "/agv_0/laser_rear/scan"]


class RecordingDetector(Detector):
    """Test double for ``fleetsim.detector.grids.online.OnlineDetector`` (passed to ``detect_bag(detector=...)``):
    remembers what it was given and returns one "cob" hypothesis per scan, at the closest return."""
    info = DetectorInfo(("cob",))

    def __init__(self):
        self.calls, self.resets = [], 0

    def reset(self):
        self.resets += 1
        self.calls.clear()

    def step(self, scan, pose=None, stamp=None):
        self.calls.append((scan, pose, stamp))
        xy, _ = scan.points()
        i = int(np.argmin(np.hypot(*xy.T)))
        return [RelativeDetection("cob", xy[i], np.array([[0.01, 0.002], [0.002, 0.02]]), 0.75, stamp)]


# ------------------------------------------------------------------------------ export
@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    out = tmp_path_factory.mktemp("ros") / "rec"
    record(RecordSpec(Episode("lab", preset="thesis"), minutes=0.03, seed=2, shard_size=10), out, progress=False)
    return out


def _read(bag_path, topics):
    with BagReader(bag_path) as bag:
        return bag.topics, {t: bag.messages(t) for t in topics}


@pytest.mark.parametrize("fmt", FORMATS)
def test_export_import_gives_identical_scans_and_poses(recording, tmp_path, fmt):
    out = tmp_path / ("r.bag" if fmt == "ros1" else "r")
    assert main(["export-bag", str(recording), "--format", fmt, "--out", str(out)]) == 0
    rec = Recording(recording)
    a, m = rec.arrays(), rec.manifest
    n = len(a["t"])
    truth_topics = [f"/{name}/base_pose_ground_truth" for name in ("agv_0", "cob_1", "raw_2")]
    topics, msgs = _read(out, SCANS + ["/agv_0/ekf_pose", "/agv_0/odom", "/tf", "/tf_static"] + truth_topics)
    assert topics["/agv_0/ekf_pose"] == POSE_COV and topics[SCANS[0]] == LASER_SCAN and topics["/tf"] == TF
    for k, topic in enumerate(SCANS):
        meta = m["scanners"][k]
        assert len(msgs[topic]) == n
        for j, msg in enumerate(msgs[topic]):
            s = scan_from_msg(msg, topic)
            assert s.frame_id == meta["frame_id"] and abs(s.stamp - a["t"][j]) < 1e-9
            assert np.array_equal(s.ranges, a["scans"][j, k], equal_nan=True)       # REP 117 values too
            assert s.angle_min == np.float32(meta["angle_min"]) and s.angle_increment == np.float32(meta["angle_increment"])
            assert msg.range_max == 30.0 and msg.scan_time == np.float32(0.08) and msg.time_increment == 0.0
            assert msg.angle_max == np.float32(meta["angle_min"] + 540 * meta["angle_increment"])
    est = np.array([pose_from_msg(x, POSE_COV)[0] for x in msgs["/agv_0/ekf_pose"]])
    cov = np.array([pose_from_msg(x, POSE_COV)[1] for x in msgs["/agv_0/ekf_pose"]])
    np.testing.assert_allclose(est, a["pose_est"], atol=1e-12)
    np.testing.assert_array_equal(cov, a["pose_cov"])
    odom = [a["pose_true"][0]]
    for inc in a["odometry"]:
        odom.append(compose(odom[-1], inc))
    np.testing.assert_allclose([pose_from_msg(x, ODOMETRY)[0] for x in msgs["/agv_0/odom"]], odom[1:], atol=1e-12)
    assert msgs["/agv_0/odom"][0].child_frame_id == "agv_0/base_link"
    for j, topic in enumerate(truth_topics):
        np.testing.assert_allclose([pose_from_msg(x, ODOMETRY)[0] for x in msgs[topic]], a["mover_poses"][:, j],
                                   atol=1e-12)
    # tf (REP 105): map -> agv_0/odom -> agv_0/base_link gives back the estimate; static mounts.
    tree = TfTree()
    for topic, static in (("/tf_static", True), ("/tf", False)):
        for msg in msgs[topic]:
            for args in transforms_from_msg(msg):
                tree.add(*args, static=static)
    for j in (0, n // 2, n - 1):
        np.testing.assert_allclose(tree.planar_pose("map", "agv_0/base_link", a["t"][j]), a["pose_est"][j], atol=1e-9)
    base, mount = tree.mount(m["scanners"][1]["frame_id"])
    assert base == "agv_0/base_link" and not mount.flipped
    np.testing.assert_allclose([mount.mount.x, mount.mount.y, mount.mount.yaw],
                               [m["scanners"][1][k] for k in ("x", "y", "yaw")], atol=1e-12)


def test_export_of_a_run_with_scans(tmp_path):
    run = tmp_path / "run"
    assert main(["run", "--world", "lab", "--fleet", "cob,raw", "--obstacles", "", "--seconds", "0.8", "--no-gif",
                 "--no-progress", "--record-scans", "--out", str(run)]) == 0
    manifest = json.loads((run / "manifest.json").read_text())
    assert [s["frame_id"] for s in manifest["scans"]["scanners"]] == \
        ["cob_0/laser_front", "cob_0/laser_left", "cob_0/laser_right", "raw_1/laser_front", "raw_1/laser_rear"]
    export_bag(run, tmp_path / "b", "ros2-mcap")
    topics, msgs = _read(tmp_path / "b", ["/cob_0/laser_left/scan", "/raw_1/ekf_pose"])
    assert {"/cob_0/odom", "/raw_1/odom", "/cob_0/base_pose_ground_truth", "/raw_1/laser_rear/scan"} <= set(topics)
    with np.load(run / "scans.npz") as z:
        got = np.array([scan_from_msg(x, "/cob_0/laser_left/scan").ranges for x in msgs["/cob_0/laser_left/scan"]])
        assert np.array_equal(got, z["ranges_1"], equal_nan=True) and len(got) == 11
    from fleetsim.localization.log import read_csv
    np.testing.assert_allclose([pose_from_msg(x, POSE_COV)[0] for x in msgs["/raw_1/ekf_pose"]],
                               read_csv(run / "poses.csv")["raw_1"].arrays()["estimate"], atol=1e-12)


def test_motion_distorted_scans_carry_their_beam_timing(tmp_path):
    world = World("lab", ["raw"], preset("realistic"), seed=1)
    run_fleet(world, 0.2, tmp_path / "run", progress=False, gif=False, record_scans=True)
    with pytest.raises(ValueError, match=r"/raw_0/laser_front/scan: the first scan's stamp -0.060000 s"):
        export_bag(tmp_path / "run", tmp_path / "x", "ros2-sqlite3")
    export_bag(tmp_path / "run", tmp_path / "b", "ros2-sqlite3", time_offset_s=1.0)
    _, msgs = _read(tmp_path / "b", ["/raw_0/laser_rear/scan", "/raw_0/odom"])
    cfg = world.config.scanner
    beam_time = cfg.rotation_time_s * cfg.angle_increment / (2 * math.pi)
    for scan_msg, odom_msg in zip(msgs["/raw_0/laser_rear/scan"], msgs["/raw_0/odom"]):
        assert scan_msg.time_increment == np.float32(beam_time) and scan_msg.scan_time == np.float32(0.08)
        # The sweep's last beam is taken at the step time (the odometry stamp).
        assert abs(stamp_of(scan_msg) + 540 * beam_time - stamp_of(odom_msg)) < 1e-9


def test_export_errors(recording, tmp_path, capsys):
    run = tmp_path / "plain"
    run_fleet(World("lab", ["cob"], preset("default"), seed=0), 0.2, run, progress=False, gif=False)
    with pytest.raises(ValueError, match="--record-scans"):
        export_bag(run, tmp_path / "x", "ros2-sqlite3")
    (tmp_path / "taken").mkdir()
    assert main(["export-bag", str(recording), "--out", str(tmp_path / "taken")]) == 2
    assert "exists already" in capsys.readouterr().err
    with pytest.raises(ValueError, match=r"must end in \.bag"):
        export_bag(recording, tmp_path / "x.db", "ros1")
    with pytest.raises(ValueError, match=r"/agv_0/laser_front/scan.*before the bag's time origin"):
        export_bag(recording, tmp_path / "y", "ros2-sqlite3", time_offset_s=-1.0)
    (tmp_path / "broken").mkdir()
    (tmp_path / "broken" / "manifest.json").write_text('{"format": ')
    assert main(["export-bag", str(tmp_path / "broken"), "--out", str(tmp_path / "z")]) == 2
    assert "manifest.json: not valid JSON" in capsys.readouterr().err


# ------------------------------------------------------------------------------ detect
@pytest.fixture(scope="module")
def bag(recording, tmp_path_factory):
    out = tmp_path_factory.mktemp("bag") / "b"
    export_bag(recording, out, "ros2-sqlite3")
    return out


@pytest.mark.parametrize("pose", ["topic", "tf", "none"])
def test_detect_fuses_like_the_simulator_and_writes_hypotheses(recording, bag, tmp_path, pose):
    a = Recording(recording).arrays()
    det = RecordingDetector()
    kw = {"topic": dict(pose_topic="/agv_0/ekf_pose"), "tf": dict(use_tf=True), "none": {}}[pose]
    summary = detect_bag(bag, SCANS, tmp_path / "h.json", out_bag=tmp_path / "d.bag", out_format="ros1",
                         detector=det, **kw)
    assert summary["fused_scans"] == len(a["t"]) and summary["base_frame"] == "agv_0/base_link" and det.resets == 1
    fused = np.array([scan.ranges for scan, _, _ in det.calls])
    # The simulator's fusion of the scans as the bag carries them (LaserScan angles are float32).
    m = Recording(recording).manifest["scanners"]
    for k in (0, len(fused) - 1):
        level = [Scan("x", 0.0, float(np.float32(s["angle_min"])), float(np.float32(s["angle_increment"])),
                      a["scans"][k, i], s["range_min"], s["range_max"]) for i, s in enumerate(m)]
        expect, _ = fuse_scans(level, [Mount(s["x"], s["y"], s["yaw"]) for s in m], "agv_0/base_link")
        np.testing.assert_allclose(fused[k], expect.ranges, atol=1e-6)
    # ... and what the simulator fused from float64 angles: float32 rounding moves a return
    # by < 1e-5 m, or, right on a bin border, into the neighbouring bin.
    sim = a["fused"]
    assert np.array_equal(np.isnan(fused), np.isnan(sim)) and np.array_equal(np.isinf(fused), np.isinf(sim))
    diff = np.abs(fused - sim)[np.isfinite(sim)]
    assert np.mean(diff < 1e-5) > 0.999 and diff.max() < 0.01
    assert all(scan.frame_id == "agv_0/base_link" and len(scan.ranges) == 720 for scan, _, _ in det.calls)
    if pose == "none":
        assert all(p is None for _, p, _ in det.calls)
    else:
        np.testing.assert_allclose([p for _, p, _ in det.calls], a["pose_est"], atol=1e-9)
    hyps = json.loads((tmp_path / "h.json").read_text())
    assert len(hyps) == len(a["t"]) == summary["hypotheses"]
    h = hyps[3]
    assert set(h) == {"stamp", "frame_id", "class", "x", "y", "covariance", "confidence", "heading"}
    assert h["class"] == "cob" and h["frame_id"] == "agv_0/base_link" and h["confidence"] == 0.75
    assert h["heading"] is None                    # this detector estimates none
    assert h["covariance"] == [[0.01, 0.002], [0.002, 0.02]] and abs(h["stamp"] - a["t"][3]) < 1e-9
    xy, _ = det.calls[3][0].points()
    assert [h["x"], h["y"]] == xy[np.argmin(np.hypot(*xy.T))].tolist()
    topics, msgs = _read(tmp_path / "d.bag", ["/detections/cob"])
    assert topics == {"/detections/cob": POSE_COV}
    m = msgs["/detections/cob"][3]
    p, c, frame = pose_from_msg(m, POSE_COV)
    assert frame == "agv_0/base_link" and abs(stamp_of(m) - h["stamp"]) < 1e-9
    np.testing.assert_allclose(p, [h["x"], h["y"], 0.0])
    np.testing.assert_allclose(c, [[0.01, 0.002, 0], [0.002, 0.02, 0], [0, 0, UNKNOWN_YAW_VARIANCE]])


# Synthetic bags: scans written directly, for geometry, flips and broken input.
def _scan(frame, t, n=181, inc=math.radians(1.5), a0=None, r=None):
    a0 = -0.5 * (n - 1) * inc if a0 is None else a0
    ranges = np.linspace(2.0, 4.0, n).astype(np.float32) if r is None else np.asarray(r, np.float32)
    return Scan(frame, t, a0, inc, ranges, 0.05, 30.0, 0.0, 0.08)


def _synthetic(path, scans, static=(), fmt="ros2-sqlite3", raw_angle_max=None, poses=(), grid=None):
    """``scans``: topic -> list of Scan, received in list order; ``static``: (parent, child, R, t)
    on /tf_static; ``poses``: (stamp, (x, y, yaw)) on /pose; ``grid``: an OccupancyGrid on /map."""
    with BagWriter(path, fmt) as w:
        m = w.messages
        if grid is not None:
            w.add_topic("/map", OCCUPANCY_GRID, latched=True)
            w.write("/map", 0.0, m.occupancy_grid(0.0, "map", grid))
        if poses:
            w.add_topic("/pose", POSE_COV)
            for t, p in poses:
                w.write("/pose", t, m.pose_with_covariance(t, "map", p, np.eye(3) * 0.01))
        for topic in scans:
            w.add_topic(topic, LASER_SCAN)
        if static:
            w.add_topic("/tf_static", TF, latched=True)
            msg = m.tf([(0.0, p, c, (0.0, 0.0, 0.0)) for p, c, _, _ in static])
            for tr, (_, _, R, t) in zip(msg.transforms, static):
                q = _quaternion(R)
                tr.transform.translation.x, tr.transform.translation.y, tr.transform.translation.z = t
                (tr.transform.rotation.x, tr.transform.rotation.y, tr.transform.rotation.z,
                 tr.transform.rotation.w) = q
            w.write("/tf_static", 0.0, msg)
        for topic, items in scans.items():
            for k, s in enumerate(items):
                msg = m.laser_scan(s)
                if raw_angle_max is not None:
                    msg.angle_max = raw_angle_max
                w.write(topic, 1.0 + 0.1 * k, msg)     # bag (receive) time runs on whatever the stamps do
    return path


def _quaternion(R):
    w = math.sqrt(max(0.0, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    return x, y, z, w


def _rz(yaw, flip=False):
    c, s = math.cos(yaw), math.sin(yaw)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
    return R @ np.diag([1.0, -1.0, -1.0]) if flip else R     # flip: roll by pi


def test_upside_down_scanner_fuses_like_a_level_one(tmp_path):
    t = np.arange(4) * 0.1
    rng = np.random.default_rng(0)
    r_front = [rng.uniform(1, 5, 181) for _ in t]
    r_rear = [rng.uniform(1, 5, 181) for _ in t]
    front = [_scan("r/front", k, r=r) for k, r in zip(t, r_front)]
    # The rear scanner hangs upside down: its beam i looks where a level one's beam n-1-i would.
    rear = [_scan("r/rear", k, r=np.asarray(r)[::-1]) for k, r in zip(t, r_rear)]
    static = [("r/base_link", "r/front", _rz(0.0), (0.3, 0.0, 0.2)),
              ("r/base_link", "r/rear", _rz(math.pi, flip=True), (-0.3, 0.1, 0.2))]
    path = _synthetic(tmp_path / "b", {"/front": front, "/rear": rear}, static)
    det = RecordingDetector()
    detect_bag(path, ["/front", "/rear"], tmp_path / "h.json", detector=det)
    for k, (scan, _, _) in enumerate(det.calls):
        level = [_scan("r/front", t[k], r=r_front[k]), _scan("r/rear", t[k], r=r_rear[k])]
        expect, _ = fuse_scans(level, [Mount(0.3, 0.0, 0.0), Mount(-0.3, 0.1, math.pi)], "r/base_link")
        np.testing.assert_allclose(scan.ranges, expect.ranges, atol=1e-5)
    # A scanner tilted 30 degrees cannot be fused.
    tilt = np.array([[1, 0, 0], [0, math.cos(0.5), -math.sin(0.5)], [0, math.sin(0.5), math.cos(0.5)]])
    path = _synthetic(tmp_path / "tilted", {"/front": front}, [("r/base_link", "r/front", tilt, (0, 0, 0))])
    with pytest.raises(BagError, match="'r/front' is tilted 28.6°"):
        detect_bag(path, ["/front"], tmp_path / "h.json", detector=RecordingDetector())


def _expect_error(tmp_path, scans, match, topics=None, static=(), **kw):
    path = _synthetic(tmp_path / f"bad{len(list(tmp_path.iterdir()))}", scans, static,
                      raw_angle_max=kw.pop("raw_angle_max", None))
    with pytest.raises(BagError, match=match):
        detect_bag(path, topics or list(scans), tmp_path / "h.json", detector=RecordingDetector(), **kw)


def test_bag_missing_a_topic(bag, tmp_path):
    with pytest.raises(BagError, match=r"no topic '/agv_0/laser_left/scan'; the bag has: .*/agv_0/laser_front/scan"):
        detect_bag(bag, ["/agv_0/laser_left/scan"], tmp_path / "h.json", detector=RecordingDetector())
    with pytest.raises(BagError, match=r"no topic '/amcl_pose'"):
        detect_bag(bag, SCANS, tmp_path / "h.json", pose_topic="/amcl_pose", detector=RecordingDetector())


def test_poses_that_do_not_cover_the_scans(tmp_path):
    scans = {"/scan": [_scan("r/laser", t) for t in (0.0, 0.1, 0.2)]}
    path = _synthetic(tmp_path / "b", scans, poses=[(5.0, (0, 0, 0)), (5.1, (0.1, 0, 0))])
    with pytest.raises(BagError, match=r"no scan of '/scan' \(stamps 0.000000000 to 0.200000000\) .*"
                                       r"poses from 5.000000000 to 5.100000000"):
        detect_bag(path, ["/scan"], tmp_path / "h.json", pose_topic="/pose", detector=RecordingDetector())
    with pytest.raises(BagError, match=r"no topic '/tf'"):
        detect_bag(path, ["/scan"], tmp_path / "h.json", use_tf=True, detector=RecordingDetector())
    # Poses from 0.05 on: the first scan is skipped, the others get interpolated poses.
    path = _synthetic(tmp_path / "c", scans, poses=[(0.05, (0, 0, 3.1)), (0.25, (1.0, 0, -3.1))])
    det = RecordingDetector()
    assert detect_bag(path, ["/scan"], tmp_path / "h.json", pose_topic="/pose", detector=det)["skipped_scans"] == 1
    np.testing.assert_allclose(det.calls[0][1], [0.25, 0, 3.1 + 0.25 * (2 * math.pi - 6.2)], atol=1e-9)


def test_unknown_or_wrong_message_types(bag, tmp_path):
    with pytest.raises(BagError, match=r"topic '/agv_0/odom' has message type 'nav_msgs/msg/Odometry'; expected "
                                       r"sensor_msgs/msg/LaserScan"):
        detect_bag(bag, ["/agv_0/odom"], tmp_path / "h.json", detector=RecordingDetector())
    with pytest.raises(BagError, match=r"topic '/agv_0/laser_rear/scan' has message type 'sensor_msgs/msg/LaserScan'"):
        detect_bag(bag, SCANS[:1], tmp_path / "h.json", pose_topic=SCANS[1], detector=RecordingDetector())
    # A message type no type store knows (its definition travels in the bag).
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore
    store = get_typestore(Stores.ROS2_HUMBLE)
    store.register(get_types_from_msg("float32[] ranges\nstring note", "acme_msgs/msg/Sweep"))
    with Writer(tmp_path / "acme", version=9) as w:
        conn = w.add_connection("/sweep", "acme_msgs/msg/Sweep", typestore=store)
        msg = store.types["acme_msgs/msg/Sweep"](ranges=np.ones(3, np.float32), note="x")
        w.write(conn, 1, store.serialize_cdr(msg, "acme_msgs/msg/Sweep"))
    with pytest.raises(BagError, match=r"topic '/sweep' has message type 'acme_msgs/msg/Sweep'"):
        detect_bag(tmp_path / "acme", ["/sweep"], tmp_path / "h.json", detector=RecordingDetector())


def test_inconsistent_scan_geometry(tmp_path):
    scans = [_scan("r/laser", 0.0), _scan("r/laser", 0.1), _scan("r/laser", 0.2, inc=math.radians(1.0))]
    _expect_error(tmp_path, {"/scan": scans}, r"topic '/scan', stamp 0.200000000: inconsistent scan geometry.*"
                                              r"angle_increment")
    _expect_error(tmp_path, {"/scan": [_scan("r/laser", 0.0), _scan("r/laser", 0.1, n=200)]},
                  r"topic '/scan', stamp 0.100000000: inconsistent scan geometry.*beams 200 \(was 181\)")
    _expect_error(tmp_path, {"/scan": [_scan("r/laser", 0.5)]},
                  r"topic '/scan', stamp 0.500000000: inconsistent scan geometry: 181 ranges .* angle_max is 9.0",
                  raw_angle_max=9.0)


def test_time_jumps(tmp_path):
    back = [_scan("r/laser", t) for t in (0.0, 0.1, 0.2, 0.15)]
    _expect_error(tmp_path, {"/scan": back}, r"topic '/scan', stamp 0.150000000: time jump backwards")
    gap = [_scan("r/laser", t) for t in (0.0, 0.1, 3.1)]
    _expect_error(tmp_path, {"/scan": gap}, r"topic '/scan', stamp 3.100000000: time jump of 3.000 s")
    ok = detect_bag(_synthetic(tmp_path / "ok", {"/scan": gap}), ["/scan"], tmp_path / "h.json",
                    detector=RecordingDetector(), config=DetectConfig(max_gap_s=5.0))
    assert ok["fused_scans"] == 3


def test_scanners_that_cannot_be_fused(tmp_path):
    a = [_scan("r/a", t) for t in (0.0, 0.1, 0.2, 0.3)]
    b = [_scan("r/b", t) for t in (0.0, 0.1, 0.3)]               # lost the scan at 0.2
    static = [("r/base_link", "r/a", _rz(0.0), (0, 0, 0)), ("r/base_link", "r/b", _rz(math.pi), (0, 0, 0))]
    _expect_error(tmp_path, {"/a": a, "/b": b}, r"topic '/b' has no scan within 0.0500 s of stamp 0.200000000 of '/a'",
                  static=static)
    b_full = [_scan("r/b", t) for t in (0.0, 0.1, 0.2, 0.3)]
    _expect_error(tmp_path, {"/a": a, "/b": b_full},          # no /tf_static: every frame is its own base
                  r"reach different base frames through /tf_static: /a \(r/a\) -> r/a, /b \(r/b\) -> r/b")


def test_detect_cli_runs_the_real_online_detector(tmp_path, capsys):
    pytest.importorskip("fleetsim.detector.grids.online")
    import torch
    from fleetsim.detector import weights
    from fleetsim.detector.grids.robot_grid import GridConfig
    from fleetsim.detector.nets import build
    torch.manual_seed(0)
    weights.save(tmp_path / "cls.pt", build("cls", "fast"), "fast", GridConfig(), "ekf", {"note": "untrained, test only"})
    scans = [_scan("r/front", t, n=541, inc=math.radians(0.5)) for t in (0.0, 0.1)]
    path = _synthetic(tmp_path / "b", {"/front": scans}, [("r/base_link", "r/front", _rz(0.0), (0.2, 0.0, 0.2))])
    assert main(["detect", "--bag", str(path), "--scan-topics", "/front", "--weights", str(tmp_path / "cls.pt"),
                 "--model", "cls", "--out", str(tmp_path / "h.json")]) == 0
    hyps = json.loads((tmp_path / "h.json").read_text())
    assert isinstance(hyps, list)
    weights.save(tmp_path / "cls125.pt", build("cls", "fast"), "fast", GridConfig(), "ekf", {"sim_preset": "default"})
    argv = ["detect", "--bag", str(path), "--scan-topics", "/front", "--weights", str(tmp_path / "cls125.pt"),
            "--model", "cls", "--out", str(tmp_path / "h2.json")]
    assert main(argv) == 2                 # a recurrent CLS trained at 12.5 Hz, a 10 Hz bag
    assert re.search(r"trained at 12.5 Hz .*'/front' scans at 10 Hz.*--allow-rate-mismatch", capsys.readouterr().err)
    assert main(argv + ["--allow-rate-mismatch"]) == 0
    assert all(set(h) == {"stamp", "frame_id", "class", "x", "y", "covariance", "confidence", "heading"} for h in hyps)
    assert all(h["frame_id"] == "r/base_link" and h["stamp"] in (0.0, 0.1) for h in hyps)


# ----------------------------------------------------------------- the map in the bag
@pytest.mark.parametrize("fmt", FORMATS)
def test_the_exported_bag_carries_the_static_map_cell_for_cell(recording, tmp_path, fmt):
    out = tmp_path / ("r.bag" if fmt == "ros1" else "r")
    export_bag(recording, out, fmt)
    topics, msgs = _read(out, ["/map"])
    assert topics["/map"] == OCCUPANCY_GRID and len(msgs["/map"]) == 1
    got, want = grid_from_msg(msgs["/map"][0], "/map"), Recording(recording).occupancy()
    np.testing.assert_array_equal(got.data, want.data)
    assert got.resolution == want.resolution and got.origin == want.origin
    assert msgs["/map"][0].header.frame_id == "map"


def test_map_messages_are_read_by_occupancy_and_refused_when_unusable(tmp_path):
    data = np.array([[-1, 0, 10, 25], [26, 64, 65, 100]], np.int8)
    grid = OccupancyGrid(data, 0.05, (-1.5, 2.0))
    path = _synthetic(tmp_path / "m", {"/scan": [_scan("r/laser", 0.0)]}, grid=grid)
    _, msgs = _read(path, ["/map"])
    got = grid_from_msg(msgs["/map"][0], "/map")
    np.testing.assert_array_equal(got.data, [[UNKNOWN, FREE, FREE, FREE], [UNKNOWN, UNKNOWN, OCCUPIED, OCCUPIED]])
    assert got.resolution == 0.05 and got.origin == (-1.5, 2.0)
    msg = msgs["/map"][0]
    msg.info.width = 3
    with pytest.raises(BagError, match=r"topic '/map'.*3 x 2 cells but holds 8 values"):
        grid_from_msg(msg, "/map")
    msg.info.width, msg.info.origin.orientation.z, msg.info.origin.orientation.w = 4, 0.5 ** 0.5, 0.5 ** 0.5
    with pytest.raises(BagError, match=r"rotated origin \(yaw 1.5708"):
        grid_from_msg(msg, "/map")


def test_detect_runs_the_shipped_cls_points_with_the_bags_map(bag, tmp_path):
    lines = []
    summary = detect_bag(bag, SCANS, tmp_path / "h.json", pose_topic="/agv_0/ekf_pose", say=lines.append)
    assert summary["model"] == "cls-points" and summary["map"] == "topic /map"
    assert lines == ["detect: cls-points, the shipped detector, with the robot's map"]
    hyps = json.loads((tmp_path / "h.json").read_text())
    assert summary["hypotheses"] == len(hyps) > 0 and {h["class"] for h in hyps} <= {"cob", "raw", "agv"}


def test_detect_without_any_map_runs_geom_and_says_so(tmp_path, capsys):
    """A bag as rosbags writes it for a real robot: one 12.5 Hz LaserScan, no map. The default
    falls back to geom without a map (one line says so); a single-scan detector needs no rate
    flag; CLS-POINTS, named, is refused for want of a map."""
    scans = [_scan("r/front", k * 0.08, n=541, inc=math.radians(0.5)) for k in range(6)]
    still = [(0.0, (0.0, 0.0, 0.0)), (1.0, (0.0, 0.0, 0.0))]
    path = _synthetic(tmp_path / "b", {"/front": scans}, [("r/base_link", "r/front", _rz(0.0), (0.2, 0.0, 0.2))],
                      poses=still)
    argv = ["detect", "--bag", str(path), "--scan-topics", "/front", "--out", str(tmp_path / "h.json")]
    assert main(argv) == 0
    out = capsys.readouterr()
    assert out.err.strip() == ("detect: no map (--map, or a nav_msgs/OccupancyGrid topic in the bag): geom without "
                               "a map instead of cls-points, which needs one")
    summary = json.loads(out.out)
    assert summary["model"] == "geom" and summary["map"] is None and summary["scan_hz"] == pytest.approx(12.5)
    assert main(argv + ["--model", "cls-points", "--pose-topic", "/pose"]) == 2
    assert "needs the robot's map (--map MAP.yaml, or a nav_msgs/OccupancyGrid topic" in capsys.readouterr().err
    assert main(argv + ["--model", "cls-points"]) == 2
    assert "needs the robot's map pose (--pose-topic or --tf)" in capsys.readouterr().err
    grid = OccupancyGrid(np.zeros((40, 40), np.int8), 0.1, (-2.0, -2.0))
    mapped = _synthetic(tmp_path / "m", {"/front": scans}, [("r/base_link", "r/front", _rz(0.0), (0.2, 0.0, 0.2))],
                        grid=grid, poses=still)
    assert main(["detect", "--bag", str(mapped), "--scan-topics", "/front", "--pose-topic", "/pose",
                 "--out", str(tmp_path / "h2.json")]) == 0        # CLS-POINTS at 12.5 Hz, no flag
    assert json.loads(capsys.readouterr().out)["model"] == "cls-points"
