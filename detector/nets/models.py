"""The thesis' detectors as torch modules (§4.3, §5.3), and DIF.

Every model maps a window of inputs ``(B, L, C, H, W)`` (``C`` = the representations of
:attr:`ModelSpec.inputs` as channels) to logits and returns ``(logits, state)``; the state
is a list (the ConvLSTMs', empty for feed-forward models) to pass into the next window of
the same streams. Logits are ``(B, L, 1, H, W)`` for the dynamic grid detectors,
``(B, L, C + 1, H, W)`` for the classifiers (channel 0 background), and ``(B, L, n)`` for
DYN-STACK (one value per beam of the current scan). :meth:`Network.probabilities` applies
the head (sigmoid or softmax over classes).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import torch
from torch import Tensor, nn
from torch.nn import functional as F

from fleetsim.detector.nets.blocks import GridNet, GridNetConfig


@dataclass(frozen=True)
class ModelSpec:
    """What a model reads and predicts."""

    name: str
    inputs: tuple[str, ...]      # representations (fleetsim.detector.featurizer.REPRESENTATIONS)
    target: str                  # target kind (fleetsim.detector.featurizer.Featurizer.targets)
    head: str                    # "sigmoid" or "softmax"
    task: str                    # "dyn" (per-pixel / per-beam dynamic) or "cls"


SPECS = {
    "dyn-stack": ModelSpec("dyn-stack", ("stack",), "semi_beams", "sigmoid", "dyn"),
    "dyn-lstm": ModelSpec("dyn-lstm", ("accumulated",), "semi_pixels", "sigmoid", "dyn"),
    "dyn-map": ModelSpec("dyn-map", ("binary", "static_crop"), "fully_pixels", "sigmoid", "dyn"),
    "dif": ModelSpec("dif", ("binary", "static_crop"), "fully_pixels", "sigmoid", "dyn"),
    "cls": ModelSpec("cls", ("binary",), "classes", "softmax", "cls"),
    "cls-ray": ModelSpec("cls-ray", ("raytraced",), "classes", "softmax", "cls"),
}


class Network(nn.Module):
    """Base: a spec, a forward pass returning logits, and the head."""

    spec: ModelSpec
    recurrent: bool = False

    def probabilities(self, logits: Tensor) -> Tensor:
        if self.spec.head == "softmax":
            return torch.softmax(logits, dim=-3)
        return torch.sigmoid(logits)


GRID_INPUTS = ("binary", "raytraced", "accumulated", "static_crop")   # representations a GridNet can read


class GridDetector(Network):
    """DYN-LSTM, CLS and CLS-RAY: a :class:`GridNet` with the spec's head. A config with
    ``inputs`` reads those representations instead of the spec's (the input ablations of
    thesis Tables 6.1/6.2); the detector's ``spec`` says so, so training and online use
    build what it reads."""

    def __init__(self, spec: ModelSpec, cfg: GridNetConfig, n_classes: int = 2):
        super().__init__()
        if cfg.inputs:
            bad = [k for k in cfg.inputs if k not in GRID_INPUTS]
            if bad:
                raise ValueError(f"GridNetConfig.inputs: {bad} are not grid representations; known: {GRID_INPUTS}")
            spec = dataclasses.replace(spec, inputs=tuple(cfg.inputs))
        self.spec, self.config = spec, cfg
        out = n_classes + 1 if spec.head == "softmax" else 1
        self.net = GridNet(cfg, len(spec.inputs), out)
        self.recurrent = self.net.recurrent

    def forward(self, x: Tensor, state: list | None = None, reset: Tensor | None = None):
        return self.net(x, state, reset)


@dataclass(frozen=True)
class DynMapConfig:
    """DYN-MAP (§4.3.3): conv ``filters`` x ``kernel`` ReLU, dropout, output conv, sigmoid."""

    filters: int = 32
    kernel: int = 5
    out_kernel: int = 3
    dropout: float = 0.1


class DynMap(Network):
    """DYN-MAP: scan map + static-map crop (2 channels) -> fully-dynamic logits."""

    def __init__(self, cfg: DynMapConfig):
        super().__init__()
        self.spec, self.config = SPECS["dyn-map"], cfg
        self.conv = nn.Conv2d(2, cfg.filters, cfg.kernel, padding=cfg.kernel // 2)
        self.drop = nn.Dropout(cfg.dropout)
        self.out = nn.Conv2d(cfg.filters, 1, cfg.out_kernel, padding=cfg.out_kernel // 2)

    def forward(self, x: Tensor, state=None, reset=None):
        B, L = x.shape[:2]
        y = self.out(self.drop(F.relu(self.conv(x.flatten(0, 1)))))
        return y.unflatten(0, (B, L)), []


class Dif(Network):
    """DIF (§6.6, Table 6.7): a pixel is dynamic where the scan map is occupied and the
    static-map crop is not. No parameters; logits are +-``sharpness``."""

    def __init__(self, sharpness: float = 20.0):
        super().__init__()
        self.spec = SPECS["dif"]
        self.sharpness = sharpness

    def forward(self, x: Tensor, state=None, reset=None):
        dyn = (x[:, :, 0:1] > 0.5) & (x[:, :, 1:2] < 0.5)
        return (dyn.to(x.dtype) * 2 - 1) * self.sharpness, []


@dataclass(frozen=True)
class DynStackConfig:
    """DYN-STACK (§4.3.1): three conv + max-pool levels over the k x n stack, step-wise
    up-sampling along the beams only, dropout after every conv but the last, sigmoid."""

    channels: tuple[int, ...] = (32, 64, 128)
    kernel: int = 3
    dropout: float = 0.1
    range_scale_m: float = 30.0     # ranges are divided by this first (the S300's range_max)
    diff_scale_m: float | None = None   # fast preset: a second channel tanh((r_j - r_now) / this)


class DynStack(Network):
    """DYN-STACK: stacked 1-D scans ``(B, L, 1, k, n)`` -> per-beam logits ``(B, L, n)``.

    With ``diff_scale_m`` (the ``fast`` preset; not in the thesis) the first convolution
    also reads each scan's change against the current one, ``tanh((r_j - r_now) /
    diff_scale_m)``. Divided by the 30 m range scale alone, a robot moving 3 cm between
    scans changes its input by 0.001: a small net trained on a CPU budget learned only the
    prior and flagged nothing; with the channel it learns them (docs/detector.md, "Presets";
    ``tests/test_train.py::test_fast_dyn_stack_learns_moving_beams``).
    """

    def __init__(self, cfg: DynStackConfig):
        super().__init__()
        self.spec, self.config = SPECS["dyn-stack"], cfg
        pad = cfg.kernel // 2
        self.down = nn.ModuleList()
        c = 1 if cfg.diff_scale_m is None else 2
        for w in cfg.channels:
            self.down.append(nn.Conv2d(c, w, cfg.kernel, padding=pad))
            c = w
        self.up = nn.ModuleList()
        for w in reversed(cfg.channels[:-1]):
            self.up.append(nn.Conv1d(c, w, cfg.kernel, padding=pad))
            c = w
        self.out = nn.Conv1d(c, 1, cfg.kernel, padding=pad)
        self.drop = nn.Dropout(cfg.dropout)
        self.scale = cfg.range_scale_m

    def forward(self, x: Tensor, state=None, reset=None):
        B, L = x.shape[:2]
        y = x.flatten(0, 1)
        if self.config.diff_scale_m is None:
            y = y / self.scale
        else:
            y = torch.cat([y / self.scale, torch.tanh((y - y[:, :, -1:]) / self.config.diff_scale_m)], dim=1)
        widths = []
        for layer in self.down:
            y = self.drop(F.relu(layer(y)))
            widths.append(y.shape[-1])
            y = F.max_pool2d(y, 2, ceil_mode=True)
        y = y.mean(dim=2)                          # (N, C, n / 8): the window folded away
        for layer, n in zip(self.up, reversed(widths[1:])):
            y = self.drop(F.relu(layer(F.interpolate(y, size=n, mode="nearest"))))
        y = self.out(F.interpolate(y, size=widths[0], mode="nearest"))
        return y[:, 0].unflatten(0, (B, L)), []
