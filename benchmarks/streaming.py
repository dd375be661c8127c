"""Streaming latency: audio fed at real-time pace in small chunks through Pipeline.stream.

    python benchmarks/streaming.py [--audio FILE] [--minutes 5] [--chunk-ms 100] [--window 10] [--hop 1]
                                   [--every 0.2 [--immediate [--delay 0.067]]] [--lead 1] [--guide-window 20]
                                   [--guide-preroll 15]
                                   [--steps 8]
                                   [--[no-]distilled-face] [--distilled-body]
                                   [--threads 2]
                                   [--paper]

Prints, for the bundled model (and with --paper a paper-preset bundle of random weights: its speed
only), each frame's latency (from its audio having arrived to the frame coming out) as p50 / p95 /
max, the p95 of each minute (a lag that grows shows there), the wall time and the CPU time per second
of audio (above 1 core-second per second on 1 core, or 2 on 2, the stream falls behind) and the peak
memory. --every runs the low-latency stream (a window ending at the newest audio every that many
seconds, Pipeline.stream's `every`), catching up as the CLI and the live page do (one window takes
all the audio that waits), and --immediate hands each window's frames out at once (--delay: all but its newest
frames of that many seconds, Pipeline.stream's `delay`). The audio is the
bundled demo conversation repeated to --minutes, or --audio.
"""

from __future__ import annotations

import argparse
import resource
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from gesticulate.generation.audio_input import conversation
from gesticulate.generation.defaults import (DEFAULT_MODEL, DEMO_AUDIO, LIVE_LEAD, LIVE_WINDOW, STREAM_HOP,
                                             STREAM_PIPELINE, STREAM_SETTINGS, STREAM_STEPS, STREAM_WINDOW)
from gesticulate.pipeline import Pipeline
from gesticulate.stream.feed import Feed
from gesticulate.timebase import FPS, SAMPLE_RATE


