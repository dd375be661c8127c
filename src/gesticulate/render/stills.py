"""The still images of docs/rig.md: expressions (head close-ups and the default upper-body
view), hand shapes and the edge smoothings side by side. Run `python -m gesticulate.render.stills
docs/stills` to remake them."""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np

from gesticulate.render import demo_poses
from gesticulate.render.frame import default_avatar, render_frame
from gesticulate.render.gl import ANTIALIAS, GLRenderer
from gesticulate.render.scene import SingleScene, facing_yaw
from gesticulate.rig.blendshapes import FACE_DIM, blendshape_index

# Left/right are the avatar's own sides (ARKit), so "gaze_left" looks to the viewer's right.
EXPRESSIONS: dict[str, dict[str, float]] = {
    "neutral": {},
    "smile": {"mouthSmileLeft": 1.0, "mouthSmileRight": 1.0, "cheekSquintLeft": 0.6, "cheekSquintRight": 0.6,
              "eyeSquintLeft": 0.3, "eyeSquintRight": 0.3},
    "smirk": {"mouthSmileLeft": 1.0, "mouthDimpleLeft": 0.6, "cheekSquintLeft": 0.5, "eyeSquintLeft": 0.3,
              "browOuterUpRight": 0.4},
    "grimace": {"mouthStretchLeft": 1.0, "mouthStretchRight": 1.0, "mouthFrownLeft": 0.8, "mouthFrownRight": 0.8,
                "browDownLeft": 1.0, "browDownRight": 1.0, "mouthUpperUpLeft": 0.5, "mouthUpperUpRight": 0.5,
                "noseSneerLeft": 0.6, "noseSneerRight": 0.6, "eyeSquintLeft": 0.6, "eyeSquintRight": 0.6},
    "blink": {"eyeBlinkLeft": 1.0, "eyeBlinkRight": 1.0},
    "gaze_left": {"eyeLookOutLeft": 1.0, "eyeLookInRight": 1.0},
    "gaze_right": {"eyeLookInLeft": 1.0, "eyeLookOutRight": 1.0},
    "jaw_open": {"jawOpen": 0.65, "mouthFunnel": 0.15},
    "brows_raised": {"browInnerUp": 1.0, "browOuterUpLeft": 1.0, "browOuterUpRight": 1.0, "eyeWideLeft": 0.7,
                     "eyeWideRight": 0.7},
}
HAND_STILLS: dict[str, Callable[[], np.ndarray]] = {
    "hands_point": lambda: demo_poses.gesture_pose("point"),
    "hands_open": lambda: demo_poses.gesture_pose("open"),
    "hands_fist": lambda: demo_poses.gesture_pose("fist"),
}


def face_vector(weights: dict[str, float]) -> np.ndarray:
    """{ARKit name: coefficient} -> (52,) face frame."""
    face = np.zeros(FACE_DIM, np.float32)
    for name, value in weights.items():
        face[blendshape_index(name)] = value
    return face


def write_stills(directory: str | Path, size: int = 512) -> list[Path]:
    """Render every still into `directory`: face_<name>.png (close-up), body_<name>.png (the
    default video framing) and hands_<shape>.png."""
    from PIL import Image

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    body = demo_poses.resting_pose()
    written = []
    for name, weights in EXPRESSIONS.items():
        face = face_vector(weights)
        for prefix, close_up in (("face", True), ("body", False)):
            path = directory / f"{prefix}_{name}.png"
            Image.fromarray(render_frame(body, face, size, close_up=close_up)).save(path)
            written.append(path)
    for name, make_pose in HAND_STILLS.items():
        path = directory / f"{name}.png"
        Image.fromarray(render_frame(make_pose(), face_vector(EXPRESSIONS["smile"]), size)).save(path)
        written.append(path)
    return written + antialias_stills(directory, size)


def antialias_stills(directory: Path, size: int = 512) -> list[Path]:
    """antialias_<mode>.png: the open-hand frame drawn with each edge smoothing, its arm and hand
    cropped and enlarged 2x (pixel for pixel), so the edges can be compared."""
    from PIL import Image

    body, face = demo_poses.gesture_pose("open"), face_vector({})
    meshes, camera = SingleScene(default_avatar(), facing_yaw(body)).frame(body, face)
    crop = (size * 7 // 32, size * 3 // 16, size * 19 // 32, size * 9 // 16)  # the arm and hand on the left
    written = []
    for mode in ANTIALIAS:
        with GLRenderer((size, size), mode) as renderer:
            image = Image.fromarray(renderer.draw(meshes, camera)).crop(crop)
        path = directory / f"antialias_{mode}.png"
        image.resize((image.width * 2, image.height * 2), Image.NEAREST).save(path)
        written.append(path)
    return written


if __name__ == "__main__":
    for p in write_stills(sys.argv[1] if len(sys.argv) > 1 else "docs/stills"):
        print(p)
