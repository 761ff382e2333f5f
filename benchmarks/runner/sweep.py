"""The sweep runner: a cell function over parameter dicts, on a process pool or on Ray.

A :class:`Sweep` names a cell function (``"module:function"``, importable everywhere the
cells run) and its cells: plain parameter dicts that hold everything the result depends
on. :func:`run_sweep` returns one result dict per cell, in cell order, whatever the
backend:

* ``"serial"`` — in this process;
* ``"pool"`` (default) — a local process pool (spawned workers, one cell per task; a
  worker ends when the sweep's process dies, even by ``kill -9``: :mod:`fleetsim.pool`);
* ``"ray"`` — Ray tasks on the cluster at ``ray_address`` (``"auto"``: the running one;
  ``"local"``: a local Ray instance started for the sweep). Ray is the optional extra
  ``ray`` (``pip install fleetsim[ray]``); every node needs this project installed.

Finished cells are stored in ``cache_dir`` as one JSON file each, keyed by a hash of the
study, the function, the cell and :func:`code_version`, so an interrupted sweep resumes
where it stopped and a changed code base recomputes everything. Results pass through JSON
on every backend, so serial, pool, Ray and cached runs return the same numbers.

A sweep with ``concurrent=False`` (timings) runs its cells one after another in one
process — this one, or a single Ray task — and with ``cached=False`` is always recomputed.
"""
from __future__ import annotations

import hashlib
import importlib
import json
import os
from concurrent.futures import as_completed
from dataclasses import dataclass
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import Callable

import numpy as np
from tqdm import tqdm

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.pool import spawn_pool
from fleetsim.sim import castpool

BACKENDS = ("serial", "pool", "ray")
CODE_PACKAGES = ("fleetsim", "localization", "worlds", "detector", "benchmarks")
# The benchmark driver's own modules never run inside a cell: editing a table leaves results valid.
NOT_IN_CELLS = ("benchmarks/runner/report.py", "benchmarks/runner/suite.py", "benchmarks/runner/config.py")
DATA_DIRS = ("detector/weights",)   # hashed whole, whatever the suffix
LIBRARIES = ("numpy", "numba", "scipy", "pymunk", "filterpy", "torch")


@dataclass(frozen=True)
class Sweep:
    """``fn`` ("module:function") applied to each parameter dict in ``cells``."""

    study: str
    fn: str
    cells: tuple[dict, ...]
    concurrent: bool = True      # False: one process, one cell at a time (timings)
    cached: bool = True          # False: never reuse a stored result (timings)

    def __post_init__(self):
        if ":" not in self.fn:
            raise ValueError(f"Sweep {self.study!r}: fn must be 'module:function', got {self.fn!r}")
        for i, c in enumerate(self.cells):
            if not isinstance(c, dict):
                raise ValueError(f"Sweep {self.study!r}: cell {i} must be a dict of parameters, got {c!r}")
            json.dumps(c)            # cells are keys: plain JSON values only


def resolve(fn: str) -> Callable[[dict], dict]:
    module, _, name = fn.partition(":")
    return getattr(importlib.import_module(module), name)


def run_cell(fn: str, cell: dict) -> dict:
    """One cell's result as plain JSON values (what every backend returns)."""
    result = resolve(fn)(dict(cell))
    if not isinstance(result, dict):
        raise ValueError(f"{fn}: a cell must return a dict, got {type(result).__name__}")
    return json.loads(json.dumps(result, default=_plain))


def run_cells(fn: str, cells: list[dict]) -> list[dict]:
    return [run_cell(fn, c) for c in cells]


def _run_cell_one_thread(fn: str, cell: dict) -> dict:
    """:func:`run_cell` in a worker that shares the machine with other workers: its sweeps
    stay on one thread (:mod:`fleetsim.sim.castpool`), since the workers already fill the cores."""
    castpool.set_scan_threads(1)
    return run_cell(fn, cell)


def _plain(v):
    if isinstance(v, np.generic):
        return v.item()
    if isinstance(v, np.ndarray):
        return v.tolist()
    raise TypeError(f"cell results must be JSON values, got {type(v).__name__}")


@lru_cache(maxsize=1)
def code_version() -> str:
    """:func:`tree_hash` of this checkout or installation (computed once per process)."""
    return tree_hash(Path(__file__).resolve().parents[2])


def tree_hash(root: Path) -> str:
    """Hash of the project's source under ``root`` (``*.py``, ``*.yaml`` of its packages, but
    for :data:`NOT_IN_CELLS`), of every file in :data:`DATA_DIRS` (the shipped weights with
    their operating points, calibrations and gates: a retrained model must not reuse cached
    cells) and of the versions of the libraries results depend on. ``root`` is a checkout
    (the :data:`CODE_PACKAGES` folders side by side) or an installed ``fleetsim`` package
    (which holds them all, the top-level folders as its subpackages)."""
    h = hashlib.sha256()
    checkout = (root / "fleetsim").is_dir()
    for base in ([root / pkg for pkg in CODE_PACKAGES] if checkout else [root]):
        for p in sorted(base.rglob("*")):
            rel = p.relative_to(root).as_posix()
            data = any(rel.startswith(d + "/") for d in DATA_DIRS) and p.is_file()
            if (data or p.suffix in (".py", ".yaml")) and "__pycache__" not in p.parts and rel not in NOT_IN_CELLS:
                h.update(rel.encode())
                h.update(p.read_bytes())
    for lib in LIBRARIES:
        try:
            h.update(f"{lib}={metadata.version(lib)}".encode())
        except metadata.PackageNotFoundError:
            h.update(f"{lib}=none".encode())
    return h.hexdigest()[:16]


