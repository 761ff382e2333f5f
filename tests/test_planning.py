"""GridPlanner: safe paths, exact A* against scipy's Dijkstra, escape from inflation,
unreachable goals, and uniform, seeded goal sampling.

Every map is built here: small hand-made occupancy grids plus one rasterized world.
"""
import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from fleetsim.autopilot.planning import GridPlanner, path_length
from fleetsim.core.occupancy import OccupancyGrid, OCCUPIED, UNKNOWN
from fleetsim.worlds.raster import rasterize
from fleetsim.worlds.spec import Box, Room, Wall, WorldSpec

RES = 0.05          # m, fine map
PLAN_RES = 0.1      # m, planning map
INFLATION = 0.3     # m
WALL_X = (5.9, 6.1)  # m, interior wall with a gap
GAP_Y = (3.5, 4.5)   # m


def _fill(data, x0, y0, x1, y1, value=OCCUPIED):
    """Mark the fine cells whose centres lie in [x0, x1] x [y0, y1] (m)."""
    c0, c1 = int(round(x0 / RES)), int(round(x1 / RES))
    r0, r1 = int(round(y0 / RES)), int(round(y1 / RES))
    data[r0:r1, c0:c1] = value


def _room(width=12.0, height=8.0):
    """(rows, cols) int8 grid of a walled room, 0.1 m walls, origin (0, 0)."""
    data = np.zeros((int(round(height / RES)), int(round(width / RES))), np.int8)
    _fill(data, 0, 0, width, 0.1)
    _fill(data, 0, height - 0.1, width, height)
    _fill(data, 0, 0, 0.1, height)
    _fill(data, width - 0.1, 0, width, height)
    return data


@pytest.fixture(scope="module")
def wall_planner():
    data = _room()
    _fill(data, WALL_X[0], 0, WALL_X[1], GAP_Y[0])
    _fill(data, WALL_X[0], GAP_Y[1], WALL_X[1], 8.0)
    return GridPlanner(OccupancyGrid(data, RES, (0.0, 0.0)), INFLATION, PLAN_RES)


