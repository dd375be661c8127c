"""One web request, apart from the page: check the input, generate, render, export, clean up.

Everything a stranger sends is checked before the models run (the same checks and messages as the
CLI), within the server's limits (`Limits`); each request works in its own temporary directory,
which the server removes once the files have been handed over (`Workspace`).
"""

from __future__ import annotations

import shutil
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gesticulate.audio import AudioError
from gesticulate.generation.audio_input import conversation
from gesticulate.generation.settings import SamplingSettings
from gesticulate.progress import ProgressFn
from gesticulate.timebase import SAMPLE_RATE

EXPORTS = ("glb", "bvh", "csv")  # the downloads beside the .npz and the video


@dataclass(frozen=True)
class Limits:
    max_upload_mb: float = 50.0  # per file, checked by the server before it reads the body
    max_seconds: float = 300.0  # of conversation audio
    timeout_s: float = 900.0  # per request, generation and rendering together
    workers: int = 1  # requests running at once (1 on a CPU: they would only share its cores)
    queue: int = 4  # requests waiting; more get "busy, try again"
    video_size: int = 384  # pixels per take


class RequestError(ValueError):
    """What was wrong with a request, in one line for the page."""


@dataclass
class Result:
    video: Path
    glb: Path
    files: list[Path]
    figure: object  # a matplotlib Figure: the motion over time


class Workspace:
    """Per-request temporary directories, removed `keep_s` after their request ended (the page must fetch first)."""

    def __init__(self, keep_s: float = 60.0) -> None:
        self.root = Path(tempfile.mkdtemp(prefix="gesticulate-web-"))
        self.keep_s = keep_s
        self._done: list[tuple[float, Path]] = []
        self._lock = threading.Lock()

    def new(self) -> Path:
        self.sweep()
        return Path(tempfile.mkdtemp(dir=self.root))

    def finished(self, directory: Path) -> None:
        with self._lock:
            self._done.append((time.monotonic(), directory))

    def sweep(self, everything: bool = False) -> None:
        now = time.monotonic()
        with self._lock:
            old = [d for t, d in self._done if everything or now - t > self.keep_s]
            self._done = [(t, d) for t, d in self._done if d not in old]
        for d in old:
            shutil.rmtree(d, ignore_errors=True)

    def close(self) -> None:
        self.sweep(everything=True)
        shutil.rmtree(self.root, ignore_errors=True)


def read_conversation(audio: str | None, partner: str | None, limits: Limits) -> np.ndarray:
    """(N, 2) 48 kHz audio of the request, or a RequestError saying what is wrong and what is accepted."""
    if not audio:
        raise RequestError("give the conversation's audio: a WAV, FLAC, OGG or MP3 file (stereo: self, partner; "
                           "mono: the self alone), or record it")
    try:
        wave = conversation(audio, partner or None)
    except AudioError as err:
        raise RequestError(str(err).replace(str(Path(audio).parent) + "/", "")) from None  # no server paths
    seconds = len(wave) / SAMPLE_RATE
    if seconds > limits.max_seconds:
        raise RequestError(f"{seconds:.0f} s of audio; this server takes at most {limits.max_seconds:.0f} s")
    return wave


def settings_of(values: dict) -> SamplingSettings:
    try:
        return SamplingSettings(**values)
    except (TypeError, ValueError) as err:
        raise RequestError(str(err)) from None


class Deadline:
    """A progress callback that stops a request running past its time limit."""

    def __init__(self, seconds: float, report: ProgressFn | None = None) -> None:
        self.seconds, self.report, self.start = seconds, report, time.monotonic()

    def __call__(self, done: int, total: int) -> None:
        if time.monotonic() - self.start > self.seconds:
            raise RequestError(f"the request ran past this server's limit of {self.seconds:.0f} s; try shorter "
                               "audio, fewer takes or fewer steps")
        if self.report:
            self.report(done, total)


def motion_figure(motion, wave: np.ndarray):
    """The paper's Figure 7, per take: each frame's distance to the mean pose, under the self's audio."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from gesticulate.rig.pose import joint_positions

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 3.6), sharex=True, gridspec_kw={"height_ratios": [1, 2]})
    t_audio = np.arange(0, len(wave), 160) / SAMPLE_RATE
    top.plot(t_audio, wave[::160, 0], color="goldenrod", lw=0.5, label="self")
    top.plot(t_audio, wave[::160, 1], color="grey", lw=0.5, alpha=0.6, label="partner")
    top.legend(loc="upper right", fontsize=7)
    top.set_ylabel("audio")
    joints = joint_positions(motion.body)  # (S, T, J, 3)
    mean = joints.reshape(-1, *joints.shape[2:]).mean(0)
    t = np.arange(motion.num_frames) / motion.fps
    for i in range(motion.num_samples):
        bottom.plot(t, np.linalg.norm(joints[i] - mean, axis=-1).mean(-1), lw=0.8, label=f"take {i + 1}")
    bottom.set_ylabel("distance to\nmean pose (m)")
    bottom.set_xlabel("seconds")
    bottom.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    return fig


def run(pipe, wave: np.ndarray, settings: SamplingSettings, limits: Limits, directory: Path, stem: str,
        progress: ProgressFn | None = None) -> Result:
    """Generate, render and export one request into `directory`."""
    from gesticulate.bundle import BundleError
    from gesticulate.render import render_motion

    deadline = Deadline(limits.timeout_s, progress)
    try:
        motion = pipe(wave, settings, progress=lambda d, n: deadline(d, 2 * n))
    except BundleError as err:  # e.g. a person the bundle does not have
        raise RequestError(str(err).replace(str(pipe.bundle.directory), "the model")) from None
    npz = motion.save(directory / f"{stem}.npz")
    frames = motion.num_frames
    video = render_motion(directory / f"{stem}.mp4", motion, wave, size=limits.video_size,
                          progress=lambda d, n: deadline(frames + d * frames // max(n, 1), 2 * frames))
    exported = [p for name in EXPORTS for p in motion.export(directory / f"{stem}.{name}", format=name)]
    glb = next(p for p in exported if p.suffix == ".glb")  # take 1's, for the 3D viewer
    return Result(video, glb, [npz, *exported], motion_figure(motion, wave))
