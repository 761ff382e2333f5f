"""The studies that train their own models (architecture, sim2real) and the noise sweep's
detector and coop columns: configs load, tiny sweeps on the serial backend give the
documented keys and labelled tables, and the plots are written.

The schedules here are a few windows of one stream (seconds); models go to a temporary
folder (``FLEETSIM_BENCH_MODELS``).
"""
import json
from pathlib import Path

import pytest

from fleetsim import benchmarks
from fleetsim.benchmarks.runner.config import load_config
from fleetsim.benchmarks.runner.suite import run_named
from fleetsim.benchmarks.studies.trained import models_root
from fleetsim.detector import weights

TRAIN = """
  epochs: 1
  phase1_epochs: 1
  streams: 1
  samples_per_stream: 10
  window: 5
  train_seed: 0
  eval_seeds: [2000]
  eval_minutes: 0.02
"""


@pytest.fixture(autouse=True)
def models_dir(tmp_path, monkeypatch):
    monkeypatch.setenv("FLEETSIM_BENCH_MODELS", str(tmp_path / "models"))
    return tmp_path / "models"


@pytest.mark.parametrize("name", ["architecture", "sim2real", "noise-sweep"])
def test_configs_load_and_are_registered(name):
    spec = benchmarks.study(name).STUDY
    for quick in (False, True):
        cfg = load_config(spec.config, name, quick)
        assert spec.sweeps(cfg)[0].cells
    if name == "noise-sweep":
        assert {"ekf", "detector", "coop"} <= set(load_config(spec.config, name, True).columns)
    if name == "architecture":
        assert len(load_config(spec.config, name).variants) == 13          # every row of Tables 6.1 and 6.2


def _yaml(tmp_path, body: str):
    f = tmp_path / "study.yaml"
    f.write_text("full:" + body)
    return f


def test_architecture_trains_each_variant_and_labels_the_schedule(tmp_path, models_dir):
    cfg = _yaml(tmp_path, """
  variants: [dyn-lstm/1 ConvLSTM Layer, cls/No Weights]
  world: machine_room
  localization: grt""" + TRAIN)
    out = run_named("architecture", out=tmp_path / "out", workers=1, progress=False, config=cfg)
    rows = out.summary["rows"]
    assert set(rows) == {"dyn-lstm/1 ConvLSTM Layer", "cls/No Weights"}
    for r in rows.values():
        assert {"precision", "recall", "pos_error_m", "ap_0.5", "frames", "training", "eval_seconds",
                "thesis_precision_pct", "thesis_recall_pct"} <= set(r)
        assert r["training"]["samples"] == 10 and r["frames"] == 12
    assert rows["cls/No Weights"]["thesis_recall_pct"] == 26.96
    assert "SHORT SCHEDULE" in out.markdown and "Table 6.1" in out.markdown and "Table 6.2" in out.markdown
    trained = [weights.read(p) for p in models_dir.glob("*/model.pt")]
    assert sorted(tuple(b["arch"]["lstm"]) for b in trained) == [(16,), (16, 16)]
    assert any(b["metadata"]["train_config"]["class_weights"] == (1.0, 1.0, 1.0) for b in trained)
    for name in ("results.md", "dyn-lstm_ablations.png", "cls_ablations.png"):
        assert (tmp_path / "out" / name).stat().st_size > 500


