"""Threads that cast a share of each step's sweeps beside the calling thread.

The sweep kernel (:func:`fleetsim.sim.raycast.cast_sweeps`) runs without the GIL, so the
scanners of one step cast on several cores at once: every thread's kernel takes the next
scanner no thread has taken yet from a shared counter (an atomic increment), so a thread
that starts late (a worker waking up) simply casts fewer. Every scanner's beams are
computed exactly as one thread computes them, so results are the same bit for bit for any
thread count. (Dealing the scanners out round-robin instead, part ``k`` of ``n`` casting
scanners ``k, k + n, ...``, left the calling thread spinning ~0.3 ms of its ~0.6 ms part
for the worker's share on this project's VMs.)

The calling thread casts part 0, then *spins* (at most ``SPIN_S``) until the kernels of the
other parts flag that they are done, and only then blocks on the workers' hand-back, which
orders their writes before its reads. On this project's VMs a thread that sleeps even
0.3 ms runs the Python after it ~0.5 ms slower (one process, alternating 100-step repeats:
3.20 -> 3.72 ms per step with a 0.3 ms sleep after each cast, 2.87 ms with a busy-wait), which
ate the whole gain of a plain blocking hand-off.

Beside other busy processes a worker often wakes late: the calling thread then casts every
scanner and still waits for the worker's hand-back (12 ms for a 2 ms step with one busy
process per core, against 1.8 ms on one thread; README.md, "env-speed"). So the pool backs
off: after :data:`STRIKES` calls in a row whose hand-back took longer than the caller's own
share, it casts on the calling thread alone for :data:`BACKOFF_CALLS` calls (doubling each
time the retry fails again, up to :data:`MAX_BACKOFF_CALLS`), then tries the worker again.
The results are the same bit for bit either way.

The count is ``FLEETSIM_SCAN_THREADS`` (a positive integer) if set, else 2 where the
process may use at least two cores, else 1; :func:`set_scan_threads` changes it at run time
(1: all on the calling thread, no worker). Use 1 when simulations already fill the cores
(many environments in separate processes): the benchmark sweeps' worker processes do.
"""
from __future__ import annotations

import os
import queue
import threading
import time

import numpy as np

from fleetsim.core.errors import UsageError

ENV_VAR = "FLEETSIM_SCAN_THREADS"
MIN_SPLIT_BEAMS = 2000   # fewer beams (one robot's two sweeps: 1082) stay on the calling thread
SPIN_S = 0.002           # longest spin for the other parts before blocking (a part takes ~0.7 ms)
STRIKES = 3              # late hand-backs in a row that make the pool back off
BACKOFF_CALLS = 100      # calls on the calling thread alone after the first back-off
MAX_BACKOFF_CALLS = 6400


def _parse(value: str) -> int:
    try:
        n = int(value)
    except ValueError:
        n = 0
    if n < 1:
        raise UsageError(f"{ENV_VAR}={value!r}: must be a positive integer (threads that cast sweeps)")
    return n


def _default_threads() -> int:
    value = os.environ.get(ENV_VAR)
    if value is not None:
        return _parse(value)
    return 2 if len(os.sched_getaffinity(0)) >= 2 else 1


class _Pool:
    """``threads - 1`` daemon workers, each with its own job queue; started on first use,
    and again in a forked child (which has none of its parent's threads)."""

    def __init__(self, threads: int):
        self.threads = threads
        self._pid = None
        self._jobs: list[queue.SimpleQueue] = []
        self._done: queue.SimpleQueue = queue.SimpleQueue()
        self._strikes = 0                 # late hand-backs in a row
        self._solo = 0                    # calls left on the calling thread alone
        self._backoff = BACKOFF_CALLS     # the next back-off's length

    def _start(self) -> None:
        self._pid = os.getpid()
        self._done = queue.SimpleQueue()
        self._jobs = [queue.SimpleQueue() for _ in range(self.threads - 1)]
        for k, jobs in enumerate(self._jobs):
            threading.Thread(target=_work, args=(jobs, self._done), name=f"fleetsim-cast-{k + 1}",
                             daemon=True).start()

    def stop(self) -> None:
        if self._pid == os.getpid():
            for jobs in self._jobs:
                jobs.put(None)
        self._pid, self._jobs = None, []

    def run(self, fn, parts: int) -> None:
        """``fn(k, parts, flag)`` for every ``k < parts`` (``parts <= threads``): part 0 on
        the calling thread, the others on the workers. ``fn`` sets ``flag[0] = 1`` (a
        (1,) int64 array) when its work is done; returns when every part is, raising the
        first error any part raised."""
        flags = np.zeros(max(parts, 1), np.int64)
        if parts > 1 and self._solo > 0:
            self._solo -= 1
            parts = 1
        if parts <= 1:
            fn(0, 1, flags)
            return
        if self._pid != os.getpid():
            self._start()
        for k in range(1, parts):
            self._jobs[k - 1].put((fn, k, parts, flags[k:k + 1]))
        error = None
        t0 = time.perf_counter()
        try:
            fn(0, parts, flags[:1])
        except BaseException as e:
            error = e
        t1 = time.perf_counter()
        others = flags[1:]
        deadline = t1 + SPIN_S
        while not others.all() and time.perf_counter() < deadline:
            pass
        for _ in range(1, parts):
            e = self._done.get()
            error = error or e
        self._judge(time.perf_counter() - t1 > t1 - t0)
        if error is not None:
            raise error

    def _judge(self, late: bool) -> None:
        """Count a late hand-back; back off after :data:`STRIKES` in a row."""
        if not late:
            self._strikes, self._backoff = 0, BACKOFF_CALLS
            return
        self._strikes += 1
        if self._strikes >= STRIKES:
            self._strikes, self._solo = 0, self._backoff
            self._backoff = min(2 * self._backoff, MAX_BACKOFF_CALLS)


def _work(jobs: queue.SimpleQueue, done: queue.SimpleQueue) -> None:
    while True:
        job = jobs.get()
        if job is None:
            return
        fn, part, parts, flag = job
        try:
            fn(part, parts, flag)
            done.put(None)
        except BaseException as e:   # handed to the calling thread, which raises it
            flag[0] = 1
            done.put(e)


_pool = _Pool(_default_threads())


def scan_threads() -> int:
    """Threads that share each step's sweeps."""
    return _pool.threads


def set_scan_threads(n: int) -> None:
    """Cast each step's sweeps on ``n`` threads (1: on the calling thread only)."""
    global _pool
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"set_scan_threads: n must be a positive integer, got {n!r}")
    if int(n) != _pool.threads:
        _pool.stop()
        _pool = _Pool(int(n))


def split_run(fn, items: int, beams: int) -> None:
    """``fn(k, parts, flag)`` over the parts that share ``items`` scanners: one per
    thread, at most one per scanner, and a single part below ``MIN_SPLIT_BEAMS`` beams,
    where a hand-off costs more than it saves."""
    parts = 1 if beams < MIN_SPLIT_BEAMS else min(_pool.threads, items)
    _pool.run(fn, parts)
