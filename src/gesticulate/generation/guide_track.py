"""The clip's guide-pose tokens, sampled window by window, each window continuing the last.

Tokens live on the clip's 1 fps keyframe line. A window's guide transformer is given the tokens
of its keyframes that the previous window already sampled (the overlap) as a prefix, and the
RVQ decoder, causal with a short receptive field, decodes each window with that many keyframes
of context before it, so the guide poses of the overlap are the same in both windows.
"""

from __future__ import annotations

import torch
from torch import Tensor, nn

from gesticulate.models.rvq import CausalConv1d, GuidePoseVQ


def receptive_field(module: nn.Module) -> int:
    """Keyframes a causal conv stack sees (1 + the sum of its (kernel - 1) x dilation)."""
    return 1 + sum((m.kernel_size[0] - 1) * m.dilation[0] for m in module.modules() if isinstance(m, CausalConv1d))


class GuideTrack:
    def __init__(self, samples: int, num_keyframes: int, num_quantizers: int, device: torch.device | str):
        self.tokens = torch.zeros(samples, num_keyframes, num_quantizers, dtype=torch.long, device=device)
        self.filled = 0  # keyframes [0, filled) are sampled

    def prefix(self, first: int, count: int) -> Tensor | None:
        """Already-sampled tokens (S, P, Q) of keyframes [first, first + count), or None."""
        stop = min(self.filled, first + count)
        return self.tokens[:, first:stop] if stop > first else None

    def write(self, first: int, tokens: Tensor) -> None:
        if first > self.filled:
            raise ValueError(f"keyframes {self.filled}..{first - 1} were never sampled")
        self.tokens[:, first : first + tokens.shape[1]] = tokens
        self.filled = max(self.filled, first + tokens.shape[1])

    @torch.no_grad()
    def poses(self, vq: GuidePoseVQ, first: int, count: int) -> Tensor:
        """Normalised guide poses (S, count, pose_dim) of keyframes [first, first + count), decoded in context."""
        lo = max(0, first - receptive_field(vq.decoder) + 1)
        return vq.decode(self.tokens[:, lo : first + count])[:, first - lo :]
