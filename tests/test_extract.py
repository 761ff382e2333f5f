"""Position extraction (thesis §5.3): clustering equivalence, hypotheses, calibration, speed."""
import time

import numpy as np
import pytest
from scipy import ndimage
from scipy.cluster.hierarchy import fcluster, linkage

from fleetsim.detector.grids import extract
from fleetsim.detector.grids.extract import Calibration, ExtractConfig, extract_hypotheses, fit_calibration, nees_report
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig, pixel_centers
from fleetsim.core.messages import RelativeDetection


def _canonical(labels):
    """Partition as a tuple of first-occurrence relabelled ids (label names do not matter)."""
    seen = {}
    return tuple(seen.setdefault(v, len(seen)) for v in labels)


@pytest.mark.parametrize("seed", range(6))
def test_eight_connected_components_equal_single_linkage_cut_at_sqrt2(seed):
    rng = np.random.default_rng(seed)
    shape = (int(rng.integers(8, 40)), int(rng.integers(8, 40)))
    mask = rng.random(shape) < rng.uniform(0.05, 0.5)
    rc = np.argwhere(mask)                       # row-major, the order of lab[mask]
    lab, n = extract.clusters(mask)
    if len(rc) < 2:
        assert n == len(rc)
        return
    ref = fcluster(linkage(rc.astype(float), method="single"), t=np.sqrt(2), criterion="distance")
    assert _canonical(lab[mask]) == _canonical(ref)
    assert n == len(set(ref)) and lab.max() == n
    lab_nd, n_nd = ndimage.label(mask, structure=np.ones((3, 3)))
    assert n_nd == n and _canonical(lab_nd[mask]) == _canonical(lab[mask])
    # ... while 4-connectivity differs on diagonal chains: the comparison can fail.
    if np.any(mask[:-1, :-1] & mask[1:, 1:] & ~mask[:-1, 1:] & ~mask[1:, :-1]):
        lab4, _ = ndimage.label(mask)
        assert _canonical(lab4[mask]) != _canonical(ref)


def _heatmap(centres, classes, grid=THESIS, radius_m=0.3, p=0.9, background=0.0, rng=None):
    C = 2
    probs = np.zeros((C + 1, grid.size_px, grid.size_px))
    pc = pixel_centers(grid)
    for (x, y), ch in zip(centres, classes):
        inside = np.hypot(pc[..., 0] - x, pc[..., 1] - y) <= radius_m
        probs[ch][inside] = p
    if rng is not None:
        probs[1:] += rng.uniform(0, background, probs[1:].shape)
    probs[0] = np.clip(1 - probs[1:].sum(axis=0), 0, 1)
    return np.clip(probs, 0, 1)


def test_discs_give_hypotheses_at_their_centres():
    centres = [(1.23, -0.71), (-3.02, 2.4), (4.1, 4.0)]
    probs = _heatmap(centres, [1, 2, 1])
    hyps = extract_hypotheses(probs, stamp=3.5, observer="cob_0")
    assert sorted(h.cls for h in hyps) == ["cob", "cob", "raw"]
    for (x, y), cls in zip(centres, ["cob", "raw", "cob"]):
        d = [np.hypot(*(h.xy - (x, y))) for h in hyps if h.cls == cls]
        assert min(d) < THESIS.resolution_m
    for h in hyps:
        assert h.problem() is None and h.stamp == 3.5 and h.frame_id == "cob_0/base_link"
        assert h.confidence == pytest.approx(0.9)


def test_weighted_and_uniform_centroids_on_a_skewed_blob():
    g = GridConfig(size_px=40)
    probs = np.zeros((3, 40, 40))
    probs[1, 10:14, 10:20] = 0.6
    probs[1, 10:14, 18:20] = 1.0                       # the confident core sits on the right
    plain = extract_hypotheses(probs, ExtractConfig(centroid="uniform"), grid=g)[0]
    weighted = extract_hypotheses(probs, grid=g)[0]
    pc = pixel_centers(g)
    np.testing.assert_allclose(plain.xy, pc[10:14, 10:20].reshape(-1, 2).mean(axis=0))
    assert weighted.xy[1] < plain.xy[1]                # towards larger columns = -y
    top = extract_hypotheses(probs, ExtractConfig(confidence="max"), grid=g)[0]
    assert top.confidence == 1.0 and weighted.confidence == pytest.approx((32 * 0.6 + 8) / 40)


