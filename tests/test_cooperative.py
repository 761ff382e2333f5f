"""Cooperative localization: fusion math on hand cases, gating and rejection reasons, bad
input, the oracle detector, the scores, and a short oracle corridor run."""
import dataclasses
import sys
import types
from collections import Counter

import numpy as np
import pytest
from filterpy.kalman import KalmanFilter
from scipy.stats import chi2

from fleetsim import World
from fleetsim.cli.coop import parse_seeds
from fleetsim.coop.metrics import diverged, summarize
from fleetsim.coop.detectors import ScanDetectors
from fleetsim.coop.oracle import OracleConfig, OracleDetector, seen_robots, visible_robots
from fleetsim.coop.runner import CoopRun, run_coop
from fleetsim.coop.scenarios import RouteFollower, corridor_world, scenario
from fleetsim.localization.messages import RelativeDetection
from fleetsim.localization.cooperative import (CoopConfig, CooperativeLocalizer, ci_omega, ci_update, naive_update,
                                      innovation, mahalanobis2, on_teammates, pseudo_measurement,
                                      relative_measurement, reciprocal_d2)
from fleetsim.localization.consistency import pose_error
from fleetsim.localization.motion import relative_pose
from fleetsim.worlds.map_landmarks import map_landmarks

from conftest import box_room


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
def _pair_world(distance):
    spec = box_room(14.0, 6.0, spawns=[(2.0, 3.0, 0.0), (2.0 + distance, 3.0, np.pi)])
    return World(spec, ("cob", "raw"), autopilot=False, localization="ekf", seed=3)


def test_oracle_sees_robots_in_the_grid_and_its_noise_is_calibrated():
    w = _pair_world(3.0)
    assert [n for n, _ in visible_robots(w, "cob_0")] == ["raw_1"]
    det = OracleDetector(w, OracleConfig(detection_rate=1.0), np.random.default_rng(0))
    nees = []
    for _ in range(400):
        (hyp, source), = [p for p in det.step("cob_0")]
        assert source == "raw_1" and hyp.cls == "raw" and hyp.observer == "cob_0" and hyp.problem() is None
        e = hyp.xy - relative_pose(w.robot("cob_0").pose, w.robot("raw_1").pose)[:2]
        nees.append(e @ np.linalg.solve(hyp.covariance, e))
    assert 1.7 < np.mean(nees) < 2.3                     # χ²(2) has mean 2
    assert visible_robots(_pair_world(7.0), "cob_0") == []   # beyond the 5.6 m grid


def test_oracle_detection_rate_and_false_positives():
    w = _pair_world(3.0)
    det = OracleDetector(w, OracleConfig(detection_rate=0.5, false_positive_rate=2.0), np.random.default_rng(1))
    pairs = [p for _ in range(300) for p in det.step("cob_0")]
    true = sum(s is not None for _, s in pairs)
    false = [h for h, s in pairs if s is None]
    assert 120 < true < 180 and 500 < len(false) < 700
    assert all(np.all(np.abs(h.xy) <= 5.6) and h.cls in ("cob", "raw") for h in false)


def test_learned_detector_plugs_into_the_runner(tmp_path):
    """An untrained CLS net through the whole loop: hypotheses flow, nothing breaks, and
    whatever it says is scored against the truth."""
    torch = pytest.importorskip("torch")
    from fleetsim.detector import nets, weights
    from fleetsim.detector.grids.robot_grid import THESIS
    torch.manual_seed(0)
    path = tmp_path / "cls.pt"
    weights.save(path, nets.build("cls", "fast"), "fast", THESIS, "ekf", {"note": "untrained, test only"})
    run = run_coop(dataclasses.replace(scenario("corridor"), seconds=0.16), "cls", "ci", seed=0, weights=path)
    assert run.detector == "cls" and len(run.t) == 2
    assert run.accepted + sum(run.rejected.values()) <= run.hypotheses
    assert 0 <= run.wrong <= run.accepted


def _fake_online_detector(monkeypatch, world, offsets):
    """Replace ``fleetsim.detector.online.OnlineDetector`` by a stand-in that reports, for every
    offset, one hypothesis at the other robot's true relative position plus that offset
    (no observer set), and a malformed and a wall hypothesis for offsets ``"nan"`` and
    ``"wall"``."""
    class Fake:
        @classmethod
        def load(cls, weights, model, localization, observer, occupancy, range_max, free_space):
            assert occupancy[0].shape == world.map_grid.data.shape and range_max > 0 and free_space
            d = cls()
            d.observer = observer
            d.last_seen_through = []
            return d

        def reset(self):
            pass

        def step(self, scan, pose=None, stamp=None):
            me = world.robot(self.observer).pose
            other = [r for r in world.robots if r.name != self.observer][0]
            rel = relative_pose(me, other.pose)[:2]
            fixed = {"nan": [np.nan, 0.0], "wall": [-2.0, 0.0]}
            return [RelativeDetection(other.type.name, fixed[o] if isinstance(o, str) else rel + o,
                                      np.eye(2) * 0.01, 0.5, stamp) for o in offsets]

    monkeypatch.setitem(sys.modules, "fleetsim.detector.online", types.SimpleNamespace(OnlineDetector=Fake))


