"""detector-speed: the online detection pipeline on one core (thesis §6.1: 3–5 Hz on a
2-core laptop).

Keys: ``pipeline_hz`` — :class:`fleetsim.detector.grids.online.OnlineDetector` steps per second with the
``fast`` CLS: binary grid of the fused scan, the network (stateful, one frame), position
extraction; ``thesis_pipeline_hz`` — the same with the ``thesis`` CLS; ``extract_ms`` —
median milliseconds of :func:`fleetsim.detector.grids.extract.extract_hypotheses` on noisy synthetic
heatmaps (3 robot discs, uniform background noise, speckle above the threshold);
``grid_ms`` — the grid alone; ``fleet_pipeline_hz`` — the fleet's learned detector as the
cooperative layer runs it (:func:`fleetsim.coop.detectors.points_detector`: CLS-POINTS with its
shipped EKF weights and the world's static map, behind class tracking); ``fleet_pipeline_hz_loaded``
— the same beside a competing load the cell starts and stops itself
(:func:`fleetsim.benchmarks.runner.load.competing_load`: ``load_processes`` busy, non-niced
processes, one per core), repeats alternating with the alone ones, and ``fleet_loaded_ratio`` =
``fleet_pipeline_hz_loaded / fleet_pipeline_hz``, beside ``load_reference_ratio``: the same ratio
of a plain Python loop in the same cell (:func:`fleetsim.benchmarks.runner.load.reference_ratio`),
the cap a shared machine sets; ``points_pipeline_hz`` — the same figure under the model's name;
``gated_cls_pipeline_hz`` — the thesis' CLS behind its DYN-MAP gate with the free-space check
(:func:`fleetsim.coop.detectors.fleet_detector`, ``fleetsim coop --detector cls``), and
``points_over_gated_cls``, the learned detector's rate over it, measured in the same run; ``models`` — per model, median forward milliseconds of one
frame in the ``fast`` and ``thesis`` presets and their ratio, on one torch thread. Speed
does not depend on the weights' values, so fresh networks are timed (seeded). The
pipelines run with the library's default thread settings (``OnlineDetector.torch_threads``;
numba's kernels are single-threaded), as the command line runs them.

Data: fused scans and EKF poses of a Care-O-bot driving ``world`` (the ``machine_room``,
seed 0). A timing study on the sweep runner: its cells (the two pipelines, extraction, the
grid, one per model) run one after another in one process and are never reused.
Configuration: ``benchmarks/studies/detector-speed.yaml``.
"""
from __future__ import annotations

import itertools
import time
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import torch

from fleetsim.core.errors import UnknownName, UsageError
from fleetsim.core.thesis import THESIS_ONLINE, THESIS_ONLINE_HZ
from fleetsim.detector import nets
from fleetsim.detector.grids.extract import extract_hypotheses
from fleetsim.detector.grids.robot_grid import THESIS, pixel_centers, scan_binary_grid
from fleetsim.detector.grids.online import OnlineDetector
from fleetsim.detector.threads import torch_threads
from fleetsim import World

from fleetsim.benchmarks.runner.load import competing_load, reference_ratio
from fleetsim.benchmarks.runner.machine import machine_info, median_rate
from fleetsim.benchmarks.runner.report import NONE, Table
from fleetsim.benchmarks.runner.suite import Study
from fleetsim.benchmarks.runner.sweep import Sweep

MODELS = ("dyn-stack", "dyn-lstm", "dyn-map", "cls", "cls-ray")


@dataclass(frozen=True)
class DetectorSpeedConfig:
    world: str
    seed: int
    scans: int                  # simulated scans cycled through the pipeline
    heatmaps: int               # synthetic heatmaps cycled through the extraction
    calls: int                  # calls per repeat (the thesis pipeline: calls // 10, at least 3)
    repeats: int                # repeats; the median rate is reported
    model_repeats_fast: int     # timed forward passes per model, fast preset
    model_repeats_thesis: int   # the same, thesis preset
    models: tuple[str, ...]

    def __post_init__(self):
        bad = [m for m in self.models if m not in MODELS]
        if bad:
            raise UnknownName(f"detector-speed: unknown model(s) {bad}; models: {', '.join(MODELS)}")
        if min(self.scans, self.heatmaps, self.calls, self.repeats, self.model_repeats_fast,
               self.model_repeats_thesis) < 1:
            raise UsageError("detector-speed: every count must be >= 1")


