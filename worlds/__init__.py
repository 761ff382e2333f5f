"""World descriptions: the YAML map format, the shipped worlds and the room generator.

Depends on nothing else of fleetsim's (docs/design.md). ``load("warehouse")`` loads a shipped
world by name; ``load("path/to/world.yaml")`` loads a file.
"""
from __future__ import annotations

from pathlib import Path

from fleetsim.worlds.spec import (Box, Circle, MapError, Polygon, Room, Spawn, Wall, WorldSpec,
                   load_world_file, world_from_dict)

DATA_DIR = Path(__file__).parent / "data"


def available() -> list[str]:
    """Names of the shipped worlds."""
    return sorted(p.stem for p in DATA_DIR.glob("*.yaml"))


def load(name_or_path: str | Path) -> WorldSpec:
    """A shipped world by name, or a world file by path."""
    path = Path(name_or_path)
    if path.suffix in (".yaml", ".yml") or path.exists():
        return load_world_file(path)
    if str(name_or_path) in available():
        return load_world_file(DATA_DIR / f"{name_or_path}.yaml")
    raise MapError(f"unknown world {str(name_or_path)!r}; shipped worlds: {', '.join(available())} "
                   "(or give a path to a .yaml world file)")


__all__ = ["Box", "Circle", "MapError", "Polygon", "Room", "Spawn", "Wall", "WorldSpec",
           "available", "load", "load_world_file", "world_from_dict", "DATA_DIR"]
