"""The pose EKF: Jacobians, prediction, association, bad input, and consistency in the sim."""
import dataclasses

import numpy as np
import pytest

from fleetsim import World, preset
from fleetsim.localization.consistency import chi2_band, monte_carlo_nees, nees, pose_error
from fleetsim.localization.ekf import EKFConfig, PoseEKF
from fleetsim.localization.ekf_kernels import _jacobians, _stacked_hx
from fleetsim.localization.scan_landmarks import CORNER, POLE, Features
from fleetsim.core.pose import compose
from fleetsim.localization.motion import OdometryNoise


@dataclasses.dataclass
class Landmarks:
    kind: np.ndarray
    xy: np.ndarray


def _features(xy_base, kind=POLE, std=0.02):
    xy = np.atleast_2d(np.asarray(xy_base, float))
    n = len(xy)
    return Features(np.full(n, kind, np.int8), xy, np.tile(np.eye(2) * std ** 2, (n, 1, 1)),
                    np.zeros(n, int), np.zeros((n, 2), int))


def _to_base(pose, xy):
    c, s = np.cos(pose[2]), np.sin(pose[2])
    d = np.asarray(xy, float) - pose[:2]
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


def test_measurement_jacobian_matches_finite_differences(rng):
    lm = rng.uniform(-5, 5, (6, 2))
    x = np.array([0.3, -0.7, 2.9])
    H = _jacobians(x, lm).reshape(-1, 3)
    num = np.zeros_like(H)
    for k in range(3):
        dx = np.zeros(3)
        dx[k] = 1e-6
        d = _stacked_hx(x + dx, lm) - _stacked_hx(x - dx, lm)
        d[1::2] = (d[1::2] + np.pi) % (2 * np.pi) - np.pi
        num[:, k] = d / 2e-6
    np.testing.assert_allclose(H, num, atol=1e-6)


def test_prediction_composes_odometry_and_jacobian_is_right():
    f = PoseEKF([1.0, 2.0, 0.5], OdometryNoise(), Landmarks(np.array([0]), np.zeros((1, 2))),
                EKFConfig(backend="filterpy"))      # filterpy's filter keeps F
    u = np.array([0.1, 0.05, 0.3])
    x0 = f.x.copy()
    f.predict(u)
    np.testing.assert_allclose(f.x, compose(x0, u))
    F = f.kf.F
    for k in range(3):
        dx = np.zeros(3)
        dx[k] = 1e-6
        num = (compose(x0 + dx, u) - compose(x0 - dx, u)) / 2e-6
        np.testing.assert_allclose(F[:, k], num, atol=1e-6)
    assert np.all(np.linalg.eigvalsh(f.P) > 0)


def test_update_pulls_toward_truth_and_shrinks_covariance():
    truth = np.array([2.0, 1.0, 0.2])
    lms = Landmarks(np.array([POLE, POLE, CORNER]), np.array([[5.0, 1.0], [2.0, 4.0], [0.0, -1.0]]))
    f = PoseEKF(truth + [0.15, -0.1, 0.03], OdometryNoise(), lms, P0=np.diag([0.04, 0.04, 0.004]))
    feats = _features(_to_base(truth, lms.xy))
    feats = dataclasses.replace(feats, kind=lms.kind.copy())
    P_before = f.P.copy()
    report = f.update(feats)
    assert len(report.pairs) == 3 and report.rejected_gate == 0
    assert np.hypot(*(f.x[:2] - truth[:2])) < 0.05
    assert np.trace(f.P) < 0.5 * np.trace(P_before)


def test_bearing_residual_wraps_at_pi():
    truth = np.array([0.0, 0.0, np.pi - 0.01])
    lms = Landmarks(np.array([POLE]), np.array([[-4.0, 0.0]]))     # straight ahead, bearing ~0
    behind = Landmarks(np.array([POLE]), np.array([[4.0, 0.05]]))  # behind: bearing near +-pi
    for lm in (lms, behind):
        f = PoseEKF(truth, OdometryNoise(), lm, P0=np.diag([0.01, 0.01, 0.01]))
        f.update(_features(_to_base(truth, lm.xy)))
        assert abs(f.x[2] - truth[2]) < 0.01


def test_ambiguous_and_gated_features_are_rejected():
    truth = np.zeros(3)
    twins = Landmarks(np.array([POLE, POLE]), np.array([[3.0, 0.0], [3.0, 0.15]]))
    f = PoseEKF(truth, OdometryNoise(), twins, P0=np.diag([0.09, 0.09, 0.01]))
    report = f.update(_features([[3.0, 0.07]]))
    assert report.rejected_ambiguous == 1 and len(report.pairs) == 0
    far = Landmarks(np.array([POLE]), np.array([[3.0, 0.0]]))
    f = PoseEKF(truth, OdometryNoise(), far, P0=np.diag([1e-4, 1e-4, 1e-4]))
    report = f.update(_features([[3.0, 2.0]]))
    assert report.rejected_gate == 1 and len(report.pairs) == 0
    # A corner never associates with a pole.
    report = f.update(_features([[3.0, 0.0]], kind=CORNER))
    assert len(report.pairs) == 0


