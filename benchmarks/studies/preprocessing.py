"""preprocessing: the classifier with and without the pre-processing stage (thesis §6.10,
Tables 6.16 / 6.17).

The pre-processing stage gates the classifier's input with a dynamic detector: pixels whose
``p_dyn`` (DYN-LSTM or DYN-MAP, shipped weights of the same localization mode) exceeds the
threshold, dilated by the 0.3 m label disc, are kept and all others zeroed
(:class:`fleetsim.detector.grids.preprocess.DynamicGate`, ``fleetsim eval --preprocess``). Rows, all on the
same fresh episodes: the shipped CLS (and CLS-RAY, ``missing`` until shipped) without
gating, gated by DYN-LSTM, gated by DYN-MAP — as in the thesis, a classifier trained on
ungated input; a CLS *trained* on gated input (``detector/weights/cls-pre-GATE-LOC.pt``,
not shipped: ``missing``); the thesis' fourth row, pixels kept by the true robot positions,
is not run (ground truth never reaches a detector's input here, docs/design.md). Cells: one per
(row, seed), pooled from counts (:mod:`fleetsim.benchmarks.studies.evalrows`).

The thesis measured on real-world data (REA-APC, REA-BIO) with its CTD models, so its
figures stand beside ours, and the comparable quantity is the *change* that gating makes
against the ungated row (``change``; the thesis: precision down, recall up in most cases).

Summary keys: ``rows`` -> ``CLASSIFIER`` / ``CLASSIFIER+GATE`` / ``CLASSIFIER-trained-gated+GATE`` ->
``precision``, ``recall`` (class means), ``pos_error_m``, ``frames``, ``classifier``,
``gate``, ``thesis_apc`` / ``thesis_bio`` ([precision %, recall %, error m] or None),
``change`` (``precision_pts``, ``recall_pts``, ``pos_error_m`` against the ungated row, and
the thesis' ``thesis_apc`` / ``thesis_bio`` changes) — or ``missing`` / ``not_run``;
``world``, ``localization``, ``seeds``, ``minutes_per_seed``, ``match_radius_m``.
Configuration: ``benchmarks/studies/preprocessing.yaml``.
"""
from __future__ import annotations

from dataclasses import dataclass

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.core.recording import LOCALIZATION_MODES
from fleetsim.benchmarks.studies.evalrows import EvalRow, bars, percent, pool_rows, sweep
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.report import NONE, Table
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.studies.sim2real import THESIS as SIM2REAL_THESIS

CLASSIFIERS = ("cls", "cls-ray")
GATES = ("dyn-lstm", "dyn-map")
THESIS_GATE = {None: "BOTH", "dyn-lstm": "LSTM", "dyn-map": "MAP", "truth": ""}


def _ctd_real_rooms(model: str) -> dict:
    """The CTD model's real-room rows, as the sim2real study quotes them (the same rows)."""
    rows = SIM2REAL_THESIS[model][2]["CTD"]
    return {"APC": rows["REA-APC"], "BIO": rows["REA-BIO"]}


# Tables 6.16 (CLS-CTD) / 6.17 (CLS-RAY-CTD): (classifier, input) -> room -> (precision %, recall %, error m);
# the input of both gates is the CTD model of Tables 6.13 / 6.14 (sim2real)
THESIS = {
    ("cls", "BOTH"): _ctd_real_rooms("cls"),
    ("cls", ""): {"APC": (88.90, 67.64, 0.143), "BIO": (81.91, 50.04, 0.166)},
    ("cls", "LSTM"): {"APC": (84.92, 74.41, 0.128), "BIO": (67.60, 86.39, 0.218)},
    ("cls", "MAP"): {"APC": (75.14, 69.02, 0.167), "BIO": (59.93, 75.00, 0.225)},
    ("cls-ray", "BOTH"): _ctd_real_rooms("cls-ray"),
    ("cls-ray", ""): {"APC": (94.78, 79.88, 0.100), "BIO": (81.79, 67.50, 0.141)},
    ("cls-ray", "LSTM"): {"APC": (91.56, 74.31, 0.111), "BIO": (63.36, 58.68, 0.176)},
    ("cls-ray", "MAP"): {"APC": (84.95, 75.61, 0.109), "BIO": (53.50, 56.49, 0.191)},
}
TRUTH_NOT_RUN = "pixels kept by the true robot positions: ground truth never reaches a detector's input here"


@dataclass(frozen=True)
class PreprocessingConfig:
    world: str
    localization: str
    seeds: tuple[int, ...]
    minutes: float
    classifiers: tuple[str, ...]    # cls, cls-ray
    gates: tuple[str, ...]          # dyn-lstm, dyn-map

    def __post_init__(self):
        bad = [c for c in self.classifiers if c not in CLASSIFIERS] + [g for g in self.gates if g not in GATES]
        if bad or not self.classifiers:
            raise UnknownName(f"preprocessing: unknown classifier(s) / gate(s) {bad}; classifiers: "
                             f"{', '.join(CLASSIFIERS)}; gates: {', '.join(GATES)}")
        if self.localization not in LOCALIZATION_MODES or not self.seeds or not self.minutes > 0:
            raise UsageError("preprocessing: localization grt|ekf, seeds and minutes > 0 needed")


def _name(classifier: str, gate: str | None, trained_gated: bool = False) -> str:
    if gate is None:
        return classifier
    return f"{classifier}{'-trained-gated' if trained_gated else ''}+{gate}"


