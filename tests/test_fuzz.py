"""Malformed input of every kind, through the CLI as a user would give it: never a traceback, never a hang.

Each case is an input made broken on purpose (audio, bundle, corpus, motion file, synth's sizes, raw PCM
on stdin) given to generate, data check, export, render, train, evaluate, synth or stream; the command must end
within its time limit with exit status 0 (it could use the input after all), 1 (`data check` found
problems) or 2 (a one-line error), and must not raise. A fast sample runs by default; the slow test runs
1,000 and more (`FUZZ_CASES` to change how many).
"""

from __future__ import annotations

import io
import json
import os
import shutil
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf
from typer.testing import CliRunner

from conftest import free_port, make_corpus
from gesticulate.cli import app
from gesticulate.generation.random_bundle import write_random_bundle
from gesticulate.motion import Motion
from gesticulate.rig.metadata import MANNEQUIN

pytestmark = pytest.mark.usefixtures("one_thread")
LIMIT_S = 60.0  # per case: a hang fails the case, not the suite
RATE = 16_000


def _speech_like(rng: np.random.Generator, seconds: float = 1.5, channels: int = 2) -> np.ndarray:
    t = np.arange(int(seconds * RATE)) / RATE
    tone = np.sin(2 * np.pi * rng.uniform(100, 300) * t) * (np.sin(2 * np.pi * 3 * t) > 0)
    return (0.2 * np.stack([tone, rng.standard_normal(len(t)) * 0.05][:channels], 1)).astype(np.float32)


def _encoded(audio: np.ndarray, fmt: str, subtype: str | None = None) -> bytes:
    buffer = io.BytesIO()
    sf.write(buffer, audio, RATE, format=fmt, subtype=subtype)
    return buffer.getvalue()


def _corrupt(data: bytes, rng: np.random.Generator) -> bytes:
    """One of: cut short, bytes overwritten, bytes dropped, bytes inserted, header zeroed."""
    data = bytearray(data)
    how = rng.integers(5)
    if how == 0:
        return bytes(data[: rng.integers(0, len(data))])
    if how == 1:
        for i in rng.integers(0, len(data), rng.integers(1, 64)):
            data[i] = rng.integers(256)
        return bytes(data)
    if how == 2:
        start = rng.integers(0, len(data))
        return bytes(data[:start] + data[start + rng.integers(1, 4096):])
    if how == 3:
        start = rng.integers(0, len(data))
        return bytes(data[:start] + rng.bytes(rng.integers(1, 512)) + data[start:])
    header = int(rng.integers(4, 64))
    data[:header] = b"\0" * header
    return bytes(data)


def audio_case(rng: np.random.Generator, directory: Path) -> Path:
    """A broken (or surprising) audio file of one of many kinds."""
    kind = rng.choice(["empty", "text", "random", "wav", "flac", "ogg", "mp3", "nan", "inf", "channels", "short",
                       "silence", "rate", "mislabelled", "huge_values"])
    name = f"case_{rng.integers(1 << 30)}"
    audio = _speech_like(rng)
    if kind == "empty":
        data, suffix = b"", ".wav"
    elif kind == "text":
        data, suffix = b"this is not audio\n" * int(rng.integers(1, 100)), str(rng.choice([".wav", ".mp3", ".flac"]))
    elif kind == "random":
        data, suffix = rng.bytes(int(rng.integers(1, 100_000))), str(rng.choice([".wav", ".ogg", ".mp3"]))
    elif kind in ("wav", "flac", "ogg", "mp3"):
        fmt = {"wav": "WAV", "flac": "FLAC", "ogg": "OGG", "mp3": "MP3"}[kind]
        data, suffix = _corrupt(_encoded(audio, fmt), rng), f".{kind}"
    elif kind in ("nan", "inf", "huge_values"):
        audio[rng.integers(0, len(audio), 10)] = {"nan": np.nan, "inf": np.inf, "huge_values": 1e30}[kind]
        data, suffix = _encoded(audio, "WAV", "FLOAT"), ".wav"
    elif kind == "channels":
        data, suffix = _encoded(np.tile(audio[:, :1], (1, int(rng.integers(3, 9)))), "WAV"), ".wav"
    elif kind == "short":
        data, suffix = _encoded(audio[: int(rng.integers(1, RATE))], "WAV"), ".wav"
    elif kind == "silence":
        data, suffix = _encoded(np.zeros_like(audio), "FLAC"), ".flac"
    elif kind == "rate":
        buffer = io.BytesIO()
        sf.write(buffer, audio, int(rng.choice([1, 8, 1000, 7_999, 384_001, 1_000_000])), format="WAV")
        data, suffix = buffer.getvalue(), ".wav"
    else:  # mislabelled: one format under another's name
        data, suffix = _encoded(audio, "FLAC"), str(rng.choice([".wav", ".mp3", ".ogg"]))
    path = directory / f"{name}{suffix}"
    path.write_bytes(data)
    return path


