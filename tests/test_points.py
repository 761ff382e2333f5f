"""CLS-POINTS: cutouts, targets, votes, the online detector and its training (fleetsim.detector.points.features*)."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import torch

from fleetsim.detector import weights
from fleetsim.detector.inputs import FUSED_ANGLES
from fleetsim.detector.nets import build
from fleetsim.detector.points.features import PointsConfig, StaticMap, cutouts, point_targets, vote, vote_positions
from fleetsim.detector.points.detector import PointsDetector
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.occupancy import OccupancyGrid

from conftest import points_weights as make_detector

RES = 0.05


def room_map(wall_x: float = 4.0) -> OccupancyGrid:
    """A 20 x 20 m map (origin -10, -10) holding one wall: the column x = wall_x."""
    data = np.zeros((400, 400), np.int8)
    data[:, int((wall_x + 10) / RES)] = 100
    return OccupancyGrid(data, RES, (-10.0, -10.0))


def disc_scan(centre=(2.0, 1.0), radius=0.25, wall_x=4.0) -> tuple[np.ndarray, np.ndarray]:
    """Fused ranges of a disc robot at ``centre`` in front of a wall at ``wall_x`` (from the
    origin, robot at pose 0), and each beam's hit id (7 the disc, 1 the wall, -1 none)."""
    u = np.stack([np.cos(FUSED_ANGLES), np.sin(FUSED_ANGLES)], -1)
    r = np.full(len(u), np.inf)
    hit = np.full(len(u), -1)
    with np.errstate(divide="ignore", invalid="ignore"):
        t_wall = np.where(u[:, 0] > 1e-9, (wall_x + RES / 2) / u[:, 0], np.inf)
    wall = np.isfinite(t_wall) & (np.abs(t_wall * u[:, 1]) < 9.0)
    r[wall], hit[wall] = t_wall[wall], 1
    c = np.asarray(centre)
    b = u @ c
    disc = b ** 2 - (c @ c - radius ** 2)
    t_disc = b - np.sqrt(np.where(disc > 0, disc, 0.0))
    on = (disc > 0) & (t_disc > 0) & (t_disc < r)
    r[on], hit[on] = t_disc[on], 7
    return r, hit


