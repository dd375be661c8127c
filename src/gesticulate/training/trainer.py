"""One way to run any of our Lightning modules: resumable, logged, clipped, EMA'd, DDP-ready.

A run directory holds `checkpoints/last.ckpt` (written every `checkpoint_every` steps and at the
end) and CSV logs; running the same command again resumes from `last.ckpt`, so a killed run loses
at most `checkpoint_every` steps.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import lightning as L
from lightning.pytorch.callbacks import EMAWeightAveraging, ModelCheckpoint, TQDMProgressBar
from lightning.pytorch.loggers import CSVLogger


@dataclass
class TrainSettings:
    max_steps: int = 2000
    checkpoint_every: int = 200
    gradient_clip: float = 1.0
    ema_decay: float | None = None  # diffusion models keep an EMA of their weights
    log_every: int = 10
    seed: int = 0
    accelerator: str = "auto"
    devices: int | str = "auto"
    precision: str = "32-true"
    progress: bool = True


def last_checkpoint(run_dir: Path) -> Path | None:
    path = run_dir / "checkpoints" / "last.ckpt"
    return path if path.is_file() else None


def fit(module: L.LightningModule, train_loader, run_dir: str | Path, settings: TrainSettings,
        val_loader=None) -> L.Trainer:
    """Train `module` for `settings.max_steps` steps in `run_dir`, resuming where a previous run stopped."""
    run_dir = Path(run_dir)
    L.seed_everything(settings.seed, workers=True, verbose=False)
    callbacks: list = [
        ModelCheckpoint(dirpath=run_dir / "checkpoints", save_last=True, save_top_k=0,
                        every_n_train_steps=settings.checkpoint_every, save_on_train_epoch_end=True),
    ]
    if settings.ema_decay is not None:
        callbacks.append(EMAWeightAveraging(decay=settings.ema_decay))
    if settings.progress:
        callbacks.append(TQDMProgressBar(refresh_rate=max(1, settings.log_every)))
    trainer = L.Trainer(
        default_root_dir=run_dir,
        max_steps=settings.max_steps,
        max_epochs=-1,
        accelerator=settings.accelerator,
        devices=settings.devices,
        strategy="auto",  # Lightning picks DDP when several GPUs are visible
        precision=settings.precision,
        gradient_clip_val=settings.gradient_clip,
        logger=CSVLogger(run_dir, name="logs", version=0),
        callbacks=callbacks,
        log_every_n_steps=settings.log_every,
        enable_progress_bar=settings.progress,
        enable_model_summary=False,
        num_sanity_val_steps=0,
        limit_val_batches=0 if val_loader is None else 1.0,
    )
    trainer.fit(module, train_loader, val_loader, ckpt_path=last_checkpoint(run_dir))
    return trainer
