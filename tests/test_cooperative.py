"""Cooperative localization on the simulator: the oracle detector, the fleet's scan detectors
in the runner, the scores, the scenarios, the ``fleetsim coop`` command and a short oracle
corridor run (the layer's own math: tests/test_coop_layer.py)."""
import dataclasses
import sys
import types

import numpy as np
import pytest

from fleetsim import World
from fleetsim.seeds import parse_seeds
from fleetsim.coop.detectors import ScanDetectors
from fleetsim.coop.metrics import diverged, summarize
from fleetsim.coop.oracle import OracleConfig, OracleDetector, seen_robots, visible_robots
from fleetsim.coop.runner import CoopRun, run_coop
from fleetsim.coop.scenarios import RouteFollower, corridor_world, scenario
from fleetsim.localization.consistency import pose_error
from fleetsim.core.detector import Detector, DetectorInfo
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.pose import relative_pose
from fleetsim.worlds.map_landmarks import map_landmarks

from conftest import box_room


def _pair_world(distance):
    spec = box_room(14.0, 6.0, spawns=[(2.0, 3.0, 0.0), (2.0 + distance, 3.0, np.pi)])
    return World(spec, ("cob", "raw"), autopilot=False, localization="ekf", seed=3)


def test_oracle_sees_robots_in_the_grid_and_its_noise_is_calibrated():
    w = _pair_world(3.0)
    assert [n for n, _ in visible_robots(w, "cob_0")] == ["raw_1"]
    det = OracleDetector(w, "cob_0", OracleConfig(detection_rate=1.0), np.random.default_rng(0))
    nees = []
    for _ in range(400):
        (hyp, source), = zip(det.step(), det.last_sources)
        assert source == "raw_1" and hyp.cls == "raw" and hyp.observer == "cob_0" and hyp.problem() is None
        e = hyp.xy - relative_pose(w.robot("cob_0").pose, w.robot("raw_1").pose)[:2]
        nees.append(e @ np.linalg.solve(hyp.covariance, e))
    assert 1.7 < np.mean(nees) < 2.3                     # χ²(2) has mean 2
    assert visible_robots(_pair_world(7.0), "cob_0") == []   # beyond the 5.6 m grid


def test_oracle_detection_rate_and_false_positives():
    w = _pair_world(3.0)
    det = OracleDetector(w, "cob_0", OracleConfig(detection_rate=0.5, false_positive_rate=2.0), np.random.default_rng(1))
    pairs = [p for _ in range(300) for p in zip(det.step(), det.last_sources)]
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
    """Replace ``fleetsim.detector.grids.online.OnlineDetector`` by a stand-in that reports, for every
    offset, one hypothesis at the other robot's true relative position plus that offset
    (no observer set), and a malformed and a wall hypothesis for offsets ``"nan"`` and
    ``"wall"``."""
    class Fake(Detector):
        info = DetectorInfo(("cob", "raw"))

        @classmethod
        def read_info(cls, weights, model, localization, free_space):
            return cls.info

        @classmethod
        def load(cls, weights, model, localization, observer, occupancy, range_max, free_space):
            assert occupancy is world.map_grid and range_max > 0 and free_space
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

    monkeypatch.setitem(sys.modules, "fleetsim.detector.grids.online", types.SimpleNamespace(OnlineDetector=Fake))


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
    class Dropping(Detector):
        info = DetectorInfo(("cob", "raw"))

        @classmethod
        def read_info(cls, weights, free_space, **kw):
            return cls.info

        @classmethod
        def load(cls, weights, free_space, **kw):
            assert free_space
            return cls()

        def reset(self):
            pass

        def step(self, scan, pose=None, stamp=None):
            self.last_seen_through = ["phantom"] * 3
            return []

    monkeypatch.setitem(sys.modules, "fleetsim.detector.grids.online", types.SimpleNamespace(OnlineDetector=Dropping))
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
        w = World(scn.episode.world, scn.fleet, autopilot=False, localization="ekf", seed=0)
        for s, r in zip(scn.episode.world.spawns, w.robots):
            np.testing.assert_allclose(pose_error(r.pose, np.array(s.pose)), 0.0, atol=1e-9)


def test_route_follower_drives_at_speed_and_stops():
    f = RouteFollower(scenario("corridor").routes["raw_0"])
    cmd = f.command(np.array([1.0, 0.5, 0.0]))
    np.testing.assert_allclose(cmd, [0.5, 0.0, 0.0])
    assert np.hypot(*f.command(np.array([27.9, 0.5, 0.0]))[:2]) < 0.5
    np.testing.assert_allclose(f.command(np.array([28.0, 0.5, 0.1])), [0, 0, -0.2])
    assert f.done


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
