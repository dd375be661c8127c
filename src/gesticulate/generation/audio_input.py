"""What the pipeline accepts as audio: a file (any rate, via audio.load) or an array already at 48 kHz.

Arrays get the same checks and the same shape as loaded files, (N, 2) float32 padded to whole
motion frames, so a clip behaves the same whichever way it comes in.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from gesticulate.audio.load import SAMPLE_RATE, SAMPLES_PER_FRAME, AudioError, load_conversation

AudioInput = str | os.PathLike | np.ndarray
MIN_SECONDS = 1.0


def _channel(x: np.ndarray, what: str) -> np.ndarray:
    x = np.asarray(x, dtype=np.float32)
    if x.ndim == 2 and x.shape[1] == 1:
        x = x[:, 0]
    if x.ndim != 1:
        raise AudioError(f"{what}: expected mono samples (N,) or (N, 1), got shape {x.shape}")
    return x


def _check(x: np.ndarray, what: str) -> None:
    if x.size == 0 or len(x) == 0:
        raise AudioError(f"{what}: the audio holds no samples")
    if not np.isfinite(x).all():
        raise AudioError(f"{what}: the audio holds NaN or inf samples")


def conversation(audio: AudioInput, partner: AudioInput | None = None, *, min_seconds: float = MIN_SECONDS) -> np.ndarray:
    """(N, 2) float32 at 48 kHz, self then partner, N a whole number of motion frames.

    `audio`: a file, or an array at 48 kHz: (N, 2) stereo, or (N,) / (N, 1) mono (the partner is
    then silent, or `partner`: another file or mono array).
    """
    if not isinstance(audio, np.ndarray):
        if isinstance(partner, np.ndarray):
            raise AudioError("give the partner as a file when the audio is a file")
        return load_conversation(Path(audio), None if partner is None else Path(partner), min_seconds=min_seconds)
    audio = np.asarray(audio, dtype=np.float32)
    if audio.ndim == 2 and audio.shape[1] == 2:
        if partner is not None:
            raise AudioError("the audio is already stereo (self, partner); give a mono self channel with a partner")
        _check(audio, "audio array")
        if len(audio) % SAMPLES_PER_FRAME == 0 and len(audio) / SAMPLE_RATE >= min_seconds:
            return audio  # already what we make: no copy (a 10-minute clip is 230 MB)
        self_ch, other = audio[:, 0], audio[:, 1]
    else:
        self_ch = _channel(audio, "audio array")
        _check(self_ch, "audio array")
        other = np.zeros(0, np.float32)
        if partner is not None:
            other = _channel(partner, "partner array") if isinstance(partner, np.ndarray) else \
                load_conversation(Path(partner), min_seconds=0.0)[:, 0]
            _check(other, "partner")
    n = max(len(self_ch), len(other))
    if n / SAMPLE_RATE < min_seconds:
        raise AudioError(f"audio array: {n / SAMPLE_RATE:.2f} s of audio; at least {min_seconds:g} s is needed")
    out = np.zeros((-(-n // SAMPLES_PER_FRAME) * SAMPLES_PER_FRAME, 2), np.float32)
    out[: len(self_ch), 0] = self_ch
    out[: len(other), 1] = other
    return out
