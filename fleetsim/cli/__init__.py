"""The ``fleetsim`` command.

    fleetsim run --world warehouse --seconds 60 --out runs/warehouse
    fleetsim worlds list | show NAME | export-map NAME --out MAP.yaml | import-ros-map MAP.yaml --out WORLD.yaml
    fleetsim export-bag RUN --format ros2-mcap --out BAG   |   fleetsim detect --bag BAG --scan-topics T1,T2 --out H.json
    fleetsim generate --theme office --seed 3 --out office.yaml
    fleetsim bench STUDY [--quick] [--json PATH] [--out [DIR]] [--ray ADDRESS|auto|local]   |   fleetsim bench --list
    fleetsim bench all [--quick] [--out DIR]      (every study, timed: DIR/suite.json)
    fleetsim bench report [--check]               (docs/results.md and README's headline from benchmarks/results/)

A wrong argument, name or file (:class:`fleetsim.core.errors.UsageError`) prints one line and
exits with status 2, as argparse does; any other exception is a bug and keeps its traceback
(exit status 1).
"""
from __future__ import annotations

import argparse
import sys

from fleetsim.core.errors import UsageError
from fleetsim.cli import arguments, bench, coop, evaluate, generate, record, ros, run, train, worlds

# one module per subcommand, in the order of ``fleetsim --help``
COMMANDS = (run, record, worlds, generate, bench, train, evaluate, coop)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="fleetsim", description="Simulate heterogeneous robot fleets with "
                                "S300-style LIDAR; generate worlds; run benchmarks.")
    sub = p.add_subparsers(dest="command", required=True)
    for command in COMMANDS:
        command.add_command(sub)
    ros.add_commands(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    """Run one command; 2 for a :class:`UsageError` (reported in one line), else its own status."""
    args = build_parser().parse_args(argv)
    try:
        arguments.check(args)                  # before the simulator and torch load
        return args.func(args)
    except UsageError as err:
        print(f"fleetsim {args.command}: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
