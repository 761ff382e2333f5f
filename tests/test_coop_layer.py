"""The cooperative layer (``fleetsim.localization.cooperative``): fusion math on hand cases,
gating and rejection reasons, reciprocity, bad input and the teammate mask of the EKF."""
import types
from collections import Counter

import numpy as np
import pytest
from filterpy.kalman import KalmanFilter
from scipy.stats import chi2

from fleetsim.localization.cooperative import (CoopConfig, CooperativeLocalizer, ci_omega, ci_update, naive_update,
                                               innovation, mahalanobis2, on_teammates, pseudo_measurement,
                                               relative_measurement, reciprocal_d2)
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.pose import relative_pose

class _Filter:
    """The part of a PoseEKF the layer touches: ``kf.x`` and ``kf.P``."""

    def __init__(self, x, P):
        self.kf = types.SimpleNamespace(x=np.array(x, float), P=np.array(P, float))


def _spd(rng, n, scale=1.0):
    a = rng.normal(size=(n, n)) * scale
    return a @ a.T + 1e-3 * np.eye(n)


def _det(cls, xy, cov=0.01, observer="cob_0", stamp=0.0):
    c = np.eye(2) * cov if np.isscalar(cov) else cov
    return RelativeDetection(cls, xy, c, 1.0, stamp, observer)


# ------------------------------------------------------------------ fusion math ----
def test_relative_measurement_jacobians_match_finite_differences(rng):
    x_t, x_o = np.array([3.0, -1.0, 0.4]), np.array([0.5, 0.7, 2.2])
    h, H_t, H_o = relative_measurement(x_t, x_o)
    np.testing.assert_allclose(h, relative_pose(x_o, x_t)[:2])
    for x, H, which in ((x_t, H_t, 0), (x_o, H_o, 1)):
        num = np.zeros((2, 3))
        for k in range(3):
            d = np.zeros(3)
            d[k] = 1e-6
            args_p = (x + d, x_o) if which == 0 else (x_t, x + d)
            args_m = (x - d, x_o) if which == 0 else (x_t, x - d)
            num[:, k] = (relative_measurement(*args_p)[0] - relative_measurement(*args_m)[0]) / 2e-6
        np.testing.assert_allclose(H, num, atol=1e-6)


def test_naive_update_equals_a_textbook_kalman_update(rng):
    x_t, x_o = np.array([4.0, 1.0, 0.3]), np.array([1.0, -0.5, 0.8])
    P_t, P_o, R = _spd(rng, 3, 0.3), _spd(rng, 3, 0.1), _spd(rng, 2, 0.05)
    z = relative_measurement(x_t, x_o)[0] + np.array([0.2, -0.1])
    x, P = naive_update(x_t, P_t, x_o, P_o, z, R)
    # Textbook linear KF: z = H_t x_t - R(θ_o)^T p_o + v, v ~ N(0, H_o P_o H_o^T + R).
    _, H_t, H_o = relative_measurement(x_t, x_o)
    c, s = np.cos(x_o[2]), np.sin(x_o[2])
    offset = -np.array([[c, s], [-s, c]]) @ x_o[:2]
    kf = KalmanFilter(dim_x=3, dim_z=2)
    kf.x, kf.P, kf.H, kf.R = x_t.copy(), P_t.copy(), H_t, H_o @ P_o @ H_o.T + R
    kf.update(z - offset)
    np.testing.assert_allclose(x, kf.x, atol=1e-12)
    np.testing.assert_allclose(P, kf.P, atol=1e-12)


def test_ci_weight_is_the_determinant_optimum(rng):
    for _ in range(50):
        A, B = np.linalg.inv(_spd(rng, 2)), np.linalg.inv(_spd(rng, 2))
        w = ci_omega(A, B)
        grid = np.linspace(0, 1, 2001)
        best = max(np.linalg.det(g * A + (1 - g) * B) for g in grid)
        assert 0 <= w <= 1
        assert np.linalg.det(w * A + (1 - w) * B) >= best - 1e-9
    # A far better prior (measurement far better) takes all (no) weight.
    assert ci_omega(np.eye(2) * 1e4, np.eye(2)) == 1.0
    assert ci_omega(np.eye(2), np.eye(2) * 1e4) == 0.0


