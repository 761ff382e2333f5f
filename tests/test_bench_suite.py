"""The benchmark suite's machinery: sweeps on every backend, resuming, configs, reports, CLI.

The sweeps here are tiny noise-sweep cells (a 2-robot lab for about a second); no
speed benchmark runs in these tests.
"""
import dataclasses
import json
import sys

import numpy as np
import pytest
import yaml

from fleetsim import benchmarks
import fleetsim.benchmarks.runner.sweep as sweep_mod
from fleetsim.benchmarks.runner.config import CONFIG_DIR, from_mapping, load_config, load_targets, meets
from fleetsim.benchmarks.runner.report import Row, Table, comparison, markdown
from fleetsim.benchmarks.runner.suite import RESULTS_DIR, run_named
from fleetsim.benchmarks.runner.sweep import Sweep, run_sweep
from fleetsim.cli import main


def _cells():
    base = {"column": "ekf", "seed": 0, "world": "lab", "fleet": ["raw", "cob"], "seconds": 1.0,
            "extractor_knows_noise": True}
    return tuple({**base, "odometry": o, "sensor_std_m": s} for o, s in (("nominal", 0.01), ("extreme", 0.04),
                                                                         ("low", 0.02)))


def _sweep(**kw):
    return Sweep("tiny", "fleetsim.benchmarks.studies.noise_sweep:cell", _cells(), **kw)


TINY_YAML = """
full:
  world: lab
  fleet: [raw, cob]
  seconds: 1.0
  seeds: 2
  odometry: [nominal]
  sensor_std_m: [0.01]
  columns: [ekf]
  extractor_knows_noise: true
  detector_models: [dyn-map]
  coop_scenario: corridor
  coop_seconds: 1.0
  preset: default
"""


@pytest.fixture(scope="module")
def serial():
    return run_sweep(_sweep(), "serial", progress=False)


def test_pool_equals_serial(serial):
    pooled = run_sweep(_sweep(), "pool", workers=2, progress=False)
    assert pooled == serial
    assert len({json.dumps(r) for r in serial}) == 3          # the cells differ from each other
    assert all(r["samples"] == 2 * 12 for r in serial)        # 2 robots x 12 steps of 80 ms


def test_ray_local_equals_serial(serial):
    pytest.importorskip("ray")
    assert run_sweep(_sweep(), "ray", ray_address="local", progress=False) == serial


def test_resume_skips_finished_cells(tmp_path, monkeypatch, serial):
    calls = []
    real = sweep_mod.run_cell

    def counting(fn, cell):
        calls.append(cell["odometry"])
        return real(fn, cell)

    monkeypatch.setattr(sweep_mod, "run_cell", counting)
    cache = tmp_path / "cells"
    assert run_sweep(_sweep(), "serial", cache_dir=cache, progress=False) == serial
    assert len(calls) == 3 and len(list(cache.glob("*.json"))) == 3
    victim = cache / f"{sweep_mod.cell_key(_sweep(), _cells()[1])}.json"
    victim.unlink()                                           # as if the run had been killed there
    calls.clear()
    assert run_sweep(_sweep(), "serial", cache_dir=cache, progress=False) == serial
    assert calls == ["extreme"]
    calls.clear()
    run_sweep(_sweep(), "serial", cache_dir=cache, progress=False, reuse=False)
    assert len(calls) == 3                                    # --fresh recomputes
    calls.clear()
    run_sweep(_sweep(cached=False), "serial", cache_dir=cache, progress=False)
    assert len(calls) == 3                                    # timing sweeps are never reused
    calls.clear()
    monkeypatch.setattr(sweep_mod, "code_version", lambda: "changed")
    run_sweep(_sweep(), "serial", cache_dir=cache, progress=False)
    assert len(calls) == 3                                    # new code, new keys


def test_sweep_errors():
    with pytest.raises(ValueError, match="module:function"):
        Sweep("x", "no_colon", ())
    with pytest.raises(ValueError, match="cell 0 must be a dict"):
        Sweep("x", "m:f", ([1, 2],))
    with pytest.raises(ValueError, match="unknown sweep backend 'dask'"):
        run_sweep(_sweep(), "dask", progress=False)
    with pytest.raises(ValueError, match="workers must be >= 1"):
        run_sweep(_sweep(), "pool", workers=0, progress=False)


