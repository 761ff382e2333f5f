"""Saved ``fleetsim eval --json`` results of robot detectors scored again by the current class-mean
rule (:func:`fleetsim.detector.evaluation.metrics.class_means`), from the per-class counts they keep: for a
change to how precision is pooled over classes, without running the episodes again.

    python -m fleetsim.benchmarks.runner.rescore benchmarks/results/evals/*.json

Each file is rewritten in place, with ``rescored_by`` (the code version that pooled it); its
episodes, counts, timings and matched pairs stay as measured.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from fleetsim.core.errors import UsageError
from fleetsim.detector.evaluation.metrics import class_means

TOP = ("precision", "recall", "ap_0.3", "ap_0.5")     # the class means an eval result keeps at its top


def rescore(result: dict) -> dict:
    """``result`` (a ``fleetsim eval`` result of a robot detector) with every class mean taken again
    from ``details["per_class"]``."""
    details = result.get("details") or {}
    per = details.get("per_class")
    if not per:
        raise UsageError("rescore: not a robot detector's eval result (no details.per_class)")
    keys = ["precision", "recall", "f1"] + sorted({k for row in per.values() for k in row
                                                   if k.startswith(("ap_", "peak_f1_"))})
    means = class_means(per, keys)
    out = {**result, "details": dict(details)}
    for k, v in means.items():
        (out if k in TOP else out["details"])[k] = v
    from fleetsim.benchmarks.runner.sweep import code_version
    out["rescored_by"] = code_version()
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m fleetsim.benchmarks.runner.rescore",
                                     description=__doc__.split("\n\n")[0])
    parser.add_argument("files", nargs="+", type=Path, help="fleetsim eval --json results, rewritten in place")
    paths = parser.parse_args(argv).files
    for path in paths:
        try:
            result = json.loads(path.read_text())
            new = rescore(result)
        except (OSError, json.JSONDecodeError, UsageError) as err:
            print(f"rescore: {path}: {err}", file=sys.stderr)
            return 2
        path.write_text(json.dumps(new, indent=1))
        print(f"{path}: precision {result['precision']:.4f} -> {new['precision']:.4f}, "
              f"stray hypotheses {new['details']['stray_hypotheses'] or 'none'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
