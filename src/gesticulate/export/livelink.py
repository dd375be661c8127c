"""The face as the Live Link Face app's CSV: what Unreal (MetaHuman), Blender and Maya add-ons read.

Columns: Timecode, BlendShapeCount, the 52 ARKit shapes in Apple's order with capitalised names, then
the head's and each eye's yaw, pitch and roll in radians (61 values a frame, as the app streams them).
The shapes are mapped by name: our face vector's order differs from Apple's (jawLeft/jawRight,
mouthLeft/mouthRight). The head's rotation is the rig's Head joint relative to the avatar's root
(turning the whole body is not a head turn); yaw turns towards the avatar's left, pitch looks down,
roll tilts towards its left shoulder.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from gesticulate.rig.blendshapes import blendshape_index
from gesticulate.rig.face import eye_rotations
from gesticulate.rig.pose import forward_kinematics
from gesticulate.rig.skeleton import joint_index
from gesticulate.io import atomic_write_text

# Apple's ARFaceAnchor order, as the Live Link Face app writes its CSV
APPLE_ORDER: tuple[str, ...] = (
    "EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft", "EyeSquintLeft",
    "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight", "EyeLookOutRight", "EyeLookUpRight",
    "EyeSquintRight", "EyeWideRight", "JawForward", "JawRight", "JawLeft", "JawOpen", "MouthClose", "MouthFunnel",
    "MouthPucker", "MouthRight", "MouthLeft", "MouthSmileLeft", "MouthSmileRight", "MouthFrownLeft",
    "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight", "MouthStretchLeft", "MouthStretchRight",
    "MouthRollLower", "MouthRollUpper", "MouthShrugLower", "MouthShrugUpper", "MouthPressLeft", "MouthPressRight",
    "MouthLowerDownLeft", "MouthLowerDownRight", "MouthUpperUpLeft", "MouthUpperUpRight", "BrowDownLeft",
    "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight", "CheekPuff", "CheekSquintLeft",
    "CheekSquintRight", "NoseSneerLeft", "NoseSneerRight", "TongueOut",
)
ROTATIONS: tuple[str, ...] = ("HeadYaw", "HeadPitch", "HeadRoll", "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll",
                              "RightEyeYaw", "RightEyePitch", "RightEyeRoll")
HEADER: tuple[str, ...] = ("Timecode", "BlendShapeCount", *APPLE_ORDER, *ROTATIONS)


def our_name(apple: str) -> str:
    """"JawOpen" -> "jawOpen": the name of the same shape in our face vector."""
    return apple[0].lower() + apple[1:]


def timecode(frame: int, fps: int) -> str:
    """The app's timecode, HH:MM:SS:FF.mmm (frames within the second, then the sub-frame in thousandths)."""
    seconds, ff = divmod(frame, fps)
    return f"{seconds // 3600:02d}:{seconds // 60 % 60:02d}:{seconds % 60:02d}:{ff:02d}.000"


def yaw_pitch_roll(matrices: np.ndarray) -> np.ndarray:
    """(..., 3, 3) rotations in the avatar's frame (+x its left, +y up, +z forward) -> (..., 3) radians,
    R = Ry(yaw) Rx(pitch) Rz(roll): yaw turns towards its left, pitch looks down, roll lifts its left side."""
    lead = matrices.shape[:-2]
    return Rotation.from_matrix(matrices.reshape(-1, 3, 3)).as_euler("YXZ").reshape(*lead, 3)


def livelink_rows(face: np.ndarray, body: np.ndarray) -> np.ndarray:
    """(T, 61) values a frame: the 52 shapes in Apple's order, head and eye yaw/pitch/roll."""
    shapes = face[:, [blendshape_index(our_name(n)) for n in APPLE_ORDER]]
    world = forward_kinematics(np.asarray(body, np.float64))[..., :3, :3]
    head = np.swapaxes(world[:, 0], -1, -2) @ world[:, joint_index("Head")]
    eyes = eye_rotations(face)  # (T, 2, 3, 3) in the head's frame: left, right
    return np.concatenate([shapes, yaw_pitch_roll(head), yaw_pitch_roll(eyes).reshape(len(face), 6)], axis=1)


def livelink_csv(face: np.ndarray, body: np.ndarray, fps: int) -> str:
    values = livelink_rows(face, body)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(HEADER)
    for i, row in enumerate(values):
        writer.writerow([timecode(i, fps), len(row), *(f"{v:.6f}" for v in row)])
    return out.getvalue()


def write_livelink_csv(face: np.ndarray, body: np.ndarray, path: str | Path, fps: int) -> Path:
    return atomic_write_text(path, livelink_csv(face, body, fps))
