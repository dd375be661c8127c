"""Where does the guide stage lose? Body FD_g on the validation scenes of guide poses of each origin.

    python benchmarks/guide_stage.py BUNDLE PEOPLE_DIR [--chunks-per-person 9] [--samples 4]
                                     [--sampling '{"top_p": 1.0}' ...] [--body]

Rows, each against the ground truth of every person's validation chunks (never the test scenes):
- the ground truth's 1 fps keyframes, linearly upsampled: what a perfect guide could give unaided;
- the same keyframes through the bundle's VQ-VAE (encoded, decoded), upsampled: the tokenisation's cost;
- the keyframes of Random's and KNN's real motion (the person's training segments, 1 per chunk), upsampled,
  plain and through the VQ-VAE: what copying real keyframes gives, the bar for a guide transformer;
- the guide transformer's sampled keyframes, upsampled (the evaluation's VQ-only), once per --sampling, and
  each token sampled one ahead of the ground truth's tokens (teacher forced: every token given the true ones
  before it; a causal guide's only): what the guide's errors cost once they compound, it being fed its own samples;
- with --body, the body diffusion given the exact and the VQ-reconstructed keyframes.
Each row prints FD_g, FD_k, the mean and range of single samples' FD_g, Div_sample and the keyframe step (the
mean joint travel between consecutive keyframes, m). The guide-only rows skip the body diffusion, so sampling
settings are fast to compare.
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch
from einops import rearrange

from gesticulate.analysis import keyframe_step
from gesticulate.data.people import open_people
from gesticulate.evaluation import metrics
from gesticulate.evaluation.baselines import SegmentBank
from gesticulate.evaluation.evaluate import CHUNK, upsample_guide_poses
from gesticulate.models.guidance import combine
from gesticulate.models.guide_transformer import GuideTransformer, nucleus_sample
from gesticulate.pipeline import Pipeline
from settings_sweep import validation_chunks


def row(name: str, gt: np.ndarray, motion: np.ndarray) -> str:
    """motion (S, N, T, D) against gt (N, T, D). With several samples, also the mean (min-max) of each sample's own
    FD_g, whose spread shows how far one draw of samples is from the next (FD_g over all S moves by a fifth)."""
    step = keyframe_step(list(motion.reshape(-1, *motion.shape[2:])))
    spread = ""
    if len(motion) > 1:
        each = [metrics.fd_g(gt, m[None]) for m in motion]
        spread = (f"  (single samples {np.mean(each):.4f}, {min(each):.4f}-{max(each):.4f})"
                  f"  Div_sample {metrics.div_sample(motion):.4f}")
    return (f"{name:34s} FD_g {metrics.fd_g(gt, motion):.4f}  FD_k {metrics.fd_k(gt, motion):.5f}{spread}"
            f"  keyframe step {step:.4f}")


def encoded(pipe: Pipeline, keyframes: np.ndarray) -> torch.Tensor:
    """Raw keyframes (N, K, D) -> the bundle's tokens (N, K, Q)."""
    st, vq = pipe.bundle.stats, pipe.bundle.vq
    x = torch.from_numpy(((keyframes - st.pose_mean) / st.pose_std).astype(np.float32)).to(pipe.device)
    return vq.encode(x.to(next(vq.parameters()).dtype))


def reconstructed(pipe: Pipeline, keyframes: np.ndarray) -> np.ndarray:
    """Raw keyframes (N, K, D) encoded to the bundle's tokens and decoded back."""
    st = pipe.bundle.stats
    with torch.no_grad():
        decoded = pipe.bundle.vq.decode(encoded(pipe, keyframes)).float().cpu().numpy()
    return decoded * st.pose_std + st.pose_mean


def one_token_ahead(guide: GuideTransformer, truth: torch.Tensor):
    """A stand-in for guide.sample that draws every token given the true tokens (K, Q) before it (one pass)."""
    @torch.no_grad()
    def sample(audio, num_keyframes, *, num_frames=None, top_p=0.94, temperature=1.0, generator=None,
               guidance_scale=1.0, person=None, **_):
        b, q = audio.shape[0], guide.config.num_quantizers
        flat = rearrange(truth[:num_keyframes], "k q -> (k q)").expand(b, -1)
        logits = guide(flat[:, :-1], audio, num_frames, person=person)
        if guidance_scale != 1.0:
            dropped = torch.ones(b, dtype=torch.bool, device=audio.device)
            logits = combine(logits, guide(flat[:, :-1], audio, num_frames, cond_drop=dropped, person=person),
                             guidance_scale)
        drawn = nucleus_sample(logits.reshape(-1, logits.shape[-1]), top_p, temperature, generator)
        return rearrange(drawn, "(b k q) -> b k q", b=b, q=q)
    return sample


