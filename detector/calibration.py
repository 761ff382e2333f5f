"""Position covariances of the detectors' hypotheses, per class and range bin.

Every hypothesis carries the covariance of a :class:`Calibration`: 2x2 per class and per
1 m range bin in the radial/tangential frame of the line of sight, rotated into the
observer's frame. A calibration may also hold a mean offset per class and bin in the same
frame (``bias_rt``; e.g. a classifier that places robots on their near side, short of their
centres), which :meth:`Calibration.correct` subtracts from the hypotheses' positions; its
covariance is then the spread about that mean. Before calibration it is isotropic with sigma = 0.15 m per axis — half
the 0.3 m target disc radius, about twice the spread the thesis' mean errors of 0.07–0.11 m
imply (a Rayleigh mean of 1.25 sigma), so an uncalibrated detector is gated conservatively,
not overconfidently. :func:`fit_calibration` fits it from matched (hypothesis, true
position) pairs of held-out seeds (e.g.
:meth:`fleetsim.detector.evaluation.metrics.DetectionEvaluator.matched_pairs`); :func:`nees_report` checks a
calibration on other pairs (mean NEES, 2 dof). :mod:`fleetsim.detector.grids.extract` re-exports these
names, where the extraction attaches the covariances.
"""
from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from scipy import stats

from fleetsim.core.errors import UsageError
from fleetsim.core.jsonfile import read_json
from fleetsim.core.messages import RelativeDetection

DEFAULT_SIGMA_M = 0.15
CALIBRATION_FORMAT = "fleetsim-calibration/1"

def _range_bins(r: np.ndarray, bin_m: float, n_bins: int) -> np.ndarray:
    """Range bin of each range ``r`` (m): ``[k*bin_m, (k+1)*bin_m)``, the last open-ended."""
    return np.clip(np.floor(r / bin_m).astype(np.int64), 0, n_bins - 1)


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
    bias_rt : class name -> (n_bins, 2) mean radial/tangential error (hypothesis - truth,
        m) that :meth:`correct` removes; classes not in it (and every class by default)
        are not corrected.
    """

    bin_m: float = 1.0
    per_class: dict = field(default_factory=dict)
    counts: dict = field(default_factory=dict)
    default_rt: np.ndarray = field(default_factory=lambda: np.eye(2) * DEFAULT_SIGMA_M ** 2)
    bias_rt: dict = field(default_factory=dict)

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
        bias = {}
        for name, b in self.bias_rt.items():
            b = np.asarray(b, np.float64)
            n_bins = len(per[name]) if name in per else len(b)
            if b.shape != (n_bins, 2) or not np.all(np.isfinite(b)):
                raise ValueError(f"Calibration.bias_rt[{name!r}] must be a finite ({n_bins}, 2) array, got shape {b.shape}")
            bias[name] = b
        object.__setattr__(self, "bias_rt", bias)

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
        return table[_range_bins(r, self.bin_m, len(table))]

    def correct(self, cls: str, xy) -> np.ndarray:
        """(m, 2) positions ``xy`` (m, 2) of hypotheses of ``cls`` less their class' mean
        offset at their range (a copy of ``xy`` when the class has none). Covariances are
        looked up at the *uncorrected* positions, as they were fitted."""
        xy = np.array(xy, np.float64).reshape(-1, 2)
        table = self.bias_rt.get(cls)
        if table is None or not len(xy):
            return xy
        k = _range_bins(np.hypot(xy[:, 0], xy[:, 1]), self.bin_m, len(table))
        return xy - np.einsum("mij,mj->mi", _rotations(xy), table[k])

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
                "classes": {k: {"cov_rt": v.tolist(), "counts": self.counts[k].tolist(),
                                **({"bias_rt": self.bias_rt[k].tolist()} if k in self.bias_rt else {})}
                            for k, v in self.per_class.items()}}

    def save(self, path: str | Path) -> None:
        """Write as JSON (format ``fleetsim-calibration/1``)."""
        Path(path).write_text(json.dumps(self.to_dict(), indent=1))

    @classmethod
    def load(cls, path: str | Path) -> Calibration:
        """Read a file written by :meth:`save`; ValueError naming the file when it is not one."""
        path = Path(path)
        d = read_json(path)
        if not isinstance(d, dict) or d.get("format") != CALIBRATION_FORMAT:
            raise UsageError(f"{path}: not a {CALIBRATION_FORMAT} file")
        if d.get("frame") != "radial_tangential":
            raise UsageError(f"{path}: frame {d.get('frame')!r}, expected 'radial_tangential'")
        try:
            classes = d["classes"]
            return cls(float(d["bin_m"]), {k: v["cov_rt"] for k, v in classes.items()},
                       {k: v["counts"] for k, v in classes.items()}, np.asarray(d["default_rt"]),
                       {k: v["bias_rt"] for k, v in classes.items() if "bias_rt" in v})
        except (KeyError, TypeError) as err:
            raise UsageError(f"{path}: missing or malformed field {err}") from None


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
                    default: Calibration | None = None, bias: bool = False, cover_bias: bool = False) -> Calibration:
    """Fit a :class:`Calibration` from matched (hypothesis, true relative position) pairs.

    Each pair's error ``hypothesis.xy - true_xy`` is rotated into the radial/tangential
    frame of the hypothesis' line of sight and binned by the hypothesis' range (the
    quantities the detector knows when it applies the calibration). A bin's covariance
    is the mean outer product of its errors — the second moment about zero, so a
    systematic bias is covered too, which is what NEES checks. With ``bias`` the bin's
    mean error is fitted too (``Calibration.bias_rt``, removed by
    :meth:`Calibration.correct`) and the covariance is the spread about it. Pairs are
    matched within a radius (0.5 m), so a mean offset near it is underestimated. Bins with fewer than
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
    bias : also fit (and remove) the mean error per class and bin.
    cover_bias : with ``bias``, keep the covariance the second moment about zero (the fit
        without ``bias``), so it still covers the offset where the removal does not carry
        over from the calibration episodes.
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
    k = _range_bins(np.hypot(hyp[:, 0], hyp[:, 1]), bin_m, n_bins)
    per, counts, offsets = {}, {}, {}
    for name in sorted(set(names)):
        sel = names == name
        if sel.sum() < min_pairs:
            continue
        n = np.bincount(k[sel], minlength=n_bins)
        fitted = n >= min_pairs
        e = e_rt[sel]
        if bias:
            offsets[name] = _binned_mean(e, k[sel], n, fitted)
            if not cover_bias:
                e = e - offsets[name][k[sel]]
        per[name] = _binned_mean(e[:, :, None] * e[:, None, :], k[sel], n, fitted)
        counts[name] = np.where(fitted, n, 0)
    return Calibration(bin_m, per, counts, default.default_rt, offsets)


def _binned_mean(values: np.ndarray, k: np.ndarray, n: np.ndarray, fitted: np.ndarray) -> np.ndarray:
    """Per bin the mean of ``values`` (m, ...) with bin index ``k``; bins not ``fitted``
    take the mean over all."""
    sums = np.zeros((len(n),) + values.shape[1:])
    np.add.at(sums, k, values)
    shape = (-1,) + (1,) * (values.ndim - 1)
    return np.where(fitted.reshape(shape), sums / np.maximum(n, 1).reshape(shape), values.mean(axis=0))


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
