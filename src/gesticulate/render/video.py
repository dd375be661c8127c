"""Videos of motion: one avatar, the dyad (self and partner), or several takes side by side."""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from gesticulate.progress import ProgressFn
from gesticulate.render import checks
from gesticulate.render.avatar import Avatar, MannequinAvatar
from gesticulate.render.frame import default_avatar
from gesticulate.render.gl import Antialias
from gesticulate.render.scene import DyadicScene, SingleScene, facing_yaw
from gesticulate.render.workers import write_frames
from gesticulate.timebase import FPS, SAMPLE_RATE

PARTNER_SHIRT = (0.55, 0.30, 0.25)
BLOCK = 16  # frames whose meshes are made at once


def render_video(
    path: str | os.PathLike,
    body: np.ndarray,
    face: np.ndarray | None,
    audio: np.ndarray | None = None,
    *,
    partner: tuple[np.ndarray, np.ndarray | None] | None = None,
    size: int | tuple[int, int] = 512,
    fps: float = FPS,
    sample_rate: int = SAMPLE_RATE,
    progress: ProgressFn | None = None,
    avatar: Avatar | None = None,
    partner_avatar: Avatar | None = None,
    antialias: Antialias = "fxaa",
    workers: int | None = None,
) -> Path:
    """Write an MP4 of body (T, 315) + face (T, 52) motion with `audio` (N, C) muxed in.

    With `partner` = (body, face) of the other person, both are shown facing each other. The
    audio is fitted to T / fps seconds so video and audio end together. `antialias`: "fxaa" (the
    default), "msaa" (4x, slower on a CPU) or "none" (jagged edges). `workers`: processes to draw
    with (None: one per core for clips long enough, `workers.worker_count`).
    """
    body = checks.body_clip(body)
    frames = len(body)
    face = checks.face_clip(face, frames)
    audio = checks.audio_clip(audio)
    width, height = checks.image_size(size)
    avatar = avatar or default_avatar()
    if partner is not None:
        partner_body = checks.body_clip(partner[0], "partner body")
        if len(partner_body) != frames:
            raise ValueError(f"partner body has {len(partner_body)} frames but the body has {frames}; they must match")
        partner_face = checks.face_clip(partner[1], frames, "partner face")
        dyad = DyadicScene(avatar, partner_avatar or MannequinAvatar(PARTNER_SHIRT, key="partner"),
                           body, partner_body, aspect=width / height)
        frame_at = _Blocks(lambda s: dyad.frames(body[s], face[s], partner_body[s], partner_face[s]), frames)
    else:
        single = SingleScene(avatar, facing_yaw(body), width / height)
        frame_at = _Blocks(lambda s: single.frames(body[s], face[s]), frames)
    return write_frames(path, (width, height), (width, height), frames, lambda gl, t: gl.draw(*frame_at(t)),
                        audio=audio, fps=fps, sample_rate=sample_rate, antialias=antialias, progress=progress,
                        workers=workers)


class _Blocks:
    """Frame t's (meshes, camera) from blocks of BLOCK frames made at once by `make(slice)`: skinning
    frames together costs about half as much a frame. Frames are asked for in order (a worker its own run)."""

    def __init__(self, make: Callable[[slice], list], frames: int) -> None:
        self._make, self._frames, self._start, self._items = make, frames, 0, []

    def __call__(self, t: int):
        if not self._start <= t < self._start + len(self._items):
            self._start, self._items = t, self._make(slice(t, min(t + BLOCK, self._frames)))
        return self._items[t - self._start]


def _label(panel: np.ndarray, text: str) -> np.ndarray:
    from PIL import Image, ImageDraw

    image = Image.fromarray(panel)
    draw = ImageDraw.Draw(image)
    draw.rectangle([4, 4, 10 + 7 * len(text), 20], fill=(255, 255, 255))
    draw.text((8, 6), text, fill=(20, 20, 20))
    return np.asarray(image)


def render_takes(
    path: str | os.PathLike,
    takes: Sequence[tuple[np.ndarray, np.ndarray | None]],
    audio: np.ndarray | None = None,
    *,
    size: int | tuple[int, int] = 512,
    fps: float = FPS,
    sample_rate: int = SAMPLE_RATE,
    labels: Sequence[str] | None = None,
    progress: ProgressFn | None = None,
    avatar: Avatar | None = None,
    antialias: Antialias = "fxaa",
    workers: int | None = None,
) -> Path:
    """Several takes (body (T, 315), face (T, 52)) of the same clip side by side, one panel of
    `size` each, with the clip's audio. `labels` (one per take) are drawn in a corner."""
    if len(takes) == 0:
        raise ValueError("render_takes needs at least one (body, face) take")
    if labels is not None and len(labels) != len(takes):
        raise ValueError(f"{len(labels)} labels for {len(takes)} takes")
    bodies = [checks.body_clip(b, f"take {i} body") for i, (b, _) in enumerate(takes)]
    frames = len(bodies[0])
    if any(len(b) != frames for b in bodies):
        raise ValueError(f"all takes must have the same number of frames, got {[len(b) for b in bodies]}")
    faces = [checks.face_clip(f, frames, f"take {i} face") for i, (_, f) in enumerate(takes)]
    audio = checks.audio_clip(audio)
    width, height = checks.image_size(size)
    avatar = avatar or default_avatar()
    scenes = [SingleScene(avatar, facing_yaw(b), width / height) for b in bodies]
    take_at = [_Blocks(lambda s, i=i: scenes[i].frames(bodies[i][s], faces[i][s]), frames) for i in range(len(takes))]

    def draw(renderer, t: int) -> np.ndarray:
        panels = []
        for i, frame_at in enumerate(take_at):
            panel = renderer.draw(*frame_at(t))
            panels.append(_label(panel, labels[i]) if labels is not None else panel)
        return np.concatenate(panels, axis=1)

    return write_frames(path, (width * len(takes), height), (width, height), frames, draw, audio=audio, fps=fps,
                        sample_rate=sample_rate, antialias=antialias, progress=progress, workers=workers)


def render_motion(path: str | os.PathLike, motion, audio: np.ndarray, *, size: int = 512,
                  progress: ProgressFn | None = None) -> Path:
    """A generated `Motion` with its conversation's sound: its takes side by side, labelled, or its one take."""
    if motion.num_samples > 1:
        return render_takes(path, [motion.take(i) for i in range(motion.num_samples)], audio, size=size,
                            labels=[f"take {i + 1}" for i in range(motion.num_samples)], progress=progress)
    body, face = motion.take(0)
    return render_video(path, body, face, audio, size=size, progress=progress)
