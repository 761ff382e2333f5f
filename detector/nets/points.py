"""CLS-POINTS' network: a small 1-D CNN over scan-point cutouts (ours, not in the thesis;
the shape follows the DROW family of 2-D range-data detectors).

Input ``(m, C, N)`` cutouts (:func:`fleetsim.detector.points.features.cutouts`: relative depth and the map
channel over ``N`` rays), output ``(logits (m, K + 1), offset (m, 2))``: background plus
``K`` robot classes, and the offset (m) from the return to the robot's centre in the
return's line-of-sight frame. Three stages of two 3-tap convolutions (batch norm, ReLU),
max-pooled by 2 between stages, global average pooling, one hidden layer, two heads.
"""
from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import Tensor, nn

from fleetsim.detector.nets.models import ModelSpec

SPEC = ModelSpec("cls-points", ("points",), "points", "softmax", "cls")


@dataclass(frozen=True)
class PointNetConfig:
    """Widths of :class:`PointNet` (every value ours)."""

    in_channels: int = 2
    channels: tuple[int, ...] = (16, 32, 32)
    hidden: int = 64
    n_classes: int = 3
    dropout: float = 0.1


class PointNet(nn.Module):
    """Per-cutout class logits and centre offsets."""

    spec = SPEC
    recurrent = False

    def __init__(self, config: PointNetConfig = PointNetConfig()):
        super().__init__()
        self.config = config
        layers, c_in = [], config.in_channels
        for k, c in enumerate(config.channels):
            if k:
                layers.append(nn.MaxPool1d(2, ceil_mode=True))
            for _ in range(2):
                layers += [nn.Conv1d(c_in, c, 3, padding=1, bias=False), nn.BatchNorm1d(c), nn.ReLU(inplace=True)]
                c_in = c
        self.features = nn.Sequential(*layers)
        self.hidden = nn.Sequential(nn.Linear(c_in, config.hidden), nn.ReLU(inplace=True), nn.Dropout(config.dropout))
        self.cls_head = nn.Linear(config.hidden, config.n_classes + 1)
        self.offset_head = nn.Linear(config.hidden, 2)

    def forward(self, x: Tensor) -> tuple[Tensor, Tensor]:
        """``x`` (m, C, N) -> ``(logits (m, K + 1), offset (m, 2))``."""
        h = self.hidden(self.features(x).mean(-1))
        return self.cls_head(h), self.offset_head(h)

    @staticmethod
    def probabilities(logits: Tensor) -> Tensor:
        return torch.softmax(logits, dim=-1)
