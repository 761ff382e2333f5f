"""The layer stacks the thesis' grid networks are made of (§4.3, §5.3).

:class:`GridNet` is one configurable encoder–(middle)–decoder with a stack of stateful
ConvLSTMs either at the bottleneck or after the decoder, and a final convolution that
returns logits. With an empty encoder and the ConvLSTMs at the output it is DYN-LSTM
(§4.3.2); with a three-level encoder, two middle convolutions, a decoder and the ConvLSTMs
at the output it is CLS (§5.3). The ``fast`` presets move the recurrence to the bottleneck
and add skip connections (ours, see :mod:`fleetsim.detector.nets.presets`).
"""
from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import Tensor, nn
from torch.nn import functional as F

from fleetsim.detector.nets.convlstm import ConvLSTM


@dataclass(frozen=True)
class GridNetConfig:
    """Shape of a :class:`GridNet`. Channel tuples may be empty."""

    stem: int = 0                       # >0: a stride-2 3x3 conv stem of this width; the net
                                        # runs at half resolution, logits are up-sampled x2
    encoder: tuple[int, ...] = ()       # conv + ReLU + max-pool 2 per level
    conv_kernel: int = 3                # kernel of the stem, encoder and decoder convs (Table 6.2 "All Layers 5x5")
    middle: tuple[int, ...] = ()        # conv + ReLU at the bottleneck
    middle_kernel: int = 3
    lstm: tuple[int, ...] = ()          # stateful ConvLSTM channels
    lstm_at: str = "output"             # "bottleneck" or "output" (after the decoder)
    lstm_kernel: int = 3
    peepholes: bool = False             # Keras ConvLSTM2D has none (docs/design.md)
    recurrent_activation: str = "hard_sigmoid"
    skips: bool = False                 # U-Net style skip connections in the decoder
    norm: bool = False                  # batch normalisation after every hidden conv (not in the thesis)
    out_kernel: int = 3
    inputs: tuple[str, ...] = ()        # representations read; empty: the model's own (SPECS). Table 6.1/6.2 ablations
    dropout: float = 0.1                # after convolutions (§4.3, §5.3)
    lstm_dropout: float = 0.1           # ConvLSTM input dropout (§4.3.2, §5.3)
    lstm_recurrent_dropout: float = 0.05

    def __post_init__(self):
        if self.lstm_at not in ("bottleneck", "output"):
            raise ValueError(f"GridNetConfig.lstm_at must be 'bottleneck' or 'output', got {self.lstm_at!r}")
        for name in ("conv_kernel", "middle_kernel", "lstm_kernel", "out_kernel"):
            if getattr(self, name) % 2 != 1:
                raise ValueError(f"GridNetConfig.{name} must be odd, got {getattr(self, name)}")

    @property
    def downsampling(self) -> int:
        return 2 ** (len(self.encoder) + (self.stem > 0))


def conv(cin: int, cout: int, k: int = 3, norm: bool = False, stride: int = 1) -> nn.Module:
    """A 'same'-padded convolution, optionally followed by batch normalisation."""
    c = nn.Conv2d(cin, cout, k, stride=stride, padding=k // 2, bias=not norm)
    return nn.Sequential(c, nn.BatchNorm2d(cout)) if norm else c


class GridNet(nn.Module):
    """``(B, L, C_in, H, W) -> logits (B, L, C_out, H, W)``; H and W divisible by
    ``2 ** len(encoder)``. ``forward`` returns ``(logits, state)``: the ConvLSTMs' states
    (a list, empty for a net without recurrence)."""

    def __init__(self, cfg: GridNetConfig, in_channels: int, out_channels: int):
        super().__init__()
        self.cfg = cfg
        self.drop = nn.Dropout(cfg.dropout)
        self.encoder = nn.ModuleList()
        widths, c = [], in_channels
        self.stem = conv(c, cfg.stem, cfg.conv_kernel, cfg.norm, stride=2) if cfg.stem else None
        c = cfg.stem or c
        for w in cfg.encoder:
            self.encoder.append(conv(c, w, cfg.conv_kernel, cfg.norm))
            widths.append(w)
            c = w
        self.middle = nn.ModuleList()
        for w in cfg.middle:
            self.middle.append(conv(c, w, cfg.middle_kernel, cfg.norm))
            c = w
        self.lstm_bottleneck, c = self._lstms(c) if cfg.lstm_at == "bottleneck" else (nn.ModuleList(), c)
        self.decoder = nn.ModuleList()
        for skip in reversed(widths):
            self.decoder.append(conv(c + (skip if cfg.skips else 0), skip, cfg.conv_kernel, cfg.norm))
            c = skip
        self.lstm_output, c = self._lstms(c) if cfg.lstm_at == "output" else (nn.ModuleList(), c)
        self.out = conv(c + (cfg.stem if cfg.stem and cfg.skips else 0), out_channels, cfg.out_kernel)

    def _lstms(self, c: int) -> tuple[nn.ModuleList, int]:
        cfg, layers = self.cfg, nn.ModuleList()
        for w in cfg.lstm:
            layers.append(ConvLSTM(c, w, cfg.lstm_kernel, cfg.peepholes, cfg.lstm_dropout,
                                   cfg.lstm_recurrent_dropout, cfg.recurrent_activation))
            c = w
        return layers, c

    @property
    def recurrent(self) -> bool:
        return len(self.cfg.lstm) > 0

    def forward(self, x: Tensor, state: list | None = None, reset: Tensor | None = None):
        B, L, _, H, W = x.shape
        if H % self.cfg.downsampling or W % self.cfg.downsampling:
            raise ValueError(f"GridNet: grid {H}x{W} must be divisible by {self.cfg.downsampling}")
        state = list(state) if state is not None else [None] * len(self.cfg.lstm)
        new_state: list = []
        y = x.flatten(0, 1)
        skips = []
        if self.stem is not None:
            y = stem = self.drop(F.relu(self.stem(y)))
        for layer in self.encoder:
            y = self.drop(F.relu(layer(y)))
            skips.append(y)
            y = F.max_pool2d(y, 2)
        for i, layer in enumerate(self.middle):
            y = F.relu(layer(y))
            if i < len(self.middle) - 1:     # no dropout after the last middle conv (§5.3)
                y = self.drop(y)
        y = self._run_lstms(self.lstm_bottleneck, y, B, L, state, new_state, reset)
        for layer, skip in zip(self.decoder, reversed(skips)):
            y = F.interpolate(y, scale_factor=2, mode="nearest")
            if self.cfg.skips:
                y = torch.cat([y, skip], dim=1)
            y = self.drop(F.relu(layer(y)))
        y = self._run_lstms(self.lstm_output, y, B, L, state, new_state, reset)
        if self.stem is not None:
            if self.cfg.skips:
                y = torch.cat([y, stem], dim=1)
            logits = F.interpolate(self.out(y), size=(H, W), mode="bilinear", align_corners=False)
        else:
            logits = self.out(y)
        return logits.unflatten(0, (B, L)), new_state

    @staticmethod
    def _run_lstms(layers, y, B, L, state, new_state, reset):
        if not len(layers):
            return y
        y = y.unflatten(0, (B, L))
        for layer in layers:
            y, s = layer(y, state[len(new_state)], reset)
            new_state.append(s)
        return y.flatten(0, 1)
