"""Masked losses and means: padded frames and frames with missing targets count for nothing."""

from __future__ import annotations

import torch
from torch import Tensor


def _expand(mask: Tensor | None, like: Tensor) -> Tensor:
    if mask is None:
        return torch.ones_like(like)
    mask = mask.to(like.dtype)
    while mask.dim() < like.dim():
        mask = mask.unsqueeze(-1)
    return mask.expand_as(like)


def masked_mse(pred: Tensor, target: Tensor, mask: Tensor | None = None) -> Tensor:
    """Mean squared error over valid entries, averaged per sample, then over the batch.

    pred/target (B, T, ...); mask (B, T) or broadcastable to pred, True/1 = counts. A sample with
    no valid entry contributes 0 (it still counts in the batch mean, so the scale stays stable).
    The masked error is selected, not multiplied, so NaNs in ignored frames cannot leak in.
    """
    m = _expand(mask, pred)
    err = torch.where(m > 0, (pred - target) ** 2, torch.zeros_like(pred)) * m
    per_sample = err.flatten(1).sum(1) / m.flatten(1).sum(1).clamp_min(1.0)
    return per_sample.mean()


def velocity_loss(pred: Tensor, target: Tensor, mask: Tensor | None = None) -> Tensor:
    """masked_mse of frame-to-frame differences; a difference counts when both its frames do."""
    dp, dt = pred[:, 1:] - pred[:, :-1], target[:, 1:] - target[:, :-1]
    if mask is None:
        return masked_mse(dp, dt)
    m = _expand(mask, pred)
    return masked_mse(dp, dt, m[:, 1:] * m[:, :-1])


def masked_mean(x: Tensor, mask: Tensor | None = None) -> Tensor:
    """(B, T, D) -> (B, D): the mean over the frames where mask (B, T) is True (all frames without a mask)."""
    if mask is None:
        return x.mean(1)
    w = mask.to(x.dtype)[..., None]
    return (x * w).sum(1) / w.sum(1).clamp_min(1.0)
