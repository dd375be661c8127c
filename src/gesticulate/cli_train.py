"""`gesticulate train ...`: a thin layer over gesticulate.training.train_model / train_all."""

from __future__ import annotations

import logging
from pathlib import Path

import typer
from rich.console import Console
from rich.logging import RichHandler

from gesticulate.cli_common import fail
from gesticulate.models.kinds import KINDS

console = Console()

train_app = typer.Typer(
    help=(
        "Train the paper's models into a bundle directory: lip, face (needs lip), vq, guide (needs vq), body; "
        "or `all` of them in order. Running a command again resumes it from its last checkpoint; a finished "
        "model is skipped. Several GPUs: --devices N trains with DDP, one process per GPU (Lightning re-launches "
        "the same command for each), each drawing its own batches."
    ),
    no_args_is_help=True,
)

def _devices(value: str) -> int | str:
    return int(value) if value.isdigit() else value


def _threads(threads: int | None) -> None:
    if threads is not None:
        import torch

        torch.set_num_threads(threads)


def _rank() -> int:
    from lightning.pytorch.utilities.rank_zero import rank_zero_only

    return getattr(rank_zero_only, "rank", 0)


def _setup_logging() -> None:
    """Our INFO messages through rich; DDP ranks other than 0 only say what went wrong."""
    logger = logging.getLogger("gesticulate")
    if not any(isinstance(h, RichHandler) for h in logger.handlers):
        logger.addHandler(RichHandler(console=console, show_path=False, show_time=False))
    logger.setLevel(logging.INFO if _rank() == 0 else logging.WARNING)


def _run(fn, *args, **kwargs):
    from gesticulate.data.layout import CorpusError
    from gesticulate.training import TrainingError

    _setup_logging()
    try:
        return fn(*args, **kwargs)
    except (TrainingError, CorpusError) as err:
        fail(str(err))


def _report(results) -> None:
    if _rank() != 0:
        return
    for r in results:
        if r.skipped:
            console.print(f"{r.kind}: finished already ({r.steps} steps) in {r.directory}; --force retrains it")
        else:
            speed = f", {r.seconds_per_step:.2f} s/step" if r.seconds_per_step else ""
            console.print(f"[green]{r.kind}[/] ({r.ablation}): {r.steps} steps of batch {r.batch_size}{speed} "
                          f"-> {r.directory}")


DATA = typer.Option(..., "--data", "--corpus", help="Corpus directory (official layout).")
OUT = typer.Option(..., "--out", help="Bundle directory: OUT/<model>/ gets the model, OUT/<model>/run/ its "
                                      "checkpoints and logs.")
PRESET = typer.Option("small", "--preset", help="Model sizes and recipe: 'small' (2 CPU cores) or 'paper'.")
DEVICES = typer.Option("auto", "--devices", help="'auto', a device count (several GPUs = DDP) or ids like '0,1'.")
ACCELERATOR = typer.Option("auto", "--accelerator", help="'auto', 'cpu', 'gpu' or 'mps'.")
STRATEGY = typer.Option("auto", "--strategy", help="Lightning strategy; 'auto' is DDP on several devices.")
PRECISION = typer.Option("32-true", "--precision", help="Lightning precision: '32-true', or 'bf16-mixed' on "
                                                        "recent GPUs.")
THREADS = typer.Option(None, "--threads", min=1, help="torch CPU threads (default: torch's; 1 is faster on a "
                                                      "busy shared CPU).")
WORKERS = typer.Option(0, "--workers", min=0, help="DataLoader worker processes (0 or 1 on a 2-core machine).")
SEED = typer.Option(0, "--seed", help="Random seed of the windows and the initial weights.")
FORCE = typer.Option(False, "--force", help="Retrain a finished model from scratch.")


def _kind_command(kind: str):
    def command(
        data: Path = DATA,
        out: Path = OUT,
        preset: str = PRESET,
        steps: int = typer.Option(None, "--steps", min=1, help="Optimizer steps (default: the preset's recipe)."),
        batch_size: int = typer.Option(None, "--batch-size", min=1, help="Batch size per device (default: the "
                                                                         "recipe's)."),
        ablation: str = typer.Option("full", "--ablation", help=KINDS[kind].ablation_help),
        resume: bool = typer.Option(True, "--resume/--no-resume", help="Resume from OUT/<model>/run/checkpoints/"
                                                                       "last.ckpt, or start over."),
        force: bool = FORCE,
        devices: str = DEVICES,
        accelerator: str = ACCELERATOR,
        strategy: str = STRATEGY,
        precision: str = PRECISION,
        workers: int = WORKERS,
        threads: int = THREADS,
        seed: int = SEED,
    ) -> None:
        from gesticulate.training import train_model

        _threads(threads)
        result = _run(train_model, kind, data, out, preset, steps=steps, batch_size=batch_size, ablation=ablation,
                      resume=resume, force=force, devices=_devices(devices), accelerator=accelerator,
                      strategy=strategy, precision=precision, num_workers=workers, seed=seed)
        _report([result])

    command.__doc__ = f"Train {KINDS[kind].help}."
    return command


for _kind in KINDS:
    train_app.command(_kind)(_kind_command(_kind))


@train_app.command("all")
def train_all_command(
    data: Path = DATA,
    out: Path = OUT,
    preset: str = PRESET,
    steps_scale: float = typer.Option(1.0, "--steps-scale", min=1e-6, help="Stretch every recipe (steps, warm-up, "
                                                                          "LR milestones) by S."),
    force: bool = FORCE,
    devices: str = DEVICES,
    accelerator: str = ACCELERATOR,
    strategy: str = STRATEGY,
    precision: str = PRECISION,
    workers: int = WORKERS,
    threads: int = THREADS,
    seed: int = SEED,
) -> None:
    """Train lip, face, vq, guide and body in that order (finished ones are skipped): a complete bundle in OUT."""
    from gesticulate.training import train_all

    _threads(threads)
    results = _run(train_all, data, out, preset, steps_scale=steps_scale, force=force, devices=_devices(devices),
                   accelerator=accelerator, strategy=strategy, precision=precision, num_workers=workers, seed=seed)
    _report(results)


@train_app.command("release")
def release_command(
    out: Path = OUT,
    to: Path = typer.Option(..., "--to", help="Directory for the release copy."),
) -> None:
    """Copy a trained bundle without its training runs, weights in half precision (half the size)."""
    from gesticulate.bundle import BundleError, release_bundle

    try:
        release_bundle(out, to)
    except BundleError as err:
        fail(str(err))
    console.print(f"wrote {to}")


if __name__ == "__main__":  # python -m gesticulate.cli_train ... (what DDP re-launches when run this way)
    train_app()
