"""fleetsim: heterogeneous robot fleets with S300-style 2D LIDAR, odometry and detectors.

``import fleetsim`` stays light: torch and the detector load only when asked for.
"""
__version__ = "0.1.0"

from .catalogue import OBSTACLE_TYPES, ROBOT_TYPES  # noqa: E402
from .config import PRESETS, SimConfig, preset  # noqa: E402
from .world import RobotObservation, World  # noqa: E402
from .envs import register_envs  # noqa: E402

register_envs()

__all__ = ["World", "RobotObservation", "SimConfig", "preset", "PRESETS", "ROBOT_TYPES",
           "OBSTACLE_TYPES", "__version__"]