def test_small_clusters_are_dropped_and_the_threshold_is_strict():
    g = GridConfig(size_px=32)
    probs = np.zeros((3, 32, 32))
    probs[1, 2:5, 2:5] = 0.8                           # 9 pixels
    probs[1, 20:24, 20:24] = 0.8                       # 16 pixels
    probs[2, 10:14, 10:14] = 0.5                       # exactly at the threshold: not above it
    hyps = extract_hypotheses(probs, ExtractConfig(min_pixels=10), grid=g)
    assert len(hyps) == 1 and hyps[0].cls == "cob"
    assert len(extract_hypotheses(probs, ExtractConfig(min_pixels=9), grid=g)) == 2
    probs[2, 10:14, 10:14] = np.nextafter(0.5, 1)
    assert [h.cls for h in extract_hypotheses(probs, ExtractConfig(min_pixels=9), grid=g)] == ["cob", "cob", "raw"]


def test_empty_map_gives_no_hypotheses():
    probs = np.zeros((3, 224, 224))
    probs[0] = 1
    assert extract_hypotheses(probs) == []
    assert not extract.dynamic_mask(np.zeros((224, 224))).any()


def test_dynamic_mask_thresholds():
    p = np.zeros((224, 224))
    p[3, 4], p[5, 6] = 0.7, 0.5
    m = extract.dynamic_mask(p)
    assert m.dtype == bool and m.sum() == 1 and m[3, 4]


@pytest.mark.parametrize("bad, match", [
    (np.zeros((2, 224, 224)), "probs must have shape"),
    (np.zeros((3, 100, 100)), "probs must have shape"),
    (np.full((3, 224, 224), np.nan), "probs holds non-finite"),
    (np.full((3, 224, 224), 1.5), r"probs must hold probabilities"),
])
def test_bad_heatmaps_are_rejected_by_name(bad, match):
    with pytest.raises(ValueError, match=match):
        extract_hypotheses(bad)


def test_bad_dynamic_maps_and_configs_are_rejected():
    p = np.zeros((224, 224))
    p[0, 0] = np.nan
    with pytest.raises(ValueError, match="dynamic_mask: prob holds non-finite"):
        extract.dynamic_mask(p)
    with pytest.raises(ValueError, match="dynamic_mask: prob must have shape"):
        extract.dynamic_mask(np.zeros((3, 224, 224)))
    for kw in ({"threshold": 1.0}, {"threshold": np.nan}, {"min_pixels": 0}, {"min_pixels": 2.5},
               {"centroid": "median"}, {"confidence": "sum"}):
        with pytest.raises(ValueError, match="ExtractConfig." + next(iter(kw))):
            ExtractConfig(**kw)


def test_extraction_is_fast_on_noisy_heatmaps():
    rng = np.random.default_rng(0)
    centres = rng.uniform(-5, 5, (6, 2))
    probs = _heatmap(centres, [1, 2] * 3, background=0.3, rng=rng).astype(np.float32)
    speckle = rng.random((2, 224, 224)) < 0.01          # ~1000 isolated false pixels
    probs[1:][speckle] = 0.7
    extract_hypotheses(probs)
    times = []
    for _ in range(200):           # single frames; the best one is robust to a busy machine
        t0 = time.perf_counter()
        hyps = extract_hypotheses(probs)
        times.append(time.perf_counter() - t0)
    assert len(hyps) == 6
    assert min(times) < 1e-3, f"best {min(times) * 1e3:.2f} ms, median {np.median(times) * 1e3:.2f} ms per frame"


def _synthetic_pairs(rng, n, cov_rt, cls="cob", bias_rt=(0.0, 0.0)):
    """Hypotheses whose errors are drawn in the radial/tangential frame."""
    L = np.linalg.cholesky(cov_rt)
    true = rng.uniform(-5, 5, (n, 2))
    true = true[np.hypot(*true.T) > 0.8]
    pairs = []
    for t in true:
        b = np.arctan2(t[1], t[0])               # the hypothesis' bearing ~ the true one
        R = np.array([[np.cos(b), -np.sin(b)], [np.sin(b), np.cos(b)]])
        e = R @ (L @ rng.standard_normal(2) + bias_rt)
        pairs.append((RelativeDetection(cls, t + e, np.eye(2)), t))
    return pairs


