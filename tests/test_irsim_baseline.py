"""The IR-SIM baseline of env-speed: the study without IR-SIM, and the scene it builds."""
import sys

import numpy as np
import pytest

from fleetsim.benchmarks.studies import env_speed, irsim_baseline
from fleetsim.benchmarks.runner.config import load_config
from fleetsim.sim import castpool


def _fake(steps_per_s, one_thread=None, filterpy=None):
    shares = dict.fromkeys(env_speed.STAGES, 0.2)
    out = {"steps_per_s": steps_per_s, "breakdown": shares}
    return out if one_thread is None else {**out, "one_thread_steps_per_s": one_thread,
                                           "filterpy_steps_per_s": filterpy, "steps_per_s_loaded": 0.5 * steps_per_s,
                                           "load_processes": 2, "load_reference_ratio": 0.6}


def test_require_irsim_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "irsim", None)
    with pytest.raises(ImportError, match=r"\.\[baselines\]"):
        irsim_baseline.require_irsim()


def test_env_speed_summary_without_irsim(monkeypatch):
    monkeypatch.setitem(sys.modules, "irsim", None)
    cfg = load_config(env_speed.EnvSpeedConfig, "env-speed", quick=True)
    cells = env_speed._sweeps(cfg)[0].cells
    assert [c.get("baseline") for c in cells] == [None, None, "irsim", "pymunk"]
    irsim = env_speed.cell(dict(cells[2]))          # returns at once: nothing to build without IR-SIM
    summary = env_speed._summarize(cfg, [[_fake(150.0, 120.0, 125.0), _fake(250.0), irsim, {"rate": 300.0}]],
                                   quick=True)
    assert {"study", "quick", "machine", "steps_per_s", "grt_steps_per_s", "ekf_share", "breakdown",
            "setup"} <= set(summary)
    assert summary["steps_per_s"] == 150.0 and summary["grt_steps_per_s"] == 250.0
    assert summary["one_thread_steps_per_s"] == 120.0 and summary["threads_speedup"] == 1.25
    assert summary["filterpy_steps_per_s"] == 125.0 and summary["compiled_ekf_speedup"] == 1.2
    assert summary["steps_per_s_loaded"] == 75.0 and summary["load_processes"] == 2
    assert summary["loaded_ratio"] == 0.5 and cells[0]["loaded"]
    assert summary["setup"]["scan_threads"] == castpool.scan_threads()
    assert summary["irsim_steps_per_s"] is None and summary["speedup_vs_irsim"] is None
    assert "not measured" in summary["irsim_note"] and "[baselines]" in summary["irsim_note"]
    text = env_speed.table(summary)
    assert "IR-SIM, same scene" in text and "44-76" in text and "[baselines]" in text
    assert "sweeps on one thread" in text and "1.25 x" in text
    assert "in filterpy" in text and "1.20 x" in text
    assert "beside 2 busy processes" in text and "0.50 x" in text and "0.60 x" in text
    assert summary["vm_pymunk_scans_per_s"] == 300.0 and "VM speed probe" in text and "~680" in text
    assert env_speed.cell(dict(cells[3]))["rate"] > 0          # the probe itself: 10 scans


def test_env_speed_summary_with_irsim_result():
    cfg = load_config(env_speed.EnvSpeedConfig, "env-speed", quick=True)
    scene = {"robots": ["agv"], "sweeps": 2, "beams_per_sweep": 541, "fov_deg": 270.0, "range_m": [0.05, 30.0],
             "obstacles": {"polygons": 774, "segments": 3096}, "collision_mode": "contact",
             "scan_agreement_at_start": {"median_abs_m": 0.01}, "differences": ["no EKF"]}
    irsim = {"steps_per_s": 2.0, "scene": scene, "irsim_version": "2.12.0"}
    summary = env_speed._summarize(cfg, [[_fake(150.0, 120.0, 125.0), _fake(250.0), irsim, {"rate": 300.0}]],
                                   quick=True)
    assert summary["speedup_vs_irsim"] == pytest.approx(75.0) and summary["irsim_note"] is None
    assert "| 75 x |" in env_speed.table(summary)


def test_irsim_scene_from_the_warehouse_matches_ours_and_steps():
    pytest.importorskip("irsim")
    fleet = ["agv"]
    poses, ours = irsim_baseline.our_start("warehouse", fleet, seed=0)
    config = irsim_baseline.scene_config("warehouse", fleet, poses)
    scene = irsim_baseline.describe(config, fleet)
    assert scene["sweeps"] == 2 and scene["beams_per_sweep"] == 541 and scene["obstacles"]["segments"] == 3096
    env = irsim_baseline.make_env(config, seed=0)
    agree = irsim_baseline.scan_agreement(ours, irsim_baseline.scans(env))
    assert agree["median_abs_m"] < 0.03 and agree["beams_over_10cm"] == 0     # both add 1 cm noise
    start = env.robot_list[0].state[:2, 0].copy()
    for _ in range(3):
        env.step([np.array([[0.5], [0.0], [0.2]])])
    assert np.linalg.norm(env.robot_list[0].state[:2, 0] - start) > 0.01
    assert [len(r) for r in irsim_baseline.scans(env)] == [541, 541]
