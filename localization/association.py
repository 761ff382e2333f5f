"""Landmark association of the EKF (:class:`fleetsim.localization.ekf.PoseEKF`): each scan
feature paired with the map landmark of smallest Mahalanobis distance inside the χ² gate,
ambiguous and duplicate pairs dropped; candidates come from a uniform grid over the
landmarks."""
from __future__ import annotations

import numba as nb
import numpy as np

from fleetsim.localization.ekf_kernels import _block_diag, _range_bearing


_OK, _GATED, _AMBIGUOUS = 0, 1, 2
LANDMARK_CELL_M = 2.0       # cell of the landmark grid that finds association candidates
_BRUTE_FORCE_CELLS = 64     # a search window of more cells tests every landmark instead


def _landmark_grid(lm_xy: np.ndarray):
    """Landmark indices bucketed in a uniform grid: (origin (2,), cell size, nx, ny, CSR
    offsets (nx*ny + 1,), indices ascending within each cell)."""
    lo = lm_xy.min(axis=0) if len(lm_xy) else np.zeros(2)
    n = np.floor((lm_xy.max(axis=0) - lo) / LANDMARK_CELL_M).astype(np.int64) + 1 if len(lm_xy) \
        else np.ones(2, np.int64)
    ij = np.floor((lm_xy - lo) / LANDMARK_CELL_M).astype(np.int64)
    cells = np.minimum(ij[:, 1], n[1] - 1) * n[0] + np.minimum(ij[:, 0], n[0] - 1)
    order = np.argsort(cells, kind="stable")
    start = np.searchsorted(cells[order], np.arange(n[0] * n[1] + 1)).astype(np.int64)
    return np.ascontiguousarray(lo, np.float64), LANDMARK_CELL_M, int(n[0]), int(n[1]), start, order.astype(np.int64)


@nb.njit(cache=True)
def _candidates(gx, gy, radius, origin, cell, nx, ny, start, items, out):
    """Ascending indices of the landmarks in the grid cells that meet the square of
    half-width ``radius`` (padded against rounding) around (gx, gy), written to ``out``;
    returns their count, or -1 if the window spans more than ``_BRUTE_FORCE_CELLS`` cells."""
    pad = radius + 1e-6 * (1.0 + radius)
    i0 = max(int(np.floor((gx - pad - origin[0]) / cell)), 0)
    i1 = min(int(np.floor((gx + pad - origin[0]) / cell)), nx - 1)
    j0 = max(int(np.floor((gy - pad - origin[1]) / cell)), 0)
    j1 = min(int(np.floor((gy + pad - origin[1]) / cell)), ny - 1)
    if (i1 - i0 + 1) * (j1 - j0 + 1) > _BRUTE_FORCE_CELLS:
        return -1
    n = 0
    for j in range(j0, j1 + 1):
        for i in range(i0, i1 + 1):
            c = j * nx + i
            for q in range(start[c], start[c + 1]):
                v = items[q]              # insertion sort: the window holds a few dozen at most
                k = n
                while k > 0 and out[k - 1] > v:
                    out[k] = out[k - 1]
                    k -= 1
                out[k] = v
                n += 1
    return n


@nb.njit(cache=True)
def _match(x, P, fxy, fcov, fkind, lm_xy, lm_kind, g_origin, g_cell, g_nx, g_ny, g_start, g_items,
           gate, margin, max_range, max_features):
    """Features -> the stacked update's inputs, in one compiled call.

    The features within ``max_range`` (at most ``max_features``, the closest: they carry
    the most information) are associated by Mahalanobis nearest neighbour over all
    landmarks of the feature's kind within a Euclidean pre-filter radius; a landmark
    claimed twice goes to the closer feature. Returns (pairs (k, 2) feature -> landmark,
    gated-out count, ambiguous count, z (2k,), block-diagonal R (2k, 2k), landmarks (k, 2)).
    """
    z_all, R_all = _range_bearing(fxy, fcov)
    use = np.flatnonzero(z_all[:, 0] <= max_range)
    if use.shape[0] > max_features:
        use = np.sort(use[np.argsort(z_all[use, 0], kind="mergesort")[:max_features]])
    best_l, best_d2, status = _associate_kernel(x, P, fxy[use], fkind[use], z_all[use], R_all[use],
                                                lm_xy, lm_kind, g_origin, g_cell, g_nx, g_ny, g_start, g_items,
                                                gate, margin)
    pairs, duplicates = _unique_pairs(use, best_l, best_d2, status)
    gated = np.sum(status == _GATED)
    ambiguous = np.sum(status == _AMBIGUOUS) + duplicates
    fi = pairs[:, 0]
    z = np.empty(2 * fi.shape[0])
    lm = np.empty((fi.shape[0], 2))
    for k in range(fi.shape[0]):
        z[2 * k], z[2 * k + 1] = z_all[fi[k], 0], z_all[fi[k], 1]
        lm[k] = lm_xy[pairs[k, 1]]
    return pairs, gated, ambiguous, z, _block_diag(R_all[fi]), lm