def test_ci_is_never_overconfident_whatever_the_correlation(rng):
    """For random priors, pseudo-measurements and cross-covariances (any correlation the
    joint covariance allows), the actual covariance of the CI estimate stays below P_CI."""
    for _ in range(200):
        P_t, R_m = _spd(rng, 3, 0.5), _spd(rng, 2, 0.5)
        Ppp = P_t[:2, :2]
        Lp, Lr = np.linalg.cholesky(Ppp), np.linalg.cholesky(R_m)
        K = rng.normal(size=(2, 2))
        K *= rng.uniform(0, 0.999) / np.linalg.norm(K, 2)
        C = Lp @ K @ Lr.T                                    # cross-covariance of the two errors
        x, P, w = ci_update(np.zeros(3), P_t, np.zeros(2), R_m)
        P_new = P[:2, :2]
        W1, W2 = P_new @ (w * np.linalg.inv(Ppp)), P_new @ ((1 - w) * np.linalg.inv(R_m))
        np.testing.assert_allclose(W1 + W2, np.eye(2), atol=1e-9)
        actual = W1 @ Ppp @ W1.T + W2 @ R_m @ W2.T + W1 @ C @ W2.T + W2 @ C.T @ W1.T
        assert np.linalg.eigvalsh(P_new - actual).min() >= -1e-10
        assert np.linalg.eigvalsh(P).min() > 0


def test_ci_is_more_cautious_than_the_independent_update(rng):
    for _ in range(50):
        P_t, R_m = _spd(rng, 3, 0.5), _spd(rng, 2, 0.5)
        _, P, _ = ci_update(np.zeros(3), P_t, np.zeros(2), R_m)
        kf_pos = np.linalg.inv(np.linalg.inv(P_t[:2, :2]) + np.linalg.inv(R_m))
        assert np.linalg.eigvalsh(P[:2, :2] - kf_pos).min() >= -1e-10


def test_ci_moves_the_heading_only_through_its_correlation():
    P_t = np.diag([0.5, 0.5, 0.01])
    x, P, _ = ci_update(np.array([1.0, 2.0, 0.7]), P_t, np.array([1.5, 2.5]), np.eye(2) * 0.1)
    assert x[2] == pytest.approx(0.7) and P[2, 2] == pytest.approx(0.01)
    assert np.all(P[2, :2] == 0)
    P_t[0, 2] = P_t[2, 0] = 0.05                              # heading error tied to x error
    x, P, _ = ci_update(np.array([1.0, 2.0, 0.7]), P_t, np.array([1.5, 2.0]), np.eye(2) * 0.1)
    assert x[0] > 1.0 and x[2] > 0.7 and P[2, 2] < 0.01


def test_pseudo_measurement_puts_the_detection_in_map():
    p_m, R_m = pseudo_measurement(np.array([1.0, 1.0, np.pi / 2]), np.zeros((3, 3)), np.array([2.0, 0.0]),
                                  np.diag([0.04, 0.01]))
    np.testing.assert_allclose(p_m, [1.0, 3.0], atol=1e-12)
    np.testing.assert_allclose(R_m, np.diag([0.01, 0.04]), atol=1e-12)   # rotated by 90 degrees


# ------------------------------------------------------------ association --------
def _fleet(P_raw=0.04):
    """cob_0 well localised at the origin facing +x; raw_1 at (3, 0); raw_2 at (3, 4)."""
    filters = {"cob_0": _Filter([0, 0, 0], np.diag([1e-4, 1e-4, 1e-5])),
               "raw_1": _Filter([3, 0, 0], np.diag([P_raw, P_raw, 1e-3])),
               "raw_2": _Filter([3, 4, 0], np.diag([P_raw, P_raw, 1e-3]))}
    return filters, {"cob_0": "cob", "raw_1": "raw", "raw_2": "raw"}