def test_comparison_table_has_the_thesis_column_and_the_difference():
    t = comparison("CLS, MR GRT", [Row("precision", 92.1, thesis=93.63, source="§6.6", fmt="{:.2f}", unit="%"),
                                   Row("steps/s", 350.0, target=">= 300")])
    text = markdown([t])
    assert "| measure | ours | thesis | difference | target |" in text
    assert "| precision | 92.10 % | 93.63 % (§6.6) | -1.53 % | — |" in text
    assert "| steps/s | 350 | — | — | >= 300 |" in text
    with pytest.raises(ValueError, match="3 cells for 2 columns"):
        Table("t", ("a", "b"), (("1", "2", "3"),))


@dataclasses.dataclass(frozen=True)
class _Cfg:
    name: str
    rate_hz: float
    seeds: tuple[int, ...]


def test_config_keys_and_types_are_checked(tmp_path):
    assert from_mapping(_Cfg, {"name": "a", "rate_hz": 10, "seeds": [1, 2]}, "x") == _Cfg("a", 10.0, (1, 2))
    with pytest.raises(ValueError, match=r"x: unknown key\(s\) \['rate'\]"):
        from_mapping(_Cfg, {"name": "a", "rate": 10, "seeds": []}, "x")
    with pytest.raises(ValueError, match=r"missing key\(s\) \['seeds'\]"):
        from_mapping(_Cfg, {"name": "a", "rate_hz": 1.0}, "x")
    with pytest.raises(ValueError, match=r"x: seeds\[1\]: expected int, got 'b'"):
        from_mapping(_Cfg, {"name": "a", "rate_hz": 1.0, "seeds": [1, "b"]}, "x")
    with pytest.raises(ValueError, match="rate_hz: expected float, got True"):
        from_mapping(_Cfg, {"name": "a", "rate_hz": True, "seeds": []}, "x")
    f = tmp_path / "c.yaml"
    f.write_text("full: {name: a, rate_hz: 1, seeds: [1]}\nquick: {seeds: []}\n")
    assert load_config(_Cfg, "c", quick=True, path=f).seeds == ()
    f.write_text("full: {name: a, rate_hz: 1, seeds: [1]}\nfast: {}\n")
    with pytest.raises(ValueError, match=r"unknown section\(s\) \['fast'\]"):
        load_config(_Cfg, "c", path=f)


def test_every_study_config_loads():
    names = [p.stem for p in CONFIG_DIR.glob("*.yaml")]
    assert {"sim-speed", "env-speed", "localization", "gridmap", "noise-sweep"} <= set(names)
    for name in names:
        spec = getattr(benchmarks.study(name), "STUDY", None)
        if spec is None:                    # a study off the sweep runner: its file holds targets only
            assert load_targets(name) and set(yaml.safe_load((CONFIG_DIR / f"{name}.yaml").read_text())) == {"targets"}
            continue
        for quick in (False, True):
            assert dataclasses.is_dataclass(load_config(spec.config, name, quick))


def test_noise_sweep_validates_its_grid(tmp_path):
    f = tmp_path / "n.yaml"
    f.write_text(TINY_YAML.replace("[nominal]", "[nominal, huge]"))
    with pytest.raises(ValueError, match=r"unknown odometry profile\(s\) \['huge'\]"):
        run_named("noise-sweep", config=f, progress=False)


def test_noise_sweep_runs_its_localization_columns_under_the_preset_given(tmp_path):
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(TINY_YAML.replace("seeds: 2", "seeds: 1"))
    default = run_named("noise-sweep", config=cfg, out=tmp_path / "a", workers=1, progress=False)
    field = run_named("noise-sweep", config=cfg, out=tmp_path / "b", workers=1, progress=False, preset="field")
    cells = {k: json.loads((tmp_path / k / "results.json").read_text())["cells"]["noise-sweep"] for k in "ab"}
    assert "preset" not in cells["a"][0]["cell"] and cells["b"][0]["cell"]["preset"] == "field"
    assert default.summary["setup"]["preset"] == "default" and field.summary["setup"]["preset"] == "field"
    a, b = default.summary["grid"][0]["ekf"], field.summary["grid"][0]["ekf"]
    assert a["runs"] == b["runs"] == 2 and a["position_rmse_m"] != b["position_rmse_m"]
    assert "1 s, preset field)" in field.markdown


