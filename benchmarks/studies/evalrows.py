"""What the detector studies share: a *row* (one detector, its weights, a world, a
localization mode) evaluated with :func:`fleetsim.data.evaluate.evaluate` on seeds, one sweep
cell per (row, seed), and the per-seed results pooled from their counts.

* :class:`EvalRow` — a row and the thesis' figures for it;
* :func:`sweep` — the cells of a study's rows (``cell`` is the cell function);
* :func:`pool_rows` — per row, the result of all its episodes: precision / recall from the
  summed TP / FP / FN (:func:`fleetsim.detector.evaluation.metrics.merge_summaries`), position error over all
  matched pairs, NEES over all pairs; AP is the mean over seeds (a curve is not a count);
* :func:`rows_table` and :func:`bars` — the Markdown table (ours, the thesis, the
  difference) and the ours-vs-thesis bar chart.

A row whose weights are not shipped is evaluated nowhere and reported ``missing`` (the
file it wanted); a thesis row that cannot be run here says why (``not_run``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from fleetsim.benchmarks.runner.report import NONE, Table
from fleetsim.benchmarks.runner.sweep import Sweep

CELL_FN = "fleetsim.benchmarks.studies.evalrows:cell"
STUDY_WORLDS = Path(__file__).with_name("worlds")     # world files the studies use beside the shipped worlds
CLS_LIKE = ("cls", "cls-ray", "cls-points", "geom")
CLS_KEYS = ("precision", "recall", "pos_error_m", "ap_0.3", "ap_0.5", "match_radius_m")
DEFAULT_PRESET = "thesis"          # the episodes' simulator preset where a cell names none (10 Hz, as trained)


@dataclass(frozen=True)
class EvalRow:
    name: str
    model: str
    world: str
    localization: str                        # poses of the evaluation episodes: grt (truth) or ekf
    trained: str | None = None               # localization the shipped weights were trained with (None: the same)
    preprocess: str | None = None            # dyn-lstm / dyn-map gating a classifier (§6.10), shipped weights
    weights_file: str | None = None          # a file under detector/weights/ instead of MODEL-TRAINED.pt
    variant: str = ""                        # fleetsim.data.record.VARIANTS name; "" = the plain world
    thesis: tuple = (None, None, None)       # the thesis' precision %, recall %, position error m
    source: str = ""                         # where the thesis states them
    not_run: str = ""                        # why this thesis row is not evaluated here
    label: str = ""                          # table label (default: name)
    free_space: bool = False                 # CLS: the free-space check on the hypotheses (fleetsim.detector.free_space)
    track: bool = False                      # CLS / geom: one class per robot over frames (fleetsim.detector.tracking)
    beyond_grid: bool = False                # cls-points: score every robot within the scanners' range, not the grid's

    def files(self) -> list[str]:
        """Weights files (under ``detector/weights/``) the row needs."""
        out = []
        if self.model not in ("dif", "geom"):
            out.append(self.weights_file or f"{self.model}-{self.trained or self.localization}.pt")
        if self.preprocess and self.preprocess != "dif":
            out.append(f"{self.preprocess}-{self.localization}.pt")
        return out


def sweep(study: str, rows, seeds, minutes: float, preset: str = DEFAULT_PRESET) -> Sweep:
    """One cell per (row, seed), its episodes under simulator preset ``preset``; rows that
    are not run have none."""
    cells = tuple({"row": r.name, "model": r.model, "world": r.world, "localization": r.localization,
                   "files": r.files(), "preprocess": r.preprocess, "variant": r.variant, "seed": int(s),
                   "minutes": float(minutes),      # the keys below are absent where off: cached cells keep their keys
                   **{flag: True for flag in ("free_space", "track", "beyond_grid") if getattr(r, flag)},
                   **({"preset": preset} if preset != DEFAULT_PRESET else {})}
                  for r in rows if not r.not_run for s in seeds)
    return Sweep(study, CELL_FN, cells)


def world_source(name: str) -> str:
    """A shipped world's name as it is, or the file ``NAME.yaml`` of :data:`STUDY_WORLDS`;
    ``FileNotFoundError`` naming that file when it is neither (an install without the
    study worlds must not run a study on another world of the same name)."""
    from fleetsim import worlds
    path = STUDY_WORLDS / f"{name}.yaml"
    if path.is_file():
        return str(path)
    if name not in worlds.available():
        raise FileNotFoundError(f"study world {name!r}: {path} is missing (the package data of "
                                f"fleetsim.benchmarks.studies) and no shipped world has that name")
    return name


def cell(p: dict) -> dict:
    """One row on one seed: :func:`~fleetsim.data.evaluate.evaluate`'s result (with ``nees``
    instead of the matched pairs for classifiers), or ``{"missing": ...}``."""
    from fleetsim.detector.grids.extract import nees_report
    from fleetsim.detector.weights import SHIPPED_DIR
    from fleetsim.data.evaluate import EvalSpec, evaluate
    from fleetsim.data.record import VARIANTS
    from fleetsim.sim.episode import Episode
    absent = [f for f in p["files"] if not (SHIPPED_DIR / f).is_file()]
    if absent:
        return {"missing": f"no shipped weights {', '.join(absent)} in detector/weights/"}
    v = VARIANTS[p["variant"]] if p["variant"] else {}
    weights = str(SHIPPED_DIR / p["files"][0]) if p["model"] not in ("dif", "geom") else "shipped"
    episode = Episode(world_source(p["world"]), preset=p.get("preset", DEFAULT_PRESET),
                      obstacles=tuple(v.get("obstacles", ())), unmapped_objects=v.get("unmapped_objects", 0),
                      parked_robots=v.get("parked_robots", 0))
    spec = EvalSpec(p["model"], weights, episode, p["localization"], (p["seed"],), p["minutes"],
                    preprocess=p["preprocess"],
                    free_space=p.get("free_space", False), track=p.get("track", False),
                    beyond_grid=p.get("beyond_grid", False))
    cls_like = p["model"] in CLS_LIKE
    r = evaluate(spec, progress=False, collect_pairs=cls_like)
    if p["model"] not in ("dif", "geom"):
        r["weights"] = p["files"][0]
    if cls_like:
        r["nees"] = nees_report(r.pop("pairs"))
    return r


def pooled(results: list[dict]) -> dict:
    """One row's per-seed results -> the result of all its episodes (keys as evaluate's)."""
    from fleetsim.detector.grids.extract import pool_nees_reports
    from fleetsim.detector.evaluation.metrics import merge_summaries
    missing = [r["missing"] for r in results if "missing" in r]
    if missing:
        return {"missing": missing[0]}
    first = results[0]
    cls_like = "per_class" in first["details"]
    summaries = [{**r["details"], **{k: r[k] for k in CLS_KEYS}, "frames": r["frames"]} if cls_like else r["details"]
                 for r in results]
    m = merge_summaries(summaries)
    frames = sum(r["frames"] for r in results)
    out = {k: first.get(k) for k in ("model", "weights", "preprocess", "world", "localization", "minutes")}
    if "track" in first:
        out["track"] = first["track"]
    out.update(seeds=[s for r in results for s in r["seeds"]], frames=frames,
               seconds=sum(r["seconds"] for r in results),
               detector_ms_per_frame=sum(r["detector_ms_per_frame"] * r["frames"] for r in results) / max(frames, 1))
    if cls_like:
        out.update({k: m[k] for k in CLS_KEYS})
        out["details"] = {k: v for k, v in m.items() if k not in out}
        out["nees"] = pool_nees_reports(r["nees"] for r in results)
    else:
        out.update(precision=m["precision"], recall=m["recall"], pos_error_m=None, match_radius_m=None, details=m)
    if "trained" in first:
        out["trained"] = first["trained"]
    return out


def pool_rows(rows, sweep_: Sweep, results: list[dict]) -> dict[str, dict]:
    """Row name -> pooled result plus the thesis' figures (``thesis_precision_pct``,
    ``thesis_recall_pct``, ``thesis_pos_error_m``, ``source``), ``missing`` or ``not_run``."""
    out = {}
    for r in rows:
        mine = [res for c, res in zip(sweep_.cells, results) if c["row"] == r.name]
        entry = {"not_run": r.not_run} if r.not_run else pooled(mine)
        tp, tr, te = r.thesis
        entry.update(thesis_precision_pct=tp, thesis_recall_pct=tr, thesis_pos_error_m=te, source=r.source)
        out[r.name] = entry
    return out


def _absent(r) -> dict:
    """A row the result file predates (added to the study since it ran): not run, the thesis' figures kept."""
    tp, tr, te = r.thesis
    return {"not_run": "not in this result file; run the study again", "thesis_precision_pct": tp,
            "thesis_recall_pct": tr, "thesis_pos_error_m": te}


