"""Detector networks (torch): the thesis' models (§4.3, §5.3) in ``thesis`` and ``fast``
presets, and their ConvLSTM.

``build(model, preset)`` returns a :class:`~fleetsim.detector.nets.models.Network`; ``SPECS`` says
what each model reads and predicts.
"""
from __future__ import annotations

from fleetsim.detector.nets.convlstm import ConvLSTM, ConvLSTMCell, hard_sigmoid
from fleetsim.detector.nets.models import SPECS, Network, Dif, DynMap, DynStack, GridDetector, ModelSpec
from fleetsim.detector.nets.points import PointNet, PointNetConfig
from fleetsim.detector.nets.presets import NOT_IN_THESIS, PRESETS, config

MODELS = tuple(SPECS)            # the grid models; CLS-POINTS (fleetsim.detector.nets.points) reads scan points


def build(model: str, preset: str = "fast", n_classes: int = 2, arch: dict | None = None) -> Network:
    """A fresh model. ``dif`` has no parameters and no presets. ``arch`` (the fields of the
    preset's config, as a weights file stores them) overrides the preset, so weights keep
    loading when a preset changes."""
    if model == "dif":
        return Dif()
    cfg = config(model, preset)
    if arch is not None:
        cfg = type(cfg)(**{k: tuple(v) if isinstance(v, list) else v for k, v in arch.items()})
    if model == "dyn-stack":
        return DynStack(cfg)
    if model == "dyn-map":
        return DynMap(cfg)
    if model == "cls-points":
        return PointNet(cfg)
    return GridDetector(SPECS[model], cfg, n_classes)


__all__ = ["MODELS", "NOT_IN_THESIS", "PRESETS", "SPECS", "ConvLSTM", "ConvLSTMCell", "Network", "Dif",
           "DynMap", "DynStack", "GridDetector", "ModelSpec", "PointNet", "PointNetConfig", "build", "config", "hard_sigmoid"]
