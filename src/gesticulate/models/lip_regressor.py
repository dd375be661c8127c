"""Lip regressor: audio -> K 3-D lip keypoints per frame (paper §3.1, after Cudeiro et al.).

Trained first on its own (regression is what lip sync needs: audio determines lip shape far
more than it determines the rest of the face), then frozen and used as extra conditioning of the
face diffusion model, which reads both the keypoints and the features just before the head.

The official regressor is a decoder whose zero queries cross-attend ~133 Hz wav2vec tokens; our
audio encoder already yields one vector per motion frame, so a plain encoder stack does the same
job without a learned query table or a fixed 4 s chunking.
"""

from __future__ import annotations

from dataclasses import replace
from typing import NamedTuple

from einops import rearrange
from torch import Tensor, nn

from gesticulate.models.audio_encoder import build_audio_encoder
from gesticulate.models.config import LipRegressorConfig, attention_rate
from gesticulate.models.losses import masked_mse
from gesticulate.models.transformer import Encoder


class LipOutput(NamedTuple):
    keypoints: Tensor  # (B, T, K, 3)
    features: Tensor  # (B, T, dim): the last hidden layer, what the keypoints are read from


class LipRegressor(nn.Module):
    def __init__(self, config: LipRegressorConfig):
        super().__init__()
        self.audio_encoder = build_audio_encoder(config.audio)
        self.config = replace(config, audio=self.audio_encoder.config)
        self.input_kind = self.audio_encoder.input_kind
        self.proj = nn.Linear(self.audio_encoder.dim, config.dim)
        self.encoder = Encoder(config.dim, config.depth, config.heads, config.ff_dim, config.dropout,
                               attention_rate(config))
        self.norm = nn.LayerNorm(config.dim)
        self.head = nn.Linear(config.dim, config.num_keypoints * 3)

    @property
    def feature_dim(self) -> int:
        return self.config.dim

    def forward(self, audio: Tensor, num_frames: int | None = None, mask: Tensor | None = None) -> LipOutput:
        h = self.encoder(self.proj(self.audio_encoder(audio, num_frames, mask)), mask)
        h = self.norm(h)
        keypoints = rearrange(self.head(h), "b t (k three) -> b t k three", three=3)
        return LipOutput(keypoints, h)

    def training_loss(self, audio: Tensor, keypoints: Tensor, mask: Tensor | None = None) -> dict[str, Tensor]:
        """keypoints (B, T, K, 3) targets (normalised); mask (B, T) valid frames."""
        pred = self(audio, keypoints.shape[1], mask).keypoints
        loss = masked_mse(pred, keypoints, mask)
        return {"loss": loss, "mse": loss.detach()}
