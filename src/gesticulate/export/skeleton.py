"""The skeleton's animation as file formats want it: joint offsets, root positions, local rotations.

Taken from the rig's own forward kinematics (mannequin-x), so whatever mannequin-x does to a pose
(the hand mean it adds to finger rotations, where it places the root) is in the exported numbers
exactly: world joint positions rebuilt from `offsets`, `root_positions` and `rotations` equal
`rig.pose.joint_positions`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from gesticulate.rig.pose import forward_kinematics
from gesticulate.rig.skeleton import JOINT_NAMES, parents


@dataclass(frozen=True)
class SkeletonTrack:
    names: tuple[str, ...]  # the rig's 54 joints, parents before children
    parents: tuple[int, ...]  # -1 for the root
    offsets: np.ndarray  # (J, 3) each joint's position in its parent's frame (the root's: zero)
    root_positions: np.ndarray  # (T, 3) the root joint (pelvis) in the world, metres
    rotations: np.ndarray  # (T, J, 3, 3) each joint's rotation relative to its parent (the root's: world)


def skeleton_track(body: np.ndarray) -> SkeletonTrack:
    """(T, 315) pose vectors -> the skeleton's animation."""
    world = forward_kinematics(np.asarray(body, np.float64))  # (T, J, 4, 4)
    rot, pos = world[..., :3, :3], world[..., :3, 3]
    par = np.asarray(parents())
    local = rot.copy()
    local[:, 1:] = np.swapaxes(rot[:, par[1:]], -1, -2) @ rot[:, 1:]
    # bones are rigid: any frame gives the offsets (frame 0 here)
    offsets = np.zeros((len(JOINT_NAMES), 3))
    offsets[1:] = np.einsum("jba,jb->ja", rot[0, par[1:]], pos[0, 1:] - pos[0, par[1:]])
    return SkeletonTrack(JOINT_NAMES, tuple(int(p) for p in par), offsets, pos[:, 0], local)


def continuous_euler(matrices: np.ndarray, order: str) -> np.ndarray:
    """(T, J, 3, 3) -> (T, J, 3) intrinsic Euler angles (degrees) in `order` ("ZXY": R = Rz Rx Ry) that
    change little from frame to frame: of the two equivalent triples at every frame (a, b, c) and
    (a + 180, 180 - b, c + 180), the one nearer the previous frame, each angle unwrapped by whole turns.
    Importers interpolate angles, so a jump of 360 degrees (or to the other triple) would spin a joint."""
    t, j = matrices.shape[:2]
    first = Rotation.from_matrix(matrices.reshape(-1, 3, 3)).as_euler(order.upper(), degrees=True).reshape(t, j, 3)
    other = first * (1, -1, 1) + (180, 180, 180)
    out = np.empty_like(first)
    out[0] = first[0]
    for i in range(1, t):
        prev = out[i - 1]
        near = [prev + (c - prev + 180) % 360 - 180 for c in (first[i], other[i])]
        pick = np.abs(near[0] - prev).sum(-1) <= np.abs(near[1] - prev).sum(-1)
        out[i] = np.where(pick[:, None], near[0], near[1])
    return out
