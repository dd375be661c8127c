"""A pipeline bundle directory: the trained models, the motion statistics and the rig, checked together.

    DIR/rig.json          what the motion vectors mean (optional: without it, dims come from the models)
    DIR/data_stats.npz    motion normalisation statistics of the training corpus
    DIR/face/  DIR/vq/  DIR/guide/  DIR/body/   config.json + model.safetensors each
    DIR/lip/              the lip regressor; not read here: the face checkpoint embeds its frozen copy

Everything that can be wrong with a bundle is reported as one BundleError naming the file and,
for a missing model, the command that trains it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import torch

from gesticulate.data.stats import STATS_FILE, Stats, load_stats
from gesticulate.models import BodyDiffusion, FaceDiffusion, GuidePoseVQ, GuideTransformer, load_model
from gesticulate.models.checkpoint import CONFIG_FILE, WEIGHTS_FILE
from gesticulate.rig.metadata import FPS, RIG_FILE, RigMetadata

# sub-directory -> (model class name, how to make it)
PARTS = {
    "face": ("FaceDiffusion", "gesticulate train face --corpus CORPUS --out {dir}"),
    "vq": ("GuidePoseVQ", "gesticulate train vq --corpus CORPUS --out {dir}"),
    "guide": ("GuideTransformer", "gesticulate train guide --corpus CORPUS --out {dir}"),
    "body": ("BodyDiffusion", "gesticulate train body --corpus CORPUS --out {dir}"),
}
STATS_HINT = "copy the training corpus' data_stats.npz into the bundle (the training commands write it there)"


class BundleError(ValueError):
    """The bundle directory cannot be used; the message names the file and what makes it."""


@dataclass
class Bundle:
    directory: Path
    face: FaceDiffusion
    body: BodyDiffusion
    vq: GuidePoseVQ | None  # None when the body model takes no guide poses ("w/o P")
    guide: GuideTransformer | None
    stats: Stats
    rig: RigMetadata

    @property
    def body_dim(self) -> int:
        return self.body.config.body_dim

    @property
    def face_dim(self) -> int:
        return self.face.config.face_dim


def _model(directory: Path, part: str, device: torch.device | str) -> torch.nn.Module:
    name, hint = PARTS[part]
    sub = directory / part
    for file in (CONFIG_FILE, WEIGHTS_FILE):
        if not (sub / file).is_file():
            raise BundleError(f"{sub / file} is missing: the bundle has no {part} model; "
                              f"make it with `{hint.format(dir=directory)}`")
    try:
        model = load_model(sub, device)
    except Exception as err:  # noqa: BLE001 - a broken config or weights file is one user error
        raise BundleError(f"{sub}: not a loadable {part} model ({err})") from None
    if type(model).__name__ != name:
        raise BundleError(f"{sub} holds a {type(model).__name__}, but the {part} model must be a {name}")
    return model


def _check(ok: bool, message: str) -> None:
    if not ok:
        raise BundleError(message)


def load_bundle(directory: str | Path, device: torch.device | str = "cpu") -> Bundle:
    """Load and cross-check every part of a bundle (models in eval mode on `device`)."""
    directory = Path(directory)
    if not directory.is_dir():
        raise BundleError(f"{directory}: no such bundle directory")
    face: FaceDiffusion = _model(directory, "face", device)
    body: BodyDiffusion = _model(directory, "body", device)
    vq = guide = None
    if body.config.use_guide_poses:
        vq, guide = _model(directory, "vq", device), _model(directory, "guide", device)
        _check(vq.config.pose_dim == body.config.body_dim,
               f"{directory}: the vq model decodes {vq.config.pose_dim}-d poses but the body model makes {body.config.body_dim}-d ones")
        _check((guide.config.codebook_size, guide.config.num_quantizers) == (vq.config.codebook_size, vq.config.num_quantizers),
               f"{directory}: the guide transformer's tokens ({guide.config.num_quantizers} x {guide.config.codebook_size}) "
               f"are not the vq model's ({vq.config.num_quantizers} x {vq.config.codebook_size})")
        _check(guide.config.guide_stride == body.config.guide_stride,
               f"{directory}: guide stride {guide.config.guide_stride} (guide) != {body.config.guide_stride} (body)")
    try:
        stats = load_stats(directory)
    except ValueError as err:
        raise BundleError(str(err)) from None
    if stats is None:
        raise BundleError(f"{directory / STATS_FILE} is missing: {STATS_HINT}")
    body_dim, face_dim = body.config.body_dim, face.config.face_dim
    _check(stats.pose_mean.size == body_dim and stats.pose_std.size == body_dim,
           f"{directory / STATS_FILE}: body stats are {stats.pose_mean.size}-d but the body model makes {body_dim}-d poses")
    _check(stats.code_mean.size == face_dim and stats.code_std.size == face_dim,
           f"{directory / STATS_FILE}: face stats are {stats.code_mean.size}-d but the face model makes {face_dim}-d faces")
    if (directory / RIG_FILE).is_file():
        try:
            rig = RigMetadata.load(directory)
        except ValueError as err:
            raise BundleError(str(err)) from None
        _check((rig.body_dim, rig.face_dim) == (body_dim, face_dim),
               f"{directory / RIG_FILE}: rig dims {rig.body_dim}/{rig.face_dim} do not match the models' {body_dim}/{face_dim}")
    else:  # a bundle for some other rig, without metadata: the models say what the vectors are
        rig = RigMetadata(name="unknown", fps=FPS, body_dim=body_dim, face_dim=face_dim)
    fps = {m.config.audio.fps for m in (face, body, guide) if m is not None}
    _check(fps == {rig.fps}, f"{directory}: the models run at {sorted(fps)} fps but the rig at {rig.fps} fps")
    return Bundle(directory, face, body, vq, guide, stats, rig)
