"""The generation pipeline on a tiny random bundle: shapes, seeds, long-audio windows, errors, files, CLI."""

from __future__ import annotations

import dataclasses
import json
import math
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf
import soxr
import torch
import typer
from typer.testing import CliRunner

from gesticulate.audio import AudioError
from gesticulate.audio.features import log_mel
from gesticulate.bundle import model_dir
from gesticulate.cli_generate import generate
from gesticulate.generation import BundleError, plan_windows
from gesticulate.generation.features import window_features
from gesticulate.generation.random_bundle import tiny_configs, write_random_bundle
from gesticulate.generation.windows import Window, blend, fade_in, known_frames
from gesticulate.models import PAPER_ABLATIONS, BodyDiffusion, save_model
from gesticulate.motion import Motion
from gesticulate.pipeline import Pipeline
from gesticulate.rig.blendshapes import FACE_DIM, GAZE, MOUTH
from gesticulate.rig.metadata import MANNEQUIN, RigMetadata

STEPS = 4  # the mechanism, not the quality: keep the tests fast


pytestmark = pytest.mark.usefixtures("one_thread")


@pytest.fixture(scope="module")
def bundle(tmp_path_factory) -> Path:
    return write_random_bundle(tmp_path_factory.mktemp("bundle") / "tiny")


@pytest.fixture(scope="module")
def ablated(tmp_path_factory) -> Path:
    """A tiny bundle that also holds every ablation model."""
    return write_random_bundle(tmp_path_factory.mktemp("bundle") / "ablated", ablations=True)


@pytest.fixture(scope="module")
def pipe(bundle: Path) -> Pipeline:
    return Pipeline.from_pretrained(bundle)


def _espeak(path: Path, text: str) -> Path:
    if shutil.which("espeak-ng") is None:
        pytest.skip("espeak-ng is not installed")
    subprocess.run(["espeak-ng", "-w", str(path), text], check=True, capture_output=True)
    return path


@pytest.fixture(scope="module")
def speech(tmp_path_factory) -> Path:
    """Real speech, 22.05 kHz mono: resampled to 48 kHz by the pipeline, the partner silent."""
    return _espeak(tmp_path_factory.mktemp("speech") / "hello.wav", "Hello there, how was your weekend? Mine was great.")


@pytest.fixture(scope="module")
def reply(tmp_path_factory) -> Path:
    return _espeak(tmp_path_factory.mktemp("speech") / "reply.wav", "Oh, not bad at all, thanks for asking.")


def _frames_48k(path: Path) -> int:
    raw, rate = sf.read(path, dtype="float32", always_2d=True)
    return math.ceil(len(soxr.resample(raw[:, :1], rate, 48_000, quality="HQ")) / 1600)


def _normalised_body(pipe: Pipeline, motion: Motion) -> np.ndarray:
    s = pipe.bundle.stats
    return (motion.body - s.pose_mean) / s.pose_std


# --- windows -----------------------------------------------------------------------------------

def test_plan_windows_cover_the_clip_on_keyframes() -> None:
    assert plan_windows(30) == [Window(0, 30, 0, 0)]
    assert plan_windows(600) == [Window(0, 600, 0, 0)]
    wins = plan_windows(18_000)
    assert wins[0].start == 0 and wins[-1].stop == 18_000
    for prev, win in zip(wins, wins[1:]):
        assert win.start % 30 == 0 and prev.stop - win.start == 90 and win.frames > 90
        assert (win.known, win.fade) == (60, 30)
    assert all(w.frames <= 600 for w in wins)
    with pytest.raises(ValueError):
        plan_windows(100, window=600, overlap=45)


