"""Map files, the room generator, the shipped worlds and the ROS map export (worlds/)."""
from __future__ import annotations

import copy
import functools
import hashlib
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy import ndimage

from fleetsim.worlds import DATA_DIR, MapError, available, load, load_world_file, world_from_dict
from fleetsim.worlds.checks import check_connected
from fleetsim.worlds.generator import THEMES, generate
from fleetsim.core.occupancy import FREE, OCCUPIED, UNKNOWN
from fleetsim.worlds.raster import rasterize, save_ros_map
from fleetsim.worlds.shipped import WORLDS, build_all

SHIPPED = ("machine_room", "warehouse", "lab", "training_hall", "fulfilment_hall")

# A small valid world; each error case below breaks one thing in a copy of it.
BASE = {
    "fleetsim_world": 1,
    "name": "tiny",
    "walls": [{"points": [[0, 0], [6, 0], [6, 5], [0, 5]], "closed": True, "thickness": 0.2}],
    "obstacles": [{"type": "box", "center": [2.0, 2.0], "size": [1.0, 1.0], "kind": "machine"},
                  {"type": "circle", "center": [4.0, 3.5], "radius": 0.2}],
    "rooms": [{"name": "main", "theme": "machine_room",
               "region": [[0.4, 0.4], [5.6, 0.4], [5.6, 4.6], [0.4, 4.6]]}],
    "spawns": [{"pose": [4.5, 1.2, 0.0], "room": "main"}],
}


def _set(path, value):
    def apply(d):
        *keys, last = path
        for k in keys:
            d = d[k]
        d[last] = value
    return apply


BOW_TIE = [[1, 1], [3, 3], [3, 1], [1, 2]]  # edges 0 and 2 cross; non-zero area
ERRORS = {  # case: (change to BASE, entry named in the message, words in the message)
    "unknown top-level key": (_set(["obstacle"], []), "top level", "unknown key"),
    "unknown obstacle key": (_set(["obstacles", 0, "colour"], "red"), "obstacles[0]", "unknown key"),
    "unknown obstacle type": (_set(["obstacles", 1, "type"], "blob"), "obstacles[1]", "unknown type"),
    "self-intersecting polygon": (_set(["obstacles", 1], {"type": "polygon", "points": BOW_TIE}),
                                  "obstacles[1]", "self-intersecting"),
    "spawn inside geometry": (_set(["spawns", 0, "pose"], [2.1, 2.0, 0.0]), "spawns[0]", "inside geometry"),
    "spawn in a missing room": (_set(["spawns", 0, "room"], "attic"), "spawns[0]", "no room 'attic'"),
    "no room at all": (_set(["rooms"], []), "rooms", "at least one room"),
    "bad number": (_set(["obstacles", 0, "size"], [1.0, "wide"]), "obstacles[0]", "finite number"),
    "non-finite number": (_set(["obstacles", 1, "radius"], float("nan")), "obstacles[1]", "finite number"),
    "negative radius": (_set(["obstacles", 1, "radius"], -0.2), "obstacles[1]", "> 0"),
    "unknown kind": (_set(["obstacles", 0, "kind"], "dragon"), "obstacles[0]", "unknown kind"),
    "unknown theme": (_set(["rooms", 0, "theme"], "castle"), "rooms[0]", "unknown theme"),
    "unknown wall ends": (_set(["walls", 0, "ends"], "round"), "walls[0]", "'ends' must be one of extended, drawn"),
    "unknown file wall ends": (_set(["wall_ends"], "plan"), "top level", "'wall_ends' must be one of"),
}


