"""Does generated motion behave like the ground truth? Figures on the held-out test scenes.

    python benchmarks/generated_vs_truth.py BUNDLE CORPUS [--seconds 40] [--samples 3] [--json out.json]

For the first SECONDS of every test scene: (a) correlation of the self's mouth opening with the
self channel's loudness, (b) the self's motion while only the partner speaks over while it speaks,
both for the ground truth and for generated motion; and the spread across samples of the same
audio (Div_sample of body and face) next to the spread across the ground-truth takes.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from gesticulate.analysis import motion_figures
from gesticulate.data.corpus import Corpus
from gesticulate.evaluation.metrics import div_sample
from gesticulate.pipeline import Pipeline


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bundle")
    parser.add_argument("corpus")
    parser.add_argument("--seconds", type=float, default=40.0)
    parser.add_argument("--samples", type=int, default=3)
    parser.add_argument("--steps", type=int, default=None, help="diffusion steps (default: the pipeline's)")
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    corpus, pipe = Corpus(args.corpus), Pipeline.from_pretrained(args.bundle)
    options = {} if args.steps is None else {"steps": args.steps}
    truth, generated = [], []
    takes_of = {"truth": {"body": [], "face": []}, "generated": {"body": [], "face": []}}  # (S, T, D) per scene
    seconds_generated, start = 0.0, time.perf_counter()
    for name in corpus.split["test"]:
        frames = min(corpus.frames(name), int(args.seconds * corpus.fps))
        audio, tracked = corpus.audio(name, 0, frames), ~corpus.missing_face(name)[:frames]
        takes = [(b[:frames], f[:frames]) for b, f in corpus.takes(name)]
        motion = pipe(audio, samples=args.samples, seed=0, **options)
        seconds_generated += frames / corpus.fps * args.samples
        truth.append((audio, takes[0][1], takes[0][0], tracked))
        generated += [(audio, motion.face[s], motion.body[s], None) for s in range(args.samples)]
        takes_of["truth"]["body"].append(np.stack([b for b, _ in takes]))
        takes_of["truth"]["face"].append(np.stack([f for _, f in takes]))
        takes_of["generated"]["body"].append(motion.body)
        takes_of["generated"]["face"].append(motion.face)
    elapsed = time.perf_counter() - start
    gt, gen = motion_figures(truth), motion_figures(generated)
    # Div_sample wants (S, clips, T, D): every test scene is cut to the same length
    spread = {part: {who: div_sample(np.stack(takes_of[who][part], axis=1)) for who in takes_of}
              for part in ("body", "face")}
    result = {
        "scenes": corpus.split["test"], "seconds_per_scene": args.seconds, "samples": args.samples,
        "mouth_loudness_correlation": {"truth": gt.mouth_loudness_correlation, "generated": gen.mouth_loudness_correlation},
        "listener_speaker_motion_ratio": {"truth": gt.listener_speaker_motion_ratio,
                                          "generated": gen.listener_speaker_motion_ratio},
        "div_sample": spread,
        "generation_seconds_per_20s_of_audio": elapsed / seconds_generated * 20 * args.samples,
    }
    print(f"{'figure':<38}{'ground truth':>14}{'generated':>12}")
    print(f"{'mouth / self loudness correlation':<38}{gt.mouth_loudness_correlation:>14.3f}{gen.mouth_loudness_correlation:>12.3f}")
    print(f"{'listening / speaking motion ratio':<38}{gt.listener_speaker_motion_ratio:>14.3f}{gen.listener_speaker_motion_ratio:>12.3f}")
    for part in ("body", "face"):
        print(f"{'Div_sample ' + part + ' (truth: across takes)':<38}{spread[part]['truth']:>14.4f}{spread[part]['generated']:>12.4f}")
    print(f"generation: {result['generation_seconds_per_20s_of_audio']:.1f} s per 20 s of audio ({args.samples} samples at once)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(result, f, indent=2)


if __name__ == "__main__":
    main()
