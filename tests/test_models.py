"""Fast checks of the paper's networks at tiny sizes (CPU, well under a minute)."""

from __future__ import annotations

import dataclasses

import pytest
import torch

from gesticulate.audio.features import LogMelConfig, log_mel
from gesticulate.models import (
    AudioEncoderConfig,
    BodyDiffusion,
    BodyDiffusionConfig,
    FaceDiffusion,
    FaceDiffusionConfig,
    FiLMTransformerConfig,
    GuidePoseVQ,
    GuideTransformer,
    GuideTransformerConfig,
    LipRegressor,
    LipRegressorConfig,
    MelAudioEncoder,
    RVQConfig,
    count_parameters,
    extract_guide_poses,
    guide_positions,
    guide_track,
    guided_denoiser,
    load_model,
    nucleus_sample,
    preset,
    sample,
    save_model,
    with_ablation,
)
from gesticulate.generation.guide_track import receptive_field
from gesticulate.models.audio_encoder import PretrainedSpeechEncoder
from gesticulate.models.config import config_from_dict, config_to_dict
from gesticulate.models.diffusion import make_scheduler, solver_timesteps
from gesticulate.models.guidance import combine
from gesticulate.models.losses import masked_mse, velocity_loss

N_MELS, R, FACE, BODY, KP = 16, 4, 7, 11, 5
LENGTHS = (37, 90)


def audio_cfg(**kw) -> AudioEncoderConfig:
    return AudioEncoderConfig(n_mels=N_MELS, frames_per_motion_frame=R, dim=16, conv_blocks=1, depth=1, heads=2,
                              ff_dim=32, dropout=0.0, **kw)


def net_cfg(**kw) -> FiLMTransformerConfig:
    return FiLMTransformerConfig(**{**dict(dim=32, depth=2, heads=4, ff_dim=64, dropout=0.0), **kw})


def lip_cfg() -> LipRegressorConfig:
    return LipRegressorConfig(num_keypoints=KP, audio=audio_cfg(), dim=16, depth=1, heads=2, ff_dim=32, dropout=0.0)


def face_cfg(**kw) -> FaceDiffusionConfig:
    return FaceDiffusionConfig(face_dim=FACE, audio=audio_cfg(), lip=lip_cfg(), denoiser=net_cfg(cond_encoder_depth=1), **kw)


def body_cfg(**kw) -> BodyDiffusionConfig:
    return BodyDiffusionConfig(body_dim=BODY, audio=audio_cfg(), denoiser=net_cfg(), **kw)


def rvq_cfg() -> RVQConfig:
    return RVQConfig(pose_dim=BODY, latent_dim=8, hidden_dim=16, num_quantizers=4, codebook_size=32)


def guide_cfg() -> GuideTransformerConfig:
    return GuideTransformerConfig(codebook_size=32, num_quantizers=4, audio=audio_cfg(), dim=16, depth=2, heads=2,
                                  ff_dim=32, dropout=0.0)


def feats(b: int, t: int, seed: int = 0) -> torch.Tensor:
    return torch.randn(b, t * R, 2, N_MELS, generator=torch.Generator().manual_seed(seed)) * 2 - 5


def lengths_mask(lengths: list[int], t: int) -> torch.Tensor:
    return torch.arange(t)[None] < torch.tensor(lengths)[:, None]


@pytest.fixture(autouse=True)
def _seed():
    torch.manual_seed(0)


# --- audio -----------------------------------------------------------------------------------

def test_log_mel_is_aligned_to_motion_frames():
    cfg = LogMelConfig()
    wave = torch.zeros(37 * 1600 - 100, 2)  # a partial last frame is padded
    wave[10 * 1600 + 2 * 400 + 200, 0] = 1.0  # a click in feature frame 42 of the self channel
    f = log_mel(wave, cfg)
    assert f.shape == (37 * 4, 2, cfg.n_mels)
    energy = f[:, 0].mean(-1)
    assert energy.argmax().item() == 42
    assert torch.all(f[:, 1] == f[:, 1].min())  # the silent partner stays at the floor
    assert torch.equal(f, log_mel(wave.numpy(), cfg))  # deterministic, numpy accepted
    assert log_mel(torch.zeros(3, 1600 * 5, 2)).shape == (3, 20, 2, cfg.n_mels)


@pytest.mark.parametrize("t", LENGTHS)
def test_audio_encoder_any_length_and_channel_roles(t):
    enc = MelAudioEncoder(audio_cfg()).eval()
    x = feats(2, t)
    y = enc(x)
    assert y.shape == (2, t, 16)
    assert enc(x, num_frames=t + 3).shape == (2, t + 3, 16)
    swapped = enc(x.flip(2))  # self and partner exchanged
    assert not torch.allclose(y, swapped, atol=1e-4)


# --- lip regressor and diffusion networks ----------------------------------------------------

@pytest.mark.parametrize("t", LENGTHS)
def test_lip_regressor_shapes(t):
    lip = LipRegressor(lip_cfg())
    out = lip(feats(2, t))
    assert out.keypoints.shape == (2, t, KP, 3) and out.features.shape == (2, t, 16)
    loss = lip.training_loss(feats(2, t), torch.randn(2, t, KP, 3), lengths_mask([t, t - 5], t))["loss"]
    loss.backward()
    assert torch.isfinite(loss)


@pytest.mark.parametrize("t", LENGTHS)
@pytest.mark.parametrize("ablation", ["full", "w/o L", "uncond"])
def test_face_diffusion_shapes(t, ablation):
    face = FaceDiffusion(with_ablation(face_cfg(), ablation))
    x, steps = torch.randn(2, t, FACE), torch.tensor([3, 900])
    assert face(x, steps, feats(2, t)).shape == (2, t, FACE)
    out = face.training_loss(x, feats(2, t), lengths_mask([t, t - 9], t), torch.rand(2, t) > 0.2)
    out["loss"].backward()
    assert torch.isfinite(out["loss"])


def test_face_lip_regressor_is_frozen():
    lip = LipRegressor(lip_cfg())
    face = FaceDiffusion(face_cfg(), lip_regressor=lip).train()
    assert not face.lip_regressor.training and not any(p.requires_grad for p in face.lip_regressor.parameters())
    face.training_loss(torch.randn(2, 37, FACE), feats(2, 37))["loss"].backward()
    assert all(p.grad is None for p in face.lip_regressor.parameters())
    assert count_parameters(face) < count_parameters(face, trainable_only=False)


