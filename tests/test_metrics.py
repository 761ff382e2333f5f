"""Evaluation metrics on hand-made cases with known answers."""
import json

import numpy as np
import pytest

from fleetsim.detector.grids.robot_grid import GridConfig
from fleetsim.detector.evaluation.matching import average_precision, match, peak_f1, pr_curve
from fleetsim.detector.evaluation.metrics import DetectionEvaluator, PixelCounts, frame_ground_truth, visible_robots
from fleetsim.core.messages import RelativeDetection


def det(cls, x, y, conf=1.0):
    return RelativeDetection(cls, [x, y], np.eye(2) * 0.01, conf)


def test_match_two_truths_three_predictions_one_outside_the_radius():
    gt = [[1.0, 0.0], [3.0, 1.0]]
    pred = [[3.2, 1.1], [5.0, 5.0], [1.1, -0.1]]
    i, j = match(pred, gt, 0.5)
    assert i.tolist() == [0, 2] and j.tolist() == [1, 0]
    assert len(match(pred, gt, 0.2)[0]) == 1          # (3.2, 1.1) is 0.224 m off
    assert len(match([[1.5, 0.0]], gt, 0.5)[0]) == 1  # exactly at the radius matches
    assert match(np.zeros((0, 2)), gt)[0].size == 0 and match(pred, [])[0].size == 0


def test_hungarian_differs_from_greedy_nearest_matching():
    gt = [[0.0, 0.0], [0.8, 0.0]]
    pred = [[0.45, 0.0], [1.2, 0.0]]
    # Greedy by distance takes (pred 0, gt 1) at 0.35 m first and leaves pred 1 alone;
    # the one-to-one optimum matches both.
    i, j = match(pred, gt, 0.5)
    assert i.tolist() == [0, 1] and j.tolist() == [0, 1]
    # Among matchings of equal size the smaller total distance wins.
    i, j = match([[0.0, 0.1], [0.0, -0.1]], [[0.0, -0.15], [0.0, 0.15]], 0.5)
    assert dict(zip(i.tolist(), j.tolist())) == {0: 1, 1: 0}


def test_match_rejects_bad_input():
    with pytest.raises(ValueError, match="match: pred_xy must have shape"):
        match(np.zeros((3, 3)), [[0.0, 0.0]])
    with pytest.raises(ValueError, match="match: gt_xy holds non-finite"):
        match([[0.0, 0.0]], [[np.nan, 0.0]])
    with pytest.raises(ValueError, match="radius_m"):
        match([[0.0, 0.0]], [[0.0, 0.0]], 0.0)
    with pytest.raises(ValueError, match="one per gt_xy row"):
        match([[0.0, 0.0]], [[0.0, 0.0]], [0.5, 0.5])


def test_match_takes_one_radius_per_truth_row():
    """Each gt row gates within its own radius: (1.0, 0) is 0.6 m from the first row, inside
    its 0.7 m, and 0.4 m from the second, outside its 0.3 m."""
    i, j = match([[1.0, 0.0]], [[0.4, 0.0], [1.4, 0.0]], [0.7, 0.3])
    assert i.tolist() == [0] and j.tolist() == [0]
    assert match([[1.0, 0.0]], [[0.4, 0.0], [1.4, 0.0]], [0.5, 0.3])[0].size == 0


def test_perfect_detector_scores_one():
    ev = DetectionEvaluator()
    rng = np.random.default_rng(0)
    for _ in range(4):
        gt = rng.uniform(-4, 4, (3, 2))
        cls = ["cob", "raw", "cob"]
        ev.add([det(c, *xy, conf=rng.uniform(0.5, 1)) for c, xy in zip(cls, gt)], gt, cls)
    s = ev.summary()
    for k in ("precision", "recall", "ap_0.3", "ap_0.5", "peak_f1_0.3", "peak_f1_0.5", "f1"):
        assert s[k] == 1.0, k
    assert s["pos_error_m"] == 0.0 and s["match_radius_m"] == 0.5
    assert s["per_class"]["cob"]["tp"] == 8 and s["per_class"]["raw"]["tp"] == 4
    json.dumps(s, allow_nan=False)


