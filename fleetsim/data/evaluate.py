"""``fleetsim eval``: a detector on fresh simulated episodes, scored with the thesis' metrics.

Each seed is one episode of the thesis protocol (:func:`fleetsim.data.record.make_world`: the ego
scanner robot, a Care-O-bot and a Rob@Work in one room of the world) lasting ``minutes``.
The detector sees only the ego's scans and the pose of its localization mode (GRT: truth,
EKF: the ego's estimate); truth makes the targets and the ground truth:

* dynamic detectors (DYN-*, DIF): per-pixel (DYN-STACK: per-beam) precision / recall against
  the semi-dynamic (DYN-STACK, DYN-LSTM) or fully-dynamic (DYN-MAP, DIF) labels;
* classifiers (CLS, CLS-RAY) and ``geom``: robots whose centre is in the grid and that at
  least 5 beams hit, at their *true* relative positions, matched one-to-one within 0.5 m
  (:class:`fleetsim.detector.evaluation.metrics.DetectionEvaluator`): class-mean precision / recall, position
  error, AP at 0.3 / 0.5 m.

Rooms (``room``): by default each episode runs in the world's first room (the thesis
protocol, unchanged so published figures stay comparable); a room name runs it there;
``"all"`` runs every seed once in each room in turn (file order), skipping a (seed, room)
where the fleet or the objects cannot be placed (:class:`fleetsim.sim.world.PlacementError`).
The result lists ``rooms`` (those evaluated) and ``rooms_skipped`` (``{"room", "seeds",
"reason"}`` per room with a skipped episode); with one room chosen, a placement failure is
an error.

``preprocess`` in the result is the dynamic stage that really gated a classifier's input
(``{"model", "weights", "threshold"}``, :meth:`fleetsim.detector.grids.online.OnlineDetector.preprocess_stage`)
— the one ``--preprocess`` named or the one the weights were trained behind — or None.

A model never meets its training data: a (world, seed) pair listed in the weights'
``trained_on`` metadata is refused.

A model whose input spans several scans runs only at the scan rate its weights were trained
at (:mod:`fleetsim.data.scan_rate`; ``allow_rate_mismatch`` overrides): the result records the
episode's ``preset``, its ``scan_hz`` and the weights' ``trained_scan_hz``.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np
from tqdm import tqdm

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.core.provenance import portable_path
from fleetsim.core.recording import LOCALIZATION_MODES
from fleetsim.detector.model_kinds import MODELS as KINDS
from fleetsim.detector.model_kinds import names
from fleetsim.sim.episode import Episode

MODELS = names()
# beyond_grid: ground truth anywhere within 30 m (the S300's range) rather than inside the grid
SCORING_AREA_SIZE_PX = 1200


@dataclass(frozen=True)
class EvalSpec:
    """One evaluation (all of it goes into the result)."""

    model: str
    weights: str = "shipped"
    episode: Episode = Episode("warehouse", preset="thesis")   # room None: the world's first; "all" (module docstring)
    localization: str = "ekf"
    seeds: tuple[int, ...] = (1000,)
    minutes: float = 1.0
    dyn_threshold: float | None = None    # DYN: pixel threshold (None: the weights' operating point, else 0.5)
    preprocess: str | None = None         # CLS: MODEL[:WEIGHTS] of a dynamic detector gating the input
    extract: dict | None = None           # ExtractConfig fields (CLS; None: the weights' operating point)
    free_space: bool = False              # CLS: drop hypotheses the scan sees through (fleetsim.detector.free_space)
    classes: str | None = None            # CLS: ExtractConfig.classes rule (None: the weights' operating point)
    track: bool = False                   # CLS / geom: one class per robot over frames (fleetsim.detector.tracking)
    beyond_grid: bool = False             # cls-points: score every robot in range, not only the grid's
    allow_rate_mismatch: bool = False     # run multi-scan weights at another scan rate than they were trained at

    def __post_init__(self):
        if self.model not in MODELS:
            raise UnknownName(f"unknown model {self.model!r}; known: {', '.join(MODELS)}")
        if self.free_space and not KINDS[self.model].classifier:
            raise UsageError(f"the free-space check filters a classifier's hypotheses, not {self.model}'s")
        if self.classes is not None and not KINDS[self.model].classifier:
            raise UsageError(f"classes: the class rule of a classifier's extraction, not {self.model}'s")
        if self.model == "cls-points" and self.preprocess:
            raise UsageError("preprocess: cls-points reads the scan points with its own map channel; a grid "
                             "gate does not apply to it")
        if self.beyond_grid and self.model != "cls-points":
            raise UsageError(f"beyond_grid: {self.model} reports only robots inside its 224 x 0.05 m grid; "
                             "cls-points reads the whole scan")
        if self.track and not KINDS[self.model].robots:
            raise UsageError(f"track: class tracking follows robot hypotheses, which {self.model} does not give")
        if self.localization not in LOCALIZATION_MODES:
            raise UsageError(f"localization must be 'grt' or 'ekf', got {self.localization!r}")
        if not self.seeds:
            raise UsageError("seeds: give at least one seed")
        if not self.minutes > 0:
            raise UsageError(f"minutes must be > 0, got {self.minutes!r}")


def build_detector(spec: EvalSpec, occupancy, range_max: float):
    """The detector under test (behind a class tracker with ``spec.track``), reading the
    static map ``occupancy`` (an :class:`~fleetsim.core.occupancy.OccupancyGrid`), and its
    weights' metadata (None for DIF and geom)."""
    det, metadata = _build(spec, occupancy, range_max)
    if spec.track:
        from fleetsim.detector.tracking import TrackedDetector
        det = TrackedDetector(det)
    return det, metadata


