"""A study on the sweep runner, and the driver behind ``fleetsim bench``.

A :class:`Study` is a configuration dataclass (loaded from ``benchmarks/studies/<name>.yaml``),
the sweeps it computes (:class:`~fleetsim.benchmarks.runner.sweep.Sweep`), a function that turns their
results into the summary JSON, its tables and its plots. :func:`run_named` runs any
study — one on the sweep runner, or an older one that only has ``run(quick)`` and
``table(result)`` — and writes its outputs.
"""
from __future__ import annotations

import dataclasses
import inspect
import json
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.core.jsonfile import read_json
from fleetsim.core.provenance import checkout_root
from fleetsim.benchmarks.runner.config import config_path, from_mapping, load_config
from fleetsim.benchmarks.runner.report import Table, markdown, study_markdown, write_outputs
from fleetsim.benchmarks.runner.sweep import Sweep, code_version, init_ray, require_ray, run_sweep

RESULTS_DIR = Path(__file__).resolve().parents[1] / "results"


@dataclass(frozen=True)
class Study:
    name: str
    config: type                                        # frozen dataclass without defaults
    sweeps: Callable[[object], list[Sweep]]
    summarize: Callable[[object, list[list[dict]], bool], dict]   # config, results per sweep, quick -> summary
    tables: Callable[[dict], list[Table]]
    plots: Callable[[dict], dict[str, Callable]] = field(default=lambda summary: {})

    def run(self, quick: bool = False, **runner) -> dict:
        """The summary JSON (the keys each study's docstring lists); in this process
        unless ``runner`` (keywords of :func:`run_study`) asks for another backend."""
        return run_study(self, quick, **{"backend": "serial", **runner}).summary

    def table(self, summary: dict) -> str:
        return markdown(self.tables(summary))


@dataclass
class StudyRun:
    summary: dict
    cells: dict          # sweep name -> [{"cell": ..., "result": ...}, ...]
    config: object
    config_file: str


def run_study(study: Study, quick: bool = False, backend: str = "pool", workers: int | None = None,
              cache_dir: str | Path | None = None, ray_address: str = "local", progress: bool = True,
              reuse: bool = True, config_file: str | Path | None = None, preset: str | None = None) -> StudyRun:
    """Load the configuration, run every sweep (sharing one Ray connection), summarize;
    ``preset`` replaces the configuration's ``preset`` key (studies that have one)."""
    path = Path(config_file) if config_file else config_path(study.name)
    cfg = load_config(study.config, study.name, quick, path)
    if preset is not None:
        cfg = with_preset(cfg, study.name, preset)
    sweeps = study.sweeps(cfg)
    names = [s.study for s in sweeps]
    if len(set(names)) != len(names):
        raise ValueError(f"study {study.name!r}: sweep names must differ, got {names}")
    ray = None
    if backend == "ray":
        ray = require_ray()
        if ray.is_initialized():
            ray = None                      # someone else's connection: leave it open
        else:
            init_ray(ray_address)
    try:
        results = [run_sweep(s, backend, workers, cache_dir, ray_address, progress, reuse) for s in sweeps]
    finally:
        if ray is not None:
            ray.shutdown()
    cells = {s.study: [{"cell": c, "result": r} for c, r in zip(s.cells, res)] for s, res in zip(sweeps, results)}
    return StudyRun(study.summarize(cfg, results, quick), cells, cfg, str(path))


def with_preset(cfg, name: str, preset: str):
    """``cfg`` with its ``preset`` key replaced by the simulator preset ``preset``."""
    if "preset" not in {f.name for f in dataclasses.fields(cfg)}:
        raise UsageError(f"study {name!r} has no preset key; --preset does not apply to it")
    return dataclasses.replace(cfg, preset=check_preset(preset))


def check_preset(preset: str) -> str:
    """``preset`` if it names a simulator preset, else ValueError listing them."""
    from fleetsim.sim.config import PRESETS
    if preset not in PRESETS:
        raise UnknownName(f"unknown preset {preset!r}; presets: {', '.join(PRESETS)}")
    return preset


def results_root() -> Path:
    """The checkout's ``benchmarks/results``; an installed package has no such folder of its
    own (results would land inside site-packages), so there a folder must be given."""
    if checkout_root() is None:
        raise UsageError("fleetsim is installed, not run from its repository: give the results a folder (--out DIR)")
    return RESULTS_DIR


