"""ROS ``map_server`` maps (YAML + image) read back, and turned into world geometry.

:func:`load_ros_map` reads a map the way ROS 1 ``map_server`` (noetic, ``image_loader.cpp``)
does. A pixel's value ``v`` is the mean of its channels (in ``scale`` and ``raw`` mode without
the alpha channel; ``trinary`` averages alpha in, as ROS does), ``v -> 255 - v`` with
``negate: 1``, and ``p = (255 - v) / 255`` is its occupancy probability:

- ``trinary`` (default): ``p > occupied_thresh`` occupied (100), ``p < free_thresh`` free (0),
  else unknown (-1);
- ``scale``: as trinary, but in between ``int(99 * (p - free) / (occupied - free))``, and
  unknown only where the pixel is fully transparent;
- ``raw``: ``v`` itself (0..100; 255 is unknown, -1).

The rules are applied exactly as ROS applies them, including the ``free_thresh`` quirk: an
unknown pixel (205) has ``p = 50/255 = 0.196``, so a map whose ``free_thresh`` exceeds that
loads its unknown cells as free (ROS does the same). :func:`map_world` then turns a grid
into a :class:`~fleetsim.worlds.spec.WorldSpec`: occupied cells merge into boxes (turned by the map's
yaw when ``origin`` has one), and every large free region becomes a room (goal region).
Rasterising the result at the map's resolution gives back the same occupied cells.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml
from PIL import Image, UnidentifiedImageError
from scipy import ndimage

from fleetsim.core.occupancy import FREE, OccupancyGrid, OCCUPIED, UNKNOWN
from fleetsim.worlds.spec import THEMES, Box, MapError, Room, WorldSpec

MODES = ("trinary", "scale", "raw")
_REQUIRED = ("image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh")
_OPTIONAL = ("mode",)
ROOM_BLOCK_M = 0.25     # rooms are traced on blocks this size that are entirely free
MIN_ROOM_AREA_M2 = 1.0  # smaller free regions give no room
WALL_HEIGHT_M = 2.0     # imported geometry is as tall as walls (a tilted scan plane sees it)
_SHRINK = 0.01          # boxes stop this fraction of a cell short of cell edges (see map_world)


@dataclass(frozen=True)
class RosMap:
    """A loaded map_server map: ``grid`` (rows bottom-up, ``origin`` the (x, y) of the
    lower-left corner in ``map``), the map's ``yaw`` about that corner (rad) and ``source``."""

    grid: OccupancyGrid
    yaw: float
    source: str

    def cell_centers(self, rows, cols) -> np.ndarray:
        """(m, 2) map-frame centres of cells ``(rows, cols)``, the map's yaw applied."""
        return self.to_map(self.grid.cell_centers(rows, cols) - np.asarray(self.grid.origin))

    def to_map(self, local: np.ndarray) -> np.ndarray:
        """Points ``(..., 2)`` in the grid frame (from the lower-left corner, x along
        columns) -> ``map``."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        local = np.asarray(local, float)
        return np.stack([c * local[..., 0] - s * local[..., 1], s * local[..., 0] + c * local[..., 1]],
                        axis=-1) + np.asarray(self.grid.origin)


def load_ros_map(yaml_path: str | Path) -> RosMap:
    """Read a map_server YAML and its image into an occupancy grid (see the module docstring).

    Raises :class:`MapError` naming the file and the problem for missing or unknown keys,
    bad values, an unreadable image and (``raw`` mode) pixel values outside 0..100 and 255.
    """
    path = Path(yaml_path)
    meta = _read_meta(path)
    src = str(path)
    img_path = Path(meta["image"]) if Path(meta["image"]).is_absolute() else path.parent / meta["image"]
    mode, occ_th, free_th = meta["mode"], meta["occupied_thresh"], meta["free_thresh"]
    channels, has_alpha = _read_image(img_path, src)
    color = channels[..., :-1] if has_alpha and mode != "trinary" else channels
    value = color.mean(axis=-1)
    if meta["negate"]:
        value = 255.0 - value
    if mode == "raw":
        value = np.trunc(value)
        bad = (value > 100) & (value != 255)
        if bad.any():
            raise MapError(f"{src}: raw mode: {int(bad.sum())} pixels of {img_path.name} are neither "
                           f"0..100 nor 255 (first value {int(value[bad][0])})")
        data = np.where(value == 255, UNKNOWN, value).astype(np.int8)
    else:
        p = (255.0 - value) / 255.0
        data = np.full(value.shape, UNKNOWN, np.int8)
        if mode == "scale":
            opaque = channels[..., -1] > 0 if has_alpha else np.ones(value.shape, bool)
            ratio = np.clip((p[opaque] - free_th) / (occ_th - free_th), 0.0, 1.0)   # cells outside get 0 / 100 below
            data[opaque] = np.trunc(99 * ratio).astype(np.int8)
        data[p > occ_th] = OCCUPIED
        data[p < free_th] = FREE
    grid = OccupancyGrid(data[::-1].copy(), meta["resolution"], tuple(meta["origin"][:2]))  # image rows top-down
    return RosMap(grid, meta["origin"][2], src)


def _read_meta(path: Path) -> dict:
    try:
        meta = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise MapError(f"{path}: no such map file") from None
    except yaml.YAMLError as err:
        raise MapError(f"{path}: not valid YAML: {err}") from None
    if not isinstance(meta, dict):
        raise MapError(f"{path}: a map_server YAML must be a mapping, got {type(meta).__name__}")
    missing = [k for k in _REQUIRED if k not in meta]
    unknown = sorted(set(meta) - set(_REQUIRED) - set(_OPTIONAL))
    if missing or unknown:
        raise MapError(f"{path}: " + "; ".join(([f"missing key(s) {missing}"] if missing else []) +
                                               ([f"unknown key(s) {unknown}"] if unknown else [])) +
                       f"; map_server keys: {', '.join(_REQUIRED + _OPTIONAL)}")
    out = {"image": str(meta["image"]), "mode": meta.get("mode", "trinary")}
    if out["mode"] not in MODES:
        raise MapError(f"{path}: mode {out['mode']!r}; map_server modes: {', '.join(MODES)}")
    for key in ("resolution", "occupied_thresh", "free_thresh"):
        v = meta[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise MapError(f"{path}: {key!r} must be a finite number, got {v!r}")
        out[key] = float(v)
    if not out["resolution"] > 0:
        raise MapError(f"{path}: 'resolution' must be > 0, got {out['resolution']!r}")
    if not 0 <= out["free_thresh"] < out["occupied_thresh"] <= 1:
        raise MapError(f"{path}: need 0 <= free_thresh < occupied_thresh <= 1, got "
                       f"{out['free_thresh']!r} and {out['occupied_thresh']!r}")
    origin = meta["origin"]
    if not (isinstance(origin, list) and len(origin) == 3 and
            all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in origin)):
        raise MapError(f"{path}: 'origin' must be [x, y, yaw] (3 finite numbers), got {origin!r}")
    out["origin"] = [float(v) for v in origin]
    if meta["negate"] not in (0, 1):     # also True / False
        raise MapError(f"{path}: 'negate' must be 0 or 1, got {meta['negate']!r}")
    out["negate"] = bool(meta["negate"])
    return out


def _read_image(path: Path, src: str) -> tuple[np.ndarray, bool]:
    """Pixel channels ``(rows, cols, channels)`` as float, and whether the last is alpha."""
    try:
        img = Image.open(path)
        img.load()
    except FileNotFoundError:
        raise MapError(f"{src}: image {str(path)!r} does not exist") from None
    except (UnidentifiedImageError, OSError) as err:
        raise MapError(f"{src}: cannot read image {str(path)!r}: {err}") from None
    if img.mode == "P":
        img = img.convert("RGBA")
    elif img.mode == "1":
        img = img.convert("L")
    if img.mode not in ("L", "LA", "RGB", "RGBA"):
        raise MapError(f"{src}: image {path.name}: unsupported pixel mode {img.mode!r} "
                       "(map_server reads 8-bit gray, gray+alpha, RGB or RGBA)")
    a = np.asarray(img, np.float64)
    return (a[..., None] if a.ndim == 2 else a), img.mode in ("LA", "RGBA")


def map_world(ros_map: RosMap, name: str, theme: str = "machine_room",
              room_block_m: float = ROOM_BLOCK_M, min_room_area_m2: float = MIN_ROOM_AREA_M2) -> WorldSpec:
    """World geometry from a map: occupied cells as boxes, large free regions as rooms.

    Occupied cells (value 100) merge into rectangles: maximal runs along each row, then
    identical runs of consecutive rows. Each rectangle becomes a :class:`Box` of kind
    ``wall`` that stops 1 % of a cell short of the cell edges, so :func:`raster.rasterize`
    at the map's resolution marks exactly these cells again (a box edge lying on a cell
    edge would also mark the neighbour). Rooms: blocks of ``room_block_m`` (rounded to whole
    cells) whose cells are all free, grouped into 4-connected regions of at least
    ``min_room_area_m2``, holes filled; each region's outline is one room (theme
    ``theme``, names ``room_0``, ... by decreasing area). Unknown and intermediate cells
    become neither. Raises :class:`MapError` if no free region is large enough.
    """
    if theme not in THEMES:
        raise MapError(f"{ros_map.source}: unknown theme {theme!r}; known: {', '.join(THEMES)}")
    grid = ros_map.grid
    res = grid.resolution
    boxes = []
    for r0, r1, c0, c1 in _rectangles(grid.data == OCCUPIED):
        lo = np.array([c0 + _SHRINK, r0 + _SHRINK]) * res
        hi = np.array([c1 + 1 - _SHRINK, r1 + 1 - _SHRINK]) * res
        center = ros_map.to_map(0.5 * (lo + hi))
        boxes.append(Box((float(center[0]), float(center[1])), (float(hi[0] - lo[0]), float(hi[1] - lo[1])),
                         ros_map.yaw, kind="wall", height_m=WALL_HEIGHT_M))
    rooms = _rooms(ros_map, theme, room_block_m, min_room_area_m2)
    if not rooms:
        raise MapError(f"{ros_map.source}: no free region of at least {min_room_area_m2} m² "
                       f"(in {room_block_m} m blocks of free cells) to make a room of")
    return WorldSpec(name=name, rooms=tuple(rooms), obstacles=tuple(boxes),
                     description=f"imported from ROS map {ros_map.source}", source=ros_map.source)


def import_ros_map(yaml_path: str | Path, name: str | None = None, **kwargs) -> WorldSpec:
    """:func:`load_ros_map` then :func:`map_world` (``name``: default the file's stem)."""
    return map_world(load_ros_map(yaml_path), name or Path(yaml_path).stem, **kwargs)


def _rectangles(mask: np.ndarray) -> list[tuple[int, int, int, int]]:
    """Cover ``mask`` with disjoint rectangles ``(row0, row1, col0, col1)`` (inclusive):
    maximal runs per row, merged with the identical run of the row below."""
    open_runs: dict[tuple[int, int], int] = {}   # (c0, c1) -> first row
    out = []
    padded = np.zeros(mask.shape[1] + 2, bool)
    for r in range(mask.shape[0] + 1):
        runs = set()
        if r < mask.shape[0]:
            padded[1:-1] = mask[r]
            edges = np.flatnonzero(np.diff(padded.astype(np.int8)))
            runs = {(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2])}
        for run in [k for k in open_runs if k not in runs]:
            out.append((open_runs.pop(run), r - 1, *run))
        for run in runs:
            open_runs.setdefault(run, r)
    return out