def _build(spec: EvalSpec, occupancy, range_max: float):
    from fleetsim.detector import nets
    from fleetsim.detector.grids.extract import ExtractConfig
    from fleetsim.detector.grids.robot_grid import THESIS
    from fleetsim.detector.grids.online import OnlineDetector
    if spec.model == "geom":
        from fleetsim.detector.geom import GeomDetector
        return GeomDetector(occupancy=occupancy), None
    if spec.model == "cls-points":
        from fleetsim.detector.points.detector import PointsDetector
        det = PointsDetector.load(spec.weights, spec.localization, occupancy=occupancy,
                                  grid=None if spec.beyond_grid else THESIS)
        return det, det.weights_blob["metadata"]
    kw = dict(occupancy=occupancy, range_max=range_max)
    if spec.model == "dif":
        return OnlineDetector(nets.build("dif"), THESIS, spec.localization, **kw), None
    if spec.preprocess:
        if not KINDS[spec.model].classifier:
            raise UsageError(f"--preprocess feeds a classifier, not {spec.model}")
        kw["preprocess"] = spec.preprocess      # resolved by OnlineDetector.load (its own gate first)
    if spec.extract is not None:
        kw["extract"] = ExtractConfig(**spec.extract)
    det = OnlineDetector.load(spec.weights, spec.model, spec.localization, free_space=spec.free_space, **kw)
    if spec.classes is not None:
        det.extract = replace(det.extract, classes=spec.classes)
    return det, det.weights_blob["metadata"]


def check_unseen(metadata: dict | None, world: str, seeds) -> None:
    """Refuse to evaluate on a (world, seed) pair the model was trained on."""
    if not metadata:
        return
    seen = {(str(w), int(s)) for w, s in metadata.get("trained_on", [])}
    clash = [s for s in seeds if (world, int(s)) in seen]
    if clash:
        raise UsageError(f"the model was trained on world {world!r} with seed(s) {clash}; "
                         "evaluate on other seeds")


THRESHOLDS = tuple(np.round(np.arange(0.05, 0.96, 0.05), 2))


