"""localization-uncertainty: detectors trained on ground-truth (GRT) vs EKF poses, evaluated
on GRT and on EKF localization (thesis §6.7, Tables 6.6–6.9).

For each model (DYN-LSTM, DYN-MAP with DIF beside it, CLS, CLS-RAY) and each simulated room
of the thesis (machine room MR, unseen warehouse WH) the thesis' three rows: the GRT-trained
model on GRT data, the GRT-trained model on EKF data, the EKF-trained model on EKF data
(plus DIF on EKF data, Table 6.7). Ours use the shipped ``fast`` weights
(``detector/weights/MODEL-{grt,ekf}.pt``) on fresh seeds; a row whose weights are not
shipped (``cls-grt``, ``cls-ray-*``) is reported ``missing``. The thesis' real-world rows
(REA-BIO, REA-APC) have no simulated counterpart and are left out. Cells: one per (row,
seed), pooled from counts (:mod:`fleetsim.benchmarks.studies.evalrows`).

Summary keys: ``rows`` -> ``MODEL/ROOM/TRAINED-on-LOC`` (``dif/ROOM/ekf``) -> ``precision``,
``recall`` (per pixel for DYN / DIF, class means for CLS), ``pos_error_m`` (CLS),
``frames``, ``thesis_precision_pct``, ``thesis_recall_pct``, ``thesis_pos_error_m``,
``source`` (or ``missing``); ``ekf_training`` -> ``MODEL/ROOM`` -> the change of precision
and recall (percentage points) from training on EKF instead of GRT poses, both on EKF
data, ours and the thesis'; ``seeds``, ``minutes_per_seed``, ``preset``, ``match_radius_m``.
Configuration: ``benchmarks/studies/localization-uncertainty.yaml``.

``preset`` (``--preset NAME``) is the simulator preset of every episode: ``thesis`` (10 Hz,
the rate the shipped weights were trained at, and only Gaussian noise against perfect
landmarks), or ``thesis-field`` for the same at 10 Hz with the localization errors of a real
fleet (:mod:`fleetsim.sim.field`): there the EKF rows carry centimetre / degree pose errors, as
the thesis' Gazebo EKF did. The thesis' figures stay the comparison under either.
"""
from __future__ import annotations

from dataclasses import dataclass

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.core.thesis import THESIS_FIGURES
from fleetsim.benchmarks.studies.evalrows import EvalRow, percent, pool_rows, pr_plots, rows_table, sweep
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.report import NONE, Table
from fleetsim.benchmarks.runner.suite import Study

ROOMS = {"machine_room": "MR", "warehouse": "WH"}
MODELS = ("dyn-lstm", "dyn-map", "dif", "cls", "cls-ray")
_POSES = {"grt": ("grt", "grt"), "grt-on-ekf": ("grt", "ekf"), "ekf": ("ekf", "ekf")}    # trained, evaluated on
# (model, room, trained, evaluated on) -> the thesis' simulated row (§6.7; fleetsim.core.thesis); DIF is not trained.
THESIS = {(m, room, None if m == "dif" else _POSES[loc][0], _POSES[loc][1]): figure
          for (m, room, loc), figure in THESIS_FIGURES.items()
          if m in MODELS and room in ROOMS.values() and loc in _POSES}


@dataclass(frozen=True)
class LocalizationUncertaintyConfig:
    seeds: tuple[int, ...]        # evaluation episodes (never used in training)
    minutes: float                # per seed
    models: tuple[str, ...]       # MODELS names
    worlds: tuple[str, ...]       # machine_room, warehouse
    preset: str                   # the episodes' simulator preset (``--preset``; module docstring)

    def __post_init__(self):
        bad = [m for m in self.models if m not in MODELS] + [w for w in self.worlds if w not in ROOMS]
        if bad:
            raise UnknownName(f"localization-uncertainty: unknown model(s) / world(s) {bad}; models: "
                             f"{', '.join(MODELS)}; worlds: {', '.join(ROOMS)}")
        if not self.seeds or not self.minutes > 0:
            raise UsageError("localization-uncertainty: need seeds and minutes > 0")


