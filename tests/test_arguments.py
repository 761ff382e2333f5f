"""Wrong arguments are refused at once: exit status 2, a message naming the input, before
the simulator (numba, pymunk) or torch load; --help is as quick; the model names the
command line offers come from :mod:`fleetsim.detector.model_kinds`."""
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
HEAVY = ("torch", "numba", "pymunk", "matplotlib")
# Runs the command in a fresh interpreter, then reports which heavy modules it had loaded.
PROBE = ("import sys\nfrom fleetsim.cli import main\ntry:\n    rc = main(sys.argv[1:])\nexcept SystemExit as e:\n"
         "    rc = e.code\nprint('loaded:', *[m for m in %r if m in sys.modules], file=sys.stderr)\nsys.exit(rc)" % (HEAVY,))

WRONG = [
    (["bench", "no-such-study"], "unknown study 'no-such-study'"),
    (["bench", "all", "--config", "x.yaml"], "--config names one study"),
    (["run", "--world", "no_such_world"], "unknown world 'no_such_world'"),
    (["run", "--room", "attic"], "has no room 'attic'"),
    (["run", "--fleet", "cob,wall-e"], "unknown robot type 'wall-e'"),
    (["run", "--preset", "fastest"], "unknown SimConfig preset 'fastest'"),
    (["run", "--seconds", "0"], "--seconds must be > 0"),
    (["record", "--variant", "WH", "--obstacles", "person", "--out", "{tmp}/rec"], "drop --obstacles"),
    (["record", "--out", "tests"], "tests: output directory is not empty"),
    (["eval", "--model", "cls", "--weights", "missing.pt"], "weights file missing.pt does not exist"),
    (["eval", "--model", "cls", "--world", "atlantis"], "unknown world 'atlantis'"),
    (["eval", "--model", "cls", "--seeds", "1,x"], "seeds must look like"),
    (["eval", "--model", "cls-nope"], "invalid choice: 'cls-nope'"),
    (["eval", "--model", "dyn-lstm", "--free-space"], "not dyn-lstm"),
    (["eval", "--model", "dyn-lstm", "--preprocess", "dyn-map"], "--preprocess applies to the classifiers"),
    (["eval", "--model", "cls", "--preprocess", "cls"], "'cls' cannot gate a classifier"),
    (["eval", "--model", "geom", "--weights", "detector/weights/cls-ekf.pt"], "geom has no weights file"),
    (["eval", "--model", "cls", "--cover-bias"], "give --calibrate FILE too"),
    (["train", "--model", "cls", "--out", "{tmp}/t", "--data", "{tmp}/no-recording"], "no such recording"),
    (["train", "--model", "dyn-lstm", "--out", "{tmp}/t", "--phase1-epochs", "2"], "--phase1-epochs applies"),
    (["train", "--model", "cls", "--out", "{tmp}/t", "--resume"], "last.pt: no such file"),
    (["train", "--model", "cls-points", "--out", "{tmp}/t", "--epochs", "3"], "--epochs: not used by cls-points"),
    (["train", "--model", "cls-points", "--out", "{tmp}/t", "--preset", "thesis"], "cls-points has the fast preset only"),
    (["train", "--model", "cls", "--out", "{tmp}/t", "--rooms", "3"], "--rooms: a cls-points setting"),
    (["train", "--model", "cls", "--out", "{tmp}/t", "--map-pose-noise", "0.1,0.01"],
     "--map-pose-noise: a cls-points setting"),
    (["train", "--model", "cls-points", "--out", "{tmp}/t", "--map-pose-noise", "0.1"], "two finite numbers >= 0"),
    (["train", "--model", "cls-points", "--out", "{tmp}/t", "--map-pose-noise", "0.1,-0.01"], "two finite numbers >= 0"),
    (["train", "--model", "cls-points", "--out", "{tmp}/t", "--rooms", "0"], "--rooms must be > 0"),
    (["eval", "--model", "cls-points", "--free-space"], "not cls-points"),
    (["eval", "--model", "geom", "--beyond-grid"], "--beyond-grid: geom"),
    (["eval", "--model", "cls-points", "--preset", "fastest"], "unknown SimConfig preset 'fastest'"),
    (["bench", "coop", "--preset", "fastest"], "unknown preset 'fastest'; presets: default"),
    (["detect", "--bag", "tests", "--scan-topics", "/scan", "--out", "{tmp}/h.json", "--model", "cls", "--map",
      "m.yaml"], "--map: cls reads no map"),
    (["detect", "--bag", "tests", "--scan-topics", "/scan", "--out", "{tmp}/h.json", "--model", "geom", "--weights",
      "detector/weights/cls-points-ekf.pt"], "geom is the classical detector and reads no weights"),
    (["detect", "--bag", "tests", "--scan-topics", "/scan", "--out", "{tmp}/h.json", "--map", "m.yaml",
      "--map-topic", "/map"], "not allowed with argument"),
    (["coop", "--scenario", "atlantis"], "unknown scenario 'atlantis'"),
    (["coop", "--detector", "oracle", "--weights", "w.pt"], "the oracle detector has no weights"),
    (["coop", "--detector", "geom", "--fp-rate", "0.1"], "--fp-rate sets the oracle's"),
    (["coop", "--odometry", "huge"], "unknown odometry profile 'huge'"),
    (["detect", "--bag", "{tmp}/no.bag", "--scan-topics", "/scan", "--out", "{tmp}/h.json"], "no such bag"),
    (["export-bag", "{tmp}/no-run", "--out", "{tmp}/b"], "no such run directory"),
    (["generate", "--theme", "moon"], "theme must be one of"),
]


