"""Training losses (thesis §4.4, §5.4) and the Keras learning-rate decay of Tables 4.1/5.1.

* dynamic detection: binary cross-entropy on per-pixel / per-beam logits (§4.4);
* classification: the weighted categorical cross-entropy of eq. 5.1,
  ``H(y, ŷ) = -Σ_i w_i y_i log ŷ_i``, averaged over pixels;
* "decay 1e-5" is Keras' learning-rate decay ``lr_t = lr / (1 + decay·t)`` per update
  (docs/design.md), not weight decay: :func:`keras_decay`.
"""
from __future__ import annotations

import torch
from torch import Tensor
from torch.nn import functional as F


def binary_cross_entropy(logits: Tensor, target: Tensor, pos_weight: float = 1.0,
                         mask: Tensor | None = None) -> Tensor:
    """Mean binary cross-entropy of ``sigmoid(logits)`` against ``target`` (same shape, 0/1).

    ``pos_weight`` > 1 up-weights the rare dynamic class (1 = the thesis' plain BCE);
    ``mask`` (same shape, 0/1) averages over the masked elements only (e.g. the pixels the
    current scan hit, the only ones that can carry a label); an empty mask gives 0.
    """
    if logits.shape != target.shape or (mask is not None and mask.shape != logits.shape):
        raise ValueError(f"binary_cross_entropy: logits {tuple(logits.shape)}, target {tuple(target.shape)}"
                         + ("" if mask is None else f" and mask {tuple(mask.shape)}") + " differ in shape")
    pw = None if pos_weight == 1.0 else torch.tensor(pos_weight, dtype=logits.dtype)
    if mask is None:
        return F.binary_cross_entropy_with_logits(logits, target.to(logits.dtype), pos_weight=pw)
    per = F.binary_cross_entropy_with_logits(logits, target.to(logits.dtype), pos_weight=pw, reduction="none")
    m = mask.to(logits.dtype)
    return (per * m).sum() / m.sum().clamp(min=1.0)


def weighted_categorical_cross_entropy(logits: Tensor, target: Tensor, weights) -> Tensor:
    """Eq. 5.1 averaged over pixels.

    Parameters
    ----------
    logits : (..., C, H, W) class scores (softmax over C inside).
    target : (..., C, H, W) one-hot targets.
    weights : (C,) class weights w_i.
    """
    if logits.shape != target.shape:
        raise ValueError(f"weighted_categorical_cross_entropy: logits {tuple(logits.shape)} and target "
                         f"{tuple(target.shape)} differ in shape")
    w = torch.as_tensor(weights, dtype=logits.dtype)
    if w.shape != (logits.shape[-3],):
        raise ValueError(f"weighted_categorical_cross_entropy: need {logits.shape[-3]} class weights, "
                         f"got shape {tuple(w.shape)}")
    logp = torch.log_softmax(logits, dim=-3)
    per_pixel = -(target.to(logits.dtype) * logp * w[:, None, None]).sum(dim=-3)
    return per_pixel.mean()


def keras_decay(optimizer: torch.optim.Optimizer, decay: float) -> torch.optim.lr_scheduler.LambdaLR:
    """``lr_t = lr / (1 + decay·t)`` with t the number of updates so far (Keras 2 ``decay``);
    call ``step()`` after every ``optimizer.step()``."""
    if decay < 0:
        raise ValueError(f"keras_decay: decay must be >= 0, got {decay!r}")
    return torch.optim.lr_scheduler.LambdaLR(optimizer, lambda t: 1.0 / (1.0 + decay * t))
