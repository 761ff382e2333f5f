"""``fleetsim record``: a dataset recorded with the thesis protocol (manifest + compressed shards)."""
from __future__ import annotations

from fleetsim.cli.arguments import csv_list as _csv
from fleetsim.core.recording import LOCALIZATION_MODES, SCANNER_MODES, VARIANT_NAMES


def cmd_record(args) -> int:
    from fleetsim.data.record import RecordSpec, record
    from fleetsim.sim.episode import Episode
    kw = dict(minutes=args.minutes, seed=args.seed, localization=args.localization, scanner=args.scanner,
              shard_size=args.shard_size)
    if args.variant:
        spec = RecordSpec.of_variant(args.variant, episode=dict(preset=args.preset, room=args.room), **kw)
    else:
        spec = RecordSpec(Episode(args.world, args.room, args.preset, obstacles=tuple(_csv(args.obstacles)),
                                  unmapped_objects=args.unmapped_objects, parked_robots=args.parked_robots), **kw)
    m = record(spec, args.out, progress=not args.no_progress)
    print(f"wrote {m['samples']} samples in {len(m['shards'])} shard(s) to {args.out} "
          f"({m['samples_per_s']:.0f} samples/s)")
    return 0


def add_command(sub) -> None:
    rec = sub.add_parser("record", help="record a dataset (thesis protocol): manifest + compressed shards")
    rec.add_argument("--world", default="machine_room", help="shipped world name or YAML file")
    rec.add_argument("--variant", choices=VARIANT_NAMES,
                     help="a thesis evaluation variant (sets world and objects)")
    rec.add_argument("--minutes", type=float, default=5.0, help="simulated minutes (5 = 3000 samples at 10 Hz)")
    rec.add_argument("--seed", type=int, default=0)
    rec.add_argument("--room", default=None, help="room the robots stay in (default: the world's first)")
    rec.add_argument("--localization", default="ekf", choices=LOCALIZATION_MODES)
    rec.add_argument("--preset", default="thesis", help="simulation preset: thesis (10 Hz), thesis-field (10 Hz + field "
                     "localization errors), thesis-realistic (10 Hz + realism profile + field errors), default, field, "
                     "realistic")
    rec.add_argument("--scanner", default="fused", choices=SCANNER_MODES,
                     help="fused 360 degree scans, or one S300 on a standing ego robot (DYN-STACK data)")
    rec.add_argument("--obstacles", default="", help="moving obstacle types, comma separated")
    rec.add_argument("--unmapped-objects", type=int, default=0)
    rec.add_argument("--parked-robots", type=int, default=0)
    rec.add_argument("--shard-size", type=int, default=500, help="samples per shard")
    rec.add_argument("--out", required=True, help="output directory (new or empty)")
    rec.add_argument("--no-progress", action="store_true")
    rec.set_defaults(func=cmd_record)