def test_calibration_fit_recovers_a_known_covariance_and_gives_nees_two():
    rng = np.random.default_rng(5)
    cov_rt = np.array([[0.08 ** 2, 0.3 * 0.08 * 0.03], [0.3 * 0.08 * 0.03, 0.03 ** 2]])
    cal = fit_calibration(_synthetic_pairs(rng, 6000, cov_rt), min_pairs=50)
    assert set(cal.per_class) == {"cob"}
    for k in range(1, 7):                        # bins with plenty of pairs
        assert cal.counts["cob"][k] >= 50
        np.testing.assert_allclose(cal.per_class["cob"][k], cov_rt, rtol=0.25, atol=2e-4)
    held_out = _synthetic_pairs(np.random.default_rng(6), 3000, cov_rt)
    rehyp = [(RelativeDetection(h.cls, h.xy, cal.covariance(h.cls, h.xy)), t) for h, t in held_out]
    rep = nees_report(rehyp)
    assert rep["consistent"] and abs(rep["mean_nees"] - 2) < 0.15, rep
    # The uncalibrated default is far too wide here: the check can fail.
    default = [(RelativeDetection(h.cls, h.xy, Calibration.default().covariance(h.cls, h.xy)), t)
               for h, t in held_out]
    assert not nees_report(default)["consistent"]


def test_calibration_is_used_by_the_extractor_and_saves_and_loads(tmp_path):
    table = np.array([np.diag([0.01, 0.0025]), np.diag([0.04, 0.0025])])
    cal = Calibration(1.0, {"cob": table}, {"cob": [40, 40]})
    probs = _heatmap([(0.0, 1.5)], [1])              # straight left, 1.5 m: bin 1
    (h,) = extract_hypotheses(probs, calibration=cal)
    np.testing.assert_allclose(h.covariance, np.diag([0.0025, 0.04]), atol=1e-6)  # radial = y here
    raw = extract_hypotheses(_heatmap([(2.0, 0.0)], [2]), calibration=cal)[0]
    np.testing.assert_allclose(raw.covariance, np.eye(2) * 0.15 ** 2)   # unfitted class: default
    cal.save(tmp_path / "cal.json")
    back = Calibration.load(tmp_path / "cal.json")
    np.testing.assert_array_equal(back.per_class["cob"], table)
    assert back.counts["cob"].tolist() == [40, 40] and back.bin_m == 1.0
    (tmp_path / "bad.json").write_text('{"format": "other"}')
    with pytest.raises(ValueError, match="bad.json: not a fleetsim-calibration/1"):
        Calibration.load(tmp_path / "bad.json")


def test_calibration_rejects_bad_input():
    with pytest.raises(ValueError, match=r"per_class\['cob'\]\[0\] must be symmetric positive definite"):
        Calibration(1.0, {"cob": [[[1.0, 0.0], [0.0, -1.0]]]})
    with pytest.raises(ValueError, match=r"pairs\[0\]\[0\] must be a RelativeDetection"):
        fit_calibration([((1.0, 2.0), (1.0, 2.0))])
    with pytest.raises(ValueError, match=r"pairs\[0\]: hypothesis and truth must be finite"):
        fit_calibration([(RelativeDetection("cob", [np.nan, 0.0], np.eye(2)), (1.0, 2.0))])
    assert nees_report([])["mean_nees"] is None


def _two_class_disc(centre, p_cob, p_raw, p=None):
    """Heatmap (or ``p`` with) one disc of radius 0.3 m where both robot classes pass."""
    c = pixel_centers(THESIS)
    if p is None:
        p = np.zeros((3, THESIS.size_px, THESIS.size_px))
        p[0] = 1.0
    disc = np.hypot(c[..., 0] - centre[0], c[..., 1] - centre[1]) <= 0.3
    p[1][disc], p[2][disc], p[0][disc] = p_cob, p_raw, 1.0 - p_cob - p_raw
    return p


def test_argmax_class_rule_gives_one_hypothesis_where_both_classes_pass():
    """Where both robot classes pass the threshold, the thesis' per-class rule reports a robot
    twice; ``classes="argmax"`` only as the more probable class."""
    p = _two_class_disc((2.0, -1.0), 0.40, 0.55)
    both = extract_hypotheses(p, ExtractConfig(threshold=0.3))
    one = extract_hypotheses(p, ExtractConfig(threshold=0.3, classes="argmax"))
    assert sorted(h.cls for h in both) == ["cob", "raw"]
    assert [h.cls for h in one] == ["raw"] and np.allclose(one[0].xy, [2.0, -1.0], atol=0.03)
    with pytest.raises(ValueError, match="ExtractConfig.classes must be"):
        ExtractConfig(classes="max")


