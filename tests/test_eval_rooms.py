"""fleetsim eval: which rooms the episodes run in (--room NAME|all) and the pre-processing
stage the result names."""
import json
import subprocess
import sys
import time

import pytest

from fleetsim import worlds
from fleetsim.core.provenance import portable_path
from fleetsim.detector import nets, weights
from fleetsim.detector.grids.robot_grid import THESIS
from fleetsim.detector.grids.online import gate_path
from fleetsim.data.evaluate import EvalSpec, evaluate
from fleetsim.sim.episode import Episode
from fleetsim.sim.world import PlacementError

# Two rooms that host the fleet and, between them in file order, a closet that cannot.
TWO_ROOMS = """\
fleetsim_world: 1
name: two_rooms
walls:
  - {points: [[0, 0], [14, 0], [14, 8], [0, 8]], closed: true, thickness: 0.2}
  - {points: [[6, 0], [6, 3]], thickness: 0.2}
  - {points: [[6, 4.5], [6, 8]], thickness: 0.2}
  - {points: [[12, 0], [12, 1.2], [14, 1.2]], thickness: 0.2}
obstacles:
  - {type: box, center: [3, 4], size: [1.0, 1.0]}
  - {type: box, center: [10, 5], size: [1.0, 2.0]}
rooms:
  - {name: west, theme: lab, region: [[0.3, 0.3], [5.7, 0.3], [5.7, 7.7], [0.3, 7.7]]}
  - {name: closet, theme: storage, region: [[12.2, 0.2], [13.8, 0.2], [13.8, 1.0], [12.2, 1.0]]}
  - {name: east, theme: lab, region: [[6.3, 1.5], [13.7, 1.5], [13.7, 7.7], [6.3, 7.7]]}
"""


@pytest.fixture
def two_rooms(tmp_path):
    path = tmp_path / "two_rooms.yaml"
    path.write_text(TWO_ROOMS)
    return str(path)


def test_room_choice_rules(two_rooms):
    spec = worlds.load(two_rooms)
    assert spec.select_rooms() == ("west",)
    assert spec.select_rooms("all") == ("west", "closet", "east")
    assert spec.select_rooms("east") == ("east",)
    with pytest.raises(ValueError, match="no room 'attic'; rooms: west, closet, east"):
        spec.select_rooms("attic")


def test_all_rooms_runs_each_seed_in_each_room_and_lists_the_skipped(two_rooms):
    spec = EvalSpec("geom", episode=Episode(two_rooms, "all", "thesis"), localization="grt", seeds=(3100,), minutes=0.02)
    r = evaluate(spec, progress=False)
    assert (r["room"], r["rooms"], r["frames"]) == ("all", ["west", "east"], 24)
    [skip] = r["rooms_skipped"]
    assert skip["room"] == "closet" and skip["seeds"] == [3100] and "closet" in skip["reason"]
    with pytest.raises(PlacementError, match="closet"):          # chosen alone, it is an error
        evaluate(EvalSpec("geom", episode=Episode(two_rooms, "closet", "thesis"), localization="grt", minutes=0.02),
                 progress=False)


def test_an_unknown_room_is_a_fast_cli_error_listing_the_rooms(two_rooms):
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "fleetsim.cli", "eval", "--model", "geom", "--world", two_rooms,
                        "--room", "attic"], capture_output=True, text=True)
    assert time.perf_counter() - t0 < 5.0
    assert p.returncode == 2 and "no room 'attic'; rooms: west, closet, east (or 'all')" in p.stderr


def test_the_result_names_the_gate_a_classifier_ran_behind(tmp_path, two_rooms):
    cls_path = tmp_path / "cls-pre.pt"
    weights.save(cls_path, nets.build("cls", "fast"), "fast", THESIS, "grt", {"trained_on": [], "preprocess": "dyn-map"})
    weights.save(gate_path(cls_path), nets.build("dyn-map", "fast"), "fast", THESIS, "grt", {"trained_on": []})
    gate_path(cls_path).with_name("cls-pre.gate.operating.json").write_text(json.dumps({"threshold": 0.3}))
    spec = EvalSpec("cls", str(cls_path), Episode(two_rooms, preset="thesis"), localization="grt", minutes=0.01)
    r = evaluate(spec, progress=False)
    assert r["preprocess"] == {"model": "dyn-map", "weights": portable_path(gate_path(cls_path)), "threshold": 0.3}
    assert (r["room"], r["rooms"], r["rooms_skipped"]) == ("west", ["west"], [])    # default: the first room
    weights.save(cls_path, nets.build("cls", "fast"), "fast", THESIS, "grt", {"trained_on": []})
    assert evaluate(spec, progress=False)["preprocess"] is None
