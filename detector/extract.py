"""Robot position hypotheses from the classifiers' heatmaps (thesis §5.3), with covariances.

The thesis' extraction (§5.3, Fig. 5.5): per robot class, take the pixels whose class
probability exceeds a threshold, cluster them hierarchically by their position in the
heatmap, drop clusters with too few pixels and return each remaining cluster's centroid
in metres as one hypothesis. Our choices where the thesis is silent (DESIGN.md):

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
  :class:`Calibration` (per class and per 1 m range bin, 2x2 in the radial/tangential
  frame of the line of sight, rotated into the observer's frame). Before calibration the
  default is isotropic with sigma = 0.15 m per axis — half the 0.3 m target disc radius,
  about twice the spread the thesis' mean errors of 0.07–0.11 m imply (a Rayleigh mean
  of 1.25 sigma), so an uncalibrated detector is gated conservatively, not overconfidently.
  :func:`fit_calibration` fits it from matched (hypothesis, true position) pairs of
  held-out seeds (e.g. :meth:`detector.metrics.DetectionEvaluator.matched_pairs`);
  :func:`nees_report` checks a calibration on other pairs (mean NEES, 2 dof).

Main names: :class:`ExtractConfig`, :func:`extract_hypotheses` (CLS heatmaps),
:func:`dynamic_mask` (DYN heatmaps), :func:`clusters` (the clustering alone),
:class:`Calibration`, :data:`UNCALIBRATED`, :func:`fit_calibration`, :func:`nees`,
:func:`nees_report`.
"""
from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numba as nb
import numpy as np
from scipy import stats

from localization.messages import RelativeDetection

from .grid import THESIS, GridConfig
from .labels import CLASSES

DEFAULT_SIGMA_M = 0.15
CALIBRATION_FORMAT = "fleetsim-calibration/1"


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
    """

    threshold: float = 0.5
    min_pixels: int = 10
    centroid: str = "weighted"
    confidence: str = "mean"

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
    prob : (S, S) sigmoid probabilities on the robot-centred grid (:mod:`detector.grid`).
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
                       stamp: float = 0.0, observer: str = "") -> list[RelativeDetection]:
    """Robot hypotheses of one CLS heatmap (thesis §5.3).

    Parameters
    ----------
    probs : (C + 1, S, S) class probabilities on the grid of ``grid`` (channel 0
        background, channel i + 1 = ``classes[i]``), e.g. the CLS network's softmax.
    config : threshold, minimum cluster size, centroid and confidence rules.
    grid : the heatmap's grid (pixel convention of :mod:`detector.grid`).
    classes : class names of channels 1..C.
    calibration : covariance per class and range; None uses :data:`UNCALIBRATED`
        (:meth:`Calibration.default`).
    stamp, observer : copied into every hypothesis.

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
    out = []
    for ch, name in enumerate(classes, start=1):
        xy, conf = _cluster_centroids(p[ch], config, grid)
        if not len(xy):
            continue
        cov = cal.covariances(name, xy)
        for i in np.argsort(-conf, kind="stable"):
            out.append(RelativeDetection(name, xy[i], cov[i], float(conf[i]), stamp, observer))
    return out


def _cluster_centroids(prob: np.ndarray, config: ExtractConfig, grid: GridConfig):
    """Centroids (k, 2) in metres and confidences (k,) of the clusters of one class map."""
    lab, n = _label8(prob, config.threshold)
    return _centroids(lab, n, prob, config.min_pixels, config.centroid == "weighted",
                      config.confidence == "max", grid.size_px / 2, grid.resolution_m)


@nb.njit(cache=True)
def _centroids(lab, n, prob, min_pixels, weighted, use_max, half, res):
    """Centroid (pixel convention of detector.grid) and confidence of every cluster with
    at least ``min_pixels`` pixels, in label order."""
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
    j = 0
    for k in range(n):
        if count[k] < min_pixels:
            continue
        norm = wsum[k] if weighted else float(count[k])
        xy[j, 0] = sx[k] / norm
        xy[j, 1] = sy[k] / norm
        conf[j] = wmax[k] if use_max else wsum[k] / count[k]
        j += 1
    return xy, conf


# ------------------------------------------------------------------ calibration --
def _rotations(xy: np.ndarray) -> np.ndarray:
    """(m, 2, 2) rotations whose first column is the line of sight to each point (radial
    unit vector) and second the tangential one; identity at the origin."""
    bearing = np.arctan2(xy[:, 1], xy[:, 0])
    c, s = np.cos(bearing), np.sin(bearing)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], axis=1)


