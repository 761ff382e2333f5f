"""fleetsim: heterogeneous robot fleets with S300-style 2D LIDAR, odometry and detectors.

``import fleetsim`` stays light: the simulator (numba, pymunk, scipy) loads on first use of
``fleetsim.World`` and its siblings, torch and the detector only when asked for, so the
``fleetsim`` command answers ``--help`` and a wrong argument at once.
"""
from __future__ import annotations

from localization.lazy import lazy_exports

__version__ = "0.1.0"

# public name -> the module that defines it, imported on first access (PEP 562)
_LAZY = {"World": "world", "RobotObservation": "world", "SimConfig": "config", "preset": "config",
         "PRESETS": "config", "ROBOT_TYPES": "catalogue", "OBSTACLE_TYPES": "catalogue"}

__getattr__, __dir__ = lazy_exports(__name__, _LAZY)


from .envs import register_envs  # noqa: E402

register_envs()

__all__ = ["World", "RobotObservation", "SimConfig", "preset", "PRESETS", "ROBOT_TYPES",
           "OBSTACLE_TYPES", "__version__"]
