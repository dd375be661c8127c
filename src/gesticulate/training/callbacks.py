"""Lightning callbacks of our training runs: EMA with warm-up, step timing, a checkpoint at the end, resumes
that land where an uninterrupted run does."""

from __future__ import annotations

import statistics
import time
from pathlib import Path

import lightning as L
import numpy as np
import torch
from lightning.pytorch.callbacks import Callback, RichProgressBar, WeightAveraging


def ema_decay_at(num_averaged: int, decay: float) -> float:
    """EMA decay after `num_averaged` updates: (1 + n) / (10 + n), capped at `decay`.

    A fixed 0.9999 would keep a short run's EMA at the initial weights; the warm-up lets the
    average follow early training and reach the full decay after a few thousand steps.
    """
    return min(decay, (1.0 + num_averaged) / (10.0 + num_averaged))


class WarmupEMA(WeightAveraging):
    """EMA of the weights (not the buffers: those are copied), swapped in for validation and at the end.

    Lightning's WeightAveraging stores the average in the checkpoint's state_dict and the live
    weights beside it, so a resumed run continues both.
    """

    def __init__(self, decay: float = 0.9999) -> None:
        self.decay = decay

        @torch.no_grad()
        def avg_fn(averaged: torch.Tensor, current: torch.Tensor, num_averaged: torch.Tensor) -> torch.Tensor:
            if torch.equal(averaged, current):  # a frozen model inside (the face's lip regressor) stays bit for bit
                return current
            d = ema_decay_at(int(num_averaged), decay)
            return d * averaged + (1.0 - d) * current

        super().__init__(use_buffers=False, avg_fn=avg_fn)
        self.applied = False

    def on_train_end(self, trainer, pl_module) -> None:
        super().on_train_end(trainer, pl_module)
        self.applied = True

    def apply_average(self, pl_module) -> None:
        """Put the average into `pl_module` if training did not (a resumed run that had nothing left to do)."""
        if not self.applied and self._average_model is not None:
            self._copy_average_to_current(pl_module)
            self.applied = True


class StepDraws(Callback):
    """Every random draw of a step a function of (seed, step), so that a resumed run lands on the weights of
    an uninterrupted one: the train loader's StepSampler starts each epoch at the trainer's step, and each step
    reseeds torch (diffusion steps and noise, dropout, the VQ's dead-code draws) from (seed, step),
    not from wherever the global stream was when the run stopped."""

    def __init__(self, sampler, seed: int) -> None:
        self.sampler, self.seed = sampler, seed

    def setup(self, trainer, pl_module, stage: str) -> None:
        if hasattr(self.sampler, "steps_done"):
            self.sampler.steps_done = lambda: trainer.global_step

    def on_train_batch_start(self, trainer, pl_module, batch, batch_idx) -> None:
        torch.manual_seed(int(np.random.SeedSequence((self.seed, trainer.global_step)).generate_state(1)[0]))


class StepTimer(Callback):
    """Median wall time from one training step's end to the next (data loading included); the
    median leaves out the steps that also validated or wrote a checkpoint."""

    def __init__(self) -> None:
        self._last: float | None = None
        self._times: list[float] = []

    def on_train_batch_start(self, trainer, pl_module, batch, batch_idx) -> None:
        if self._last is None:  # the first step of a run also loads the first batch: start here
            self._last = time.perf_counter()

    def on_train_batch_end(self, trainer, pl_module, outputs, batch, batch_idx) -> None:
        now = time.perf_counter()
        self._times.append(now - self._last)
        self._last = now

    @property
    def seconds_per_step(self) -> float | None:
        return statistics.median(self._times) if self._times else None


class FinalCheckpoint(Callback):
    """Write last.ckpt at the final step when the periodic checkpoint (every `every` steps) does not,
    so a later, longer run resumes exactly where this one ended. Register it after the EMA callback
    (the checkpoint must hold the average of every step) and it runs before training ends (before
    the EMA copies its average over the live weights)."""

    def __init__(self, path: Path, every: int) -> None:
        self.path, self.every = Path(path), every

    def on_train_batch_end(self, trainer: L.Trainer, pl_module, outputs, batch, batch_idx) -> None:
        step = trainer.global_step
        if trainer.max_steps > 0 and step >= trainer.max_steps and step % self.every:
            trainer.save_checkpoint(self.path, weights_only=False)


class StepProgressBar(RichProgressBar):
    """Lightning's rich bar with the optimizer step out of max_steps beside the losses (our runs are
    step-based: an "epoch" is only a batch of fresh random windows, and max_epochs is unbounded)."""

    def _get_train_description(self, current_epoch: int) -> str:
        return f"epoch {current_epoch}"

    def get_metrics(self, trainer, pl_module) -> dict:
        items = super().get_metrics(trainer, pl_module)
        items.pop("v_num", None)
        return {"step": f"{trainer.global_step}/{trainer.max_steps}", **items}
