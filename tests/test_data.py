from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import soundfile as sf

from conftest import make_corpus
from gesticulate.data.check import check_corpus
from gesticulate.data.corpus import Corpus
from gesticulate.data.layout import CorpusError, scene_paths
from gesticulate.data.windows import TrainingWindows, WindowConfig, evaluation_chunks
from gesticulate.rig import MANNEQUIN


def test_official_dims_load(official_corpus: Path) -> None:
    corpus = Corpus(official_corpus)
    assert (corpus.body_dim, corpus.face_dim) == (104, 256)
    assert corpus.rig is None
    assert corpus.split == {"train": [f"scene0{i}" for i in range(1, 3)],
                            "val": ["scene03", "scene04"], "test": [f"scene0{i}" for i in range(5, 9)]}
    assert corpus.stats.audio_std_flat[0] == pytest.approx(0.05)  # read from data_stats.pth
    scene = corpus.scene("scene01")
    assert scene.audio.shape == (700 * 1600, 2) and scene.missing_face[10:20].all() and scene.missing_face.sum() == 10


class _Payload:
    """Unpickling this runs code: it touches a file."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (self.marker,))


def test_a_stats_pickle_with_a_payload_is_refused_unrun(official_corpus: Path) -> None:
    import torch

    marker = official_corpus / "payload-ran"
    torch.save({"pose_mean": np.zeros(104), "evil": _Payload(marker)}, official_corpus / "data_stats.pth")
    with pytest.raises(CorpusError, match="not a readable stats file of plain arrays"):
        Corpus(official_corpus).stats  # noqa: B018 - read on first use
    assert not marker.exists()


def test_our_dims_with_rig_and_computed_stats(tmp_path: Path) -> None:
    d = make_corpus(tmp_path / "ours", MANNEQUIN.body_dim, MANNEQUIN.face_dim)
    MANNEQUIN.save(d)
    corpus = Corpus(d)
    assert corpus.rig.is_mannequin and corpus.body_dim == 315
    stats = corpus.stats
    assert (d / "data_stats.npz").is_file()  # computed once on the train split and saved
    train_body = np.concatenate([np.asarray(corpus.body(n)) for n in corpus.split["train"]])
    np.testing.assert_allclose(stats.pose_mean, train_body.mean(0), atol=1e-5)
    np.testing.assert_allclose(stats.audio_std_flat[0], 0.05, rtol=0.02)


def test_windows(official_corpus: Path) -> None:
    corpus = Corpus(official_corpus)
    windows = TrainingWindows(corpus, "train", WindowConfig(), seed=3)
    lengths = set()
    for i in range(len(windows)):
        item = windows[i]
        n = int(item["length"])
        lengths.add(n)
        assert 400 <= n < 600
        assert item["body"].shape == (600, 104) and item["face"].shape == (600, 256)
        assert item["audio"].shape == (600 * 1600, 2)
        assert item["mask"].sum() == n and not item["body"][n:].any()
        assert item["keyframes"].shape == (20, 104) and int(item["keyframe_length"]) == -(-n // 30)
        # missing-face frames (10..19 of each scene) are masked and zeroed
        start = int(item["start"])
        gone = [f - start for f in range(10, 20) if start <= f < start + n]
        assert not item["face_valid"][gone].any() and not item["face"][gone].any()
        np.testing.assert_allclose(item["keyframes"][1], item["body"][30])
    again = TrainingWindows(corpus, "train", WindowConfig(), seed=3)[0]
    assert int(again["start"]) == int(windows[0]["start"])  # seeded
    fixed = TrainingWindows(corpus, "train", WindowConfig(padding=False, with_audio=False))[0]
    assert int(fixed["length"]) == 600 and "audio" not in fixed
    assert evaluation_chunks(corpus)[:2] == [("scene05", 0), ("scene06", 0)]


def _problems(d: Path) -> list[str]:
    return [str(p) for p in check_corpus(d)]


def test_checker_lists_every_problem(official_corpus: Path) -> None:
    assert check_corpus(official_corpus) == []
    d = official_corpus
    p1, p2, p3, p4 = (scene_paths(d, f"scene0{i}") for i in (1, 2, 3, 4))
    # audio one frame short
    audio, _ = sf.read(p1["audio"])
    sf.write(p1["audio"], audio[:-1600], 48000)
    # wrong sample rate and mono
    sf.write(p2["audio"], audio[:1000, 0], 16000)
    # NaN in the body and a wrong face dim
    body = np.load(p3["body"]); body[5, 3] = np.nan; np.save(p3["body"], body)
    np.save(p4["face"], np.zeros((len(np.load(p4["body"])), 255), np.float32))
    # a missing file
    p5 = scene_paths(d, "scene05"); p5["missing"].unlink()
    problems = "\n".join(_problems(d))
    assert "scene01_audio.wav: 1118400 samples but the motion has 700 frames: expected exactly 1120000" in problems
    assert "scene02_audio.wav: sample rate is 16000 Hz" in problems
    assert "scene02_audio.wav: 1 channel(s)" in problems
    assert "scene03_body_pose.npy: 1 frame(s) hold NaN or inf (first: frame 5)" in problems
    assert "scene04_face_expression.npy: face expression has 255 dims per frame, the corpus says 256" in problems
    assert "scene05_missing_face_frames.npy: missing file" in problems
    with pytest.raises(CorpusError, match="7 problem"):
        Corpus(d)


def test_checker_frame_count_and_indices(official_corpus: Path) -> None:
    p = scene_paths(official_corpus, "scene06")
    np.save(p["face"], np.zeros((10, 256), np.float32))
    np.save(p["missing"], np.array([0, 9999]))
    problems = "\n".join(_problems(official_corpus))
    assert "scene06_face_expression.npy: 10 frames but the body pose has 850" in problems
    assert "scene06_missing_face_frames.npy: frame indices must lie in [0, 850)" in problems


def test_not_a_corpus(tmp_path: Path) -> None:
    assert "no sceneNN_audio.wav" in _problems(tmp_path)[0]
    assert "not a directory" in _problems(tmp_path / "nope")[0]
    with pytest.raises(CorpusError, match="not a directory"):
        Corpus(tmp_path / "nope")
