"""What ``fleetsim coop`` shows a user: per-robot scores, the with/without table, coop.png,
the run's animation, and the learned detector's calibration on the run's own detections."""
import dataclasses
import json
from collections import Counter

import numpy as np
import pytest

from fleetsim.coop.metrics import summarize
from fleetsim.coop.report import coop_png, panel_robots, robot_table
from fleetsim.coop.runner import CoopRun, make_world, run_coop
from fleetsim.coop.scenarios import scenario


def _run(fusion: str, err_m: float, std_m: float, seed: int = 0, **kw) -> CoopRun:
    """Two robots over 4 s at 2 Hz; ``raw_1`` (the target) off by ``err_m`` in x, reporting ``std_m``."""
    T = 8
    truth = np.zeros((2, T, 3))
    est = truth.copy()
    est[1, :, 0] = err_m
    cov = np.tile(np.diag([0.01 ** 2, 0.01 ** 2, 1e-4]), (2, T, 1, 1))
    cov[1, :, 0, 0] = cov[1, :, 1, 1] = std_m ** 2
    return CoopRun("x", "learned", fusion, seed, ["cob_0", "raw_1"], ("raw_1",), np.arange(1, T + 1) * 0.5, truth,
                   est, cov, np.zeros((2, T), int), in_view_steps={"cob_0": 0, "raw_1": 4}, **kw)


def test_each_robot_gets_its_fused_and_wrong_detections_and_its_own_sigma():
    runs = [_run("ci", 0.1, 0.2, accepted=5, wrong=1, accepted_into=Counter(raw_1=5), wrong_into=Counter(raw_1=1)),
            _run("ci", 0.1, 0.4, seed=1, accepted=3, accepted_into=Counter(raw_1=2, cob_0=1))]
    s = summarize(runs)
    raw, cob = s["robots"]["raw_1"], s["robots"]["cob_0"]
    assert (raw["accepted"], raw["wrong_associations"], cob["accepted"], cob["wrong_associations"]) == (7, 1, 1, 0)
    # sqrt(trace P_xy), root-mean-squared over the seeds: sqrt((2 * 0.2^2 + 2 * 0.4^2) / 2)
    assert raw["sigma_over_time_m"] == pytest.approx([np.sqrt(0.04 + 0.16)] * 4)
    assert len(raw["sigma_over_time_m"]) == len(s["rmse_over_time_t_s"]) == len(raw["rmse_over_time_m"])


def test_the_table_names_its_columns_and_says_what_cooperation_changed(tmp_path):
    results = {"none": summarize([_run("none", 0.4, 0.3)]),
               "ci": summarize([_run("ci", 0.1, 0.1, accepted=4, accepted_into=Counter(raw_1=4))])}
    lines = robot_table(results, {"cob_0": "ekf", "raw_1": "dead-reckoning"})
    assert lines[0].startswith("Each robot's pose error")
    assert "position RMSE (m)" in lines[1] and "heading RMSE (deg)" in lines[1]
    assert "| raw_1 * | dead-reckoning | ci | 0.100 |" in "\n".join(lines)
    assert "| cob_0 | ekf | none |" in "\n".join(lines)
    assert lines[-1].startswith("target robots: position RMSE 0.400 m none, 0.100 m ci (-75%)")
    assert panel_robots(results["ci"]) == ["raw_1"]
    png = coop_png(results, tmp_path / "coop.png")
    from PIL import Image
    w, h = Image.open(png).size
    assert w > 600 and h > 250


def test_every_robot_has_its_own_colour_in_pictures():
    from fleetsim.render.pictures import fleet_frame, robot_colors
    world = make_world(scenario("warehouse-mixed"), seed=0)
    colors = robot_colors(world)
    assert len(set(colors.values())) == len(world.robots) == 5
    frame = fleet_frame(world)
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.shape[1] > 700    # room for the legend


def test_calibrating_on_the_runs_own_detections_and_running_with_it(tmp_path, monkeypatch, capsys):
    pytest.importorskip("torch")
    from fleetsim.cli import main
    short = dataclasses.replace(scenario("warehouse-mixed"), seconds=2.0)
    run = run_coop(short, "learned", "none", seed=0, collect_pairs=True)
    assert run.pairs, "the Care-O-bots see the Rob@Works from the start"
    for h, xy in run.pairs:
        assert h.observer in short.observers and np.hypot(*(h.xy - xy)) < 1.0
    import fleetsim.coop.scenarios
    monkeypatch.setattr(fleetsim.coop.scenarios, "scenario", lambda name, robots=None: short)
    cal = tmp_path / "cal.json"
    assert main(["coop", "--scenario", "warehouse-mixed", "--detector", "learned", "--fusion", "none",
                 "--no-progress", "--calibrate", str(cal)]) == 0
    assert "mean NEES on them" in capsys.readouterr().out
    from fleetsim.detector.calibration import Calibration
    fitted = Calibration.load(cal)
    assert set(fitted.per_class) <= {"cob", "raw", "agv"} and fitted.per_class
    out = tmp_path / "run"
    assert main(["coop", "--scenario", "warehouse-mixed", "--detector", "learned", "--fusion", "none,ci",
                 "--no-progress", "--calibration", str(cal), "--out", str(out)]) == 0
    text = capsys.readouterr().out
    assert "| raw_3 * | dead-reckoning |" in text and "target robots: position RMSE" in text
    for name in ("coop.json", "coop.png", "coop_none.gif", "coop_ci.gif"):
        assert (out / name).is_file(), name
    setup = json.loads((out / "coop.json").read_text())["comparison"]["ci"]["setup"]
    assert setup["calibration"] == str(cal) and setup["localization"]["raw_3"] == "dead-reckoning"


@pytest.mark.parametrize("argv, message", [
    (["--detector", "geom", "--calibrate", "x.json"], "only the learned detector"),
    (["--detector", "learned", "--calibration", "missing.json"], "missing.json: no such file"),
    (["--detector", "learned", "--calibration", __file__, "--calibrate", "x.json"], "takes no --calibration"),
])
def test_calibration_flags_are_checked_before_anything_runs(argv, message, capsys):
    from fleetsim.cli import main
    assert main(["coop", "--scenario", "corridor", *argv]) == 2
    assert message in capsys.readouterr().err


def test_the_oracle_sees_by_the_metrics_visibility_rule_at_the_grid_edge():
    """x = -5.6 m lies just outside the 224-pixel grid (row 224): the metrics do not count
    such a robot, so neither may the oracle (|x| <= 5.6 m would)."""
    from types import SimpleNamespace

    from fleetsim.coop.oracle import seen_robots, visible_robots
    me = SimpleNamespace(name="cob_0", id=1, pose=np.zeros(3))
    behind = SimpleNamespace(name="raw_1", id=2, pose=np.array([-5.6, 0.0, 0.0]))
    ahead = SimpleNamespace(name="raw_2", id=3, pose=np.array([5.6, 0.0, 0.0]))
    hits = np.array([2] * 6 + [3] * 6 + [3] * 0)
    robots = [me, behind, ahead]
    world = SimpleNamespace(robots=robots, robot=lambda n: next(r for r in robots if r.name == n),
                            observations={"cob_0": SimpleNamespace(fused_truth=SimpleNamespace(object=hits))})
    assert [n for n, _ in visible_robots(world, "cob_0")] == ["raw_2"]
    assert [n for n, _ in seen_robots(world, "cob_0")] == ["raw_1", "raw_2"]   # no grid: one beam is enough
    assert visible_robots(world, "cob_0", min_beams=7) == []
