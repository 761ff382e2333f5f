"""The command line of the diagnostics that score CLS-POINTS on episodes: a weights file and
the episodes of ``fleetsim eval`` (a world, seeds, minutes), plus ``--json``."""
from __future__ import annotations

import argparse
import json

from fleetsim.benchmarks.runner.report import NONE
from fleetsim.seeds import parse_seeds


def parser(name: str, doc: str) -> argparse.ArgumentParser:
    """``python -m fleetsim.benchmarks.diagnostics NAME [WEIGHTS] [--world W] [--seeds S1,S2]
    [--minutes M] [--json PATH]``, defaulting to the validation episodes (the lab, seeds
    3000–3001, 1.5 min); ``doc``'s first line describes it."""
    ap = argparse.ArgumentParser(prog=f"python -m fleetsim.benchmarks.diagnostics {name}",
                                 description=doc.split("\n")[0])
    ap.add_argument("weights", nargs="?", default="shipped")
    ap.add_argument("--world", default="lab")
    ap.add_argument("--seeds", type=parse_seeds, default=[3000, 3001],
                    help="seeds: 3000,3001 or 3000-3003, as fleetsim eval takes them (default 3000,3001)")
    ap.add_argument("--minutes", type=float, default=1.5)
    ap.add_argument("--json", help="write the result here")
    return ap


def parse(ap: argparse.ArgumentParser, argv) -> tuple[argparse.Namespace, list[int]]:
    """The parsed arguments and the seeds; a bad ``--seeds`` or ``--minutes`` exits with its name."""
    args = ap.parse_args(argv)
    if not args.minutes > 0:
        ap.error(f"--minutes must be > 0, got {args.minutes}")
    return args, args.seeds


def write(args: argparse.Namespace, out: dict) -> None:
    """``out`` as indented JSON to ``--json``, when given."""
    if args.json:
        with open(args.json, "w") as f:
            f.write(json.dumps(out, indent=1) + "\n")


def figure(v, digits: int = 4) -> str:
    """``v`` to ``digits`` places; a dash where it is undefined (None: no hypotheses or no matches)."""
    return NONE if v is None else f"{v:.{digits}f}"
