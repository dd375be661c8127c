"""The FiLM transformer (paper Fig. 4a/4c): the x0 denoiser of both the face and body models.

Motion tokens (one per frame) go through pre-LN decoder layers: rotary self-attention,
cross-attention to the conditioning (audio, + lip regressor for the face), optionally a second
cross-attention to the guide poses (body), and a feed-forward, each sub-block modulated by FiLM
of the diffusion timestep (+ the clip's pooled conditioning, + who moves for a person-conditioned
model). Classifier-free guidance: dropped samples see one learned null vector broadcast over time,
never a fixed-length null table, so any clip length works; the person is never dropped.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from rotary_embedding_torch import RotaryEmbedding
from torch import Tensor, nn

from gesticulate.models.attention import Attention, LayerCache, rotary_freqs
from gesticulate.models.config import FiLMTransformerConfig, attention_rate
from gesticulate.models.losses import masked_mean
from gesticulate.models.transformer import Encoder, FeedForward


class SinusoidalEmbedding(nn.Module):
    def __init__(self, dim: int):
        super().__init__()
        half = dim // 2
        self.register_buffer("freqs", torch.exp(-math.log(10_000.0) * torch.arange(half) / max(half - 1, 1)), persistent=False)

    def forward(self, t: Tensor) -> Tensor:
        angles = t.float()[:, None] * self.freqs[None]
        return torch.cat([angles.sin(), angles.cos()], dim=-1)


class TimestepEmbedding(nn.Sequential):
    """Integer diffusion step (0 ... 999) -> (B, dim)."""

    def __init__(self, dim: int):
        super().__init__(SinusoidalEmbedding(dim), nn.Linear(dim, 4 * dim), nn.Mish(), nn.Linear(4 * dim, dim))


class FiLM(nn.Module):
    """(1 + scale) * h + shift, scale and shift from the conditioning vector (B, D), or one per token (B, T, D);
    starts as identity."""

    def __init__(self, dim: int):
        super().__init__()
        self.to_scale_shift = nn.Sequential(nn.Mish(), nn.Linear(dim, 2 * dim))
        nn.init.zeros_(self.to_scale_shift[1].weight)
        nn.init.zeros_(self.to_scale_shift[1].bias)

    def forward(self, h: Tensor, film: Tensor) -> Tensor:
        scale, shift = self.to_scale_shift(film if film.dim() == 3 else film[:, None]).chunk(2, dim=-1)
        return h * (1 + scale) + shift


class PersonEmbedding(nn.Embedding):
    """Who moves (beyond the paper, which trains one model per person): a learned vector per person, added to
    the FiLM vector of every layer. Guidance drops the audio, never the person: both passes are that person."""

    def __init__(self, num_people: int, dim: int):
        super().__init__(num_people, dim)
        nn.init.normal_(self.weight, std=0.02)  # small, like the null vectors: the FiLM gates learn to read it

    def forward(self, person: Tensor) -> Tensor:
        """(B,) long indices -> (B, dim)."""
        if person.dtype not in (torch.int32, torch.int64) or person.dim() != 1:
            raise ValueError(f"person must be (B,) integer indices, got {tuple(person.shape)} {person.dtype}")
        if len(person) and (int(person.min()) < 0 or int(person.max()) >= self.num_embeddings):
            raise ValueError(f"person index out of range: this model knows {self.num_embeddings} people "
                             f"(0 ... {self.num_embeddings - 1})")
        return super().forward(person)


def person_vector(embedding: PersonEmbedding | None, person: Tensor | None, batch: int | None) -> Tensor | None:
    """(B, dim) embedding of `person` for a person-conditioned model; None for one that is not. A clear error when
    a person-conditioned model is given no person, or a person-free one is given one."""
    if embedding is None:
        if person is not None:
            raise ValueError("this model is not person-conditioned (num_people = 0): pass person=None")
        return None
    if person is None:
        raise ValueError(f"this model is person-conditioned ({embedding.num_embeddings} people): "
                         "pass person, (B,) indices of who moves")
    if batch is not None and len(person) != batch:
        raise ValueError(f"person holds {len(person)} indices for a batch of {batch}")
    return embedding(person)


@dataclass
class CrossInput:
    """A sequence to cross-attend: tokens (B, S, D), rotary angles of queries and keys, key mask, and (T, S) the keys
    each query may attend (None: all)."""

    memory: Tensor
    q_freqs: Tensor | None = None
    k_freqs: Tensor | None = None
    mask: Tensor | None = None
    allowed: Tensor | None = None


class FiLMDecoderLayer(nn.Module):
    """x += FiLM(SelfAttn(LN x)); x += FiLM(CrossAttn(LN x, memory)); [x += FiLM(CrossAttn(LN x, guide))]; x += FiLM(FF(LN x))."""

    def __init__(self, dim: int, heads: int, ff_dim: int, dropout: float = 0.0, *, attention_dropout: float = 0.0,
                 cross_attend: bool = True, guide_attend: bool = False, causal: bool = False):
        super().__init__()
        self.causal = causal
        rate = attention_dropout
        self.norm_self, self.self_attn, self.film_self = nn.LayerNorm(dim), Attention(dim, heads, dropout=rate), FiLM(dim)
        self.cross_attn = Attention(dim, heads, dropout=rate) if cross_attend else None
        if cross_attend:
            self.norm_cross, self.film_cross = nn.LayerNorm(dim), FiLM(dim)
        self.guide_attn = Attention(dim, heads, dropout=rate) if guide_attend else None
        if guide_attend:
            self.norm_guide, self.film_guide = nn.LayerNorm(dim), FiLM(dim)
        self.norm_ff, self.ff, self.film_ff = nn.LayerNorm(dim), FeedForward(dim, ff_dim, dropout), FiLM(dim)
        self.drop = nn.Dropout(dropout)

    def _cross(self, attn: Attention, x: Tensor, inp: CrossInput, cache: LayerCache | None, slot: str) -> Tensor:
        kv = getattr(cache, slot) if cache is not None else None
        if kv is None:
            kv = attn.project_kv(inp.memory, inp.k_freqs)
            if cache is not None:
                setattr(cache, slot, kv)
        return attn(x, q_freqs=inp.q_freqs, kv=kv, key_mask=inp.mask, allowed=inp.allowed)

    def forward(self, x: Tensor, film: Tensor, *, freqs: Tensor | None = None, mask: Tensor | None = None,
                cross: CrossInput | None = None, guide: CrossInput | None = None, cache: LayerCache | None = None) -> Tensor:
        """x (B, T, D), film (B, D) or (B, T, D); mask (B, T) valid keys for self-attention.

        cache: the memory/guide K/V are computed once and reused (across sampling steps or
        tokens); cache.self_attn, when set, makes self-attention incremental (guide sampling).
        """
        self_cache = cache.self_attn if cache is not None else None
        h = self.self_attn(self.norm_self(x), q_freqs=freqs, k_freqs=freqs, key_mask=mask, causal=self.causal, cache=self_cache)
        x = x + self.drop(self.film_self(h, film))
        if self.cross_attn is not None and cross is not None:
            h = self._cross(self.cross_attn, self.norm_cross(x), cross, cache, "memory_kv")
            x = x + self.drop(self.film_cross(h, film))
        if self.guide_attn is not None and guide is not None:
            h = self._cross(self.guide_attn, self.norm_guide(x), guide, cache, "guide_kv")
            x = x + self.drop(self.film_guide(h, film))
        return x + self.film_ff(self.ff(self.norm_ff(x)), film)


def _cat(a: Tensor | None, b: Tensor | None) -> Tensor | None:
    if a is None and b is None:
        return None
    if a is None or b is None:
        raise ValueError("cannot batch conditionings of different structure")
    return torch.cat([a, b])


@dataclass
class Conditioning:
    """Encoded conditioning of a batch of clips: computed once per clip, reused at every step."""

    memory: Tensor | None = None  # (B, L, D) audio (+ lip) tokens on the motion time line
    memory_mask: Tensor | None = None  # (B, L)
    pooled: Tensor | None = None  # (B, D) added to the FiLM vector
    guide: Tensor | None = None  # (B, K, D) guide-pose tokens
    guide_positions: Tensor | None = None  # (K,) their frame indices
    guide_mask: Tensor | None = None  # (B, K)
    person: Tensor | None = None  # (B, D) who moves, added to the FiLM vector (kept when the rest is dropped)
    track: Tensor | None = None  # (B, T, D) the guide poses interpolated to every frame, added to the input

    def cat(self, other: "Conditioning") -> "Conditioning":
        """Batch two conditionings (e.g. conditional + null for one guided forward)."""
        if self.guide_positions is not None and other.guide_positions is not None:
            if not torch.equal(self.guide_positions, other.guide_positions):
                raise ValueError("guide positions differ")
        return Conditioning(_cat(self.memory, other.memory), _cat(self.memory_mask, other.memory_mask),
                            _cat(self.pooled, other.pooled), _cat(self.guide, other.guide),
                            self.guide_positions, _cat(self.guide_mask, other.guide_mask),
                            _cat(self.person, other.person), _cat(self.track, other.track))


class FiLMTransformer(nn.Module):
    def __init__(self, config: FiLMTransformerConfig, motion_dim: int, cond_dim: int | None = None,
                 guide_dim: int | None = None, num_people: int = 0, guide_track: bool = False):
        super().__init__()
        d, heads = config.dim, config.heads
        self.config, self.motion_dim, self.cond_dim, self.guide_dim = config, motion_dim, cond_dim, guide_dim
        self.input_proj = nn.Linear(motion_dim, d)
        self.time_embed = TimestepEmbedding(d)
        self.rotary = RotaryEmbedding(d // heads)
        if cond_dim:
            self.cond_proj = nn.Linear(cond_dim, d)
            self.cond_encoder = Encoder(d, config.cond_encoder_depth, heads, config.ff_dim, config.dropout,
                                       attention_rate(config))
            self.cond_norm = nn.LayerNorm(d)
            self.cond_pool = nn.Sequential(nn.LayerNorm(d), nn.Linear(d, d), nn.SiLU(), nn.Linear(d, d))
            self.null_cond = nn.Parameter(torch.randn(d) * 0.02)
            self.null_pooled = nn.Parameter(torch.zeros(d))
        if guide_dim:
            self.guide_proj = nn.Linear(guide_dim, d)
            self.guide_norm = nn.LayerNorm(d)
            self.null_guide = nn.Parameter(torch.randn(d) * 0.02)
        self.layers = nn.ModuleList([
            FiLMDecoderLayer(d, heads, config.ff_dim, config.dropout, attention_dropout=attention_rate(config),
                             cross_attend=bool(cond_dim), guide_attend=bool(guide_dim))
            for _ in range(config.depth)
        ])
        self.out_norm = nn.LayerNorm(d)
        self.output_proj = nn.Linear(d, motion_dim)
        nn.init.zeros_(self.output_proj.weight)  # first prediction: the (normalised) mean motion
        nn.init.zeros_(self.output_proj.bias)
        # last, and only when asked for: a person-free model has exactly the parameters (and init draws) it had
        self.person_embedding = PersonEmbedding(num_people, d) if num_people > 0 else None
        if guide_track and not guide_dim:
            raise ValueError("a guide track needs guide poses (guide_dim)")
        self.track_proj = nn.Linear(guide_dim, d) if guide_track else None
        self.null_track = nn.Parameter(torch.zeros(d)) if guide_track else None

    def encode_condition(self, cond: Tensor | None = None, cond_mask: Tensor | None = None, cond_drop: Tensor | None = None,
                         guide: Tensor | None = None, guide_positions: Tensor | None = None,
                         guide_mask: Tensor | None = None, guide_drop: Tensor | None = None,
                         person: Tensor | None = None, batch: int | None = None,
                         guide_track: Tensor | None = None) -> Conditioning:
        """cond (B, L, cond_dim) on the motion frames; guide (B, K, guide_dim) at `guide_positions` (K,) frames;
        person (B,) indices of who moves (person-conditioned models only; `batch`: B when neither cond nor guide
        says it); guide_track (B, T, guide_dim) the guide poses on every frame (models built with guide_track).

        cond_drop / guide_drop (B,) bool: those samples get the learned null vector instead (never the person).
        """
        out = Conditioning()
        if self.person_embedding is not None or person is not None:
            ref = cond if cond is not None else guide
            b = ref.shape[0] if ref is not None else batch
            out.person = person_vector(self.person_embedding, person, b)
        if self.cond_dim:
            if cond is None:
                raise ValueError("this model is conditioned: pass cond")
            b, length, _ = cond.shape
            drop = torch.zeros(b, dtype=torch.bool, device=cond.device) if cond_drop is None else cond_drop.bool()
            null_memory = self.null_cond.expand(b, length, -1)
            null_pooled = self.null_pooled.expand(b, -1)
            if drop.all():  # nothing to encode (the unconditional half of guidance)
                memory, pooled = null_memory, null_pooled
            else:
                memory = self.cond_norm(self.cond_encoder(self.cond_proj(cond), cond_mask))
                pooled = torch.where(drop[:, None], null_pooled, self.cond_pool(masked_mean(memory, cond_mask)))
                memory = torch.where(drop[:, None, None], null_memory, memory)
            out.memory, out.memory_mask, out.pooled = memory, cond_mask, pooled
        if self.guide_dim:
            if guide is None or guide_positions is None:
                raise ValueError("this model takes guide poses: pass guide and guide_positions")
            b = guide.shape[0]
            drop = torch.zeros(b, dtype=torch.bool, device=guide.device) if guide_drop is None else guide_drop.bool()
            tokens = self.guide_norm(self.guide_proj(guide))
            tokens = torch.where(drop[:, None, None], self.null_guide.expand_as(tokens), tokens)
            out.guide, out.guide_positions, out.guide_mask = tokens, guide_positions, guide_mask
            if self.track_proj is not None:
                if guide_track is None:
                    raise ValueError("this model takes the guide poses' track: pass guide_track")
                track = self.track_proj(guide_track)
                out.track = torch.where(drop[:, None, None], self.null_track.expand_as(track), track)
        return out

    def new_caches(self) -> list[LayerCache]:
        """Per-layer caches that keep the memory/guide K/V across the steps of one sampling run."""
        return [LayerCache(self_attn=None) for _ in self.layers]

    def forward(self, x_t: Tensor, t: Tensor, cond: Conditioning, mask: Tensor | None = None,
                caches: list[LayerCache] | None = None) -> Tensor:
        """x_t (B, T, motion_dim) noisy motion, t (B,) integer steps -> predicted x0 (B, T, motion_dim)."""
        frames = x_t.shape[1]
        x = self.input_proj(x_t)
        if cond.track is not None:
            x = x + cond.track
        film = self.time_embed(t)
        if cond.pooled is not None:
            film = film + cond.pooled
        if cond.person is not None:
            film = film + cond.person
        positions = torch.arange(frames, device=x.device)
        freqs = rotary_freqs(self.rotary, positions)
        cross = guide = None
        if self.cond_dim and cond.memory is not None:
            k_freqs = rotary_freqs(self.rotary, torch.arange(cond.memory.shape[1], device=x.device))
            cross = CrossInput(cond.memory, freqs, k_freqs, cond.memory_mask)
        if self.guide_dim and cond.guide is not None:
            guide = CrossInput(cond.guide, freqs, rotary_freqs(self.rotary, cond.guide_positions.to(x.device)), cond.guide_mask)
        for i, layer in enumerate(self.layers):
            x = layer(x, film, freqs=freqs, mask=mask, cross=cross, guide=guide, cache=None if caches is None else caches[i])
        return self.output_proj(self.out_norm(x))
