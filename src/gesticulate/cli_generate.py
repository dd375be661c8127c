"""`gesticulate generate`: conversation audio -> OUT/<stem>.npz (all takes) [+ OUT/<stem>.mp4]."""

from __future__ import annotations

import os
import typing
from collections.abc import Callable
from pathlib import Path
from typing import Optional

import typer
from rich.console import Console

from gesticulate.cli_common import fail, option, with_options
from gesticulate.export import FORMATS
from gesticulate.generation import defaults
from gesticulate.generation.settings import SamplingSettings, cli_knobs

console = Console(stderr=True)


def _settings(**values) -> SamplingSettings:
    try:
        return SamplingSettings(**values)
    except ValueError as err:
        fail(str(err))


def with_sampling_options(command: Callable) -> Callable:
    """`command(..., settings)` as a typer command with one option per knob of SamplingSettings
    (`--guidance-face`, ...: defaults, limits and help from the dataclass)."""
    hints = typing.get_type_hints(SamplingSettings)
    options = [option(f.name, hints[f.name], f.default, f.metadata["help"], **f.metadata["limits"]) for f in cli_knobs()]
    return with_options(command, "settings", _settings, after=options)


def generate_motion(
    audio: Path = typer.Argument(..., help="Conversation audio: stereo (self, partner) or mono (self), any rate."),
    model: Path = typer.Option(defaults.DEFAULT_MODEL, "--model", show_default="the bundled default model",
                               help="Pipeline bundle directory (rig.json, data_stats.npz, face/ vq/ guide/ body/)."),
    out: Path = typer.Option(..., "--out", help="Directory to write <audio stem>.npz (and .mp4) into."),
    partner: Optional[Path] = typer.Option(None, "--partner", help="The partner's audio, when AUDIO is the self alone."),
    render: bool = typer.Option(False, "--render",
                                help="Also render OUT/<stem>.mp4 (takes side by side when --samples > 1)."),
    size: int = typer.Option(512, "--size", min=64, help="Rendered frame size in pixels (per take)."),
    device: str = typer.Option("cpu", "--device", help="Torch device, e.g. cpu or cuda."),
    export: str = typer.Option(None, "--export", help=f"Also write these formats beside the .npz, comma-separated: "
                                                      f"{', '.join(FORMATS)} (docs/export.md)."),
    settings: SamplingSettings = SamplingSettings(),
) -> None:
    """Generate face and body motion for conversation audio with a trained pipeline bundle."""
    from gesticulate.audio import AudioError
    from gesticulate.bundle import BundleError
    from gesticulate.bundle.people import person_index
    from gesticulate.export import ExportError, format_of
    from gesticulate.generation.audio_input import conversation

    try:  # every input the user gave is checked before torch and the models load
        formats = [format_of(audio, f.strip()) for f in export.split(",")] if export else []
        person_index(model, settings.person)
        wave = conversation(audio, partner)
    except (AudioError, BundleError, ExportError) as err:
        fail(str(err))
    _output_directory(out)
    from gesticulate.pipeline import Pipeline
    from gesticulate.progress import progress_bar

    try:
        pipe = Pipeline.from_pretrained(model, device=device)
        with progress_bar(f"generating {settings.samples} take(s) of {audio.name}") as update:
            motion = pipe(wave, settings, progress=update)
    except (AudioError, BundleError) as err:
        fail(str(err))
    motion.settings.update(audio=str(audio), partner=None if partner is None else str(partner))
    npz = motion.save(out / f"{audio.stem}.npz")
    console.print(f"wrote {npz} ({motion.num_samples} take(s), {motion.num_frames} frames, {motion.seconds:.1f} s)")
    for name in formats:
        _export(motion, out / audio.stem, name)
    if render:
        _render(motion, wave, out / f"{audio.stem}.mp4", size)


def _output_directory(out: Path) -> None:
    """Make `out` a directory to write into, or say in one line why it cannot be one."""
    if out.exists() and not out.is_dir():
        fail(f"--out {out} is a file; give a directory to write the motion into")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        fail(f"--out {out}: cannot create that directory ({err.strerror or err})")
    if not os.access(out, os.W_OK | os.X_OK):
        fail(f"--out {out}: the directory is not writable")


def _export(motion, stem: Path, name: str) -> None:
    from gesticulate.export import ExportError, export_motion

    try:
        paths = export_motion(motion, stem.with_name(stem.name + FORMATS[name].suffix), format=name)
    except ExportError as err:
        fail(f"{err} (the .npz is written)")
    console.print(f"wrote {', '.join(str(p) for p in paths)}")


generate = with_sampling_options(generate_motion)
generate.__name__ = "generate"


def _render(motion, wave, path: Path, size: int) -> None:
    from gesticulate.progress import progress_bar

    if not motion.rig.is_mannequin:
        fail(f"the bundle's rig ({motion.rig.name}) is not our avatar: nothing to render (the .npz is written)")
    try:
        from gesticulate.render import render_motion
    except ImportError as err:
        fail(f"rendering is not available ({err}); the .npz is written")
    with progress_bar(f"rendering {path.name}") as update:
        render_motion(path, motion, wave, size=size, progress=update)
    console.print(f"wrote {path}")
