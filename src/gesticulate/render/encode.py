"""Streaming MP4 writer: H.264 (yuv420p, plays everywhere) with the clip's audio muxed as AAC.

Frames go to ffmpeg through a pipe as they are rendered, so memory stays constant however
long the clip. The audio is padded or trimmed to exactly the video's duration first
(frames / fps seconds), so the two streams end together. The file is written under a hidden
temporary name beside the target and renamed when ffmpeg has finished it: a crash or a kill never
leaves half a video under the final name.
"""

from __future__ import annotations

import os
import subprocess
import tempfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from gesticulate.io import atomic_write, put_in_place
from gesticulate.timebase import FPS, SAMPLE_RATE


# x264's "veryfast" against its default "medium" on 90 rendered frames at CRF 15: half the encoding time
# (5.8 against 11.5 ms a frame), the same size (192 kB), PSNR 41.9 against 42.4 dB. The encoder shares the
# renderer's cores, so its time is frames not drawn.
PRESET = "veryfast"


def fit_audio(audio: np.ndarray, frames: int, fps: float, sample_rate: int) -> np.ndarray:
    """Pad with silence or trim (N, C) audio to the duration of `frames` video frames."""
    target = int(round(frames * sample_rate / fps))
    if len(audio) >= target:
        return audio[:target]
    return np.concatenate([audio, np.zeros((target - len(audio), audio.shape[1]), audio.dtype)])


def _audio_file(audio: np.ndarray | None, frames: int | None, fps: float, sample_rate: int) -> str | None:
    """`audio` fitted to the video's duration, as a temporary 16-bit WAV for ffmpeg (None: no audio)."""
    if audio is None:
        return None
    import soundfile

    fd, wav = tempfile.mkstemp(suffix=".wav", prefix="gesticulate-")
    os.close(fd)
    soundfile.write(wav, np.clip(fit_audio(audio, frames, fps, sample_rate), -1.0, 1.0), sample_rate, subtype="PCM_16")
    return wav


class VideoWriter:
    """`with VideoWriter(path, (w, h), fps, audio) as out: out.write(frame)` for (h, w, 3) uint8."""

    def __init__(self, path: str | os.PathLike, size: tuple[int, int], fps: float = FPS,
                 audio: np.ndarray | None = None, sample_rate: int = SAMPLE_RATE,
                 frames: int | None = None, quality: float = 7.0) -> None:
        self.path = Path(path)
        self.size = size
        self.fps = fps
        self._audio = audio
        self._sample_rate = sample_rate
        self._frames = frames
        self._quality = quality
        self._writer = None
        self._wav: str | None = None
        self._partial: Path | None = None
        self.written = 0

    def __enter__(self) -> VideoWriter:
        import imageio_ffmpeg

        self.path.parent.mkdir(parents=True, exist_ok=True)
        if self._audio is not None and self._frames is None:
            raise ValueError("give the number of frames to mux audio (it is fitted to the video's length)")
        self._wav = _audio_file(self._audio, self._frames, self.fps, self._sample_rate)
        fd, partial = tempfile.mkstemp(prefix=f".{self.path.name}.", suffix=self.path.suffix, dir=self.path.parent)
        os.close(fd)
        self._partial = Path(partial)
        self._writer = imageio_ffmpeg.write_frames(
            str(self._partial), self.size, fps=self.fps, codec="libx264", pix_fmt_out="yuv420p",
            quality=self._quality, macro_block_size=2, audio_path=self._wav,
            audio_codec="aac" if self._wav else None,
            output_params=["-preset", PRESET, "-movflags", "+faststart"], ffmpeg_log_level="error",
        )
        self._writer.send(None)
        return self

    def write(self, frame: np.ndarray) -> None:
        width, height = self.size
        if frame.shape != (height, width, 3) or frame.dtype != np.uint8:
            raise ValueError(f"frames must be ({height}, {width}, 3) uint8, got {frame.shape} {frame.dtype}")
        self._writer.send(np.ascontiguousarray(frame))
        self.written += 1

    def __exit__(self, exc_type, exc, tb) -> None:
        try:
            if self._writer is not None:
                self._writer.close()
            if exc_type is None and self._partial is not None:
                put_in_place(self._partial, self.path)
        finally:
            if self._wav is not None:
                Path(self._wav).unlink(missing_ok=True)
            if self._partial is not None:
                self._partial.unlink(missing_ok=True)


def join_segments(path: str | os.PathLike, segments: Sequence[Path], frames: int, fps: float = FPS,
                  audio: np.ndarray | None = None, sample_rate: int = SAMPLE_RATE) -> Path:
    """Join H.264 MP4 segments written by `VideoWriter` with the same size and settings into one
    video of `frames` frames without re-encoding, muxing `audio` (fitted to its duration) as AAC."""
    import imageio_ffmpeg

    wav = _audio_file(audio, frames, fps, sample_rate)
    try:
        with tempfile.NamedTemporaryFile("w", suffix=".txt", prefix="gesticulate-") as listing:
            listing.write("".join("file '{}'\n".format(str(s).replace("'", "'\\''")) for s in segments))
            listing.flush()
            inputs = ["-f", "concat", "-safe", "0", "-i", listing.name] + (["-i", wav] if wav else [])
            streams = ["-map", "0:v", "-c:v", "copy"] + (["-map", "1:a", "-c:a", "aac"] if wav else [])

            def write(partial: Path) -> None:
                subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-v", "error", "-y", *inputs, *streams,
                                "-movflags", "+faststart", "-f", "mp4", str(partial)], check=True, capture_output=True)

            return atomic_write(path, write)
    finally:
        if wav is not None:
            Path(wav).unlink(missing_ok=True)
