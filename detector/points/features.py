"""CLS-POINTS inputs and outputs: robots found on the scan's own points (ours, not in the thesis).

The thesis' classifiers read 224x224 grids; the 2-D range-data detectors of the person
detection field (DROW, DR-SPAAM) work on the scan points instead. For every candidate
return of a fused 360° scan (720 REP 117 ranges at :data:`fleetsim.core.scan.FUSED_ANGLES` in
``<observer>/base_link``):

1. **Cutout** (:func:`cutouts`): ``n_samples`` rays spread evenly over the bearing window
   that a ``window_m`` wide segment at the return's range spans (wider for near returns,
   narrower for far ones, so a cutout covers the same metric width everywhere), each read
   at its nearest beam. Channel 0 is the depth of each ray relative to the centre return,
   clipped to ``±depth_clip_m`` and scaled to [-1, 1] (no return and invalid rays read as
   far, ``-inf`` as near). Channel 1 says whether the ray's return lies on the static map
   (occupied cells dilated by ``map_dilate_cells``), looked up with the pose the robot
   believes (its EKF estimate, or truth in GRT experiments) — the map channel that made
   the thesis' DYN-MAP the best dynamic detector.
2. **Candidates**: only returns whose own point lies off the dilated map are scored (a
   robot is never part of the map); with a map of the building, racks and walls cost
   nothing and cannot be mistaken for robots.
3. **Network** (:class:`fleetsim.detector.nets.points.PointNet`): per cutout, class logits
   (background + ``classes``) and the offset from the return to the robot's centre in
   the return's line-of-sight frame (x along the beam).
4. **Votes** (:func:`vote`): every candidate whose robot probability exceeds the
   threshold votes for the centre it predicts; votes are grouped greedily (most confident
   first, ``cluster_m`` around it), a group of at least ``min_votes`` becomes one
   :class:`~fleetsim.core.messages.RelativeDetection` of the class with the largest summed
   probability, at the probability-weighted mean of its votes, with confidence
   ``sum(p_class) / max(n, full_votes)``. A group with fewer than ``min_support``
   candidate returns within ``support_m`` of its centre is dropped (:func:`supported`):
   a robot counts as seen from 5 beams on, and a hypothesis on 2–4 returns is, at best,
   a robot that does not count yet.

Training targets (:func:`point_targets`) come from the per-beam truth: a return on a robot
of a known class is that class, with the offset to that robot's true centre; all else is
background. The centre is regressed, so a hypothesis lies where the robot is, not on its
visible face.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage

from fleetsim.core.occupancy import OccupancyGrid, require_grid
from fleetsim.core.robots import ROBOTS
from fleetsim.core.scan import FUSED_ANGLES, FUSED_INCREMENT

OCCUPIED_MIN = 65                       # map_server's default occupied threshold (percent)
BEAM_STEP = FUSED_INCREMENT


@dataclass(frozen=True)
class PointsConfig:
    """Cutouts and voting of CLS-POINTS (every value ours)."""

    classes: tuple[str, ...] = tuple(ROBOTS)        # every robot type of the catalogue
    window_m: float = 1.6           # metric width of a cutout (a Rob@Work is 1.0 x 0.6 m)
    n_samples: int = 49             # rays per cutout (odd: the centre ray is the return itself)
    depth_clip_m: float = 1.0       # relative depths clipped to +-this, then scaled to [-1, 1]
    map_dilate_cells: int = 2       # static-map dilation (cells) for the map channel and candidates
    threshold: float = 0.5          # robot probability above which a candidate votes
    cluster_m: float = 0.4          # votes within this of a group's seed join it
    min_votes: int = 2              # smallest group that becomes a hypothesis
    full_votes: int = 4             # groups with fewer votes get a proportionally lower confidence
    min_support: int = 5            # fewest candidate returns within support_m of a group's centre (0: off)
    support_m: float = 0.6          # radius of that count (the Rob@Work's bounding radius is 0.58 m)
    ambiguity_margin: float = 0.05  # class footprints fitting a group's returns within this score are a tie
    ambiguous_weight: float = 0.1   # factor on a tied view's class evidence for the class tracker
    disagree_weight: float = 0.5    # factor on a settled view's evidence where the network's likeliest class differs

    def __post_init__(self):
        if not self.classes or len(set(self.classes)) != len(self.classes):
            raise ValueError(f"PointsConfig.classes must be distinct names, got {self.classes!r}")
        for name in ("window_m", "depth_clip_m", "cluster_m", "support_m"):
            v = getattr(self, name)
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"PointsConfig.{name} must be finite and > 0, got {v!r}")
        for name in ("n_samples", "min_votes", "full_votes"):
            if getattr(self, name) < 1:
                raise ValueError(f"PointsConfig.{name} must be >= 1, got {getattr(self, name)!r}")
        if self.min_support < 0:
            raise ValueError(f"PointsConfig.min_support must be >= 0, got {self.min_support!r}")
        if not (np.isfinite(self.ambiguity_margin) and self.ambiguity_margin >= 0):
            raise ValueError(f"PointsConfig.ambiguity_margin must be finite and >= 0, got {self.ambiguity_margin!r}")
        for name in ("ambiguous_weight", "disagree_weight"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise ValueError(f"PointsConfig.{name} must be in [0, 1], got {getattr(self, name)!r}")
        if self.map_dilate_cells < 0:
            raise ValueError(f"PointsConfig.map_dilate_cells must be >= 0, got {self.map_dilate_cells!r}")
        if not 0.0 <= self.threshold < 1.0:
            raise ValueError(f"PointsConfig.threshold must be in [0, 1), got {self.threshold!r}")

    @property
    def channels(self) -> int:
        return 2


@dataclass(frozen=True, eq=False)
class StaticMap:
    """The static map as CLS-POINTS reads it: occupied cells, dilated, looked up by point.

    ``occupancy``: the map (:class:`~fleetsim.core.occupancy.OccupancyGrid`: row 0 at the
    bottom; values 0..100, -1 unknown; occupied from 65)."""

    occupancy: OccupancyGrid
    dilate_cells: int = 2
    mask: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        require_grid(self.occupancy, "StaticMap")
        data, res = np.asarray(self.occupancy.data), self.occupancy.resolution
        if data.ndim != 2 or data.size == 0:
            raise ValueError(f"StaticMap: occupancy must be a non-empty 2-D array, got shape {data.shape}")
        if not (np.isfinite(res) and res > 0):
            raise ValueError(f"StaticMap: resolution must be finite and > 0, got {res!r}")
        occ = data >= OCCUPIED_MIN
        if self.dilate_cells:
            occ = ndimage.binary_dilation(occ, iterations=self.dilate_cells)
        object.__setattr__(self, "mask", occ)

    def lookup(self, xy_map: np.ndarray) -> np.ndarray:
        """(...,) bool: the points ``xy_map`` (..., 2) in ``map`` fall on a (dilated) occupied
        cell; points outside the map or NaN read False."""
        origin, res = self.occupancy.origin, self.occupancy.resolution
        col = np.floor((xy_map[..., 0] - origin[0]) / res)
        row = np.floor((xy_map[..., 1] - origin[1]) / res)
        ok = np.isfinite(col) & np.isfinite(row) & (col >= 0) & (row >= 0) \
            & (col < self.mask.shape[1]) & (row < self.mask.shape[0])
        out = np.zeros(col.shape, bool)
        out[ok] = self.mask[row[ok].astype(np.int64), col[ok].astype(np.int64)]
        return out


def scan_points(ranges: np.ndarray) -> np.ndarray:
    """(720, 2) base-frame points of the fused scan's returns (NaN where not finite)."""
    r = np.where(np.isfinite(ranges), ranges, np.nan)
    return np.stack([r * np.cos(FUSED_ANGLES), r * np.sin(FUSED_ANGLES)], -1)


