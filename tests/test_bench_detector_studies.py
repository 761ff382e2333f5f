"""The detector studies of the benchmark suite (localization-uncertainty, distance-shape,
preprocessing, detection, generalization, detector-speed) and the pooled per-seed merge.

``fleetsim.data.evaluate.evaluate`` is replaced by a one-frame fake where the study's plumbing
(configs, summaries, tables, missing rows) is under test; one test pools two real tiny
episodes and checks them against evaluating both seeds at once.
"""
import dataclasses
import importlib
import json
import os

import numpy as np
import pytest

from fleetsim import benchmarks
import fleetsim.data.evaluate as evaluate_mod
from fleetsim.benchmarks.studies import evalrows
from fleetsim.benchmarks.runner.config import load_config
from fleetsim.benchmarks.runner.suite import run_named
from fleetsim.detector.grids.extract import nees_report, pool_nees_reports
from fleetsim.sim.episode import Episode
from fleetsim.detector.evaluation.metrics import DetectionEvaluator, PixelCounts, merge_summaries
from fleetsim.core.messages import RelativeDetection

LAB = Episode("lab", preset="thesis")
NEW = ("localization-uncertainty", "distance-shape", "preprocessing", "detection", "generalization",
       "detector-speed")


def det(cls, x, y, conf=1.0):
    return RelativeDetection(cls, [x, y], np.eye(2) * 0.01, conf)