def _rooms(ros_map: RosMap, theme: str, block_m: float, min_area_m2: float) -> list[Room]:
    grid = ros_map.grid
    k = max(1, int(round(block_m / grid.resolution)))
    rows, cols = grid.shape[0] // k, grid.shape[1] // k
    free = grid.data[:rows * k, :cols * k] == FREE
    blocks = free.reshape(rows, k, cols, k).all(axis=(1, 3))
    labels, n = ndimage.label(blocks)           # 4-connected
    block_area = (k * grid.resolution) ** 2
    regions = []
    for i in range(1, n + 1):
        region = ndimage.binary_fill_holes(labels == i)
        if region.sum() * block_area >= min_area_m2:
            regions.append(region)
    regions.sort(key=lambda m: -int(m.sum()))
    rooms = []
    for j, region in enumerate(regions):
        outline = _outline(region) * (k * grid.resolution)
        pts = ros_map.to_map(outline)
        rooms.append(Room(f"room_{j}", theme, tuple((float(x), float(y)) for x, y in pts)))
    return rooms


def _outline(region: np.ndarray) -> np.ndarray:
    """Outer boundary of a 4-connected, hole-free cell region as a counter-clockwise
    rectilinear polygon ``(n, 2)`` of corner coordinates (x = column, y = row).

    Filling holes with 4-connected background leaves no two cells of the region touching
    only at a corner, so every boundary corner has exactly one outgoing boundary edge."""
    pad = np.pad(region, 1)
    nxt: dict[tuple[int, int], tuple[int, int]] = {}
    rr, cc = np.nonzero(region)
    for r, c in zip(rr.tolist(), cc.tolist()):
        pr, pc = r + 1, c + 1
        # Directed edges with the region on the left (counter-clockwise around cells).
        if not pad[pr - 1, pc]:
            nxt[(c, r)] = (c + 1, r)            # bottom edge, left to right
        if not pad[pr, pc + 1]:
            nxt[(c + 1, r)] = (c + 1, r + 1)    # right edge, upwards
        if not pad[pr + 1, pc]:
            nxt[(c + 1, r + 1)] = (c, r + 1)    # top edge, right to left
        if not pad[pr, pc - 1]:
            nxt[(c, r + 1)] = (c, r)            # left edge, downwards
    start = min(nxt)
    pts = [start]
    p = nxt[start]
    while p != start:
        pts.append(p)
        p = nxt[p]
    pts = np.array(pts, float)
    prev, after = np.roll(pts, 1, axis=0), np.roll(pts, -1, axis=0)
    turn = (pts[:, 0] - prev[:, 0]) * (after[:, 1] - pts[:, 1]) - (pts[:, 1] - prev[:, 1]) * (after[:, 0] - pts[:, 0])
    return pts[turn != 0]                       # corners only
