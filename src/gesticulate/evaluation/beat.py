"""Beat consistency: do the motion's beats (minima of joint speed) land on the speech's onsets?

The BeatAlign score of Li et al. (AI Choreographer, 2021) as gesture works use it: for every
motion beat, exp(-d^2 / (2 sigma^2)) with d the distance in seconds to the nearest audio onset,
averaged over motion beats. 1 means every beat sits on an onset; about 0 means none is near one.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import find_peaks

from gesticulate.audio.features import LogMelConfig, log_mel

SIGMA = 0.1  # s
MIN_GAP = 0.2  # s between two beats (or two onsets) of the same stream


def audio_onsets(audio: np.ndarray, config: LogMelConfig = LogMelConfig()) -> np.ndarray:
    """Onset times (s) of the self channel: peaks of the half-wave rectified log-mel flux."""
    mel = log_mel(np.asarray(audio, np.float32)[:, :1], config)[:, 0].numpy()  # (F, n_mels)
    flux = np.maximum(np.diff(mel, axis=0), 0.0).sum(-1)
    rate = config.fps * config.frames_per_motion_frame
    if flux.max() <= 0:
        return np.zeros(0)
    peaks, _ = find_peaks(flux, height=flux.mean() + flux.std(), distance=max(1, int(MIN_GAP * rate)))
    return (peaks + 1) / rate


def motion_beats(speed: np.ndarray, fps: int = 30) -> np.ndarray:
    """Beat times (s): local minima of a (T,) speed signal that follow real movement."""
    speed = np.asarray(speed, np.float64)
    if len(speed) < 3 or speed.max() <= 0:
        return np.zeros(0)
    minima, _ = find_peaks(-speed, prominence=0.1 * speed.std() + 1e-12, distance=max(1, int(MIN_GAP * fps)))
    return minima / fps


def beat_consistency(beats: np.ndarray, onsets: np.ndarray, sigma: float = SIGMA) -> float:
    """Mean over motion beats of exp(-d^2 / 2 sigma^2), d = distance to the nearest onset (s)."""
    beats, onsets = np.asarray(beats, np.float64), np.sort(np.asarray(onsets, np.float64))
    if len(beats) == 0 or len(onsets) == 0:
        return float("nan")
    i = np.clip(np.searchsorted(onsets, beats), 1, len(onsets)) - 1
    nearest = np.minimum(np.abs(beats - onsets[i]), np.abs(beats - onsets[np.minimum(i + 1, len(onsets) - 1)]))
    return float(np.exp(-(nearest**2) / (2 * sigma**2)).mean())
