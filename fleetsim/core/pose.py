"""Planar pose math: poses are ``(x, y, yaw)`` (m, m, rad), angles wrapped to [-pi, pi)
(REP 103 frames, x forward, yaw counter-clockwise)."""
from __future__ import annotations

import numpy as np


def wrap_angle(a):
    """Wrap to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2 * np.pi) - np.pi


def relative_pose(p0: np.ndarray, p1: np.ndarray) -> np.ndarray:
    """Pose of ``p1`` in the frame of ``p0`` (both (x, y, yaw))."""
    c, s = np.cos(p0[2]), np.sin(p0[2])
    dx, dy = p1[0] - p0[0], p1[1] - p0[1]
    return np.array([c * dx + s * dy, -s * dx + c * dy, float(wrap_angle(p1[2] - p0[2]))])


def compose(p: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Apply the robot-frame increment ``d`` to pose ``p``."""
    c, s = np.cos(p[2]), np.sin(p[2])
    return np.array([p[0] + c * d[0] - s * d[1], p[1] + s * d[0] + c * d[1],
                     float(wrap_angle(p[2] + d[2]))])
