"""Exact 2D ray casting against segments and circles, compiled with numba.

Static geometry sits in a uniform grid (CSR cell lists) traversed per ray with the
Amanatides–Woo DDA, so the cost follows what a beam passes, not the size of the world.
A cell lists runs of consecutive segments of one object; a run of a small object (a
rack post, a pallet) sits behind the object's bounding circle, so a beam passing a
cell tests one circle per small object instead of its every edge. Moving geometry
(robots, carts, people) sits behind one bounding circle per object; before a sweep runs, each
scanner keeps only the movers within its range and lists, beam by beam, the movers whose
bounding circle the beam's direction can meet (their angular interval as seen from the
scanner, padded), so a beam tests the few movers it can hit and a fleet's cost grows with
its size, not its square. A beam meets the static geometry first and then only the movers
closer than the static hit. The culling is conservative: it drops only movers whose bounding
circle test would fail, in the same order, so it changes no range and no hit id. The result
equals the closest hit among all primitives — the tests compare it with pymunk's
``segment_query_first`` to 1e-6 m.

Every primitive belongs to an object id; object ids index ``heights`` (m), so a tilted
scan plane can pass over low objects and hit the floor (id :data:`FLOOR`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numba as nb
import numpy as np
from numba.core import cgutils, types
from numba.extending import intrinsic
from scipy import ndimage

from fleetsim.sim import castpool
from fleetsim.sim.ray_hits import hit_circle, hit_movers, hit_segment, mover_lists, visible

NO_HIT = -1
FLOOR = -2


@dataclass(frozen=True)
class StaticIndex:
    """Grid over the static primitives of a world (built once per world)."""

    segs: np.ndarray          # (n, 4) x1, y1, x2, y2
    seg_obj: np.ndarray       # (n,) int32 object id
    circles: np.ndarray       # (m, 3) cx, cy, r
    circ_obj: np.ndarray      # (m,) int32
    origin: np.ndarray        # (2,) lower-left corner of the grid
    cell: float               # cell edge (m)
    shape: tuple[int, int]    # (nx, ny)
    run_start: np.ndarray     # (nx*ny + 1,) CSR offsets into the runs of each cell
    run_segs: np.ndarray      # (runs, 2) [first, end) segments of a run (one object, consecutive)
    run_part: np.ndarray      # (runs,) the run's part (a stretch of one object's segments)
    part_bound: np.ndarray    # (parts, 3) bounding circle cx, cy, R of a part; R = inf: no culling
    circ_start: np.ndarray
    circ_items: np.ndarray
    skip: np.ndarray          # (nx*ny,) int32 Chebyshev distance (cells) to the nearest non-empty cell

    @classmethod
    def build(cls, segs, seg_obj, circles, circ_obj, cell: float = 1.0, margin: float = 1.0):
        segs = np.ascontiguousarray(np.asarray(segs, np.float64).reshape(-1, 4))
        circles = np.ascontiguousarray(np.asarray(circles, np.float64).reshape(-1, 3))
        pts = np.vstack([segs[:, :2], segs[:, 2:], circles[:, :2] - circles[:, 2:3],
                         circles[:, :2] + circles[:, 2:3], np.zeros((1, 2))])
        lo = pts.min(axis=0) - margin
        hi = pts.max(axis=0) + margin
        nx, ny = (int(v) for v in np.ceil((hi - lo) / cell))
        seg_cells = _segment_cells(segs, lo, cell, nx, ny)
        circ_cells = _circle_cells(circles, lo, cell, nx, ny)
        seg_obj = np.ascontiguousarray(np.asarray(seg_obj).reshape(-1), np.int32)
        seg_start, seg_items = _csr(seg_cells, nx * ny)
        part = np.concatenate([[0], np.cumsum(seg_obj[1:] != seg_obj[:-1])]).astype(np.int64)
        run_start, run_segs, run_part = _runs(seg_start, seg_items, part)
        circ_start, circ_items = _csr(circ_cells, nx * ny)
        occupied = ((np.diff(seg_start) > 0) | (np.diff(circ_start) > 0)).reshape(ny, nx)
        skip = ndimage.distance_transform_cdt(~occupied, metric="chessboard") if occupied.any() \
            else np.full((ny, nx), max(nx, ny))
        return cls(segs, seg_obj, circles, np.ascontiguousarray(circ_obj, np.int32), lo.astype(np.float64),
                   float(cell), (nx, ny), run_start, run_segs, run_part, _part_bounds(segs, part, cell),
                   circ_start, circ_items, np.ascontiguousarray(skip.ravel(), np.int32))


def _csr(pairs: np.ndarray, n_cells: int) -> tuple[np.ndarray, np.ndarray]:
    """(cell, item) pairs -> CSR (offsets, items sorted by cell)."""
    order = np.argsort(pairs[:, 0], kind="stable")
    cells, items = pairs[order, 0], pairs[order, 1]
    start = np.searchsorted(cells, np.arange(n_cells + 1)).astype(np.int64)
    return start, np.ascontiguousarray(items, np.int32)


def _runs(seg_start: np.ndarray, seg_items: np.ndarray, part: np.ndarray):
    """Each cell's segment list (ascending) as runs of consecutive segments of one part:
    ``(run_start (cells + 1,), run_segs (runs, 2) [first, end), run_part (runs,))``. The
    runs of a cell hold exactly its segments, in the same order."""
    new = np.ones(len(seg_items), bool)
    if len(seg_items):
        cont = (seg_items[1:] == seg_items[:-1] + 1) & (part[seg_items[1:]] == part[seg_items[:-1]])
        new[1:] = ~cont
        new[seg_start[:-1][np.diff(seg_start) > 0]] = True     # a run never crosses cells
    first = np.flatnonzero(new)
    ends = np.append(first[1:], len(seg_items))
    run_segs = np.stack([seg_items[first], seg_items[ends - 1] + 1], axis=1).astype(np.int64).reshape(-1, 2)
    run_start = np.searchsorted(first, seg_start).astype(np.int64)
    return run_start, np.ascontiguousarray(run_segs), np.ascontiguousarray(part[seg_items[first]], np.int64)


CULL_MAX_RADIUS_CELLS = 1.0   # parts whose bounding circle is wider than this are not culled


def _part_bounds(segs: np.ndarray, part: np.ndarray, cell: float) -> np.ndarray:
    """(parts, 3) bounding circle of each part's segments; radius inf (never culled) for
    parts larger than ``CULL_MAX_RADIUS_CELLS`` cells, where the circle would pass anyway.
    The radius is inflated by 1e-9 m (relative and absolute), far above rounding, so the
    culling never drops a segment a beam would hit."""
    n_parts = int(part[-1]) + 1 if len(part) else 0
    out = np.empty((n_parts, 3))
    ends = np.concatenate([segs[:, :2], segs[:, 2:]])
    owner = np.concatenate([part, part])
    for k in range(n_parts):
        pts = ends[owner == k]
        centre = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
        radius = float(np.max(np.hypot(*(pts - centre).T)))
        out[k] = (*centre, radius * (1 + 1e-9) + 1e-9 if radius <= CULL_MAX_RADIUS_CELLS * cell else np.inf)
    return out


def _segment_cells(segs, lo, cell, nx, ny) -> np.ndarray:
    """Every (cell, segment) pair whose closed cell square the segment touches (exact)."""
    out = []
    eps = 1e-9
    for k, (x1, y1, x2, y2) in enumerate(segs):
        i0 = int(np.floor((min(x1, x2) - lo[0]) / cell - eps))
        i1 = int(np.floor((max(x1, x2) - lo[0]) / cell + eps))
        j0 = int(np.floor((min(y1, y2) - lo[1]) / cell - eps))
        j1 = int(np.floor((max(y1, y2) - lo[1]) / cell + eps))
        ii, jj = np.meshgrid(np.arange(max(i0, 0), min(i1, nx - 1) + 1),
                             np.arange(max(j0, 0), min(j1, ny - 1) + 1), indexing="ij")
        ii, jj = ii.ravel(), jj.ravel()
        # The segment touches a box inside its bounding box iff the box corners are not
        # all strictly on one side of the segment's line.
        cx = lo[0] + (ii[:, None] + np.array([0, 1, 0, 1])) * cell
        cy = lo[1] + (jj[:, None] + np.array([0, 0, 1, 1])) * cell
        side = (x2 - x1) * (cy - y1) - (y2 - y1) * (cx - x1)
        tol = eps * cell * max(abs(x2 - x1) + abs(y2 - y1), 1.0)
        keep = ~(np.all(side > tol, axis=1) | np.all(side < -tol, axis=1))
        out.append(np.stack([jj[keep] * nx + ii[keep], np.full(keep.sum(), k)], axis=1))
    return np.vstack(out) if out else np.zeros((0, 2), np.int64)


def _circle_cells(circles, lo, cell, nx, ny) -> np.ndarray:
    out = []
    for k, (cx, cy, r) in enumerate(circles):
        i0, i1 = (int(np.floor((v - lo[0]) / cell)) for v in (cx - r, cx + r))
        j0, j1 = (int(np.floor((v - lo[1]) / cell)) for v in (cy - r, cy + r))
        ii, jj = np.meshgrid(np.arange(max(i0, 0), min(i1, nx - 1) + 1),
                             np.arange(max(j0, 0), min(j1, ny - 1) + 1), indexing="ij")
        cells = (jj * nx + ii).ravel()
        out.append(np.stack([cells, np.full(len(cells), k)], axis=1))
    return np.vstack(out) if out else np.zeros((0, 2), np.int64)


@dataclass
class DynamicGeometry:
    """World-frame primitives of the moving objects at one instant."""

    segs: np.ndarray       # (p, 4)
    circles: np.ndarray    # (q, 3)
    obj: np.ndarray        # (o,) int32 object id of each moving object
    bound: np.ndarray      # (o, 3) bounding circle cx, cy, R
    seg_range: np.ndarray  # (o, 2) [start, end) into segs
    circ_range: np.ndarray  # (o, 2) [start, end) into circles

    @classmethod
    def empty(cls):
        z = np.zeros
        return cls(z((0, 4)), z((0, 3)), z(0, np.int32), z((0, 3)), z((0, 2), np.int64), z((0, 2), np.int64))


def cast(index: StaticIndex, dyn: DynamicGeometry, heights: np.ndarray,
         ox, oy, angle, z0, slope, exclude, range_max: float):
    """Cast independent rays; returns ``(t, obj)`` arrays: distance to the first hit (inf
    if none within ``range_max``) and the hit object id (:data:`NO_HIT`, :data:`FLOOR`
    or >= 0).

    Parameters are per-ray arrays ``(R,)``: origin ``ox, oy`` (m, map frame), direction
    ``angle`` (rad), beam height at the origin ``z0`` (m) and its slope dz/dt (0 for a
    level scan plane), and the object id each ray must ignore (its own robot; -1 none).
    Each ray runs through the sweep kernel as a one-beam scanner.
    """
    ox, oy, angle, z0, slope = (np.asarray(v, np.float64).ravel() for v in (ox, oy, angle, z0, slope))
    n = len(ox)
    zeros = np.zeros(n)
    rays = _OneBeamSweeps(
        pose_start=np.column_stack([ox, oy, angle]), pose_end=np.column_stack([ox, oy, angle]),
        mount=np.column_stack([zeros, zeros, zeros, z0]),
        tilt=np.column_stack([-np.arctan(slope), zeros]),
        exclude=np.ascontiguousarray(exclude, np.int32).ravel(), beam_start=np.arange(n + 1, dtype=np.int64),
        angle_min=zeros, angle_inc=zeros, lag_frac=zeros, range_max=np.full(n, float(range_max)))
    return cast_sweeps(index, dyn, heights, rays)


@dataclass(frozen=True)
class _OneBeamSweeps:
    pose_start: np.ndarray
    pose_end: np.ndarray
    mount: np.ndarray
    tilt: np.ndarray
    exclude: np.ndarray
    beam_start: np.ndarray
    angle_min: np.ndarray
    angle_inc: np.ndarray
    lag_frac: np.ndarray
    range_max: np.ndarray


def cast_sweeps(index: StaticIndex, dyn: DynamicGeometry, heights: np.ndarray, rays, cull_movers: bool = True):
    """Cast whole scanner sweeps (a :class:`fleetsim.sim.scanner.Rays` batch); the beams are
    generated inside the kernel, the scanners shared among :mod:`fleetsim.sim.castpool`'s
    threads. Returns per-beam ``(t, obj)`` like :func:`cast`. ``cull_movers=False`` is the
    reference the culling is tested against (same results, bit for bit): every beam tests
    every mover's bounding circle, before the static geometry."""
    n = int(rays.beam_start[-1])
    t_out = np.empty(n)
    obj_out = np.empty(n, np.int32)
    heights = np.ascontiguousarray(heights, np.float64)

    next_scanner = np.zeros(1, np.int64)

    def part(_k: int, _parts: int, done: np.ndarray) -> None:
        _sweep_kernel(next_scanner, done, rays.pose_start, rays.pose_end, rays.mount, rays.tilt, rays.exclude,
                      rays.beam_start, rays.angle_min, rays.angle_inc, rays.lag_frac, rays.range_max,
                      index.segs, index.seg_obj, index.circles, index.circ_obj,
                      index.origin[0], index.origin[1], index.cell, index.shape[0], index.shape[1],
                      index.run_start, index.run_segs, index.run_part, index.part_bound,
                      index.circ_start, index.circ_items, index.skip,
                      dyn.segs, dyn.circles, dyn.obj, dyn.bound, dyn.seg_range, dyn.circ_range,
                      heights, cull_movers, t_out, obj_out)

    castpool.split_run(part, len(rays.exclude), n)
    return t_out, obj_out