def test_learned_hypotheses_get_their_observer_and_are_scored_against_the_truth(monkeypatch):
    """Hypotheses on the other robot, 1 m beside it, malformed, 0.76 m short of its centre
    (0.3 m in front of its near face: made of its echoes) and on a wall: the runner names
    the observer and scores the first and the fourth as that robot, the others as nobody."""
    w = _pair_world(3.0)
    _fake_online_detector(monkeypatch, w, [0.05, [0.0, 1.0], "nan", [-0.76, 0.0], "wall"])
    w.step()
    pairs = ScanDetectors(w, kind="cls").step("cob_0")
    assert [s for _, s in pairs] == ["raw_1", None, None, "raw_1", None]
    assert all(h.observer == "cob_0" and h.frame_id == "cob_0/base_link" for h, _ in pairs)


def test_a_learned_hypothesis_comes_from_a_robot_the_scan_touches_visible_or_not(monkeypatch):
    """The source of a learned hypothesis is physical: a robot whose centre lies beyond the
    5.6 m grid (so not oracle-visible) but whose near face the scan hits is the source of a
    hypothesis beside that face; a robot that no beam reaches (behind a wall) is the source
    of nothing, even of a hypothesis on its centre."""
    far = _pair_world(6.0)
    assert visible_robots(far, "cob_0") == [] and [n for n, _ in seen_robots(far, "cob_0")] == ["raw_1"]
    _fake_online_detector(monkeypatch, far, [[-0.5, 0.0]])
    far.step()
    assert [s for _, s in ScanDetectors(far, kind="cls").step("cob_0")] == ["raw_1"]

    wall = {"type": "box", "center": [3.5, 3.0], "size": [0.3, 4.0]}
    hidden = World(box_room(14.0, 6.0, obstacles=[wall], spawns=[(2.0, 3.0, 0.0), (5.0, 3.0, np.pi)]),
                   ("cob", "raw"), autopilot=False, localization="ekf", seed=3)
    _fake_online_detector(monkeypatch, hidden, [0.0])
    hidden.step()
    assert seen_robots(hidden, "cob_0") == []
    assert [s for _, s in ScanDetectors(hidden, kind="cls").step("cob_0")] == [None]


def test_hypotheses_the_detectors_see_through_are_counted_as_rejected(monkeypatch):
    """What the detectors' free-space check drops is neither lost nor fused: it counts as
    hypotheses and as rejected ``seen_through``."""
    class Dropping:
        @classmethod
        def load(cls, weights, free_space, **kw):
            assert free_space
            return cls()

        def reset(self):
            pass

        def step(self, scan, pose=None, stamp=None):
            self.last_seen_through = ["phantom"] * 3
            return []

    monkeypatch.setitem(sys.modules, "fleetsim.detector.online", types.SimpleNamespace(OnlineDetector=Dropping))
    run = run_coop(dataclasses.replace(scenario("corridor"), seconds=0.16), "cls", "ci", seed=0)
    assert len(run.t) == 2 and len(run.robots) == 2
    assert run.hypotheses == run.rejected["seen_through"] == 2 * 2 * 3 and run.accepted == 0


def test_the_learned_detector_is_cls_points_behind_a_tracker(tmp_path):
    """``--detector learned``: CLS-POINTS (here an untrained one) per robot, with its class list."""
    pytest.importorskip("torch")
    from fleetsim.detector.tracking import TrackedDetector
    from conftest import points_weights
    path = points_weights(tmp_path)
    run = run_coop(dataclasses.replace(scenario("corridor"), seconds=0.16), "learned", "ci", seed=0, weights=path)
    assert run.detector == "learned" and len(run.t) == 2
    assert run.accepted + sum(run.rejected.values()) <= run.hypotheses
    w = World(box_room(14.0, 6.0, spawns=[(2.0, 3.0, 0.0), (5.0, 3.0, np.pi / 2)]), ("cob", "raw"),
              autopilot=False, localization="ekf", seed=3)
    det = ScanDetectors(w, path, kind="learned").detectors["cob_0"]
    assert isinstance(det, TrackedDetector) and det.tracker.classes == ("cob", "raw", "agv")


