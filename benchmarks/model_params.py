"""Parameter counts of the `small` and `paper` presets next to the official release's, plus one
forward pass of every paper-preset model on a short clip (CPU timings).

    python benchmarks/model_params.py [--seconds 4] [--body-dim 104 --face-dim 256 --lip-keypoints 338]

The default dimensions are the official data's (104-d body, 256-d face codes, 338 lip vertices),
so the paper preset is compared like for like; pass our rig's (315 / 52 / ~24) to see ours.
"""

from __future__ import annotations

import argparse
import copy
import time

import torch

from gesticulate.audio.features import LogMelConfig, log_mel
from gesticulate.models import (
    BodyDiffusion,
    FaceDiffusion,
    GuidePoseVQ,
    GuideTransformer,
    LipRegressor,
    count_parameters,
    extract_guide_poses,
    preset,
)

# trainable parameters of the official models (notes §12: instantiated at the released configs)
OFFICIAL = {
    "lip regressor": (17_340_000, "transformer 16.82 M + head 0.52 M; + wav2vec_large 32.54 M frozen"),
    "face diffusion": (49_104_128, "+ vq-wav2vec 34.06 M and lip regressor 49.88 M frozen"),
    "RVQ-VAE": (86_248, "+ 4 x 1024 x 64 EMA codebooks (buffers)"),
    "guide transformer": (40_289_600, "38.81 M of it is the audio TCN; + vq-wav2vec 34.06 M frozen"),
    "body diffusion": (13_405_208, "+ vq-wav2vec 34.06 M frozen"),
}


def build(name: str, body_dim: int, face_dim: int, keypoints: int) -> dict[str, torch.nn.Module]:
    p = preset(name, body_dim=body_dim, face_dim=face_dim, num_lip_keypoints=keypoints)
    lip = LipRegressor(p.lip)
    return {
        "lip regressor": lip,
        "face diffusion": FaceDiffusion(p.face, lip_regressor=copy.deepcopy(lip)),  # freezes its copy
        "RVQ-VAE": GuidePoseVQ(p.rvq),
        "guide transformer": GuideTransformer(p.guide),
        "body diffusion": BodyDiffusion(p.body),
    }


def frozen(model: torch.nn.Module) -> int:
    """Frozen sub-model parameters (the rotary frequency tables, also non-trainable, left out)."""
    return sum(p.numel() for n, p in model.named_parameters() if not p.requires_grad and not n.endswith("rotary.freqs"))


def audio_encoder_share(model: torch.nn.Module) -> int:
    enc = getattr(model, "audio_encoder", None)
    return 0 if enc is None else count_parameters(enc)


@torch.no_grad()
def forward_all(models: dict[str, torch.nn.Module], frames: int, body_dim: int, face_dim: int) -> dict[str, tuple[str, float]]:
    audio = torch.randn(1, frames * LogMelConfig().samples_per_frame, 2) * 0.05
    start = time.perf_counter()
    feats = log_mel(audio)
    out = {"log-mel features": (str(tuple(feats.shape)), time.perf_counter() - start)}
    t = torch.tensor([500])
    body = torch.randn(1, frames, body_dim)
    guide_poses, _ = extract_guide_poses(body)
    vq = models["RVQ-VAE"]
    vq.training_loss(torch.randn(4, 20, body_dim))  # k-means initialise the codebooks once
    calls = {
        "lip regressor": lambda m: m(feats).keypoints,
        "face diffusion": lambda m: m(torch.randn(1, frames, face_dim), t, feats),
        "RVQ-VAE": lambda m: m.decode(m.encode(guide_poses)),
        "guide transformer": lambda m: m(torch.randint(0, 1024, (1, guide_poses.shape[1] * 4 - 1)), feats),
        "body diffusion": lambda m: m(body, t, feats, guide_poses),
    }
    for name, call in calls.items():
        model = models[name].eval()
        call(model)  # warm-up
        start = time.perf_counter()
        y = call(model)
        out[name] = (str(tuple(y.shape)), time.perf_counter() - start)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=4.0)
    ap.add_argument("--body-dim", type=int, default=104)
    ap.add_argument("--face-dim", type=int, default=256)
    ap.add_argument("--lip-keypoints", type=int, default=338)
    args = ap.parse_args()
    torch.manual_seed(0)
    dims = (args.body_dim, args.face_dim, args.lip_keypoints)
    small, paper = build("small", *dims), build("paper", *dims)
    print(f"dimensions: body {args.body_dim}, face {args.face_dim}, lip keypoints {args.lip_keypoints}")
    print(f"{'model':<18} {'small':>12} {'paper':>12} {'official':>12}   notes (trainable parameters; frozen parts apart)")
    for name in OFFICIAL:
        official, note = OFFICIAL[name]
        extra = f"; ours: audio encoder {audio_encoder_share(paper[name]) / 1e6:.2f} M" if audio_encoder_share(paper[name]) else ""
        if frozen(paper[name]):
            extra += f", frozen lip regressor {frozen(paper[name]) / 1e6:.2f} M"
        print(f"{name:<18} {count_parameters(small[name]):>12,} {count_parameters(paper[name]):>12,} {official:>12,}   {note}{extra}")
    frames = round(args.seconds * 30)
    print(f"\npaper preset, one forward pass on a {args.seconds:g} s clip ({frames} frames), CPU, {torch.get_num_threads()} threads:")
    for name, (shape, seconds) in forward_all(paper, frames, args.body_dim, args.face_dim).items():
        print(f"  {name:<18} -> {shape:<22} {seconds * 1000:8.1f} ms")


if __name__ == "__main__":
    main()