def test_pr_curve_and_ap_of_a_hand_computed_case():
    # One frame, two robots; detections at 0.9 (hit), 0.8 (miss, far away), 0.7 (hit).
    rec, prec, thr = pr_curve([0.7, 0.9, 0.8], [[2.0, 0.1], [0.0, 0.1], [9.0, 9.0]], [0, 0, 0],
                              [[0.0, 0.0], [2.0, 0.0]], [0, 0], 0.5)
    np.testing.assert_allclose(thr, [0.9, 0.8, 0.7])
    np.testing.assert_allclose(rec, [0.5, 0.5, 1.0])
    np.testing.assert_allclose(prec, [1.0, 0.5, 2 / 3])
    # (0, 1) -> (0.5, 1): 0.5; (0.5, 1) -> (0.5, 0.5): 0; (0.5, 0.5) -> (1, 2/3): 0.5 * (0.5 + 2/3) / 2
    assert average_precision(rec, prec) == pytest.approx(0.5 + 0.25 * (0.5 + 2 / 3))
    assert peak_f1(rec, prec) == pytest.approx(0.8)


def test_pr_curve_rematches_the_frame_after_each_accepted_detection():
    # The confident detection lies within reach of both robots; once the second one is
    # accepted the frame's best matching holds both (DR-SPAAM re-solves per frame).
    rec, prec, _ = pr_curve([0.9, 0.8], [[0.45, 0.0], [1.2, 0.0]], [0, 0], [[0.0, 0.0], [0.8, 0.0]], [0, 0], 0.5)
    np.testing.assert_allclose(rec, [0.5, 1.0])
    np.testing.assert_allclose(prec, [1.0, 1.0])
    assert average_precision(rec, prec) == 1.0


def test_pr_curve_over_frames_and_frames_without_truth():
    # Frame 1 has no robot: its detection is a false positive at its rank.
    rec, prec, _ = pr_curve([0.9, 0.95, 0.3], [[0.0, 0.0], [5.0, 5.0], [1.0, 1.0]], [0, 1, 2],
                            [[0.0, 0.0], [1.0, 1.0]], [0, 2], 0.3)
    np.testing.assert_allclose(prec, [0.0, 0.5, 2 / 3])
    np.testing.assert_allclose(rec, [0.0, 0.5, 1.0])
    with pytest.raises(ValueError, match="recall must not decrease"):
        average_precision([0.5, 0.2], [1.0, 1.0])


def test_per_class_class_mean_agnostic_and_distance_breakdown():
    ev = DetectionEvaluator(radius_m=0.5)
    # Frame 0: a cob found 0.1 m off at 1.5 m, a raw labelled as cob at 3.2 m, a false raw at 6.5 m.
    ev.add([det("cob", 1.5, 0.1, 0.9), det("cob", 3.2, 0.0, 0.8), det("raw", 6.5, 0.0, 0.4)],
           [[1.5, 0.0], [3.0, 0.0]], ["cob", "raw"])
    # Frame 1: the raw found 0.2 m off, the cob missed.
    ev.add([det("raw", 0.0, 2.2, 0.7)], [[0.0, 2.0], [-4.5, 0.0]], ["raw", "cob"])
    s = ev.summary()
    cob, raw = s["per_class"]["cob"], s["per_class"]["raw"]
    assert (cob["tp"], cob["fp"], cob["fn"]) == (1, 1, 1)
    assert (raw["tp"], raw["fp"], raw["fn"]) == (1, 1, 1)
    assert cob["precision"] == raw["precision"] == 0.5 and s["precision"] == 0.5 and s["recall"] == 0.5
    assert cob["pos_error_m"] == pytest.approx(0.1) and raw["pos_error_m"] == pytest.approx(0.2)
    assert s["pos_error_m"] == pytest.approx(0.15)
    ag = s["class_agnostic"]
    assert (ag["tp"], ag["fp"], ag["fn"]) == (3, 1, 1)      # class ignored: the mislabelled raw counts
    d = s["by_distance"]
    assert set(d) == {"1-2", "2-3", "3-4", "4-5", "6-7"}
    assert d["1-2"]["recall"] == 1.0 and d["1-2"]["pos_error_m"] == pytest.approx(0.1)
    assert d["2-3"]["precision"] == 1.0 and d["2-3"]["recall"] == 1.0 and d["2-3"]["n_det"] == 1
    assert d["3-4"]["recall"] == 0.0 and d["3-4"]["precision"] == 0.0   # the mislabelled detection
    assert d["4-5"]["recall"] == 0.0 and d["4-5"]["n_det"] == 0 and d["4-5"]["precision"] is None
    assert d["6-7"]["precision"] == 0.0 and d["6-7"]["recall"] is None
    # cob at 0.5 m: 0.9 hit, 0.8 false -> curve (1/2, 1), (1/2, 1/2): AP 0.5
    assert cob["ap_0.5"] == pytest.approx(0.5) and cob["ap_0.3"] == pytest.approx(0.5)
    # raw: 0.7 hit (0.2 m), 0.4 false; at 0.3 m still a hit
    assert raw["ap_0.5"] == pytest.approx(0.5) and raw["ap_0.3"] == pytest.approx(0.5)
    json.dumps(s, allow_nan=False)
    pairs = ev.matched_pairs()
    assert len(pairs) == 2 and {p[0].cls for p in pairs} == {"cob", "raw"}
    assert len(ev.matched_pairs(radius_m=0.15)) == 1


