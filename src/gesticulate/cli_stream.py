"""`gesticulate stream`: motion while the audio is still coming, from a file or raw PCM on standard input,
printed with its latency, optionally sent live as Live Link Face packets; OUT/<name>.npz at the end."""

from __future__ import annotations

import json
from dataclasses import asdict
from pathlib import Path
from typing import Optional

import numpy as np
import typer

from gesticulate.cli_common import fail
from gesticulate.cli_generate import _output_directory, console, with_sampling_options
from gesticulate.generation import defaults
from gesticulate.generation.settings import SamplingSettings


def stream_motion(
    audio: Optional[Path] = typer.Argument(None, help="Conversation audio file (mono self, or stereo self + partner); "
                                                      "or --stdin."),
    out: Path = typer.Option(..., "--out", help="Directory for <name>.npz (the whole motion) and <name>.latency.json."),
    stdin: bool = typer.Option(False, "--stdin", help="Read raw PCM from standard input instead (e.g. from a TTS "
                                                      "engine or a phone bridge) until it closes."),
    rate: int = typer.Option(None, "--rate", help="--stdin: its sample rate in Hz."),
    channels: int = typer.Option(1, "--channels", help="--stdin: 1 (the self) or 2 (self, partner), interleaved."),
    sample_format: str = typer.Option("s16", "--sample-format", help="--stdin: s16 (16-bit) or f32, little-endian."),
    realtime: bool = typer.Option(False, "--realtime", help="Hand a file's audio over no faster than it plays, as a "
                                                            "live source would."),
    chunk_ms: int = typer.Option(100, "--chunk-ms", min=1, help="Audio chunk size in milliseconds."),
    window: int = typer.Option(defaults.WINDOW // 30, "--window", min=2, help="Generation window in seconds: a "
                                                                              "window's motion comes out once its "
                                                                              "audio is in."),
    hop: int = typer.Option((defaults.WINDOW - defaults.OVERLAP) // 30, "--hop", min=1,
                            help="Seconds from one window to the next (less than --window)."),
    every: Optional[float] = typer.Option(None, "--every", help="Low latency: seconds of new audio after which a "
                                                                "window ending at the newest audio runs and hands out "
                                                                "the frames two windows have seen (at most half of "
                                                                "--window minus --hop; the motion is then not the "
                                                                "offline one). With --realtime or --stdin a stream "
                                                                "that fell behind catches up."),
    immediate: bool = typer.Option(False, "--immediate", help="With --every: hand each window's frames out as soon as "
                                                              "it has run, --every sooner (the joins then rest on "
                                                              "in-painting alone)."),
    delay: float = typer.Option(0.0, "--delay", help="With --immediate: seconds (below --every) of each window's "
                                                     "newest frames held back for the next window, which crossfades "
                                                     "from them: the mouth then hears that far past each frame."),
    crossfade: bool = typer.Option(True, "--crossfade/--no-crossfade", help="Crossfade each window's last second "
                                                                           "into the next window's (as offline), or "
                                                                           "take the next window's alone (better for "
                                                                           "windows a second apart)."),
    grow: bool = typer.Option(False, "--grow", help="Let the windows before the first whole one grow by --hop from "
                                                    "the start, so the first motion comes out after --hop instead "
                                                    "of after --window."),
    lead: float = typer.Option(0.0, "--lead", help="Seconds (0 to 1) before its frame that each guide keyframe is "
                                                   "sampled, from the audio so far: the newest motion heads for its "
                                                   "next keyframe instead of holding the last one."),
    guide_window: int = typer.Option(0, "--guide-window", help="Seconds of audio the guide transformer of a "
                                                               "shorter window reads, the audio so far held over "
                                                               "the rest (0: the window's own)."),
    guide_preroll: int = typer.Option(0, "--guide-preroll", help="Seconds of a quiet room the guide transformer "
                                                                 "hears before the conversation (0: none)."),
    livelink: Optional[str] = typer.Option(None, "--livelink", help="HOST:PORT: send the face as Live Link Face "
                                                                    "packets (Unreal / MetaHuman)."),
    model: Path = typer.Option(defaults.DEFAULT_MODEL, "--model", show_default="the bundled default model",
                               help="Pipeline bundle directory."),
    device: str = typer.Option("cpu", "--device", help="Torch device, e.g. cpu or cuda."),
    settings: SamplingSettings = SamplingSettings(),
) -> None:
    """Generate motion while the conversation's audio streams in, and say how far behind it runs."""
    from gesticulate.audio import AudioError
    from gesticulate.bundle import BundleError
    from gesticulate.bundle.people import person_index
    from gesticulate.stream.feed import Feed, file_chunks, stdin_chunks
    from gesticulate.stream.livelink import parse_address

    try:  # everything the user gave, before the models load
        if (audio is None) == (not stdin):
            raise ValueError("give an audio file or --stdin (one of them)")
        if stdin and rate is None:
            raise ValueError("--stdin needs --rate (the PCM's sample rate in Hz)")
        if not hop < window:
            raise ValueError(f"--hop ({hop} s) must be shorter than --window ({window} s)")
        every_frames = None if every is None else round(30 * every)
        if every is not None and not 1 <= every_frames <= 15 * (window - hop):
            raise ValueError(f"--every {every:g}: give 1/30 s (one frame) to half of --window minus --hop "
                             f"({(window - hop) / 2:g} s)")
        if immediate and every is None:
            raise ValueError("--immediate is for the low-latency stream: give --every too")
        delay_frames = round(30 * delay)
        if delay and not (immediate and 0 < delay_frames < every_frames):
            raise ValueError(f"--delay {delay:g}: give it with --immediate, from 1/30 s (one frame) to less than "
                             f"--every")
        if grow and every is not None:
            raise ValueError("--grow is for windows every --hop: the low-latency stream (--every) grows its own")
        if not 0 <= lead <= 1:
            raise ValueError(f"--lead {lead:g}: give 0 to 1 second (one guide keyframe period)")
        if guide_window < 0:
            raise ValueError(f"--guide-window {guide_window}: give 0 (each window's own audio) or more seconds")
        if guide_preroll < 0:
            raise ValueError(f"--guide-preroll {guide_preroll}: give 0 (none) or more seconds")
        if settings.samples != 1:
            raise ValueError("a stream makes one take: leave --samples at 1")
        address = parse_address(livelink) if livelink else None
        person_index(model, settings.person)
        chunk_s = chunk_ms / 1000
        chunks, source_rate = (stdin_chunks(rate, channels, sample_format, chunk_s), rate) if stdin else \
            file_chunks(audio, chunk_s)
    except (AudioError, BundleError, ValueError) as err:
        fail(str(err))
    _output_directory(out)
    name = "stdin" if stdin else audio.stem
    from gesticulate.motion import Motion
    from gesticulate.pipeline import Pipeline
    from gesticulate.stream.livelink import LiveLinkSender

    overlap = window - hop
    # a live source (paced, or a pipe) does not wait for a slow stream: then its backlog goes into one window
    catch_up = every is not None and (realtime or stdin)
    feed = Feed(chunks, source_rate, realtime, catch_up)
    sender = LiveLinkSender(*address) if address else None
    faces, bodies, latencies = [], [], []
    try:
        # fade: the overlap's last second
        pipe = Pipeline.from_pretrained(model, device=device, window=30 * window, overlap=30 * overlap,
                                        fade=30, crossfade=crossfade, grow=grow, lead=round(30 * lead),
                                        guide_window=30 * guide_window, guide_preroll=30 * guide_preroll)
        for chunk in pipe.stream(feed, source_rate, settings, every=every_frames, catch_up=catch_up,
                                 immediate=immediate, delay=delay_frames):
            lag = feed.latencies(chunk.start, chunk.stop)
            latencies.append(lag)
            faces.append(chunk.face)
            bodies.append(chunk.body)
            if sender is not None:
                sender.send(chunk.start, chunk.face, chunk.body)
            console.print(f"frames {chunk.start}-{chunk.stop - 1} ({chunk.stop / 30:.1f} s): latency "
                          f"{lag.max():.2f} s (oldest frame) to {lag.min():.2f} s (newest)", highlight=False)
    except (AudioError, BundleError, ValueError) as err:
        fail(str(err))
    finally:
        if sender is not None:
            sender.close()
    lag = np.concatenate(latencies)
    motion = Motion(face=np.concatenate(faces)[None], body=np.concatenate(bodies)[None], fps=pipe.fps, rig=pipe.rig,
                    settings={**asdict(settings), "parts": list(settings.parts), "stream": True, "window": window,
                              "hop": hop, "crossfade": crossfade, "grow": grow, "lead": lead,
                              "guide_window": guide_window, "guide_preroll": guide_preroll, "every": every,
                              "immediate": immediate, "delay": delay, "realtime": realtime,
                              "audio": "stdin" if stdin else str(audio)})
    npz = motion.save(out / f"{name}.npz")
    p50, p95 = np.percentile(lag, [50, 95])
    figures = {"frames": len(lag), "seconds": len(lag) / pipe.fps, "realtime": realtime, "window_s": window,
               "hop_s": hop, "lead_s": lead, "every_s": every, "immediate": immediate, "delay_s": delay,
               "chunk_ms": chunk_ms,
               "latency_p50_s": float(p50), "latency_p95_s": float(p95), "latency_max_s": float(lag.max())}
    from gesticulate.io import atomic_write_text

    atomic_write_text(out / f"{name}.latency.json", json.dumps(figures, indent=2) + "\n")
    console.print(f"wrote {npz} ({len(lag)} frames); latency p50 {figures['latency_p50_s']:.2f} s, "
                  f"p95 {figures['latency_p95_s']:.2f} s, max {figures['latency_max_s']:.2f} s")


stream = with_sampling_options(stream_motion)
stream.__name__ = "stream"
