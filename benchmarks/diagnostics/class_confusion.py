"""class-confusion: can a classifier tell the robot classes apart on its own validation rooms?

``python -m fleetsim.benchmarks.diagnostics.class_confusion [WEIGHTS] [--frames N] [--json PATH]`` streams the
validation rooms ``fleetsim train`` validates on (:data:`fleetsim.data.training.VAL_SEED_OFFSET`,
seed 0, stream 0), feeds each frame through the classifier as training does (behind the gate
its metadata names: ``<weights>.gate.pt`` when there is one), and, for every robot label disc
that the (gated) input touches, compares the classifier's mean class probabilities inside the
disc. Writes ``robots``, ``right_fraction`` (the labelled class has the larger mean),
``per_class`` (robots and right answers per class) and ``both_fraction`` (both robot classes
pass ``--threshold`` somewhere in the disc: a hypothesis of each class). A diagnosis, not a
study of ``fleetsim bench``: deterministic for a given file.
"""
from __future__ import annotations

import argparse
import json

import numpy as np
import torch
from scipy import ndimage

from fleetsim.core.provenance import portable_path
from fleetsim.detector import weights as weights_io
from fleetsim.detector.grids.datasets import SequenceDataset, stream_batches
from fleetsim.detector.grids.robot_grid import THESIS
from fleetsim.detector.labels import CLASSES
from fleetsim.detector.grids.online import pinned_stage
from fleetsim.data.stream import stream
from fleetsim.data.training import VAL_SEED_OFFSET, preprocess_gate


def confusion(path, frames: int = 200, threshold: float = 0.3) -> dict:
    torch.set_num_threads(1)
    net, blob = weights_io.load(path, model="cls")
    net.eval()
    stage = blob["metadata"].get("preprocess")       # behind its pinned gate, as OnlineDetector.load runs it
    gate = preprocess_gate(stage and pinned_stage(path, stage, stage), blob["localization"])
    kinds = net.spec.inputs + (gate.inputs if gate is not None else ())
    targets = (net.spec.target, "scan_pixels")
    data = SequenceDataset(lambda b: stream(VAL_SEED_OFFSET, b), 1, 5, kinds, targets, THESIS, blob["localization"],
                           max(1, frames // 5))
    per = {c: [0, 0] for c in CLASSES}
    both = 0
    state = gate_state = None
    with torch.no_grad():
        for batch in stream_batches(data):
            x = batch["inputs"]
            k = len(net.spec.inputs)
            if gate is not None:
                keep, gate_state = gate(x[:, :, k:], batch["scan_pixels"], gate_state, batch["reset"])
                x = x[:, :, :k] * keep
            logits, state = net(x, state, batch["reset"])
            p = torch.softmax(logits, dim=2)[0].numpy()
            label = batch[net.spec.target][0].numpy().argmax(1)          # (L, H, W) class index
            seen = x[0, :, 0].numpy() > 0
            for t in range(p.shape[0]):
                for ch, name in enumerate(CLASSES, start=1):
                    discs, n = ndimage.label(label[t] == ch)
                    for i in range(1, n + 1):
                        disc = discs == i
                        if not seen[t][disc].any():
                            continue
                        means = [p[t, c][disc].mean() for c in range(1, len(CLASSES) + 1)]
                        per[name][0] += 1
                        per[name][1] += int(np.argmax(means) + 1 == ch)
                        both += all(p[t, c][disc].max() > threshold for c in range(1, len(CLASSES) + 1))
    robots = sum(v[0] for v in per.values())
    return {"weights": portable_path(path), "frames": frames, "threshold": threshold, "robots": robots,
            "right_fraction": sum(v[1] for v in per.values()) / max(robots, 1),
            "per_class": {c: {"robots": v[0], "right": v[1]} for c, v in per.items()},
            "both_fraction": both / max(robots, 1), "rooms": f"fleetsim.data.stream.stream({VAL_SEED_OFFSET}, 0)"}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m fleetsim.benchmarks.diagnostics.class_confusion", description=__doc__.split("\n")[0])
    ap.add_argument("weights", nargs="?", default="detector/weights/cls-pre-dyn-map-ekf.pt")
    ap.add_argument("--frames", type=int, default=200)
    ap.add_argument("--threshold", type=float, default=0.3)
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    out = confusion(args.weights, args.frames, args.threshold)
    text = json.dumps(out, indent=1)
    print(text)
    if args.json:
        with open(args.json, "w") as f:
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
