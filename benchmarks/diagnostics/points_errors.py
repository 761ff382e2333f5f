"""points-errors: which robots does CLS-POINTS, tracked, get wrong, and why?

``python -m fleetsim.benchmarks.diagnostics points-errors [WEIGHTS] [--world W] [--seeds S1,S2]
[--minutes M] [--json PATH]`` runs the episodes of ``fleetsim eval --model cls-points --track``
(thesis fleet, EKF poses; default the lab, seeds 3000–3001, 1.5 min) and sorts every robot
view that counts (a robot in a frame: 5 beams on it, its centre inside the thesis grid) into
one outcome. Views and tracked hypotheses are paired one-to-one within the match radius,
classes ignored (:func:`fleetsim.detector.evaluation.matching.match`):

- ``found``: paired with a hypothesis of its class.
- ``wrong_class``: paired with a hypothesis of another class. ``frame``: the frame's own
  hypothesis there (before tracking) had that class already, so the network's class mass
  decided; ``tracker``: the frame had it right and the track's evidence overruled it.
  ``tie``: the view is one no footprint settles (:meth:`PointsDetector.tied`). ``as``: the
  counts per true and reported class (``"cob as raw"``). ``seen_before``: the robot had an
  earlier view in the episode that was no tie and whose frame hypothesis had its class — what
  a tracker that never lost it could have kept; the others had no such view to keep.
  ``recent``: what the robot's decisive views (no tie) of the last :data:`RECENT_S` said
  before this one — mostly its class (``right``: a tracker could have kept it), as often or
  more another (``not_right``: the decisive views' own evidence outvoted it), or none.
- ``missed``: no hypothesis within the radius, under the first cause that holds:
  ``near_map`` (some of the robot's returns lie on the dilated static map, so they are no
  candidates and their neighbours' map channel is set: a robot against a wall or rack),
  ``below_threshold`` (none of its candidate returns votes), ``dropped`` (its votes made a
  group there, which the thesis grid or the support rule removed), ``other`` (its votes
  landed elsewhere, or too few of them).

Writes ``views``, ``outcomes`` (the counts above), ``false_positives`` (hypotheses paired with
no view), ``found_near_map`` (found views with returns on the map: the rate to compare
``near_map`` with), ``by_range`` (outcome counts per 1 m of range), ``by_seed``,
``by_class``, and ``precision`` / ``recall`` / ``f1`` (class means, as ``fleetsim eval --track``
reports them). Deterministic for a given weights file and seeds.
"""
from __future__ import annotations

from collections import Counter, defaultdict

import numpy as np

from fleetsim.core.provenance import portable_path
from fleetsim.benchmarks.diagnostics import episode_args

MISS_CAUSES = ("near_map", "below_threshold", "dropped", "other")
RECENT_S = 2.0
RECENT = ("right", "not_right", "none")


def recent_vote(views: list[tuple[float, bool]], t: float) -> str:
    """The :data:`RECENT` label of a robot's decisive views ``(time, right class)`` before
    time ``t``: those of the last :data:`RECENT_S` mostly right, not, or none at all."""
    last = [right for t0, right in views if t - t0 < RECENT_S]
    if not last:
        return "none"
    return "right" if 2 * sum(last) > len(last) else "not_right"


def miss_cause(on_map: bool, votes: bool, group_near: bool) -> str:
    """The first cause of :data:`MISS_CAUSES` that holds for a missed view (module docstring)."""
    if on_map:
        return "near_map"
    if not votes:
        return "below_threshold"
    return "dropped" if group_near else "other"