def test_empty_evaluator_and_missing_classes_are_none_not_nan():
    s = DetectionEvaluator().summary()
    assert s["precision"] is None and s["ap_0.5"] is None and s["by_distance"] == {}
    ev = DetectionEvaluator()
    ev.add([], [[1.0, 0.0]], ["cob"])
    s = ev.summary()
    assert s["per_class"]["cob"]["recall"] == 0.0 and s["per_class"]["cob"]["ap_0.5"] == 0.0
    assert s["per_class"]["raw"]["recall"] is None and s["recall"] == 0.0
    json.dumps(s, allow_nan=False)


def test_evaluator_rejects_bad_frames():
    ev = DetectionEvaluator()
    with pytest.raises(ValueError, match=r"detections\[0\] has class 'agv'"):
        ev.add([det("agv", 0, 0)], [], [])
    with pytest.raises(ValueError, match=r"gt_cls\[0\] is 'person'"):
        ev.add([], [[0.0, 0.0]], ["person"])
    with pytest.raises(ValueError, match="1 ground-truth positions but 2 classes"):
        ev.add([], [[0.0, 0.0]], ["cob", "raw"])
    with pytest.raises(ValueError, match="gt_xy must have shape"):
        ev.add([], [[0.0, 0.0, 0.0]], ["cob"])
    with pytest.raises(ValueError, match=r"detections\[0\] needs a finite"):
        ev.add([det("cob", np.nan, 0)], [], [])
    with pytest.raises(ValueError, match="radius_m must be finite"):
        DetectionEvaluator(radius_m=-1)


def test_pixel_counts_precision_recall():
    pc = PixelCounts()
    t = np.zeros((4, 4), np.uint8)
    t[0, :2] = 1
    p = np.zeros((4, 4), bool)
    p[0, 0] = p[3, 3] = True
    pc.add(p, t)
    pc.add(t.astype(bool), t)
    assert (pc.tp, pc.fp, pc.fn) == (3, 1, 1)
    assert pc.precision == 0.75 and pc.recall == 0.75 and pc.summary()["f1"] == 0.75
    assert PixelCounts().summary()["precision"] is None
    with pytest.raises(ValueError, match="pred must be binary"):
        pc.add(np.full((4, 4), 0.7), t)
    with pytest.raises(ValueError, match=r"pred has shape \(4, 4\) but target \(3, 3\)"):
        pc.add(p, np.zeros((3, 3)))


def test_visible_robots_needs_five_beams_and_a_centre_in_the_grid():
    g = GridConfig(size_px=40)                          # +-1 m
    hits = np.array([7] * 5 + [8] * 4 + [9] * 6 + [-1] * 10)
    xy = [[0.5, 0.5], [0.2, 0.0], [1.5, 0.0]]
    assert visible_robots(hits, [7, 8, 9], xy, g).tolist() == [True, False, False]
    assert visible_robots(hits, [7, 8, 9], xy, g, min_beams=4).tolist() == [True, True, False]
    with pytest.raises(ValueError, match="3 robot ids but 2 centres"):
        visible_robots(hits, [7, 8, 9], xy[:2], g)


