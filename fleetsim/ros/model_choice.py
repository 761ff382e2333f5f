"""Which detector ``fleetsim detect`` runs on a bag, and the checks of a model against the
other arguments that need neither the bag nor the weights (light: the CLI runs them before
the heavy imports)."""
from __future__ import annotations

from fleetsim.core.errors import UsageError

DEFAULT_MODEL = "cls-points"   # the shipped detector, where a map is known
NO_MAP_MODEL = "geom"          # the default where no map is
MAP_MODELS = ("cls-points", "geom")   # the models that read the static map


def check_model(model: str | None, weights: str, map_given: bool, has_pose: bool) -> None:
    """The checks of ``model`` against the other arguments that need no bag and no weights
    (``has_pose``: a pose topic or tf gives the robot's map pose)."""
    if model == "geom" and weights != "shipped":
        raise UsageError(f"--weights {weights}: geom is the classical detector and reads no weights")
    if model is not None and map_given and model not in MAP_MODELS:
        raise UsageError(f"--map: {model} reads no map ({' and '.join(MAP_MODELS)} do)")
    if not has_pose and (model == "cls-points" or (model == "geom" and map_given)):
        raise UsageError(f"detect --model {model} with a map needs the robot's map pose (--pose-topic or --tf): "
                         "the map is cropped at it")


def choose_model(model: str | None, grid, has_pose: bool) -> tuple[str, bool, str]:
    """The model to run, whether it reads the map, and a line saying why: ``model`` as given
    (with the map where it reads one), else :data:`DEFAULT_MODEL` where the map and the
    robot's pose are known and :data:`NO_MAP_MODEL` without a map where they are not."""
    if model is not None:
        reads = model in MAP_MODELS and grid is not None and has_pose
        unused = " without the map: no map pose (--pose-topic or --tf) to place it at" if (
            model in MAP_MODELS and grid is not None and not has_pose) else ""
        used = " with the robot's map" if reads else unused
        return model, reads, f"detect: {model} (--model){used}"
    if grid is not None and has_pose:
        return DEFAULT_MODEL, True, f"detect: {DEFAULT_MODEL}, the shipped detector, with the robot's map"
    missing = ("no map (--map, or a nav_msgs/OccupancyGrid topic in the bag)" if grid is None
               else "no map pose (--pose-topic or --tf) to place the map at")
    return NO_MAP_MODEL, False, (f"detect: {missing}: {NO_MAP_MODEL} without a map instead of {DEFAULT_MODEL}, "
                                 "which needs one")
