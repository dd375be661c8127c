"""The mannequin-x skeleton: SMPL-X joint layout (body + 15 finger joints per hand).

The mannequin has no jaw or eye joints: on our rig the jaw and the eyes are driven by the face
parameters (jawOpen, eyeLook*), see `rig.face`. Two zero-length skinning joints (L_Hand, R_Hand)
sit on the wrists and are never posed.
"""

from __future__ import annotations

from functools import lru_cache

from mannequin import Mannequin

from gesticulate.rig.names import index_of

# Order of the mannequin's joints (= SMPL-X order with L_Hand/R_Hand inserted after the wrists).
JOINT_NAMES: tuple[str, ...] = (
    "Pelvis", "L_Hip", "R_Hip", "Spine1", "L_Knee", "R_Knee", "Spine2", "L_Ankle", "R_Ankle",
    "Spine3", "L_Foot", "R_Foot", "Neck", "L_Collar", "R_Collar", "Head", "L_Shoulder",
    "R_Shoulder", "L_Elbow", "R_Elbow", "L_Wrist", "R_Wrist", "L_Hand", "R_Hand",
    "L_Index1", "L_Index2", "L_Index3", "L_Middle1", "L_Middle2", "L_Middle3",
    "L_Pinky1", "L_Pinky2", "L_Pinky3", "L_Ring1", "L_Ring2", "L_Ring3",
    "L_Thumb1", "L_Thumb2", "L_Thumb3",
    "R_Index1", "R_Index2", "R_Index3", "R_Middle1", "R_Middle2", "R_Middle3",
    "R_Pinky1", "R_Pinky2", "R_Pinky3", "R_Ring1", "R_Ring2", "R_Ring3",
    "R_Thumb1", "R_Thumb2", "R_Thumb3",
)
# SMPL-X body_pose joints (21) then hand_pose joints (30, left hand first): the rotated joints.
BODY_JOINTS: tuple[str, ...] = JOINT_NAMES[1:22]
HAND_JOINTS: tuple[str, ...] = JOINT_NAMES[24:]
POSED_JOINTS: tuple[str, ...] = BODY_JOINTS + HAND_JOINTS


def joint_index(name: str) -> int:
    """Index of a joint in JOINT_NAMES (the order of forward kinematics outputs)."""
    return index_of(JOINT_NAMES, name, "joint")


def posed_joint_index(name: str) -> int:
    """Index of a joint among POSED_JOINTS (the order of rotations in the pose vector)."""
    return index_of(POSED_JOINTS, name, "posed joint")


@lru_cache(maxsize=1)
def mannequin() -> Mannequin:
    """The skinned 'wooden' mannequin at its default (zero) shape, loaded once."""
    model = Mannequin("wooden")
    if model.joint_names != JOINT_NAMES:
        raise RuntimeError(f"mannequin-x joint order changed: {model.joint_names}")
    return model


def parents() -> tuple[int, ...]:
    return mannequin().parents
