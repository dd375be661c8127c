"""The five model kinds of the paper, each described once: what every other layer asks about a kind.

Training (order, dependencies, ablations, windows), checkpoints (network and config classes),
bundles (sub-directories, what loads into the pipeline) and the CLI (help) all read KINDS;
no other module lists the kinds or tests a kind's name. Torch-free: a network class is imported
on first use, so the CLI reads the registry without loading torch.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import TYPE_CHECKING, Any, TypeVar

from gesticulate.models.config import (
    BodyDiffusionConfig,
    BodyFewStepConfig,
    FaceDiffusionConfig,
    FewStepConfig,
    GuideTransformerConfig,
    LipRegressorConfig,
    ModelPreset,
    RVQConfig,
)

if TYPE_CHECKING:
    from torch import nn

FULL = "full"
# (network class, config, frozen dependencies) -> a fresh network
Builder = Callable[[type, Any, Mapping[str, "nn.Module"]], "nn.Module"]


@dataclass(frozen=True)
class ModelKind:
    name: str  # the CLI's word (`gesticulate train body`) and the bundle sub-directory
    network_path: str  # "module:Class" of the network
    config: type
    preset_field: str  # the ModelPreset attribute holding its config
    help: str
    # trained kinds it is built on, frozen (lip inside face, vq under guide), each with the config fields
    # that must all be true for a config to need it (none: always needed)
    depends_on: Mapping[str, tuple[str, ...]] = field(default_factory=dict)
    # ablation -> the config flags it sets; "full" is always allowed and sets none
    ablations: Mapping[str, Mapping[str, bool]] = field(default_factory=dict)
    paper_ablations: tuple[str, ...] = ()  # the rows of the paper's Tables 1 and 2 (trained beside the full model)
    ablation_help: str = "Only 'full' here."
    whole_windows: bool = False  # trained on always-full windows (1 fps keyframes), not 400-600 frames padded
    learns_lip_keypoints: bool = False  # trains on the rig's lip keypoints: needs a corpus of our avatar
    few_step: type | None = None  # the config of a few-step sampler it distils into (models/distillation.py)
    build: Builder | None = None  # default network(config)

    @property
    def network_name(self) -> str:
        """The class name a checkpoint's config.json records."""
        return self.network_path.rpartition(":")[2]

    @property
    def network(self) -> type[nn.Module]:
        module, _, name = self.network_path.partition(":")
        return getattr(importlib.import_module(module), name)

    @property
    def ablation_names(self) -> tuple[str, ...]:
        return (FULL, *self.ablations)

    def needs(self, config: Any) -> tuple[str, ...]:
        """The kinds a model of this config trains on top of (the face "w/o L" needs no lip regressor)."""
        return tuple(dep for dep, flags in self.depends_on.items() if all(getattr(config, f) for f in flags))

    def make(self, config: Any, frozen: Mapping[str, nn.Module] | None = None) -> nn.Module:
        """A fresh network of this kind; `frozen` holds the trained models it depends on."""
        if self.build is not None:
            return self.build(self.network, config, frozen or {})
        return self.network(config)

    def preset_config(self, configs: ModelPreset, ablation: str = FULL) -> Any:
        return with_ablation(getattr(configs, self.preset_field), ablation)


def _face(network: type, config: FaceDiffusionConfig, frozen: Mapping[str, nn.Module]) -> nn.Module:
    return network(config, lip_regressor=frozen.get("lip"))


def _guide(network: type, config: GuideTransformerConfig, frozen: Mapping[str, nn.Module]) -> nn.Module:
    """Its vocabulary is the trained VQ's codebooks."""
    vq = frozen["vq"]
    return network(replace(config, codebook_size=vq.config.codebook_size, num_quantizers=vq.config.num_quantizers))


_KINDS = (
    ModelKind("lip", "gesticulate.models.lip_regressor:LipRegressor", LipRegressorConfig, "lip",
              "the lip regressor (audio -> lip keypoints); needs a corpus of our rig (rig.json)",
              learns_lip_keypoints=True),
    ModelKind("face", "gesticulate.models.face_diffusion:FaceDiffusion", FaceDiffusionConfig, "face",
              "the face diffusion model; needs OUT/lip unless --ablation 'w/o L' (automatic on corpora without our rig)",
              depends_on={"lip": ("use_lip_regressor",)},
              ablations={"w/o L": {"use_lip_regressor": False}, "w/o A": {"use_audio": False},
                         "uncond": {"use_audio": False, "use_lip_regressor": False}},
              paper_ablations=("w/o L",),
              ablation_help="'full', 'w/o L' (no lip regressor), 'w/o A' (no audio encoder) or 'uncond'; "
                            "ablations go to OUT/face-<slug>, e.g. face-wo-L.",
              few_step=FewStepConfig, build=_face),
    ModelKind("vq", "gesticulate.models.rvq:GuidePoseVQ", RVQConfig, "rvq", "the residual VQ-VAE over 1 fps guide poses",
              whole_windows=True),
    ModelKind("guide", "gesticulate.models.guide_transformer:GuideTransformer", GuideTransformerConfig, "guide", "the guide-pose transformer; needs OUT/vq",
              depends_on={"vq": ()}, whole_windows=True, build=_guide),
    ModelKind("body", "gesticulate.models.body_diffusion:BodyDiffusion", BodyDiffusionConfig, "body",
              "the body diffusion model, conditioned on audio and guide poses; needs OUT/vq when trained on its "
              "reconstructions (guide_vq_prob)",
              depends_on={"vq": ("use_guide_poses", "guide_vq_prob")},
              ablations={"w/o P": {"use_guide_poses": False}, "w/o A": {"use_audio": False},
                         "uncond": {"use_audio": False, "use_guide_poses": False}},
              paper_ablations=("uncond", "w/o P", "w/o A"),
              ablation_help="'full', 'w/o P' (no guide poses), 'w/o A' (no audio) or 'uncond'; "
                            "ablations go to OUT/body-<slug>, e.g. body-wo-P.",
              few_step=BodyFewStepConfig),
)
# in training order: each kind needs only kinds before it
KINDS: Mapping[str, ModelKind] = MappingProxyType({k.name: k for k in _KINDS})
ABLATIONS = tuple(dict.fromkeys(a for k in _KINDS for a in k.ablation_names))
# the paper's ablation models a bundle may hold beside its full ones, as (kind, ablation)
PAPER_ABLATIONS = tuple((k.name, a) for k in _KINDS for a in k.paper_ablations)


def kind(name: str) -> ModelKind:
    if name not in KINDS:
        raise ValueError(f"unknown model kind {name!r}; choose from {', '.join(KINDS)}")
    return KINDS[name]


def kind_of(obj: nn.Module | Any) -> ModelKind:
    """The kind of a network or of a config."""
    for k in _KINDS:
        if isinstance(obj, k.config) or type(obj).__name__ == k.network_name and isinstance(obj, k.network):
            return k
    raise TypeError(f"{type(obj).__name__} is not a gesticulate model or model config")


C = TypeVar("C")


def with_ablation(config: C, ablation: str) -> C:
    """The config of one of the paper's ablations: body "w/o P", "w/o A", "uncond"; face "w/o L", ..."""
    if ablation not in ABLATIONS:
        raise ValueError(f"unknown ablation {ablation!r}; choose from {ABLATIONS}")
    if ablation == FULL:
        return config
    flags = kind_of(config).ablations
    if ablation not in flags:
        raise ValueError(f"ablation {ablation!r} does not apply to {type(config).__name__}")
    return replace(config, **flags[ablation])
