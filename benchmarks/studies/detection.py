"""detection: the shipped detectors on fresh episodes, beside the thesis' simulation rows.

The rows, each evaluated with :func:`fleetsim.data.evaluate.evaluate` on the same
seeds (never used in training; the evaluation refuses training pairs), one cell per (row,
seed), pooled from counts (:mod:`fleetsim.benchmarks.studies.evalrows`):

* ``cls_wh_ekf`` — CLS, unseen warehouse, EKF (thesis Table 6.8),
  ``cls_pre_wh_ekf`` — the CLS trained on DYN-MAP-gated input and run behind that gate
  (§6.10, §7.3; ``detector/weights/cls-pre-dyn-map-ekf.pt``), ``cls_pre_wh_ekf_free_space``
  — the same with the free-space check on its hypotheses (:mod:`fleetsim.detector.free_space`, ours:
  what the cooperative-localization runner uses), and ``geom_wh_ekf``, the classical
  baseline, on the same episodes; ``cls_pre_wh_ekf_free_space_track`` and ``geom_wh_ekf_track``
  are those two with class tracking (:mod:`fleetsim.detector.tracking`, ours: one hypothesis per robot,
  of the class its track over the past frames has most evidence for); ``points_wh_ekf`` and
  ``points_wh_ekf_track`` — CLS-POINTS (:mod:`fleetsim.detector.points.features`, ours: the scan-point
  detector), single frame and tracked, on the same episodes;
* ``dyn_lstm_wh_ekf`` — DYN-LSTM, warehouse, EKF (Table 6.6);
* ``dyn_map_mr_ekf`` — DYN-MAP, machine room, EKF (Table 6.7) and
  ``dif_mr_ekf`` (DIF, Table 6.7) on the same episodes;
* ``points_{mr,lab,storage}_ekf_track`` and ``geom_{mr,lab,storage}_ekf_track`` — CLS-POINTS
  and geom, both tracked, in the machine room, the lab and a generated room of the
  ``storage`` theme that CLS-POINTS never trained on (``benchmarks/studies/worlds/``);
  the table "by room" sets their F1 side by side with the warehouse rows';
* ``points_wh_ekf_track_range`` — CLS-POINTS tracked in the warehouse, scored on every robot
  within the scanners' range rather than the grid's (``fleetsim eval --beyond-grid``), with a
  table by 1 m range bin;
* ``points_wh10_ekf_track`` and ``geom_wh10_ekf_track`` — the two tracked warehouse rows again
  on ``wide_seeds`` (ten episodes), whose pooled figures vary less from one seed pair to the next;
* ``dyn_stack_mr`` — DYN-STACK, per beam, its ego standing in the machine room (thesis
  Table 6.3, the room it was trained in; ours trained on generated rooms, the shipped
  machine room unseen).

The thesis' figures of every row are :data:`fleetsim.core.thesis.THESIS_FIGURES`.

Summary keys: ``rows`` -> name -> ``precision``, ``recall`` (class means for CLS / geom, per
pixel for DYN), ``pos_error_m``, ``ap_0.3``, ``ap_0.5`` (mean over seeds), ``match_radius_m``
(0.5 m), ``frames``, for CLS / geom ``nees`` (the hypotheses' NEES against their calibrated
covariances, over all seeds' matched pairs), ``details`` (per class, per distance), the
thesis' ``thesis_precision_pct``, ``thesis_recall_pct``, ``thesis_pos_error_m`` — or
``missing`` where the shipped weights are; ``seeds``, ``minutes_per_seed``.
Configuration: ``benchmarks/studies/detection.yaml``.
"""
from __future__ import annotations

from dataclasses import dataclass

from fleetsim.core.errors import UsageError
from fleetsim.core.thesis import thesis_figures
from fleetsim.detector.grids.robot_grid import THESIS
from fleetsim.benchmarks.runner.config import load_targets, meets
from fleetsim.benchmarks.studies.evalrows import EvalRow, percent, pool_rows, pr_plots, rows_table, sweep
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.report import NONE, Table
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.runner.sweep import Sweep

