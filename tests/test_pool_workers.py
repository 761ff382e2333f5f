"""A sweep killed hard (kill -9 of its process) leaves no pool workers behind, and its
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
        parent.send_signal(signal.SIGKILL)
        parent.wait()
        deadline = time.monotonic() + 5
        while any(_alive(c) for c in children) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not [c for c in children if _alive(c)], "processes of the killed sweep lived on"
        (tmp_path / "release").touch()                  # the re-run resumes: cell 0 is not run again
        subprocess.run(command, env=env, check=True, timeout=120)
        assert json.loads((tmp_path / "result.json").read_text()) == [{"i": 0}, {"i": 1}, {"i": 2}]
        assert (tmp_path / "runs-0").read_text() == "run\n"
    finally:
        for c in children:
            if _alive(c):
                os.kill(c, signal.SIGKILL)
        if parent.poll() is None:
            parent.kill()
