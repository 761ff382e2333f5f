"""The pymunk world: determinism, limits, collisions, bad commands, frames, object kinds."""

import numpy as np
import pytest

import fleetsim.sim.movers as movers
from conftest import box_room
from fleetsim import World, preset
from fleetsim.sim.movers import Footprint, MoverType, ScannerMount
from fleetsim.core.scan import HitKind


def _episode(seed, steps=40, **kw):
    w = World("machine_room", ("cob", "raw", "agv"), preset("realistic"), obstacles=("person", "cart"),
              unmapped_objects=2, parked_robots=1, seed=seed, **kw)
    poses, ranges, kinds = [], [], []
    for _ in range(steps):
        obs = w.step()
        poses.append(np.array([m.pose for m in w.movers]))
        for o in obs.values():
            ranges += [s.ranges for s in o.scans] + [o.fused.ranges]
            kinds += [t.kind for t in o.truths]
    return w, np.array(poses), np.concatenate(ranges), np.concatenate(kinds)


def test_same_seed_same_episode_bit_for_bit():
    _, p1, r1, k1 = _episode(7)
    _, p2, r2, k2 = _episode(7)
    np.testing.assert_array_equal(p1, p2)
    np.testing.assert_array_equal(r1, r2)          # NaNs compare equal here
    np.testing.assert_array_equal(k1, k2)
    _, p3, _, _ = _episode(8)
    assert not np.array_equal(p1, p3)


def test_reset_replays_the_episode():
    w, p1, r1, _ = _episode(3, steps=10)
    w.reset(3)
    poses = []
    for _ in range(10):
        w.step()
        poses.append(np.array([m.pose for m in w.movers]))
    np.testing.assert_array_equal(np.array(poses), p1)


def test_no_tunnelling_at_top_speed():
    # A 5 cm thin wall across the room; the Rob@Work drives into it at full speed.
    thin = {"type": "box", "center": [6.0, 4.0], "size": [0.05, 7.6]}
    w = World(box_room(10, 8, obstacles=[thin], spawns=[(3.0, 4.0, 0.0)]), ("raw",), autopilot=False, seed=0)
    raw = w.robot("raw_0")
    max_x = -np.inf
    for _ in range(60):                               # 4.8 s at up to 1.2 m/s
        w.step({"raw_0": (5.0, 0.0, 0.0)})
        corners = raw.type.footprint.vertices() + raw.pose[:2]   # yaw stays 0
        max_x = max(max_x, corners[:, 0].max())
    assert max_x < 6.0 - 0.025 + 0.01, f"penetrated the wall by {max_x - 5.975:.3f} m"
    assert max_x > 5.9                                 # it did reach the wall
    assert abs(raw.pose[2]) < 0.05


def test_speed_and_acceleration_limits():
    w = World(box_room(20, 8, spawns=[(2.0, 4.0, 0.0)]), ("cob",), autopilot=False, seed=0)
    cob = w.robot("cob_0")
    t = cob.type
    speeds = []
    for _ in range(20):
        w.step({"cob_0": (50.0, 0.0, 0.0)})           # far beyond the top speed
        speeds.append(np.hypot(*cob.body.velocity))
    speeds = np.array(speeds)
    rates = []
    for _ in range(10):
        w.step({"cob_0": (0.0, 0.0, -9.0)})           # far beyond the yaw-rate limit
        rates.append(cob.body.angular_velocity)
    assert min(rates) == pytest.approx(-t.max_yaw_rate_rps) and min(rates) >= -t.max_yaw_rate_rps - 1e-9
    assert speeds.max() <= t.max_speed_mps + 1e-9
    assert speeds[-1] == pytest.approx(t.max_speed_mps, rel=1e-6)
    assert np.all(np.diff(np.r_[0.0, speeds]) <= t.max_accel_mps2 * w.period_s + 1e-9)


@pytest.mark.parametrize("cmd, match", [((np.nan, 0, 0), "finite"), ((0, np.inf, 0), "finite"),
                                        ((1.0, 0.0), r"shape \(3,\)"), (("a", "b", "c"), "real numbers")])
def test_bad_commands_raise_naming_the_robot(cmd, match):
    w = World(box_room(), ("cob",), seed=0)
    with pytest.raises(ValueError, match=f"cob_0.*{match}"):
        w.step({"cob_0": cmd})


def test_unknown_robot_and_types():
    w = World(box_room(), ("cob",), seed=0)
    with pytest.raises(KeyError, match="raw_7"):
        w.step({"raw_7": (0, 0, 0)})
    with pytest.raises(ValueError, match="unknown robot type 'r2d2'"):
        World(box_room(), ("r2d2",))
    with pytest.raises(ValueError, match="unknown obstacle type"):
        World(box_room(), ("cob",), obstacles=("dog",))
    with pytest.raises(ValueError, match="unknown world"):
        World("atlantis", ("cob",))


