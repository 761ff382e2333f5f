"""Shipped files name no path of the machine that made them: commands and paths are recorded
relative to the working directory (fleetsim.core.provenance), and every shipped weights file and
result file is checked for absolute paths."""
import json
import re
from pathlib import Path

import pytest

from fleetsim.core.provenance import checkout_root, command_line, portable_path

ROOT = Path(__file__).resolve().parent.parent
ABSOLUTE = re.compile(r"(?:^|[\s=\"'])/(?:[\w.-]+/)+[\w.-]*")   # /dir/.../name inside a string


def test_portable_path_is_relative_inside_the_working_directory_and_elided_outside(tmp_path):
    inside = tmp_path / "runs" / "train" / "model.pt"
    assert portable_path(inside, cwd=tmp_path) == "runs/train/model.pt"
    assert portable_path("/elsewhere/cache/abc/model.pt", cwd=tmp_path) == ".../abc/model.pt"
    assert portable_path("detector/weights/x.pt", cwd=tmp_path) == "detector/weights/x.pt"
    assert portable_path(None) is None


def test_command_line_makes_its_path_arguments_portable(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    argv = ["train", "--out", str(tmp_path / "runs" / "a"), f"--data={tmp_path / 'd'}", "--lr", "1e-3",
            "--export", "/far/away/w.pt"]
    assert command_line(argv) == "fleetsim train --out runs/a --data=d --lr 1e-3 --export .../away/w.pt"


def _strings(obj):
    if isinstance(obj, dict):
        for v in obj.values():
            yield from _strings(v)
    elif isinstance(obj, (list, tuple)):
        for v in obj:
            yield from _strings(v)
    elif isinstance(obj, str):
        yield obj


def test_the_check_sees_an_absolute_path():
    assert ABSOLUTE.search("fleetsim train --out /home/me/runs/x")
    assert ABSOLUTE.search("/tmp/model.pt")
    assert not ABSOLUTE.search("fleetsim train --out .../runs/x --map-pose-noise 0.08,0.02")
    assert not ABSOLUTE.search("3 / 4 robots, km/h")


@pytest.mark.parametrize("path", sorted((ROOT / "benchmarks" / "results").rglob("*.json")) +
                         sorted((ROOT / "detector" / "weights").glob("*.json")), ids=lambda p: p.name)
def test_no_result_or_weights_json_names_an_absolute_path(path):
    bad = [s for s in _strings(json.loads(path.read_text())) if ABSOLUTE.search(s)]
    assert not bad, bad[:3]


def test_no_shipped_weights_metadata_names_an_absolute_path():
    torch = pytest.importorskip("torch")
    bad = {}
    for path in sorted((ROOT / "detector" / "weights").glob("*.pt")):
        meta = torch.load(path, map_location="cpu", weights_only=False).get("metadata", {})
        found = [s for s in _strings(meta) if ABSOLUTE.search(s)]
        if found:
            bad[path.name] = found[:2]
    assert not bad, bad


def test_a_checkout_is_told_from_an_installed_package(tmp_path, monkeypatch):
    """The repository counts as a checkout; a site-packages folder holding the installed
    ``fleetsim`` (core, benchmarks inside it) does not, and there the benchmark results need a
    folder of their own and training records no foreign git commit."""
    assert checkout_root() == Path(__file__).resolve().parents[1]
    site = tmp_path / "site-packages"
    for sub in ("fleetsim/core", "fleetsim/benchmarks/studies"):
        (site / sub).mkdir(parents=True)
    assert checkout_root(site) is None and checkout_root(site / "fleetsim") is None
    from fleetsim.benchmarks.runner import suite
    from fleetsim.core.errors import UsageError
    from fleetsim.data import training
    monkeypatch.setattr(suite, "checkout_root", lambda: None)
    with pytest.raises(UsageError, match=r"installed, not run from its repository.*--out DIR"):
        suite.default_out("sim-speed")
    monkeypatch.setattr(training, "checkout_root", lambda: None)
    from fleetsim import __version__
    assert training.code_version() == __version__
