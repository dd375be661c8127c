"""What a stream of audio chunks needs besides the windows of generation: the audio gathered so far
(at 48 kHz, only what the next window still reads) and the motion handed out as it becomes final.

`Pipeline.stream` runs the same windows as offline generation (generation/windows.py) as soon as
the audio of each has arrived, plus one motion frame that the window's features look ahead into;
a window's frames up to the next window's crossfade are final and go out at once. With the same
settings a stream therefore gives exactly the motion of the whole clip generated offline (unless it
is asked for low latency, `every`: then windows end at the newest audio).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gesticulate.audio.load import MAX_RATE, MIN_RATE, AudioError
from gesticulate.timebase import SAMPLE_RATE, SAMPLES_PER_FRAME


@dataclass(frozen=True)
class MotionChunk:
    start: int  # the clip frame of its first frame
    face: np.ndarray  # (F, face_dim)
    body: np.ndarray  # (F, body_dim)

    @property
    def stop(self) -> int:
        return self.start + len(self.body)


def stereo(chunk: np.ndarray) -> np.ndarray:
    """A chunk of (n,) self-only or (n, 2) self + partner samples -> (n, 2) float32 (AudioError otherwise)."""
    x = np.asarray(chunk, np.float32)
    if x.ndim == 2 and x.shape[1] == 1:
        x = x[:, 0]
    if x.ndim == 1:
        x = np.stack([x, np.zeros_like(x)], 1)  # the partner is silent
    if x.ndim != 2 or x.shape[1] != 2:
        raise AudioError(f"audio chunks must be (n,) for the self alone or (n, 2) for self and partner, "
                         f"got shape {x.shape}")
    if not np.isfinite(x).all():
        raise AudioError("an audio chunk holds NaN or inf samples")
    return x


class StreamAudio:
    """The conversation so far at 48 kHz stereo, from clip frame `first_frame` on (older audio is dropped)."""

    def __init__(self, sample_rate: int = SAMPLE_RATE) -> None:
        if not isinstance(sample_rate, int) or not MIN_RATE <= sample_rate <= MAX_RATE:
            raise AudioError(f"sample rate {sample_rate!r}: give the stream's rate in Hz, {MIN_RATE} to {MAX_RATE}")
        self._resampler = None
        if sample_rate != SAMPLE_RATE:
            import soxr

            self._resampler = soxr.ResampleStream(sample_rate, SAMPLE_RATE, 2, dtype="float32", quality="HQ")
        self.samples = np.zeros((0, 2), np.float32)
        self.first_frame = 0

    def add(self, chunk: np.ndarray) -> None:
        x = stereo(chunk)
        if self._resampler is not None:
            x = self._resampler.resample_chunk(x)
        self.samples = np.concatenate([self.samples, x])

    def close(self) -> None:
        """The end of the stream: the resampler's last samples, and silence up to a whole frame (as files get)."""
        if self._resampler is not None:
            self.samples = np.concatenate([self.samples, self._resampler.resample_chunk(np.zeros((0, 2), np.float32),
                                                                                          last=True)])
        pad = -len(self.samples) % SAMPLES_PER_FRAME
        self.samples = np.concatenate([self.samples, np.zeros((pad, 2), np.float32)])

    @property
    def frames(self) -> int:
        """Clip frames whose audio has all arrived."""
        return self.first_frame + len(self.samples) // SAMPLES_PER_FRAME

    def forget_before(self, frame: int) -> None:
        drop = max(0, frame - self.first_frame)
        self.samples = self.samples[drop * SAMPLES_PER_FRAME :]
        self.first_frame += drop
