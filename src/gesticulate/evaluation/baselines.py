"""Two baselines of the paper's Table 1 that need no training: Random and KNN.

Random: motion of random training segments of the clip's length (real motion, unrelated to the
audio). KNN: the training segments whose audio is nearest to the clip's audio (log-mel features
pooled to one vector per second, self and partner apart), their motion taken as it is; the S
nearest give S samples, which is why KNN's sample diversity is low.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gesticulate.audio.features import LogMelConfig, log_mel
from gesticulate.data.corpus import Corpus
from gesticulate.data.feature_cache import scene_features

POOL_FRAMES = 30  # one audio descriptor per second of motion


def pooled(features: np.ndarray, frames: int, config: LogMelConfig = LogMelConfig()) -> np.ndarray:
    """(frames * r, 2, n_mels) log-mel -> (frames // 30 * 2 * n_mels,): per-second means, flattened."""
    r = config.frames_per_motion_frame
    seconds = frames // POOL_FRAMES
    x = np.asarray(features[: seconds * POOL_FRAMES * r], np.float32)
    return x.reshape(seconds, POOL_FRAMES * r, *x.shape[1:]).mean(1).reshape(-1)


@dataclass
class Segment:
    scene: str
    start: int


class SegmentBank:
    """Every training segment of `frames` frames at `stride`, with its pooled audio descriptor."""

    def __init__(self, corpus: Corpus, frames: int, stride: int = 30, split: str = "train",
                 config: LogMelConfig = LogMelConfig()) -> None:
        if frames < POOL_FRAMES:
            raise ValueError(f"segments need at least {POOL_FRAMES} frames, got {frames}")
        self.corpus, self.frames, self.config = corpus, frames, config
        self.segments: list[Segment] = []
        rows = []
        for name in corpus.split[split]:
            feats, r = scene_features(corpus, name, config), config.frames_per_motion_frame
            for start in range(0, corpus.frames(name) - frames + 1, stride):
                self.segments.append(Segment(name, start))
                rows.append(pooled(feats[start * r : (start + frames) * r], frames, config))
        if not self.segments:
            raise ValueError(f"no {split} scene of {corpus.directory} is {frames} frames long")
        self.descriptors = np.stack(rows)

    def motion(self, segment: Segment) -> tuple[np.ndarray, np.ndarray]:
        stop = segment.start + self.frames
        return (np.asarray(self.corpus.body(segment.scene)[segment.start : stop]),
                self.corpus.tracked_face(segment.scene, segment.start, stop))

    def random(self, samples: int, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
        """(S, T, D_body), (S, T, D_face) of random segments."""
        picks = rng.choice(len(self.segments), samples, replace=False)
        return self._stack(picks)

    def nearest(self, audio: np.ndarray, samples: int) -> tuple[np.ndarray, np.ndarray]:
        """(S, T, D_body), (S, T, D_face) of the S segments whose audio is nearest to `audio` (N, 2)."""
        query = pooled(log_mel(audio, self.config).numpy(), self.frames, self.config)
        order = np.argsort(((self.descriptors - query) ** 2).sum(-1))[:samples]
        return self._stack(order)

    def _stack(self, indices: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        bodies, faces = zip(*(self.motion(self.segments[i]) for i in indices))
        return np.stack(bodies), np.stack(faces)
