"""The competing load of the timing studies: one busy process per core, gone afterwards."""
import os
import time
from pathlib import Path

from fleetsim.benchmarks.runner.load import competing_load, cores, reference_ratio


def _children() -> dict[int, float]:
    """This process' child processes: pid -> CPU seconds so far."""
    out = {}
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == os.getpid() and fields[0] != "Z":
            out[int(stat.parent.name)] = (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    return out


def test_the_load_spins_one_process_per_core_and_stops():
    before = set(_children())
    with competing_load() as n:
        assert n == cores() == len(os.sched_getaffinity(0))
        start = {p: t for p, t in _children().items() if p not in before}
        time.sleep(0.5)
        spent = {p: t - start[p] for p, t in _children().items() if p in start}
    assert len(start) == n and all(t > 0.05 for t in spent.values()), spent
    assert not set(start) & set(_children())


def test_the_load_is_stopped_when_the_block_fails():
    before = set(_children())
    try:
        with competing_load(1):
            raise RuntimeError("inside")
    except RuntimeError:
        pass
    assert set(_children()) <= before


def test_the_reference_ratio_is_a_share():
    assert 0 < reference_ratio(1) < 1.5
