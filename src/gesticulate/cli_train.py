"""`gesticulate train ...`: a thin layer over gesticulate.training.train_model / train_all."""

from __future__ import annotations

import logging
import inspect
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console
from rich.logging import RichHandler

from gesticulate.cli_common import fail, option, with_options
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


FORCE = typer.Option(False, "--force", help="Retrain a finished model from scratch.")
OUT = typer.Option(..., "--out", help="Bundle directory: OUT/<model>/ gets the model, OUT/<model>/run/ its "
                                      "checkpoints and logs.")
# what every training command reads and writes
BUNDLE_OPTIONS = [
    inspect.Parameter("data", inspect.Parameter.KEYWORD_ONLY, annotation=Path,
                      default=typer.Option(..., "--data", "--corpus", help="Corpus directory (official layout), or a "
                                           "people directory (a corpus per person: one person-conditioned model).")),
    inspect.Parameter("out", inspect.Parameter.KEYWORD_ONLY, annotation=Path, default=OUT),
    option("preset", str, "small", "Model sizes and recipe: 'small' (2 CPU cores) or 'paper'."),
]
# where and how a run trains
RUN_OPTIONS = [
    option("devices", str, "auto", "'auto', a device count (several GPUs = DDP) or ids like '0,1'."),
    option("accelerator", str, "auto", "'auto', 'cpu', 'gpu' or 'mps'."),
    option("strategy", str, "auto", "Lightning strategy; 'auto' is DDP on several devices."),
    option("precision", str, "32-true", "Lightning precision: '32-true', or 'bf16-mixed' on recent GPUs."),
    option("workers", int, 0, "DataLoader worker processes (0 or 1 on a 2-core machine).", min=0),
    option("threads", Optional[int], None, "torch CPU threads (default: torch's; 1 is faster on a busy shared CPU).",
           min=1),
    option("seed", int, 0, "Random seed of the windows and the initial weights."),
]


def _training(data: Path, out: Path, preset: str, devices: str, accelerator: str, strategy: str, precision: str,
              workers: int, threads: int | None, seed: int) -> dict:
    """The shared options as keyword arguments of train_model / train_all."""
    if threads is not None:
        import torch

        torch.set_num_threads(threads)
    return dict(data_dir=data, out_dir=out, preset=preset, devices=int(devices) if devices.isdigit() else devices,
                accelerator=accelerator, strategy=strategy, precision=precision, num_workers=workers, seed=seed)


def _training_command(command):
    """A training command: the bundle options first, its own, then the run options."""
    return with_options(command, "training", _training, before=BUNDLE_OPTIONS, after=RUN_OPTIONS)


def _kind_command(kind: str):
    def command(
        steps: int = typer.Option(None, "--steps", min=1, help="Optimizer steps (default: the preset's recipe)."),
        batch_size: int = typer.Option(None, "--batch-size", min=1, help="Batch size per device (default: the "
                                                                         "recipe's)."),
        lr: float = typer.Option(None, "--lr", help="Peak learning rate (default: the recipe's)."),
        warmup_steps: int = typer.Option(None, "--warmup-steps", min=0, help="Steps of linear warm-up to the peak "
                                                                              "(default: the recipe's)."),
        min_window: float = typer.Option(None, "--min-window", min=0.1, max=19.9, help="Shortest training window in "
                                         "seconds (default 13.3; windows are 20 s at most; the VQ-VAE and the guide "
                                         "take whole ones unless it is given): shorter ones train a model for short "
                                         "generation windows too, such as streaming's first ones."),
        whole_share: float = typer.Option(0.0, "--whole-share", min=0.0, max=1.0, help="With --min-window: this "
                                          "share of the training windows whole (20 s) instead, so that a model keeps "
                                          "what it does on whole ones."),
        ablation: str = typer.Option("full", "--ablation", help=KINDS[kind].ablation_help),
        resume: bool = typer.Option(True, "--resume/--no-resume", help="Resume from OUT/<model>/run/checkpoints/"
                                                                       "last.ckpt, or start over."),
        force: bool = FORCE,
        start_from: Optional[Path] = typer.Option(None, "--start-from", help="A trained model directory of this "
                                                  "kind and config (a release's too) to start from instead of random "
                                                  "weights: --steps more steps of its recipe."),
        distil_from: Optional[Path] = typer.Option(None, "--distil-from", help="A trained face (body) model directory "
                                                   "to distil into a few-step sampler (live streaming's), into "
                                                   "OUT/face-distilled (OUT/body-distilled); it starts from its "
                                                   "weights."),
        *,
        training: dict,
    ) -> None:
        from gesticulate.data.windows import WindowConfig
        from gesticulate.generation.settings import default_few_step
        from gesticulate.timebase import FPS
        from gesticulate.training import train_model

        if whole_share and min_window is None:
            fail("--whole-share needs --min-window: without it the windows are the default ones")
        window = (WindowConfig() if min_window is None
                  else WindowConfig(min_frames=round(min_window * FPS), padding=True, whole_share=whole_share))
        _report([_run(train_model, kind, steps=steps, batch_size=batch_size, lr=lr, warmup_steps=warmup_steps,
                      window=window, ablation=ablation, resume=resume, force=force, start_from=start_from,
                      distil_from=distil_from, few_step=KINDS[kind].few_step and default_few_step(kind), **training)])

    command.__doc__ = f"Train {KINDS[kind].help}."
    return _training_command(command)


for _kind in KINDS:
    train_app.command(_kind)(_kind_command(_kind))


@train_app.command("all")
@_training_command
def train_all_command(
    steps_scale: float = typer.Option(1.0, "--steps-scale", min=1e-6, help="Stretch every recipe (steps, warm-up, "
                                                                          "LR milestones) by S."),
    force: bool = FORCE,
    *,
    training: dict,
) -> None:
    """Train lip, face, vq, guide and body in that order (finished ones are skipped): a complete bundle in OUT."""
    from gesticulate.training import train_all

    _report(_run(train_all, steps_scale=steps_scale, force=force, **training))


@train_app.command("release")
def release_command(
    out: Path = OUT,
    to: Path = typer.Option(..., "--to", help="Directory for the release copy."),
    person: Optional[str] = typer.Option(None, "--person", help="Whom a person-conditioned release moves when a "
                                                                "generation names nobody (default: its first person)."),
    ablations: bool = typer.Option(False, "--ablations", help="Copy the paper's ablation models instead, for "
                                                              "`evaluate --ablations`."),
) -> None:
    """Copy a trained bundle's full models without their ablations and training runs, weights in half precision
    (half the size)."""
    from gesticulate.bundle import BundleError, release_bundle

    try:
        release_bundle(out, to, default_person=person, ablations=ablations)
    except BundleError as err:
        fail(str(err))
    console.print(f"wrote {to}")


if __name__ == "__main__":  # python -m gesticulate.cli_train ... (what DDP re-launches when run this way)
    train_app()
