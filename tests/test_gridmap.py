"""fleetsim.detector.grids.representations: pixel convention, the thesis' grid representations, fast vs reference."""

import numpy as np
import pytest
from scipy import ndimage

from fleetsim import worlds
from fleetsim.detector.grids.representations import (FREE, OCCUPIED, THESIS, UNKNOWN, GridConfig, accumulated_grid, binary_grid,
                              border_lines, pixel_centers, points_to_pixels, raytraced_grid,
                              raytraced_grid_reference, relative_poses, scan_points, stacked_scans,
                              static_map_crop)
from fleetsim.core.occupancy import OccupancyGrid
from fleetsim.core.scan import HitKind, Mount, Scan
from fleetsim.worlds.raster import rasterize

FUSED = -np.pi + np.arange(720) * (2 * np.pi / 720)          # a fused scan's bearings
S300 = np.deg2rad(-135 + 0.5 * np.arange(541))                # one S300 (270°)


@pytest.fixture(scope="module")
def fleet_run():
    """Ten steps of the thesis' machine room: per step the fused scans of both robots,
    their true and EKF poses."""
    from fleetsim import World
    w = World("machine_room", ("cob", "raw"), seed=0)
    steps = []
    for _ in range(12):
        obs = w.step()
        steps.append({n: (obs[n].fused, w.robot(n).pose.copy(), obs[n].estimate.pose.copy()) for n in obs})
    return steps


def pixel_of(x, y, cfg=THESIS):
    return tuple(points_to_pixels([[x, y]], cfg)[0])


# ------------------------------------------------------------ pixel convention ----
def test_forward_is_up_and_left_is_left():
    assert pixel_of(1.02, 0.01) == (91, 111)      # 1 m ahead: above the centre, left column
    assert pixel_of(1.02, -0.01) == (91, 112)     # a hair to the right: the column right of it
    assert pixel_of(-1.02, 0.0)[0] > 112          # behind: below the centre
    assert pixel_of(0.01, 1.52) == (111, 81)      # 1.5 m left: left of the centre
    assert pixel_of(5.59, 5.59) == (0, 0) and pixel_of(-5.59, -5.59) == (223, 223)


def test_pixel_centres_invert_points_to_pixels():
    c = pixel_centers()
    assert c.shape == (224, 224, 2) and not c.flags.writeable
    rc = points_to_pixels(c.reshape(-1, 2)).reshape(224, 224, 2)
    rows, cols = np.meshgrid(np.arange(224), np.arange(224), indexing="ij")
    assert (rc[..., 0] == rows).all() and (rc[..., 1] == cols).all()
    assert np.allclose(c[0, 0], [5.575, 5.575]) and np.allclose(c[111, 112], [0.025, -0.025])
    assert THESIS.half_extent_m == pytest.approx(5.6)


@pytest.mark.parametrize("kw", [dict(size_px=223), dict(size_px=0), dict(resolution_m=0.0), dict(k=0),
                                dict(current_weight=-1.0), dict(resolution_m=float("nan"))])
def test_grid_config_rejects_nonsense(kw):
    with pytest.raises(ValueError):
        GridConfig(**kw)


# ------------------------------------------------------------------ points, binary --
def test_binary_grid_of_a_hand_made_scan():
    # beams through the pixel centres 2.025 m ahead, left, behind, right (+ a hair), and one
    # 9 m away (out of view)
    targets = np.array([[2.025, 0.025], [0.025, 2.025], [-2.025, -0.025], [-0.025, -2.025], [9.0, 0.0]])
    ranges, angles = np.hypot(*targets.T), np.arctan2(targets[:, 1], targets[:, 0])
    order = np.argsort(angles)
    g = binary_grid(scan_points((ranges[order], angles[order])))
    assert g.dtype == np.uint8 and g.shape == (224, 224)
    assert sorted(zip(*np.nonzero(g))) == [(71, 111), (111, 71), (112, 152), (152, 112)]


def test_binary_grid_drops_points_out_of_view_and_rejects_nan():
    assert binary_grid(np.array([[6.0, 0.0], [0.0, -5.61], [100.0, 3.0]])).sum() == 0
    assert binary_grid(np.zeros((0, 2))).sum() == 0
    with pytest.raises(ValueError, match="not finite"):
        binary_grid(np.array([[1.0, 0.0], [np.nan, 0.0]]))
    with pytest.raises(ValueError, match="shape"):
        binary_grid(np.ones((3, 3)))


