"""``fleetsim run``: simulate a fleet; write the pose log, the manifest, a picture and an animation."""
from __future__ import annotations

import json

from fleetsim.core.errors import UsageError
from fleetsim.core.recording import POSE_SOURCES
from fleetsim.cli.arguments import csv_list as _csv


def cmd_run(args) -> int:
    from fleetsim.sim.config import preset
    from fleetsim.data.fleet_run import run_fleet
    from fleetsim.sim.world import World
    if args.format == "mp4" and not args.no_gif:
        from fleetsim.render.video import require_video
        try:
            require_video()
        except ImportError as err:
            raise UsageError(str(err)) from None
    world = World(args.world, _csv(args.fleet), preset(args.preset), obstacles=_csv(args.obstacles),
                  unmapped_objects=args.unmapped_objects, parked_robots=args.parked_robots,
                  room=args.room, localization=args.localization, seed=args.seed)
    summary = run_fleet(world, args.seconds, args.out, progress=not args.no_progress, gif=not args.no_gif,
                        gif_every=args.gif_every, record_scans=args.record_scans, video_format=args.format)
    print(f"wrote {args.out}/poses.csv, manifest.json, final.png" + ("" if args.no_gif else f", run.{args.format}")
          + (", scans.npz" if args.record_scans else ""))
    print(json.dumps({"goals_reached": summary["goals_reached"]}))
    return 0


def add_command(sub) -> None:
    r = sub.add_parser("run", help="simulate a fleet; write poses.csv, manifest.json and final.png")
    r.add_argument("--world", default="warehouse", help="shipped world name or YAML file (default warehouse)")
    r.add_argument("--fleet", default="cob,raw,cob,raw,agv", help="robot types, comma separated")
    r.add_argument("--obstacles", default="person,person,cart", help="moving obstacle types, comma separated")
    r.add_argument("--unmapped-objects", type=int, default=0, help="static objects missing from the map")
    r.add_argument("--parked-robots", type=int, default=0, help="robots that never move")
    r.add_argument("--room", default=None, help="confine the fleet to this room")
    r.add_argument("--seconds", type=float, default=60.0, help="simulated seconds (default 60)")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--preset", default="default", help="simulation preset: default, thesis, field, thesis-field, "
                   "realistic, thesis-realistic")
    r.add_argument("--out", default="runs/latest", help="output directory")
    r.add_argument("--localization", default="ekf", choices=POSE_SOURCES,
                   help="pose source: each robot's EKF (default), ground truth, or dead reckoning (odometry + gyro)")
    r.add_argument("--no-gif", action="store_true", help="write no animation (run.gif / run.mp4)")
    r.add_argument("--gif-every", type=int, default=5, help="one animation frame every N steps (default 5)")
    r.add_argument("--format", default="gif", choices=["gif", "mp4"],
                   help="animation format: run.gif (default) or run.mp4 (H.264; optional extra: pip install "
                   "fleetsim[video])")
    r.add_argument("--no-progress", action="store_true", help="no progress bar")
    r.add_argument("--record-scans", action="store_true", help="also keep every robot's raw scans (scans.npz, "
                   "for fleetsim export-bag)")
    r.set_defaults(func=cmd_run)
