"""What a study writes: Markdown tables (ours beside the thesis' figure), PNG plots, JSON.

:func:`comparison` builds the table every study leads with: one row per measure, our
figure, the thesis' figure for the same measure where it reports one (with the section it
comes from), the difference, and the study's target where it sets one (its YAML's ``targets``). :func:`write_outputs`
puts ``results.json`` (summary, every cell's raw result, machine, versions, code version
and configuration), ``results.md`` and one PNG per plot into a directory.
"""
from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, is_dataclass
from pathlib import Path
from typing import Callable

from fleetsim.core.thesis import THESIS_ONLINE

NONE = "—"
THESIS_SPEED_NOTE = ("The thesis collected its data in Gazebo (§6.3) and times no simulator or grid builder; its one "
                     f"speed figure is the online classifier's {THESIS_ONLINE} on a notebook CPU (§6.1).")


@dataclass(frozen=True)
class Row:
    """One measure of a comparison table; ``fmt`` formats ``ours``, ``thesis`` and the
    difference (a ``str.format`` field such as ``"{:.3f}"``; the difference gets a sign)."""

    measure: str
    ours: float | str
    thesis: float | None = None
    source: str = ""          # where the thesis states its figure, e.g. "§6.7.2, Table 6.8"
    target: str = ""          # the study's target, as text, e.g. ">= 300"
    fmt: str = "{:,.0f}"
    unit: str = ""


@dataclass(frozen=True)
class Table:
    title: str
    columns: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    note: str = ""

    def __post_init__(self):
        for r in self.rows:
            if len(r) != len(self.columns):
                raise ValueError(f"table {self.title!r}: row {r!r} has {len(r)} cells for {len(self.columns)} columns")

    def markdown(self) -> str:
        align = ["---"] + ["---:"] * (len(self.columns) - 1)
        lines = [f"### {self.title}", "", "| " + " | ".join(self.columns) + " |", "|" + "|".join(align) + "|"]
        lines += ["| " + " | ".join(r) + " |" for r in self.rows]
        if self.note:
            lines += ["", self.note]
        return "\n".join(lines)


def _fmt(value, fmt: str, unit: str = "") -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return NONE
    text = value if isinstance(value, str) else fmt.format(value)
    return f"{text} {unit}".rstrip() if unit else text


def comparison(title: str, rows: list[Row], note: str = "") -> Table:
    """Measure | ours | thesis | difference (ours - thesis) [| target]."""
    with_target = any(r.target for r in rows)
    columns = ("measure", "ours", "thesis", "difference") + (("target",) if with_target else ())
    out = []
    for r in rows:
        numeric = r.thesis is not None and isinstance(r.ours, (int, float))
        signed = "{:+" + r.fmt[2:] if r.fmt.startswith("{:") else r.fmt
        diff = _fmt(r.ours - r.thesis, signed, r.unit) if numeric else NONE
        thesis = _fmt(r.thesis, r.fmt, r.unit) + (f" ({r.source})" if r.thesis is not None and r.source else "")
        cells = (r.measure, _fmt(r.ours, r.fmt, r.unit), thesis, diff) + ((r.target or NONE,) if with_target else ())
        out.append(cells)
    return Table(title, columns, tuple(out), note)


def markdown(tables: list[Table]) -> str:
    return "\n\n".join(t.markdown() for t in tables)


def write_outputs(out_dir: str | Path, study: str, summary: dict, cells: dict, tables: list[Table],
                  plots: dict[str, Callable], meta: dict) -> list[Path]:
    """Write results.json, results.md and ``<name>.png`` per plot (``plots[name](fig)``
    draws into a matplotlib figure); returns the paths written."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = [out / "results.json", out / "results.md"]
    paths[0].write_text(_raw_json({"study": study, **meta, "summary": summary}, cells))
    paths[1].write_text(study_markdown(study, summary, meta, markdown(tables), list(plots)))
    if plots:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        for name, draw in plots.items():
            fig = plt.figure(figsize=(6.4, 4.2), dpi=110)
            draw(fig)
            fig.tight_layout()
            fig.savefig(out / f"{name}.png")
            plt.close(fig)
            paths.append(out / f"{name}.png")
    return paths


def study_markdown(study: str, summary: dict, meta: dict, tables_md: str, plots: list[str]) -> str:
    """A study's ``results.md``: where it ran, then its tables, then its plots. ``meta`` holds
    ``config_file`` and ``code_version`` (absent for a study off the sweep runner)."""
    if meta.get("config_file"):
        header = (f"Configuration `{meta['config_file']}`{' (quick)' if summary.get('quick') else ''}; machine: "
                  f"{_machine_line(summary.get('machine'))}; code version `{meta.get('code_version', '')}`. "
                  "Raw numbers: `results.json`.")
    else:
        header = (f"Machine: {_machine_line(summary['machine'])}. " if summary.get("machine") else "") + \
            "Raw numbers: `results.json`."
    images = ("\n\n" + "\n".join(f"![{name}]({name}.png)" for name in plots)) if plots else ""
    return f"# {study}\n\n{header}\n\n{tables_md}{images}\n"


def _raw_json(head: dict, cells: dict) -> str:
    """``head`` indented, then ``cells`` (sweep name -> list of cells) one cell per line:
    readable, diffable, and a third of the size of indenting the cells' long series."""
    text = json.dumps(head, indent=1, default=_json_default)
    sweeps = [f"  {json.dumps(name)}: [\n" + ",\n".join("   " + json.dumps(c, separators=(",", ":"),
                                                                         default=_json_default) for c in rows)
              + "\n  ]" for name, rows in cells.items()]
    return text[:-2] + ',\n "cells": {\n' + ",\n".join(sweeps) + "\n }\n}\n"


def _machine_line(m: dict | None) -> str:
    if not m:
        return NONE
    return f"{m.get('cpu', '?')}, {m.get('cores', '?')} cores, Python {m.get('python', '?')}, {m.get('date', '')}"


def _json_default(v):
    if is_dataclass(v):
        return asdict(v)
    if hasattr(v, "tolist"):
        return v.tolist()
    raise TypeError(f"not JSON serializable: {type(v).__name__}")
