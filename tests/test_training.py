"""Training: datasets, recipes, the five Lightning modules, bundles, resume, the CLI (tiny sizes, CPU)."""

from __future__ import annotations

import dataclasses
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
import torch
from conftest import make_corpus
from lightning.pytorch.callbacks import Callback
from safetensors.torch import save_file
from typer.testing import CliRunner

from gesticulate.audio.features import LogMelConfig
from gesticulate.data.corpus import Corpus
from gesticulate.data.layout import CorpusError
from gesticulate.data.feature_cache import cache_dir, corpus_feature_stats, scenes_feature_stats
from gesticulate.data.windows import TrainingWindows, WindowConfig
from gesticulate.models import (
    KINDS,
    AudioEncoderConfig,
    BodyDiffusion,
    FaceDiffusion,
    FiLMTransformerConfig,
    GuidePoseVQ,
    GuideTransformer,
    LipRegressor,
    load_model,
    preset,
)
from gesticulate.rig import MANNEQUIN
from gesticulate.training import Recipe, TrainingError, ablation_slug, model_dir, recipe, train_all, train_model
from gesticulate.training.callbacks import ema_decay_at
from gesticulate.training.datasets import ModelWindows, StepSampler, WindowInputs, silence_level
from gesticulate.training.lip_targets import LipKeypointStats
from gesticulate.training.modules import module_class
from gesticulate.training.recipes import lr_factor
from gesticulate.training.train import _lip_stats

WINDOW = WindowConfig(min_frames=60, max_frames=90, keyframe_step=30)  # 3 s windows keep the tests fast
RECIPE = Recipe(steps=3, batch_size=2, lr=1e-3, checkpoint_every=2, val_every=3, val_batches=1)
FEATURES = LogMelConfig()


def tiny_configs(body_dim: int, face_dim: int, lip_keypoints: int = 24):
    """The small preset shrunk to a few thousand parameters, dropout off."""
    p = preset("small", body_dim=body_dim, face_dim=face_dim, num_lip_keypoints=lip_keypoints)
    audio = AudioEncoderConfig(dim=16, conv_blocks=1, depth=1, heads=2, ff_dim=32, dropout=0.0)
    net = FiLMTransformerConfig(dim=32, depth=1, heads=2, ff_dim=64, dropout=0.0, cond_encoder_depth=1)
    p.lip = dataclasses.replace(p.lip, audio=audio, dim=16, depth=1, heads=2, ff_dim=32, dropout=0.0)
    p.face = dataclasses.replace(p.face, audio=audio, lip=p.lip, denoiser=net)
    p.body = dataclasses.replace(p.body, audio=audio, denoiser=dataclasses.replace(net, cond_encoder_depth=0))
    p.rvq = dataclasses.replace(p.rvq, latent_dim=8, hidden_dim=16, codebook_size=32)
    p.guide = dataclasses.replace(p.guide, audio=audio, dim=16, depth=1, heads=2, ff_dim=32, dropout=0.0,
                                  codebook_size=32)
    return p


def tiny(**kw) -> dict:
    return dict(recipe=RECIPE, window=WINDOW, progress=False, **kw)


pytestmark = pytest.mark.usefixtures("one_thread")


@pytest.fixture(scope="module")
def rig_corpus(tmp_path_factory) -> Path:
    """8 scenes x 700+ frames of our rig: random motion, faces in [0, 1] so lip keypoints mean something."""
    d = make_corpus(tmp_path_factory.mktemp("rig") / "corpus", MANNEQUIN.body_dim, MANNEQUIN.face_dim)
    for path in d.glob("*_face_expression.npy"):
        np.save(path, (1.0 / (1.0 + np.exp(-np.load(path)))).astype(np.float32))
    MANNEQUIN.save(d)
    return d


@pytest.fixture(scope="module")
def rig_configs():
    return tiny_configs(MANNEQUIN.body_dim, MANNEQUIN.face_dim)


@pytest.fixture(scope="module")
def bundle(rig_corpus, rig_configs, tmp_path_factory) -> tuple[Path, list]:
    """`train all` once, end to end; the tests below read what it wrote."""
    out = tmp_path_factory.mktemp("bundle") / "out"
    results = train_all(rig_corpus, out, configs=rig_configs, **tiny())
    return out, results


# --- data -------------------------------------------------------------------------------------------