@nb.njit(cache=True)
def _unique_pairs(candidates, best_l, best_d2, status):
    """Accepted (feature, landmark) pairs, a landmark going to its closest feature (by
    d², ties by feature order); returns (pairs sorted by feature, duplicates dropped)."""
    ok = np.flatnonzero(status == _OK)
    order = ok[np.argsort(best_d2[ok], kind="mergesort")]
    taken = np.zeros(order.shape[0], np.int64)
    n = 0
    dup = 0
    for k in order:
        lm = best_l[k]
        seen = False
        for j in range(n):
            if best_l[taken[j]] == lm:
                seen = True
                break
        if seen:
            dup += 1
        else:
            taken[n] = k
            n += 1
    keep = np.sort(taken[:n])
    pairs = np.empty((n, 2), np.int64)
    for j in range(n):
        pairs[j, 0] = candidates[keep[j]]
        pairs[j, 1] = best_l[keep[j]]
    return pairs, dup


@nb.njit(cache=True)
def _associate_kernel(x, P, fxy, fkind, z, R, lm_xy, lm_kind, g_origin, g_cell, g_nx, g_ny, g_start, g_items,
                      gate, margin):
    """Per feature: the landmark of least d² (range-bearing innovation against S = H P H^T
    + R), its d², and whether it is accepted, gated out or ambiguous (runner-up within
    ``margin``). Landmarks are visited in index order (ties go to the lower index); the
    grid (:func:`_landmark_grid`) only skips those outside the pre-filter radius."""
    m = fxy.shape[0]
    best_l = np.full(m, -1, np.int64)
    best_d2 = np.full(m, np.inf)
    status = np.full(m, _GATED, np.int64)
    c, s = np.cos(x[2]), np.sin(x[2])
    near = np.empty(lm_xy.shape[0], np.int64)
    for i in range(m):
        gx = x[0] + c * fxy[i, 0] - s * fxy[i, 1]
        gy = x[1] + s * fxy[i, 0] + c * fxy[i, 1]
        radius = 1.0 + 3.0 * np.sqrt(P[0, 0] + P[1, 1]) + 3.0 * np.sqrt(P[2, 2]) * z[i, 0]
        d_first = np.inf
        d_second = np.inf
        l_first = -1
        n_near = _candidates(gx, gy, radius, g_origin, g_cell, g_nx, g_ny, g_start, g_items, near)
        for q in range(n_near if n_near >= 0 else lm_xy.shape[0]):
            j = near[q] if n_near >= 0 else q
            if lm_kind[j] != fkind[i]:
                continue
            dx = lm_xy[j, 0] - x[0]
            dy = lm_xy[j, 1] - x[1]
            ex = lm_xy[j, 0] - gx
            ey = lm_xy[j, 1] - gy
            if ex * ex + ey * ey >= radius * radius:
                continue
            q = dx * dx + dy * dy
            r = np.sqrt(q)
            nu0 = z[i, 0] - r
            nu1 = (z[i, 1] - (np.arctan2(dy, dx) - x[2]) + np.pi) % (2 * np.pi) - np.pi
            # H rows: d(range)/d(x, y, yaw), d(bearing)/d(x, y, yaw)
            h00, h01 = -dx / r, -dy / r
            h10, h11, h12 = dy / q, -dx / q, -1.0
            # S = H P H^T + R (2 x 2)
            a0 = h00 * P[0, 0] + h01 * P[1, 0]
            a1 = h00 * P[0, 1] + h01 * P[1, 1]
            a2 = h00 * P[0, 2] + h01 * P[1, 2]
            b0 = h10 * P[0, 0] + h11 * P[1, 0] + h12 * P[2, 0]
            b1 = h10 * P[0, 1] + h11 * P[1, 1] + h12 * P[2, 1]
            b2 = h10 * P[0, 2] + h11 * P[1, 2] + h12 * P[2, 2]
            s00 = a0 * h00 + a1 * h01 + R[i, 0, 0]
            s01 = a0 * h10 + a1 * h11 + a2 * h12 + R[i, 0, 1]
            s11 = b0 * h10 + b1 * h11 + b2 * h12 + R[i, 1, 1]
            det = s00 * s11 - s01 * s01
            d2 = (s11 * nu0 * nu0 - 2.0 * s01 * nu0 * nu1 + s00 * nu1 * nu1) / det
            if d2 < d_first:
                d_second = d_first
                d_first = d2
                l_first = j
            elif d2 < d_second:
                d_second = d2
        best_l[i] = l_first
        best_d2[i] = d_first
        if l_first >= 0 and d_first <= gate:
            status[i] = _OK if d_second >= d_first + margin else _AMBIGUOUS
    return best_l, best_d2, status
