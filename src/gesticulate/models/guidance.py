"""Classifier-free guidance on the x0 prediction, with both passes in ONE batched forward.

x0 = x0_uncond + s * (x0_cond - x0_uncond). s = 1 is the conditional model alone and s = 0 the
unconditional one (each then runs a single pass); anything else runs the conditional and null
conditionings as one 2B batch. The conditioning is encoded once per clip by the caller, and the
cross-attention K/V of the conditioning are cached across the denoising steps.
"""

from __future__ import annotations

import torch
from torch import Tensor

from gesticulate.models.diffusion import Denoiser
from gesticulate.models.film_transformer import Conditioning, FiLMTransformer
from gesticulate.rig.blendshapes import GAZE, MOUTH


def combine(x0_cond: Tensor, x0_uncond: Tensor, scale: float | Tensor) -> Tensor:
    """scale: a float, (B,) one per sample, or a tensor of x0's rank that broadcasts against it (one per channel:
    (1, 1, D))."""
    if isinstance(scale, Tensor):
        scale = scale.to(x0_cond)
        if scale.dim() == 1:
            scale = scale.reshape(-1, *([1] * (x0_cond.dim() - 1)))
    return x0_uncond + scale * (x0_cond - x0_uncond)


def face_scale(face_dim: int, face: float, mouth: float, gaze: float,
               device: torch.device | str | None = None) -> float | Tensor:
    """The face's guidance scale: `face`, with the mouth's and the eye gaze's channels on their own (one per
    channel, (1, 1, face_dim)), or a plain float when the three are the same."""
    if mouth == gaze == face:
        return face
    scale = torch.full((1, 1, face_dim), face, device=device)
    scale[..., list(MOUTH)] = mouth
    scale[..., list(GAZE)] = gaze
    return scale


def guided_denoiser(net: FiLMTransformer, cond: Conditioning, uncond: Conditioning | None,
                    scale: float | Tensor = 1.0, mask: Tensor | None = None) -> Denoiser:
    """A Denoiser (x_t, t) -> guided x0 for the batch described by `cond` / `uncond`.

    `uncond` None (an unconditional model) ignores the scale. `scale` may be per sample or per channel (combine).
    """
    caches = net.new_caches()
    plain = isinstance(scale, (int, float))
    if uncond is None or (plain and scale == 1):
        return lambda x_t, t: net(x_t, t, cond, mask, caches)
    if plain and scale == 0:
        return lambda x_t, t: net(x_t, t, uncond, mask, caches)
    both = cond.cat(uncond)
    both_mask = None if mask is None else torch.cat([mask, mask])

    def denoise(x_t: Tensor, t: Tensor) -> Tensor:
        x0_cond, x0_uncond = net(torch.cat([x_t, x_t]), torch.cat([t, t]), both, both_mask, caches).chunk(2)
        return combine(x0_cond, x0_uncond, scale)

    return denoise
