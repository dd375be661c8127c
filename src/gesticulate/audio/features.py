"""Log-mel features of conversation audio, aligned to the 30 fps motion frames.

Self and partner are kept apart (one spectrogram per channel) so a model can tell speaking from
listening. The hop divides the samples of one motion frame exactly, so feature frame
`i * r ... i * r + r - 1` belongs to motion frame `i` and windows of features can be cut with the
same indices as the motion. Pure torch (no torchaudio), deterministic, computed once per clip.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F
from torch import Tensor

from gesticulate.timebase import FPS, SAMPLE_RATE


@dataclass(frozen=True)
class LogMelConfig:
    sample_rate: int = SAMPLE_RATE
    fps: int = FPS
    frames_per_motion_frame: int = 4  # r: feature frames per motion frame (120 Hz at 30 fps)
    n_fft: int = 2048
    win_length: int = 1200  # 25 ms at 48 kHz, zero-padded to n_fft
    n_mels: int = 80
    f_min: float = 0.0
    f_max: float = 8_000.0  # speech band; the rest is mostly noise and room
    floor: float = 1e-8  # added before log10: silence maps to -8

    @property
    def samples_per_frame(self) -> int:
        if self.sample_rate % self.fps:
            raise ValueError(f"sample rate {self.sample_rate} is not a whole number of samples per {self.fps} fps frame")
        return self.sample_rate // self.fps

    @property
    def hop_length(self) -> int:
        spf = self.samples_per_frame
        if spf % self.frames_per_motion_frame:
            raise ValueError(f"{spf} samples per motion frame do not split into {self.frames_per_motion_frame} hops")
        return spf // self.frames_per_motion_frame


def _hz_to_mel(f: Tensor) -> Tensor:
    return 2595.0 * torch.log10(1.0 + f / 700.0)


def _mel_to_hz(m: Tensor) -> Tensor:
    return 700.0 * (10.0 ** (m / 2595.0) - 1.0)


def mel_filterbank(n_fft: int, sample_rate: int, n_mels: int, f_min: float, f_max: float) -> Tensor:
    """(n_fft // 2 + 1, n_mels) triangular filters on the HTK mel scale, each peaking at 1."""
    if not 0 <= f_min < f_max <= sample_rate / 2:
        raise ValueError(f"need 0 <= f_min < f_max <= {sample_rate / 2}, got {f_min}, {f_max}")
    freqs = torch.linspace(0.0, sample_rate / 2, n_fft // 2 + 1, dtype=torch.float64)
    edges = _mel_to_hz(torch.linspace(_hz_to_mel(torch.tensor(f_min)), _hz_to_mel(torch.tensor(f_max)), n_mels + 2, dtype=torch.float64))
    lo, mid, hi = edges[:-2], edges[1:-1], edges[2:]
    up = (freqs[:, None] - lo) / (mid - lo)
    down = (hi - freqs[:, None]) / (hi - mid)
    return torch.clamp(torch.minimum(up, down), min=0.0).float()


def num_motion_frames(num_samples: int, config: LogMelConfig = LogMelConfig()) -> int:
    """Motion frames covered by `num_samples` of audio (a partial last frame counts, zero-padded)."""
    return -(-num_samples // config.samples_per_frame)


def log_mel(audio: Tensor | np.ndarray, config: LogMelConfig = LogMelConfig()) -> Tensor:
    """(N, C) or (B, N, C) waveform in [-1, 1] -> (T * r, C, n_mels) or (B, T * r, C, n_mels) log10 power.

    T = ceil(N / samples_per_frame); the audio is zero-padded to whole motion frames. Each feature
    frame is centred on its own hop, so feature frame j covers samples [j * hop, (j + 1) * hop).
    The spectrum is normalised by the window sum: values do not depend on n_fft or the rate.
    """
    audio = torch.as_tensor(audio, dtype=torch.float32)
    unbatched = audio.dim() == 2
    if audio.dim() == 1:
        audio, unbatched = audio[:, None], True
    if unbatched:
        audio = audio[None]
    if audio.dim() != 3:
        raise ValueError(f"audio must be (N, C) or (B, N, C), got {tuple(audio.shape)}")
    b, n, c = audio.shape
    hop, spf = config.hop_length, config.samples_per_frame
    frames = num_motion_frames(n, config)
    left = (config.n_fft - hop) // 2
    right = config.n_fft - hop - left + frames * spf - n
    wave = F.pad(audio.transpose(1, 2).reshape(b * c, n), (left, right))
    window = torch.hann_window(config.win_length, periodic=True, dtype=torch.float32, device=wave.device)
    spec = torch.stft(wave, config.n_fft, hop_length=hop, win_length=config.win_length, window=window,
                      center=False, return_complex=True)  # (B*C, n_freqs, T*r)
    power = (spec.abs() / window.sum()) ** 2
    fb = mel_filterbank(config.n_fft, config.sample_rate, config.n_mels, config.f_min, config.f_max).to(wave.device)
    mel = torch.einsum("bft,fm->btm", power, fb)
    feats = torch.log10(mel + config.floor).reshape(b, c, frames * config.frames_per_motion_frame, config.n_mels)
    feats = feats.transpose(1, 2).contiguous()
    return feats[0] if unbatched else feats


def feature_stats(features: Tensor, mask: Tensor | None = None) -> tuple[Tensor, Tensor]:
    """Per-mel mean and std over (B, F, C, n_mels) features, all channels pooled.

    Channels are pooled on purpose: normalising self and partner differently would erase the
    loudness difference that says who is talking. `mask` (B, F) marks valid feature frames.
    """
    x = features.reshape(-1, features.shape[-2], features.shape[-1]) if mask is None else features[mask]
    x = x.reshape(-1, features.shape[-1]).double()
    mean = x.mean(0)
    std = x.std(0).clamp_min(1e-3) if x.shape[0] > 1 else torch.ones_like(mean)
    return mean.float(), std.float()


__all__ = ["LogMelConfig", "feature_stats", "log_mel", "mel_filterbank", "num_motion_frames"]