def rows(cfg: PreprocessingConfig) -> list[EvalRow]:
    out = []
    for c in cfg.classifiers:
        base = dict(model=c, world=cfg.world, localization=cfg.localization)
        out.append(EvalRow(_name(c, None), **base))
        out += [EvalRow(_name(c, g), preprocess=g, **base) for g in cfg.gates]
        out.append(EvalRow(_name(c, "truth"), not_run=TRUTH_NOT_RUN, **base))
        out += [EvalRow(_name(c, g, True), preprocess=g, weights_file=f"{c}-pre-{g}-{cfg.localization}.pt", **base)
                for g in cfg.gates]
    return out


def _sweeps(cfg):
    return [sweep("preprocessing", rows(cfg), cfg.seeds, cfg.minutes)]


def _thesis(classifier: str, gate: str | None, trained_gated: bool) -> dict:
    t = None if trained_gated else THESIS.get((classifier, THESIS_GATE[gate]))
    return {"thesis_apc": list(t["APC"]) if t else None, "thesis_bio": list(t["BIO"]) if t else None}


def _change(e: dict, base: dict) -> dict | None:
    if "precision" not in e or "precision" not in base:
        return None
    out = {}
    for key in ("precision", "recall"):
        a, b = percent(e, key), percent(base, key)
        out[f"{key}_pts"] = None if a is None or b is None else a - b
    a, b = e.get("pos_error_m"), base.get("pos_error_m")
    out["pos_error_m"] = None if a is None or b is None else a - b
    for room in ("apc", "bio"):
        t, tb = e.get(f"thesis_{room}"), base.get(f"thesis_{room}")
        out[f"thesis_{room}"] = None if not t or not tb else [t[0] - tb[0], t[1] - tb[1], t[2] - tb[2]]
    return out


def _summarize(cfg, results, quick):
    rs = rows(cfg)
    entries = pool_rows(rs, _sweeps(cfg)[0], results[0])
    out = {}
    for r in rs:
        e = entries[r.name]
        gate = "truth" if r.not_run else r.preprocess
        trained_gated = r.weights_file is not None
        keep = {k: e[k] for k in ("precision", "recall", "pos_error_m", "frames", "missing", "not_run") if k in e}
        out[r.name] = {**keep, "classifier": r.model, "gate": gate, "trained_on_gated": trained_gated,
                       **_thesis(r.model, gate, trained_gated)}
    for name, e in out.items():
        if e["gate"] is not None:
            e["change"] = _change(e, out[e["classifier"]])
    return {"study": "preprocessing", "quick": quick, "machine": machine_info(), "world": cfg.world,
            "localization": cfg.localization, "seeds": list(cfg.seeds), "minutes_per_seed": cfg.minutes,
            "match_radius_m": 0.5, "rows": out}


def _fmt(v, fmt):
    return NONE if v is None else fmt.format(v)


def _triple(t, signed=False):
    if not t:
        return NONE
    s = "+" if signed else ""
    return f"{t[0]:{s}.2f} / {t[1]:{s}.2f} / {t[2]:{s}.3f}"


def _tables(s: dict) -> list[Table]:
    lines, changes = [], []
    for name, e in s["rows"].items():
        if "missing" in e or "not_run" in e:
            ours = (f"missing: {e['missing']}" if "missing" in e else f"not run: {e['not_run']}", NONE, NONE)
        else:
            ours = (_fmt(percent(e, "precision"), "{:.2f}"), _fmt(percent(e, "recall"), "{:.2f}"),
                    _fmt(e["pos_error_m"], "{:.3f}"))
        lines.append((name,) + ours + (_triple(e["thesis_apc"]), _triple(e["thesis_bio"]),
                                       str(e.get("frames", NONE))))
        c = e.get("change")
        if c:
            changes.append((name, _fmt(c["precision_pts"], "{:+.2f}"), _fmt(c["recall_pts"], "{:+.2f}"),
                            _fmt(c["pos_error_m"], "{:+.3f}"), _triple(c["thesis_apc"], True),
                            _triple(c["thesis_bio"], True)))
    setup = (f"{s['world']}, {s['localization'].upper()}; seeds {s['seeds']}, {s['minutes_per_seed']:g} min each, "
             f"the same episodes for every row; match radius {s['match_radius_m']} m (ours). Thesis: CTD models on "
             "real-world data, P % / R % / error m (Tables 6.16, 6.17).")
    out = [Table("Classifier with and without pre-processing (Tables 6.16 / 6.17)",
                 ("row", "precision %", "recall %", "pos. error m", "thesis REA-APC", "thesis REA-BIO", "frames"),
                 tuple(lines), setup)]
    if changes:
        out.append(Table("Change made by the gate, against the same classifier ungated",
                         ("row", "precision pts", "recall pts", "pos. error m", "thesis REA-APC", "thesis REA-BIO"),
                         tuple(changes), "Thesis: gating lowered precision and raised recall in most cases (§6.10)."))
    return out


def _plots(s: dict) -> dict:
    names = [n for n, e in s["rows"].items() if "not_run" not in e]

    def plot(key, i):
        def draw(fig):
            rs = [s["rows"][n] for n in names]
            bars(fig, names, {"ours": [percent(e, key) for e in rs],
                              "thesis REA-APC": [e["thesis_apc"][i] if e["thesis_apc"] else None for e in rs],
                              "thesis REA-BIO": [e["thesis_bio"][i] if e["thesis_bio"] else None for e in rs]},
                 f"{key} %", f"{key} with / without pre-processing (§6.10)")
        return draw
    return {"precision": plot("precision", 0), "recall": plot("recall", 1)}


STUDY = Study("preprocessing", PreprocessingConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