def test_cli_writes_every_output(tmp_path, capsys):
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(TINY_YAML)
    out = tmp_path / "ns"
    assert main(["bench", "noise-sweep", "--config", str(cfg), "--out", str(out), "--json", str(tmp_path / "s.json"),
                 "--workers", "1", "--no-progress"]) == 0
    printed = capsys.readouterr().out
    assert "| measure | ours | thesis | difference |" in printed
    raw = json.loads((out / "results.json").read_text())
    assert raw["summary"] == json.loads((tmp_path / "s.json").read_text())
    assert raw["summary"]["machine"]["versions"]["numpy"] and raw["code_version"] == sweep_mod.code_version()
    assert len(raw["cells"]["noise-sweep"]) == 2 and raw["config"]["seeds"] == 2
    point = raw["summary"]["grid"][0]
    assert point["ekf"]["runs"] == 4 and point["ekf"]["position_rmse_m"] < 0.05
    md = (out / "results.md").read_text()
    assert "thesis" in md and "![position_rmse](position_rmse.png)" in md
    assert (out / "position_rmse.png").stat().st_size > 1000 and (out / "mean_nees.png").exists()
    assert len(list((out / "cells").glob("*.json"))) == 2


def test_resummarize_pools_the_saved_cells_again_without_running_them(tmp_path, monkeypatch, capsys):
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(TINY_YAML)
    out = tmp_path / "ns"
    first = run_named("noise-sweep", config=cfg, out=out, workers=1, progress=False)
    raw = json.loads((out / "results.json").read_text())
    raw["summary"]["grid"][0]["ekf"]["position_rmse_m"] = -1.0       # a stale summary of the same cells
    raw["summary"]["machine"]["cpu"] = "the machine the cells ran on"
    (out / "results.json").write_text(json.dumps(raw))

    def no_runs(*a, **k):
        raise AssertionError("resummarize ran a cell")
    monkeypatch.setattr("fleetsim.benchmarks.runner.suite.run_sweep", no_runs)
    assert main(["bench", "noise-sweep", "--out", str(out), "--resummarize"]) == 0
    again = json.loads((out / "results.json").read_text())
    assert again["summary"]["grid"] == json.loads(json.dumps(first.summary["grid"]))
    assert again["summary"]["machine"]["cpu"] == "the machine the cells ran on"
    assert again["cells"] == raw["cells"] and again["summarized_by"] == sweep_mod.code_version()
    raw["cells"]["noise-sweep"] = raw["cells"]["noise-sweep"][:1]           # a cell missing: refused
    (out / "results.json").write_text(json.dumps(raw))
    assert main(["bench", "noise-sweep", "--out", str(out), "--resummarize"]) == 2
    assert "are not the ones its configuration makes" in capsys.readouterr().err


def test_bench_list_and_refusals(tmp_path, monkeypatch, capsys):
    assert main(["bench", "--list"]) == 0
    assert {"noise-sweep", "env-speed", "localization"} <= set(capsys.readouterr().out.split())
    with pytest.raises(ValueError, match="not on the sweep runner"):
        run_named("coop", ray="local")
    monkeypatch.setitem(sys.modules, "ray", None)            # ray not installed
    cfg = tmp_path / "tiny.yaml"
    cfg.write_text(TINY_YAML)
    assert main(["bench", "noise-sweep", "--config", str(cfg), "--ray", "local", "--no-progress"]) == 2
    assert r"fleetsim[ray]" in capsys.readouterr().err


def test_a_study_off_the_runner_still_writes_its_outputs(tmp_path, monkeypatch):
    import types
    legacy = types.ModuleType("fleetsim.benchmarks._legacy_for_test")
    legacy.run = lambda quick=False: {"study": "old", "quick": quick, "rate": 12.5}
    legacy.table = lambda r: f"| measure | value |\n|---|---:|\n| rate | {r['rate']} |"
    monkeypatch.setitem(sys.modules, legacy.__name__, legacy)
    monkeypatch.setitem(benchmarks.STUDIES, "old", legacy.__name__)
    res = run_named("old", quick=True, out=tmp_path / "old")
    assert res.summary == {"study": "old", "quick": True, "rate": 12.5} and "| rate | 12.5 |" in res.markdown
    assert json.loads((tmp_path / "old" / "results.json").read_text())["summary"]["rate"] == 12.5
    assert "| rate | 12.5 |" in (tmp_path / "old" / "results.md").read_text()
    with pytest.raises(ValueError, match="reads no configuration file"):
        run_named("old", config=tmp_path / "x.yaml")


