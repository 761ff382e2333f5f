"""numba kernels behind :class:`~fleetsim.autopilot.planning.GridPlanner`: A*, line of sight, shortcutting.

They work on a planning map given as a C-contiguous ``(rows, cols)`` ``uint8`` array
(1 = blocked), in two kinds of grid coordinates:

* **flat cell indices** ``row * cols + col`` -- what :func:`astar` takes and returns;
* **continuous cell units** ``(u, v) = (col, row)``, where cell ``(row, col)`` covers
  ``[col, col+1) x [row, row+1)`` -- what :func:`segment_clear` and :func:`shortcut_path`
  take. :class:`~fleetsim.autopilot.planning.GridPlanner` converts map-frame metres to and from both.

:func:`astar` is 8-connected A* with the octile heuristic and an indexed binary heap
(``_sift_up`` / ``_sift_down``, decrease-key in place); :func:`segment_clear` is a
supercover grid traversal; :func:`shortcut_path` keeps the waypoints of a cell path that
see each other. They are compiled with numba (``cache=True``) because a query visits up to
every cell of the map, far too many for a Python loop; each call allocates its own arrays,
so they are safe to call from several threads.
"""
from __future__ import annotations

import math

import numba as nb
import numpy as np

SQRT2 = math.sqrt(2.0)
_TIE_EPS = 1e-9       # cells; f-values closer than this count as equal
_VERTEX_EPS = 1e-9   # segment parameter; line of sight this close to a vertex checks both sides


@nb.njit(cache=True, inline="always")
def _before(fa, ga, fb, gb):
    """Heap order: smaller f first, then larger g. Preferring deeper nodes cuts down
    the expansions on plateaus of equal f."""
    return fa < fb - _TIE_EPS or (fa <= fb + _TIE_EPS and ga > gb)


@nb.njit(cache=True, inline="always")
def _put(hf, hg, hn, pos, i, f, g, node):
    """Write the entry (f, g, node) into heap slot ``i`` and record where ``node`` is."""
    hf[i], hg[i], hn[i] = f, g, node
    pos[node] = i


@nb.njit(cache=True)
def _sift_up(hf, hg, hn, pos, i, f, g, node):
    """Place ``node`` with key (f, g) at heap slot ``i`` or above it. This is used for
    both insertion and decrease-key."""
    while i > 0:
        up = (i - 1) >> 1
        if not _before(f, g, hf[up], hg[up]):
            break
        _put(hf, hg, hn, pos, i, hf[up], hg[up], hn[up])
        i = up
    _put(hf, hg, hn, pos, i, f, g, node)


@nb.njit(cache=True)
def _sift_down(hf, hg, hn, pos, size):
    """Refill the root after a pop. The entry at slot ``size`` (the old last one) goes
    down from the root."""
    f, g, node = hf[size], hg[size], hn[size]
    i = 0
    while True:
        best = 2 * i + 1
        if best >= size:
            break
        if best + 1 < size and _before(hf[best + 1], hg[best + 1], hf[best], hg[best]):
            best += 1
        if not _before(hf[best], hg[best], f, g):
            break
        _put(hf, hg, hn, pos, i, hf[best], hg[best], hn[best])
        i = best
    _put(hf, hg, hn, pos, i, f, g, node)


@nb.njit(cache=True, inline="always")
def _octile(r, c, gr, gc):
    dr, dc = abs(r - gr), abs(c - gc)
    return max(dr, dc) + (SQRT2 - 1.0) * min(dr, dc)