def test_items_carry_features_and_lip_targets_cut_to_the_window(rig_corpus):
    corpus = Corpus(rig_corpus)
    lip = _lip_stats(corpus)
    windows = ModelWindows(corpus, "train", WINDOW, WindowInputs(features=FEATURES, lip=lip), seed=3)
    plain = TrainingWindows(corpus, "train", dataclasses.replace(WINDOW, with_audio=False), seed=3)
    for i in (0, 5, 17):
        item, ref = windows[i], plain[i]
        assert torch.equal(item["body"], ref["body"]) and int(item["start"]) == int(ref["start"])  # same draw
        n, start = int(item["length"]), int(item["start"])
        name, s, frames = windows.locate(i)
        assert (s, frames) == (start, n)
        assert "audio" not in item
        assert item["features"].shape == (90 * 4, 2, 80)
        from gesticulate.data.feature_cache import scene_features

        expected = np.asarray(scene_features(corpus, name, FEATURES)[start * 4 : (start + n) * 4], np.float32)
        assert np.array_equal(item["features"][: n * 4].numpy(), expected)
        assert torch.all(item["features"][n * 4 :] == silence_level(FEATURES))  # padding is silence
        kp = item["lip_keypoints"]
        assert kp.shape == (90, 24, 3) and torch.all(kp[n:] == 0)
        from gesticulate.training.lip_targets import scene_lip_keypoints

        raw = scene_lip_keypoints(corpus, name)[start : start + n]
        assert np.allclose(lip.denormalise(kp[:n].numpy()), raw, atol=1e-6)


def test_lip_stats_normalise_round_trip(tmp_path):
    pts = np.random.default_rng(0).normal(0.01, 0.002, (50, 24, 3)).astype(np.float32)
    stats = LipKeypointStats(pts.mean(0), 0.002)
    stats.save(tmp_path / "s.npz")
    again = LipKeypointStats.load(tmp_path / "s.npz")
    assert np.allclose(again.denormalise(again.normalise(pts)), pts, atol=1e-7)


def test_feature_stats_match_the_pooled_definition(rig_corpus):
    from gesticulate.audio.features import feature_stats
    from gesticulate.data.feature_cache import scene_features

    corpus = Corpus(rig_corpus)
    names = corpus.split["train"]
    mean, std = corpus_feature_stats(corpus, names, FEATURES)
    allf = torch.cat([torch.from_numpy(np.asarray(scene_features(corpus, n), np.float32)) for n in names])
    ref_mean, ref_std = feature_stats(allf[None])
    assert np.allclose(mean, ref_mean.numpy(), atol=1e-3) and np.allclose(std, ref_std.numpy(), atol=1e-3)


def test_step_sampler_draws_the_windows_of_each_step_wherever_it_starts():
    s = StepSampler(batches=3, batch_size=2)
    first, second = list(s), list(s)
    assert first == list(range(6)) and second == list(range(6, 12)) and len(s) == 6  # new windows every epoch
    resumed = StepSampler(batches=3, batch_size=2)
    resumed.steps_done = lambda: 4  # a run resumed at step 4
    assert list(resumed)[:4] == second[2:]


# --- recipes ---------------------------------------------------------------------------------------

def test_lr_schedules():
    r = Recipe(steps=100, batch_size=1, lr=1.0, warmup_steps=9, schedule="cosine", min_lr_ratio=0.1)
    assert lr_factor(0, r) == pytest.approx(0.1)
    assert lr_factor(9, r) == pytest.approx(1.0)
    assert lr_factor(100, r) == pytest.approx(0.1)
    g = recipe("guide", "paper")
    assert (g.lr, g.weight_decay, g.warmup_steps, g.betas) == (2e-4, 0.1, 5000, (0.9, 0.99))
    assert lr_factor(60_000, g) == pytest.approx(0.1)
    assert recipe("face", "paper").schedule == "constant" and recipe("body", "paper").ema_decay
    s = recipe("guide", "paper").scaled(0.01)
    assert (s.steps, s.warmup_steps, s.milestones) == (1000, 50, (500, 4000))
    assert recipe("vq", "small").with_steps(50).warmup_steps <= 5
    assert ema_decay_at(0, 0.9999) == pytest.approx(0.1) and ema_decay_at(10**7, 0.9999) == 0.9999


def test_ablation_directories():
    assert ablation_slug("w/o P") == "wo-P" and ablation_slug("uncond") == "uncond"
    assert model_dir("O", "body", "w/o P") == Path("O/body-wo-P") and model_dir("O", "lip") == Path("O/lip")


# --- modules ---------------------------------------------------------------------------------------

def _batch(corpus: Corpus, kind: str, model, lip=None, n: int = 2) -> dict:
    from gesticulate.training.modules import audio_input

    window = dataclasses.replace(WINDOW, padding=not KINDS[kind].whole_windows)
    inputs = WindowInputs(features=FEATURES if audio_input(model) == "features" else None, lip=lip)
    ds = ModelWindows(corpus, "train", window, inputs)
    return torch.utils.data.default_collate([ds[i] for i in range(n)])