def test_cutouts_score_only_returns_off_the_map_and_read_the_map_channel():
    cfg = PointsConfig()
    ranges, hit = disc_scan()
    idx, x = cutouts(ranges, (0.0, 0.0, 0.0), StaticMap(room_map(), cfg.map_dilate_cells), cfg)
    assert set(hit[idx]) == {7}                          # the wall is mapped: never a candidate
    assert len(idx) == np.count_nonzero(hit == 7)
    assert x.shape == (len(idx), 2, cfg.n_samples) and x.dtype == np.float32
    assert np.all(np.abs(x[:, 0]) <= 1.0)
    centre = x[:, 0, cfg.n_samples // 2]
    assert np.allclose(centre, 0.0, atol=0.05)            # the centre ray is the return itself
    assert x[:, 1].max() == 1.0                           # the wall behind the robot is on the map
    # the same scan seen from a pose that moves the wall off its mapped column: every return a candidate
    idx2, _ = cutouts(ranges, (0.0, 3.0, 0.0), StaticMap(room_map(wall_x=-5.0)), cfg)
    assert len(idx2) == np.count_nonzero(np.isfinite(ranges))


def test_targets_fed_back_as_predictions_vote_at_the_true_centre():
    cfg = PointsConfig()
    centre = np.array([2.0, 1.0])
    ranges, hit = disc_scan(tuple(centre))
    idx, _ = cutouts(ranges, (0.0, 0.0, 0.0), StaticMap(room_map()), cfg)
    cls, off = point_targets(idx, ranges, hit, {7: 3}, {7: centre})
    assert np.all(cls == 3)
    # in the line-of-sight frame the centre lies beyond the return: positive radial offset
    assert np.all(off[:, 0] > 0)
    votes = vote_positions(idx, ranges, off.astype(np.float64))
    assert np.allclose(votes, centre, atol=1e-6)
    probs = np.zeros((len(idx), 4))
    probs[:, 3] = 0.9
    probs[:, 0] = 0.1
    groups = vote(votes, probs, cfg)
    assert len(groups) == 1
    c, xy, conf, members = groups[0]
    assert c == 2 and len(members) == len(idx) and np.allclose(xy, centre) and conf == pytest.approx(0.9)


def test_vote_thresholds_and_needs_enough_votes():
    cfg = PointsConfig(min_votes=3, full_votes=4, cluster_m=0.4)
    votes = np.array([[1.0, 0.0], [1.1, 0.0], [1.05, 0.1], [5.0, 5.0], [5.1, 5.0]])
    probs = np.array([[0.2, 0.8, 0.0], [0.3, 0.0, 0.7], [0.1, 0.9, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    groups = vote(votes, probs, cfg)
    assert len(groups) == 1                                # the pair at (5, 5) has too few votes
    c, xy, conf, members = groups[0]
    assert c == 0 and sorted(members) == [0, 1, 2]                               # class with the largest summed probability
    assert conf == pytest.approx(1.7 / 4)                  # three votes of four for full confidence
    assert vote(votes, probs, cfg, threshold=0.85) == []   # only one vote above 0.85 per group


def test_detector_bad_input_gets_named_errors_or_no_hypothesis(tmp_path):
    path = make_detector(tmp_path)
    det = PointsDetector.load(path, occupancy=room_map())
    ranges, _ = disc_scan()
    with pytest.raises(ValueError, match="720 bins"):
        det.step(ranges[:541], (0.0, 0.0, 0.0))
    with pytest.raises(ValueError, match="finite"):
        det.step(ranges, (np.nan, 0.0, 0.0))
    with pytest.raises(ValueError, match="pose"):
        det.step(ranges, None)
    assert det.step(np.full(720, np.inf), (0.0, 0.0, 0.0)) == []        # an empty scan
    assert det.step(np.full(720, np.nan), (0.0, 0.0, 0.0)) == []
    for h in det.step(ranges, (0.0, 0.0, 0.0), stamp=2.0):
        assert h.problem() is None and h.stamp == 2.0
    with pytest.raises(ValueError, match="static map"):
        PointsDetector.load(path, occupancy=None)
    other = tmp_path / "cls.pt"
    from fleetsim.detector.grids.robot_grid import THESIS
    weights.save(other, build("cls", "fast"), "fast", THESIS, "ekf", {})
    with pytest.raises(weights.WeightsError, match="not 'cls-points'"):
        PointsDetector.load(other, occupancy=room_map())


def oracle_net(monkeypatch, det, offset):
    """Replace ``det``'s network by one that calls every candidate an AGV with ``offset``."""
    def net(x):
        logits = torch.full((len(x), 4), -10.0)
        logits[:, 3] = 10.0
        return logits, torch.from_numpy(offset)
    monkeypatch.setattr(det, "net", net)
    monkeypatch.setattr(det.net, "probabilities", lambda t: torch.softmax(t, -1), raising=False)


def test_a_perfect_network_finds_the_robot_at_its_centre(tmp_path, monkeypatch):
    """The detector's plumbing (cutouts -> network -> votes -> hypotheses) with the network
    replaced by the targets themselves."""
    cfg = PointsConfig()
    det = PointsDetector.load(make_detector(tmp_path, cfg), occupancy=room_map())
    centre = np.array([2.0, 1.0])
    ranges, hit = disc_scan(tuple(centre))
    idx, _ = cutouts(ranges, (0.0, 0.0, 0.0), det.map, cfg)
    cls, off = point_targets(idx, ranges, hit, {7: 3}, {7: centre})
    oracle_net(monkeypatch, det, off)
    hyps = det.step(ranges, (0.0, 0.0, 0.0))
    assert [h.cls for h in hyps] == ["agv"]
    assert np.allclose(hyps[0].xy, centre, atol=1e-6)


def test_eval_refuses_grid_options_for_cls_points():
    from fleetsim.data.evaluate import EvalSpec
    with pytest.raises(ValueError, match="free-space"):
        EvalSpec("cls-points", free_space=True)
    with pytest.raises(ValueError, match="classes"):
        EvalSpec("cls-points", classes="argmax")
    with pytest.raises(ValueError, match="preprocess"):
        EvalSpec("cls-points", preprocess="dyn-map")
    with pytest.raises(ValueError, match="beyond_grid: geom"):
        EvalSpec("geom", beyond_grid=True)
    assert EvalSpec("cls-points", beyond_grid=True, track=True).beyond_grid


def synthetic_room(k: int, steps: int = 4):
    """A room source for the trainer: an AGV (id 7) driving past the ego in front of a wall."""
    rng = np.random.default_rng(k)
    start = rng.uniform(1.5, 3.0, 2)
    for t in range(steps):
        centre = start + (0.1 * t, 0.0)
        ranges, hit = disc_scan(tuple(centre))
        yield {"world": f"synthetic-{k}", "world_seed": k, "occupancy": room_map(), "fused": ranges,
               "fused_object": hit, "pose_true": np.zeros(3), "pose_est": np.zeros(3), "ego": 0,
               "mover_poses": np.array([[0.0, 0.0, 0.0], [*centre, 0.0]]), "movers": np.array([0, 7]),
               "object_robot_type": np.array(["agv", "", "", "", "", "", "", "agv"])}


def test_training_is_deterministic_and_resumes_where_it_stopped(tmp_path):
    from fleetsim.detector.points.train import PointsTrainConfig, PointsTrainer
    cfg = PointsTrainConfig(rooms=3, steps_per_room=4, buffer_rooms=2, updates_per_room=3, batch_size=16,
                            checkpoint_rooms=1)
    whole = PointsTrainer("ekf", tmp_path / "a", synthetic_room, cfg, workers=0)
    whole.fit(progress=False)

    def dies_in_room_2(k):
        if k == 2:
            raise KeyboardInterrupt
        return synthetic_room(k)
    with pytest.raises(KeyboardInterrupt):
        PointsTrainer("ekf", tmp_path / "b", dies_in_room_2, cfg, workers=0).fit(progress=False)
    resumed = PointsTrainer("ekf", tmp_path / "b", synthetic_room, cfg, workers=0)
    assert resumed.resume() and resumed.rooms_done == 2
    resumed.fit(progress=False)
    for a, b in zip(whole.net.state_dict().values(), resumed.net.state_dict().values()):
        assert torch.equal(a, b)
    assert whole.seen == resumed.seen == {(f"synthetic-{k}", k) for k in range(3)}
    row = whole.history[-1]
    assert {"gen_samples_per_s", "train_cutouts_per_s", "wait_s", "accuracy"} <= set(row)
    out = whole.export(tmp_path / "model.pt")
    det = PointsDetector.load(out, occupancy=room_map())
    assert det.classes == ("cob", "raw", "agv")
    assert weights.read(out)["metadata"]["rooms_done"] == 3


def test_map_pose_noise_moves_the_map_lookup_only_and_is_seeded():
    """With ``pose_noise`` the map is looked up from a perturbed pose: a lookup 0.3 m off
    misses the wall at 4 m, whose returns become candidates (background), while the robot's
    returns, their depths and their targets stay those of the true scan. The same rng gives
    the same room, zero noise the plain one."""
    from fleetsim.detector.points.train import room_arrays
    cfg = PointsConfig()
    plain = room_arrays(synthetic_room(0, 3), cfg, "ekf")
    zero = room_arrays(synthetic_room(0, 3), cfg, "ekf", (0.0, 0.0), np.random.default_rng(1))
    noisy = [room_arrays(synthetic_room(0, 3), cfg, "ekf", (0.3, 0.0), np.random.default_rng(1)) for _ in range(2)]
    assert all(np.array_equal(plain[k], zero[k]) for k in ("x", "cls", "offset"))
    assert all(np.array_equal(noisy[0][k], noisy[1][k]) for k in ("x", "cls", "offset"))
    robot = noisy[0]["cls"] > 0
    assert len(noisy[0]["x"]) > len(plain["x"]) and np.all(plain["cls"] > 0)      # plain: the robot's returns only
    assert np.array_equal(noisy[0]["offset"][robot], plain["offset"])
    assert np.array_equal(noisy[0]["x"][robot, 0], plain["x"][:, 0])              # depths: the true scan's
    with pytest.raises(ValueError, match="pose_noise needs an rng"):
        room_arrays(synthetic_room(0, 3), cfg, "ekf", (0.1, 0.0))


@pytest.mark.parametrize("bad", [(-0.1, 0.0), (0.1,), (float("nan"), 0.0), "ab", ("a", 1)])
def test_a_bad_map_pose_noise_is_named(bad):
    from fleetsim.detector.points.train import PointsTrainConfig
    with pytest.raises(ValueError, match="map_pose_noise must be two finite numbers"):
        PointsTrainConfig(map_pose_noise=bad)


def test_training_with_map_pose_noise_is_deterministic_and_recorded(tmp_path):
    """Two runs with the same noise give the same network, another from the plain run; the
    metadata records the setting."""
    from fleetsim.detector.points.train import PointsTrainConfig, PointsTrainer
    cfg = PointsTrainConfig(rooms=2, steps_per_room=3, buffer_rooms=2, updates_per_room=2, batch_size=16)
    nets = {}
    for name, noise in (("a", (0.1, 0.02)), ("b", (0.1, 0.02)), ("plain", (0.0, 0.0))):
        t = PointsTrainer("ekf", tmp_path / name, synthetic_room, dataclasses.replace(cfg, map_pose_noise=noise),
                          workers=0)
        t.fit(progress=False)
        nets[name] = list(t.net.state_dict().values())
        out = t.export(tmp_path / f"{name}.pt")
    assert all(torch.equal(a, b) for a, b in zip(nets["a"], nets["b"]))
    assert not all(torch.equal(a, b) for a, b in zip(nets["a"], nets["plain"]))
    assert tuple(weights.read(tmp_path / "a.pt")["metadata"]["train_config"]["map_pose_noise"]) == (0.1, 0.02)
    assert out.exists()
    other = PointsTrainer("ekf", tmp_path / "a", synthetic_room, cfg, workers=0)      # the noise left out
    with pytest.raises(ValueError, match=r"trained with map_pose_noise \(0.1, 0.02\), this run asks for \(0.0, 0.0\)"):
        other.resume()


def test_refinement_moves_a_biased_hypothesis_onto_the_fitted_footprint(tmp_path, monkeypatch):
    """Votes 0.12 m off the centre (as a network might place them): ``refine`` fits the
    AGV's circle to the group's returns and reports its centre; without it, the votes'."""
    cfg = PointsConfig()
    centre = np.array([2.0, 1.0])
    ranges, hit = disc_scan(tuple(centre))
    results = {}
    for refine in (False, True):
        det = PointsDetector.load(make_detector(tmp_path, cfg), occupancy=room_map(), refine=refine)
        idx, _ = cutouts(ranges, (0.0, 0.0, 0.0), det.map, cfg)
        _, off = point_targets(idx, ranges, hit, {7: 3}, {7: centre + (0.12, 0.0)})
        oracle_net(monkeypatch, det, off)
        (h,) = det.step(ranges, (0.0, 0.0, 0.0))
        results[refine] = np.hypot(*(h.xy - centre))
    assert results[False] == pytest.approx(0.12, abs=1e-6)
    assert results[True] < 0.02


def test_the_train_command_builds_the_points_trainer(tmp_path):
    from fleetsim.data import training
    from fleetsim.cli import build_parser
    args = build_parser().parse_args(["train", "--model", "cls-points", "--out", str(tmp_path / "o"), "--rooms", "3",
                                      "--seed", "4"])
    t = training.make_points_trainer(args)
    assert (t.cfg.rooms, t.cfg.seed, t.points.classes, t.localization) == (3, 4, ("cob", "raw", "agv"), "ekf")
    assert t.metadata["themes"] == ["machine_room", "office", "lab"] and "storage" not in t.metadata["data"]


def test_a_relabelled_hypothesis_gets_its_new_class_footprint(tmp_path, monkeypatch):
    """A class tracker that calls the group a Care-O-bot (the net said AGV): ``relabel``
    places it with the Care-O-bot's covariance and fit; an unchanged one stays as it is."""
    import dataclasses as dc
    from fleetsim.detector.calibration import Calibration
    cal = Calibration(per_class={"cob": np.eye(2)[None] * 0.01, "agv": np.eye(2)[None] * 0.0004})
    det = PointsDetector.load(make_detector(tmp_path), occupancy=room_map(), refine=True, calibration=cal)
    centre = np.array([2.0, 1.0])
    ranges, hit = disc_scan(tuple(centre))
    idx, _ = cutouts(ranges, (0.0, 0.0, 0.0), det.map, det.config)
    _, off = point_targets(idx, ranges, hit, {7: 3}, {7: centre})
    oracle_net(monkeypatch, det, off)
    (h,) = det.step(ranges, (0.0, 0.0, 0.0))
    assert det.relabel(h) is h
    cob = det.relabel(dc.replace(h, cls="cob"))
    assert cob.cls == "cob" and np.allclose(cob.covariance, np.eye(2) * 0.01)
    assert not np.allclose(cob.xy, h.xy)            # the D fitted to the AGV's arc sits elsewhere
    assert det.relabel(dc.replace(h, xy=h.xy + 1.0, cls="cob")).xy[0] == pytest.approx(h.xy[0] + 1.0)  # unknown: as is


def test_a_group_needs_enough_returns_near_its_centre():
    """``min_support``: a robot counts as seen from 5 beams on, so a group with fewer
    candidate returns within ``support_m`` of its centre is no hypothesis."""
    from fleetsim.detector.points.features import supported
    near = np.array([[1.0, 0.0]]) + 0.05 * np.arange(5)[:, None]           # 5 returns around (1.1, 0)
    far = np.array([[5.0, 5.0]]) + 0.05 * np.arange(3)[:, None]            # 3 around (5.05, 5)
    groups = [(0, np.array([1.1, 0.0]), 0.9, np.arange(2)), (1, np.array([5.05, 5.0]), 0.9, np.arange(2))]
    kept = supported(groups, np.vstack([near, far]), PointsConfig())
    assert [g[0] for g in kept] == [0]
    assert len(supported(groups, np.vstack([near, far]), PointsConfig(min_support=3))) == 2
    assert len(supported(groups, np.vstack([near, far]), PointsConfig(min_support=0))) == 2
    assert supported(groups, np.vstack([near, far]), PointsConfig(support_m=0.05)) == []


@pytest.mark.parametrize("field, value", [("min_support", -1), ("support_m", 0.0), ("ambiguity_margin", -0.1),
                                          ("ambiguous_weight", 1.5), ("ambiguity_margin", float("nan")),
                                          ("disagree_weight", -0.5), ("disagree_weight", float("nan"))])
def test_support_and_tie_settings_are_checked(field, value):
    with pytest.raises(ValueError, match=field):
        PointsConfig(**{field: value})


def test_class_evidence_follows_the_footprint_that_settles_a_view(tmp_path, monkeypatch):
    """Seen from behind, a Care-O-bot's flat back fits both footprints: no footprint settles
    the view, and the network's class mass (60 % Rob@Work, 40 % Care-O-bot on every return)
    is scaled by ``ambiguous_weight``. A Rob@Work seen at an angle shows its long side: the
    rectangle settles it, and the view gives all its confidence to ``raw`` — times
    ``disagree_weight`` where the network's likeliest class is the Care-O-bot."""
    from fleetsim.detector import footprints
    from test_geom import cast, edges, place
    weights_path = make_detector(tmp_path)
    evidence = {}
    for name, shape, pose, p_raw in [("back", footprints.COB, (3.0, 0.0, 0.0), 0.6),
                                     ("side", footprints.RAW, (2.5, 1.0, 1.2), 0.6),
                                     ("side, network says cob", footprints.RAW, (2.5, 1.0, 1.2), 0.3)]:
        det = PointsDetector.load(weights_path, occupancy=room_map(wall_x=9.0))
        ranges = cast([edges(place(shape.polygon, pose))])
        idx, _ = cutouts(ranges, (0.0, 0.0, 0.0), det.map, det.config)
        hit = np.where(np.isfinite(ranges), 7, -1)
        _, off = point_targets(idx, ranges, hit, {7: 2}, {7: np.array(pose[:2])})

        def net(x, off=off, p_raw=p_raw):
            p = torch.tensor([[1e-4, 1.0 - p_raw, p_raw, 1e-4]])
            return torch.log(p).expand(len(x), 4), torch.from_numpy(off)
        monkeypatch.setattr(det, "net", net)
        monkeypatch.setattr(det.net, "probabilities", lambda t: torch.softmax(t, -1), raising=False)
        (h,) = det.step(ranges, (0.0, 0.0, 0.0))
        assert det.tied(h) is (name == "back")
        assert det.settled(h) == (None if name == "back" else "raw")
        evidence[name] = det.class_evidence(h) / h.confidence
    np.testing.assert_allclose(evidence["back"], np.array([0.4, 0.6, 0.0]) * PointsConfig().ambiguous_weight, atol=1e-3)
    np.testing.assert_allclose(evidence["side"], [0.0, 1.0, 0.0])
    np.testing.assert_allclose(evidence["side, network says cob"], [0.0, PointsConfig().disagree_weight, 0.0])
    other = RelativeDetection("raw", np.array([9.0, 9.0]), 0.01 * np.eye(2), 0.5)
    assert det.class_evidence(other) is None and det.tied(other) is None and det.settled(other) is None


def test_the_refined_hypothesis_carries_its_footprints_heading(tmp_path, monkeypatch):
    """A Rob@Work at 1.2 rad seen at an angle: with ``refine`` the rectangle's fit gives the
    hypothesis its heading (modulo pi); the AGV's circle gives none; without ``refine``, none."""
    from fleetsim.detector import footprints
    from fleetsim.detector.footprints import heading_error
    from test_geom import cast, edges, place
    pose = (2.5, 1.0, 1.2)
    ranges = cast([edges(place(footprints.RAW.polygon, pose))])
    weights_path = make_detector(tmp_path)
    headings = {}
    for refine, label in [(True, 2), (False, 2), (True, 3)]:
        det = PointsDetector.load(weights_path, occupancy=room_map(wall_x=9.0), refine=refine)
        idx, _ = cutouts(ranges, (0.0, 0.0, 0.0), det.map, det.config)
        cls, off = point_targets(idx, ranges, np.where(np.isfinite(ranges), 7, -1), {7: label}, {7: np.array(pose[:2])})
        logits = torch.full((len(idx), 4), -10.0)
        logits[:, label] = 10.0
        monkeypatch.setattr(det, "net", lambda x, logits=logits, off=off: (logits, torch.from_numpy(off)))
        monkeypatch.setattr(det.net, "probabilities", lambda t: torch.softmax(t, -1), raising=False)
        (h,) = det.step(ranges, (0.0, 0.0, 0.0))
        headings[(refine, det.classes[label - 1])] = h.heading
    assert heading_error(headings[(True, "raw")], pose[2], np.pi) < np.radians(3)
    assert headings[(False, "raw")] is None and headings[(True, "agv")] is None


def test_a_one_class_detector_gives_its_class_all_the_evidence(tmp_path, monkeypatch):
    """With one class there is no second likeliest one to tie with: the evidence is the
    hypothesis' confidence on its class."""
    cfg = PointsConfig(classes=("agv",))
    det = PointsDetector.load(make_detector(tmp_path, cfg), occupancy=room_map(), refine=True)
    centre = np.array([2.0, 1.0])
    ranges, hit = disc_scan(tuple(centre))
    idx, _ = cutouts(ranges, (0.0, 0.0, 0.0), det.map, det.config)
    _, off = point_targets(idx, ranges, hit, {7: 1}, {7: centre})
    logits = torch.full((len(idx), 2), -10.0)
    logits[:, 1] = 10.0
    monkeypatch.setattr(det, "net", lambda x: (logits, torch.from_numpy(off)))
    monkeypatch.setattr(det.net, "probabilities", lambda t: torch.softmax(t, -1), raising=False)
    (h,) = det.step(ranges, (0.0, 0.0, 0.0))
    np.testing.assert_allclose(det.class_evidence(h), [h.confidence])


@pytest.mark.parametrize("name, noise", [("cls-points-ekf", (0.08, 0.02)), ("cls-points-grt", (0.0, 0.0)),
                                         ("cls-points-field-ekf", (0.0, 0.0)),
                                         ("cls-points-nonoise-ekf", (0.0, 0.0))])
def test_each_shipped_points_weights_file_is_complete(name, noise):
    """Loads as cls-points, has its operating point and calibration beside it, trained within
    30 minutes, and with the map pose noise its name promises (none before the setting existed)."""
    path = weights.SHIPPED_DIR / f"{name}.pt"
    net, blob = weights.load(path, model="cls-points")
    assert path.with_name(f"{name}.operating.json").is_file() and path.with_name(f"{name}.calibration.json").is_file()
    meta = blob["metadata"]
    assert 0 < meta["train_seconds"] <= 30 * 60
    assert tuple(meta["train_config"].get("map_pose_noise", (0.0, 0.0))) == noise
