"""``fleetsim bench report``: the published results, rendered from ``benchmarks/results/``.

Nothing here holds a figure. Every study's table is drawn by the study itself (its
``STUDY.tables`` or ``table``) from the summary in ``results/STUDY/results.json``, so a new
study in :data:`benchmarks.STUDIES`, or a new row of one, shows up without touching this
module. The command rewrites three kinds of file, all derived from the JSON:

* ``docs/results.md`` — the suite's timings, every study in the order of
  :data:`benchmarks.STUDIES` (what it measures: its docstring's first paragraph; where it
  ran; its tables; its plots), each followed by its other runs (:func:`other_runs`: a
  directory ``results/STUDY-NAME/`` whose ``results.json`` names the study, such as a run
  under another simulator preset, ``fleetsim bench STUDY --preset field --out
  benchmarks/results/STUDY-field``), then the saved ``fleetsim coop --json`` comparisons
  (``results/coop-*.json``);
* ``results/STUDY/results.md`` — one study's page, as ``fleetsim bench STUDY --out`` writes it;
* the headline table of ``README.md``, between :data:`BEGIN` and :data:`END`: the figures
  of :data:`HEADLINES`, each read from one summary.

Rendering is deterministic (sorted files, no clock), so on a clean checkout the command
leaves every file as committed; ``--check`` only reports the files that would change.
"""
from __future__ import annotations

import inspect
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from fleetsim.core.errors import UsageError
from fleetsim.core.thesis import THESIS_ONLINE, thesis_figures
from fleetsim.benchmarks.runner.report import study_markdown

ROOT = Path(__file__).resolve().parents[2]
RESULTS_DIR = ROOT / "benchmarks" / "results"
PAGE = Path("docs") / "results.md"
README = Path("README.md")
BEGIN = "<!-- headline: written by `fleetsim bench report` from benchmarks/results/; do not edit -->"
END = "<!-- end of headline -->"


@dataclass(frozen=True)
class Headline:
    """One row of README's table: ``figure(summary)`` formats what study ``source`` measured
    (``"suite"`` reads ``results/suite.json``, a ``.json`` name that saved ``fleetsim coop``
    run under ``results/``); ``thesis`` is the thesis' figure as text."""

    measure: str
    source: str
    figure: Callable[[dict], str]
    thesis: str = "—"
    anchor: str | None = None          # its section of docs/results.md (default: ``source``)


def _pct(x: float) -> str:
    return f"{100 * x:.2f}%"


def _pr(row: dict) -> str:
    return f"{_pct(row['precision'])} / {_pct(row['recall'])}"


def _thesis_pr(model: str, room: str, localization: str) -> str:
    """The thesis' precision / recall of one row of :data:`fleetsim.core.thesis.THESIS_FIGURES`."""
    p, r, _ = thesis_figures(model, room, localization)
    return f"{p:.2f}% / {r:.2f}%"


def _coop_a(summary: dict, scenario: str) -> str:
    runs = summary["scenarios"][scenario]
    none, ci = runs["none"]["target_rmse_m"], runs["ci"]["target_rmse_m"]
    return f"{none:.3f} → {ci:.3f} m ({1 - ci / none:.0%} lower)"


def _coop_mixed(runs: dict) -> str:
    none, ci = runs["none"]["target_rmse_m"], runs["ci"]["target_rmse_m"]
    return (f"{none:.3f} → {ci:.3f} m ({1 - ci / none:.0%} lower, {len(runs['ci']['seeds'])} seeds; "
            f"mean NEES {runs['ci']['mean_nees']:.1f}, band ≤ {runs['ci']['nees_band'][1]:.1f})")


def _coop_first_view(runs: dict) -> str:
    none, ci = (runs[f]["target_rmse_after_first_view_m"] for f in ("none", "ci"))
    return f"{none:.3f} → {ci:.3f} m ({1 - ci / none:.0%} lower, {len(runs['ci']['seeds'])} seeds)"


