"""sim2real: models trained on "real" data from scratch (NEW) or fine-tuned on it (CTD)
against the simulation model (thesis §6.8, Tables 6.10-6.14).

The thesis recorded real scans (rooms APC and BIO/LAB); we have none, so the
*realism profile* stands in for the real domain: the ``thesis-realistic`` simulation preset
(dropouts, mixed pixels at edges, motion distortion, scan-plane tilt at 10 Hz). Per model:

* ``shipped`` — the shipped simulation weights unchanged (the thesis' EKF / STC model);
* ``NEW`` — trained from scratch on generated rooms under the realism profile;
* ``CTD`` — the shipped weights fine-tuned on those rooms (``fleetsim train --init-from``),
  at ``ctd_lr`` (the thesis' Adam rate 1e-4 rather than the fast preset's 1e-3: at 1e-3 a
  quick-mode CTD DYN-MAP found no dynamic pixel at threshold 0.5 after 20 samples);

NEW and CTD on the configuration's short schedule (:mod:`fleetsim.benchmarks.studies.trained`; every table
says which). All three are evaluated in EKF mode on the same fresh seeds of every entry of
``evals`` (``world:preset``): ``thesis`` episodes are the simulation domain (beside the
thesis' SIM row), ``thesis-realistic`` ones the stand-in for its real rooms (beside the mean
of its two REA rows — real data there, simulated realism here). A model without shipped
EKF weights (``MODEL-ekf.pt``) reports ``missing`` for shipped and CTD.

Summary keys: ``rows`` -> a list of (``model``, ``variant``, ``world``, ``preset``,
``precision``, ``recall``, ``pos_error_m``, ``ap_0.5``, ``frames``, ``eval_seconds``,
``training``, ``thesis_row``, ``thesis_precision_pct``, ``thesis_recall_pct``,
``thesis_pos_error_m``) or (``model``, ``variant``, ``missing``); ``schedule``; ``setup``.
"""
from __future__ import annotations

from dataclasses import dataclass

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.core.thesis import thesis_figures
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.report import NONE, Table
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.runner.sweep import Sweep
from fleetsim.benchmarks.studies.trained import beside, schedule, schedule_label, training_cell

VARIANTS = {"shipped": None, "NEW": None, "CTD": "shipped"}      # name: init_from (shipped: no training)
# model: (table, SIM row name, {variant: {row: (precision %, recall %, position error m)}}); thesis' shipped = EKF/STC,
# its SIM rows those of fleetsim.core.thesis
THESIS = {
    "dyn-stack": ("Table 6.10", "270 SIM-MR STC", {
        "shipped": {"SIM": thesis_figures("dyn-stack", "unknown room", "static"), "REA-APC": (61.64, 82.45, None), "REA-BIO": (37.93, 82.76, None)},
        "NEW": {"SIM": (18.48, 32.93, None), "REA-APC": (51.80, 81.02, None), "REA-BIO": (96.15, 94.34, None)},
        "CTD": {"SIM": (25.45, 53.23, None), "REA-APC": (36.95, 86.71, None), "REA-BIO": (95.94, 96.61, None)}}),
    "dyn-lstm": ("Table 6.11", "360 SIM-WH EKF", {
        "shipped": {"SIM": thesis_figures("dyn-lstm", "WH", "ekf"), "REA-APC": (63.04, 71.74, None), "REA-BIO": (60.00, 69.82, None)},
        "NEW": {"SIM": (16.15, 37.49, None), "REA-APC": (26.87, 41.00, None), "REA-BIO": (20.14, 38.50, None)},
        "CTD": {"SIM": (43.59, 64.80, None), "REA-APC": (58.84, 78.68, None), "REA-BIO": (34.42, 75.36, None)}}),
    "dyn-map": ("Table 6.12", "360 SIM-WH EKF", {
        "shipped": {"SIM": thesis_figures("dyn-map", "WH", "ekf"), "REA-APC": (28.44, 90.95, None), "REA-BIO": (22.79, 96.59, None)},
        "NEW": {"SIM": (91.35, 41.38, None), "REA-APC": (80.37, 40.82, None), "REA-BIO": (42.29, 40.48, None)},
        "CTD": {"SIM": (91.85, 55.26, None), "REA-APC": (82.96, 58.18, None), "REA-BIO": (45.56, 56.02, None)}}),
    "cls": ("Table 6.13", "360 SIM-WH EKF", {
        "shipped": {"SIM": thesis_figures("cls", "WH", "ekf"), "REA-APC": (45.66, 44.50, 0.202), "REA-BIO": (63.10, 59.47, 0.280)},
        "NEW": {"SIM": (19.05, 28.28, 0.225), "REA-APC": (61.43, 38.54, 0.171), "REA-BIO": (53.01, 40.00, 0.229)},
        "CTD": {"SIM": (38.33, 42.70, 0.107), "REA-APC": (89.58, 64.40, 0.142), "REA-BIO": (72.03, 54.39, 0.197)}}),
    "cls-ray": ("Table 6.14", "360 SIM-WH EKF", {
        "shipped": {"SIM": thesis_figures("cls-ray", "WH", "ekf"), "REA-APC": (39.44, 43.57, 0.196), "REA-BIO": (49.00, 52.47, 0.254)},
        "NEW": {"SIM": (34.57, 23.54, 0.127), "REA-APC": (83.21, 54.88, 0.119), "REA-BIO": (65.50, 51.32, 0.177)},
        "CTD": {"SIM": (37.83, 27.82, 0.096), "REA-APC": (94.06, 59.96, 0.105), "REA-BIO": (82.04, 59.64, 0.175)}}),
}
EVAL_PRESETS = ("thesis", "thesis-realistic")