def test_every_trainable_parameter_gets_a_gradient(rig_corpus, rig_configs):
    """So DDP works without find_unused_parameters."""
    corpus = Corpus(rig_corpus)
    lip_model = LipRegressor(rig_configs.lip)
    vq = GuidePoseVQ(rig_configs.rvq)
    face = FaceDiffusion(rig_configs.face, lip_regressor=LipRegressor(rig_configs.lip))
    models = {"lip": lip_model, "face": face, "vq": vq, "guide": GuideTransformer(rig_configs.guide),
              "body": BodyDiffusion(rig_configs.body)}
    for kind, model in models.items():
        torch.manual_seed(0)
        module = module_class(KINDS[kind])(model, RECIPE, {"vq": vq})
        module.train()
        batch = _batch(corpus, kind, model, _lip_stats(corpus) if KINDS[kind].learns_lip_keypoints else None)
        module.losses(batch)["loss"].backward()
        missing = [name for name, p in module.named_parameters() if p.requires_grad and p.grad is None]
        assert not missing, (kind, missing[:5])


def test_a_guide_told_to_pad_trains_on_short_windows(rig_corpus, rig_configs):
    """A guide for a stream's first windows: padded ones of 1 s and up, their keyframes past the end unscored."""
    vq, guide = GuidePoseVQ(rig_configs.rvq), GuideTransformer(rig_configs.guide)
    window = WindowConfig(min_frames=30, max_frames=90, keyframe_step=30, padding=True)
    ds = ModelWindows(Corpus(rig_corpus), "train", window, WindowInputs(features=FEATURES))
    items = [ds[i] for i in range(12)]
    assert min(int(item["mask"].sum()) for item in items) < 60  # some hold one or two keyframes of three
    batch = torch.utils.data.default_collate(items)
    assert torch.isfinite(module_class(KINDS["guide"])(guide, RECIPE, {"vq": vq}).losses(batch)["loss"])
    guide.eval()
    tokens = vq.encode(batch["keyframes"])
    past = torch.arange(3)[None, :, None] >= batch["keyframe_length"][:, None, None]
    keyframes = torch.arange(3)[None] < batch["keyframe_length"][:, None]
    loss, loss_moved = (guide.training_loss(t, batch["features"], 90, batch["mask"], keyframes,
                                            torch.Generator().manual_seed(0))["loss"]
                        for t in (tokens, torch.where(past, (tokens + 1) % rig_configs.rvq.codebook_size, tokens)))
    assert past.any() and torch.allclose(loss, loss_moved)
    mixed = ModelWindows(Corpus(rig_corpus), "train", dataclasses.replace(window, whole_share=0.5), WindowInputs())
    lengths = [int(mixed[i]["mask"].sum()) for i in range(24)]
    assert 90 in lengths and min(lengths) < 90  # half of them whole, the rest 1 s and up
    with pytest.raises(ValueError, match="whole_share"):
        dataclasses.replace(window, whole_share=1.5)


def test_diffusion_loss_goes_down_on_a_repeated_batch(rig_corpus, rig_configs):
    corpus = Corpus(rig_corpus)
    model = BodyDiffusion(rig_configs.body)
    module = module_class(KINDS["body"])(model, Recipe(steps=40, batch_size=2, lr=3e-3, warmup_steps=3))
    batch = _batch(corpus, "body", model)
    opt = module.configure_optimizers()
    optimizer, scheduler = opt["optimizer"], opt["lr_scheduler"]["scheduler"]
    losses = []
    for _ in range(40):
        torch.manual_seed(0)  # the same noise level, noise and dropped conditions each step
        loss = module.losses(batch)["loss"]
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        scheduler.step()
        losses.append(loss.item())
    assert np.mean(losses[-5:]) < 0.6 * np.mean(losses[:5]), losses


# --- end to end ------------------------------------------------------------------------------------

def test_train_all_writes_a_complete_bundle(bundle, rig_corpus):
    out, results = bundle
    assert [r.kind for r in results] == ["lip", "face", "vq", "guide", "body"]
    assert all(not r.skipped and r.steps == RECIPE.steps for r in results)
    for name in ("rig.json", "data_stats.npz", "feature_stats.npz"):
        assert (out / name).is_file()
    assert json.loads((out / "rig.json").read_text())["name"] == MANNEQUIN.name
    with np.load(out / "data_stats.npz") as stats:
        assert np.allclose(stats["pose_mean"], Corpus(rig_corpus).stats.pose_mean)
    for kind in ("lip", "face", "vq", "guide", "body"):
        record = json.loads((out / kind / "training.json").read_text())
        assert record["steps"] == RECIPE.steps and record["seconds_per_step"] > 0
        assert (out / kind / "run" / "checkpoints" / "last.ckpt").is_file()
        assert (out / kind / "run" / "logs" / "version_0" / "metrics.csv").is_file()
    assert (out / "lip" / "lip_keypoint_stats.npz").is_file()
    metrics = (out / "body" / "run" / "logs" / "version_0" / "metrics.csv").read_text().splitlines()[0]
    assert all(term in metrics for term in ("train/loss", "train/mse", "train/velocity", "val/loss"))


