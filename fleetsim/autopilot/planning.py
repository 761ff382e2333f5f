"""Global path planning for robots that drive to random goals: A* on an inflated grid.

A :class:`GridPlanner` turns a world's :class:`~fleetsim.core.occupancy.OccupancyGrid` into a
boolean *blocked* map at a planning resolution (0.1 m by default), plans 8-connected A*
paths on it with the octile heuristic, and shortens them by line-of-sight shortcutting,
so a robot gets a few waypoints instead of hundreds of cells.

Blocked map
    The map is first coarsened, and a coarse cell is an obstacle when *any* fine cell
    under it is occupied or unknown. Cells outside the grid count as unknown. Then every
    cell whose centre lies within ``inflation_m`` of an obstacle cell's centre (exact
    Euclidean distance transform, a disc) is blocked. A path point may lie half a cell
    diagonal from its cell centre, and an obstacle cell is bigger than the geometry it
    covers, so the clearance can fall short of ``inflation_m`` by up to one cell diagonal.
    If you need a hard guarantee, set ``inflation_m = robot radius + one planning cell``.

Search graph
    Free cells joined to their 8 neighbours (cost 1 or sqrt 2 cells). A diagonal step is
    allowed only when both cells it passes next to are free, so a path never squeezes
    between two blocked corners. Because of that rule the graph connects the same cells
    as 4-connectivity, which :meth:`GridPlanner.reachable` uses.

Frames and units
    Positions are map-frame ``(x, y)`` in metres. Cell ``(row, col)`` covers
    ``x in [ox + col*res, ox + (col+1)*res)`` and ``y in [oy + row*res, ...)``, which is
    how :class:`~fleetsim.core.occupancy.OccupancyGrid` lays out cells.

Each query allocates its own search arrays, so a planner can be shared between threads.
The A*, line-of-sight and shortcutting kernels are numba code in :mod:`fleetsim.autopilot.astar`.
"""
from __future__ import annotations

from functools import cached_property

import numpy as np
from scipy import ndimage

from fleetsim.worlds.geometry import points_in_polygon
from fleetsim.core.occupancy import FREE, OccupancyGrid, OCCUPIED

from fleetsim.autopilot.astar import astar, segment_clear, shortcut_path

_DIST_EPS_M = 1e-9    # m; so a cell exactly inflation_m away stays blocked despite rounding
_SAMPLE_BATCH = 64    # candidate points drawn per rejection-sampling round
_SAMPLE_ROUNDS = 200  # rounds before sample_free gives up on a region
_SAMPLE_CACHE_SIZE = 256  # (polygon, clearance) candidate sets kept by sample_free


