"""``fleetsim train``: a detector network trained on generated rooms or recordings."""
from __future__ import annotations

import argparse
import math

from fleetsim.core.recording import LOCALIZATION_MODES
from fleetsim.cli.arguments import csv_list as _csv
from fleetsim.detector.model_kinds import names as model_names


def _pose_noise(text: str) -> tuple[float, float]:
    """``"0.08,0.02"`` -> (0.08, 0.02): two finite numbers >= 0."""
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        values = ()
    if len(values) != 2 or not all(math.isfinite(v) and v >= 0 for v in values):
        raise argparse.ArgumentTypeError(f"two finite numbers >= 0, position (m) and yaw (rad), e.g. 0.08,0.02; "
                                         f"got {text!r}")
    return values


def cmd_train(args) -> int:
    from fleetsim.data import training
    return training.run(args)


def add_command(sub) -> None:
    t = sub.add_parser("train", help="train a detector network (thesis §4.4, §5.4) on generated rooms or recordings")
    t.add_argument("--model", required=True, choices=model_names(network=True))
    t.add_argument("--preset", default="fast", choices=["fast", "thesis"],
                   help="architecture and schedule (default fast; thesis = §4.3/§5.3, Tables 4.1/5.1)")
    t.add_argument("--localization", default="ekf", choices=LOCALIZATION_MODES,
                   help="pose source that builds inputs and targets (default ekf)")
    t.add_argument("--out", required=True, help="output directory: last.pt (resumable), log.csv, log.json, model.pt")
    t.add_argument("--resume", action="store_true", help="continue from OUT/last.pt")
    t.add_argument("--epochs", type=int, help="override the preset's epochs")
    t.add_argument("--rooms", type=int, help="cls-points: generated rooms to train on (default 150)")
    t.add_argument("--map-pose-noise", type=_pose_noise, metavar="M,RAD",
                   help="cls-points: look the map channel up with the believed pose plus a Gaussian error of these "
                        "standard deviations (position m, yaw rad; default 0,0: none), so the network tolerates a "
                        "localization that far off")
    t.add_argument("--phase1-epochs", type=int, help="CLS: epochs on robot-only points first")
    t.add_argument("--samples-per-stream", type=int, help="samples per stream and epoch")
    t.add_argument("--streams", type=int, help="parallel stateful streams (batch size)")
    t.add_argument("--window", type=int, help="truncated back-propagation window (steps)")
    t.add_argument("--lr", type=float, help="Adam learning rate")
    t.add_argument("--pos-weight", type=float, help="BCE weight of dynamic pixels / beams (1 = plain BCE)")
    t.add_argument("--seed", type=int, help="data and initialisation seed (default 0)")
    t.add_argument("--data", type=_csv, help="train on these recordings (comma separated) instead of generated rooms")
    t.add_argument("--sim-preset", default="thesis",
                   help="simulation preset of generated rooms: thesis, thesis-field (field localization errors) or "
                        "thesis-realistic (realism profile + field errors)")
    t.add_argument("--init-from", help="fine-tune from this weights file (thesis CTD)")
    t.add_argument("--export", help="also write the final weights here (e.g. detector/weights/cls-ekf.pt)")
    t.add_argument("--preprocess", help="CLS: train on a dynamic detector's gated output, MODEL[:WEIGHTS] "
                   "with MODEL dyn-lstm, dyn-map or dif (thesis §6.10; weights default to the shipped ones)")
    t.add_argument("--arch", help="replace fields of the preset's architecture, KEY=VALUE,... with tuples "
                   "colon-joined (e.g. stem=8,encoder=16:32); the weights file stores the result")
    t.add_argument("--no-progress", action="store_true")
    t.set_defaults(func=cmd_train, command_line=None)
