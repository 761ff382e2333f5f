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
from fleetsim.core.recording import LOCALIZATION_MODES, VARIANT_NAMES
from fleetsim.core.thesis import THESIS_FIGURES
from fleetsim.benchmarks.studies.evalrows import EvalRow, pool_rows, pr_plots, rows_table, sweep
from fleetsim.benchmarks.runner.machine import machine_info
from fleetsim.benchmarks.runner.suite import Study

MODELS = ("dyn-lstm", "dyn-map", "dif")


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
        if self.localization not in LOCALIZATION_MODES or not self.seeds or not self.minutes > 0:
            raise UsageError("generalization: localization grt|ekf, seeds and minutes > 0 needed")


def _thesis(model: str, variant: str) -> tuple:
    """The thesis' GRT figures of ``model`` on ``variant`` (Tables 6.3 / 6.4; no position error), or Nones."""
    figure = THESIS_FIGURES.get((model, variant, "grt"))
    return (figure.precision_pct, figure.recall_pct, None) if figure else (None, None, None)


def rows(cfg: GeneralizationConfig) -> list[EvalRow]:
    from fleetsim.data.record import VARIANTS
    return [EvalRow(f"{m}/{v}", m, VARIANTS[v]["world"], cfg.localization, variant=v,
                    thesis=_thesis(m, v),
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
