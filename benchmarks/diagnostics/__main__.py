"""``python -m fleetsim.benchmarks.diagnostics NAME [ARGS]``: run one diagnostic."""
import sys

from fleetsim.benchmarks.diagnostics import main

sys.exit(main())
