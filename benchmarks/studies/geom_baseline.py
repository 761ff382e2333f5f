"""geom: the classical footprint-fit baseline (``fleetsim.detector.geom``, thesis §7.3) on recordings.

For each evaluation variant (thesis §6.3: MR, MR+STC-OBJ, WH) a fresh recording of the
thesis protocol is made (``fleetsim.data.record``, EKF ego, seed 12; 30 s = 301 samples, the
quick run 6 s of MR only) and ``fleetsim.detector.geom.detect`` runs on every fused scan, with the
static-map crop at the ego's true pose (``crop_grt``), at its EKF estimate (``crop_ekf``)
and without a map (``no_map``). Scored by ``fleetsim.detector.evaluation.metrics.DetectionEvaluator``
against the true relative positions of the visible robots (centre inside the 224-pixel
grid, >= 5 beams): one-to-one matching within 0.5 m (AP also at 0.3 m). Keys per
variant and input: the evaluator's ``summary()``; ``detect_ms_median`` is the time of
one ``detect`` call with the crop, single process.
"""
from __future__ import annotations

import tempfile
import time

import numpy as np

from fleetsim.detector import geom
from fleetsim.detector.featurizer import StreamInfo
from fleetsim.detector.grids.robot_grid import THESIS
from fleetsim.detector.grids.representations import static_map_crop
from fleetsim.detector.evaluation.metrics import DetectionEvaluator, frame_ground_truth
from fleetsim.detector.recording import Recording

from fleetsim.benchmarks.runner.machine import machine_info

SEED = 12
INPUTS = ("crop_grt", "crop_ekf", "no_map")


def evaluate(rec: Recording) -> dict:
    """geom's summaries on one recording, per input, and its median detect time."""
    info = StreamInfo.from_manifest(rec.manifest, rec.occupancy())
    evs = {k: DetectionEvaluator() for k in INPUTS}
    times = []
    for s in rec.samples():
        gxy, gcls = frame_ground_truth(s, info.movers, info.object_robot_type, info.ego, THESIS)
        for k, pose in (("crop_grt", s["pose_true"]), ("crop_ekf", s["pose_est"])):
            crop = static_map_crop(info.occupancy, pose, THESIS)
            t0 = time.perf_counter()
            dets = geom.detect(s["fused"], static_crop=crop, grid=THESIS)
            times.append(time.perf_counter() - t0)
            evs[k].add(dets, gxy, gcls)
        evs["no_map"].add(geom.detect(s["fused"], grid=THESIS), gxy, gcls)
    return {**{k: ev.summary() for k, ev in evs.items()}, "detect_ms_median": float(np.median(times) * 1e3),
            "samples": len(rec)}


def run(quick: bool = False) -> dict:
    from fleetsim.data.record import RecordSpec, record
    variants, minutes = (("MR",), 0.1) if quick else (("MR", "MR+STC-OBJ", "WH"), 0.5)
    out = {"study": "geom", "quick": quick, "machine": machine_info(),
           "setup": {"seed": SEED, "minutes": minutes, "localization": "ekf", "match_radius_m": 0.5,
                     "config": repr(geom.GeomConfig())}, "variants": {}}
    for variant in variants:
        with tempfile.TemporaryDirectory() as tmp:
            record(RecordSpec.of_variant(variant, minutes=minutes, seed=SEED, localization="ekf"),
                   f"{tmp}/rec", progress=False)
            out["variants"][variant] = evaluate(Recording(f"{tmp}/rec"))
    return out


def _f(v) -> str:
    return "–" if v is None else f"{v:.3f}"


def table(result: dict) -> str:
    """Markdown summary: class-mean precision / recall, position error, AP, peak F1."""
    lines = ["| variant | input | precision | recall | pos. error (m) | AP@0.3 | AP@0.5 | peak F1@0.5 | "
             "class-agnostic P / R | detect with crop (ms) |", "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for variant, res in result["variants"].items():
        for k in INPUTS:
            s = res[k]
            ag = s["class_agnostic"]
            lines.append(f"| {variant} | {k} | {_f(s['precision'])} | {_f(s['recall'])} | {_f(s['pos_error_m'])} | "
                         f"{_f(s['ap_0.3'])} | {_f(s['ap_0.5'])} | {_f(s['peak_f1_0.5'])} | "
                         f"{_f(ag['precision'])} / {_f(ag['recall'])} | "
                         f"{res['detect_ms_median']:.0f} |")
    lines.append(f"\nMatch radius {result['setup']['match_radius_m']} m; {result['setup']['minutes']} min per "
                 f"variant, seed {result['setup']['seed']}.")
    return "\n".join(lines)