def test_the_bundle_loads_as_a_pipeline_bundle(bundle):
    from gesticulate.bundle import load_bundle

    loaded = load_bundle(bundle[0])
    assert loaded.rig.name == MANNEQUIN.name and loaded.guide is not None and loaded.face.lip_regressor is not None


@pytest.mark.parametrize("kind", ["lip", "face", "vq", "guide", "body"])
def test_exported_models_load_and_run(bundle, kind):
    out, _ = bundle
    model = load_model(out / kind)
    with np.load(out / "feature_stats.npz") as fs:
        mean = torch.from_numpy(fs["mean"])
    feats = torch.randn(1, 30 * 4, 2, 80) - 5
    if kind == "lip":
        y = model(feats, 30).keypoints
        assert y.shape == (1, 30, 24, 3)
        assert torch.allclose(model.audio_encoder.feature_mean, mean)  # the corpus' feature stats went in
    elif kind == "face":
        assert model.lip_regressor is not None
        y = model.sample(feats, 30, steps=2)
        assert y.shape == (1, 30, MANNEQUIN.face_dim)
    elif kind == "vq":
        tokens = model.encode(torch.randn(1, 3, MANNEQUIN.body_dim))
        y = model.decode(tokens)
        assert tokens.shape == (1, 3, model.config.num_quantizers) and y.shape == (1, 3, MANNEQUIN.body_dim)
    elif kind == "guide":
        y = model.sample(feats, 1)
        assert y.shape == (1, 1, model.config.num_quantizers) and int(y.max()) < model.config.codebook_size
    else:
        y = model.sample(feats, 30, torch.randn(1, 1, MANNEQUIN.body_dim), steps=2)
        assert y.shape == (1, 30, MANNEQUIN.body_dim)
    assert torch.isfinite(y.float()).all()


def test_finished_models_are_not_retrained_and_features_are_cached_once(bundle, rig_corpus, rig_configs):
    out, _ = bundle
    corpus = Corpus(rig_corpus)
    cached = sorted(cache_dir(corpus, FEATURES).glob("*.npy"))
    assert len(cached) == len(corpus.split["train"] + corpus.split["val"])
    mtimes = {p: p.stat().st_mtime_ns for p in cached}
    weights = (out / "body" / "model.safetensors").stat().st_mtime_ns
    again = train_all(rig_corpus, out, configs=rig_configs, **tiny())
    assert all(r.skipped for r in again)
    assert (out / "body" / "model.safetensors").stat().st_mtime_ns == weights
    ablated = train_model("body", rig_corpus, out, configs=rig_configs, ablation="w/o P", **tiny())
    assert ablated.directory == out / "body-wo-P" and not load_model(ablated.directory).config.use_guide_poses
    assert {p: p.stat().st_mtime_ns for p in cached} == mtimes  # a second model read the cache, nothing recomputed


def test_a_run_starts_from_a_trained_model_of_the_same_config_only(bundle, rig_corpus, rig_configs, tmp_path):
    out, _ = bundle
    (tmp_path / "out").mkdir()
    shutil.copytree(out / "vq", tmp_path / "out" / "vq")
    still = dict(recipe=dataclasses.replace(RECIPE, lr=0.0), window=WINDOW, progress=False)  # lr 0: nothing moves
    result = train_model("guide", rig_corpus, tmp_path / "out", configs=rig_configs, start_from=out / "guide", **still)
    start, trained = load_model(out / "guide").state_dict(), load_model(result.directory).state_dict()
    assert start.keys() == trained.keys() and all(torch.equal(start[k], trained[k]) for k in start)
    record = json.loads((result.directory / "training.json").read_text())
    assert record["start_from"] == {"model": "guide", "steps": RECIPE.steps}
    wider = dataclasses.replace(rig_configs, guide=dataclasses.replace(rig_configs.guide, dim=32))
    with pytest.raises(TrainingError, match="another config"):
        train_model("guide", rig_corpus, tmp_path / "b", configs=wider, start_from=out / "guide", **still)
    with pytest.raises(TrainingError, match="not a GuideTransformer"):
        train_model("guide", rig_corpus, tmp_path / "b", configs=rig_configs, start_from=out / "vq", **still)
    with pytest.raises(TrainingError, match="no finished model"):
        train_model("guide", rig_corpus, tmp_path / "b", configs=rig_configs, start_from=tmp_path, **still)