def _fleetsim(argv: list[str]) -> tuple[int, str, float]:
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", PROBE, *argv], cwd=ROOT, capture_output=True, text=True, timeout=60)
    return p.returncode, p.stdout + p.stderr, time.perf_counter() - t0


@pytest.mark.parametrize("argv, message", WRONG, ids=[" ".join(a[:3]) for a, _ in WRONG])
def test_a_wrong_argument_is_refused_before_the_heavy_imports(argv, message, tmp_path):
    rc, out, seconds = _fleetsim([a.replace("{tmp}", str(tmp_path)) for a in argv])
    assert rc == 2, out
    assert message in out
    assert "loaded:\n" in out, f"imported {out.rsplit('loaded:', 1)[1].strip()} before refusing"
    assert seconds < 5, f"{seconds:.1f} s to refuse {argv}"


@pytest.mark.parametrize("command", ["", "run", "record", "worlds", "generate", "bench", "train", "eval", "coop",
                                     "export-bag", "detect"])
def test_help_is_quick_and_light(command):
    rc, out, seconds = _fleetsim([command, "--help"] if command else ["--help"])
    assert rc == 0 and "usage: fleetsim" in out
    assert "loaded:\n" in out and seconds < 5


def test_the_model_choices_come_from_the_model_kinds():
    from fleetsim.detector import model_kinds, nets
    from fleetsim.cli import build_parser
    for name, spec in nets.SPECS.items():        # every network the package builds has its line
        assert model_kinds.MODELS[name].robots == (spec.task == "cls"), name
    sub = build_parser()._subparsers._group_actions[0].choices
    model = {cmd: next(a.choices for a in sub[cmd]._actions if a.dest == "model") for cmd in ("eval", "train", "detect")}
    assert list(model["eval"]) == list(model_kinds.MODELS)
    assert set(model["train"]) == set(model_kinds.names(network=True))
    assert set(model["detect"]) == set(model_kinds.names(robots=True))


def test_generate_help_names_every_theme(capsys):
    from fleetsim.cli import build_parser
    from fleetsim.worlds.generator import THEMES
    with pytest.raises(SystemExit):
        build_parser().parse_args(["generate", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert all(t in text for t in THEMES)
