"""The ray caster against analytic cases and pymunk's segment_query_first."""
import numpy as np
import pymunk
import pytest

from fleetsim import World, preset
from fleetsim.sim.raycast import FLOOR, NO_HIT, DynamicGeometry, StaticIndex, cast
from fleetsim.sim.scanner import ScannerConfig

from conftest import box_room


def _cast(index, ox, oy, angle, heights, dyn=None, z0=0.2, slope=0.0, exclude=-1, range_max=30.0):
    n = np.size(angle)
    return cast(index, dyn or DynamicGeometry.empty(), heights, np.full(n, ox), np.full(n, oy),
                np.atleast_1d(angle), np.full(n, z0), np.full(n, slope), np.full(n, exclude), range_max)


def test_wall_and_circle_analytic():
    segs = np.array([[5.0, -10.0, 5.0, 10.0]])          # wall x = 5
    circles = np.array([[0.0, 3.0, 0.5]])               # circle above the origin
    index = StaticIndex.build(segs, [0], circles, [1])
    heights = np.ones(2)
    t, obj = _cast(index, 0.0, 0.0, [0.0, np.pi / 4, np.pi / 2, np.pi], heights)
    assert t[0] == pytest.approx(5.0, abs=1e-12) and obj[0] == 0
    assert t[1] == pytest.approx(5.0 * np.sqrt(2), abs=1e-12) and obj[1] == 0
    assert t[2] == pytest.approx(2.5, abs=1e-12) and obj[2] == 1
    assert np.isinf(t[3]) and obj[3] == NO_HIT


def test_range_max_gives_no_return():
    index = StaticIndex.build(np.array([[5.0, -1, 5.0, 1]]), [0], np.zeros((0, 3)), [])
    t, obj = _cast(index, 0.0, 0.0, [0.0], np.ones(1), range_max=4.0)
    assert np.isinf(t[0]) and obj[0] == NO_HIT


def test_tilted_beam_hits_floor_and_passes_over_low_objects():
    segs = np.array([[5.0, -1, 5.0, 1], [20.0, -1, 20.0, 1]])
    index = StaticIndex.build(segs, [0, 1], np.zeros((0, 3)), [])
    heights = np.array([0.1, 2.0])                      # a low kerb at 5 m, a wall at 20 m
    # Level beam at 0.2 m passes over the 0.1 m kerb and hits the wall.
    t, obj = _cast(index, 0.0, 0.0, [0.0], heights)
    assert obj[0] == 1 and t[0] == pytest.approx(20.0)
    # Pitched down by 1 degree: floor at 0.2 / tan(1 deg) = 11.46 m, before the wall.
    slope = np.tan(np.radians(-1.0))
    t, obj = _cast(index, 0.0, 0.0, [0.0], heights, slope=slope)
    assert obj[0] == FLOOR and t[0] == pytest.approx(0.2 / np.tan(np.radians(1.0)))
    # Pitched up: the beam is above the wall's 2 m top at 20 m only if steep enough.
    t, obj = _cast(index, 0.0, 0.0, [0.0], heights, slope=np.tan(np.radians(6.0)))
    assert obj[0] == NO_HIT


def test_moving_objects_and_exclusion():
    index = StaticIndex.build(np.array([[10.0, -5, 10.0, 5]]), [0], np.zeros((0, 3)), [])
    dyn = DynamicGeometry(segs=np.array([[3.0, -1, 3.0, 1]]), circles=np.array([[6.0, 0.0, 0.5]]),
                          obj=np.array([1, 2], np.int32), bound=np.array([[3.0, 0.0, 1.01], [6.0, 0.0, 0.51]]),
                          seg_range=np.array([[0, 1], [1, 1]]), circ_range=np.array([[0, 0], [0, 1]]))
    heights = np.ones(3)
    t, obj = _cast(index, 0.0, 0.0, [0.0], heights, dyn)
    assert obj[0] == 1 and t[0] == pytest.approx(3.0)
    t, obj = _cast(index, 0.0, 0.0, [0.0], heights, dyn, exclude=1)
    assert obj[0] == 2 and t[0] == pytest.approx(5.5)


