"""The paper's networks: lip regressor, face and body diffusion, guide-pose RVQ-VAE and transformer.

Names are imported on first use, so the configs and the registry of kinds (`models.kinds`) need no torch.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "audio_encoder": ("AudioEncoder", "MelAudioEncoder", "PretrainedSpeechEncoder", "build_audio_encoder",
                      "set_feature_stats"),
    "body_diffusion": ("BodyDiffusion", "extract_guide_poses", "guide_positions", "guide_track", "num_guide_poses"),
    "checkpoint": ("load_config", "load_model", "save_model"),
    "config": ("PRESETS", "SAMPLERS", "AudioEncoderConfig", "BodyDiffusionConfig", "DiffusionConfig", "FaceDiffusionConfig",
               "FiLMTransformerConfig", "GuideTransformerConfig", "LipRegressorConfig", "ModelPreset", "RVQConfig",
               "preset"),
    "diffusion": ("NoiseSchedule", "sample", "sample_ddim", "sample_dpmpp"),
    "face_diffusion": ("FaceDiffusion",),
    "film_transformer": ("Conditioning", "FiLMTransformer"),
    "guidance": ("guided_denoiser",),
    "guide_transformer": ("GuideTransformer", "nucleus_sample"),
    "kinds": ("ABLATIONS", "KINDS", "PAPER_ABLATIONS", "ModelKind", "kind", "kind_of", "with_ablation"),
    "lip_regressor": ("LipOutput", "LipRegressor"),
    "parameters": ("count_parameters",),
    "rvq": ("GuidePoseVQ",),
}
_MODULE_OF = {name: module for module, names in _EXPORTS.items() for name in names}
__all__ = sorted(_MODULE_OF)


def __getattr__(name: str) -> Any:
    if name in _MODULE_OF:
        return getattr(importlib.import_module(f"{__name__}.{_MODULE_OF[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
