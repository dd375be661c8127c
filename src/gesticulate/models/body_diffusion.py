"""Body motion model J (paper §3.2, Fig. 4c): the face network plus a cross-attention to guide poses.

Guide poses P are body poses at 1 fps (frames 0, 30, 60, ...): ground truth at training, the
guide transformer's samples decoded by the RVQ-VAE at inference. They are a separate key
sequence whose rotary positions are their frame indices, so frame t "knows" how far it is
from each guide pose; any number of them works (the official code caps them at 20). With
config.guide_track (ours) they are also interpolated to every frame and added to its input, and with
config.guide_residual (ours) the diffusion runs on the motion minus that track.
Training loss = masked x0 MSE + lambda_vel (2.0) x velocity MSE.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import torch
from torch import Tensor

from gesticulate.models.audio_encoder import build_audio_encoder
from gesticulate.models.conditional_diffusion import ConditionalDiffusion
from gesticulate.models.config import BodyDiffusionConfig
from gesticulate.models.draws import rand, randint, randn
from gesticulate.models.film_transformer import Conditioning, FiLMTransformer


Reconstruct = Callable[[Tensor], Tensor]  # guide poses (B, K, D) -> the VQ-VAE's reconstruction of them


def num_guide_poses(num_frames: int, stride: int = 30) -> int:
    return -(-num_frames // stride)


def guide_positions(num_guide: int, stride: int = 30, device: torch.device | str | None = None) -> Tensor:
    """Frame index of each guide pose: 0, stride, 2 * stride, ..."""
    return torch.arange(num_guide, device=device) * stride


def guide_track(guide: Tensor, positions: Tensor, valid: Tensor | None, frames: int) -> Tensor:
    """Guide poses (B, K, D) at frames `positions` (K,) -> (B, frames, D): linear between the neighbouring
    keyframes that count (valid (B, K); None: all), held before the first and after the last; 0 (the
    normalised mean) for a clip with none."""
    b, k, _ = guide.shape
    t = torch.arange(frames, device=guide.device)
    pos = positions.to(guide.device)
    counts = torch.ones(b, k, dtype=torch.bool, device=guide.device) if valid is None else valid.bool()
    key = torch.arange(k, device=guide.device)
    prev = torch.where((pos <= t[:, None]) & counts[:, None], key, -1).amax(-1)  # (B, T): last key at or before t
    nxt = torch.where((pos >= t[:, None]) & counts[:, None], key, k).amin(-1)  # first key at or after t
    prev, nxt = torch.where(prev < 0, nxt, prev).clamp(0, k - 1), torch.where(nxt >= k, prev, nxt).clamp(0, k - 1)
    p0, p1 = pos[prev], pos[nxt]
    w = torch.where(p1 > p0, (t - p0) / (p1 - p0).clamp_min(1), torch.zeros_like(t, dtype=guide.dtype))
    pick = lambda i: torch.gather(guide, 1, i[..., None].expand(-1, -1, guide.shape[-1]))  # noqa: E731
    g0 = pick(prev)
    track = g0 + w[..., None].to(guide.dtype) * (pick(nxt) - g0)
    return torch.where(counts.any(1)[:, None, None], track, torch.zeros_like(track))


def extract_guide_poses(motion: Tensor, stride: int = 30, mask: Tensor | None = None) -> tuple[Tensor, Tensor | None]:
    """motion (B, T, C) -> guide poses (B, ceil(T / stride), C) and their validity (B, K) from `mask`."""
    poses = motion[:, ::stride]
    return poses, (None if mask is None else mask[:, ::stride])


class BodyDiffusion(ConditionalDiffusion):
    def __init__(self, config: BodyDiffusionConfig):
        super().__init__(config.diffusion, config.body_dim)
        self.audio_encoder = build_audio_encoder(config.audio) if config.use_audio else None
        if self.audio_encoder is not None:
            config = replace(config, audio=self.audio_encoder.config)
        self.config = config
        cond_dim = self.audio_encoder.dim if self.audio_encoder is not None else None
        guide_dim = config.body_dim if config.use_guide_poses else None
        self.denoiser = FiLMTransformer(config.denoiser, config.body_dim, cond_dim, guide_dim,
                                        num_people=config.num_people,
                                        guide_track=config.guide_track and config.use_guide_poses)

    @property
    def is_conditional(self) -> bool:
        return self.config.use_audio or self.config.use_guide_poses

    def condition_features(self, audio: Tensor | None, num_frames: int, mask: Tensor | None = None) -> Tensor | None:
        if self.audio_encoder is None:
            return None
        if audio is None:
            raise ValueError("this body model is conditioned on audio: pass audio")
        return self.audio_encoder(audio, num_frames, mask)

    @property
    def is_residual(self) -> bool:
        """Whether the diffusion runs on the motion minus the guide poses' track (config.guide_residual)."""
        c = self.config
        return c.guide_residual and c.guide_track and c.use_guide_poses

    def _guides(self, guide_poses: Tensor | None, num_frames: int, mask: Tensor | None,
                guide_mask: Tensor | None) -> tuple[Tensor | None, Tensor | None, Tensor | None]:
        """Guide poses -> their frame positions (K,), which count (B, K) and their track (B, T, D) (None where
        the model has no use for one)."""
        if not self.config.use_guide_poses:
            return None, guide_mask, None
        if guide_poses is None:
            raise ValueError("this body model is conditioned on guide poses: pass guide_poses")
        positions = guide_positions(guide_poses.shape[1], self.config.guide_stride, guide_poses.device)
        if guide_mask is None and mask is not None:
            guide_mask = mask[:, positions.clamp_max(mask.shape[1] - 1)] & (positions < mask.shape[1])
        track = guide_track(guide_poses, positions, guide_mask, num_frames) if self.config.guide_track else None
        return positions, guide_mask, track

    def _encode(self, feats: Tensor | None, guide_poses: Tensor | None, num_frames: int, mask: Tensor | None,
                cond_drop: Tensor | None, guide_drop: Tensor | None, guide_mask: Tensor | None,
                person: Tensor | None = None, batch: int | None = None) -> Conditioning:
        positions, guide_mask, track = self._guides(guide_poses, num_frames, mask, guide_mask)
        return self.denoiser.encode_condition(feats, mask, cond_drop, guide_poses, positions, guide_mask, guide_drop,
                                              person=person, batch=batch, guide_track=track)

    def encode_condition(self, audio: Tensor | None, guide_poses: Tensor | None, num_frames: int,
                         mask: Tensor | None = None, cond_drop: Tensor | None = None,
                         guide_drop: Tensor | None = None, guide_mask: Tensor | None = None,
                         person: Tensor | None = None, batch: int | None = None) -> Conditioning:
        """Audio -> memory tokens; guide poses (B, K, body_dim) at frames 0, stride, ... -> guide tokens;
        person (B,) -> who moves (person-conditioned models)."""
        return self._encode(self.condition_features(audio, num_frames, mask), guide_poses, num_frames, mask, cond_drop,
                            guide_drop, guide_mask, person, batch)

    def forward(self, x_t: Tensor, t: Tensor, audio: Tensor | None, guide_poses: Tensor | None,
                mask: Tensor | None = None, cond_drop: Tensor | None = None, guide_drop: Tensor | None = None,
                guide_mask: Tensor | None = None, person: Tensor | None = None) -> Tensor:
        """x_t (B, T, body_dim), t (B,) -> predicted clean body motion (B, T, body_dim); for a residual model
        both are the motion minus the guide poses' track."""
        cond = self.encode_condition(audio, guide_poses, x_t.shape[1], mask, cond_drop, guide_drop, guide_mask,
                                     person, x_t.shape[0])
        return self.denoiser(x_t, t, cond, mask)

    def training_guide_poses(self, body: Tensor, mask: Tensor | None = None, vq: Reconstruct | None = None,
                             generator: torch.Generator | None = None) -> tuple[Tensor, Tensor | None]:
        """Guide poses (B, K, body_dim) for training from the clip itself, and which of them count (B, K):
        the exact keyframes, or (config.guide_*) jittered, VQ-reconstructed, noised ones with some hidden."""
        c, (b, frames, _) = self.config, body.shape
        positions = guide_positions(num_guide_poses(frames, c.guide_stride), c.guide_stride, body.device)
        last = (mask.sum(1).long() - 1).clamp_min(0) if mask is not None else torch.full((b,), frames - 1)
        valid = positions[None] <= last.to(body.device)[:, None]
        frame = positions[None].expand(b, -1)
        if c.guide_jitter:
            shift = randint(2 * c.guide_jitter + 1, tuple(frame.shape), generator, body.device) - c.guide_jitter
            frame = torch.minimum((frame + shift).clamp_min(0), last.to(body.device)[:, None])
        guide = torch.gather(body, 1, frame[..., None].expand(-1, -1, body.shape[-1]))
        if c.guide_vq_prob and vq is not None:
            through = self.dropped(b, c.guide_vq_prob, body.device, generator)
            guide = torch.where(through[:, None, None], vq(guide), guide)
        if c.guide_noise:
            guide = guide + c.guide_noise * randn(tuple(guide.shape), generator, body.device, guide.dtype)
        if c.guide_keyframe_drop:
            valid = valid & (rand(tuple(valid.shape), generator, body.device) >= c.guide_keyframe_drop)
        return guide, valid if (mask is not None or c.guide_keyframe_drop) else None

    def training_guides(self, body: Tensor, mask: Tensor | None = None, vq: Reconstruct | None = None,
                        generator: torch.Generator | None = None) -> tuple[Tensor | None, Tensor | None]:
        """The guide poses a training window gives the model (none without config.use_guide_poses): its exact
        keyframes, or made like sampling's (config.guide_*: `training_guide_poses`), and which of them count."""
        if not self.config.use_guide_poses:
            return None, None
        if self.config.augments_guide_poses:
            return self.training_guide_poses(body, mask, vq, generator)
        return extract_guide_poses(body, self.config.guide_stride)[0], None

    def training_loss(self, body: Tensor, audio: Tensor | None, mask: Tensor | None = None,
                      guide_poses: Tensor | None = None, generator: torch.Generator | None = None,
                      vq: Reconstruct | None = None, person: Tensor | None = None) -> dict[str, Tensor]:
        """body (B, T, body_dim) normalised; mask (B, T) valid frames; guide poses default to the clip's own
        (`training_guide_poses`; vq: the trained VQ-VAE's reconstruction, for config.guide_vq_prob); person (B,)
        who moves (person-conditioned models; kept when audio and guide poses are dropped)."""
        b = body.shape[0]
        guide_mask = None
        if guide_poses is None:
            guide_poses, guide_mask = self.training_guides(body, mask, vq, generator)
        if self.is_residual:  # the same losses on motion and residual: the track cancels in both
            body = body - self._guides(guide_poses, body.shape[1], mask, guide_mask)[2]
        t, x_t = self.noised(body, generator)
        cond_drop = self.dropped(b, self.config.cond_drop_prob, body.device, generator)
        guide_drop = self.dropped(b, self.config.guide_drop_prob, body.device, generator)
        x0 = self(x_t, t, audio, guide_poses, mask, cond_drop, guide_drop, guide_mask, person)
        return self.x0_loss(x0, body, mask, self.config.lambda_vel)

    @torch.no_grad()
    def sample(self, audio: Tensor | None, num_frames: int, guide_poses: Tensor | None = None, *,
               batch_size: int | None = None, guidance_scale: float | Tensor = 1.0, sampler: str = "ddim",
               steps: int = 50, generator: torch.Generator | None = None, known: Tensor | None = None,
               known_mask: Tensor | None = None, mask: Tensor | None = None, person: Tensor | None = None) -> Tensor:
        """Body (B, T, body_dim), normalised. Guidance drops audio and guide poses together (README s = 2), never
        the person (B,) of a person-conditioned model: both passes are that person. A distilled body
        (config.few_step) samples as it was distilled to, in one conditional pass a step: guidance_scale, sampler and
        steps do not apply."""
        few, timesteps = self.config.few_step, None
        if few is not None:
            guidance_scale, sampler, timesteps = 1.0, "ddim", list(few.timesteps)
        ref = audio if audio is not None else guide_poses
        b = ref.shape[0] if ref is not None else (batch_size or 1)
        device = ref.device if ref is not None else self.denoiser.input_proj.weight.device
        with self.eval_mode():
            feats = self.condition_features(audio, num_frames, mask)  # once per clip, not per step
            def encode(drop: Tensor | None) -> Conditioning:
                return self._encode(feats, guide_poses, num_frames, mask, drop, drop, None, person, b)

            track = self._guides(guide_poses, num_frames, mask, None)[2] if self.is_residual else None
            if track is not None and known is not None:
                known = known - track
            out = self.guided_sample(encode, b, num_frames, device, guidance_scale=guidance_scale, sampler=sampler,
                                     steps=steps, generator=generator, known=known, known_mask=known_mask, mask=mask,
                                     timesteps=timesteps)
            return out if track is None else out + track