def test_bad_input():
    lm = Landmarks(np.array([POLE]), np.zeros((1, 2)))
    with pytest.raises(ValueError, match="positive definite"):
        PoseEKF(np.zeros(3), OdometryNoise(), lm, P0=np.diag([1.0, -1.0, 1.0]))
    with pytest.raises(ValueError, match="symmetric"):
        PoseEKF(np.zeros(3), OdometryNoise(), lm, P0=np.array([[1.0, 0.5, 0], [0, 1.0, 0], [0, 0, 1.0]]))
    f = PoseEKF(np.zeros(3), OdometryNoise(), lm)
    with pytest.raises(ValueError, match="odometry increment"):
        f.predict([0.1, np.nan, 0.0])
    with pytest.raises(ValueError, match="odometry increment"):
        f.predict([0.1, 0.0])
    with pytest.warns(RuntimeWarning, match="dead-reckons"):
        f = PoseEKF(np.zeros(3), OdometryNoise(), None)
    f.predict([0.1, 0.0, 0.0])
    assert f.update(_features([[1.0, 0.0]])).n_features == 1


def test_band():
    lo, hi = chi2_band(10, 3)
    assert lo == pytest.approx(1.679, abs=0.001) and hi == pytest.approx(4.698, abs=0.001)


def _runs(world_name, fleet, runs, steps, commands=None, **kw):
    all_nees, errors, assoc, correct = [], [], 0, 0
    for seed in range(runs):
        w = World(world_name, fleet, preset("default"), localization="ekf", seed=seed, **kw)
        name = w.robot_names[0]
        series = []
        for k in range(steps):
            obs = w.step(commands(k) if commands else None)[name]
            e = pose_error(obs.estimate.pose, w.robot(name).pose)
            series.append(nees(e, obs.estimate.covariance))
            errors.append(e)
            assoc += obs.estimate.associated
            correct += obs.estimate.correct
        all_nees.append(series)
    return monte_carlo_nees(np.array(all_nees)), np.array(errors), correct / max(assoc, 1)


def test_consistent_in_the_machine_room():
    judged, errors, accuracy = _runs("machine_room", ("raw", "cob"), runs=10, steps=150)
    lo, hi = judged["nees_band"]
    assert lo <= judged["mean_nees"] <= hi, judged["mean_nees"]
    assert np.sqrt(np.mean(np.sum(errors[:, :2] ** 2, axis=1))) < 0.1
    assert accuracy > 0.97


def test_tracks_through_a_sharp_rotation():
    spin = lambda k: {"raw_0": (0.0, 0.0, 1.2 if k < 40 else -1.2)}  # noqa: E731
    judged, errors, _ = _runs("machine_room", ("raw",), runs=10, steps=80, commands=spin, autopilot=False)
    assert np.max(np.abs(errors[:, 2])) < 0.05
    assert judged["mean_nees"] <= judged["nees_band"][1]


def test_grt_mode_publishes_the_truth():
    w = World("lab", ("cob",), localization="grt", seed=0)
    obs = w.step()["cob_0"]
    np.testing.assert_array_equal(obs.estimate.pose, w.robot("cob_0").pose)
    assert not np.any(obs.estimate.covariance)
    with pytest.raises(ValueError, match="unknown localization mode"):
        World("lab", ("cob",), localization="amcl")


def test_error_grows_in_the_corridor_and_recovers_in_the_room():
    from fleetsim.benchmarks.studies.localization import corridor_run
    r = corridor_run(seed=1)
    where = np.array(r["track"]["where"])
    assert where[0] == "corridor" and where[-1] == "room"
    # Uncertainty grows over the corridor's featureless middle ...
    assert r["corridor_peak_std_m"] > 3 * r["start_std_m"]
    # ... and collapses again in the feature-rich room, as does the error.
    assert r["room_final_std_m"] < 0.2 * r["corridor_peak_std_m"]
    assert r["room_rmse_m"] < r["corridor_rmse_m"]


def test_per_robot_localization_modes():
    w = World("lab", ("cob", "raw"), localization={"cob_0": "ekf"}, seed=0)
    obs = w.step()
    assert obs["cob_0"].estimate.covariance.any() and not obs["raw_1"].estimate.covariance.any()
    with pytest.raises(ValueError, match="unknown robot"):
        World("lab", ("cob",), localization={"cob_9": "ekf"})