@nb.njit(cache=True, inline="always", error_model="numpy")
def _enter_cell(t, ox, oy, dx, dy, gx0, gy0, cell, inv_cell, nx, ny):
    """Cell containing the ray point at ``t`` and the ray parameters of its next x / y
    cell boundaries."""
    ix = min(max(int(np.floor((ox + t * dx - gx0) * inv_cell)), 0), nx - 1)
    iy = min(max(int(np.floor((oy + t * dy - gy0) * inv_cell)), 0), ny - 1)
    if dx > 0.0:
        t_max_x = (gx0 + (ix + 1) * cell - ox) / dx
    elif dx < 0.0:
        t_max_x = (gx0 + ix * cell - ox) / dx
    else:
        t_max_x = np.inf
    if dy > 0.0:
        t_max_y = (gy0 + (iy + 1) * cell - oy) / dy
    elif dy < 0.0:
        t_max_y = (gy0 + iy * cell - oy) / dy
    else:
        t_max_y = np.inf
    return ix, iy, t_max_x, t_max_y


@intrinsic
def _take_next(typingctx, counter):
    """``counter[0]``'s value, incremented atomically (LLVM ``atomicrmw add``): threads
    sharing ``counter`` each get a different index."""
    def codegen(context, builder, signature, args):
        ary = context.make_array(signature.args[0])(context, builder, args[0])
        ptr = cgutils.get_item_pointer(context, builder, signature.args[0], ary,
                                       [context.get_constant(types.intp, 0)])
        return builder.atomic_rmw("add", ptr, context.get_constant(types.int64, 1), "monotonic")
    return types.int64(counter), codegen


