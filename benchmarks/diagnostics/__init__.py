"""The diagnostics under one name: each answers one question about a shipped detector.

    python -m fleetsim.benchmarks.diagnostics --list
    python -m fleetsim.benchmarks.diagnostics class-confusion [WEIGHTS] [--frames N] [--threshold T] [--json PATH]
    python -m fleetsim.benchmarks.diagnostics dyn-false-positives [--model dyn-lstm|dyn-map] [--world W]
                                                   [--seeds S1,S2] [--minutes M] [--json PATH]
    python -m fleetsim.benchmarks.diagnostics points-settings [WEIGHTS] [--world W] [--seeds S1,S2]
                                                   [--minutes M] [--json PATH]
    python -m fleetsim.benchmarks.diagnostics points-errors [WEIGHTS] [--world W] [--seeds S1,S2]
                                                   [--minutes M] [--json PATH]

Unlike the studies of :data:`fleetsim.benchmarks.STUDIES` they are not part of the suite and keep no
results under ``benchmarks/results/``; each is deterministic for a given weights file and
seeds. The arguments after the name go to the diagnostic's own ``main``.
"""
from __future__ import annotations

import importlib
import sys

DIAGNOSTICS = {
    "class-confusion": "fleetsim.benchmarks.diagnostics.class_confusion",
    "dyn-false-positives": "fleetsim.benchmarks.diagnostics.dyn_false_positives",
    "points-settings": "fleetsim.benchmarks.diagnostics.points_settings",
    "points-errors": "fleetsim.benchmarks.diagnostics.points_errors",
}


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0] in ("--list", "-h", "--help"):
        print("\n".join(DIAGNOSTICS) if argv[:1] == ["--list"] else __doc__)
        return 0
    name, rest = argv[0], argv[1:]
    if name not in DIAGNOSTICS:
        print(f"fleetsim.benchmarks.diagnostics: unknown diagnostic {name!r}; diagnostics: {', '.join(DIAGNOSTICS)}",
              file=sys.stderr)
        return 2
    return importlib.import_module(DIAGNOSTICS[name]).main(rest)