def _cell(v, fmt: str) -> str:
    return NONE if v is None or (isinstance(v, float) and math.isnan(v)) else fmt.format(v)


def figures(entry: dict, with_error: bool = True) -> tuple[str, ...]:
    """precision %, thesis, difference, recall %, thesis, difference[, pos. error, thesis, difference]."""
    measures = [("precision", "thesis_precision_pct", 100, "{:.2f}"), ("recall", "thesis_recall_pct", 100, "{:.2f}")]
    if with_error:
        measures.append(("pos_error_m", "thesis_pos_error_m", 1, "{:.3f}"))
    cells = []
    for key, tkey, scale, fmt in measures:
        ours = entry.get(key)
        ours = None if ours is None else scale * ours
        thesis = entry.get(tkey)
        diff = None if ours is None or thesis is None else ours - thesis
        cells += [_cell(ours, fmt), _cell(thesis, fmt), _cell(diff, "{:+" + fmt[2:])]
    return tuple(cells)


def rows_table(title: str, rows, entries: dict, note: str = "", with_error: bool = True,
               extra: tuple = ()) -> Table:
    """One line per row: our figures, the thesis' and the difference (ours - thesis), then
    ``extra`` columns (``(header, entry -> text)``) and the frame count; a missing or not-run
    row says so in place of our figures and keeps the thesis'."""
    columns = ("row", "precision %", "thesis", "difference", "recall %", "thesis", "difference")
    if with_error:
        columns += ("pos. error m", "thesis", "difference")
    columns += tuple(h for h, _ in extra) + ("frames",)
    lines = []
    for r in rows:
        e = entries.get(r.name) or _absent(r)
        label = r.label or r.name
        if "missing" in e or "not_run" in e:
            why = f"missing: {e['missing']}" if "missing" in e else f"not run: {e['not_run']}"
            f = figures(e, with_error)
            lines.append((f"{label} ({why})",) + tuple(NONE if i % 3 != 1 else c for i, c in enumerate(f))
                         + (NONE,) * (len(extra) + 1))
            continue
        lines.append((label,) + figures(e, with_error) + tuple(fn(e) for _, fn in extra) + (str(e["frames"]),))
    return Table(title, columns, tuple(lines), note)


