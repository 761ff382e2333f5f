"""Field errors (fleetsim.sim.field): each source on its own, the presets, dead reckoning, and
the default preset left exactly as it was."""
import dataclasses

import numpy as np
import pytest

from fleetsim import World, preset
from fleetsim.sim.field import (FIELD, FieldErrors, Gyro, LandmarkDetection, OdometryCalibration, RobotErrors,
                            ScanTiming, WheelSlip)
from fleetsim.sim.localizer import map_floor
from fleetsim.sim.odometry import ODOMETRY_PROFILES, relative_pose
from fleetsim.localization.consistency import nees, pose_error
from fleetsim.localization.dead_reckoning import DeadReckoningFilter, DeadReckoningModel
from fleetsim.localization.motion import OdometryNoise

NO_NOISE = ODOMETRY_PROFILES["none"]

# A seeded default-preset episode (machine room, raw + cob, EKF, 40 steps) as the code
# before the field errors computed it: true pose, estimate, covariance diagonal, odometry
# pose and a checksum of the fused scan, per robot.
BEFORE = {
    "raw_0": ([11.348495087563096, 3.7805404093685806, 1.9496739782084953],
              [11.349097415694327, 3.7802952921181903, 1.950530216264669],
              [3.1841944577640264e-07, 6.229083618715129e-07, 1.304399900798229e-07],
              [11.34423665157198, 3.783684126883049, 1.9361843335345643], 26.079116821289062),
    "cob_1": ([11.007507935175406, 6.296132421435214, 1.6768809862723293],
              [11.007625521717088, 6.296098933107784, 1.6771468542803039],
              [8.459698487933294e-08, 9.652887538301195e-07, 8.253556375272661e-08],
              [10.963607892961463, 6.299205232298299, 1.6915876621378754], 23.46071434020996),
}


def test_the_default_preset_episode_is_unchanged():
    w = World("machine_room", ("raw", "cob"), preset("default"), localization="ekf", seed=3)
    for _ in range(40):
        obs = w.step()
    for n, (true, est, var, odo, ranges) in BEFORE.items():
        assert w.robot(n).pose.tolist() == true
        assert obs[n].estimate.pose.tolist() == est
        assert np.diag(obs[n].estimate.covariance).tolist() == var
        assert obs[n].odometry.pose.tolist() == odo
        assert float(obs[n].fused.ranges[::97].sum()) == ranges
        assert obs[n].estimate.stamp is None and np.isnan(obs[n].odometry.gyro)


def test_presets():
    for name in ("default", "thesis"):
        assert preset(name).field is None
    for name in ("field", "thesis-field", "realistic", "thesis-realistic"):
        assert preset(name).field == FIELD
    assert preset("thesis-field").scan_hz == 10.0 and preset("thesis-field").realism is None
    assert preset("realistic").realism is not None
    with pytest.raises(ValueError, match="field must be a FieldErrors"):
        preset("default", field="on")
    with pytest.raises(ValueError, match="FieldErrors: slip"):
        FieldErrors(slip=Gyro())
    with pytest.raises(ValueError, match="min_beams"):
        LandmarkDetection(min_beams=0)


def _straight(errors: FieldErrors, steps=30, speed=0.5, dt=0.08, seed=0):
    """Increments a robot reports driving straight at constant speed (no zero-mean noise)."""
    r = RobotErrors(errors, np.random.default_rng(seed))
    d = np.array([speed * dt, 0.02 * dt, 0.3 * dt])
    r._last = d.copy()                    # already at speed
    return r, np.array([r.corrupt(d, dt) for _ in range(steps)]) / d


def test_calibration_is_drawn_per_robot_and_held():
    errors = FieldErrors(calibration=OdometryCalibration())
    ratios = []
    for seed in range(40):
        _, ratio = _straight(errors, seed=seed)
        assert np.ptp(ratio, axis=0).max() < 1e-12        # held over the episode
        ratios.append(ratio[0])
    spread = np.std(ratios, axis=0)
    cal = errors.calibration
    np.testing.assert_allclose(spread, [cal.forward_scale_std, cal.lateral_scale_std, cal.rotation_scale_std],
                               rtol=0.35)


