"""A bundle of tiny, randomly initialised models: exercises the pipeline without trained weights.

For tests, benchmarks of the machinery (windowing, memory) and smoke runs: its motion is noise.
The zero-initialised output layers and FiLM gates of our networks are filled with random values,
otherwise every sample would be the mean pose and samples could not differ.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import torch

from gesticulate.bundle.layout import STATS_FILE, distilled_dir, model_dir
from gesticulate.bundle.write import write_people
from gesticulate.data.stats import Stats
from gesticulate.models import KINDS, PAPER_ABLATIONS, ModelPreset, preset, save_model
from gesticulate.generation.settings import default_few_step
from gesticulate.models.config import with_people
from gesticulate.rig.metadata import MANNEQUIN, RigMetadata


def tiny_configs(body_dim: int, face_dim: int, num_lip_keypoints: int = 24, dim: int = 32, depth: int = 1) -> ModelPreset:
    """The `small` preset shrunk to width `dim` and `depth` layers."""
    p = preset("small", body_dim=body_dim, face_dim=face_dim, num_lip_keypoints=num_lip_keypoints)
    r = dataclasses.replace
    small = dict(dim=dim, depth=depth, heads=2, ff_dim=2 * dim, dropout=0.0)
    audio = r(p.face.audio, conv_blocks=1, **small)
    lip = r(p.lip, audio=audio, **small)
    return ModelPreset(
        lip=lip,
        face=r(p.face, audio=audio, lip=lip, denoiser=r(p.face.denoiser, cond_encoder_depth=0, **small)),
        rvq=r(p.rvq, hidden_dim=dim, latent_dim=16, codebook_size=64, kmeans_init=False),
        guide=r(p.guide, audio=audio, codebook_size=64, **small),
        body=r(p.body, audio=audio, denoiser=r(p.body.denoiser, **small)),
    )


def preset_configs(name: str, body_dim: int, face_dim: int, num_lip_keypoints: int = 24) -> ModelPreset:
    """A preset's configs as they are ("small", "paper"): a random bundle with the real sizes times the real cost."""
    p = preset(name, body_dim=body_dim, face_dim=face_dim, num_lip_keypoints=num_lip_keypoints)
    return dataclasses.replace(p, rvq=dataclasses.replace(p.rvq, kmeans_init=False))


def write_random_bundle(directory: str | Path, *, body_dim: int = MANNEQUIN.body_dim, face_dim: int = MANNEQUIN.face_dim,
                        rig: RigMetadata | None = MANNEQUIN, seed: int = 0, size: str = "tiny", dim: int = 32,
                        depth: int = 1, ablations: bool = False, people: tuple[str, ...] = (),
                        distilled: bool = False) -> Path:
    """Write DIR/{lip,face,body,vq,guide}/, data_stats.npz and (unless rig is None) rig.json.

    size "tiny": tiny_configs(dim, depth); or a preset name ("small", "paper") at its full size;
    ablations: also the paper's ablation models (DIR/face-wo-L, body-uncond, body-wo-P, body-wo-A);
    distilled: also DIR/face-distilled and body-distilled, the face's and body's weights sampled as distilled ones are
    (their cost);
    people: names of the people of a person-conditioned bundle (its people.json), e.g. ("ada", "bram").
    """
    directory = Path(directory)
    torch.manual_seed(seed)
    if size == "tiny":
        cfg = tiny_configs(body_dim, face_dim, dim=dim, depth=depth)
    else:
        cfg = preset_configs(size, body_dim, face_dim)
    models = {}
    for kind, ablation in [(k, "full") for k in KINDS] + (list(PAPER_ABLATIONS) if ablations else []):
        what = KINDS[kind]
        config = what.preset_config(cfg, ablation)
        config = with_people(config, len(people)) if people else config
        models[model_dir("", kind, ablation).name] = what.make(config, {dep: models[dep] for dep in what.needs(config)})
    with torch.no_grad():
        for model in models.values():
            for p in model.parameters():
                if p.dim() > 0 and not p.any():
                    p.normal_(0.0, 0.2)
            for name, buf in model.named_buffers():  # codebooks without k-means init start at zero
                if name.endswith("_codebook.embed") and not buf.any():
                    buf.normal_()
        if people:  # people as far apart as the rest of the random weights, so that each moves their own way
            for model in models.values():
                for name, p in model.named_parameters():
                    if name.endswith("person_embedding.weight"):
                        p.normal_(0.0, 1.0)
    for name, model in models.items():
        save_model(directory / name, model)
    if distilled:
        for part in ("face", "body"):
            save_model(distilled_dir(directory / part), models[part],
                       dataclasses.replace(models[part].config, few_step=default_few_step(part)))
    rng = np.random.default_rng(seed)
    Stats(pose_mean=rng.standard_normal(body_dim).astype(np.float32),
          pose_std=(0.5 + rng.random(body_dim)).astype(np.float32),
          code_mean=rng.random(face_dim).astype(np.float32), code_std=(0.1 + 0.1 * rng.random(face_dim)).astype(np.float32),
          audio_mean=np.zeros(2, np.float32), audio_std_flat=np.full(1, 0.05, np.float32)).save(directory / STATS_FILE)
    if rig is not None:
        rig.save(directory)
    if people:
        write_people(directory, people)
    return directory