def test_scan_truth_never_reaches_the_filter():
    """Shuffling every beam's hit ids and kinds changes the scoring, never the estimate."""
    from fleetsim.sim.observation import RobotObservation
    from fleetsim.core.scan import ScanTruth

    def run(shuffle):
        w = World("machine_room", ("raw",), localization="ekf", seed=5)
        inner = w.localizer.step
        rng = np.random.default_rng(0)

        def step(robot, obs):
            if shuffle:
                truths = tuple(ScanTruth(t.frame_id, t.stamp, rng.permutation(t.kind), rng.permutation(t.object))
                               for t in obs.truths)
                obs = RobotObservation(obs.robot, obs.scans, truths, obs.mounts, obs.odometry)
            return inner(robot, obs)
        w.localizer.step = step
        return [w.step()["raw_0"].estimate for _ in range(40)]
    clean, shuffled = run(False), run(True)
    for a, b in zip(clean, shuffled):
        np.testing.assert_array_equal(a.pose, b.pose)
        np.testing.assert_array_equal(a.covariance, b.covariance)
    assert sum(e.correct for e in clean) > sum(e.correct for e in shuffled)


def test_the_compiled_backend_equals_filterpys_filter(rng):
    """The compiled predict / update give filterpy's numbers (to rounding) on random
    landmarks, odometry and features, with the same associations; in a simulated episode
    (5 robots, warehouse) the estimates agree to 1e-12 m."""
    lm = Landmarks(np.zeros(12, np.int8), rng.uniform(-6, 6, (12, 2)))
    f = {b: PoseEKF([0.2, -0.1, 0.3], OdometryNoise(), lm, EKFConfig(backend=b)) for b in ("filterpy", "compiled")}
    truth = np.array([0.2, -0.1, 0.3])
    for _ in range(60):
        u = rng.normal([0.05, 0.01, 0.02], 0.01)
        truth = compose(truth, u)
        near = lm.xy[np.linalg.norm(lm.xy - truth[:2], axis=1) < 8]
        feats = _features(_to_base(truth, near + rng.normal(0, 0.02, near.shape)))
        reports = {}
        for b, g in f.items():
            g.predict(u)
            reports[b] = g.update(feats)
        np.testing.assert_allclose(f["compiled"].x, f["filterpy"].x, rtol=0, atol=1e-12)
        np.testing.assert_allclose(f["compiled"].P, f["filterpy"].P, rtol=0, atol=1e-15)
        np.testing.assert_array_equal(reports["compiled"].pairs, reports["filterpy"].pairs)
        assert reports["compiled"].nis == pytest.approx(reports["filterpy"].nis, rel=1e-9)
    assert len(reports["compiled"].pairs) >= 3
    poses = {}
    for b in ("filterpy", "compiled"):
        w = World("warehouse", ("cob", "raw", "agv"), seed=None)
        w.localizer.ekf_config = EKFConfig(backend=b)
        w.reset(5)
        poses[b] = np.array([[o.estimate.pose for o in w.step().values()] for _ in range(60)])
    np.testing.assert_allclose(poses["compiled"], poses["filterpy"], rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match="backend must be one of compiled, filterpy"):
        EKFConfig(backend="numpy")


def test_the_backend_switches_between_steps_and_names_a_bad_one():
    f = PoseEKF([0.0, 0.0, 0.0], OdometryNoise(), Landmarks(np.array([0]), np.zeros((1, 2))))
    assert f.backend == "compiled"
    f.backend = "filterpy"
    f.predict([0.1, 0.0, 0.0])
    assert f.backend == "filterpy" and f.kf.F[1, 2] == pytest.approx(0.1)    # filterpy's filter ran
    with pytest.raises(ValueError, match="robot: backend must be one of"):
        f.backend = "gpu"


def test_the_localizer_keeps_its_timings_in_memory_allocated_once():
    import tracemalloc
    w = World("lab", ("cob",), preset("default"), localization="ekf", seed=0)
    for _ in range(3):
        w.step()
    timings = w.localizer.filter_us
    assert len(timings) == 3 and all(t > 0 for t in timings)
    tracemalloc.start()
    before = tracemalloc.take_snapshot()
    for k in range(5000):
        timings.append(float(k))
    grown = sum(d.size_diff for d in tracemalloc.take_snapshot().compare_to(before, "filename"))
    tracemalloc.stop()
    assert grown < 2048, f"{grown} bytes for 5000 timings"
    from fleetsim.sim.localizer import FILTER_US_KEPT, RecentValues
    assert timings.capacity == FILTER_US_KEPT and len(timings) == 5003
    ring = RecentValues(4)
    assert list(ring) == [] and len(ring) == 0
    for v in range(10):
        ring.append(float(v))
    assert len(ring) == 4 and ring.values().tolist() == list(ring) == [6.0, 7.0, 8.0, 9.0]
    with pytest.raises(ValueError, match="capacity"):
        RecentValues(0)
