"""Matching hypotheses with the truth (thesis eqs. 6.3/6.4) and the DR-SPAAM precision–recall
curve, AP and peak F1 built on it; :mod:`fleetsim.detector.evaluation.metrics` scores with them.

The match radius is not in the thesis: 0.5 m (:data:`MATCH_RADIUS_M`) is ours (docs/design.md).
"""
from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

MATCH_RADIUS_M = 0.5


def _xy(a, name: str) -> np.ndarray:
    xy = np.asarray(a, np.float64)
    if xy.size == 0:
        return xy.reshape(0, 2)
    if xy.ndim != 2 or xy.shape[1] != 2:
        raise ValueError(f"{name} must have shape (n, 2), got {xy.shape}")
    if not np.all(np.isfinite(xy)):
        raise ValueError(f"{name} holds non-finite positions")
    return xy


def match(pred_xy, gt_xy, radius_m: float = MATCH_RADIUS_M) -> tuple[np.ndarray, np.ndarray]:
    """One-to-one matching of predictions to ground truth within ``radius_m`` (one frame).

    Pairs farther apart than the radius never match. Among all matchings the one with
    the most pairs is taken (as DR-SPAAM's 0/1-cost Hungarian does), and among those the
    one with the smallest summed distance, so position errors are not inflated by an
    arbitrary choice. Solved exactly with the Hungarian method: in-radius pairs cost
    their distance, the others a constant larger than any matching of in-radius pairs.

    Parameters
    ----------
    pred_xy : (n, 2) predicted positions (m).
    gt_xy : (m, 2) true positions in the same frame (m).
    radius_m : match radius (m), > 0; a pair at exactly the radius matches. Either one
        radius, or one per ``gt_xy`` row ((m,): a track unseen for longer gates wider).

    Returns
    -------
    pred_idx, gt_idx : (k,) int arrays of matched pairs, ordered by ``pred_idx``.
    """
    p, g = _xy(pred_xy, "match: pred_xy"), _xy(gt_xy, "match: gt_xy")
    radius = np.asarray(radius_m, np.float64)
    if radius.ndim > 1 or (radius.ndim == 1 and radius.shape != (len(g),)) or \
            not (np.all(np.isfinite(radius)) and np.all(radius > 0)):
        raise ValueError(f"match: radius_m must be finite and > 0, one number or one per gt_xy row "
                         f"({len(g)}), got {radius_m!r}")
    if not len(p) or not len(g):
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    d = np.hypot(p[:, None, 0] - g[None, :, 0], p[:, None, 1] - g[None, :, 1])
    ok = d <= radius
    if not ok.any():
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    big = float(radius.max()) * (min(len(p), len(g)) + 1)
    i, j = linear_sum_assignment(np.where(ok, d, big))
    keep = ok[i, j]
    return i[keep].astype(np.int64), j[keep].astype(np.int64)


# ------------------------------------------------------------------ AP (DR-SPAAM) --
def pr_curve(det_scores, det_xy, det_frame, gt_xy, gt_frame,
             radius_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Precision–recall curve over all confidence thresholds, DR-SPAAM's way.

    DR-SPAAM (``dr_spaam/utils/prec_rec_utils.py: prec_rec_2d``, after DROW) accepts the
    detections one at a time in falling score order; after each, the TP count of that
    detection's frame is the size of the largest one-to-one matching between the frame's
    accepted detections and its ground truth within ``radius_m``; precision and recall
    are then computed over all frames. One curve point per detection. Equal scores are
    taken in input order.

    Parameters
    ----------
    det_scores : (D,) confidences; det_xy : (D, 2) positions (m); det_frame : (D,) frame ids.
    gt_xy : (L, 2) true positions (m); gt_frame : (L,) frame ids.

    Returns
    -------
    recall, precision, thresholds : (D,) each, thresholds falling; recall is NaN when
    there is no ground truth.
    """
    s = np.asarray(det_scores, np.float64).reshape(-1)
    dxy, gxy = _xy(det_xy, "pr_curve: det_xy"), _xy(gt_xy, "pr_curve: gt_xy")
    df, gf = np.asarray(det_frame).reshape(-1), np.asarray(gt_frame).reshape(-1)
    if not (len(s) == len(dxy) == len(df)) or len(gxy) != len(gf):
        raise ValueError(f"pr_curve: {len(s)} scores, {len(dxy)} detections, {len(df)} detection frames; "
                         f"{len(gxy)} ground-truth positions, {len(gf)} ground-truth frames")
    if not np.all(np.isfinite(s)):
        raise ValueError("pr_curve: det_scores holds non-finite values")
    order = np.argsort(-s, kind="stable")
    gain = np.zeros(len(s))
    for f in np.unique(df):
        mine = order[df[order] == f]                   # this frame's detections, best first
        g = gxy[gf == f]
        tp_prev = 0
        for k in range(1, len(mine) + 1):
            tp = len(match(dxy[mine[:k]], g, radius_m)[0]) if len(g) else 0
            gain[mine[k - 1]] = tp - tp_prev
            tp_prev = tp
    tp = np.cumsum(gain[order])
    n = np.arange(1, len(s) + 1)
    recall = tp / len(gxy) if len(gxy) else np.full(len(s), np.nan)
    return recall, tp / n, s[order]


def average_precision(recall, precision) -> float:
    """Area under a precision–recall curve (trapezoids, as DR-SPAAM's ``sklearn.metrics.auc``).

    One deviation from DR-SPAAM: the curve is extended from its first point to recall 0
    at the first point's precision. DR-SPAAM integrates from the first point on, so a
    perfect detector on N ground-truth robots scores (N - 1) / N there and exactly 1
    here; the two differ by ``recall[0] * precision[0]`` (at most 1/N).
    """
    r = np.asarray(recall, np.float64)
    p = np.asarray(precision, np.float64)
    if r.shape != p.shape or r.ndim != 1:
        raise ValueError(f"average_precision: recall {r.shape} and precision {p.shape} must be equal 1-D shapes")
    if not len(r):
        return 0.0
    if np.any(np.diff(r) < 0):
        raise ValueError("average_precision: recall must not decrease along the curve")
    r, p = np.r_[0.0, r], np.r_[p[0], p]
    return float(np.sum(np.diff(r) * (p[1:] + p[:-1]) / 2))


def peak_f1(recall, precision) -> float:
    """Largest F1 = 2PR / (P + R) along a precision–recall curve (0 for an empty curve)."""
    r, p = np.asarray(recall, np.float64), np.asarray(precision, np.float64)
    if not len(r):
        return 0.0
    return float(np.max(2 * p * r / np.clip(p + r, 1e-16, None)))
