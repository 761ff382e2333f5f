"""Plane geometry on plain numpy arrays: polygons, segments, rectangles.

Shared by the map loader (validation), the rasteriser and the generator. Units are
metres and radians; polygons are ``(n, 2)`` float arrays of vertices in order.
"""
from __future__ import annotations

import numpy as np


def rectangle(center, size, yaw: float = 0.0) -> np.ndarray:
    """Corners ``(4, 2)`` of a ``size = (length_x, width_y)`` rectangle, counter-clockwise."""
    hx, hy = 0.5 * size[0], 0.5 * size[1]
    local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
    c, s = np.cos(yaw), np.sin(yaw)
    return local @ np.array([[c, s], [-s, c]]) + np.asarray(center, dtype=float)


def signed_area(points: np.ndarray) -> float:
    """Shoelace area; positive for counter-clockwise vertex order."""
    x, y = points[:, 0], points[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def polygon_edges(points: np.ndarray) -> np.ndarray:
    """Closed boundary of a polygon as segments ``(n, 4)`` = (x1, y1, x2, y2)."""
    return np.hstack([points, np.roll(points, -1, axis=0)])


def _segments_cross(p1, p2, q1, q2) -> bool:
    """Proper or touching intersection of segments p1p2 and q1q2."""
    def orient(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    d1, d2 = orient(q1, q2, p1), orient(q1, q2, p2)
    d3, d4 = orient(p1, p2, q1), orient(p1, p2, q2)
    if ((d1 > 0) != (d2 > 0)) and ((d3 > 0) != (d4 > 0)) and d1 * d2 < 0 and d3 * d4 < 0:
        return True

    def on_segment(a, b, c, d):
        return abs(d) < 1e-12 and min(a[0], b[0]) - 1e-12 <= c[0] <= max(a[0], b[0]) + 1e-12 \
            and min(a[1], b[1]) - 1e-12 <= c[1] <= max(a[1], b[1]) + 1e-12

    return (on_segment(q1, q2, p1, d1) or on_segment(q1, q2, p2, d2)
            or on_segment(p1, p2, q1, d3) or on_segment(p1, p2, q2, d4))


def self_intersection(points: np.ndarray) -> tuple[int, int] | None:
    """First pair of non-adjacent edges ``(i, j)`` that cross, or None for a simple polygon.

    Edge ``i`` joins vertex ``i`` to vertex ``i + 1`` (closing edge included).
    """
    n = len(points)
    for i in range(n):
        for j in range(i + 1, n):
            if j == i + 1 or (i == 0 and j == n - 1):
                continue
            if _segments_cross(points[i], points[(i + 1) % n], points[j], points[(j + 1) % n]):
                return i, j
    return None


def points_in_polygon(points: np.ndarray, polygon: np.ndarray) -> np.ndarray:
    """Even-odd rule membership of ``points (m, 2)`` in ``polygon (n, 2)`` -> bool ``(m,)``."""
    x, y = points[:, 0][:, None], points[:, 1][:, None]
    x1, y1 = polygon[:, 0][None, :], polygon[:, 1][None, :]
    x2, y2 = np.roll(polygon[:, 0], -1)[None, :], np.roll(polygon[:, 1], -1)[None, :]
    straddles = (y1 > y) != (y2 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        x_cross = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
    return np.count_nonzero(straddles & (x < x_cross), axis=1) % 2 == 1


def thick_polyline(points: np.ndarray, thickness: float, closed: bool,
                   extend_ends: bool = True) -> list[np.ndarray]:
    """A wall polyline as one rectangle per segment, ``thickness`` wide about the centre
    line. Each segment is extended by half the thickness past both of its ends, so that
    corners close without gaps; with ``extend_ends=False`` the two free ends of an open
    polyline stop where they are drawn (plan-style walls: a door drawn 0.9 m wide stays
    0.9 m), its inner corners still close. A closed polyline has no free ends."""
    pts = np.asarray(points, dtype=float)
    pairs = list(zip(pts[:-1], pts[1:]))
    if closed:
        pairs.append((pts[-1], pts[0]))
    rects = []
    for k, (a, b) in enumerate(pairs):
        d = b - a
        length = float(np.hypot(*d))
        yaw = float(np.arctan2(d[1], d[0]))
        cut_start = not (extend_ends or closed) and k == 0
        cut_end = not (extend_ends or closed) and k == len(pairs) - 1
        if not (cut_start or cut_end):
            rects.append(rectangle(0.5 * (a + b), (length + thickness, thickness), yaw))
            continue
        lo = 0.0 if cut_start else -0.5 * thickness          # along the segment, from a
        hi = length + (0.0 if cut_end else 0.5 * thickness)
        rects.append(rectangle(a + d / length * (0.5 * (lo + hi)), (hi - lo, thickness), yaw))
    return rects
