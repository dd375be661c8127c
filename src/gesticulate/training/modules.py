"""One LightningModule per model of the paper: how a batch becomes the model's loss terms.

The networks own their losses (`training_loss`); a module only picks the batch entries, logs
every term (train/<term>, val/<term>) and builds AdamW with the recipe's warm-up + schedule.
Batches of a people directory carry "person" (who moves), which the face, body and guide take.
"""

from __future__ import annotations

import lightning as L
import torch
from torch import Tensor, nn

from gesticulate.models import BodyDiffusion, FaceDiffusion, GuidePoseVQ, GuideTransformer, LipRegressor, ModelKind
from gesticulate.models.distillation import body_distillation_loss, face_distillation_loss
from gesticulate.training.recipes import Recipe, lr_factor

Batch = dict[str, Tensor]


def audio_input(model: nn.Module) -> str | None:
    """The batch entry a model reads its audio from: "features" (log-mel), "audio" (waveform) or None."""
    parts = (getattr(model, "audio_encoder", None), getattr(model, "lip_regressor", None))
    encoders = [m for m in parts if m is not None]
    if not encoders:
        return None
    return "features" if encoders[0].input_kind == "log_mel" else "audio"


class TrainingModule(L.LightningModule):
    """A network plus its recipe; subclasses implement `losses(batch)` for the network they train."""

    network: type[nn.Module]

    def __init__(self, model: nn.Module, recipe: Recipe, frozen: dict[str, nn.Module] | None = None) -> None:
        """frozen: the trained models the network is built on and does not hold itself (the guide's and the
        body's VQ-VAE; the face holds its lip regressor); they stay frozen and in eval mode."""
        super().__init__()
        self.model = model
        self.recipe = recipe
        self.audio_key = audio_input(model)
        inside = set(map(id, model.modules()))
        self.frozen = nn.ModuleDict({k: m.requires_grad_(False).eval() for k, m in (frozen or {}).items()
                                     if id(m) not in inside})

    def train(self, mode: bool = True) -> "TrainingModule":
        super().train(mode)
        self.frozen.eval()  # the VQ's EMA codebooks must not move
        return self

    def audio(self, batch: Batch) -> Tensor | None:
        return None if self.audio_key is None else batch[self.audio_key]

    @staticmethod
    def person(batch: Batch) -> Tensor | None:
        """(B,) who moves in each window, for a model of several people; None for one person's corpus."""
        return batch.get("person")

    def losses(self, batch: Batch) -> dict[str, Tensor]:
        raise NotImplementedError

    def _log_terms(self, prefix: str, terms: dict[str, Tensor], batch_size: int, on_step: bool) -> None:
        for name, value in terms.items():
            self.log(f"{prefix}/{name}", value.detach().float(), prog_bar=name == "loss", on_step=on_step,
                     on_epoch=not on_step, batch_size=batch_size, sync_dist=not on_step)

    def training_step(self, batch: Batch, batch_idx: int) -> Tensor:
        terms = self.losses(batch)
        self._log_terms("train", terms, len(batch["mask"]), on_step=True)
        return terms["loss"]

    def validation_step(self, batch: Batch, batch_idx: int) -> None:
        self._log_terms("val", self.losses(batch), len(batch["mask"]), on_step=False)

    def configure_optimizers(self):
        r = self.recipe
        params = [p for p in self.parameters() if p.requires_grad]
        optimizer = torch.optim.AdamW(params, lr=r.lr, betas=r.betas, weight_decay=r.weight_decay)
        scheduler = torch.optim.lr_scheduler.LambdaLR(optimizer, lambda step: lr_factor(step, r))
        return {"optimizer": optimizer, "lr_scheduler": {"scheduler": scheduler, "interval": "step"}}


def _keyframe_mask(batch: Batch) -> Tensor:
    """(B, K) True for the keyframes inside each window."""
    keys = batch["keyframes"]
    return torch.arange(keys.shape[1], device=keys.device)[None] < batch["keyframe_length"][:, None]