def _copy_with_target(rng: np.random.Generator, good: Path, copy: Path) -> tuple[Path, Path, int]:
    """A copy of a good directory, one of its files to break, and how (0-3)."""
    shutil.copytree(good, copy)
    files = sorted(p for p in copy.rglob("*") if p.is_file())
    return copy, files[rng.integers(len(files))], int(rng.integers(4))


def bundle_case(rng: np.random.Generator, good: Path, directory: Path) -> Path:
    """A copy of a good bundle with one file broken: truncated weights, bad JSON, wrong dims, missing files."""
    bundle, target, how = _copy_with_target(rng, good, directory / f"bundle_{rng.integers(1 << 30)}")
    if how == 0:
        target.unlink()
    elif how == 1:
        target.write_bytes(_corrupt(target.read_bytes(), rng))
    elif how == 2 and target.suffix == ".json":
        record = json.loads(target.read_text())
        key = sorted(record)[rng.integers(len(record))] if isinstance(record, dict) and record else None
        if key is not None:
            record[key] = [None, -1, "x", 1e9, {}][rng.integers(5)]
        target.write_text(json.dumps(record))
    else:
        target.write_bytes(rng.bytes(int(rng.integers(0, 2000))))
    return bundle


def corpus_case(rng: np.random.Generator, good: Path, directory: Path) -> Path:
    """A copy of a good corpus with one file broken: NaN arrays, wrong dims, mismatched lengths, bad bytes."""
    corpus, target, how = _copy_with_target(rng, good, directory / f"corpus_{rng.integers(1 << 30)}")
    if target.suffix == ".npy" and how < 3:
        array = np.load(target)
        if how == 0:
            array = array.astype(np.float32)
            array.flat[rng.integers(array.size)] = np.nan
        elif how == 1:
            array = array[: rng.integers(0, len(array))]
        else:
            array = array.reshape(len(array), -1)[:, : rng.integers(0, array.reshape(len(array), -1).shape[1] + 1)]
        np.save(target, array)
    else:
        target.write_bytes(_corrupt(target.read_bytes(), rng))
    return corpus


def motion_case(rng: np.random.Generator, good: Path, directory: Path) -> Path:
    path = directory / f"motion_{rng.integers(1 << 30)}.npz"
    path.write_bytes(_corrupt(good.read_bytes(), rng))
    return path


def synth_out(rng: np.random.Generator, directory: Path) -> Path:
    """Where synth is asked to write: a new directory, an existing file, a non-empty directory, a path under a file."""
    how = rng.integers(4)
    if how == 0:
        return directory / "corpus"
    (directory / "file").write_text("not a directory")
    (directory / "full").mkdir()
    (directory / "full" / "notes.txt").write_text("someone's work")
    return [directory / "file", directory / "full", directory / "file" / "under"][how - 1]


