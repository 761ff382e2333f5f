"""Free-space check of robot hypotheses against the scan they were detected in (ours; the
thesis has no such step).

A robot centred at ``c`` fills at least a disc of ``CORE_RADIUS_M`` around ``c`` (the
smallest inscribed radius of the fleet's footprints: Care-O-bot 0.22 m, AGV 0.25 m,
Rob@Work 0.30 m), so every beam aimed into that disc stops at the disc's near half, no
farther than ``c``. A hypothesis is *seen through* when the scan contradicts that: of the
beams whose bearing lies within the disc's angular extent, every one that measured
something (NaN, no measurement, is ignored) returned beyond ``c`` (``+inf``: nothing
within range; ``-inf``, closer than range_min, is a return). The test is lenient by
construction — one beam stopped in front of the centre keeps the hypothesis, so a
hypothesis displaced sideways by its position error still finds the robot's beams — and
needs no pose: it reads the observer's own scan, so it works however lost the observer is.

Measured in ``corridor-twins`` with the shipped fleet classifier (seeds 0 and 2, before this
check was used): of the 96 accepted hypotheses that came from no robot, 92 had the scan
seeing through them, the median by 3-4 m (the network's phantoms lie in free space); of
the 4,129 right ones, 83 (2%) were seen through — all of them placed in front of the robot's
near face, position errors of a robot's half-width or more.
"""
from __future__ import annotations

import numpy as np

CORE_RADIUS_M = 0.2


def seen_through(xy, ranges, angles, core_radius_m: float = CORE_RADIUS_M) -> np.ndarray:
    """Which hypotheses (``xy`` (k, 2), the scan's frame, m) the scan (``ranges`` (n,) at
    bearings ``angles`` (n,), REP 117 values) sees through: (k,) bool (module docstring).
    A hypothesis within ``core_radius_m`` of the scan's origin, or with no beam measuring
    inside its disc's extent, is not seen through."""
    xy = np.asarray(xy, np.float64).reshape(-1, 2)
    ranges = np.asarray(ranges, np.float64).ravel()
    angles = np.asarray(angles, np.float64).ravel()
    if ranges.shape != angles.shape:
        raise ValueError(f"seen_through: {ranges.shape[0]} ranges for {angles.shape[0]} bearings")
    if not (np.isfinite(core_radius_m) and core_radius_m > 0):
        raise ValueError(f"seen_through: core_radius_m must be finite and > 0, got {core_radius_m!r}")
    out = np.zeros(len(xy), bool)
    measured = ~np.isnan(ranges)
    for i, (x, y) in enumerate(xy):
        d = float(np.hypot(x, y))
        if not np.isfinite(d) or d <= core_radius_m:
            continue
        off = np.abs((angles - np.arctan2(y, x) + np.pi) % (2 * np.pi) - np.pi)
        inside = measured & (off <= np.arcsin(core_radius_m / d))
        out[i] = bool(inside.any()) and bool(np.min(ranges[inside]) > d)
    return out
