"""distance-shape: robot detection against distance and robot shape (thesis §6.9: Fig. 6.5,
Table 6.15).

The shipped CLS (``cls-ekf``; CLS-RAY where shipped, else ``missing``), CLS-POINTS
(``cls-points-ekf``, the scan-point detector) and ``geom``, the
classical footprint-fit baseline, on the same fresh episodes of ``world``. Per robot type
(Care-O-bot ``cob``, round; Rob@Work ``raw``, rectangular): precision, recall and mean
position error (Table 6.15); per 1 m range bin, all types and per type: precision (by the
detection's range), recall and position error mean / std (by the true robot's range) — the
thesis' Fig. 6.5 plots the position error's mean and std per bin and type. Matching is
one-to-one within 0.5 m (ours). Cells: one per (model, seed), pooled from counts
(:mod:`fleetsim.benchmarks.studies.evalrows`).

The thesis measured both on real-world data (REA-APC, REA-BIO) with its CTD models (trained
on simulation, then on real data); it prints Table 6.15's figures, which stand beside ours
for reading, not for subtraction (other data, other models), and gives Fig. 6.5 only as a
plot, so no figure of it is quoted.

Summary keys: ``rows`` -> model -> ``precision``, ``recall``, ``pos_error_m``, ``frames``,
``per_class`` (type -> precision, recall, pos_error_m, pos_error_std_m, tp, fp, fn),
``by_distance`` ("0-1", ... m -> precision, recall, pos_error_m, pos_error_std_m, n_gt,
n_det), ``by_distance_per_class`` (type -> the same bins), or ``missing``;
``thesis_table_6_15``; ``world``, ``localization``, ``seeds``, ``minutes_per_seed``,
``match_radius_m``. Configuration: ``benchmarks/studies/distance-shape.yaml``.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.core.recording import LOCALIZATION_MODES
from fleetsim.benchmarks.studies.evalrows import EvalRow, pool_rows, sweep
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.report import NONE, Table
from fleetsim.benchmarks.runner.suite import Study

MODELS = ("cls", "cls-ray", "cls-points", "geom")
TYPES = ("cob", "raw")
THESIS_MODEL = {"cls": "CTD-CLS", "cls-ray": "CTD-RAY"}
# Table 6.15 (REA data, CTD models): (model, room) -> type -> (precision %, recall %, mean position error m)
THESIS_TABLE_6_15 = {
    "CTD-CLS/REA-APC": {"cob": (98.20, 82.68, 0.110), "raw": (80.96, 46.12, 0.174)},
    "CTD-CLS/REA-BIO": {"cob": (98.86, 90.01, 0.180), "raw": (45.21, 18.77, 0.213)},
    "CTD-RAY/REA-APC": {"cob": (98.40, 65.93, 0.095), "raw": (89.71, 53.99, 0.116)},
    "CTD-RAY/REA-BIO": {"cob": (92.82, 86.42, 0.168), "raw": (71.25, 32.86, 0.182)},
}
ROW_KEYS = ("precision", "recall", "pos_error_m", "pos_error_std_m", "tp", "fp", "fn")
BIN_KEYS = ("precision", "recall", "pos_error_m", "pos_error_std_m", "n_gt", "n_det")


@dataclass(frozen=True)
class DistanceShapeConfig:
    world: str
    localization: str
    seeds: tuple[int, ...]
    minutes: float
    models: tuple[str, ...]       # MODELS names

    def __post_init__(self):
        bad = [m for m in self.models if m not in MODELS]
        if bad or not self.models:
            raise UnknownName(f"distance-shape: unknown model(s) {bad}; models: {', '.join(MODELS)}")
        if self.localization not in LOCALIZATION_MODES or not self.seeds or not self.minutes > 0:
            raise UsageError("distance-shape: localization grt|ekf, seeds and minutes > 0 needed")


def rows(cfg: DistanceShapeConfig) -> list[EvalRow]:
    return [EvalRow(m, m, cfg.world, cfg.localization) for m in cfg.models]


def _sweeps(cfg):
    return [sweep("distance-shape", rows(cfg), cfg.seeds, cfg.minutes)]


def _bins(d: dict) -> dict:
    return {k: {f: b[f] for f in BIN_KEYS} for k, b in d.items()}


def _compact(e: dict) -> dict:
    if "missing" in e:
        return {"missing": e["missing"]}
    per = e["details"]["per_class"]
    return {"precision": e["precision"], "recall": e["recall"], "pos_error_m": e["pos_error_m"], "frames": e["frames"],
            "per_class": {t: {k: per[t][k] for k in ROW_KEYS} for t in TYPES},
            "by_distance": _bins(e["details"]["by_distance"]),
            "by_distance_per_class": {t: _bins(per[t]["by_distance"]) for t in TYPES}}


def _summarize(cfg, results, quick):
    entries = pool_rows(rows(cfg), _sweeps(cfg)[0], results[0])
    return {"study": "distance-shape", "quick": quick, "machine": machine_info(), "world": cfg.world,
            "localization": cfg.localization, "seeds": list(cfg.seeds), "minutes_per_seed": cfg.minutes,
            "match_radius_m": 0.5, "rows": {m: _compact(e) for m, e in entries.items()},
            "thesis_table_6_15": {k: {t: list(v) for t, v in d.items()} for k, d in THESIS_TABLE_6_15.items()}}


def _pct(v):
    return NONE if v is None else f"{100 * v:.2f}"


def _m(v):
    return NONE if v is None else f"{v:.3f}"


def _thesis(model: str, t: str, i: int, fmt: str) -> str:
    name = THESIS_MODEL.get(model)
    if name is None:
        return NONE
    return " / ".join(fmt.format(THESIS_TABLE_6_15[f"{name}/{room}"][t][i]) for room in ("REA-APC", "REA-BIO"))


def _tables(s: dict) -> list[Table]:
    setup = (f"{s['world']}, {s['localization'].upper()}; seeds {s['seeds']}, {s['minutes_per_seed']:g} min each; "
             f"match radius {s['match_radius_m']} m (ours).")
    shape = []
    for model, e in s["rows"].items():
        for t in TYPES:
            th = (_thesis(model, t, 0, "{:.2f}"), _thesis(model, t, 1, "{:.2f}"), _thesis(model, t, 2, "{:.3f}"))
            if "missing" in e:
                shape.append((model, t, f"missing: {e['missing']}", NONE, NONE) + th)
                continue
            r = e["per_class"][t]
            shape.append((model, t, _pct(r["precision"]), _pct(r["recall"]), _m(r["pos_error_m"])) + th)
    out = [Table("Per robot type (Table 6.15)",
                 ("model", "robot", "precision %", "recall %", "pos. error m", "thesis precision % (APC / BIO)",
                  "thesis recall % (APC / BIO)", "thesis pos. error m (APC / BIO)"), tuple(shape),
                 setup + " Thesis: its CTD models on real-world data (REA-APC / REA-BIO), so no difference is "
                         "taken; it found the round Care-O-bot easier than the rectangular Rob@Work in every "
                         "metric (§6.9).")]
    for model, e in s["rows"].items():
        if "missing" in e:
            continue
        lines = []
        for k, b in e["by_distance"].items():
            per = [e["by_distance_per_class"][t].get(k, {}) for t in TYPES]
            err = NONE if b["pos_error_m"] is None else f"{b['pos_error_m']:.3f} ± {b['pos_error_std_m']:.3f}"
            lines.append((k, _pct(b["precision"]), _pct(b["recall"]), err,
                          *[_m(p.get("pos_error_m")) for p in per], str(b["n_gt"]), str(b["n_det"]), NONE))
        out.append(Table(f"{model} by distance (Fig. 6.5)",
                         ("range m", "precision %", "recall %", "pos. error m (mean ± std)", "cob error m",
                          "raw error m", "robots", "detections", "thesis"), tuple(lines),
                         "Fig. 6.5 gives the thesis' errors per 1 m bin only as a plot (REA data): no figure to "
                         "quote. It saw the Care-O-bot's error grow with distance."))
    return out


def _centres(bins: dict) -> np.ndarray:
    return np.array([np.mean([float(x) for x in k.split("-")]) for k in bins])


def _plots(s: dict) -> dict:
    done = {m: e for m, e in s["rows"].items() if "missing" not in e}

    def pr(fig):
        ax = fig.add_subplot()
        for i, (m, e) in enumerate(done.items()):
            b = e["by_distance"]
            x = _centres(b)
            for key, style in (("precision", "-o"), ("recall", "--s")):
                y = [np.nan if v[key] is None else 100 * v[key] for v in b.values()]
                ax.plot(x, y, style, color=f"C{i}", ms=3, label=f"{m} {key}")
        ax.set_xlabel("range (m), 1 m bins")
        ax.set_ylabel("%")
        ax.set_ylim(0, 102)
        ax.set_title(f"precision / recall vs distance ({s['world']}, {s['localization'].upper()})", fontsize=10)
        ax.legend(fontsize=7)

    def error(fig):
        ax = fig.add_subplot()
        k = 0
        for m, e in done.items():
            for t in TYPES:
                b = e["by_distance_per_class"][t]
                x = _centres(b) + 0.1 * (k - 1.5)
                y = [np.nan if v["pos_error_m"] is None else v["pos_error_m"] for v in b.values()]
                sd = [0 if v["pos_error_std_m"] is None else v["pos_error_std_m"] for v in b.values()]
                ax.errorbar(x, y, yerr=sd, fmt="o", ms=3, capsize=2, label=f"{m} {t}")
                k += 1
        ax.set_xlabel("range of the true robot (m), 1 m bins")
        ax.set_ylabel("position error (m), mean ± std")
        ax.set_title("position error vs distance per robot type (cf. Fig. 6.5)", fontsize=10)
        ax.legend(fontsize=7)
    return {"distance_pr": pr, "distance_error": error}


STUDY = Study("distance-shape", DistanceShapeConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