@pytest.mark.parametrize("cell", [0.2, 0.5, 1.7])
def test_grid_equals_brute_force_on_random_segments(cell):
    rng = np.random.default_rng(7)
    p = rng.uniform(-8, 8, (300, 2))
    a = rng.uniform(0, 2 * np.pi, 300)
    segs = np.hstack([p, p + rng.uniform(0.05, 3, (300, 1)) * np.c_[np.cos(a), np.sin(a)]])
    circles = np.c_[rng.uniform(-8, 8, (40, 2)), rng.uniform(0.02, 0.5, 40)]
    fine = StaticIndex.build(segs, np.arange(300), circles, np.arange(300, 340), cell=cell)
    one_cell = StaticIndex.build(segs, np.arange(300), circles, np.arange(300, 340), cell=100.0)
    angles = rng.uniform(-np.pi, np.pi, 2000)
    heights = np.ones(340)
    for ox, oy in rng.uniform(-6, 6, (5, 2)):
        t1, o1 = _cast(fine, ox, oy, angles, heights)
        t2, o2 = _cast(one_cell, ox, oy, angles, heights)
        np.testing.assert_array_equal(o1, o2)
        np.testing.assert_allclose(t1, t2, atol=1e-12)


def _pymunk_ranges(world: World, robot, scanner, range_max):
    p = robot.pose
    c, s = np.cos(p[2]), np.sin(p[2])
    o = (p[0] + c * scanner.mount.x - s * scanner.mount.y, p[1] + s * scanner.mount.x + c * scanner.mount.y)
    filt = pymunk.ShapeFilter(group=robot.shape.filter.group)
    out = []
    for a in p[2] + scanner.mount.yaw + scanner.config.local_angles():
        end = (o[0] + range_max * np.cos(a), o[1] + range_max * np.sin(a))
        q = world.space.segment_query_first(o, end, 0.0, filt)
        out.append(np.inf if q is None else q.alpha * range_max)
    return np.array(out)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_scans_equal_pymunk_segment_query_first(seed):
    """Noise-free scans of a random cluttered world equal pymunk's first hits (<= 1e-6 m)."""
    rng = np.random.default_rng(seed)
    obstacles = []
    for _ in range(25):
        if rng.random() < 0.5:
            obstacles.append({"type": "box", "center": rng.uniform([1.5, 1.5], [13.5, 10.5]).tolist(),
                              "size": rng.uniform(0.1, 1.2, 2).tolist(), "yaw": float(rng.uniform(-3, 3))})
        else:
            obstacles.append({"type": "circle", "center": rng.uniform([1.5, 1.5], [13.5, 10.5]).tolist(),
                              "radius": float(rng.uniform(0.05, 0.4))})
    obstacles.append({"type": "polygon", "points": [[6, 6], [8, 6], [8, 7], [7, 6.5], [6, 7]]})  # non-convex
    spec = box_room(15, 12, obstacles)
    scanner = ScannerConfig(range_noise_std_m=0.0, range_max_m=30.0)
    world = World(spec, ("cob", "raw", "agv", "cob"), preset("default", scanner=scanner),
                  obstacles=("person", "cart"), unmapped_objects=2, parked_robots=1, seed=seed)
    for _ in range(10):
        world.step()
    results = iter(world.scan())
    for r in world.robots:
        for s in r.scanners:
            scan, truth = next(results)
            ours = scan.ranges.astype(np.float64)
            ref = _pymunk_ranges(world, r, s, 30.0)
            np.testing.assert_array_equal(np.isfinite(ours), np.isfinite(ref))
            fin = np.isfinite(ref)
            # float32 storage of ranges limits agreement to ~1e-6 m at 15 m.
            assert np.max(np.abs(ours[fin] - ref[fin])) <= 2e-6
            # ...and in float64 straight from the kernel, far tighter:
    dyn = world.dynamic_geometry()
    r = world.robots[0]
    s = r.scanners[0]
    p = r.pose
    c, si = np.cos(p[2]), np.sin(p[2])
    o = (p[0] + c * s.mount.x - si * s.mount.y, p[1] + si * s.mount.x + c * s.mount.y)
    ang = p[2] + s.mount.yaw + s.config.local_angles()
    n = len(ang)
    t, _ = cast(world.static_index, dyn, world.obj_height, np.full(n, o[0]), np.full(n, o[1]), ang,
                np.full(n, s.mount.height_m), np.zeros(n), np.full(n, r.id), 30.0)
    ref = _pymunk_ranges(world, r, s, 30.0)
    fin = np.isfinite(ref)
    assert np.max(np.abs(t[fin] - ref[fin])) <= 1e-6
