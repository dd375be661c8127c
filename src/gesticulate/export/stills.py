"""Stills of docs/export.md: the same frame drawn by our renderer and by Blender (Cycles) from the glb.

    python -m gesticulate.export.stills docs/stills      # needs scripts/setup_blender.sh

Each image is ours on the left, Blender's on the right, from the same camera.
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import numpy as np

from gesticulate.export.fbx import run_blender
from gesticulate.export.gltf import write_glb
from gesticulate.render import demo_poses
from gesticulate.render.frame import default_avatar, render_frame
from gesticulate.render.scene import SingleScene, facing_yaw
from gesticulate.render.stills import EXPRESSIONS, face_vector

VIEWS = {"export_face_smirk": ("smirk", True), "export_face_jaw_open": ("jaw_open", True),
         "export_body_smile": ("smile", False)}


def write_stills(directory: str | Path, size: int = 384) -> list[Path]:
    from PIL import Image

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    body = demo_poses.gesture_pose("open")
    written = []
    for name, (expression, close_up) in VIEWS.items():
        face = face_vector(EXPRESSIONS[expression])
        ours = render_frame(body, face, size, close_up=close_up)
        scene = SingleScene(default_avatar("full" if close_up else "coarse"), facing_yaw(body), 1.0, close_up)
        camera = scene.frame(body, face)[1]
        with tempfile.TemporaryDirectory() as folder:
            glb = write_glb(np.stack([face, face]), np.stack([body, body]), Path(folder) / "still.glb", 30)
            theirs_path = Path(folder) / "blender.png"
            run_blender("still", str(glb), str(theirs_path), "0", *map(str, camera.eye), *map(str, camera.target),
                        str(camera.fov_y), str(size))
            theirs = np.asarray(Image.open(theirs_path).convert("RGB"))
        path = directory / f"{name}.png"
        Image.fromarray(np.concatenate([ours, theirs], axis=1)).save(path)
        written.append(path)
    return written


if __name__ == "__main__":
    for p in write_stills(sys.argv[1] if len(sys.argv) > 1 else "docs/stills"):
        print(p)
