"""Pole and corner extraction (fleetsim.localization.scan_landmarks): accuracy on simulated scenes,
occlusion handling, honest covariances, frames, and edge cases."""
import math

import numpy as np
import pytest

from conftest import box_room
from fleetsim import World, preset
from fleetsim.sim.scanner import ScannerConfig
from fleetsim.core.scan import Mount, Scan
from fleetsim.localization.scan_landmarks import CORNER, POLE, FeatureConfig, Features, extract_features

NOISY = preset("default", scanner=ScannerConfig(range_noise_std_m=0.01))


def _world(obstacles, spawns, fleet=("agv",), seed=0):
    return World(box_room(10, 8, obstacles=obstacles, spawns=spawns), fleet, NOISY, autopilot=False, seed=seed)


def _extract(w, robot="agv_0"):
    """Features of one robot, their positions and covariances in ``map`` (true pose)."""
    obs = w.observations[robot]
    f = extract_features(obs.scans, obs.mounts)
    x, y, yaw = w.robot(robot).pose
    R = np.array([[math.cos(yaw), -math.sin(yaw)], [math.sin(yaw), math.cos(yaw)]])
    return obs, f, f.xy @ R.T + [x, y], R @ f.cov @ R.T


def _hit_objects(obs, f, k):
    """World object ids hit by the beams that support feature k."""
    t = obs.truths[f.scan[k]].object[f.beams[k, 0]:f.beams[k, 1] + 1]
    return t[t >= 0]


def _box_corners(center, size, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    half = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1]]) * np.array(size) / 2
    return np.array(center) + half @ np.array([[c, s], [-s, c]])


def _nearest(points, xy):
    d = np.hypot(*(np.asarray(points) - xy).T)
    return int(np.argmin(d)), float(np.min(d))


# ------------------------------------------------------------------ accuracy -----
def test_column_is_a_pole_at_its_centre():
    w = _world([{"type": "circle", "center": [6.0, 4.0], "radius": 0.2}], [(3.0, 3.0, 0.3)])
    obs, f, xy, _ = _extract(w)
    poles = np.flatnonzero(f.kind == POLE)
    assert len(poles) >= 1
    k = poles[np.argmin(np.hypot(*(xy[poles] - [6.0, 4.0]).T))]
    assert np.hypot(*(xy[k] - [6.0, 4.0])) < 0.03
    assert set(_hit_objects(obs, f, k)) == {1}              # walls are object 0, the column 1


def test_rack_post_is_a_pole_at_its_centre():
    w = _world([{"type": "box", "center": [6.0, 4.0], "size": [0.1, 0.1], "yaw": 0.7}], [(3.0, 3.0, 0.3)])
    obs, f, xy, _ = _extract(w)
    poles = np.flatnonzero(f.kind == POLE)
    assert len(poles) >= 1
    assert min(np.hypot(*(xy[poles] - [6.0, 4.0]).T)) < 0.04


def test_box_seen_obliquely_gives_its_convex_corner():
    box = {"type": "box", "center": [6.0, 4.5], "size": [1.0, 0.6], "yaw": 1.2}
    truth = _box_corners(box["center"], box["size"], box["yaw"])
    w = _world([box], [(3.0, 3.0, 0.0)])
    obs, f, xy, _ = _extract(w)
    corners = np.flatnonzero(f.kind == CORNER)
    assert len(corners) >= 1
    for k in corners:                                       # every corner is a real one
        assert _nearest(truth, xy[k])[1] < 0.05
        assert np.all(_hit_objects(obs, f, k) == 1)
    assert not np.any(f.kind == POLE)                       # a 1 m box is no pole


@pytest.mark.parametrize("spawn", [(5.0, 4.0, 0.0), (2.0, 2.0, 0.8), (8.5, 6.5, -2.5), (1.2, 6.0, -0.3)])
def test_plain_walls_give_no_pole_and_no_convex_corner(spawn):
    _, f, _, _ = _extract(_world([], [spawn]))
    assert len(f) == 0                                      # room corners are concave