def test_frame_ground_truth_uses_true_pose_and_visibility():
    types = np.array(["", "cob", "raw", "cob"])
    movers = np.array([1, 2, 3])
    sample = {"mover_poses": np.array([[1.0, 1.0, 0.0], [3.0, 1.0, 0.0], [1.0, 4.0, 0.0]]),
              "pose_true": np.array([1.0, 1.0, np.pi / 2]), "pose_est": np.zeros(3),
              "fused_object": np.array([2] * 6 + [3] * 2 + [-1] * 5)}
    xy, cls = frame_ground_truth(sample, movers, types, ego=1)
    np.testing.assert_allclose(xy, [[0.0, -2.0]], atol=1e-12)   # the raw, seen facing +y
    assert cls == ["raw"]
    _, _, heading = frame_ground_truth(sample, movers, types, ego=1, with_heading=True)
    np.testing.assert_allclose(heading, [-np.pi / 2])                 # facing +x, seen from an ego facing +y


def test_heading_error_of_hypotheses_that_carry_one_respects_the_footprints_symmetry():
    """A Rob@Work's rectangle is known modulo a half turn, a Care-O-bot's D in full; a
    hypothesis without a heading is not scored; episodes pool by pair count."""
    from fleetsim.detector.evaluation.metrics import merge_summaries
    ev = DetectionEvaluator(("cob", "raw"))
    cov = 0.01 * np.eye(2)
    ev.add([RelativeDetection("raw", [1.0, 0.0], cov, 0.9, heading=np.pi + 0.1),
            RelativeDetection("cob", [3.0, 0.0], cov, 0.9, heading=np.pi - 0.2),
            RelativeDetection("cob", [5.0, 0.0], cov, 0.9)],
           [[1.0, 0.0], [3.0, 0.0], [5.0, 0.0]], ["raw", "cob", "cob"], gt_heading=[0.0, 0.0, 1.0])
    s = ev.summary()
    assert s["per_class"]["raw"]["heading_error_deg"] == pytest.approx(np.degrees(0.1))
    assert s["per_class"]["cob"]["heading_error_deg"] == pytest.approx(np.degrees(np.pi - 0.2))
    assert (s["per_class"]["cob"]["heading_n"], s["heading_n"]) == (1, 2)
    assert s["heading_error_deg"] == pytest.approx(np.degrees((0.1 + np.pi - 0.2) / 2))
    other = DetectionEvaluator(("cob", "raw"))
    other.add([RelativeDetection("raw", [1.0, 0.0], cov, 0.9, heading=0.4)], [[1.0, 0.0]], ["raw"], gt_heading=[0.0])
    m = merge_summaries([s, other.summary()])
    assert m["heading_n"] == 3 and m["per_class"]["raw"]["heading_error_deg"] == pytest.approx(np.degrees(0.25))
    none = DetectionEvaluator(("cob", "raw"))
    none.add([RelativeDetection("raw", [1.0, 0.0], cov, 0.9, heading=0.4)], [[1.0, 0.0]], ["raw"])   # no truth
    assert (none.summary()["heading_error_deg"], none.summary()["heading_n"]) == (None, 0)
    with pytest.raises(ValueError, match="1 ground-truth positions but 2 headings"):
        none.add([], [[1.0, 0.0]], ["raw"], gt_heading=[0.0, 1.0])
    assert "heading" in RelativeDetection("raw", [1.0, 0.0], cov, heading=float("nan")).problem()


def test_footprint_symmetry_sets_what_a_heading_means():
    from fleetsim.detector.footprints import SHAPES, heading_error
    assert SHAPES["cob"].heading_period == pytest.approx(2 * np.pi)
    assert SHAPES["raw"].heading_period == pytest.approx(np.pi)
    assert SHAPES["agv"].heading_period == pytest.approx(2 * np.pi / 24)     # a 24-gon: no heading to speak of
    assert heading_error(np.pi - 0.1, 0.0, np.pi) == pytest.approx(0.1)
    assert heading_error(-np.pi + 0.1, np.pi - 0.1) == pytest.approx(0.2)


