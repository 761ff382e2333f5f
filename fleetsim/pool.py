"""The process pool of every multi-process run (``fleetsim coop --workers``, the benchmark
sweeps): spawned workers that end with the process that opened the pool.

Spawned, not forked: a worker starts from a fresh interpreter, with no forked copies of the
parent's threads (numba, torch, Ray) or open state. A worker must not outlive its parent:
killed by ``kill -9`` or the out-of-memory killer, the parent cannot shut its pool down, and
its workers would live on, reparented, finishing work nobody collects. :func:`exit_with_parent`,
the pool's initializer, ends them.
"""
from __future__ import annotations

import ctypes
import multiprocessing
import os
import signal
import sys
import threading
import time
from concurrent.futures import ProcessPoolExecutor

PR_SET_PDEATHSIG = 1                # <linux/prctl.h>


def spawn_pool(workers: int) -> ProcessPoolExecutor:
    """A pool of ``workers`` spawned processes, each of which exits when this process dies."""
    return ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"),
                               initializer=exit_with_parent, initargs=(os.getpid(),))


def exit_with_parent(parent_pid: int, poll_s: float = 0.5) -> None:
    """Make this pool worker end when the process ``parent_pid`` that opened the pool dies,
    however it dies (``kill -9`` included), instead of living on reparented: on Linux the
    kernel sends it SIGKILL (``prctl(PR_SET_PDEATHSIG)``); everywhere, a daemon thread
    checks ``os.getppid()`` every ``poll_s`` seconds and exits the process when it changes.
    The parent keeps what finished (a sweep stores each cell), so nothing collected is lost."""
    if sys.platform.startswith("linux"):
        try:
            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
        except (OSError, AttributeError):
            pass                                    # the watcher below still covers it
    if os.getppid() != parent_pid:                  # the parent died before the signal was armed
        os._exit(1)

    def watch():
        while os.getppid() == parent_pid:
            time.sleep(poll_s)
        os._exit(1)
    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()
