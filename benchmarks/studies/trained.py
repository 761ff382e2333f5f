"""Models a study trains for itself: a short schedule inside one sweep cell, then
:func:`fleetsim.data.evaluate.evaluate` on fresh seeds (the ``architecture`` and ``sim2real``
studies).

A cell (:func:`cell`) is a plain dict — it is the cell's cache key:

* ``model``, ``localization``; ``variant`` (a name for tables);
* ``training``: ``None`` (evaluate the shipped weights unchanged) or a dict with
  ``sim_preset`` (``thesis``; ``thesis-realistic`` for the realism profile),
  ``init_from`` (``None``: from scratch; ``"shipped"``: fine-tune the shipped weights, the
  thesis' CTD), ``arch`` (fields of the ``fast`` architecture config replaced), ``config``
  (fields of :class:`~fleetsim.detector.grids.train.TrainConfig` replaced, e.g. ``class_weights``) and
  ``schedule`` (:data:`SCHEDULE_KEYS` and ``seed``: the short schedule);
* ``evals``: ``[{"world", "preset"}, ...]``, ``eval_seeds``, ``eval_minutes``.

Training runs :class:`fleetsim.detector.grids.train.Trainer` on generated rooms
(:func:`fleetsim.data.training.generated_factory`, the data of ``fleetsim train``) into
``<cache>/fleetsim/bench/models/<hash of the training dict and code version>`` (resumable:
an interrupted cell continues its training; ``FLEETSIM_BENCH_MODELS`` moves the folder).
The result: ``training`` (``weights``, ``samples``, ``train_seconds``, ``final_loss``, the
schedule) and per evaluation the metrics of :func:`~fleetsim.data.evaluate.evaluate`
(``precision``, ``recall``, ``pos_error_m``, ``ap_0.3``, ``ap_0.5``, ``frames``,
``seconds``). A model trained from scratch has no operating point of its own: dynamic
detectors are scored at threshold 0.5, classifiers with the default extraction; a
fine-tuned one keeps its parent's (``<weights>.operating.json`` copied beside it).
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import shutil
from pathlib import Path

from fleetsim.core.provenance import portable_path
from fleetsim.benchmarks.runner.report import NONE
from fleetsim.benchmarks.runner.sweep import code_version

SCHEDULE_KEYS = ("epochs", "phase1_epochs", "streams", "samples_per_stream", "window")
EVAL_KEYS = ("precision", "recall", "pos_error_m", "ap_0.3", "ap_0.5", "frames", "seconds")
SHIPPED_SCHEDULE = "the shipped `fast` models: 12 epochs x 4 streams x 500 samples, 24,000 samples"


def schedule(cfg, seed: int | None = None) -> dict:
    """The short schedule of a study configuration (its fields :data:`SCHEDULE_KEYS`, ``train_seed``)."""
    return {**{k: getattr(cfg, k) for k in SCHEDULE_KEYS}, "seed": cfg.train_seed if seed is None else seed}


def schedule_label(s: dict) -> str:
    """The words every table of a short-trained model carries."""
    n = s["epochs"] * s["streams"] * s["samples_per_stream"]
    return (f"SHORT SCHEDULE (ours, not the thesis'): {s['epochs']} epochs x {s['streams']} streams x "
            f"{s['samples_per_stream']} samples = {n:,} samples of generated rooms (window {s['window']}"
            f"{', CLS ' + str(s['phase1_epochs']) + ' robot-only epoch(s) first' if s['phase1_epochs'] else ''}); "
            f"{SHIPPED_SCHEDULE}; the thesis trained ~10 h per model on a GPU.")


def models_root() -> Path:
    from fleetsim.benchmarks.runner.suite import default_cache
    return Path(os.environ.get("FLEETSIM_BENCH_MODELS") or default_cache("models"))


def model_dir(p: dict) -> Path:
    key = {k: p[k] for k in ("model", "localization")} | {"training": p["training"], "code": code_version()}
    return models_root() / hashlib.sha256(json.dumps(key, sort_keys=True).encode()).hexdigest()[:20]


def train(p: dict) -> dict:
    """Train the cell's model (or finish its interrupted training); what it did."""
    from fleetsim.detector.grids.online import operating_path
    from fleetsim.detector.grids.train import Trainer, TrainConfig, train_preset
    from fleetsim.detector.weights import shipped_path
    from fleetsim.data.scan_rate import trained_at
    from fleetsim.data.training import generated_factory
    t = p["training"]
    s = dict(t["schedule"])
    if p["model"] not in ("cls", "cls-ray"):
        s["phase1_epochs"] = 0                  # robot-only points are a classifier phase (§5.4)
    changes = {**{k: tuple(v) if isinstance(v, list) else v for k, v in t["config"].items()}, **s}
    cfg = TrainConfig(**{**dataclasses.asdict(train_preset(p["model"], "fast")), **changes})
    out = model_dir(p)
    init = shipped_path(p["model"], p["localization"]) if t["init_from"] == "shipped" else None
    trainer = Trainer(p["model"], "fast", p["localization"], out,
                      generated_factory(cfg.seed, cfg.streams, t["sim_preset"], p["model"] == "dyn-stack"), cfg,
                      init_from=init, arch=t["arch"] or None,
                      metadata={"command": f"fleetsim.benchmarks.studies.trained ({p['variant']})", **trained_at(t["sim_preset"]),
                                "data": f"generated rooms (fleetsim.data.stream.stream, seed {cfg.seed})"})
    trainer.resume()
    trainer.fit(progress=False)
    weights = trainer.export(out / "model.pt")
    inherited = init is not None and operating_path(init).exists()
    if inherited:                         # a fine-tuned model keeps its parent's operating point
        shutil.copyfile(operating_path(init), operating_path(weights))
    h = trainer.history
    return {"weights": portable_path(weights), "samples": cfg.epochs * cfg.streams * cfg.samples_per_stream,
            "train_seconds": sum(r["seconds"] for r in h), "final_loss": h[-1]["train_loss"] if h else None,
            "schedule": s, "arch": t["arch"], "config": t["config"], "sim_preset": t["sim_preset"],
            "init_from": t["init_from"], "operating_point": "the shipped model's" if inherited else "threshold 0.5"}