def test_a_face_started_from_another_trains_on_out_s_lip_regressor(bundle, rig_corpus, rig_configs, tmp_path):
    """start_from: the start's weights but for the lip regressor inside the face, which stays OUT/lip's."""
    out, _ = bundle
    shutil.copytree(out / "lip", tmp_path / "lip")
    lip = load_model(tmp_path / "lip")
    with torch.no_grad():  # another lip regressor than the one inside the face it starts from
        for p in lip.parameters():
            p.add_(1.0)
    save_file(lip.state_dict(), str(tmp_path / "lip" / "model.safetensors"))
    # lr 0: nothing moves; the weights' EMA neither, not even by rounding, frozen or not
    still = dict(recipe=dataclasses.replace(RECIPE, lr=0.0, ema_decay=0.99), window=WINDOW, progress=False)
    result = train_model("face", rig_corpus, tmp_path, configs=rig_configs, start_from=out / "face", **still)
    start, trained = load_model(out / "face").state_dict(), load_model(result.directory).state_dict()
    inside = [k for k in trained if k.startswith("lip_regressor.")]
    assert inside and all(torch.equal(trained[k], lip.state_dict()[k.removeprefix("lip_regressor.")]) for k in inside)
    assert all(torch.equal(start[k], trained[k]) for k in trained if k not in inside)


class _StopAt(Callback):
    def __init__(self, step: int) -> None:
        self.step = step

    def on_train_batch_end(self, trainer, *args) -> None:
        if trainer.global_step >= self.step:
            raise RuntimeError("killed")


class _CountSteps(Callback):
    def __init__(self) -> None:
        self.first, self.count = None, 0

    def on_train_batch_start(self, trainer, *args) -> None:
        self.first = trainer.global_step if self.first is None else self.first
        self.count += 1


def test_a_killed_run_resumes_from_its_last_checkpoint(rig_corpus, rig_configs, tmp_path):
    out = tmp_path / "out"
    steps = lambda n: dataclasses.replace(RECIPE, steps=n, checkpoint_every=2, ema_decay=0.99)  # noqa: E731
    run = dict(configs=rig_configs, window=WINDOW, progress=False)
    train_model("vq", rig_corpus, out, recipe=steps(2), **run)  # the body trains on its reconstructions too
    with pytest.raises(RuntimeError, match="killed"):
        train_model("body", rig_corpus, out, recipe=steps(5), callbacks=[_StopAt(3)], **run)
    ckpt = out / "body" / "run" / "checkpoints" / "last.ckpt"
    assert torch.load(ckpt, weights_only=True)["global_step"] == 2  # the step-3 progress is lost, no more
    assert not (out / "body" / "training.json").exists()  # not finished, not exported
    counter = _CountSteps()
    result = train_model("body", rig_corpus, out, recipe=steps(5), callbacks=[counter], **run)
    assert (counter.first, counter.count, result.steps) == (2, 3, 5)  # continued at step 2, ran steps 3..5
    assert load_model(out / "body").config.body_dim == MANNEQUIN.body_dim
    more = _CountSteps()
    longer = train_model("body", rig_corpus, out, recipe=steps(7), callbacks=[more], **run)
    assert (more.first, more.count, longer.steps) == (5, 2, 7)  # asking for more steps continues the run
    assert sorted(p.name for p in (out / "body" / "run" / "logs").iterdir()) == ["version_0", "version_1", "version_2"]

    exported = load_model(out / "body").state_dict()
    state = torch.load(ckpt, weights_only=True)
    average = {k.removeprefix("model."): v for k, v in state["state_dict"].items()}
    live = {k.removeprefix("model."): v for k, v in state["current_model_state"].items()}
    assert int(state["averaging_state"]["n_averaged"]) == 7  # every step's update is in the last checkpoint
    assert all(torch.equal(average[k], v) for k, v in exported.items())  # the EMA weights were exported
    assert not all(torch.equal(live[k], v) for k, v in exported.items())
    (out / "body" / "training.json").unlink()  # as if it died between its last checkpoint and the export
    again = _CountSteps()
    train_model("body", rig_corpus, out, recipe=steps(7), callbacks=[again], **run)
    assert again.count == 0  # nothing left to train: the EMA weights are exported again, not the live ones
    assert all(torch.equal(v, load_model(out / "body").state_dict()[k]) for k, v in exported.items())


@pytest.mark.parametrize("kind", ["vq", "body"])
def test_a_resumed_run_lands_on_the_weights_of_an_uninterrupted_one(kind, rig_corpus, rig_configs, tmp_path):
    steps = lambda n: dataclasses.replace(RECIPE, steps=n, checkpoint_every=2, ema_decay=0.99)  # noqa: E731
    run = dict(configs=rig_configs, window=WINDOW, progress=False)
    for out in (tmp_path / "whole", tmp_path / "resumed"):
        if kind == "body":
            train_model("vq", rig_corpus, out, recipe=steps(2), **run)
    train_model(kind, rig_corpus, tmp_path / "whole", recipe=steps(5), **run)
    with pytest.raises(RuntimeError, match="killed"):
        train_model(kind, rig_corpus, tmp_path / "resumed", recipe=steps(5), callbacks=[_StopAt(3)], **run)
    train_model(kind, rig_corpus, tmp_path / "resumed", recipe=steps(5), **run)
    whole, resumed = (load_model(tmp_path / d / kind).state_dict() for d in ("whole", "resumed"))
    assert all(torch.equal(v, resumed[k]) for k, v in whole.items())


