"""The `gesticulate` command: a thin layer over the library."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from gesticulate.cli_common import fail
from gesticulate.cli_generate import generate, generate_motion
from gesticulate.cli_stream import stream
from gesticulate.cli_train import train_app
from gesticulate.export import FORMATS
from gesticulate.progress import progress_bar
from gesticulate.web.jobs import Limits

app = typer.Typer(help="Audio of a two-person conversation -> face, body and hand motion.", no_args_is_help=True,
                  pretty_exceptions_enable=False)
data_app = typer.Typer(help="Corpora in the official layout.", no_args_is_help=True)
app.add_typer(data_app, name="data")
app.add_typer(train_app, name="train")
console = Console()


@app.command()
def synth(
    out: Path = typer.Option(..., help="Corpus directory to write."),
    scenes: int = typer.Option(8, min=1, help="Number of conversations (scenes); the official split needs 7 or more."),
    minutes: float = typer.Option(1.0, min=0.05, help="Length of each scene in minutes."),
    seed: int = typer.Option(0, help="Random seed: the same seed writes the same corpus."),
    takes: int = typer.Option(1, min=1, help="Motion takes of the same audio written for every test scene."),
    people: int = typer.Option(None, min=1, help="Write OUT/<person>/ for this many people of the cast, each a "
                               "corpus of SCENES scenes of that person (default: one corpus, a new person a scene)."),
) -> None:
    """Write a synthetic two-person conversation corpus (speech synthesis + ground-truth motion)."""
    from gesticulate.synth import synthesize_corpus, synthesize_people

    try:
        with progress_bar("synthesising scenes") as update:
            if people is None:
                names = synthesize_corpus(out, scenes=scenes, minutes=minutes, seed=seed, takes=takes, progress=update)
            else:
                corpora = synthesize_people(out, people, scenes=scenes, minutes=minutes, seed=seed, takes=takes,
                                            progress=update)
    except (FileExistsError, ValueError) as err:
        fail(str(err))
    if people is None:
        console.print(f"wrote {len(names)} scenes to {out}")
    else:
        console.print(f"wrote {len(corpora)} people ({', '.join(corpora)}) x {scenes} scenes to {out}")


@data_app.command("check")
def data_check(directory: Path = typer.Argument(..., help="Corpus directory, or a people directory (a corpus per person).")) -> None:
    """Validate a corpus (or every person's corpus of a people directory) and list every problem with its file."""
    from gesticulate.data.check import check_corpus
    from gesticulate.data.corpus import Corpus
    from gesticulate.data.people import is_corpus, person_corpora

    people = {} if not directory.is_dir() or is_corpus(directory) else person_corpora(directory)
    corpora = people or {"": directory}
    problems = [p for path in corpora.values() for p in check_corpus(path)]
    if problems:
        for p in problems:
            console.print(f"[red]problem[/] {p}", highlight=False, soft_wrap=True)
        console.print(f"[bold red]{len(problems)} problem(s)[/]")
        raise typer.Exit(1)
    summaries = {name: Corpus(path, validate=False).describe() for name, path in corpora.items()}
    title = f"{directory}: no problem" + (f" ({len(people)} people)" if people else "")
    table = Table(title=title, show_header=bool(people))
    if people:
        table.add_column("")
    for name in summaries:
        table.add_column(name)
    for k in next(iter(summaries.values())):
        table.add_row(k, *(f"{s[k]:.2f}" if isinstance(s[k], float) else str(s[k]) for s in summaries.values()))
    console.print(table)


@app.command()
def render(
    corpus: Path = typer.Argument(..., help="Corpus directory."),
    scene: str = typer.Option(None, help="Scene name (default: the first test scene)."),
    out: Path = typer.Option(Path("out/render.mp4"), help="MP4 file to write."),
    seconds: float = typer.Option(None, min=0.1, help="Render only the first SECONDS."),
    dyadic: bool = typer.Option(False, help="Also draw the partner, facing the self."),
    takes: bool = typer.Option(False, help="Render every ground-truth take of the scene side by side."),
    size: int = typer.Option(512, min=64, help="Frame height in pixels (square frames; the dyadic scene is 16:9)."),
    antialias: str = typer.Option("fxaa", help="Edge smoothing: fxaa (fast), msaa (4x, about twice the time on a "
                                               "CPU) or none."),
) -> None:
    """Render the ground-truth motion of a corpus scene to an MP4 with its audio."""
    from gesticulate.data.corpus import Corpus
    from gesticulate.data.layout import CorpusError

    from gesticulate.render.gl import ANTIALIAS

    if antialias not in ANTIALIAS:
        fail(f"--antialias {antialias!r}: choose one of {', '.join(ANTIALIAS)}")
    try:
        c = Corpus(corpus)
    except CorpusError as err:
        fail(str(err))
    if c.rig is None or not c.rig.is_mannequin:
        fail(f"{corpus}: its motion is not for our avatar (rig {c.rig.name if c.rig else 'unknown'}); nothing to render")
    name = scene or c.default_scene
    if name not in c.names:
        fail(f"{corpus}: no scene {name!r}; scenes are {', '.join(c.names)}")
    stop = c.frames(name) if seconds is None else min(c.frames(name), int(round(seconds * c.fps)))
    audio = c.audio(name, 0, stop)
    from gesticulate.render import render_takes, render_video
    from gesticulate.synth import partner_motion  # the partner's motion where the corpus has it, else a rest pose

    with progress_bar(f"rendering {name}") as update:
        if takes:
            clips = [(b[:stop], f[:stop]) for b, f in c.takes(name)]
            render_takes(out, clips, audio, size=size, progress=update, antialias=antialias)
        else:
            partner = partner_motion(c.directory, name, stop) if dyadic else None
            frame = (16 * size // 9 // 2 * 2, size) if dyadic else size  # wide frames show both people hips up
            render_video(out, np.asarray(c.body(name)[:stop]), np.asarray(c.face(name)[:stop]), audio,
                         partner=partner, size=frame, progress=update, antialias=antialias)
    console.print(f"wrote {out}")


@app.command()
def export(
    motion: Path = typer.Argument(..., help="A motion file written by `generate` (.npz)."),
    out: Path = typer.Option(..., "--out", help="File to write; several takes go to OUT's name with .takeK "
                                                "before its suffix."),
    format: str = typer.Option(None, "--format", help=f"One of {', '.join(FORMATS)} (docs/export.md); default: from "
                                                      f"OUT's suffix ({', '.join(f.suffix for f in FORMATS.values())})."),
    take: int = typer.Option(None, "--take", min=0, help="Export this take only (default: every take)."),
    scale: float = typer.Option(1.0, "--scale", help="BVH units per metre: 1 for Blender, 100 (centimetres) for "
                                                     "Unreal, Maya and MotionBuilder."),
) -> None:
    """Write generated motion in an animation tool's format (docs/export.md)."""
    from gesticulate.export import ExportError, export_motion, format_of
    from gesticulate.motion import Motion

    try:
        name = format_of(out, format)
        paths = export_motion(Motion.load(motion), out, format=name, take=take, scale=scale)
    except ValueError as err:  # ExportError, or not a motion file
        fail(str(err))
    for path in paths:
        console.print(f"wrote {path}")


@app.command()
def serve(
    host: str = typer.Option("127.0.0.1", help="Address to listen on (0.0.0.0: every interface; mind who can reach it)."),
    port: int = typer.Option(7860, min=1, max=65535, help="Port."),
    model: Path = typer.Option(None, help="Pipeline bundle (default: the bundled model)."),
    max_upload_mb: float = typer.Option(Limits.max_upload_mb, min=0.1, help="Largest upload, MB."),
    max_seconds: float = typer.Option(Limits.max_seconds, min=1, help="Longest conversation, seconds."),
    timeout: float = typer.Option(Limits.timeout_s, min=1, help="Time limit of one request, seconds."),
    workers: int = typer.Option(Limits.workers, min=1, help="Requests generated at once."),
    queue: int = typer.Option(Limits.queue, min=0, help="Requests that may wait; more are told the server is busy."),
    device: str = typer.Option("cpu", help="Torch device."),
) -> None:
    """A local web page (and API) that turns a conversation into motion, and a live page (/live) where an avatar moves
    as you speak into the microphone (offline: no analytics, no share link)."""
    from gesticulate.bundle import BundleError
    from gesticulate.generation import defaults
    from gesticulate.web.app import serve as run_server

    limits = Limits(max_upload_mb=max_upload_mb, max_seconds=max_seconds, timeout_s=timeout, workers=workers,
                    queue=queue)
    try:
        run_server(host, port, model or defaults.DEFAULT_MODEL, limits, device)
    except (BundleError, ImportError, OSError) as err:
        fail(f"cannot serve: {err}")


@app.command()
def demo(
    out: Path = typer.Option(Path("out/demo"), help="Directory for the motion (.npz) and the video."),
    samples: int = typer.Option(3, min=1, help="Takes of the same conversation, rendered side by side."),
    seed: int = typer.Option(0, help="Random seed."),
    ground_truth: bool = typer.Option(False, "--ground-truth",
                                      help="Instead: synthesise a new 20 s conversation and render its ground truth."),
) -> None:
    """The main job: the bundled model generates several takes of the bundled demo conversation, rendered with sound."""
    from gesticulate.generation import defaults

    if ground_truth:
        from gesticulate.synth import synthesize_conversation

        with progress_bar("synthesising the conversation") as update:
            name = synthesize_conversation(out / "conversation", seconds=20.0, seed=seed, progress=update)
        render(out / "conversation", scene=name, out=out / "ground-truth.mp4", seconds=None, dyadic=True, takes=False,
               size=512)
        return
    from gesticulate.generation.settings import SamplingSettings

    generate_motion(audio=defaults.DEMO_AUDIO, model=defaults.DEFAULT_MODEL, out=out, partner=None, render=True,
                    size=512, device="cpu", export=None, settings=SamplingSettings(samples=samples, seed=seed))


@app.command()
def evaluate(
    model: Path = typer.Option(..., help="Pipeline bundle directory."),
    data: Path = typer.Option(..., help="Corpus of our rig, or a people directory (every person's test scenes); "
                                        "its test scenes are evaluated."),
    out: Path = typer.Option(..., help="Directory for report.md, results.json and the plots."),
    samples: int = typer.Option(5, min=2, help="Samples per test chunk (Div_sample needs two or more)."),
    steps: int = typer.Option(None, min=1, help="Diffusion steps (default: the pipeline's)."),
    chunks: int = typer.Option(None, min=1, help="Evaluate only the first N test chunks of 20 s."),
    repeats: int = typer.Option(1, min=1, help="Repeated runs with other seeds (mean and std)."),
    seed: int = typer.Option(0, help="Random seed."),
    ablations: Path = typer.Option(None, help="Bundle holding the ablation models body-uncond, body-wo-P, body-wo-A, "
                                   "face-wo-L (default: --model); those present are evaluated too."),
    streaming: bool = typer.Option(False, "--streaming", help="Also the full model in live streaming's short windows "
                                   "(row 'Ours (streaming)'; about three times the full model's generation time)."),
    workers: int = typer.Option(None, min=1, help="Processes generating test chunks side by side (default: one per "
                                "free core); the figures do not depend on it."),
) -> None:
    """The paper's Table 1 and 2 for the model, its ablations and the Random, KNN and VQ-only baselines."""
    import sys

    from gesticulate.data.layout import CorpusError
    from gesticulate.evaluation.evaluate import evaluate as run_evaluation
    from gesticulate.evaluation.report import write_report
    from gesticulate.generation import BundleError

    try:
        with progress_bar("evaluating test chunks") as update:
            result = run_evaluation(model, data, samples=samples, steps=steps, chunks=chunks, repeats=repeats,
                                    seed=seed, ablations_dir=ablations, streaming=streaming, workers=workers,
                                    progress=update)
    except (CorpusError, BundleError, ValueError) as err:
        fail(str(err))
    report = write_report(result, out, "gesticulate " + " ".join(sys.argv[1:]))
    console.print(f"wrote {report}")


app.command()(generate)
app.command()(stream)

if __name__ == "__main__":
    app()