def _write(tmp_path: Path, doc, name: str = "world.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


# ---------------------------------------------------------------------------------------
# Map files
# ---------------------------------------------------------------------------------------
def test_base_world_is_valid(tmp_path):
    world = load_world_file(_write(tmp_path, BASE))
    assert world.name == "tiny" and len(world.obstacles) == 2 and world.segment_count() == 4 * 4 + 4


@pytest.mark.parametrize("case", list(ERRORS))
def test_map_errors_name_file_and_entry(tmp_path, case):
    change, entry, words = ERRORS[case]
    doc = copy.deepcopy(BASE)
    change(doc)
    path = _write(tmp_path, doc)
    with pytest.raises(MapError) as err:
        load_world_file(path)
    msg = str(err.value)
    assert str(path) in msg and entry in msg and words in msg, msg


def test_missing_file_and_bad_yaml(tmp_path):
    with pytest.raises(MapError, match="no such world file") as err:
        load_world_file(tmp_path / "nowhere.yaml")
    assert str(tmp_path / "nowhere.yaml") in str(err.value)
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(MapError, match="not valid YAML"):
        load_world_file(bad)
    with pytest.raises(MapError, match="unknown world"):
        load("no_such_world")


def _polygons_digest(spec) -> str:
    return hashlib.sha256(b"".join(np.ascontiguousarray(p, np.float64).tobytes()
                                   for p, _, _ in spec.polygons())).hexdigest()[:16]


def test_files_without_the_wall_ends_key_load_bit_identically():
    # Digests of every polygon as loaded before walls had an ``ends`` option.
    before = {"lab": "9d0d8079d2c8f4b4", "machine_room": "d634413ea3dd01b3", "training_hall": "edfd40f1b7cdfe23",
              "warehouse": "67743720f51ca50a", "gen_office_3": "0a3abc1290214056"}
    specs = {name: load(name) for name in SHIPPED} | {"gen_office_3": generate(3, "office", (20.0, 15.0), 2)}
    assert {name: _polygons_digest(s) for name, s in specs.items() if name in before} == before
    assert not any("ends" in w for s in specs.values() for w in s.to_dict()["walls"])


def _door_world(**keys):
    """A 0.9 m door drawn between two 0.2 m walls (centre line y = 3)."""
    doc = copy.deepcopy(BASE)
    doc["walls"] += [{"points": [[0, 3], [2.55, 3]], **keys.get("left", {})},
                     {"points": [[3.45, 3], [4.5, 3], [4.5, 5]], **keys.get("right", {})}]
    doc.update(keys.get("top", {}))
    return world_from_dict(doc)


def _door_clear_width(spec) -> float:
    left, right = spec.walls[1].outlines(), spec.walls[2].outlines()
    return float(right[0][:, 0].min() - left[0][:, 0].max())


def test_plan_style_walls_end_where_drawn():
    assert _door_clear_width(_door_world()) == pytest.approx(0.7)           # the default: extended ends
    drawn = {"ends": "drawn"}
    for spec in (_door_world(left=drawn, right=drawn), _door_world(top={"wall_ends": "drawn"})):
        assert _door_clear_width(spec) == pytest.approx(0.9)
        corner = spec.walls[2].outlines()                  # the inner corner still closes
        assert corner[0][:, 0].max() == pytest.approx(4.6) and corner[1][:, 1].min() == pytest.approx(2.9)
        assert corner[1][:, 1].max() == pytest.approx(5.0)                  # the free end stops at y = 5
    # A wall's own key wins over the file's; a closed wall has no free ends.
    mixed = _door_world(left={"ends": "extended"}, top={"wall_ends": "drawn"})
    assert _door_clear_width(mixed) == pytest.approx(0.8)
    assert _polygons_digest(_door_world(top={"wall_ends": "drawn"})) != _polygons_digest(_door_world())
    outer = [p for p, _, _ in _door_world(top={"wall_ends": "drawn"}).polygons()][:4]
    assert all(np.array_equal(a, b) for a, b in zip(outer, [p for p, _, _ in _door_world().polygons()][:4]))
    assert world_from_dict(_door_world(left=drawn).to_dict()) == _door_world(left=drawn)   # round trip


@pytest.mark.parametrize("theme", THEMES)
def test_yaml_round_trip(tmp_path, theme):
    world = _gen(3, theme)
    loaded = load_world_file(world.save(tmp_path / "w.yaml"))
    assert loaded == world
    assert world_from_dict(loaded.to_dict()) == world


# ---------------------------------------------------------------------------------------
# Generator
# ---------------------------------------------------------------------------------------
@functools.lru_cache(maxsize=None)
def _gen(seed, theme, size=(20.0, 15.0), n_robots=4):
    return generate(seed, theme, size, n_robots)


def _components(world, inflate_m=0.35, res=0.1):
    """Independent of fleetsim.worlds.generator: passable = free and farther than ``inflate_m``
    from every occupied cell (Euclidean distance transform). Returns (labels, room mask)."""
    grid = rasterize(world, res)
    dist_m = ndimage.distance_transform_edt(grid.data != OCCUPIED) * res
    labels, _ = ndimage.label((grid.data == FREE) & (dist_m > inflate_m + 1e-9))
    centres = grid.cell_centers(*np.indices(grid.shape)).reshape(-1, 2)
    rooms = {r.name: r.contains(centres).reshape(grid.shape) for r in world.rooms}
    return grid, labels, rooms


def _assert_connected(world):
    grid, labels, rooms = _components(world)
    seen = set()
    for name, mask in rooms.items():
        here = set(np.unique(labels[mask])) - {0}
        assert here, f"{world.name}: room {name} has no passable cell"
        seen |= here
    assert len(seen) == 1, f"{world.name}: rooms' free space splits into {len(seen)} components"
    rc = grid.world_to_cell([s.pose[:2] for s in world.spawns]) if world.spawns else np.zeros((0, 2), int)
    assert all(labels[r, c] in seen for r, c in rc), f"{world.name}: a spawn is cut off"


@pytest.mark.parametrize("theme", THEMES)
def test_generator_is_deterministic(theme):
    a = _gen(0, theme)
    assert a == generate(0, theme) and a.name == f"gen_{theme}_0" and a.description
    assert _gen(1, theme) != a


@pytest.mark.parametrize("theme", THEMES)
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_generated_worlds_are_connected_and_roomy(theme, seed):
    world = _gen(seed, theme)
    _assert_connected(world)
    assert check_connected(world) is None
    assert len(world.spawns) == 3 * 4
    assert np.all(world.clearance([s.pose[:2] for s in world.spawns]) >= 0.6)
    assert all(world.room(s.room).contains(s.pose[:2])[0] for s in world.spawns)
    x0, y0, x1, y1 = world.bounds()
    assert x0 >= -0.2 and y0 >= -0.2 and x1 <= 20.2 and y1 <= 15.2
    assert world.walls[0].closed and world.walls[0].name == "outer"


@pytest.mark.parametrize("theme, size, n", [("machine_room", (6.0, 5.0), 1), ("office", (8.0, 6.0), 2),
                                            ("corridor", (12.0, 5.0), 1), ("warehouse", (31.0, 22.0), 6)])
def test_generator_other_sizes(theme, size, n):
    world = _gen(5, theme, size, n)
    _assert_connected(world)
    assert len(world.spawns) == 3 * n


def test_connectivity_check_sees_a_split():
    doc = copy.deepcopy(BASE)
    doc["walls"].append({"points": [[3.0, 0.0], [3.0, 5.0]], "thickness": 0.2})
    doc["rooms"] = [{"name": n, "theme": "lab", "region": [[x0, 0.4], [x1, 0.4], [x1, 4.6], [x0, 4.6]]}
                    for n, x0, x1 in (("west", 0.4, 2.6), ("east", 3.4, 5.6))]
    doc["spawns"] = []
    world = world_from_dict(doc)
    assert "cut off" in check_connected(world)
    _, labels, rooms = _components(world)
    assert set(np.unique(labels[rooms["west"]])) - {0} != set(np.unique(labels[rooms["east"]])) - {0}


def _wall_gaps(world, name):
    """Clear gaps (m) between consecutive pieces of the straight walls called ``name``."""
    lines = {}
    for w in world.walls:
        if w.name != name:
            continue
        (ax, ay), (bx, by) = w.points
        axis = 1 if ax == bx else 0
        key = (axis, ax if axis else ay)
        lo, hi = sorted((w.points[0][axis], w.points[1][axis]))
        lines.setdefault(key, []).append((lo - w.thickness / 2, hi + w.thickness / 2))
    return [b[0] - a[1] for pieces in lines.values()
            for a, b in zip(sorted(pieces), sorted(pieces)[1:]) if b[0] > a[1]]


def test_office_has_rooms_and_wide_doors():
    world = _gen(0, "office")
    assert len(world.rooms) >= 3 and {r.theme for r in world.rooms} == {"office"}
    gaps = _wall_gaps(world, "hallway")
    assert len(gaps) == len(world.rooms) - 1 and min(gaps) >= 1.2 - 1e-6


def test_corridor_is_plain_and_ends_in_a_rich_room():
    world = _gen(0, "corridor")
    corridor, end = world.room("corridor"), world.room("end_room")
    assert (corridor.theme, end.theme) == ("corridor", "machine_room")
    width = np.ptp(corridor.polygon()[:, 1]) + 2 * 0.3
    assert 2.2 <= width <= 2.8
    mid = corridor.polygon().mean(axis=0)
    assert world.clearance([mid])[0] > 1.0  # nothing over the middle
    assert not any(corridor.contains(pts).any() for pts, _, _ in world.polygons())
    assert not any(corridor.contains(c)[0] for c, _, _, _ in world.circles())
    assert len(world.obstacles) >= 5


def test_warehouse_racks_are_posts():
    world = _gen(0, "warehouse")
    posts = [o for o in world.obstacles if o.kind == "rack"]
    assert len(posts) >= 50 and all(0.08 <= min(p.size) <= max(p.size) <= 0.1 for p in posts)
    assert any(o.kind == "pallet" for o in world.obstacles)


@pytest.mark.parametrize("kwargs, name", [
    ({"theme": "castle"}, "theme"), ({"size": (-20.0, 15.0)}, "size"), ({"size": (3.0, 3.0)}, "size"),
    ({"size": (20.0,)}, "size"), ({"n_robots": -1}, "n_robots"), ({"n_robots": 500}, "n_robots"),
    ({"seed": -1}, "seed"), ({"seed": 1.5}, "seed"),
])
def test_generator_rejects_bad_arguments(kwargs, name):
    args = {"seed": 0, "theme": "machine_room", **kwargs}
    with pytest.raises(ValueError, match=name):
        generate(**args)


# ---------------------------------------------------------------------------------------
# Shipped worlds
# ---------------------------------------------------------------------------------------
@functools.lru_cache(maxsize=None)
def _shipped(name):
    return load(name)


def test_shipped_worlds_are_available():
    assert set(SHIPPED) <= set(available()) and set(WORLDS) == set(SHIPPED)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_world_loads_and_is_usable(name):
    world = _shipped(name)
    assert world.name == name and (DATA_DIR / f"{name}.yaml").stat().st_size < 400_000
    assert len(world.spawns) >= 6 and all(s.room for s in world.spawns)
    assert np.all(world.clearance([s.pose[:2] for s in world.spawns]) >= 0.7)
    _assert_connected(world)


@pytest.mark.parametrize("name, lo, hi", [("machine_room", 100, 200), ("warehouse", 2500, 3500),
                                          ("lab", 50, 400), ("training_hall", 500, 3000),
                                          ("fulfilment_hall", 4000, 8000)])
def test_shipped_segment_counts(name, lo, hi):
    assert lo <= _shipped(name).segment_count() <= hi


def test_shipped_world_contents():
    mr = _shipped("machine_room")
    assert len(mr.circles()) >= 4 and {"machine", "column", "box"} <= {o.kind for o in mr.obstacles}
    assert any(len(o.points) > 4 for o in mr.obstacles if hasattr(o, "points"))  # polygon machines
    x0, y0, x1, y1 = _shipped("warehouse").bounds()
    assert (x1 - x0, y1 - y0) == pytest.approx((40.2, 30.2))
    hall = _shipped("training_hall")
    assert {r.theme for r in hall.rooms} == {"machine_room", "warehouse", "lab", "office", "storage"}
    assert len(hall.rooms) == 5 and {s.room for s in hall.spawns} == {r.name for r in hall.rooms}
    gaps = _wall_gaps(hall, "interior")
    assert len(gaps) == 6 and min(gaps) >= 1.4


def test_fulfilment_hall_is_a_site_sized_hall():
    hall = _shipped("fulfilment_hall")
    x0, y0, x1, y1 = hall.bounds()
    assert (x1 - x0, y1 - y0) == pytest.approx((100.2, 60.2))
    assert {"rack", "pallet", "column", "machine", "conveyor"} <= {o.kind for o in hall.obstacles}
    assert sum(o.name == "charger" for o in hall.obstacles) >= 10


def test_shipped_files_are_up_to_date(tmp_path):
    paths = build_all(tmp_path)
    for name in SHIPPED:
        assert load_world_file(paths[name]) == _shipped(name), \
            f"worlds/data/{name}.yaml is stale: run `python -m fleetsim.worlds.shipped`"


# ---------------------------------------------------------------------------------------
# ROS map export
# ---------------------------------------------------------------------------------------
def _read_pgm(path: Path) -> np.ndarray:
    raw = path.read_bytes()
    fields, pos = [], 0
    while len(fields) < 4:  # magic, width, height, maxval; '#' starts a comment line
        while raw[pos:pos + 1].isspace():
            pos += 1
        if raw[pos:pos + 1] == b"#":
            pos = raw.index(b"\n", pos) + 1
            continue
        end = pos
        while not raw[end:end + 1].isspace():
            end += 1
        fields.append(raw[pos:end].decode())
        pos = end
    assert fields[0] == "P5" and fields[3] == "255"
    w, h = int(fields[1]), int(fields[2])
    return np.frombuffer(raw[pos + 1:], np.uint8).reshape(h, w)


def test_ros_map_export_round_trip(tmp_path):
    grid = rasterize(_shipped("lab"), 0.05)
    yaml_path, pgm_path = save_ros_map(grid, tmp_path / "lab.yaml")
    pix = _read_pgm(pgm_path)
    assert set(np.unique(pix)) == {0, 205, 254}
    meta = yaml.safe_load(yaml_path.read_text())
    assert meta["image"] == pgm_path.name and meta["resolution"] == grid.resolution
    assert meta["free_thresh"] < 0.196 and meta["occupied_thresh"] > 0.5 and meta["negate"] == 0
    assert len(meta["origin"]) == 3 and meta["origin"][:2] == pytest.approx(grid.origin)
    back = np.select([pix == 254, pix == 0], [FREE, OCCUPIED], UNKNOWN)[::-1]
    np.testing.assert_array_equal(back, grid.data)


def test_export_map_creates_missing_directories(tmp_path):
    from fleetsim.cli import main
    out = tmp_path / "new" / "dir" / "lab.yaml"
    assert main(["worlds", "export-map", "lab", "--out", str(out)]) == 0
    assert out.exists() and out.with_suffix(".pgm").exists()
