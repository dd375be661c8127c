"""Generated motion in the formats animation tools read (docs/export.md).

    export_motion(motion, "talk.bvh")               # every take: talk.take0.bvh, talk.take1.bvh, ...
    export_motion(motion, "talk.csv", take=1)       # one take
    motion.export("talk.smplx.npz")                 # the format from the name, or format="smplx"

Formats (`FORMATS`): glb and usd / usdz (the skinned avatar with its animation), bvh (the skeleton),
csv (the face as the Live Link Face app's CSV), smplx (SMPL-X parameters in the AMASS layout), fbx
(the glb through Blender, `scripts/setup_blender.sh`). Each file holds one take; with several takes and no
`take`, the takes go to FILE.takeK.EXT. Every file is written to a temporary name and renamed
when complete.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gesticulate.motion import Motion
from gesticulate.rig.metadata import MANNEQUIN


class ExportError(ValueError):
    """A motion, take, format or path that cannot be exported; the message says what is accepted."""


@dataclass(frozen=True)
class Format:
    suffix: str
    write: Callable[..., Path]  # (face, body, path, fps, **options) of one take
    options: tuple[str, ...] = ()


def _glb(face: np.ndarray, body: np.ndarray, path: Path, fps: int) -> Path:
    from gesticulate.export.gltf import write_glb

    return write_glb(face, body, path, fps)


def _usd(face: np.ndarray, body: np.ndarray, path: Path, fps: int) -> Path:
    try:
        from gesticulate.export.usd import write_usd
    except ImportError as err:
        raise ExportError(f"USD export needs usd-core ({err}): pip install 'gesticulate[usd]'") from None
    return write_usd(face, body, path, fps)


def _fbx(face: np.ndarray, body: np.ndarray, path: Path, fps: int) -> Path:
    from gesticulate.export.fbx import write_fbx

    try:
        return write_fbx(face, body, path, fps)
    except (FileNotFoundError, RuntimeError) as err:
        raise ExportError(str(err)) from None


def _bvh(face: np.ndarray, body: np.ndarray, path: Path, fps: int, scale: float = 1.0) -> Path:
    from gesticulate.export.bvh import write_bvh

    return write_bvh(body, path, fps, scale)


def _csv(face: np.ndarray, body: np.ndarray, path: Path, fps: int) -> Path:
    from gesticulate.export.livelink import write_livelink_csv

    return write_livelink_csv(face, body, path, fps)


def _smplx(face: np.ndarray, body: np.ndarray, path: Path, fps: int) -> Path:
    from gesticulate.export.smplx import write_smplx

    return write_smplx(face, body, path, fps)


FORMATS: dict[str, Format] = {  # what each carries: docs/export.md
    "glb": Format(".glb", _glb),
    "usd": Format(".usd", _usd),  # a .usda name writes text
    "usdz": Format(".usdz", _usd),
    "bvh": Format(".bvh", _bvh, ("scale",)),
    "csv": Format(".csv", _csv),
    "fbx": Format(".fbx", _fbx),
    "smplx": Format(".smplx.npz", _smplx),
}


def format_of(path: str | Path, format: str | None = None) -> str:
    """The format asked for, or the one the file name implies (.bvh, .csv, .smplx.npz); ExportError otherwise."""
    if format is not None:
        if format not in FORMATS:
            raise ExportError(f"unknown export format {format!r}; formats are {', '.join(FORMATS)}")
        return format
    implied = [name for name, f in FORMATS.items() if Path(path).name.lower().endswith(f.suffix)]
    if not implied:
        raise ExportError(f"{path}: say which format (--format {'|'.join(FORMATS)}); its name does not end in "
                          f"{', '.join(f.suffix for f in FORMATS.values())}")
    return implied[0]


def export_paths(path: str | Path, format: str, takes: list[int]) -> list[Path]:
    """One file per take: `path` itself for a single take, else NAME.takeK.SUFFIX."""
    path = Path(path)
    if len(takes) == 1:
        return [path]
    suffix = FORMATS[format].suffix if path.name.lower().endswith(FORMATS[format].suffix) else path.suffix
    stem = path.name[: len(path.name) - len(suffix)]
    return [path.with_name(f"{stem}.take{k}{suffix}") for k in takes]


def export_motion(motion: Motion, path: str | Path, *, format: str | None = None, take: int | None = None,
                  scale: float = 1.0) -> list[Path]:
    """Write take `take` (None: every take) of `motion` as `format` (None: from the suffix); the paths written."""
    name = format_of(path, format)
    if not motion.rig.is_mannequin:
        raise ExportError(f"exports need gesticulate's rig (body {MANNEQUIN.body_dim}, face {MANNEQUIN.face_dim} numbers "
                          f"a frame); this motion is of "
                          f"rig {motion.rig.name!r} ({motion.rig.body_dim}/{motion.rig.face_dim})")
    if take is not None and not 0 <= take < motion.num_samples:
        raise ExportError(f"take {take} does not exist: the motion has {motion.num_samples} "
                          f"(0 to {motion.num_samples - 1})")
    if not scale > 0:
        raise ExportError(f"scale must be > 0, got {scale}")
    options = {"scale": scale} if "scale" in FORMATS[name].options else {}
    takes = list(range(motion.num_samples)) if take is None else [take]
    paths = export_paths(path, name, takes)
    for k, out in zip(takes, paths, strict=True):
        body, face = motion.take(k)
        try:
            FORMATS[name].write(face, body, out, motion.fps, **options)
        except OSError as err:
            raise ExportError(f"{out}: cannot write it ({err.strerror or err})") from None
    return paths