def test_a_good_detection_is_accepted_and_fused_into_its_robot():
    for fusion in ("ekf", "ci"):
        filters, classes = _fleet()
        layer = CooperativeLocalizer(classes, CoopConfig(fusion=fusion))
        rep = layer.step(filters, [_det("raw", [2.8, 0.1])], now=0.0)
        assert [(a.target, a.observer, a.index) for a in rep.accepted] == [("raw_1", "cob_0", 0)]
        assert not rep.rejected
        assert filters["raw_1"].kf.x[0] < 3.0 and filters["raw_1"].kf.P[0, 0] < 0.04
        np.testing.assert_array_equal(filters["raw_2"].kf.x, [3, 4, 0])
        np.testing.assert_array_equal(filters["cob_0"].kf.x, [0, 0, 0])
        assert layer.totals["accepted"] == 1


BAD = {
    "malformed": [_det("raw", [np.nan, 0.0]), _det("raw", [3.0, 0.0], np.array([[0.01, 0], [0, -0.01]])),
                  _det("raw", [3.0, 0.0, 0.0]), _det("raw", [3.0, 0.0], np.array([[0.01, 0.02], [0.0, 0.01]])),
                  RelativeDetection("raw", [3.0, 0.0], np.eye(2) * 0.01, 1.5, 0.0, "cob_0")],
    "unknown_class": [_det("forklift", [3.0, 0.0])],
    "self": [_det("cob", [0.05, -0.02]), _det("raw", [0.1, 0.0])],
    "unknown_observer": [_det("raw", [3.0, 0.0], observer="ghost"), _det("raw", [3.0, 0.0], observer="")],
    "stale": [_det("raw", [3.0, 0.0], stamp=-2.0), _det("raw", [3.0, 0.0], stamp=np.nan)],
    "no_candidate": [_det("cob", [2.0, 2.0])],           # the only cob is the observer
    "gated": [_det("raw", [-3.0, 0.0])],
}


@pytest.mark.parametrize("reason", sorted(BAD))
def test_bad_hypotheses_are_rejected_with_their_reason_and_never_fused(reason):
    for fusion in ("ekf", "ci"):
        filters, classes = _fleet()
        before = {n: (f.kf.x.copy(), f.kf.P.copy()) for n, f in filters.items()}
        layer = CooperativeLocalizer(classes, CoopConfig(fusion=fusion))
        rep = layer.step(filters, BAD[reason], now=0.0)
        assert not rep.accepted
        assert rep.rejected == [(i, reason) for i in range(len(BAD[reason]))]
        assert layer.totals == Counter({reason: len(BAD[reason])})
        for n, f in filters.items():
            np.testing.assert_array_equal(f.kf.x, before[n][0])
            np.testing.assert_array_equal(f.kf.P, before[n][1])


def test_two_candidates_in_the_gate_are_ambiguous_unless_one_is_far_likelier():
    filters, classes = _fleet(P_raw=4.0)                  # both raws lost: 2 m std
    layer = CooperativeLocalizer(classes)
    rep = layer.step(filters, [_det("raw", [3.0, 2.0])], now=0.0)   # halfway between them
    assert rep.rejected == [(0, "ambiguous")] and not rep.accepted
    filters, classes = _fleet(P_raw=4.0)
    rep = layer.step(filters, [_det("raw", [3.0, 0.0])], now=0.0)   # on raw_1: d² 0 vs 4 -> ratio e^2
    assert rep.rejected == [(0, "ambiguous")]
    rep = CooperativeLocalizer(classes, CoopConfig(ambiguity_ratio=5.0)).step(filters, [_det("raw", [3.0, 0.0])], 0.0)
    assert [a.target for a in rep.accepted] == ["raw_1"]


def test_one_observer_claiming_a_robot_twice_keeps_the_closer_hypothesis():
    filters, classes = _fleet()
    rep = CooperativeLocalizer(classes).step(filters, [_det("raw", [3.3, 0.0]), _det("raw", [3.02, 0.0])], 0.0)
    assert [a.index for a in rep.accepted] == [1]
    assert rep.rejected == [(0, "duplicate")]