@lru_cache(maxsize=2)
def _scans(world: str, seed: int, steps: int) -> list:
    w = World(world, ("cob", "raw"), localization="ekf", seed=seed)
    out = []
    for _ in range(steps):
        obs = w.step()["cob_0"]
        out.append((obs.fused, obs.estimate.pose.copy()))
    return out


def noisy_heatmaps(n: int, seed: int = 0) -> list[np.ndarray]:
    """(3, S, S) class probabilities: 3 discs of 0.3 m at p ~0.9, background noise up to 0.4
    and ~300 speckle pixels per class channel above 0.5."""
    rng = np.random.default_rng(seed)
    centres = pixel_centers(THESIS)
    out = []
    for _ in range(n):
        p = rng.uniform(0, 0.4, (3, THESIS.size_px, THESIS.size_px))
        for ch in (1, 2):
            speckle = rng.integers(0, THESIS.size_px, (300, 2))
            p[ch, speckle[:, 0], speckle[:, 1]] = rng.uniform(0.5, 1.0, 300)
        for _ in range(3):
            x, y = rng.uniform(-5, 5, 2)
            disc = np.hypot(centres[..., 0] - x, centres[..., 1] - y) <= 0.3
            p[rng.integers(1, 3)][disc] = rng.uniform(0.7, 1.0, disc.sum())
        out.append(p)
    return out


def _pipeline_hz(preset: str, scans, calls: int, repeats: int) -> float:
    torch.manual_seed(0)
    return _steps_per_s(OnlineDetector(nets.build("cls", preset), THESIS), scans, calls, repeats)


def _fleet_pipeline_hz(world: str, seed: int, scans, calls: int, repeats: int) -> dict | None:
    """The same for the fleet's learned detector (:func:`fleetsim.coop.detectors.points_detector`:
    CLS-POINTS, shipped EKF weights, behind class tracking): ``hz`` alone and ``hz_loaded``
    beside :func:`competing_load`, repeats alternating; None when the weights are not shipped."""
    from fleetsim.coop.detectors import points_detector
    from fleetsim.detector.weights import shipped_path
    if not shipped_path("cls-points", "ekf").is_file():
        return None
    det = points_detector(World(world, ("cob", "raw"), localization="ekf", seed=seed), "cob_0")
    it = itertools.cycle(scans)
    det.step(*next(it))
    alone, loaded, processes = [], [], None
    for _ in range(repeats):
        alone.append(median_rate(lambda: det.step(*next(it)), 1, calls, 1))
        with competing_load() as processes:
            loaded.append(median_rate(lambda: det.step(*next(it)), 1, calls, 1))
    return {"hz": float(np.median(alone)), "hz_loaded": float(np.median(loaded)), "load_processes": processes,
            "load_reference_ratio": reference_ratio()}


def _gated_cls_pipeline_hz(world: str, seed: int, scans, calls: int, repeats: int) -> float:
    """The same for the thesis' CLS behind its DYN-MAP gate with the free-space check
    (:func:`fleetsim.coop.detectors.fleet_detector`: ``fleetsim coop --detector cls``)."""
    from fleetsim.coop.detectors import fleet_detector
    torch.manual_seed(0)
    det = fleet_detector(World(world, ("cob", "raw"), localization="ekf", seed=seed), "cob_0")
    return _steps_per_s(det, scans, calls, repeats)


def _steps_per_s(det, scans, calls: int, repeats: int) -> float:
    """Median steps per second of ``det`` over ``scans`` (cycled), after one warm-up step."""
    it = itertools.cycle(scans)
    det.step(*next(it))
    return median_rate(lambda: det.step(*next(it)), 1, calls, repeats)


def _model_ms(model: str, preset: str, repeats: int) -> float:
    torch.manual_seed(0)
    net = nets.build(model, preset).eval()
    spec = nets.SPECS[model]
    x = torch.rand(1, 1, 1, 10, 541) * 30 if model == "dyn-stack" else \
        (torch.rand(1, 1, len(spec.inputs), THESIS.size_px, THESIS.size_px) > 0.98).float()
    times = []
    with torch.no_grad(), torch_threads(1):
        _, state = net(x)
        for _ in range(repeats):
            t0 = time.perf_counter()
            _, state = net(x, state)
            times.append(time.perf_counter() - t0)
    return 1000 * float(np.median(times))