def run(pipe: Pipeline, audio: np.ndarray, chunk_ms: int, every: int | None, immediate: bool, delay: int = 0,
        **settings) -> dict[str, object]:
    """settings: SamplingSettings fields (steps, spacing_face, distilled_face, ...)."""
    size = SAMPLE_RATE * chunk_ms // 1000
    live = every is not None
    feed = Feed((audio[i : i + size] for i in range(0, len(audio), size)), SAMPLE_RATE, realtime=True, catch_up=live)
    lags = []
    pulled = time.perf_counter()
    for chunk in pipe.stream(feed, SAMPLE_RATE, every=every, catch_up=live, immediate=immediate, delay=delay,
                             **settings):
        lags.append(feed.latencies(chunk.start, chunk.stop))
        pulled = time.perf_counter()
    lag = np.concatenate(lags)
    per_minute = [float(np.percentile(lag[a : a + 60 * FPS], 95)) for a in range(0, len(lag), 60 * FPS)]
    return {"frames": len(lag), "p50": np.percentile(lag, 50), "p95": np.percentile(lag, 95), "max": lag.max(),
            "per_minute_p95": per_minute, "wall": pulled - feed.started}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--audio", type=Path, default=DEMO_AUDIO)
    parser.add_argument("--minutes", type=float, default=5.0)
    parser.add_argument("--chunk-ms", type=int, default=100)
    parser.add_argument("--window", type=int, default=None,
                        help="seconds (default live streaming's 15, with --every the live page's 4)")
    parser.add_argument("--hop", type=int, default=STREAM_HOP // FPS, help="seconds")
    parser.add_argument("--every", type=float, default=None, help="seconds (low latency)")
    parser.add_argument("--immediate", action="store_true", help="with --every: each window's frames out at once")
    parser.add_argument("--delay", type=float, default=0.0,
                        help="with --immediate: seconds of each window's newest frames held back for the next")
    parser.add_argument("--steps", type=int, default=STREAM_STEPS)  # the live page's: --steps 4
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--distilled-face", action=argparse.BooleanOptionalAction, default=None,
                        help="the face from the bundle's distilled face (default: as live streaming, or as the live "
                             "page with --every)")
    parser.add_argument("--distilled-body", action="store_true",
                        help="the body from the bundle's distilled body (2 single passes a window)")
    parser.add_argument("--lead", type=float, default=0.0,
                        help="seconds before its frame that each guide keyframe is sampled (the live page: "
                             f"{LIVE_LEAD / FPS:g})")
    parser.add_argument("--guide-window", type=int, default=0,
                        help="seconds of audio the guide of a shorter window reads, the audio so far held over the "
                             "rest (Pipeline's guide_window; 0: each window's own)")
    parser.add_argument("--guide-preroll", type=int, default=0,
                        help="seconds of a quiet room the guide hears before the conversation (Pipeline's "
                             "guide_preroll)")
    parser.add_argument("--paper", action="store_true", help="also a paper-preset bundle (random weights)")
    args = parser.parse_args()
    if args.immediate and args.every is None:
        parser.error("--immediate is for the low-latency stream: give --every too")
    if args.delay and not args.immediate:
        parser.error("--delay is for the immediate stream: give --immediate too")
    if args.window is None:
        args.window = (STREAM_WINDOW if args.every is None else LIVE_WINDOW) // FPS
    plain = args.every is None  # live streaming's windows run with its face, joins and growing start (the same work)
    if args.distilled_face is None:
        args.distilled_face = STREAM_SETTINGS["distilled_face"] if plain else False
    torch.set_num_threads(args.threads)
    clip = conversation(args.audio)
    audio = np.tile(clip, (int(np.ceil(args.minutes * 60 * SAMPLE_RATE / len(clip))), 1))[: int(args.minutes * 60
                                                                                                  * SAMPLE_RATE)]
    bundles = [("bundled model", DEFAULT_MODEL)]
    tmp = tempfile.TemporaryDirectory()
    if args.paper:
        from gesticulate.generation.random_bundle import write_random_bundle

        bundles.append(("paper preset", write_random_bundle(Path(tmp.name) / "paper", size="paper",
                                                            distilled=args.distilled_face
                                                            or args.distilled_body)))
    windows = dict(window=FPS * args.window, overlap=FPS * (args.window - args.hop),
                   crossfade=STREAM_PIPELINE["crossfade"] if plain else True, grow=STREAM_PIPELINE["grow"] and plain,
                   lead=round(FPS * args.lead), guide_window=FPS * args.guide_window,
                   guide_preroll=FPS * args.guide_preroll)
    live = "" if plain else (f", low latency every {args.every:g} s{', immediate' * args.immediate}"
                             f"{f', {args.delay:g} s held back' * bool(args.delay)}")
    print(f"{args.minutes:g} min of {args.audio.name} at real-time pace in {args.chunk_ms} ms chunks; windows of "
          f"{args.window} s every {args.hop} s{', growing' * windows['grow']}{live}"
          f"{f', keyframes {args.lead:g} s ahead' * bool(args.lead)}"
          f"{f', the guide reading {args.guide_window} s' * bool(args.guide_window)}"
          f"{f', {args.guide_preroll} s of a quiet room before' * bool(args.guide_preroll)}; "
          f"{args.steps} diffusion steps{' (the face distilled)' * args.distilled_face}"
          f"{' (the body distilled)' * args.distilled_body}; "
          f"{args.threads} torch thread(s)")
    for name, bundle in bundles:
        pipe = Pipeline.from_pretrained(bundle, **windows)
        start = time.process_time()
        r = run(pipe, audio, args.chunk_ms, None if plain else round(FPS * args.every), args.immediate,
                round(FPS * args.delay), steps=args.steps,
                spacing_face=STREAM_SETTINGS["spacing_face"] if plain else 1.0, distilled_face=args.distilled_face,
                distilled_body=args.distilled_body)
        cpu = time.process_time() - start
        print(f"  {name}: latency p50 {r['p50']:.2f} s, p95 {r['p95']:.2f} s, max {r['max']:.2f} s over {r['frames']} "
              f"frames; p95 per minute {', '.join(f'{v:.2f}' for v in r['per_minute_p95'])} s; "
              f"{r['wall'] / (r['frames'] / FPS):.2f} s of wall time per second of audio, CPU {cpu / (r['frames'] / FPS):.2f} "
              f"core-s per s; peak memory {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20:.2f} GiB",
              flush=True)


if __name__ == "__main__":
    main()
