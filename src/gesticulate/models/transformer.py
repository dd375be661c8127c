"""Pre-LN transformer encoder with rotary positions: the audio encoder, lip regressor and
conditioning encoder all use it. Works for any length: no learned positional tables."""

from __future__ import annotations

import torch
from rotary_embedding_torch import RotaryEmbedding
from torch import Tensor, nn

from gesticulate.models.attention import Attention, rotary_freqs


class FeedForward(nn.Sequential):
    def __init__(self, dim: int, hidden: int, dropout: float = 0.0):
        super().__init__(nn.Linear(dim, hidden), nn.GELU(), nn.Dropout(dropout), nn.Linear(hidden, dim), nn.Dropout(dropout))


class EncoderLayer(nn.Module):
    def __init__(self, dim: int, heads: int, ff_dim: int, dropout: float = 0.0, attention_dropout: float = 0.0):
        super().__init__()
        self.norm1 = nn.LayerNorm(dim)
        self.attn = Attention(dim, heads, dropout=attention_dropout)
        self.norm2 = nn.LayerNorm(dim)
        self.ff = FeedForward(dim, ff_dim, dropout)
        self.drop = nn.Dropout(dropout)

    def forward(self, x: Tensor, freqs: Tensor | None = None, mask: Tensor | None = None,
                causal: bool = False) -> Tensor:
        x = x + self.drop(self.attn(self.norm1(x), q_freqs=freqs, k_freqs=freqs, key_mask=mask, causal=causal))
        return x + self.ff(self.norm2(x))


class Encoder(nn.Module):
    """A stack of EncoderLayers sharing one rotary embedding; positions are frame indices; causal: each frame
    attends to itself and the frames before it alone."""

    def __init__(self, dim: int, depth: int, heads: int, ff_dim: int, dropout: float = 0.0,
                 attention_dropout: float = 0.0, causal: bool = False):
        super().__init__()
        self.causal = causal
        self.rotary = RotaryEmbedding(dim // heads)
        self.layers = nn.ModuleList([EncoderLayer(dim, heads, ff_dim, dropout, attention_dropout) for _ in range(depth)])

    def forward(self, x: Tensor, mask: Tensor | None = None) -> Tensor:
        """x (B, T, D); mask (B, T) True for valid frames (padding is never attended)."""
        if not self.layers:
            return x
        freqs = rotary_freqs(self.rotary, torch.arange(x.shape[1], device=x.device))
        for layer in self.layers:
            x = layer(x, freqs, mask, self.causal)
        return x
