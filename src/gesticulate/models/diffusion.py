"""The diffusion process, apart from any network: cosine schedule, x0 prediction, 1000 steps.

Training noises x0 with the DDPM forward process; sampling runs diffusers' DPM-Solver++ scheduler with
the network's x0 prediction (prediction_type "sample"), of order 2 or of order 1 (which is DDIM), in as few
steps as asked.
Samplers are plain functions over a `Denoiser` (x_t, t) -> x0, k-diffusion style: guidance and
the conditioning live in the denoiser closure (see guidance.py), not here.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import torch
from diffusers import DDPMScheduler, DPMSolverMultistepScheduler
from torch import Tensor

from gesticulate.models.config import SAMPLERS, DiffusionConfig
from gesticulate.models.draws import randint, randn

Denoiser = Callable[[Tensor, Tensor], Tensor]  # (x_t (B, T, C), t (B,) int) -> x0 (B, T, C)


class NoiseSchedule:
    """The forward process q(x_t | x0) = N(sqrt(abar_t) x0, (1 - abar_t) I) of training."""

    def __init__(self, config: DiffusionConfig = DiffusionConfig()):
        self.config = config
        ddpm = DDPMScheduler(num_train_timesteps=config.num_train_timesteps, beta_schedule=config.beta_schedule,
                             prediction_type=config.prediction_type)
        self.alphas_cumprod = ddpm.alphas_cumprod.float()
        self.num_train_timesteps = config.num_train_timesteps

    def sample_timesteps(self, batch: int, device: torch.device | str | None = None,
                         generator: torch.Generator | None = None) -> Tensor:
        return randint(self.num_train_timesteps, (batch,), generator, device)

    def add_noise(self, x0: Tensor, noise: Tensor, t: Tensor) -> Tensor:
        abar = self.alphas_cumprod.to(x0.device)[t.long()].to(x0.dtype)
        abar = abar.reshape(-1, *([1] * (x0.dim() - 1)))
        return abar.sqrt() * x0 + (1 - abar).sqrt() * noise


def make_scheduler(sampler: str, config: DiffusionConfig = DiffusionConfig()) -> DPMSolverMultistepScheduler:
    """A fresh (stateful) diffusers scheduler. DPM-Solver++ of order 1 is DDIM (eta 0) step for step (Lu et al.
    2022, "DPM-Solver++"), so both samplers take the same timesteps (solver_timesteps)."""
    if sampler not in SAMPLERS:
        raise ValueError(f"unknown sampler {sampler!r}; choose from {SAMPLERS}")
    return DPMSolverMultistepScheduler(num_train_timesteps=config.num_train_timesteps,
                                       beta_schedule=config.beta_schedule, prediction_type=config.prediction_type,
                                       algorithm_type="dpmsolver++", solver_order=1 if sampler == "ddim" else 2,
                                       final_sigmas_type="zero", lower_order_final=True)


def solver_timesteps(steps: int, config: DiffusionConfig = DiffusionConfig(), spacing: float = 1.0) -> list[int]:
    """The timesteps a `steps`-step solve evaluates the network at (at most one per training timestep): from the last
    training timestep down to 0, t_i = T (1 - i / (steps - 1)) ** spacing. Ending at 0 is what matters: diffusers'
    "trailing" spacing (used before) ends at T / steps - 1 (49 in 20 steps) and the solve returns the x0 predicted
    there, and the noise a denoiser leaves in it shows as frame-to-frame jitter (the body's speed minima fell at
    random: beat consistency 0.456 against 0.536 with the same 20 steps ending at 0, the data's 0.565; docs/models.md,
    "Solver timesteps"). spacing 1 spaces them evenly; below 1 spends more of them at high noise, where a solve of few
    steps loses the guided face (docs/models.md, "Few solver steps")."""
    if steps < 1:
        raise ValueError(f"steps must be >= 1, got {steps}")
    if not spacing > 0:
        raise ValueError(f"spacing must be above 0, got {spacing}")
    last = config.num_train_timesteps - 1
    t = torch.linspace(last, 0, min(steps, last + 1))
    if spacing != 1:
        t = last * (t / last) ** spacing
    return list(dict.fromkeys(t.round().long().tolist()))


@torch.no_grad()
def sample(
    denoiser: Denoiser,
    shape: tuple[int, int, int],
    *,
    config: DiffusionConfig = DiffusionConfig(),
    sampler: str = "ddim",
    steps: int = 50,
    generator: torch.Generator | None = None,
    known: Tensor | None = None,
    known_mask: Tensor | None = None,
    device: torch.device | str | None = None,
    dtype: torch.dtype = torch.float32,
    spacing: float = 1.0,
    timesteps: Sequence[int] | None = None,
) -> Tensor:
    """Draw x0 of `shape` (B, T, C) from pure noise in `steps` denoising steps.

    known / known_mask: in-painting. Where known_mask (B, T) or (B, T, C) is True, the state is
    replaced after every step by `known` noised to the next step's level (one fixed noise draw),
    and the x0 prediction by `known` itself, so the result equals `known` there and the rest
    joins it smoothly (used to chain windows of long audio). spacing: of the timesteps (solver_timesteps).
    timesteps: where to evaluate the denoiser instead (descending; the last step goes to the clean x0).
    Seeded entirely by `generator`.
    """
    if device is None:
        device = known.device if known is not None else "cpu"
    scheduler = make_scheduler(sampler, config)
    if timesteps is None:
        timesteps = solver_timesteps(steps, config, spacing)
    scheduler.set_timesteps(timesteps=list(timesteps), device=device)
    timesteps = scheduler.timesteps
    schedule = NoiseSchedule(config)
    x = randn(shape, generator, device, dtype) * scheduler.init_noise_sigma
    keep = None
    if known is not None:
        if known_mask is None:
            raise ValueError("known needs known_mask")
        keep = known_mask.to(device).bool()
        while keep.dim() < len(shape):
            keep = keep.unsqueeze(-1)
        keep = keep.expand(shape)
        known = known.to(device=device, dtype=dtype)
        known_noise = randn(shape, generator, device, dtype)

        def renoise(x: Tensor, i: int) -> Tensor:
            if i >= len(timesteps):
                return torch.where(keep, known, x)
            t = timesteps[i].expand(shape[0])
            return torch.where(keep, schedule.add_noise(known, known_noise, t), x)

        x = renoise(x, 0)
    for i, t in enumerate(timesteps):
        x_in = scheduler.scale_model_input(x, t)
        x0 = denoiser(x_in, t.expand(shape[0]).long())
        if keep is not None:
            x0 = torch.where(keep, known, x0)
        x = scheduler.step(x0, t, x, generator=generator).prev_sample
        if keep is not None:
            x = renoise(x, i + 1)
    return x


def sample_ddim(denoiser: Denoiser, shape: tuple[int, int, int], **kwargs) -> Tensor:
    return sample(denoiser, shape, sampler="ddim", **kwargs)


def sample_dpmpp(denoiser: Denoiser, shape: tuple[int, int, int], **kwargs) -> Tensor:
    return sample(denoiser, shape, sampler="dpmsolver++", **kwargs)
