"""The partner's motion, which synthetic corpora also write, so the dyad can be rendered.

The official layout has motion for the self only. Ours adds DIR/partner/sceneNN_body_pose.npy and
sceneNN_face_expression.npy, made exactly as the self's (the roles swapped), in a subfolder so
that readers of the official layout never see them.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gesticulate.io import atomic_save_npy
from gesticulate.rig.blendshapes import FACE_DIM

PARTNER_DIR = "partner"
STILL_POSTURE = "sides"


def partner_paths(directory: str | Path, name: str) -> dict[str, Path]:
    base = Path(directory) / PARTNER_DIR
    return {"body": base / f"{name}_body_pose.npy", "face": base / f"{name}_face_expression.npy"}


def write_partner(directory: str | Path, name: str, body: np.ndarray, face: np.ndarray) -> None:
    paths = partner_paths(directory, name)
    atomic_save_npy(paths["body"], np.asarray(body, np.float32))
    atomic_save_npy(paths["face"], np.asarray(face, np.float32))


def still_pose(frames: int) -> tuple[np.ndarray, np.ndarray]:
    """A person standing still, arms at the sides, face neutral: (frames, 315), (frames, 52)."""
    from gesticulate.synth.controls import ARM, HAND, INDEX, N_CONTROLS, SIDES, to_pose
    from gesticulate.synth.gestures import REST_POSTURES
    from gesticulate.synth.handshapes import handshape

    left, right, shape = REST_POSTURES[STILL_POSTURE]
    c = np.zeros(N_CONTROLS)
    for side, pose in zip(SIDES, (left, right)):
        for name, value in zip(ARM, pose.vector()):
            c[INDEX[f"{side}_{name}"]] = value
        for name in HAND:
            c[INDEX[f"{side}_{name}"]] = handshape(shape)[name]
    body = np.repeat(to_pose(c[None]), frames, axis=0)
    return body, np.zeros((frames, FACE_DIM), np.float32)


def partner_motion(directory: str | Path, name: str, frames: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(body, face) of the partner of scene `name`, its first `frames` frames; a still pose where
    the corpus has no partner motion (the official release)."""
    paths = partner_paths(directory, name)
    if paths["body"].exists() and paths["face"].exists():
        body, face = np.load(paths["body"]), np.load(paths["face"])
        return (body, face) if frames is None else (body[:frames], face[:frames])
    if frames is None:
        raise ValueError(f"{directory}: no partner motion for {name}; give `frames` for a still pose")
    return still_pose(frames)
