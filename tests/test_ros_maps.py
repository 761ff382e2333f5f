"""ROS maps: map_server import (trinary, scale and raw modes, origin and yaw), round trips and bad files."""
import math

import numpy as np
import pytest
import yaml
from PIL import Image

from fleetsim import worlds
from fleetsim.cli import main
from fleetsim.sim.world import World
from fleetsim.core.occupancy import FREE, OCCUPIED
from fleetsim.worlds.raster import rasterize, save_ros_map
from fleetsim.worlds.ros_map import import_ros_map, load_ros_map, map_world
from fleetsim.worlds.spec import MapError

def _cells(grid, value):
    rr, cc = np.nonzero(grid.data == value)
    return set(map(tuple, np.floor(grid.cell_centers(rr, cc) / grid.resolution).astype(int).tolist()))


def test_map_round_trip_gives_back_the_same_cells(tmp_path):
    grid = rasterize(worlds.load("lab"))
    save_ros_map(grid, tmp_path / "lab.yaml")
    assert main(["worlds", "import-ros-map", str(tmp_path / "lab.yaml"), "--out", str(tmp_path / "w.yaml")]) == 0
    world = worlds.load(tmp_path / "w.yaml")              # through the saved (rounded) YAML
    assert world.rooms and all(o.kind == "wall" for o in world.obstacles)
    again = rasterize(world, grid.resolution)
    assert _cells(again, OCCUPIED) == _cells(grid, OCCUPIED)
    assert _cells(again, FREE) == _cells(grid, FREE)
    World(world, ["cob"], seed=0).step()                  # the imported world simulates


def _write_map(tmp_path, pixels, mode="trinary", negate=0, free=0.196, occ=0.65, origin=(1.0, 2.0, 0.0), **extra):
    img = np.asarray(pixels, np.uint8)
    name = "m.png" if img.ndim == 3 else "m.pgm"
    Image.fromarray(img).save(tmp_path / name)
    meta = {"image": name, "mode": mode, "resolution": 0.1, "origin": list(origin), "negate": negate,
            "occupied_thresh": occ, "free_thresh": free, **extra}
    (tmp_path / "m.yaml").write_text(yaml.safe_dump(meta))
    return tmp_path / "m.yaml"


def test_map_modes_follow_map_server(tmp_path):
    top_row = [0, 254, 205, 128, 37, 255]       # image row 0 is the map's top row
    px = [top_row, [254] * 6]
    grid = load_ros_map(_write_map(tmp_path, px)).grid
    assert grid.data[1].tolist() == [100, 0, -1, -1, 100, 0] and grid.data[0].tolist() == [0] * 6
    # The free_thresh quirk: unknown (205) is p = 50/255 = 0.196 < 0.25, so it loads as free.
    assert load_ros_map(_write_map(tmp_path, px, free=0.25)).grid.data[1, 2] == 0
    # scale: in between, int(99 * (p - free) / (occ - free)); 128 -> p = 127/255.
    p = 127 / 255
    assert load_ros_map(_write_map(tmp_path, px, mode="scale")).grid.data[1, 3] == int(99 * (p - 0.196) / (0.65 - 0.196))
    raw = load_ros_map(_write_map(tmp_path, [[0, 37, 100, 255]], mode="raw")).grid
    assert raw.data[0].tolist() == [0, 37, 100, -1]
    assert load_ros_map(_write_map(tmp_path, [[0, 254]], negate=1)).grid.data[0].tolist() == [0, 100]
    # Scale mode reads alpha: a fully transparent mid-gray pixel is unknown, an opaque one is not.
    rgba = np.array([[[128, 128, 128, 0], [128, 128, 128, 255]]])
    assert load_ros_map(_write_map(tmp_path, rgba, mode="scale")).grid.data[0].tolist()[0] == -1
    assert load_ros_map(_write_map(tmp_path, rgba, mode="scale")).grid.data[0].tolist()[1] > 0


def test_map_origin_and_yaw_place_the_geometry(tmp_path):
    px = np.full((30, 40), 254, np.uint8)
    px[-1 - 5, 10] = 0                                     # one occupied cell: row 5, column 10
    yaw = 0.5
    w = import_ros_map(_write_map(tmp_path, px, origin=(1.0, 2.0, yaw)))
    (box,) = w.obstacles
    local = np.array([10.5, 5.5]) * 0.1
    expect = np.array([1.0, 2.0]) + [math.cos(yaw) * local[0] - math.sin(yaw) * local[1],
                                     math.sin(yaw) * local[0] + math.cos(yaw) * local[1]]
    np.testing.assert_allclose(box.center, expect, atol=1e-12)
    assert box.yaw == yaw and box.size[0] < 0.1
    assert len(w.rooms) == 1 and w.rooms[0].contains([1.0 + 1.5 * math.cos(yaw) - 1.5 * math.sin(yaw),
                                                       2.0 + 1.5 * math.sin(yaw) + 1.5 * math.cos(yaw)])[0]


@pytest.mark.parametrize("change, needle", [
    (dict(drop="resolution"), "missing key(s) ['resolution']"),
    (dict(extra={"colour": 1}), "unknown key(s) ['colour']"),
    (dict(mode="fancy"), "mode 'fancy'"),
    (dict(free=0.7), "free_thresh < occupied_thresh"),
    (dict(origin=(0, 0)), "'origin' must be [x, y, yaw]"),
    (dict(image="nope.pgm"), "does not exist"),
])
def test_bad_map_files_name_the_file_and_problem(tmp_path, change, needle):
    path = _write_map(tmp_path, [[254, 0]], free=change.get("free", 0.196), origin=change.get("origin", (0, 0, 0)),
                      mode=change.get("mode", "trinary"), **change.get("extra", {}))
    meta = yaml.safe_load(path.read_text())
    meta.pop(change.get("drop", "_"), None)
    if "image" in change:
        meta["image"] = change["image"]
    path.write_text(yaml.safe_dump(meta))
    with pytest.raises(MapError) as err:
        load_ros_map(path)
    assert str(path) in str(err.value) and needle in str(err.value)


def test_raw_values_out_of_range_and_maps_without_rooms(tmp_path):
    with pytest.raises(MapError, match="neither 0..100 nor 255"):
        load_ros_map(_write_map(tmp_path, [[150, 0]], mode="raw"))
    with pytest.raises(MapError, match="no free region"):
        map_world(load_ros_map(_write_map(tmp_path, [[254, 0, 205]])), "tiny")
