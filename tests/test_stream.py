"""Pipeline.stream: audio in chunks of any size, motion out as it becomes final, exactly the offline motion."""

from __future__ import annotations

import re
import time

import numpy as np
import pytest
import torch

from gesticulate.audio.load import AudioError
from gesticulate.export.livelink import APPLE_ORDER
from gesticulate.generation.random_bundle import write_random_bundle
from gesticulate.generation.windows import Window, plan_windows
from gesticulate.pipeline import Pipeline
from gesticulate.rig.blendshapes import blendshape_index
from gesticulate.stream.feed import Feed

STEPS = 2
pytestmark = pytest.mark.usefixtures("one_thread")


@pytest.fixture(scope="module")
def pipe(tmp_path_factory) -> Pipeline:
    # short windows, so a short clip spans several (the bundled model's are 20 s)
    return Pipeline.from_pretrained(write_random_bundle(tmp_path_factory.mktemp("bundle") / "tiny", distilled=True),
                                    window=150, overlap=60, fade=30)


def chunked(audio: np.ndarray, rng: np.random.Generator, largest: int = 9000) -> list[np.ndarray]:
    cuts = np.cumsum(rng.integers(1, largest, len(audio) // 2 + 1))
    return np.split(audio, cuts[cuts < len(audio)])


def joined(chunks) -> tuple[np.ndarray, np.ndarray, list[int]]:
    chunks = list(chunks)
    starts = [c.start for c in chunks]
    assert starts[0] == 0 and all(a.stop == b.start for a, b in zip(chunks, chunks[1:])), "gap-free, each frame once"
    return np.concatenate([c.face for c in chunks]), np.concatenate([c.body for c in chunks]), starts


@pytest.mark.parametrize("seconds, channels", [(13.3, 2), (4.0, 1), (7.0, 2), (5.0167, 2)])  # the last: a window
# whose lookahead frame is only the padding of the stream's last, partial frame
def test_a_stream_gives_exactly_the_offline_motion(pipe: Pipeline, seconds: float, channels: int) -> None:
    rng = np.random.default_rng(int(seconds * 10))
    n = int(seconds * 48_000)
    audio = (0.1 * rng.standard_normal((n, 2))).astype(np.float32)[:, :channels].squeeze()
    offline = pipe(audio, steps=STEPS, seed=4, person=None)
    face, body, starts = joined(pipe.stream(chunked(audio, rng), steps=STEPS, seed=4))
    assert body.shape == offline.body[0].shape and face.shape == offline.face[0].shape
    np.testing.assert_array_equal(body, offline.body[0])
    np.testing.assert_array_equal(face, offline.face[0])
    if seconds > 10:
        assert len(starts) > 2  # motion came out window by window, not at the end


def test_without_the_crossfade_a_stream_is_still_the_offline_motion(pipe: Pipeline) -> None:
    """Each window's last second then gives way to the next window's own (live streaming's windows)."""
    plain = Pipeline(pipe.bundle, pipe.device, window=150, overlap=60, fade=30, crossfade=False)
    rng = np.random.default_rng(3)
    audio = (0.1 * rng.standard_normal((7 * 48_000, 2))).astype(np.float32)
    offline = plain(audio, steps=STEPS, seed=4)
    face, body, _ = joined(plain.stream(chunked(audio, rng), steps=STEPS, seed=4))
    np.testing.assert_array_equal(body, offline.body[0])
    np.testing.assert_array_equal(face, offline.face[0])
    faded = pipe(audio, steps=STEPS, seed=4)  # the second window's in-painted frames end at 120, its fade at 150
    np.testing.assert_array_equal(offline.body[:, :120], faded.body[:, :120])
    assert not np.allclose(offline.body[:, 120:150], faded.body[:, 120:150])
    assert offline.settings["crossfade"] is False


def test_growing_windows_lead_into_the_sliding_ones() -> None:
    grown = plan_windows(300, window=150, overlap=120, fade=30, grow=True)
    assert grown[:6] == [Window(0, 30, 0, 0), Window(0, 60, 0, 30), Window(0, 90, 30, 30), Window(0, 120, 60, 30),
                         Window(0, 150, 90, 30), Window(30, 180, 90, 30)]
    assert grown[5:] == plan_windows(300, window=150, overlap=120, fade=30)[1:]  # after the first whole one
    assert plan_windows(45, window=150, overlap=120, fade=30, grow=True) == [Window(0, 30, 0, 0), Window(0, 45, 0, 30)]


@pytest.mark.parametrize("seconds", [1.5, 3.1, 9.0])
def test_a_stream_of_growing_windows_is_its_offline_motion_and_starts_a_stride_in(pipe: Pipeline,
                                                                                   seconds: float) -> None:
    grow = Pipeline(pipe.bundle, pipe.device, window=150, overlap=120, fade=30, crossfade=False, grow=True)
    rng = np.random.default_rng(6)
    audio = (0.1 * rng.standard_normal((int(seconds * 48_000), 2))).astype(np.float32)
    offline = grow(audio, steps=STEPS, seed=2)
    chunks = list(grow.stream((audio[i : i + 4800] for i in range(0, len(audio), 4800)), steps=STEPS, seed=2))
    face, body, starts = joined(chunks)
    np.testing.assert_array_equal(body, offline.body[0])
    np.testing.assert_array_equal(face, offline.face[0])
    if seconds > 5:  # one second out each second from the second second on, not after the first whole window
        assert [c.stop for c in chunks[:4]] == [30, 60, 90, 120]


def test_a_guide_window_gives_the_guide_that_much_audio_the_last_frame_held(pipe: Pipeline, monkeypatch) -> None:
    """guide_window: however short a window (a stream's first), its guide transformer reads that much audio, the
    window's own and then its last frame's input held over the rest, and samples only the window's keyframes; the
    clip's last window, after which the conversation is over, reads its own audio alone, as every window does
    without a guide_window. A stream is still its offline motion."""
    read = []  # (audio, keyframes, num_frames) of every guide call
    sample = pipe.bundle.guide.sample

    def spy(audio, num_keyframes=None, *, num_frames=None, **kwargs):
        read.append((audio, num_keyframes, num_frames))
        return sample(audio, num_keyframes, num_frames=num_frames, **kwargs)

    monkeypatch.setattr(pipe.bundle.guide, "sample", spy)
    windows = dict(window=150, overlap=120, fade=30, crossfade=False, grow=True)
    held = Pipeline(pipe.bundle, pipe.device, **windows, guide_window=200)
    rng = np.random.default_rng(5)
    audio = (0.1 * rng.standard_normal((int(2.5 * 48_000), 2))).astype(np.float32)
    offline = held(audio, steps=STEPS, seed=4)
    assert [(k, t) for _, k, t in read] == [(1, 200), (2, 200), (3, 75)]  # 1 s, 2 s, then the last window of 2.5 s
    for (x, _, _), frames in zip(read[:2], (30, 60), strict=True):
        r = x.shape[1] // 200  # audio feature frames per motion frame
        tail = x[:, frames * r :].reshape(x.shape[0], 200 - frames, r, *x.shape[2:])
        assert torch.equal(tail, x[:, None, (frames - 1) * r : frames * r].expand_as(tail))
    face, body, _ = joined(held.stream(chunked(audio, rng), steps=STEPS, seed=4))
    np.testing.assert_array_equal(body, offline.body[0])
    np.testing.assert_array_equal(face, offline.face[0])
    assert offline.settings["guide_window"] == 200
    read.clear()
    plain = Pipeline(pipe.bundle, pipe.device, **windows)(audio, steps=STEPS, seed=4)
    assert [t for _, _, t in read] == [30, 60, 75] and not np.allclose(plain.body, offline.body)
    with pytest.raises(ValueError, match=r"guide_window=-1: give a whole number of frames, 0 or more"):
        Pipeline(pipe.bundle, pipe.device, guide_window=-1)


def test_a_guide_preroll_gives_the_guide_a_quiet_room_before_the_conversation(pipe: Pipeline, monkeypatch) -> None:
    """guide_preroll: the guide first samples the pre-roll's keyframes from a quiet room alone, once; every window
    that begins at the conversation's start reads the room before its audio, those keyframes its prefix; later windows
    read their own audio alone. A stream is still its offline motion."""
    read = []  # (audio, keyframes, num_frames, prefix, tokens) of every guide call
    sample = pipe.bundle.guide.sample

    def spy(audio, num_keyframes=None, *, num_frames=None, prefix=None, **kwargs):
        tokens = sample(audio, num_keyframes, num_frames=num_frames, prefix=prefix, **kwargs)
        read.append((audio, num_keyframes, num_frames, prefix, tokens))
        return tokens

    monkeypatch.setattr(pipe.bundle.guide, "sample", spy)
    windows = dict(window=150, overlap=120, fade=30, crossfade=False, grow=True)
    room = Pipeline(pipe.bundle, pipe.device, **windows, guide_preroll=60)
    rng = np.random.default_rng(8)
    audio = (0.1 * rng.standard_normal((6 * 48_000, 2))).astype(np.float32)
    offline = room(audio, steps=STEPS, seed=4)
    # the room alone, the windows of 1 ... 5 s from the start after it, then the window of frames 30-180 alone
    assert [(k, t) for _, k, t, _, _ in read] == [(2, 60), (3, 90), (4, 120), (5, 150), (6, 180), (7, 210), (5, 150)]
    quiet, _, _, none, preroll = read[0]
    assert none is None and quiet.mean() < read[6][0].mean() - 1  # log-mel: the room is far quieter than the audio
    for x, k, _, prefix, tokens in read[1:6]:
        r = quiet.shape[1] // 60  # audio feature frames per motion frame
        assert torch.equal(x[:, : 60 * r], quiet) and torch.equal(prefix[:, :2], preroll)
        assert torch.equal(tokens[:, :2], preroll)
    assert not torch.equal(read[6][0][:, : 60 * r], quiet)
    face, body, _ = joined(room.stream(chunked(audio, rng), steps=STEPS, seed=4))
    np.testing.assert_array_equal(body, offline.body[0])
    np.testing.assert_array_equal(face, offline.face[0])
    assert offline.settings["guide_preroll"] == 60
    plain = Pipeline(pipe.bundle, pipe.device, **windows)(audio, steps=STEPS, seed=4)
    assert not np.allclose(plain.guide_poses, offline.guide_poses)
    for bad in (-30, 45):
        with pytest.raises(ValueError, match=rf"guide_preroll={bad}: give a whole number of guide keyframes' frames"):
            Pipeline(pipe.bundle, pipe.device, guide_preroll=bad)


def test_windows_that_sample_their_keyframes_ahead_give_the_body_the_next_one(pipe: Pipeline, monkeypatch) -> None:
    """lead: each window also samples the keyframes of the frames just after it, and its body is given them; a stream
    is still its offline motion, and a low-latency one hands each frame out once."""
    ahead = Pipeline(pipe.bundle, pipe.device, window=150, overlap=120, fade=30, crossfade=False, grow=True, lead=12)
    given = []  # (frames, guide keyframes) of every window's body
    sample = pipe.bundle.body.sample

    def spy(audio, num_frames, guide_poses=None, **kwargs):
        given.append((num_frames, guide_poses.shape[1]))
        return sample(audio, num_frames, guide_poses, **kwargs)

    monkeypatch.setattr(pipe.bundle.body, "sample", spy)
    rng = np.random.default_rng(8)
    audio = (0.1 * rng.standard_normal((int(6.5 * 48_000), 2))).astype(np.float32)
    offline = ahead(audio, steps=STEPS, seed=4)
    assert given and all(k == -(-(frames + 12) // 30) for frames, k in given)  # ceil((frames + lead) / 30)
    assert (30, 2) in given  # the first 1 s window is given its own keyframe and the one at its end
    face, body, _ = joined(ahead.stream(chunked(audio, rng), steps=STEPS, seed=4))
    np.testing.assert_array_equal(body, offline.body[0])
    np.testing.assert_array_equal(face, offline.face[0])
    assert offline.settings["lead"] == 12 and offline.guide_poses.shape[1] == -(-len(body) // 30)  # the clip's own
    plain = Pipeline(pipe.bundle, pipe.device, window=150, overlap=120, fade=30, crossfade=False, grow=True)
    assert not np.allclose(plain(audio, steps=STEPS, seed=4).body, offline.body)
    given.clear()
    face, body, _ = joined(ahead.stream(chunked(audio, rng), steps=STEPS, seed=4, every=10, immediate=True))
    assert len(body) == len(offline.body[0]) and np.isfinite(body).all()
    assert all(k == -(-(frames + 12) // 30) for frames, k in given)
    for lead in (-1, 31, 2.5):
        with pytest.raises(ValueError, match=r"lead=.*0 to 30"):
            Pipeline(pipe.bundle, pipe.device, window=150, overlap=120, fade=30, lead=lead)


@pytest.mark.parametrize("part", ["face", "body"])
def test_a_stream_with_a_distilled_part_is_its_offline_motion(pipe: Pipeline, part: str) -> None:
    """Live streaming's distilled face (body) in-paints and joins its windows as the full one does; the other part
    stays the same."""
    rng = np.random.default_rng(5)
    audio = (0.1 * rng.standard_normal((7 * 48_000, 2))).astype(np.float32)
    knob = {f"distilled_{part}": True}
    offline = pipe(audio, steps=STEPS, seed=4, **knob)
    face, body, _ = joined(pipe.stream(chunked(audio, rng), steps=STEPS, seed=4, **knob))
    np.testing.assert_array_equal(body, offline.body[0])
    np.testing.assert_array_equal(face, offline.face[0])
    full = pipe(audio, steps=STEPS, seed=4)
    other = "body" if part == "face" else "face"
    np.testing.assert_array_equal(getattr(full, other), getattr(offline, other))
    assert not np.allclose(getattr(full, part), getattr(offline, part))
    assert offline.settings[f"distilled_{part}"] is True


def test_a_stream_at_another_rate_and_a_generator_of_chunks(pipe: Pipeline) -> None:
    rng = np.random.default_rng(1)

    def microphone():  # 16 kHz mono in 100 ms chunks, for 6.05 s
        for _ in range(60):
            yield (0.1 * rng.standard_normal(1600)).astype(np.float32)
        yield np.zeros(800, np.float32)

    face, body, _ = joined(pipe.stream(microphone(), 16_000, steps=STEPS))
    assert len(body) == len(face) == 182  # 6.05 s at 30 fps, the last frame padded
    assert np.isfinite(body).all() and np.isfinite(face).all()


def test_a_low_latency_stream_hands_out_each_few_frames_the_same_whatever_the_chunks(pipe: Pipeline) -> None:
    rng = np.random.default_rng(3)
    audio = (0.1 * rng.standard_normal((int(7.3 * 48_000), 2))).astype(np.float32)
    face, body, starts = joined(pipe.stream(chunked(audio, rng), steps=STEPS, seed=4, every=10))
    assert body.shape == pipe(audio, steps=STEPS, seed=4).body[0].shape and len(face) == len(body)
    assert starts == list(range(0, starts[-1] + 1, 10))  # out once a second window has seen ten frames past them
    assert len(body) - starts[-1] <= 20  # and at the end what is left
    assert np.isfinite(body).all() and np.isfinite(face).all()
    again = joined(pipe.stream(chunked(audio, np.random.default_rng(9), largest=500), steps=STEPS, seed=4, every=10))
    np.testing.assert_array_equal(again[1], body)  # the motion depends on the audio, not on how it was cut
    np.testing.assert_array_equal(again[0], face)


def test_a_stream_that_catches_up_takes_what_waits_in_one_window_and_else_is_the_same(pipe: Pipeline) -> None:
    rng = np.random.default_rng(5)
    audio = (0.1 * rng.standard_normal((int(6.2 * 48_000), 2))).astype(np.float32)
    settings = dict(steps=STEPS, seed=4, every=10)
    frames = np.split(audio, np.arange(1600, len(audio), 1600))  # a frame at a time: nothing ever waits
    plain = joined(pipe.stream(frames, **settings))
    caught = joined(pipe.stream(frames, catch_up=True, **settings))
    np.testing.assert_array_equal(caught[1], plain[1])
    np.testing.assert_array_equal(caught[0], plain[0])
    face, body, starts = joined(pipe.stream([audio], catch_up=True, **settings))  # all of it waits at once
    steps = np.diff(starts)
    assert len(body) == len(plain[1]) and np.isfinite(body).all() and np.isfinite(face).all()
    assert set(steps) <= {10, 20, 30} and steps.max() == 30 and len(starts) < len(plain[2])  # up to half the overlap
    with pytest.raises(ValueError, match="catch_up is for the low-latency stream"):
        pipe.stream([audio], catch_up=True)


def test_an_immediate_stream_hands_each_window_out_an_every_sooner(pipe: Pipeline) -> None:
    rng = np.random.default_rng(6)
    audio = (0.1 * rng.standard_normal((int(6.2 * 48_000), 2))).astype(np.float32)
    sent = []  # clip frames of audio handed to the stream so far

    def frames():  # a frame at a time
        for i in range(0, len(audio), 1600):
            sent.append(i // 1600 + 1)
            yield audio[i : i + 1600]

    def heard(stream) -> tuple[tuple[np.ndarray, np.ndarray, list[int]], list[int]]:
        """The stream joined, and how many frames of audio it had been given when each chunk came out."""
        sent.clear()
        chunks, when = [], []
        for chunk in stream:
            chunks.append(chunk)
            when.append(sent[-1])
        return joined(chunks), when

    plain, plain_when = heard(pipe.stream(frames(), steps=STEPS, seed=4, every=10))
    (face, body, starts), when = heard(pipe.stream(frames(), steps=STEPS, seed=4, every=10, immediate=True))
    assert len(body) == len(plain[1]) and np.isfinite(body).all() and np.isfinite(face).all()
    # each ten frames are out once their own window has run (their audio and the frame the features read), where
    # the plain stream waits for the next window's: the same chunks, each one `every` sooner
    assert starts[: len(plain[2])] == plain[2] and when[:-1] == [start + 11 for start in starts[:-1]]
    assert [a - b for a, b in zip(plain_when[:-1], when)] == [10] * (len(plain_when) - 1)
    assert not np.array_equal(body, plain[1])  # nothing crossfades: other motion than the plain stream's
    (held, held_body, held_starts), held_when = heard(pipe.stream(frames(), steps=STEPS, seed=4, every=10,
                                                                  immediate=True, delay=4))
    # all but each window's newest 4 frames out once it has run; the next window crossfades from those 4
    assert held_starts == [0] + [start + 6 for start in range(0, held_starts[-1] - 6 + 1, 10)]
    assert held_when[:-1] == [stop + 4 + 1 for stop in held_starts[1:]]  # 4 frames later than without
    assert len(held_body) == len(body) and np.isfinite(held_body).all() and np.isfinite(held).all()
    assert not np.array_equal(held_body, body)
    with pytest.raises(ValueError, match="immediate is for the low-latency stream"):
        pipe.stream([audio], immediate=True)
    for delay, immediate in ((10, True), (-1, True), (2, False)):
        with pytest.raises(ValueError, match=r"delay=-?\d+: give a whole number of frames below `every` \(10\)"):
            pipe.stream([audio], every=10, immediate=immediate, delay=delay)


def test_a_paced_feed_counts_the_time_a_late_reader_let_the_audio_wait() -> None:
    feed = Feed([np.zeros(4800, np.float32)] * 3, 48_000, realtime=True)  # 0.1 s chunks
    chunks = iter(feed)
    next(chunks)
    time.sleep(0.4)  # the reader is busy: the second and third chunks were spoken meanwhile
    next(chunks), next(chunks)
    lag = feed.latencies(3, 9)  # frames 3-5 in the second chunk, 6-8 in the third
    assert 0.3 <= lag[:3].min() and 0.2 <= lag[3:].min() < lag[:3].min()


def test_a_feed_that_catches_up_hands_over_all_that_was_spoken_meanwhile_at_once() -> None:
    feed = Feed([np.full(4800, i, np.float32) for i in range(4)], 48_000, realtime=True, catch_up=True)
    chunks = iter(feed)
    assert len(next(chunks)) == 4800
    time.sleep(0.5)  # the reader is busy: the other three chunks are spoken meanwhile
    np.testing.assert_array_equal(next(chunks), np.repeat(np.arange(1, 4, dtype=np.float32), 4800))
    lag = feed.latencies(3, 12)  # frames 3-5, 6-8 and 9-11: each late from when its own chunk was spoken
    assert lag[0] > lag[3] > lag[6] and 0.09 < lag[0] - lag[3] < 0.11
    assert next(chunks, None) is None

    def torn():
        yield np.zeros(4800, np.float32)
        raise AudioError("talk.wav: the audio breaks off part way")

    with pytest.raises(AudioError, match="breaks off"):  # the reading thread's error is the reader's
        list(Feed(torn(), 48_000, catch_up=True))


def test_bad_streams_are_refused_clearly(pipe: Pipeline) -> None:
    with pytest.raises(AudioError, match="no audio"):
        list(pipe.stream([], steps=STEPS))
    with pytest.raises(AudioError, match=r"\(n,\) for the self alone or \(n, 2\)"):
        list(pipe.stream([np.zeros((100, 3), np.float32)], steps=STEPS))
    with pytest.raises(AudioError, match="NaN"):
        list(pipe.stream([np.full(100, np.nan, np.float32)], steps=STEPS))
    with pytest.raises(AudioError, match="8000 to 384000"):
        pipe.stream([], 100)
    with pytest.raises(ValueError, match="one take"):
        pipe.stream([], samples=2)
    for every in (0, 31, 2.5):
        with pytest.raises(ValueError, match=r"every=.*1 to half the overlap \(30\)"):
            pipe.stream([], every=every)


@pytest.fixture(scope="module")
def bundle_dir(tmp_path_factory):
    return write_random_bundle(tmp_path_factory.mktemp("bundle") / "cli")


def test_the_stream_command_from_a_file_and_from_stdin_with_live_link(bundle_dir, tmp_path) -> None:
    import json
    import socket

    import soundfile as sf
    from typer.testing import CliRunner

    from gesticulate.cli import app
    from gesticulate.motion import Motion
    from gesticulate.stream.livelink import decode

    rng = np.random.default_rng(2)
    audio = (0.1 * rng.standard_normal((3 * 16_000, 2))).astype(np.float32)
    sf.write(tmp_path / "talk.wav", audio, 16_000)
    common = ["--model", str(bundle_dir), "--window", "2", "--hop", "1", "--steps", "1", "--out", str(tmp_path / "o")]
    runner = CliRunner()
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as receiver:
        receiver.bind(("127.0.0.1", 0))
        receiver.settimeout(5)
        port = receiver.getsockname()[1]
        result = runner.invoke(app, ["stream", str(tmp_path / "talk.wav"), *common, "--grow", "--guide-window", "3",
                                     "--guide-preroll", "2", "--livelink", f"127.0.0.1:{port}"])
        assert result.exit_code == 0, result.output
        packets = [decode(receiver.recv(4096)) for _ in range(90)]
    assert [p.frame for p in packets] == list(range(90))
    assert re.search(r"frames 0-29 \(1\.0 s\)", result.output)  # --grow: the first second out on its own
    motion = Motion.load(tmp_path / "o" / "talk.npz")
    assert motion.body.shape == (1, 90, 315) and motion.settings["guide_window"] == 3
    assert motion.settings["guide_preroll"] == 2
    jaw = APPLE_ORDER.index("JawOpen")  # what Unreal shows is the motion written
    np.testing.assert_allclose([p.values[jaw] for p in packets], motion.face[0, :, blendshape_index("jawOpen")],
                               atol=1e-6)
    figures = json.loads((tmp_path / "o" / "talk.latency.json").read_text())
    assert figures["frames"] == 90 and 0 <= figures["latency_p50_s"] <= figures["latency_p95_s"] <= figures["latency_max_s"]
    assert "latency" in result.output

    pcm = (np.clip(audio[:, 0], -1, 1) * 32767).astype("<i2").tobytes()  # 16-bit mono, as a TTS engine writes it
    result = runner.invoke(app, ["stream", "--stdin", "--rate", "16000", "--channels", "1", *common, "--every", "0.2",
                                  "--immediate", "--delay", "0.1", "--lead", "1"], input=pcm)  # low latency
    assert result.exit_code == 0, result.output
    assert Motion.load(tmp_path / "o" / "stdin.npz").body.shape == (1, 90, 315)
    spans = [(int(a), int(b)) for a, b in re.findall(r"frames (\d+)-(\d+) ", result.output)]
    assert spans[0][0] == 0 and all(b + 1 == c for (_, b), (c, _) in zip(spans, spans[1:])), spans
    # out every 6 frames but the newest 3 (whole `every`s: the pipe's backlog caught up)
    assert (spans[0][1] + 1 + 3) % 6 == 0 and all((b + 1 - a) % 6 == 0 for a, b in spans[1:-1]), spans
    assert {k: v for k, v in json.loads((tmp_path / "o" / "stdin.latency.json").read_text()).items()
            if k in ("every_s", "immediate", "delay_s", "lead_s")} == {"every_s": 0.2, "immediate": True,
                                                                       "delay_s": 0.1, "lead_s": 1.0}


@pytest.mark.parametrize("args, message", [
    ([], "an audio file or --stdin"),
    (["--stdin"], "needs --rate"),
    (["--stdin", "--rate", "16000", "--channels", "3"], "--channels 3: give 1 (the self) or 2"),
    (["--stdin", "--rate", "16000", "--sample-format", "u8"], "--sample-format 'u8': choose one of s16, f32"),
    (["--stdin", "--rate", "100"], "--rate 100: 8000 to 384000 Hz"),
    (["X.wav", "--window", "2", "--hop", "2"], "shorter than --window"),
    (["X.wav", "--window", "4", "--hop", "1", "--every", "2"],
     "--every 2: give 1/30 s (one frame) to half of --window minus --hop (1.5 s)"),
    (["X.wav", "--immediate"], "--immediate is for the low-latency stream: give --every too"),
    (["X.wav", "--lead", "1.5"], "--lead 1.5: give 0 to 1 second (one guide keyframe period)"),
    (["X.wav", "--guide-window", "-1"], "--guide-window -1: give 0 (each window's own audio) or more seconds"),
    (["X.wav", "--guide-preroll", "-1"], "--guide-preroll -1: give 0 (none) or more seconds"),
    (["X.wav", "--every", "0.2", "--delay", "0.1"], "--delay 0.1: give it with --immediate, from 1/30 s"),
    (["X.wav", "--every", "0.2", "--immediate", "--delay", "0.2"], "to less than --every"),
    (["X.wav", "--window", "4", "--hop", "1", "--every", "0.5", "--grow"], "--grow is for windows every --hop"),
    (["X.wav", "--livelink", "host:99999"], "HOST:PORT"),
    (["X.wav", "--samples", "2"], "one take"),
    (["missing.wav"], "no such audio file"),
])
def test_the_stream_command_refuses_bad_input_in_one_line(bundle_dir, tmp_path, args, message) -> None:
    import soundfile as sf
    from typer.testing import CliRunner

    from gesticulate.cli import app

    sf.write(tmp_path / "X.wav", np.zeros((16_000, 1), np.float32), 16_000)
    args = [str(tmp_path / a) if a.endswith(".wav") else a for a in args]
    result = CliRunner().invoke(app, ["stream", *args, "--model", str(bundle_dir), "--out", str(tmp_path / "o")])
    assert result.exit_code == 2 and message in " ".join(result.output.split()), result.output
    assert "Traceback" not in result.output


def test_a_long_stream_keeps_memory_bounded(pipe: Pipeline) -> None:
    import tracemalloc

    def peak(seconds: float) -> int:
        rng = np.random.default_rng(3)
        chunks = ((0.1 * rng.standard_normal((4800, 2))).astype(np.float32) for _ in range(int(seconds * 10)))
        tracemalloc.start()
        frames = sum(len(c.body) for c in pipe.stream(chunks, steps=1))
        _, top = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        assert frames == int(seconds * 30)
        return top

    short, long = peak(10), peak(40)
    assert long < 1.2 * short, (short, long)  # four times the audio, not four times the memory
