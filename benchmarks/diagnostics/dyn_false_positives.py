"""dyn-false-positives: where does a dynamic detector's false-positive pixel lie?

``python -m fleetsim.benchmarks.diagnostics.dyn_false_positives [--model dyn-lstm] [--world warehouse] [--seeds 1000]
[--minutes 1.5] [--json PATH]`` runs ``fleetsim eval``'s episodes (the shipped weights at their
operating point, EKF poses) and sorts every false-positive pixel: ``near_label`` (within 0.3 m,
6 px, of a labelled dynamic pixel: the label's edge), ``on_map`` (else on the static map's
occupied cells, dilated by 2 px = 0.1 m: mapped structure the network took for moving) or
``elsewhere``. It also scores the detector with the mapped cells (dilated by 0, 1, 2 px)
masked out (``masked``: what a map would remove; DYN-MAP reads that map as an input instead).
Writes ``precision``, ``recall``, ``false_positives`` (the three counts), ``masked`` (px ->
precision / recall) per seed and pooled. A diagnosis, not a study of ``fleetsim bench``:
deterministic for given seeds.
"""
from __future__ import annotations

import argparse
import json

import numpy as np
from scipy import ndimage

from fleetsim.detector.featurizer import Featurizer, StreamInfo
from fleetsim.detector.grids.robot_grid import THESIS
from fleetsim.detector.grids.representations import static_map_crop
from fleetsim.data.samples import object_table
from fleetsim.sim.episode import Episode
from fleetsim.data.stream import ego_frames
from fleetsim.data.evaluate import EvalSpec, build_detector, check_unseen
from fleetsim.data.record import RecordSpec, make_world
from fleetsim.seeds import parse_seeds

NEAR_PX, MAP_PX, MASKS_PX = 6, 2, (0, 1, 2)


def _counts() -> dict:
    return {"tp": 0, "fp": 0, "fn": 0, "false_positives": {"near_label": 0, "on_map": 0, "elsewhere": 0},
            "masked": {px: [0, 0, 0] for px in MASKS_PX}}


def _add(c: dict, pred: np.ndarray, y: np.ndarray, mapped: np.ndarray) -> None:
    c["tp"] += int((pred & y).sum())
    c["fp"] += int((pred & ~y).sum())
    c["fn"] += int((~pred & y).sum())
    wrong = pred & ~y
    if wrong.any():
        near = ndimage.binary_dilation(y, iterations=NEAR_PX)
        on_map = ndimage.binary_dilation(mapped, iterations=MAP_PX)
        c["false_positives"]["near_label"] += int((wrong & near).sum())
        c["false_positives"]["on_map"] += int((wrong & ~near & on_map).sum())
        c["false_positives"]["elsewhere"] += int((wrong & ~near & ~on_map).sum())
    for px, m in c["masked"].items():
        kept = pred & ~(ndimage.binary_dilation(mapped, iterations=px) if px else mapped)
        m[0] += int((kept & y).sum())
        m[1] += int((kept & ~y).sum())
        m[2] += int((~kept & y).sum())


def _report(c: dict) -> dict:
    def pr(tp, fp, fn):
        return {"precision": tp / max(tp + fp, 1), "recall": tp / max(tp + fn, 1)}
    return {**pr(c["tp"], c["fp"], c["fn"]), "pixels": {k: c[k] for k in ("tp", "fp", "fn")},
            "false_positives": dict(c["false_positives"]), "masked": {px: pr(*m) for px, m in c["masked"].items()}}


def episode(model: str, world_name: str, seed: int, minutes: float, counts: dict) -> None:
    """One episode's pixels added to ``counts`` (the loop of :func:`fleetsim.data.evaluate.evaluate`
    for dynamic detectors, with the static-map crop at the detector's pose beside it)."""
    world = make_world(RecordSpec(Episode(world_name, preset="thesis"), minutes, seed, localization="ekf"))
    occupancy = world.map_grid
    det, metadata = build_detector(EvalSpec(model, episode=Episode(world_name, preset="thesis"), seeds=(seed,), minutes=minutes), occupancy,
                                   world.robots[0].scanners[0].config.range_max_m)
    check_unseen(metadata, world.spec.name, [seed])
    ego, objects = world.robots[0], object_table(world)
    movers = np.array([m.id for m in world.movers])
    truth = Featurizer(StreamInfo(movers, objects["object_kind"], objects["object_robot_type"], ego.id,
                                  occupancy=occupancy), THESIS, "ekf")
    for o, s in ego_frames(world, int(round(minutes * 60 * world.config.scan_hz)), objects, movers):
        truth.push(s)
        p = det.heatmap(o.fused, s["pose_est"], raw_scan=s["scans"][0])
        y = truth.targets((det.spec.target,))[det.spec.target].astype(bool)
        mapped = static_map_crop(occupancy, s["pose_est"], THESIS) > 0
        _add(counts, p > det.threshold, y, mapped)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m fleetsim.benchmarks.diagnostics.dyn_false_positives", description=__doc__.split("\n")[0])
    ap.add_argument("--model", default="dyn-lstm", choices=["dyn-lstm", "dyn-map"])
    ap.add_argument("--world", default="warehouse")
    ap.add_argument("--seeds", type=parse_seeds, default=[1000], help="seeds: 1000,1001 or 1000-1003 (default 1000)")
    ap.add_argument("--minutes", type=float, default=1.5)
    ap.add_argument("--json", help="write the result here")
    args = ap.parse_args(argv)
    seeds = args.seeds
    pooled, out = _counts(), {"model": args.model, "world": args.world, "minutes": args.minutes, "seeds": {}}
    for seed in seeds:
        c = _counts()
        episode(args.model, args.world, seed, args.minutes, c)
        out["seeds"][seed] = _report(c)
        for key in ("tp", "fp", "fn"):
            pooled[key] += c[key]
        for key, v in c["false_positives"].items():
            pooled["false_positives"][key] += v
        for px, m in c["masked"].items():
            pooled["masked"][px] = [a + b for a, b in zip(pooled["masked"][px], m)]
    out.update(_report(pooled))
    fp = out["false_positives"]
    print(f"{args.model} {args.world} seeds {seeds}: precision {out['precision']:.4f} recall {out['recall']:.4f}; "
          f"false positives near a label {fp['near_label']}, on mapped structure {fp['on_map']}, "
          f"elsewhere {fp['elsewhere']}")
    for px, m in out["masked"].items():
        print(f"  mapped cells dilated by {px} px masked: precision {m['precision']:.4f} recall {m['recall']:.4f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
