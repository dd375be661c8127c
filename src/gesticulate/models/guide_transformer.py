"""Guide-pose transformer P (paper §3.2, Fig. 4b, appendix B.3).

Autoregressive over the RVQ tokens of the 1 fps guide poses, flattened time-major
([k0 l0, k0 l1, k0 l2, k0 l3, k1 l0, ...]): causal self-attention over the tokens so far,
non-causal cross-attention to the WHOLE clip's audio, and FiLM from the clip's mean audio
embedding (no diffusion step here). Nucleus (top-p) sampling is the user's diversity knob.

Beyond the official code: one embedding table per residual level plus a level embedding of the
token being predicted (the official shares one table across levels); cross-attention queries sit
at the frame of the keyframe they predict, so audio and tokens share a time line; a KV cache makes
sampling K keyframes cost one audio encoding and one token step per token (the official re-runs
the audio stack and the whole prefix for each of its 80 tokens); sampling can continue a given
token prefix, and optionally apply classifier-free guidance to the logits; a person-conditioned
model (num_people > 0) adds who moves to its FiLM vector, in both passes of guidance; an audio lookahead L
(config.audio_lookahead) makes the audio causal: each keyframe hears the audio up to its own frame + L, its FiLM vector
the running mean to there (so a stream's first windows sample as offline ones; it samples further from the data).

Also beyond the paper, GuideTransformerConfig.order "masked" (MaskGIT, Chang et al. 2022): the same network
with bidirectional self-attention, trained to fill in a cosine-scheduled share of hidden tokens, and sampled in
decode_steps passes over the whole window, each keeping its most confident draws: no draw feeds a long chain
of later ones, as the causal model's do (whose errors compound). For the small preset it samples further from
the data all the same (docs/models.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import torch
import torch.nn.functional as F
from einops import rearrange, repeat
from rotary_embedding_torch import RotaryEmbedding
from torch import Tensor, nn

from gesticulate.models.attention import LayerCache, rotary_freqs
from gesticulate.models.audio_encoder import build_audio_encoder
from gesticulate.models.config import GuideTransformerConfig, attention_rate
from gesticulate.models.draws import rand, randint
from gesticulate.models.film_transformer import CrossInput, FiLMDecoderLayer, PersonEmbedding, person_vector
from gesticulate.models.guidance import combine
from gesticulate.models.losses import masked_mean


def nucleus_sample(logits: Tensor, top_p: float = 0.94, temperature: float = 1.0,
                   generator: torch.Generator | None = None) -> Tensor:
    """Sample (B,) token ids from (B, C) logits among the smallest set of tokens whose probability
    reaches top_p (the most likely token is always kept). top_p -> 0 or temperature 0 is argmax."""
    if temperature <= 0 or top_p <= 0:
        return logits.argmax(-1)
    probs = torch.softmax(logits.float() / temperature, dim=-1)
    sorted_p, order = probs.sort(dim=-1, descending=True, stable=True)
    before = sorted_p.cumsum(-1) - sorted_p  # probability mass strictly ahead of each token
    keep = before < top_p
    keep[..., 0] = True
    sorted_p = torch.where(keep, sorted_p, torch.zeros_like(sorted_p))
    cdf = (sorted_p / sorted_p.sum(-1, keepdim=True)).cumsum(-1)
    # inverse-CDF draw: one uniform per row from `generator`, on whatever device it lives
    u = rand((logits.shape[0], 1), generator, logits.device)
    choice = torch.searchsorted(cdf, u * cdf[:, -1:], right=True)
    choice = torch.minimum(choice, keep.sum(-1, keepdim=True) - 1)  # never past the nucleus
    return order.gather(-1, choice)[..., 0]


ORDERS = ("causal", "masked")


def running_mean(x: Tensor, mask: Tensor | None = None) -> Tensor:
    """(B, T, D) -> (B, T, D): row t the mean of the valid rows of x up to t (a row before any valid one: zeros)."""
    w = torch.ones(x.shape[:2], dtype=x.dtype, device=x.device) if mask is None else mask.to(x.dtype)
    return (x * w[..., None]).cumsum(1) / w.cumsum(1).clamp_min(1.0)[..., None]


@dataclass
class AudioContext:
    memory: Tensor  # (B, T, dim)
    mask: Tensor | None  # (B, T)
    # (B, dim): the FiLM vector (+ who moves, for a person-conditioned model); with an audio lookahead (B, T, dim), row
    # t the FiLM vector of the audio up to frame t
    pooled: Tensor

    def cat(self, other: "AudioContext") -> "AudioContext":
        mask = None if self.mask is None else torch.cat([self.mask, other.mask])
        return AudioContext(torch.cat([self.memory, other.memory]), mask, torch.cat([self.pooled, other.pooled]))


@dataclass
class GuideState:
    """Incremental decoding state: the audio context and each layer's KV cache."""

    audio: AudioContext
    caches: list[LayerCache]
    length: int = 0  # input positions fed so far (position 0 is the start token)