def test_reciprocal_detections_agree_however_lost_both_robots_are(rng):
    """o at (0, 0, 0.3) sees t at (3, 1, 2.0): the exact mutual detections have d² 0, also
    with both position estimates metres off (only the headings enter); a reply 1 m off is
    far outside the gate."""
    x_o, x_t = np.array([0.0, 0.0, 0.3]), np.array([3.0, 1.0, 2.0])
    z_ot = relative_pose(x_o, x_t)[:2]
    z_to = relative_pose(x_t, x_o)[:2]
    R = np.eye(2) * 0.01
    P = np.diag([0.01, 0.01, 1e-4])
    lost_o, lost_t = x_o + [2.0, -1.5, 0.0], x_t + [-3.0, 2.0, 0.0]
    for xo, xt in ((x_o, x_t), (lost_o, lost_t)):
        assert reciprocal_d2(z_ot, R, xo, P, z_to, R, xt, P) == pytest.approx(0.0, abs=1e-18)
    assert reciprocal_d2(z_ot, R, x_o, P, z_to + [1.0, 0.0], R, x_t, P) > 20.0
    # a wrong heading is what the test sees, weighted by the headings' variances
    tilted = x_t + [0.0, 0.0, 0.2]
    assert reciprocal_d2(z_ot, R, x_o, P, z_to, R, tilted, P) > 9.21
    assert reciprocal_d2(z_ot, R, x_o, P, z_to, R, tilted, np.diag([0.01, 0.01, 0.05])) < 9.21


def test_with_reciprocity_a_target_that_saw_the_observer_elsewhere_rejects_the_detection():
    """raw_1 (3, 0) also reports a cob: where cob_0 really is (the pair agrees: accepted),
    2 m beside it (unreciprocated: rejected and not fused), or nothing (no test). Without
    the setting, the same detection is accepted whatever raw_1 reports."""
    seen = _det("raw", [2.95, 0.05])
    replies = {"agrees": ([_det("cob", [-3.0, 0.05], observer="raw_1")], ["accepted"]),
               "elsewhere": ([_det("cob", [-3.0, 2.0], observer="raw_1")], ["unreciprocated"]),
               "nothing": ([], ["accepted"])}
    for name, (reply, want) in replies.items():
        filters, classes = _fleet()
        before = filters["raw_1"].kf.x.copy()
        rep = CooperativeLocalizer(classes, CoopConfig(reciprocity=True)).step(filters, [seen, *reply], 0.0)
        got = ["accepted" if 0 in {a.index for a in rep.accepted} else dict(rep.rejected)[0]]
        assert got == want, name
        assert (filters["raw_1"].kf.x != before).any() == (want == ["accepted"]), name
        filters, classes = _fleet()
        rep = CooperativeLocalizer(classes).step(filters, [seen, *reply], 0.0)
        assert 0 in {a.index for a in rep.accepted}, name


def test_fusion_none_leaves_every_filter_alone():
    filters, classes = _fleet()
    rep = CooperativeLocalizer(classes, CoopConfig(fusion="none")).step(filters, [_det("raw", [2.8, 0.1])], 0.0)
    assert not rep.accepted and not rep.rejected
    np.testing.assert_array_equal(filters["raw_1"].kf.x, [3, 0, 0])


def test_config_rejects_bad_settings():
    for kw in ({"fusion": "kalman"}, {"gate_prob": 1.0}, {"ambiguity_ratio": 0.5}, {"self_radius_m": -1}):
        with pytest.raises(ValueError, match=next(iter(kw))):
            CoopConfig(**kw)


# ------------------------------------------------------------------ oracle -------


