"""Face motion model F (paper §3.1, Fig. 4a): x0-diffusion conditioned on audio + lip regressor.

The lip regressor is pretrained, then frozen inside this model and kept in eval mode (the
official code leaves its dropout on during diffusion training); its weights are saved with the
face model so a checkpoint is self-contained.
"""

from __future__ import annotations

from dataclasses import replace

import torch
from torch import Tensor

from gesticulate.models.audio_encoder import build_audio_encoder
from gesticulate.models.conditional_diffusion import ConditionalDiffusion
from gesticulate.models.config import FaceDiffusionConfig
from gesticulate.models.film_transformer import Conditioning, FiLMTransformer
from gesticulate.models.lip_regressor import LipRegressor


class FaceDiffusion(ConditionalDiffusion):
    def __init__(self, config: FaceDiffusionConfig, lip_regressor: LipRegressor | None = None):
        super().__init__(config.diffusion, config.face_dim)
        self.audio_encoder = build_audio_encoder(config.audio) if config.use_audio else None
        if self.audio_encoder is not None:
            config = replace(config, audio=self.audio_encoder.config)
        self.lip_regressor = None
        if config.use_lip_regressor:
            self.lip_regressor = lip_regressor if lip_regressor is not None else LipRegressor(config.lip)
            config = replace(config, lip=self.lip_regressor.config)
            self.lip_regressor.requires_grad_(False)
            self.lip_regressor.eval()
        kinds = {m.input_kind for m in (self.audio_encoder, self.lip_regressor) if m is not None}
        if len(kinds) > 1:
            raise ValueError("the audio encoder and the lip regressor must take the same audio input")
        cond_dim = 0
        if self.audio_encoder is not None:
            cond_dim += self.audio_encoder.dim
        if self.lip_regressor is not None:
            if config.lip_condition in ("keypoints", "both"):
                cond_dim += 3 * self.lip_regressor.config.num_keypoints
            if config.lip_condition in ("features", "both"):
                cond_dim += self.lip_regressor.feature_dim
        self.denoiser = FiLMTransformer(config.denoiser, config.face_dim, cond_dim or None,
                                        num_people=config.num_people)
        self.config = config

    @property
    def is_conditional(self) -> bool:
        return self.denoiser.cond_dim is not None

    def train(self, mode: bool = True) -> "FaceDiffusion":
        super().train(mode)
        if self.lip_regressor is not None:
            self.lip_regressor.eval()
        return self

    def condition_features(self, audio: Tensor | None, num_frames: int, mask: Tensor | None = None) -> Tensor | None:
        """(B, T, cond_dim): audio encoding, then lip keypoints (flattened) and lip features."""
        if not self.is_conditional:
            return None
        if audio is None:
            raise ValueError("this face model is conditioned on audio: pass audio")
        parts = []
        if self.audio_encoder is not None:
            parts.append(self.audio_encoder(audio, num_frames, mask))
        if self.lip_regressor is not None:
            with torch.no_grad():
                lips = self.lip_regressor(audio, num_frames, mask)
            if self.config.lip_condition in ("keypoints", "both"):
                parts.append(lips.keypoints.flatten(2))
            if self.config.lip_condition in ("features", "both"):
                parts.append(lips.features)
        return torch.cat(parts, dim=-1)

    def encode_condition(self, audio: Tensor | None, num_frames: int, mask: Tensor | None = None,
                         cond_drop: Tensor | None = None, person: Tensor | None = None,
                         batch: int | None = None) -> Conditioning:
        return self.denoiser.encode_condition(self.condition_features(audio, num_frames, mask), mask, cond_drop,
                                              person=person, batch=batch)

    def forward(self, x_t: Tensor, t: Tensor, audio: Tensor | None, mask: Tensor | None = None,
                cond_drop: Tensor | None = None, person: Tensor | None = None) -> Tensor:
        """x_t (B, T, face_dim), t (B,) -> predicted clean face (B, T, face_dim); person (B,): who moves
        (person-conditioned models)."""
        cond = self.encode_condition(audio, x_t.shape[1], mask, cond_drop, person, x_t.shape[0])
        return self.denoiser(x_t, t, cond, mask)

    @staticmethod
    def scored(face: Tensor, mask: Tensor | None, face_valid: Tensor | None) -> tuple[Tensor, Tensor]:
        """The frames a loss scores (B, T), inside the window and with a face, and the faces zeroed elsewhere."""
        loss_mask = torch.ones(face.shape[:2], dtype=torch.bool, device=face.device) if mask is None else mask.bool()
        if face_valid is not None:
            loss_mask = loss_mask & face_valid.bool()
        return torch.where(loss_mask[..., None], face, torch.zeros_like(face)), loss_mask  # missing frames: anything

    def training_loss(self, face: Tensor, audio: Tensor | None, mask: Tensor | None = None,
                      face_valid: Tensor | None = None, generator: torch.Generator | None = None,
                      person: Tensor | None = None) -> dict[str, Tensor]:
        """face (B, T, face_dim) normalised; mask (B, T) valid frames; face_valid (B, T) False where the face is
        missing; person (B,) who moves (person-conditioned models; kept when the audio is dropped).

        Loss = masked x0 MSE (+ lambda_vel x velocity loss); the audio (+ lips) are dropped
        for a cond_drop_prob share of the samples so the model also learns the unconditional
        x0 used by classifier-free guidance.
        """
        face, loss_mask = self.scored(face, mask, face_valid)
        t, x_t = self.noised(face, generator)
        drop = self.dropped(face.shape[0], self.config.cond_drop_prob, face.device, generator)
        return self.x0_loss(self(x_t, t, audio, mask, drop, person), face, loss_mask, self.config.lambda_vel)

    @torch.no_grad()
    def sample(self, audio: Tensor | None, num_frames: int, *, batch_size: int | None = None,
               guidance_scale: float | Tensor = 1.0, sampler: str = "ddim", steps: int = 50,
               generator: torch.Generator | None = None, known: Tensor | None = None,
               known_mask: Tensor | None = None, mask: Tensor | None = None, person: Tensor | None = None,
               spacing: float = 1.0) -> Tensor:
        """Face (B, T, face_dim) for the audio, normalised. README guidance for the face: 10.
        person (B,): who moves, in both passes of guidance (person-conditioned models); spacing: of the solver's
        timesteps (diffusion.solver_timesteps). A distilled face (config.few_step) samples as it was distilled to,
        in one conditional pass a step: guidance_scale, sampler, steps and spacing do not apply."""
        few, timesteps = self.config.few_step, None
        if few is not None:
            guidance_scale, sampler, timesteps = 1.0, "ddim", list(few.timesteps)
        if audio is not None:
            b, device = audio.shape[0], audio.device
        else:
            b, device = batch_size or 1, self.denoiser.input_proj.weight.device
        with self.eval_mode():
            feats = self.condition_features(audio, num_frames, mask)  # once per clip, not per step
            def encode(drop: Tensor | None) -> Conditioning:
                return self.denoiser.encode_condition(feats, mask, drop, person=person, batch=b)

            return self.guided_sample(encode, b, num_frames,
                                      device, guidance_scale=guidance_scale, sampler=sampler, steps=steps,
                                      generator=generator, known=known, known_mask=known_mask, mask=mask,
                                      spacing=spacing, timesteps=timesteps)
