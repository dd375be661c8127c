"""Generation time per 20 s of audio with a bundle, stage by stage; optionally, how far few-step
solvers land from a many-step solve of the same sampling ODE (what the default of 20 steps rests on).

    python benchmarks/generate_speed.py BUNDLE [--seconds 20] [--samples 1] [--steps 20] [--sampler dpmsolver++]
                                               [--repeats 3] [--audio FILE] [--device cpu] [--solvers]

Without --audio the clip is espeak-ng speech repeated to length (noise where espeak-ng is absent).
BUNDLE "random" writes a tiny random bundle to a temporary directory (the machinery's speed only);
"random:small" / "random:paper" one with a preset's full sizes (the speed of a trained bundle of
that preset: the cost depends on the sizes, not on the weights).
--solvers: for the same initial noise, DDIM and DPM-Solver++ at 5-100 steps against a
--reference-steps solve of the same probability-flow ODE (both samplers are deterministic solvers
of it), RMS error in units of the data's spread. Twice: on a Gaussian-mixture "motion" whose exact
x0 denoiser is known in closed form (the solvers' own accuracy, independent of any training), and
on the bundle's body and face models (meaningful for a trained bundle only: a random network's ODE
is not smooth).
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from gesticulate.audio.load import SAMPLE_RATE
from gesticulate.generation.features import WindowInputs
from gesticulate.generation.random_bundle import write_random_bundle
from gesticulate.models.config import DiffusionConfig
from gesticulate.models.diffusion import NoiseSchedule, sample
from gesticulate.generation.defaults import SAMPLER, STEPS
from gesticulate.pipeline import Pipeline

STAGES = ("features", "guide", "body", "face")


def speech_clip(seconds: float, workdir: Path) -> np.ndarray:
    """(N,) mono 48 kHz speech of `seconds`: espeak-ng repeated, or noise bursts without it."""
    n = int(seconds * SAMPLE_RATE)
    if shutil.which("espeak-ng"):
        from gesticulate.generation import conversation

        wav = workdir / "speech.wav"
        text = ("So I was telling her about the trip, and honestly, it was the best week we have had in years. "
                "We walked everywhere, ate far too much, and nobody checked their phone once.")
        subprocess.run(["espeak-ng", "-w", str(wav), text], check=True, capture_output=True)
        mono = conversation(wav, min_seconds=0.0)[:, 0]
        return np.tile(mono, -(-n // len(mono)))[:n]
    rng = np.random.default_rng(0)
    return (0.1 * rng.standard_normal(n) * (np.sin(np.arange(n) / SAMPLE_RATE * 2.0) > 0)).astype(np.float32)


def time_generation(pipe: Pipeline, audio: np.ndarray, args: argparse.Namespace) -> None:
    pipe(audio[:SAMPLE_RATE], samples=args.samples, steps=args.steps, sampler=args.sampler)  # warm-up
    runs = [pipe(audio, samples=args.samples, steps=args.steps, sampler=args.sampler, seed=i).timings
            for i in range(args.repeats)]
    seconds = len(audio) / SAMPLE_RATE
    per20 = 20.0 / seconds
    print(f"{seconds:.0f} s clip, {args.samples} sample(s), {args.sampler} x {args.steps} steps, "
          f"{args.repeats} run(s), device {pipe.device}, {torch.get_num_threads()} thread(s)")
    print(f"{'stage':<10} {'best s':>8} {'median s':>9} {'best s per 20 s':>16}")  # best: least disturbed by other load
    for stage in (*STAGES, "total"):
        times = [r.get(stage, 0.0) for r in runs]
        print(f"{stage:<10} {min(times):8.3f} {statistics.median(times):9.3f} {min(times) * per20:16.3f}")
    total = min(r["total"] for r in runs)
    print(f"real-time factor {total / seconds:.3f} (best generation seconds per audio second)")


SOLVER_STEPS = (5, 10, 20, 50, 100)


def mixture_denoiser(modes: torch.Tensor, spread: float, config: DiffusionConfig = DiffusionConfig()):
    """Exact E[x0 | x_t] for x0 ~ an equal-weight mixture of N(mode_k, spread^2 I) per frame."""
    abar = NoiseSchedule(config).alphas_cumprod

    def denoise(x: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        a = abar[t].reshape(-1, 1, 1, 1)
        var = a * spread**2 + 1 - a  # of x_t given the mode
        d = x[:, :, None, :] - a.sqrt() * modes  # (B, T, K, C)
        w = (-(d**2).sum(-1, keepdim=True) / (2 * var)).softmax(2)
        return (w * (modes + a.sqrt() * spread**2 / var * d)).sum(2)

    return denoise


@torch.inference_mode()
def analytic_solver_errors(reference_steps: int) -> None:
    gen = torch.Generator().manual_seed(0)
    modes = torch.randn(16, 8, generator=gen)  # 16 poses in 8 dims; the data's spread is ~1
    denoise, shape = mixture_denoiser(modes, 0.15), (4, 600, 8)
    run = lambda sampler, steps: sample(denoise, shape, sampler=sampler, steps=steps,  # noqa: E731
                                        generator=torch.Generator().manual_seed(1))
    ref = run("dpmsolver++", reference_steps)
    print(f"\nsolver error on a Gaussian mixture (exact denoiser) vs DPM-Solver++ x {reference_steps}, RMS")
    print(f"{'steps':>5} {'ddim':>8} {'dpm++':>8}")
    for steps in SOLVER_STEPS:
        errs = [float((run(s, steps) - ref).pow(2).mean().sqrt()) for s in ("ddim", "dpmsolver++")]
        print(f"{steps:5d} {errs[0]:8.4f} {errs[1]:8.4f}")


@torch.inference_mode()
def solver_errors(pipe: Pipeline, audio: np.ndarray, args: argparse.Namespace) -> None:
    b = pipe.bundle
    wave = pipe.load_audio(audio)
    frames = min(len(wave) // 1600, pipe.window)
    inputs = WindowInputs(wave, 0, frames, 1, pipe.device)
    guide = None
    if b.guide is not None:
        tokens = b.guide.sample(inputs(pipe.specs["guide"]), -(-frames // pipe.stride), num_frames=frames,
                                generator=torch.Generator().manual_seed(0))
        guide = b.vq.decode(tokens)

    def run(model: str, sampler: str, steps: int) -> torch.Tensor:
        gen = torch.Generator(device=pipe.device).manual_seed(123)  # same x_T for every solver
        if model == "body":
            return b.body.sample(inputs(pipe.specs["body"]) if pipe.specs["body"] else None, frames, guide, batch_size=1,
                                 guidance_scale=args.guidance_body, sampler=sampler, steps=steps, generator=gen)
        return b.face.sample(inputs(pipe.specs["face"]) if pipe.specs["face"] else None, frames, batch_size=1,
                             guidance_scale=args.guidance_face, sampler=sampler, steps=steps, generator=gen)

    print(f"\nsolver error of the bundle's models vs DPM-Solver++ x {args.reference_steps} (RMS, normalised units), "
          f"{frames} frames")
    print(f"{'sampler':<12} {'steps':>5} {'body':>8} {'face':>8} {'s / 20 s':>9}")
    refs = {m: run(m, "dpmsolver++", args.reference_steps) for m in ("body", "face")}
    for sampler in ("ddim", "dpmsolver++"):
        for steps in SOLVER_STEPS:
            t0 = time.perf_counter()
            errs = [float((run(m, sampler, steps) - refs[m]).pow(2).mean().sqrt()) for m in ("body", "face")]
            took = (time.perf_counter() - t0) * 600 / frames
            print(f"{sampler:<12} {steps:5d} {errs[0]:8.4f} {errs[1]:8.4f} {took:9.3f}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bundle", help="bundle directory, or random[:small|:paper] for a random bundle")
    parser.add_argument("--seconds", type=float, default=20.0)
    parser.add_argument("--samples", type=int, default=1)
    parser.add_argument("--steps", type=int, default=STEPS)
    parser.add_argument("--sampler", default=SAMPLER)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--audio", type=Path, help="audio file to time on (cut or repeated to --seconds)")
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--threads", type=int, help="torch CPU threads")
    parser.add_argument("--solvers", action="store_true", help="also measure few-step solver error")
    parser.add_argument("--reference-steps", type=int, default=1000)
    parser.add_argument("--guidance-face", type=float, default=10.0)
    parser.add_argument("--guidance-body", type=float, default=2.0)
    args = parser.parse_args()
    if args.threads:
        torch.set_num_threads(args.threads)
    with tempfile.TemporaryDirectory() as tmp:
        if args.bundle.startswith("random"):
            size = args.bundle.partition(":")[2] or "tiny"
            bundle = write_random_bundle(Path(tmp) / "bundle", size=size)
        else:
            bundle = Path(args.bundle)
        pipe = Pipeline.from_pretrained(bundle, device=args.device)
        if args.audio is not None:
            wave = pipe.load_audio(args.audio)
            n = int(args.seconds * SAMPLE_RATE)
            audio = np.tile(wave, (-(-n // len(wave)), 1))[:n]
        else:
            audio = speech_clip(args.seconds, Path(tmp))
        print(f"bundle {args.bundle}")
        time_generation(pipe, audio, args)
        if args.solvers:
            analytic_solver_errors(args.reference_steps)
            solver_errors(pipe, audio, args)


if __name__ == "__main__":
    main()
