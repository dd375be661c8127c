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

from gesticulate.io import available_memory
from gesticulate.timebase import SAMPLE_RATE, SAMPLES_PER_FRAME


MIN_RATE, MAX_RATE = 8_000, 384_000  # telephone speech up to studio rates


class AudioError(ValueError):
    """The input audio cannot be used; the message says why and what is accepted."""


BLOCK = 1 << 16  # samples read (and resampled) at a time: a long file is never in memory at its own rate


def audio_info(path: str | Path) -> sf._SoundFileInfo:
    """The file's header, checked: readable, a sample rate we take, some samples."""
    path = Path(path)
    if not path.is_file():
        raise AudioError(f"{path}: no such audio file")
    try:
        info = sf.info(path)
    except (RuntimeError, sf.LibsndfileError) as err:
        raise AudioError(f"{path}: not a readable audio file ({err}); WAV, FLAC, OGG and MP3 are accepted") from None
    if not MIN_RATE <= info.samplerate <= MAX_RATE:  # checked before reading: a header may claim anything
        raise AudioError(f"{path}: sample rate {info.samplerate} Hz; {MIN_RATE} to {MAX_RATE} Hz is accepted")
    if info.frames <= 0:
        raise AudioError(f"{path}: the file holds no samples")
    return info


def _resampled_length(info: sf._SoundFileInfo) -> int:
    return -(-info.frames * SAMPLE_RATE // info.samplerate)


def _stream_into(out: np.ndarray, column: int, path: Path, info: sf._SoundFileInfo, channel: int) -> int:
    """Channel `channel` of the file, read and resampled to 48 kHz block by block into out[:, column]; the
    number of samples written."""
    stream = soxr.ResampleStream(info.samplerate, SAMPLE_RATE, 1, dtype="float32", quality="HQ") \
        if info.samplerate != SAMPLE_RATE else None
    written = 0

    def put(y: np.ndarray) -> None:
        nonlocal written
        y = y[: len(out) - written]  # a header may undercount its frames by a few
        out[written : written + len(y), column] = y
        written += len(y)

    try:
        with sf.SoundFile(path) as f:
            for block in f.blocks(blocksize=BLOCK, dtype="float32", always_2d=True):
                x = np.ascontiguousarray(block[:, channel])
                if not np.isfinite(x).all():
                    raise AudioError(f"{path}: the audio holds NaN or inf samples")
                put(stream.resample_chunk(x) if stream is not None else x)
    except (RuntimeError, sf.LibsndfileError) as err:
        raise AudioError(f"{path}: not a readable audio file ({err}); WAV, FLAC, OGG and MP3 are accepted") from None
    if stream is not None:
        put(stream.resample_chunk(np.zeros(0, np.float32), last=True))
    return written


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

    The files are read and resampled block by block straight into the result, which is the only copy
    of the audio in memory (a 2-hour conversation is 2.6 GiB at 48 kHz stereo); one that would not fit
    in the memory left is refused before it is read.
    """
    path = Path(path)
    info = audio_info(path)
    if info.channels > 2 and partner is None:
        raise AudioError(f"{path}: {info.channels} channels; give mono (self only) or stereo (self, partner)")
    sources = [(path, info, 0)]
    if partner is not None:
        sources.append((Path(partner), audio_info(partner), 0))
    elif info.channels == 2:
        sources.append((path, info, 1))
    n = max(_resampled_length(i) for _, i, _ in sources)
    frames = -(-n // SAMPLES_PER_FRAME)
    needed, available = frames * SAMPLES_PER_FRAME * 2 * 4, available_memory()
    if available is not None and needed > available:
        raise AudioError(f"{path}: {n / SAMPLE_RATE / 3600:.1f} hours of audio need {needed / 2**30:.1f} GiB at 48 kHz "
                         f"stereo and {available / 2**30:.1f} GiB of memory is free; split the conversation into parts")
    out = np.zeros((frames * SAMPLES_PER_FRAME, 2), np.float32)  # pages are only taken as they are written
    n = max(_stream_into(out, column, *source) for column, source in enumerate(sources))
    if n == 0:
        raise AudioError(f"{path}: the file holds no samples")
    if n / SAMPLE_RATE < min_seconds:
        raise AudioError(f"{path}: {n / SAMPLE_RATE:.2f} s of audio; at least {min_seconds:g} s is needed")
    return out[: -(-n // SAMPLES_PER_FRAME) * SAMPLES_PER_FRAME]
