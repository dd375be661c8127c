"""Long audio as overlapping windows of the length the models were trained on (600 frames, 20 s).

Window starts are `window - overlap` frames apart and fall on guide-pose keyframes (multiples of
the guide stride), so a window's local keyframes are keyframes of the whole clip as well and the
next window's guide transformer can continue from the overlap's tokens. Each later window takes
the first `overlap - fade` frames of its overlap from what is already written (in-painting
constraints of the diffusion sampler: the new window reproduces them exactly), then crossfades
into its own output over the remaining `fade` frames, so nothing jumps where windows meet.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from gesticulate.generation.defaults import FADE, OVERLAP, WINDOW


@dataclass(frozen=True)
class Window:
    start: int  # first frame (in the clip)
    stop: int  # one past the last frame
    known: int  # leading frames fixed by the previous window (in-painted)
    fade: int  # frames after those that crossfade from the previous window into this one

    @property
    def frames(self) -> int:
        return self.stop - self.start


def window_plan(window: int = WINDOW, overlap: int = OVERLAP, fade: int = FADE, align: int = 30,
                grow: bool = False) -> Iterator[Window]:
    """The windows of a clip of unknown length, in order: each ends `window - overlap` frames after the last and
    in-paints what the last made but its final `fade` frames, which it crossfades into its own.

    grow: the windows before the first whole one grow from the clip's start by that stride (1 s, 2 s, ... for
    live streaming's), so that a stream's first motion need not wait for a whole window of audio."""
    if window % align or overlap % align:
        raise ValueError(f"window ({window}) and overlap ({overlap}) must be multiples of the guide stride {align}")
    if not 0 <= fade <= overlap < window:
        raise ValueError(f"need 0 <= fade ({fade}) <= overlap ({overlap}) < window ({window})")
    stride = window - overlap
    last = Window(0, stride if grow else window, 0, 0)
    yield last
    while True:
        stop = last.stop + stride
        start = max(0, stop - window)
        known = max(0, last.stop - fade - start)
        last = Window(start, stop, known, last.stop - start - known)
        yield last


def plan_windows(num_frames: int, window: int = WINDOW, overlap: int = OVERLAP, fade: int = FADE,
                 align: int = 30, grow: bool = False) -> list[Window]:
    """Cover `num_frames` with the windows of window_plan, the last cut at the clip's end; without `grow` a clip
    shorter than one window is one window of its length."""
    if num_frames < 1:
        raise ValueError(f"need at least one frame, got {num_frames}")
    out = []
    for win in window_plan(window, overlap, fade, align, grow):
        out.append(Window(win.start, min(win.stop, num_frames), win.known, win.fade))
        if win.stop >= num_frames:
            return out


def fade_in(fade: int) -> np.ndarray:
    """(fade,) weights of the new window, a raised cosine strictly between 0 and 1 (smooth at both ends)."""
    i = np.arange(1, fade + 1, dtype=np.float32)
    return (0.5 - 0.5 * np.cos(math.pi * i / (fade + 1))).astype(np.float32)


def known_frames(buffer: np.ndarray, win: Window) -> tuple[np.ndarray, np.ndarray] | None:
    """The in-painting constraint of `win` from the joined result so far: values (S, frames, D) and mask (S, frames)."""
    if win.known == 0:
        return None
    s, _, d = buffer.shape
    values = np.zeros((s, win.frames, d), np.float32)
    values[:, : win.known] = buffer[:, win.start : win.start + win.known]
    mask = np.zeros((s, win.frames), bool)
    mask[:, : win.known] = True
    return values, mask


def blend(buffer: np.ndarray, new: np.ndarray, win: Window, crossfade: bool = True) -> None:
    """Write a window's output (S, frames, D) into the clip buffer (S, T, D): keep, crossfade, then replace.

    crossfade False: the `fade` frames are the new window's alone (the previous window's are dropped)."""
    a = win.start + win.known
    b = a + win.fade * crossfade
    if b > a:
        w = fade_in(win.fade)[None, :, None]
        buffer[:, a:b] = (1 - w) * buffer[:, a:b] + w * new[:, win.known : win.known + win.fade]
    buffer[:, b : win.stop] = new[:, b - win.start :]