def test_a_visible_tip_of_an_occluded_surface_is_no_pole():
    # A 1 m wall piece hidden behind a column except a ~10 cm tip next to it: the tip is
    # small and free on one side only (its other neighbour, the column, is nearer).
    w = _world([{"type": "circle", "center": [4.0, 4.1], "radius": 0.3},
                {"type": "box", "center": [6.0, 4.0], "size": [0.1, 1.0]}], [(2.0, 4.0, 0.0)])
    obs, f, xy, _ = _extract(w)
    tip = np.flatnonzero(obs.truths[0].object == 2)
    assert 3 <= len(tip) <= 6                               # the scene shows the tip
    assert all(2 not in _hit_objects(obs, f, k) for k in range(len(f)))
    assert min(np.hypot(*(xy[f.kind == POLE] - [4.0, 4.1]).T)) < 0.03


def test_robot_hiding_behind_a_column():
    # agv_1 peeks out from behind the column by a few beams: no pole for it, and the
    # column's pole is unchanged.
    w = _world([{"type": "circle", "center": [4.0, 4.0], "radius": 0.2}], [(2.0, 4.0, 0.0), (6.5, 4.35, 0.0)],
               fleet=("agv", "agv"))
    robot_id = next(o.id for o in w.objects if o.name == "agv_1")
    obs, f, xy, _ = _extract(w)
    assert 1 <= np.sum(obs.truths[0].object == robot_id) <= 6
    assert all(robot_id not in _hit_objects(obs, f, k) for k in range(len(f)))
    poles = f.kind == POLE
    assert poles.sum() == 1 and np.hypot(*(xy[poles][0] - [4.0, 4.0])) < 0.03


def test_scan_and_beams_point_at_the_supporting_returns():
    obstacles = [{"type": "circle", "center": [6.0, 5.5], "radius": 0.25},
                 {"type": "box", "center": [2.5, 5.5], "size": [0.1, 0.1], "yaw": 0.3},
                 {"type": "box", "center": [6.5, 2.2], "size": [1.0, 0.6], "yaw": 0.6}]
    landmarks = {1: [obstacles[0]["center"]], 2: [obstacles[1]["center"]],
                 3: _box_corners(obstacles[2]["center"], obstacles[2]["size"], obstacles[2]["yaw"])}
    w = _world(obstacles, [(4.0, 4.0, 0.4)])
    obs, f, xy, _ = _extract(w)
    assert set(f.scan) == {0, 1}                            # both scanners contribute
    found = set()
    for k in range(len(f)):
        assert 0 <= f.beams[k, 0] <= f.beams[k, 1] < len(obs.scans[f.scan[k]].ranges)
        hit = _hit_objects(obs, f, k)
        owner = int(np.bincount(hit).argmax())
        assert np.mean(hit == owner) > 0.9
        assert _nearest(landmarks[owner], xy[k])[1] < 0.05
        found.add(owner)
    assert found == {1, 2, 3}


def test_pole_covariances_are_honest():
    """NEES e^T P^-1 e of two columns over 30 noisy seeds (pose jittered so that beam
    quantization varies too): its mean is 2 for a consistent 2-D estimate."""
    centres = np.array([[6.0, 4.0], [4.5, 5.5]])
    rng = np.random.default_rng(7)
    nees = []
    for seed in range(30):
        spawn = (3.0 + rng.uniform(-0.1, 0.1), 3.0 + rng.uniform(-0.1, 0.1), 0.3 + rng.uniform(-0.1, 0.1))
        w = _world([{"type": "circle", "center": list(c), "radius": 0.2} for c in centres], [spawn], seed=seed)
        _, f, xy, cov = _extract(w)
        poles = np.flatnonzero(f.kind == POLE)
        for c in centres:
            k, d = _nearest(xy[poles], c)
            assert d < 0.05
            e = xy[poles[k]] - c
            nees.append(e @ np.linalg.solve(cov[poles[k]], e))
    assert 1.0 < np.mean(nees) < 4.0


# -------------------------------------------------------------- synthetic scans -----
def _circle_scan(centre, radius, n=541, fov=math.radians(270), background=8.0, noise=0.0, seed=0):
    """An S300-like scan (sensor frame) of one circle in front of a far background."""
    a = -fov / 2 + np.arange(n) * fov / (n - 1)
    d = np.c_[np.cos(a), np.sin(a)]
    b = d @ np.asarray(centre, float)
    disc = b * b - np.dot(centre, centre) + radius ** 2
    hit = (disc >= 0) & (b > 0)
    r = np.where(hit, b - np.sqrt(np.where(hit, disc, 0.0)), background)
    r = r + noise * np.random.default_rng(seed).standard_normal(n)
    return Scan("test/laser", 0.0, float(a[0]), fov / (n - 1), r.astype(np.float32), 0.05, 30.0)