@nb.njit(cache=True, nogil=True, error_model="numpy")
def _sweep_kernel(next_scanner, done, pose0, pose1, mount, tilt, excl, beam_start, angle_min, angle_inc, lag_frac,
                  range_max, segs, seg_obj, circles, circ_obj, gx0, gy0, cell, nx, ny,
                  run_start, run_segs, run_part, part_bound, circ_start, circ_items, skip,
                  dsegs, dcircles, dobj, dbound, dseg_range, dcirc_range,
                  heights, cull, t_out, obj_out):
    inv_cell = 1.0 / cell
    gx1 = gx0 + nx * cell
    gy1 = gy0 + ny * cell
    # This thread's scratch for the per-beam mover lists (allocated once per call).
    max_beams = 1
    for k in range(excl.shape[0]):
        max_beams = max(max_beams, beam_start[k + 1] - beam_start[k])
    ivl = np.empty((3 * dobj.shape[0], 3), np.int64)
    bcount = np.empty(max_beams + 1, np.int64)
    bfill = np.empty(max_beams, np.int64)
    entries = np.empty(8 * max_beams, np.int64)
    while True:                  # take the next scanner no thread has taken (castpool)
        sc = _take_next(next_scanner)
        if sc >= excl.shape[0]:
            break
        n = beam_start[sc + 1] - beam_start[sc]
        lag = lag_frac[sc]
        dyaw = (pose1[sc, 2] - pose0[sc, 2] + np.pi) % (2 * np.pi) - np.pi
        pitch = tilt[sc, 0]
        roll = tilt[sc, 1]
        z0 = mount[sc, 3]
        rmax = range_max[sc]
        ex = excl[sc]
        # Beam directions by rotation recurrence from angle_min (no per-beam trig);
        # the drift over 541 steps is ~1e-13.
        cl = np.cos(angle_min[sc])
        sl = np.sin(angle_min[sc])
        ci = np.cos(angle_inc[sc])
        si = np.sin(angle_inc[sc])
        # Sensor pose at the end of the sweep (reused for every beam when lag == 0).
        yaw = pose1[sc, 2]
        c = np.cos(yaw)
        s = np.sin(yaw)
        ox = pose1[sc, 0] + c * mount[sc, 0] - s * mount[sc, 1]
        oy = pose1[sc, 1] + s * mount[sc, 0] + c * mount[sc, 1]
        cm = np.cos(yaw + mount[sc, 2])
        sm = np.sin(yaw + mount[sc, 2])
        if lag > 0.0:        # the origin moves over the sweep: range test from the robot's centre
            reach = np.hypot(pose1[sc, 0] - pose0[sc, 0], pose1[sc, 1] - pose0[sc, 1]) + \
                np.hypot(mount[sc, 0], mount[sc, 1])
            entries = mover_lists(cull, False, pose1[sc, 0], pose1[sc, 1], 0.0, angle_inc[sc], n, rmax, reach, ex,
                                   dobj, dbound, ivl, bcount, bfill, entries)
        else:
            entries = mover_lists(cull, True, ox, oy, yaw + mount[sc, 2] + angle_min[sc], angle_inc[sc], n, rmax, 0.0,
                                   ex, dobj, dbound, ivl, bcount, bfill, entries)
        for i in range(n):
            if lag > 0.0:
                frac = 1.0 - (n - 1 - i) * lag
                yaw = pose0[sc, 2] + frac * dyaw
                c = np.cos(yaw)
                s = np.sin(yaw)
                ox = pose0[sc, 0] + frac * (pose1[sc, 0] - pose0[sc, 0]) + c * mount[sc, 0] - s * mount[sc, 1]
                oy = pose0[sc, 1] + frac * (pose1[sc, 1] - pose0[sc, 1]) + s * mount[sc, 0] + c * mount[sc, 1]
                cm = np.cos(yaw + mount[sc, 2])
                sm = np.sin(yaw + mount[sc, 2])
            dx = cm * cl - sm * sl
            dy = sm * cl + cm * sl
            if pitch != 0.0 or roll != 0.0:
                slope = np.tan(-pitch * cl + roll * sl)
            else:
                slope = 0.0
            j = beam_start[sc] + i
            cl, sl = cl * ci - sl * si, sl * ci + cl * si
            best = rmax
            best_obj = -1
            if slope < 0.0:
                t_floor = z0 / -slope
                if t_floor < best:
                    best = t_floor
                    best_obj = -2
            if not cull:      # the reference order: movers, then static geometry
                best, best_obj = hit_movers(ox, oy, dx, dy, z0, slope, bcount[i], bcount[i + 1], entries, dobj,
                                             dbound, dsegs, dcircles, dseg_range, dcirc_range, heights,
                                             best, best_obj, best)
            # ---- static geometry: DDA through the grid ----
            # Clip the ray to the grid box (slab method).
            t_enter = 0.0
            t_exit = best
            if dx != 0.0:
                ta = (gx0 - ox) / dx
                tb = (gx1 - ox) / dx
                t_enter = max(t_enter, min(ta, tb))
                t_exit = min(t_exit, max(ta, tb))
            elif ox < gx0 or ox > gx1:
                t_exit = -1.0
            if dy != 0.0:
                ta = (gy0 - oy) / dy
                tb = (gy1 - oy) / dy
                t_enter = max(t_enter, min(ta, tb))
                t_exit = min(t_exit, max(ta, tb))
            elif oy < gy0 or oy > gy1:
                t_exit = -1.0
            if t_enter <= t_exit:
                step_x = 1 if dx > 0.0 else -1
                step_y = 1 if dy > 0.0 else -1
                t_delta_x = cell / abs(dx) if dx != 0.0 else np.inf
                t_delta_y = cell / abs(dy) if dy != 0.0 else np.inf
                t_cur = t_enter
                ix, iy, t_max_x, t_max_y = _enter_cell(t_cur, ox, oy, dx, dy, gx0, gy0, cell, inv_cell, nx, ny)
                while True:
                    c = iy * nx + ix
                    jump = skip[c]
                    if jump > 1:
                        # Empty-space skipping: every cell within (jump - 1) cells
                        # (Chebyshev) is empty, so the ray may advance that far at once.
                        t_cur += (jump - 1) * cell
                        if t_cur >= best or t_cur >= t_exit:
                            break
                        ix, iy, t_max_x, t_max_y = _enter_cell(t_cur, ox, oy, dx, dy, gx0, gy0, cell,
                                                               inv_cell, nx, ny)
                        continue
                    for q in range(run_start[c], run_start[c + 1]):
                        pt = run_part[q]
                        if part_bound[pt, 2] < np.inf:
                            fx = ox - part_bound[pt, 0]
                            fy = oy - part_bound[pt, 1]
                            b = fx * dx + fy * dy
                            disc = b * b - (fx * fx + fy * fy - part_bound[pt, 2] * part_bound[pt, 2])
                            if disc < 0.0 or -b - np.sqrt(disc) > best:
                                continue
                        for k in range(run_segs[q, 0], run_segs[q, 1]):
                            t = hit_segment(ox, oy, dx, dy, segs[k, 0], segs[k, 1], segs[k, 2], segs[k, 3], best)
                            if t < best and visible(t, z0, slope, heights[seg_obj[k]]):
                                best = t
                                best_obj = seg_obj[k]
                    for q in range(circ_start[c], circ_start[c + 1]):
                        k = circ_items[q]
                        t = hit_circle(ox, oy, dx, dy, circles[k, 0], circles[k, 1], circles[k, 2])
                        if t < best and visible(t, z0, slope, heights[circ_obj[k]]):
                            best = t
                            best_obj = circ_obj[k]
                    if t_max_x < t_max_y:
                        t_cur = t_max_x
                        if best <= t_cur:
                            break
                        ix += step_x
                        t_max_x += t_delta_x
                        if ix < 0 or ix >= nx:
                            break
                    else:
                        t_cur = t_max_y
                        if best <= t_cur:
                            break
                        iy += step_y
                        t_max_y += t_delta_y
                        if iy < 0 or iy >= ny:
                            break
            if cull:
                # Movers after the static geometry, so the static hit bounds their tests.
                # A mover at exactly the static hit's distance wins, as in the reference
                # order (movers first, static hits only if strictly closer).
                bound = np.nextafter(best, np.inf) if best_obj >= 0 else best
                best, best_obj = hit_movers(ox, oy, dx, dy, z0, slope, bcount[i], bcount[i + 1], entries, dobj,
                                             dbound, dsegs, dcircles, dseg_range, dcirc_range, heights,
                                             best, best_obj, bound)
            if best_obj == -1:
                best = np.inf
            t_out[j] = best
            obj_out[j] = best_obj
    done[0] = 1      # read by the thread waiting for this part (castpool)
