"""What a benchmark ran on: written into every result file."""
from __future__ import annotations

import os
import platform
import time
from importlib import metadata


def machine_info() -> dict:
    cpu = platform.processor()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), cpu)
    except OSError:
        pass
    versions = {}
    for pkg in ("fleetsim", "numpy", "numba", "pymunk", "scipy"):
        try:
            versions[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            versions[pkg] = None
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(),
            "platform": platform.platform(), "versions": versions,
            "date": time.strftime("%Y-%m-%dT%H:%M:%S%z")}


def median_rate(fn, count_per_call: int, calls: int, repeats: int) -> float:
    """Median over ``repeats`` of (items per second) for ``calls`` calls of ``fn``."""
    rates = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        rates.append(count_per_call * calls / (time.perf_counter() - t0))
    rates.sort()
    return rates[len(rates) // 2]