def test_scan_points_rep117_and_mounts():
    ranges = np.array([1.0, -np.inf, np.inf, np.nan, 2.0], np.float32)
    angles = np.array([0.0, 0.5, 1.0, 1.5, np.pi / 2])
    xy = scan_points((ranges, angles), range_min=0.1)
    assert np.allclose(xy, [[1, 0], [0.1 * np.cos(0.5), 0.1 * np.sin(0.5)], [0, 2]])
    scan = Scan("cob_0/laser_left", 0.0, 0.0, np.pi / 2, np.array([1.0, -np.inf], np.float32), 0.05, 30.0)
    on_robot = scan_points(scan, Mount(-0.2, 0.3, np.pi / 2))   # scanner looking left
    assert np.allclose(on_robot, [[-0.2, 1.3], [-0.2 - 0.05, 0.3]], atol=1e-12)   # beam 1: 90° more


@pytest.mark.parametrize("ranges, angles, message", [
    ([1.0, 2.0], [0.0], "2 ranges but 1 angles"),
    ([1.0, -0.5, 2.0], [0.0, 0.1, 0.2], "at beam 1"),
    ([1.0, 2.0], [0.0, np.nan], "angle 1"),
    ([[1.0]], [[0.0]], "1-D")])
def test_scan_points_rejects_bad_arrays(ranges, angles, message):
    with pytest.raises(ValueError, match=message):
        scan_points((np.array(ranges), np.array(angles)))


def test_scan_points_rejects_other_types():
    with pytest.raises(TypeError):
        scan_points(np.ones(5))


# -------------------------------------------------------------------- ray tracing --
def test_border_lines_are_bresenham_lines_covering_the_grid():
    cfg = GridConfig(size_px=24)
    lines = border_lines(cfg)
    assert len(lines) == 4 * 24 - 4
    seen = np.zeros((24, 24), int)
    for rows, cols, direction in lines:
        assert rows[-1] in (0, 23) or cols[-1] in (0, 23)               # ends at its border pixel
        assert abs(rows[0] - 11.5) == 0.5 and abs(cols[0] - 11.5) == 0.5  # starts at a central pixel
        steps = np.abs(np.diff(np.stack([rows, cols], 1), axis=0))
        assert (steps.max(axis=1) == 1).all()                             # 8-connected, one step a pixel
        x, y = pixel_centers(cfg)[rows, cols].T
        # every pixel centre within half a pixel of the exact line (perpendicular, minor axis)
        off = np.abs(-np.sin(direction) * x + np.cos(direction) * y) / cfg.resolution_m
        assert off.max() <= 0.5 + 1e-9
        seen[rows, cols] += 1
    assert (seen > 0).all()


def _hand_made_scans():
    rng = np.random.default_rng(7)
    room = np.full(720, 3.0)                                           # a round room, r = 3 m
    room[100:140] = 1.2                                               # an object in it
    room[300:310] = np.nan                                            # invalid beams
    room[400:460] = np.inf                                            # an open door: no return
    room[500] = -np.inf                                               # something on the sensor
    rand = rng.uniform(0.3, 9.0, 720)
    rand[rng.random(720) < 0.1] = np.inf
    rand[rng.random(720) < 0.05] = np.nan
    s300 = rng.uniform(0.5, 7.0, 541)                                # one scanner, 270° only
    return [(room, FUSED, 30.0, 0.0), (rand, FUSED, 30.0, 0.0), (rand, FUSED, 4.0, 0.0),
            (s300, S300, 30.0, 0.05), (np.full(720, np.inf), FUSED, 30.0, 0.0)]


@pytest.mark.parametrize("case", range(5))
def test_raytraced_fast_equals_reference_on_hand_made_scans(case):
    ranges, angles, range_max, range_min = _hand_made_scans()[case]
    fast = raytraced_grid(ranges, angles, THESIS, range_max, range_min)
    ref = raytraced_grid_reference(ranges, angles, THESIS, range_max, range_min)
    assert fast.dtype == np.uint8 and fast.shape == (224, 224)
    assert (fast == ref).all(), f"{(fast != ref).sum()} pixels differ"