def to_map(xy: np.ndarray, pose) -> np.ndarray:
    """Base-frame points (..., 2) moved into ``map`` with ``pose`` (x, y, yaw)."""
    c, s = np.cos(pose[2]), np.sin(pose[2])
    return np.stack([pose[0] + c * xy[..., 0] - s * xy[..., 1], pose[1] + s * xy[..., 0] + c * xy[..., 1]], -1)


def check_scan(ranges, pose) -> tuple[np.ndarray, np.ndarray]:
    """The fused ranges and pose as float arrays, or a ValueError naming the problem."""
    r = np.asarray(ranges, np.float64)
    if r.shape != FUSED_ANGLES.shape:
        raise ValueError(f"CLS-POINTS reads the fused 360° scan of {len(FUSED_ANGLES)} bins; got shape {r.shape}")
    if pose is None:
        raise ValueError("CLS-POINTS needs the robot's pose (the map channel is looked up with it)")
    p = np.asarray(pose, np.float64)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise ValueError(f"CLS-POINTS: pose must be a finite (x, y, yaw), got {pose!r}")
    return r, p


def cutouts(ranges, pose, static_map: StaticMap, cfg: PointsConfig) -> tuple[np.ndarray, np.ndarray]:
    """The candidates of one fused scan and their cutouts.

    Returns
    -------
    idx : (m,) beam indices of the candidates (finite returns off the dilated map).
    x : (m, 2, n_samples) float32 cutouts: relative depth in [-1, 1], map channel in {0, 1}.
    """
    r, pose = check_scan(ranges, pose)
    finite = np.isfinite(r) & (r > 0)
    pts = scan_points(r)
    on_map = static_map.lookup(to_map(pts, pose))
    idx = np.flatnonzero(finite & ~on_map)
    if len(idx) == 0:
        return idx, np.zeros((0, cfg.channels, cfg.n_samples), np.float32)
    half = np.arctan2(cfg.window_m / 2, r[idx])                            # (m,)
    offs = np.linspace(-1.0, 1.0, cfg.n_samples)
    beams = np.rint(idx[:, None] + (half[:, None] * offs[None, :]) / BEAM_STEP).astype(np.int64) % len(r)
    rr = r[beams]                                                          # (m, n)
    depth = np.where(np.isnan(rr), np.inf, rr) - r[idx][:, None]           # invalid rays read as far
    depth = np.clip(depth, -cfg.depth_clip_m, cfg.depth_clip_m) / cfg.depth_clip_m
    mapped = on_map[beams] & finite[beams]
    return idx, np.stack([depth, mapped], 1).astype(np.float32)