def test_sim2real_shipped_ctd_and_missing_weights(tmp_path, shipped_without):
    shipped_without("cls-ray")
    cfg = _yaml(tmp_path, """
  models: [dyn-map, cls-ray]
  variants: [shipped, CTD]
  ctd_lr: 1.0e-4
  evals: ["machine_room:thesis-realistic"]""" + TRAIN)
    out = run_named("sim2real", out=tmp_path / "out", workers=1, progress=False, config=cfg)
    rows = {(r["model"], r["variant"]): r for r in out.summary["rows"]}
    assert set(rows) == {("dyn-map", "shipped"), ("dyn-map", "CTD"), ("cls-ray", "shipped"), ("cls-ray", "CTD")}
    assert "missing" in rows[("cls-ray", "shipped")] and "missing" in rows[("cls-ray", "CTD")]
    ctd = rows[("dyn-map", "CTD")]
    assert ctd["preset"] == "thesis-realistic" and ctd["training"]["samples"] == 10
    assert ctd["thesis_row"].startswith("mean of REA") and ctd["thesis_precision_pct"] == pytest.approx(
        (82.96 + 45.56) / 2)
    assert rows[("dyn-map", "shipped")]["training"] is None
    raw = json.loads((tmp_path / "out" / "results.json").read_text())
    cell = next(c for c in raw["cells"]["sim2real"] if (c["cell"]["model"], c["cell"]["variant"]) == ("dyn-map", "CTD"))
    recorded = Path(cell["result"]["training"]["weights"])      # portable: .../HASH/model.pt
    assert not recorded.is_absolute()
    blob = weights.read(models_root() / recorded.parent.name / recorded.name)
    assert blob["metadata"]["fine_tuned_from"]["path"].endswith("dyn-map-ekf.pt")
    assert blob["metadata"]["train_config"]["lr"] == 1e-4 and blob["metadata"]["sim_preset"] == "thesis-realistic"
    assert "SHORT SCHEDULE" in out.markdown and "Table 6.12" in out.markdown and "no shipped weights" in out.markdown
    assert (tmp_path / "out" / "sim2real_dyn-map.png").stat().st_size > 500


def test_noise_sweep_detector_and_coop_columns(tmp_path):
    cfg = _yaml(tmp_path, """
  world: machine_room
  preset: default
  fleet: [raw, cob]
  seconds: 1.0
  seeds: 1
  odometry: [nominal]
  sensor_std_m: [0.01]
  columns: [ekf, detector, coop]
  extractor_knows_noise: true
  detector_models: [dyn-map, cls]
  coop_scenario: corridor
  coop_seconds: 1.0
""")
    out = run_named("noise-sweep", out=tmp_path / "out", workers=1, progress=False, config=cfg)
    point = out.summary["grid"][0]
    assert {"position_rmse_m", "mean_nees", "lost_fraction"} <= set(point["ekf"])      # the existing keys stay
    assert {"precision", "recall", "pos_error_m", "frames"} <= set(point["detector"]["cls"])
    assert point["detector"]["dyn-map"]["frames"] == 10 and point["detector"]["dyn-map"]["recall"] is not None
    assert {"fleet_rmse_none_m", "fleet_rmse_ci_m", "gain", "target_gain"} <= set(point["coop"])
    assert "detector: shipped EKF models" in out.markdown and "coop: cooperative gain" in out.markdown
    assert "Table 6.7" in out.markdown
    for name in ("position_rmse", "detector_dyn-map_recall", "detector_cls_precision", "coop_gain"):
        assert (tmp_path / "out" / f"{name}.png").stat().st_size > 500


def test_noise_sweep_pools_class_means_by_the_evaluators_rule():
    """Two seeds' [tp, fp, fn]: cob 4 of 5 hypotheses right, raw 2 of 2 (one of 3 missed), one
    AGV hypothesis and no AGV: the stray costs 1/8 of the class mean, not a third."""
    from fleetsim.benchmarks.studies.noise_columns import summarize_detector
    runs = [{"cls": {"counts": {"cob": [3, 1, 0], "raw": [2, 0, 1], "agv": [0, 1, 0]}, "frames": 5, "matched": 5,
                     "error_sum_m": 0.5}},
            {"cls": {"counts": {"cob": [1, 0, 0], "raw": [0, 0, 0], "agv": [0, 0, 0]}, "frames": 5, "matched": 1,
                     "error_sum_m": 0.1}}]
    out = summarize_detector(runs)["cls"]
    assert out["precision"] == pytest.approx((4 / 5 + 2 / 2) / 2 * 7 / 8)
    assert out["recall"] == pytest.approx((4 / 4 + 2 / 3) / 2)
    assert out["pos_error_m"] == pytest.approx(0.1) and (out["frames"], out["runs"]) == (10, 2)