def default_out(name: str) -> Path:
    return results_root() / name


def default_cache(name: str) -> Path:
    base = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return base / "fleetsim" / "bench" / name


@dataclass
class BenchOutput:
    summary: dict
    markdown: str
    written: list[Path]


def run_named(name: str, quick: bool = False, out: str | Path | None = None, ray: str | None = None,
              workers: int | None = None, fresh: bool = False, progress: bool = True,
              config: str | Path | None = None, preset: str | None = None) -> BenchOutput:
    """Run study ``name`` as ``fleetsim bench`` does: on the local pool, or on Ray with
    ``ray`` (an address, ``"auto"`` or ``"local"``); with ``out``, write every output there
    and keep finished cells in ``out/cells`` (else in the user cache directory); ``config``
    replaces ``benchmarks/studies/<name>.yaml``, ``preset`` its ``preset`` key.

    The pool spawns its workers, so a script that calls this must guard its entry point
    with ``if __name__ == "__main__":`` (the ``fleetsim`` command does)."""
    from fleetsim import benchmarks
    module = benchmarks.study(name)
    spec = getattr(module, "STUDY", None)
    out = Path(out) if out is not None else None
    if spec is None:
        if config is not None:
            raise UsageError(f"study {name!r} is not on the sweep runner and reads no configuration file (--config)")
        return _run_legacy(name, module, quick, out, ray, preset)
    run = run_study(spec, quick, "ray" if ray else "pool", workers, (out / "cells") if out else default_cache(name),
                    ray or "local", progress, reuse=not fresh, config_file=config, preset=preset)
    tables = spec.tables(run.summary)
    written = []
    if out is not None:
        meta = {"code_version": code_version(), "config_file": os.path.relpath(run.config_file, Path.cwd()),
                "config": asdict(run.config), "backend": f"ray ({ray})" if ray else "pool"}
        written = write_outputs(out, name, run.summary, run.cells, tables, spec.plots(run.summary), meta)
    return BenchOutput(run.summary, markdown(tables), written)


def resummarize(name: str, out: str | Path) -> BenchOutput:
    """Summarize the cells saved in ``out/results.json`` again with the current code, without
    running any: for a change to how a study pools or scores what its cells measured. The
    cells, their configuration and the machine they ran on are kept; ``summarized_by`` records
    the code version that pooled them."""
    from fleetsim import benchmarks
    spec = getattr(benchmarks.study(name), "STUDY", None)
    path = Path(out) / "results.json"
    if spec is None:
        raise UsageError(f"study {name!r} is not on the sweep runner: it saves no cells to summarize again")
    try:
        head = read_json(path)
    except FileNotFoundError:
        raise UsageError(f"--resummarize: no saved run {path}") from None
    if head.get("study") != name or "cells" not in head:
        raise UsageError(f"{path}: not a saved run of {name!r} with its cells")
    cfg = from_mapping(spec.config, head["config"], str(path))
    sweeps = spec.sweeps(cfg)
    saved = head["cells"]
    results = []
    for sw in sweeps:
        rows = saved.get(sw.study, [])
        if [r["cell"] for r in rows] != json.loads(json.dumps(list(sw.cells))):
            raise UsageError(f"{path}: the saved cells of sweep {sw.study!r} are not the ones its configuration "
                             "makes; run the study again instead")
        results.append([r["result"] for r in rows])
    quick = bool(head["summary"].get("quick", False))
    summary = {**spec.summarize(cfg, results, quick), "machine": head["summary"].get("machine")}
    meta = {k: head[k] for k in ("code_version", "config_file", "config", "backend") if k in head}
    meta["summarized_by"] = code_version()
    tables = spec.tables(summary)
    cells = {sw.study: saved[sw.study] for sw in sweeps}
    written = write_outputs(Path(out), name, summary, cells, tables, spec.plots(summary), meta)
    return BenchOutput(summary, markdown(tables), written)