def test_dependencies_are_required_with_the_command_to_run(rig_corpus, rig_configs, tmp_path):
    with pytest.raises(TrainingError, match="gesticulate train lip --data"):
        train_model("face", rig_corpus, tmp_path / "a", configs=rig_configs, **tiny())
    with pytest.raises(TrainingError, match="gesticulate train vq --data"):
        train_model("guide", rig_corpus, tmp_path / "a", configs=rig_configs, **tiny())
    with pytest.raises(TrainingError, match="does not apply"):
        train_model("vq", rig_corpus, tmp_path / "a", configs=rig_configs, ablation="w/o P", **tiny())


def test_a_corpus_that_would_not_fit_in_memory_is_refused_before_any_model(rig_corpus, rig_configs, tmp_path,
                                                                           monkeypatch):
    from gesticulate.training import data

    monkeypatch.setattr(data, "available_memory", lambda: 1 << 20)  # 1 MiB free: the corpus' motion needs more
    with pytest.raises(CorpusError, match=r"GiB in memory to train on and 0\.0 GiB is free"):
        train_model("vq", rig_corpus, tmp_path / "a", configs=rig_configs, **tiny())
    assert not (tmp_path / "a").exists()  # refused before the bundle was started


def test_official_corpus_trains_the_face_without_lip_regressor(official_corpus, bundle, tmp_path):
    configs = tiny_configs(104, 256)
    with pytest.raises(TrainingError, match="w/o L"):
        train_model("lip", official_corpus, tmp_path / "out", configs=configs, **tiny())
    results = train_all(official_corpus, tmp_path / "out", configs=configs, **tiny())
    assert [r.kind for r in results] == ["face", "vq", "guide", "body"]  # no lip regressor without lip keypoints
    result = results[0]
    assert result.directory == tmp_path / "out" / "face" and result.ablation == "w/o L"
    model = load_model(result.directory)
    assert model.lip_regressor is None and not model.config.use_lip_regressor
    assert model.sample(torch.randn(1, 40, 2, 80) - 5, 10, steps=2).shape == (1, 10, 256)
    assert json.loads((tmp_path / "out" / "rig.json").read_text())["face_dim"] == 256
    with pytest.raises(TrainingError, match="other data"):  # a bundle never mixes corpora
        train_model("face", official_corpus, bundle[0], configs=configs, **tiny())


def test_cli(rig_corpus, official_corpus, tmp_path):
    from gesticulate.cli_train import train_app

    runner = CliRunner()
    out = tmp_path / "cli"
    ok = runner.invoke(train_app, ["vq", "--data", str(rig_corpus), "--out", str(out), "--steps", "2",
                                   "--batch-size", "2"])
    assert ok.exit_code == 0, ok.output
    assert isinstance(load_model(out / "vq"), GuidePoseVQ)
    again = runner.invoke(train_app, ["vq", "--data", str(rig_corpus), "--out", str(out), "--steps", "2"])
    assert again.exit_code == 0 and "finished already" in again.output
    tuned = ["vq", "--data", str(rig_corpus), "--out", str(tmp_path / "tuned"), "--steps", "4", "--batch-size", "2",
             "--lr", "2e-3", "--min-window", "2.5", "--warmup-steps"]
    ok = runner.invoke(train_app, [*tuned, "1"])
    assert ok.exit_code == 0, ok.output
    record = json.loads((tmp_path / "tuned" / "vq" / "training.json").read_text())
    assert (record["recipe"]["lr"], record["recipe"]["warmup_steps"], record["window"]["min_frames"]) == (2e-3, 1, 75)
    assert record["window"]["padding"] is True  # the VQ-VAE, given a shortest window, trains on padded ones
    alone = runner.invoke(train_app, ["guide", "--data", str(rig_corpus), "--out", str(out), "--whole-share", "0.5"])
    assert alone.exit_code == 2 and "needs --min-window" in alone.output
    too_long = runner.invoke(train_app, [*tuned, "4", "--force"])
    assert too_long.exit_code == 2 and "fewer than the 4 steps" in too_long.output
    face = runner.invoke(train_app, ["face", "--data", str(rig_corpus), "--out", str(out)])
    assert face.exit_code == 2 and "gesticulate train lip" in face.output
    vq_distilled = runner.invoke(train_app, ["vq", "--data", str(rig_corpus), "--out", str(out), "--distil-from",
                                             str(out / "vq")])
    assert vq_distilled.exit_code == 2 and "distils a face or body model" in vq_distilled.output
    lip = runner.invoke(train_app, ["lip", "--data", str(official_corpus), "--out", str(tmp_path / "o")])
    assert lip.exit_code == 2 and "w/o L" in lip.output
    assert "DDP" in runner.invoke(train_app, ["--help"]).output