def point_targets(idx: np.ndarray, ranges, hit_object, robot_class: dict[int, int], centres: dict[int, np.ndarray]):
    """Training targets of the candidates ``idx``.

    Parameters
    ----------
    idx : (m,) candidate beams (:func:`cutouts`).
    ranges : the fused ranges; hit_object : the fused per-beam object ids (truth).
    robot_class : object id -> class index (1..C) of the robots that count.
    centres : object id -> (2,) its true centre in the observer's base frame (m).

    Returns
    -------
    cls : (m,) int64, 0 background. offset : (m, 2) float32, the centre minus the point in
    the point's line-of-sight frame (zero for background).
    """
    hit = np.asarray(hit_object)[idx]
    cls = np.array([robot_class.get(int(h), 0) for h in hit], np.int64)
    offset = np.zeros((len(idx), 2), np.float32)
    pts = scan_points(np.asarray(ranges, np.float64))[idx]
    for k in np.flatnonzero(cls):
        d = centres[int(hit[k])] - pts[k]
        a = FUSED_ANGLES[idx[k]]
        offset[k] = (np.cos(a) * d[0] + np.sin(a) * d[1], -np.sin(a) * d[0] + np.cos(a) * d[1])
    return cls, offset


def vote_positions(idx: np.ndarray, ranges, offset: np.ndarray) -> np.ndarray:
    """(m, 2) base-frame centres the candidates vote for (offsets in their line-of-sight frame)."""
    pts = scan_points(np.asarray(ranges, np.float64))[idx]
    a = FUSED_ANGLES[idx]
    c, s = np.cos(a), np.sin(a)
    return pts + np.stack([c * offset[:, 0] - s * offset[:, 1], s * offset[:, 0] + c * offset[:, 1]], -1)


def supported(groups: list, candidates_xy: np.ndarray, cfg: PointsConfig) -> list:
    """The groups of :func:`vote` with at least ``cfg.min_support`` of ``candidates_xy``
    ((m, 2) base-frame points of the candidate returns) within ``cfg.support_m`` of their
    centre."""
    if not cfg.min_support:
        return groups
    return [g for g in groups
            if int((np.hypot(*(candidates_xy - g[1]).T) <= cfg.support_m).sum()) >= cfg.min_support]


def vote(votes_xy: np.ndarray, probs: np.ndarray, cfg: PointsConfig, threshold: float | None = None):
    """Group the votes into robots.

    Parameters
    ----------
    votes_xy : (m, 2) predicted centres (m); probs : (m, C + 1) class probabilities.

    Returns
    -------
    list of ``(class index 0..C-1, xy (2,), confidence, members)``, most confident group
    first; ``members`` indexes the votes of the group.
    """
    thr = cfg.threshold if threshold is None else threshold
    robot_p = 1.0 - probs[:, 0]
    keep = np.flatnonzero((robot_p > thr) & np.all(np.isfinite(votes_xy), axis=1))
    keep = keep[np.argsort(-robot_p[keep], kind="stable")]
    free = np.ones(len(keep), bool)
    out = []
    for a in range(len(keep)):
        if not free[a]:
            continue
        near = free & (np.hypot(*(votes_xy[keep] - votes_xy[keep[a]]).T) <= cfg.cluster_m)
        free &= ~near
        members = keep[near]
        if len(members) < cfg.min_votes:
            continue
        scores = probs[members, 1:].sum(0)
        c = int(np.argmax(scores))
        w = robot_p[members]
        xy = (votes_xy[members] * w[:, None]).sum(0) / w.sum()
        out.append((c, xy, float(scores[c] / max(len(members), cfg.full_votes)), members))
    out.sort(key=lambda h: -h[2])
    return out
