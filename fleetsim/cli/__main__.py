"""``python -m fleetsim.cli``: the ``fleetsim`` command."""
import sys

from fleetsim.cli import main

sys.exit(main())
