"""Small corpora the tests make themselves."""

from __future__ import annotations

import socket
from pathlib import Path

import numpy as np
import pytest
import torch

from gesticulate.data.layout import write_scene
from gesticulate.timebase import SAMPLES_PER_FRAME


def free_port() -> int:
    """A TCP port on 127.0.0.1 that nothing listens on now (for a server a test starts)."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def make_corpus(directory: Path, body_dim: int, face_dim: int, scenes: int = 8, frames: int = 700,
                seed: int = 0) -> Path:
    """Random motion and noise audio in the official layout (no rig.json), one missing-face run a scene."""
    rng = np.random.default_rng(seed)
    for i in range(scenes):
        t = frames + 30 * i
        audio = (0.05 * rng.standard_normal((t * SAMPLES_PER_FRAME, 2))).astype(np.float32)
        write_scene(directory, f"scene{i + 1:02d}", audio,
                    rng.standard_normal((t, body_dim)).astype(np.float32),
                    rng.standard_normal((t, face_dim)).astype(np.float32),
                    np.arange(10, 20))
    return directory


def make_people(directory: Path, names: tuple[str, ...], body_dim: int, face_dim: int, scenes: int = 7,
                frames: int = 650) -> Path:
    """A people directory: DIR/<name>/, a tiny corpus each (make_corpus), each person's motion offset its own way
    so that pooled statistics differ from any one person's."""
    for i, name in enumerate(names):
        d = make_corpus(directory / name, body_dim, face_dim, scenes=scenes, frames=frames, seed=10 + i)
        for path in d.glob("*_body_pose.npy"):
            np.save(path, (np.load(path) + 0.5 * i).astype(np.float32))
    return directory


@pytest.fixture(scope="module")
def one_thread():
    """Tiny models gain nothing from intra-op threads, and spinning threads crawl on a shared CPU."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


@pytest.fixture
def official_corpus(tmp_path: Path) -> Path:
    """An official-layout corpus: 104-d body, 256-d face codes, a pickled data_stats.pth of arrays."""
    d = make_corpus(tmp_path / "official", 104, 256)
    torch.save({
        "pose_mean": np.zeros(104), "pose_std": np.ones(104), "code_mean": np.zeros(256),
        "code_std": np.ones(256), "audio_mean": np.zeros(2, np.float32),
        "audio_std_flat": np.full(1, 0.05, np.float32), "pose_std_flat": np.ones(1),
    }, d / "data_stats.pth")
    return d
