"""Convolutional LSTM (Shi et al. 2015; thesis §2.2.4, eqs. 2.13–2.17) with Keras
``ConvLSTM2D`` semantics.

The thesis built its networks from Keras layers (§6.1), so the defaults follow Keras 2's
``ConvLSTM2D``: ``padding="same"``, ``tanh`` activation, ``hard_sigmoid`` recurrent
activation (``clip(0.2 x + 0.5, 0, 1)``, the Keras 2 definition), a bias on the input
convolution only, the forget-gate bias initialised to 1 (``unit_forget_bias``), Glorot-
uniform input kernels, orthogonal recurrent kernels, and no peepholes. Eqs. 2.13–2.17
show peepholes; ``peepholes=True`` adds them *per channel* (one weight per hidden channel
and gate, broadcast over the grid), so the layer stays independent of the grid size —
a decision where the thesis is silent (docs/design.md).

Gates (``*`` convolution, ``∘`` element-wise; ``σ`` the recurrent activation)::

    i = σ(W_xi * x + W_hi * h + w_ci ∘ c + b_i)
    f = σ(W_xf * x + W_hf * h + w_cf ∘ c + b_f)
    c' = f ∘ c + i ∘ tanh(W_xc * x + W_hc * h + b_c)
    o = σ(W_xo * x + W_ho * h + w_co ∘ c' + b_o)
    h' = o ∘ tanh(c')

Dropout follows Keras: one mask per sequence call on the input (``dropout``) and one on
the recurrent state (``recurrent_dropout``), shared by the four gates; a streaming call is
a sequence of length one, so masks are redrawn per step there (equivalence with sequence
mode holds in evaluation mode, where dropout is off).
"""
from __future__ import annotations

import torch
from torch import Tensor, nn

State = tuple[Tensor, Tensor]


def hard_sigmoid(x: Tensor) -> Tensor:
    """Keras 2 ``hard_sigmoid``: ``clip(0.2 x + 0.5, 0, 1)``."""
    return torch.clamp(0.2 * x + 0.5, 0.0, 1.0)


class ConvLSTMCell(nn.Module):
    """One ConvLSTM step: ``(x (B, C_in, H, W), state) -> (h (B, C, H, W), state)``.

    Parameters
    ----------
    in_channels, channels : input and hidden channels.
    kernel_size : odd square kernel of both convolutions (``padding="same"``).
    peepholes : add per-channel peephole weights (eqs. 2.13–2.17).
    recurrent_activation : ``"hard_sigmoid"`` (Keras 2 default) or ``"sigmoid"``.
    """

    def __init__(self, in_channels: int, channels: int, kernel_size: int = 3, peepholes: bool = False,
                 recurrent_activation: str = "hard_sigmoid"):
        super().__init__()
        if kernel_size % 2 != 1:
            raise ValueError(f"ConvLSTMCell: kernel_size must be odd for 'same' padding, got {kernel_size}")
        acts = {"hard_sigmoid": hard_sigmoid, "sigmoid": torch.sigmoid}
        if recurrent_activation not in acts:
            raise ValueError(f"ConvLSTMCell: recurrent_activation must be one of {sorted(acts)}, "
                             f"got {recurrent_activation!r}")
        self.channels, self.sigma = channels, acts[recurrent_activation]
        pad = kernel_size // 2
        self.input_conv = nn.Conv2d(in_channels, 4 * channels, kernel_size, padding=pad)
        self.recurrent_conv = nn.Conv2d(channels, 4 * channels, kernel_size, padding=pad, bias=False)
        self.peephole = nn.Parameter(torch.zeros(3, channels, 1, 1)) if peepholes else None
        self._keras_init()

    def _keras_init(self) -> None:
        nn.init.xavier_uniform_(self.input_conv.weight)
        w = self.recurrent_conv.weight                       # (4C, C, k, k): orthogonal as a matrix
        nn.init.orthogonal_(w.view(w.shape[0], -1))
        with torch.no_grad():
            self.input_conv.bias.zero_()
            self.input_conv.bias[self.channels:2 * self.channels] = 1.0   # unit_forget_bias

    def initial_state(self, x: Tensor) -> State:
        b, _, h, w = x.shape
        z = x.new_zeros(b, self.channels, h, w)
        return z, z.clone()

    def forward(self, x: Tensor, state: State | None = None, recurrent_mask: Tensor | None = None,
                input_projection: Tensor | None = None) -> tuple[Tensor, State]:
        h, c = self.initial_state(x) if state is None else state
        zx = self.input_conv(x) if input_projection is None else input_projection
        hr = h if recurrent_mask is None else h * recurrent_mask
        zi, zf, zc, zo = torch.chunk(zx + self.recurrent_conv(hr), 4, dim=1)
        if self.peephole is not None:
            zi = zi + self.peephole[0] * c
            zf = zf + self.peephole[1] * c
        c_new = self.sigma(zf) * c + self.sigma(zi) * torch.tanh(zc)
        if self.peephole is not None:
            zo = zo + self.peephole[2] * c_new
        h_new = self.sigma(zo) * torch.tanh(c_new)
        return h_new, (h_new, c_new)


class ConvLSTM(nn.Module):
    """A stateful ConvLSTM layer over sequences ``(B, L, C_in, H, W) -> (B, L, C, H, W)``.

    ``reset`` (B, L) bool zeroes a stream's state *before* the step where it is True (an
    episode start), so B independent streams can be trained in parallel with truncated
    back-propagation: pass the returned state into the next window (detached).
    """

    def __init__(self, in_channels: int, channels: int, kernel_size: int = 3, peepholes: bool = False,
                 dropout: float = 0.0, recurrent_dropout: float = 0.0,
                 recurrent_activation: str = "hard_sigmoid"):
        super().__init__()
        for name, p in (("dropout", dropout), ("recurrent_dropout", recurrent_dropout)):
            if not 0.0 <= p < 1.0:
                raise ValueError(f"ConvLSTM: {name} must be in [0, 1), got {p!r}")
        self.cell = ConvLSTMCell(in_channels, channels, kernel_size, peepholes, recurrent_activation)
        self.dropout, self.recurrent_dropout = dropout, recurrent_dropout

    def _mask(self, like: Tensor, p: float) -> Tensor | None:
        if not self.training or p == 0.0:
            return None
        return torch.bernoulli(torch.full_like(like, 1.0 - p)) / (1.0 - p)

    def forward(self, x: Tensor, state: State | None = None, reset: Tensor | None = None) -> tuple[Tensor, State]:
        if x.dim() != 5:
            raise ValueError(f"ConvLSTM expects (B, L, C, H, W), got shape {tuple(x.shape)}")
        B, L = x.shape[:2]
        in_mask = self._mask(x[:, 0], self.dropout)
        if in_mask is not None:
            x = x * in_mask[:, None]
        # The input convolution does not depend on the state: run it over all steps at once.
        zx = self.cell.input_conv(x.flatten(0, 1)).unflatten(0, (B, L))
        h, c = self.cell.initial_state(x[:, 0]) if state is None else state
        rec_mask = self._mask(h, self.recurrent_dropout)
        outs = []
        for t in range(L):
            if reset is not None:
                keep = (~reset[:, t]).to(h.dtype)[:, None, None, None]
                h, c = h * keep, c * keep
            out, (h, c) = self.cell(x[:, t], (h, c), rec_mask, zx[:, t])
            outs.append(out)
        return torch.stack(outs, dim=1), (h, c)