@nb.njit(cache=True)
def astar(blocked, start, goal):
    """8-connected A* on a (rows, cols) uint8 map (1 = blocked) between flat cell indices.

    Step costs are 1 and sqrt 2 cells. A diagonal step needs both side cells free. The
    heap stores its keys next to the node ids, which makes it about twice as fast as
    looking them up per node. Because the octile heuristic is consistent, no node is
    expanded twice, and the result is an exact shortest path of the grid graph.

    Returns
    -------
    np.ndarray, (k,) int64
        Flat cell indices from start to goal, both included. The array is empty when
        the goal cannot be reached.
    """
    rows, cols = blocked.shape
    n = rows * cols
    state = np.zeros(n, np.uint8)          # 0 unseen, 1 open, 2 closed
    g = np.empty(n, np.float64)            # cost from start in cells (valid if state > 0)
    parent = np.empty(n, np.int32)
    pos = np.empty(n, np.int32)            # heap slot of each open node
    hf, hg, hn = np.empty(n, np.float64), np.empty(n, np.float64), np.empty(n, np.int32)
    dr = np.array([-1, 1, 0, 0, -1, -1, 1, 1])
    dc = np.array([0, 0, -1, 1, -1, 1, -1, 1])
    gr, gc = goal // cols, goal % cols
    g[start], parent[start], state[start] = 0.0, -1, 1
    _sift_up(hf, hg, hn, pos, 0, _octile(start // cols, start % cols, gr, gc), 0.0, start)
    size = 1
    while size > 0:
        cur = hn[0]
        size -= 1
        if size > 0:
            _sift_down(hf, hg, hn, pos, size)
        state[cur] = 2
        if cur == goal:
            return _trace(parent, goal)
        r, c = cur // cols, cur % cols
        for k in range(8):
            nr, nc = r + dr[k], c + dc[k]
            if nr < 0 or nr >= rows or nc < 0 or nc >= cols or blocked[nr, nc]:
                continue
            if k >= 4 and (blocked[nr, c] or blocked[r, nc]):
                continue  # no squeezing between two blocked corners
            nxt = nr * cols + nc
            seen = state[nxt]
            cand = g[cur] + (SQRT2 if k >= 4 else 1.0)
            if seen == 2 or (seen == 1 and cand >= g[nxt]):
                continue
            g[nxt], parent[nxt] = cand, cur
            slot = size if seen == 0 else pos[nxt]
            if seen == 0:
                state[nxt] = 1
                size += 1
            _sift_up(hf, hg, hn, pos, slot, cand + _octile(nr, nc, gr, gc), cand, nxt)
    return np.empty(0, np.int64)


@nb.njit(cache=True)
def _trace(parent, goal):
    """Follow parent links back from ``goal``. Returns the (k,) int64 chain in order
    from the start."""
    count = 1
    node = goal
    while parent[node] >= 0:
        node = parent[node]
        count += 1
    path = np.empty(count, np.int64)
    node = goal
    for i in range(count - 1, -1, -1):
        path[i] = node
        node = parent[node]
    return path


@nb.njit(cache=True)
def _cell_free(blocked, row, col):
    rows, cols = blocked.shape
    return 0 <= row < rows and 0 <= col < cols and blocked[row, col] == 0


@nb.njit(cache=True)
def segment_clear(blocked, u0, v0, u1, v1, skip_first):
    """Whether every cell that the segment (u0, v0)-(u1, v1) touches is free.

    Coordinates are continuous cell units, ``u`` = column and ``v`` = row, and cell
    ``(row, col)`` covers ``[col, col+1) x [row, row+1)``. This is an Amanatides–Woo
    traversal made into a supercover: when the segment passes through a grid vertex, or
    within rounding of one (``_VERTEX_EPS`` in segment parameter), both side cells are
    checked too. With ``skip_first`` the start cell itself is not checked.
    """
    col, row = int(math.floor(u0)), int(math.floor(v0))
    du, dv = u1 - u0, v1 - v0
    su = 1 if du > 0 else (-1 if du < 0 else 0)
    sv = 1 if dv > 0 else (-1 if dv < 0 else 0)
    inf = np.inf
    t_du = abs(1.0 / du) if su != 0 else inf
    t_dv = abs(1.0 / dv) if sv != 0 else inf
    if su > 0:
        t_u = (col + 1 - u0) / du
    elif su < 0:
        t_u = (u0 - col) / -du
    else:
        t_u = inf
    if sv > 0:
        t_v = (row + 1 - v0) / dv
    elif sv < 0:
        t_v = (v0 - row) / -dv
    else:
        t_v = inf
    if not skip_first and not _cell_free(blocked, row, col):
        return False
    while min(t_u, t_v) <= 1.0:
        if t_u < t_v - _VERTEX_EPS:
            col += su
            t_u += t_du
        elif t_v < t_u - _VERTEX_EPS:
            row += sv
            t_v += t_dv
        else:  # through (or within rounding of) a vertex: both side cells touch it
            if not _cell_free(blocked, row, col + su) or not _cell_free(blocked, row + sv, col):
                return False
            col += su
            row += sv
            t_u += t_du
            t_v += t_dv
        if not _cell_free(blocked, row, col):
            return False
    return True


@nb.njit(cache=True, inline="always")
def _sees(blocked, uv, i, j):
    return segment_clear(blocked, uv[i, 0], uv[i, 1], uv[j, 0], uv[j, 1], False)


@nb.njit(cache=True)
def shortcut_path(blocked, uv):
    """Line-of-sight shortcutting of a polyline given in (n, 2) cell coordinates.

    From each anchor the method gallops along the path (anchor + 2, 4, 8, ...) while the
    straight segment stays clear, then bisects to the last clear point and makes it the
    next anchor. This costs O(L log L) per anchor instead of the O(L^2) of a linear scan.
    Every kept segment is checked, so the result is as safe as the input. Visibility
    along a path is not always monotone, so the waypoint it finds may occasionally be
    nearer than the furthest visible one. Consecutive points must see each other, which
    holds for 8-connected cell paths without corner cutting.

    Returns
    -------
    np.ndarray, (m,) int64
        Indices of the kept points, the first and the last included.
    """
    n = uv.shape[0]
    keep = np.empty(n, np.int64)
    keep[0] = 0
    m = 1
    anchor = 0
    while anchor < n - 1:
        lo, hi, step = anchor + 1, n, 2      # lo is visible; hi is not (n: unknown)
        while lo < n - 1:
            j = min(anchor + step, n - 1)
            if _sees(blocked, uv, anchor, j):
                lo = j
                step *= 2
            else:
                hi = j
                break
        while hi < n and hi - lo > 1:
            mid = (lo + hi) // 2
            if _sees(blocked, uv, anchor, mid):
                lo = mid
            else:
                hi = mid
        keep[m] = lo
        m += 1
        anchor = lo
    return keep[:m]
