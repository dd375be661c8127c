"""Conversation audio in: any file soundfile reads, any rate, stereo / mono / two files -> (N, 2) at 48 kHz.

Channel 0 is the person we animate ("self"), channel 1 the partner. A mono input is the self
alone: the partner channel is silence (the official demo fills it with noise, which the model
hears as someone talking).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import soundfile as sf
import soxr

from gesticulate.timebase import SAMPLE_RATE, SAMPLES_PER_FRAME


MIN_RATE, MAX_RATE = 8_000, 384_000  # telephone speech up to studio rates


class AudioError(ValueError):
    """The input audio cannot be used; the message says why and what is accepted."""


def _read(path: str | Path) -> tuple[np.ndarray, int]:
    path = Path(path)
    if not path.is_file():
        raise AudioError(f"{path}: no such audio file")
    try:
        rate = sf.info(path).samplerate
        if not MIN_RATE <= rate <= MAX_RATE:  # checked before reading: a header may claim anything
            raise AudioError(f"{path}: sample rate {rate} Hz; {MIN_RATE} to {MAX_RATE} Hz is accepted")
        audio, rate = sf.read(path, dtype="float32", always_2d=True)
    except (RuntimeError, sf.LibsndfileError) as err:
        raise AudioError(f"{path}: not a readable audio file ({err}); WAV, FLAC, OGG and MP3 are accepted") from None
    if len(audio) == 0:
        raise AudioError(f"{path}: the file holds no samples")
    if not np.isfinite(audio).all():
        raise AudioError(f"{path}: the audio holds NaN or inf samples")
    return audio, rate


def resample(audio: np.ndarray, rate: int, target: int = SAMPLE_RATE) -> np.ndarray:
    """(N, C) float32 at `rate` -> `target` Hz with soxr (high quality)."""
    if rate == target:
        return audio
    return soxr.resample(audio, rate, target, quality="HQ").astype(np.float32)


def load_conversation(path: str | Path, partner: str | Path | None = None, *, min_seconds: float = 1.0) -> np.ndarray:
    """Read conversation audio as (N, 2) float32 at 48 kHz, N a whole number of motion frames.

    - one stereo file: channel 0 self, channel 1 partner;
    - one mono file: self only, the partner is silent;
    - `partner` given: `path` is the self (mono, or its first channel) and `partner` the other person.
    """
    audio, rate = _read(path)
    if audio.shape[1] > 2 and partner is None:
        raise AudioError(f"{path}: {audio.shape[1]} channels; give mono (self only) or stereo (self, partner)")
    self_ch = resample(audio[:, :1], rate)
    if partner is not None:
        other, other_rate = _read(partner)
        other_ch = resample(other[:, :1], other_rate)
    elif audio.shape[1] == 2:
        other_ch = resample(audio[:, 1:2], rate)
    else:
        other_ch = np.zeros_like(self_ch)
    n = max(len(self_ch), len(other_ch))
    frames = -(-n // SAMPLES_PER_FRAME)
    out = np.zeros((frames * SAMPLES_PER_FRAME, 2), np.float32)
    out[: len(self_ch), 0] = self_ch[:, 0]
    out[: len(other_ch), 1] = other_ch[:, 0]
    if n / SAMPLE_RATE < min_seconds:
        raise AudioError(f"{path}: {n / SAMPLE_RATE:.2f} s of audio; at least {min_seconds:g} s is needed")
    return out
