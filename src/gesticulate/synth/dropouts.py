"""Face-tracking dropouts: short runs of frames where a real tracker loses the face.

Trackers do not output nothing there; they output junk (zeros, or noise), and the corpus lists
those frames in sceneNN_missing_face_frames.npy. Models must learn to ignore them.
"""

from __future__ import annotations

import numpy as np

from gesticulate.data.layout import FPS

PER_MINUTE = (0.0, 3.0)  # dropout rate, drawn per scene
LENGTH = (5, 40)  # frames
ZEROS_P = 0.5  # the tracker outputs zeros; otherwise uniform noise


def dropouts(rng: np.random.Generator, face: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(face with junk in the dropouts, sorted indices of the dropped frames)."""
    t = len(face)
    rate = rng.uniform(*PER_MINUTE)
    n = rng.poisson(rate * t / (60.0 * FPS))
    out = face.copy()
    missing: set[int] = set()
    for _ in range(n):
        length = int(rng.integers(LENGTH[0], LENGTH[1] + 1))
        if length >= t:
            continue
        start = int(rng.integers(0, t - length))
        frames = range(start, start + length)
        out[start:start + length] = 0.0 if rng.random() < ZEROS_P else rng.random((length, face.shape[1]))
        missing.update(frames)
    return out.astype(face.dtype), np.array(sorted(missing), dtype=np.int64)
