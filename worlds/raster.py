"""Rasterizing a world's mapped static geometry into an :class:`~fleetsim.core.occupancy.OccupancyGrid`,
and ROS map_server export.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml
from scipy import ndimage

from fleetsim.core.occupancy import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from fleetsim.worlds.geometry import points_in_polygon
from fleetsim.worlds.spec import WorldSpec

# ROS map_server trinary PGM values and thresholds. Unknown (205) reads back as p = 0.196,
# so free_thresh must stay below it or unknown cells load as free.
PGM_FREE, PGM_OCCUPIED, PGM_UNKNOWN = 254, 0, 205
ROS_OCCUPIED_THRESH, ROS_FREE_THRESH = 0.65, 0.19


def rasterize(world: WorldSpec, resolution: float = 0.05, margin: float = 0.5) -> OccupancyGrid:
    """Occupancy grid of the world's static geometry (extra shapes: :func:`with_shapes`).

    A cell is occupied when its centre lies inside a shape or a shape's boundary passes
    through it (so 5 cm posts are never lost between cell centres). Free cells that no
    room reaches through free space are marked unknown: the inside of solid walls and
    everything outside the building, as a SLAM map would show them.
    """
    if not resolution > 0:
        raise ValueError(f"resolution must be > 0, got {resolution!r}")
    xmin, ymin, xmax, ymax = world.bounds()
    origin = (np.floor((xmin - margin) / resolution) * resolution,
              np.floor((ymin - margin) / resolution) * resolution)
    cols = int(np.ceil((xmax + margin - origin[0]) / resolution))
    rows = int(np.ceil((ymax + margin - origin[1]) / resolution))
    grid = OccupancyGrid(np.zeros((rows, cols), np.int8), float(resolution), origin)
    occ = np.zeros((rows, cols), bool)
    for pts, _, _ in world.polygons():
        _fill_polygon(grid, occ, pts)
    for c, r, _, _ in world.circles():
        _fill_circle(grid, occ, c, r)
    data = np.where(occ, OCCUPIED, UNKNOWN).astype(np.int8)
    labels, _ = ndimage.label(~occ)
    reached = set()
    for room in world.rooms:
        inside = _cells_in_polygon(grid, room.polygon())
        reached.update(np.unique(labels[inside[:, 0], inside[:, 1]]).tolist())
    reached.discard(0)
    data[np.isin(labels, list(reached))] = FREE
    return OccupancyGrid(data, grid.resolution, grid.origin)


def _window(grid: OccupancyGrid, lo, hi):
    r0, c0 = grid.world_to_cell(lo)[0]
    r1, c1 = grid.world_to_cell(hi)[0]
    r0, c0 = max(r0, 0), max(c0, 0)
    r1, c1 = min(r1, grid.shape[0] - 1), min(c1, grid.shape[1] - 1)
    return r0, r1, c0, c1


def _cells_in_polygon(grid: OccupancyGrid, pts: np.ndarray) -> np.ndarray:
    r0, r1, c0, c1 = _window(grid, pts.min(axis=0), pts.max(axis=0))
    rr, cc = np.mgrid[r0:r1 + 1, c0:c1 + 1]
    inside = points_in_polygon(grid.cell_centers(rr.ravel(), cc.ravel()), pts)
    return np.stack([rr.ravel()[inside], cc.ravel()[inside]], axis=1)


def _mark(grid: OccupancyGrid, occ: np.ndarray, xy: np.ndarray) -> None:
    rc = grid.world_to_cell(xy)
    ok = (rc[:, 0] >= 0) & (rc[:, 0] < grid.shape[0]) & (rc[:, 1] >= 0) & (rc[:, 1] < grid.shape[1])
    occ[rc[ok, 0], rc[ok, 1]] = True


def _fill_polygon(grid: OccupancyGrid, occ: np.ndarray, pts: np.ndarray) -> None:
    cells = _cells_in_polygon(grid, pts)
    occ[cells[:, 0], cells[:, 1]] = True
    a, b = pts, np.roll(pts, -1, axis=0)
    for p, q in zip(a, b):
        n = max(2, int(np.ceil(np.hypot(*(q - p)) / (0.5 * grid.resolution))) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        _mark(grid, occ, p + t * (q - p))


def _fill_circle(grid: OccupancyGrid, occ: np.ndarray, c: np.ndarray, r: float) -> None:
    r0, r1, c0, c1 = _window(grid, c - r, c + r)
    rr, cc = np.mgrid[r0:r1 + 1, c0:c1 + 1]
    centers = grid.cell_centers(rr.ravel(), cc.ravel())
    # Cell touched by the disc: distance from the disc centre to the cell square <= r.
    half = 0.5 * grid.resolution
    d = np.maximum(np.abs(centers - c) - half, 0.0)
    hit = np.hypot(d[:, 0], d[:, 1]) <= r
    occ[rr.ravel()[hit], cc.ravel()[hit]] = True


def save_ros_map(grid: OccupancyGrid, yaml_path: str | Path) -> tuple[Path, Path]:
    """Write ``grid`` as a ROS map_server map (trinary PGM + YAML); returns both paths.
    Missing parent directories are created."""
    yaml_path = Path(yaml_path)
    yaml_path.parent.mkdir(parents=True, exist_ok=True)
    pgm_path = yaml_path.with_suffix(".pgm")
    pix = np.full(grid.shape, PGM_UNKNOWN, np.uint8)
    pix[grid.data == FREE] = PGM_FREE
    pix[grid.data == OCCUPIED] = PGM_OCCUPIED
    pix = pix[::-1]  # PGM's first row is the top of the map (largest y)
    header = f"P5\n# fleetsim occupancy grid\n{pix.shape[1]} {pix.shape[0]}\n255\n".encode()
    pgm_path.write_bytes(header + pix.tobytes())
    meta = {"image": pgm_path.name, "mode": "trinary", "resolution": grid.resolution,
            "origin": [float(grid.origin[0]), float(grid.origin[1]), 0.0], "negate": 0,
            "occupied_thresh": ROS_OCCUPIED_THRESH, "free_thresh": ROS_FREE_THRESH}
    yaml_path.write_text(yaml.safe_dump(meta, sort_keys=False))
    return yaml_path, pgm_path


def with_shapes(grid: OccupancyGrid, polygons=(), circles=()) -> OccupancyGrid:
    """A copy of ``grid`` with extra shapes marked occupied (e.g. unmapped objects)."""
    occ = np.zeros(grid.shape, bool)
    for pts in polygons:
        _fill_polygon(grid, occ, np.asarray(pts, float))
    for c, r in circles:
        _fill_circle(grid, occ, np.asarray(c, float), float(r))
    data = grid.data.copy()
    data[occ] = OCCUPIED
    return OccupancyGrid(data, grid.resolution, grid.origin)