def test_rep105_frame_names():
    w = World(box_room(), ("cob", "raw"), seed=0)
    assert w.robot_names == ["cob_0", "raw_1"]
    frames = [s.frame_id for s in w.observations["cob_0"].scans]
    assert frames == ["cob_0/laser_front", "cob_0/laser_left", "cob_0/laser_right"]
    assert [s.frame_id for s in w.observations["raw_1"].scans] == ["raw_1/laser_front", "raw_1/laser_rear"]
    assert w.observations["raw_1"].fused.frame_id == "raw_1/base_link"


def test_stc_obj_stc_rob_and_moving_obstacles_appear_in_truth():
    w = World("machine_room", ("cob", "raw"), obstacles=("person", "cart"), unmapped_objects=3,
              parked_robots=2, seed=4)
    kinds = {o.kind for o in w.objects}
    assert {HitKind.MAP, HitKind.UNMAPPED, HitKind.ROBOT, HitKind.OBSTACLE} <= kinds
    parked = [o for o in w.objects if o.name.startswith("parked_")]
    assert len(parked) == 2 and all(o.robot_type in movers.ROBOT_TYPES for o in parked)
    seen = set()
    start = {o.name: p.copy() for o, p in zip(w.movers, [m.pose for m in w.movers])}
    for _ in range(150):
        for o in w.step().values():
            for t in o.truths:
                seen |= set(np.unique(t.object[t.object >= 0]).tolist())
    seen_kinds = {w.objects[i].kind for i in seen}
    assert {HitKind.MAP, HitKind.UNMAPPED, HitKind.ROBOT, HitKind.OBSTACLE} <= seen_kinds
    assert any(w.objects[i].name.startswith("parked_") for i in seen)
    # Unmapped objects are not in the exported map; moving obstacles moved.
    assert all(np.hypot(*(m.pose[:2] - start[m.name][:2])) > 0.5 for m in w.movers if m not in w.robots)


def test_a_new_robot_type_is_one_table_entry(monkeypatch):
    tri = MoverType("tri", "tri", Footprint(((0.35, 0.0), (-0.2, 0.3), (-0.2, -0.3))), 0.5, 1.0, 1.0, 1.0,
                    2.0, 50.0, (ScannerMount("laser_front", 0.2, 0.0, 0.0),))
    monkeypatch.setitem(movers.ROBOT_TYPES, "tri", tri)
    w = World(box_room(), ("tri", "cob"), seed=0)
    for _ in range(30):
        obs = w.step()
    assert [s.frame_id for s in obs["tri_0"].scans] == ["tri_0/laser_front"]
    assert w.robot("tri_0").navigator.goals_reached >= 0
    assert len(obs["tri_0"].fused.ranges) == 720


def test_config_presets_and_validation():
    assert preset("thesis").scan_hz == 10.0 and preset("thesis").substeps == 5
    assert preset("default").scan_hz == 12.5 and preset("default").collision_slop_m == pytest.approx(1e-3)
    with pytest.raises(ValueError, match="unknown SimConfig field"):
        preset("default", scan_rate=3)
    with pytest.raises(ValueError, match="integer multiple"):
        preset("default", physics_hz=33.0)
    with pytest.raises(ValueError, match="unknown SimConfig preset"):
        preset("turbo")
    w = World(box_room(), ("cob",), preset("thesis"), seed=0)
    w.step()
    assert w.time == pytest.approx(0.1)
    assert w.space.collision_slop == pytest.approx(1e-3)


def test_placement_errors_are_clear():
    with pytest.raises(ValueError, match="no room to place"):
        World(box_room(3, 3), ("raw",) * 12, seed=0)
    with pytest.raises(ValueError, match="unmapped_objects"):
        World(box_room(), ("cob",), unmapped_objects=-1)


def test_the_ekf_extractor_assumes_the_scanners_range_noise_unless_told_otherwise():
    from fleetsim.sim.config import ScannerConfig, preset
    from fleetsim.localization.scan_landmarks import FeatureConfig
    noisy = World("lab", ("cob",), preset("default", scanner=ScannerConfig(range_noise_std_m=0.03)), seed=0)
    assert noisy.localizer.feature_config.range_noise_std_m == 0.03
    told = preset("default", scanner=ScannerConfig(range_noise_std_m=0.03), features=FeatureConfig())
    assert World("lab", ("cob",), told, seed=0).localizer.feature_config.range_noise_std_m == 0.01
    assert preset("default", scanner=ScannerConfig(range_noise_std_m=0.0)).feature_config() == FeatureConfig()
    with pytest.raises(ValueError, match="features must be a FeatureConfig"):
        preset("default", features={"range_noise_std_m": 0.03})