def sweep(weights: str = "shipped", world: str = "lab", seeds=(3000, 3001), minutes: float = 1.5) -> dict:
    from fleetsim.data.record import RecordSpec, make_world
    from fleetsim.data.samples import object_table
    from fleetsim.data.stream import ego_frames
    from fleetsim.detector import labels
    from fleetsim.detector.evaluation.matching import match
    from fleetsim.detector.evaluation.metrics import MATCH_RADIUS_M, DetectionEvaluator, visible_robots
    from fleetsim.detector.points.features import vote
    from fleetsim.detector.points.detector import PointsDetector
    from fleetsim.detector.tracking import ClassTracker
    from fleetsim.sim.episode import Episode

    ev, views, fp = None, [], 0
    for seed in seeds:
        decisive = defaultdict(list)    # robot -> (time, right class) of its views with no tie
        world_ = make_world(RecordSpec(Episode(world, preset="thesis"), minutes, int(seed), localization="ekf"))
        det = PointsDetector.load(weights, "ekf", occupancy=world_.map_grid)
        tracker = ClassTracker(det.tracker_config, det.classes, evidence=det.class_evidence)   # TrackedDetector's
        ev = ev or DetectionEvaluator(det.classes)
        ego, objects = world_.robots[0], object_table(world_)
        movers = np.array([m.id for m in world_.movers])
        for o, s in ego_frames(world_, int(round(minutes * 60 * world_.config.scan_hz)), objects, movers):
            xy, ch, ids = labels.robots_in_frame(s["mover_poses"], movers, objects["object_robot_type"],
                                                 np.asarray(s["pose_true"], float), ego.id, det.classes)
            seen = visible_robots(s["fused_object"], ids, xy)
            gt_xy, gt_cls, gt_id = xy[seen], [det.classes[c - 1] for c in ch[seen]], ids[seen]
            frame = det.step(o.fused, s["pose_est"], s["t"])
            tracked = tracker.step(frame, s["pose_est"])
            out = [det.relabel(h) for h in tracked]
            ev.add(out, gt_xy, gt_cls)
            found_as = {tuple(h.xy): h.cls for h in frame}
            rows, cols = match(np.array([h.xy for h in out]).reshape(-1, 2), gt_xy, MATCH_RADIUS_M)
            pair = dict(zip(cols.tolist(), rows.tolist()))
            fp += len(out) - len(pair)
            net, hits, groups = det.last_heatmap, np.asarray(s["fused_object"]).reshape(-1), None
            for j in range(len(gt_xy)):
                on_robot = hits == gt_id[j]
                mine = np.isin(net.beams, np.flatnonzero(on_robot))                 # its candidate returns
                view = {"seed": int(seed), "cls": gt_cls[j], "range_m": float(np.hypot(*gt_xy[j])),
                        "on_map": bool(mine.sum() < on_robot.sum())}
                if j in pair:
                    h = tracked[pair[j]]
                    frame_cls, tie, robot = found_as[tuple(h.xy)], bool(det.tied(h)), int(gt_id[j])
                    view["outcome"] = "found" if h.cls == gt_cls[j] else "wrong_class"
                    if view["outcome"] == "wrong_class":
                        view["got"], view["frame"], view["tie"] = h.cls, frame_cls == h.cls, tie
                        view["seen_before"] = any(right for _, right in decisive[robot])
                        view["recent"] = recent_vote(decisive[robot], float(s["t"]))
                    if not tie:
                        decisive[robot].append((float(s["t"]), frame_cls == gt_cls[j]))
                else:
                    votes = bool((net.probs[mine, 1:].sum(1) > det.config.threshold).any())
                    if groups is None:
                        groups = vote(net.votes_xy, net.probs, det.config)
                    near = any(np.hypot(*(g[1] - gt_xy[j])) <= MATCH_RADIUS_M for g in groups)
                    view["outcome"], view["cause"] = "missed", miss_cause(view["on_map"], votes, near)
                views.append(view)
    return {"weights": portable_path(weights), "world": world, "seeds": [int(x) for x in seeds], "minutes": minutes,
            "localization": "ekf", **summarize(views, fp), **{k: ev.summary()[k] for k in ("precision", "recall", "f1")}}


def summarize(views: list[dict], false_positives: int) -> dict:
    """The counts of the module docstring from one dict per view (``outcome``, ``seed``,
    ``cls``, ``range_m``, ``on_map``; ``got``, ``frame``, ``tie``, ``seen_before`` and ``recent``
    for a wrong class, ``cause`` for a miss)."""
    outcome = Counter(v["outcome"] for v in views)
    wrong = [v for v in views if v["outcome"] == "wrong_class"]
    missed = Counter(v["cause"] for v in views if v["outcome"] == "missed")
    found = [v for v in views if v["outcome"] == "found"]
    by = defaultdict(lambda: defaultdict(Counter))
    for v in views:
        by["by_range"][f"{int(v['range_m'])}-{int(v['range_m']) + 1} m"][v["outcome"]] += 1
        by["by_seed"][str(v["seed"])][v["outcome"]] += 1
        by["by_class"][v["cls"]][v["outcome"]] += 1
    return {"views": len(views),
            "outcomes": {"found": outcome["found"],
                         "wrong_class": {"n": len(wrong), "frame": sum(v["frame"] for v in wrong),
                                         "tracker": sum(not v["frame"] for v in wrong),
                                         "tie": sum(v["tie"] for v in wrong),
                                         "seen_before": sum(v["seen_before"] for v in wrong),
                                         "recent": {k: sum(v["recent"] == k for v in wrong) for k in RECENT},
                                         "as": dict(sorted(Counter(f"{v['cls']} as {v['got']}" for v in wrong).items()))},
                         "missed": {"n": outcome["missed"], **{c: missed[c] for c in MISS_CAUSES}}},
            "false_positives": int(false_positives),
            "found_near_map": sum(v["on_map"] for v in found),
            **{name: {k: dict(c) for k, c in sorted(table.items(), key=lambda kv: _order(kv[0]))}
               for name, table in by.items()}}


def _order(key: str):
    """Range bins in numeric order, other keys as they sort."""
    head = key.split("-")[0]
    return (0, int(head), "") if head.isdigit() else (1, 0, key)


def main(argv=None) -> int:
    fig = episode_args.figure
    args, seeds = episode_args.parse(episode_args.parser("points-errors", __doc__), argv)
    out = sweep(args.weights, args.world, seeds, args.minutes)
    o = out["outcomes"]
    w, m = o["wrong_class"], o["missed"]
    print(f"{out['views']} robot views: {o['found']} found, {w['n']} with the wrong class, {m['n']} missed; "
          f"{out['false_positives']} hypotheses on no robot")
    print(f"precision {fig(out['precision'])}  recall {fig(out['recall'])}  F1 {fig(out['f1'])} "
          "(class means)")
    print(f"wrong class: {w['frame']} already in the frame's hypothesis, {w['tracker']} by the tracker; "
          f"{w['tie']} on views no footprint settles; {w['seen_before']} after a decisive right view of the robot; "
          f"its decisive views of the last {RECENT_S:g} s " + ", ".join(f"{k} {n}" for k, n in w["recent"].items())
          + "".join(f"; {n} {k}" for k, n in w["as"].items()))
    print("missed: " + ", ".join(f"{m[c]} {c}" for c in MISS_CAUSES)
          + f" (found views with returns on the map: {out['found_near_map']})")
    print("by seed: " + ", ".join(f"{k} {v.get('wrong_class', 0)}/{v.get('missed', 0)}" for k, v in out["by_seed"].items())
          + " (wrong class / missed)")
    episode_args.write(args, out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
