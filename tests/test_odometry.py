"""Odometry: pose algebra, zero-noise integration, and the alpha noise model's statistics."""
import numpy as np
import pytest

from conftest import box_room
from fleetsim import World, preset
from fleetsim.sim.odometry import ODOMETRY_PROFILES, Odometry, OdometryNoise, compose, relative_pose


def test_relative_pose_inverts_compose(rng):
    for _ in range(100):
        p = rng.uniform([-5, -5, -np.pi], [5, 5, np.pi])
        d = rng.uniform([-1, -1, -np.pi], [1, 1, np.pi])
        np.testing.assert_allclose(relative_pose(p, compose(p, d)), d, atol=1e-12)


def test_noise_free_odometry_tracks_truth():
    w = World(box_room(12, 10), ("cob", "raw"), preset("default", odometry=ODOMETRY_PROFILES["none"]), seed=2)
    for _ in range(200):
        obs = w.step()
    for name, o in obs.items():
        np.testing.assert_allclose(o.odometry.pose[:2], w.robot(name).pose[:2], atol=1e-9)
        assert abs((o.odometry.pose[2] - w.robot(name).pose[2] + np.pi) % (2 * np.pi) - np.pi) < 1e-9


def test_increment_noise_matches_the_alpha_model(rng):
    noise = OdometryNoise(alpha1=0.01, alpha2=0.002, alpha3=0.003, alpha4=0.0005)
    prev, now = np.array([1.0, 2.0, 0.5]), compose(np.array([1.0, 2.0, 0.5]), np.array([0.08, -0.03, 0.1]))
    d = relative_pose(prev, now)
    odo = Odometry(noise)
    samples = np.array([odo.measure(prev, now, 0.0, rng).increment for _ in range(20000)])
    np.testing.assert_allclose(samples.mean(axis=0), d, atol=4 * np.sqrt(noise.variances(d) / 20000).max())
    np.testing.assert_allclose(samples.var(axis=0), noise.variances(d), rtol=0.05)
    # Motion-proportional: standing still gives no noise at all.
    still = odo.measure(prev, prev, 0.0, rng).increment
    np.testing.assert_array_equal(still, np.zeros(3))


def test_profiles_scale_standard_deviations():
    d = np.array([0.1, 0.05, 0.2])
    nominal = np.sqrt(ODOMETRY_PROFILES["nominal"].variances(d))
    for name, factor in (("low", 0.5), ("high", 2.0), ("extreme", 4.0)):
        np.testing.assert_allclose(np.sqrt(ODOMETRY_PROFILES[name].variances(d)), factor * nominal)


@pytest.mark.parametrize("bad", [-1e-3, float("nan"), float("inf")])
def test_bad_noise_parameters_raise(bad):
    with pytest.raises(ValueError, match="alpha2"):
        OdometryNoise(alpha2=bad)