def test_raytraced_fast_equals_reference_on_simulated_scans(fleet_run):
    for step in fleet_run[::3]:
        for scan, _, _ in step.values():
            fast = raytraced_grid(scan.ranges, scan.angles, THESIS, scan.range_max, scan.range_min)
            ref = raytraced_grid_reference(scan.ranges, scan.angles, THESIS, scan.range_max, scan.range_min)
            assert (fast == ref).all(), f"{(fast != ref).sum()} pixels differ"
            assert ((fast == OCCUPIED) == (binary_grid(scan_points(scan)) == 1)).all()
            assert (fast == FREE).sum() > 5000 and (fast == UNKNOWN).sum() > 1000


def test_raytraced_semantics():
    ranges = np.full(720, 3.0)
    ranges[300:340] = np.nan                  # bearings ~ -30.. -10 deg: invalid
    ranges[540:580] = np.inf                  # bearings ~ 90..110 deg: no return
    g = raytraced_grid(ranges, FUSED, THESIS, 4.0)
    at = lambda r, deg: g[pixel_of(r * np.cos(np.deg2rad(deg)), r * np.sin(np.deg2rad(deg)))]
    assert at(1.0, 45) == FREE and at(2.9, 45) == FREE                 # before the hit
    assert at(3.0 - 1e-9, 45) == OCCUPIED                              # the hit pixel
    assert at(3.2, 45) == UNKNOWN and at(5.0, 45) == UNKNOWN            # behind it
    assert at(2.0, -20) == UNKNOWN and at(0.5, -20) == UNKNOWN          # NaN beams: nothing
    assert at(3.9, 100) == FREE and at(4.1, 100) == UNKNOWN             # no return: free to range_max
    assert raytraced_grid(np.full(720, np.inf), FUSED, THESIS, 30.0).max() == FREE   # ... or the edge
    assert (g == OCCUPIED).sum() == binary_grid(scan_points((ranges, FUSED))).sum()


def test_raytraced_single_scanner_leaves_the_back_unknown():
    g = raytraced_grid(np.full(541, 2.0), S300, THESIS, 30.0, 0.05)
    assert g[pixel_of(-1.02, 0.01)] == UNKNOWN and g[pixel_of(-1.02, 1.03)] == FREE   # 135° is seen
    assert g[pixel_of(1.02, 0.01)] == FREE


@pytest.mark.parametrize("ranges, angles, limits, message", [
    (np.ones(720), FUSED[:719], (30.0, 0.0), "720 ranges but 719"),
    (np.r_[np.ones(5), -1.0, np.ones(714)], FUSED, (30.0, 0.0), "at beam 5"),
    (np.ones(4), np.array([0.0, 0.1, 0.3, 0.4]), (30.0, 0.0), "uniformly"),
    (np.ones(4), np.array([0.4, 0.3, 0.2, 0.1]), (30.0, 0.0), "increase"),
    (np.ones(720), FUSED, (0.0, 0.0), "range_min < range_max"),
    (np.ones(720), FUSED, (np.inf, 0.0), "finite")])
def test_raytraced_rejects_bad_input(ranges, angles, limits, message):
    for fn in (raytraced_grid, raytraced_grid_reference):
        with pytest.raises(ValueError, match=message):
            fn(ranges, angles, THESIS, *limits)


# ------------------------------------------------------------------- accumulation --
def _slow_accumulated(points, poses, cfg):
    """Each scan's points moved with an explicit homogeneous transform, one image per scan."""
    def T(p):
        c, s = np.cos(p[2]), np.sin(p[2])
        return np.array([[c, -s, p[0]], [s, c, p[1]], [0, 0, 1]])
    cur_inv = np.linalg.inv(T(poses[-1]))
    total = np.zeros((cfg.size_px, cfg.size_px), np.float32)
    for i, (xy, pose) in enumerate(zip(points, poses)):
        moved = (cur_inv @ T(pose) @ np.c_[xy, np.ones(len(xy))].T).T[:, :2] if i < len(points) - 1 else xy
        total += binary_grid(moved, cfg) * (cfg.current_weight if i == len(points) - 1 else 1.0)
    return total


@pytest.mark.parametrize("source", [1, 2])                     # GRT, EKF poses
def test_accumulated_equals_slow_reference(fleet_run, source):
    for name in ("cob_0", "raw_1"):
        hist = fleet_run[-10:]
        points = [scan_points(step[name][0]) for step in hist]
        poses = np.array([step[name][source] for step in hist])
        fast = accumulated_grid(points, poses)
        slow = _slow_accumulated(points, poses, THESIS)
        assert fast.dtype == np.float32 and fast.max() > 10          # the current one and more
        # homogeneous matrices round differently: allow pixels whose point sits within
        # 1e-9 m of a pixel edge (none expected)
        assert (fast != slow).sum() <= 2, f"{(fast != slow).sum()} pixels differ"


