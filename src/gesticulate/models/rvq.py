"""Residual VQ-VAE over guide poses (paper §3.2, appendix B.2).

What it quantises (following the notes on the official code): the 1 fps guide poses themselves,
one latent per keyframe, with NO further temporal downsampling: K keyframes -> K x 4 tokens.
Encoder and decoder are causal stacks of kernel-2 dilated 1-D convs with a receptive field of
8 keyframes each, so token k depends only on keyframes <= k (a prefix stays a prefix, which keeps
long-audio windows continuous); with `kernel_size` 1 they are pointwise and a token is one pose.
Codebooks are learned by EMA (vector-quantize-pytorch), k-means initialised on the first batch, dead
codes (rarely used ones) re-seeded from the batch.
"""

from __future__ import annotations

import torch
import torch.nn.functional as F
from einops import rearrange
from torch import Tensor, nn
from vector_quantize_pytorch import ResidualVQ

from gesticulate.models.config import RVQConfig

DILATIONS = (1, 2, 3, 1)  # kernel 2: receptive field 1 + 1 + 2 + 3 + 1 = 8


class CausalConv1d(nn.Conv1d):
    def forward(self, x: Tensor) -> Tensor:
        pad = (self.kernel_size[0] - 1) * self.dilation[0]
        return super().forward(F.pad(x, (pad, 0)))


def _stack(dim_in: int, hidden: int, dim_out: int, *, encoder: bool, kernel: int) -> nn.Sequential:
    act = lambda: nn.LeakyReLU(0.2)  # noqa: E731
    convs = [CausalConv1d(hidden, hidden, kernel, dilation=d) for d in DILATIONS]
    if encoder:  # pointwise in, then the dilated stack ending on the latent
        convs[-1] = CausalConv1d(hidden, dim_out, kernel, dilation=DILATIONS[-1])
        layers = [nn.Conv1d(dim_in, hidden, 1), act()]
        for i, c in enumerate(convs):
            layers += [c] + ([act()] if i < len(convs) - 1 else [])
    else:  # the dilated stack from the latent, then pointwise out
        convs[0] = CausalConv1d(dim_in, hidden, kernel, dilation=DILATIONS[0])
        layers = []
        for c in convs:
            layers += [c, act()]
        layers.append(nn.Conv1d(hidden, dim_out, 1))
    return nn.Sequential(*layers)


class GuidePoseVQ(nn.Module):
    """Guide poses (B, K, pose_dim) <-> tokens (B, K, num_quantizers)."""

    def __init__(self, config: RVQConfig):
        super().__init__()
        self.config = config
        k = config.kernel_size
        self.encoder = _stack(config.pose_dim, config.hidden_dim, config.latent_dim, encoder=True, kernel=k)
        self.decoder = _stack(config.latent_dim, config.hidden_dim, config.pose_dim, encoder=False, kernel=k)
        self.quantizer = ResidualVQ(
            dim=config.latent_dim, num_quantizers=config.num_quantizers, codebook_size=config.codebook_size,
            decay=config.ema_decay, kmeans_init=config.kmeans_init, kmeans_iters=config.kmeans_iters,
            dead_code_threshold_ratio=config.dead_code_ratio, commitment_weight=1.0,
            rotation_trick=config.rotation_trick,
        )

    def _latent(self, poses: Tensor) -> Tensor:
        return rearrange(self.encoder(rearrange(poses, "b k c -> b c k")), "b d k -> b k d")

    def _decode_latent(self, z: Tensor) -> Tensor:
        return rearrange(self.decoder(rearrange(z, "b k d -> b d k")), "b c k -> b k c")

    def forward(self, poses: Tensor, mask: Tensor | None = None) -> tuple[Tensor, Tensor, Tensor]:
        """-> (reconstruction (B, K, C), tokens (B, K, Q), commitment loss per quantizer (Q,))."""
        z = self._latent(poses)
        quantized, tokens, commit = self.quantizer(z, mask=None if mask is None else mask.bool())
        return self._decode_latent(quantized), tokens, commit.reshape(-1)

    @torch.no_grad()
    def encode(self, poses: Tensor) -> Tensor:
        """Guide poses (B, K, pose_dim) -> token indices (B, K, Q), without touching the codebooks."""
        was_training = self.training
        self.eval()
        try:
            _, tokens, _ = self.quantizer(self._latent(poses))
        finally:
            self.train(was_training)
        return tokens

    def decode(self, tokens: Tensor) -> Tensor:
        """Token indices (B, K, Q) -> guide poses (B, K, pose_dim): the sum of the codes, decoded."""
        return self._decode_latent(self.quantizer.get_output_from_indices(tokens.long()))

    def training_loss(self, poses: Tensor, mask: Tensor | None = None) -> dict[str, Tensor]:
        """Smooth-L1 reconstruction + commit_weight x commitment, over valid keyframes."""
        recon, tokens, commit = self(poses, mask)
        err = F.smooth_l1_loss(recon, poses, reduction="none").mean(-1)
        if mask is None:
            rec = err.mean()
        else:
            m = mask.to(err.dtype)
            rec = (err * m).sum() / m.sum().clamp_min(1.0)
        commit = commit.mean()
        loss = rec + self.config.commit_weight * commit
        return {"loss": loss, "reconstruction": rec.detach(), "commitment": commit.detach(),
                "perplexity": _perplexity(tokens[..., -1], self.config.codebook_size, mask)}


def _perplexity(indices: Tensor, size: int, mask: Tensor | None) -> Tensor:
    """exp(entropy) of code usage on the last level (the official logs this one)."""
    idx = indices if mask is None else indices[mask.bool()]
    counts = torch.bincount(idx.reshape(-1), minlength=size).float()
    p = counts / counts.sum().clamp_min(1.0)
    return torch.exp(-(p * torch.log(p.clamp_min(1e-10))).sum())