def test_blend_keeps_known_frames_then_crossfades() -> None:
    buf = np.zeros((1, 10, 1), np.float32)
    win = Window(4, 10, 2, 2)
    new = np.ones((1, 6, 1), np.float32)
    buf[:, 4:8] = 0.0
    values, mask = known_frames(np.full((1, 10, 1), 7.0, np.float32), win)
    assert mask[0].tolist() == [True, True, False, False, False, False] and (values[0, :2] == 7).all()
    replaced = buf.copy()
    blend(buf, new, win)
    w = fade_in(2)
    np.testing.assert_allclose(buf[0, :, 0], [0, 0, 0, 0, 0, 0, w[0], w[1], 1, 1])
    assert 0 < w[0] < w[1] < 1
    blend(replaced, new, win, crossfade=False)  # the fade's frames are the new window's alone
    np.testing.assert_allclose(replaced[0, :, 0], [0, 0, 0, 0, 0, 0, 1, 1, 1, 1])


def test_window_features_equal_whole_clip_features() -> None:
    rng = np.random.default_rng(0)
    audio = (0.1 * rng.standard_normal((100 * 1600, 2))).astype(np.float32)
    whole = log_mel(audio).half().float()
    for start, stop in [(0, 40), (30, 70), (60, 100)]:
        torch.testing.assert_close(window_features(audio, start, stop), whole[start * 4 : stop * 4], atol=2e-2, rtol=1e-3)


# --- generation --------------------------------------------------------------------------------

def test_speech_gives_motion_of_the_clip_length(pipe: Pipeline, speech: Path) -> None:
    motion = pipe(speech, samples=3, steps=STEPS)
    frames = _frames_48k(speech)
    assert motion.body.shape == (3, frames, 315) and motion.face.shape == (3, frames, 52)
    assert motion.guide_poses.shape == (3, math.ceil(frames / 30), 315)
    assert motion.fps == 30 and motion.rig == MANNEQUIN
    assert np.isfinite(motion.body).all() and np.isfinite(motion.face).all()
    for a, b in [(0, 1), (0, 2), (1, 2)]:  # the takes differ from each other
        assert np.abs(motion.body[a] - motion.body[b]).mean() > 1e-3
        assert np.abs(motion.face[a] - motion.face[b]).mean() > 1e-4
    assert motion.settings["samples"] == 3 and motion.settings["steps"] == STEPS
    assert {"features", "guide", "body", "face"} <= set(motion.timings)


def test_same_seed_same_motion(pipe: Pipeline, speech: Path) -> None:
    a = pipe(speech, samples=2, steps=STEPS, seed=7, sampler="ddim")
    b = pipe(speech, samples=2, steps=STEPS, seed=7, sampler="ddim")
    c = pipe(speech, samples=2, steps=STEPS, seed=8, sampler="ddim")
    np.testing.assert_array_equal(a.body, b.body)
    np.testing.assert_array_equal(a.face, b.face)
    assert np.abs(a.body - c.body).mean() > 1e-3


def test_one_part_only(pipe: Pipeline, speech: Path) -> None:
    both = pipe(speech, samples=2, steps=STEPS, seed=3)
    body = pipe(speech, samples=2, steps=STEPS, seed=3, parts=("body",))
    face = pipe(speech, samples=2, steps=STEPS, seed=3, parts=("face",))
    np.testing.assert_array_equal(body.body, both.body)  # the face is sampled after the body: same draws
    stats = pipe.bundle.stats
    np.testing.assert_allclose(body.face, np.broadcast_to(stats.code_mean, body.face.shape), rtol=1e-6)
    np.testing.assert_allclose(face.body, np.broadcast_to(stats.pose_mean, face.body.shape), rtol=1e-6)
    assert face.guide_poses is None and "face" not in body.timings and "body" not in face.timings
    assert np.abs(face.face - stats.code_mean).mean() > 1e-3
    with pytest.raises(ValueError, match="parts must be"):
        pipe(speech, steps=STEPS, parts=("hands",))


def test_the_mouth_and_the_gaze_take_their_own_guidance_scales(pipe: Pipeline, speech: Path) -> None:
    """One solver step returns the guided x0 itself, so a part's own scale moves that part's channels alone."""
    base = dict(steps=1, seed=4, parts=("face",), guidance_face=2.0, guidance_mouth=2.0, guidance_gaze=2.0)
    same = pipe(speech, **base)
    assert len(MOUTH) == 27 and len(GAZE) == 8
    for part, scale in ((MOUTH, {"guidance_mouth": 1.0}), (GAZE, {"guidance_gaze": 5.0})):
        own = pipe(speech, **(base | scale))
        others = [i for i in range(FACE_DIM) if i not in part]
        assert (np.abs(own.face - same.face).max(axis=(0, 1))[list(part)] > 1e-4).all()
        np.testing.assert_allclose(own.face[..., others], same.face[..., others], rtol=0, atol=1e-6)