def _run_legacy(name, module, quick, out, ray, preset=None) -> BenchOutput:
    """A study that only has ``run(quick)`` and ``table(result)``: this process only; a
    ``preset`` goes to ``run(quick, preset=...)`` where run takes one."""
    if ray:
        raise UsageError(f"study {name!r} is not on the sweep runner (fleetsim.benchmarks.runner.suite.Study); it runs in this "
                         "process only, so --ray does not apply")
    kw = {}
    if preset is not None:
        if "preset" not in inspect.signature(module.run).parameters:
            raise UsageError(f"study {name!r} takes no preset; --preset does not apply to it")
        kw["preset"] = check_preset(preset)
    summary = module.run(quick=quick, **kw)
    text = module.table(summary)
    written = []
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        written = [out / "results.json", out / "results.md"]
        written[0].write_text(json.dumps({"study": name, "code_version": code_version(), "summary": summary},
                                         indent=1))
        written[1].write_text(study_markdown(name, summary, {}, text, []))
    return BenchOutput(summary, text, written)


def run_all(quick: bool = False, out_root: str | Path | None = None, ray: str | None = None,
            workers: int | None = None, fresh: bool = False, progress: bool = True) -> dict:
    """Every study of :data:`benchmarks.STUDIES` in turn, timed: each writes its outputs to
    ``out_root/STUDY/`` (default root ``benchmarks/results``; the summary is in
    ``STUDY/results.json``), and the suite's own summary goes to ``out_root/suite.json``
    and ``suite.md``. A study that fails is recorded with its error and the others still
    run; ``ray`` applies to the studies on the sweep runner (the others run here). The
    quick suite leaves out :data:`benchmarks.QUICK_SUITE_SKIPS` (listed under ``skipped``)."""
    from fleetsim import benchmarks
    from fleetsim.benchmarks.runner.machine import machine_info
    skipped = {n: why for n, why in benchmarks.QUICK_SUITE_SKIPS.items() if quick and n in benchmarks.STUDIES}
    names = [n for n in benchmarks.STUDIES if n not in skipped]
    root = Path(out_root) if out_root is not None else results_root()
    root.mkdir(parents=True, exist_ok=True)
    suite = {"suite": "all", "quick": quick, "code_version": code_version(), "machine": machine_info(),
             "backend": f"ray ({ray})" if ray else "pool", "studies": [], "skipped": skipped}
    t_suite = time.perf_counter()
    for i, name in enumerate(names, 1):
        print(f"[{i}/{len(names)}] {name} ...", flush=True)
        on_runner = getattr(benchmarks.study(name), "STUDY", None) is not None
        t0 = time.perf_counter()
        row = {"study": name}
        try:
            run_named(name, quick, root / name, ray if on_runner else None, workers, fresh, progress)
            row["status"] = "ok"
        except Exception as err:                      # noqa: BLE001 -- recorded, the suite goes on
            row.update(status="failed", error=f"{type(err).__name__}: {err}")
        row["seconds"] = round(time.perf_counter() - t0, 1)
        suite["studies"].append(row)
        print(f"[{i}/{len(names)}] {name}: {row['status']} in {row['seconds'] / 60:.1f} min", flush=True)
        _write_suite(root, suite, time.perf_counter() - t_suite)   # after each study: a partial run is readable
    return suite


def _write_suite(root: Path, suite: dict, seconds: float) -> None:
    suite["total_seconds"] = round(seconds, 1)
    suite["finished"] = time.strftime("%Y-%m-%dT%H:%M:%S%z")
    (root / "suite.json").write_text(json.dumps(suite, indent=2))
    rows = "\n".join(f"| {r['study']} | {r['status']} | {r['seconds'] / 60:.1f} |" for r in suite["studies"])
    mode = "quick" if suite["quick"] else "full"
    (root / "suite.md").write_text(
        f"# The {mode} benchmark suite\n\n`fleetsim bench all{' --quick' if suite['quick'] else ''}` on "
        f"{suite['machine']['cpu']} ({suite['machine']['cores']} cores), code version {suite['code_version'][:12]}, "
        f"backend {suite['backend']}.\n\n| study | status | minutes |\n|---|---|---:|\n{rows}\n"
        f"| **total** | {sum(r['status'] == 'ok' for r in suite['studies'])}/{len(suite['studies'])} ok | "
        f"**{seconds / 60:.1f}** |\n"
        + "".join(f"\nLeft out of the quick suite: {n} ({why}).\n" for n, why in suite.get("skipped", {}).items()))
