"""Multi-head attention with rotary positions, key masks and an incremental KV cache.

Rotary positions are applied per head after the q/k projections (the official code rotates the
D-wide input before nn.MultiheadAttention's projections, which mixes the rotation away). Positions
are given explicitly, in motion frames wherever a sequence lives on the motion time line, so a
query at frame t and an audio key at frame t are "at the same time" for the rotary phase.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import torch
import torch.nn.functional as F
from einops import rearrange
from rotary_embedding_torch import RotaryEmbedding, apply_rotary_emb
from torch import Tensor, nn


def rotary_freqs(rotary: RotaryEmbedding | None, positions: Tensor | None) -> Tensor | None:
    """Rotation angles (S, dim_head) for the given positions (S,), or None without rotary."""
    if rotary is None or positions is None:
        return None
    return rotary(positions.float())  # no seq_len: never hits the library's prefix cache


@dataclass
class KVCache:
    """Keys/values of the tokens seen so far (self-attention), grown one step at a time."""

    k: Tensor | None = None
    v: Tensor | None = None

    @property
    def length(self) -> int:
        return 0 if self.k is None else self.k.shape[-2]

    def append(self, k: Tensor, v: Tensor) -> tuple[Tensor, Tensor]:
        self.k = k if self.k is None else torch.cat([self.k, k], dim=-2)
        self.v = v if self.v is None else torch.cat([self.v, v], dim=-2)
        return self.k, self.v


@dataclass
class LayerCache:
    """What one decoder layer keeps between sampling steps (self_attn None: not incremental)."""

    self_attn: KVCache | None = field(default_factory=KVCache)
    memory_kv: tuple[Tensor, Tensor] | None = None  # cross-attention K/V, computed once per clip
    guide_kv: tuple[Tensor, Tensor] | None = None


class Attention(nn.Module):
    def __init__(self, dim: int, heads: int, *, context_dim: int | None = None, dropout: float = 0.0):
        super().__init__()
        if dim % heads:
            raise ValueError(f"dim {dim} is not divisible by heads {heads}")
        self.heads = heads
        self.dropout = dropout
        self.to_q = nn.Linear(dim, dim, bias=False)
        self.to_kv = nn.Linear(context_dim or dim, 2 * dim, bias=False)
        self.to_out = nn.Linear(dim, dim)

    def project_kv(self, context: Tensor, freqs: Tensor | None = None) -> tuple[Tensor, Tensor]:
        """Keys (rotated) and values of `context` (B, S, context_dim) -> 2 x (B, H, S, dh)."""
        k, v = rearrange(self.to_kv(context), "b s (two h d) -> two b h s d", two=2, h=self.heads)
        if freqs is not None:
            k = apply_rotary_emb(freqs, k)
        return k, v

    def forward(
        self,
        x: Tensor,
        context: Tensor | None = None,
        *,
        q_freqs: Tensor | None = None,
        k_freqs: Tensor | None = None,
        kv: tuple[Tensor, Tensor] | None = None,
        key_mask: Tensor | None = None,
        causal: bool = False,
        cache: KVCache | None = None,
        allowed: Tensor | None = None,
    ) -> Tensor:
        """x (B, T, D) attends to `context` (self-attention if None), or to precomputed `kv`.

        key_mask (B, S) is True for keys that may be attended, allowed (T, S) for those each query may. With `cache`,
        x holds only the new tokens; their keys are appended and the queries see everything cached (plus causality).
        """
        q = rearrange(self.to_q(x), "b t (h d) -> b h t d", h=self.heads)
        if q_freqs is not None:
            q = apply_rotary_emb(q_freqs, q)
        k, v = kv if kv is not None else self.project_kv(x if context is None else context, k_freqs)
        if cache is not None:
            k, v = cache.append(k, v)
        mask = None
        if key_mask is not None:
            mask = rearrange(key_mask.bool(), "b s -> b 1 1 s")
        if causal:
            t, s = q.shape[-2], k.shape[-2]
            q_idx = torch.arange(s - t, s, device=x.device)[:, None]
            before = torch.arange(s, device=x.device)[None, :] <= q_idx
            mask = before if mask is None else mask & before
        if allowed is not None:
            mask = allowed if mask is None else mask & allowed
        out = F.scaled_dot_product_attention(q, k, v, attn_mask=mask, dropout_p=self.dropout if self.training else 0.0)
        return self.to_out(rearrange(out, "b h t d -> b t (h d)"))
