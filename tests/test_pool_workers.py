"""A sweep killed hard (kill -9 of its process) leaves no pool workers behind."""
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

SLOW_CELL = textwrap.dedent("""
    import os, time
    from pathlib import Path

    def cell(p):
        Path(p["dir"], f"worker-{p['i']}").write_text(str(os.getpid()))
        time.sleep(120)
        return {}
""")

SWEEP = textwrap.dedent("""
    import sys
    from benchmarks.sweep import Sweep, run_sweep

    if __name__ == "__main__":
        cells = tuple({"i": i, "dir": sys.argv[1]} for i in range(2))
        run_sweep(Sweep("orphans", "slow_cell:cell", cells), "pool", 2, None, progress=False)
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
    parent = subprocess.Popen([sys.executable, str(tmp_path / "sweep.py"), str(tmp_path)], env=env)
    children = []
    try:
        deadline = time.monotonic() + 120
        while len(list(tmp_path.glob("worker-*"))) < 2:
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
    finally:
        for c in children:
            if _alive(c):
                os.kill(c, signal.SIGKILL)
        if parent.poll() is None:
            parent.kill()
