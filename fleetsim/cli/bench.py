"""``fleetsim bench``: a benchmark study, every study (``all``) or the results pages (``report``)."""
from __future__ import annotations

import json
from pathlib import Path

from fleetsim.core.errors import UsageError


def cmd_bench(args) -> int:
    from fleetsim import benchmarks
    if args.list or not args.study:
        print("\n".join(benchmarks.STUDIES))
        return 0
    if args.study == "report":
        return _bench_report(args.check)
    from fleetsim.benchmarks.runner.suite import check_preset, default_out, resummarize, run_all, run_named
    if args.study == "all":
        if args.resummarize:
            raise UsageError("--resummarize applies to one study's saved run, not to 'all'")
        if args.config or args.preset:
            raise UsageError("--config and --preset set one study's configuration; 'all' runs each study on its own "
                             "YAML")
        suite = run_all(args.quick, args.out or None, args.ray, args.workers, args.fresh, not args.no_progress)
        if args.json:
            Path(args.json).parent.mkdir(parents=True, exist_ok=True)
            Path(args.json).write_text(json.dumps(suite, indent=2))
        failed = [r["study"] for r in suite["studies"] if r["status"] != "ok"]
        print(f"suite: {len(suite['studies']) - len(failed)}/{len(suite['studies'])} studies ok in "
              f"{suite['total_seconds'] / 60:.1f} min" + (f"; failed: {', '.join(failed)}" if failed else ""))
        return 1 if failed else 0
    if args.preset is not None:
        check_preset(args.preset)              # before the study's module loads the simulator
    out = None if args.out is None else (Path(args.out) if args.out else default_out(args.study))
    if args.resummarize:
        res = resummarize(args.study, out or default_out(args.study))
        print(res.markdown)
        print(f"wrote {', '.join(str(p) for p in res.written)}")
        return 0
    try:
        res = run_named(args.study, quick=args.quick, out=out, ray=args.ray, workers=args.workers, fresh=args.fresh,
                        progress=not args.no_progress, config=args.config, preset=args.preset)
    except ImportError as err:                 # an optional extra (ray) is missing
        raise UsageError(str(err)) from None
    print(res.markdown)
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(res.summary, indent=2))
        print(f"wrote {args.json}")
    if res.written:
        print(f"wrote {', '.join(str(p) for p in res.written)}")
    return 0


def _bench_report(check: bool) -> int:
    from fleetsim.core.provenance import checkout_root
    if checkout_root() is None:
        raise UsageError("bench report writes the repository's results pages: run it from a checkout of fleetsim")
    from fleetsim.benchmarks.runner.results_page import ROOT, write_report
    stale = write_report(check=check)
    names = ", ".join(str(p.relative_to(ROOT)) for p in stale)
    if check:
        print(f"out of date: {names}" if stale else "docs/results.md, README.md and the study pages are up to date")
        return 1 if stale else 0
    print(f"wrote {names}" if stale else "nothing to write: every generated file is up to date")
    return 0


def add_command(sub) -> None:
    b = sub.add_parser("bench", help="run a benchmark study (configuration: benchmarks/studies/STUDY.yaml)")
    b.add_argument("study", nargs="?", help="study name (see --list), or 'all': every study in turn, timed, "
                   "each into DIR/STUDY/, the timings into DIR/suite.json (DIR: --out, "
                   "default benchmarks/results); or 'report': render docs/results.md, each "
                   "benchmarks/results/STUDY/results.md and README's headline table from the result files")
    b.add_argument("--list", action="store_true", help="list the studies")
    b.add_argument("--quick", action="store_true", help="tiny configuration for smoke tests (the YAML's quick section)")
    b.add_argument("--json", help="write the summary JSON here")
    b.add_argument("--out", nargs="?", const="", metavar="DIR",
                   help="write results.json (raw cells, machine, versions), results.md and PNG plots to DIR "
                   "(default benchmarks/results/STUDY/ of the checkout); finished cells are kept in DIR/cells and not "
                   "recomputed")
    b.add_argument("--ray", metavar="ADDRESS", help="run the cells on Ray: a cluster address, 'auto' (the running "
                   "cluster) or 'local' (start a local instance); optional extra: pip install fleetsim[ray]")
    b.add_argument("--config", metavar="YAML", help="the study's configuration (default benchmarks/studies/STUDY.yaml)")
    b.add_argument("--preset", metavar="NAME", help="simulator preset of the study's runs (studies that take one: "
                   "localization, localization-uncertainty, noise-sweep, coop), e.g. field")
    b.add_argument("--workers", type=int, help="local worker processes (default: one per CPU core)")
    b.add_argument("--fresh", action="store_true", help="recompute cells even if a finished result is stored")
    b.add_argument("--resummarize", action="store_true", help="summarize the cells saved in DIR/results.json "
                   "(--out, default benchmarks/results/STUDY) again with the current code, running none: after a "
                   "change to how the study pools or scores its cells")
    b.add_argument("--no-progress", action="store_true", help="no progress bar")
    b.add_argument("--check", action="store_true", help="with 'report': write nothing, list the generated files "
                   "that are out of date and exit 1 if there are any")
    b.set_defaults(func=cmd_bench)