def close(a, b) -> bool:
    """Nested dicts / lists equal, floats within 1e-9 (None only equals None)."""
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(close(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return len(a) == len(b) and all(close(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and isinstance(b, (int, float)):
        return abs(a - b) <= 1e-9
    return a == b


# ------------------------------------------------------------------ pooling --
def test_pooled_merge_sums_counts_instead_of_averaging_seeds():
    # Seed A: one cob found 0.1 m off at 1.5 m. Seed B: one cob found 0.3 m off at 2.5 m,
    # three false cobs, one raw missed at 4.2 m.
    a, b, both = DetectionEvaluator(), DetectionEvaluator(), DetectionEvaluator()
    frame_a = ([det("cob", 1.5, 0.1)], [[1.5, 0.0]], ["cob"])
    frame_b = ([det("cob", 2.5, 0.3), det("cob", 6.0, 0.0), det("cob", 7.0, 0.0), det("cob", 0.0, 8.0)],
               [[2.5, 0.0], [4.2, 0.0]], ["cob", "raw"])
    a.add(*frame_a)
    b.add(*frame_b)
    both.add(*frame_a)
    both.add(*frame_b)
    m = merge_summaries([a.summary(), b.summary()])
    cob = m["per_class"]["cob"]
    assert (cob["tp"], cob["fp"], cob["fn"]) == (2, 3, 0)
    assert cob["precision"] == pytest.approx(2 / 5)            # pooled; the seed mean would be (1 + 1/4) / 2
    assert m["per_class"]["raw"]["recall"] == 0.0 and m["per_class"]["raw"]["precision"] is None
    assert m["precision"] == pytest.approx(0.4) and m["recall"] == pytest.approx(0.5)   # class means
    assert m["pos_error_m"] == pytest.approx(0.2) and m["pos_error_std_m"] == pytest.approx(0.1)
    assert m["frames"] == 2 and m["episodes"] == 2
    ref = both.summary()
    for key in ("precision", "recall", "f1", "pos_error_m", "pos_error_std_m", "n_gt", "n_det"):
        assert m[key] == pytest.approx(ref[key]), key
    assert m["class_agnostic"]["tp"] == ref["class_agnostic"]["tp"]
    assert close(m["by_distance"], ref["by_distance"])
    curve_free = lambda per: {c: {k: v for k, v in row.items() if not k.startswith(("ap_", "peak_"))}  # noqa: E731
                             for c, row in per.items()}
    assert close(curve_free(m["per_class"]), curve_free(ref["per_class"]))   # AP: a seed mean, not pooled
    assert m["by_distance"]["2-3"]["pos_error_m"] == pytest.approx(0.3)
    # one summary merges to itself
    single = merge_summaries([ref])
    assert close({k: single[k] for k in ref}, ref)


def test_pooled_pixel_counts_and_nees():
    p1, p2 = PixelCounts(), PixelCounts()
    p1.add(np.array([[1, 1, 0, 0]], bool), np.array([[1, 0, 0, 0]], bool))      # tp 1 fp 1
    p2.add(np.array([[1, 0, 0, 0]], bool), np.array([[1, 1, 1, 1]], bool))      # tp 1 fn 3
    m = merge_summaries([p1.summary(), p2.summary()])
    assert (m["tp"], m["fp"], m["fn"]) == (2, 1, 3)
    assert m["precision"] == pytest.approx(2 / 3) and m["recall"] == pytest.approx(2 / 5)
    pairs = [(det("cob", 1.0, 0.0), np.array([1.1, 0.0])), (det("raw", 2.0, 0.0), np.array([2.0, 0.3])),
             (det("cob", 3.0, 0.0), np.array([3.0, 0.0]))]
    pooled = pool_nees_reports([nees_report(pairs[:1]), nees_report(pairs[1:]), nees_report([])])
    assert close(pooled, nees_report(pairs))


def test_pooled_real_episodes_equal_one_evaluation_of_both_seeds():
    cells = evalrows.sweep("t", [evalrows.EvalRow("g", "geom", "lab", "grt")], (3100, 3101), 0.02).cells
    pooled = evalrows.pooled([evalrows.cell(c) for c in cells])
    ref = evaluate_mod.evaluate(evaluate_mod.EvalSpec("geom", episode=LAB, localization="grt", seeds=(3100, 3101),
                                                      minutes=0.02), progress=False)
    assert pooled["frames"] == ref["frames"] == 24 and pooled["seeds"] == [3100, 3101]
    for key in ("precision", "recall", "pos_error_m"):
        assert pooled[key] == pytest.approx(ref[key]), key
    assert close(pooled["details"]["by_distance"], ref["details"]["by_distance"])



def test_pooled_rows_charge_stray_hypotheses_of_the_pool():
    """A study row pools its seeds as one run: seed 1's AGV hypothesis (no AGV in seed 1)
    is a false positive of the AGV that drives in seed 2, not a stray; pooled with seed 3
    (no AGV either) it is a stray and costs the precision its share (1 of 3 hypotheses)."""
    fleet = ("cob", "raw", "agv")
    frames = {1: ([det("cob", 1.0, 0.0), det("agv", 3.0, 0.0)], [[1.0, 0.0]], ["cob"]),
              2: ([det("agv", 2.0, 0.0)], [[2.0, 0.0]], ["agv"]),
              3: ([det("raw", 2.0, 0.0)], [[2.0, 0.0]], ["raw"])}

    def result(seed):
        ev = DetectionEvaluator(fleet)
        ev.add(*frames[seed])
        s = ev.summary()
        out = {k: s[k] for k in evalrows.CLS_KEYS}
        return {**out, "details": {k: v for k, v in s.items() if k not in out and k != "frames"},
                "model": "cls-points", "seeds": [seed], "frames": 1, "seconds": 0.01, "detector_ms_per_frame": 1.0,
                "nees": nees_report([])}

    with_agv = evalrows.pooled([result(1), result(2)])
    assert with_agv["details"]["stray_hypotheses"] == {}
    assert with_agv["precision"] == pytest.approx((1 + 1 / 2) / 2)          # cob 1/1, agv 1/2
    without = evalrows.pooled([result(1), result(3)])
    assert without["details"]["stray_hypotheses"] == {"agv": 1}
    assert without["precision"] == pytest.approx((1 + 1) / 2 * 2 / 3)        # cob and raw perfect, 1 stray of 3
    assert without["details"]["precision_all"] == pytest.approx(2 / 3)


# ------------------------------------------------------------------ the studies --
def test_every_detector_study_is_registered_and_its_configs_load():
    for name in NEW:
        spec = benchmarks.study(name).STUDY
        for quick in (False, True):
            assert dataclasses.is_dataclass(load_config(spec.config, name, quick))


def _fake_evaluate(spec, progress=True, collect_pairs=False, sweep=False):
    """One frame: a cob found 0.1 m off and a missed raw; DYN: tp 1, fp 1, fn 1."""
    if spec.model in evalrows.CLS_LIKE:
        ev = DetectionEvaluator()
        ev.add([det("cob", 2.0, 0.1)], [[2.0, 0.0], [4.0, 1.0]], ["cob", "raw"])
        s = ev.summary()
        out = {k: s[k] for k in evalrows.CLS_KEYS}
        out["details"] = {k: v for k, v in s.items() if k not in out and k != "frames"}
        if collect_pairs:
            out["pairs"] = ev.matched_pairs()
    else:
        pc = PixelCounts()
        pc.add(np.array([[1, 1, 0]], bool), np.array([[1, 0, 1]], bool))
        s = pc.summary()
        out = {"precision": s["precision"], "recall": s["recall"], "pos_error_m": None, "match_radius_m": None,
               "details": s}
    return {**out, "model": spec.model, "weights": spec.weights, "preprocess": spec.preprocess, "world": spec.episode.world_name,
            "localization": spec.localization, "seeds": list(spec.seeds), "minutes": spec.minutes, "frames": 1,
            "seconds": 0.01, "detector_ms_per_frame": 1.0}


@pytest.fixture
def fake_eval(monkeypatch):
    calls = []

    def fake(spec, **kw):
        calls.append(spec)
        return _fake_evaluate(spec, **kw)
    monkeypatch.setattr(evaluate_mod, "evaluate", fake)
    return calls


def _run(name, tmp_path, config=None):
    return run_named(name, quick=True, out=tmp_path / name, workers=1, progress=False, config=config)


def test_localization_uncertainty_pools_seeds_and_reports_missing_weights(fake_eval, tmp_path, shipped_without):
    shipped_without("cls-grt", "cls-ray")
    cfg = tmp_path / "lu.yaml"
    cfg.write_text("full: {seeds: [1000, 1001], minutes: 0.05, models: [dyn-lstm, dif, cls, cls-ray], "
                   "worlds: [warehouse], preset: thesis}\n")
    res = _run("localization-uncertainty", tmp_path, cfg)
    s = res.summary
    assert s["preset"] == "thesis" and {c.episode.preset for c in fake_eval} == {"thesis"}
    assert {"study", "quick", "machine", "seeds", "minutes_per_seed", "match_radius_m", "rows", "ekf_training"} <= set(s)
    rows = s["rows"]
    assert set(rows) == {"dyn-lstm/WH/grt-on-grt", "dyn-lstm/WH/grt-on-ekf", "dyn-lstm/WH/ekf-on-ekf", "dif/WH/ekf",
                         "cls/WH/grt-on-grt", "cls/WH/grt-on-ekf", "cls/WH/ekf-on-ekf", "cls-ray/WH/grt-on-grt",
                         "cls-ray/WH/grt-on-ekf", "cls-ray/WH/ekf-on-ekf"}
    assert "cls-grt.pt" in rows["cls/WH/grt-on-ekf"]["missing"] and "missing" in rows["cls-ray/WH/ekf-on-ekf"]
    lstm = rows["dyn-lstm/WH/grt-on-ekf"]
    assert lstm["frames"] == 2 and lstm["precision"] == 0.5 and lstm["thesis_precision_pct"] == 81.46
    assert lstm["weights"] == "dyn-lstm-grt.pt"
    assert rows["cls/WH/ekf-on-ekf"]["thesis_pos_error_m"] == 0.105 and rows["cls/WH/ekf-on-ekf"]["recall"] == 0.5
    assert s["ekf_training"]["dyn-lstm/WH"]["thesis_precision_change_pts"] == pytest.approx(90.69 - 81.46)
    # GRT-trained weights on EKF episodes: the spec asks for the grt file with EKF poses
    grt_on_ekf = [c for c in fake_eval if c.localization == "ekf" and c.weights.endswith("dyn-lstm-grt.pt")]
    assert len(grt_on_ekf) == 2
    md = res.markdown
    assert "| row | precision % | thesis | difference |" in md and "81.46" in md
    assert "CLS GRT on SIM-WH EKF (missing: no shipped weights cls-grt.pt" in md
    assert (tmp_path / "localization-uncertainty" / "precision.png").stat().st_size > 1000


def test_localization_uncertainty_runs_its_episodes_under_the_preset_given(fake_eval, tmp_path):
    cfg = tmp_path / "lu.yaml"
    cfg.write_text("full: {seeds: [1000], minutes: 0.05, models: [dyn-lstm], worlds: [warehouse], preset: thesis}\n")
    default = run_named("localization-uncertainty", out=tmp_path / "a", workers=1, progress=False, config=cfg)
    assert {c.episode.preset for c in fake_eval} == {"thesis"}
    cells = json.loads((tmp_path / "a" / "results.json").read_text())["cells"]["localization-uncertainty"]
    assert all("preset" not in c["cell"] for c in cells)         # the default's cells keep their keys (and cache)
    assert "under preset `thesis`" in default.markdown
    fake_eval.clear()
    field = run_named("localization-uncertainty", out=tmp_path / "b", workers=1, progress=False, config=cfg,
                      preset="thesis-field")
    assert len(fake_eval) == 3 and {c.episode.preset for c in fake_eval} == {"thesis-field"}
    assert field.summary["preset"] == "thesis-field" and "under preset `thesis-field`" in field.markdown
    assert load_config(importlib.import_module("fleetsim.benchmarks.studies.localization_uncertainty")
                       .LocalizationUncertaintyConfig, "localization-uncertainty").preset == "thesis"
    with pytest.raises(ValueError, match="unknown preset 'nowhere'"):
        run_named("localization-uncertainty", config=cfg, preset="nowhere")


def test_distance_shape_has_types_bins_and_the_thesis_table(fake_eval, tmp_path, shipped_without):
    shipped_without("cls-ray")
    res = _run("distance-shape", tmp_path)
    s = res.summary
    assert {"rows", "thesis_table_6_15", "world", "localization", "seeds", "match_radius_m"} <= set(s)
    cls = s["rows"]["cls"]
    assert cls["per_class"]["cob"]["tp"] == 1 and cls["per_class"]["raw"]["fn"] == 1
    assert cls["by_distance"]["2-3"]["recall"] == 1.0 and cls["by_distance"]["4-5"]["recall"] == 0.0
    assert cls["by_distance_per_class"]["cob"]["2-3"]["pos_error_m"] == pytest.approx(0.1)
    assert "missing" in s["rows"]["cls-ray"] and "geom" in s["rows"]
    assert "thesis precision % (APC / BIO)" in res.markdown and "98.20 / 98.86" in res.markdown
    assert "| cls-ray | cob | missing: no shipped weights cls-ray-ekf.pt" in res.markdown
    out = tmp_path / "distance-shape"
    assert (out / "distance_pr.png").stat().st_size > 1000 and (out / "distance_error.png").exists()


def test_preprocessing_gates_the_same_episodes(fake_eval, tmp_path, shipped_without):
    shipped_without("cls-pre-dyn-lstm")
    res = _run("preprocessing", tmp_path)
    rows = res.summary["rows"]
    assert set(rows) == {"cls", "cls+dyn-lstm", "cls+dyn-map", "cls+truth", "cls-trained-gated+dyn-lstm",
                         "cls-trained-gated+dyn-map"}
    assert {c.preprocess for c in fake_eval} == {None, "dyn-lstm", "dyn-map"}
    assert len({c.seeds for c in fake_eval}) == 1                 # every row on the same episodes
    assert rows["cls+dyn-lstm"]["change"]["precision_pts"] == 0.0
    assert rows["cls+dyn-lstm"]["change"]["thesis_apc"][0] == pytest.approx(84.92 - 89.58)
    assert "not_run" in rows["cls+truth"] and "cls-pre-dyn-lstm-ekf.pt" in rows["cls-trained-gated+dyn-lstm"]["missing"]
    assert rows["cls"]["thesis_apc"] == [89.58, 64.40, 0.142]
    assert "thesis REA-APC" in res.markdown and "missing: no shipped weights" in res.markdown


def test_detection_and_generalization_keep_their_keys_and_say_missing(fake_eval, tmp_path, monkeypatch):
    res = _run("detection", tmp_path)
    s = res.summary
    assert {"study", "quick", "machine", "seeds", "minutes_per_seed", "rows"} <= set(s)
    cls = s["rows"]["cls_wh_ekf"]
    assert {"precision", "recall", "pos_error_m", "ap_0.3", "ap_0.5", "match_radius_m", "frames", "nees"} <= set(cls)
    assert cls["nees"]["n"] == 1 and cls["thesis_precision_pct"] == 91.07
    assert "| row | precision % | thesis | difference |" in res.markdown
    checked = [c for c in fake_eval if c.free_space]               # the free-space row, and only it
    assert checked and {(c.model, c.preprocess) for c in checked} == {("cls", "dyn-map")}
    assert "precision" in s["rows"]["cls_pre_wh_ekf_free_space"]
    assert {c.model for c in fake_eval if c.track} == {"cls", "geom", "cls-points"}   # the class-tracking rows
    assert "precision" in s["rows"]["geom_wh_ekf_track"]
    assert {"precision", "recall", "pos_error_m", "ap_0.3"} <= set(s["rows"]["points_wh_ekf_track"])
    assert {"precision", "recall"} <= set(s["rows"]["points_wh10_ekf_track"])     # the wide rows on their own seeds
    assert {c.seeds for c in fake_eval if c.model == "geom" and c.track and c.episode.world == "warehouse"} == \
        {(1000,), (1001,)}
    gen = _run("generalization", tmp_path).summary
    r = gen["rows"]["dyn-map/MR+STC-OBJ"]
    assert {"precision", "recall", "frames", "thesis_precision_pct", "thesis_recall_pct"} <= set(r)
    assert r["thesis_precision_pct"] == 37.76 and gen["rows"]["dif/WH"]["thesis_precision_pct"] is None
    unobstructed = [c for c in fake_eval if c.episode.world == "machine_room" and c.episode.unmapped_objects == 4]
    assert unobstructed                                              # MR+STC-OBJ carries its objects
    import fleetsim.detector.weights
    monkeypatch.setattr(fleetsim.detector.weights, "SHIPPED_DIR", tmp_path / "no-weights")
    rows = _run("detection", tmp_path / "again").summary["rows"]
    assert "dyn-map-ekf.pt" in rows["dyn_map_mr_ekf"]["missing"] and "precision" in rows["dif_mr_ekf"]


def test_detector_speed_keeps_its_public_keys(tmp_path):
    cfg = tmp_path / "ds.yaml"
    cfg.write_text("full: {world: lab, seed: 0, scans: 3, heatmaps: 2, calls: 2, repeats: 1, model_repeats_fast: 1, "
                   "model_repeats_thesis: 1, models: [dyn-map]}\n")
    res = run_named("detector-speed", out=tmp_path / "ds", progress=False, config=cfg)
    s = res.summary
    assert {"pipeline_hz", "thesis_pipeline_hz", "extract_ms", "grid_ms", "models", "setup"} <= set(s)
    assert s["pipeline_hz"] > 0 and s["fleet_pipeline_hz"] > 0 and set(s["models"]) == {"dyn-map"}
    assert s["fleet_pipeline_hz_loaded"] > 0 and s["load_processes"] == len(os.sched_getaffinity(0))
    assert "busy processes, one per core" in res.markdown
    assert "the fleet's learned detector: CLS-POINTS" in res.markdown
    assert s["gated_cls_pipeline_hz"] > 0 and s["points_pipeline_hz"] == s["fleet_pipeline_hz"]
    assert "| measure | ours | thesis |" in res.markdown and "3–5 (§6.1)" in res.markdown
    assert (tmp_path / "ds" / "pipeline.png").exists() and (tmp_path / "ds" / "models.png").exists()


def test_class_confusion_counts_the_robots_the_classifier_sees(tmp_path):
    """``python -m fleetsim.benchmarks.diagnostics.class_confusion``: per robot disc of the validation rooms, which
    class the shipped gated classifier prefers; a DYN-MAP file is refused as a classifier."""
    from fleetsim.benchmarks.diagnostics import class_confusion
    out = tmp_path / "cc.json"
    assert class_confusion.main(["detector/weights/cls-pre-dyn-map-ekf.pt", "--frames", "10", "--json", str(out)]) == 0
    r = json.loads(out.read_text())
    assert r["robots"] == sum(v["robots"] for v in r["per_class"].values()) > 0
    assert 0 <= r["right_fraction"] <= 1 and 0 <= r["both_fraction"] <= 1 and set(r["per_class"]) == {"cob", "raw"}
    with pytest.raises(ValueError, match="cls"):
        class_confusion.confusion("detector/weights/dyn-map-ekf.pt", frames=5)


def test_dyn_false_positives_sorts_every_wrong_pixel(tmp_path):
    """``python -m fleetsim.benchmarks.diagnostics.dyn_false_positives``: a hand-made frame, then a real episode
    whose precision / recall are fleetsim eval's."""
    from fleetsim.benchmarks.diagnostics import dyn_false_positives as dfp
    y = np.zeros((20, 20), bool)
    y[2, 2] = True                                   # one labelled pixel
    mapped = np.zeros((20, 20), bool)
    mapped[15, 10] = True                            # one mapped cell
    pred = np.zeros((20, 20), bool)
    pred[2, 2] = pred[2, 5] = True                   # a hit, and a wrong pixel 3 px off the label
    pred[15, 11] = pred[16, 10] = True               # wrong, next to the mapped cell
    pred[19, 19] = True                              # wrong, nowhere near either
    c = dfp._counts()
    dfp._add(c, pred, y, mapped)
    r = dfp._report(c)
    assert r["pixels"] == {"tp": 1, "fp": 4, "fn": 0}
    assert r["false_positives"] == {"near_label": 1, "on_map": 2, "elsewhere": 1}
    assert r["masked"][0]["precision"] == pytest.approx(1 / 5)          # the cell itself was not predicted
    assert r["masked"][1]["precision"] == pytest.approx(1 / 3)          # its neighbours are masked
    out = tmp_path / "dfp.json"
    assert dfp.main(["--world", "lab", "--seeds", "3100", "--minutes", "0.05", "--json", str(out)]) == 0
    got = json.loads(out.read_text())
    ref = evaluate_mod.evaluate(evaluate_mod.EvalSpec("dyn-lstm", episode=LAB, seeds=(3100,), minutes=0.05),
                                progress=False)
    assert got["precision"] == pytest.approx(ref["precision"]) and got["recall"] == pytest.approx(ref["recall"])
    assert sum(got["false_positives"].values()) == got["pixels"]["fp"]


def test_the_detection_targets_table_checks_each_named_row(monkeypatch):
    from fleetsim.benchmarks.studies import detection
    rows = {"dyn_map_mr_ekf": {"precision": 0.99, "recall": 0.97}, "cls_wh_ekf": {"pos_error_m": 0.05}}
    monkeypatch.setattr(detection, "load_targets", lambda name: {
        "dyn_map_mr_ekf_precision": ">= 98.5%", "dyn_map_mr_ekf_recall": ">= 98.5%",
        "cls_wh_ekf_pos_error_m": "<= 0.07 m", "dyn_lstm_wh_ekf_recall": ">= 90%"})
    table = detection._targets_table({"rows": rows})
    assert table.rows == (("dyn_map_mr_ekf precision", "99.00%", ">= 98.5%", "yes"),
                          ("dyn_map_mr_ekf recall", "97.00%", ">= 98.5%", "no"),
                          ("cls_wh_ekf pos_error_m", "0.050 m", "<= 0.07 m", "yes"),
                          ("dyn_lstm_wh_ekf recall", "—", ">= 90%", "—"))
    monkeypatch.setattr(detection, "load_targets", lambda name: {"cls_points_precision": ">= 95%"})
    with pytest.raises(ValueError, match="target 'cls_points_precision' must be ROW_METRIC"):
        detection._targets_table({"rows": rows})


def test_the_diagnostics_run_under_one_name(monkeypatch, capsys):
    import sys
    import types

    from fleetsim.benchmarks import diagnostics
    assert diagnostics.main(["--list"]) == 0
    assert capsys.readouterr().out.split() == ["class-confusion", "dyn-false-positives", "points-settings",
                                               "points-errors"]
    for module in diagnostics.DIAGNOSTICS.values():              # each has the main the dispatcher calls
        assert callable(importlib.import_module(module).main)
    fake = types.ModuleType("fleetsim.benchmarks._fake_diagnostic")
    fake.main = lambda argv: 7 if argv == ["--seeds", "1000"] else 1
    monkeypatch.setitem(sys.modules, fake.__name__, fake)
    monkeypatch.setitem(diagnostics.DIAGNOSTICS, "fake", fake.__name__)
    assert diagnostics.main(["fake", "--seeds", "1000"]) == 7
    assert diagnostics.main(["no-such"]) == 2
    assert "unknown diagnostic 'no-such'; diagnostics: class-confusion, dyn-false-positives, points-settings, " \
        "points-errors" in capsys.readouterr().err


def test_points_settings_scores_every_setting_on_the_same_episodes(tmp_path):
    """``points-settings``: one row per setting, the shipped one first and ``off`` last; the
    same outputs under the shipped settings score as ``fleetsim eval --track`` does."""
    from fleetsim.benchmarks.diagnostics import points_settings
    from fleetsim.data.evaluate import EvalSpec, evaluate
    from fleetsim.sim.episode import Episode
    out = points_settings.sweep(world="lab", seeds=(3000,), minutes=0.1)
    names = [r["setting"] for r in out["rows"]]
    assert names[0] == "shipped" and names[-1] == "off" and "min_support=4" in names and len(set(names)) == len(names)
    off = out["rows"][-1]
    assert (off["min_support"], off["ambiguous_weight"]) == (0, 1.0)
    ref = evaluate(EvalSpec("cls-points", episode=Episode("lab", preset="thesis"), seeds=(3000,), minutes=0.1,
                            track=True), progress=False)
    assert out["rows"][0]["precision"] == pytest.approx(ref["precision"])
    assert out["rows"][0]["recall"] == pytest.approx(ref["recall"])
    assert 0 <= ref["heading_error_deg"] < 30 and ref["details"]["heading_n"] > 0     # the refined footprints' headings
    for bad in (["--seeds", "x"], ["--minutes", "0"]):
        with pytest.raises(SystemExit):
            points_settings.main(bad)


def test_points_settings_off_is_the_detector_before_the_support_and_evidence_rules():
    """``off``: no support rule and the tracker's own evidence (confidence on the class),
    not the detector's class shares; every other row takes the detector's evidence."""
    from fleetsim.benchmarks.diagnostics import points_settings
    from fleetsim.detector.points.features import PointsConfig
    from fleetsim.detector.points.detector import PointsDetector
    rows = points_settings.settings(PointsConfig(), PointsDetector.tracker_config)
    assert rows[-1][0] == "off" and rows[-1][1]["min_support"] == 0 and rows[-1][1]["class_evidence"] is False
    assert all(s["class_evidence"] for _, s in rows[:-1])
    shipped = rows[0][1]         # the tracker's settings are the detector's own
    assert (shipped["gate_growth_m"], shipped["max_missed"]) == (PointsDetector.tracker_config.gate_growth_m,
                                                                 PointsDetector.tracker_config.max_missed)


def test_points_settings_prints_an_undefined_figure(monkeypatch, capsys):
    """A setting with no hypotheses (precision, F1 and position error undefined) is printed
    as such, not a crash."""
    from fleetsim.benchmarks.diagnostics import points_settings
    rows = [{"setting": "shipped", "precision": None, "recall": 0.0, "f1": None, "pos_error_m": None}]
    monkeypatch.setattr(points_settings, "sweep", lambda *a: {"rows": rows})
    assert points_settings.main([]) == 0
    assert "precision —  recall 0.0000  F1 —  pos. error — m" in capsys.readouterr().out


def test_points_errors_sorts_every_view_into_one_outcome():
    """``points-errors``: every robot view is found, of the wrong class or missed, the
    sub-counts add up, and the hypotheses are those ``fleetsim eval --track`` scores."""
    from fleetsim.benchmarks.diagnostics import points_errors
    from fleetsim.data.evaluate import EvalSpec, evaluate
    from fleetsim.sim.episode import Episode
    out = points_errors.sweep(world="lab", seeds=(3000,), minutes=0.1)
    o = out["outcomes"]
    assert out["views"] > 0 and o["found"] + o["wrong_class"]["n"] + o["missed"]["n"] == out["views"]
    assert o["wrong_class"]["frame"] + o["wrong_class"]["tracker"] == o["wrong_class"]["n"] >= o["wrong_class"]["tie"]
    assert sum(o["wrong_class"]["as"].values()) == o["wrong_class"]["n"] >= o["wrong_class"]["seen_before"]
    assert sum(o["wrong_class"]["recent"].values()) == o["wrong_class"]["n"]
    assert sum(o["missed"][c] for c in points_errors.MISS_CAUSES) == o["missed"]["n"]
    for table in ("by_range", "by_seed", "by_class"):
        assert sum(sum(c.values()) for c in out[table].values()) == out["views"]
    ref = evaluate(EvalSpec("cls-points", episode=Episode("lab", preset="thesis"), seeds=(3000,), minutes=0.1,
                            track=True), progress=False)
    assert (out["precision"], out["recall"]) == pytest.approx((ref["precision"], ref["recall"]))
    for bad in (["--seeds", "x"], ["--minutes", "0"]):
        with pytest.raises(SystemExit):
            points_errors.main(bad)


def test_points_errors_names_the_first_cause_of_a_miss_and_counts_by_range():
    from fleetsim.benchmarks.diagnostics.points_errors import miss_cause, recent_vote, summarize
    assert miss_cause(True, True, True) == "near_map"            # the map comes first
    views = [(0.0, True), (9.0, True), (9.5, False), (10.5, True)]      # (time, right class) of decisive views
    assert recent_vote(views, 11.0) == "not_right"                     # 9.5 wrong, 10.5 right: not mostly right
    assert recent_vote(views + [(10.8, True)], 11.0) == "right"        # 2 of 3 right (9.0 is 2 s old: out)
    assert recent_vote(views[:1], 11.0) == "none" and recent_vote([], 1.0) == "none"           # only older than 2 s
    assert miss_cause(False, False, True) == "below_threshold"
    assert (miss_cause(False, True, True), miss_cause(False, True, False)) == ("dropped", "other")
    views = [{"seed": 1, "cls": "cob", "range_m": 10.5, "on_map": True, "outcome": "found"},
             {"seed": 1, "cls": "cob", "range_m": 2.2, "on_map": False, "outcome": "wrong_class", "got": "raw",
              "frame": True, "tie": True, "seen_before": True, "recent": "not_right"},
             {"seed": 2, "cls": "raw", "range_m": 2.9, "on_map": True, "outcome": "missed", "cause": "near_map"}]
    out = summarize(views, false_positives=3)
    assert out["outcomes"]["wrong_class"] == {"n": 1, "frame": 1, "tracker": 0, "tie": 1, "seen_before": 1,
                                                 "recent": {"right": 0, "not_right": 1, "none": 0},
                                                 "as": {"cob as raw": 1}}
    assert out["outcomes"]["missed"]["near_map"] == 1 and out["found_near_map"] == 1 and out["false_positives"] == 3
    assert list(out["by_range"]) == ["2-3 m", "10-11 m"]            # numeric order, not "10" before "2"
    assert out["by_range"]["2-3 m"] == {"wrong_class": 1, "missed": 1} and out["by_seed"]["2"] == {"missed": 1}


def test_a_row_added_since_the_results_were_written_shows_as_not_run():
    from fleetsim.benchmarks.studies import detection
    from fleetsim.benchmarks.studies.evalrows import EvalRow, rows_table
    new = EvalRow("cls_points_wh_ekf", "cls-points", "warehouse", "ekf", thesis=(91.07, 86.68, 0.105))
    entries = {"geom_wh_ekf": {"precision": 0.7, "recall": 0.9, "pos_error_m": 0.02, "frames": 10}}
    geom = next(r for r in detection.ROWS if r.name == "geom_wh_ekf")
    table = rows_table("t", (geom, new), entries)
    assert table.rows[0][:2] == ("geom_wh_ekf", "70.00") and table.rows[0][-1] == "10"
    assert table.rows[1][0] == "cls_points_wh_ekf (not run: not in this result file; run the study again)"
    assert table.rows[1][2] == "91.07" and table.rows[1][1] == "—"


def test_diagnostic_seeds_are_read_as_fleetsim_eval_reads_them():
    """``--seeds 1000-1002,1005`` (ranges, as ``fleetsim eval --seeds``); a bad one exits by name."""
    from fleetsim.benchmarks.diagnostics import dyn_false_positives, episode_args
    ap = episode_args.parser("points-errors", "doc")
    assert episode_args.parse(ap, ["--seeds", "1000-1002,1005"])[1] == [1000, 1001, 1002, 1005]
    assert episode_args.parse(ap, [])[1] == [3000, 3001]
    for bad in ("x", "5,5"):
        with pytest.raises(SystemExit):
            episode_args.parse(ap, ["--seeds", bad])
        with pytest.raises(SystemExit):
            dyn_false_positives.main(["--seeds", bad])
