"""The episode recipe and the scan-rate contract between weights and worlds."""
import dataclasses
import json
import subprocess
import sys

import pytest

from fleetsim.coop.runner import run_coop
from fleetsim.coop.scenarios import scenario
from fleetsim.data.evaluate import EvalSpec, evaluate
from fleetsim.data.record import RecordSpec, make_world, record
from fleetsim.data.scan_rate import check_scan_rate, trained_preset, trained_scan_hz
from fleetsim.detector import nets, weights
from fleetsim.detector.grids.robot_grid import THESIS
from fleetsim.detector.grids.online import OnlineDetector
from fleetsim.sim.config import preset
from fleetsim.sim.episode import Episode
from fleetsim.sim.odometry import ODOMETRY_PROFILES


def test_the_recipe_applies_its_noise_overrides_to_its_preset():
    ep = Episode("lab", preset="thesis", odometry="extreme", range_noise_std_m=0.04)
    cfg = ep.sim_config()
    assert cfg.scan_hz == preset("thesis").scan_hz and cfg.odometry == ODOMETRY_PROFILES["extreme"]
    assert cfg.scanner.range_noise_std_m == 0.04
    assert cfg.feature_config().range_noise_std_m == 0.04          # the EKF's extractor follows the scanner's noise
    plain = Episode("lab", preset="thesis").sim_config()
    assert plain == preset("thesis")
    assert ep.to_dict()["world"] == "lab" and json.dumps(ep.to_dict())


@pytest.mark.parametrize("kw, match", [
    (dict(preset="fast"), "unknown preset 'fast'; presets: default"),
    (dict(odometry="wild"), "unknown odometry profile 'wild'"),
    (dict(range_noise_std_m=float("nan")), "range_noise_std_m must be a finite number >= 0"),
    (dict(unmapped_objects=-1), "unmapped_objects must be an integer >= 0"),
    (dict(parked_robots=1.5), "parked_robots must be an integer >= 0"),
])
def test_a_bad_recipe_is_refused_with_its_field_named(kw, match):
    with pytest.raises(ValueError, match=match):
        Episode("lab", **kw)


def test_record_eval_and_scenario_build_their_worlds_from_their_episode(tmp_path):
    ep = Episode("lab", preset="thesis-field", odometry="high", unmapped_objects=1)
    world = make_world(RecordSpec(ep, minutes=0.01, seed=3))
    assert world.config == ep.sim_config() and world.n_unmapped == 1
    assert [r.name for r in world.rooms] == [ep.world_spec().rooms[0].name]      # the protocol's first room
    m = record(RecordSpec(ep, minutes=0.01, seed=3), tmp_path / "r", progress=False)
    assert m["spec"]["episode"] == ep.to_dict() and m["scan_hz"] == 10.0
    scn = dataclasses.replace(scenario("corridor"), seconds=0.16)
    run = run_coop(scn, "oracle", "ci", 0, odometry="high", range_noise_std_m=0.03)
    assert run.scan_hz == preset("default").scan_hz and run.trained_scan_hz is None


def _cls_weights(path, sim_preset=None, scan_hz=None):
    meta = {"trained_on": []}
    if sim_preset:
        meta["sim_preset"] = sim_preset
    if scan_hz:
        meta["scan_hz"] = scan_hz
    weights.save(path, nets.build("cls", "fast"), "fast", THESIS, "grt", meta)
    return path


def test_weights_give_their_rate_by_scan_hz_or_by_their_preset(tmp_path):
    assert trained_scan_hz({"sim_preset": "thesis"}) == 10.0
    assert trained_scan_hz({"sim_preset": "thesis", "scan_hz": 12.5}) == 12.5
    assert trained_scan_hz({}) is None and trained_scan_hz(None) is None
    assert trained_preset("cls", str(_cls_weights(tmp_path / "a.pt", "field")), "grt") == "field"
    assert trained_preset("cls", str(_cls_weights(tmp_path / "b.pt")), "grt") == "thesis"
    assert trained_preset("geom", "shipped", "ekf") == "thesis"


