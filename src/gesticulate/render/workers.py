"""Writing a clip's frames to an MP4: in this process, or split over worker processes.

llvmpipe sets up each frame's triangles on the thread that draws and shades its pixels on its
own threads, so one process keeps two cores busy only part of the time. Where cores are free,
contiguous runs of frames go to forked worker processes with one llvmpipe thread per core; each
writes its own H.264 segment, and the segments are joined without re-encoding, the audio muxed in
(benchmarks/render_speed.py measures both ways side by side).
"""

from __future__ import annotations

import multiprocessing
import os
import shutil
import signal
import tempfile
import threading
from collections.abc import Callable
from multiprocessing.connection import wait
from pathlib import Path

import numpy as np

from gesticulate.io import free_cores
from gesticulate.progress import ProgressFn
from gesticulate.render import gl
from gesticulate.render.encode import VideoWriter, join_segments
from gesticulate.render.gl import Antialias, GLRenderer

Draw = Callable[[GLRenderer, int], np.ndarray]  # (renderer, frame index) -> (H, W, 3) uint8 image
MIN_FRAMES_PER_WORKER = 90  # below 3 s a worker's start-up (a fork, a GL context, an encoder) outweighs it
MAX_WORKERS = 8


def can_fork() -> bool:
    """Whether worker processes can be forked from here: not without fork, not once this process has
    made a GL context (the fork would copy its llvmpipe state but not its threads, and hang), and
    only from the main thread (a server's job thread may share the process with locks held elsewhere)."""
    return (not gl.contexts_made and "fork" in multiprocessing.get_all_start_methods()
            and threading.current_thread() is threading.main_thread())


def worker_count(frames: int) -> int:
    """Processes to draw `frames` frames with: one per core, each given at least MIN_FRAMES_PER_WORKER."""
    return max(1, min(free_cores(), MAX_WORKERS, frames // MIN_FRAMES_PER_WORKER))


def write_frames(path: str | os.PathLike, size: tuple[int, int], gl_size: tuple[int, int], frames: int,
                 draw: Draw, *, audio: np.ndarray | None, fps: float, sample_rate: int, antialias: Antialias,
                 progress: ProgressFn | None = None, workers: int | None = None) -> Path:
    """Draw frames 0..frames-1 with a `gl_size` renderer into a `size` MP4 at `path` with `audio`.
    `workers`: processes to draw with (None: `worker_count`); this process alone where it cannot fork."""
    workers = worker_count(frames) if workers is None else max(1, min(workers, frames))
    if workers == 1 or not can_fork():
        with GLRenderer(gl_size, antialias) as renderer, VideoWriter(path, size, fps, audio, sample_rate,
                                                                      frames) as out:
            for t in range(frames):
                out.write(draw(renderer, t))
                if progress is not None:
                    progress(t + 1, frames)
        return Path(path)
    return _write_in_workers(path, size, gl_size, frames, draw, workers, audio, fps, sample_rate, antialias, progress)


def _write_in_workers(path, size, gl_size, frames, draw, workers, audio, fps, sample_rate, antialias, progress) -> Path:
    fork = multiprocessing.get_context("fork")
    bounds = np.linspace(0, frames, workers + 1).round().astype(int)
    threads = max(1, free_cores() // workers)
    done = [fork.RawValue("i", 0) for _ in range(workers)]
    with tempfile.TemporaryDirectory(prefix="gesticulate-render-") as tmp:
        segments = [Path(tmp) / f"segment{i}.mp4" for i in range(workers)]
        errors = [Path(tmp) / f"segment{i}.error" for i in range(workers)]
        processes = [
            fork.Process(target=_draw_segment, daemon=True,
                         args=(draw, size, gl_size, antialias, fps, range(bounds[i], bounds[i + 1]), segments[i],
                               done[i], errors[i], threads, os.getpid()))
            for i in range(workers)
        ]
        stopped = set()  # workers this process ended, after another failed
        try:
            for process in processes:
                process.start()
            while any(p.exitcode is None for p in processes) and not any(p.exitcode for p in processes):
                wait([p.sentinel for p in processes if p.exitcode is None], timeout=0.1)
                if progress is not None:
                    progress(sum(d.value for d in done), frames)
        finally:
            for i, process in enumerate(processes):
                if process.is_alive():
                    process.kill()
                    stopped.add(i)
                process.join()
        failed = [i for i, p in enumerate(processes) if p.exitcode and i not in stopped]
        if failed:
            i = failed[0]
            why = errors[i].read_text() if errors[i].exists() else f"its process ended with exit status {processes[i].exitcode}"
            raise RuntimeError(f"drawing frames {bounds[i]}-{bounds[i + 1] - 1} failed: {why}")
        return join_segments(path, segments, frames, fps, audio, sample_rate)


def _draw_segment(draw: Draw, size, gl_size, antialias, fps, frames: range, path: Path, done, error: Path,
                  threads: int, parent: int) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle: it stops the workers
    os.environ["LP_NUM_THREADS"] = str(threads)  # read when this process's first GL context is made
    try:
        with GLRenderer(gl_size, antialias) as renderer, VideoWriter(path, size, fps) as out:
            for t in frames:
                if os.getppid() != parent:  # the parent is gone (killed): nobody will join or remove the segments
                    shutil.rmtree(path.parent, ignore_errors=True)
                    raise SystemExit(1)
                out.write(draw(renderer, t))
                done.value += 1
    except Exception as err:  # the parent raises it, in one line
        error.write_text(f"{type(err).__name__}: {err}")
        raise SystemExit(1) from None
