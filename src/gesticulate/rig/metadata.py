"""Rig metadata: what a corpus' or a model bundle's motion vectors mean (`rig.json`).

Data and models ask this for dimensions and names, so corpora with other rigs (the official
release's 104-d skeleton and 256-d face codes) load through the same code.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

from gesticulate.rig.blendshapes import ARKIT_BLENDSHAPES, FACE_DIM
from gesticulate.rig.pose import POSE_DIM, POSE_LAYOUT
from gesticulate.rig.skeleton import POSED_JOINTS
from gesticulate.timebase import FPS

RIG_FILE = "rig.json"


@dataclass
class RigMetadata:
    name: str
    fps: int
    body_dim: int
    face_dim: int
    body_layout: str = ""
    posed_joints: list[str] = field(default_factory=list)
    face_names: list[str] = field(default_factory=list)

    def save(self, directory: str | Path) -> Path:
        from gesticulate.io import atomic_write_text

        path = Path(directory) / RIG_FILE
        atomic_write_text(path, json.dumps(asdict(self), indent=2) + "\n")
        return path

    @classmethod
    def load(cls, directory: str | Path) -> "RigMetadata":
        path = Path(directory) / RIG_FILE
        try:
            raw = json.loads(path.read_text())
            return cls(**raw)
        except (OSError, json.JSONDecodeError, TypeError) as err:
            raise ValueError(f"{path}: not a readable rig metadata file ({err})") from None

    @property
    def is_mannequin(self) -> bool:
        return self.name == MANNEQUIN.name and self.body_dim == POSE_DIM and self.face_dim == FACE_DIM


MANNEQUIN = RigMetadata(
    name="mannequin-x+arkit",
    fps=FPS,
    body_dim=POSE_DIM,
    face_dim=FACE_DIM,
    body_layout=repr(POSE_LAYOUT),
    posed_joints=list(POSED_JOINTS),
    face_names=list(ARKIT_BLENDSHAPES),
)
