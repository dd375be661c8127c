"""BVH: the 54-joint skeleton with the rig's joint names, root position and Z-X-Y Euler rotations.

Offsets and positions are metres times `scale` (1 for Blender; 100 = centimetres for Unreal, Maya,
MotionBuilder). Every joint rotates in `Zrotation Xrotation Yrotation` order (R = Rz Rx Ry, the
order most BVH readers expect), angles continuous across frames.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gesticulate.export.skeleton import continuous_euler, skeleton_track
from gesticulate.io import atomic_write_text

CHANNELS = ("Zrotation", "Xrotation", "Yrotation")
ORDER = "ZXY"
END_SITE = 0.5  # a leaf's end site: half its own bone, along it (the rig's skeleton has no tips)


def bvh_text(body: np.ndarray, fps: int, scale: float = 1.0) -> str:
    track = skeleton_track(body)
    children: dict[int, list[int]] = {i: [] for i in range(len(track.names))}
    for i, p in enumerate(track.parents):
        if p >= 0:
            children[p].append(i)
    lines: list[str] = ["HIERARCHY"]

    def joint(i: int, depth: int) -> None:
        pad = "  " * depth
        head = "ROOT" if track.parents[i] < 0 else "JOINT"
        channels = ("Xposition", "Yposition", "Zposition", *CHANNELS) if track.parents[i] < 0 else CHANNELS
        x, y, z = track.offsets[i] * scale
        lines.extend([f"{pad}{head} {track.names[i]}", f"{pad}{{", f"{pad}  OFFSET {x:.6f} {y:.6f} {z:.6f}",
                      f"{pad}  CHANNELS {len(channels)} {' '.join(channels)}"])
        for c in children[i]:
            joint(c, depth + 1)
        if not children[i]:
            ex, ey, ez = track.offsets[i] * scale * END_SITE
            lines.extend([f"{pad}  End Site", f"{pad}  {{", f"{pad}    OFFSET {ex:.6f} {ey:.6f} {ez:.6f}", f"{pad}  }}"])
        lines.append(f"{pad}}}")

    joint(0, 0)
    order = _depth_first(children)
    angles = continuous_euler(track.rotations[:, order], ORDER)  # (T, J, 3) as (z, x, y)
    values = np.concatenate([track.root_positions * scale, angles.reshape(len(angles), -1)], axis=1)
    lines += ["MOTION", f"Frames: {len(values)}", f"Frame Time: {1.0 / fps:.8f}"]
    lines += [" ".join(f"{v:.6f}" for v in row) for row in values]
    return "\n".join(lines) + "\n"


def _depth_first(children: dict[int, list[int]]) -> list[int]:
    """Joint indices in the order their channels appear in the file (the hierarchy's order)."""
    out, stack = [], [0]
    while stack:
        i = stack.pop()
        out.append(i)
        stack.extend(reversed(children[i]))
    return out


def write_bvh(body: np.ndarray, path: str | Path, fps: int, scale: float = 1.0) -> Path:
    return atomic_write_text(path, bvh_text(body, fps, scale))
