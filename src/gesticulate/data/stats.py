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
from gesticulate.io import atomic_write, read_npz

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

    def __post_init__(self) -> None:
        # float32 as the file holds them: stats just computed normalise exactly as the same stats read back
        for name in self.__dataclass_fields__:
            setattr(self, name, np.asarray(getattr(self, name), dtype=np.float32).reshape(-1))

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
        return cls(**{k: raw[k] for k in cls.__dataclass_fields__})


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


class _Moments:
    """Per-dim mean and (population) std of rows added a block at a time, shifted by the first block's mean so
    that float64 sums of squares lose nothing to cancellation."""

    def __init__(self) -> None:
        self.n, self.shift, self.total, self.squares = 0, None, 0.0, 0.0

    def add(self, x: np.ndarray) -> None:
        x = np.asarray(x, np.float64)
        if not len(x):
            return
        if self.shift is None:
            self.shift = x.mean(0)
        d = x - self.shift
        self.n, self.total, self.squares = self.n + len(x), self.total + d.sum(0), self.squares + (d**2).sum(0)

    def mean_std(self) -> tuple[np.ndarray, np.ndarray]:
        if not self.n:
            raise CorpusError("no frames to compute normalisation statistics on")
        offset = self.total / self.n
        return self.shift + offset, np.sqrt(np.maximum(self.squares / self.n - offset**2, 0.0))


def pooled_stats(scenes: Iterable[tuple[np.ndarray, np.ndarray, np.ndarray | None, np.ndarray]]) -> Stats:
    """compute_stats over (body, face, face_valid, audio) scenes of several corpora, reduced scene by scene: the
    one normalisation of a model trained on all of them (a people directory), never all in memory at once."""
    body, face, n, total, squares = _Moments(), _Moments(), 0, np.zeros(2), np.zeros(2)
    for b, f, valid, a in scenes:
        body.add(b)
        face.add(f if valid is None else np.asarray(f)[valid])
        a = a.astype(np.float64)
        n, total, squares = n + len(a), total + a.sum(0), squares + (a**2).sum(0)
    (pose_mean, pose_std), (code_mean, code_std) = body.mean_std(), face.mean_std()
    audio_mean = total / n
    audio_var = (squares.sum() - n * (audio_mean**2).sum()) / (2 * n)
    return Stats(
        pose_mean=pose_mean, pose_std=np.maximum(pose_std, MIN_STD),
        code_mean=code_mean, code_std=np.maximum(code_std, MIN_STD),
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
            return Stats.from_dict(read_npz(ours), ours)
        except ValueError as err:
            raise CorpusError(f"{ours}: not readable stats ({err})") from None
    if official.is_file():
        return Stats.from_dict(_load_official(official), official)
    return None
