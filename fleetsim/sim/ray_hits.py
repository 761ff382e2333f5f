"""The hit tests of one ray, compiled with numba for :mod:`fleetsim.sim.raycast`'s kernel: a
segment, a circle, the height check of a tilted scan plane, and the moving objects' per-beam
culling (which movers a beam of a sweep may meet, and the closest hit among them)."""
from __future__ import annotations

import numba as nb
import numpy as np

@nb.njit(cache=True, inline="always", error_model="numpy")
def hit_segment(ox, oy, dx, dy, x1, y1, x2, y2, best):
    """Distance along the ray to segment (x1, y1)-(x2, y2), or inf if it is missed or not
    closer than ``best``."""
    ex = x2 - x1
    ey = y2 - y1
    den = dx * ey - dy * ex
    if den == 0.0:
        return np.inf
    inv = 1.0 / den
    wx = x1 - ox
    wy = y1 - oy
    t = (wx * ey - wy * ex) * inv
    if t < 0.0 or t >= best:
        return np.inf
    u = (wx * dy - wy * dx) * inv
    if u < 0.0 or u > 1.0:
        return np.inf
    return t


@nb.njit(cache=True, inline="always", error_model="numpy")
def hit_circle(ox, oy, dx, dy, cx, cy, r):
    fx = ox - cx
    fy = oy - cy
    b = fx * dx + fy * dy
    c = fx * fx + fy * fy - r * r
    disc = b * b - c
    if disc < 0.0:
        return np.inf
    t = -b - np.sqrt(disc)
    if t < 0.0:
        return np.inf
    return t


@nb.njit(cache=True, inline="always", error_model="numpy")
def visible(t, z0, slope, height):
    """Whether the beam at distance t passes at or below the object's top."""
    return z0 + t * slope <= height


CULL_PAD_M = 1e-6      # slack (m) of the range test of the mover culling
CULL_PAD_RAD = 1e-6    # slack (rad) of its angular intervals; the beam directions drift ~1e-13


@nb.njit(cache=True, nogil=True, error_model="numpy")
def mover_lists(cull, angular, ox, oy, a0, inc, n, rmax, reach, ex, dobj, dbound, ivl, bcount, bfill, entries):
    """Per beam of one sweep, the movers (indices into ``dobj``, ascending) whose bounding
    circle the beam may meet: CSR offsets ``bcount[:n + 1]`` into ``entries`` (returned, grown
    when too small). With ``angular``, beam ``i`` points at ``a0 + i * inc`` from ``(ox, oy)``;
    without (a motion-distorted sweep, whose origin moves) there is only the range test,
    widened by ``reach`` (m), a bound on the beam origins' distance from ``(ox, oy)``. A mover is left out of a beam
    only if the beam's ray misses its bounding circle (by more than the slack), or the circle
    lies beyond ``rmax``: exactly where the kernel's circle test would skip it."""
    m = 0
    for o in range(dobj.shape[0]):
        if dobj[o] == ex:
            continue
        if not cull or inc == 0.0:
            ivl[m, 0], ivl[m, 1], ivl[m, 2] = o, 0, n - 1
            m += 1
            continue
        fx = dbound[o, 0] - ox
        fy = dbound[o, 1] - oy
        d = np.sqrt(fx * fx + fy * fy)
        rad = dbound[o, 2]
        if d - rad - reach > rmax + CULL_PAD_M:
            continue
        if not angular or d <= rad + CULL_PAD_M:
            ivl[m, 0], ivl[m, 1], ivl[m, 2] = o, 0, n - 1
            m += 1
            continue
        hw = np.arcsin(min(1.0, rad / d)) + CULL_PAD_RAD
        if hw >= 0.5 * np.pi:
            ivl[m, 0], ivl[m, 1], ivl[m, 2] = o, 0, n - 1
            m += 1
            continue
        rel = (np.arctan2(fy, fx) - a0) % (2 * np.pi)
        for k in range(-1, 2):          # the interval and its copies one turn away (disjoint)
            c = rel + 2 * np.pi * k
            if inc > 0.0:
                lo, hi = np.ceil((c - hw) / inc), np.floor((c + hw) / inc)
            else:
                lo, hi = np.ceil((c + hw) / inc), np.floor((c - hw) / inc)
            lo, hi = max(lo, 0.0), min(hi, n - 1.0)
            if lo <= hi:
                ivl[m, 0], ivl[m, 1], ivl[m, 2] = o, int(lo), int(hi)
                m += 1
    bcount[:n + 1] = 0
    for q in range(m):
        for i in range(ivl[q, 1], ivl[q, 2] + 1):
            bcount[i + 1] += 1
    for i in range(n):
        bcount[i + 1] += bcount[i]
    if bcount[n] > entries.shape[0]:
        entries = np.empty(2 * bcount[n], np.int64)
    bfill[:n] = bcount[:n]
    for q in range(m):                  # movers ascending, each at most once per beam
        for i in range(ivl[q, 1], ivl[q, 2] + 1):
            entries[bfill[i]] = ivl[q, 0]
            bfill[i] += 1
    return entries


@nb.njit(cache=True, inline="always", error_model="numpy")
def hit_movers(ox, oy, dx, dy, z0, slope, first, end, entries, dobj, dbound, dsegs, dcircles, dseg_range,
                dcirc_range, heights, best, best_obj, bound):
    """The closest visible hit on the movers ``entries[first:end]`` (bounding circle, then
    every primitive) if closer than ``bound`` (``best`` or just above it), else ``(best,
    best_obj)``; among movers at the same distance the first listed wins."""
    for q in range(first, end):
        o = entries[q]
        oid = dobj[o]
        fx = ox - dbound[o, 0]
        fy = oy - dbound[o, 1]
        b = fx * dx + fy * dy
        c = fx * fx + fy * fy - dbound[o, 2] * dbound[o, 2]
        disc = b * b - c
        if disc < 0.0 or -b - np.sqrt(disc) > bound:
            continue
        h = heights[oid]
        for k in range(dseg_range[o, 0], dseg_range[o, 1]):
            t = hit_segment(ox, oy, dx, dy, dsegs[k, 0], dsegs[k, 1], dsegs[k, 2], dsegs[k, 3], bound)
            if t < bound and visible(t, z0, slope, h):
                bound = best = t
                best_obj = oid
        for k in range(dcirc_range[o, 0], dcirc_range[o, 1]):
            t = hit_circle(ox, oy, dx, dy, dcircles[k, 0], dcircles[k, 1], dcircles[k, 2])
            if t < bound and visible(t, z0, slope, h):
                bound = best = t
                best_obj = oid
    return best, best_obj