@dataclass(frozen=True, eq=False)
class Calibration:
    """Position covariance of hypotheses per class and range bin.

    Covariances are stored in the radial/tangential frame of the line of sight (axis 1
    points from the observer to the hypothesis, axis 2 90° counter-clockwise), where a
    LIDAR detector's error is naturally anisotropic (the robot is seen from one side),
    and rotated into the observer's base frame for each hypothesis:
    ``Sigma_xy = R(bearing) Sigma_rt R(bearing)^T``.

    Parameters
    ----------
    bin_m : width of the range bins (m); bin ``k`` covers ``[k*bin_m, (k+1)*bin_m)``,
        the last bin of a class is open-ended.
    per_class : class name -> (n_bins, 2, 2) radial/tangential covariances (m²).
    counts : class name -> (n_bins,) pairs each bin was fitted from (0: filled from the
        class' pooled fit, or from ``default_rt``).
    default_rt : (2, 2) radial/tangential covariance of classes not in ``per_class``.
    """

    bin_m: float = 1.0
    per_class: dict = field(default_factory=dict)
    counts: dict = field(default_factory=dict)
    default_rt: np.ndarray = field(default_factory=lambda: np.eye(2) * DEFAULT_SIGMA_M ** 2)

    def __post_init__(self):
        if not (np.isfinite(self.bin_m) and self.bin_m > 0):
            raise ValueError(f"Calibration.bin_m must be finite and > 0, got {self.bin_m!r}")
        object.__setattr__(self, "default_rt", _check_cov(self.default_rt, "Calibration.default_rt"))
        per = {}
        for name, cov in self.per_class.items():
            cov = np.asarray(cov, np.float64)
            if cov.ndim != 3 or cov.shape[1:] != (2, 2) or len(cov) == 0:
                raise ValueError(f"Calibration.per_class[{name!r}] must have shape (n_bins, 2, 2), got {cov.shape}")
            per[name] = np.stack([_check_cov(c, f"Calibration.per_class[{name!r}][{k}]") for k, c in enumerate(cov)])
        object.__setattr__(self, "per_class", per)
        object.__setattr__(self, "counts", {k: np.asarray(self.counts.get(k, np.zeros(len(v))), np.int64)
                                            for k, v in per.items()})

    @classmethod
    def default(cls, sigma_m: float = DEFAULT_SIGMA_M) -> Calibration:
        """The uncalibrated covariance: isotropic, ``sigma_m`` per axis (module docstring)."""
        if not (np.isfinite(sigma_m) and sigma_m > 0):
            raise ValueError(f"Calibration.default: sigma_m must be finite and > 0, got {sigma_m!r}")
        return cls(default_rt=np.eye(2) * sigma_m ** 2)

    def covariances_rt(self, cls: str, ranges_m) -> np.ndarray:
        """(m, 2, 2) radial/tangential covariances for hypotheses of ``cls`` at these ranges."""
        r = np.asarray(ranges_m, np.float64).reshape(-1)
        table = self.per_class.get(cls)
        if table is None:
            return np.broadcast_to(self.default_rt, (len(r), 2, 2)).copy()
        k = np.clip(np.floor(r / self.bin_m).astype(np.int64), 0, len(table) - 1)
        return table[k]

    def covariances(self, cls: str, xy) -> np.ndarray:
        """(m, 2, 2) covariances in the observer's base frame for hypotheses at ``xy`` (m, 2)."""
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        r = np.hypot(xy[:, 0], xy[:, 1])
        A = self.covariances_rt(cls, r)
        safe = np.where(r > 0, r, 1.0)
        c, s = np.where(r > 0, xy[:, 0] / safe, 1.0), xy[:, 1] / safe      # line of sight
        a, b, d = A[:, 0, 0], A[:, 0, 1], A[:, 1, 1]
        out = np.empty((len(r), 2, 2))                   # R A R^T, R = [[c, -s], [s, c]]
        out[:, 0, 0] = a * c * c - 2 * b * c * s + d * s * s
        out[:, 1, 1] = a * s * s + 2 * b * c * s + d * c * c
        out[:, 0, 1] = out[:, 1, 0] = (a - d) * c * s + b * (c * c - s * s)
        return out

    def covariance(self, cls: str, xy) -> np.ndarray:
        """(2, 2) covariance of one hypothesis of ``cls`` at ``xy`` (2,), observer frame."""
        return self.covariances(cls, np.asarray(xy, np.float64).reshape(1, 2))[0]

    def to_dict(self) -> dict:
        return {"format": CALIBRATION_FORMAT, "bin_m": self.bin_m, "frame": "radial_tangential",
                "default_rt": self.default_rt.tolist(),
                "classes": {k: {"cov_rt": v.tolist(), "counts": self.counts[k].tolist()}
                            for k, v in self.per_class.items()}}

    def save(self, path: str | Path) -> None:
        """Write as JSON (format ``fleetsim-calibration/1``)."""
        Path(path).write_text(json.dumps(self.to_dict(), indent=1))

    @classmethod
    def load(cls, path: str | Path) -> Calibration:
        """Read a file written by :meth:`save`; ValueError naming the file when it is not one."""
        path = Path(path)
        try:
            d = json.loads(path.read_text())
        except json.JSONDecodeError as err:
            raise ValueError(f"{path}: not valid JSON: {err}") from None
        if not isinstance(d, dict) or d.get("format") != CALIBRATION_FORMAT:
            raise ValueError(f"{path}: not a {CALIBRATION_FORMAT} file")
        if d.get("frame") != "radial_tangential":
            raise ValueError(f"{path}: frame {d.get('frame')!r}, expected 'radial_tangential'")
        try:
            classes = d["classes"]
            return cls(float(d["bin_m"]), {k: v["cov_rt"] for k, v in classes.items()},
                       {k: v["counts"] for k, v in classes.items()}, np.asarray(d["default_rt"]))
        except (KeyError, TypeError) as err:
            raise ValueError(f"{path}: missing or malformed field {err}") from None


