"""The occupancy map every layer passes around (as ``nav_msgs/OccupancyGrid`` is one message):
cell values 0 free, 100 occupied, -1 unknown; row ``i`` covers
``y in [origin_y + i*res, origin_y + (i+1)*res)`` (row 0 at the bottom, like ROS)."""
from __future__ import annotations

import hashlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

FREE, OCCUPIED, UNKNOWN = 0, 100, -1
MAP_FILE = "map.npz"      # the static map beside a recording's or a run's manifest (``manifest["map"]``)
MAP_NOTE = ("occupancy grid of the mapped static geometry (no unmapped objects, no parked robots): "
            "the robot's SLAM map; 0 free, 100 occupied, -1 unknown")


@dataclass(frozen=True)
class OccupancyGrid:
    data: np.ndarray          # (rows, cols) int8 in {0, 100, -1}
    resolution: float         # metres per cell
    origin: tuple[float, float]  # map-frame (x, y) of the lower-left corner of cell (0, 0)

    @property
    def shape(self) -> tuple[int, int]:
        return self.data.shape

    def occupied(self) -> np.ndarray:
        return self.data == OCCUPIED

    def world_to_cell(self, xy) -> np.ndarray:
        """(m, 2) map-frame points -> (m, 2) integer (row, col); may lie outside the grid."""
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        col = np.floor((xy[:, 0] - self.origin[0]) / self.resolution).astype(np.int64)
        row = np.floor((xy[:, 1] - self.origin[1]) / self.resolution).astype(np.int64)
        return np.stack([row, col], axis=1)

    def cell_centers(self, rows, cols) -> np.ndarray:
        x = self.origin[0] + (np.asarray(cols) + 0.5) * self.resolution
        y = self.origin[1] + (np.asarray(rows) + 0.5) * self.resolution
        return np.stack([x, y], axis=-1)


def require_grid(value, where: str) -> OccupancyGrid:
    """``value`` if it is an :class:`OccupancyGrid`; else a ValueError naming ``where`` (a map
    travels as the object, never as ``(data, origin, resolution)``)."""
    if not isinstance(value, OccupancyGrid):
        raise ValueError(f"{where}: the static map must be a fleetsim.core.occupancy.OccupancyGrid, "
                         f"got {type(value).__name__}")
    return value


def save_map(directory: str | Path, grid: OccupancyGrid) -> dict:
    """Write ``grid`` as :data:`MAP_FILE` in ``directory``; returns its manifest entry
    (``file``, ``sha256``, ``note``), which :func:`load_map` reads back."""
    path = Path(directory) / MAP_FILE
    np.savez_compressed(path, data=grid.data, origin=np.array(grid.origin), resolution=grid.resolution)
    return {"file": MAP_FILE, "sha256": hashlib.sha256(path.read_bytes()).hexdigest(), "note": MAP_NOTE}


def load_map(directory: str | Path, entry: dict | None) -> OccupancyGrid | None:
    """The map a manifest's ``map`` entry names in ``directory`` (None without an entry);
    FileNotFoundError naming the file if the entry's file is missing."""
    if not entry:
        return None
    path = Path(directory) / entry["file"]
    if not path.exists():
        raise FileNotFoundError(f"{path}: map listed in the manifest is missing")
    with np.load(path) as z:
        return OccupancyGrid(z["data"], float(z["resolution"]), tuple(z["origin"].tolist()))