class GuideTransformer(nn.Module):
    def __init__(self, config: GuideTransformerConfig):
        super().__init__()
        q, c, d = config.num_quantizers, config.codebook_size, config.dim
        if config.order not in ORDERS:
            raise ValueError(f"unknown guide order {config.order!r}; choose from {ORDERS}")
        self.masked = config.order == "masked"
        if config.audio_lookahead is not None and (config.audio_lookahead < 0 or self.masked):
            raise ValueError(f"audio_lookahead={config.audio_lookahead}: give None (the whole window) or 0 or more "
                             "frames, for a causal guide (a masked one's later tokens would tell its earlier ones)")
        self.lookahead = config.audio_lookahead
        self.audio_encoder = build_audio_encoder(replace(config.audio, causal=True) if self.lookahead is not None
                                                 else config.audio)
        self.config = replace(config, audio=self.audio_encoder.config)
        self.input_kind = self.audio_encoder.input_kind
        self.start_token = q * c  # causal: the start token; masked: the hidden token (its level embedding added)
        self.token_embedding = nn.Embedding(q * c + 1, d)  # level l code i -> row l * C + i; last row: start
        self.level_embedding = nn.Embedding(q, d)  # the level of the token being predicted
        self.audio_proj = nn.Linear(self.audio_encoder.dim, d)
        self.memory_norm = nn.LayerNorm(d)
        self.audio_pool = nn.Sequential(nn.LayerNorm(d), nn.Linear(d, d), nn.SiLU(), nn.Linear(d, d))
        self.null_memory = nn.Parameter(torch.randn(d) * 0.02)
        self.null_pooled = nn.Parameter(torch.zeros(d))
        self.rotary = RotaryEmbedding(d // config.heads)
        self.layers = nn.ModuleList([
            FiLMDecoderLayer(d, config.heads, config.ff_dim, config.dropout, attention_dropout=attention_rate(config),
                             cross_attend=True, causal=not self.masked)
            for _ in range(config.depth)
        ])
        self.out_norm = nn.LayerNorm(d)
        self.to_logits = nn.Linear(d, q * c)  # one head per level, picked by the target level
        # last, and only when asked for: a person-free model has exactly the parameters (and init draws) it had
        self.person_embedding = PersonEmbedding(config.num_people, d) if config.num_people > 0 else None

    # --- pieces --------------------------------------------------------------------------------

    def encode_audio(self, audio: Tensor, num_frames: int | None = None, mask: Tensor | None = None,
                     cond_drop: Tensor | None = None, person: Tensor | None = None) -> AudioContext:
        """The clip's audio as cross-attention memory + pooled FiLM vector; dropped samples get nulls (and keep the
        person (B,) of a person-conditioned model)."""
        return self._context(self.audio_encoder(audio, num_frames, mask), mask, cond_drop, person)

    def _context(self, h: Tensor, mask: Tensor | None, cond_drop: Tensor | None,
                 person: Tensor | None = None) -> AudioContext:
        b, frames, _ = h.shape
        drop = torch.zeros(b, dtype=torch.bool, device=h.device) if cond_drop is None else cond_drop.bool()
        memory = self.memory_norm(self.audio_proj(h))
        mean = masked_mean(memory, mask) if self.lookahead is None else running_mean(memory, mask)  # (B[, T], dim)
        per_sample = (b, *(1,) * (mean.dim() - 1))  # broadcasts a (B,) or (B, dim) over mean's shape
        pooled = torch.where(drop.reshape(per_sample), self.null_pooled.expand_as(mean), self.audio_pool(mean))
        memory = torch.where(drop[:, None, None], self.null_memory.expand(b, frames, -1), memory)
        who = person_vector(self.person_embedding, person, b)
        return AudioContext(memory, mask, pooled if who is None else pooled + who.reshape(*per_sample[:-1], -1))

    def _input_ids(self, codes: Tensor, first_token: int) -> Tensor:
        """Flat codes (B, n) of tokens first_token ... -> embedding rows (offset by their level)."""
        q, c = self.config.num_quantizers, self.config.codebook_size
        levels = (torch.arange(codes.shape[1], device=codes.device) + first_token) % q
        return codes.long() + levels * c

    def _run(self, ids: Tensor, start: int, audio: AudioContext, caches: list[LayerCache] | None) -> Tensor:
        """Input rows (B, L) at positions start ... start + L - 1 -> logits (B, L, C) of the tokens they predict."""
        q, c, stride = self.config.num_quantizers, self.config.codebook_size, self.config.guide_stride
        positions = torch.arange(start, start + ids.shape[1], device=ids.device)
        levels = positions % q
        x = self.token_embedding(ids) + self.level_embedding(levels)
        self_freqs = rotary_freqs(self.rotary, positions)
        query_frames = (positions // q) * stride  # the frame of the keyframe being predicted
        memory_frames = torch.arange(audio.memory.shape[1], device=ids.device)
        film, allowed = audio.pooled, None
        if self.lookahead is not None:  # each token hears the audio up to its keyframe's frame + the lookahead
            heard = (query_frames + self.lookahead).clamp(max=audio.memory.shape[1] - 1)
            film, allowed = audio.pooled[:, heard], memory_frames[None, :] <= heard[:, None]
        cross = CrossInput(audio.memory, rotary_freqs(self.rotary, query_frames),
                           rotary_freqs(self.rotary, memory_frames), audio.mask, allowed)
        for i, layer in enumerate(self.layers):
            x = layer(x, film, freqs=self_freqs, cross=cross, cache=None if caches is None else caches[i])
        logits = rearrange(self.to_logits(self.out_norm(x)), "b l (q c) -> b l q c", q=q)
        return logits.gather(2, repeat(levels, "l -> b l 1 c", b=ids.shape[0], c=c))[:, :, 0]

    # --- training ------------------------------------------------------------------------------

    def forward(self, codes: Tensor, audio: Tensor, num_frames: int | None = None, mask: Tensor | None = None,
                cond_drop: Tensor | None = None, person: Tensor | None = None) -> Tensor:
        """Teacher forcing (a causal model): flat codes (B, S) -> logits (B, S + 1, C); logits[:, s] predicts token
        s."""
        if self.masked:
            raise ValueError("a masked guide transformer has no teacher forcing: it sees the tokens both ways")
        ctx = self.encode_audio(audio, num_frames, mask, cond_drop, person)
        return self._run(self._start_and(codes), 0, ctx, None)

    def _start_and(self, codes: Tensor) -> Tensor:
        """Input rows of the start token followed by flat codes (B, S)."""
        start = torch.full((codes.shape[0], 1), self.start_token, dtype=torch.long, device=codes.device)
        return torch.cat([start, self._input_ids(codes, 0)], dim=1)

    def _exposed(self, codes: Tensor, ctx: AudioContext, generator: torch.Generator | None) -> Tensor:
        """The flat input codes (B, S) with some replaced, as sampling will feed them: own_token_rate of them by
        what the model samples there given the true ones before (one pass without gradients), random_token_rate by
        random codes of their level (own_token_rate and random_token_rate 0: the codes as they are)."""
        cfg = self.config
        if not (self.training and (cfg.own_token_rate or cfg.random_token_rate)):
            return codes
        u = rand(tuple(codes.shape), generator, codes.device)
        out = torch.where(u < cfg.random_token_rate, randint(cfg.codebook_size, tuple(codes.shape), generator,
                                                              codes.device), codes)
        if cfg.own_token_rate:
            with torch.no_grad():
                logits = self._run(self._start_and(codes), 0, ctx, None)[:, :-1]
                own = nucleus_sample(logits.reshape(-1, logits.shape[-1]), generator=generator).reshape(codes.shape)
            out = torch.where(u >= 1 - cfg.own_token_rate, own, out)
        return out

    def _hide(self, codes: Tensor, hidden: Tensor) -> Tensor:
        """A masked model's input rows of flat codes (B, S), the hidden token where `hidden` (B, S)."""
        return torch.where(hidden, self.start_token, self._input_ids(codes, 0))

    @staticmethod
    def _hidden(shape: tuple[int, int], generator: torch.Generator | None, device: torch.device) -> Tensor:
        """(B, S) which tokens a masked model's training hides: a share cos(pi/2 u), u uniform, of each row (at
        least one token), at random places (MaskGIT's schedule)."""
        b, s = shape
        count = torch.ceil(torch.cos(math.pi / 2 * rand((b, 1), generator, device)) * s).clamp_min(1)
        rank = rand((b, s), generator, device).argsort(-1).argsort(-1)
        return rank < count

    def training_loss(self, tokens: Tensor, audio: Tensor, num_frames: int | None = None, mask: Tensor | None = None,
                      keyframe_mask: Tensor | None = None, generator: torch.Generator | None = None,
                      person: Tensor | None = None) -> dict[str, Tensor]:
        """tokens (B, K, Q) from GuidePoseVQ.encode; cross-entropy with label smoothing over valid keyframes;
        person (B,) who moves (person-conditioned models).

        The audio is dropped (null memory) for cond_drop_prob of the samples, as in the official
        training, which also lets sampling use classifier-free guidance on the logits.
        """
        b, k, q = tokens.shape
        flat = rearrange(tokens, "b k q -> b (k q)")
        drop = rand((b,), generator, tokens.device) < self.config.cond_drop_prob
        ctx = self.encode_audio(audio, num_frames, mask, drop, person)
        hidden = self._hidden(flat.shape, generator, flat.device) if self.masked else None
        if hidden is not None:  # logits[:, s] predict token s from the tokens left visible
            inputs = self._hide(flat, hidden)
        else:
            inputs = self._start_and(self._exposed(flat[:, :-1], ctx, generator))
        logits = self._run(inputs, 0, ctx, None)
        ce = F.cross_entropy(rearrange(logits, "b s c -> b c s"), flat.long(), reduction="none",
                             label_smoothing=self.config.label_smoothing)
        if keyframe_mask is None and mask is not None:
            keyframe_mask = mask[:, :: self.config.guide_stride][:, :k]
        w = torch.ones_like(ce) if keyframe_mask is None else repeat(keyframe_mask.to(ce.dtype), "b k -> b (k q)", q=q)
        if hidden is not None:
            w = w * hidden  # a masked model is scored on the tokens it did not see
        mean = lambda x: (x * w).sum() / w.sum().clamp_min(1.0)  # noqa: E731 - over valid tokens
        with torch.no_grad():  # the figures to hold against chance (ln C): plain cross-entropy, per residual level too
            plain = F.cross_entropy(rearrange(logits, "b s c -> b c s"), flat.long(), reduction="none")
            hit = (logits.argmax(-1) == flat).to(ce.dtype)
            levels = {f"ce_level{i}": (plain * w).reshape(b, k, q)[..., i].sum() / w.reshape(b, k, q)[..., i].sum()
                      .clamp_min(1.0) for i in range(q)}
        return {"loss": mean(ce), "ce": mean(plain), "accuracy": mean(hit), **levels}

    # --- sampling ------------------------------------------------------------------------------

    def init_state(self, audio: Tensor, num_frames: int | None = None, mask: Tensor | None = None,
                   cond_drop: Tensor | None = None, person: Tensor | None = None) -> GuideState:
        """Encode the audio once; the returned state is fed tokens with step()."""
        ctx = self.encode_audio(audio, num_frames, mask, cond_drop, person)
        return GuideState(ctx, [LayerCache() for _ in self.layers])

    def step(self, state: GuideState, codes: Tensor | None = None) -> Tensor:
        """Feed the next tokens (B, n) flat codes (the start token is fed first, automatically).

        Returns logits (B, L, C) for the newly fed positions; the last row predicts the next token.
        """
        b = state.audio.memory.shape[0]
        device = state.audio.memory.device
        parts = []
        if state.length == 0:
            parts.append(torch.full((b, 1), self.start_token, dtype=torch.long, device=device))
        if codes is not None and codes.shape[1]:
            parts.append(self._input_ids(codes.to(device), max(state.length - 1, 0)))
        if not parts:
            raise ValueError("nothing to feed")
        ids = torch.cat(parts, dim=1)
        logits = self._run(ids, state.length, state.audio, state.caches)
        state.length += ids.shape[1]
        return logits

    @torch.no_grad()
    def sample(self, audio: Tensor, num_keyframes: int | None = None, *, num_frames: int | None = None,
               mask: Tensor | None = None, top_p: float = 0.94, temperature: float = 1.0,
               generator: torch.Generator | None = None, prefix: Tensor | None = None,
               guidance_scale: float = 1.0, person: Tensor | None = None) -> Tensor:
        """Guide-pose tokens (B, K, Q) for the audio; K defaults to ceil(T / guide_stride); person (B,): who moves
        (person-conditioned models; both passes of guidance keep it).

        prefix (B, P, Q): tokens of the first P keyframes, kept as they are (continuing the
        previous window of long audio). guidance_scale != 1 applies classifier-free guidance to
        the logits, cond and null audio in one batch (the official sampler has no guidance).
        """
        q = self.config.num_quantizers
        was_training = self.training
        self.eval()
        try:
            guided = guidance_scale != 1.0
            b = audio.shape[0]
            h = self.audio_encoder(audio, num_frames, mask)  # once per clip
            ctx = self._context(h, mask, None, person)
            k = num_keyframes if num_keyframes is not None else -(-h.shape[1] // self.config.guide_stride)
            if guided:
                ctx = ctx.cat(self._context(h, mask, torch.ones(b, dtype=torch.bool, device=h.device), person))
            known = torch.zeros(b, 0, dtype=torch.long, device=audio.device)
            if prefix is not None:
                known = rearrange(prefix.to(audio.device).long(), "b p q -> b (p q)")[:, : k * q]
            total = k * q
            if self.masked:
                sample = self._fill_in(ctx, known, total, guidance_scale, top_p, temperature, generator)
                return rearrange(sample, "b (k q) -> b k q", q=q)
            state = GuideState(ctx, [LayerCache() for _ in self.layers])
            tokens = [known]
            feed = known
            for j in range(known.shape[1], total):
                logits = self.step(state, torch.cat([feed, feed]) if guided else feed)[:, -1]
                if guided:
                    logits = combine(*logits.chunk(2), guidance_scale)
                feed = nucleus_sample(logits, top_p, temperature, generator)[:, None]
                tokens.append(feed)
            return rearrange(torch.cat(tokens, dim=1), "b (k q) -> b k q", q=q)
        finally:
            self.train(was_training)

    def _fill_in(self, ctx: AudioContext, known: Tensor, total: int, guidance_scale: float, top_p: float,
                 temperature: float, generator: torch.Generator | None) -> Tensor:
        """A masked model's flat tokens (B, total) after the known ones (B, P): decode_steps passes, each drawing every
        hidden token and keeping the most confident draws, so that a share cos(pi/2 t / steps) stays hidden after
        pass t (MaskGIT's decoding; the confidence of a draw is its log-probability plus fading Gumbel noise)."""
        cfg = self.config
        b, given = known.shape
        codes = torch.cat([known, known.new_zeros(b, total - given)], dim=1)
        hidden = (torch.arange(total, device=codes.device) >= given).expand(b, -1)
        guided = guidance_scale != 1.0
        for t in range(1, cfg.decode_steps + 1):
            inputs = self._hide(codes, hidden)
            logits = self._run(torch.cat([inputs, inputs]) if guided else inputs, 0, ctx, None)
            if guided:
                logits = combine(*logits.chunk(2), guidance_scale)
            drawn = nucleus_sample(logits.reshape(b * total, -1), top_p, temperature, generator).reshape(b, total)
            confidence = logits.float().log_softmax(-1).gather(-1, drawn[..., None])[..., 0]
            u = rand((b, total), generator, codes.device).clamp(1e-9, 1 - 1e-9)
            confidence = confidence - cfg.confidence_noise * (1 - t / cfg.decode_steps) * torch.log(-torch.log(u))
            stay_hidden = math.floor((total - given) * math.cos(math.pi / 2 * t / cfg.decode_steps))
            rank = torch.where(hidden, -confidence, -math.inf).argsort(-1).argsort(-1)  # the known ones rank first
            reveal = hidden & (rank < total - stay_hidden)
            codes = torch.where(reveal, drawn, codes)
            hidden = hidden & ~reveal
        return codes
