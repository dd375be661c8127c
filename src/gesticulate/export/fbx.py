"""FBX, through Blender: no open FBX writer exists on PyPI, so Blender's own importer reads our glb and its
exporter writes the FBX (`blender_script.py`, run by the Python of a virtual environment holding PyPI's `bpy`,
which `bash scripts/setup_blender.sh` makes; it needs its own because bpy pins its own numpy)."""

from __future__ import annotations

import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from gesticulate.export.gltf import write_glb
from gesticulate.io import atomic_write

SCRIPT = Path(__file__).with_name("blender_script.py")
SETUP = "bash scripts/setup_blender.sh (a virtual environment .venv-blender with PyPI's bpy)"


def blender_python() -> Path | None:
    """$GESTICULATE_BLENDER_PYTHON, else the checkout's .venv-blender; None when neither exists."""
    named = os.environ.get("GESTICULATE_BLENDER_PYTHON")
    candidates = [Path(named)] if named else [Path(__file__).resolve().parents[3] / ".venv-blender" / "bin" / "python"]
    return next((p for p in candidates if p.is_file()), None)


def run_blender(*args: str, timeout: float = 600) -> None:
    """Run blender_script.py with Blender's Python; FileNotFoundError says how to get it."""
    python = blender_python()
    if python is None:
        raise FileNotFoundError(f"FBX export needs Blender's Python module: {SETUP}, or set "
                                f"GESTICULATE_BLENDER_PYTHON to a Python that can import bpy")
    done = subprocess.run([str(python), str(SCRIPT), *args], capture_output=True, text=True, timeout=timeout)
    if done.returncode != 0:
        raise RuntimeError(f"Blender failed ({python}): {done.stderr.strip().splitlines()[-1:] or done.returncode}")


def write_fbx(face: np.ndarray, body: np.ndarray, path: str | Path, fps: int) -> Path:
    def write(tmp: Path) -> None:
        with tempfile.TemporaryDirectory() as folder:
            glb = write_glb(face, body, Path(folder) / "take.glb", fps)
            run_blender("fbx", str(glb), str(tmp), str(fps))

    return atomic_write(path, write)