def test_a_study_off_the_runner_gets_the_preset_where_its_run_takes_one(tmp_path, monkeypatch):
    import types
    with_preset = types.ModuleType("fleetsim.benchmarks._preset_for_test")
    with_preset.run = lambda quick=False, preset=None: {"quick": quick, "preset": preset}
    with_preset.table = lambda r: f"preset {r['preset']}"
    without = types.ModuleType("fleetsim.benchmarks._no_preset_for_test")
    without.run = lambda quick=False: {"quick": quick}
    without.table = lambda r: ""
    for mod, name in ((with_preset, "takes"), (without, "refuses")):
        monkeypatch.setitem(sys.modules, mod.__name__, mod)
        monkeypatch.setitem(benchmarks.STUDIES, name, mod.__name__)
    assert run_named("takes", preset="field").summary == {"quick": False, "preset": "field"}
    assert run_named("takes").summary["preset"] is None                    # none given: the study's own
    with pytest.raises(ValueError, match="unknown preset 'nowhere'; presets: default"):
        run_named("takes", preset="nowhere")
    with pytest.raises(ValueError, match="study 'refuses' takes no preset"):
        run_named("refuses", preset="field")


def test_the_coop_sweep_under_field_errors_mixes_dead_reckoning_and_map_localization():
    from fleetsim.benchmarks.studies import coop
    from fleetsim.coop.scenarios import scenario
    assert coop.sweep_scenario("lab") == scenario("lab", coop.SWEEP_ROBOTS)           # no preset: as published
    assert coop.sweep_scenario("lab", "default") == scenario("lab", coop.SWEEP_ROBOTS)
    scn = coop.sweep_scenario("lab", "field")
    assert scn.episode.preset == "field" and scn.fleet == ("raw", "cob", "raw", "cob")
    assert scn.localization == {"raw_0": "dead-reckoning", "cob_1": "ekf", "raw_2": "dead-reckoning", "cob_3": "ekf"}
    assert scn.observers == ("cob_1", "cob_3") and scn.target is None                # the fleet RMSE stays the measure
    assert set(scn.localization) == set(scn.episode.build(scn.fleet, 0, autopilot=False).robot_names)
    assert coop.under_preset(scenario("corridor"), "field").episode.preset == "field"
    assert coop.under_preset(scenario("corridor"), None).episode.preset == "default"


def test_bench_all_times_every_study_and_goes_on_after_a_failure(tmp_path, monkeypatch, capsys):
    import types
    ok = types.ModuleType("fleetsim.benchmarks._ok_for_test")
    ok.run = lambda quick=False: {"quick": quick, "rate": 3.0}
    ok.table = lambda r: "| rate | 3.0 |"
    bad = types.ModuleType("fleetsim.benchmarks._bad_for_test")
    bad.run = lambda quick=False: 1 / 0
    bad.table = lambda r: ""
    for m in (ok, bad):
        monkeypatch.setitem(sys.modules, m.__name__, m)
    monkeypatch.setattr(benchmarks, "STUDIES", {"ok": ok.__name__, "bad": bad.__name__})
    assert main(["bench", "all", "--quick", "--out", str(tmp_path), "--json", str(tmp_path / "s.json"),
                 "--no-progress"]) == 1
    assert "suite: 1/2 studies ok" in capsys.readouterr().out
    suite = json.loads((tmp_path / "suite.json").read_text())
    assert suite == json.loads((tmp_path / "s.json").read_text()) and suite["quick"] is True
    assert [(r["study"], r["status"]) for r in suite["studies"]] == [("ok", "ok"), ("bad", "failed")]
    assert "ZeroDivisionError" in suite["studies"][1]["error"] and suite["total_seconds"] >= 0
    assert json.loads((tmp_path / "ok" / "results.json").read_text())["summary"]["rate"] == 3.0
    assert not (tmp_path / "ok.json").exists()                      # one result file per study
    assert (tmp_path / "ok" / "results.md").exists() and "| ok | ok |" in (tmp_path / "suite.md").read_text()
    assert main(["bench", "all", "--config", "x.yaml"]) == 2
    assert "one study's configuration" in capsys.readouterr().err


