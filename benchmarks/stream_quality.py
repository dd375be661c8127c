"""What does streaming cost the motion? Offline generation against streams, on the validation scenes.

    python benchmarks/stream_quality.py BUNDLE PEOPLE_DIR [--chunks-per-person 4] [--steps 20 4]
                                        [--no-windows] [--window 10] [--stream-steps 8] [--spacing-face 0.6]
                                        [--[no-]crossfade] [--[no-]grow] [--[no-]distilled-face]
                                        [--distilled-body] [--every 0.2 0.3] [--live-window 4] [--live-steps 4]
                                        [--immediate] [--live-distilled-face] [--live-distilled-body]
                                        [--lead 30] [--guide-window 20] [--live-guide-window 20] [--guide-preroll 15]
                                        [--lead-in 15] [--scene-starts | --all-scenes] [--takes 1]

Rows, each chunk generated as its own person with --takes takes (seeds: the chunk's index, then on by the number of
chunks; FD pools them as samples), against the ground truth of every person's validation chunks (never the test
scenes): offline generation at each of --steps; the stream in live streaming's windows and settings
(generation.defaults.STREAM_*), which is what `evaluate --streaming` reports (--window / --stream-steps /
--spacing-face / --crossfade: other ones, the same hop); and the low-latency stream in the live page's windows
(Pipeline.stream's `every`; --live-window: other lengths) at each of --every seconds and --live-steps (with
--immediate, also each of those handing its frames out at once). --lead: both streams sample their guide keyframes
that many frames early (Pipeline's lead); --guide-window / --live-guide-window: the seconds of audio their guide
transformer reads (Pipeline's guide_window); --guide-preroll: the seconds of a quiet room every row's guide hears
before the conversation (Pipeline's guide_preroll). Figures: body FD_g, FD_k and keyframe speed peak, face FD_g, the
three lip errors (mm^2), the listener/speaker motion ratio and the mouth's correlation with the self's loudness.
--lead-in S streams S seconds of each scene before its chunk (and leaves out the chunks with less before them, in
every row): streams in their steady state rather than at the start of a conversation, where the windows are still
short or, without growing, the first one waits. --scene-starts keeps only the chunks that begin their scene, as every
test chunk of the evaluation does: a conversation streamed from its very start. --all-scenes takes the first 20 s
of every scene of every split instead, test scenes too: for a corpus no model trained on (a new one of the same
people), not the bundle's own.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from gesticulate.data.people import open_people
from gesticulate.evaluation import metrics
from gesticulate.evaluation.beat import audio_onsets
from gesticulate.evaluation.evaluate import CHUNK, MethodMotion, TestChunk, _behaviour, _lip_table
from gesticulate.generation.defaults import LIVE_WINDOW, STREAM_HOP, STREAM_PIPELINE, STREAM_SETTINGS, STREAM_WINDOW
from gesticulate.pipeline import Pipeline
from gesticulate.timebase import FPS, SAMPLE_RATE
from settings_sweep import validation_chunks

Generate = Callable[[TestChunk, np.ndarray, int], tuple[np.ndarray, np.ndarray]]  # -> body (T, D), face (T, D)


def offline(pipe: Pipeline, steps: int) -> Generate:
    def run(chunk: TestChunk, audio: np.ndarray, seed: int) -> tuple[np.ndarray, np.ndarray]:
        m = pipe(audio, samples=1, seed=seed, person=chunk.person, steps=steps)
        return m.body[0], m.face[0]
    return run


def streamed(pipe: Pipeline, every: int | None, immediate: bool = False, lead_in: int = 0, delay: int = 0,
             **settings) -> Generate:
    """settings: SamplingSettings fields (steps, spacing_face, distilled_face, ...); lead_in: frames of the scene
    streamed before the chunk (the chunk's own frames are scored)."""
    def run(chunk: TestChunk, audio: np.ndarray, seed: int) -> tuple[np.ndarray, np.ndarray]:
        if lead_in:
            audio = chunk.corpus.audio(chunk.scene, chunk.start - lead_in, chunk.start + CHUNK)
        size = SAMPLE_RATE // 10  # 100 ms chunks
        parts = list(pipe.stream((audio[i : i + size] for i in range(0, len(audio), size)), seed=seed,
                                 person=chunk.person, every=every, immediate=immediate, delay=delay,
                                 **settings))
        return np.concatenate([p.body for p in parts])[lead_in:], np.concatenate([p.face for p in parts])[lead_in:]
    return run


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bundle", type=Path)
    parser.add_argument("people", type=Path)
    parser.add_argument("--chunks-per-person", type=int, default=4)
    parser.add_argument("--steps", type=int, nargs="*", default=[20, 4], help="offline rows")
    parser.add_argument("--no-windows", action="store_true", help="leave out the row of live streaming's windows")
    parser.add_argument("--window", type=float, default=STREAM_WINDOW / FPS,
                        help="seconds of the streamed windows (default live streaming's); they still hop by its hop")
    parser.add_argument("--stream-steps", type=int, default=STREAM_SETTINGS["steps"],
                        help="solver steps of the streamed windows")
    parser.add_argument("--spacing-face", type=float, default=STREAM_SETTINGS["spacing_face"],
                        help="the face's timestep spacing in the streamed windows")
    on_off = argparse.BooleanOptionalAction
    parser.add_argument("--crossfade", action=on_off, default=STREAM_PIPELINE["crossfade"],
                        help="the streamed windows crossfade into the next (offline's join)")
    parser.add_argument("--grow", action=on_off, default=STREAM_PIPELINE["grow"],
                        help="the streamed windows grow from the start (1 s, 2 s, ...)")
    parser.add_argument("--distilled-face", action=on_off, default=STREAM_SETTINGS["distilled_face"],
                        help="the streamed rows sample the face with the bundle's distilled face")
    parser.add_argument("--distilled-body", action="store_true",
                        help="the streamed rows sample the body with the bundle's distilled body")
    parser.add_argument("--live-distilled-face", action="store_true",
                        help="the low-latency rows sample the face with the bundle's distilled face")
    parser.add_argument("--live-distilled-body", action="store_true",
                        help="the low-latency rows sample the body with the bundle's distilled body")
    parser.add_argument("--every", type=float, nargs="*", default=[0.2, 0.3], help="seconds, low-latency rows")
    parser.add_argument("--live-window", type=float, default=LIVE_WINDOW / FPS,
                        help="seconds of the low-latency rows' windows (default the live page's)")
    parser.add_argument("--live-steps", type=int, default=4)
    parser.add_argument("--immediate", action="store_true", help="also the low-latency rows handing frames out at once")
    parser.add_argument("--delay", type=int, nargs="*", default=[0],
                        help="frames the immediate rows hold back (one row each; Pipeline.stream's delay)")
    parser.add_argument("--lead", type=int, default=0,
                        help="frames before its frame that the streamed rows sample each guide keyframe")
    parser.add_argument("--guide-window", type=float, default=0.0,
                        help="seconds of audio the guide of a shorter streamed window reads, the audio so far held "
                             "over the rest (Pipeline's guide_window; 0: each window's own)")
    parser.add_argument("--live-guide-window", type=float, default=0.0, help="the same for the low-latency rows")
    parser.add_argument("--guide-preroll", type=int, default=0,
                        help="seconds of a quiet room every row's guide hears before the conversation "
                             "(Pipeline's guide_preroll)")
    parser.add_argument("--takes", type=int, default=1, help="takes of each chunk in every row (one seed each)")
    parser.add_argument("--lead-in", type=float, default=0.0,
                        help="seconds of each scene streamed before its chunk, the chunks without as much before them "
                             "left out of every row: streams in their steady state, not at a conversation's start")
    parser.add_argument("--scene-starts", action="store_true",
                        help="only the chunks that begin their scene (a conversation's start, as the evaluation's)")
    parser.add_argument("--all-scenes", action="store_true",
                        help="the first 20 s of every scene, every split: a corpus that no model trained on")
    args = parser.parse_args()
    if args.all_scenes and (args.lead_in or args.scene_starts):
        parser.error("--all-scenes takes every scene's start: leave out --lead-in and --scene-starts")
    lead_in = round(args.lead_in * FPS)
    chunks = ([TestChunk(corpus, person, scene, 0) for person, corpus in open_people(args.people).items()
               for scene in corpus.names] if args.all_scenes else
              [c for c in validation_chunks(args.people, args.chunks_per_person)
               if c.start >= lead_in and (c.start == 0 or not args.scene_starts)])
    audio = [c.audio() for c in chunks]
    gt = MethodMotion(*(np.stack([c.takes()[0][k] for c in chunks]) for k in (0, 1)))
    onsets = [audio_onsets(a) for a in audio]
    preroll = FPS * args.guide_preroll
    whole = Pipeline.from_pretrained(args.bundle, guide_preroll=preroll)
    window = round(args.window * FPS)
    # one bundle loaded, three window plans over it
    windows = Pipeline(whole.bundle, whole.device, window=window, overlap=window - STREAM_HOP, crossfade=args.crossfade,
                       grow=args.grow, lead=args.lead, guide_window=round(args.guide_window * FPS),
                       guide_preroll=preroll)
    live_window = round(args.live_window * FPS)
    live = Pipeline(whole.bundle, whole.device, window=live_window, overlap=live_window - STREAM_HOP, lead=args.lead,
                    guide_window=round(args.live_guide_window * FPS), guide_preroll=preroll)
    early = f", keyframes {args.lead} frames early" * bool(args.lead)
    rows = {f"offline, {s} steps": offline(whole, s) for s in args.steps}
    if not args.no_windows:
        face = "distilled face" if args.distilled_face else f"face spacing {args.spacing_face:g}"
        rows[f"stream, windows of {window / FPS:g} s every {STREAM_HOP // FPS} s, {args.stream_steps} steps, "
             f"{face}{', distilled body' * args.distilled_body}{', crossfading' * args.crossfade}"
             f"{', growing' * args.grow}{early}"
             f"{f', guide reads {args.guide_window:g} s' * bool(args.guide_window)}"] = \
            streamed(windows, None, lead_in=lead_in, steps=args.stream_steps, spacing_face=args.spacing_face,
                     distilled_face=args.distilled_face, distilled_body=args.distilled_body)
    for every in args.every:
        for immediate, delay in [(False, 0)] + [(True, d) for d in args.delay] * args.immediate:
            rows[f"low latency, {live_window / FPS:g} s every {every:g} s, {args.live_steps} steps"
                 f"{', immediate' * immediate}{f', {delay} frames held back' * bool(delay)}"
                 f"{', distilled face' * args.live_distilled_face}{', distilled body' * args.live_distilled_body}"
                 f"{early}{f', guide reads {args.live_guide_window:g} s' * bool(args.live_guide_window)}"] = \
                streamed(live, round(FPS * every), immediate, lead_in, delay, steps=args.live_steps,
                         distilled_face=args.live_distilled_face, distilled_body=args.live_distilled_body)
    which = "scene starts" if args.all_scenes else "validation chunks"
    print(f"{len(chunks)} {which} of 20 s, {args.takes} take(s) each"
          + f"; the guide hears {args.guide_preroll} s of a quiet room first" * bool(preroll)
          + (f"; the streams start {args.lead_in:g} s before each" if lead_in else ""))
    for name, generate in rows.items():
        start = time.perf_counter()
        made = [generate(c, a, i + k * len(chunks)) for k in range(args.takes)
                for i, (c, a) in enumerate(zip(chunks, audio, strict=True))]
        body, face = (np.stack(x).reshape(args.takes, len(chunks), *x[0].shape) for x in zip(*made))
        lips = _lip_table(gt.face, face)
        behaviour = _behaviour(audio, onsets, MethodMotion(body, face))
        print(f"{name:48s} FD_g {metrics.fd_g(gt.body, body):.4f}  FD_k {metrics.fd_k(gt.body, body):.5f}  keyframe "
              f"speed peak {behaviour['keyframe speed peak']:.2f}  face FD_g {metrics.fd_g(gt.face, face):.4f}  lips "
              f"{lips['horizontal']:.2f} / {lips['vertical']:.2f} / {lips['mesh_l2']:.2f}  listener/speaker "
              f"{behaviour['listener/speaker']:.3f}  mouth~loudness {behaviour['mouth~loudness']:.3f}  "
              f"({time.perf_counter() - start:.0f} s)", flush=True)


if __name__ == "__main__":
    main()
