"""The fleetsim command: run, worlds, generate, bench; a usage error exits 2 in one line, a bug
keeps its traceback."""
import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from fleetsim.cli import main
from fleetsim.core.errors import UsageError

ROOT = Path(__file__).resolve().parent.parent


def test_worlds_list(capsys):
    assert main(["worlds", "list"]) == 0
    names = capsys.readouterr().out.split()
    assert {"machine_room", "warehouse", "lab", "training_hall"} <= set(names)


def test_worlds_show_and_export(tmp_path):
    png = tmp_path / "wh.png"
    assert main(["worlds", "show", "warehouse", "--out", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert main(["worlds", "export-map", "lab", "--out", str(tmp_path / "lab.yaml")]) == 0
    assert (tmp_path / "lab.pgm").read_bytes().startswith(b"P5")


def test_unknown_world_lists_the_available_ones(capsys):
    assert main(["worlds", "show", "atlantis"]) == 2
    err = capsys.readouterr().err
    assert "atlantis" in err and "warehouse" in err


def test_generate(tmp_path, capsys):
    out = tmp_path / "office.yaml"
    assert main(["generate", "--theme", "office", "--seed", "3", "--out", str(out)]) == 0
    assert out.exists() and out.with_suffix(".png").exists()
    capsys.readouterr()
    # A floor too small for the fleet asked for: the user's input, one line and exit 2.
    assert main(["generate", "--theme", "lab", "--size", "6x5", "--robots", "6", "--out", str(tmp_path / "x.yaml")]) == 2
    err = capsys.readouterr().err
    assert "found no valid world in 16 attempts" in err and "Traceback" not in err


def test_run_writes_pose_log_manifest_and_picture(tmp_path):
    out = tmp_path / "run"
    assert main(["run", "--world", "lab", "--fleet", "cob,raw", "--obstacles", "person", "--seconds", "2",
                 "--out", str(out), "--no-progress"]) == 0
    rows = list(csv.DictReader(open(out / "poses.csv")))
    assert {r["robot"] for r in rows} == {"cob_0", "raw_1"}
    assert len(rows) == 2 * (25 + 1)
    assert all(np.isfinite(float(r["x"])) for r in rows)
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["world"] == "lab" and manifest["seed"] == 0 and manifest["robots"] == ["cob_0", "raw_1"]
    assert (out / "final.png").stat().st_size > 1000


def test_bench_list_and_quick_sim_speed(tmp_path, capsys):
    assert main(["bench", "--list"]) == 0
    assert "sim-speed" in capsys.readouterr().out.split()
    out = tmp_path / "s.json"
    assert main(["bench", "sim-speed", "--quick", "--json", str(out)]) == 0
    result = json.loads(out.read_text())
    for key in ("scans_per_s", "pymunk_scans_per_s", "warehouse_scans_per_s", "steps_per_s"):
        assert result[key] > 0
    assert result["machine"]["cores"] >= 1


def test_bad_arguments(capsys):
    assert main(["run", "--world", "lab", "--fleet", "cob,wall-e", "--seconds", "1", "--no-progress"]) == 2
    assert "wall-e" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["generate", "--theme", "office", "--size", "big"])


def test_pose_log_reads_back(tmp_path):
    from fleetsim.localization.log import read_csv
    out = tmp_path / "run"
    assert main(["run", "--world", "lab", "--fleet", "cob", "--obstacles", "", "--seconds", "1",
                 "--out", str(out), "--no-progress", "--no-gif"]) == 0
    logs = read_csv(out / "poses.csv")
    a = logs["cob_0"].arrays()
    assert a["truth"].shape == (13, 3) and np.all(np.linalg.eigvalsh(a["covariance"]) > 0)
    assert np.all(np.isfinite(logs["cob_0"].nees()))
    (tmp_path / "bad.csv").write_text("t,robot\n0,cob_0\n")
    with pytest.raises(ValueError, match="not a fleetsim pose log"):
        read_csv(tmp_path / "bad.csv")


def _fleetsim(*argv: str, prelude: str = "") -> subprocess.CompletedProcess:
    """``python -m fleetsim.cli ARGV`` in a fresh interpreter, after ``prelude`` (Python code)."""
    code = f"import runpy, sys\n{prelude}\nsys.argv = ['fleetsim', *{list(argv)!r}]\nrunpy.run_module('fleetsim.cli', run_name='__main__')"
    return subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("bug", [KeyError("boom"), ValueError("boom")])
def test_a_bug_inside_a_command_is_not_a_usage_error(monkeypatch, capsys, bug):
    """A KeyError or ValueError raised by the command's own work propagates; it is not reported
    as a wrong argument."""
    from fleetsim import worlds

    def broken():
        raise bug
    monkeypatch.setattr(worlds, "available", broken)
    with pytest.raises(type(bug), match="boom") as err:
        main(["worlds", "list"])
    assert not isinstance(err.value, UsageError)
    assert "error:" not in capsys.readouterr().err


def test_a_bug_exits_1_with_its_traceback():
    p = _fleetsim("worlds", "list", prelude="import fleetsim.worlds as w\n"
                  "def broken(): raise KeyError('boom')\nw.available = broken")
    assert p.returncode == 1
    assert "Traceback" in p.stderr and "KeyError: 'boom'" in p.stderr


def test_a_usage_error_exits_2_in_one_line():
    p = _fleetsim("worlds", "show", "atlantis")
    assert p.returncode == 2
    assert p.stderr.count("\n") == 1 and "Traceback" not in p.stderr
    assert p.stderr.startswith("fleetsim worlds: error: unknown world 'atlantis'")
