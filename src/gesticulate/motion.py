"""Generated motion: several takes of face and body for one clip, and its .npz file.

A `.npz` written by `Motion.save` holds plain arrays only (read with allow_pickle=False):

    face         (S, T, face_dim) float32  face parameters of every take (ARKit blendshape weights for our rig)
    body         (S, T, body_dim) float32  body pose vectors of every take, raw rig space (rig.json's body_layout)
    fps          ()  int                   frames per second (30)
    rig          ()  str                   the rig metadata as JSON (rig.RigMetadata fields)
    face_names   (face_dim,) str           the name of each face parameter ("" when the rig names none)
    settings     ()  str                   JSON of how it was generated (seed, guidance, top_p, steps, ...)
    guide_poses  (S, K, body_dim) float32  optional: the 1 fps guide poses the body was conditioned on
    timings      ()  str                   optional: JSON seconds spent per stage
    format_version () int                  1

S is the number of samples (takes), T the number of frames; all takes have the same length.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gesticulate.io import atomic_write, read_npz
from gesticulate.rig.metadata import RigMetadata

FORMAT_VERSION = 1


@dataclass
class Motion:
    face: np.ndarray  # (S, T, face_dim)
    body: np.ndarray  # (S, T, body_dim)
    fps: int
    rig: RigMetadata
    settings: dict[str, Any] = field(default_factory=dict)
    guide_poses: np.ndarray | None = None  # (S, K, body_dim)
    timings: dict[str, float] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.face = np.asarray(self.face, dtype=np.float32)
        self.body = np.asarray(self.body, dtype=np.float32)
        if self.face.ndim != 3 or self.body.ndim != 3 or self.face.shape[:2] != self.body.shape[:2]:
            raise ValueError(f"face {self.face.shape} and body {self.body.shape} must be (S, T, D) with the same S and T")
        if (self.body.shape[2], self.face.shape[2]) != (self.rig.body_dim, self.rig.face_dim):
            raise ValueError(f"motion dims {self.body.shape[2]}/{self.face.shape[2]} do not match the rig's "
                             f"{self.rig.body_dim}/{self.rig.face_dim}")

    @property
    def num_samples(self) -> int:
        return self.body.shape[0]

    @property
    def num_frames(self) -> int:
        return self.body.shape[1]

    @property
    def seconds(self) -> float:
        return self.num_frames / self.fps

    def take(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        """(body (T, body_dim), face (T, face_dim)) of sample i: what the renderer and exporters take."""
        return self.body[i], self.face[i]

    def export(self, path: str | Path, *, format: str | None = None, take: int | None = None,
               scale: float = 1.0) -> list[Path]:
        """Write take `take` (None: every take, a file each) as an animation file in `format` or the one its name
        implies (gesticulate.export.FORMATS: glb, usd, usdz, bvh, csv, smplx); the paths written."""
        from gesticulate.export import export_motion

        return export_motion(self, path, format=format, take=take, scale=scale)

    def save(self, path: str | Path) -> Path:
        """Write the documented .npz atomically (a reader never sees half a file)."""
        arrays: dict[str, np.ndarray] = {
            "face": self.face, "body": self.body, "fps": np.asarray(self.fps, np.int64),
            "rig": np.asarray(json.dumps(asdict(self.rig))),
            "face_names": np.asarray(self.rig.face_names or [""] * self.rig.face_dim, dtype=str),
            "settings": np.asarray(json.dumps(self.settings)), "format_version": np.asarray(FORMAT_VERSION, np.int64),
        }
        if self.guide_poses is not None:
            arrays["guide_poses"] = np.asarray(self.guide_poses, np.float32)
        if self.timings:
            arrays["timings"] = np.asarray(json.dumps(self.timings))

        def write(p: Path) -> None:
            with open(p, "wb") as f:
                np.savez(f, **arrays)

        return atomic_write(Path(path), write)

    @classmethod
    def load(cls, path: str | Path) -> "Motion":
        path = Path(path)
        try:
            data = read_npz(path)
        except ValueError as err:
            raise ValueError(f"{path}: not a readable motion file ({err})") from None
        missing = [k for k in ("face", "body", "fps", "rig") if k not in data]
        if missing:
            raise ValueError(f"{path}: not a gesticulate motion file (no {', '.join(missing)})")
        try:
            rig = RigMetadata(**json.loads(str(data["rig"])))
            settings = json.loads(str(data["settings"])) if "settings" in data else {}
            timings = json.loads(str(data["timings"])) if "timings" in data else {}
        except (json.JSONDecodeError, TypeError) as err:
            raise ValueError(f"{path}: unreadable rig or settings ({err})") from None
        return cls(face=data["face"], body=data["body"], fps=int(data["fps"]), rig=rig, settings=settings,
                   guide_poses=data.get("guide_poses"), timings=timings)
