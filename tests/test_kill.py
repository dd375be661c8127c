"""Killed at a random moment, a command leaves only complete files under their final names.

`synth`, `generate`, `render` and `train` each run 10 times into the same directory and get SIGKILL at a
random moment of their run; after every kill each file under a final name (not a hidden temporary one)
must load with the reader of its kind. Then the command runs to the end in the same directory: it
must finish (training resumes from its last checkpoint) and, for `train`, land on the weights of a run
that was never interrupted.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf
import torch
import yaml
from safetensors.numpy import load_file

from gesticulate.data.corpus import Corpus
from gesticulate.generation import defaults
from gesticulate.io import read_npz

pytestmark = pytest.mark.slow
KILLS = 10
ENV = {**os.environ, "OMP_NUM_THREADS": "1"}


def run(args: list[str], kill_after: float | None = None, timeout: float = 600) -> int | None:
    """The CLI with `args`; SIGKILL after `kill_after` s (None: to the end). Its exit status, None when killed."""
    process = subprocess.Popen([sys.executable, "-m", "gesticulate.cli", *args], env=ENV,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        _, err = process.communicate(timeout=timeout if kill_after is None else kill_after)
    except subprocess.TimeoutExpired:
        process.send_signal(signal.SIGKILL)
        process.communicate()
        return None
    assert process.returncode == 0 or kill_after is not None, err.decode()[-2000:]
    return process.returncode


def check_file(path: Path) -> None:
    """Load `path` with the reader of its kind (raises if it is incomplete)."""
    kind = path.suffix
    if kind == ".npz":
        read_npz(path)
    elif kind == ".json":
        json.loads(path.read_text())
    elif kind in (".yaml", ".yml"):
        yaml.safe_load(path.read_text())
    elif kind == ".safetensors":
        load_file(path)
    elif kind == ".npy":
        np.load(path, allow_pickle=False)
    elif kind in (".flac", ".wav"):
        sf.read(path)
    elif kind == ".ckpt":
        torch.load(path, map_location="cpu", weights_only=True)  # as training resumes from it
    elif kind == ".mp4":
        import imageio_ffmpeg

        frames, _ = imageio_ffmpeg.count_frames_and_secs(str(path))
        assert frames > 0, path


def complete_files(root: Path) -> int:
    """Check every file under a final name below root; how many there were."""
    files = [p for p in root.rglob("*") if p.is_file() and not any(part.startswith(".") for part in p.relative_to(root).parts)]
    for path in files:
        try:
            check_file(path)
        except Exception as err:  # noqa: BLE001 - any failure to read is what the test looks for
            raise AssertionError(f"{path} is not complete after a kill: {type(err).__name__}: {err}") from None
    return len(files)


def kills(args: list[str], root: Path, longest: float, seed: int) -> None:
    """KILLS runs of `args`, each killed at a random moment of its first `longest` s; the files checked after each."""
    for moment in np.random.default_rng(seed).uniform(0.3, longest, KILLS):
        run(args, kill_after=float(moment))
        complete_files(root)


@pytest.fixture(scope="module")
def corpus(tmp_path_factory) -> Path:
    """A corpus written by a synth that was killed 10 times first, then run to the end."""
    out = tmp_path_factory.mktemp("kill") / "corpus"
    args = ["synth", "--out", str(out), "--scenes", "7", "--minutes", "0.4", "--seed", "3"]
    kills(args, out.parent, 8.0, seed=0)
    run(args)
    return out


def test_synth_killed_then_rerun_writes_a_clean_corpus(corpus):
    assert complete_files(corpus) > 0
    assert len(Corpus(corpus).names) == 7
    assert run(["data", "check", str(corpus)]) == 0


def test_generate_killed_leaves_complete_files(tmp_path):
    out = tmp_path / "gen"
    args = ["generate", str(defaults.DEMO_AUDIO), "--out", str(out), "--samples", "1", "--steps", "2", "--render"]
    kills(args, tmp_path, 25.0, seed=1)
    run(args)
    assert {p.suffix for p in out.iterdir() if not p.name.startswith(".")} >= {".npz", ".mp4"}
    assert complete_files(out) >= 2


def test_render_killed_leaves_complete_files(corpus, tmp_path):
    video = tmp_path / "clip.mp4"
    args = ["render", str(corpus), "--seconds", "6", "--out", str(video)]  # 180 frames: two worker processes
    kills(args, tmp_path, 12.0, seed=2)
    run(args)
    check_file(video)


def test_train_killed_resumes_to_the_uninterrupted_weights(corpus, tmp_path):
    args = lambda out: ["train", "vq", "--data", str(corpus), "--out", str(out), "--steps", "600",  # noqa: E731
                        "--batch-size", "4", "--threads", "1"]
    killed, whole = tmp_path / "killed", tmp_path / "whole"
    kills(args(killed), killed.parent, 20.0, seed=3)
    run(args(killed))
    run(args(whole))
    a, b = load_file(killed / "vq" / "model.safetensors"), load_file(whole / "vq" / "model.safetensors")
    assert a.keys() == b.keys()
    worst = max(float(np.abs(a[k].astype(np.float64) - b[k]).max()) for k in a)
    assert worst == 0.0, f"resumed weights differ from the uninterrupted run's by up to {worst}"
