"""The pre-processing stage of thesis §6.10 / §7.3: a dynamic detector's output gates the
classifier's input.

Pixels whose dynamic probability (DYN-LSTM or DYN-MAP, kept on the current scan's pixels)
exceeds a threshold are dilated by the class-label disc radius (0.3 m); every other input
pixel is zeroed. The same torch code runs in training (:class:`fleetsim.detector.grids.train.Trainer`
with ``preprocess=``) and online (:class:`fleetsim.detector.grids.online.OnlineDetector`).
"""
from __future__ import annotations

import torch
from torch import Tensor
from torch.nn import functional as F

from fleetsim.detector import labels
from fleetsim.detector.grids.robot_grid import GridConfig
from fleetsim.detector.nets import Network


class DynamicGate:
    """``keep`` masks from a dynamic grid detector.

    Parameters
    ----------
    net : a dynamic grid detector (``dyn-lstm``, ``dyn-map`` or ``dif``).
    grid : its grid (for the disc radius in pixels).
    threshold : ``p_dyn`` above which a pixel counts as dynamic.
    radius_m : dilation radius (the label disc, 0.3 m).
    """

    def __init__(self, net: Network, grid: GridConfig, threshold: float = 0.5,
                 radius_m: float = labels.DISC_RADIUS_M):
        if net.spec.task != "dyn" or net.spec.name == "dyn-stack":
            raise ValueError(f"preprocess must be a grid dynamic detector (dyn-lstm, dyn-map, dif), got {net.spec.name}")
        if not 0.0 <= threshold < 1.0:
            raise ValueError(f"preprocess threshold must be in [0, 1), got {threshold!r}")
        self.net, self.threshold = net.eval(), threshold
        rpx = radius_m / grid.resolution_m + 1e-9          # 0.3 / 0.05 is 5.999... in floating point
        r = int(rpx)
        yy, xx = torch.meshgrid(torch.arange(-r, r + 1), torch.arange(-r, r + 1), indexing="ij")
        self.disc = ((xx ** 2 + yy ** 2) <= rpx ** 2).float()[None, None]
        self.radius_px = r

    @property
    def inputs(self) -> tuple[str, ...]:
        return self.net.spec.inputs

    def dilate(self, mask: Tensor) -> Tensor:
        """Binary dilation of ``(..., H, W)`` masks by the disc."""
        shape = mask.shape
        m = mask.reshape(-1, 1, *shape[-2:]).float()
        return (F.conv2d(m, self.disc, padding=self.radius_px) > 0).reshape(shape)

    @torch.no_grad()
    def __call__(self, x: Tensor, scan_pixels: Tensor, state=None, reset=None) -> tuple[Tensor, list]:
        """``x`` (B, L, C, H, W): the dynamic detector's input; ``scan_pixels`` (B, L, H, W).
        Returns ``keep`` (B, L, 1, H, W) float and the detector's state."""
        logits, state = self.net(x, state, reset)
        p = torch.sigmoid(logits)[:, :, 0] * scan_pixels
        return self.dilate(p > self.threshold)[:, :, None].float(), state