def test_accumulated_without_motion_is_19_times_binary(fleet_run):
    scan = fleet_run[0]["cob_0"][0]
    xy = scan_points(scan)
    b = binary_grid(xy)
    pose = np.array([[3.0, -2.0, 0.7]] * 10)
    assert (accumulated_grid([xy] * 10, pose) == (9 + 10) * b).all()   # k - 1 + current_weight
    assert (accumulated_grid([xy], pose[:1]) == 10 * b).all()          # episode start: current only
    assert (accumulated_grid([xy, np.zeros((0, 2))], pose[:2]) == b).all()   # current scan empty


def test_accumulated_moves_points_into_the_current_frame():
    # a wall point 2 m ahead of the old pose; the robot then drove 1 m forward and turned left
    old, new = np.array([0.0, 0.0, 0.0]), np.array([1.0, 0.0, np.pi / 2])
    g = accumulated_grid([np.array([[2.02, 0.01]]), np.zeros((0, 2))], np.array([old, new]))
    assert g[pixel_of(0.01, -1.02)] == 1.0 and g.sum() == 1.0           # now 1 m to the right
    assert np.allclose(relative_poses(np.array([old, new])), [[0, 1, -np.pi / 2], [0, 0, 0]], atol=1e-12)


def test_accumulated_rejects_bad_input():
    xy = np.zeros((3, 2))
    with pytest.raises(ValueError, match="1..10"):
        accumulated_grid([xy] * 11, np.zeros((11, 3)))
    with pytest.raises(ValueError, match="shape"):
        accumulated_grid([xy] * 2, np.zeros((3, 3)))
    with pytest.raises(ValueError, match="pose 1"):
        accumulated_grid([xy] * 2, np.array([[0, 0, 0], [np.nan, 0, 0]]))
    with pytest.raises(ValueError, match="point 2 of scan 1"):
        accumulated_grid([xy, np.array([[0, 0], [1, 1], [np.inf, 0]])], np.zeros((2, 3)))
    with pytest.raises(ValueError, match="scan 0"):
        accumulated_grid([np.zeros((3, 3))], np.zeros((1, 3)))


# --------------------------------------------------------------------- 1-D stacks --
def test_stacked_scans_rep117_mapping():
    r = np.array([[1.0, np.inf, -np.inf, np.nan, 40.0], [2.0, 2.0, 2.0, 2.0, 2.0]])
    out = stacked_scans(r, range_max=30.0, range_min=0.05)
    assert out.dtype == np.float32 and out.shape == (2, 5)
    assert np.array_equal(out[0], np.float32([1.0, 30.0, 0.05, 0.0, 30.0]))
    assert stacked_scans(r, 30.0, invalid_value=-1.0)[0, 3] == -1.0
    with pytest.raises(ValueError, match="scan 1 at beam 2"):
        stacked_scans(np.array([[1.0, 1.0, 1.0], [1.0, 1.0, -2.0]]), 30.0)
    with pytest.raises(ValueError, match=r"\(k, n\)"):
        stacked_scans(np.ones(5), 30.0)


# ---------------------------------------------------------------- static map crop --
def _wall_map(data=None, origin=(-5.0, -5.0), res=0.05):
    """200 x 200 cells of 5 cm from (-5, -5): a wall in the cells x in [2.0, 2.05)."""
    if data is None:
        data = np.zeros((200, 200), np.int8)
        data[:, 140] = 100
        data[:10, :] = -1                            # an unknown strip at y < -4.5
    return OccupancyGrid(data, res, origin)


def test_static_crop_puts_a_known_wall_where_it_is():
    grid = _wall_map()
    crop = static_map_crop(grid, (0.0, 0.0, 0.0))
    rows = np.flatnonzero(crop.any(axis=1))
    assert list(rows) == [pixel_of(2.025, 0.0)[0]]                       # 2 m ahead ...
    assert crop[rows[0], pixel_of(0, 4.0)[1]] == 1 and crop[rows[0], pixel_of(0, -4.0)[1]] == 1
    turned = static_map_crop(grid, (0.0, 0.0, np.pi / 2))   # facing +y: the wall is right
    cols = np.flatnonzero(turned.any(axis=0))
    assert list(cols) == [pixel_of(0.0, -2.025)[1]]
    # unknown cells and the world outside the map: 0 by default, 1 on request
    assert crop[pixel_of(1.0, 4.8)] == 0 and crop[pixel_of(1.0, -4.8)] == 0
    flagged = static_map_crop(grid, (0.0, 0.0, 0.0), unknown_value=1)
    assert flagged[pixel_of(1.0, -4.8)] == 1 and flagged[pixel_of(-5.3, 0.0)] == 1
    assert flagged[pixel_of(1.0, 0.0)] == 0


