"""Weights files: a model's parameters plus what it takes to trust them.

A weights file (``torch.save`` of a plain dict, format ``fleetsim-detector/1``) carries the
model name, preset and architecture config, the grid and localization mode it was trained
for, and metadata: the exact command, the code version, and every (world, seed) pair it was
trained on — so an evaluation can refuse data the model has seen. The shipped files live in
``detector/weights/<model>-<localization>.pt``.
"""
from __future__ import annotations

import dataclasses
from pathlib import Path

import torch

from fleetsim.core.errors import UsageError
from fleetsim.detector.grids.robot_grid import GridConfig
from fleetsim.detector.nets import Network, build

FORMAT = "fleetsim-detector/1"
SHIPPED_DIR = Path(__file__).with_name("weights")


class WeightsError(UsageError):
    """A weights file is missing, unreadable or does not fit what was asked for."""


def shipped_path(model: str, localization: str) -> Path:
    return SHIPPED_DIR / f"{model}-{localization}.pt"


def resolve(weights: str | Path, model: str, localization: str) -> Path:
    """``"shipped"`` -> the shipped file of ``model``/``localization``; else the path."""
    path = shipped_path(model, localization) if str(weights) == "shipped" else Path(weights)
    if not path.is_file():
        hint = (f"; shipped weights exist for: {', '.join(sorted(p.stem for p in SHIPPED_DIR.glob('*.pt'))) or 'none'}"
                if str(weights) == "shipped" else "")
        raise WeightsError(f"weights file {path} does not exist{hint}")
    return path


def save(path: str | Path, model: Network, preset: str, grid: GridConfig, localization: str,
         metadata: dict, extra: dict | None = None) -> None:
    """Write a weights file (parents created). ``extra`` holds optimiser state etc. for
    checkpoints; shipped files leave it out."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    arch = getattr(model, "config", None)
    blob = {"format": FORMAT, "model": model.spec.name, "preset": preset,
            "arch": dataclasses.asdict(arch) if arch is not None else None,
            "grid": dataclasses.asdict(grid), "localization": localization,
            "state_dict": model.state_dict(), "metadata": metadata, **(extra or {})}
    tmp = path.with_suffix(path.suffix + ".tmp")
    torch.save(blob, tmp)
    tmp.replace(path)


def read(path: str | Path) -> dict:
    """The raw dict of a weights file, checked for format."""
    path = Path(path)
    if not path.is_file():
        raise WeightsError(f"weights file {path} does not exist")
    try:
        blob = torch.load(path, map_location="cpu", weights_only=False)
    except Exception as err:            # torch raises many types for a corrupt file
        raise WeightsError(f"weights file {path} is not readable: {err}") from err
    if not isinstance(blob, dict) or blob.get("format") != FORMAT:
        raise WeightsError(f"weights file {path} is not a {FORMAT} file")
    return blob


def load(path: str | Path, model: str | None = None, localization: str | None = None):
    """``(model, blob)`` from a weights file; ``model`` / ``localization``, when given, must
    match what the file was trained as."""
    blob = read(path)
    for key, want in (("model", model), ("localization", localization)):
        if want is not None and blob[key] != want:
            raise WeightsError(f"weights file {path} holds a {key} {blob[key]!r}, not {want!r}")
    net = build(blob["model"], blob["preset"], arch=blob.get("arch"))
    try:
        net.load_state_dict(blob["state_dict"])
    except RuntimeError as err:
        raise WeightsError(f"weights file {path} does not fit {blob['model']} ({blob['preset']}): {err}") from err
    net.eval()
    return net, blob


def restore(path: str | Path, model: str, localization: str, net, optimizer, scheduler) -> dict:
    """Load a training checkpoint (``last.pt``) into ``net``, ``optimizer``, ``scheduler``
    and torch's RNG; returns the file's dict for the trainer's own state."""
    saved, blob = load(path, model=model, localization=localization)
    net.load_state_dict(saved.state_dict())
    optimizer.load_state_dict(blob["optimizer"])
    scheduler.load_state_dict(blob["scheduler"])
    torch.set_rng_state(blob["torch_rng"])
    return blob


def grid_of(blob: dict) -> GridConfig:
    return GridConfig(**blob["grid"])