@pytest.mark.parametrize("layout", ["checkout", "installed"])
def test_the_tree_hash_changes_with_the_shipped_weights_but_not_with_results(tmp_path, layout):
    """In a checkout the packages' folders sit side by side (fleetsim/, detector/, ...); an
    installed fleetsim package holds them all (fleetsim/core, fleetsim/detector, ...)."""
    weights_dir = tmp_path / "detector" / "weights"
    weights_dir.mkdir(parents=True)
    (tmp_path / "detector" / "net.py").write_text("x = 1\n")
    core = tmp_path / ("fleetsim/core" if layout == "checkout" else "core")
    core.mkdir(parents=True)
    (core / "scan.py").write_text("BINS = 720\n")
    (weights_dir / "dyn-map-ekf.pt").write_bytes(b"old weights")
    (tmp_path / "benchmarks" / "results").mkdir(parents=True)
    before = sweep_mod.tree_hash(tmp_path)
    (tmp_path / "benchmarks" / "results" / "detection.json").write_text("{}")     # results: not source
    assert sweep_mod.tree_hash(tmp_path) == before
    (weights_dir / "dyn-map-ekf.operating.json").write_text('{"threshold": 0.4}')
    with_op = sweep_mod.tree_hash(tmp_path)
    assert with_op != before
    (weights_dir / "dyn-map-ekf.pt").write_bytes(b"new weights")
    new_weights = sweep_mod.tree_hash(tmp_path)
    assert new_weights not in (before, with_op)
    (core / "scan.py").write_text("BINS = 360\n")                                 # the bottom layer is code too
    assert sweep_mod.tree_hash(tmp_path) not in (before, with_op, new_weights)


def test_the_quick_suite_leaves_out_the_long_studies(tmp_path, monkeypatch):
    import types
    from fleetsim.benchmarks.runner.suite import run_all
    assert "soak" in benchmarks.QUICK_SUITE_SKIPS and "soak" in benchmarks.STUDIES
    ok = types.ModuleType("fleetsim.benchmarks._ok_quick_for_test")
    ok.run = lambda quick=False: {"quick": quick}
    ok.table = lambda r: ""
    long = types.ModuleType("fleetsim.benchmarks._long_for_test")
    long.run = lambda quick=False: {"ran": True}
    long.table = lambda r: ""
    for m in (ok, long):
        monkeypatch.setitem(sys.modules, m.__name__, m)
    monkeypatch.setattr(benchmarks, "STUDIES", {"ok": ok.__name__, "long": long.__name__})
    monkeypatch.setattr(benchmarks, "QUICK_SUITE_SKIPS", {"long": "too long for the quick suite"})
    quick = run_all(True, tmp_path / "q", progress=False)
    assert [r["study"] for r in quick["studies"]] == ["ok"] and quick["skipped"] == {"long": "too long for the quick suite"}
    assert "Left out of the quick suite: long (too long" in (tmp_path / "q" / "suite.md").read_text()
    full = run_all(False, tmp_path / "f", progress=False)
    assert [r["study"] for r in full["studies"]] == ["ok", "long"] and full["skipped"] == {}


SOAK_YAML = """
full:
  world: lab
  fleet: [cob, raw]
  localization: ekf
  steps: 30
  warmup_steps: 2
  samples: 3
  seed: 0
"""


def test_soak_reports_its_keys(tmp_path):
    cfg = tmp_path / "soak.yaml"
    cfg.write_text(SOAK_YAML)
    r = run_named("soak", config=cfg, progress=False).summary
    assert r["steps"] == 30 and [s["step"] for s in r["rss_samples_mib"]] == [0, 10, 20, 30]
    assert r["rss_start_mib"] > 0 and r["rss_end_mib"] > 0
    assert r["rss_growth_mib_per_100k_steps"] == pytest.approx((r["rss_end_mib"] - r["rss_start_mib"]) / 30 * 1e5)
    cfg.write_text(SOAK_YAML.replace("samples: 3", "samples: 1"))
    with pytest.raises(ValueError, match="samples >= 2"):
        run_named("soak", config=cfg, progress=False)


