"""Single images: `render_frame` for stills, docs and tests."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from gesticulate.render import checks
from gesticulate.render.avatar import Avatar, MannequinAvatar
from gesticulate.render.gl import GLRenderer
from gesticulate.render.scene import SingleScene, facing_yaw


@lru_cache(maxsize=2)
def shared_renderer(size: tuple[int, int]) -> GLRenderer:
    """One GL context per image size, kept for the process (creating one costs ~0.1 s)."""
    return GLRenderer(size)


@lru_cache(maxsize=2)
def default_avatar(head_detail: str = "coarse") -> MannequinAvatar:
    return MannequinAvatar(head_detail=head_detail)


def render_frame(body: np.ndarray, face: np.ndarray | None = None, size: int | tuple[int, int] = 512, *,
                 avatar: Avatar | None = None, close_up: bool = False) -> np.ndarray:
    """One body frame (315,) and face frame (52,) -> (H, W, 3) uint8 image of the upper body
    (or of the head with `close_up`)."""
    body = checks.body_frame(body)
    face = checks.face_frame(face)
    width, height = checks.image_size(size)
    avatar = avatar or default_avatar("full" if close_up else "coarse")
    scene = SingleScene(avatar, facing_yaw(body), width / height, close_up)
    meshes, camera = scene.frame(body, face)
    return shared_renderer((width, height)).draw(meshes, camera)
