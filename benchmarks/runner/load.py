"""A competing load that a timing study starts and stops itself.

:func:`competing_load` runs one busy process per core this process may use (a Python loop
that never sleeps, at the caller's own priority: not niced), so a study can time the same
work alone and beside such a load in one run, with the thread settings the library uses by
default — the shared workstation or CI runner the figures must survive. On a machine that
is shared already, a process' share of the cores caps that ratio whatever the code does:
:func:`reference_ratio` measures the cap in the same run.
"""
from __future__ import annotations

import os
import subprocess
import sys
import time
from contextlib import contextmanager

# -S: no site import, so a spinner starts in milliseconds; it says it spins before it does.
_SPIN = "import sys\nsys.stdout.write('spinning\\n')\nsys.stdout.flush()\nwhile True:\n    pass\n"


def cores() -> int:
    """Cores this process may run on."""
    return len(os.sched_getaffinity(0))


@contextmanager
def competing_load(processes: int | None = None):
    """Inside the block, ``processes`` (default :func:`cores`) busy processes run; yields
    their number. They are killed on leaving, whatever happened inside."""
    n = cores() if processes is None else processes
    spinners = []
    try:
        for _ in range(n):
            spinners.append(subprocess.Popen([sys.executable, "-S", "-c", _SPIN], stdout=subprocess.PIPE,
                                             stdin=subprocess.DEVNULL))
        for p in spinners:
            p.stdout.readline()
        yield n
    finally:
        for p in spinners:
            p.kill()
        for p in spinners:
            p.wait()
            p.stdout.close()


def _loop_rate(n: int = 1_000_000) -> float:
    """Passes per second of a plain Python loop (one thread, no memory traffic)."""
    t0 = time.perf_counter()
    s = 0
    for i in range(n):
        s += i
    return 1.0 / (time.perf_counter() - t0)


def reference_ratio(repeats: int = 3) -> float:
    """Loaded / alone rate of a plain single-threaded loop beside :func:`competing_load`
    (median of ``repeats`` alternating pairs): the share of a core one process gets on
    this machine now, the ceiling of any study's loaded / alone ratio in the same run."""
    alone, loaded = [], []
    for _ in range(repeats):
        alone.append(_loop_rate())
        with competing_load():
            loaded.append(_loop_rate())
    alone.sort()
    loaded.sort()
    return loaded[len(loaded) // 2] / alone[len(alone) // 2]