def test_a_pretrained_speech_encoder_trains_on_the_waveform(rig_corpus, rig_configs, tmp_path):
    transformers = pytest.importorskip("transformers")
    speech = transformers.Wav2Vec2Config(
        vocab_size=8, hidden_size=16, num_hidden_layers=1, num_attention_heads=2, intermediate_size=32,
        conv_dim=(8, 8), conv_stride=(5, 4), conv_kernel=(10, 8), num_conv_pos_embeddings=8,
        num_conv_pos_embedding_groups=2,
    )
    transformers.Wav2Vec2Model(speech).save_pretrained(tmp_path / "wav2vec2")
    audio = AudioEncoderConfig(kind="pretrained", pretrained_dir=str(tmp_path / "wav2vec2"), dim=16, depth=1, heads=2,
                               ff_dim=32, dropout=0.0)
    configs = dataclasses.replace(rig_configs, body=dataclasses.replace(rig_configs.body, audio=audio))
    train_model("vq", rig_corpus, tmp_path / "out", configs=configs, **tiny())  # the body trains on its reconstructions
    result = train_model("body", rig_corpus, tmp_path / "out", configs=configs, **tiny())
    model = load_model(result.directory)
    assert model.audio_encoder.input_kind == "waveform"
    y = model.sample(torch.randn(1, 30 * 1600, 2) * 0.05, 30, torch.randn(1, 1, MANNEQUIN.body_dim), steps=2)
    assert torch.isfinite(y).all()


# --- one model of several people (a people directory) ------------------------------------------------

PEOPLE = ("ada", "bram")


@pytest.fixture(scope="module")
def people_dir(tmp_path_factory) -> Path:
    """Two tiny corpora of our rig, one per person."""
    from conftest import make_people

    d = make_people(tmp_path_factory.mktemp("people") / "people", PEOPLE, MANNEQUIN.body_dim, MANNEQUIN.face_dim)
    for name in PEOPLE:
        for path in (d / name).glob("*_face_expression.npy"):
            np.save(path, (1.0 / (1.0 + np.exp(-np.load(path)))).astype(np.float32))
        MANNEQUIN.save(d / name)
    return d


@pytest.fixture(scope="module")
def people_bundle(people_dir, rig_configs, tmp_path_factory) -> tuple[Path, list]:
    out = tmp_path_factory.mktemp("people-bundle") / "out"
    return out, train_all(people_dir, out, configs=rig_configs, **tiny())


def test_people_windows_carry_who_moves_normalised_alike(people_dir):
    from gesticulate.training.data import open_training_data
    from gesticulate.training.train import _people_windows

    data = open_training_data(people_dir)
    assert data.people == PEOPLE and list(data.corpora) == list(PEOPLE)
    windows = _people_windows(data, "train", WINDOW, WindowInputs(), seed=0)
    items = [windows[i] for i in range(40)]
    assert {int(it["person"]) for it in items} == {0, 1}
    for i, it in enumerate(items[:6]):  # each window is its person's motion, z-scored with the pooled stats
        corpus = data.corpora[PEOPLE[int(it["person"])]]
        name, start, n = windows.windows[int(it["person"])].locate(i)
        raw = np.asarray(corpus.body(name)[start : start + n])
        assert np.allclose(it["body"][:n].numpy(), data.stats.normalise_body(raw), atol=1e-5)
    bodies = [np.asarray(c.body(n)) for c in data.corpora.values() for n in c.split["train"]]
    assert np.allclose(data.stats.pose_mean, np.concatenate(bodies).mean(0), atol=1e-4)
    assert np.allclose(data.stats.pose_std, np.concatenate(bodies).std(0), atol=1e-4)
    assert not np.allclose(data.stats.pose_mean, data.corpora["ada"].stats.pose_mean, atol=0.1)


def test_a_people_directory_trains_one_person_conditioned_bundle(people_bundle, people_dir, rig_configs):
    from gesticulate.bundle import load_bundle
    from gesticulate.pipeline import Pipeline
    from gesticulate.training.data import open_training_data

    out, results = people_bundle
    assert [r.kind for r in results] == ["lip", "face", "vq", "guide", "body"] and not any(r.skipped for r in results)
    assert json.loads((out / "people.json").read_text()) == {"people": list(PEOPLE)}
    data = open_training_data(people_dir)
    with np.load(out / "data_stats.npz") as stats:
        assert np.allclose(stats["pose_mean"], data.stats.pose_mean)
        assert np.allclose(stats["code_std"], data.stats.code_std)
    mean, std = scenes_feature_stats(data.split("train"), FEATURES)
    with np.load(out / "feature_stats.npz") as fs:
        assert np.allclose(fs["mean"], mean) and np.allclose(fs["std"], std)
    for kind in ("face", "body", "guide"):
        assert load_model(out / kind).config.num_people == len(PEOPLE)
        assert json.loads((out / kind / "training.json").read_text())["people"] == list(PEOPLE)
    for kind in ("lip", "vq"):  # what is said and the pose vocabulary are nobody's own
        assert not hasattr(load_model(out / kind).config, "num_people")
    assert load_bundle(out).people == PEOPLE
    pipe = Pipeline.from_pretrained(out)
    motion = pipe(np.zeros(48_000, np.float32), steps=2, person="bram")
    assert motion.body.shape == (1, 30, MANNEQUIN.body_dim) and motion.settings["person"] == "bram"
    again = train_all(people_dir, out, configs=rig_configs, **tiny())
    assert all(r.skipped for r in again)  # finished models are skipped, as for a corpus


