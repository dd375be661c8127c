"""Audio chunks for `Pipeline.stream` from a file or raw PCM on standard input, optionally paced at real
time, with when each arrived: the latency of every frame that comes back is measured from that.

A frame's latency is the time from the moment its audio had all arrived (the chunk holding the
frame's last sample was handed over; paced at real time, when its last sample was spoken, so a stream
that falls behind counts the time its audio waited to be read) to the moment the frame came out.
"""

from __future__ import annotations

import queue
import sys
import threading
import time
from collections import deque
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import BinaryIO

import numpy as np

from gesticulate.audio.load import MAX_RATE, MIN_RATE, AudioError, audio_info
from gesticulate.timebase import FPS

SAMPLE_FORMATS = {"s16": np.dtype("<i2"), "f32": np.dtype("<f4")}


def file_chunks(path: str | Path, chunk_seconds: float) -> tuple[Iterator[np.ndarray], int]:
    """(chunks of `chunk_seconds` at the file's own rate, that rate) for a mono or stereo audio file."""
    import soundfile as sf

    info = audio_info(path)
    if info.channels > 2:
        raise AudioError(f"{path}: {info.channels} channels; give mono (self only) or stereo (self, partner)")
    size = max(1, int(chunk_seconds * info.samplerate))

    def read() -> Iterator[np.ndarray]:
        try:
            with sf.SoundFile(str(path)) as f:
                yield from f.blocks(blocksize=size, dtype="float32")
        except (RuntimeError, sf.LibsndfileError) as err:
            raise AudioError(f"{path}: the audio breaks off part way ({err})") from None

    return read(), info.samplerate


def pcm_chunks(stream: BinaryIO, rate: int, channels: int, sample_format: str,
               chunk_seconds: float) -> Iterator[np.ndarray]:
    """Raw little-endian PCM (s16 or f32, `channels` interleaved) -> float32 chunks, until the stream ends.
    The format is checked here, before the first read."""
    if not MIN_RATE <= rate <= MAX_RATE:
        raise AudioError(f"--rate {rate}: {MIN_RATE} to {MAX_RATE} Hz is accepted")
    if channels not in (1, 2):
        raise AudioError(f"--channels {channels}: give 1 (the self) or 2 (self, partner)")
    if sample_format not in SAMPLE_FORMATS:
        raise AudioError(f"--sample-format {sample_format!r}: choose one of {', '.join(SAMPLE_FORMATS)}")
    dtype = SAMPLE_FORMATS[sample_format]
    frame_bytes = dtype.itemsize * channels
    size = max(1, int(chunk_seconds * rate)) * frame_bytes

    def read() -> Iterator[np.ndarray]:
        rest = b""
        while data := stream.read(size - len(rest)):
            rest += data
            whole = len(rest) // frame_bytes * frame_bytes
            if whole:
                x = np.frombuffer(rest[:whole], dtype).reshape(-1, channels).astype(np.float32)
                if sample_format == "s16":  # f32 passes as it is (NaNs too: the stream refuses them with a message)
                    x *= 1.0 / 32768
                rest = rest[whole:]
                yield x if channels == 2 else x[:, 0]

    return read()


def stdin_chunks(rate: int, channels: int, sample_format: str, chunk_seconds: float) -> Iterator[np.ndarray]:
    return pcm_chunks(sys.stdin.buffer, rate, channels, sample_format, chunk_seconds)


class Feed:
    """Iterates `chunks` (at `rate` Hz), pacing them at real time if asked, and remembers when each arrived.

    catch_up: the source is read on a thread of its own as fast as it gives (or, with realtime, as it is
    spoken), and each pull hands over everything that has come since the last one as one chunk, so a reader
    that fell behind (Pipeline.stream's catch_up) is not handed the backlog a chunk at a time."""

    def __init__(self, chunks: Iterable[np.ndarray], rate: int, realtime: bool = False, catch_up: bool = False) -> None:
        self.chunks, self.rate, self.realtime, self.catch_up = chunks, rate, realtime, catch_up
        self.samples = 0  # handed over so far
        self._arrived: deque[tuple[int, float]] = deque()  # (samples handed over after a chunk, when)
        self.started: float | None = None

    def _paced(self) -> Iterator[tuple[np.ndarray, float]]:
        """(chunk, when it arrived) from the source."""
        had = 0
        for chunk in self.chunks:
            had += len(chunk)
            arrived = time.perf_counter()
            if self.realtime:  # a live source has a chunk once its last sample has been spoken, pulled or not yet
                spoken = self.started + had / self.rate
                time.sleep(max(0.0, spoken - arrived))
                arrived = spoken  # a stream that falls behind is late by the time the chunk waited too
            yield chunk, arrived

    def __iter__(self) -> Iterator[np.ndarray]:
        self.started = time.perf_counter()
        for waiting in (_gathered(self._paced()) if self.catch_up else ([c] for c in self._paced())):
            for chunk, arrived in waiting:
                self.samples += len(chunk)
                self._arrived.append((self.samples, arrived))
            yield np.concatenate([c for c, _ in waiting])

    def latencies(self, start: int, stop: int) -> np.ndarray:
        """Seconds from each of frames [start, stop) having its audio to now (call as the frames come out)."""
        now = time.perf_counter()
        out = np.empty(stop - start)
        for i, frame in enumerate(range(start, stop)):
            needed = min(self.samples, -(-(frame + 1) * self.rate // FPS))  # the padded last frame: the end
            while len(self._arrived) > 1 and self._arrived[0][0] < needed:
                self._arrived.popleft()  # frames come out in order: what is older is never asked again
            out[i] = now - self._arrived[0][1]
        return out


_END = object()


class Backlog:
    """Items put on one thread and taken on another: each take is every item put since the last one (at least
    one), so a reader that fell behind gets its backlog at once; `end` (with the producer's error, if any)
    ends the takes once what came before it is taken."""

    def __init__(self) -> None:
        self._items: queue.Queue = queue.Queue()

    def put(self, item) -> None:
        self._items.put((item, None))

    def end(self, error: BaseException | None = None) -> None:
        self._items.put((_END, error))

    def __iter__(self) -> Iterator[list]:
        while True:
            batch = [self._items.get()]
            while not self._items.empty():
                batch.append(self._items.get_nowait())
            got = [item for item, _ in batch if item is not _END]
            if got:
                yield got
            ends = [error for item, error in batch if item is _END]
            if ends:
                if ends[0] is not None:
                    raise ends[0]
                return


def _gathered(items: Iterator) -> Iterator[list]:
    """`items` read on a thread of their own, taken as a Backlog."""
    backlog = Backlog()

    def read() -> None:
        try:
            for item in items:
                backlog.put(item)
        except BaseException as err:  # noqa: BLE001 - the reader's error is the consumer's (a torn file, say)
            backlog.end(err)
        else:
            backlog.end()

    threading.Thread(target=read, name="feed", daemon=True).start()
    return iter(backlog)