@dataclass(frozen=True)
class Sim2RealConfig:
    models: tuple[str, ...]            # THESIS names
    variants: tuple[str, ...]          # VARIANTS names
    epochs: int                        # the short schedule of NEW and CTD (fleetsim.benchmarks.studies.trained)
    phase1_epochs: int
    streams: int
    samples_per_stream: int
    window: int
    train_seed: int
    ctd_lr: float                      # CTD's fine-tuning learning rate (NEW keeps the fast preset's)
    evals: tuple[str, ...]             # "world:preset", preset in EVAL_PRESETS
    eval_seeds: tuple[int, ...]
    eval_minutes: float

    def __post_init__(self):
        bad = [m for m in self.models if m not in THESIS] + [v for v in self.variants if v not in VARIANTS]
        bad += [e for e in self.evals if e.partition(":")[2] not in EVAL_PRESETS]
        if bad or not (self.models and self.variants and self.evals):
            raise UnknownName(f"sim2real: unknown model/variant/eval {bad}; models: {', '.join(THESIS)}; variants: "
                             f"{', '.join(VARIANTS)}; evals: world:{'|'.join(EVAL_PRESETS)}")
        if not self.eval_seeds or not self.eval_minutes > 0:
            raise UsageError("sim2real: need eval_seeds and eval_minutes > 0")


def _sweeps(cfg: Sim2RealConfig) -> list[Sweep]:
    evals = [dict(zip(("world", "preset"), e.split(":", 1))) for e in cfg.evals]
    cells = [{"model": m, "variant": v, "localization": "ekf",
              "training": None if v == "shipped" else {"sim_preset": "thesis-realistic", "init_from": VARIANTS[v],
                                                       "arch": {}, "config": {"lr": cfg.ctd_lr} if v == "CTD" else {},
                                                       "schedule": schedule(cfg)},
              "evals": evals, "eval_seeds": list(cfg.eval_seeds), "eval_minutes": cfg.eval_minutes}
             for m in cfg.models for v in cfg.variants]
    return [Sweep("sim2real", "fleetsim.benchmarks.studies.trained:cell", tuple(cells))]


def _thesis_row(model: str, variant: str, preset: str) -> tuple[str, tuple]:
    """The thesis' row name and (precision %, recall %, error m) for one of our evaluations:
    its SIM row, or the mean of its two REA rows for the realism profile."""
    _, sim_row, rows = THESIS[model]
    t = rows[variant]
    if preset == "thesis":
        return sim_row, t["SIM"]
    rea = [t["REA-APC"], t["REA-BIO"]]
    mean = tuple(None if a is None else (a + b) / 2 for a, b in zip(*rea))
    return "mean of REA-APC, REA-BIO (real data)", mean


