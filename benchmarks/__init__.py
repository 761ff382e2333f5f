"""Benchmark studies, one module each, run by ``fleetsim bench STUDY``.

Every study exposes ``run(quick: bool) -> dict`` (the JSON summary), ``table(result) -> str``
and a docstring that says what it measures. A study on the sweep runner also has ``STUDY``
(:class:`fleetsim.benchmarks.suite.Study`) and its configuration ``benchmarks/<name>.yaml``;
``fleetsim bench`` runs its cells on a process pool or on Ray, resumably, and writes JSON,
Markdown and PNG (:mod:`fleetsim.benchmarks.suite`). Studies import lazily so ``fleetsim --help``
stays fast.
"""
from __future__ import annotations

import importlib

STUDIES = {
    "sim-speed": "fleetsim.benchmarks.sim_speed",
    "localization": "fleetsim.benchmarks.localization",
    "env-speed": "fleetsim.benchmarks.env_speed",
    "gridmap": "fleetsim.benchmarks.gridmap",
    "coop": "fleetsim.benchmarks.coop",
    "geom": "fleetsim.benchmarks.geom_baseline",
    "noise-sweep": "fleetsim.benchmarks.noise_sweep",
    "detector-speed": "fleetsim.benchmarks.detector_speed",
    "detection": "fleetsim.benchmarks.detection",
    "generalization": "fleetsim.benchmarks.generalization",
    "localization-uncertainty": "fleetsim.benchmarks.localization_uncertainty",
    "distance-shape": "fleetsim.benchmarks.distance_shape",
    "preprocessing": "fleetsim.benchmarks.preprocessing",
    "architecture": "fleetsim.benchmarks.architecture",
    "sim2real": "fleetsim.benchmarks.sim2real",
    "soak": "fleetsim.benchmarks.soak",
}

# Studies whose quick configuration is still too long for the quick suite (`bench all --quick`).
QUICK_SUITE_SKIPS = {"soak": "its quick run is >= 100k steps (minutes); run `fleetsim bench soak --quick`"}


def check_name(name: str) -> str:
    """``name`` if it is a study, else a ``ValueError`` that lists them (imports nothing)."""
    if name not in STUDIES:
        raise ValueError(f"unknown study {name!r}; studies: {', '.join(STUDIES)}")
    return name


def study(name: str):
    return importlib.import_module(STUDIES[check_name(name)])
