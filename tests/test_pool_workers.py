"""A process killed hard (kill -9) leaves no pool workers behind: the shared pool of
:mod:`fleetsim.pool`, which ``fleetsim coop --workers`` and the sweeps open; a killed sweep's
re-run resumes from the cells it stored."""
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

# Cell 0 finishes at once (and logs each run); cells 1 and 2 wait until released.
SLOW_CELL = textwrap.dedent("""
    import os, time
    from pathlib import Path

    def cell(p):
        d = Path(p["dir"])
        if p["i"] == 0:
            with open(d / "runs-0", "a") as f:
                f.write("run\\n")
            return {"i": 0}
        (d / f"worker-{p['i']}").write_text(str(os.getpid()))
        while not (d / "release").exists():
            time.sleep(0.1)
        return {"i": p["i"]}
""")

SWEEP = textwrap.dedent("""
    import json, sys
    from pathlib import Path
    from fleetsim.benchmarks.runner.sweep import Sweep, run_sweep

    if __name__ == "__main__":
        d = Path(sys.argv[1])
        cells = tuple({"i": i, "dir": str(d)} for i in range(3))
        out = run_sweep(Sweep("orphans", "slow_cell:cell", cells), "pool", 2, d / "cells", progress=False)
        (d / "result.json").write_text(json.dumps(out))
""")


def _children(pid: int) -> list[int]:
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(stat.parent.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"                       # a zombie has exited (only its entry waits to be reaped)


def _reap(parent: subprocess.Popen, pids: list[int]) -> None:
    """Whatever a failed test left alive: ``pids`` and ``parent``."""
    for p in pids:
        if _alive(p):
            os.kill(p, signal.SIGKILL)
    if parent.poll() is None:
        parent.kill()


def _kill_parent(parent: subprocess.Popen, pids: list[int], seconds: float) -> list[int]:
    """SIGKILL ``parent``, then wait up to ``seconds`` for ``pids`` to exit; those still alive."""
    parent.send_signal(signal.SIGKILL)
    parent.wait()
    deadline = time.monotonic() + seconds
    while any(_alive(p) for p in pids) and time.monotonic() < deadline:
        time.sleep(0.1)
    return [p for p in pids if _alive(p)]


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_workers_exit_when_the_sweep_process_is_killed(tmp_path):
    (tmp_path / "slow_cell.py").write_text(SLOW_CELL)
    (tmp_path / "sweep.py").write_text(SWEEP)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(tmp_path)])}
    command = [sys.executable, str(tmp_path / "sweep.py"), str(tmp_path)]
    parent = subprocess.Popen(command, env=env)
    children = []
    try:
        deadline = time.monotonic() + 120
        while len(list(tmp_path.glob("worker-*"))) < 2 or not list(tmp_path.glob("cells/*.json")):
            assert parent.poll() is None and time.monotonic() < deadline, "the workers never started their cells"
            time.sleep(0.2)
        workers = [int(f.read_text()) for f in tmp_path.glob("worker-*")]
        children = _children(parent.pid)              # the workers and multiprocessing's resource tracker
        assert set(workers) <= set(children)
        assert not _kill_parent(parent, children, 5), "processes of the killed sweep lived on"
        (tmp_path / "release").touch()                  # the re-run resumes: cell 0 is not run again
        subprocess.run(command, env=env, check=True, timeout=120)
        assert json.loads((tmp_path / "result.json").read_text()) == [{"i": 0}, {"i": 1}, {"i": 2}]
        assert (tmp_path / "runs-0").read_text() == "run\n"
    finally:
        _reap(parent, children)


# Opens the shared pool with two workers that each note their pid and then sleep.
NAPS = textwrap.dedent("""
    import os, sys, time
    from pathlib import Path
    from fleetsim.pool import spawn_pool

    def nap(d):
        (Path(d) / f"worker-{os.getpid()}").touch()
        time.sleep(300)

    if __name__ == "__main__":
        with spawn_pool(2) as pool:
            for _ in range(2):
                pool.submit(nap, sys.argv[1])
""")


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_pool_workers_exit_when_their_parent_is_killed(tmp_path):
    (tmp_path / "naps.py").write_text(NAPS)
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    parent = subprocess.Popen([sys.executable, str(tmp_path / "naps.py"), str(tmp_path)], env=env)
    workers = []
    try:
        deadline = time.monotonic() + 60
        while len(workers := [int(f.name.split("-")[1]) for f in tmp_path.glob("worker-*")]) < 2:
            assert parent.poll() is None and time.monotonic() < deadline, "the workers never started"
            time.sleep(0.1)
        assert all(_alive(w) for w in workers)
        assert not _kill_parent(parent, workers, 10), "the killed parent's workers lived on"
    finally:
        _reap(parent, workers)


def test_coop_runs_its_seeds_on_the_shared_pool(monkeypatch):
    """``run_seeds`` with ``workers > 1`` opens :func:`fleetsim.pool.spawn_pool` (here a thread
    pool in its place, and a stand-in run, so that no simulation runs)."""
    from concurrent.futures import ThreadPoolExecutor
    from types import SimpleNamespace

    from fleetsim.coop import runner
    opened = []
    monkeypatch.setattr(runner, "spawn_pool", lambda n: opened.append(n) or ThreadPoolExecutor(n))
    monkeypatch.setattr(runner, "run_coop", lambda scn, detector, fusion, seed, **kw: seed)
    assert runner.run_seeds(SimpleNamespace(name="probe"), "oracle", "ci", [4, 5, 6], workers=2) == [4, 5, 6]
    assert opened == [2]
