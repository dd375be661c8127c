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
    """Tokens (S, keyframes, Q) of keyframes [origin, filled): a whole clip's, or a stream's recent ones
    (grown as they are sampled, and forgotten before what the next window can still need)."""

    def __init__(self, samples: int, num_keyframes: int, num_quantizers: int, device: torch.device | str,
                 origin: int = 0):
        """origin: the first keyframe (below 0: keyframes before the clip, a history for the guide)."""
        self.tokens = torch.zeros(samples, num_keyframes, num_quantizers, dtype=torch.long, device=device)
        self.origin = origin  # the keyframe of self.tokens[:, 0]
        self.filled = origin  # keyframes [origin, filled) are sampled

    def prefix(self, first: int, count: int) -> Tensor | None:
        """Already-sampled tokens (S, P, Q) of keyframes [first, first + count), or None."""
        stop = min(self.filled, first + count)
        return self.tokens[:, first - self.origin : stop - self.origin] if stop > first else None

    def write(self, first: int, tokens: Tensor) -> None:
        if first > self.filled:
            raise ValueError(f"keyframes {self.filled}..{first - 1} were never sampled")
        need = first + tokens.shape[1] - self.origin - self.tokens.shape[1]
        if need > 0:  # a stream: room for them
            self.tokens = torch.cat([self.tokens, self.tokens.new_zeros(len(self.tokens), need, self.tokens.shape[2])], 1)
        self.tokens[:, first - self.origin : first - self.origin + tokens.shape[1]] = tokens
        self.filled = max(self.filled, first + tokens.shape[1])

    def forget_before(self, keyframe: int) -> None:
        """Drop the tokens of keyframes before `keyframe` (a stream keeps only what is still decoded)."""
        drop = min(max(0, keyframe - self.origin), self.filled - self.origin)
        self.tokens, self.origin = self.tokens[:, drop:], self.origin + drop

    def keep_for(self, vq: GuidePoseVQ, first: int) -> None:
        """Forget all but what decoding from keyframe `first` on still reads (the decoder's receptive field)."""
        self.forget_before(first - receptive_field(vq.decoder) + 1)

    @torch.no_grad()
    def poses(self, vq: GuidePoseVQ, first: int, count: int) -> Tensor:
        """Normalised guide poses (S, count, pose_dim) of keyframes [first, first + count), decoded in context."""
        lo = max(self.origin, first - receptive_field(vq.decoder) + 1)
        return vq.decode(self.tokens[:, lo - self.origin : first + count - self.origin])[:, first - lo :]