class GridPlanner:
    """Shortest collision-free paths on an inflated occupancy grid.

    Parameters
    ----------
    grid : OccupancyGrid
        Mapped static geometry (0 free, 100 occupied, -1 unknown). Unknown counts as blocked.
    inflation_m : float
        Clearance radius (m) that obstacle cells are dilated by, usually the robot radius
        plus a margin.
    resolution_m : float, default 0.1
        Planning cell size (m). The grid is coarsened by the integer factor
        ``max(1, round(resolution_m / grid.resolution))``, so the planning resolution
        is that factor times ``grid.resolution`` and never finer than the grid.
    escape_radius_m : float, optional
        How far (m) :meth:`plan` looks for a free cell when the start lies in a blocked
        cell, e.g. a robot parked closer to a wall than ``inflation_m``. The default,
        ``inflation_m + 2 * resolution``, covers any start that is outside the raw
        obstacles.

    Attributes
    ----------
    blocked : np.ndarray, (rows, cols) bool
        The inflated planning map, True where a robot centre must not go.
    obstacle : np.ndarray, (rows, cols) bool
        The coarsened map before inflation, True for occupied or unknown.
    resolution : float
        Planning cell size (m).
    origin : tuple of float
        Map-frame (x, y) of the lower-left corner of planning cell (0, 0). It is the
        same as ``grid.origin``.
    """

    def __init__(self, grid: OccupancyGrid, inflation_m: float, resolution_m: float = 0.1,
                 escape_radius_m: float | None = None):
        if not inflation_m >= 0:
            raise ValueError(f"inflation_m must be >= 0, got {inflation_m!r}")
        if not resolution_m > 0:
            raise ValueError(f"resolution_m must be > 0, got {resolution_m!r}")
        factor = max(1, int(round(resolution_m / grid.resolution)))
        self.inflation_m = float(inflation_m)
        self.resolution = factor * float(grid.resolution)
        self.origin = (float(grid.origin[0]), float(grid.origin[1]))
        self.obstacle = _coarsen_blocked(grid.data != FREE, factor)
        self._clearance_m = _obstacle_distance(self.obstacle) * self.resolution
        self.blocked = self._clearance_m <= self.inflation_m + _DIST_EPS_M
        self.escape_radius_m = (self.inflation_m + 2.0 * self.resolution
                                if escape_radius_m is None else float(escape_radius_m))
        # uint8 copies for numba; the frame helpers come from OccupancyGrid.
        self._blocked_u8 = np.ascontiguousarray(self.blocked, np.uint8)
        self._obstacle_u8 = np.ascontiguousarray(self.obstacle, np.uint8)
        self._sample_cache: dict[tuple, np.ndarray] = {}
        self._frame = OccupancyGrid(np.where(self.blocked, OCCUPIED, FREE).astype(np.int8),
                                    self.resolution, self.origin)

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, cols) of the planning map."""
        return self.blocked.shape

    # -- queries --------------------------------------------------------------------
    def is_free(self, xy) -> np.ndarray:
        """Whether points are in free cells of the inflated map.

        Parameters
        ----------
        xy : array_like, (m, 2) or (2,)
            Map-frame points (m).

        Returns
        -------
        np.ndarray, (m,) bool
            False for blocked cells and for points outside the grid.
        """
        rc = self._frame.world_to_cell(xy)
        inside = self._in_grid(rc)
        out = np.zeros(len(rc), bool)
        out[inside] = ~self.blocked[rc[inside, 0], rc[inside, 1]]
        return out

    def plan(self, start_xy, goal_xy, shortcut: bool = True) -> np.ndarray | None:
        """A collision-free path from start to goal, or None when there is none.

        Parameters
        ----------
        start_xy, goal_xy : array_like, (2,)
            Map-frame positions (m). The goal must be in a free cell. The start may lie
            in a blocked cell: then the search starts from the nearest free cell within
            ``escape_radius_m`` that the start sees without crossing a raw obstacle, and
            the path's first segment leaves the inflation zone towards it.
        shortcut : bool, default True
            Replace the cell-by-cell A* path by the waypoints that line-of-sight
            shortcutting keeps. With False you get every cell centre, which is the
            exact 8-connected shortest path, useful for tests.

        Returns
        -------
        np.ndarray, (k, 2) float or None
            Map-frame waypoints (m). Row 0 is ``start_xy`` and row -1 is ``goal_xy``
            exactly. The rows in between are planning-cell centres. Returns None when
            the goal is blocked or off the grid, when the start has no free cell to
            escape to, or when the goal cannot be reached.
        """
        start = np.asarray(start_xy, float).reshape(2)
        goal = np.asarray(goal_xy, float).reshape(2)
        s, escaped = self._start_cell(start)
        g = self._goal_cell(goal)
        if s < 0 or g < 0:
            return None
        cells = astar(self._blocked_u8, s, g)
        if len(cells) == 0:
            return None
        return self._waypoints(start, goal, cells, escaped, shortcut)

    def reachable(self, a_xy, b_xy) -> bool:
        """Whether :meth:`plan` from ``a_xy`` to ``b_xy`` would find a path.

        It compares connected-component labels of the free map, which are computed once,
        so it costs O(1) per query. The start gets the same escape rule as in
        :meth:`plan`.
        """
        s, _ = self._start_cell(np.asarray(a_xy, float).reshape(2))
        g = self._goal_cell(np.asarray(b_xy, float).reshape(2))
        if s < 0 or g < 0:
            return False
        labels = self._labels.ravel()
        return bool(labels[s] == labels[g])

    def sample_free(self, region, rng: np.random.Generator, clearance_m: float = 0.0,
                    name: str | None = None) -> np.ndarray:
        """A uniformly random free point inside a polygon.

        The method picks a uniformly random free cell in the polygon's bounding box,
        then a uniform point inside that cell. It rejects the point if it falls outside
        the polygon and draws again. The result is uniform over the free part of the
        polygon.

        Parameters
        ----------
        region : array_like, (n, 2), or Room
            Polygon vertices in the map frame (m), or an object with ``.polygon()``
            and ``.name``, such as :class:`fleetsim.worlds.spec.Room`.
        rng : np.random.Generator
            The only source of randomness. The same seeded generator gives the same
            point.
        clearance_m : float, default 0.0
            Extra distance (m), beyond ``inflation_m``, that the point's cell centre
            must keep from obstacle cells.
        name : str, optional
            The region's name for error messages. Defaults to ``region.name``.

        Returns
        -------
        np.ndarray, (2,) float
            Map-frame point (m). ``is_free`` is True for it.

        Raises
        ------
        ValueError
            If the region has no free point with the requested clearance.
        """
        polygon, label = _region_polygon(region, name)
        cells = self._sample_cells(polygon, float(clearance_m))
        for _ in range(_SAMPLE_ROUNDS if len(cells) else 0):
            pick = cells[rng.integers(0, len(cells), _SAMPLE_BATCH)]
            xy = self._frame.cell_centers(pick[:, 0], pick[:, 1])
            xy = xy + (rng.random((_SAMPLE_BATCH, 2)) - 0.5) * self.resolution
            inside = np.flatnonzero(points_in_polygon(xy, polygon))
            if len(inside):
                return xy[inside[0]]
        raise ValueError(f"region {label!r} has no free point with clearance "
                         f"{self.inflation_m:.3f} + {float(clearance_m):.3f} m "
                         f"(polygon bounds {polygon.min(axis=0).round(3).tolist()} .. "
                         f"{polygon.max(axis=0).round(3).tolist()})")

    # -- helpers --------------------------------------------------------------------
    @cached_property
    def _labels(self) -> np.ndarray:
        """(rows, cols) int connected-component labels of the free map (4-connected)."""
        labels, _ = ndimage.label(~self.blocked)
        return labels

    def _in_grid(self, rc: np.ndarray) -> np.ndarray:
        rows, cols = self.shape
        return (rc[:, 0] >= 0) & (rc[:, 0] < rows) & (rc[:, 1] >= 0) & (rc[:, 1] < cols)

    def _to_cell_coords(self, xy: np.ndarray) -> np.ndarray:
        """(m, 2) map-frame (x, y) m -> (m, 2) continuous (u, v) = (col, row) cell units."""
        return (np.atleast_2d(xy) - np.asarray(self.origin)) / self.resolution

    def _goal_cell(self, xy: np.ndarray) -> int:
        """Flat index of the goal's cell, or -1 when it is off the grid or blocked."""
        rc = self._frame.world_to_cell(xy)
        if not self._in_grid(rc)[0] or self.blocked[rc[0, 0], rc[0, 1]]:
            return -1
        return int(rc[0, 0] * self.shape[1] + rc[0, 1])

    def _start_cell(self, xy: np.ndarray) -> tuple[int, bool]:
        """Flat index of the search start, and whether the start had to escape to it.

        If the start's cell is free, the search starts there. If it is blocked, the
        search starts at the nearest free cell centre within ``escape_radius_m`` whose
        straight segment from ``xy`` crosses no raw obstacle cell, apart from the
        start's own cell. Returns -1 when there is no such cell.
        """
        rc = self._frame.world_to_cell(xy)
        if self._in_grid(rc)[0] and not self.blocked[rc[0, 0], rc[0, 1]]:
            return int(rc[0, 0] * self.shape[1] + rc[0, 1]), False
        cells = self._free_cells_near(_disc(xy, self.escape_radius_m), self.inflation_m)
        if len(cells) == 0:
            return -1, False
        centers = self._frame.cell_centers(cells[:, 0], cells[:, 1])
        dist = np.hypot(*(centers - xy).T)
        u0, v0 = self._to_cell_coords(xy)[0]
        for i in np.argsort(dist, kind="stable"):
            if dist[i] > self.escape_radius_m:
                break
            u1, v1 = cells[i, 1] + 0.5, cells[i, 0] + 0.5
            if segment_clear(self._obstacle_u8, u0, v0, u1, v1, True):
                return int(cells[i, 0] * self.shape[1] + cells[i, 1]), True
        return -1, False

    def _sample_cells(self, polygon: np.ndarray, clearance_m: float) -> np.ndarray:
        """Candidate cells for :meth:`sample_free`. They are cached per polygon and
        clearance, because goals are drawn from the same rooms again and again."""
        key = (polygon.tobytes(), polygon.shape, clearance_m)
        cells = self._sample_cache.get(key)
        if cells is None:
            if len(self._sample_cache) >= _SAMPLE_CACHE_SIZE:
                self._sample_cache.clear()
            cells = self._free_cells_near(polygon, self.inflation_m + clearance_m)
            self._sample_cache[key] = cells
        return cells

    def _free_cells_near(self, polygon: np.ndarray, min_clearance_m: float) -> np.ndarray:
        """(m, 2) (row, col) of cells in ``polygon``'s bounding box whose centre is more
        than ``min_clearance_m`` from every obstacle cell centre."""
        rows, cols = self.shape
        lo = self._frame.world_to_cell(polygon.min(axis=0))[0]
        hi = self._frame.world_to_cell(polygon.max(axis=0))[0]
        r0, c0 = max(lo[0], 0), max(lo[1], 0)
        r1, c1 = min(hi[0], rows - 1), min(hi[1], cols - 1)
        if r0 > r1 or c0 > c1:
            return np.empty((0, 2), np.int64)
        window = self._clearance_m[r0:r1 + 1, c0:c1 + 1] > min_clearance_m + _DIST_EPS_M
        return np.argwhere(window) + np.array([r0, c0])

    def _waypoints(self, start: np.ndarray, goal: np.ndarray, cells: np.ndarray,
                   escaped: bool, shortcut: bool) -> np.ndarray:
        """Flat cell path -> (k, 2) map-frame waypoints, exact start and goal at the ends."""
        if len(cells) == 1:
            cells = np.repeat(cells, 2)  # start and goal share a cell
        rows_, cols_ = np.divmod(cells, self.shape[1])
        uv = np.stack([cols_ + 0.5, rows_ + 0.5], axis=1).astype(np.float64)
        uv[-1] = self._to_cell_coords(goal)[0]
        if not escaped:
            uv[0] = self._to_cell_coords(start)[0]
        keep = shortcut_path(self._blocked_u8, uv) if shortcut else np.arange(len(uv))
        xy = uv[keep] * self.resolution + np.asarray(self.origin)
        if escaped:
            xy = np.vstack([start, xy])
        xy[0], xy[-1] = start, goal
        return xy


