"""S300 model, REP 117 ranges, realism profile, fusion to 360 degrees, truth separation."""
import dataclasses

import numpy as np
import pytest

from conftest import box_room
from fleetsim import World, preset
from fleetsim.sim.scanner import RealismProfile, ScannerConfig
from fleetsim.core.scan import HitKind, Mount, Scan
from fleetsim.localization import fuse_scans

NOISE_FREE = ScannerConfig(range_noise_std_m=0.0)


def _world(fleet=("agv",), spawns=((5.0, 4.0, 0.0),), scanner=NOISE_FREE, realism=None, seed=0, **kw):
    cfg = preset("default", scanner=scanner, realism=realism)
    return World(box_room(10, 8, spawns=spawns, **kw.pop("room_kw", {})), fleet, cfg, autopilot=False,
                 seed=seed, **kw)


def test_s300_geometry():
    cfg = ScannerConfig()
    assert cfg.beams == 541
    assert np.degrees(cfg.angle_increment) == pytest.approx(0.5)
    a = cfg.local_angles()
    assert np.degrees(a[0]) == pytest.approx(-135.0) and np.degrees(a[-1]) == pytest.approx(135.0)
    w = _world()
    scan = w.observations["agv_0"].scans[0]
    assert scan.frame_id == "agv_0/laser_front" and len(scan.ranges) == 541
    assert scan.range_max == 30.0 and np.degrees(scan.angle_max) == pytest.approx(135.0)


def test_noise_free_range_is_analytic():
    w = _world()
    front = w.observations["agv_0"].scans[0]
    mid = len(front.ranges) // 2                      # beam straight ahead (+x)
    # Inner wall face at x = 10 - 0.1; robot at x = 5, scanner mounted 0.2 m ahead.
    assert front.ranges[mid] == pytest.approx(9.9 - 5.2, abs=1e-5)
    # Beam at +90 deg: inner face at y = 7.9, scanner at y = 4.
    assert front.ranges[mid + 180] == pytest.approx(7.9 - 4.0, abs=1e-5)


def test_rep117_special_values():
    near = dataclasses.replace(NOISE_FREE, range_min_m=3.95)        # the +90 deg wall is 3.9 m away
    scan = _world(scanner=near).observations["agv_0"].scans[0]
    assert np.isneginf(scan.ranges[270 + 180])
    short = dataclasses.replace(NOISE_FREE, range_max_m=4.0)
    scan = _world(scanner=short).observations["agv_0"].scans[0]
    assert np.isposinf(scan.ranges[270])                             # the front wall is 4.7 m away
    assert not np.any(np.isnan(scan.ranges))


def test_gaussian_noise_statistics():
    clean = _world().observations["agv_0"].scans[0].ranges.astype(float)
    sigma = 0.02
    diffs = []
    for seed in range(20):
        noisy = _world(scanner=dataclasses.replace(NOISE_FREE, range_noise_std_m=sigma), seed=seed)
        diffs.append(noisy.observations["agv_0"].scans[0].ranges.astype(float) - clean)
    d = np.concatenate(diffs)
    assert abs(d.mean()) < 0.001
    assert d.std() == pytest.approx(sigma, rel=0.05)


def test_scan_rejects_bad_input():
    with pytest.raises(ValueError, match="negative range"):
        Scan("s", 0.0, -1.0, 0.1, np.array([1.0, -0.5, 2.0], np.float32), 0.05, 30.0)
    with pytest.raises(ValueError, match="1-D"):
        Scan("s", 0.0, -1.0, 0.1, np.ones((2, 3), np.float32), 0.05, 30.0)
    with pytest.raises(ValueError, match="range_min"):
        Scan("s", 0.0, -1.0, 0.1, np.ones(3, np.float32), 5.0, 1.0)
    # -inf, +inf and NaN are legal REP 117 values.
    Scan("s", 0.0, -1.0, 0.1, np.array([-np.inf, np.inf, np.nan], np.float32), 0.05, 30.0)


def test_scan_carries_no_ground_truth():
    obs = _world().observations["agv_0"]
    fields = {f.name for f in dataclasses.fields(obs.scans[0])}
    assert not fields & {"kind", "object", "truth", "hit"}


def test_truth_names_the_robot_hit():
    w = _world(fleet=("agv", "raw"), spawns=((3.0, 4.0, 0.0), (6.0, 4.0, np.pi / 2)))
    obs = w.observations["agv_0"]
    scan, truth = obs.scans[0], obs.truths[0]
    raw = w.robot("raw_1")
    mid = len(scan.ranges) // 2
    assert truth.kind[mid] == HitKind.ROBOT and truth.object[mid] == raw.id
    # The Rob@Work is 0.6 m wide along x when turned by 90 deg: its face at x = 5.7.
    assert scan.ranges[mid] == pytest.approx(5.7 - 3.2, abs=1e-5)
    assert w.objects[raw.id].robot_type == "raw"
    assert np.all(truth.kind[np.isfinite(scan.ranges)] != HitKind.NONE)


