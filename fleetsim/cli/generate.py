"""``fleetsim generate``: a procedural world to YAML + PNG."""
from __future__ import annotations

import argparse
from pathlib import Path


def _size(text: str) -> tuple[float, float]:
    try:
        w, h = (float(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 20x15 (metres), got {text!r}") from None
    return w, h


def cmd_generate(args) -> int:
    from fleetsim.worlds.generator import generate
    spec = generate(args.seed, args.theme, args.size, args.robots)   # checks its arguments first
    from fleetsim.render.pictures import world_png
    out = Path(args.out or f"{spec.name}.yaml")
    spec.save(out)
    png = world_png(spec, out.with_suffix(".png"))
    print(f"wrote {out} and {png} ({spec.segment_count()} segments, {len(spec.rooms)} rooms)")
    return 0


def add_command(sub) -> None:
    g = sub.add_parser("generate", help="procedural world to YAML + PNG")
    g.add_argument("--theme", required=True, help="warehouse, machine_room, office, corridor, lab or storage")
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--size", type=_size, default=(20.0, 15.0), help="WxH in metres (default 20x15)")
    g.add_argument("--robots", type=int, default=4, help="robots the world must have room for")
    g.add_argument("--out", help="output YAML (default gen_THEME_SEED.yaml)")
    g.set_defaults(func=cmd_generate)
