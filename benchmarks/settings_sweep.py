"""Which sampling settings suit a bundle? Table 1 figures per value of one knob, on the validation scenes.

    python benchmarks/settings_sweep.py BUNDLE PEOPLE_DIR [--part face|body] [--knob guidance_face]
                                        [--values 1 2 3 4 10] [--chunks-per-person 2] [--samples 2]
                                        [--ablations BUNDLE] [--base '{"temperature": 0.8}']

The defaults of generation/defaults.py are chosen with it. KNOB is a field of SamplingSettings
(guidance_face, guidance_body, top_p, temperature, steps, ...). It runs on every person's validation
scenes (never the test scenes the evaluation reports on), each chunk generated as its own person.
Face: FD_g and Div_g against the ground truth, the three lip errors (mm^2) and the mouth's
correlation with the self's loudness, for the model and, with --ablations, its "w/o L". --base holds the
other settings fixed at other values than their defaults (a JSON object of SamplingSettings fields). Body: FD_g,
FD_k, Div_sample, the keyframe speed peak, beat consistency and the listener/speaker ratio (evaluation/evaluate.py
says what each is; the ground truth's beat and ratio are printed first).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from gesticulate.analysis import keyframe_speed_peak
from gesticulate.data.people import open_people
from gesticulate.data.windows import evaluation_chunks
from gesticulate.evaluation import metrics
from gesticulate.evaluation.beat import audio_onsets
from gesticulate.evaluation.evaluate import CHUNK, TestChunk, _ablation_pipelines, _behaviour, _lip_table, MethodMotion
from gesticulate.generation.settings import SamplingSettings
from gesticulate.pipeline import Pipeline


def validation_chunks(people_dir: Path, per_person: int) -> list[TestChunk]:
    return [TestChunk(corpus, person, scene, start) for person, corpus in open_people(people_dir).items()
            for scene, start in evaluation_chunks(corpus, "val", CHUNK)[:per_person]]


def figures(part: str, gt: np.ndarray, motion: np.ndarray, audio: list[np.ndarray], onsets: list[np.ndarray]) -> str:
    """motion (S, N, T, D) against gt (N, T, D); onsets: the self's audio onsets of each chunk (audio_onsets)."""
    row = f"FD_g {metrics.fd_g(gt, motion):.4f}"
    if part == "face":
        lips = _lip_table(gt, motion)
        mouth = _behaviour(audio, onsets, MethodMotion(None, motion))["mouth~loudness"]
        return (f"{row}  Div_g {metrics.div_g(motion):.3f}  lips {lips['horizontal']:.2f} / {lips['vertical']:.2f} / "
                f"{lips['mesh_l2']:.2f}  mouth~loudness {mouth:.3f}")
    peak = keyframe_speed_peak(list(motion.reshape(-1, *motion.shape[2:])))
    behaviour = _behaviour(audio, onsets, MethodMotion(motion, None))
    return (f"{row}  FD_k {metrics.fd_k(gt, motion):.5f}  Div_sample {metrics.div_sample(motion):.4f}  keyframe peak "
            f"{peak:.2f}  beat {behaviour['beat']:.3f}  listener/speaker {behaviour['listener/speaker']:.3f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bundle", type=Path)
    parser.add_argument("people", type=Path)
    parser.add_argument("--part", choices=("face", "body"), default="face")
    parser.add_argument("--knob", default=None, help="a SamplingSettings field (default: guidance_PART)")
    parser.add_argument("--values", type=float, nargs="+", default=[1.0, 2.0, 3.0, 4.0, 10.0])
    parser.add_argument("--chunks-per-person", type=int, default=2)
    parser.add_argument("--samples", type=int, default=2)
    parser.add_argument("--ablations", type=Path, default=None, help="a bundle with face-wo-L (face part only)")
    parser.add_argument("--base", type=json.loads, default={}, help="other settings for every value (JSON)")
    args = parser.parse_args()
    knob = args.knob or f"guidance_{args.part}"
    kind = type(getattr(SamplingSettings(), knob))

    chunks = validation_chunks(args.people, args.chunks_per_person)
    pipes = {"Ours": Pipeline.from_pretrained(args.bundle)}
    if args.ablations and args.part == "face":
        ablated, _ = _ablation_pipelines(args.bundle, args.ablations)
        if "Ours w/o L" in ablated:
            pipes["Ours w/o L"] = ablated["Ours w/o L"][0]
    audio = [c.audio() for c in chunks]
    gt = np.stack([c.takes()[0][0 if args.part == "body" else 1] for c in chunks])
    print(f"{len(chunks)} validation chunks of 20 s, {args.samples} samples each, {args.part}"
          + (f", with {json.dumps(args.base)}" if args.base else ""))
    onsets = [audio_onsets(a) for a in audio]
    if args.part == "body":
        truth = _behaviour(audio, onsets, MethodMotion(gt[None], None))
        print(f"GT: beat {truth['beat']:.3f}  listener/speaker {truth['listener/speaker']:.3f}")
    for name, pipe in pipes.items():
        for value in args.values:
            start = time.perf_counter()
            motion = np.stack([getattr(pipe(a, parts=(args.part,), samples=args.samples, seed=i, person=c.person,
                                            **{**args.base, knob: kind(value)}), args.part)
                               for i, (c, a) in enumerate(zip(chunks, audio, strict=True))], 1)
            print(f"{name:11s} {knob} {value:4g}: {figures(args.part, gt, motion, audio, onsets)}  "
                  f"({time.perf_counter() - start:.0f} s)", flush=True)


if __name__ == "__main__":
    main()
