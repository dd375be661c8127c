"""Audio features of a corpus, computed once per scene and cached beside it (not once per step)."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterable
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

from gesticulate.audio.features import LogMelConfig, log_mel
from gesticulate.data.corpus import Corpus
from gesticulate.data.layout import CorpusError
from gesticulate.io import atomic_save_npy
from gesticulate.progress import ProgressFn
from gesticulate.timebase import FPS

CHUNK_FRAMES = FPS * 60  # a minute at a time keeps memory flat for long scenes


def cache_dir(corpus: Corpus, config: LogMelConfig) -> Path:
    key = hashlib.sha1(json.dumps(asdict(config), sort_keys=True).encode()).hexdigest()[:10]
    return corpus.directory / "cache" / f"logmel-{key}"


def scene_features(corpus: Corpus, name: str, config: LogMelConfig = LogMelConfig()) -> np.ndarray:
    """(T * r, 2, n_mels) float16 log-mel features of one scene, from the cache or computed now."""
    path = cache_dir(corpus, config) / f"{name}.npy"
    if path.is_file():
        return np.load(path, mmap_mode="r")
    frames, chunks = corpus.frames(name), []
    with torch.no_grad():
        for start in range(0, frames, CHUNK_FRAMES):
            stop = min(frames, start + CHUNK_FRAMES)
            # the STFT window reaches a little past a chunk: take a frame of context either side
            lo, hi = max(0, start - 1), min(frames, stop + 1)
            feats = log_mel(corpus.audio(name, lo, hi), config).numpy()
            r = config.frames_per_motion_frame
            chunks.append(feats[(start - lo) * r : (stop - lo) * r])
    atomic_save_npy(path, np.concatenate(chunks).astype(np.float16))
    return np.load(path, mmap_mode="r")


def cache_corpus(corpus: Corpus, config: LogMelConfig = LogMelConfig(), names: list[str] | None = None,
                 progress: ProgressFn | None = None) -> Path:
    """Compute and cache the features of these scenes (default: all; a no-op for scenes already cached)."""
    names = corpus.names if names is None else names
    for i, name in enumerate(names):
        scene_features(corpus, name, config)
        if progress:
            progress(i + 1, len(names))
    return cache_dir(corpus, config)


def corpus_feature_stats(corpus: Corpus, names: list[str],
                         config: LogMelConfig = LogMelConfig()) -> tuple[np.ndarray, np.ndarray]:
    """Per-mel mean and std of the cached features of `names` (the train split), channels pooled."""
    return scenes_feature_stats([(corpus, name) for name in names], config)


def scenes_feature_stats(scenes: Iterable[tuple[Corpus, str]],
                         config: LogMelConfig = LogMelConfig()) -> tuple[np.ndarray, np.ndarray]:
    """Per-mel mean and std of the cached features of (corpus, scene) pairs, of one corpus or several.

    The same numbers as audio.features.feature_stats on all the frames at once, reduced scene by
    scene so an hours-long corpus never sits in memory as float64.
    """
    n, total, squares, directories = 0, np.zeros(config.n_mels), np.zeros(config.n_mels), []
    for corpus, name in scenes:
        x = np.asarray(scene_features(corpus, name, config), dtype=np.float64).reshape(-1, config.n_mels)
        n, total, squares = n + len(x), total + x.sum(0), squares + (x**2).sum(0)
        directories.append(str(corpus.directory))
    if n < 2:
        where = ", ".join(dict.fromkeys(directories)) or "these scenes"
        raise CorpusError(f"{where}: no audio features to compute statistics on")
    mean = total / n
    var = np.maximum(squares - n * mean**2, 0.0) / (n - 1)  # unbiased, like torch.std
    return mean.astype(np.float32), np.maximum(np.sqrt(var), 1e-3).astype(np.float32)
