"""Lip-keypoint targets of the lip regressor, from the ground-truth face of our rig.

The regressor learns audio -> the 3-D lip keypoints of `rig.face.lip_keypoints`, computed from the
raw (de-normalised) ARKit coefficients. Keypoints are in metres and move by millimetres, so they
are z-scored: a mean per keypoint coordinate and ONE scale for all of them (a per-coordinate scale
would blow up the noise of points that barely move; one scale keeps the loss an honest vertex L2).

A corpus whose face is not ours (the official 256-d codes, no rig.json) has no lip keypoints: the
lip regressor cannot be trained there and the face model is trained "w/o L".
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gesticulate.data.corpus import Corpus
from gesticulate.io import atomic_write, read_npz

MIN_SCALE = 1e-5  # metres: a face that never moves its lips must not divide by zero


def has_lip_keypoints(corpus: Corpus) -> bool:
    """True when the corpus' face vectors are our ARKit coefficients (rig.json says so)."""
    return corpus.rig is not None and corpus.rig.is_mannequin


def no_lip_keypoints_reason(corpus: Corpus) -> str:
    rig = corpus.rig.name if corpus.rig is not None else "unknown (no rig.json)"
    return (f"{corpus.directory}: its face vectors ({corpus.face_dim}-d, rig {rig}) are not our avatar's 52 ARKit "
            "coefficients, so there are no lip keypoints to learn")


def scene_lip_keypoints(corpus: Corpus, name: str) -> np.ndarray:
    """(T, K, 3) float32 lip keypoints of a scene's ground-truth face, metres."""
    from gesticulate.rig.face import lip_keypoints

    return lip_keypoints(np.asarray(corpus.face(name))).astype(np.float32)


def num_lip_keypoints() -> int:
    from gesticulate.rig.face import LIP_KEYPOINT_NAMES

    return len(LIP_KEYPOINT_NAMES)


@dataclass
class LipKeypointStats:
    mean: np.ndarray  # (K, 3)
    scale: float

    def normalise(self, keypoints: np.ndarray) -> np.ndarray:
        return ((keypoints - self.mean) / self.scale).astype(np.float32)

    def denormalise(self, keypoints: np.ndarray) -> np.ndarray:
        """What the lip regressor outputs, back in metres."""
        return (keypoints * self.scale + self.mean).astype(np.float32)

    def save(self, path: str | Path) -> Path:
        return atomic_write(Path(path), lambda p: np.savez(open(p, "wb"), mean=self.mean, scale=np.float32(self.scale)))

    @classmethod
    def load(cls, path: str | Path) -> "LipKeypointStats":
        raw = read_npz(path)
        return cls(raw["mean"].astype(np.float32), float(raw["scale"]))


def lip_keypoint_stats(keypoints: list[np.ndarray], valid: list[np.ndarray]) -> LipKeypointStats:
    """Mean per keypoint coordinate and one pooled std, over the frames whose face is present."""
    points = np.concatenate([k[v] for k, v in zip(keypoints, valid)], 0).astype(np.float64)
    if not len(points):
        raise ValueError("no frame with a face to compute lip keypoint statistics on")
    mean = points.mean(0)
    scale = max(float(np.sqrt(((points - mean) ** 2).mean())), MIN_SCALE)
    return LipKeypointStats(mean.astype(np.float32), scale)
