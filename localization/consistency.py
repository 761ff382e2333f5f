"""Filter consistency: NEES and NIS, judged Monte-Carlo style against χ² bands.

For ``N`` independent runs of a ``d``-dimensional estimator, the run-averaged NEES at a
time step is χ²(N·d)/N distributed when the filter is consistent; its two-sided 95%
band is ``[χ²_{N·d}(0.025), χ²_{N·d}(0.975)] / N`` (Bar-Shalom et al., 2001, §5.4).
"""
from __future__ import annotations

import numpy as np
from scipy.stats import chi2

from fleetsim.core.pose import wrap_angle


def pose_error(estimate: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """(..., 3) estimate - truth with the heading wrapped to [-pi, pi)."""
    e = np.asarray(estimate, float) - np.asarray(truth, float)
    e[..., 2] = wrap_angle(e[..., 2])
    return e


def nees(error: np.ndarray, covariance: np.ndarray) -> np.ndarray:
    """Normalised estimation error squared ``e^T P^-1 e`` for (..., d) errors."""
    return np.einsum("...i,...i->...", error, np.linalg.solve(covariance, error[..., None])[..., 0])


def chi2_band(runs: int, dim: int = 3, prob: float = 0.95) -> tuple[float, float]:
    """Two-sided ``prob`` band of the mean over ``runs`` of χ²(dim) variables."""
    if runs < 1 or dim < 1:
        raise ValueError(f"chi2_band: runs and dim must be >= 1, got {runs}, {dim}")
    lo, hi = chi2.ppf([(1 - prob) / 2, (1 + prob) / 2], runs * dim) / runs
    return float(lo), float(hi)


def monte_carlo_nees(nees_runs: np.ndarray, dim: int = 3, prob: float = 0.95) -> dict:
    """Judge (runs, T) NEES series: the run-averaged NEES per step, its time mean, the
    band and the fraction of steps inside it."""
    nees_runs = np.asarray(nees_runs, float)
    runs = nees_runs.shape[0]
    avg = nees_runs.mean(axis=0)
    lo, hi = chi2_band(runs, dim, prob)
    return {"mean_nees": float(np.mean(avg)), "nees_band": [lo, hi],
            "fraction_in_band": float(np.mean((avg >= lo) & (avg <= hi))),
            "fraction_above_band": float(np.mean(avg > hi)), "runs": runs, "dim": dim,
            "per_step": avg}
