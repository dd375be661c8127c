"""What the face and body models share (paper §3.1-3.2): an x0 denoiser trained on noised motion with
its conditioning dropped for a share of the samples, and sampled with classifier-free guidance.

A subclass says how its conditioning is encoded (`denoiser.encode_condition` with its inputs);
this base draws the timesteps, noise and dropout masks, computes the loss and runs the sampler.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import contextmanager

import torch
from torch import Tensor, nn

from gesticulate.models.config import DiffusionConfig
from gesticulate.models.diffusion import Denoiser, NoiseSchedule, sample
from gesticulate.models.draws import rand, randn
from gesticulate.models.film_transformer import Conditioning, FiLMTransformer
from gesticulate.models.guidance import guided_denoiser
from gesticulate.models.losses import masked_mse, velocity_loss

# cond_drop (B,) bool or None -> the conditioning with those samples' inputs replaced by the learned nulls
Encoder = Callable[[Tensor | None], Conditioning]


class ConditionalDiffusion(nn.Module):
    denoiser: FiLMTransformer
    is_conditional: bool

    def __init__(self, diffusion: DiffusionConfig, motion_dim: int):
        super().__init__()
        self.schedule = NoiseSchedule(diffusion)
        self.diffusion, self.motion_dim = diffusion, motion_dim

    def noised(self, x0: Tensor, generator: torch.Generator | None) -> tuple[Tensor, Tensor]:
        """A random diffusion step per sample, and x0 noised to it: (t (B,), x_t)."""
        t = self.schedule.sample_timesteps(x0.shape[0], x0.device, generator)
        noise = randn(tuple(x0.shape), generator, x0.device, x0.dtype)
        return t, self.schedule.add_noise(x0, noise, t)

    @staticmethod
    def dropped(batch: int, prob: float, device: torch.device, generator: torch.Generator | None) -> Tensor:
        """(B,) bool: the samples whose conditioning is dropped (to learn the unconditional x0 of guidance)."""
        return rand((batch,), generator, device) < prob

    @staticmethod
    def x0_loss(pred: Tensor, target: Tensor, mask: Tensor | None, lambda_vel: float) -> dict[str, Tensor]:
        """Masked x0 MSE + lambda_vel x the velocity loss, and each term for the logs."""
        mse, vel = masked_mse(pred, target, mask), velocity_loss(pred, target, mask)
        return {"loss": mse + lambda_vel * vel if lambda_vel else mse, "mse": mse.detach(), "velocity": vel.detach()}

    @contextmanager
    def eval_mode(self) -> Iterator[None]:
        """Sampling runs without dropout, whatever mode the model is in; the mode comes back after."""
        was_training = self.training
        self.eval()
        try:
            yield
        finally:
            self.train(was_training)

    def guided(self, encode: Encoder, batch: int, device: torch.device, guidance_scale: float | Tensor,
               mask: Tensor | None) -> Denoiser:
        """The guided denoiser of the batch: its conditional and (if conditioned) unconditional passes as one."""
        cond = encode(None)
        uncond = encode(torch.ones(batch, dtype=torch.bool, device=device)) if self.is_conditional else None
        return guided_denoiser(self.denoiser, cond, uncond, guidance_scale, mask)

    @torch.no_grad()
    def guided_sample(self, encode: Encoder, batch: int, num_frames: int, device: torch.device, *,
                      guidance_scale: float | Tensor, sampler: str, steps: int, generator: torch.Generator | None,
                      known: Tensor | None, known_mask: Tensor | None, mask: Tensor | None,
                      spacing: float = 1.0, timesteps: list[int] | None = None) -> Tensor:
        """Motion (B, T, motion_dim), normalised: the conditional and (if conditioned) unconditional passes as one;
        spacing: of the solver's timesteps (diffusion.solver_timesteps), or `timesteps` themselves. Call it inside
        `eval_mode()`."""
        denoise = self.guided(encode, batch, device, guidance_scale, mask)
        return sample(denoise, (batch, num_frames, self.motion_dim), config=self.diffusion, sampler=sampler,
                      steps=steps, generator=generator, known=known, known_mask=known_mask, device=device,
                      spacing=spacing, timesteps=timesteps)