def _assert_segments_free(planner, path, first=0, step_m=0.005):
    """Every densely sampled point of segments ``first..`` lies in a free cell."""
    for a, b in zip(path[first:-1], path[first + 1:]):
        n = max(2, int(np.ceil(np.hypot(*(b - a)) / step_m)) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        pts = a + t * (b - a)
        assert planner.is_free(pts).all(), f"segment {a} -> {b} enters a blocked cell"


def _grid_graph(blocked):
    """The planner's search graph for scipy: 8-connected, costs 1 / sqrt 2 cells, no
    diagonal step between two blocked side cells."""
    rows, cols = blocked.shape
    free = ~blocked
    idx = np.arange(rows * cols).reshape(rows, cols)
    src, dst, w = [], [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        c0, c1 = max(0, -dc), cols - max(0, dc)
        here = (slice(0, rows - dr), slice(c0, c1))
        there = (slice(dr, rows), slice(c0 + dc, c1 + dc))
        ok = free[here] & free[there]
        if dr and dc:
            ok &= free[dr:rows, c0:c1] & free[0:rows - dr, c0 + dc:c1 + dc]
        src.append(idx[here][ok])
        dst.append(idx[there][ok])
        w.append(np.full(int(ok.sum()), np.hypot(dr, dc)))
    src, dst, w = map(np.concatenate, (src, dst, w))
    return coo_matrix((w, (src, dst)), shape=(rows * cols,) * 2).tocsr()


def _dijkstra_m(planner, a_rc, b_rc):
    graph = _grid_graph(planner.blocked)
    cols = planner.shape[1]
    d = dijkstra(graph, directed=False, indices=a_rc[0] * cols + a_rc[1])
    return d[b_rc[0] * cols + b_rc[1]] * planner.resolution


def _center(planner, rc):
    return np.array([planner.origin[0] + (rc[1] + 0.5) * planner.resolution,
                     planner.origin[1] + (rc[0] + 0.5) * planner.resolution])


# -- blocked map ------------------------------------------------------------------------
def test_coarsening_marks_any_occupied_or_unknown_cell():
    data = np.zeros((40, 40), np.int8)
    data[10, 11] = OCCUPIED
    data[31, 30] = UNKNOWN
    planner = GridPlanner(OccupancyGrid(data, RES, (0.0, 0.0)), 0.0, PLAN_RES)
    assert planner.shape == (20, 20) and planner.resolution == pytest.approx(PLAN_RES)
    expected = np.zeros((20, 20), bool)
    expected[5, 5] = expected[15, 15] = True
    assert np.array_equal(planner.obstacle, expected)
    assert np.array_equal(planner.blocked, expected)


def test_inflation_is_an_exact_disc():
    data = np.zeros((41, 41), np.int8)
    data[20, 20] = OCCUPIED
    planner = GridPlanner(OccupancyGrid(data, PLAN_RES, (0.0, 0.0)), 0.5, PLAN_RES)
    rr, cc = np.mgrid[:41, :41]
    disc = (rr - 20) ** 2 + (cc - 20) ** 2 <= 25
    inner = (slice(5, 36), slice(5, 36))   # centres more than 0.5 m inside the map edge
    assert np.array_equal(planner.blocked[inner], disc[inner])
    edge = planner.blocked.copy()
    edge[inner] = False
    assert edge.sum() == 41 * 41 - 31 * 31, "outside the map counts as unknown"


# -- paths ------------------------------------------------------------------------------
def test_path_goes_through_the_gap_and_never_enters_blocked_cells(wall_planner):
    start, goal = np.array([2.0, 2.0]), np.array([10.0, 6.5])
    path = wall_planner.plan(start, goal)
    assert path is not None and path.shape[1] == 2
    np.testing.assert_array_equal(path[0], start)
    np.testing.assert_array_equal(path[-1], goal)
    assert 3 <= len(path) <= 6, "shortcutting should leave a few waypoints"
    _assert_segments_free(wall_planner, path)
    crossing = [a + (b - a) * (6.0 - a[0]) / (b[0] - a[0])
                for a, b in zip(path[:-1], path[1:]) if (a[0] - 6.0) * (b[0] - 6.0) < 0]
    assert len(crossing) == 1 and GAP_Y[0] + INFLATION < crossing[0][1] < GAP_Y[1] - INFLATION


def test_astar_is_exact_and_shortcut_within_8_percent(wall_planner):
    a_rc, b_rc = (15, 12), (70, 100)
    start, goal = _center(wall_planner, a_rc), _center(wall_planner, b_rc)
    exact = _dijkstra_m(wall_planner, a_rc, b_rc)
    raw = wall_planner.plan(start, goal, shortcut=False)
    assert path_length(raw) == pytest.approx(exact, abs=1e-9)
    assert np.all(np.abs(np.diff(raw, axis=0)) <= PLAN_RES + 1e-9), "raw path moves cell by cell"
    short = wall_planner.plan(start, goal)
    assert path_length(short) <= exact + 1e-9
    assert path_length(short) >= 0.92 * exact


def test_astar_matches_dijkstra_on_random_clutter():
    rng = np.random.default_rng(3)
    data = np.where(rng.random((60, 80)) < 0.3, OCCUPIED, 0).astype(np.int8)
    planner = GridPlanner(OccupancyGrid(data, PLAN_RES, (-2.0, 1.0)), 0.0, PLAN_RES)
    graph = _grid_graph(planner.blocked)
    free = np.argwhere(~planner.blocked)
    cols = planner.shape[1]
    for _ in range(25):
        a_rc, b_rc = free[rng.integers(len(free), size=2)]
        exact = dijkstra(graph, directed=False, indices=a_rc[0] * cols + a_rc[1])
        exact = exact[b_rc[0] * cols + b_rc[1]] * PLAN_RES
        start, goal = _center(planner, a_rc), _center(planner, b_rc)
        raw, short = planner.plan(start, goal, shortcut=False), planner.plan(start, goal)
        assert planner.reachable(start, goal) == np.isfinite(exact)
        if not np.isfinite(exact):
            assert raw is None and short is None
            continue
        assert path_length(raw) == pytest.approx(exact, abs=1e-9)
        assert path_length(short) <= exact + 1e-9
        _assert_segments_free(planner, short)


def test_open_room_path_is_one_straight_segment():
    planner = GridPlanner(OccupancyGrid(_room(), RES, (0.0, 0.0)), INFLATION, PLAN_RES)
    start, goal = np.array([1.03, 1.27]), np.array([10.61, 6.88])
    path = planner.plan(start, goal)
    np.testing.assert_array_equal(path, [start, goal])
    assert path_length(path) == pytest.approx(np.hypot(*(goal - start)))
    same_cell = planner.plan(start, start + 0.01)
    np.testing.assert_allclose(same_cell, [start, start + 0.01])


def test_enclosed_goal_is_unreachable():
    data = _room()
    _fill(data, 8.0, 2.0, 11.0, 2.2)
    _fill(data, 8.0, 5.8, 11.0, 6.0)
    _fill(data, 8.0, 2.0, 8.2, 6.0)
    _fill(data, 10.8, 2.0, 11.0, 6.0)
    planner = GridPlanner(OccupancyGrid(data, RES, (0.0, 0.0)), INFLATION, PLAN_RES)
    inside, outside = np.array([9.5, 4.0]), np.array([2.0, 4.0])
    assert planner.is_free([inside, outside]).all()
    assert planner.plan(outside, inside) is None
    assert not planner.reachable(outside, inside)
    assert planner.reachable(outside, [5.0, 7.0])


def test_goal_in_blocked_cell_or_off_map_returns_none(wall_planner):
    start = np.array([2.0, 2.0])
    assert wall_planner.plan(start, [6.0, 1.0]) is None        # inside the wall
    assert wall_planner.plan(start, [5.75, 1.0]) is None       # in its inflation
    assert wall_planner.plan(start, [50.0, 1.0]) is None       # off the map
    assert not wall_planner.reachable(start, [5.75, 1.0])


def test_start_inside_inflation_escapes_on_its_own_side(wall_planner):
    start = np.array([WALL_X[0] - 0.15, 1.5])        # 0.15 m from the wall, inflation 0.3
    goal = np.array([2.0, 6.0])
    assert not wall_planner.is_free(start)[0]
    path = wall_planner.plan(start, goal)
    assert path is not None
    np.testing.assert_array_equal(path[0], start)
    assert wall_planner.is_free(path[1])[0] and path[1][0] < WALL_X[0]
    assert np.hypot(*(path[1] - start)) <= wall_planner.escape_radius_m
    _assert_segments_free(wall_planner, path, first=1)
    assert wall_planner.reachable(start, goal)


def test_start_far_inside_an_obstacle_does_not_plan():
    wide = np.zeros((80, 80), np.int8)
    wide[20:60, 20:60] = OCCUPIED
    planner = GridPlanner(OccupancyGrid(wide, RES, (0.0, 0.0)), INFLATION, PLAN_RES)
    assert planner.plan([2.0, 2.0], [0.3, 0.3]) is None
    assert not planner.reachable([2.0, 2.0], [0.3, 0.3])


# -- goal sampling ----------------------------------------------------------------------
def test_sample_free_respects_region_clearance_and_seed(wall_planner):
    region = np.array([[4.0, 0.5], [8.0, 0.5], [8.0, 7.5], [4.0, 7.5]])
    room = Room("across_the_wall", "warehouse", tuple(map(tuple, region)))

    def draw(seed, clearance_m=0.0, n=150):
        rng = np.random.default_rng(seed)
        return np.array([wall_planner.sample_free(room, rng, clearance_m) for _ in range(n)])

    pts = draw(0)
    assert room.contains(pts).all() and wall_planner.is_free(pts).all()
    np.testing.assert_array_equal(pts, draw(0))
    assert not np.array_equal(pts, draw(1))
    spaced = draw(2, clearance_m=0.4)
    assert np.all(np.minimum(np.abs(spaced[:, 0] - WALL_X[0]),
                             np.abs(spaced[:, 0] - WALL_X[1])) > INFLATION + 0.4 - PLAN_RES)


def test_sample_free_is_uniform_over_the_free_part():
    planner = GridPlanner(OccupancyGrid(_room(), RES, (0.0, 0.0)), INFLATION, PLAN_RES)
    region = np.array([[2.0, 2.0], [6.0, 2.0], [6.0, 5.0], [2.0, 5.0]])
    rng = np.random.default_rng(7)
    pts = np.array([planner.sample_free(region, rng) for _ in range(2000)])
    assert np.all((pts >= [2.0, 2.0]) & (pts <= [6.0, 5.0]))
    assert 0.45 < np.mean(pts[:, 0] < 4.0) < 0.55
    assert 0.45 < np.mean(pts[:, 1] < 3.5) < 0.55


def test_sample_free_raises_naming_the_region(wall_planner):
    inside_wall = np.array([[5.95, 1.0], [6.05, 1.0], [6.05, 2.0], [5.95, 2.0]])
    with pytest.raises(ValueError, match="'pillar'"):
        wall_planner.sample_free(inside_wall, np.random.default_rng(0), name="pillar")
    room = Room("cupboard", "storage", tuple(map(tuple, inside_wall)))
    with pytest.raises(ValueError, match="'cupboard'"):
        wall_planner.sample_free(room, np.random.default_rng(0))
    with pytest.raises(ValueError, match="'hall'"):
        wall_planner.sample_free(Room("hall", "warehouse", ((1, 1), (5, 1), (5, 7))),
                                 np.random.default_rng(0), clearance_m=5.0)


# -- on a rasterized world --------------------------------------------------------------
def test_plans_between_sampled_goals_in_a_rasterized_world():
    world = WorldSpec(
        name="hall",
        walls=(Wall(((0.0, 0.0), (10.0, 0.0), (10.0, 6.0), (0.0, 6.0)), 0.2, closed=True),),
        obstacles=(Box((5.0, 2.5), (2.0, 4.0)),),
        rooms=(Room("hall", "warehouse", ((0.3, 0.3), (9.7, 0.3), (9.7, 5.7), (0.3, 5.7))),))
    planner = GridPlanner(rasterize(world, resolution=RES), INFLATION)
    rng = np.random.default_rng(11)
    for _ in range(10):
        a = planner.sample_free(world.rooms[0], rng)
        b = planner.sample_free(world.rooms[0], rng)
        path = planner.plan(a, b)
        assert path is not None and planner.reachable(a, b)
        _assert_segments_free(planner, path)
        assert np.all(world.clearance(path) >= INFLATION - PLAN_RES * np.sqrt(2))
    left, right = np.array([2.0, 2.5]), np.array([8.0, 2.5])
    path = planner.plan(left, right)
    assert np.max(path[:, 1]) > 4.5 + INFLATION - PLAN_RES, "detours above the box"
