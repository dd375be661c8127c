"""One way to run any of our Lightning modules: resumable, logged, clipped, EMA'd, DDP-ready.

A run directory holds `checkpoints/last.ckpt` (written every `checkpoint_every` steps and at the
last step) and CSV logs (`logs/version_N/metrics.csv`, one version per start). Running the same
command again resumes from `last.ckpt`, so a killed run loses at most `checkpoint_every` steps.

Several GPUs: `devices=N` (or "auto" with several visible) runs DDP, one process per GPU;
Lightning re-launches the same command for ranks 1..N-1. Each rank draws its own windows (the
sampler shards by rank), so the effective batch is N x batch_size.
"""

from __future__ import annotations

import logging
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import lightning as L
from lightning.pytorch.callbacks import Callback, LearningRateMonitor, ModelCheckpoint
from lightning.pytorch.loggers import CSVLogger

from gesticulate.training.callbacks import FinalCheckpoint, StepDraws, StepProgressBar, StepTimer, WarmupEMA


@dataclass
class TrainSettings:
    max_steps: int = 2000
    checkpoint_every: int = 200
    gradient_clip: float | None = 1.0
    ema_decay: float | None = None  # diffusion models keep an EMA of their weights
    val_every: int = 200  # optimizer steps between validations
    val_batches: int = 4  # validation is a few fixed batches: a trend, not a benchmark
    log_every: int = 10
    seed: int = 0
    accelerator: str = "auto"
    devices: int | str = "auto"
    strategy: str = "auto"  # "auto" is DDP when several devices are used
    precision: str = "32-true"
    progress: bool = True
    callbacks: list[Callback] = field(default_factory=list)  # extra ones (tests stop runs with one)


# Lightning notices that are expected here and would only be noise in every run's output
_EXPECTED_WARNINGS = (
    r".*does not have many workers.*",  # 0 workers is our default on small CPUs
    r".*module\(s\) in eval mode at the start of training.*",  # the frozen lip regressor / VQ, on purpose
    r".*isinstance\(treespec, LeafSpec\)` is deprecated.*",
    # a resumed epoch restarts: its StepSampler draws the windows of the steps from there on (StepDraws)
    r".*resuming from a checkpoint that ended before the epoch ended.*",
    r".*defined a `validation_step` but have no `val_dataloader`.*",  # a corpus without val windows (we say so)
)


class _DropAdvert(logging.Filter):
    def filter(self, record: logging.LogRecord) -> bool:
        return "litlogger" not in str(record.msg)


logging.getLogger("lightning.pytorch.utilities.rank_zero").addFilter(_DropAdvert())


def last_checkpoint(run_dir: str | Path) -> Path | None:
    path = Path(run_dir) / "checkpoints" / "last.ckpt"
    return path if path.is_file() else None


@dataclass
class FitResult:
    trainer: L.Trainer
    seconds_per_step: float | None  # median over this run's steps (None when it resumed already finished)

    @property
    def global_step(self) -> int:
        return self.trainer.global_step

    @property
    def finished(self) -> bool:
        return self.trainer.global_step >= self.trainer.max_steps


def fit(module: L.LightningModule, train_loader, run_dir: str | Path, settings: TrainSettings,
        val_loader=None) -> FitResult:
    """Train `module` to `settings.max_steps` optimizer steps in `run_dir`, resuming where a previous run stopped.

    With an EMA, the module holds the averaged weights when this returns (what to export).
    """
    run_dir = Path(run_dir)
    L.seed_everything(settings.seed, workers=True, verbose=False)
    every = max(1, min(settings.checkpoint_every, settings.max_steps))
    timer = StepTimer()
    callbacks: list[Callback] = [
        ModelCheckpoint(dirpath=run_dir / "checkpoints", save_last=True, save_top_k=0, every_n_train_steps=every),
        LearningRateMonitor(logging_interval="step"),
        StepDraws(getattr(train_loader, "sampler", None), settings.seed),
        timer,
        *settings.callbacks,
    ]
    ema = WarmupEMA(settings.ema_decay) if settings.ema_decay is not None else None
    if ema is not None:
        callbacks.append(ema)
    if settings.progress:
        callbacks.append(StepProgressBar(leave=True))
    callbacks.append(FinalCheckpoint(run_dir / "checkpoints" / "last.ckpt", every))  # after the EMA's last update
    validate = val_loader is not None and settings.val_batches > 0
    trainer = L.Trainer(
        default_root_dir=run_dir,
        max_steps=settings.max_steps,
        max_epochs=-1,
        accelerator=settings.accelerator,
        devices=settings.devices,
        strategy=settings.strategy,
        precision=settings.precision,
        gradient_clip_val=settings.gradient_clip,
        logger=CSVLogger(run_dir, name="logs"),  # each resumed segment logs to the next version_N
        callbacks=callbacks,
        log_every_n_steps=max(1, min(settings.log_every, settings.max_steps)),
        enable_progress_bar=settings.progress,
        enable_model_summary=False,
        num_sanity_val_steps=0,
        limit_val_batches=settings.val_batches if validate else 0,
        val_check_interval=max(1, min(settings.val_every, settings.max_steps)) if validate else None,
        check_val_every_n_epoch=None if validate else 1,
        use_distributed_sampler=False,  # our StepSampler shards by rank itself
    )
    with warnings.catch_warnings():
        for pattern in _EXPECTED_WARNINGS:
            warnings.filterwarnings("ignore", message=pattern)
        # our own checkpoints hold only tensors and plain containers: load them without unpickling code
        trainer.fit(module, train_loader, val_loader if validate else None, ckpt_path=last_checkpoint(run_dir),
                    weights_only=True)
    if ema is not None:
        ema.apply_average(module)
    return FitResult(trainer, timer.seconds_per_step)