def test_targets_are_comparisons_that_the_yaml_names_and_the_tables_check(tmp_path):
    assert meets(468.0, ">= 300") and not meets(299.9, ">= 300") and meets(10_000, ">= 10,000")
    assert meets(25.5, ">= 15x") and meets(1.32, "<= 2x") and not meets(0.19, "<= 0.07 m")
    assert meets(0.9901, ">= 98.5%") and not meets(0.984, ">= 98.5%") and meets(0, "== 0")
    with pytest.raises(ValueError, match="about 300"):
        meets(1.0, "about 300")
    f = tmp_path / "t.yaml"
    f.write_text("full: {}\ntargets:\n  steps_per_s: 300\n")
    with pytest.raises(ValueError, match="targets must map summary keys to text"):
        load_targets("t", f)
    for path in CONFIG_DIR.glob("*.yaml"):             # every shipped target parses
        for wanted in load_targets(path.stem).values():
            meets(0.0, wanted)
    assert load_targets("env-speed")["steps_per_s"] == ">= 300"
    published = json.loads((RESULTS_DIR / "env-speed" / "results.json").read_text())["summary"]["steps_per_s"]
    assert f"| parallel-env steps/s, 5 robots, warehouse, EKF | {published:,.0f} | — | — | >= 300 |" in \
        (RESULTS_DIR / "env-speed" / "results.md").read_text()     # the page shows the target beside the figure


def test_the_coop_checks_read_their_targets_from_coop_yaml(monkeypatch):
    from fleetsim.benchmarks.studies import coop
    run = {"target_rmse_m": 0.4, "mean_nees": 3.0, "nees_band": [2.0, 4.2], "diverged_runs": 0,
           "wrong_association_fraction": 0.02}
    results = {"corridor": {"none": run, "ci": {**run, "target_rmse_m": 0.25}},
               "corridor-twins": {"none": run, "ci": run}}
    c = coop.checks(results)
    assert c["corridor_ci_rmse_reduction"]["target"] == ">= 0.5" and c["corridor_ci_rmse_reduction"]["met"] is False
    assert c["corridor_ci_no_diverged"]["met"] and c["twins_ci_wrong_below_1pct"]["met"] is False
    looser = {**load_targets("coop"), "corridor_ci_rmse_reduction": ">= 0.3"}
    monkeypatch.setattr(coop, "load_targets", lambda name: looser)
    assert coop.checks(results)["corridor_ci_rmse_reduction"] == {"value": 0.375, "target": ">= 0.3", "met": True}


def test_rescore_takes_a_saved_eval_results_class_means_again_from_its_counts(tmp_path):
    """A result saved under the old rule (class means over the classes with ground truth, the
    stray AGV counted nowhere) re-scored: the figures the evaluator gives the same frames now."""
    from fleetsim.benchmarks.runner import rescore
    from fleetsim.core.messages import RelativeDetection
    from fleetsim.detector.evaluation.metrics import DetectionEvaluator
    ev = DetectionEvaluator(("cob", "raw", "agv"))
    for k in range(3):
        dets = [RelativeDetection(c, xy, np.eye(2) * 0.01, 0.9) for c, xy in (("cob", [1.0, 0.0]), ("raw", [3.0, 0.0]))]
        dets += [RelativeDetection("agv", [0.0, 4.0], np.eye(2) * 0.01, 0.8)] if k == 1 else []
        ev.add(dets, [[1.0, 0.0], [3.0, 0.0]], ["cob", "raw"])
    now = ev.summary()
    old = {"model": "cls-points", "precision": 1.0, "recall": 1.0, "ap_0.3": 1.0, "ap_0.5": 1.0,
           "details": {k: v for k, v in now.items() if k not in ("precision", "recall", "ap_0.3", "ap_0.5",
                                                                 "stray_hypotheses", "gt_class_share", "precision_all")}}
    old["details"]["f1"] = 1.0
    path = tmp_path / "e.json"
    path.write_text(json.dumps(old))
    assert rescore.main([str(path)]) == 0
    new = json.loads(path.read_text())
    assert new["precision"] == pytest.approx(now["precision"]) == pytest.approx(6 / 7)
    assert new["ap_0.5"] == pytest.approx(now["ap_0.5"]) and new["recall"] == 1.0
    assert new["details"]["f1"] == pytest.approx(now["f1"])
    assert new["details"]["stray_hypotheses"] == {"agv": 1} and new["rescored_by"]
    with pytest.raises(ValueError, match="not a robot detector"):
        rescore.rescore({"precision": 0.5, "details": {"tp": 1}})
