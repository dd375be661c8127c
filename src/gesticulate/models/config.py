"""Typed configs of every model, the `small` and `paper` presets, JSON round trip (ablations: models.kinds).

Data dimensions (face / body vector sizes, lip keypoints) are never baked in: every preset takes
them as arguments, from the rig metadata of the corpus.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from dataclasses import dataclass, field, fields, is_dataclass
from typing import Any, Literal, TypeVar

from gesticulate.timebase import FPS, SAMPLE_RATE

PRESETS = ("small", "paper")
T = TypeVar("T")


@dataclass
class AudioEncoderConfig:
    """A learned log-mel encoder ("log_mel") or a pretrained speech model ("pretrained")."""

    kind: Literal["log_mel", "pretrained"] = "log_mel"
    channels: int = 2  # self, partner
    n_mels: int = 80
    frames_per_motion_frame: int = 4
    dim: int = 128
    conv_blocks: int = 2
    depth: int = 2  # transformer layers over the combined self+partner sequence
    heads: int = 4
    ff_dim: int = 512
    dropout: float = 0.1
    attention_dropout: float | None = None  # on the attention weights; None: `dropout` (attention_rate)
    # each frame's features from the audio up to it (its convs read conv_blocks + 1 frames past it): what a stream
    # has heard ("log_mel" only; GuideTransformerConfig.audio_lookahead sets it)
    causal: bool = False
    # kind="pretrained": a transformers Wav2Vec2 / HuBERT / WavLM directory, fed 48 kHz waveform
    pretrained_dir: str | None = None
    pretrained_layer: int | None = None  # index into hidden_states; None = last layer
    pretrained_config: dict | None = None  # the model's own config, so checkpoints rebuild offline
    freeze_pretrained: bool = True
    sample_rate: int = SAMPLE_RATE
    fps: int = FPS


@dataclass
class LipRegressorConfig:
    num_keypoints: int = 24
    audio: AudioEncoderConfig = field(default_factory=AudioEncoderConfig)
    dim: int = 128
    depth: int = 3
    heads: int = 4
    ff_dim: int = 512
    dropout: float = 0.1
    attention_dropout: float | None = None  # on the attention weights; None: `dropout` (attention_rate)


@dataclass
class FiLMTransformerConfig:
    """The x0 denoiser shared by the face and body models."""

    dim: int = 128
    depth: int = 4
    heads: int = 4
    ff_dim: int = 512
    dropout: float = 0.1
    attention_dropout: float | None = None  # on the attention weights; None: `dropout` (attention_rate)
    cond_encoder_depth: int = 0  # self-attention layers over the conditioning before cross-attention


def attention_rate(config: Any) -> float:
    """Dropout on a model's attention weights. None (the paper's, and every model trained before the field existed)
    is its `dropout`; the small preset sets 0 but in its guide transformer: on the CPU, attention with dropout cannot
    use the fused kernel and a body training step takes 1.6x as long (docs/models.md)."""
    return config.dropout if config.attention_dropout is None else config.attention_dropout


SAMPLERS = ("ddim", "dpmsolver++")  # the diffusion solvers (models.diffusion)


@dataclass
class DiffusionConfig:
    num_train_timesteps: int = 1000
    beta_schedule: str = "squaredcos_cap_v2"  # the cosine schedule
    prediction_type: str = "sample"  # the network predicts x0


PREFIX_STRIDE = 30  # frames: a distilled face's prefixes grow as a stream's windows do, by a guide keyframe


class _FewStep:
    """What the face's and the body's few-step configs share: `timesteps`, `teacher_steps`, and `shortest_prefix`
    above 0: the student learns from the first c frames of each training window alone (c in `prefix_stride`s from
    it to the whole window), against the teacher's targets from the whole window. A stream's windows end at its
    newest audio, and those of its first seconds are short, so it learns what the teacher makes of more audio."""

    timesteps: tuple[int, ...]
    shortest_prefix: int
    prefix_stride: int

    def __post_init__(self) -> None:
        self.timesteps = tuple(int(t) for t in self.timesteps)  # JSON gives a list
        if list(self.timesteps) != sorted(set(self.timesteps), reverse=True) or not 0 < self.timesteps[-1]:
            raise ValueError(f"few_step timesteps must fall, each above 0, got {self.timesteps}")
        if self.prefix_stride < 1 or self.shortest_prefix < 0 or self.shortest_prefix % self.prefix_stride:
            raise ValueError(f"few_step shortest_prefix must be a multiple of {self.prefix_stride} frames, got "
                             f"{self.shortest_prefix}")


@dataclass
class FewStepConfig(_FewStep):
    """A face distilled to sample in one conditional pass at each of `timesteps` (beyond the paper): trained to land,
    in a DDIM step from each timestep to the next (the last to the clean face), where the face it was distilled from
    lands in `teacher_steps` guided DPM-Solver++ steps at these guidance scales (models/distillation.py)."""
    guidance_face: float  # the teacher's guidance scales (models.guidance.face_scale): generation's defaults
    guidance_mouth: float
    guidance_gaze: float
    timesteps: tuple[int, ...] = (999, 749, 500, 250)
    teacher_steps: int = 5
    shortest_prefix: int = 0
    prefix_stride: int = PREFIX_STRIDE  # live streaming's windows grow and hop by a keyframe


@dataclass
class BodyFewStepConfig(_FewStep):
    """The body distilled alike (models/distillation.py), the teacher guided at `guidance_body`; its prefixes end at
    any frame, as the low-latency stream's windows do, the newest guide keyframe up to a keyframe period before. Two
    passes: the low-latency stream's 2 solver steps' work (docs/models.md, "A distilled body")."""
    guidance_body: float
    timesteps: tuple[int, ...] = (999, 500)
    teacher_steps: int = 5
    shortest_prefix: int = 0
    prefix_stride: int = 1


@dataclass
class FaceDiffusionConfig:
    face_dim: int = 52
    audio: AudioEncoderConfig = field(default_factory=AudioEncoderConfig)
    lip: LipRegressorConfig = field(default_factory=LipRegressorConfig)
    denoiser: FiLMTransformerConfig = field(default_factory=FiLMTransformerConfig)
    diffusion: DiffusionConfig = field(default_factory=DiffusionConfig)
    use_audio: bool = True
    use_lip_regressor: bool = True  # False = the paper's "w/o L" ablation
    lip_condition: Literal["keypoints", "features", "both"] = "both"
    cond_drop_prob: float = 0.2
    lambda_vel: float = 0.0
    num_people: int = 0  # > 0: conditioned on who moves (a person embedding in every FiLM vector); 0: not
    few_step: FewStepConfig | None = None  # set: a distilled face, sampled as it says (guidance and steps fixed)


@dataclass
class BodyDiffusionConfig:
    body_dim: int = 315
    audio: AudioEncoderConfig = field(default_factory=AudioEncoderConfig)
    denoiser: FiLMTransformerConfig = field(default_factory=FiLMTransformerConfig)
    diffusion: DiffusionConfig = field(default_factory=DiffusionConfig)
    use_audio: bool = True  # False = "w/o A"
    use_guide_poses: bool = True  # False = "w/o P"
    guide_stride: int = 30  # guide poses at 1 fps
    cond_drop_prob: float = 0.2
    guide_drop_prob: float = 0.2  # independent of the audio drop, as in the official training
    lambda_vel: float = 2.0
    num_people: int = 0  # > 0: conditioned on who moves (a person embedding in every FiLM vector); 0: not
    # Guide poses in training like the ones sampling gives (beyond the paper, which trains on the exact
    # keyframes and so learns to hold each one and jump between them): each taken up to guide_jitter
    # frames off its nominal frame, passed through the trained VQ-VAE for a guide_vq_prob share of the
    # windows, noised by guide_noise (normalised units), and each one hidden with guide_keyframe_drop.
    guide_jitter: int = 0
    guide_vq_prob: float = 0.0
    guide_noise: float = 0.0
    guide_keyframe_drop: float = 0.0
    # Beyond the paper: the guide poses also enter every frame's input as a track, interpolated linearly
    # between the keyframes that count. Cross-attention alone snaps each frame towards the nearest
    # keyframe (the body slowed at every keyframe and sped between them, its FD_k 5.6x the ground truth's
    # even with the ground truth's own keyframes); the track makes "between two keyframes" explicit.
    guide_track: bool = False
    # Beyond the paper: the diffusion runs on the motion minus that track (x0 = track + a predicted residual),
    # so the body follows the guide poses between keyframes instead of re-drawing the poses near them.
    guide_residual: bool = False
    few_step: BodyFewStepConfig | None = None  # set: a distilled body, sampled as it says (guidance and steps fixed)

    @property
    def augments_guide_poses(self) -> bool:
        return bool(self.guide_jitter or self.guide_vq_prob or self.guide_noise or self.guide_keyframe_drop)


@dataclass
class RVQConfig:
    pose_dim: int = 315
    latent_dim: int = 64
    hidden_dim: int = 64
    num_quantizers: int = 4
    codebook_size: int = 1024
    ema_decay: float = 0.99
    kmeans_init: bool = True
    kmeans_iters: int = 10
    # a code whose EMA usage falls below this share of the mean usage is re-seeded from the batch
    # (vector-quantize-pytorch's ratio form; the official absolute threshold of 2 hits almost every
    # code when a batch holds 80 vectors for 1024 codes)
    dead_code_ratio: float = 0.1
    commit_weight: float = 0.02
    rotation_trick: bool = False  # False = the plain straight-through estimator of the paper
    # the kernel of the encoder's and decoder's dilated convs: 2 reads 8 keyframes (a token codes a pose in its
    # context); 1 makes them pointwise, every token one keyframe's pose alone (samples worse: docs/models.md)
    kernel_size: int = 2


@dataclass
class GuideTransformerConfig:
    codebook_size: int = 1024
    num_quantizers: int = 4
    audio: AudioEncoderConfig = field(default_factory=AudioEncoderConfig)
    dim: int = 64
    depth: int = 6
    heads: int = 8
    ff_dim: int = 1024
    dropout: float = 0.1
    attention_dropout: float | None = None  # on the attention weights; None: `dropout` (attention_rate)
    guide_stride: int = 30
    cond_drop_prob: float = 0.2
    label_smoothing: float = 0.1  # the paper's; the small preset's is 0
    # beyond the paper, against exposure bias: the share of input tokens replaced in training by what the model itself
    # samples there (scheduled sampling: a no-grad pass first) or by random codes of their level (neither helped the
    # small preset's samples: docs/models.md)
    own_token_rate: float = 0.0
    random_token_rate: float = 0.0
    # "causal": the paper's, token by token; "masked" (beyond the paper, MaskGIT-style): bidirectional, trained to fill
    # in a random share of hidden tokens, sampled in decode_steps passes that each keep the most confident draws (it
    # sampled further from the data than "causal" for the small preset: docs/models.md)
    order: str = "causal"
    decode_steps: int = 40
    # Gumbel noise on the confidences of a masked decode, fading to 0 by its last pass; MaskGIT's 4.5 or less picks
    # the easy tokens first and its samples collapse, 20 reveals them in near-random order (the best measured)
    confidence_noise: float = 20.0
    num_people: int = 0  # > 0: conditioned on who moves (a person embedding in its FiLM vector); 0: not
    # None: the paper's, every keyframe hears the whole window's audio; L >= 0 (beyond the paper): the keyframe at frame
    # f hears the audio up to frame f + L alone (a causal audio encoder, masked cross-attention, the pooled FiLM vector
    # a running mean), so that a stream's first windows, which have heard only that much, sample as offline ones do
    audio_lookahead: int | None = None


@dataclass
class ModelPreset:
    lip: LipRegressorConfig
    face: FaceDiffusionConfig
    rvq: RVQConfig
    guide: GuideTransformerConfig
    body: BodyDiffusionConfig


def _audio(name: str, attention_dropout: float | None = None) -> AudioEncoderConfig:
    if name == "small":
        return AudioEncoderConfig(dim=128, conv_blocks=2, depth=2, heads=4, ff_dim=512, attention_dropout=attention_dropout)
    # paper: 512-wide features per channel like wav2vec's conv encoder, two attention layers on top
    return AudioEncoderConfig(dim=512, conv_blocks=3, depth=2, heads=8, ff_dim=2048)


def preset(name: str, *, body_dim: int, face_dim: int, num_lip_keypoints: int) -> ModelPreset:
    """All five model configs of a preset, for a rig with the given dimensions."""
    if name not in PRESETS:
        raise ValueError(f"unknown preset {name!r}; choose from {PRESETS}")
    # the small preset's diffusion models and lip regressor drop no attention weights (a body training step is 1.6x as
    # fast on a CPU); its guide transformer keeps that dropout (it models its tokens better with it: docs/models.md)
    fast = 0.0 if name == "small" else None
    if name == "small":
        lip = LipRegressorConfig(num_keypoints=num_lip_keypoints, audio=_audio(name, fast), dim=128, depth=3, heads=4,
                                 ff_dim=512, attention_dropout=fast)
        face_net = FiLMTransformerConfig(dim=128, depth=4, heads=4, ff_dim=512, cond_encoder_depth=1, attention_dropout=fast)
        body_net = FiLMTransformerConfig(dim=128, depth=4, heads=4, ff_dim=512, attention_dropout=fast)
        # 2 levels x 64 codes: a few hours of 1 fps keyframes cannot teach a guide transformer 4 x 256 (it stayed
        # at chance, and its samples jumped twice as far between keyframes as real motion: docs/models.md)
        rvq = RVQConfig(pose_dim=body_dim, latent_dim=64, hidden_dim=128, num_quantizers=2, codebook_size=64)
        # no label smoothing: over 64 codes it spreads a tenth of every prediction evenly, which teacher-forced
        # cross-entropy does not mind but every sampled token does (with it they land further from the data: docs/models.md)
        guide = GuideTransformerConfig(codebook_size=64, num_quantizers=2, audio=_audio(name), dim=64, depth=4, heads=4,
                                       ff_dim=256, label_smoothing=0.0)
        # and a body trained on sampling-like guide poses, given their interpolated track too, with a heavier
        # velocity loss against frame jitter
        body_guides = dict(guide_jitter=6, guide_vq_prob=0.5, guide_noise=0.05, guide_keyframe_drop=0.1, lambda_vel=8.0,
                           guide_track=True, guide_residual=True)
    else:
        lip = LipRegressorConfig(num_keypoints=num_lip_keypoints, audio=_audio(name), dim=512, depth=6, heads=4, ff_dim=1024)
        face_net = FiLMTransformerConfig(dim=512, depth=8, heads=8, ff_dim=1024, cond_encoder_depth=2)
        body_net = FiLMTransformerConfig(dim=256, depth=6, heads=8, ff_dim=1024)
        rvq = RVQConfig(pose_dim=body_dim, latent_dim=64, hidden_dim=64, codebook_size=1024)
        guide = GuideTransformerConfig(codebook_size=1024, audio=_audio(name), dim=64, depth=6, heads=8, ff_dim=1024)
        body_guides = {}  # the paper's: the exact keyframes
    face = FaceDiffusionConfig(face_dim=face_dim, audio=_audio(name, fast), lip=lip, denoiser=face_net)
    body = BodyDiffusionConfig(body_dim=body_dim, audio=_audio(name, fast), denoiser=body_net, **body_guides)
    return ModelPreset(lip=lip, face=face, rvq=rvq, guide=guide, body=body)


def with_people(config: T, num_people: int) -> T:
    """`config` conditioned on one of `num_people` people, when its model can be (face, body, guide); the lip
    regressor and the VQ stay person-free (what is said, and the pose vocabulary, are nobody's own)."""
    if "num_people" not in {f.name for f in fields(config)}:
        return config
    return dataclasses.replace(config, num_people=num_people)


# --- JSON round trip -------------------------------------------------------------------------

def config_to_dict(config: Any) -> dict:
    return dataclasses.asdict(config)


def _dataclass_in(tp: Any) -> type | None:
    """The dataclass inside `tp` (itself, or one arm of `X | None`)."""
    if is_dataclass(tp):
        return tp
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        for arm in typing.get_args(tp):
            if is_dataclass(arm):
                return arm
    return None


def config_from_dict(cls: type[T], data: dict) -> T:
    """Rebuild a (nested) config dataclass; unknown keys are an error, missing keys take defaults."""
    hints = typing.get_type_hints(cls)
    names = {f.name for f in fields(cls)}
    unknown = set(data) - names
    if unknown:
        raise ValueError(f"{cls.__name__}: unknown config keys {sorted(unknown)}")
    kwargs = {}
    for key, value in data.items():
        sub = _dataclass_in(hints[key])
        kwargs[key] = config_from_dict(sub, value) if sub is not None and isinstance(value, dict) else value
    return cls(**kwargs)
