"""points-settings: how do CLS-POINTS' tracking settings score on the validation episodes?

``python -m fleetsim.benchmarks.diagnostics points-settings [WEIGHTS] [--world W] [--seeds S1,S2]
[--minutes M] [--json PATH]`` runs the episodes of ``fleetsim eval --track`` (thesis fleet, EKF
poses; default the lab, seeds 3000–3001, 1.5 min: the rooms the operating points are chosen
on) once, and scores CLS-POINTS behind the class tracker under several settings on the same
network outputs: the shipped ones, each of ``min_support``, ``ambiguity_margin``,
``ambiguous_weight``, ``disagree_weight`` (:class:`fleetsim.detector.points.features.PointsConfig`) and
the tracker's ``forget``, ``gate_growth_m`` and ``max_missed`` (``PointsDetector.tracker_config``)
changed alone, and ``off`` (no support rule, and the tracker's own evidence, each hypothesis'
confidence on its class, instead of ``PointsDetector.class_evidence``: the detector before
those rules). Writes one row per setting: its settings (``class_evidence``: whether the
tracker takes the detector's evidence), ``precision``, ``recall``, ``f1`` (class means),
``pos_error_m``. Deterministic for a given weights file and seeds.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from fleetsim.core.provenance import portable_path
from fleetsim.benchmarks.diagnostics import episode_args

CHANGES = {"forget": (0.9, 0.98), "gate_growth_m": (0.0, 0.05, 0.2), "max_missed": (10, 50, 200),
           "min_support": (4, 6), "ambiguity_margin": (0.03, 0.08),
           "ambiguous_weight": (0.0, 0.03, 0.3), "disagree_weight": (0.0, 0.25, 1.0)}
TRACKER = ("forget", "gate_growth_m", "max_missed")        # the CHANGES of the tracker's settings


def settings(config, tracker) -> list[tuple[str, dict]]:
    """(name, settings) of every row: ``config``'s (a :class:`PointsConfig`) and
    ``tracker``'s (a :class:`TrackerConfig`), each of :data:`CHANGES` alone, and off (module
    docstring)."""
    shipped = {**{k: getattr(tracker if k in TRACKER else config, k) for k in CHANGES}, "class_evidence": True}
    rows = [("shipped", shipped)]
    rows += [(f"{k}={v}", {**shipped, k: v}) for k, values in CHANGES.items() for v in values]
    rows.append(("off", {**shipped, "min_support": 0, "ambiguous_weight": 1.0, "class_evidence": False}))
    return rows


def sweep(weights: str = "shipped", world: str = "lab", seeds=(3000, 3001), minutes: float = 1.5) -> dict:
    from fleetsim.data.record import RecordSpec, make_world
    from fleetsim.data.samples import object_table
    from fleetsim.data.stream import ego_frames
    from fleetsim.detector.evaluation.metrics import DetectionEvaluator, frame_ground_truth
    from fleetsim.detector.points.detector import PointsDetector
    from fleetsim.detector.tracking import ClassTracker
    from fleetsim.sim.episode import Episode

    rows, base, runs = None, None, []
    for seed in seeds:
        world_ = make_world(RecordSpec(Episode(world, preset="thesis"), minutes, int(seed), localization="ekf"))
        occupancy = world_.map_grid
        if base is None:
            base = PointsDetector.load(weights, "ekf", occupancy=occupancy)
            rows = settings(base.config, base.tracker_config)
            for _, s in rows:
                cfg = dataclasses.replace(base.config, **{k: v for k, v in s.items() if k in CHANGES and k not in TRACKER})
                tracking = dataclasses.replace(base.tracker_config, **{k: s[k] for k in TRACKER})
                det = PointsDetector(base.net, cfg, occupancy, base.calibration, refine=base.refine)
                evidence = det.class_evidence if s["class_evidence"] else None
                runs.append((det, ClassTracker(tracking, det.classes, evidence), DetectionEvaluator(det.classes)))
        for _, tracker, _ in runs:
            tracker.reset()
        ego, objects = world_.robots[0], object_table(world_)
        movers = np.array([m.id for m in world_.movers])
        for o, s in ego_frames(world_, int(round(minutes * 60 * world_.config.scan_hz)), objects, movers):
            out = base.outputs(o.fused, s["pose_est"])
            gt_xy, gt_cls = frame_ground_truth(s, movers, objects["object_robot_type"], ego.id, classes=base.classes)
            for det, tracker, ev in runs:
                tracked = tracker.step(det.hypotheses(out, s["t"]), s["pose_est"])
                ev.add([det.relabel(h) for h in tracked], gt_xy, gt_cls)
    table = []
    for (name, s), (_, _, ev) in zip(rows, runs):
        sm = ev.summary()
        table.append({"setting": name, **s, **{k: sm[k] for k in ("precision", "recall", "f1", "pos_error_m")}})
    return {"weights": portable_path(weights), "world": world, "seeds": [int(x) for x in seeds], "minutes": minutes,
            "localization": "ekf", "rows": table}


def main(argv=None) -> int:
    fig = episode_args.figure
    args, seeds = episode_args.parse(episode_args.parser("points-settings", __doc__), argv)
    out = sweep(args.weights, args.world, seeds, args.minutes)
    for r in out["rows"]:
        print(f"{r['setting']:<22} precision {fig(r['precision'])}  recall {fig(r['recall'])}  "
              f"F1 {fig(r['f1'])}  pos. error {fig(r['pos_error_m'], 3)} m")
    episode_args.write(args, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
