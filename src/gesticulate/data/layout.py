"""The official corpus layout, read and written.

    DIR/sceneNN_audio.wav                 48 kHz, 2 channels (0 = self, 1 = partner), 1600 samples a frame
    DIR/sceneNN_body_pose.npy             T x D_body
    DIR/sceneNN_face_expression.npy       T x D_face
    DIR/sceneNN_missing_face_frames.npy   1-D int indices of frames whose face is missing
    DIR/rig.json                          what the vectors mean (ours; absent in the official release)
    DIR/data_stats.npz | data_stats.pth   normalisation stats
    DIR/takes/sceneNN/takeRR_{body_pose,face_expression}.npy   extra ground-truth takes (ours)

Scenes are ordered by name; the split is the official one (last 4 test, the 2 before them val).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import soundfile as sf

from gesticulate.io import atomic_save_npy, atomic_write
from gesticulate.timebase import FPS, SAMPLE_RATE, SAMPLES_PER_FRAME  # noqa: F401 - the layout's time base

CHANNELS = 2
SCENE_RE = re.compile(r"^(scene\d+)_audio\.wav$")
N_TEST, N_VAL = 4, 2
MIN_SCENES = N_TEST + N_VAL + 1  # the official split needs one train scene at least


class CorpusError(ValueError):
    """A corpus file is missing or wrong; the message names the file and what is accepted."""


@dataclass
class Scene:
    name: str
    audio: np.ndarray  # (T * 1600, 2) float32 in [-1, 1]
    body: np.ndarray  # (T, D_body) float32
    face: np.ndarray  # (T, D_face) float32
    missing_face: np.ndarray  # (T,) bool, True where the face is missing

    @property
    def frames(self) -> int:
        return len(self.body)


def scene_paths(directory: Path, name: str) -> dict[str, Path]:
    return {
        "audio": directory / f"{name}_audio.wav",
        "body": directory / f"{name}_body_pose.npy",
        "face": directory / f"{name}_face_expression.npy",
        "missing": directory / f"{name}_missing_face_frames.npy",
    }


def take_paths(directory: Path, name: str, take: int) -> dict[str, Path]:
    base = directory / "takes" / name
    return {"body": base / f"take{take:02d}_body_pose.npy", "face": base / f"take{take:02d}_face_expression.npy"}


def scene_names(directory: str | Path) -> list[str]:
    """Scene names found in a corpus directory, sorted (the order the split is defined on)."""
    directory = Path(directory)
    if not directory.is_dir():
        raise CorpusError(f"{directory}: not a directory; a corpus is a directory of sceneNN_audio.wav and .npy files")
    return sorted(m.group(1) for p in directory.iterdir() if (m := SCENE_RE.match(p.name)))


def split_scenes(names: list[str]) -> dict[str, list[str]]:
    """Official split on the sorted usable scenes: last 4 test, 2 before them val, the rest train."""
    n = len(names)
    if n < MIN_SCENES:
        raise CorpusError(f"a corpus needs at least {MIN_SCENES} scenes for the official split, found {n}")
    return {
        "train": names[: n - N_TEST - N_VAL],
        "val": names[n - N_TEST - N_VAL : n - N_TEST],
        "test": names[n - N_TEST :],
    }


def write_audio(path: Path, audio: np.ndarray) -> None:
    atomic_write(path, lambda p: sf.write(p, audio, SAMPLE_RATE, subtype="PCM_16", format="WAV"))


def write_scene(
    directory: str | Path,
    name: str,
    audio: np.ndarray,
    body: np.ndarray,
    face: np.ndarray,
    missing_face_frames: np.ndarray,
) -> None:
    """Write one scene; `audio` is (T*1600, 2) at 48 kHz, `missing_face_frames` frame indices."""
    directory = Path(directory)
    t = len(body)
    if audio.shape != (t * SAMPLES_PER_FRAME, CHANNELS) or len(face) != t:
        raise CorpusError(
            f"{name}: audio {audio.shape}, body {body.shape}, face {face.shape} disagree; "
            f"expected audio ({t * SAMPLES_PER_FRAME}, 2) for {t} frames"
        )
    paths = scene_paths(directory, name)
    write_audio(paths["audio"], audio)
    atomic_save_npy(paths["body"], np.asarray(body, np.float32))
    atomic_save_npy(paths["face"], np.asarray(face, np.float32))
    atomic_save_npy(paths["missing"], np.asarray(missing_face_frames, np.int64))


def write_take(directory: str | Path, name: str, take: int, body: np.ndarray, face: np.ndarray) -> None:
    """Write an extra ground-truth motion take of a scene's audio (take 0 is the scene itself)."""
    paths = take_paths(Path(directory), name, take)
    atomic_save_npy(paths["body"], np.asarray(body, np.float32))
    atomic_save_npy(paths["face"], np.asarray(face, np.float32))