def evaluate(spec: EvalSpec, progress: bool = True, collect_pairs: bool = False, sweep: bool = False) -> dict:
    """Run the episodes; returns the JSON-ready result (and ``pairs``, matched
    (hypothesis, true xy) pairs for calibration, when ``collect_pairs``). With ``sweep``
    (network models), also ``operating_point``: the threshold of :data:`THRESHOLDS` with
    the best F1 (class-mean for CLS, per pixel for DYN) on these episodes — choose it on
    validation seeds, never on the ones you report."""
    from fleetsim.detector.featurizer import Featurizer, StreamInfo
    from fleetsim.detector.grids.robot_grid import THESIS
    from fleetsim.detector.labels import CLASSES
    from fleetsim.detector.evaluation.metrics import DetectionEvaluator, PixelCounts, frame_ground_truth

    from fleetsim.data.samples import object_table
    from fleetsim.data.scan_rate import check_scan_rate
    from fleetsim.data.stream import ego_frames
    task = "cls" if KINDS[spec.model].robots else "dyn"
    area = replace(THESIS, size_px=SCORING_AREA_SIZE_PX) if spec.beyond_grid else THESIS   # where robots count
    scorer, classes = None, None
    static = spec.model == "dyn-stack"
    detector, metadata, frames, t0, det_s, rates = None, None, 0, time.perf_counter(), 0.0, {}
    sweep = sweep and KINDS[spec.model].network
    if sweep and spec.track:
        raise UsageError("choose the operating point without class tracking: the sweep re-extracts single heatmaps")
    swept = {} if sweep and task == "cls" else None
    hist = np.zeros((2, 1000), np.int64)      # DYN sweep: positives / negatives by p (0.001 bins)
    rooms, skipped = spec.episode.world_spec().select_rooms(spec.episode.room), {}
    for seed, room in [(s, r) for s in spec.seeds for r in rooms]:
        world = _episode_world(spec, int(seed), room, static, skipped)
        if world is None:
            continue
        occupancy = world.map_grid
        if detector is None:        # one world, one static map: load once, reset per episode
            detector, metadata = build_detector(spec, occupancy, world.robots[0].scanners[0].config.range_max_m)
            check_unseen(metadata, world.spec.name, spec.seeds)
            rates = check_scan_rate(detector, world.config.scan_hz, spec.allow_rate_mismatch)
            classes = detector.info.classes if task == "cls" else CLASSES     # the weights' class list
            scorer = DetectionEvaluator(classes) if task == "cls" else PixelCounts()
            if swept is not None:
                swept = {t: DetectionEvaluator(classes) for t in THRESHOLDS}
        else:
            detector.reset()
        ego = world.robots[0]
        objects = object_table(world)
        movers = np.array([m.id for m in world.movers])
        info = StreamInfo(movers, objects["object_kind"], objects["object_robot_type"], ego.id,
                          occupancy=occupancy)
        truth = Featurizer(info, detector.grid or THESIS, spec.localization)
        target = None if task == "cls" else detector.spec.target
        n = int(round(spec.minutes * 60 * world.config.scan_hz))
        scans = ego_frames(world, n, objects, movers, {ego.name: (0.0, 0.0, 0.0)} if static else None)
        for o, s in tqdm(scans, total=n, desc=f"eval {spec.model} {spec.episode.world_name} seed {seed}",
                         disable=not progress, unit="scan"):
            truth.push(s)
            pose = s["pose_true"] if spec.localization == "grt" else s["pose_est"]
            t1 = time.perf_counter()
            if task == "cls":
                hyps = detector.step(o.fused, pose, stamp=s["t"])
                det_s += time.perf_counter() - t1
                gt_xy, gt_cls, gt_heading = frame_ground_truth(s, movers, objects["object_robot_type"], ego.id,
                                                               area, classes, with_heading=True)
                scorer.add(hyps, gt_xy, gt_cls, gt_heading)
                if swept is not None:
                    for t, ev in swept.items():
                        ev.add(detector.hypotheses(detector.last_heatmap, s["t"], threshold=t), gt_xy, gt_cls)
            else:
                p = detector.heatmap(o.fused, pose, raw_scan=s["scans"][0])
                det_s += time.perf_counter() - t1
                y = np.atleast_2d(truth.targets((target,))[target]).astype(bool)
                thr = spec.dyn_threshold if spec.dyn_threshold is not None else detector.threshold
                scorer.add(np.atleast_2d(p > thr), y)
                if sweep:
                    bins = np.minimum((np.atleast_2d(p) * 1000).astype(np.int64), 999)
                    hist[0] += np.bincount(bins[y], minlength=1000)
                    hist[1] += np.bincount(bins[~y & (np.atleast_2d(p) > 0)], minlength=1000)
            frames += 1
    ran = [r for r in rooms if len(skipped.get(r, {"seeds": ()})["seeds"]) < len(spec.seeds)]
    if not ran:
        raise UsageError(f"no room of world {spec.episode.world_name!r} could host the fleet: "
                         + "; ".join(f"{r}: {v['reason']}" for r, v in skipped.items()))
    out = {"model": spec.model, "weights": portable_path(spec.weights) if KINDS[spec.model].network else None,
           "preprocess": detector.preprocess_stage(),
           "room": spec.episode.room or rooms[0], "rooms": ran, "rooms_skipped": [{"room": r, **v} for r, v in skipped.items()],
           "world": spec.episode.world_name, "localization": spec.localization, "seeds": list(spec.seeds),
           "preset": spec.episode.preset, **rates,
           "minutes": spec.minutes, "frames": frames, "seconds": time.perf_counter() - t0,
           "detector_ms_per_frame": 1000 * det_s / max(frames, 1)}
    summary = scorer.summary()
    if task == "cls":
        out.update({k: summary[k] for k in ("precision", "recall", "pos_error_m", "ap_0.3", "ap_0.5",
                                            "match_radius_m")})
        if summary["heading_n"]:                     # a detector that estimates headings (CLS-POINTS)
            out["heading_error_deg"] = summary["heading_error_deg"]
        out["details"] = {k: v for k, v in summary.items() if k not in out}
        if collect_pairs:
            out["pairs"] = scorer.matched_pairs()
    else:
        out.update({"precision": summary["precision"], "recall": summary["recall"], "pos_error_m": None,
                    "match_radius_m": None, "details": summary})
    if KINDS[spec.model].classifier:
        out["classes"] = (detector.detector if spec.track else detector).extract.classes    # not the tracker's
    if KINDS[spec.model].robots:
        out["track"] = spec.track
        out["scoring_area"] = "range" if spec.beyond_grid else "grid"
    if sweep:
        out["operating_point"] = _best(swept, hist)
    if metadata:
        out["trained"] = {k: metadata.get(k) for k in ("command", "code_version", "epochs_done")}
    return out