def sampled_guides(pipe: Pipeline, chunks, audio, samples: int, sampling: dict,
                   truth: torch.Tensor | None = None) -> np.ndarray:
    """(S, N, K, D) guide poses the guide transformer samples for each chunk, the body diffusion skipped; with
    `truth` (N, K, Q), every token one ahead of those tokens."""
    body, guide = pipe.bundle.body, pipe.bundle.guide
    real_body, real_guide = body.sample, guide.sample
    dim = pipe.bundle.stats.pose_mean.shape[-1]
    body.sample = lambda inputs, frames, guide, **_: torch.zeros(guide.shape[0], frames, dim)  # guide stage only
    try:
        out = []
        for i, (c, a) in enumerate(zip(chunks, audio, strict=True)):
            if truth is not None:
                guide.sample = one_token_ahead(guide, truth[i])
            out.append(pipe(a, parts=("body",), samples=samples, seed=i, person=c.person, **sampling).guide_poses)
        return np.stack(out, 1)
    finally:
        body.sample, guide.sample = real_body, real_guide


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bundle", type=Path)
    parser.add_argument("people", type=Path)
    parser.add_argument("--chunks-per-person", type=int, default=9)
    parser.add_argument("--samples", type=int, default=4)
    parser.add_argument("--sampling", type=json.loads, nargs="*", default=[{}],
                        help="JSON objects of SamplingSettings fields, one sampled row each")
    parser.add_argument("--body", action="store_true", help="also the body diffusion on exact / VQ keyframes")
    args = parser.parse_args()

    pipe = Pipeline.from_pretrained(args.bundle)
    chunks = validation_chunks(args.people, args.chunks_per_person)
    gt = np.stack([c.takes()[0][0] for c in chunks])
    audio = [c.audio() for c in chunks]
    keys = gt[:, :: pipe.stride]
    print(f"{len(chunks)} validation chunks of {CHUNK // 30} s")
    banks = {person: SegmentBank(corpus, CHUNK) for person, corpus in open_people(args.people).items()}
    rng = np.random.default_rng(0)
    real = {"GT": keys,
            "Random": np.stack([banks[c.person].random(1, rng)[0][0] for c in chunks])[:, :: pipe.stride],
            "KNN": np.stack([banks[c.person].nearest(a, 1)[0][0] for c, a in zip(chunks, audio, strict=True)])
            [:, :: pipe.stride]}
    through_vq = {name: reconstructed(pipe, k) for name, k in real.items()}
    for name in real:
        for label, given in ((f"{name} keyframes", real[name]), (f"VQ({name} keyframes)", through_vq[name])):
            print(row(f"{label}, upsampled", gt, upsample_guide_poses(given, CHUNK, pipe.stride)[None]), flush=True)
    truth = encoded(pipe, keys)
    ways = [("sampled", None)] + ([] if pipe.bundle.guide.masked else [("one token ahead", truth)])
    for sampling in args.sampling:
        for label, given in ways:
            start = time.perf_counter()
            guides = sampled_guides(pipe, chunks, audio, args.samples, sampling, given)
            up = np.stack([upsample_guide_poses(g, CHUNK, pipe.stride) for g in guides])
            print(row(f"{label} {json.dumps(sampling)}", gt, up) + f"  ({time.perf_counter() - start:.0f} s)",
                  flush=True)
    if args.body:
        for name, given in (("body | GT keyframes", keys), ("body | VQ(GT keyframes)", through_vq["GT"])):
            body = np.stack([pipe(a, parts=("body",), samples=1, seed=i, person=c.person, guide_poses=g).body
                             for i, (c, a, g) in enumerate(zip(chunks, audio, given, strict=True))], 1)
            print(row(name, gt, body), flush=True)


if __name__ == "__main__":
    main()