def test_a_summary_from_before_headings_pools_in_either_order():
    """A summary written before hypotheses had headings (no ``heading_n`` in its rows)
    pools with a newer one whichever comes first: the newer one's headings count."""
    from fleetsim.detector.evaluation.metrics import merge_summaries
    cov = 0.01 * np.eye(2)
    new = DetectionEvaluator(("cob", "raw"))
    new.add([RelativeDetection("raw", [1.0, 0.0], cov, 0.9, heading=0.2)], [[1.0, 0.0]], ["raw"], gt_heading=[0.0])
    old = DetectionEvaluator(("cob", "raw"))
    old.add([RelativeDetection("raw", [1.0, 0.0], cov, 0.9)], [[1.0, 0.0]], ["raw"])
    s_new, s_old = new.summary(), old.summary()
    for row in (*s_old["per_class"].values(), s_old):
        row.pop("heading_error_deg"), row.pop("heading_n")
    for order in ([s_old, s_new], [s_new, s_old]):
        m = merge_summaries(order)
        assert m["per_class"]["raw"]["heading_n"] == m["heading_n"] == 1
        assert m["heading_error_deg"] == pytest.approx(np.degrees(0.2))


def test_frame_ground_truth_gives_each_visible_robot_its_own_heading():
    """Movers listed out of id order, the ego and an AGV (no class here) among them, each
    with its own yaw: every visible robot's heading is its yaw less the ego's, wrapped to
    [-pi, pi)."""
    types = np.array(["", "cob", "raw", "cob", "raw", "agv"])
    movers = np.array([5, 4, 1, 3, 2])
    sample = {"mover_poses": np.array([[0.0, 0.0, 2.0], [1.0, 3.0, 3.0], [1.0, 1.0, 0.5], [2.0, 1.0, -0.25],
                                       [1.0, 2.0, 1.0]]),
              "pose_true": np.array([1.0, 1.0, 0.5]), "pose_est": np.zeros(3),
              "fused_object": np.array([2] * 5 + [3] * 5 + [4] * 5)}
    xy, cls, heading = frame_ground_truth(sample, movers, types, ego=1, with_heading=True)
    assert cls == ["raw", "cob", "raw"]                                  # movers 4, 3, 2
    np.testing.assert_allclose(heading, [2.5, -0.75, 0.5])
    sample["pose_true"] = np.array([1.0, 1.0, -3.0])
    _, _, heading = frame_ground_truth(sample, movers, types, ego=1, with_heading=True)
    np.testing.assert_allclose(heading, [6.0 - 2 * np.pi, 2.75, 4.0 - 2 * np.pi])


# ------------------------------------------------------------------ stray hypotheses --
FLEET = ("cob", "raw", "agv")


def test_a_stray_hypothesis_lowers_the_class_means_in_proportion():
    """Three frames, a cob and a raw in each, both found; a false cob (confidence 0.5) in
    frame 0 and an AGV hypothesis in frame 1 where no AGV drives: 8 hypotheses, 1 stray."""
    ev = DetectionEvaluator(FLEET)
    for k in range(3):
        dets = [det("cob", 1.0, 0.0, 0.9), det("raw", 3.0, 0.0, 0.9)]
        dets += [det("cob", 6.0, 0.0, 0.5)] if k == 0 else [det("agv", 0.0, 4.0, 0.8)] if k == 1 else []
        ev.add(dets, [[1.0, 0.0], [3.0, 0.0]], ["cob", "raw"])
    s = ev.summary()
    assert s["mean_classes"] == ["cob", "raw"] and s["stray_hypotheses"] == {"agv": 1}
    share = 7 / 8                                          # hypotheses of a class with ground truth
    assert s["gt_class_share"] == pytest.approx(share)
    assert s["precision"] == pytest.approx((3 / 4 + 3 / 3) / 2 * share)            # 0.765625
    assert s["precision_all"] == pytest.approx(6 / 8)
    assert s["recall"] == 1.0                                                      # recall sees no hypothesis
    f1_cob = 2 * (3 / 4) / (3 / 4 + 1)
    assert s["f1"] == pytest.approx((f1_cob + 1.0) / 2 * share)
    # both classes rank every hit above the false cob: AP 1 each, charged by the share
    assert s["per_class"]["cob"]["ap_0.5"] == s["per_class"]["raw"]["ap_0.5"] == 1.0
    assert s["ap_0.5"] == pytest.approx(share) and s["ap_0.3"] == pytest.approx(share)
    assert s["peak_f1_0.5"] == pytest.approx(share)
    # the per-class figures are kept: the stray is a false positive of its own row
    agv = s["per_class"]["agv"]
    assert (agv["tp"], agv["fp"], agv["fn"], agv["precision"], agv["recall"]) == (0, 1, 0, 0.0, None)
    assert s["per_class"]["cob"]["precision"] == pytest.approx(3 / 4)
    assert s["by_distance"]["4-5"]["fp"] == 1 and s["by_distance"]["4-5"]["precision"] == 0.0
    json.dumps(s, allow_nan=False)