def test_blob_and_nms_rules_give_one_robot_one_class():
    """``blob`` clusters the robot probability and classes each cluster by its mass;
    ``nms`` keeps the thesis' clusters but drops the less confident class of a robot.
    Robots of different classes farther apart than the NMS radius both stay."""
    p = _two_class_disc((2.0, -1.0), 0.40, 0.55)
    p = _two_class_disc((-1.0, 3.0), 0.50, 0.35, p)
    for rule in ("blob", "nms"):
        hyps = extract_hypotheses(p, ExtractConfig(threshold=0.3, classes=rule))
        got = sorted((h.cls, tuple(np.round(h.xy, 1))) for h in hyps)
        assert got == [("cob", (-1.0, 3.0)), ("raw", (2.0, -1.0))], (rule, got)
    blob = extract_hypotheses(p, ExtractConfig(threshold=0.3, classes="blob"))
    conf = {h.cls: h.confidence for h in blob}          # the mean robot probability of the blob
    assert conf["raw"] == pytest.approx(0.95) and conf["cob"] == pytest.approx(0.85)
    # A robot probability above the threshold whose classes each stay below it: one blob.
    faint = _two_class_disc((1.0, 1.0), 0.2, 0.25)
    assert extract_hypotheses(faint, ExtractConfig(threshold=0.3)) == []
    assert [h.cls for h in extract_hypotheses(faint, ExtractConfig(threshold=0.3, classes="blob"))] == ["raw"]
    # Hypotheses of one class are never suppressed by each other.
    twins = _two_class_disc((1.0, 0.0), 0.6, 0.0)
    twins = _two_class_disc((1.0, 0.7), 0.6, 0.0, twins)
    assert len(extract_hypotheses(twins, ExtractConfig(threshold=0.3, classes="nms", nms_radius_m=1.0))) == 2
    with pytest.raises(ValueError, match="ExtractConfig.nms_radius_m must be"):
        ExtractConfig(nms_radius_m=0.0)


def test_calibration_bias_is_fitted_removed_and_saved(tmp_path):
    """A detector that places robots 0.25 m short on the line of sight: with ``bias`` the fit
    finds the offset, ``correct`` removes it, the covariance is the spread about it (NEES 2
    on held-out pairs) and the file keeps it; without, the second moment covers it."""
    rng = np.random.default_rng(7)
    cov_rt = np.diag([0.06 ** 2, 0.03 ** 2])
    bias_rt = np.array([-0.25, 0.02])
    pairs = _synthetic_pairs(rng, 6000, cov_rt, bias_rt=bias_rt)
    cal = fit_calibration(pairs, min_pairs=50, bias=True)
    plain = fit_calibration(pairs, min_pairs=50)
    assert not plain.bias_rt
    for k in range(1, 7):
        np.testing.assert_allclose(cal.bias_rt["cob"][k], bias_rt, atol=0.01)
        np.testing.assert_allclose(cal.per_class["cob"][k], cov_rt, rtol=0.25, atol=2e-4)
        assert plain.per_class["cob"][k][0, 0] > 10 * cov_rt[0, 0]     # the bias inside the covariance
    held_out = _synthetic_pairs(np.random.default_rng(8), 3000, cov_rt, bias_rt=bias_rt)
    fixed = [(RelativeDetection(h.cls, cal.correct(h.cls, h.xy)[0], cal.covariance(h.cls, h.xy)), t)
             for h, t in held_out]
    rep = nees_report(fixed)
    assert rep["consistent"] and abs(rep["mean_nees"] - 2) < 0.15, rep
    err = np.array([h.xy - t for h, t in fixed])
    assert np.hypot(*err.mean(axis=0)) < 0.01
    np.testing.assert_array_equal(cal.correct("raw", [[1.0, 2.0]]), [[1.0, 2.0]])   # no bias: unchanged
    covering = fit_calibration(pairs, min_pairs=50, bias=True, cover_bias=True)
    np.testing.assert_array_equal(covering.bias_rt["cob"], cal.bias_rt["cob"])
    np.testing.assert_array_equal(covering.per_class["cob"], plain.per_class["cob"])
    # The extractor moves its hypotheses by it; corrected=False gives the cluster centroid.
    probs = _heatmap([(3.5, 0.0)], [1])
    (h,) = extract_hypotheses(probs, calibration=cal)
    (raw,) = extract_hypotheses(probs, calibration=cal, corrected=False)
    np.testing.assert_allclose(h.xy - raw.xy, -cal.bias_rt["cob"][3], atol=1e-9)   # bearing 0: rt == xy
    np.testing.assert_array_equal(h.covariance, raw.covariance)
    cal.save(tmp_path / "cal.json")
    back = Calibration.load(tmp_path / "cal.json")
    np.testing.assert_array_equal(back.bias_rt["cob"], cal.bias_rt["cob"])
    with pytest.raises(ValueError, match=r"Calibration.bias_rt\['cob'\] must be a finite \(8, 2\) array"):
        Calibration(1.0, cal.per_class, cal.counts, bias_rt={"cob": np.zeros((3, 2))})
