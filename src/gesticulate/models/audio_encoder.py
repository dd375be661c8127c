"""Audio encoders: conversation audio -> (B, T, D), one vector per 30 fps motion frame.

Self and partner go through the same per-channel encoder (shared weights: a voice is a voice),
then are concatenated in a fixed order (self, partner) and projected, so the model knows whose
voice it hears: that is what lets it tell speaking from listening.

The official code feeds ~100 Hz wav2vec tokens that are never aligned to the motion; here every
encoder output is on the motion time line, so rotary positions of motion and audio agree.
"""

from __future__ import annotations

import json
import math
from dataclasses import replace
from typing import Protocol, runtime_checkable

import torch
import torch.nn.functional as F
from einops import rearrange
from torch import Tensor, nn

from gesticulate.models.config import AudioEncoderConfig, attention_rate
from gesticulate.models.transformer import Encoder


@runtime_checkable
class AudioEncoder(Protocol):
    """What the lip regressor, diffusion models and guide transformer need from an audio encoder."""

    dim: int
    input_kind: str  # "log_mel": (B, T*r, C, n_mels) features; "waveform": (B, N, C) samples

    def __call__(self, audio: Tensor, num_frames: int | None = None, mask: Tensor | None = None) -> Tensor: ...


class FrameNorm(nn.LayerNorm):
    """LayerNorm of each frame's channels, for (B, C, T) conv activations: no statistic over time."""

    def forward(self, x: Tensor) -> Tensor:
        return super().forward(x.transpose(1, 2)).transpose(1, 2)


class ConvBlock(nn.Module):
    def __init__(self, dim: int, dropout: float = 0.0, causal: bool = False):
        super().__init__()
        # GroupNorm(1) normalises over the whole clip, which a causal encoder must not see: per frame instead
        norm = FrameNorm(dim) if causal else nn.GroupNorm(1, dim)
        self.net = nn.Sequential(norm, nn.GELU(), nn.Conv1d(dim, dim, 3, padding=1), nn.Dropout(dropout))

    def forward(self, x: Tensor) -> Tensor:
        return x + self.net(x)


class MelAudioEncoder(nn.Module):
    """Learned encoder over log-mel features: per-channel convs down to 30 fps, then attention."""

    input_kind = "log_mel"

    def __init__(self, config: AudioEncoderConfig):
        super().__init__()
        self.config = config
        self.dim = config.dim
        r, d = config.frames_per_motion_frame, config.dim
        # rough log10-power statistics of speech; set_feature_stats() puts the corpus' own in
        self.register_buffer("feature_mean", torch.full((config.n_mels,), -5.0))
        self.register_buffer("feature_std", torch.full((config.n_mels,), 2.0))
        self.frontend = nn.Sequential(
            nn.Conv1d(config.n_mels, d, 3, padding=1), nn.GELU(),
            nn.Conv1d(d, d, r, stride=r), nn.GELU(),  # exactly one output per motion frame
            *[ConvBlock(d, config.dropout, config.causal) for _ in range(config.conv_blocks)],
        )
        self.combine = nn.Linear(config.channels * d, d)
        self.encoder = Encoder(d, config.depth, config.heads, config.ff_dim, config.dropout, attention_rate(config),
                               causal=config.causal)
        self.norm = nn.LayerNorm(d)

    @torch.no_grad()
    def set_feature_stats(self, mean: Tensor, std: Tensor) -> None:
        self.feature_mean.copy_(torch.as_tensor(mean, dtype=torch.float32))
        self.feature_std.copy_(torch.as_tensor(std, dtype=torch.float32))

    def forward(self, audio: Tensor, num_frames: int | None = None, mask: Tensor | None = None) -> Tensor:
        """audio (B, T*r, C, n_mels) log-mel -> (B, T, D); num_frames crops, or pads with the feature mean."""
        b, f, c, m = audio.shape
        cfg = self.config
        if c != cfg.channels or m != cfg.n_mels:
            raise ValueError(f"expected (B, F, {cfg.channels}, {cfg.n_mels}) log-mel features, got {tuple(audio.shape)}")
        r = cfg.frames_per_motion_frame
        t = f // r if num_frames is None else num_frames
        x = (audio - self.feature_mean) / self.feature_std
        x = x[:, : t * r]
        if x.shape[1] < t * r:
            x = F.pad(x, (0, 0, 0, 0, 0, t * r - x.shape[1]))
        x = rearrange(x, "b f c m -> (b c) m f")
        x = rearrange(self.frontend(x), "(b c) d t -> b t (c d)", c=c)
        x = self.encoder(self.combine(x), mask)
        return self.norm(x)


def set_feature_stats(model: nn.Module, mean: Tensor, std: Tensor) -> int:
    """Put corpus log-mel statistics (audio.features.feature_stats) into every MelAudioEncoder of
    `model` (a face model has two: its own and its lip regressor's). Returns how many were set."""
    encoders = [m for m in model.modules() if isinstance(m, MelAudioEncoder)]
    for enc in encoders:
        enc.set_feature_stats(mean, std)
    return len(encoders)


