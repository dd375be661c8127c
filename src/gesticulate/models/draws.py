"""Random draws seeded by a torch.Generator on whatever device it lives (a CPU generator can seed GPU work,
and then gives the same numbers as on the CPU)."""

from __future__ import annotations

import torch
from diffusers.utils.torch_utils import randn_tensor
from torch import Tensor


def _source(generator: torch.Generator | None, device: torch.device | str | None) -> torch.device | str | None:
    return generator.device if generator is not None else device


def randn(shape: tuple[int, ...], generator: torch.Generator | None, device: torch.device | str | None,
          dtype: torch.dtype = torch.float32) -> Tensor:
    return randn_tensor(shape, generator=generator, device=torch.device(device or "cpu"), dtype=dtype)


def rand(shape: tuple[int, ...], generator: torch.Generator | None, device: torch.device | str | None) -> Tensor:
    return torch.rand(shape, generator=generator, device=_source(generator, device)).to(device)


def randint(high: int, shape: tuple[int, ...], generator: torch.Generator | None,
            device: torch.device | str | None) -> Tensor:
    return torch.randint(0, high, shape, generator=generator, device=_source(generator, device)).to(device)
