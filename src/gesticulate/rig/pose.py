"""The body pose vector the models learn, and forward kinematics.

Layout of one frame (`POSE_LAYOUT`, 315 numbers):
  [0:3]    root translation, metres, world frame (y up, the avatar faces +z)
  [3:9]    root orientation, 6D
  [9:315]  rotation of each of the 51 POSED_JOINTS relative to its parent, 6D (21 body, 30 hand)
All-zero rotations (identity) are the mannequin's T-pose with relaxed hands.
"""

from __future__ import annotations

import numpy as np

from gesticulate.rig import rotations
from gesticulate.rig.skeleton import BODY_JOINTS, HAND_JOINTS, POSED_JOINTS, mannequin

ROTATION_DIM = 6


class PoseLayout:
    """Where each part of the pose vector lives; everything else asks this for dimensions."""

    translation = slice(0, 3)
    orientation = slice(3, 3 + ROTATION_DIM)
    joints = slice(3 + ROTATION_DIM, 3 + ROTATION_DIM + ROTATION_DIM * len(POSED_JOINTS))

    def __repr__(self) -> str:
        return "root translation 3 + root orientation 6D + 51 joint rotations 6D"

    @property
    def dim(self) -> int:
        return self.joints.stop

    def joint_slice(self, name: str) -> slice:
        i = POSED_JOINTS.index(name)
        start = self.joints.start + ROTATION_DIM * i
        return slice(start, start + ROTATION_DIM)


POSE_LAYOUT = PoseLayout()
POSE_DIM = POSE_LAYOUT.dim


def _check(pose: np.ndarray) -> np.ndarray:
    pose = np.asarray(pose)
    if pose.shape[-1] != POSE_DIM:
        raise ValueError(f"a body pose has {POSE_DIM} numbers per frame ({POSE_LAYOUT}), got shape {pose.shape}")
    return pose


def compose(translation: np.ndarray, orientation: np.ndarray, joint_rotations: np.ndarray) -> np.ndarray:
    """Build pose vectors from (..., 3) translation, (..., 3, 3) orientation, (..., 51, 3, 3) joints."""
    joint_rotations = np.asarray(joint_rotations)
    lead = joint_rotations.shape[:-3]
    return np.concatenate(
        [
            np.asarray(translation, dtype=np.float64).reshape(*lead, 3),
            rotations.matrix_to_6d(orientation).reshape(*lead, ROTATION_DIM),
            rotations.matrix_to_6d(joint_rotations).reshape(*lead, -1),
        ],
        axis=-1,
    ).astype(np.float32)


def rest_pose(frames: int | None = None) -> np.ndarray:
    """The identity pose (T-pose, relaxed hands) at the origin: (315,) or (frames, 315)."""
    lead = () if frames is None else (frames,)
    eye = np.broadcast_to(np.eye(3), (*lead, len(POSED_JOINTS), 3, 3))
    return compose(np.zeros((*lead, 3)), np.broadcast_to(np.eye(3), (*lead, 3, 3)), eye)


def decompose(pose: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Pose vectors -> (translation (...,3), orientation (...,3,3), joint rotations (...,51,3,3))."""
    pose = _check(pose)
    lead = pose.shape[:-1]
    joints = pose[..., POSE_LAYOUT.joints].reshape(*lead, len(POSED_JOINTS), ROTATION_DIM)
    return (
        pose[..., POSE_LAYOUT.translation].astype(np.float64),
        rotations.sixd_to_matrix(pose[..., POSE_LAYOUT.orientation]),
        rotations.sixd_to_matrix(joints),
    )


def to_axis_angle(pose: np.ndarray) -> dict[str, np.ndarray]:
    """Pose vectors -> SMPL-X style axis-angle parameters (the fields body-models and mannequin-x use)."""
    translation, orientation, joints = decompose(pose)
    aa = rotations.matrix_to_axis_angle(joints)
    nb = len(BODY_JOINTS)
    return {
        "global_translation": translation.astype(np.float32),
        "global_rotation": rotations.matrix_to_axis_angle(orientation).astype(np.float32),
        "body_pose": aa[..., :nb, :].astype(np.float32),
        "hand_pose": aa[..., nb:nb + len(HAND_JOINTS), :].astype(np.float32),
    }


def from_axis_angle(params: dict[str, np.ndarray]) -> np.ndarray:
    """Inverse of `to_axis_angle`."""
    joints = np.concatenate([np.asarray(params["body_pose"]), np.asarray(params["hand_pose"])], axis=-2)
    return compose(
        params["global_translation"],
        rotations.axis_angle_to_matrix(params["global_rotation"]),
        rotations.axis_angle_to_matrix(joints),
    )


def to_euler(pose: np.ndarray, order: str = rotations.EULER_ORDER, degrees: bool = True) -> dict[str, np.ndarray]:
    """Pose vectors -> Euler angles per joint (for BVH-like exports)."""
    translation, orientation, joints = decompose(pose)
    return {
        "root_translation": translation,
        "root_rotation": rotations.matrix_to_euler(orientation, order, degrees),
        "joint_rotations": rotations.matrix_to_euler(joints, order, degrees),
    }


def _mannequin_params(pose: np.ndarray) -> dict[str, np.ndarray]:
    params = to_axis_angle(pose)
    lead = params["body_pose"].shape[:-2]
    params["head_pose"] = np.zeros((*lead, 3, 3), np.float32)
    return params


def forward_kinematics(pose: np.ndarray) -> np.ndarray:
    """Pose vectors (..., 315) -> world transforms of every joint (..., 54, 4, 4), JOINT_NAMES order."""
    return mannequin().joint_transforms(_mannequin_params(_check(pose)))


def joint_positions(pose: np.ndarray) -> np.ndarray:
    """Pose vectors (..., 315) -> world joint positions (..., 54, 3)."""
    return forward_kinematics(pose)[..., :3, 3]


def skin(pose: np.ndarray) -> np.ndarray:
    """Pose vectors (..., 315) -> posed mannequin vertices (..., V, 3)."""
    return mannequin().vertices(_mannequin_params(_check(pose)))
