"""Parameter counts, as the training logs and docs/models.md report them."""

from torch import nn


def count_parameters(model: nn.Module, trainable_only: bool = True) -> int:
    """Parameters that training updates (frozen sub-models and EMA codebooks excluded by default)."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad or not trainable_only)