def test_slip_comes_in_bursts_on_acceleration_and_not_at_constant_speed():
    slip = WheelSlip()
    r, ratio = _straight(FieldErrors(slip=slip), steps=500)
    # at 0.3 rad/s (0.3 of the reference yaw rate) bursts do start, each over several steps
    slipping = np.abs(ratio[:, 0] - 1) > 1e-12
    assert 0 < slipping.mean() < 0.5
    starts = np.flatnonzero(slipping[1:] & ~slipping[:-1])
    assert slipping.sum() / max(len(starts), 1) >= 2       # bursts, not white noise
    calm = RobotErrors(FieldErrors(slip=slip), np.random.default_rng(0))
    d = np.array([0.04, 0.0, 0.0])
    calm._last = d.copy()
    assert all(np.array_equal(calm.corrupt(d, 0.08), d) for _ in range(500))    # cruising straight: no slip
    hard = RobotErrors(FieldErrors(slip=slip), np.random.default_rng(0))
    hits = 0
    for _ in range(200):                  # 1 m/s^2 starts from standstill
        hard._last = np.zeros(3)
        hits += not np.array_equal(hard.corrupt(np.array([0.0064, 0.0, 0.0]), 0.08), [0.0064, 0.0, 0.0])
        hard.slip_left_s = 0.0
    assert hits > 0


def _field_world(errors, localization="ekf", fleet=("cob",), seed=1, world="machine_room", **kw):
    return World(world, fleet, preset("default", field=errors, **kw), localization=localization, seed=seed)


def test_field_errors_leave_the_trajectories_and_scans_alone():
    plain = World("machine_room", ("cob", "raw"), preset("default"), seed=4)
    field = World("machine_room", ("cob", "raw"), preset("default", field=FieldErrors(
        calibration=OdometryCalibration(), slip=WheelSlip(), landmarks=LandmarkDetection())), seed=4)
    for _ in range(30):
        a, b = plain.step(), field.step()
    for n in plain.robot_names:
        assert plain.robot(n).pose.tolist() == field.robot(n).pose.tolist()
        np.testing.assert_array_equal(a[n].fused.ranges, b[n].fused.ranges)
        assert not np.array_equal(a[n].odometry.pose, b[n].odometry.pose)


def test_scan_timing_stamps_scans_and_publishes_the_estimate_for_the_stamp():
    timing = ScanTiming()
    w = _field_world(FieldErrors(timing=timing))
    errs_stamp, errs_now = [], []
    for _ in range(150):
        obs = w.step()["cob_0"]
        assert obs.scans[0].stamp == pytest.approx(w.time - timing.sweep_s)
        assert obs.estimate.stamp == obs.scans[0].stamp
        truth = w.true_pose_at("cob_0", obs.estimate.stamp)
        moved = np.hypot(*relative_pose(truth, w.robot("cob_0").pose)[:2])
        if moved > 0.02:
            errs_stamp.append(np.hypot(*pose_error(obs.estimate.pose, truth)[:2]))
            errs_now.append(np.hypot(*pose_error(obs.estimate.pose, w.robot("cob_0").pose)[:2]))
    assert len(errs_stamp) > 20
    assert np.sqrt(np.mean(np.square(errs_stamp))) < 0.5 * np.sqrt(np.mean(np.square(errs_now)))
    assert np.sqrt(np.mean(np.square(errs_stamp))) < 0.02


def test_landmarks_carry_the_maps_survey_error_and_the_scanners_limits():
    lm = LandmarkDetection()
    w = _field_world(FieldErrors(landmarks=lm))
    moved = w.localizer.map_landmarks.xy - w.landmarks.xy
    assert np.std(moved) == pytest.approx(lm.map_error_std_m, rel=0.2)
    assert w.localizer.ekf_config.max_range_m == lm.max_range_m
    assert w.localizer.filters["cob_0"].lm_xy.tolist() == w.localizer.map_landmarks.xy.tolist()
    again = _field_world(FieldErrors(landmarks=lm))
    assert np.array_equal(again.localizer.map_landmarks.xy, w.localizer.map_landmarks.xy)   # seeded
    correct = associated = 0
    for _ in range(60):
        est = w.step()["cob_0"].estimate
        correct, associated = correct + est.correct, associated + est.associated
    assert associated > 0 and correct <= associated            # counted, wrong ones kept in the count