def path_length(path: np.ndarray) -> float:
    """Length (m) of a ``(k, 2)`` polyline; 0 for fewer than two points."""
    path = np.asarray(path, float)
    return float(np.sum(np.hypot(*np.diff(path, axis=0).T))) if len(path) > 1 else 0.0


def _region_polygon(region, name: str | None) -> tuple[np.ndarray, str]:
    if hasattr(region, "polygon"):
        return np.asarray(region.polygon(), float), name or str(getattr(region, "name", "region"))
    polygon = np.asarray(region, float)
    if polygon.ndim != 2 or polygon.shape[1] != 2 or len(polygon) < 3:
        raise ValueError(f"region must be an (n >= 3, 2) polygon, got shape {polygon.shape}")
    return polygon, name or "region"


def _disc(center: np.ndarray, radius: float) -> np.ndarray:
    """Bounding square (2, 2) of a disc. Only its bounding box is used."""
    return np.array([center - radius, center + radius])


def _coarsen_blocked(blocked: np.ndarray, factor: int) -> np.ndarray:
    """Block-wise "any blocked -> blocked" downsampling. The grid is padded with blocked
    cells up to a multiple of ``factor``."""
    if factor == 1:
        return blocked.copy()
    rows, cols = blocked.shape
    pr, pc = -rows % factor, -cols % factor
    padded = np.pad(blocked, ((0, pr), (0, pc)), constant_values=True)
    r, c = padded.shape
    return padded.reshape(r // factor, factor, c // factor, factor).any(axis=(1, 3))


def _obstacle_distance(obstacle: np.ndarray) -> np.ndarray:
    """(rows, cols) distance in cells from each cell centre to the nearest obstacle cell
    centre. A ring of obstacle cells is assumed just outside the grid."""
    padded = np.pad(~obstacle, 1, constant_values=False)
    return ndimage.distance_transform_edt(padded)[1:-1, 1:-1]