CLS_WH = thesis_figures("cls", "WH", "ekf")      # the thesis' CLS, unseen warehouse: what CLS / CLS-POINTS meet
_DYN_STACK_UNKNOWN = "{:.2f} / {:.2f}".format(*thesis_figures("dyn-stack", "unknown room", "static"))
ROWS = (
    EvalRow("cls_wh_ekf", "cls", "warehouse", "ekf", thesis=CLS_WH, source="Table 6.8"),
    EvalRow("cls_pre_wh_ekf", "cls", "warehouse", "ekf", preprocess="dyn-map", weights_file="cls-pre-dyn-map-ekf.pt",
            thesis=CLS_WH, source="Table 6.8 (the thesis' CLS, no gate)"),
    EvalRow("cls_pre_wh_ekf_free_space", "cls", "warehouse", "ekf", preprocess="dyn-map",
            weights_file="cls-pre-dyn-map-ekf.pt", free_space=True, thesis=CLS_WH,
            source="Table 6.8 (the thesis' CLS, no gate, no free-space check)"),
    EvalRow("cls_pre_wh_ekf_free_space_track", "cls", "warehouse", "ekf", preprocess="dyn-map",
            weights_file="cls-pre-dyn-map-ekf.pt", free_space=True, track=True, thesis=CLS_WH,
            source="Table 6.8 (the thesis' CLS, per scan)"),
    EvalRow("geom_wh_ekf", "geom", "warehouse", "ekf"),
    EvalRow("geom_wh_ekf_track", "geom", "warehouse", "ekf", track=True),
    EvalRow("points_wh_ekf", "cls-points", "warehouse", "ekf", thesis=CLS_WH,
            source="Table 6.8 (the thesis' grid CLS)"),
    EvalRow("points_wh_ekf_track", "cls-points", "warehouse", "ekf", track=True, thesis=CLS_WH,
            source="Table 6.8 (the thesis' grid CLS, per scan)"),
    EvalRow("dyn_lstm_wh_ekf", "dyn-lstm", "warehouse", "ekf", thesis=thesis_figures("dyn-lstm", "WH", "ekf"),
            source="Table 6.6"),
    EvalRow("dyn_map_mr_ekf", "dyn-map", "machine_room", "ekf", thesis=thesis_figures("dyn-map", "MR", "ekf"),
            source="Table 6.7"),
    EvalRow("dif_mr_ekf", "dif", "machine_room", "ekf", thesis=thesis_figures("dif", "MR", "ekf"),
            source="Table 6.7"),
    EvalRow("dyn_stack_mr", "dyn-stack", "machine_room", "ekf",
            thesis=thesis_figures("dyn-stack", "known room", "static"),
            source=f"Table 6.3, known room (unknown room: {_DYN_STACK_UNKNOWN})"),
) + tuple(EvalRow(f"{model}_{tag}_ekf_track", name, world, "ekf", track=True)
          for tag, world in (("mr", "machine_room"), ("lab", "lab"), ("storage", "gen_storage_7"))
          for model, name in (("points", "cls-points"), ("geom", "geom"))) + (
    EvalRow("points_wh_ekf_track_range", "cls-points", "warehouse", "ekf", track=True, beyond_grid=True,
            label="points_wh_ekf_track, every robot within 30 m"),)
# The two tracked warehouse rows again on more seeds (``wide_seeds``): their figures with a smaller spread.
WIDE_ROWS = (EvalRow("points_wh10_ekf_track", "cls-points", "warehouse", "ekf", track=True),
             EvalRow("geom_wh10_ekf_track", "geom", "warehouse", "ekf", track=True))
GRID_HALF_M = THESIS.half_extent_m      # 5.6 m: robots beyond it are outside every grid row
ROOMS = (("warehouse", "wh"), ("warehouse, 10 seeds", "wh10"), ("machine room", "mr"), ("lab", "lab"),
         ("storage (generated, unseen theme)", "storage"))


@dataclass(frozen=True)
class DetectionConfig:
    seeds: tuple[int, ...]      # evaluation episodes, the same for every row
    minutes: float              # per seed
    wide_seeds: tuple[int, ...] = ()   # the episodes of WIDE_ROWS (none: not run)

    def __post_init__(self):
        if not self.seeds or not self.minutes > 0:
            raise UsageError("detection: need seeds and minutes > 0")


def _sweeps(cfg):
    main = sweep("detection", ROWS, cfg.seeds, cfg.minutes)
    wide = sweep("detection", WIDE_ROWS, cfg.wide_seeds, cfg.minutes)
    return [Sweep("detection", main.fn, main.cells + wide.cells)]


def _summarize(cfg, results, quick):
    return {"study": "detection", "quick": quick, "machine": machine_info(), "seeds": list(cfg.seeds),
            "wide_seeds": list(cfg.wide_seeds), "minutes_per_seed": cfg.minutes,
            "rows": pool_rows(ROWS + WIDE_ROWS, _sweeps(cfg)[0], results[0])}


def _pct(e, key):
    v = percent(e, key)
    return NONE if v is None else f"{v:.2f}"


def _nees(e):
    n = e.get("nees")
    return NONE if not n or n["mean_nees"] is None else f"{n['mean_nees']:.2f} (n={n['n']})"


def _heading(e):
    """Mean heading error of the matched hypotheses that carry one (CLS-POINTS' footprint fit)."""
    v = (e.get("details") or {}).get("heading_error_deg")
    return NONE if v is None else f"{v:.1f}"


def _tables(s):
    return [rows_table("Shipped detectors beside the thesis' simulation rows", ROWS, s["rows"],
                       f"Seeds {s['seeds']}, {s['minutes_per_seed']:g} min each; match radius 0.5 m (ours); AP is "
                       "the mean over seeds; NEES of matched hypotheses, 2 expected; heading error of the "
                       "matched hypotheses that estimate one (CLS-POINTS, from its footprint fit; the "
                       "Rob@Work's modulo 180°).",
                       extra=(("AP@0.3 %", lambda e: _pct(e, "ap_0.3")), ("AP@0.5 %", lambda e: _pct(e, "ap_0.5")),
                              ("NEES", _nees), ("heading err. °", _heading))),
            _wide_table(s), _rooms_table(s), _range_table(s), _targets_table(s)]


