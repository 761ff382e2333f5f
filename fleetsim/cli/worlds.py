"""``fleetsim worlds``: list, show or export the shipped worlds; import a ROS map."""
from __future__ import annotations

from pathlib import Path

from fleetsim.core.errors import UsageError


def cmd_worlds(args) -> int:
    from fleetsim import worlds
    if args.action == "list":
        print("\n".join(worlds.available()))
        return 0
    if not args.name:
        raise UsageError("give a world name or file")
    if args.action == "import-ros-map":
        from fleetsim.worlds.ros_map import import_ros_map
        spec = import_ros_map(args.name)
        out = spec.save(args.out or f"{spec.name}.yaml")
        print(f"wrote {out} ({len(spec.obstacles)} boxes, {len(spec.rooms)} room(s))")
        return 0
    spec = worlds.load(args.name)
    if args.action == "show":
        from fleetsim.render.pictures import world_png
        out = Path(args.out or f"{spec.name}.png")
        world_png(spec, out)
        print(f"wrote {out}")
    else:
        from fleetsim.worlds.raster import rasterize, save_ros_map
        out = Path(args.out or f"{spec.name}_map.yaml")
        y, p = save_ros_map(rasterize(spec, args.resolution), out)
        print(f"wrote {y} and {p}")
    return 0


def add_command(sub) -> None:
    w = sub.add_parser("worlds", help="list, show or export shipped worlds; import a ROS map")
    w.add_argument("action", choices=["list", "show", "export-map", "import-ros-map"])
    w.add_argument("name", nargs="?", help="world name or YAML file (import-ros-map: a map_server YAML)")
    w.add_argument("--out", help="output file (PNG for show, map YAML for export-map, world YAML for import-ros-map)")
    w.add_argument("--resolution", type=float, default=0.05, help="export-map cell size (m)")
    w.set_defaults(func=cmd_worlds)