def synth_options(rng: np.random.Generator) -> list[str]:
    """Sizes a user might mistype: zero, negative, huge, not a number (and small good ones)."""
    bad = ["0", "-1", "x", "1e12", "nan", ""]
    options = {"--scenes": "1", "--minutes": "0.05", "--people": "1", "--takes": "1"}
    option = sorted(options)[rng.integers(len(options))]
    options[option] = bad[rng.integers(len(bad))]
    return [part for key, value in options.items() for part in (key, value)]


def stdin_options(rng: np.random.Generator) -> list[str]:
    """What raw PCM on stdin is said to be: mostly sensible, sometimes not."""
    return ["--rate", str(rng.choice([1, 8000, 16000, 44100, 48000, 10**7])), "--channels", str(rng.choice([0, 1, 2, 5])),
            "--sample-format", str(rng.choice(["s16", "f32", "u8"]))]


@pytest.fixture(scope="module")
def world(tmp_path_factory):
    root = tmp_path_factory.mktemp("fuzz")
    rng = np.random.default_rng(0)
    good_audio = root / "good.wav"
    sf.write(good_audio, _speech_like(rng), RATE)
    bundle = write_random_bundle(root / "bundle")
    corpus = make_corpus(root / "corpus", MANNEQUIN.body_dim, MANNEQUIN.face_dim, scenes=7, frames=120)
    MANNEQUIN.save(corpus)
    # long enough for a training window and a 20-s test chunk: train and evaluate get past the corpus' size
    long_corpus = make_corpus(root / "long", MANNEQUIN.body_dim, MANNEQUIN.face_dim, scenes=7, frames=660)
    MANNEQUIN.save(long_corpus)
    motion = Motion(face=rng.uniform(0, 1, (1, 40, 52)), body=np.zeros((1, 40, 315)), fps=30, rig=MANNEQUIN)
    return dict(root=root, audio=good_audio, bundle=bundle, corpus=corpus, long_corpus=long_corpus,
                motion=motion.save(root / "motion.npz"))


def _cases(world: dict, count: int, seed: int) -> list[tuple[str, Callable[[Path], list[str]]]]:
    """(label, make(dir) -> CLI arguments) for `count` cases, every kind in turn."""
    rng = np.random.default_rng(seed)
    generate = ["--steps", "1", "--samples", "1", "--sampler", "ddim"]
    stream = ["--window", "2", "--hop", "1", "--steps", "1"]
    kinds = [
        ("audio", lambda d: ["generate", str(audio_case(rng, d)), "--model", str(world["bundle"]),
                             "--out", str(d / "out"), *generate]),
        ("partner", lambda d: ["generate", str(world["audio"]), "--partner", str(audio_case(rng, d)),
                               "--model", str(world["bundle"]), "--out", str(d / "out"), *generate]),
        ("bundle", lambda d: ["generate", str(world["audio"]), "--model", str(bundle_case(rng, world["bundle"], d)),
                              "--out", str(d / "out"), *generate]),
        ("corpus", lambda d: ["data", "check", str(corpus_case(rng, world["corpus"], d))]),
        ("motion", lambda d: ["export", str(motion_case(rng, world["motion"], d)), "--out", str(d / "x.bvh")]),
        ("render", lambda d: ["render", str(corpus_case(rng, world["corpus"], d)), "--seconds", "0.2",
                              "--size", "64", "--out", str(d / "x.mp4")]),
        ("train", lambda d: ["train", "vq", "--data", str(corpus_case(rng, world["long_corpus"], d)),
                             "--out", str(d / "b"), "--steps", "1", "--batch-size", "1"]),
        ("evaluate", lambda d: ["evaluate", "--model", str(bundle_case(rng, world["bundle"], d)),
                                "--data", str(world["long_corpus"]), "--out", str(d / "e"), "--samples", "2",
                                "--chunks", "1", "--steps", "1"]),
        ("synth", lambda d: ["synth", "--out", str(synth_out(rng, d)), *synth_options(rng)]),
        ("stream", lambda d: ["stream", str(audio_case(rng, d)), "--model", str(world["bundle"]), "--out",
                              str(d / "out"), *stream]),
        ("stdin", lambda d: (["stream", "--stdin", "--model", str(world["bundle"]), "--out", str(d / "out"), *stream,
                              *stdin_options(rng)], rng.bytes(int(rng.integers(0, 200_000))))),
    ]
    return [kinds[i % len(kinds)] for i in range(count)]


