"""The detector models by name, and what each one is: the table the command line reads.

Light on purpose (no torch, no numba): ``fleetsim eval / train / detect --model`` check a
name against it before anything heavy loads. A new model is one line in :data:`MODELS`;
the network itself goes in :mod:`fleetsim.detector.nets` (a test checks that every network built
there has its line here).
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ModelKind:
    """What the command line needs to know about a model.

    robots : it gives robot hypotheses (``cls`` task); otherwise dynamic pixels / beams.
    network : a torch network with a weights file (``fleetsim train`` trains it,
        ``fleetsim detect`` loads it); DIF has no parameters, geom is classical.
    classifier : its class heatmap goes through the extraction, so ``--preprocess``,
        ``--free-space`` and ``--classes`` apply.
    gate : it can gate a classifier's input (``--preprocess MODEL[:WEIGHTS]``).
    """

    robots: bool
    network: bool = True
    classifier: bool = False
    gate: bool = False


MODELS: dict[str, ModelKind] = {
    "dyn-stack": ModelKind(robots=False),
    "dyn-lstm": ModelKind(robots=False, gate=True),
    "dyn-map": ModelKind(robots=False, gate=True),
    "dif": ModelKind(robots=False, network=False, gate=True),
    "cls": ModelKind(robots=True, classifier=True),
    "cls-ray": ModelKind(robots=True, classifier=True),
    "cls-points": ModelKind(robots=True),       # scan points, its own map channel: no grid gate or extraction
    "geom": ModelKind(robots=True, network=False),
}


def names(**kind) -> tuple[str, ...]:
    """The model names whose :class:`ModelKind` has every given field, e.g.
    ``names(network=True)``; all of them without arguments."""
    return tuple(n for n, k in MODELS.items() if all(getattr(k, f) == v for f, v in kind.items()))
