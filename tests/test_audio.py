from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf

from gesticulate.audio import AudioError, load_conversation


@pytest.fixture(scope="module")
def speech(tmp_path_factory) -> Path:
    """Real speech from espeak-ng (22.05 kHz mono)."""
    path = tmp_path_factory.mktemp("speech") / "hello.wav"
    subprocess.run(["espeak-ng", "-w", str(path), "Hello there, how was your weekend?"], check=True)
    return path


def test_mono_is_self_with_silent_partner(speech: Path) -> None:
    audio = load_conversation(speech)
    raw, rate = sf.read(speech)
    assert rate != 48000 and audio.shape[1] == 2 and len(audio) % 1600 == 0
    assert len(audio) == pytest.approx(len(raw) * 48000 / rate, abs=1600)
    assert np.abs(audio[:, 0]).max() > 0.1 and not audio[:, 1].any()


def test_stereo_and_two_files(speech: Path, tmp_path: Path) -> None:
    raw, rate = sf.read(speech, dtype="float32")
    stereo = tmp_path / "stereo.flac"
    sf.write(stereo, np.stack([raw, 0.5 * raw[::-1]], 1), rate)
    a = load_conversation(stereo)
    np.testing.assert_allclose(np.abs(a[:, 1]).max(), 0.5 * np.abs(a[:, 0]).max(), rtol=0.05)
    b = load_conversation(speech, partner=speech)
    np.testing.assert_allclose(b[:, 0], b[:, 1])


def test_bad_audio(tmp_path: Path, speech: Path) -> None:
    with pytest.raises(AudioError, match="no such audio file"):
        load_conversation(tmp_path / "none.wav")
    junk = tmp_path / "junk.wav"
    junk.write_bytes(b"not audio at all")
    with pytest.raises(AudioError, match="not a readable audio file"):
        load_conversation(junk)
    empty = tmp_path / "empty.wav"
    sf.write(empty, np.zeros((0, 2), np.float32), 16000)
    with pytest.raises(AudioError, match="holds no samples"):
        load_conversation(empty)
    nan = tmp_path / "nan.wav"
    sf.write(nan, np.full((16000, 1), np.nan, np.float32), 16000, subtype="FLOAT")
    with pytest.raises(AudioError, match="NaN"):
        load_conversation(nan)
    short = tmp_path / "short.wav"
    sf.write(short, np.zeros((800, 1), np.float32), 16000)
    with pytest.raises(AudioError, match="at least 1 s"):
        load_conversation(short)
    many = tmp_path / "many.wav"
    sf.write(many, np.zeros((16000, 3), np.float32), 16000)
    with pytest.raises(AudioError, match="3 channels"):
        load_conversation(many)


def test_block_by_block_reading_matches_resampling_the_whole_file(speech: Path, monkeypatch) -> None:
    import soxr

    from gesticulate.audio import load

    raw, rate = sf.read(speech, dtype="float32")
    whole = soxr.resample(raw, rate, 48000, quality="HQ")
    monkeypatch.setattr(load, "BLOCK", 1000)  # many blocks, none aligned to anything
    audio = load_conversation(speech)
    assert len(audio) - len(whole) in range(0, 1600)  # padded to whole frames only
    np.testing.assert_allclose(audio[: len(whole), 0], whole, atol=1e-4)


def test_audio_that_cannot_fit_in_memory_is_refused_before_reading(speech: Path, monkeypatch) -> None:
    from gesticulate.audio import load

    monkeypatch.setattr(load, "available_memory", lambda: 1 << 10)  # 1 KiB free
    monkeypatch.setattr(load, "_stream_into", lambda *a: pytest.fail("read although it cannot fit"))
    with pytest.raises(AudioError, match=r"GiB at 48 kHz stereo and 0.0 GiB of memory is free; split"):
        load_conversation(speech)
