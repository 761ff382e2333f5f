"""Training targets from scan truth (thesis §4.1, §4.4, §5.2; choices of docs/design.md).

* **semi-dynamic**: the hit object moved more than ``threshold_m`` (0.05 m) within the
  last ``k`` (10) scan periods — measured as the largest distance of its centre over the
  window from where it is now;
* **fully-dynamic**: it has moved more than ``threshold_m`` since the episode began;
* labels mark only beams / pixels hit by the current scan;
* **classification targets**: one channel per robot class plus background (channel 0),
  a filled disc of ``radius_m`` (0.3 m) of ones at each robot centre — binary, not
  Gaussian (§5.2) — placed with the same pose source as the input (in EKF mode the
  targets carry the ego's localisation error, as the thesis labelled, §6.3);
* **robot-only input masks** for the first CLS training phase (§5.4).

Inputs are plain arrays (object ids, kinds, poses); truth feeds labels only.
"""
from __future__ import annotations

import numpy as np

from fleetsim.core.robots import DETECTOR_CLASSES
from fleetsim.core.scan import HitKind

from fleetsim.detector.grids.robot_grid import THESIS, GridConfig, pixel_centers, points_to_pixels

CLASSES = DETECTOR_CLASSES        # ("cob", "raw"): channel i + 1; channel 0 is background
THRESHOLD_M = 0.05
DISC_RADIUS_M = 0.3


def motion_flags(mover_xy: np.ndarray, k: int = 10, threshold_m: float = THRESHOLD_M):
    """Semi- and fully-dynamic flags per step and mover.

    Parameters
    ----------
    mover_xy : (T, M, 2) or (T, M, 3) mover poses in ``map`` over an episode.

    Returns
    -------
    semi, fully : (T, M) bool.
    """
    xy = np.asarray(mover_xy, float)[..., :2]
    T = len(xy)
    semi = np.zeros(xy.shape[:2], bool)
    for t in range(T):
        lo = max(0, t - k)
        semi[t] = np.max(np.hypot(*(xy[lo:t + 1] - xy[t]).transpose(2, 0, 1)), axis=0) > threshold_m
    moved = np.hypot(*(xy - xy[0]).transpose(2, 0, 1)) > threshold_m
    fully = np.maximum.accumulate(moved, axis=0)
    return semi, fully


def object_lookup(n_objects: int, movers: np.ndarray, flags: np.ndarray) -> np.ndarray:
    """(n_objects,) bool: the flag of each mover at its object id, False for the rest."""
    out = np.zeros(n_objects, bool)
    out[np.asarray(movers)] = flags
    return out


def beam_labels(hit_object: np.ndarray, dynamic: np.ndarray) -> np.ndarray:
    """Per-beam binary labels (uint8, same shape as ``hit_object``): 1 where the beam hit
    an object flagged in ``dynamic`` (object-id lookup); no-hit beams are 0."""
    hit = np.asarray(hit_object)
    out = np.zeros(hit.shape, np.uint8)
    ok = hit >= 0
    out[ok] = dynamic[hit[ok]]
    return out


def pixel_labels(points_xy: np.ndarray, point_labels: np.ndarray, cfg: GridConfig = THESIS) -> np.ndarray:
    """Per-pixel labels: 1 where any labelled point of the current scan falls."""
    out = np.zeros((cfg.size_px, cfg.size_px), np.uint8)
    rc = points_to_pixels(np.asarray(points_xy)[np.asarray(point_labels, bool)], cfg)
    ok = np.all((rc >= 0) & (rc < cfg.size_px), axis=1)
    out[rc[ok, 0], rc[ok, 1]] = 1
    return out


def robots_in_frame(mover_poses: np.ndarray, movers: np.ndarray, robot_types, frame_pose: np.ndarray,
                    exclude: int, classes=CLASSES):
    """Robot centres in the frame of ``frame_pose`` (the ego's true or estimated pose).

    ``robot_types`` maps object id -> robot type ('' for non-robots). Returns
    ``(xy (r, 2), class channel (r,) in 1..C, object ids (r,))``; robots of other types
    and the ``exclude`` id (the ego) are left out.
    """
    xy, cls, ids = [], [], []
    c, s = np.cos(frame_pose[2]), np.sin(frame_pose[2])
    for pose, oid in zip(np.asarray(mover_poses), np.asarray(movers)):
        t = robot_types[oid]
        if oid == exclude or t not in classes:
            continue
        d = pose[:2] - frame_pose[:2]
        xy.append((c * d[0] + s * d[1], -s * d[0] + c * d[1]))
        cls.append(classes.index(t) + 1)
        ids.append(oid)
    return np.array(xy, float).reshape(-1, 2), np.array(cls, np.int64), np.array(ids, np.int64)


def class_targets(centres_xy: np.ndarray, channels: np.ndarray, cfg: GridConfig = THESIS,
                  n_classes: int = len(CLASSES), radius_m: float = DISC_RADIUS_M) -> np.ndarray:
    """One-hot targets (C + 1, H, W) uint8: discs at robot centres, background elsewhere.

    Where discs of two classes overlap the later robot wins, so every pixel has exactly
    one class.
    """
    if not radius_m > 0:
        raise ValueError(f"radius_m must be > 0, got {radius_m!r}")
    label = np.zeros((cfg.size_px, cfg.size_px), np.int64)
    centres = pixel_centers(cfg)
    for (x, y), ch in zip(np.asarray(centres_xy, float), np.asarray(channels)):
        if not 1 <= ch <= n_classes:
            raise ValueError(f"class channel {ch} outside 1..{n_classes}")
        inside = (centres[..., 0] - x) ** 2 + (centres[..., 1] - y) ** 2 <= radius_m ** 2
        label[inside] = ch
    return (label[None] == np.arange(n_classes + 1)[:, None, None]).astype(np.uint8)


def robot_only(hit_kind: np.ndarray) -> np.ndarray:
    """Mask of beams that hit a robot (moving or parked): the robot-only input (§5.4)."""
    return np.asarray(hit_kind) == HitKind.ROBOT
