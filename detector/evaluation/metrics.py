"""Evaluation of the detectors (thesis §6.4, docs/design.md, the DR-SPAAM convention).

* **Dynamic detection** (eqs. 6.1/6.2): :class:`PixelCounts` sums per-pixel TP / FP / FN
  over frames and gives precision and recall.
* **Robot detection** (eqs. 6.3/6.4): :func:`match` pairs predicted and true positions
  of one frame one-to-one (Hungarian, ``scipy.optimize.linear_sum_assignment``) within
  a radius — the most pairs possible, and among those the smallest summed distance.
  :class:`DetectionEvaluator` does that per class and frame and reports per-class and
  class-mean precision / recall (the thesis' "precision" is the class mean), mean
  position error on matched pairs (m), breakdowns by range (1 m bins, thesis Fig. 6.5)
  and by robot type (``per_class``, Table 6.15), a class-agnostic row, and AP at 0.3 m
  and 0.5 m plus peak F1 as DR-SPAAM computes them (:func:`pr_curve`,
  :func:`average_precision`, in :mod:`fleetsim.detector.evaluation.matching` with :func:`match`).
* **Every hypothesis counts against precision** (:func:`class_means`): one of a class with
  no ground truth in the run lowers the class means in proportion.
* **Which robots count** is the caller's choice; :func:`visible_robots` implements ours
  (centre inside the grid and >= 5 beams of the current scan on the robot) and
  :func:`frame_ground_truth` applies it to a sample of a recording or stream.

The match radius is not in the thesis: 0.5 m is ours (docs/design.md), 0.3 m is reported too,
and every summary carries ``match_radius_m``.

* **Several episodes** evaluated apart (one benchmark cell per seed) are pooled with
  :func:`merge_summaries`: from the counts, as if all frames had been scored together.

Main names: :func:`match`, :class:`PixelCounts`, :class:`DetectionEvaluator`,
:func:`pr_curve`, :func:`average_precision`, :func:`peak_f1`, :func:`visible_robots`,
:func:`frame_ground_truth`, :func:`class_means`, :func:`merge_summaries`.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from fleetsim.core.messages import RelativeDetection

from fleetsim.detector import labels
from fleetsim.detector.footprints import SHAPES, heading_error, wrap_heading
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig, points_to_pixels
from fleetsim.detector.evaluation.matching import MATCH_RADIUS_M, _xy, average_precision, match, peak_f1, pr_curve

AP_RADII_M = (0.3, 0.5)
MIN_BEAMS = 5


def visible_robots(hit_object, robot_ids, centres_xy, grid: GridConfig | None = THESIS,
                   min_beams: int = MIN_BEAMS) -> np.ndarray:
    """Which robots count as ground truth in a frame (docs/design.md): the one visibility
    rule of the metrics and of the cooperative runner's oracle.

    Parameters
    ----------
    hit_object : (n,) object id hit by each beam of the current scan (-1: none), e.g. a
        sample's ``fused_object``.
    robot_ids : (r,) object ids of the candidate robots.
    centres_xy : (r, 2) their centres in the observer's base frame (m).
    grid : a robot counts only when its centre lies inside this grid (None: anywhere).
    min_beams : fewest beams on the robot (5).

    Returns
    -------
    (r,) bool.
    """
    hits = np.asarray(hit_object).reshape(-1)
    ids = np.asarray(robot_ids).reshape(-1)
    xy = _xy(centres_xy, "visible_robots: centres_xy")
    if len(xy) != len(ids):
        raise ValueError(f"visible_robots: {len(ids)} robot ids but {len(xy)} centres")
    if isinstance(min_beams, bool) or not isinstance(min_beams, (int, np.integer)) or min_beams < 1:
        raise ValueError(f"visible_robots: min_beams must be an integer >= 1, got {min_beams!r}")
    beams = (hits[None, :] == ids[:, None]).sum(axis=1)
    if grid is None:
        return beams >= min_beams
    rc = points_to_pixels(xy, grid)
    inside = np.all((rc >= 0) & (rc < grid.size_px), axis=1)
    return inside & (beams >= min_beams)


def frame_ground_truth(sample: dict, movers, object_robot_type, ego: int, grid: GridConfig = THESIS,
                       classes: Sequence[str] = labels.CLASSES, min_beams: int = MIN_BEAMS,
                       with_heading: bool = False):
    """Visible robots of one sample, at their *true* positions relative to the ego.

    Parameters
    ----------
    sample : a recording's or stream's sample (keys ``mover_poses``, ``pose_true``,
        ``fused_object``; :mod:`fleetsim.detector.featurizer`).
    movers, object_robot_type, ego : the stream's constants (``StreamInfo`` fields).

    Returns
    -------
    xy : (g, 2) centres in the ego's true base frame (m).
    cls : g class names.
    heading : (g,) with ``with_heading``: their headings in that frame (rad, in [-pi, pi)).
    """
    pose = np.asarray(sample["pose_true"], float)
    xy, ch, ids = labels.robots_in_frame(sample["mover_poses"], movers, object_robot_type, pose, ego, tuple(classes))
    vis = visible_robots(sample["fused_object"], ids, xy, grid, min_beams)
    out = xy[vis], [classes[c - 1] for c in ch[vis]]
    if not with_heading:
        return out
    yaw = np.asarray(sample["mover_poses"], float)[[list(np.asarray(movers)).index(i) for i in ids[vis]], 2] \
        if vis.any() else np.zeros(0)
    return (*out, wrap_heading(yaw - pose[2]))


class PixelCounts:
    """Per-pixel TP / FP / FN of dynamic-object masks summed over frames (eqs. 6.1/6.2)."""

    def __init__(self):
        self.tp = self.fp = self.fn = 0

    def add(self, pred, target) -> None:
        """Count one frame.

        Parameters
        ----------
        pred : (H, W) binary prediction (bool or 0/1); threshold network probabilities
            with :func:`fleetsim.detector.grids.extract.dynamic_mask` first.
        target : (H, W) binary label (bool or 0/1), e.g. ``semi_pixels``.
        """
        p, t = self._binary(pred, "pred"), self._binary(target, "target")
        if p.shape != t.shape:
            raise ValueError(f"PixelCounts.add: pred has shape {p.shape} but target {t.shape}")
        self.tp += int(np.count_nonzero(p & t))
        self.fp += int(np.count_nonzero(p & ~t))
        self.fn += int(np.count_nonzero(~p & t))

    @staticmethod
    def _binary(a, name: str) -> np.ndarray:
        a = np.asarray(a)
        if a.ndim != 2:
            raise ValueError(f"PixelCounts.add: {name} must be 2-D, got shape {a.shape}")
        if a.dtype != np.bool_:
            if not np.all((a == 0) | (a == 1)):
                raise ValueError(f"PixelCounts.add: {name} must be binary (0/1); threshold probabilities "
                                 "with fleetsim.detector.grids.extract.dynamic_mask")
            a = a.astype(bool)
        return a

    @property
    def precision(self) -> float | None:
        return _ratio(self.tp, self.tp + self.fp)

    @property
    def recall(self) -> float | None:
        return _ratio(self.tp, self.tp + self.fn)

    def summary(self) -> dict:
        """``precision``, ``recall``, ``f1`` (None where undefined) and the counts."""
        return {"precision": self.precision, "recall": self.recall, "f1": _f1(self.precision, self.recall),
                "tp": self.tp, "fp": self.fp, "fn": self.fn}


def _ratio(a, b) -> float | None:
    return float(a / b) if b > 0 else None


def _f1(p, r) -> float | None:
    if p is None or r is None:
        return None
    return 2 * p * r / (p + r) if p + r > 0 else 0.0


def _mean(values) -> float | None:
    v = [x for x in values if x is not None]
    return float(np.mean(v)) if v else None


# ------------------------------------------------------------------ the evaluator --
class DetectionEvaluator:
    """Robot-detection metrics accumulated over frames.

    Parameters
    ----------
    classes : class names; detections and ground truth of other classes are an error.
    radius_m : match radius of the operating-point metrics (0.5 m, docs/design.md).
    ap_radii_m : radii of the AP and peak-F1 figures (0.3 m and 0.5 m, DR-SPAAM).
    distance_bin_m : width of the range bins of ``by_distance`` (1 m, thesis Fig. 6.5).

    The operating point is the detections as given (the extractor has thresholded
    them); AP sweeps their confidences. Ranges are distances from the observer: recall
    and position error are binned by the true robot's range, precision by the
    detection's. ``pos_error_m`` pools all matched pairs of all classes. A hypothesis of a
    class without ground truth in the frames (a stray) lowers the class means (:func:`class_means`).
    """

    def __init__(self, classes: Sequence[str] = labels.CLASSES, radius_m: float = MATCH_RADIUS_M,
                 ap_radii_m: Sequence[float] = AP_RADII_M, distance_bin_m: float = 1.0):
        self.classes = tuple(classes)
        if not self.classes or len(set(self.classes)) != len(self.classes):
            raise ValueError(f"DetectionEvaluator: classes must be distinct names, got {classes!r}")
        for name, v in [("radius_m", radius_m), ("distance_bin_m", distance_bin_m)] + \
                [("ap_radii_m", r) for r in ap_radii_m]:
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"DetectionEvaluator: {name} must be finite and > 0, got {v!r}")
        self.radius_m, self.bin_m = float(radius_m), float(distance_bin_m)
        self.ap_radii_m = tuple(map(float, ap_radii_m))
        self.frames: list[dict] = []

    def add(self, detections: Sequence[RelativeDetection], gt_xy, gt_cls: Sequence[str], gt_heading=None) -> None:
        """Add one frame.

        Parameters
        ----------
        detections : hypotheses of the frame (positions in the observer's frame).
        gt_xy : (g, 2) true positions of the robots that count (:func:`visible_robots`), m.
        gt_cls : their g class names.
        gt_heading : (g,) their true headings in the observer's frame (rad), for the heading
            error of hypotheses that carry one; None: not scored.
        """
        k = len(self.frames)
        for i, d in enumerate(detections):
            if not isinstance(d, RelativeDetection):
                raise ValueError(f"DetectionEvaluator.add: detections[{i}] is a {type(d).__name__}, "
                                 "not a RelativeDetection")
            if d.cls not in self.classes:
                raise ValueError(f"DetectionEvaluator.add: detections[{i}] has class {d.cls!r}; "
                                 f"known: {', '.join(self.classes)}")
            if d.xy.shape != (2,) or not np.all(np.isfinite(d.xy)) or not np.isfinite(d.confidence):
                raise ValueError(f"DetectionEvaluator.add: detections[{i}] needs a finite (2,) xy and confidence "
                                 f"(frame {k})")
        gxy = _xy(gt_xy, "DetectionEvaluator.add: gt_xy")
        gt_cls = list(gt_cls)
        if len(gt_cls) != len(gxy):
            raise ValueError(f"DetectionEvaluator.add: {len(gxy)} ground-truth positions but {len(gt_cls)} classes")
        for i, c in enumerate(gt_cls):
            if c not in self.classes:
                raise ValueError(f"DetectionEvaluator.add: gt_cls[{i}] is {c!r}; known: {', '.join(self.classes)}")
        ghd = np.full(len(gxy), np.nan) if gt_heading is None else np.asarray(gt_heading, np.float64).reshape(-1)
        if len(ghd) != len(gxy):
            raise ValueError(f"DetectionEvaluator.add: {len(gxy)} ground-truth positions but {len(ghd)} headings")
        self.frames.append({
            "dets": list(detections),
            "dxy": np.array([d.xy for d in detections]).reshape(-1, 2),
            "dcls": np.array([self.classes.index(d.cls) for d in detections], np.int64),
            "conf": np.array([d.confidence for d in detections], np.float64),
            "gxy": gxy, "gcls": np.array([self.classes.index(c) for c in gt_cls], np.int64),
            "dhd": np.array([np.nan if d.heading is None else d.heading for d in detections], np.float64),
            "ghd": ghd,
        })

    # -- matching ----------------------------------------------------------------
    def _matches(self, f: dict, c: int | None, radius: float):
        """(detection indices, gt indices) of a frame's class (None: all classes), and the
        masks selecting that class' detections and ground truth."""
        dm = np.ones(len(f["dcls"]), bool) if c is None else f["dcls"] == c
        gm = np.ones(len(f["gcls"]), bool) if c is None else f["gcls"] == c
        i, j = match(f["dxy"][dm], f["gxy"][gm], radius)
        return np.flatnonzero(dm)[i], np.flatnonzero(gm)[j], dm, gm

    def matched_pairs(self, radius_m: float | None = None) -> list[tuple[RelativeDetection, np.ndarray]]:
        """(hypothesis, true xy) of every same-class match within ``radius_m`` (default:
        the evaluator's), for :func:`fleetsim.detector.grids.extract.fit_calibration` and
        :func:`fleetsim.detector.grids.extract.nees_report`."""
        radius = self.radius_m if radius_m is None else radius_m
        out = []
        for f in self.frames:
            for c in range(len(self.classes)):
                i, j, _, _ = self._matches(f, c, radius)
                out += [(f["dets"][a], f["gxy"][b]) for a, b in zip(i, j)]
        return out

    def curve(self, cls: str | None, radius_m: float):
        """:func:`pr_curve` of one class (None: class-agnostic) over all frames."""
        c = None if cls is None else self.classes.index(cls)
        sel = [(k, f, np.ones(len(f["dcls"]), bool) if c is None else f["dcls"] == c,
                np.ones(len(f["gcls"]), bool) if c is None else f["gcls"] == c) for k, f in enumerate(self.frames)]
        scores = np.concatenate([f["conf"][dm] for _, f, dm, _ in sel]) if sel else np.zeros(0)
        dxy = np.concatenate([f["dxy"][dm] for _, f, dm, _ in sel]) if sel else np.zeros((0, 2))
        dfr = np.concatenate([np.full(dm.sum(), k) for k, _, dm, _ in sel]) if sel else np.zeros(0)
        gxy = np.concatenate([f["gxy"][gm] for _, f, _, gm in sel]) if sel else np.zeros((0, 2))
        gfr = np.concatenate([np.full(gm.sum(), k) for k, _, _, gm in sel]) if sel else np.zeros(0)
        return pr_curve(scores, dxy, dfr, gxy, gfr, radius_m)

    # -- summary -----------------------------------------------------------------
    def _row(self, c: int | None) -> dict:
        tp = fp = fn = 0
        err, turn = [], []
        name = None if c is None else self.classes[c]
        period = SHAPES[name].heading_period if name in SHAPES else 2 * np.pi
        for f in self.frames:
            i, j, dm, gm = self._matches(f, c, self.radius_m)
            tp, fp, fn = tp + len(i), fp + int(dm.sum()) - len(i), fn + int(gm.sum()) - len(j)
            err += list(np.hypot(*(f["dxy"][i] - f["gxy"][j]).T))
            if c is not None:
                est, true = f["dhd"][i], f["ghd"][j]
                ok = np.isfinite(est) & np.isfinite(true)
                turn += list(heading_error(est[ok], true[ok], period))
        p, r = _ratio(tp, tp + fp), _ratio(tp, tp + fn)
        row = {"precision": p, "recall": r, "f1": _f1(p, r),
               "pos_error_m": float(np.mean(err)) if err else None,
               "pos_error_std_m": float(np.std(err)) if err else None, "tp": tp, "fp": fp, "fn": fn}
        if c is not None:
            row["heading_error_deg"] = float(np.degrees(np.mean(turn))) if turn else None
            row["heading_n"] = len(turn)
        for radius in self.ap_radii_m:
            rec, prec, _ = self.curve(name, radius)
            has_gt = tp + fn > 0
            row[f"ap_{radius:g}"] = average_precision(rec, prec) if has_gt else None
            row[f"peak_f1_{radius:g}"] = peak_f1(rec, prec) if has_gt else None
        return row

    def _by_distance(self, classes: Sequence[int] | None = None) -> dict:
        """Same-class matches at the operating radius of ``classes`` (default all), binned
        by range; each bin keeps its counts (``tp_gt``, ``fn`` by the true robot's range,
        ``tp_det``, ``fp`` by the detection's) so episodes can be pooled."""
        cols = {k: {} for k in ("tp_gt", "fn", "tp_det", "fp")}
        errs: dict[int, list] = {}

        def bump(col, ranges):
            for b in np.floor(ranges / self.bin_m).astype(int):
                cols[col][b] = cols[col].get(b, 0) + 1

        for f in self.frames:
            for c in range(len(self.classes)) if classes is None else classes:
                i, j, dm, gm = self._matches(f, c, self.radius_m)
                g_rng, d_rng = np.hypot(*f["gxy"].T), np.hypot(*f["dxy"].T)
                bump("tp_gt", g_rng[j])
                bump("tp_det", d_rng[i])
                bump("fn", g_rng[np.setdiff1d(np.flatnonzero(gm), j)])
                bump("fp", d_rng[np.setdiff1d(np.flatnonzero(dm), i)])
                for b, e in zip(np.floor(g_rng[j] / self.bin_m).astype(int), np.hypot(*(f["dxy"][i] - f["gxy"][j]).T)):
                    errs.setdefault(b, []).append(e)
        bins = sorted(set().union(*[set(v) for v in cols.values()]))
        out = {}
        for b in bins:
            counts = {k: cols[k].get(b, 0) for k in cols}
            e = errs.get(b, [])
            out[f"{b * self.bin_m:g}-{(b + 1) * self.bin_m:g}"] = _distance_bin(
                counts, float(np.mean(e)) if e else None, float(np.std(e)) if e else None)
        return out

    def summary(self) -> dict:
        """All figures as a JSON-ready dict (None where a figure is undefined).

        Keys: ``match_radius_m``, ``frames``, ``n_gt``, ``n_det``; class means
        ``precision``, ``recall``, ``f1``, ``ap_0.3``, ``ap_0.5``, ``peak_f1_0.3``,
        ``peak_f1_0.5`` (means over ``mean_classes``, the classes with ground truth, where
        the figure is defined; all but recall charged for ``stray_hypotheses``, class name ->
        hypotheses of a class without ground truth, by ``gt_class_share``: :func:`class_means`);
        ``precision_all`` (same-class matches over all hypotheses);
        ``pos_error_m`` / ``pos_error_std_m`` over all same-class matched pairs;
        ``heading_error_deg`` over those whose hypothesis carries a heading (``heading_n``
        of them; modulo the class footprint's symmetry, :func:`fleetsim.detector.footprints.heading_error`;
        None where no hypothesis has one or no true heading was given);
        ``per_class`` (name -> the same figures plus ``tp``, ``fp``, ``fn`` and that class'
        ``by_distance``; Table 6.15, Fig. 6.5),
        ``class_agnostic`` (classes ignored when matching) and ``by_distance``
        ("0-1", "1-2", ... m -> precision, recall, pos_error_m, pos_error_std_m, n_gt, n_det and
        the counts tp_gt, fn, tp_det, fp; every class' hypotheses, strays among the false
        positives; Fig. 6.5). :func:`merge_summaries` pools the summaries of several episodes.
        """
        per = {name: self._row(c) for c, name in enumerate(self.classes)}
        out = {"match_radius_m": self.radius_m, "frames": len(self.frames),
               "n_gt": sum(len(f["gcls"]) for f in self.frames), "n_det": sum(len(f["dcls"]) for f in self.frames)}
        keys = ["precision", "recall", "f1"] + [f"{m}_{r:g}" for r in self.ap_radii_m for m in ("ap", "peak_f1")]
        out.update(class_means(per, keys))
        err = [np.hypot(*(a.xy - b)) for a, b in self.matched_pairs()]
        out["pos_error_m"] = float(np.mean(err)) if err else None
        out["pos_error_std_m"] = float(np.std(err)) if err else None
        out["heading_error_deg"], out["heading_n"] = _pool_heading(per.values())
        out["per_class"] = per
        out["class_agnostic"] = self._row(None)
        for c, name in enumerate(self.classes):
            per[name]["by_distance"] = self._by_distance([c])
        out["by_distance"] = self._by_distance()
        return out


CHARGED = ("precision", "f1", "ap_", "peak_f1_")    # class means that stray hypotheses lower (prefixes)


def class_means(per: dict, keys) -> dict:
    """The class means of a run (the frames of one evaluator, or the episodes pooled by
    :func:`merge_summaries`) from its per-class rows: the one rule of both.

    ``per`` maps class name -> row with ``tp``, ``fp``, ``fn`` and the figures ``keys``. Returns
    ``mean_classes``, the classes with ground truth in the run (tp + fn > 0; all if none has);
    ``stray_hypotheses``, class -> hypotheses of a class without ground truth (false
    positives of that class' row); ``gt_class_share`` = 1 - n_stray / n_hyp over all n_hyp
    hypotheses (1 if none); ``precision_all`` = sum tp / n_hyp; and each of ``keys``, its mean
    over ``mean_classes``, times ``gt_class_share`` for precision, F1, AP and peak F1
    (:data:`CHARGED`). Without strays these are the thesis' class means (§6.4); one stray
    among 1,000 hypotheses lowers them by 0.1%. For precision that is the strays charged as
    false positives to the classes with ground truth in proportion to their hypotheses n_c
    (x_c = n_c n_stray / (n_hyp - n_stray) each: tp_c / (n_c + x_c) = share tp_c / n_c); AP is
    charged so at every point of its curve, F1 and peak F1 in the same proportion.
    """
    present = [name for name, row in per.items() if row["tp"] + row["fn"] > 0] or list(per)
    stray = {name: int(row["fp"]) for name, row in per.items() if row["tp"] + row["fn"] == 0 and row["fp"] > 0}
    n_hyp = sum(row["tp"] + row["fp"] for row in per.values())
    share = 1.0 - sum(stray.values()) / n_hyp if n_hyp else 1.0
    out = {"mean_classes": present, "stray_hypotheses": stray, "gt_class_share": share,
           "precision_all": _ratio(sum(row["tp"] for row in per.values()), n_hyp)}
    for k in keys:
        m = _mean(per[name][k] for name in present)
        out[k] = m * share if m is not None and k.startswith(CHARGED) else m
    return out


# ------------------------------------------------------------------ pooling episodes --
_BIN_COUNTS = ("tp_gt", "fn", "tp_det", "fp")


def _distance_bin(counts: dict, err_mean: float | None, err_std: float | None) -> dict:
    """A ``by_distance`` bin from its counts and its matched pairs' error moments."""
    tp_g, fn, tp_d, fp = (counts[k] for k in _BIN_COUNTS)
    return {"precision": _ratio(tp_d, tp_d + fp), "recall": _ratio(tp_g, tp_g + fn),
            "pos_error_m": err_mean, "pos_error_std_m": err_std, "n_gt": tp_g + fn, "n_det": tp_d + fp,
            **{k: int(counts[k]) for k in _BIN_COUNTS}}


def _pool_error(parts) -> tuple[float | None, float | None]:
    """Mean and (population) std of all matched-pair errors from per-episode
    ``(pairs, mean, std)``: exact, through the second moments."""
    parts = [(n, m, s) for n, m, s in parts if n and m is not None]
    n = sum(k for k, _, _ in parts)
    if not n:
        return None, None
    mean = sum(k * m for k, m, _ in parts) / n
    second = sum(k * (s ** 2 + m ** 2) for k, m, s in parts) / n
    return float(mean), float(np.sqrt(max(second - mean ** 2, 0.0)))


def _pool_bins(episodes: list[dict]) -> dict:
    keys = sorted({k for d in episodes for k in d}, key=lambda k: float(k.split("-")[0]))
    out = {}
    for k in keys:
        bins = [d[k] for d in episodes if k in d]
        if any(c not in b for b in bins for c in _BIN_COUNTS):
            raise ValueError("merge_summaries: a by_distance bin has no counts (a summary from an older version)")
        err = _pool_error((b["tp_gt"], b["pos_error_m"], b["pos_error_std_m"]) for b in bins)
        out[k] = _distance_bin({c: sum(b[c] for b in bins) for c in _BIN_COUNTS}, *err)
    return out


def _pool_heading(rows) -> tuple[float | None, int]:
    """Mean heading error (deg) and pair count over rows with ``heading_error_deg`` / ``heading_n``."""
    parts = [(r["heading_n"], r["heading_error_deg"]) for r in rows if r.get("heading_n")]
    n = sum(k for k, _ in parts)
    return (float(sum(k * e for k, e in parts) / n) if n else None), n


def _pool_row(rows: list[dict]) -> dict:
    """A per-class or class-agnostic row over episodes: counts summed, ratios from them."""
    tp, fp, fn = (sum(r[k] for r in rows) for k in ("tp", "fp", "fn"))
    p, r = _ratio(tp, tp + fp), _ratio(tp, tp + fn)
    out = {"precision": p, "recall": r, "f1": _f1(p, r)}
    if "pos_error_m" in rows[0]:
        out["pos_error_m"], out["pos_error_std_m"] = _pool_error(
            (row["tp"], row["pos_error_m"], row["pos_error_std_m"]) for row in rows)
    out.update(tp=tp, fp=fp, fn=fn)
    if any("heading_n" in row for row in rows):             # a summary from before headings has none
        out["heading_error_deg"], out["heading_n"] = _pool_heading(rows)
    for k in rows[0]:
        if k.startswith(("ap_", "peak_f1_")):
            out[k] = _mean(row[k] for row in rows)
    if "by_distance" in rows[0]:
        out["by_distance"] = _pool_bins([row["by_distance"] for row in rows])
    return out


def merge_summaries(summaries: Sequence[dict]) -> dict:
    """The summary of several episodes' frames from their summaries.

    ``summaries`` are all :meth:`PixelCounts.summary` or all :meth:`DetectionEvaluator.summary`
    dicts. Counts (TP / FP / FN, per class, class-agnostic, per distance bin) are summed and
    precision, recall and F1 are computed from the pooled counts — never averaged over
    episodes; class means are taken over the pooled per-class rows by :func:`class_means`,
    the pool being the run (a class with ground truth in any episode is no stray); position
    errors (mean, std) are those of all matched pairs. AP and peak F1 are functionals of a
    precision–recall curve, not counts: per class, the mean over the episodes that define
    them (``ap_pooling``), then charged as the other class means. Adds ``episodes``.
    """
    summaries = list(summaries)
    if not summaries:
        raise ValueError("merge_summaries: no summaries")
    if "per_class" not in summaries[0]:                       # PixelCounts
        out = _pool_row(summaries)
        return {k: out[k] for k in ("precision", "recall", "f1", "tp", "fp", "fn")} | {"episodes": len(summaries)}
    radii = {s["match_radius_m"] for s in summaries}
    if len(radii) != 1:
        raise ValueError(f"merge_summaries: the summaries use different match radii {sorted(radii)}")
    classes = list(summaries[0]["per_class"])
    per = {c: _pool_row([s["per_class"][c] for s in summaries]) for c in classes}
    out = {"match_radius_m": radii.pop(), **{k: sum(s[k] for s in summaries) for k in ("frames", "n_gt", "n_det")}}
    keys = ["precision", "recall", "f1"] + [k for k in summaries[0] if k.startswith(("ap_", "peak_f1_"))]
    out.update(class_means(per, keys))
    out["pos_error_m"], out["pos_error_std_m"] = _pool_error(
        (row["tp"], row["pos_error_m"], row["pos_error_std_m"]) for row in per.values())
    out["heading_error_deg"], out["heading_n"] = _pool_heading(per.values())
    out["per_class"] = per
    out["class_agnostic"] = _pool_row([s["class_agnostic"] for s in summaries])
    out["by_distance"] = _pool_bins([s["by_distance"] for s in summaries])
    out.update(episodes=len(summaries), ap_pooling="mean over episodes")
    return out
