"""Normalisation statistics (z-scoring), in the official key names.

Ours are written as `data_stats.npz`. The official `data_stats.pth` (a pickled dict of numpy
arrays) is read with torch's weights-only unpickler, never a full unpickle.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gesticulate.data.layout import CorpusError
from gesticulate.io import atomic_write

STATS_FILE = "data_stats.npz"
OFFICIAL_STATS_FILE = "data_stats.pth"
MIN_STD = 1e-4  # dims that never move (e.g. legs of a seated avatar) must not blow up when z-scored


@dataclass
class Stats:
    pose_mean: np.ndarray
    pose_std: np.ndarray
    code_mean: np.ndarray
    code_std: np.ndarray
    audio_mean: np.ndarray  # (2,) per channel
    audio_std_flat: np.ndarray  # (1,) one scale for both channels, as in the official code

    def normalise_body(self, x: np.ndarray) -> np.ndarray:
        return ((x - self.pose_mean) / self.pose_std).astype(np.float32)

    def denormalise_body(self, x: np.ndarray) -> np.ndarray:
        return (x * self.pose_std + self.pose_mean).astype(np.float32)

    def normalise_face(self, x: np.ndarray) -> np.ndarray:
        return ((x - self.code_mean) / self.code_std).astype(np.float32)

    def denormalise_face(self, x: np.ndarray) -> np.ndarray:
        return (x * self.code_std + self.code_mean).astype(np.float32)

    def as_dict(self) -> dict[str, np.ndarray]:
        return {k: np.asarray(v) for k, v in vars(self).items()}

    def save(self, path: str | Path) -> Path:
        return atomic_write(Path(path), lambda p: np.savez(open(p, "wb"), **self.as_dict()))

    @classmethod
    def from_dict(cls, raw: dict, source: Path) -> "Stats":
        missing = [k for k in cls.__dataclass_fields__ if k not in raw]
        if missing:
            raise CorpusError(f"{source}: normalisation stats lack {', '.join(missing)}")
        return cls(**{k: np.asarray(raw[k], dtype=np.float32).reshape(-1) for k in cls.__dataclass_fields__})


def compute_stats(bodies: list[np.ndarray], faces: list[np.ndarray], audios: Iterable[np.ndarray],
                  face_valid: list[np.ndarray] | None = None) -> Stats:
    """Per-dim mean/std of motion (face over non-missing frames only) and the audio scale.

    `audios` may be a generator: audio is reduced scene by scene, never held all at once.
    """
    body = np.concatenate(bodies, 0).astype(np.float64)
    face = np.concatenate(faces if face_valid is None else [f[v] for f, v in zip(faces, face_valid)], 0).astype(np.float64)
    n, total, squares = 0, np.zeros(2), np.zeros(2)
    for a in audios:
        a = a.astype(np.float64)
        n, total, squares = n + len(a), total + a.sum(0), squares + (a**2).sum(0)
    audio_mean = total / n
    audio_var = (squares.sum() - n * (audio_mean**2).sum()) / (2 * n)
    return Stats(
        pose_mean=body.mean(0), pose_std=np.maximum(body.std(0), MIN_STD),
        code_mean=face.mean(0), code_std=np.maximum(face.std(0), MIN_STD),
        audio_mean=audio_mean, audio_std_flat=np.asarray([max(np.sqrt(max(audio_var, 0.0)), 1e-8)]),
    )


def _load_official(path: Path) -> dict:
    import torch

    core = getattr(np, "_core", None) or np.core  # numpy 2 renamed numpy.core
    allowed = [np.ndarray, np.dtype, core.multiarray._reconstruct] + [
        type(np.dtype(t)) for t in ("float16", "float32", "float64", "int32", "int64", "bool")
    ]
    try:
        with torch.serialization.safe_globals(allowed):
            return torch.load(path, weights_only=True)
    except Exception as err:  # noqa: BLE001 - any unpickling failure is the same user error
        raise CorpusError(f"{path}: not a readable stats file of plain arrays ({err})") from None


def load_stats(directory: str | Path) -> Stats | None:
    """The corpus' stats (ours, else the official file), or None when it has none."""
    directory = Path(directory)
    ours, official = directory / STATS_FILE, directory / OFFICIAL_STATS_FILE
    if ours.is_file():
        try:
            with np.load(ours, allow_pickle=False) as raw:
                return Stats.from_dict(dict(raw), ours)
        except (OSError, ValueError) as err:
            raise CorpusError(f"{ours}: not a readable .npz of stats ({err})") from None
    if official.is_file():
        return Stats.from_dict(_load_official(official), official)
    return None