def test_a_multi_scan_detector_refuses_another_rate_unless_allowed(tmp_path):
    path = _cls_weights(tmp_path / "cls.pt", "default")          # trained at 12.5 Hz
    det = OnlineDetector.load(path, "cls", "grt")
    assert det.info.multi_scan                                   # the CLS carries a recurrent state
    assert check_scan_rate(det, 12.5) == {"scan_hz": 12.5, "trained_scan_hz": 12.5}
    with pytest.raises(ValueError, match=r"trained at 12.5 Hz \(preset 'default'\).*scans at 10 Hz"):
        check_scan_rate(det, 10.0)
    assert check_scan_rate(det, 10.0, allow_mismatch=True)["trained_scan_hz"] == 12.5
    spec = EvalSpec("cls", str(path), Episode("lab", preset="thesis"), localization="grt", minutes=0.01)
    with pytest.raises(ValueError, match="--allow-rate-mismatch"):
        evaluate(spec, progress=False)
    r = evaluate(dataclasses.replace(spec, allow_rate_mismatch=True), progress=False)
    assert (r["preset"], r["scan_hz"], r["trained_scan_hz"]) == ("thesis", 10.0, 12.5)


def test_single_scan_models_run_at_any_rate():
    assert not OnlineDetector(nets.build("dyn-map", "fast"), THESIS).info.multi_scan
    assert OnlineDetector(nets.build("dyn-lstm", "fast"), THESIS).info.multi_scan
    from fleetsim.detector.points.detector import PointsDetector
    det = PointsDetector.load("shipped", "ekf", occupancy=make_world(RecordSpec(minutes=0.01)).map_grid)
    assert not det.info.multi_scan and check_scan_rate(det, 12.5) == {"scan_hz": 12.5, "trained_scan_hz": 10.0}


def test_eval_runs_at_the_weights_preset_by_default(tmp_path):
    path = _cls_weights(tmp_path / "cls.pt", "default")
    out = tmp_path / "r.json"
    p = subprocess.run([sys.executable, "-m", "fleetsim.cli", "eval", "--model", "cls", "--weights", str(path),
                        "--world", "lab", "--localization", "grt", "--minutes", "0.01", "--json", str(out),
                        "--no-progress"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    r = json.loads(out.read_text())
    assert (r["preset"], r["scan_hz"], r["trained_scan_hz"]) == ("default", 12.5, 12.5)
    p = subprocess.run([sys.executable, "-m", "fleetsim.cli", "eval", "--model", "cls", "--weights", str(path),
                        "--world", "lab", "--localization", "grt", "--minutes", "0.01", "--preset", "thesis",
                        "--no-progress"], capture_output=True, text=True)
    assert p.returncode != 0 and "--allow-rate-mismatch" in p.stderr


def test_a_coop_world_runs_at_its_multi_scan_detectors_rate():
    scn = dataclasses.replace(scenario("corridor"), seconds=0.2)
    assert scn.episode.sim_config().scan_hz == 12.5
    gated = run_coop(scn, "cls", "none", 0)                      # the gated CLS: trained at 10 Hz, recurrent
    assert (gated.scan_hz, gated.trained_scan_hz) == (10.0, 10.0)
    points = run_coop(scn, "learned", "none", 0)                 # CLS-POINTS: one scan at a time
    assert (points.scan_hz, points.trained_scan_hz) == (12.5, 10.0)


def test_training_on_recordings_records_their_rate_and_refuses_mixed_rates(tmp_path):
    from fleetsim.data.scan_rate import recordings_trained_at
    for name, p in (("a", "thesis"), ("b", "default")):
        record(RecordSpec(Episode("lab", preset=p), minutes=0.01), tmp_path / name, progress=False)
    assert recordings_trained_at([tmp_path / "a"]) == {"sim_preset": "thesis", "scan_hz": 10.0}
    with pytest.raises(ValueError, match="different scan rates"):
        recordings_trained_at([tmp_path / "a", tmp_path / "b"])
