"""Training hyper-parameters of each model, per preset, and the learning-rate schedule.

`paper` follows the official release (notes §12): diffusion AdamW lr 1e-4, no weight decay,
constant LR, batch 4, 155k (face) / 340k (body) steps; VQ lr 1e-3, betas (0.9, 0.99), 1000
warm-up steps, 300k steps; guide lr 2e-4, betas (0.9, 0.99), weight decay 0.1, 5000 warm-up steps,
LR x0.1 at 50k and 400k, 100k steps. The lip regressor's recipe is not in the release (it ships
pretrained, as `iter-0200000`): 200k steps at lr 1e-4 is our choice. Two additions of ours for
every model: gradient-norm clipping at 1.0 (the official clips only the guide) and an EMA of the
diffusion models' weights (the official keeps none).

`small` is sized for two CPU cores: batch 4 (the paper's too), a few thousand steps, a larger LR
with a short warm-up and a cosine decay. Measured on 2 shared cores (1 torch thread), before its
models dropped attention dropout: about 1.3 s/step lip, 2.5 face, 0.01 vq, 0.5 guide, 3.6 body, so
`train all` took some 7 hours (the body now 1.3 s/step, docs/models.md); `--steps-scale 0.25` gives
a rough bundle in under two.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Literal

from gesticulate.models.kinds import kind as model_kind

Schedule = Literal["constant", "cosine", "multistep"]


@dataclass(frozen=True)
class Recipe:
    steps: int
    batch_size: int
    lr: float
    weight_decay: float = 0.0
    betas: tuple[float, float] = (0.9, 0.999)
    warmup_steps: int = 0
    schedule: Schedule = "constant"
    milestones: tuple[int, ...] = ()  # multistep: steps where the LR is multiplied by gamma
    gamma: float = 0.1
    min_lr_ratio: float = 0.1  # cosine: the LR it decays to, as a share of lr
    gradient_clip: float | None = 1.0
    ema_decay: float | None = None  # diffusion models: EMA of the weights, exported instead of them
    checkpoint_every: int = 200
    val_every: int = 200
    val_batches: int = 4

    def with_steps(self, steps: int) -> "Recipe":
        """Another length of the same recipe; the warm-up still fits in it."""
        if steps < 1:
            raise ValueError(f"steps must be >= 1, got {steps}")
        return replace(self, steps=steps, warmup_steps=min(self.warmup_steps, steps // 10),
                       checkpoint_every=min(self.checkpoint_every, steps), val_every=min(self.val_every, steps))

    def scaled(self, scale: float) -> "Recipe":
        """The whole schedule stretched by `scale` (steps, warm-up, milestones): `train all --steps-scale`."""
        if scale <= 0:
            raise ValueError(f"steps scale must be > 0, got {scale}")
        steps = max(1, round(self.steps * scale))
        return replace(self, steps=steps, warmup_steps=round(self.warmup_steps * scale),
                       milestones=tuple(round(m * scale) for m in self.milestones),
                       checkpoint_every=max(1, min(self.checkpoint_every, steps)),
                       val_every=max(1, min(self.val_every, steps)))


def lr_factor(step: int, recipe: Recipe) -> float:
    """LR multiplier at optimizer step `step` (0-based): linear warm-up, then the schedule."""
    warm = min(1.0, (step + 1) / (recipe.warmup_steps + 1)) if recipe.warmup_steps else 1.0
    if recipe.schedule == "constant":
        decay = 1.0
    elif recipe.schedule == "cosine":
        span = max(1, recipe.steps - recipe.warmup_steps)
        progress = min(1.0, max(0.0, (step - recipe.warmup_steps) / span))
        decay = recipe.min_lr_ratio + (1 - recipe.min_lr_ratio) * 0.5 * (1 + math.cos(math.pi * progress))
    elif recipe.schedule == "multistep":
        decay = recipe.gamma ** sum(step >= m for m in recipe.milestones)
    else:
        raise ValueError(f"unknown LR schedule {recipe.schedule!r}")
    return warm * decay


_PAPER = {
    "lip": Recipe(steps=200_000, batch_size=4, lr=1e-4, warmup_steps=1000, checkpoint_every=5000, val_every=5000),
    "face": Recipe(steps=155_000, batch_size=4, lr=1e-4, ema_decay=0.9999, checkpoint_every=5000, val_every=5000),
    "vq": Recipe(steps=300_000, batch_size=4, lr=1e-3, betas=(0.9, 0.99), warmup_steps=1000,
                 checkpoint_every=5000, val_every=5000),
    "guide": Recipe(steps=100_000, batch_size=4, lr=2e-4, betas=(0.9, 0.99), weight_decay=0.1, warmup_steps=5000,
                    schedule="multistep", milestones=(50_000, 400_000), gamma=0.1,
                    checkpoint_every=5000, val_every=5000),
    "body": Recipe(steps=340_000, batch_size=4, lr=1e-4, ema_decay=0.9999, checkpoint_every=5000, val_every=5000),
}

_SMALL = {
    "lip": Recipe(steps=2000, batch_size=4, lr=5e-4, warmup_steps=100, schedule="cosine"),
    "face": Recipe(steps=3000, batch_size=4, lr=3e-4, warmup_steps=100, schedule="cosine", ema_decay=0.999),
    # batch 16: at 4 and 3000 steps the VQ-VAE was undertrained (its reconstructions cost the guide poses most of
    # their FD: docs/models.md), and a step is still only 0.04 s
    "vq": Recipe(steps=15000, batch_size=16, lr=1e-3, betas=(0.9, 0.99), warmup_steps=100, schedule="cosine"),
    "guide": Recipe(steps=3000, batch_size=4, lr=5e-4, betas=(0.9, 0.99), weight_decay=0.1, warmup_steps=200,
                    schedule="cosine"),
    "body": Recipe(steps=4000, batch_size=4, lr=3e-4, warmup_steps=100, schedule="cosine", ema_decay=0.999),
}

RECIPES = {"small": _SMALL, "paper": _PAPER}


def recipe(kind: str, preset: str = "small") -> Recipe:
    """The recipe of a model kind in a preset (ValueError naming the choices for an unknown one)."""
    model_kind(kind)
    if preset not in RECIPES:
        raise ValueError(f"unknown preset {preset!r}; choose from {', '.join(RECIPES)}")
    return RECIPES[preset][kind]