class LipModule(TrainingModule):
    """Audio -> lip keypoints, over frames that are inside the window and have a face."""

    network = LipRegressor

    def losses(self, batch: Batch) -> dict[str, Tensor]:
        mask = batch["mask"] & batch["face_valid"]
        return self.model.training_loss(self.audio(batch), batch["lip_keypoints"], mask)


class FaceModule(TrainingModule):
    network = FaceDiffusion

    def losses(self, batch: Batch) -> dict[str, Tensor]:
        return self.model.training_loss(batch["face"], self.audio(batch), batch["mask"], batch["face_valid"],
                                        person=self.person(batch))


class FaceDistilModule(FaceModule):
    """The face distilled into a sampler of a few single passes (models/distillation.py), from the frozen teacher
    face in `frozen["teacher"]`; picked by train_model's `distil_from`, not by module_class."""

    def losses(self, batch: Batch) -> dict[str, Tensor]:
        return face_distillation_loss(self.model, self.frozen["teacher"], batch["face"], self.audio(batch),
                                      batch["mask"], batch["face_valid"], person=self.person(batch))


class BodyModule(TrainingModule):
    """Body diffusion; the guide poses are the ground-truth 1 fps keyframes, as in the paper, or made like
    the ones sampling gives (BodyDiffusionConfig.guide_*: the frozen VQ-VAE reconstructs them)."""

    network = BodyDiffusion

    def _reconstruct(self, guide: Tensor) -> Tensor:
        vq = self.frozen["vq"]
        with torch.no_grad():
            return vq.decode(vq.encode(guide))

    def losses(self, batch: Batch) -> dict[str, Tensor]:
        c = self.model.config
        guide = batch["keyframes"] if c.use_guide_poses and not c.augments_guide_poses else None
        return self.model.training_loss(batch["body"], self.audio(batch), batch["mask"], guide,
                                        vq=self._reconstruct if "vq" in self.frozen else None,
                                        person=self.person(batch))


class BodyDistilModule(BodyModule):
    """The body distilled alike, from the frozen teacher body in `frozen["teacher"]`; picked by `distil_from`."""

    def losses(self, batch: Batch) -> dict[str, Tensor]:
        return body_distillation_loss(self.model, self.frozen["teacher"], batch["body"], self.audio(batch),
                                      batch["mask"], person=self.person(batch),
                                      vq=self._reconstruct if "vq" in self.frozen else None)


class VQModule(TrainingModule):
    """RVQ-VAE over the 1 fps keyframes of always-full 600-frame windows."""

    network = GuidePoseVQ

    def losses(self, batch: Batch) -> dict[str, Tensor]:
        mask = _keyframe_mask(batch)
        return self.model.training_loss(batch["keyframes"], None if bool(mask.all()) else mask)


class GuideModule(TrainingModule):
    """Guide transformer on the tokens the frozen, trained VQ gives the window's keyframes."""

    network = GuideTransformer

    def losses(self, batch: Batch) -> dict[str, Tensor]:
        tokens = self.frozen["vq"].encode(batch["keyframes"])
        frames = batch["mask"].shape[1]
        return self.model.training_loss(tokens, self.audio(batch), frames, batch["mask"], _keyframe_mask(batch),
                                        person=self.person(batch))


def module_class(kind: ModelKind) -> type[TrainingModule]:
    """The training module of a model kind: the one written for its network."""
    for cls in TrainingModule.__subclasses__():
        if cls.network is kind.network:
            return cls
    raise TypeError(f"no training module for the {kind.name} model ({kind.network.__name__})")


def distil_module_class(kind: ModelKind) -> type[TrainingModule]:
    """The module that distils a model of this kind into a few-step sampler (train_model's `distil_from`)."""
    return {FaceDiffusion: FaceDistilModule, BodyDiffusion: BodyDistilModule}[kind.network]
