"""Benchmark studies (:mod:`.studies`, one module each, run by ``fleetsim bench STUDY``), the runner
they share (:mod:`.runner`) and the diagnostics (:mod:`.diagnostics`).

Every study exposes ``run(quick: bool) -> dict`` (the JSON summary), ``table(result) -> str``
and a docstring that says what it measures. A study on the sweep runner also has ``STUDY``
(:class:`fleetsim.benchmarks.runner.suite.Study`) and its configuration ``benchmarks/studies/<name>.yaml``;
``fleetsim bench`` runs its cells on a process pool or on Ray, resumably, and writes JSON,
Markdown and PNG (:mod:`fleetsim.benchmarks.runner.suite`). Studies import lazily so ``fleetsim --help``
stays fast.
"""
from __future__ import annotations

import importlib

from fleetsim.core.errors import UnknownName

STUDIES = {
    "sim-speed": "fleetsim.benchmarks.studies.sim_speed",
    "localization": "fleetsim.benchmarks.studies.localization",
    "env-speed": "fleetsim.benchmarks.studies.env_speed",
    "gridmap": "fleetsim.benchmarks.studies.gridmap",
    "coop": "fleetsim.benchmarks.studies.coop",
    "geom": "fleetsim.benchmarks.studies.geom_baseline",
    "noise-sweep": "fleetsim.benchmarks.studies.noise_sweep",
    "detector-speed": "fleetsim.benchmarks.studies.detector_speed",
    "detection": "fleetsim.benchmarks.studies.detection",
    "generalization": "fleetsim.benchmarks.studies.generalization",
    "localization-uncertainty": "fleetsim.benchmarks.studies.localization_uncertainty",
    "distance-shape": "fleetsim.benchmarks.studies.distance_shape",
    "preprocessing": "fleetsim.benchmarks.studies.preprocessing",
    "architecture": "fleetsim.benchmarks.studies.architecture",
    "sim2real": "fleetsim.benchmarks.studies.sim2real",
    "soak": "fleetsim.benchmarks.studies.soak",
    "fleet-scale": "fleetsim.benchmarks.studies.fleet_scale",
}

# Studies whose quick configuration is still too long for the quick suite (`bench all --quick`).
QUICK_SUITE_SKIPS = {"soak": "its quick run is >= 100k steps (minutes); run `fleetsim bench soak --quick`"}


def check_name(name: str) -> str:
    """``name`` if it is a study, else a ``ValueError`` that lists them (imports nothing)."""
    if name not in STUDIES:
        raise UnknownName(f"unknown study {name!r}; studies: {', '.join(STUDIES)}")
    return name


def study(name: str):
    return importlib.import_module(STUDIES[check_name(name)])