def _wide_table(s) -> Table:
    return rows_table(f"The warehouse on {len(s.get('wide_seeds', []))} seeds: CLS-POINTS and geom, tracked", WIDE_ROWS,
                      s["rows"], f"Seeds {s.get('wide_seeds')}, {s['minutes_per_seed']:g} min each, the same "
                      "episodes for both rows; the rows above use the first two.",
                      extra=(("AP@0.3 %", lambda e: _pct(e, "ap_0.3")), ("NEES", _nees), ("heading err. °", _heading)))


def _range_table(s) -> Table:
    """CLS-POINTS, tracked, scored on every robot within the scanners' range, per 1 m bin."""
    row = s["rows"].get("points_wh_ekf_track_range", {})
    bins = (row.get("details") or {}).get("by_distance") or {}
    fmt = lambda v, scale=100, f="{:.1f}": NONE if v is None else f.format(scale * v)  # noqa: E731
    lines = tuple((b + (" (beyond the grid)" if float(b.split("-")[0]) >= GRID_HALF_M else ""), str(v["n_gt"]),
                   fmt(v["recall"]), fmt(v["precision"]), fmt(v["pos_error_m"], 1, "{:.3f}"))
                  for b, v in bins.items() if v["n_gt"] or v["n_det"])
    return Table("CLS-POINTS beyond the grid: every robot within 30 m, tracked, by range",
                 ("range (m)", "robots", "recall %", "precision %", "pos. error m"), lines,
                 "Row points_wh_ekf_track_range: the warehouse episodes of the other rows, ground truth every robot "
                 f"that at least 5 beams hit within the scanners' range; the grid rows stop at {GRID_HALF_M:g} m.")


def _rooms_table(s) -> Table:
    """CLS-POINTS against geom, both tracked, room by room: class-mean F1 on the same episodes."""
    def pr(r):
        return NONE if r.get("precision") is None else f"{_pct(r, 'precision')} / {_pct(r, 'recall')}"

    def anyclass(r):
        return pr(r.get("details", {}).get("class_agnostic") or {})

    lines = []
    for label, tag in ROOMS:
        p, g = s["rows"].get(f"points_{tag}_ekf_track", {}), s["rows"].get(f"geom_{tag}_ekf_track", {})
        fp, fg = (r.get("details", {}).get("f1") for r in (p, g))
        ahead = NONE if fp is None or fg is None else "yes" if fp >= fg else "no"
        lines.append((label, pr(p), NONE if fp is None else f"{fp:.3f}", anyclass(p), pr(g),
                      NONE if fg is None else f"{fg:.3f}", anyclass(g), ahead))
    return Table("CLS-POINTS against geom, both tracked, by room",
                 ("room", "CLS-POINTS precision / recall %", "CLS-POINTS F1", "any class", "geom precision / recall %",
                  "geom F1", "any class", "CLS-POINTS ahead"), tuple(lines),
                 "Same episodes per room (two seeds; the warehouse also on ten), EKF poses; the storage room is "
                 "`benchmarks/studies/worlds/gen_storage_7.yaml` "
                 "(`fleetsim generate --theme storage --seed 7`), a theme CLS-POINTS never trained on. The lab is the "
                 "world its operating point and calibration were chosen on (other seeds). \"any class\": the same "
                 "hypotheses matched with the classes ignored (a robot found but given the other class counts).")


TARGET_METRICS = ("precision", "recall", "pos_error_m", "ap_0.3")


def _targets_table(s) -> Table:
    """Each target of ``benchmarks/studies/detection.yaml`` (``ROW_METRIC: ">= 95%"``, METRIC one of
    :data:`TARGET_METRICS`) beside what that row measured."""
    lines = []
    for key, wanted in load_targets("detection").items():
        found = [(key[:-len(m) - 1], m) for m in TARGET_METRICS if key.endswith("_" + m)]
        if not found or found[0][0] not in {r.name for r in ROWS + WIDE_ROWS}:
            raise UsageError(f"benchmarks/studies/detection.yaml: target {key!r} must be ROW_METRIC with a row of "
                             f"{', '.join(r.name for r in ROWS + WIDE_ROWS)} and a metric of {', '.join(TARGET_METRICS)}")
        row, metric = found[0]
        v = s["rows"].get(row, {}).get(metric)
        shown = NONE if v is None else f"{v:.3f} m" if metric == "pos_error_m" else \
            f"{v:.3f}" if metric == "ap_0.3" else f"{100 * v:.2f}%"
        met = NONE if v is None else "yes" if meets(v, wanted) else "no"
        lines.append((f"{row} {metric}", shown, wanted, met))
    return Table("Targets (benchmarks/studies/detection.yaml)", ("target", "measured", "wanted", "met"), tuple(lines))


def _plots(s):
    return pr_plots(s["rows"], "detection, ours vs thesis")


STUDY = Study("detection", DetectionConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