def evaluate_all(p: dict, weights: str) -> list[dict]:
    from fleetsim.data.evaluate import EvalSpec, evaluate
    from fleetsim.sim.episode import Episode
    out = []
    for ev in p["evals"]:
        r = evaluate(EvalSpec(p["model"], weights, Episode(ev["world"], preset=ev["preset"]), p["localization"],
                              tuple(p["eval_seeds"]), p["eval_minutes"]), progress=False)
        out.append({**ev, **{k: r.get(k) for k in EVAL_KEYS}})
    return out


def cell(p: dict) -> dict:
    """Train (unless ``training`` is None), then evaluate: see the module docstring."""
    from fleetsim.detector.weights import WeightsError
    try:
        training = train(p) if p["training"] is not None else None
        evals = evaluate_all(p, str(model_dir(p) / "model.pt") if training else "shipped")
    except WeightsError as err:            # no shipped weights to evaluate or fine-tune
        return {"training": None, "missing": str(err), "evals": []}
    return {"training": training, "evals": evals}


# ---------------------------------------------------------------- table cells --
def pct(v) -> str:
    return NONE if v is None else f"{100 * v:.2f}"


def beside(ours, thesis, scale: float = 100.0, fmt: str = "{:.2f}") -> tuple[str, str, str]:
    """``ours`` (a fraction, or metres with ``scale=1``), the thesis' figure (percent or
    metres) and the difference ours - thesis, as table cells."""
    o = None if ours is None else scale * ours
    cells = (NONE if o is None else fmt.format(o), NONE if thesis is None else fmt.format(thesis))
    diff = NONE if o is None or thesis is None else ("{:+" + fmt[2:]).format(o - thesis)
    return cells + (diff,)


def training_cell(r: dict) -> str:
    t = r.get("training")
    if t is None:
        return "shipped, unchanged"
    took = f"{t['train_seconds'] / 60:.1f} min" if t["train_seconds"] >= 60 else f"{t['train_seconds']:.0f} s"
    return f"{took}, {t['samples']:,} samples"