def test_the_geom_detectors_find_the_other_robot_once_and_name_it(monkeypatch):
    """``--detector geom``: footprint fits behind a class tracker, one per robot; the Rob@Work
    3 m ahead, its long side to the observer, is reported once per scan as a Rob@Work near
    its centre and scored as itself. (Seen end-on, its 0.6 m end is a Care-O-bot's back too.)
    The observer's EKF starts 0.16 m off, so the static-map crop misses the wall behind it and
    geom fits Rob@Works to that wall: hypotheses from nobody, as the runner scores them."""
    w = World(box_room(14.0, 6.0, spawns=[(2.0, 3.0, 0.0), (5.0, 3.0, np.pi / 2)]), ("cob", "raw"),
              autopilot=False, localization="ekf", seed=3)
    det = ScanDetectors(w, kind="geom")
    for _ in range(3):
        w.step()
        pairs = det.step("cob_0")
        real = [h for h, s in pairs if s == "raw_1"]
        assert [h.cls for h in real] == ["raw"]
        assert all(h.xy[0] < -1.5 for h, s in pairs if s is None)      # the wall behind, if any
        h = real[0]
        true = relative_pose(w.robot("cob_0").pose, w.robot("raw_1").pose)[:2]
        assert np.hypot(*(h.xy - true)) < 0.1 and h.observer == "cob_0" and h.problem() is None
    assert det.seen_through == 0
    with pytest.raises(ValueError, match="kind must be 'learned', 'cls' or 'geom'"):
        ScanDetectors(w, kind="yolo")
    run = run_coop(dataclasses.replace(scenario("corridor"), seconds=0.16), "geom", "ci", seed=0)
    assert run.detector == "geom" and len(run.t) == 2


# ------------------------------------------------------------------ scores -------
def _run(dist_series, std=0.1, seed=0, **kw):
    d = np.asarray(dist_series, float)
    T = len(d)
    truth = np.zeros((1, T, 3))
    est = truth.copy()
    est[0, :, 0] = d
    cov = np.tile(np.diag([std ** 2, std ** 2, 0.01]), (1, T, 1, 1))
    return CoopRun("x", "oracle", "ci", seed, ["raw_0"], "raw_0", np.arange(1, T + 1) * 0.5, truth, est, cov,
                   np.zeros((1, T), int), in_view_steps={"raw_0": 0}, **kw)


def test_summary_scores_by_hand():
    runs = [_run([0.0, 0.3, 0.6, 0.9], accepted=2, wrong=2, wrong_false_positive=1),
            _run([0.0, 0.0, 0.0, 0.0], seed=1, accepted=6, wrong=1)]
    s = summarize(runs)
    assert s["target_rmse_m"] == pytest.approx(np.sqrt((0.09 + 0.36 + 0.81) / 8))
    assert s["lost_fraction"] == pytest.approx(2 / 8)
    assert s["wrong_associations"] == 3 and s["wrong_association_fraction"] == 3 / 8
    assert (s["wrong_false_positives"], s["wrong_confusions"]) == (1, 2)
    assert s["nees_band"][0] < 3 < s["nees_band"][1]
    assert s["diverged_runs"] == 0                        # 0.9 m is not DIVERGED_M
    assert s["target_rmse_after_first_view_m"] is None    # nobody saw raw_0
    seen = [_run([0.0, 0.3, 0.6, 0.9], first_view_step={"raw_0": 2}), _run([0.4] * 4, seed=1),
            _run([0.0, 0.0, 0.2, 0.0], seed=2, first_view_step={"raw_0": 1})]
    s = summarize(seen)                                   # steps 2-3 of seed 0, 1-3 of seed 2; seed 1 never seen
    assert s["target_rmse_after_first_view_m"] == pytest.approx(np.sqrt((0.36 + 0.81 + 0.04) / 5))
    far = _run([0.0, 0.5, 1.5, 2.0], std=0.1)
    assert diverged(far) == ["raw_0"]
    assert diverged(_run([0.0, 0.5, 1.5, 2.0], std=2.0)) == []   # far off but it knows
    s = summarize([far, _run([0.0, 0.1, 0.1, 0.0], seed=1)])
    assert s["diverged_runs"] == 1 and s["diverged_seeds"] == [0]
    assert s["excluding_diverged"]["runs"] == 1
    assert s["excluding_diverged"]["target_rmse_m"] == pytest.approx(np.sqrt(0.02 / 4))


def test_cli_seed_lists():
    assert parse_seeds("0,1,5") == [0, 1, 5] and parse_seeds("0-3,7") == [0, 1, 2, 3, 7]
    for bad in ("a", "1,1", "", "-2"):
        with pytest.raises(Exception, match="seeds"):
            parse_seeds(bad)


