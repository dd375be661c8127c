"""Model inputs for one window of a clip, computed once per window and shared by every model.

Log-mel features are cut from the audio with one motion frame of context on either side (more
than the STFT window reaches), so a window's features equal those of the whole clip at the same
frames: windowing changes nothing the models see, and memory does not grow with the clip (a
whole-clip STFT of 10 minutes would need ~1 GB of spectra).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from torch import Tensor

from gesticulate.audio.features import LogMelConfig, log_mel
from gesticulate.models.config import AudioEncoderConfig
from gesticulate.timebase import FPS, SAMPLE_RATE


@dataclass(frozen=True)
class InputSpec:
    """What an audio encoder eats: log-mel features of some shape, or the 48 kHz waveform."""

    kind: str  # "log_mel" | "waveform"
    n_mels: int = 80
    frames_per_motion_frame: int = 4
    sample_rate: int = SAMPLE_RATE
    fps: int = FPS

    @classmethod
    def of(cls, config: AudioEncoderConfig) -> "InputSpec":
        kind = "log_mel" if config.kind == "log_mel" else "waveform"
        return cls(kind, config.n_mels, config.frames_per_motion_frame, config.sample_rate, config.fps)

    @property
    def mel(self) -> LogMelConfig:
        return LogMelConfig(sample_rate=self.sample_rate, fps=self.fps,
                            frames_per_motion_frame=self.frames_per_motion_frame,
                            n_mels=self.n_mels)

    @property
    def samples_per_frame(self) -> int:
        return self.sample_rate // self.fps


def window_features(audio: np.ndarray, start: int, stop: int, config: LogMelConfig = LogMelConfig()) -> Tensor:
    """(frames * r, 2, n_mels) log-mel features of motion frames [start, stop) of a whole clip (N, 2).

    Rounded through float16 like the training feature cache, so the models see the values they
    were trained on.
    """
    spf, r = config.samples_per_frame, config.frames_per_motion_frame
    total = -(-len(audio) // spf)
    lo, hi = max(0, start - 1), min(total, stop + 1)
    with torch.no_grad():
        feats = log_mel(audio[lo * spf : hi * spf], config)
    return feats[(start - lo) * r : (stop - lo) * r].half().float()


def window_input(audio: np.ndarray, start: int, stop: int, spec: InputSpec) -> Tensor:
    """What an encoder of `spec` takes for frames [start, stop): (frames * r, 2, n_mels) or (frames * spf, 2)."""
    if spec.kind == "log_mel":
        return window_features(audio, start, stop, spec.mel)
    spf = spec.samples_per_frame
    wave = np.zeros(((stop - start) * spf, audio.shape[1]), np.float32)
    piece = audio[start * spf : stop * spf]
    wave[: len(piece)] = piece
    return torch.from_numpy(wave)


class WindowInputs:
    """Per-window inputs of several encoders, each kind computed once, batched to S samples on a device."""

    def __init__(self, audio: np.ndarray, start: int, stop: int, samples: int, device: torch.device | str):
        self.audio, self.start, self.stop, self.samples, self.device = audio, start, stop, samples, device
        self._cache: dict[InputSpec, Tensor] = {}

    def __call__(self, spec: InputSpec) -> Tensor:
        if spec not in self._cache:
            x = window_input(self.audio, self.start, self.stop, spec).to(self.device)
            self._cache[spec] = x[None].expand(self.samples, *x.shape)
        return self._cache[spec]