def test_the_face_solves_timestep_spacing_moves_the_face_alone(pipe: Pipeline, speech: Path) -> None:
    base = pipe(speech, steps=4, seed=4)
    dense = pipe(speech, steps=4, seed=4, spacing_face=0.5)
    np.testing.assert_array_equal(dense.body, base.body)
    assert np.abs(dense.face - base.face).max() > 1e-4 and dense.settings["spacing_face"] == 0.5
    with pytest.raises(ValueError, match="spacing_face must be above 0 and at most 1"):
        pipe(speech, spacing_face=0.0)


def test_one_second_of_audio(pipe: Pipeline) -> None:
    rng = np.random.default_rng(1)
    motion = pipe((0.1 * rng.standard_normal((48_000, 2))).astype(np.float32), steps=STEPS)
    assert motion.body.shape == (1, 30, 315) and motion.guide_poses.shape == (1, 1, 315)


def test_long_audio_windows_join_without_seams(pipe: Pipeline, speech: Path, monkeypatch) -> None:
    """70 s = 4 windows: guide tokens continue, the overlap is in-painted exactly, no jump at the joins."""
    raw, rate = sf.read(speech, dtype="float32")
    mono = soxr.resample(raw, rate, 48_000)
    reps = math.ceil(70 * 48_000 / len(mono))
    audio = np.tile(mono, reps)[: 70 * 48_000]
    calls: dict[str, list] = {"body": [], "face": [], "guide": []}

    def record(name, fn):
        def wrapped(*args, **kwargs):
            out = fn(*args, **kwargs)
            calls[name].append((args, kwargs, out))
            return out
        return wrapped

    b = pipe.bundle
    monkeypatch.setattr(b.body, "sample", record("body", b.body.sample))
    monkeypatch.setattr(b.face, "sample", record("face", b.face.sample))
    monkeypatch.setattr(b.guide, "sample", record("guide", b.guide.sample))
    motion = pipe(audio, samples=2, steps=STEPS)
    assert motion.body.shape == (2, 2100, 315)
    wins = plan_windows(2100)
    assert len(wins) == 4 and len(calls["body"]) == 4

    for w in range(1, len(wins)):
        prev, win = wins[w - 1], wins[w]
        shift = win.start - prev.start  # where this window starts inside the previous one
        # guide: the overlap's keyframes are the previous window's tokens, and decode to the same poses
        _, kw, tokens = calls["guide"][w]
        p = (prev.stop - win.start) // 30
        torch.testing.assert_close(kw["prefix"], calls["guide"][w - 1][2][:, shift // 30 :])
        assert torch.equal(tokens[:, :p], kw["prefix"])
        poses_prev, poses = calls["body"][w - 1][0][2], calls["body"][w][0][2]
        torch.testing.assert_close(poses[:, :p], poses_prev[:, shift // 30 :], atol=1e-5, rtol=1e-5)
        # diffusion: the known frames are the previous window's output, and come out unchanged
        for name in ("body", "face"):
            _, kw, out = calls[name][w]
            out_prev = calls[name][w - 1][2]
            assert kw["known_mask"][:, : win.known].all() and not kw["known_mask"][:, win.known :].any()
            torch.testing.assert_close(kw["known"][:, : win.known], out_prev[:, shift : shift + win.known])
            torch.testing.assert_close(out[:, : win.known], out_prev[:, shift : shift + win.known])

    # no seam: frame-to-frame jumps at the joins are within what the windows do inside themselves
    x = _normalised_body(pipe, motion)
    jumps = np.linalg.norm(np.diff(x, axis=1), axis=-1)  # (S, T - 1): jump from frame t to t + 1
    seams = sorted({f for win in wins[1:] for f in range(win.start + win.known - 1, win.start + win.known + win.fade)})
    inside = np.delete(jumps, seams, axis=1)
    assert jumps[:, seams].max() <= np.quantile(inside, 0.999)
    assert jumps[:, seams].mean() <= 1.2 * inside.mean()


def test_crossfade_joins_smooth_windows_smoothly(pipe: Pipeline, monkeypatch) -> None:
    """With smooth stand-in models whose windows disagree (a different random curve each), the
    joined motion still moves no faster at the joins than inside a window: the crossfade, not the
    model, guarantees there is no visible cut."""
    rng = np.random.default_rng(0)
    outputs = []

    def smooth_sample(*args, batch_size=None, known=None, known_mask=None, **kwargs):
        frames = args[1]
        dim = pipe.bundle.body_dim if len(args) > 2 else pipe.bundle.face_dim
        t = np.arange(frames)[None, :, None]
        phase, amp = rng.uniform(0, 2 * np.pi, (batch_size, 1, dim)), rng.uniform(0.5, 1.5, (batch_size, 1, dim))
        out = torch.from_numpy((amp * np.sin(2 * np.pi * t / 90 + phase)).astype(np.float32))
        if known is not None:  # the sampler's contract: known frames come back unchanged
            out = torch.where(known_mask[..., None], known, out)
        outputs.append(out)
        return out

    monkeypatch.setattr(pipe.bundle.body, "sample", smooth_sample)
    monkeypatch.setattr(pipe.bundle.face, "sample", smooth_sample)
    motion = pipe(np.zeros(70 * 48_000, np.float32), samples=2)
    x = _normalised_body(pipe, motion)
    jumps = np.linalg.norm(np.diff(x, axis=1), axis=-1)
    wins = plan_windows(2100)
    seams = sorted({f for w in wins[1:] for f in range(w.start + w.known - 1, w.start + w.known + w.fade)})
    inside = np.delete(jumps, seams, axis=1)
    assert jumps[:, seams].max() <= 1.5 * inside.max()
    # a hard cut from one window's curve to the next's would jump far more than that
    prev, new, w = outputs[0].numpy(), outputs[2].numpy(), wins[1]  # body of windows 0 and 1
    cut = np.linalg.norm(new[:, w.known] - prev[:, w.start + w.known - 1], axis=-1)
    assert cut.min() > 3 * inside.max()


def test_partner_file_is_heard(pipe: Pipeline, speech: Path, reply: Path) -> None:
    alone = pipe(speech, steps=STEPS)
    dyad = pipe(speech, partner=reply, steps=STEPS)
    frames = max(_frames_48k(speech), _frames_48k(reply))
    assert dyad.body.shape[1] == frames and dyad.settings["partner"] == str(reply)
    assert np.abs(alone.face - dyad.face[:, : alone.num_frames]).mean() > 1e-5  # the partner channel changes the motion


def test_bad_audio_is_an_audio_error(pipe: Pipeline, tmp_path: Path) -> None:
    garbage = tmp_path / "garbage.wav"
    garbage.write_bytes(b"not audio at all" * 100)
    empty = tmp_path / "empty.wav"
    sf.write(empty, np.zeros((0, 1), np.float32), 16_000)
    for bad, message in [(tmp_path / "missing.wav", "no such audio file"), (garbage, "not a readable audio file"),
                         (empty, "no samples"), (np.full((48_000, 2), np.nan, np.float32), "NaN"),
                         (np.zeros((0, 2), np.float32), "no samples"), (np.zeros(100, np.float32), "at least 1 s"),
                         (np.zeros((48_000, 3), np.float32), "mono")]:
        with pytest.raises(AudioError, match=message):
            pipe(bad, steps=1)


def test_missing_or_wrong_bundle_parts(bundle: Path, tmp_path: Path) -> None:
    with pytest.raises(BundleError, match="no such bundle directory"):
        Pipeline.from_pretrained(tmp_path / "nowhere")
    broken = shutil.copytree(bundle, tmp_path / "broken")
    (broken / "body" / "model.safetensors").unlink()
    with pytest.raises(BundleError, match=r"body/model\.safetensors is missing.*gesticulate train body --data CORPUS"):
        Pipeline.from_pretrained(broken)
    shutil.copytree(bundle / "face", broken / "body", dirs_exist_ok=True)
    with pytest.raises(BundleError, match="holds a FaceDiffusion"):
        Pipeline.from_pretrained(broken)
    no_stats = shutil.copytree(bundle, tmp_path / "no_stats")
    (no_stats / "data_stats.npz").unlink()
    with pytest.raises(BundleError, match="data_stats.npz is missing"):
        Pipeline.from_pretrained(no_stats)


def test_an_ablation_body_without_guide_poses(bundle: Path, tmp_path: Path) -> None:
    """OUT/body-wo-P (paper's "w/o P"): no guide transformer runs, no guide poses are saved."""
    ablated = shutil.copytree(bundle, tmp_path / "ablated")
    config = dataclasses.replace(tiny_configs(315, 52).body, use_guide_poses=False)
    save_model(ablated / "body-wo-P", BodyDiffusion(config))
    shutil.rmtree(ablated / "guide")  # not needed without guide poses
    motion = Pipeline.from_pretrained(ablated, body="body-wo-P")(np.zeros(48_000, np.float32), steps=2)
    assert motion.body.shape == (1, 30, 315) and motion.guide_poses is None
    with pytest.raises(BundleError, match="guide/config.json is missing"):
        Pipeline.from_pretrained(ablated)


def test_given_guide_poses_drive_the_body(pipe: Pipeline, ablated: Path) -> None:
    rng = np.random.default_rng(4)
    audio = (0.1 * rng.standard_normal((25 * 48_000, 2))).astype(np.float32)  # 750 frames: two windows
    keys = rng.standard_normal((25, 315)).astype(np.float32)
    motion = pipe(audio, samples=2, steps=STEPS, seed=1, parts=("body",), guide_poses=keys)
    np.testing.assert_allclose(motion.guide_poses, np.broadcast_to(keys, (2, 25, 315)), atol=1e-5)
    assert motion.settings["guide_poses_given"] and "guide" not in motion.timings
    other = pipe(audio, samples=2, steps=STEPS, seed=1, parts=("body",), guide_poses=keys[::-1].copy())
    assert np.abs(motion.body - other.body).mean() > 1e-3  # the body follows them
    one = pipe(audio, steps=STEPS, seed=1, parts=("body",), guide_poses=keys)  # one sample: no broadcast copy to lean on
    np.testing.assert_allclose(one.guide_poses[0], keys, atol=1e-5)
    for bad, message in [(keys[:24], r"must be \(25, 315\) or \(S, 25, 315\)"), (keys[None].repeat(3, 0), "3 sets for 2"),
                         (np.full_like(keys, np.nan), "NaN")]:
        with pytest.raises(ValueError, match=message):
            pipe(audio, samples=2, steps=1, guide_poses=bad)
    with pytest.raises(ValueError, match="takes no guide poses"):
        Pipeline.from_pretrained(ablated, body="body-wo-P")(audio[:48_000], steps=1, guide_poses=keys[:1])


def test_every_ablation_of_a_bundle_generates(ablated: Path) -> None:
    for kind, ablation in PAPER_ABLATIONS:
        pipe = Pipeline.from_pretrained(ablated, **{kind: model_dir("", kind, ablation).name})
        motion = pipe(np.zeros(48_000, np.float32), steps=2)
        assert motion.body.shape == (1, 30, 315) and motion.face.shape == (1, 30, 52)
        assert (motion.guide_poses is None) == (ablation in ("uncond", "w/o P")), ablation


def test_a_bundle_for_another_rig_generates(tmp_path: Path) -> None:
    """The official 104-d body / 256-d face codes, no rig.json: dims come from the models."""
    other = write_random_bundle(tmp_path / "official", body_dim=104, face_dim=256, rig=None)
    motion = Pipeline.from_pretrained(other)(np.zeros(48_000 * 2, np.float32), steps=2)
    assert motion.body.shape == (1, 60, 104) and motion.face.shape == (1, 60, 256)
    assert motion.rig.name == "unknown" and not motion.rig.is_mannequin


def test_motion_save_load_round_trip(pipe: Pipeline, tmp_path: Path) -> None:
    motion = pipe(np.zeros((48_000, 2), np.float32), samples=2, steps=2)
    path = motion.save(tmp_path / "m.npz")
    with np.load(path, allow_pickle=False) as raw:  # plain arrays only
        assert {"face", "body", "fps", "rig", "face_names", "settings", "guide_poses", "format_version"} <= set(raw.files)
        assert list(raw["face_names"]) == MANNEQUIN.face_names
        assert json.loads(str(raw["settings"]))["samples"] == 2
    back = Motion.load(path)
    np.testing.assert_array_equal(back.body, motion.body)
    np.testing.assert_array_equal(back.face, motion.face)
    np.testing.assert_array_equal(back.guide_poses, motion.guide_poses)
    assert back.rig == motion.rig and back.settings == motion.settings and back.fps == 30
    assert back.take(1)[0].shape == (30, 315)
    with pytest.raises(ValueError, match="not a gesticulate motion file"):
        np.savez(tmp_path / "x.npz", a=np.zeros(1))
        Motion.load(tmp_path / "x.npz")
    with pytest.raises(ValueError, match="do not match the rig"):
        Motion(face=np.zeros((1, 5, 3)), body=np.zeros((1, 5, 315)), fps=30, rig=MANNEQUIN)
    assert isinstance(RigMetadata(**json.loads(str(np.load(path)["rig"]))), RigMetadata)


# --- CLI ---------------------------------------------------------------------------------------

@pytest.fixture
def cli() -> typer.Typer:
    app = typer.Typer()
    app.command()(generate)
    app.command("noop")(lambda: None)  # two commands: `generate` stays a sub-command, as in cli.py
    return app


def test_cli_writes_the_npz(cli: typer.Typer, bundle: Path, speech: Path, reply: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    result = CliRunner().invoke(cli, ["generate", str(speech), "--model", str(bundle), "--out", str(out),
                                      "--partner", str(reply), "--samples", "2", "--steps", "2", "--sampler", "ddim",
                                      "--seed", "3", "--top-p", "0.9"])
    assert result.exit_code == 0, result.output
    motion = Motion.load(out / "hello.npz")
    assert motion.num_samples == 2 and motion.settings["seed"] == 3 and motion.settings["top_p"] == 0.9
    assert motion.settings["audio"] == str(speech) and motion.settings["partner"] == str(reply)


def test_cli_exports_beside_the_npz(cli: typer.Typer, bundle: Path, speech: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    result = CliRunner().invoke(cli, ["generate", str(speech), "--model", str(bundle), "--out", str(out),
                                      "--samples", "2", "--steps", "2", "--export", "bvh,csv,smplx"])
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == ["hello.npz", "hello.take0.bvh", "hello.take0.csv",
                                                      "hello.take0.smplx.npz", "hello.take1.bvh", "hello.take1.csv",
                                                      "hello.take1.smplx.npz"]


def test_cli_errors_are_one_line(cli: typer.Typer, bundle: Path, tmp_path: Path) -> None:
    bad = tmp_path / "bad.wav"
    bad.write_bytes(b"nope")
    good = tmp_path / "good.wav"
    sf.write(good, (0.1 * np.random.default_rng(1).standard_normal(48_000)).astype(np.float32), 48_000)
    runner = CliRunner()
    for args, message in [([str(bad), "--model", str(bundle)], "not a readable audio file"),
                          ([str(good), "--model", str(tmp_path / "none")], "no such bundle directory"),
                          ([str(bad), "--model", str(bundle), "--sampler", "euler"], "unknown sampler"),
                          ([str(bad), "--model", str(bundle), "--export", "bvh,obj"], "unknown export format 'obj'")]:
        result = runner.invoke(cli, ["generate", *args, "--out", str(tmp_path / "o")])
        assert result.exit_code == 2, result.output
        assert message in result.output and "Traceback" not in result.output
    for out, message in [(bad, "is a file; give a directory"), (Path("/proc/nope/out"), "cannot create that directory")]:
        result = runner.invoke(cli, ["generate", str(good), "--model", str(bundle), "--out", str(out)])
        assert result.exit_code == 2 and message in result.output and "Traceback" not in result.output, result.output


def test_a_bad_audio_file_is_refused_before_torch_loads(tmp_path: Path) -> None:
    """`gesticulate generate empty.wav` answers without importing torch or loading a model (so at once)."""
    import subprocess
    import sys

    empty = tmp_path / "empty.wav"
    empty.write_bytes(b"")
    script = ("import sys\nfrom typer.testing import CliRunner\nfrom gesticulate.cli import app\n"
              f"r = CliRunner().invoke(app, ['generate', {str(empty)!r}, '--out', {str(tmp_path / 'o')!r}])\n"
              "print(r.exit_code, 'torch' in sys.modules)\nprint(r.output)")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    code, torch_loaded = done.stdout.split("\n")[0].split()
    assert (code, torch_loaded) == ("2", "False"), done.stdout + done.stderr
    assert "not a readable audio file" in done.stdout or "no samples" in done.stdout, done.stdout


@pytest.mark.slow
def test_cli_render(cli: typer.Typer, bundle: Path, speech: Path, tmp_path: Path) -> None:
    pytest.importorskip("gesticulate.render")
    out = tmp_path / "out"
    result = CliRunner().invoke(cli, ["generate", str(speech), "--model", str(bundle), "--out", str(out),
                                      "--samples", "2", "--steps", "2", "--render", "--size", "128"])
    assert result.exit_code == 0, result.output
    assert (out / "hello.mp4").stat().st_size > 1000


def test_a_half_precision_release_generates_the_same_motion(bundle: Path, pipe: Pipeline, tmp_path: Path) -> None:
    from gesticulate.bundle import release_bundle

    release = release_bundle(bundle, tmp_path / "release")
    size = lambda d: sum(p.stat().st_size for p in d.glob("*/model.safetensors"))  # noqa: E731
    assert size(release) < 0.6 * size(bundle)
    assert not list(release.glob("*/run"))
    audio = (0.1 * np.random.default_rng(2).standard_normal((3 * 48_000, 2))).astype(np.float32)
    full = pipe(audio, steps=STEPS, seed=3, sampler="ddim")
    half = Pipeline.from_pretrained(release)(audio, steps=STEPS, seed=3, sampler="ddim")
    assert np.abs(full.body - half.body).max() < 0.05 and np.abs(full.face - half.face).max() < 0.05


# --- a person-conditioned bundle ----------------------------------------------------------------

@pytest.fixture(scope="module")
def people_bundle(tmp_path_factory) -> Path:
    return write_random_bundle(tmp_path_factory.mktemp("bundle") / "people", people=("ada", "bram"))


def test_a_random_bundle_of_people_lists_them(people_bundle: Path) -> None:
    assert json.loads((people_bundle / "people.json").read_text()) == {"people": ["ada", "bram"]}
    pipe = Pipeline.from_pretrained(people_bundle)
    assert pipe.people == ("ada", "bram")
    assert {pipe.bundle.face.config.num_people, pipe.bundle.body.config.num_people,
            pipe.bundle.guide.config.num_people} == {2}


def test_each_person_moves_their_own_way(people_bundle: Path) -> None:
    pipe = Pipeline.from_pretrained(people_bundle)
    audio = (0.1 * np.random.default_rng(5).standard_normal((2 * 48_000, 2))).astype(np.float32)
    run = lambda **kw: pipe(audio, steps=STEPS, seed=3, samples=2, **kw)  # noqa: E731
    ada, bram, default = run(person="ada"), run(person="bram"), run()
    assert (ada.settings["person"], bram.settings["person"], default.settings["person"]) == ("ada", "bram", "ada")
    assert np.array_equal(default.body, ada.body) and np.array_equal(default.face, ada.face)  # the first person
    assert not np.allclose(ada.body, bram.body, atol=1e-3) and not np.allclose(ada.face, bram.face, atol=1e-3)
    assert not np.allclose(ada.guide_poses, bram.guide_poses, atol=1e-3)


def test_a_bad_person_is_refused_before_any_model_work(people_bundle: Path, pipe: Pipeline) -> None:
    people = Pipeline.from_pretrained(people_bundle)
    with pytest.raises(BundleError, match="no person 'zed'; choose from ada, bram"):
        people("no-such-file.wav", person="zed")  # not an AudioError: nothing was read
    with pytest.raises(BundleError, match="not person-conditioned"):
        pipe("no-such-file.wav", person="ada")


def test_a_bundle_missing_its_people_is_refused(people_bundle: Path, tmp_path: Path) -> None:
    broken = shutil.copytree(people_bundle, tmp_path / "no-people")
    (broken / "people.json").unlink()
    with pytest.raises(BundleError, match="conditioned on 2 people.*no people.json"):
        Pipeline.from_pretrained(broken)
    (broken / "people.json").write_text(json.dumps({"people": ["ada"]}))
    with pytest.raises(BundleError, match="lists 1"):
        Pipeline.from_pretrained(broken)


def test_a_release_keeps_the_full_models_and_names_the_default_person(people_bundle: Path, tmp_path: Path) -> None:
    from gesticulate.bundle import release_bundle

    trained = shutil.copytree(people_bundle, tmp_path / "trained")
    shutil.copytree(trained / "body", trained / "body-wo-A")  # an ablation beside the full models
    release = release_bundle(trained, tmp_path / "release", default_person="bram")
    assert {d.name for d in release.iterdir() if d.is_dir()} == {d.name for d in people_bundle.iterdir() if d.is_dir()}
    assert json.loads((release / "people.json").read_text()) == {"people": ["ada", "bram"], "default": "bram"}
    audio = (0.1 * np.random.default_rng(5).standard_normal((48_000, 2))).astype(np.float32)
    assert Pipeline.from_pretrained(release)(audio, steps=STEPS, seed=3).settings["person"] == "bram"
    with pytest.raises(BundleError, match="no person 'zed' to move by default; choose from ada, bram"):
        release_bundle(trained, tmp_path / "other", default_person="zed")
    # the ablations' own release: only them, which evaluation swaps into the full release
    ablations = release_bundle(trained, tmp_path / "ablations", ablations=True)
    assert {d.name for d in ablations.iterdir() if d.is_dir()} == {"body-wo-A"}
    swapped = Pipeline.from_pretrained(release, body=str(ablations / "body-wo-A"))
    assert swapped(audio, steps=STEPS, seed=3).body.shape == (1, 30, 315)
    with pytest.raises(BundleError, match="no trained ablation model"):
        release_bundle(people_bundle, tmp_path / "none", ablations=True)
    (release / "people.json").write_text(json.dumps({"people": ["ada", "bram"], "default": "zed"}))
    with pytest.raises(BundleError, match="default person 'zed' is not one of its people"):
        Pipeline.from_pretrained(release)


def test_cli_person_option(cli: typer.Typer, people_bundle: Path, tmp_path: Path) -> None:
    wav = tmp_path / "talk.wav"
    sf.write(wav, (0.1 * np.random.default_rng(1).standard_normal((48_000, 2))).astype(np.float32), 48_000)
    runner = CliRunner()
    ok = runner.invoke(cli, ["generate", str(wav), "--model", str(people_bundle), "--out", str(tmp_path / "o"),
                             "--steps", "2", "--person", "bram"])
    assert ok.exit_code == 0, ok.output
    assert Motion.load(tmp_path / "o" / "talk.npz").settings["person"] == "bram"
    bad = runner.invoke(cli, ["generate", str(wav), "--model", str(people_bundle), "--out", str(tmp_path / "o"),
                              "--person", "zed"])
    assert bad.exit_code == 2 and "choose from ada, bram" in bad.output and "Traceback" not in bad.output
    # refused from people.json alone, before the audio is read or a model loads
    early = runner.invoke(cli, ["generate", str(tmp_path / "none.wav"), "--model", str(people_bundle), "--out",
                                str(tmp_path / "o"), "--person", "zed"])
    assert early.exit_code == 2 and "no person 'zed'" in early.output