def _slow_crop(data, origin, res, pose, cfg):
    c, s = np.cos(pose[2]), np.sin(pose[2])
    xy = pixel_centers(cfg).reshape(-1, 2)
    mx = pose[0] + c * xy[:, 0] - s * xy[:, 1]
    my = pose[1] + s * xy[:, 0] + c * xy[:, 1]
    i, j = np.floor((my - origin[1]) / res).astype(int), np.floor((mx - origin[0]) / res).astype(int)
    inside = (i >= 0) & (i < data.shape[0]) & (j >= 0) & (j < data.shape[1])
    out = np.zeros(len(xy), np.uint8)
    out[inside] = data[i[inside], j[inside]] >= 65
    return out.reshape(cfg.size_px, cfg.size_px)


def test_static_crop_of_the_lab_matches_what_the_scan_sees():
    from fleetsim import World
    grid = rasterize(worlds.load("lab"))
    w = World("lab", ("cob", "raw"), seed=0)
    for _ in range(3):
        obs = w.step()
    for name in ("cob_0", "raw_1"):
        o, pose = obs[name], w.robot(name).pose          # GRT
        crop = static_map_crop(grid, pose)
        assert (crop == _slow_crop(grid.data, grid.origin, grid.resolution, pose, THESIS)).mean() > 0.999
        mapped = np.asarray(o.fused_truth.kind) == HitKind.MAP
        r = np.where(mapped, o.fused.ranges, np.nan)
        seen = binary_grid(scan_points((r, o.fused.angles)))
        near_map = ndimage.binary_dilation(crop, iterations=1)
        assert near_map[seen == 1].mean() > 0.95


def test_static_crop_rejects_bad_input():
    data = _wall_map().data
    with pytest.raises(ValueError, match="2-D"):
        static_map_crop(_wall_map(data[0]), (0, 0, 0))
    with pytest.raises(ValueError, match="integers"):
        static_map_crop(_wall_map(data.astype(float)), (0, 0, 0))
    with pytest.raises(ValueError, match="resolution"):
        static_map_crop(_wall_map(res=0.0), (0, 0, 0))
    with pytest.raises(ValueError, match="pose"):
        static_map_crop(_wall_map(), (0, np.nan, 0))
    with pytest.raises(ValueError, match="rotated"):
        static_map_crop(_wall_map(origin=(-5.0, -5.0, 0.1)), (0, 0, 0))
    with pytest.raises(ValueError, match="OccupancyGrid"):
        static_map_crop((data, (-5.0, -5.0), 0.05), (0, 0, 0))       # the map travels as the object


def test_scan_grid_equals_points_then_binary_grid():
    from fleetsim.detector.grids.robot_grid import THESIS, binary_grid, polar_points, scan_grid
    from fleetsim import World
    w = World("machine_room", ("cob", "raw"), localization="grt", seed=3)
    for _ in range(8):
        for obs in w.step().values():
            f = obs.fused
            np.testing.assert_array_equal(scan_grid(f.ranges, f.angles, THESIS),
                                          binary_grid(polar_points(f.ranges, f.angles), THESIS))
    r = np.array([1.0, -np.inf, np.inf, np.nan, 2.0])
    a = np.linspace(-1, 1, 5)
    np.testing.assert_array_equal(scan_grid(r, a, THESIS, 0.1), binary_grid(polar_points(r, a, 0.1), THESIS))
    with pytest.raises(ValueError, match="negative range"):
        scan_grid(np.array([1.0, -2.0]), np.array([0.0, 0.1]), THESIS)
    from fleetsim.detector.grids.robot_grid import scan_binary_grid
    for obs in w.step().values():
        f = obs.fused
        np.testing.assert_array_equal(scan_binary_grid(f, THESIS), scan_grid(f.ranges, f.angles, THESIS))