def test_fused_scan_covers_360_and_lies_on_the_walls():
    for robot in ("cob", "raw", "agv"):
        w = _world(fleet=(robot,), spawns=((5.0, 4.0, 0.4),))
        fused = w.observations[f"{robot}_0"].fused
        assert fused.frame_id == f"{robot}_0/base_link" and len(fused.ranges) == 720
        assert np.all(np.isfinite(fused.ranges)), robot
        assert np.degrees(fused.angle_increment) == pytest.approx(0.5)
        xy, _ = fused.points()
        c, s = np.cos(0.4), np.sin(0.4)
        world_xy = xy @ np.array([[c, s], [-s, c]]) + [5.0, 4.0]
        gap = np.min(np.abs(np.stack([world_xy[:, 0] - 0.1, 9.9 - world_xy[:, 0],
                                      world_xy[:, 1] - 0.1, 7.9 - world_xy[:, 1]])), axis=0)
        # Each return sits in the bin of its bearing: at most a quarter bin of angular error.
        assert np.max(gap) < 0.05, robot


def test_fusion_of_hand_made_scans():
    a = Scan("a", 0.0, -np.pi / 2, np.pi / 2, np.array([1.0, 2.0, np.inf], np.float32), 0.0, 30.0)
    b = Scan("b", 0.0, -np.pi / 2, np.pi / 2, np.array([3.0, 0.5, np.nan], np.float32), 0.0, 30.0)
    fused, _ = fuse_scans([a, b], [Mount(0, 0, 0), Mount(0, 0, np.pi)], "base", n_bins=4)
    # Bins at -pi, -pi/2, 0, pi/2. a: -pi/2 -> 1, 0 -> 2, pi/2 -> no return.
    # b (turned by pi): pi/2 -> 3, pi -> 0.5, -pi/2 -> invalid.
    np.testing.assert_allclose(fused.ranges, [0.5, 1.0, 2.0, 3.0])
    fused, _ = fuse_scans([a], [Mount(0, 0, 0)], "base", n_bins=4)
    assert np.isnan(fused.ranges[0]) and np.isinf(fused.ranges[3])
    with pytest.raises(ValueError, match="one mount per scan"):
        fuse_scans([a, b], [Mount(0, 0, 0)], "base")


def _realism(**kw):
    base = dict(dropout_prob=0.0, mixed_pixel_prob=0.0, motion_distortion=False, tilt_std_deg=0.0)
    base.update(kw)
    return RealismProfile(**base)


def test_dropout_rate():
    w = _world(realism=_realism(dropout_prob=0.1), seed=3)
    r = np.concatenate([s.ranges for s in w.observations["agv_0"].scans])
    assert np.mean(np.isposinf(r)) == pytest.approx(0.1, abs=0.03)


def test_mixed_pixels_fall_between_surfaces():
    box = [{"type": "box", "center": [7.0, 4.0], "size": [0.4, 0.4]}]
    clean = _world(room_kw={"obstacles": box}).observations["agv_0"].scans[0].ranges
    mixed = _world(room_kw={"obstacles": box}, realism=_realism(mixed_pixel_prob=1.0)).observations["agv_0"].scans[0].ranges
    changed = np.flatnonzero(clean != mixed)
    assert len(changed) >= 2                      # both edges of the box
    for i in changed:
        lo = min(clean[i - 1:i + 2].min(), mixed[i])
        assert clean[i - 1:i + 2].min() - 1e-6 <= mixed[i] <= clean[i - 1:i + 2].max() + 1e-6
        assert lo >= 0


def test_mixed_pixels_skip_beams_without_a_return_quietly():
    import warnings
    from fleetsim.sim.scanner import _mixed_pixels
    r = np.array([1.0, np.inf, np.inf, 2.0, 5.0, -np.inf, -np.inf, 3.0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")                 # inf - inf used to warn here
        out = _mixed_pixels(r, _realism(mixed_pixel_prob=1.0), np.random.default_rng(0))
    assert np.array_equal(np.isfinite(out), np.isfinite(r)) and 2.0 <= out[3] <= 5.0 and 2.0 <= out[4] <= 5.0


def test_tilted_scan_plane_sees_the_floor():
    big_room = {"obstacles": []}
    w = _world(realism=_realism(tilt_std_deg=3.0), seed=5, room_kw=big_room)
    kinds = np.concatenate([t.kind for t in w.observations["agv_0"].truths])
    assert np.any(kinds == HitKind.FLOOR)
    level = _world(room_kw=big_room)
    assert not np.any(np.concatenate([t.kind for t in level.observations["agv_0"].truths]) == HitKind.FLOOR)


def test_motion_distortion_uses_each_beams_own_pose():
    cmd = {"agv_0": (0.0, 0.0, 2.0)}                 # spin at 2 rad/s
    ideal = _world()
    distorted = _world(realism=_realism(motion_distortion=True))
    for _ in range(5):
        ideal.step(cmd)
        distorted.step(cmd)
    a, b = ideal.observations["agv_0"].scans[0], distorted.observations["agv_0"].scans[0]
    np.testing.assert_allclose(ideal.robot("agv_0").pose, distorted.robot("agv_0").pose)
    assert a.time_increment == 0.0 and b.time_increment > 0
    assert b.stamp == pytest.approx(distorted.time - 540 * b.time_increment)
    # The last beam is taken at the end pose in both; earlier beams differ.
    assert a.ranges[-1] == pytest.approx(b.ranges[-1], abs=1e-5)
    assert np.mean(np.abs(a.ranges[:100] - b.ranges[:100]) > 1e-3) > 0.5