def test_a_feature_on_a_fleet_member_is_no_landmark_candidate():
    """The corridor's seed-6 failure, in numbers: drifting A (0.48 m std across the lane)
    saw round B as a pole 0.34 m from a mapped column and locked onto it. B's shared
    estimate explains the feature; a pole 3.6 m short of B does not; without teammates
    nothing is masked."""
    x_a = np.array([24.2497, -0.7393, -0.0694])
    P_a = np.diag([0.0603, 0.4841, 0.0222]) ** 2
    b = (np.array([[31.8, -1.6, -np.pi]]), np.diag([0.003, 0.003, 0.001])[None] ** 2, [0.3])
    xy = np.array([[7.504, -2.104], [4.0, -0.8]])
    cov = np.stack([np.eye(2) * 0.02 ** 2] * 2)
    np.testing.assert_array_equal(on_teammates(xy, cov, x_a, P_a, *b), [True, False])
    assert not on_teammates(xy, cov, x_a, P_a, np.zeros((0, 3)), np.zeros((0, 3, 3)), []).any()
    # A well-localised observer: a return on B's rim is B, a pole 0.3 m outside its footprint is not.
    x_ok = np.array([24.32, 0.5, 0.0])
    rel = relative_pose(x_ok, b[0][0])[:2]
    near = np.array([rel + [0.0, 0.28], rel + [0.0, 0.6]])
    np.testing.assert_array_equal(on_teammates(near, cov, x_ok, np.eye(3) * 1e-6, *b), [True, False])


def test_teammate_gate_equals_the_innovation_test(rng):
    """The compiled gate is the cooperative layer's own innovation + Mahalanobis test."""
    xy, cov = rng.normal(size=(40, 2)) * 4, np.stack([np.diag(rng.uniform(1e-4, 1e-2, 2)) for _ in range(40)])
    poses = rng.normal(size=(4, 3)) * [3, 3, 1]
    covs = np.stack([np.diag(rng.uniform(1e-4, 0.1, 3)) for _ in range(4)])
    radii = rng.uniform(0.2, 0.5, 4)
    x_o, P_o = np.array([0.2, 0.1, 0.4]), np.diag([0.1, 0.2, 0.01])
    got = on_teammates(xy, cov, x_o, P_o, poses, covs, radii)
    def on(i, p, P, r):
        nu, S, _, _ = innovation(p, P, x_o, P_o, xy[i], cov[i])
        return mahalanobis2(nu * max(0.0, 1 - r / np.linalg.norm(nu)), S) <= chi2.ppf(0.999, 2)
    want = [any(on(i, p, P, r) for p, P, r in zip(poses, covs, radii)) for i in range(len(xy))]
    np.testing.assert_array_equal(got, want)
    assert 0 < got.sum() < len(got)


def test_the_teammate_cull_changes_no_verdict(rng):
    """Members skipped by the trace bound are exactly those that mask nothing: culled and
    unculled verdicts agree over fleets spread from touching the observer to 60 m off, with
    observers from well localised to lost."""
    masked = skipped = 0
    for trial in range(300):
        m, n = int(rng.integers(1, 25)), int(rng.integers(1, 40))
        xy = rng.uniform(-20, 20, (m, 2))
        cov = np.stack([np.diag(rng.uniform(1e-5, 1e-2, 2)) for _ in range(m)])
        x_o = np.array([*rng.uniform(-30, 30, 2), rng.uniform(-np.pi, np.pi)])
        P_o = np.diag(10.0 ** rng.uniform(-6, 0, 3))
        spread = 10.0 ** rng.uniform(-0.5, 1.8)
        poses = np.column_stack([x_o[:2] + rng.normal(size=(n, 2)) * spread, rng.uniform(-np.pi, np.pi, n)])
        covs = np.stack([np.diag(10.0 ** rng.uniform(-7, -1, 3)) * (trial % 3 > 0) for _ in range(n)])
        radii = rng.uniform(0.2, 0.6, n)
        got = on_teammates(xy, cov, x_o, P_o, poses, covs, radii)
        ref = on_teammates(xy, cov, x_o, P_o, poses, covs, radii, cull=False)
        np.testing.assert_array_equal(got, ref)
        masked += int(ref.sum())
        skipped += sum(not on_teammates(xy, cov, x_o, P_o, poses[j:j + 1], covs[j:j + 1], radii[j:j + 1],
                                        cull=False).any() for j in range(n))
    assert masked > 100 and skipped > 1000      # both verdicts were exercised