def _check_cov(cov, name: str) -> np.ndarray:
    c = np.asarray(cov, np.float64)
    if c.shape != (2, 2) or not np.all(np.isfinite(c)):
        raise ValueError(f"{name} must be a finite (2, 2) matrix, got shape {c.shape}")
    if not np.allclose(c, c.T, atol=1e-12) or np.linalg.eigvalsh(c)[0] <= 0:
        raise ValueError(f"{name} must be symmetric positive definite, got {c.tolist()}")
    return (c + c.T) / 2


UNCALIBRATED = Calibration.default()       # what hypotheses carry before fit_calibration


def _pair_arrays(pairs: Iterable) -> tuple[list[str], np.ndarray, np.ndarray, list[RelativeDetection]]:
    """Class names, hypothesis xy (m, 2), true xy (m, 2) of (hypothesis, truth) pairs."""
    names, hyp, true, dets = [], [], [], []
    for k, pair in enumerate(pairs):
        try:
            det, xy = pair
        except (TypeError, ValueError):
            raise ValueError(f"pairs[{k}] must be a (RelativeDetection, true xy) pair") from None
        if not isinstance(det, RelativeDetection):
            raise ValueError(f"pairs[{k}][0] must be a RelativeDetection, got {type(det).__name__}")
        xy = np.asarray(xy, np.float64)
        if xy.shape != (2,) or not np.all(np.isfinite(xy)) or det.xy.shape != (2,) \
                or not np.all(np.isfinite(det.xy)):
            raise ValueError(f"pairs[{k}]: hypothesis and truth must be finite (2,) positions")
        names.append(det.cls)
        hyp.append(det.xy)
        true.append(xy)
        dets.append(det)
    return names, np.array(hyp).reshape(-1, 2), np.array(true).reshape(-1, 2), dets