def test_a_pose_source_of_ones_own_publishes_the_poses():
    """World(pose_source=...) is the seam behind localization=: here every robot is
    published 1 m east of its true pose, with the covariance we say."""
    from fleetsim.sim.localizer import PoseEstimate

    class OneMetreOff:
        filters = {}

        def reset(self, robots, rng, field_rng=None):
            return {r.name: PoseEstimate(r.pose + [1.0, 0.0, 0.0], np.eye(3)) for r in robots}

        def step(self, robot, obs):
            return PoseEstimate(robot.pose + [1.0, 0.0, 0.0], np.eye(3) * 0.5)

        def mode_of(self, robot):
            return "one-metre-off"

    w = World("lab", ("cob", "raw"), pose_source=OneMetreOff(), seed=0)
    obs = w.step()
    for name in w.robot_names:
        np.testing.assert_allclose(obs[name].estimate.pose, w.robot(name).pose + [1.0, 0.0, 0.0])
    assert w.localizer is w.pose_source and w.localizer.mode_of("cob_0") == "one-metre-off"
    with pytest.raises(ValueError, match="not both"):
        World("lab", ("cob",), localization="ekf", pose_source=OneMetreOff())


def test_observation_hooks_run_after_each_step_and_their_estimates_are_returned():
    import dataclasses as dc
    w = World("lab", ("cob", "raw"), localization="ekf", seed=0)
    seen = []

    def hook(world, observations):
        seen.append((world.time, sorted(observations)))
        e = observations["raw_1"].estimate
        observations["raw_1"].estimate = dc.replace(e, pose=np.zeros(3))

    w.observation_hooks.append(hook)
    obs = w.step()
    w.step()
    assert [t for t, _ in seen] == pytest.approx([w.period_s, 2 * w.period_s])
    assert seen[0][1] == ["cob_0", "raw_1"]
    np.testing.assert_array_equal(obs["raw_1"].estimate.pose, np.zeros(3))


def test_step_times_sum_the_phases_of_a_step():
    w = World("lab", ("cob", "raw"), localization="ekf", seed=0)
    w.step()
    w.times.clear()
    for _ in range(3):
        w.step()
    t = w.times.seconds
    assert set(t) == {"autopilot", "physics", "scans", "pose", "hooks", "step"}
    assert 0 < t["autopilot"] + t["scans"] + t["pose"] + t["physics"] <= t["step"] * (1 + 1e-6)


def test_the_fulfilment_hall_places_500_robots_apart():
    from fleetsim.sim.world import SPAWN_GAP_M
    w = World("fulfilment_hall", tuple("raw" if i % 2 else "cob" for i in range(500)), localization="grt", seed=0)
    xy, r = w.mover_poses()[:, :2], w._dyn_local["radius"]
    gap = np.hypot(xy[:, None, 0] - xy[None, :, 0], xy[:, None, 1] - xy[None, :, 1]) - r[:, None] - r[None, :]
    np.fill_diagonal(gap, np.inf)
    assert len(w.robots) == 500 and gap.min() >= SPAWN_GAP_M - 1e-9
    w.step()


def test_the_teammates_a_filter_masks_are_the_fleets_estimates_at_that_moment(monkeypatch):
    """The localizer keeps the fleet's shared estimates as rows it refreshes once per pass;
    every teammate check must still see what the filters and true poses hold at the call,
    also after a hook fused into a filter between steps."""
    import fleetsim.sim.localizer as localizer
    w = World("machine_room", ("cob", "raw", "cob", "raw", "raw"), seed=3,
              localization={"cob_0": "ekf", "raw_1": "ekf", "cob_2": "dead-reckoning", "raw_3": "ekf"})
    src, calls = w.pose_source, []

    def check(xy, cov, x_o, P_o, poses, covs, radii):
        me = next(r for r in src.robots if r.name in src.filters and src.filters[r.name].x is not None
                  and np.array_equal(src.filters[r.name].x, x_o))
        others = [r for r in src.robots if r is not me]
        live = [(src.filters[r.name].x, src.filters[r.name].P) if r.name in src.filters
                else (r.pose, np.zeros((3, 3))) for r in others]
        np.testing.assert_array_equal(poses, [x for x, _ in live])
        np.testing.assert_array_equal(covs, [P for _, P in live])
        calls.append(me.name)
        return np.zeros(len(xy), bool)

    def fuse(world, observations):           # as a cooperative layer does, between passes
        f = world.pose_source.filters["raw_1"]
        f.kf.x = f.kf.x + [0.01, 0.0, 0.0]

    monkeypatch.setattr(localizer, "on_teammates", check)
    w.observation_hooks.append(fuse)
    for _ in range(6):
        w.step()
    assert set(calls) == {"cob_0", "raw_1", "raw_3"} and len(calls) >= 12
