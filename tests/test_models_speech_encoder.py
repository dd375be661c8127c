"""The optional pretrained speech encoder (transformers), on a tiny random Wav2Vec2 built here.

Without transformers installed, the real-model tests skip; the wrapper's own logic (resampling,
alignment to motion frames, freezing, checkpoint round trip) still runs against a stand-in module.
"""

from __future__ import annotations

import json
import shutil
import sys
import types

import pytest
import torch
from torch import nn

from gesticulate.models import (
    AudioEncoderConfig,
    BodyDiffusion,
    BodyDiffusionConfig,
    FiLMTransformerConfig,
    PretrainedSpeechEncoder,
    extract_guide_poses,
    load_model,
    save_model,
)


@pytest.fixture
def tiny_wav2vec2(tmp_path):
    transformers = pytest.importorskip("transformers")
    config = transformers.Wav2Vec2Config(
        vocab_size=8, hidden_size=16, num_hidden_layers=1, num_attention_heads=2, intermediate_size=32,
        conv_dim=(8, 8), conv_stride=(5, 4), conv_kernel=(10, 8), num_conv_pos_embeddings=8,
        num_conv_pos_embedding_groups=2,
    )
    directory = tmp_path / "wav2vec2"
    transformers.Wav2Vec2Model(config).save_pretrained(directory)
    return directory


def encoder_config(directory) -> AudioEncoderConfig:
    return AudioEncoderConfig(kind="pretrained", pretrained_dir=str(directory), dim=16, depth=1, heads=2, ff_dim=32,
                              dropout=0.0)


@pytest.mark.parametrize("frames", [37, 90])
def test_pretrained_encoder_shapes_and_frozen(tiny_wav2vec2, frames):
    enc = PretrainedSpeechEncoder(encoder_config(tiny_wav2vec2)).train()
    assert enc.input_kind == "waveform" and not enc.speech.training
    wave = torch.randn(2, frames * 1600, 2) * 0.1
    out = enc(wave)
    assert out.shape == (2, frames, 16)
    out.sum().backward()
    assert all(p.grad is None for p in enc.speech.parameters())
    assert enc.combine.weight.grad is not None


def _round_trips_without_its_directory(speech_dir, tmp_path, perturb: bool = False) -> None:
    cfg = BodyDiffusionConfig(body_dim=9, audio=encoder_config(speech_dir),
                              denoiser=FiLMTransformerConfig(dim=16, depth=1, heads=2, ff_dim=32, dropout=0.0))
    body = BodyDiffusion(cfg).eval()
    if perturb:  # zero-initialised layers would hide a weight that failed to load
        for p in body.parameters():
            p.data.add_(torch.randn_like(p) * 0.01)
    wave = torch.randn(1, 40 * 1600, 2) * 0.1
    motion = torch.randn(1, 40, 9)
    guide, _ = extract_guide_poses(motion)
    t = torch.tensor([100])
    with torch.no_grad():
        expected = body(motion, t, wave, guide)
    save_model(tmp_path / "body", body)
    shutil.rmtree(speech_dir)  # the checkpoint must carry the speech model itself
    loaded = load_model(tmp_path / "body")
    with torch.no_grad():
        torch.testing.assert_close(loaded(motion, t, wave, guide), expected)


def test_pretrained_encoder_in_a_model_round_trips_without_its_directory(tiny_wav2vec2, tmp_path):
    _round_trips_without_its_directory(tiny_wav2vec2, tmp_path)


class _StandInConfig:
    def __init__(self, hidden_size=12, **kw):
        self.hidden_size = hidden_size
        self.model_type = "stand-in"

    def to_json_string(self):
        return json.dumps({"model_type": self.model_type, "hidden_size": self.hidden_size})


class _StandInModel(nn.Module):
    """A 50 Hz conv "speech model" with the transformers call signature."""

    def __init__(self, config):
        super().__init__()
        self.config = config
        self.conv = nn.Conv1d(1, config.hidden_size, 400, stride=320)

    def forward(self, wave, output_hidden_states=False):
        h = self.conv(wave[:, None]).transpose(1, 2)
        return types.SimpleNamespace(last_hidden_state=h, hidden_states=(h, h))


@pytest.fixture
def stand_in_transformers(monkeypatch, tmp_path):
    directory = tmp_path / "speech"
    directory.mkdir()
    torch.manual_seed(0)
    saved = _StandInModel(_StandInConfig()).state_dict()
    fake = types.ModuleType("transformers")

    def from_pretrained(path):
        assert str(path) == str(directory)
        model = _StandInModel(_StandInConfig())
        model.load_state_dict(saved)
        return model

    fake.AutoModel = types.SimpleNamespace(from_pretrained=from_pretrained, from_config=_StandInModel)
    fake.AutoConfig = types.SimpleNamespace(for_model=lambda model_type, **kw: _StandInConfig(**kw))
    monkeypatch.setitem(sys.modules, "transformers", fake)
    return directory


def test_wrapper_logic_with_a_stand_in_model(stand_in_transformers, tmp_path):
    cfg = encoder_config(stand_in_transformers)
    enc = PretrainedSpeechEncoder(cfg).train()
    # the encoder keeps the speech model's config (a checkpoint rebuilds offline), without touching the caller's
    assert enc.config.pretrained_config == {"model_type": "stand-in", "hidden_size": 12}
    assert cfg.pretrained_config is None
    assert not enc.speech.training
    for frames in (37, 90):
        wave = torch.randn(2, frames * 1600, 2) * 0.1
        out = enc(wave)
        assert out.shape == (2, frames, 16)
        assert enc(wave, num_frames=frames - 2).shape == (2, frames - 2, 16)
    out.sum().backward()
    assert all(p.grad is None for p in enc.speech.parameters())
    # 48 kHz -> 16 kHz keeps a 1 kHz tone and removes a 12 kHz one
    n = torch.arange(48_000) / 48_000
    low, high = torch.sin(2 * torch.pi * 1000 * n), torch.sin(2 * torch.pi * 12_000 * n)
    assert enc._to_speech_rate(low[None]).shape[-1] == 16_000
    assert enc._to_speech_rate(low[None])[0, 100:-100].abs().max() > 0.9
    assert enc._to_speech_rate(high[None])[0, 100:-100].abs().max() < 0.01


def test_stand_in_round_trip(stand_in_transformers, tmp_path):
    _round_trips_without_its_directory(stand_in_transformers, tmp_path, perturb=True)