HEADLINES = (
    Headline("robot-scans/s, machine room, one core (541 beams)", "sim-speed",
             lambda s: f"{s['scans_per_s']:,.0f} ({s['speedup_vs_pymunk']:.1f}x pymunk's ray queries)"),
    Headline("PettingZoo steps/s, 5 robots, warehouse, EKF, 2 cast threads", "env-speed",
             lambda s: f"{s['steps_per_s']:,.0f}" + (f" ({s['speedup_vs_irsim']:.0f}x IR-SIM, same scene)"
                                                     if s.get("speedup_vs_irsim") else "")),
    Headline("world steps, 500 robots, fulfilment hall, ground-truth poses: x real time (12.5 Hz); "
             "per-robot cost at 200 / 5 robots", "fleet-scale",
             lambda s: f"{s['realtime_500_grt']:.2f}x ({s['per_robot_ratio_200_grt']:.2f}x)"),
    Headline("EKF mean NEES, machine room (95% band)", "localization",
             lambda s: f"{s['mean_nees']:.2f} [{s['nees_band'][0]:.2f}, {s['nees_band'][1]:.2f}]"),
    Headline("the shipped detector online (CLS-POINTS + class tracking), one core", "detector-speed",
             lambda s: f"{s['points_pipeline_hz']:.0f} Hz", thesis=f"{THESIS_ONLINE} (grid CLS)"),
    Headline("DYN-MAP, machine room, EKF: precision / recall", "detection",
             lambda s: _pr(s["rows"]["dyn_map_mr_ekf"]), thesis=_thesis_pr("dyn-map", "MR", "ekf")),
    Headline("footprint fits + class tracking, warehouse, EKF, 10 seeds: precision / recall", "detection",
             lambda s: _pr(s["rows"]["geom_wh10_ekf_track"])),
    Headline("CLS-POINTS (learned, scan points) + class tracking, warehouse, EKF, 10 seeds: precision / recall",
             "detection", lambda s: _pr(s["rows"]["points_wh10_ekf_track"]), thesis=_thesis_pr("cls", "WH", "ekf") + " (grid CLS)"),
    Headline("cooperative localization, corridor, robot A's RMSE: none → CI", "coop",
             lambda s: _coop_a(s, "corridor")),
    Headline("cooperative localization, corridor, CLS-POINTS: robot A's RMSE from its first detection, none → CI",
             "coop-corridor-learned.json", lambda s: _coop_first_view(s["comparison"]), anchor="coop-runs"),
    Headline("cooperative localization, warehouse-mixed (field errors), CLS-POINTS: "
             "dead-reckoning robots' RMSE none → CI", "coop-mixed-learned.json",
             lambda s: _coop_mixed(s["comparison"]), anchor="coop-runs"),
    Headline("make run on a fresh clone, 2 cores: alone / beside one busy process (install before it)",
             "make-run.json",
             lambda s: f"{s['run_alone_s'] / 60:.1f} / {s['run_loaded_s'] / 60:.1f} min "
                       f"(first compilation {s['first_compile_s']:.0f} s; install {s['setup_s'] / 60:.1f} min)",
             anchor="main-job"),
    Headline("the whole benchmark suite, 2 cores", "suite",
             lambda s: f"{s['total_seconds'] / 60:.0f} min, "
                       f"{sum(r['status'] == 'ok' for r in s['studies'])}/{len(s['studies'])} studies ok"),
)


@dataclass(frozen=True)
class StudyResult:
    name: str                  # its directory under results/: the study's name, or STUDY-NAME for another run
    head: dict                 # results.json without its cells: study, code_version, config_file, ..., summary
    description: str
    tables_md: str
    plots: list[str]           # PNG names without suffix, in the study's order


def load_study(name: str, results_dir: Path, directory: str | None = None) -> StudyResult | None:
    """Study ``name`` as ``results_dir/DIRECTORY/results.json`` holds it (default directory:
    the study's name), or None where there is none."""
    from fleetsim import benchmarks
    path = results_dir / (directory or name) / "results.json"
    if not path.exists():
        return None
    try:
        head = json.loads(path.read_text())
        summary = head["summary"]
    except (json.JSONDecodeError, KeyError) as err:
        raise UsageError(f"{path}: not a study's results.json ({err})") from None
    head.pop("cells", None)
    module = benchmarks.study(name)
    spec = getattr(module, "STUDY", None)
    if spec is not None:
        tables_md, plots = spec.table(summary), list(spec.plots(summary))
    else:
        tables_md, plots = module.table(summary), []
    return StudyResult(directory or name, head, _first_paragraph(name, module), tables_md, plots)


def other_runs(study: str, results_dir: Path) -> list[str]:
    """The directories ``results_dir/STUDY-NAME/`` whose ``results.json`` was written by
    ``study`` (its ``study`` key), sorted: the study's other published runs."""
    out = []
    for path in sorted(results_dir.glob(f"{study}-*/results.json")):
        try:
            if json.loads(path.read_text()).get("study") == study:
                out.append(path.parent.name)
        except json.JSONDecodeError as err:
            raise UsageError(f"{path}: not a study's results.json ({err})") from None
    return out