def _episode_world(spec: EvalSpec, seed: int, room: str, static: bool, skipped: dict):
    """The episode's world, or None (noted in ``skipped``) where ``room="all"`` and the
    fleet or the objects cannot be placed in ``room``."""
    from fleetsim.data.record import RecordSpec, make_world
    from fleetsim.sim.world import PlacementError
    try:
        return make_world(RecordSpec(replace(spec.episode, room=room), spec.minutes, seed,
                                     localization=spec.localization,
                                     scanner="static-270" if static else "fused"))
    except PlacementError as err:
        if spec.episode.room != "all":
            raise
        skipped.setdefault(room, {"seeds": [], "reason": str(err)})["seeds"].append(seed)
        return None


def _best(swept, hist) -> dict:
    """The threshold with the best F1 and its figures."""
    rows = []
    if swept is not None:
        for t, ev in swept.items():
            sm = ev.summary()
            rows.append((t, sm["f1"] or 0.0, sm["precision"], sm["recall"]))
    else:
        pos_above = hist[0][::-1].cumsum()[::-1]       # positives with p >= bin
        neg_above = hist[1][::-1].cumsum()[::-1]
        for t in THRESHOLDS:
            k = int(round(t * 1000)) + 1                 # p > t: bins k and above (k < 1000 here)
            tp, fp = pos_above[k], neg_above[k]
            fn = hist[0].sum() - tp
            prec = tp / (tp + fp) if tp + fp else None
            rec = tp / (tp + fn) if tp + fn else None
            f1 = 2 * prec * rec / (prec + rec) if prec and rec else 0.0
            rows.append((float(t), f1, prec, rec))
    t, f1, prec, rec = max(rows, key=lambda r: r[1])
    return {"threshold": float(t), "f1": f1, "precision": prec, "recall": rec,
            "sweep": [{"threshold": float(a), "f1": b, "precision": c, "recall": d} for a, b, c, d in rows]}