def bars(fig, labels, series: dict, ylabel: str, title: str) -> None:
    """Grouped bars, one group per label, one bar per series (e.g. ``{"ours": [...],
    "thesis": [...]}``); None draws no bar, and a None of the first series is marked n/a."""
    import numpy as np
    ax = fig.add_subplot()
    x = np.arange(len(labels))
    w = 0.8 / len(series)
    for k, (name, values) in enumerate(series.items()):
        off = (k - (len(series) - 1) / 2) * w
        ax.bar(x + off, [np.nan if v is None else v for v in values], w, label=name,
               color="tab:gray" if name.startswith("thesis") and len(series) == 2 else f"C{k}")
        if k == 0:
            for i, v in enumerate(values):
                if v is None:
                    ax.text(x[i] + off, 1, "n/a", ha="center", va="bottom", fontsize=6, rotation=90)
    ax.set_xticks(x, labels, rotation=45, ha="right", fontsize=7)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)


def pr_plots(entries: dict, title: str, labels: dict | None = None) -> dict:
    """``{"precision": draw, "recall": draw}``: ours beside the thesis' figure per row of
    ``entries`` (:func:`pool_rows`), labelled ``labels[name]`` (default the name)."""
    names = list(entries)

    def plot(key):
        def draw(fig):
            bars(fig, [(labels or {}).get(n, n) for n in names],
                 {"ours": [percent(entries[n], key) for n in names],
                  "thesis": [entries[n][f"thesis_{key}_pct"] for n in names]}, f"{key} %", f"{title}: {key}")
        return draw
    return {"precision": plot("precision"), "recall": plot("recall")}


def percent(entry: dict, key: str):
    """``entry[key]`` in percent, None when missing or undefined."""
    v = entry.get(key)
    return None if v is None else 100 * v
