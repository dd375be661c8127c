"""Corpus validation: every problem, each with its file, instead of the first traceback."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import soundfile as sf

from gesticulate.data.layout import (
    CHANNELS,
    SAMPLE_RATE,
    SAMPLES_PER_FRAME,
    CorpusError,
    scene_names,
    scene_paths,
)
from gesticulate.io import NPZ_ERRORS
from gesticulate.rig.metadata import RIG_FILE, RigMetadata


@dataclass(frozen=True)
class Problem:
    path: Path
    message: str

    def __str__(self) -> str:
        return f"{self.path}: {self.message}"


def _load_npy(path: Path, problems: list[Problem]) -> np.ndarray | None:
    if not path.is_file():
        problems.append(Problem(path, "missing file"))
        return None
    try:
        return np.load(path, mmap_mode="r", allow_pickle=False)
    except NPZ_ERRORS as err:
        problems.append(Problem(path, f"not a readable .npy array ({type(err).__name__}: {err})"))
        return None


def _check_motion(path: Path, array: np.ndarray, expected_dim: int | None, what: str, problems: list[Problem]) -> int | None:
    if array.ndim != 2:
        problems.append(Problem(path, f"{what} must be a 2-D array (frames x dims), got shape {array.shape}"))
        return None
    if not np.issubdtype(array.dtype, np.floating):
        problems.append(Problem(path, f"{what} must be floating point, got {array.dtype}"))
    elif not np.isfinite(array).all():
        bad = np.unique(np.nonzero(~np.isfinite(array))[0])
        problems.append(Problem(path, f"{len(bad)} frame(s) hold NaN or inf (first: frame {bad[0]})"))
    if expected_dim is not None and array.shape[1] != expected_dim:
        problems.append(Problem(path, f"{what} has {array.shape[1]} dims per frame, the corpus says {expected_dim}"))
    return array.shape[0]


def check_audio(path: Path, frames: int | None) -> list[Problem]:
    """Problems of one scene's audio: readability, 48 kHz, 2 channels, 1600 samples per frame, NaN."""
    problems: list[Problem] = []
    try:
        info = sf.info(path)
    except (RuntimeError, sf.LibsndfileError) as err:
        return [Problem(path, f"not a readable audio file ({err})")]
    if info.samplerate != SAMPLE_RATE:
        problems.append(Problem(path, f"sample rate is {info.samplerate} Hz; the corpus layout needs {SAMPLE_RATE} Hz"))
    if info.channels != CHANNELS:
        problems.append(Problem(path, f"{info.channels} channel(s); the corpus layout needs 2 (0 = self, 1 = partner)"))
    if frames is not None and info.frames != frames * SAMPLES_PER_FRAME:
        problems.append(Problem(
            path,
            f"{info.frames} samples but the motion has {frames} frames: expected exactly "
            f"{frames * SAMPLES_PER_FRAME} ({SAMPLES_PER_FRAME} per frame at 30 fps)",
        ))
    if info.subtype.startswith("FLOAT") or info.subtype.startswith("DOUBLE"):
        audio, _ = sf.read(path, dtype="float32")
        if not np.isfinite(audio).all():
            problems.append(Problem(path, "audio holds NaN or inf samples"))
    return problems


def corpus_dims(directory: Path, names: list[str]) -> tuple[RigMetadata | None, int | None, int | None]:
    """Dims from rig.json where present, else from the first scene's files (the official release)."""
    if (directory / RIG_FILE).is_file():
        rig = RigMetadata.load(directory)
        return rig, rig.body_dim, rig.face_dim
    for name in names:
        paths = scene_paths(directory, name)
        try:
            body = np.load(paths["body"], mmap_mode="r")
            face = np.load(paths["face"], mmap_mode="r")
            if body.ndim == 2 and face.ndim == 2:
                return None, body.shape[1], face.shape[1]
        except (OSError, ValueError):
            continue
    return None, None, None


def check_scene(directory: Path, name: str, body_dim: int | None, face_dim: int | None) -> list[Problem]:
    problems: list[Problem] = []
    paths = scene_paths(directory, name)
    body = _load_npy(paths["body"], problems)
    face = _load_npy(paths["face"], problems)
    missing = _load_npy(paths["missing"], problems)
    t_body = _check_motion(paths["body"], body, body_dim, "body pose", problems) if body is not None else None
    t_face = _check_motion(paths["face"], face, face_dim, "face expression", problems) if face is not None else None
    if t_body is not None and t_face is not None and t_body != t_face:
        problems.append(Problem(paths["face"], f"{t_face} frames but the body pose has {t_body}"))
    frames = t_body if t_body is not None else t_face
    if missing is not None:
        if missing.ndim != 1 or not np.issubdtype(missing.dtype, np.integer):
            problems.append(Problem(paths["missing"], f"must be a 1-D integer array of frame indices, got {missing.dtype} {missing.shape}"))
        elif frames is not None and len(missing) and (missing.min() < 0 or missing.max() >= frames):
            problems.append(Problem(paths["missing"], f"frame indices must lie in [0, {frames}), got {missing.min()}..{missing.max()}"))
    problems += check_audio(paths["audio"], frames)
    return problems


def check_corpus(directory: str | Path) -> list[Problem]:
    """Every problem of a corpus directory; an empty list means it loads."""
    directory = Path(directory)
    try:
        names = scene_names(directory)
    except CorpusError as err:
        return [Problem(directory, str(err))]
    if not names:
        return [Problem(directory, "no sceneNN_audio.wav files: not a corpus")]
    orphans = sorted({p.name.split("_")[0] for p in directory.glob("scene*_*.npy")} - set(names))
    problems = [Problem(directory / f"{o}_audio.wav", "missing file (motion files exist for this scene)") for o in orphans]
    try:
        _, body_dim, face_dim = corpus_dims(directory, names)
    except ValueError as err:
        return problems + [Problem(directory / RIG_FILE, str(err))]
    for name in names:
        problems += check_scene(directory, name, body_dim, face_dim)
    return problems


def raise_problems(problems: list[Problem], what: str) -> None:
    if problems:
        listing = "\n  ".join(str(p) for p in problems)
        raise CorpusError(f"{what}: {len(problems)} problem(s):\n  {listing}")