def test_mount_moves_features_into_the_base_frame():
    scan = _circle_scan([3.0, 0.5], 0.2, noise=0.005)
    s_feat = extract_features([scan], [Mount(0.0, 0.0, 0.0)])
    mount = Mount(0.3, -0.1, 2.0)
    b_feat = extract_features([scan], [mount])
    assert len(s_feat) == len(b_feat) == 1 and s_feat.kind[0] == POLE
    R = np.array([[math.cos(mount.yaw), -math.sin(mount.yaw)], [math.sin(mount.yaw), math.cos(mount.yaw)]])
    np.testing.assert_allclose(b_feat.xy[0], R @ s_feat.xy[0] + [mount.x, mount.y], atol=1e-9)
    np.testing.assert_allclose(b_feat.cov[0], R @ s_feat.cov[0] @ R.T, atol=1e-15)
    assert np.hypot(*(s_feat.xy[0] - [3.0, 0.5])) < 0.02


def test_cluster_at_the_field_of_view_edge_is_no_pole():
    fov = math.radians(270)
    edge = np.array([math.cos(fov / 2), math.sin(fov / 2)])   # bearing of the last beam
    f = extract_features([_circle_scan(3.0 * edge, 0.2)], [Mount(0.0, 0.0, 0.0)])
    assert len(f) == 0                                       # half of it may lie outside the view


def test_a_dropout_does_not_split_a_column():
    scan = _circle_scan([3.0, 0.0], 0.25, noise=0.005)
    r = scan.ranges.copy()
    mid = len(r) // 2
    r[mid] = np.inf
    holed = Scan(scan.frame_id, 0.0, scan.angle_min, scan.angle_increment, r, 0.05, 30.0)
    f = extract_features([holed], [Mount(0.0, 0.0, 0.0)])
    assert list(f.kind) == [POLE] and f.beams[0, 0] < mid < f.beams[0, 1]
    assert np.hypot(*(f.xy[0] - [3.0, 0.0])) < 0.02


@pytest.mark.parametrize("value", [np.inf, -np.inf, np.nan])
def test_scans_without_returns_give_no_features(value):
    scan = Scan("test/laser", 0.0, -2.0, 0.01, np.full(400, value, np.float32), 0.05, 30.0)
    f = extract_features([scan, scan], [Mount(0.0, 0.0, 0.0), Mount(0.1, 0.0, math.pi)])
    assert len(f) == 0


def test_empty_input_gives_empty_features():
    f = extract_features([], [])
    assert isinstance(f, Features) and len(f) == 0
    assert f.kind.dtype == np.int8 and f.xy.shape == (0, 2) and f.cov.shape == (0, 2, 2)
    assert f.scan.shape == (0,) and f.beams.shape == (0, 2)


def test_output_types():
    f = extract_features([_circle_scan([3.0, 0.5], 0.2)], [Mount(0.0, 0.0, 0.0)])
    assert f.kind.dtype == np.int8 and f.xy.dtype == np.float64 and f.cov.dtype == np.float64
    assert f.xy.shape == (1, 2) and f.cov.shape == (1, 2, 2) and f.beams.shape == (1, 2)
    assert np.all(np.linalg.eigvalsh(f.cov) >= FeatureConfig().cov_floor_m2 * (1 - 1e-9))


def test_mismatched_scans_and_mounts_raise():
    scan = _circle_scan([3.0, 0.5], 0.2)
    with pytest.raises(ValueError, match="one mount per scan"):
        extract_features([scan, scan], [Mount(0.0, 0.0, 0.0)])


@pytest.mark.parametrize("bad", [{"range_noise_std_m": 0.0}, {"jump_incidence_deg": 95.0},
                                 {"pole_min_points": 2}, {"circle_radius_min_m": 0.5},
                                 {"corner_angle_min_deg": 130.0}, {"fit_confidence": 1.0},
                                 {"cov_floor_m2": -1.0}])
def test_invalid_config_raises(bad):
    with pytest.raises(ValueError):
        FeatureConfig(**bad)