def test_one_stray_among_a_thousand_perfect_hypotheses_costs_a_thousandth_not_a_third():
    """100 frames of 5 cobs and 5 raws (one raw fewer in the last), all found, one AGV
    hypothesis: precision 0.999 — not the 2/3 that an absent class at precision 0 in an
    unweighted mean would give."""
    ev = DetectionEvaluator(FLEET)
    for k in range(100):
        cob = [[2.0 * i, 0.0] for i in range(5)]
        raw = [[2.0 * i, 5.0] for i in range(5 if k < 99 else 4)]
        stray = [det("agv", -9.0, -9.0)] if k == 99 else []
        ev.add([det("cob", *xy) for xy in cob] + [det("raw", *xy) for xy in raw] + stray,
               cob + raw, ["cob"] * len(cob) + ["raw"] * len(raw))
    s = ev.summary()
    assert s["precision"] == pytest.approx(0.999) and s["precision_all"] == pytest.approx(0.999)
    assert s["per_class"]["cob"]["precision"] == s["per_class"]["raw"]["precision"] == 1.0
    assert s["stray_hypotheses"] == {"agv": 1} and s["recall"] == 1.0


def test_without_strays_the_class_means_are_the_plain_means():
    ev = DetectionEvaluator(FLEET)
    ev.add([det("cob", 1.0, 0.0), det("cob", 5.0, 0.0), det("raw", 3.0, 0.0)], [[1.0, 0.0], [3.0, 0.0]], ["cob", "raw"])
    s = ev.summary()
    assert s["stray_hypotheses"] == {} and s["gt_class_share"] == 1.0
    assert s["precision"] == pytest.approx((1 / 2 + 1) / 2) and s["precision_all"] == pytest.approx(2 / 3)
    assert s["f1"] == pytest.approx((2 / 3 + 1) / 2)
    empty = DetectionEvaluator(FLEET).summary()
    assert empty["gt_class_share"] == 1.0 and empty["precision_all"] is None and empty["stray_hypotheses"] == {}


def test_pooled_episodes_apply_the_stray_rule_to_the_pool():
    """Seed A: a cob found and an AGV hypothesis (no AGV in A). Seed B: an AGV found. In the
    pool the AGV has ground truth, so A's AGV hypothesis is its false positive, not a stray;
    two seeds without AGVs pool their strays. Either pool equals one evaluation of its frames."""
    from fleetsim.detector.evaluation.metrics import merge_summaries
    frame_a = ([det("cob", 1.0, 0.0), det("agv", 4.0, 0.0)], [[1.0, 0.0]], ["cob"])
    frame_b = ([det("agv", 2.0, 0.0)], [[2.0, 0.0]], ["agv"])
    frame_c = ([det("cob", 1.0, 0.0), det("cob", 2.0, 0.0), det("agv", 6.0, 0.0)], [[1.0, 0.0], [2.0, 0.0]],
               ["cob", "cob"])
    evs = {}
    for name, frames in {"a": [frame_a], "b": [frame_b], "c": [frame_c], "ab": [frame_a, frame_b],
                         "ac": [frame_a, frame_c]}.items():
        evs[name] = DetectionEvaluator(FLEET)
        for f in frames:
            evs[name].add(*f)
    assert evs["a"].summary()["precision"] == pytest.approx(1 * 1 / 2)            # one cob hit, one stray of 2
    ab = merge_summaries([evs["a"].summary(), evs["b"].summary()])
    assert ab["stray_hypotheses"] == {} and ab["mean_classes"] == ["cob", "agv"]
    assert ab["precision"] == pytest.approx((1 + 1 / 2) / 2)                      # agv: 1 hit of 2
    ac = merge_summaries([evs["a"].summary(), evs["c"].summary()])
    assert ac["stray_hypotheses"] == {"agv": 2}
    assert ac["precision"] == pytest.approx(1.0 * 3 / 5) and ac["precision_all"] == pytest.approx(3 / 5)
    for pool, ref in ((ab, evs["ab"].summary()), (ac, evs["ac"].summary())):
        for key in ("precision", "precision_all", "recall", "f1", "gt_class_share", "stray_hypotheses",
                    "mean_classes"):
            assert pool[key] == pytest.approx(ref[key]), key
