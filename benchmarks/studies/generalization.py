"""generalization: the dynamic detectors in known, partially known and unknown settings
(thesis Tables 6.3 and 6.4, GRT localization).

Variants (``fleetsim.data.record.VARIANTS``): MR (the machine room), MR+STC-OBJ (unmapped static
objects), WH (the unseen warehouse), MR+DYN-OBJ (unknown dynamic objects: people, carts),
MR+STC-ROB (parked robots). Each model (shipped ``fast`` weights of ``localization``, their
operating point; DIF for comparison) runs the same fresh episodes (seeds never used in
training), one cell per (model, variant, seed), pooled from counts
(:mod:`fleetsim.benchmarks.studies.evalrows`).

Summary keys: ``rows`` -> ``MODEL/VARIANT`` -> ``precision``, ``recall`` (per pixel),
``frames``, the thesis' ``thesis_precision_pct`` / ``thesis_recall_pct`` (None for DIF,
which Tables 6.3/6.4 do not list) — or ``missing``; ``localization``, ``seeds``,
``minutes_per_seed``. Configuration: ``benchmarks/studies/generalization.yaml``.
"""
from __future__ import annotations

from dataclasses import dataclass

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.benchmarks.studies.evalrows import EvalRow, pool_rows, pr_plots, rows_table, sweep
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.suite import Study

THESIS = {   # (model, variant): (precision %, recall %), Tables 6.3 / 6.4
    ("dyn-lstm", "MR"): (95.09, 89.33), ("dyn-lstm", "MR+STC-OBJ"): (88.94, 89.49),
    ("dyn-lstm", "WH"): (88.84, 91.28), ("dyn-lstm", "MR+DYN-OBJ"): (95.56, 86.63),
    ("dyn-lstm", "MR+STC-ROB"): (95.21, 89.12),
    ("dyn-map", "MR"): (98.73, 94.50), ("dyn-map", "MR+STC-OBJ"): (37.76, 97.95),
    ("dyn-map", "WH"): (90.03, 97.72), ("dyn-map", "MR+DYN-OBJ"): (97.75, 96.80),
    ("dyn-map", "MR+STC-ROB"): (50.20, 98.43),
}
MODELS = ("dyn-lstm", "dyn-map", "dif")
VARIANT_NAMES = ("MR", "MR+STC-OBJ", "WH", "MR+DYN-OBJ", "MR+STC-ROB")


@dataclass(frozen=True)
class GeneralizationConfig:
    localization: str
    seeds: tuple[int, ...]
    minutes: float
    models: tuple[str, ...]        # MODELS names
    variants: tuple[str, ...]      # VARIANT_NAMES

    def __post_init__(self):
        bad = [m for m in self.models if m not in MODELS] + [v for v in self.variants if v not in VARIANT_NAMES]
        if bad:
            raise UnknownName(f"generalization: unknown model(s) / variant(s) {bad}; models: {', '.join(MODELS)}; "
                             f"variants: {', '.join(VARIANT_NAMES)}")
        if self.localization not in ("grt", "ekf") or not self.seeds or not self.minutes > 0:
            raise UsageError("generalization: localization grt|ekf, seeds and minutes > 0 needed")


def rows(cfg: GeneralizationConfig) -> list[EvalRow]:
    from fleetsim.data.record import VARIANTS
    return [EvalRow(f"{m}/{v}", m, VARIANTS[v]["world"], cfg.localization, variant=v,
                    thesis=THESIS.get((m, v), (None, None)) + (None,),
                    source="Table 6.4" if v in ("MR+DYN-OBJ", "MR+STC-ROB") else "Table 6.3")
            for m in cfg.models for v in cfg.variants]


def _sweeps(cfg):
    return [sweep("generalization", rows(cfg), cfg.seeds, cfg.minutes)]


def _summarize(cfg, results, quick):
    return {"study": "generalization", "quick": quick, "machine": machine_info(), "localization": cfg.localization,
            "seeds": list(cfg.seeds), "minutes_per_seed": cfg.minutes,
            "rows": pool_rows(rows(cfg), _sweeps(cfg)[0], results[0])}


def _rows_of(s):
    return [EvalRow(n, n.split("/")[0], "", "") for n in s["rows"]]


def _tables(s):
    return [rows_table(f"Dynamic detection across settings ({s['localization'].upper()}; Tables 6.3 / 6.4)",
                       _rows_of(s), s["rows"], f"Seeds {s['seeds']}, {s['minutes_per_seed']:g} min each; per pixel.",
                       with_error=False)]


def _plots(s):
    return pr_plots(s["rows"], f"generalization ({s['localization'].upper()}), ours vs thesis")


STUDY = Study("generalization", GeneralizationConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