def fit_calibration(pairs: Iterable, bin_m: float = 1.0, n_bins: int = 8, min_pairs: int = 30,
                    default: Calibration | None = None) -> Calibration:
    """Fit a :class:`Calibration` from matched (hypothesis, true relative position) pairs.

    Each pair's error ``hypothesis.xy - true_xy`` is rotated into the radial/tangential
    frame of the hypothesis' line of sight and binned by the hypothesis' range (the
    quantities the detector knows when it applies the calibration). A bin's covariance
    is the mean outer product of its errors — the second moment about zero, so a
    systematic bias is covered too, which is what NEES checks. Bins with fewer than
    ``min_pairs`` pairs take the class' pooled fit; classes with fewer than
    ``min_pairs`` pairs keep the default covariance. Fit on held-out seeds, check with
    :func:`nees_report` on others.

    Parameters
    ----------
    pairs : iterable of (RelativeDetection, (2,) true xy in the same observer frame, m).
    bin_m, n_bins : range bins ``[k*bin_m, (k+1)*bin_m)``, the last open-ended (8 bins of
        1 m cover the 224-pixel grid's 7.9 m half-diagonal).
    min_pairs : fewest pairs that make a fit (>= 3).
    default : covariance of unfitted classes (default: :meth:`Calibration.default`).
    """
    if isinstance(n_bins, bool) or not isinstance(n_bins, (int, np.integer)) or n_bins < 1:
        raise ValueError(f"fit_calibration: n_bins must be an integer >= 1, got {n_bins!r}")
    if isinstance(min_pairs, bool) or not isinstance(min_pairs, (int, np.integer)) or min_pairs < 3:
        raise ValueError(f"fit_calibration: min_pairs must be an integer >= 3, got {min_pairs!r}")
    if not (np.isfinite(bin_m) and bin_m > 0):
        raise ValueError(f"fit_calibration: bin_m must be finite and > 0, got {bin_m!r}")
    names, hyp, true, _ = _pair_arrays(pairs)
    default = default if default is not None else Calibration.default()
    names = np.array(names, dtype=object)
    err = hyp - true
    R = _rotations(hyp)
    e_rt = np.einsum("mji,mj->mi", R, err)               # R^T e
    outer = e_rt[:, :, None] * e_rt[:, None, :]
    k = np.clip(np.floor(np.hypot(hyp[:, 0], hyp[:, 1]) / bin_m).astype(np.int64), 0, n_bins - 1)
    per, counts = {}, {}
    for name in sorted(set(names)):
        sel = names == name
        if sel.sum() < min_pairs:
            continue
        pooled = outer[sel].mean(axis=0)
        n = np.bincount(k[sel], minlength=n_bins)
        sums = np.zeros((n_bins, 2, 2))
        np.add.at(sums, k[sel], outer[sel])
        fitted = n >= min_pairs
        table = np.where(fitted[:, None, None], sums / np.maximum(n, 1)[:, None, None], pooled)
        per[name] = table
        counts[name] = np.where(fitted, n, 0)
    return Calibration(bin_m, per, counts, default.default_rt)


def nees(pairs: Iterable) -> np.ndarray:
    """Normalised estimation error squared of each (hypothesis, true xy) pair:
    ``e^T Sigma^-1 e`` with ``e = hypothesis.xy - true_xy`` and Sigma the hypothesis'
    own covariance (2 dof; chi-square distributed with mean 2 when consistent)."""
    _, hyp, true, dets = _pair_arrays(pairs)
    if not dets:
        return np.zeros(0)
    cov = np.array([d.covariance for d in dets])
    if cov.shape[1:] != (2, 2):
        raise ValueError(f"nees: hypothesis covariances must be (2, 2), got {cov.shape[1:]}")
    e = hyp - true
    return np.einsum("mi,mi->m", e, np.linalg.solve(cov, e[:, :, None])[:, :, 0])


def nees_report(pairs: Iterable, confidence: float = 0.95) -> dict:
    """Calibration check: mean NEES of the pairs against its chi-square band.

    With n independent consistent pairs, ``n * mean`` is chi-square with 2n dof; the
    band is its two-sided ``confidence`` interval divided by n. Pairs from consecutive
    frames are correlated, so treat the band as optimistic (a few frames apart per pair
    is safer).

    Returns
    -------
    dict of ``n``, ``mean_nees`` (None without pairs), ``expected`` (2.0),
    ``band_low``, ``band_high``, ``consistent`` (mean inside the band).
    """
    v = nees(pairs)
    return _nees_verdict(len(v), float(v.mean()) if len(v) else None, confidence)


def pool_nees_reports(reports: Iterable[dict], confidence: float = 0.95) -> dict:
    """One :func:`nees_report` of all the pairs behind ``reports`` (e.g. one per seed):
    the pair-weighted mean NEES and the band of the pooled count."""
    reports = [r for r in reports if r["n"]]
    n = sum(r["n"] for r in reports)
    return _nees_verdict(n, sum(r["n"] * r["mean_nees"] for r in reports) / n if n else None, confidence)


def _nees_verdict(n: int, mean: float | None, confidence: float) -> dict:
    if n == 0:
        return {"n": 0, "mean_nees": None, "expected": 2.0, "band_low": None, "band_high": None,
                "consistent": None}
    a = (1 - confidence) / 2
    lo, hi = stats.chi2.ppf([a, 1 - a], 2 * n) / n
    return {"n": n, "mean_nees": mean, "expected": 2.0, "band_low": float(lo), "band_high": float(hi),
            "consistent": bool(lo <= mean <= hi)}