def _first_paragraph(name: str, module) -> str:
    """What the study measures: its docstring's first paragraph, without the leading ``name:``."""
    text = " ".join((inspect.getdoc(module) or "").split("\n\n")[0].split()).removeprefix(f"{name}: ")
    return text[:1].upper() + text[1:]


def _summary(source: str, studies: dict[str, StudyResult], results_dir: Path) -> dict:
    if source == "suite" or source.endswith(".json"):
        path = results_dir / ("suite.json" if source == "suite" else source)
        if not path.exists():
            raise UsageError(f"headline: {path} is missing")
        return json.loads(path.read_text())
    if source not in studies:
        raise UsageError(f"headline: study {source!r} has no results.json under {results_dir}")
    return studies[source].head["summary"]


def headline_table(studies: dict[str, StudyResult], results_dir: Path,
                   headlines: tuple[Headline, ...] = HEADLINES) -> str:
    rows = ["| measure | fleetsim | thesis |", "|---|---:|---:|"]
    for h in headlines:
        try:
            figure = h.figure(_summary(h.source, studies, results_dir))
        except (KeyError, TypeError, IndexError) as err:
            raise UsageError(f"headline {h.measure!r}: {h.source}'s summary lacks {err}") from None
        rows.append(f"| [{h.measure}](docs/results.md#{h.anchor or h.source}) | {figure} | {h.thesis} |")
    return "\n".join(rows)


def _date(machine: dict | None) -> str:
    return (machine or {}).get("date", "")[:10] or "—"


def _suite_section(results_dir: Path) -> list[str]:
    path = results_dir / "suite.json"
    if not path.exists():
        return []
    s = json.loads(path.read_text())
    m = s.get("machine") or {}
    rows = [f"| [{r['study']}](#{r['study']}) | {r['status']} | {r['seconds'] / 60:.1f} |" for r in s["studies"]]
    ok = sum(r["status"] == "ok" for r in s["studies"])
    return ["## suite", "",
            f"`fleetsim bench all{' --quick' if s.get('quick') else ''}`, every study in turn, on "
            f"{m.get('cpu', '?')} ({m.get('cores', '?')} cores), code version `{s.get('code_version', '')[:12]}`, "
            f"{_date(m)}. A study re-run on its own since shows its own date and code version below.", "",
            "| study | status | minutes |", "|---|---|---:|", *rows,
            f"| **total** | {ok}/{len(s['studies'])} ok | **{s['total_seconds'] / 60:.1f}** |", ""]


def _drawn(r: StudyResult, results_dir: Path) -> list[str]:
    """The study's plots that its run drew (a run saved as a summary alone has none)."""
    return [p for p in r.plots if (results_dir / r.name / f"{p}.png").exists()]


def _study_section(r: StudyResult, results_dir: Path) -> list[str]:
    s = r.head["summary"]
    m = s.get("machine") or {}
    where = (f"Ran {'in its quick configuration ' if s.get('quick') else ''}on {m.get('cpu', '?')} "
             f"({m.get('cores', '?')} cores), {_date(m)}, code version `{r.head.get('code_version', '')[:12]}`")
    if r.head.get("summarized_by"):
        where += f" (its cells summarized again by code version `{r.head['summarized_by'][:12]}`)"
    cfg = r.head.get("config_file")
    where += f", configuration {_config_ref(cfg)}." if cfg else "."
    raw = f"Raw numbers: [`results/{r.name}/results.json`](../benchmarks/results/{r.name}/results.json)."
    images = [f"![{r.name}: {p}](../benchmarks/results/{r.name}/{p}.png)" for p in _drawn(r, results_dir)]
    study = r.head.get("study", r.name)
    what = r.description if study == r.name else f"Another run of [{study}](#{study}): {r.description}"
    return [f"## {r.name}", "", what, "", f"{where} {raw}", "", r.tables_md, ""] + \
           ([*images, ""] if images else [])


def _config_ref(recorded: str) -> str:
    """The configuration file a result names, where this checkout has it; a file since moved
    into ``benchmarks/studies/`` by its place there, with a pointer to the values it ran with."""
    if (ROOT / recorded).exists():
        return f"`{recorded}`"
    moved = Path("benchmarks") / "studies" / Path(recorded).name
    if (ROOT / moved).exists():
        return f"`{moved.as_posix()}` (the values it ran with: `config` in results.json)"
    return f"`{recorded}` (not in this checkout; the values it ran with: `config` in results.json)"