def test_the_map_floor_is_the_covariance_the_map_error_alone_leaves():
    x = np.array([0.0, 0.0, 0.3])
    lms = np.array([[3.0, 1.0], [-2.0, 4.0], [1.0, -3.0], [5.0, 5.0]])
    rng = np.random.default_rng(0)
    std = 0.02
    # Monte Carlo: the pose that explains exact range-bearing measurements best against landmarks
    # moved by the map error (least squares, each landmark's residual whitened by its A^-1)
    from scipy.optimize import least_squares

    def h(p, lm):
        d = lm - p[:2]
        return np.stack([np.hypot(d[:, 0], d[:, 1]), np.arctan2(d[:, 1], d[:, 0]) - p[2]], axis=1)

    d0 = lms - x[:2]
    q = np.sum(d0 ** 2, axis=1)
    A_inv = [np.linalg.inv([[-dx / np.sqrt(qq), -dy / np.sqrt(qq)], [dy / qq, -dx / qq]]) for (dx, dy), qq in zip(d0, q)]
    z = h(x, lms)

    def residual(p, lm):
        return np.concatenate([a @ r for a, r in zip(A_inv, h(p, lm) - z)])
    poses = np.array([least_squares(residual, x, args=(lms + std * rng.standard_normal(lms.shape),)).x
                      for _ in range(400)])
    floor = map_floor(x, np.zeros((3, 3)), lms, std)
    np.testing.assert_allclose(np.cov(poses.T), floor, atol=0.2 * np.abs(floor).max())
    big = np.eye(3)
    assert np.array_equal(map_floor(x, big, lms, std), big)        # never lowers a covariance


def test_dead_reckoning_needs_no_map_and_its_covariance_grows_honestly():
    errors = FieldErrors(OdometryCalibration(), WheelSlip(), None, None, Gyro())
    finals, growth = [], []
    for seed in range(8):
        w = _field_world(errors, localization={"raw_0": "dead-reckoning", "cob_1": "ekf"},
                         fleet=("raw", "cob"), seed=seed)
        assert isinstance(w.localizer.filters["raw_0"], DeadReckoningFilter)
        trace = []
        for _ in range(375):
            obs = w.step()["raw_0"]
            trace.append(np.trace(obs.estimate.covariance[:2, :2]))
            assert np.isfinite(obs.odometry.gyro)
        growth.append(trace[-1] > 4 * trace[0])     # (not monotonic: a scale error's share shrinks on the way back)
        finals.append(nees(pose_error(obs.estimate.pose, w.robot("raw_0").pose), obs.estimate.covariance))
    assert all(growth)
    assert 0.5 < np.mean(finals) < 3 * 3          # 3 dof; 8 runs: neither wildly conservative nor overconfident
    with pytest.raises(ValueError, match="unknown localization mode"):
        _field_world(errors, localization="dead_reckoning")


def test_dead_reckoning_carries_an_outside_fusion_into_its_calibration_states():
    model = DeadReckoningModel(0.01, 0.02, 0.005, 0.001, 0.0)
    f = DeadReckoningFilter([0.0, 0.0, 0.0], NO_NOISE, model)
    for _ in range(100):
        f.predict([0.04, 0.01, 0.005], 0.005, 0.08)
    S0, x0, h0 = f.S.copy(), f.x.copy(), f.h.copy()
    R = np.diag([1e-4, 1e-4, 1e-5])                 # a pose measurement fused from outside
    z = x0 + np.array([0.05, -0.02, 0.01])
    P = S0[:3, :3]
    K = P @ np.linalg.inv(P + R)
    f.kf.x, f.kf.P = x0 + K @ (z - x0), (np.eye(3) - K) @ P
    f._absorb_outside_fusion()
    Kj = S0[:, :3] @ np.linalg.inv(P + R)           # the joint update, done directly
    np.testing.assert_allclose(f.h, h0 + Kj[3:] @ (z - x0), atol=1e-12)
    np.testing.assert_allclose(f.S, S0 - Kj @ S0[:3, :], atol=1e-12)


def test_what_the_filters_assume_of_calibration_and_slip():
    from fleetsim.sim.field import filter_odometry, slip_variance
    n = OdometryNoise()
    assert filter_odometry(n, None, 0.08) is n
    wide = filter_odometry(n, FIELD, 0.08)
    assert wide.alpha1 > n.alpha1 and wide.alpha3 > n.alpha3
    assert dataclasses.replace(wide, alpha1=n.alpha1, alpha3=n.alpha3) == n
    assert slip_variance(None, np.ones(3), np.ones(3), 0.08) is None
    cruise = np.array([0.08, 0.0, 0.0])
    assert np.all(slip_variance(WheelSlip(), cruise, cruise, 0.08) == 0)        # no slip expected at cruise
    turn = np.array([0.04, 0.0, 0.1])
    fast = slip_variance(WheelSlip(), turn, turn, 0.08)
    slow = slip_variance(WheelSlip(), turn / 4, turn / 4, 0.08)
    assert fast[2] > 16 * slow[2] > 0                  # a faster turn: more likely to slip, and by more