def cell_key(sweep: Sweep, cell: dict) -> str:
    text = json.dumps({"study": sweep.study, "fn": sweep.fn, "cell": cell, "code": code_version()}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


class CellCache:
    """Finished cells as ``<dir>/<key>.json`` holding the cell and its result."""

    def __init__(self, directory: str | Path):
        self.dir = Path(directory)

    def get(self, key: str, cell: dict):
        p = self.dir / f"{key}.json"
        if not p.exists():
            return None
        stored = json.loads(p.read_text())
        return stored["result"] if stored.get("cell") == json.loads(json.dumps(cell)) else None

    def put(self, key: str, cell: dict, result: dict, sweep: Sweep) -> None:
        self.dir.mkdir(parents=True, exist_ok=True)
        tmp = self.dir / f".{key}.tmp"
        tmp.write_text(json.dumps({"study": sweep.study, "fn": sweep.fn, "code_version": code_version(),
                                   "cell": cell, "result": result}))
        os.replace(tmp, self.dir / f"{key}.json")      # atomic: a killed run leaves no half file


def run_sweep(sweep: Sweep, backend: str = "pool", workers: int | None = None, cache_dir: str | Path | None = None,
              ray_address: str = "local", progress: bool = True, reuse: bool = True) -> list[dict]:
    """Results of every cell of ``sweep``, in cell order (see the module docstring); with
    ``reuse=False`` stored cells are recomputed (and stored again)."""
    if backend not in BACKENDS:
        raise UnknownName(f"unknown sweep backend {backend!r}; backends: {', '.join(BACKENDS)}")
    if workers is not None and workers < 1:
        raise UsageError(f"workers must be >= 1, got {workers!r}")
    cache = CellCache(cache_dir) if cache_dir is not None and sweep.cached else None
    keys = [cell_key(sweep, c) for c in sweep.cells]
    results: list[dict | None] = [cache.get(k, c) if cache and reuse else None for k, c in zip(keys, sweep.cells)]
    todo = [i for i, r in enumerate(results) if r is None]
    bar = tqdm(total=len(sweep.cells), initial=len(sweep.cells) - len(todo), desc=sweep.study, unit="cell",
               disable=not progress)

    def finish(i: int, result: dict) -> None:
        results[i] = result
        if cache:
            cache.put(keys[i], sweep.cells[i], result, sweep)
        bar.update(1)

    try:
        if todo:
            _BACKEND_RUNNERS[backend](sweep, todo, finish, workers, ray_address)
    finally:
        bar.close()
    return results


def _run_serial(sweep, todo, finish, workers, ray_address) -> None:
    for i in todo:
        finish(i, run_cell(sweep.fn, sweep.cells[i]))


def _run_pool(sweep, todo, finish, workers, ray_address) -> None:
    workers = min(workers or os.cpu_count() or 1, len(todo))
    if not sweep.concurrent or workers == 1:
        return _run_serial(sweep, todo, finish, workers, ray_address)
    with spawn_pool(workers) as pool:
        futures = {pool.submit(_run_cell_one_thread, sweep.fn, sweep.cells[i]): i for i in todo}
        for f in as_completed(futures):
            finish(futures[f], f.result())


def _run_ray(sweep, todo, finish, workers, ray_address) -> None:
    ray = require_ray()
    started = not ray.is_initialized()
    if started:
        init_ray(ray_address)
    try:
        if not sweep.concurrent:
            out = ray.get(ray.remote(run_cells).remote(sweep.fn, [sweep.cells[i] for i in todo]))
            for i, r in zip(todo, out):
                finish(i, r)
            return
        task = ray.remote(num_cpus=1)(_run_cell_one_thread)
        pending = {task.remote(sweep.fn, sweep.cells[i]): i for i in todo}
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                finish(pending.pop(ref), ray.get(ref))
    finally:
        if started:
            ray.shutdown()


_BACKEND_RUNNERS = {"serial": _run_serial, "pool": _run_pool, "ray": _run_ray}


def require_ray():
    """The ``ray`` module, or an ImportError that names the extra to install."""
    try:
        import ray
    except ImportError:
        raise ImportError("the Ray backend needs the optional dependency 'ray': pip install fleetsim[ray]") from None
    return ray


def init_ray(address: str) -> None:
    """Connect to ``address`` (``"auto"``: the running cluster; a ``host:port`` or
    ``ray://`` address) or, for ``"local"``, start a local instance."""
    ray = require_ray()
    if not address:
        raise UsageError("--ray needs an address, 'auto' or 'local'")
    kwargs = dict(include_dashboard=False, log_to_driver=False, configure_logging=False)
    if address == "local":
        ray.init(**kwargs)
    else:
        ray.init(address=address, **kwargs)