# ------------------------------------------------------------------ corridor -----
def test_corridor_walls_offer_no_landmarks_and_robots_start_where_documented():
    lm = map_landmarks(corridor_world())
    assert not np.any((lm.xy[:, 0] > 1.0) & (lm.xy[:, 0] < 29.0))
    for name in ("corridor", "corridor-twins"):
        scn = scenario(name)
        w = World(scn.world, scn.fleet, autopilot=False, localization="ekf", seed=0)
        for s, r in zip(scn.world.spawns, w.robots):
            np.testing.assert_allclose(pose_error(r.pose, np.array(s.pose)), 0.0, atol=1e-9)


def test_route_follower_drives_at_speed_and_stops():
    f = RouteFollower(scenario("corridor").routes["raw_0"])
    cmd = f.command(np.array([1.0, 0.5, 0.0]))
    np.testing.assert_allclose(cmd, [0.5, 0.0, 0.0])
    assert np.hypot(*f.command(np.array([27.9, 0.5, 0.0]))[:2]) < 0.5
    np.testing.assert_allclose(f.command(np.array([28.0, 0.5, 0.1])), [0, 0, -0.2])
    assert f.done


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


def test_wrong_associations_split_false_positives_from_confusions():
    """In the corridor only A is of its class and the oracle names classes right, so every
    wrong association is a false positive (some pass A's gate at 3 per scan), none a confusion."""
    run = run_coop(scenario("corridor"), "oracle", "ci", seed=0, oracle=OracleConfig(false_positive_rate=3.0))
    assert run.wrong > 0 and run.wrong_false_positive == run.wrong
    s = summarize([run])
    assert (s["wrong_false_positives"], s["wrong_confusions"]) == (run.wrong, 0)


def test_oracle_corridor_run_ci_corrects_a_in_view_and_is_repeatable():
    """A drifts without cooperation; once B sees it, CI pulls it back and stays honest.
    Also the corridor's promises: A's own EKF never finds a landmark, and B sees A over the
    last third of the run."""
    scn = scenario("corridor")
    runs = {f: run_coop(scn, "oracle", f, seed=0) for f in ("none", "ci")}
    a = runs["none"].robots.index("raw_0")
    x = runs["none"].truth[a, :, 0]
    window = runs["none"].t > 2 / 3 * scn.seconds
    err = {f: np.hypot(*(r.estimate[a, window, :2] - r.truth[a, window, :2]).T) for f, r in runs.items()}
    assert err["ci"].mean() < 0.5 * err["none"].mean()
    assert runs["ci"].accepted > 0 and runs["ci"].wrong == 0 and runs["none"].accepted == 0
    assert runs["none"].associated[a].sum() == 0
    assert runs["none"].in_view_steps["raw_0"] >= len(x) / 3 * OracleConfig().detection_rate * 0.9
    # Until B sees it, A's runs are the same with and without cooperation (same seed, same world).
    before = x < 25.0
    np.testing.assert_array_equal(runs["ci"].estimate[a, before], runs["none"].estimate[a, before])
    np.testing.assert_array_equal(runs["ci"].truth, runs["none"].truth)
    again = run_coop(dataclasses.replace(scn, seconds=4.0), "oracle", "ci", seed=0)
    np.testing.assert_array_equal(again.estimate, runs["ci"].estimate[:, :len(again.t)])


def test_coop_cli_compares_fusion_rules(tmp_path, capsys):
    import json as _json

    import pytest as _pytest

    from fleetsim.cli import main
    from fleetsim.cli.coop import parse_fusions
    assert parse_fusions("none,ci") == ["none", "ci"]
    with _pytest.raises(Exception, match="fusion must be"):
        parse_fusions("none,magic")
    out = tmp_path / "cmp.json"
    assert main(["coop", "--scenario", "corridor", "--fusion", "none,ci", "--seeds", "0", "--no-progress",
                 "--json", str(out)]) == 0
    table = capsys.readouterr().out
    assert "| none |" in table and "| ci |" in table
    assert set(_json.loads(out.read_text())["comparison"]) == {"none", "ci"}


def test_seeds_on_a_pool_give_the_same_runs():
    from fleetsim.coop.runner import run_seeds
    scn = dataclasses.replace(scenario("corridor"), seconds=1.2)
    one = run_seeds(scn, "oracle", "ci", [0, 1])
    two = run_seeds(scn, "oracle", "ci", [0, 1], workers=2)
    assert [r.seed for r in two] == [0, 1]
    for a, b in zip(one, two):
        np.testing.assert_array_equal(a.estimate, b.estimate)
        assert (a.accepted, a.wrong, a.rejected) == (b.accepted, b.wrong, b.rejected)
    with pytest.raises(ValueError, match="workers must be >= 1"):
        run_seeds(scn, "oracle", "ci", [0], workers=0)
