"""architecture: the input and architecture ablations of thesis Tables 6.1 (DYN-LSTM) and
6.2 (CLS), on a short schedule.

Every row of those tables is one variant of *our* ``fast`` preset (the shipped CPU models,
:mod:`fleetsim.detector.nets.presets`) — the thesis ablated its own Keras networks, ours differ in
widths, a stride-2 stem and recurrence at the bottleneck, so the rows map as in
:data:`VARIANTS`: ``GRT`` is the preset itself; DYN-LSTM "No Accumulated Input" reads the
binary map; "1/3 ConvLSTM Layers" change the ConvLSTM stack; "Only Conv Layers" drops it for
CLS' two middle convolutions; "Conv & ConvLSTM Layers" adds those convolutions before it. CLS
"No Weights" trains with plain (unweighted) cross-entropy; "Accumulated Input" reads the
accumulated map; "Only Conv Layers" drops the ConvLSTMs; "Only ConvLSTM Layers" keeps only
the stem, the ConvLSTMs (at 112 x 112) and the output conv; "Last Layer 3x3" and "All Layers
5x5" change kernels. Options the nets lacked were added for this (``GridNetConfig.inputs``,
``conv_kernel``).

Each cell trains one variant from scratch with the configuration's short schedule in the
GRT pose mode of the tables (:mod:`fleetsim.benchmarks.studies.trained`; every table says which schedule) and
evaluates it on fresh seeds in ``world`` ("360 SIM-MR GRT"). Summary keys: ``rows`` -> one
per variant (``model``, ``variant``, ``change``, ``precision``, ``recall``, ``pos_error_m``,
``ap_0.5``, ``frames``, ``training`` with ``train_seconds`` and ``samples``, ``eval_seconds``,
the thesis' ``thesis_precision_pct``, ``thesis_recall_pct``, ``thesis_pos_error_m``), ``schedule``,
``setup``.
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

# "model/row": (what differs from our fast preset, arch fields, TrainConfig fields, thesis prec %, recall %, error m)
VARIANTS = {
    "dyn-lstm/GRT": ("our fast preset", {}, {}, *thesis_figures("dyn-lstm", "MR", "grt")),
    "dyn-lstm/No Accumulated Input": ("binary map input", {"inputs": ["binary"]}, {}, 3.03, 84.60, None),
    "dyn-lstm/1 ConvLSTM Layer": ("ConvLSTM 16", {"lstm": [16]}, {}, 68.84, 78.06, None),
    "dyn-lstm/3 ConvLSTM Layers": ("ConvLSTM 16, 16, 16", {"lstm": [16, 16, 16]}, {}, 68.52, 17.24, None),
    "dyn-lstm/Only Conv Layers": ("no ConvLSTM; 2 middle convs 16", {"lstm": [], "middle": [16, 16]}, {},
                                  0.00, 0.00, None),
    "dyn-lstm/Conv & ConvLSTM Layers": ("2 middle convs 16 before the ConvLSTMs", {"middle": [16, 16]}, {},
                                        86.18, 75.78, None),
    "cls/GRT": ("our fast preset", {}, {}, *thesis_figures("cls", "MR", "grt")),
    "cls/No Weights": ("unweighted cross-entropy", {}, {"class_weights": [1.0, 1.0, 1.0]}, 75.17, 26.96, 0.171),
    "cls/Accumulated Input": ("accumulated map input", {"inputs": ["accumulated"]}, {}, 0.00, 0.00, None),
    "cls/Only Conv Layers": ("no ConvLSTM", {"lstm": []}, {}, 0.00, 0.00, None),
    "cls/Only ConvLSTM Layers": ("stem + ConvLSTMs at 112x112 + output conv", {"encoder": [], "middle": []}, {},
                                 38.81, 1.01, 0.142),
    "cls/Last Layer 3x3": ("output conv 3x3", {"out_kernel": 3}, {}, 80.98, 84.41, 0.095),
    "cls/All Layers 5x5": ("every kernel 5x5", {"conv_kernel": 5, "middle_kernel": 5, "lstm_kernel": 5,
                                                 "out_kernel": 5}, {}, 89.77, 83.81, 0.070),
}
TABLES = {"dyn-lstm": "DYN-LSTM (thesis Table 6.1)", "cls": "CLS (thesis Table 6.2)"}


@dataclass(frozen=True)
class ArchitectureConfig:
    variants: tuple[str, ...]          # VARIANTS names
    epochs: int                        # the short schedule (fleetsim.benchmarks.studies.trained)
    phase1_epochs: int                 # CLS: robot-only epochs first
    streams: int
    samples_per_stream: int
    window: int
    train_seed: int
    world: str                         # evaluation world
    localization: str                  # grt: the tables' pose mode
    eval_seeds: tuple[int, ...]
    eval_minutes: float

    def __post_init__(self):
        bad = [v for v in self.variants if v not in VARIANTS]
        if bad or not self.variants:
            raise UnknownName(f"architecture: unknown variant(s) {bad}; variants: {', '.join(VARIANTS)}")
        if not self.eval_seeds or not self.eval_minutes > 0:
            raise UsageError("architecture: need eval_seeds and eval_minutes > 0")


def _sweeps(cfg: ArchitectureConfig) -> list[Sweep]:
    cells = []
    for name in cfg.variants:
        model, _ = name.split("/", 1)
        _, arch, train_cfg, *_ = VARIANTS[name]
        cells.append({"model": model, "variant": name, "localization": cfg.localization,
                      "training": {"sim_preset": "thesis", "init_from": None, "arch": arch, "config": train_cfg,
                                   "schedule": schedule(cfg)},
                      "evals": [{"world": cfg.world, "preset": "thesis"}], "eval_seeds": list(cfg.eval_seeds),
                      "eval_minutes": cfg.eval_minutes})
    return [Sweep("architecture", "fleetsim.benchmarks.studies.trained:cell", tuple(cells))]


def _summarize(cfg: ArchitectureConfig, results: list[list[dict]], quick: bool) -> dict:
    rows = {}
    for name, r in zip(cfg.variants, results[0]):
        model, variant = name.split("/", 1)
        change, _, _, tp, tr, te = VARIANTS[name]
        ev = r["evals"][0]
        rows[name] = {"model": model, "variant": variant, "change": change,
                      **{k: ev[k] for k in ("precision", "recall", "pos_error_m", "ap_0.5", "frames")},
                      "training": {k: r["training"][k] for k in ("train_seconds", "samples", "final_loss")},
                      "eval_seconds": ev["seconds"],
                      "thesis_precision_pct": tp, "thesis_recall_pct": tr, "thesis_pos_error_m": te}
    return {"study": "architecture", "quick": quick, "machine": machine_info(), "rows": rows,
            "schedule": schedule(cfg), "setup": {"world": cfg.world, "localization": cfg.localization,
                                                 "eval_seeds": list(cfg.eval_seeds),
                                                 "eval_minutes": cfg.eval_minutes, "match_radius_m": 0.5}}


def _tables(r: dict) -> list[Table]:
    s = r["setup"]
    out = []
    for model, title in TABLES.items():
        mine = [v for v in r["rows"].values() if v["model"] == model]
        if not mine:
            continue
        rows = []
        for v in mine:
            cells = beside(v["precision"], v["thesis_precision_pct"]) + beside(v["recall"], v["thesis_recall_pct"])
            if model == "cls":
                cells += beside(v["pos_error_m"], v["thesis_pos_error_m"], 1.0, "{:.3f}")
                cells += (NONE if v["ap_0.5"] is None else f"{100 * v['ap_0.5']:.2f}",)
            rows.append((v["variant"], v["change"]) + cells + (training_cell(v), str(v["frames"])))
        cols = ("thesis row", "ours: change to the fast preset", "precision %", "thesis", "diff",
                "recall %", "thesis", "diff")
        if model == "cls":
            cols += ("pos. error m", "thesis", "diff", "AP@0.5 %")
        out.append(Table(f"{title}: ablations of our fast preset, short schedule", cols + ("training", "frames"),
                         tuple(rows),
                         note=f"{schedule_label(r['schedule'])} Evaluated in {s['world']}, {s['localization'].upper()}"
                              f" poses, seeds {s['eval_seeds']} x {s['eval_minutes']:g} min (thesis: 360 SIM-MR GRT); "
                              f"{'per-pixel' if model == 'dyn-lstm' else 'class-mean, match radius 0.5 m'} "
                              "precision/recall at threshold 0.5; thesis figures from its tables, trained to "
                              "convergence."))
    return out


def _plots(r: dict) -> dict:
    def bars(model):
        def draw(fig):
            import numpy as np
            mine = [v for v in r["rows"].values() if v["model"] == model]
            x = np.arange(len(mine))
            ax = fig.add_subplot()
            for k, (key, tkey, label) in enumerate((("precision", "thesis_precision_pct", "precision"),
                                                    ("recall", "thesis_recall_pct", "recall"))):
                ax.bar(x + (2 * k - 1.5) * 0.2, [100 * (v[key] or 0) for v in mine], 0.2, label=f"ours {label}")
                ax.bar(x + (2 * k - 0.5) * 0.2, [v[tkey] for v in mine], 0.2, label=f"thesis {label}",
                       alpha=0.5)
            ax.set_xticks(x, [v["variant"] for v in mine], rotation=30, ha="right", fontsize=7)
            ax.set_ylabel("%")
            ax.set_ylim(0, 125)                     # room for the legend above the bars
            ax.set_yticks(range(0, 101, 20))
            ax.set_title(f"{TABLES[model]}: ours (short schedule) vs thesis", fontsize=9)
            ax.legend(fontsize=7, ncol=2, loc="upper center")
        return draw
    return {f"{m}_ablations": bars(m) for m in TABLES if any(v["model"] == m for v in r["rows"].values())}


STUDY = Study("architecture", ArchitectureConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
