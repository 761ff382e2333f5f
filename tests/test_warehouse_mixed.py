"""The warehouse-mixed scenario (map-localized Care-O-bots, dead-reckoning Rob@Works, field
errors) and the localization study's --preset."""
import dataclasses
import json
import time

import numpy as np
import pytest

from fleetsim.cli import main
from fleetsim.coop.metrics import summarize
from fleetsim.coop.runner import make_world, run_coop
from fleetsim.coop.scenarios import scenario
from fleetsim.localization.dead_reckoning import DeadReckoningFilter
from fleetsim.localization.ekf import PoseEKF


def test_the_scenario_is_a_fixed_mixed_fleet_under_field_errors():
    scn = scenario("warehouse-mixed")
    assert scn.fleet == ("cob", "cob", "cob", "raw", "raw") and scn.episode.preset == "field"
    assert scn.target == ("raw_3", "raw_4") and scn.observers == ("cob_0", "cob_1", "cob_2")
    w = make_world(scn, seed=0)
    assert w.config.field is not None
    kinds = {n: type(f) for n, f in w.localizer.filters.items()}
    assert kinds == {"cob_0": PoseEKF, "cob_1": PoseEKF, "cob_2": PoseEKF,
                     "raw_3": DeadReckoningFilter, "raw_4": DeadReckoningFilter}
    for name in w.robot_names:                    # everyone starts in a work zone
        assert any(z.contains(w.robot(name).pose[:2])[0] for z in scn.episode.world.rooms)
    with pytest.raises(ValueError, match="fixed fleet"):
        scenario("warehouse-mixed", robots=4)
    for fixed in ("corridor", "corridor-twins"):
        with pytest.raises(ValueError, match=f"scenario '{fixed}' has a fixed fleet"):
            scenario(fixed, robots=2)


def test_the_cli_refuses_robots_for_it_fast(capsys):
    t0 = time.perf_counter()
    assert main(["coop", "--scenario", "warehouse-mixed", "--robots", "5", "--seeds", "0"]) == 2
    assert "--robots does not apply" in capsys.readouterr().err
    assert time.perf_counter() - t0 < 5


def test_only_the_map_localized_robots_detect_and_the_targets_are_the_dead_reckoning_ones():
    scn = dataclasses.replace(scenario("warehouse-mixed"), seconds=6.0)
    runs = {rule: run_coop(scn, "oracle", rule, seed=0) for rule in ("none", "ci")}
    s = summarize([runs["ci"]])
    assert s["target"] == ["raw_3", "raw_4"]
    per = s["robots"]
    assert s["target_rmse_m"] == pytest.approx(np.mean([per["raw_3"]["rmse_m"], per["raw_4"]["rmse_m"]]))
    assert s["in_view_fraction"] == pytest.approx(np.mean([per[n]["in_view_fraction"] for n in ("raw_3", "raw_4")]))
    assert s["accepted"] > 0
    # fused into the dead-reckoning robots, so their estimates differ with and without
    i = runs["ci"].robots.index("raw_3")
    assert not np.array_equal(runs["ci"].estimate[i], runs["none"].estimate[i])
    np.testing.assert_array_equal(runs["ci"].truth, runs["none"].truth)


@pytest.mark.parametrize("detector", ["geom", "learned"])
def test_it_runs_with_the_scan_detectors(detector):
    pytest.importorskip("torch")
    run = run_coop(dataclasses.replace(scenario("warehouse-mixed"), seconds=0.24), detector, "ci", seed=0)
    assert len(run.t) == 3 and run.detector == detector


def test_bench_preset_is_checked(capsys):
    assert main(["bench", "sim-speed", "--quick", "--preset", "field"]) == 2
    assert "no preset key" in capsys.readouterr().err
    assert main(["bench", "localization", "--quick", "--preset", "fieldd"]) == 2
    assert "unknown preset 'fieldd'" in capsys.readouterr().err


def test_the_localization_study_under_field_pools_the_map_localized_robots(tmp_path):
    from fleetsim.benchmarks.studies import localization as study
    from fleetsim.benchmarks.runner.config import load_config
    from fleetsim.benchmarks.runner.suite import with_preset
    cfg = with_preset(load_config(study.LocalizationConfig, "localization", quick=True), "localization", "field")
    cfg = dataclasses.replace(cfg, field_runs=1, field_seconds=2.0, timing_seconds=0.4)
    sweeps = study._sweeps(cfg)
    runs = [c for c in sweeps[0].cells if c["kind"] == "machine_room"]
    assert runs[0]["world"] == "warehouse" and runs[0]["preset"] == "field"
    results = [[study.cell(c) for c in runs] + [{"room_rmse_m": 0.0, "corridor_rmse_m": 0.0,
                                                 "corridor_peak_std_m": 0.0, "room_final_std_m": 0.0, "track": {}}],
               [study.cell(sweeps[1].cells[0])]]
    r = study._summarize(cfg, results, quick=True)
    assert len(results[0][0]["nees_by_robot"]) == 3
    assert r["setup"]["judged_robot"] == ["cob_0", "cob_1", "cob_2"]
    assert r["dead_reckoning_rmse_m"] > 0 and r["lost_robots"] == 0
    assert r["heading_rmse_deg"] == pytest.approx(np.degrees(r["heading_rmse_rad"]))
    json.dumps(r)


def test_a_missing_scenario_calibration_is_refused_by_name(tmp_path, monkeypatch):
    """The scenario's shipped calibration file gone: a named error that says how to run and
    fit it again, not a traceback; a given --calibration or another detector needs none."""
    from fleetsim.coop.runner import calibration_for
    from fleetsim.detector import weights
    scn = scenario("warehouse-mixed")
    assert calibration_for(scn, "learned").is_file()
    monkeypatch.setattr(weights, "SHIPPED_DIR", tmp_path)
    with pytest.raises(ValueError, match=f"warehouse-mixed.*{scn.calibration}.*missing.*--calibration"):
        calibration_for(scn, "learned")
    assert calibration_for(scn, "learned", calibration=tmp_path / "c.json") == tmp_path / "c.json"
    assert calibration_for(scn, "geom") is None
