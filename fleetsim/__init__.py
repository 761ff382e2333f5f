"""fleetsim: heterogeneous robot fleets with S300-style 2D LIDAR, odometry and detectors.

``import fleetsim`` stays light: the simulator (numba, pymunk, scipy) loads on first use of
``fleetsim.World`` and its siblings, torch and the detector only when asked for, so the
``fleetsim`` command answers ``--help`` and a wrong argument at once.
"""
from __future__ import annotations

import sys
from importlib.machinery import ModuleSpec, PathFinder
from pathlib import Path

# The repository keeps four packages at its top (detector/, localization/, worlds/, benchmarks/);
# they are subpackages of this one, ``fleetsim.detector`` and so on, never top-level names, so a
# user's own ``worlds/`` folder cannot shadow them. A wheel copies them under fleetsim/
# (pyproject.toml's package-dir); in a source checkout (the editable install, or the checkout on
# PYTHONPATH) this finder reads them from the folders beside this package.
SUBPACKAGE_DIRS = ("detector", "localization", "worlds", "benchmarks")


class _CheckoutFinder:
    """Finds ``fleetsim.<name>`` for the names of :data:`SUBPACKAGE_DIRS` in ``root``."""

    def __init__(self, root: Path):
        self.root = root

    def find_spec(self, fullname: str, path=None, target=None) -> ModuleSpec | None:
        parent, _, name = fullname.rpartition(".")
        if parent != __name__ or name not in SUBPACKAGE_DIRS:
            return None
        return PathFinder.find_spec(fullname, [str(self.root)])


def _install_checkout_finder() -> None:
    here = Path(__file__).resolve().parent
    root = here.parent
    if (here / "detector").is_dir() or not (root / "pyproject.toml").is_file():
        return                                       # an installed wheel: the packages are inside
    if not any(isinstance(f, _CheckoutFinder) and f.root == root for f in sys.meta_path):
        sys.meta_path.insert(0, _CheckoutFinder(root))


_install_checkout_finder()

from fleetsim.localization.lazy import lazy_exports  # noqa: E402

__version__ = "0.1.0"

# public name -> the module that defines it, imported on first access (PEP 562)
_LAZY = {"World": "sim.world", "RobotObservation": "sim.observation", "SimConfig": "sim.config", "preset": "sim.config",
         "PRESETS": "sim.config", "ROBOT_TYPES": "sim.movers", "OBSTACLE_TYPES": "sim.movers"}

__getattr__, __dir__ = lazy_exports(__name__, _LAZY)


from fleetsim.envs import register_envs  # noqa: E402

register_envs()

__all__ = ["World", "RobotObservation", "SimConfig", "preset", "PRESETS", "ROBOT_TYPES",
           "OBSTACLE_TYPES", "__version__"]