def _run(world: dict, count: int, seed: int) -> dict[str, int]:
    import lightning.pytorch  # noqa: F401 - imported here, its log handler keeps this process' stderr, not a case's

    runner, outcomes = CliRunner(), {}
    for i, (label, make) in enumerate(_cases(world, count, seed)):
        directory = world["root"] / f"case{seed}_{i}"
        directory.mkdir()
        made = make(directory)
        args, data = made if isinstance(made, tuple) else (made, None)  # data: what the command reads on stdin
        start = time.monotonic()
        result = runner.invoke(app, args, input=data)
        elapsed = time.monotonic() - start
        shown = f"case {i} ({label}): gesticulate {' '.join(args)}\n{result.output}"
        assert result.exception is None or isinstance(result.exception, SystemExit), \
            f"{shown}\nraised {type(result.exception).__name__}: {result.exception}"
        assert result.exit_code in (0, 1, 2) and "Traceback" not in result.output, shown
        assert elapsed < LIMIT_S, f"{shown}\ntook {elapsed:.0f} s"
        outcomes[f"{label}:{result.exit_code}"] = outcomes.get(f"{label}:{result.exit_code}", 0) + 1
        shutil.rmtree(directory, ignore_errors=True)
    return outcomes


def test_a_sample_of_broken_inputs(world) -> None:
    outcomes = _run(world, 40, seed=1)
    assert sum(outcomes.values()) == 40
    assert any(k.endswith(":2") for k in outcomes)  # most are refused


@pytest.mark.slow
def test_a_thousand_broken_inputs(world) -> None:
    count = int(os.environ.get("FUZZ_CASES", 1000))
    outcomes = _run(world, count, seed=2)
    print("fuzz outcomes (kind:exit status -> cases):", json.dumps(outcomes, sort_keys=True))


def _answers(port: int) -> bool:
    import socket

    with socket.socket() as s:
        return s.connect_ex(("127.0.0.1", port)) == 0


@pytest.mark.slow
def test_serve_with_broken_bundles(world) -> None:
    """`serve` runs until stopped, so each case is its own process: it must either refuse the bundle in one
    line or come up and answer on its port (then it is stopped); never a traceback."""
    import subprocess
    import sys

    rng = np.random.default_rng(4)
    outcomes = {"refused": 0, "served": 0}
    for i in range(int(os.environ.get("FUZZ_SERVE_CASES", 12))):
        directory = world["root"] / f"serve{i}"
        directory.mkdir()
        bundle, port = bundle_case(rng, world["bundle"], directory), free_port()
        args = ["serve", "--model", str(bundle), "--port", str(port)]
        proc = subprocess.Popen([sys.executable, "-c", "from gesticulate.cli import app; app()", *args],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        deadline, answered = time.monotonic() + 120, False
        while proc.poll() is None and not answered and time.monotonic() < deadline:
            time.sleep(0.5)
            answered = _answers(port)
        served = proc.poll() is None
        if served:
            proc.terminate()
        output = proc.communicate(timeout=30)[0]
        shown = f"case {i}: gesticulate {' '.join(args)}\n{output}"
        assert "Traceback" not in output, shown
        assert answered if served else proc.returncode == 2, shown  # up and answering, or refused in one line
        outcomes["served" if served else "refused"] += 1
        shutil.rmtree(directory, ignore_errors=True)
    print("serve outcomes:", outcomes)
