"""Shape checks for what the renderers take, with errors that say what is expected."""

from __future__ import annotations

import numpy as np

from gesticulate.rig.blendshapes import FACE_DIM
from gesticulate.rig.pose import POSE_DIM, POSE_LAYOUT


def body_clip(body: np.ndarray, name: str = "body") -> np.ndarray:
    body = np.asarray(body, np.float32)
    if body.ndim != 2 or body.shape[1] != POSE_DIM or len(body) == 0:
        raise ValueError(f"{name} must be (T, {POSE_DIM}) pose vectors ({POSE_LAYOUT}), got shape {body.shape}")
    return body


def face_clip(face: np.ndarray | None, frames: int, name: str = "face") -> np.ndarray:
    """(T, 52) ARKit coefficients; None means a neutral face."""
    if face is None:
        return np.zeros((frames, FACE_DIM), np.float32)
    face = np.asarray(face, np.float32)
    if face.ndim != 2 or face.shape[1] != FACE_DIM:
        raise ValueError(f"{name} must be (T, {FACE_DIM}) ARKit blendshape coefficients, got shape {face.shape}")
    if len(face) != frames:
        raise ValueError(f"{name} has {len(face)} frames but the body has {frames}; they must match")
    return face


def body_frame(body: np.ndarray) -> np.ndarray:
    body = np.asarray(body, np.float32)
    if body.shape != (POSE_DIM,):
        raise ValueError(f"body must be one pose vector of shape ({POSE_DIM},) ({POSE_LAYOUT}), got shape {body.shape}")
    return body


def face_frame(face: np.ndarray | None) -> np.ndarray:
    if face is None:
        return np.zeros(FACE_DIM, np.float32)
    face = np.asarray(face, np.float32)
    if face.shape != (FACE_DIM,):
        raise ValueError(f"face must be one frame of {FACE_DIM} ARKit coefficients, shape ({FACE_DIM},), "
                         f"got {face.shape}")
    return face


def audio_clip(audio: np.ndarray | None) -> np.ndarray | None:
    """(N, C) or (N,) samples, float in [-1, 1] or integer PCM -> (N, C) float32."""
    if audio is None:
        return None
    audio = np.asarray(audio)
    if np.issubdtype(audio.dtype, np.integer):
        audio = audio / float(np.iinfo(audio.dtype).max + 1)
    audio = audio.astype(np.float32)
    if audio.ndim == 1:
        audio = audio[:, None]
    if audio.ndim != 2 or audio.shape[1] > 8 or len(audio) == 0:
        raise ValueError(f"audio must be (N, channels) samples, e.g. (N, 2) at 48 kHz, got shape {audio.shape}")
    return audio


def image_size(size: int | tuple[int, int]) -> tuple[int, int]:
    """An int (square) or (width, height); H.264 in yuv420p needs even sides."""
    width, height = (size, size) if np.isscalar(size) else tuple(size)
    width, height = int(width), int(height)
    if width < 16 or height < 16 or width % 2 or height % 2:
        raise ValueError(f"image size must be even and at least 16 pixels a side, got {size}")
    return width, height
