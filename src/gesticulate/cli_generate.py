"""`gesticulate generate`: conversation audio -> OUT/<stem>.npz (all takes) [+ OUT/<stem>.mp4]."""

from __future__ import annotations

from pathlib import Path
from typing import Optional

import typer
from rich.console import Console

from gesticulate.generation import defaults

console = Console(stderr=True)


def _fail(message: str) -> None:
    console.print(f"[bold red]error:[/] {message}", highlight=False, soft_wrap=True)
    raise typer.Exit(2)


def generate(
    audio: Path = typer.Argument(..., help="Conversation audio: stereo (self, partner) or mono (self), any rate."),
    model: Path = typer.Option(defaults.DEFAULT_MODEL, "--model", show_default="the bundled default model",
                               help="Pipeline bundle directory (rig.json, data_stats.npz, face/ vq/ guide/ body/)."),
    out: Path = typer.Option(..., "--out", help="Directory to write <audio stem>.npz (and .mp4) into."),
    partner: Optional[Path] = typer.Option(None, "--partner", help="The partner's audio, when AUDIO is the self alone."),
    samples: int = typer.Option(1, "--samples", min=1, help="Takes to generate (different motion for the same audio)."),
    guidance_face: float = typer.Option(defaults.GUIDANCE_FACE, "--guidance-face",
                                        help="Classifier-free guidance scale of the face."),
    guidance_body: float = typer.Option(defaults.GUIDANCE_BODY, "--guidance-body",
                                        help="Classifier-free guidance scale of the body."),
    top_p: float = typer.Option(defaults.TOP_P, "--top-p", min=0.0, max=1.0,
                                help="Nucleus sampling of the guide poses: higher = more diverse."),
    temperature: float = typer.Option(1.0, "--temperature", min=0.0,
                                      help="Softmax temperature of the guide-pose sampling."),
    steps: int = typer.Option(defaults.STEPS, "--steps", min=1, help="Diffusion solver steps."),
    sampler: str = typer.Option(defaults.SAMPLER, "--sampler", help="Diffusion solver: ddim or dpmsolver++."),
    seed: int = typer.Option(0, "--seed", help="Random seed: the same seed gives the same motion."),
    render: bool = typer.Option(False, "--render",
                                help="Also render OUT/<stem>.mp4 (takes side by side when --samples > 1)."),
    size: int = typer.Option(512, "--size", min=64, help="Rendered frame size in pixels (per take)."),
    device: str = typer.Option("cpu", "--device", help="Torch device, e.g. cpu or cuda."),
) -> None:
    """Generate face and body motion for conversation audio with a trained pipeline bundle."""
    from gesticulate.audio import AudioError
    from gesticulate.generation import BundleError
    from gesticulate.pipeline import Pipeline
    from gesticulate.progress import progress_bar

    if sampler not in defaults.SAMPLERS:
        _fail(f"unknown sampler {sampler!r}; choose from {', '.join(defaults.SAMPLERS)}")
    try:
        pipe = Pipeline.from_pretrained(model, device=device)
        wave = pipe.load_audio(audio, partner)
        with progress_bar(f"generating {samples} take(s) of {audio.name}") as update:
            motion = pipe(wave, samples=samples, guidance_face=guidance_face, guidance_body=guidance_body, top_p=top_p,
                          temperature=temperature, steps=steps, sampler=sampler, seed=seed, progress=update)
    except (AudioError, BundleError) as err:
        _fail(str(err))
    motion.settings.update(audio=str(audio), partner=None if partner is None else str(partner))
    npz = motion.save(out / f"{audio.stem}.npz")
    console.print(f"wrote {npz} ({motion.num_samples} take(s), {motion.num_frames} frames, {motion.seconds:.1f} s)")
    if render:
        _render(motion, wave, out / f"{audio.stem}.mp4", size)


def _render(motion, wave, path: Path, size: int) -> None:
    from gesticulate.progress import progress_bar

    if not motion.rig.is_mannequin:
        _fail(f"the bundle's rig ({motion.rig.name}) is not our avatar: nothing to render (the .npz is written)")
    try:
        from gesticulate.render import render_takes, render_video
    except ImportError as err:
        _fail(f"rendering is not available ({err}); the .npz is written")
    with progress_bar(f"rendering {path.name}") as update:
        if motion.num_samples > 1:
            render_takes(path, [motion.take(i) for i in range(motion.num_samples)], wave, size=size,
                         labels=[f"take {i + 1}" for i in range(motion.num_samples)], progress=update)
        else:
            body, face = motion.take(0)
            render_video(path, body, face, wave, size=size, progress=update)
    console.print(f"wrote {path}")