def cell(p: dict) -> dict:
    """One timing: ``kind`` pipeline (``preset``), extract, grid or model (``model``)."""
    calls, repeats = p.get("calls"), p.get("repeats")
    if p["kind"] == "pipeline":
        scans = _scans(p["world"], p["seed"], p["scans"])
        if p["preset"] == "fleet":
            fleet = _fleet_pipeline_hz(p["world"], p["seed"], scans, calls, repeats)
            return {**(fleet or {"hz": None}), "calls": calls, "repeats": repeats}
        if p["preset"] == "gated-cls":
            return {"hz": _gated_cls_pipeline_hz(p["world"], p["seed"], scans, calls, repeats), "calls": calls,
                    "repeats": repeats}
        if p["preset"] == "thesis":
            calls, repeats = max(calls // 10, 3), max(repeats // 2, 1)
        return {"hz": _pipeline_hz(p["preset"], scans, calls, repeats), "calls": calls, "repeats": repeats}
    if p["kind"] == "extract":
        hm = itertools.cycle(noisy_heatmaps(p["heatmaps"]))
        extract_hypotheses(next(hm))
        return {"ms": 1000 / median_rate(lambda: extract_hypotheses(next(hm)), 1, calls, repeats)}
    if p["kind"] == "grid":
        it = itertools.cycle(_scans(p["world"], p["seed"], p["scans"]))
        return {"ms": 1000 / median_rate(lambda: scan_binary_grid(next(it)[0], THESIS), 1, calls, repeats)}
    if p["kind"] == "model":
        fast = _model_ms(p["model"], "fast", p["model_repeats_fast"])
        thesis = _model_ms(p["model"], "thesis", p["model_repeats_thesis"])
        return {"fast_ms": fast, "thesis_ms": thesis, "speedup": thesis / fast}
    raise ValueError(f"detector-speed: unknown cell kind {p['kind']!r}")


def _sweeps(cfg: DetectorSpeedConfig) -> list[Sweep]:
    base = {k: getattr(cfg, k) for k in ("world", "seed", "scans", "heatmaps", "calls", "repeats")}
    cells = [{"kind": "pipeline", "preset": "fast", **base}, {"kind": "pipeline", "preset": "thesis", **base},
             {"kind": "extract", **base}, {"kind": "grid", **base}, {"kind": "pipeline", "preset": "fleet", **base},
             {"kind": "pipeline", "preset": "gated-cls", **base}]
    cells += [{"kind": "model", "model": m, "model_repeats_fast": cfg.model_repeats_fast,
               "model_repeats_thesis": cfg.model_repeats_thesis} for m in cfg.models]
    return [Sweep("detector-speed", "fleetsim.benchmarks.studies.detector_speed:cell", tuple(cells), concurrent=False, cached=False)]


def _summarize(cfg: DetectorSpeedConfig, results: list[list[dict]], quick: bool) -> dict:
    fast, thesis, extract, grid, fleet, gated, *models = results[0]
    measured = fleet["hz"] is not None
    return {
        "study": "detector-speed", "quick": quick, "machine": machine_info(),
        "torch_threads": OnlineDetector.torch_threads,
        "pipeline_hz": fast["hz"], "thesis_pipeline_hz": thesis["hz"], "extract_ms": extract["ms"],
        "grid_ms": grid["ms"], "fleet_pipeline_hz": fleet["hz"], "fleet_pipeline_hz_loaded": fleet.get("hz_loaded"),
        "load_processes": fleet.get("load_processes"),
        "fleet_loaded_ratio": fleet["hz_loaded"] / fleet["hz"] if measured else None,
        "load_reference_ratio": fleet.get("load_reference_ratio"),
        "points_pipeline_hz": fleet["hz"], "gated_cls_pipeline_hz": gated["hz"],
        "points_over_gated_cls": fleet["hz"] / gated["hz"] if measured else None,
        "models": dict(zip(cfg.models, models)),
        "setup": {"world": cfg.world, "seed": cfg.seed, "scans": cfg.scans, "heatmaps": cfg.heatmaps,
                  "calls": cfg.calls, "repeats": cfg.repeats, "grid_px": THESIS.size_px},
    }


def _hz(hz: float | None) -> str:
    return NONE if hz is None else f"{hz:.1f}"


def _ratio(hz: float) -> str:
    return f"{hz / THESIS_ONLINE_HZ[1]:.1f}–{hz / THESIS_ONLINE_HZ[0]:.1f}x"


def _tables(s: dict) -> list[Table]:
    """Our rates beside the thesis' (§6.1: 3–5 Hz online on a 2-core laptop)."""
    th = f"{THESIS_ONLINE_HZ[0]:g}–{THESIS_ONLINE_HZ[1]:g} (§6.1)"
    rows = (("online pipeline, fast CLS (Hz, one core)", f"{s['pipeline_hz']:.1f}", th, _ratio(s["pipeline_hz"])),
            ("online pipeline, thesis CLS (Hz, one core)", f"{s['thesis_pipeline_hz']:.1f}", th,
             _ratio(s["thesis_pipeline_hz"])),
            ("extraction on noisy heatmaps (ms)", f"{s['extract_ms']:.2f}", NONE, NONE),
            ("the fleet's learned detector: CLS-POINTS with class tracking, shipped EKF weights (Hz, one core)",
             _hz(s.get("fleet_pipeline_hz")), th, NONE if s.get("fleet_pipeline_hz") is None
             else _ratio(s["fleet_pipeline_hz"])),
            ("the thesis' CLS behind its DYN-MAP gate, free-space check (Hz, one core)",
             _hz(s.get("gated_cls_pipeline_hz")), th, NONE if s.get("gated_cls_pipeline_hz") is None
             else _ratio(s["gated_cls_pipeline_hz"])),
            ("binary grid (ms)", f"{s['grid_ms']:.2f}", NONE, NONE))
    if s.get("fleet_pipeline_hz_loaded") is not None:
        rows += ((f"the same beside {s['load_processes']} busy processes, one per core (Hz, same run)",
                  f"{s['fleet_pipeline_hz_loaded']:.1f}", NONE, NONE),
                 ("loaded / alone (target >= 0.4)", f"{s['fleet_loaded_ratio']:.2f}", NONE, NONE),
                 ("the same for a plain Python loop: the share the machine leaves", f"{s['load_reference_ratio']:.2f}",
                  NONE, NONE))
    models = tuple((m, f"{v['fast_ms']:.2f}", f"{v['thesis_ms']:.2f}", f"{v['speedup']:.1f}x", NONE)
                   for m, v in s["models"].items())
    return [Table("detector speed", ("measure", "ours", "thesis", "ours / thesis"), rows,
                  "The thesis' CPU was a 2-core notebook (§6.1), ours one core of this machine: compare loosely."),
            Table("one forward pass per model (ms, one frame, one thread)",
                  ("model", "fast", "thesis preset", "speed-up", "thesis"), models,
                  "The thesis times no single network.")]


def _plots(s: dict) -> dict:
    def rates(fig):
        ax = fig.add_subplot()
        names = ["fast CLS", "thesis CLS"]
        ax.bar(names, [s["pipeline_hz"], s["thesis_pipeline_hz"]], color=["C0", "C1"])
        ax.axhspan(*THESIS_ONLINE_HZ, color="tab:gray", alpha=0.3, label=f"thesis {THESIS_ONLINE} (§6.1)")
        ax.set_ylabel("online pipeline (Hz, one core)")
        ax.set_title("online detection pipeline")
        ax.legend(fontsize=8)

    def models(fig):
        ax = fig.add_subplot()
        names = list(s["models"])
        x = np.arange(len(names))
        ax.bar(x - 0.2, [s["models"][m]["fast_ms"] for m in names], 0.4, label="fast")
        ax.bar(x + 0.2, [s["models"][m]["thesis_ms"] for m in names], 0.4, label="thesis preset")
        ax.set_xticks(x, names)
        ax.set_yscale("log")
        ax.set_ylabel("forward pass (ms, one frame)")
        ax.set_title("network cost per frame")
        ax.legend(fontsize=8)
    return {"pipeline": rates, "models": models}


STUDY = Study("detector-speed", DetectorSpeedConfig, _sweeps, _summarize, _tables, _plots)
run = STUDY.run
table = STUDY.table
