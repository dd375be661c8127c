"""Loading a pipeline bundle (bundle.layout says what is where): the trained models, the motion
statistics and the rig, checked together.

Everything that can be wrong with a bundle is reported as one BundleError naming the file and,
for a missing model, the command that trains it.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import torch

from gesticulate.bundle.layout import (
    CONFIG_FILE,
    PEOPLE_FILE,
    RIG_FILE,
    STATS_FILE,
    WEIGHTS_FILE,
    BundleError,
    distilled_dir,
    model_dir,
    train_command,
)
from gesticulate.bundle.people import person_index, read_people_file
from gesticulate.data.stats import Stats, load_stats
from gesticulate.models import BodyDiffusion, FaceDiffusion, GuidePoseVQ, GuideTransformer, load_model
from gesticulate.models.kinds import KINDS
from gesticulate.rig.metadata import RigMetadata
from gesticulate.timebase import FPS

STATS_HINT = "`gesticulate train ... --out {dir}` writes it; or copy the training corpus' data_stats.npz there"


@dataclass
class Bundle:
    directory: Path
    face: FaceDiffusion
    body: BodyDiffusion
    vq: GuidePoseVQ | None  # None when the body model takes no guide poses ("w/o P")
    guide: GuideTransformer | None
    stats: Stats
    rig: RigMetadata
    people: tuple[str, ...] = ()  # who a person-conditioned bundle can move, in index order; () when it is not
    default_person: str | None = None  # whom it moves when a generation names nobody (None: the first)
    face_distilled: FaceDiffusion | None = None  # the face distilled into a few-step sampler (face-distilled/), if any
    body_distilled: BodyDiffusion | None = None  # the body distilled alike (body-distilled/), if any

    def person_index(self, name: str | None) -> int | None:
        """The index of person `name` (None: the bundle's default person; a bundle without people: None), or a
        BundleError naming the choices."""
        return person_index(self.directory, name)

    @property
    def body_dim(self) -> int:
        return self.body.config.body_dim

    @property
    def face_dim(self) -> int:
        return self.face.config.face_dim


def _model(directory: Path, kind: str, device: torch.device | str, sub_dir: str | None = None,
           shared: torch.nn.Module | None = None) -> torch.nn.Module:
    network = KINDS[kind].network
    sub = directory / sub_dir if sub_dir is not None else model_dir(directory, kind)
    for file in (CONFIG_FILE, WEIGHTS_FILE):
        if not (sub / file).is_file():
            raise BundleError(f"{sub / file} is missing: the bundle has no {kind} model; "
                              f"make it with `{train_command(kind, directory)}`")
    try:
        model = load_model(sub, device, shared=shared)
    except Exception as err:  # noqa: BLE001 - a broken config or weights file is one user error
        raise BundleError(f"{sub}: not a loadable {kind} model ({err})") from None
    if not isinstance(model, network):
        raise BundleError(f"{sub} holds a {type(model).__name__}, but the {kind} model must be a {network.__name__}")
    return model


def _check(ok: bool, message: str) -> None:
    if not ok:
        raise BundleError(message)


def _check_guide(directory: Path, body: BodyDiffusion, vq: GuidePoseVQ, guide: GuideTransformer) -> None:
    b, v, g = body.config, vq.config, guide.config
    _check(v.pose_dim == b.body_dim,
           f"{directory}: the vq model decodes {v.pose_dim}-d poses but the body model makes {b.body_dim}-d ones")
    _check((g.codebook_size, g.num_quantizers) == (v.codebook_size, v.num_quantizers),
           f"{directory}: the guide transformer's tokens ({g.num_quantizers} x {g.codebook_size}) "
           f"are not the vq model's ({v.num_quantizers} x {v.codebook_size})")
    _check(g.guide_stride == b.guide_stride,
           f"{directory}: guide stride {g.guide_stride} (guide) != {b.guide_stride} (body)")


def _stats(directory: Path, body_dim: int, face_dim: int) -> Stats:
    try:
        stats = load_stats(directory)
    except ValueError as err:
        raise BundleError(str(err)) from None
    path = directory / STATS_FILE
    if stats is None:
        raise BundleError(f"{path} is missing: {STATS_HINT.format(dir=directory)}")
    _check(stats.pose_mean.size == body_dim and stats.pose_std.size == body_dim,
           f"{path}: body stats are {stats.pose_mean.size}-d but the body model makes {body_dim}-d poses")
    _check(stats.code_mean.size == face_dim and stats.code_std.size == face_dim,
           f"{path}: face stats are {stats.code_mean.size}-d but the face model makes {face_dim}-d faces")
    return stats


def _rig(directory: Path, body_dim: int, face_dim: int) -> RigMetadata:
    if not (directory / RIG_FILE).is_file():  # a bundle for some other rig: the models say what the vectors are
        return RigMetadata(name="unknown", fps=FPS, body_dim=body_dim, face_dim=face_dim)
    try:
        rig = RigMetadata.load(directory)
    except ValueError as err:
        raise BundleError(str(err)) from None
    _check((rig.body_dim, rig.face_dim) == (body_dim, face_dim),
           f"{directory / RIG_FILE}: rig dims {rig.body_dim}/{rig.face_dim} do not match the models' {body_dim}/{face_dim}")
    return rig


def _check_people(directory: Path, people: tuple[str, ...], models: dict[str, torch.nn.Module]) -> None:
    for kind, model in models.items():
        n = model.config.num_people
        _check(n == len(people), f"{directory}: the {kind} model is conditioned on {n} people, but the bundle's "
                                 f"{PEOPLE_FILE} lists {len(people)}" if people else
                                 f"{directory}: the {kind} model is conditioned on {n} people, but the bundle has no "
                                 f"{PEOPLE_FILE} to say who they are")


def load_bundle(directory: str | Path, device: torch.device | str = "cpu", *, face: str | None = None,
                body: str | None = None) -> Bundle:
    """Load and cross-check every part of a bundle (models in eval mode on `device`).

    face / body: other sub-directories (or model directories) to take those models from than the
    bundle's own, e.g. "body-wo-P" for an ablation. The bundle's own face and body bring their distilled students
    when it has them.
    """
    directory = Path(directory)
    if not directory.is_dir():
        raise BundleError(f"{directory}: no such bundle directory")
    face_model: FaceDiffusion = _model(directory, "face", device, face)
    body_model: BodyDiffusion = _model(directory, "body", device, body)
    vq = guide = None
    if body_model.config.use_guide_poses:
        vq, guide = _model(directory, "vq", device), _model(directory, "guide", device)
        _check_guide(directory, body_model, vq, guide)
    body_dim, face_dim = body_model.config.body_dim, face_model.config.face_dim
    stats, rig = _stats(directory, body_dim, face_dim), _rig(directory, body_dim, face_dim)
    fps = {m.config.audio.fps for m in (face_model, body_model, guide) if m is not None}
    _check(fps == {rig.fps}, f"{directory}: the models run at {sorted(fps)} fps but the rig at {rig.fps} fps")
    distilled = _distilled(directory, "face", face_model, device, face)
    body_distilled = _distilled(directory, "body", body_model, device, body)
    people, default_person = read_people_file(directory)
    _check_people(directory, people, {k: m for k, m in (("face", face_model), ("body", body_model), ("guide", guide),
                                                        ("distilled face", distilled),
                                                        ("distilled body", body_distilled)) if m is not None})
    return Bundle(directory, face_model, body_model, vq, guide, stats, rig, people, default_person, distilled,
                  body_distilled)


def _distilled(directory: Path, kind: str, teacher: FaceDiffusion | BodyDiffusion, device: torch.device | str,
               other: str | None) -> FaceDiffusion | BodyDiffusion | None:
    """The bundle's own face (body) brings its distilled student when there is one; another face (body) none. A
    release keeps the student's tensors that equal the teacher's (the face's frozen lip regressor) in the teacher."""
    student = distilled_dir(model_dir(directory, kind))
    if other is not None or not (student / WEIGHTS_FILE).is_file():
        return None
    model = _model(directory, kind, device, student.name, shared=teacher)
    dim = getattr(teacher.config, f"{kind}_dim")
    _check(model.config.few_step is not None and getattr(model.config, f"{kind}_dim") == dim,
           f"{directory}: its distilled {kind} is not a distilled {dim}-d {kind} model")
    return model