def _lowpass_decimation_kernel(factor: int, taps_per_phase: int = 16) -> Tensor:
    """Hann-windowed sinc low-pass for decimating by `factor` (cut-off at 0.9 x the new Nyquist)."""
    n = factor * taps_per_phase * 2 + 1
    t = torch.arange(n, dtype=torch.float64) - n // 2
    cutoff = 0.9 / factor
    kernel = cutoff * torch.sinc(cutoff * t) * torch.hann_window(n, periodic=False, dtype=torch.float64)
    return (kernel / kernel.sum()).float()


def _import_transformers():
    try:
        import transformers
    except ImportError as err:
        raise ImportError(
            "the pretrained speech encoder needs the `transformers` package: pip install 'gesticulate[speech-encoders]'"
        ) from err
    return transformers


class PretrainedSpeechEncoder(nn.Module):
    """A transformers Wav2Vec2 / HuBERT / WavLM model from a local directory, behind AudioEncoder.

    Each channel is resampled to 16 kHz, normalised (zero mean, unit variance, as these models
    were trained) and encoded separately; the ~50 Hz hidden states are linearly resampled onto the
    motion frames, concatenated (self, partner) and projected. The speech model is frozen by
    default and stays in eval mode; its config is kept in ours so a saved checkpoint rebuilds
    without the original directory.
    """

    input_kind = "waveform"
    speech_rate = 16_000

    def __init__(self, config: AudioEncoderConfig):
        super().__init__()
        if config.causal:
            raise ValueError("a pretrained speech encoder hears the whole clip: causal needs the log_mel encoder")
        tf = _import_transformers()
        if config.pretrained_config is not None:
            raw = dict(config.pretrained_config)
            hf_config = tf.AutoConfig.for_model(raw.pop("model_type"), **raw)
            self.speech = tf.AutoModel.from_config(hf_config)
        elif config.pretrained_dir is not None:
            self.speech = tf.AutoModel.from_pretrained(config.pretrained_dir)
            config = replace(config, pretrained_config=json.loads(self.speech.config.to_json_string()))
        else:
            raise ValueError("a pretrained speech encoder needs pretrained_dir (or a stored pretrained_config)")
        if config.sample_rate % self.speech_rate:
            raise ValueError(f"sample rate {config.sample_rate} is not a multiple of {self.speech_rate}")
        self.config = config
        self.dim = config.dim
        self.factor = config.sample_rate // self.speech_rate
        self.register_buffer("resample_kernel", _lowpass_decimation_kernel(self.factor), persistent=False)
        self.frozen = config.freeze_pretrained
        if self.frozen:
            self.speech.requires_grad_(False)
            self.speech.eval()
        hidden = self.speech.config.hidden_size
        self.combine = nn.Linear(config.channels * hidden, config.dim)
        self.encoder = Encoder(config.dim, config.depth, config.heads, config.ff_dim, config.dropout,
                               attention_rate(config))
        self.norm = nn.LayerNorm(config.dim)

    def train(self, mode: bool = True) -> "PretrainedSpeechEncoder":
        super().train(mode)
        if self.frozen:
            self.speech.eval()
        return self

    def _to_speech_rate(self, wave: Tensor) -> Tensor:
        if self.factor == 1:
            return wave
        k = self.resample_kernel
        x = F.pad(wave[:, None], (k.numel() // 2, k.numel() // 2))
        return F.conv1d(x, k[None, None], stride=self.factor)[:, 0]

    def forward(self, audio: Tensor, num_frames: int | None = None, mask: Tensor | None = None) -> Tensor:
        """audio (B, N, C) waveform at config.sample_rate -> (B, T, D), T = ceil(N / samples per frame)."""
        b, n, c = audio.shape
        if c != self.config.channels:
            raise ValueError(f"expected {self.config.channels} channels, got {c}")
        t = num_frames if num_frames is not None else math.ceil(n * self.config.fps / self.config.sample_rate)
        wave = self._to_speech_rate(rearrange(audio, "b n c -> (b c) n").float())
        wave = (wave - wave.mean(-1, keepdim=True)) / torch.sqrt(wave.var(-1, keepdim=True) + 1e-7)
        with torch.set_grad_enabled(torch.is_grad_enabled() and not self.frozen):
            out = self.speech(wave, output_hidden_states=self.config.pretrained_layer is not None)
            h = out.last_hidden_state if self.config.pretrained_layer is None else out.hidden_states[self.config.pretrained_layer]
        h = F.interpolate(rearrange(h, "bc s d -> bc d s"), size=t, mode="linear", align_corners=False)
        x = rearrange(h, "(b c) d t -> b t (c d)", c=c)
        x = self.encoder(self.combine(x), mask)
        return self.norm(x)


def build_audio_encoder(config: AudioEncoderConfig) -> MelAudioEncoder | PretrainedSpeechEncoder:
    if config.kind == "log_mel":
        return MelAudioEncoder(config)
    if config.kind == "pretrained":
        return PretrainedSpeechEncoder(config)
    raise ValueError(f"unknown audio encoder kind {config.kind!r}")