def _main_job_section(results_dir: Path) -> list[str]:
    path = results_dir / "make-run.json"
    if not path.exists():
        return []
    m = json.loads(path.read_text())
    return ["## main job", "",
            "README's two commands timed on a fresh clone (`bash benchmarks/runner/time_make_run.sh "
            "benchmarks/results/make-run.json`): `make setup`, then `make run` alone — numba compiles its kernels on "
            "this first run — then `make run` again beside one busy, non-niced process, with numba's caches cleared "
            f"so that it compiles again. Commit `{m['commit'][:7]}`, {m['cores']} cores, Python {m['python']}.", "",
            "| step | minutes |", "|---|---:|",
            f"| `make setup` | {m['setup_s'] / 60:.1f} |",
            f"| `make run`, alone (first compilation {m['first_compile_s']:.0f} s) | {m['run_alone_s'] / 60:.1f} |",
            f"| `make run`, beside {m['load_processes']} busy process | {m['run_loaded_s'] / 60:.1f} |", ""]


def _coop_runs_section(results_dir: Path) -> list[str]:
    files = sorted(results_dir.glob("coop-*.json"))
    if not files:
        return []
    out = ["## coop runs", "",
           "Saved `fleetsim coop ... --fusion none,ci --json FILE` comparisons: the target's RMSE (robot A in the "
           "corridors, the mean of the dead-reckoning robots in warehouse-mixed, the fleet mean elsewhere), the "
           "same from the step it is first detected on, the fleet RMSE, the target's Monte-Carlo mean NEES, "
           "hypotheses accepted of those sent, wrong associations and diverged runs; the detector's calibration "
           "where it was not the weights' own, and the world's scan rate where the file records it.",
           "", "| file | scenario | detector | fusion | target RMSE (m) | from first view (m) | fleet RMSE (m) | "
               "mean NEES | accepted / hypotheses | wrong | diverged | scan Hz |",
           "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for path in files:
        data = json.loads(path.read_text())
        runs = data.get("comparison") or {data.get("fusion", "?"): data}
        for fusion, r in runs.items():
            after = r.get("target_rmse_after_first_view_m")
            setup = r.get("setup") or {}
            cal, hz = setup.get("calibration"), setup.get("scan_hz")
            detector = r["detector"] + (f" ({cal})" if cal else "")
            out.append(f"| {path.name} | {r['scenario']} | {detector} | {fusion} | {r['target_rmse_m']:.3f} | "
                       f"{'—' if after is None else f'{after:.3f}'} | {r['rmse_m']:.3f} | {r['mean_nees']:.2f} | "
                       f"{r['accepted']:,} / {r['hypotheses']:,} | {r['wrong_associations']:,} | "
                       f"{r['diverged_runs']}/{len(r['seeds'])} | {'—' if hz is None else f'{hz:g}'} |")
    return out + [""]


EVALS_DIR = "evals"        # saved `fleetsim eval --json` results under benchmarks/results/


def _eval_runs_section(results_dir: Path) -> list[str]:
    files = sorted((results_dir / EVALS_DIR).glob("*.json"))
    if not files:
        return []
    out = ["## eval runs", "",
           f"Saved `fleetsim eval ... --json benchmarks/results/{EVALS_DIR}/FILE` results: a detector on fresh "
           "episodes under the preset named (its scan rate, and the rate the weights were trained at), class-mean "
           "precision and recall within 0.5 m, the same with the class ignored (a robot found as another class "
           "counts as found), the matched hypotheses' position error and AP at 0.3 m.", "",
           "| file | model | weights | world | preset (scan / trained Hz) | localization | tracked | seeds x min | "
           "precision % | recall % | class ignored: precision / recall % | pos. error m | AP@0.3 % |",
           "|---|---|---|---|---|---|---|---|---:|---:|---:|---:|---:|"]
    pct = lambda v: "—" if v is None else f"{100 * v:.2f}"  # noqa: E731
    for path in files:
        r = json.loads(path.read_text())
        hz = f"{r['scan_hz']:g} / {r['trained_scan_hz']:g}" if r.get("trained_scan_hz") else f"{r['scan_hz']:g}"
        pos = "—" if r["pos_error_m"] is None else f"{r['pos_error_m']:.3f}"
        agnostic = r.get("details", {}).get("class_agnostic", {})
        ignored = f"{pct(agnostic.get('precision'))} / {pct(agnostic.get('recall'))}"
        out.append(f"| {path.name} | {r['model']} | {Path(str(r['weights'])).name} | {r['world']} | "
                   f"{r['preset']} ({hz}) | {r['localization']} | {'yes' if r.get('track') else 'no'} | "
                   f"{len(r['seeds'])} x {r['minutes']:g} | {pct(r['precision'])} | {pct(r['recall'])} | {ignored} | {pos} | "
                   f"{pct(r.get('ap_0.3'))} |")
    return out + [""]


def render(results_dir: Path = RESULTS_DIR, headlines: tuple[Headline, ...] = HEADLINES) -> dict[str, str]:
    """Every generated text: ``{"page": docs/results.md, "headline": README's table,
    "study:NAME": results/NAME/results.md}``."""
    from fleetsim import benchmarks
    studies = {n: r for n in benchmarks.STUDIES if (r := load_study(n, results_dir)) is not None}
    others = [load_study(n, results_dir, d) for n in benchmarks.STUDIES for d in other_runs(n, results_dir)]
    page = ["# Results", "",
            "<!-- written by `fleetsim bench report` from benchmarks/results/; do not edit by hand -->", "",
            "Every figure on this page is read from the result files under `benchmarks/results/`, as the last "
            "full run of each study wrote them; `fleetsim bench report` renders it again. Each study's section "
            "says what it measures, where and when it ran, and sets our figure beside the thesis' (*Deep "
            "Learning Based Mutual Robot Detection and Relative Position Estimation*) where the thesis states "
            "one; a target column gives the figure the study set out to reach. How to run the studies: "
            "[benchmarks.md](benchmarks.md).", "",
            "Studies: " + ", ".join(f"[{n}](#{n})" for n in studies) + ".", ""]
    if others:
        page += ["Other runs: " + ", ".join(f"[{r.name}](#{r.name})" for r in others) + ".", ""]
    page += _suite_section(results_dir)
    for name in benchmarks.STUDIES:
        for r in ([studies[name]] if name in studies else []) + [o for o in others if o.head.get("study") == name]:
            page += _study_section(r, results_dir)
    page += _main_job_section(results_dir)
    page += _coop_runs_section(results_dir)
    page += _eval_runs_section(results_dir)
    texts = {"page": "\n".join(page).rstrip("\n") + "\n", "headline": headline_table(studies, results_dir, headlines)}
    for r in [*studies.values(), *others]:
        texts[f"study:{r.name}"] = study_markdown(r.name, r.head["summary"], r.head, r.tables_md, _drawn(r, results_dir))
    return texts


def splice_headline(readme: str, table: str, where: str = "README.md") -> str:
    """``readme`` with the text between :data:`BEGIN` and :data:`END` replaced by ``table``."""
    start, end = readme.find(BEGIN), readme.find(END)
    if start < 0 or end < start:
        raise UsageError(f"{where}: needs the lines {BEGIN!r} and {END!r} around the headline table")
    return readme[:start + len(BEGIN)] + "\n" + table + "\n" + readme[end:]


def outputs(root: Path = ROOT, results_dir: Path | None = None,
            headlines: tuple[Headline, ...] = HEADLINES) -> dict[Path, str]:
    """Each file ``fleetsim bench report`` writes under checkout ``root``, with its new text."""
    results_dir = Path(results_dir) if results_dir is not None else root / "benchmarks" / "results"
    texts = render(results_dir, headlines)
    readme = root / README
    files = {root / PAGE: texts.pop("page"),
             readme: splice_headline(readme.read_text() if readme.exists() else "", texts.pop("headline"),
                                     str(readme))}
    for key, text in texts.items():
        files[results_dir / key.removeprefix("study:") / "results.md"] = text
    return files


def write_report(root: Path = ROOT, results_dir: Path | None = None, check: bool = False,
                 headlines: tuple[Headline, ...] = HEADLINES) -> list[Path]:
    """Rewrite the files under ``root`` that differ (with ``check``, only list them); returns those
    paths. ``results_dir`` defaults to ``root/benchmarks/results``."""
    files = outputs(Path(root), results_dir, headlines)
    stale = [p for p, text in files.items() if not p.exists() or p.read_text() != text]
    if not check:
        for path in stale:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(files[path])
    return stale