def test_a_people_bundle_and_a_corpus_bundle_never_mix(people_bundle, rig_corpus, rig_configs):
    with pytest.raises(TrainingError, match="people.json"):
        train_model("vq", rig_corpus, people_bundle[0], configs=rig_configs, **tiny())


def test_a_run_recorded_before_a_config_field_existed_resumes(tmp_path):
    """model.json of a run started before num_people existed still matches the model it rebuilds."""
    from gesticulate.training.train import RUN_CONFIG_FILE, _check_run_config

    model = BodyDiffusion(tiny_configs(MANNEQUIN.body_dim, MANNEQUIN.face_dim).body)
    _check_run_config(tmp_path, model, {})
    recorded = json.loads((tmp_path / RUN_CONFIG_FILE).read_text())
    del recorded["config"]["num_people"]
    (tmp_path / RUN_CONFIG_FILE).write_text(json.dumps(recorded))
    _check_run_config(tmp_path, model, {})  # no error
    recorded["config"]["lambda_vel"] = 9.0
    (tmp_path / RUN_CONFIG_FILE).write_text(json.dumps(recorded))
    with pytest.raises(TrainingError, match="different model config"):
        _check_run_config(tmp_path, model, {})


@pytest.mark.parametrize("part", ["face", "body"])
def test_a_face_or_body_distils_into_a_few_step_one_the_pipeline_and_a_release_take(bundle, rig_corpus, rig_configs,
                                                                                    tmp_path, part):
    from safetensors.torch import load_file

    from gesticulate.bundle import BundleError, release_bundle
    from gesticulate.models.config import BodyFewStepConfig, FewStepConfig
    from gesticulate.pipeline import Pipeline

    out, _ = bundle
    trained = tmp_path / "bundle"
    shutil.copytree(out, trained, ignore=shutil.ignore_patterns("run"))
    few_step = FewStepConfig(2.5, 1.5, 3.0) if part == "face" else BodyFewStepConfig(1.0, shortest_prefix=30)
    result = train_model(part, rig_corpus, trained, configs=rig_configs, distil_from=trained / part,
                         few_step=few_step, **tiny())
    assert result.directory == trained / f"{part}-distilled"
    student, teacher = load_model(result.directory), load_model(trained / part)
    assert student.config.few_step == few_step and teacher.config.few_step is None
    record = json.loads((result.directory / "training.json").read_text())
    assert record["distilled_from"] == {"model": part, "steps": RECIPE.steps}
    # a retrained teacher makes the student stale
    assert set(record["depends_on"]) == ({"lip", "teacher"} if part == "face" else {"vq", "teacher"})
    other = "body" if part == "face" else "face"
    with pytest.raises(TrainingError, match="distils a face or body"):  # a few-step config of the other part
        train_model(other, rig_corpus, trained, configs=rig_configs, distil_from=trained / other, few_step=few_step,
                    **tiny())
    release = release_bundle(trained, tmp_path / "release")
    released = load_file(str(release / f"{part}-distilled" / "model.safetensors"))
    # the face's frozen lip regressor is kept once, in the face; loading takes it from there
    assert not any(k.startswith("lip_regressor.") for k in released) and len(released) < len(student.state_dict())
    pipe = Pipeline.from_pretrained(release)
    audio = np.random.default_rng(0).normal(0, 0.1, (48000 * 2, 2)).astype(np.float32)
    loaded = getattr(pipe.bundle, f"{part}_distilled").state_dict()
    assert all(torch.allclose(v, loaded[k], atol=1e-2) for k, v in student.state_dict().items())
    knob = {f"distilled_{part}": True}
    fast, full = pipe(audio, **knob, parts=(part,)), pipe(audio, parts=(part,))
    assert getattr(fast, part).shape == getattr(full, part).shape
    assert not np.allclose(getattr(fast, part), getattr(full, part))
    (release / f"{part}-distilled" / "model.safetensors").unlink()
    with pytest.raises(BundleError, match=f"no distilled {part}"):
        Pipeline.from_pretrained(release)(audio, **knob)