def _summarize(cfg: Sim2RealConfig, results: list[list[dict]], quick: bool) -> dict:
    rows = []
    for c, r in zip(_sweeps(cfg)[0].cells, results[0]):
        head = {"model": c["model"], "variant": c["variant"]}
        if "missing" in r:
            rows.append({**head, "missing": r["missing"]})
            continue
        t = r["training"] and {k: r["training"][k] for k in ("train_seconds", "samples", "final_loss")}
        for ev in r["evals"]:
            name, (tp, tr, te) = _thesis_row(c["model"], c["variant"], ev["preset"])
            rows.append({**head, "world": ev["world"], "preset": ev["preset"],
                         **{k: ev[k] for k in ("precision", "recall", "pos_error_m", "ap_0.5", "frames")},
                         "eval_seconds": ev["seconds"], "training": t, "thesis_row": name,
                         "thesis_precision_pct": tp, "thesis_recall_pct": tr, "thesis_pos_error_m": te})
    return {"study": "sim2real", "quick": quick, "machine": machine_info(), "rows": rows, "schedule": schedule(cfg),
            "setup": {"localization": "ekf", "ctd_lr": cfg.ctd_lr, "train_preset": "thesis-realistic",
                      "evals": list(cfg.evals), "eval_seeds": list(cfg.eval_seeds), "eval_minutes": cfg.eval_minutes,
                      "match_radius_m": 0.5}}


def _tables(r: dict) -> list[Table]:
    s, out = r["setup"], []
    for model in dict.fromkeys(v["model"] for v in r["rows"]):
        cls = model.startswith("cls")
        cols = ("variant", "evaluated on (world, preset)", "thesis row", "precision %", "thesis", "diff", "recall %",
                "thesis", "diff") + (("pos. error m", "thesis", "diff") if cls else ()) + ("training", "frames")
        rows = []
        for v in (v for v in r["rows"] if v["model"] == model):
            if "missing" in v:
                rows.append((v["variant"], "no shipped weights") + (NONE,) * (len(cols) - 2))
                continue
            cells = beside(v["precision"], v["thesis_precision_pct"]) + beside(v["recall"], v["thesis_recall_pct"])
            if cls:
                cells += beside(v["pos_error_m"], v["thesis_pos_error_m"], 1.0, "{:.3f}")
            rows.append((v["variant"], f"{v['world']}, {v['preset']}", v["thesis_row"]) + cells
                        + (training_cell(v), str(v["frames"])))
        table, sim_row, _ = THESIS[model]
        out.append(Table(f"{model.upper()} shipped / NEW / CTD (thesis {table}), short schedule", cols, tuple(rows),
                         note=f"NEW and CTD: {schedule_label(r['schedule'])} CTD fine-tunes at lr "
                              f"{s['ctd_lr']:g}. Trained under the realism profile (thesis-realistic), which stands "
                              "in for the thesis' real rooms: our 'REA' is simulated, the thesis' is real. EKF poses; "
                              f"seeds {s['eval_seeds']} x {s['eval_minutes']:g} min per evaluation; "
                              f"{'class-mean, match radius 0.5 m' if cls else 'per-pixel'} precision/recall at "
                              "threshold 0.5 for NEW, the shipped operating point for shipped and CTD. Thesis: its "
                              f"{sim_row} row for our thesis-preset episodes, the mean of its REA-APC and REA-BIO "
                              "rows (computed by us) for our realism-profile episodes."))
    return out


def _plots(r: dict) -> dict:
    def bars(model):
        def draw(fig):
            import numpy as np
            mine = [v for v in r["rows"] if v["model"] == model and "missing" not in v]
            x = np.arange(len(mine))
            ax = fig.add_subplot()
            ax.bar(x - 0.3, [100 * (v["precision"] or 0) for v in mine], 0.2, label="ours precision")
            ax.bar(x - 0.1, [v["thesis_precision_pct"] for v in mine], 0.2, label="thesis precision", alpha=0.5)
            ax.bar(x + 0.1, [100 * (v["recall"] or 0) for v in mine], 0.2, label="ours recall")
            ax.bar(x + 0.3, [v["thesis_recall_pct"] for v in mine], 0.2, label="thesis recall", alpha=0.5)
            ax.set_xticks(x, [f"{v['variant']}\n{v['world']}\n{v['preset']}" for v in mine], fontsize=6)
            ax.set_ylim(0, 125)                     # room for the legend above the bars
            ax.set_yticks(range(0, 101, 20))
            ax.set_ylabel("%")
            ax.set_title(f"{model.upper()}: shipped / NEW / CTD, ours (short schedule) vs thesis", fontsize=9)
            ax.legend(fontsize=6, ncol=2, loc="upper center")
        return draw
    return {f"sim2real_{m}": bars(m) for m in dict.fromkeys(v["model"] for v in r["rows"] if "missing" not in v)}


STUDY = Study("sim2real", Sim2RealConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
