"""The paper's networks: lip regressor, face and body diffusion, guide-pose RVQ-VAE and transformer."""

from gesticulate.models.audio_encoder import (
    AudioEncoder,
    MelAudioEncoder,
    PretrainedSpeechEncoder,
    build_audio_encoder,
    set_feature_stats,
)
from gesticulate.models.body_diffusion import BodyDiffusion, extract_guide_poses, guide_positions, num_guide_poses
from gesticulate.models.checkpoint import load_config, load_model, save_model
from gesticulate.models.config import (
    ABLATIONS,
    PRESETS,
    AudioEncoderConfig,
    BodyDiffusionConfig,
    DiffusionConfig,
    FaceDiffusionConfig,
    FiLMTransformerConfig,
    GuideTransformerConfig,
    LipRegressorConfig,
    ModelPreset,
    RVQConfig,
    preset,
    with_ablation,
)
from gesticulate.models.diffusion import SAMPLERS, NoiseSchedule, sample, sample_ddim, sample_dpmpp
from gesticulate.models.face_diffusion import FaceDiffusion
from gesticulate.models.film_transformer import Conditioning, FiLMTransformer
from gesticulate.models.guidance import guided_denoiser
from gesticulate.models.guide_transformer import GuideTransformer, nucleus_sample
from gesticulate.models.lip_regressor import LipOutput, LipRegressor
from gesticulate.models.rvq import GuidePoseVQ


def count_parameters(model, trainable_only: bool = True) -> int:
    """Parameters that training updates (frozen sub-models and EMA codebooks excluded by default)."""
    return sum(p.numel() for p in model.parameters() if p.requires_grad or not trainable_only)


__all__ = [
    "ABLATIONS", "PRESETS", "SAMPLERS", "AudioEncoder", "AudioEncoderConfig", "BodyDiffusion", "BodyDiffusionConfig",
    "Conditioning", "DiffusionConfig", "FaceDiffusion", "FaceDiffusionConfig", "FiLMTransformer",
    "FiLMTransformerConfig", "GuidePoseVQ", "GuideTransformer", "GuideTransformerConfig", "LipOutput", "LipRegressor",
    "LipRegressorConfig", "MelAudioEncoder", "ModelPreset", "NoiseSchedule", "PretrainedSpeechEncoder", "RVQConfig",
    "build_audio_encoder", "count_parameters", "extract_guide_poses", "guide_positions", "guided_denoiser",
    "load_config", "load_model", "nucleus_sample", "num_guide_poses", "preset", "sample", "sample_ddim",
    "sample_dpmpp", "save_model", "set_feature_stats", "with_ablation",
]
