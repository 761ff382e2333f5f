"""Robot position hypotheses from the classifiers' heatmaps (thesis §5.3), with covariances.

The thesis' extraction (§5.3, Fig. 5.5): per robot class, take the pixels whose class
probability exceeds a threshold, cluster them hierarchically by their position in the
heatmap, drop clusters with too few pixels and return each remaining cluster's centroid
in metres as one hypothesis. Our choices where the thesis is silent (docs/design.md):

* **Clustering** is single linkage cut at a distance of sqrt(2) pixels: two
  above-threshold pixels share a cluster when a chain of 8-neighbours joins them. That
  partition *is* the 8-connected components of the mask (what
  ``scipy.ndimage.label`` with a 3x3 structure computes), so it costs one pass over the
  grid instead of the O(n²) ``scipy.cluster.hierarchy`` (44 ms for 3k pixels). A
  union-find kernel (numba) labels the components and sums the cluster moments in the
  same pass — ndimage.label alone took ~0.2–0.3 ms per class map on speckled heatmaps
  here. ``tests/test_extract.py`` proves the partition equal to single linkage +
  ``fcluster(t=sqrt(2), criterion="distance")`` and to ``ndimage.label`` on random masks.
* **Centroid**: probability-weighted mean of the cluster's pixel centres (default;
  ``centroid="uniform"`` gives the plain mean). Weighting pulls the estimate towards the
  confident core of a blob whose rim is frayed by the threshold.
* **Confidence**: the mean class probability over the cluster (default; or its max).
* The thesis' first check ("enough pixels exceed the threshold") is implied by the
  cluster-size check, so :class:`ExtractConfig` has one ``min_pixels``.
* **Covariance**: every hypothesis carries the position covariance of a
  :class:`~fleetsim.detector.calibration.Calibration` (per class and 1 m range bin; isotropic
  0.15 m before calibration). :mod:`fleetsim.detector.calibration` fits and checks it
  (:func:`fit_calibration`, :func:`nees_report`); its names are re-exported here.

Main names: :class:`ExtractConfig`, :func:`extract_hypotheses` (CLS heatmaps),
:func:`dynamic_mask` (DYN heatmaps), :func:`clusters` (the clustering alone), and from
:mod:`fleetsim.detector.calibration` :class:`Calibration`, :data:`UNCALIBRATED`,
:func:`fit_calibration`, :func:`nees`, :func:`nees_report`.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numba as nb
import numpy as np

from fleetsim.core.messages import RelativeDetection

from fleetsim.detector.calibration import (CALIBRATION_FORMAT, DEFAULT_SIGMA_M, UNCALIBRATED, Calibration, fit_calibration, nees,
                          nees_report, pool_nees_reports)
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig
from fleetsim.detector.labels import CLASSES

__all__ = ["ExtractConfig", "extract_hypotheses", "dynamic_mask", "clusters",
           # re-exported from fleetsim.detector.calibration
           "Calibration", "UNCALIBRATED", "DEFAULT_SIGMA_M", "CALIBRATION_FORMAT", "fit_calibration", "nees",
           "nees_report", "pool_nees_reports"]


@dataclass(frozen=True)
class ExtractConfig:
    """Settings of the position extraction (thesis §5.3; the values are ours, the thesis
    gives none).

    Parameters
    ----------
    threshold : float
        A pixel joins its class' mask where the class probability is > threshold, in [0, 1).
    min_pixels : int
        Clusters with fewer pixels are dropped (>= 1). The 0.3 m target disc covers ~113
        pixels at 0.05 m; 10 keeps partial blobs and drops speckle.
    centroid : {"weighted", "uniform"}
        Probability-weighted or plain mean of the cluster's pixel centres.
    confidence : {"mean", "max"}
        Mean or maximum class probability over the cluster.
    classes : {"independent", "argmax", "blob", "nms"}
        ``independent`` (the thesis' rule): every class map is thresholded on its own, so a
        pixel where two robot classes both pass gives a hypothesis of each; ``argmax`` (ours):
        a pixel counts only for the robot class of the largest probability there (a blob
        whose pixels split between the classes gives a fragment of each); ``blob`` (ours):
        the clusters are those of the robot probability (the sum of the robot classes, i.e.
        1 - background) and each gives one hypothesis, of the class with the largest summed
        probability over its pixels, its confidence the mean robot probability there;
        ``nms`` (ours): as ``independent``, then a hypothesis within ``nms_radius_m`` of a more
        confident one of another class is dropped (one robot, one class).
    nms_radius_m : float
        ``classes="nms"``: how close two hypotheses of different classes are to be one robot
        (m, > 0; default 0.5, the match radius).
    """

    threshold: float = 0.5
    min_pixels: int = 10
    centroid: str = "weighted"
    confidence: str = "mean"
    classes: str = "independent"
    nms_radius_m: float = 0.5

    def __post_init__(self):
        if not (np.isfinite(self.threshold) and 0.0 <= self.threshold < 1.0):
            raise ValueError(f"ExtractConfig.threshold must be in [0, 1), got {self.threshold!r}")
        if isinstance(self.min_pixels, bool) or not isinstance(self.min_pixels, (int, np.integer)) \
                or self.min_pixels < 1:
            raise ValueError(f"ExtractConfig.min_pixels must be an integer >= 1, got {self.min_pixels!r}")
        if self.centroid not in ("weighted", "uniform"):
            raise ValueError(f"ExtractConfig.centroid must be 'weighted' or 'uniform', got {self.centroid!r}")
        if self.confidence not in ("mean", "max"):
            raise ValueError(f"ExtractConfig.confidence must be 'mean' or 'max', got {self.confidence!r}")
        if self.classes not in ("independent", "argmax", "blob", "nms"):
            raise ValueError("ExtractConfig.classes must be 'independent', 'argmax', 'blob' or 'nms', "
                             f"got {self.classes!r}")
        if not (np.isfinite(self.nms_radius_m) and self.nms_radius_m > 0):
            raise ValueError(f"ExtractConfig.nms_radius_m must be finite and > 0, got {self.nms_radius_m!r}")


def _check_map(prob, shape: tuple, name: str) -> np.ndarray:
    p = np.asarray(prob)
    if p.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {p.shape}")
    if not np.issubdtype(p.dtype, np.floating) and not np.issubdtype(p.dtype, np.integer) \
            and p.dtype != np.bool_:
        raise ValueError(f"{name} must hold numbers, got dtype {p.dtype}")
    lo, hi = np.min(p), np.max(p)
    if not (np.isfinite(lo) and np.isfinite(hi)):       # NaN propagates into min / max
        raise ValueError(f"{name} holds non-finite values (NaN or inf)")
    if lo < 0 or hi > 1:
        raise ValueError(f"{name} must hold probabilities in [0, 1], got values in [{lo}, {hi}]")
    return p


def clusters(mask: np.ndarray) -> tuple[np.ndarray, int]:
    """Single-linkage clusters of a pixel mask cut at sqrt(2) px (= 8-connected components).

    Parameters
    ----------
    mask : (H, W) bool

    Returns
    -------
    labels : (H, W) int32, 0 outside the mask, 1..n the cluster of each mask pixel.
    n : number of clusters.
    """
    m = np.asarray(mask)
    if m.ndim != 2:
        raise ValueError(f"clusters: mask must be 2-D, got shape {m.shape}")
    lab, n = _label8(np.ascontiguousarray(m, dtype=np.bool_).view(np.uint8), 0)
    return lab, int(n)


@nb.njit(cache=True)
def _find(parent, i):
    root = i
    while parent[root] != root:
        root = parent[root]
    while parent[i] != root:                        # path compression
        parent[i], i = root, parent[i]
    return root


@nb.njit(cache=True)
def _label8(values, threshold):
    """8-connected components of ``values > threshold``: labels 1..n in the raster order
    of each component's first pixel, 0 outside the mask."""
    H, W = values.shape
    lab = np.zeros((H, W), np.int32)               # provisional ids + 1, then final labels
    parent = np.empty(H * W, np.int32)
    k = 0
    for r in range(H):
        for c in range(W):
            if not values[r, c] > threshold:
                continue
            parent[k] = k
            lab[r, c] = k + 1
            for dr, dc in ((-1, -1), (-1, 0), (-1, 1), (0, -1)):    # neighbours seen already
                rr, cc = r + dr, c + dc
                if rr >= 0 and 0 <= cc < W and lab[rr, cc] > 0:
                    a, b = _find(parent, k), _find(parent, lab[rr, cc] - 1)
                    if a != b:
                        parent[max(a, b)] = min(a, b)
            k += 1
    final = np.zeros(k, np.int32)
    n = 0
    for r in range(H):
        for c in range(W):
            if lab[r, c] > 0:
                root = _find(parent, lab[r, c] - 1)
                if final[root] == 0:
                    n += 1
                    final[root] = n
                lab[r, c] = final[root]
    return lab, n


def dynamic_mask(prob, threshold: float = 0.5, grid: GridConfig = THESIS) -> np.ndarray:
    """Binary dynamic-object mask of a DYN network's output (thesis §4.3, eqs. 6.1/6.2).

    Parameters
    ----------
    prob : (S, S) sigmoid probabilities on the robot-centred grid (:mod:`fleetsim.detector.grids.robot_grid`).
    threshold : a pixel is dynamic where ``prob > threshold``, in [0, 1).

    Returns
    -------
    (S, S) bool.
    """
    if not (np.isfinite(threshold) and 0.0 <= threshold < 1.0):
        raise ValueError(f"dynamic_mask: threshold must be in [0, 1), got {threshold!r}")
    p = _check_map(prob, (grid.size_px, grid.size_px), "dynamic_mask: prob")
    return p > threshold


def extract_hypotheses(probs, config: ExtractConfig = ExtractConfig(), *, grid: GridConfig = THESIS,
                       classes: Sequence[str] = CLASSES, calibration: Calibration | None = None,
                       stamp: float = 0.0, observer: str = "", corrected: bool = True) -> list[RelativeDetection]:
    """Robot hypotheses of one CLS heatmap (thesis §5.3).

    Parameters
    ----------
    probs : (C + 1, S, S) class probabilities on the grid of ``grid`` (channel 0
        background, channel i + 1 = ``classes[i]``), e.g. the CLS network's softmax.
    config : threshold, minimum cluster size, centroid and confidence rules.
    grid : the heatmap's grid (pixel convention of :mod:`fleetsim.detector.grids.robot_grid`).
    classes : class names of channels 1..C.
    calibration : covariance per class and range; None uses :data:`UNCALIBRATED`
        (:meth:`Calibration.default`).
    stamp, observer : copied into every hypothesis.
    corrected : subtract the calibration's mean offset (:meth:`Calibration.correct`);
        False gives the clusters' own centroids, e.g. to test them against the scan they
        came from (the covariances are the same).

    Returns
    -------
    list of RelativeDetection
        ``xy`` in the observer's base frame (m), covariance from the calibration,
        confidence in [0, 1]; ordered by class, then by falling confidence.

    Raises
    ------
    ValueError
        ``probs`` of the wrong shape, non-finite or outside [0, 1].
    """
    classes = tuple(classes)
    S = grid.size_px
    p = _check_map(probs, (len(classes) + 1, S, S), "extract_hypotheses: probs")
    cal = calibration if calibration is not None else UNCALIBRATED
    per_class = _blob_clusters(p, config, grid) if config.classes == "blob" else _class_clusters(p, config, grid)
    out = []
    for name, (xy, conf) in zip(classes, per_class):
        if not len(xy):
            continue
        cov, at = cal.covariances(name, xy), cal.correct(name, xy) if corrected else xy
        for i in np.argsort(-conf, kind="stable"):
            out.append(RelativeDetection(name, at[i], cov[i], float(conf[i]), stamp, observer))
    return _across_classes_nms(out, config.nms_radius_m) if config.classes == "nms" else out


def _across_classes_nms(hyps: list[RelativeDetection], radius_m: float) -> list[RelativeDetection]:
    """``hyps`` less those within ``radius_m`` of a more confident hypothesis of another
    class (greedy, most confident first; ties keep the earlier); order kept."""
    if len(hyps) < 2:
        return hyps
    xy = np.array([h.xy for h in hyps])
    cls = np.array([h.cls for h in hyps], dtype=object)
    near = np.hypot(*(xy[:, None] - xy[None]).transpose(2, 0, 1)) <= radius_m
    dropped = np.zeros(len(hyps), bool)
    for i in sorted(range(len(hyps)), key=lambda k: -hyps[k].confidence):
        if not dropped[i]:
            dropped |= near[i] & (cls != cls[i])
    return [h for h, d in zip(hyps, dropped) if not d]


def _class_clusters(p: np.ndarray, config: ExtractConfig, grid: GridConfig) -> list:
    """Per robot class, (centroids (k, 2), confidences (k,)) of its own map's clusters
    (``independent``) or of the pixels it wins (``argmax``)."""
    winner = np.argmax(p[1:], axis=0) + 1 if config.classes == "argmax" else None
    return [_cluster_centroids(p[ch] if winner is None else np.where(winner == ch, p[ch], 0.0), config, grid)
            for ch in range(1, len(p))]


def _blob_clusters(p: np.ndarray, config: ExtractConfig, grid: GridConfig) -> list:
    """``classes="blob"``: the clusters of the robot probability, each given to the class
    with the largest probability mass over it; per class as :func:`_class_clusters`."""
    robot = p[1:].sum(axis=0)
    lab, n = _label8(robot, config.threshold)
    xy, conf, keep = _centroids(lab, n, robot, config.min_pixels, config.centroid == "weighted",
                                config.confidence == "max", grid.size_px / 2, grid.resolution_m)
    mass = np.stack([np.bincount(lab.ravel(), weights=c.ravel(), minlength=n + 1)[1:] for c in p[1:]])
    winner = np.argmax(mass[:, keep], axis=0)
    return [(xy[winner == c], conf[winner == c]) for c in range(len(p) - 1)]


def _cluster_centroids(prob: np.ndarray, config: ExtractConfig, grid: GridConfig):
    """Centroids (k, 2) in metres and confidences (k,) of the clusters of one class map."""
    lab, n = _label8(prob, config.threshold)
    xy, conf, _ = _centroids(lab, n, prob, config.min_pixels, config.centroid == "weighted",
                             config.confidence == "max", grid.size_px / 2, grid.resolution_m)
    return xy, conf


@nb.njit(cache=True)
def _centroids(lab, n, prob, min_pixels, weighted, use_max, half, res):
    """Centroid (pixel convention of fleetsim.detector.grids.robot_grid) and confidence of every cluster with
    at least ``min_pixels`` pixels, in label order, and those clusters' indices (label - 1)."""
    count = np.zeros(n, np.int64)
    wsum = np.zeros(n)
    wmax = np.zeros(n)
    sx = np.zeros(n)
    sy = np.zeros(n)
    for r in range(lab.shape[0]):
        x = (half - r - 0.5) * res
        for c in range(lab.shape[1]):
            k = lab[r, c] - 1
            if k < 0:
                continue
            w = float(prob[r, c])
            f = w if weighted else 1.0
            count[k] += 1
            wsum[k] += w
            wmax[k] = max(wmax[k], w)
            sx[k] += f * x
            sy[k] += f * (half - c - 0.5) * res
    m = 0
    for k in range(n):
        m += count[k] >= min_pixels
    xy = np.empty((m, 2))
    conf = np.empty(m)
    keep = np.empty(m, np.int64)
    j = 0
    for k in range(n):
        if count[k] < min_pixels:
            continue
        keep[j] = k
        norm = wsum[k] if weighted else float(count[k])
        xy[j, 0] = sx[k] / norm
        xy[j, 1] = sy[k] / norm
        conf[j] = wmax[k] if use_max else wsum[k] / count[k]
        j += 1
    return xy, conf, keep