@pytest.mark.parametrize("t", LENGTHS)
@pytest.mark.parametrize("ablation", ["full", "w/o P", "w/o A", "uncond"])
def test_body_diffusion_shapes(t, ablation):
    body = BodyDiffusion(with_ablation(body_cfg(), ablation))
    motion = torch.randn(2, t, BODY)
    guide, _ = extract_guide_poses(motion)
    assert guide.shape == (2, -(-t // 30), BODY)
    assert body(motion, torch.tensor([0, 999]), feats(2, t), guide).shape == (2, t, BODY)
    out = body.training_loss(motion, feats(2, t), lengths_mask([t, t - 20], t))
    out["loss"].backward()
    assert set(out) == {"loss", "mse", "velocity"} and torch.isfinite(out["loss"])


# --- classifier-free guidance ----------------------------------------------------------------

def test_guidance_scale_one_is_conditional_zero_is_unconditional():
    body = BodyDiffusion(body_cfg()).eval()
    for p in body.denoiser.output_proj.parameters():  # leave the zero init so outputs differ
        torch.nn.init.normal_(p, std=0.5)
    t = 45
    audio, guide = feats(2, t), torch.randn(2, 2, BODY)
    x, steps = torch.randn(2, t, BODY), torch.tensor([500, 500])
    drop = torch.ones(2, dtype=torch.bool)
    with torch.no_grad():
        cond = body.encode_condition(audio, guide, t)
        uncond = body.encode_condition(audio, guide, t, cond_drop=drop, guide_drop=drop)
        x_c = body.denoiser(x, steps, cond)
        x_u = body.denoiser(x, steps, uncond)
        assert not torch.allclose(x_c, x_u, atol=1e-4)
        torch.testing.assert_close(guided_denoiser(body.denoiser, cond, uncond, 1.0)(x, steps), x_c)
        torch.testing.assert_close(guided_denoiser(body.denoiser, cond, uncond, 0.0)(x, steps), x_u)
        # the batched (cond + uncond in one forward) path, with a per-sample scale
        for s in (torch.tensor([1.0, 1.0]), torch.tensor([0.0, 0.0]), torch.tensor([2.5, -1.0])):
            got = guided_denoiser(body.denoiser, cond, uncond, s)(x, steps)
            torch.testing.assert_close(got, combine(x_c, x_u, s), atol=1e-5, rtol=1e-5)
        # and a scale per channel (the face's mouth and gaze have their own)
        s = torch.linspace(0.0, 3.0, BODY).reshape(1, 1, BODY)
        got = guided_denoiser(body.denoiser, cond, uncond, s)(x, steps)
        torch.testing.assert_close(got, x_u + s * (x_c - x_u), atol=1e-5, rtol=1e-5)


def test_cond_drop_uses_the_null_vector():
    face = FaceDiffusion(face_cfg()).eval()
    t = 40
    drop = torch.tensor([True, False])
    with torch.no_grad():
        c1 = face.encode_condition(feats(2, t, seed=1), t, cond_drop=drop)
        c2 = face.encode_condition(feats(2, t, seed=2), t, cond_drop=drop)
    null = face.denoiser.null_cond
    assert torch.equal(c1.memory[0], null.expand(t, -1)) and torch.equal(c1.pooled[0], face.denoiser.null_pooled)
    assert torch.equal(c1.memory[0], c2.memory[0])  # dropped: the audio does not matter
    assert not torch.allclose(c1.memory[1], c2.memory[1])
    # any length: the null is a vector broadcast over time, not a fixed-length table
    assert face.denoiser.null_cond.shape == (32,)


# --- diffusion sampling ----------------------------------------------------------------------

@pytest.mark.parametrize("sampler", ["ddim", "dpmsolver++"])
def test_sampling_is_finite_shaped_and_seeded(sampler):
    face = FaceDiffusion(face_cfg())
    for p in face.denoiser.output_proj.parameters():
        torch.nn.init.normal_(p, std=0.1)
    audio, t = feats(2, 37), 37
    run = lambda seed, **kw: face.sample(audio, t, guidance_scale=3.0, sampler=sampler, steps=5,  # noqa: E731
                                         generator=torch.Generator().manual_seed(seed), **kw)
    a, b, c = run(0), run(0), run(1)
    assert a.shape == (2, t, FACE) and torch.isfinite(a).all()
    assert torch.equal(a, b) and not torch.allclose(a, c)
    known = torch.randn(2, t, FACE)
    known_mask = torch.zeros(2, t, dtype=torch.bool)
    known_mask[:, :10] = True
    d = run(0, known=known, known_mask=known_mask)
    torch.testing.assert_close(d[:, :10], known[:, :10])
    assert torch.isfinite(d).all()


def test_a_spacing_below_one_puts_more_of_a_solves_steps_at_high_noise():
    even, dense = solver_timesteps(8), solver_timesteps(8, spacing=0.6)
    assert even == [999, 856, 714, 571, 428, 285, 143, 0] and dense == [999, 911, 816, 714, 601, 471, 311, 0]
    assert sum(t > 500 for t in dense) > sum(t > 500 for t in even)
    long = solver_timesteps(1000, spacing=0.5)  # near the noisiest end they fall on the same timestep: kept once
    assert long == sorted(set(long), reverse=True) and long[0] == 999 and long[-1] == 0 and len(long) < 1000
    with pytest.raises(ValueError, match="spacing"):
        solver_timesteps(8, spacing=0)


def test_ddim_is_dpm_solver_of_order_one_and_solves_end_at_zero():
    from diffusers import DDIMScheduler

    assert solver_timesteps(20)[0] == 999 and solver_timesteps(20)[-1] == 0 and len(set(solver_timesteps(20))) == 20
    assert solver_timesteps(1) == [999]
    x0_of = lambda x, t: 0.5 * torch.tanh(x)  # noqa: E731  a denoiser whose x0 depends on its input
    ddim = DDIMScheduler(beta_schedule="squaredcos_cap_v2", prediction_type="sample", timestep_spacing="trailing",
                         clip_sample=False, set_alpha_to_one=True)
    ours = make_scheduler("ddim")
    ddim.set_timesteps(5)  # 999, 799, ..., 199, then alpha 1: the stride divides 1000, so it ends where ours does
    ours.set_timesteps(timesteps=ddim.timesteps.tolist())
    a = b = torch.randn(2, 5, 3, generator=torch.Generator().manual_seed(0))
    for t in ddim.timesteps:
        a = ddim.step(x0_of(a, t), t, a).prev_sample
        b = ours.step(x0_of(b, t), t, b).prev_sample
    torch.testing.assert_close(a, b)


def test_sample_function_with_a_plain_denoiser():
    target = torch.full((1, 12, 3), 0.7)
    out = sample(lambda x, t: target.expand_as(x), (2, 12, 3), steps=5, generator=torch.Generator().manual_seed(0))
    torch.testing.assert_close(out, target.expand(2, 12, 3))  # x0 prediction: the result is the x0


# --- losses ----------------------------------------------------------------------------------

def test_masked_losses_ignore_masked_frames():
    pred, target = torch.randn(2, 20, 3), torch.randn(2, 20, 3)
    mask = lengths_mask([20, 12], 20)
    other = target.clone()
    other[1, 12:] = float("nan")
    assert torch.equal(masked_mse(pred, target, mask), masked_mse(pred, other, mask))
    assert torch.equal(velocity_loss(pred, target, mask), velocity_loss(pred, other, mask))


def test_face_loss_ignores_padding_and_missing_faces():
    face = FaceDiffusion(face_cfg())
    for p in face.denoiser.output_proj.parameters():
        torch.nn.init.normal_(p, std=0.1)
    t = 50
    x, audio = torch.randn(2, t, FACE), feats(2, t)
    mask = lengths_mask([t, 30], t)
    valid = torch.ones(2, t, dtype=torch.bool)
    valid[0, 5:9] = False
    y = x.clone()
    y[1, 30:] = 100.0  # padding
    y[0, 5:9] = float("nan")  # missing face
    loss = lambda m: face.training_loss(m, audio, mask, valid, generator=torch.Generator().manual_seed(3))["loss"]  # noqa: E731
    torch.testing.assert_close(loss(x), loss(y), rtol=0, atol=1e-6)


def test_body_loss_ignores_padding():
    body = BodyDiffusion(body_cfg())
    for p in body.denoiser.output_proj.parameters():
        torch.nn.init.normal_(p, std=0.1)
    t = 75
    x, audio = torch.randn(2, t, BODY), feats(2, t)
    mask = lengths_mask([t, 40], t)
    y = x.clone()
    y[1, 40:] = 50.0  # padded frames, including the guide pose at frame 60
    loss = lambda m: body.training_loss(m, audio, mask, generator=torch.Generator().manual_seed(3))["loss"]  # noqa: E731
    torch.testing.assert_close(loss(x), loss(y), rtol=0, atol=1e-5)


def test_training_guide_poses_are_like_the_sampled_ones():
    """Exact keyframes by default; with config.guide_* they are jittered, passed through the VQ, noised and
    partly hidden, never taken from padding."""
    t = 95
    x = torch.arange(t, dtype=torch.float32)[None, :, None].expand(2, t, BODY).clone()  # each frame holds its index
    mask = lengths_mask([t, 70], t)
    exact, valid = BodyDiffusion(body_cfg()).training_guide_poses(x, mask)
    torch.testing.assert_close(exact[:, :, 0], torch.tensor([[0.0, 30, 60, 90]] * 2))
    assert valid.tolist() == [[True] * 4, [True, True, True, False]]  # frame 90 of the short clip is padding

    jitter = BodyDiffusion(dataclasses.replace(body_cfg(), guide_jitter=5))
    frames = torch.stack([jitter.training_guide_poses(x, mask)[0][..., 0] for _ in range(50)])
    offset = frames[:, 0] - torch.tensor([0.0, 30, 60, 90])
    assert offset.abs().max() <= 5 and offset.std() > 1  # within the jitter, and it moves
    assert frames[:, 1].max() <= 69  # never past the clip's last frame

    calls = []
    vq = lambda g: (calls.append(g.shape), g + 100.0)[1]  # noqa: E731 - a stand-in "reconstruction"
    through = BodyDiffusion(dataclasses.replace(body_cfg(), guide_vq_prob=1.0, guide_noise=0.1, guide_keyframe_drop=0.5))
    guide, kept = through.training_guide_poses(x, mask, vq, torch.Generator().manual_seed(0))
    assert calls == [(2, 4, BODY)]
    assert (guide[0, :, 0] - torch.tensor([100.0, 130, 160, 190])).abs().max() < 0.5  # reconstructed, then noised
    assert 0 < (~kept[0]).sum() < 4  # some keyframes hidden, not all
    out = through.training_loss(x, feats(2, t), mask, vq=vq)
    assert torch.isfinite(out["loss"])


def test_guide_track_interpolates_between_the_keyframes_that_count():
    guide = torch.tensor([[0.0, 30, 60, 90]])[..., None].expand(2, 4, 3).clone() * torch.tensor([1.0, 2.0])[:, None, None]
    positions = guide_positions(4)
    track = guide_track(guide, positions, None, 100)
    torch.testing.assert_close(track[0, :91, 0], torch.arange(91.0))  # each frame its own index
    assert (track[0, 91:] == 90).all()  # held after the last keyframe
    hidden = guide_track(guide, positions, torch.tensor([[True, False, True, True], [False, False, False, False]]), 100)
    torch.testing.assert_close(hidden[0, :61, 0], torch.arange(61.0))  # straight from frame 0 to 60
    assert (hidden[1] == 0).all()  # no keyframe counts: the mean
    late = guide_track(guide, positions, torch.tensor([[False, False, True, True]] * 2), 100)
    assert (late[0, :61, 0] == 60).all()  # held before the first that counts


def test_body_model_with_a_guide_track_uses_it_and_drops_it_with_the_guide():
    body = BodyDiffusion(body_cfg(guide_track=True))
    torch.nn.init.normal_(body.denoiser.output_proj.weight)  # zero at init: nothing would reach the track
    t = 61
    x, audio = torch.randn(2, t, BODY), feats(2, t)
    guide, _ = extract_guide_poses(x)
    nudged = guide.clone()
    nudged[:, 1] += 1.0
    track = lambda g, drop=None: body.encode_condition(audio, g, t, guide_drop=drop).track  # noqa: E731
    moved = (track(nudged) - track(guide)).abs().sum(-1)[0] > 0
    assert moved[1:60].all() and not moved[0] and not moved[60]  # only between frame 30's neighbours
    dropped = torch.ones(2, dtype=torch.bool)
    torch.testing.assert_close(track(guide, dropped), track(nudged, dropped))  # the null track
    body.training_loss(x, audio)["loss"].backward()
    assert body.denoiser.track_proj.weight.grad.abs().sum() > 0


def test_residual_body_model_diffuses_the_motion_minus_the_guide_track():
    body = BodyDiffusion(body_cfg(guide_track=True, guide_residual=True))  # output_proj zero at init: residual 0
    t = 61
    x, audio = torch.randn(2, t, BODY), feats(2, t)
    guide, _ = extract_guide_poses(x)
    track = guide_track(guide, guide_positions(guide.shape[1]), None, t)
    torch.testing.assert_close(body.training_loss(x, audio)["mse"], masked_mse(torch.zeros_like(x), x - track))
    g = torch.Generator().manual_seed(0)
    torch.testing.assert_close(body.sample(audio, t, guide, guidance_scale=2.0, steps=5, generator=g), track)
    known = torch.zeros(2, t, dtype=torch.bool)
    known[:, :10] = True
    out = body.sample(audio, t, guide, steps=5, known=x, known_mask=known, generator=g)
    torch.testing.assert_close(out[:, :10], x[:, :10])  # in-painting keeps the given motion, not its residual
    torch.testing.assert_close(out[:, 10:], track[:, 10:])


def test_tiny_face_model_overfits_one_example():
    face = FaceDiffusion(dataclasses.replace(face_cfg(), cond_drop_prob=0.0))
    t = 30
    x, audio = torch.sin(torch.linspace(0, 6, t))[None, :, None].expand(1, t, FACE).clone(), feats(1, t)
    opt = torch.optim.Adam([p for p in face.parameters() if p.requires_grad], lr=3e-3)

    def eval_loss() -> float:
        with torch.no_grad():
            return sum(face.training_loss(x, audio, generator=torch.Generator().manual_seed(s))["mse"].item() for s in range(8)) / 8

    before = eval_loss()
    for step in range(60):
        opt.zero_grad()
        face.training_loss(x.expand(4, -1, -1), audio.expand(4, -1, -1, -1))["loss"].backward()
        opt.step()
    after = eval_loss()
    assert after < 0.5 * before, (before, after)


# --- residual VQ-VAE -------------------------------------------------------------------------

def test_rvq_round_trip_and_training_reduces_reconstruction():
    vq = GuidePoseVQ(rvq_cfg())
    data = torch.randn(8, 20, BODY, generator=torch.Generator().manual_seed(0)).cumsum(1) * 0.3
    tokens = vq.encode(data)
    assert tokens.shape == (8, 20, 4) and tokens.min() >= 0 and tokens.max() < 32
    assert vq.decode(tokens).shape == (8, 20, BODY)
    opt = torch.optim.Adam(vq.parameters(), lr=3e-3)
    vq.train()
    first = None
    for _ in range(40):
        out = vq.training_loss(data, torch.ones(8, 20, dtype=torch.bool))
        first = out["reconstruction"].item() if first is None else first
        opt.zero_grad()
        out["loss"].backward()
        opt.step()
    vq.eval()
    with torch.no_grad():
        last = vq.training_loss(data)["reconstruction"].item()
    assert last < 0.8 * first, (first, last)
    # causal: the tokens of the first keyframes do not depend on later ones
    later = data.clone()
    later[:, 10:] += 5.0
    assert torch.equal(vq.encode(data)[:, :10], vq.encode(later)[:, :10])


def test_pointwise_rvq_codes_each_keyframe_alone():
    vq = GuidePoseVQ(dataclasses.replace(rvq_cfg(), kernel_size=1))
    data = torch.randn(2, 12, BODY, generator=torch.Generator().manual_seed(0))
    tokens = vq.encode(data)
    moved = data.clone()
    moved[:, 5] += 5.0
    changed = (vq.encode(moved) != tokens).any(-1).any(0)
    assert changed[5] and not changed[:5].any() and not changed[6:].any()
    # and a keyframe decodes from its own tokens: the same pose, alone or in any sequence
    alone = vq.decode(tokens[:, 7:8])
    assert torch.allclose(vq.decode(tokens)[:, 7:8], alone, atol=1e-6)
    assert receptive_field(vq.decoder) == receptive_field(vq.encoder) == 1


# --- guide transformer -----------------------------------------------------------------------

@pytest.mark.parametrize("t", LENGTHS)
def test_guide_kv_cache_matches_full_forward(t):
    guide = GuideTransformer(guide_cfg()).eval()
    k = -(-t // 30)
    audio = feats(2, t)
    codes = torch.randint(0, 32, (2, k * 4))
    with torch.no_grad():
        full = guide(codes[:, :-1], audio)  # (B, S, C)
        assert full.shape == (2, k * 4, 32)
        state = guide.init_state(audio)
        rows = [guide.step(state)]  # start token only
        rows.append(guide.step(state, codes[:, :3]))  # a prefix in one go
        for j in range(3, k * 4 - 1):
            rows.append(guide.step(state, codes[:, j:j + 1]))
        cached = torch.cat(rows, dim=1)
    torch.testing.assert_close(cached, full, atol=1e-5, rtol=1e-5)


def test_guide_training_loss_and_any_length():
    guide = GuideTransformer(guide_cfg())
    for t in LENGTHS:
        k = -(-t // 30)
        out = guide.training_loss(torch.randint(0, 32, (2, k, 4)), feats(2, t), mask=lengths_mask([t, t - 31], t))
        out["loss"].backward()
        assert torch.isfinite(out["loss"])


def test_guide_trains_on_inputs_replaced_by_its_own_samples_or_random_codes():
    tokens, audio = torch.randint(0, 32, (2, 4, 4)), feats(2, 120)
    plain = GuideTransformer(guide_cfg())
    seen = {}
    for rates in ({}, {"own_token_rate": 0.5}, {"random_token_rate": 0.5}):
        guide = GuideTransformer(dataclasses.replace(guide_cfg(), **rates))
        guide.load_state_dict(plain.state_dict())
        fed = []
        run = guide._run
        guide._run = lambda ids, *a, **k: (fed.append(ids.clone()), run(ids, *a, **k))[1]  # noqa: E731
        out = guide.training_loss(tokens, audio, generator=torch.Generator().manual_seed(0))
        out["loss"].backward()
        seen[tuple(rates)] = fed[-1]
        assert torch.isfinite(out["loss"])
        guide.eval()  # sampling and evaluation feed the codes as they are
        fed.clear()
        guide.training_loss(tokens, audio)
        assert torch.equal(fed[-1], seen[()])
    share = {k: (v != seen[()]).float().mean().item() for k, v in seen.items()}
    assert share[()] == 0 and 0.1 < share[("random_token_rate",)] < 0.6 and 0.05 < share[("own_token_rate",)] < 0.6
    assert len(fed) == 1  # in eval no extra pass


def test_nucleus_sampling():
    logits = torch.randn(64, 50)
    assert torch.equal(nucleus_sample(logits, top_p=1e-9), logits.argmax(-1))
    assert torch.equal(nucleus_sample(logits, temperature=0.0), logits.argmax(-1))
    g = torch.Generator().manual_seed(0)
    draws = torch.stack([nucleus_sample(logits, top_p=0.5, generator=g) for _ in range(20)])
    probs = logits.softmax(-1)
    sorted_p, order = probs.sort(-1, descending=True)
    allowed = (sorted_p.cumsum(-1) - sorted_p) < 0.5
    for row in range(64):
        assert set(draws[:, row].tolist()) <= set(order[row][allowed[row]].tolist())


def test_guide_sampling_tokens_prefix_and_seed():
    guide = GuideTransformer(guide_cfg())
    audio = feats(2, 90)
    g = lambda: torch.Generator().manual_seed(5)  # noqa: E731
    a = guide.sample(audio, top_p=0.9, generator=g())
    assert a.shape == (2, 3, 4) and a.min() >= 0 and a.max() < 32
    assert torch.equal(a, guide.sample(audio, top_p=0.9, generator=g()))
    greedy = guide.sample(audio, top_p=0.0)
    # greedy sampling equals argmax of the full forward at every step
    with torch.no_grad():
        logits = guide.eval()(greedy.flatten(1)[:, :-1], audio)
    assert torch.equal(logits.argmax(-1), greedy.flatten(1))
    prefix = a[:, :1]
    b = guide.sample(audio, prefix=prefix, top_p=0.9, generator=g(), guidance_scale=2.0)
    assert b.shape == (2, 3, 4) and torch.equal(b[:, :1], prefix)
    assert guide.sample(audio, 5, top_p=0.9).shape == (2, 5, 4)


def test_a_guide_with_an_audio_lookahead_hears_each_keyframe_s_audio_up_to_its_frame_plus_the_lookahead():
    """A keyframe's logits stay when only later audio changes, and a window cut after it (a stream's first windows)
    gives it the whole clip's logits."""
    lookahead, past = 10, 1 + 1  # the lookahead, then the frames the mel conv and the one conv block read past one
    guide = GuideTransformer(dataclasses.replace(guide_cfg(), audio_lookahead=lookahead, num_people=2)).eval()
    person, audio = torch.tensor([1, 0]), feats(2, 120)
    codes = torch.randint(0, 32, (2, 4 * 4))
    with torch.no_grad():
        whole = guide(codes[:, :-1], audio, person=person)
        later = audio.clone()
        later[:, (30 + lookahead + past + 1) * R:] += 3.0
        moved = guide(codes[:, :-1], later, person=person)
        cut = guide(codes[:, : 2 * 4 - 1], audio[:, : 60 * R], 60, person=person)
        state = guide.init_state(audio[:, : 60 * R], 60, person=person)
        cached = torch.cat([guide.step(state), guide.step(state, codes[:, : 2 * 4 - 1])], 1)
    assert torch.equal(moved[:, : 2 * 4], whole[:, : 2 * 4])  # keyframes 0 and 1 (frames 0, 30)
    assert not torch.allclose(moved[:, 2 * 4:], whole[:, 2 * 4:])  # keyframe 2 hears the change
    torch.testing.assert_close(cut, whole[:, : 2 * 4], atol=1e-5, rtol=1e-5)
    torch.testing.assert_close(cached, cut, atol=1e-5, rtol=1e-5)
    # without a lookahead every keyframe hears the whole window
    plain = GuideTransformer(guide_cfg()).eval()
    with torch.no_grad():
        assert not torch.allclose(plain(codes[:, :-1], later)[:, :4], plain(codes[:, :-1], audio)[:, :4])
    with pytest.raises(ValueError, match="audio_lookahead=-1"):
        GuideTransformer(dataclasses.replace(guide_cfg(), audio_lookahead=-1))
    with pytest.raises(ValueError, match="for a causal guide"):
        GuideTransformer(dataclasses.replace(guide_cfg(), audio_lookahead=10, order="masked"))
    with pytest.raises(ValueError, match="causal needs the log_mel encoder"):
        PretrainedSpeechEncoder(AudioEncoderConfig(kind="pretrained", causal=True, pretrained_dir="unused"))


def test_masked_guide_sees_both_ways_trains_on_hidden_tokens_and_fills_in_after_a_prefix():
    config = dataclasses.replace(guide_cfg(), order="masked", decode_steps=4, confidence_noise=1.0)
    guide = GuideTransformer(config).eval()
    audio, codes = feats(2, 120), torch.randint(0, 32, (2, 16))
    with torch.no_grad():  # a later token changes the first one's logits: no causal mask
        first = lambda c: guide._run(guide._input_ids(c, 0), 0, guide.encode_audio(audio), None)[:, 0]  # noqa: E731
        later = codes.clone()
        later[:, -1] = (later[:, -1] + 1) % 32
        assert not torch.allclose(first(codes), first(later))
    fed = []
    run = guide._run
    guide._run = lambda ids, *a, **k: (fed.append(ids.clone()), run(ids, *a, **k))[1]  # noqa: E731
    guide.train()
    out = guide.training_loss(codes.reshape(2, 4, 4), audio, generator=torch.Generator().manual_seed(0))
    out["loss"].backward()
    hidden = fed[-1] == guide.start_token
    assert torch.isfinite(out["loss"]) and hidden.any(1).all() and fed[-1].shape == codes.shape
    fed.clear()
    prefix = codes.reshape(2, 4, 4)[:, :1]
    g = lambda: torch.Generator().manual_seed(3)  # noqa: E731
    a = guide.sample(audio, prefix=prefix, top_p=0.9, generator=g(), guidance_scale=2.0)
    assert a.shape == (2, 4, 4) and torch.equal(a[:, :1], prefix) and a.min() >= 0 and a.max() < 32
    assert len(fed) == 4  # decode_steps passes (cond and null audio in one batch)
    assert [int((f[:2] == guide.start_token).sum()) for f in fed] == [24, 22, 16, 8]  # cos schedule, 12 per row
    assert torch.equal(a, guide.sample(audio, prefix=prefix, top_p=0.9, generator=g(), guidance_scale=2.0))
    with pytest.raises(ValueError, match="teacher forcing"):
        guide(codes[:, :-1], audio)
    with pytest.raises(ValueError, match="order"):
        GuideTransformer(dataclasses.replace(guide_cfg(), order="sideways"))


# --- configs and checkpoints -----------------------------------------------------------------

def test_presets_and_config_round_trip():
    for name in ("small", "paper"):
        p = preset(name, body_dim=315, face_dim=52, num_lip_keypoints=24)
        assert p.body.body_dim == 315 and p.face.face_dim == 52 and p.lip.num_keypoints == 24
        for cfg in (p.lip, p.face, p.rvq, p.guide, p.body):
            assert config_from_dict(type(cfg), config_to_dict(cfg)) == cfg
    paper = preset("paper", body_dim=104, face_dim=256, num_lip_keypoints=338)
    assert (paper.face.denoiser.dim, paper.face.denoiser.depth, paper.face.denoiser.heads) == (512, 8, 8)
    assert (paper.body.denoiser.dim, paper.body.denoiser.depth, paper.body.denoiser.heads) == (256, 6, 8)
    assert (paper.guide.dim, paper.guide.depth) == (64, 6)
    assert (paper.rvq.num_quantizers, paper.rvq.codebook_size, paper.rvq.latent_dim) == (4, 1024, 64)
    assert not with_ablation(body_cfg(), "w/o P").use_guide_poses
    with pytest.raises(ValueError):
        with_ablation(face_cfg(), "w/o P")


def test_the_small_preset_drops_attention_weights_in_its_guide_only_and_older_configs_keep_their_dropout():
    from gesticulate.models.attention import Attention

    def attention_rates(model: torch.nn.Module) -> set[float]:
        return {m.dropout for m in model.modules() if isinstance(m, Attention)}

    small = preset("small", body_dim=315, face_dim=52, num_lip_keypoints=24)
    body = BodyDiffusion(small.body)
    assert attention_rates(body) == {0.0}
    assert {m.p for m in body.modules() if isinstance(m, torch.nn.Dropout)} == {0.1}  # the rest is as before
    assert attention_rates(FaceDiffusion(small.face)) == {0.0}  # its lip regressor too
    assert attention_rates(GuideTransformer(small.guide)) == {0.1}
    # a config saved before the field existed (a bundled model) trains as it was trained: dropout everywhere
    old = config_to_dict(small.body)
    old["denoiser"].pop("attention_dropout")
    old["audio"].pop("attention_dropout")
    assert attention_rates(BodyDiffusion(config_from_dict(BodyDiffusionConfig, old))) == {0.1}
    assert preset("paper", body_dim=104, face_dim=256, num_lip_keypoints=338).body.denoiser.attention_dropout is None


def test_save_load_round_trip(tmp_path):
    t = 37
    audio = feats(2, t)
    x, steps = torch.randn(2, t, FACE), torch.tensor([10, 700])
    motion = torch.randn(2, t, BODY)
    guide_poses, _ = extract_guide_poses(motion)
    vq = GuidePoseVQ(rvq_cfg())
    vq.training_loss(torch.randn(4, 20, BODY))  # initialise the codebooks
    cases = [
        (LipRegressor(lip_cfg()), lambda m: m(audio).keypoints),
        (FaceDiffusion(face_cfg()), lambda m: m(x, steps, audio)),
        (BodyDiffusion(body_cfg()), lambda m: m(motion, steps, audio, guide_poses)),
        (vq, lambda m: m.decode(m.encode(guide_poses))),
        (GuideTransformer(guide_cfg()), lambda m: m(torch.randint(0, 32, (2, 7), generator=torch.Generator().manual_seed(0)), audio)),
    ]
    for i, (model, run) in enumerate(cases):
        for p in model.parameters():  # make every weight matter, zero-initialised ones included
            p.data.add_(torch.randn_like(p) * 0.01)
        model.eval()
        save_model(tmp_path / str(i), model)
        loaded = load_model(tmp_path / str(i))
        assert type(loaded) is type(model) and loaded.config == model.config
        with torch.no_grad():
            assert torch.equal(run(model), run(loaded))


def test_set_feature_stats_reaches_every_encoder():
    from gesticulate.models import set_feature_stats

    face = FaceDiffusion(face_cfg())
    assert set_feature_stats(face, torch.full((N_MELS,), -4.0), torch.full((N_MELS,), 3.0)) == 2
    assert torch.all(face.lip_regressor.audio_encoder.feature_mean == -4.0)


@pytest.mark.skipif(not torch.cuda.is_available(), reason="needs a GPU")
def test_models_run_on_gpu_with_a_cpu_generator():
    dev = torch.device("cuda")
    g = torch.Generator().manual_seed(0)
    audio = feats(2, 45).to(dev)
    body = BodyDiffusion(body_cfg()).to(dev)
    motion = torch.randn(2, 45, BODY, device=dev)
    body.training_loss(motion, audio, generator=g)["loss"].backward()
    guide_poses, _ = extract_guide_poses(motion)
    assert body.sample(audio, 45, guide_poses, guidance_scale=2.0, steps=3, generator=g, sampler="dpmsolver++").device.type == "cuda"
    guide = GuideTransformer(guide_cfg()).to(dev)
    guide.training_loss(torch.randint(0, 32, (2, 2, 4), device=dev), audio, generator=g)["loss"].backward()
    assert guide.sample(audio, top_p=0.9, generator=g, guidance_scale=1.5).device.type == "cuda"
    vq = GuidePoseVQ(rvq_cfg()).to(dev)
    vq.training_loss(torch.randn(4, 20, BODY, device=dev))["loss"].backward()


# --- person-conditioned models (one model of several people, beyond the paper) ---------------------

PEOPLE = 3


def _person_models(num_people: int, seed: int = 5) -> dict[str, torch.nn.Module]:
    """Each model built from the same seed."""
    builders = {"face": lambda: FaceDiffusion(face_cfg(num_people=num_people)),
                "body": lambda: BodyDiffusion(body_cfg(num_people=num_people)),
                "guide": lambda: GuideTransformer(dataclasses.replace(guide_cfg(), num_people=num_people))}
    return {kind: (torch.manual_seed(seed), build())[1] for kind, build in builders.items()}


def _randomise(model: torch.nn.Module) -> torch.nn.Module:
    """Every weight matters, the zero-initialised FiLM gates and output layers included."""
    with torch.no_grad():
        for p in model.parameters():
            p.add_(torch.randn_like(p) * 0.3)
    return model.eval()


def test_person_free_models_keep_their_parameters_and_init_draws():
    """num_people = 0 creates nothing new; a person-conditioned model adds only its person embedding, last, so
    every other weight draws what it drew before."""
    from pathlib import Path

    from safetensors.torch import load_file

    from gesticulate.bundle import read_people
    from gesticulate.generation.defaults import DEFAULT_MODEL

    for kind in ("face", "body", "guide"):  # the bundled default model (of 4 people) loads its keys exactly
        fresh = load_model(Path(DEFAULT_MODEL) / kind)
        assert fresh.config.num_people == len(read_people(DEFAULT_MODEL))
        assert set(fresh.state_dict()) == set(load_file(Path(DEFAULT_MODEL) / kind / "model.safetensors"))
    plain, people = _person_models(0), _person_models(PEOPLE)
    for kind, model in plain.items():
        assert not any("person" in k for k in model.state_dict())
        state, with_people = model.state_dict(), people[kind].state_dict()
        added = set(with_people) - set(state)
        assert added == {"denoiser.person_embedding.weight" if kind != "guide" else "person_embedding.weight"}
        assert all(torch.equal(v, with_people[k]) for k, v in state.items())


def test_the_person_changes_the_output_and_is_required():
    t = 40
    audio, x, steps = feats(2, t), torch.randn(2, t, FACE), torch.tensor([300, 300])
    face = _randomise(FaceDiffusion(face_cfg(num_people=PEOPLE)))
    p0, p2 = torch.tensor([0, 0]), torch.tensor([2, 2])
    with torch.no_grad():
        assert not torch.allclose(face(x, steps, audio, person=p0), face(x, steps, audio, person=p2), atol=1e-4)
        torch.testing.assert_close(face(x, steps, audio, person=torch.tensor([0, 2]))[1],
                                   face(x, steps, audio, person=p2)[1])
    with pytest.raises(ValueError, match="person-conditioned.*pass person"):
        face(x, steps, audio)
    with pytest.raises(ValueError, match="out of range"):
        face(x, steps, audio, person=torch.tensor([0, PEOPLE]))
    with pytest.raises(ValueError, match="not person-conditioned"):
        FaceDiffusion(face_cfg())(x, steps, audio, person=p0)
    motion = torch.randn(2, t, BODY)
    body = _randomise(BodyDiffusion(body_cfg(num_people=PEOPLE)))
    out = body.training_loss(motion, audio, person=p0)
    assert torch.isfinite(out["loss"])
    with pytest.raises(ValueError, match="pass person"):
        body.training_loss(motion, audio)
    guide = _randomise(GuideTransformer(dataclasses.replace(guide_cfg(), num_people=PEOPLE)))
    codes = torch.randint(0, 32, (2, 7), generator=torch.Generator().manual_seed(0))
    with torch.no_grad():
        assert not torch.allclose(guide(codes, audio, person=p0), guide(codes, audio, person=p2), atol=1e-4)
    assert torch.isfinite(guide.training_loss(torch.randint(0, 32, (2, 2, 4)), audio, person=p0)["loss"])
    with pytest.raises(ValueError, match="pass person"):
        guide(codes, audio)


def test_guidance_drops_the_audio_but_keeps_the_person():
    """The null conditioning still carries who moves: the unconditional pass alone (scale 0) differs by person."""
    t = 40
    audio = feats(2, t)
    p0, p1 = torch.tensor([0, 0]), torch.tensor([1, 1])
    face = _randomise(FaceDiffusion(face_cfg(num_people=PEOPLE)))
    drop = torch.ones(2, dtype=torch.bool)
    with torch.no_grad():
        uncond = face.encode_condition(audio, t, cond_drop=drop, person=p1)
        assert torch.equal(uncond.pooled[0], face.denoiser.null_pooled)
        assert torch.equal(uncond.person, face.denoiser.person_embedding(p1))
    def run(model, person, **kw):
        return model.sample(audio, t, steps=3, generator=torch.Generator().manual_seed(0), person=person, **kw)

    body = _randomise(BodyDiffusion(body_cfg(num_people=PEOPLE)))
    guide_poses = torch.randn(2, 2, BODY)
    for scale in (0.0, 3.0):
        assert not torch.allclose(run(face, p0, guidance_scale=scale), run(face, p1, guidance_scale=scale), atol=1e-4)
        a = body.sample(audio, t, guide_poses, guidance_scale=scale, steps=3, person=p0,
                        generator=torch.Generator().manual_seed(0))
        b = body.sample(audio, t, guide_poses, guidance_scale=scale, steps=3, person=p1,
                        generator=torch.Generator().manual_seed(0))
        assert not torch.allclose(a, b, atol=1e-4)
    guide = _randomise(GuideTransformer(dataclasses.replace(guide_cfg(), num_people=PEOPLE)))
    with torch.no_grad():
        h = guide.audio_encoder(audio, t)
        null = guide._context(h, None, drop, p1)
        torch.testing.assert_close(null.pooled, guide.null_pooled + guide.person_embedding(p1))
    draws = [guide.sample(audio, 8, person=p, guidance_scale=0.0, generator=torch.Generator().manual_seed(1))
             for p in (p0, p1)]
    assert not torch.equal(*draws)


def test_a_person_conditioned_model_round_trips(tmp_path):
    model = _randomise(BodyDiffusion(body_cfg(num_people=PEOPLE)))
    save_model(tmp_path / "body", model)
    loaded = load_model(tmp_path / "body")
    assert loaded.config.num_people == PEOPLE
    x, steps, audio, guide = torch.randn(1, 30, BODY), torch.tensor([100]), feats(1, 30), torch.randn(1, 1, BODY)
    with torch.no_grad():
        assert torch.equal(model(x, steps, audio, guide, person=torch.tensor([2])),
                           loaded(x, steps, audio, guide, person=torch.tensor([2])))


# --- distillation -------------------------------------------------------------------------------


def _perturbed(model: torch.nn.Module) -> torch.nn.Module:
    with torch.no_grad():  # a fresh network's zero output layer would make every prediction 0
        for p in model.parameters():
            p.add_(0.1 * torch.randn_like(p))
    return model.eval()


def _student_losses(student: torch.nn.Module, loss, draws: int) -> tuple[list[int], dict[int, float]]:
    """`draws` losses of a student (its generator seeded 1): the frames each of its passes saw, and the loss by that."""
    lengths, losses = [], {}
    forward = student.denoiser.forward
    student.denoiser.forward = lambda x, *a, **k: (lengths.append(x.shape[1]), forward(x, *a, **k))[1]
    gen = torch.Generator().manual_seed(1)
    with torch.no_grad():
        for _ in range(draws):
            value = float(loss(student, gen)["loss"])
            losses[lengths[-1]] = value
    return lengths, losses


def test_a_teacher_solve_and_its_ddim_x0_are_exact_for_a_denoiser_of_one_clean_motion():
    """A denoiser that always predicts the same x0 makes every solver step a DDIM step to it: the teacher's landing
    point at the next timestep must give that x0 back, and a solve to the end must be it."""
    from gesticulate.models.diffusion import NoiseSchedule
    from gesticulate.models.distillation import ddim_x0, teacher_solve

    schedule, x0 = NoiseSchedule(), torch.randn(2, 12, 3, generator=torch.Generator().manual_seed(0))
    x_s = schedule.add_noise(x0, torch.randn_like(x0), torch.full((2,), 749))
    x_t = teacher_solve(lambda x, t: x0, x_s, 749, 500, 5)
    assert not torch.allclose(x_t, x0, atol=0.1)  # still noisy at t = 500
    assert torch.allclose(ddim_x0(x_s, x_t, 749, 500, schedule), x0, atol=1e-5)
    assert torch.allclose(teacher_solve(lambda x, t: x0, x_s, 749, None, 5), x0, atol=1e-5)


def test_a_student_equal_to_its_unguided_one_step_teacher_has_nothing_to_learn():
    """With guidance 1 (the conditional pass alone) and one teacher step per student step to the clean face, the
    target is the teacher's own x0, so a student with the teacher's weights scores a loss of 0; any other student
    does not, and its loss reaches every trainable parameter but the frozen lip regressor's."""
    from gesticulate.models.config import FewStepConfig
    from gesticulate.models.distillation import face_distillation_loss

    config = dataclasses.replace(face_cfg(), few_step=FewStepConfig(timesteps=(999,), teacher_steps=1,
                                                                             guidance_face=1.0, guidance_mouth=1.0,
                                                                             guidance_gaze=1.0))
    torch.manual_seed(0)
    teacher = _perturbed(FaceDiffusion(dataclasses.replace(config, few_step=None)))
    student = FaceDiffusion(config).eval()
    student.load_state_dict(teacher.state_dict())
    face, audio = torch.randn(2, 30, config.face_dim), feats(2, 30)
    with torch.no_grad():
        assert float(face_distillation_loss(student, teacher, face, audio)["loss"]) < 1e-10
    other = FaceDiffusion(config).train()
    loss = face_distillation_loss(other, teacher, face, audio)["loss"]
    loss.backward()
    assert float(loss.detach()) > 1e-3
    trainable = [p for p in other.parameters() if p.requires_grad]
    assert trainable and all(p.grad is not None for p in trainable)
    assert all(p.grad is None for p in other.lip_regressor.parameters())


def test_a_student_of_prefixes_sees_a_window_s_first_frames_against_the_teacher_s_whole_window():
    """With shortest_prefix the student sees the first c frames of each window (c from it to the whole window, in
    guide strides) and learns the teacher's targets there from the whole window: a student with the teacher's own
    weights then has something to learn (the teacher reads frames and audio after the cut), none when c is the whole
    window."""
    from gesticulate.models.config import FewStepConfig
    from gesticulate.models.distillation import face_distillation_loss

    unguided = dict(timesteps=(999,), teacher_steps=1, guidance_face=1.0, guidance_mouth=1.0, guidance_gaze=1.0)
    torch.manual_seed(0)
    teacher = _perturbed(FaceDiffusion(face_cfg()))
    face, audio = torch.randn(2, 90, teacher.config.face_dim), feats(2, 90)
    for shortest, seen in ((30, {30, 60, 90}), (90, {90})):
        student = FaceDiffusion(dataclasses.replace(face_cfg(), few_step=FewStepConfig(**unguided,
                                                                                      shortest_prefix=shortest)))
        student.load_state_dict(teacher.state_dict())
        student.eval()
        lengths, losses = _student_losses(
            student, lambda m, gen: face_distillation_loss(m, teacher, face, audio, generator=gen), 24)
        assert set(lengths) == seen
        assert losses[90] < 1e-10 and all(v > 1e-6 for c, v in losses.items() if c < 90)
    with pytest.raises(ValueError, match="multiple of 30"):
        FewStepConfig(**unguided, shortest_prefix=45)


def test_a_distilled_face_samples_in_one_conditional_pass_a_timestep():
    from gesticulate.models.config import FewStepConfig

    few = FewStepConfig(2.5, 1.5, 3.0)
    face = FaceDiffusion(dataclasses.replace(face_cfg(), few_step=few)).eval()
    batches = []
    forward = face.denoiser.forward
    face.denoiser.forward = lambda x, *a, **k: (batches.append(x.shape[0]), forward(x, *a, **k))[1]
    out = face.sample(feats(3, 30), 30, guidance_scale=2.5, steps=20)
    assert out.shape == (3, 30, face.config.face_dim) and torch.isfinite(out).all()
    assert batches == [3] * len(few.timesteps)  # no unconditional pass, its own steps


def test_a_body_student_of_prefixes_learns_the_teacher_s_whole_window_on_its_own_track():
    """The body distilled alike: a residual student with its unguided one-step teacher's weights has nothing to learn
    from the whole window, and something from a prefix (its guide poses end there, its track is held after the last
    one), for prefixes that end at any frame; its loss reaches every parameter."""
    from gesticulate.models.config import BodyFewStepConfig
    from gesticulate.models.distillation import body_distillation_loss

    config = body_cfg(guide_track=True, guide_residual=True)
    torch.manual_seed(0)
    teacher = _perturbed(BodyDiffusion(config))
    body, audio = torch.randn(2, 75, BODY), feats(2, 75)
    for shortest, seen in ((30, set(range(30, 76))), (0, {75})):
        few = BodyFewStepConfig(1.0, timesteps=(999,), teacher_steps=1, shortest_prefix=shortest)
        student = BodyDiffusion(dataclasses.replace(config, few_step=few))
        student.load_state_dict(teacher.state_dict())
        student.eval()
        draw = lambda m, gen: body_distillation_loss(m, teacher, body, audio, generator=gen)  # noqa: E731
        lengths, losses = _student_losses(student, draw, 40 if shortest else 3)
        assert set(lengths) <= seen and len(set(lengths)) > (10 if shortest else 0)
        assert all(v > 1e-6 if c < 75 else v < 1e-10 for c, v in losses.items())
    other = BodyDiffusion(dataclasses.replace(config, few_step=few)).train()
    loss = body_distillation_loss(other, teacher, body, audio)["loss"]
    loss.backward()
    assert float(loss.detach()) > 1e-3 and all(p.grad is not None for p in other.parameters() if p.requires_grad)


def test_a_distilled_body_samples_in_one_conditional_pass_a_timestep():
    from gesticulate.models.config import BodyFewStepConfig

    few = BodyFewStepConfig(2.0)
    body = BodyDiffusion(body_cfg(few_step=few)).eval()
    batches = []
    forward = body.denoiser.forward
    body.denoiser.forward = lambda x, *a, **k: (batches.append(x.shape[0]), forward(x, *a, **k))[1]
    out = body.sample(feats(3, 30), 30, torch.randn(3, 1, BODY), guidance_scale=2.0, steps=20)
    assert out.shape == (3, 30, BODY) and torch.isfinite(out).all()
    assert batches == [3] * len(few.timesteps)
