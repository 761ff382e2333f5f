"""Progress bars for simulation loops whose first step compiles.

The first step of a process runs most numba kernels for the first time; on a fresh install
they compile then (minutes on a small machine; cached on disk for later runs), so a bar
started before it shows an estimate of hours. :func:`steps` keeps step 0 out of the bar's
estimate and says so while numba compiles (numba's ``numba:compile`` event fires on a
cache miss only, so a warm run prints nothing).
"""
from __future__ import annotations

import sys
import time
from collections.abc import Iterator

from numba.core import event
from tqdm import tqdm


class _CompileNote(event.Listener):
    """A numba event listener that prints one line when the first compilation starts."""

    def __init__(self, desc: str):
        self.desc, self.started = desc, None

    def on_start(self, event) -> None:
        if self.started is None:
            self.started = time.perf_counter()
            tqdm.write(f"{self.desc}: compiling, first run only (numba kernels, cached for the next runs) ...",
                       file=sys.stderr)

    def on_end(self, event) -> None:
        pass


def steps(n: int, desc: str, enabled: bool = True, unit: str = "step") -> Iterator[int]:
    """``range(n)``; when ``enabled``, with a bar that starts after step 0 (so compilation
    does not enter its estimate) and a line while numba compiles."""
    if not enabled or n <= 0:
        yield from range(n)
        return
    note = _CompileNote(desc)
    with event.install_listener("numba:compile", note):
        yield 0
        if note.started is not None:
            tqdm.write(f"{desc}: compiled in {time.perf_counter() - note.started:.0f} s; stepping", file=sys.stderr)
        yield from tqdm(range(1, n), desc=desc, unit=unit, initial=1, total=n)