def rows(cfg: LocalizationUncertaintyConfig) -> list[EvalRow]:
    out = []
    for (model, room, trained, loc), figure in THESIS.items():
        world = next(w for w, r in ROOMS.items() if r == room)
        if model not in cfg.models or world not in cfg.worlds:
            continue
        name = f"dif/{room}/{loc}" if model == "dif" else f"{model}/{room}/{trained}-on-{loc}"
        out.append(EvalRow(name, model, world, loc, trained=trained, thesis=figure.values, source=figure.source,
                           label=_label(name)))
    return out


def _sweeps(cfg):
    return [sweep("localization-uncertainty", rows(cfg), cfg.seeds, cfg.minutes, cfg.preset)]


def _ekf_training(entries: dict) -> dict:
    """MODEL/ROOM -> precision / recall change (points) of EKF- over GRT-trained, on EKF data."""
    out = {}
    for name, e in entries.items():
        model, room, how = name.split("/")
        if how != "ekf-on-ekf" or f"{model}/{room}/grt-on-ekf" not in entries:
            continue
        g = entries[f"{model}/{room}/grt-on-ekf"]
        d = {}
        for key, tkey in (("precision", "thesis_precision_pct"), ("recall", "thesis_recall_pct")):
            a, b = percent(e, key), percent(g, key)
            d[f"{key}_change_pts"] = None if a is None or b is None else a - b
            d[f"thesis_{key}_change_pts"] = e[tkey] - g[tkey]
        out[f"{model}/{room}"] = d
    return out


def _summarize(cfg, results, quick):
    entries = pool_rows(rows(cfg), _sweeps(cfg)[0], results[0])
    return {"study": "localization-uncertainty", "quick": quick, "machine": machine_info(), "seeds": list(cfg.seeds),
            "minutes_per_seed": cfg.minutes, "preset": cfg.preset, "match_radius_m": 0.5, "rows": entries,
            "ekf_training": _ekf_training(entries)}


def _row_objects(summary: dict) -> list[EvalRow]:
    return [EvalRow(n, n.split("/")[0], "", "", label=_label(n)) for n in summary["rows"]]


def _label(name: str) -> str:
    model, room, how = name.split("/")
    if model == "dif":
        return f"DIF on SIM-{room} EKF"
    trained, _, loc = how.partition("-on-")
    return f"{model.upper()} {trained.upper()} on SIM-{room} {loc.upper()}"


def _tables(s: dict) -> list[Table]:
    under = f" under preset `{s['preset']}`" if "preset" in s else ""   # files from before the key: thesis
    setup = f"Seeds {s['seeds']}, {s['minutes_per_seed']:g} min each, fresh episodes{under}; shipped `fast` weights."
    out = []
    for models, title, err in ((("dyn-lstm", "dyn-map", "dif"), "dynamic detection (Tables 6.6, 6.7; per pixel)", False),
                               (("cls", "cls-ray"), "robot classification (Tables 6.8, 6.9; class means)", True)):
        rs = [r for r in _row_objects(s) if r.model in models]
        if rs:
            note = setup + (" Match radius 0.5 m (ours; the thesis states none)." if err else "")
            out.append(rows_table(f"Trained on GRT vs EKF poses: {title}", rs, s["rows"], note, with_error=err))
    lines = []
    for key, d in s["ekf_training"].items():
        cells = []
        for m in ("precision", "recall"):
            ours, th = d[f"{m}_change_pts"], d[f"thesis_{m}_change_pts"]
            cells += [NONE if ours is None else f"{ours:+.2f}", f"{th:+.2f}",
                      NONE if ours is None else f"{ours - th:+.2f}"]
        lines.append((key,) + tuple(cells))
    if lines:
        out.append(Table("Training on EKF instead of GRT poses, evaluated on EKF data (percentage points)",
                         ("model/room", "precision change", "thesis", "difference", "recall change", "thesis",
                          "difference"), tuple(lines),
                         "Thesis: training with localization error raises precision on EKF data (§6.7.1)."))
    return out


def _plots(s: dict) -> dict:
    return pr_plots(s["rows"], "trained on GRT / EKF poses (§6.7)", {n: _label(n) for n in s["rows"]})


STUDY = Study("localization-uncertainty", LocalizationUncertaintyConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
