"""Hand-made poses for stills, docs and tests: arms down, arms raised in front, hand shapes.

The rig's identity pose is a T-pose; these give renders a natural look without a model.
Arm poses are set from world directions (upper arm, forearm, palm) so they read clearly.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Literal

import numpy as np

from gesticulate.rig import pose as rig_pose
from gesticulate.rig.mannequin_internals import hand_mean
from gesticulate.rig.rotations import axis_angle_to_matrix
from gesticulate.rig.skeleton import HAND_JOINTS, joint_index, posed_joint_index

HandShape = Literal["relaxed", "open", "fist", "point"]
HAND_SHAPES: tuple[str, ...] = ("relaxed", "open", "fist", "point")
_FINGERS = ("Index", "Middle", "Ring", "Pinky")


def _frame(bone: np.ndarray, back: np.ndarray) -> np.ndarray:
    """Columns: bone direction, back-of-hand direction (made orthogonal), their cross product."""
    bone = bone / np.linalg.norm(bone)
    back = back - (back @ bone) * bone
    back = back / np.linalg.norm(back)
    return np.stack([bone, back, np.cross(bone, back)], axis=1)


def arm_rotations(side: int, upper_arm: np.ndarray, forearm: np.ndarray, palm: np.ndarray) -> dict[str, np.ndarray]:
    """Local rotations of shoulder, elbow and wrist (side +1 left, -1 right) putting the upper
    arm and forearm along the given world directions with the palm facing `palm`. The elbow is
    a pure hinge; the wrist takes the twist. Assumes the spine and collars are at rest."""
    prefix = "L" if side > 0 else "R"
    rest = _frame(np.array([side, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]))
    upper_arm, forearm = np.asarray(upper_arm, float), np.asarray(forearm, float)
    hinge = np.cross(upper_arm, forearm)
    if np.linalg.norm(hinge) < 1e-6:  # straight arm: any hinge perpendicular to it
        hinge = np.cross(upper_arm, [0.0, 0.0, 1.0])
    hinge /= np.linalg.norm(hinge)
    upper = _frame(upper_arm, np.cross(hinge, upper_arm))
    fore = _frame(forearm, np.cross(hinge, forearm))
    hand = _frame(forearm, -np.asarray(palm, float))
    world = {n: f @ rest.T for n, f in (("Shoulder", upper), ("Elbow", fore), ("Wrist", hand))}
    return {
        f"{prefix}_Shoulder": world["Shoulder"],
        f"{prefix}_Elbow": world["Shoulder"].T @ world["Elbow"],
        f"{prefix}_Wrist": world["Elbow"].T @ world["Wrist"],
    }


@lru_cache(maxsize=1)
def _flat_segments() -> dict[str, np.ndarray]:
    """Direction of the bone each finger joint moves, with the hands flat and the body at rest."""
    joints = np.broadcast_to(np.eye(3), (51, 3, 3)).copy()
    for i, name in enumerate(HAND_JOINTS):
        joints[posed_joint_index(name)] = axis_angle_to_matrix(-hand_mean()[i])
    positions = rig_pose.joint_positions(rig_pose.compose(np.zeros(3), np.eye(3), joints))
    out = {}
    for name in HAND_JOINTS:  # joint k moves the bone k -> k+1; the last one continues bone 2 -> 3
        k = min(int(name[-1]), 2)
        d = positions[joint_index(name[:-1] + str(k + 1))] - positions[joint_index(name[:-1] + str(k))]
        out[name] = d / np.linalg.norm(d)
    return out


def hand_rotations(shape: HandShape, side: int) -> dict[str, np.ndarray]:
    """Local finger rotations for a hand shape (relative to the rig's zero = relaxed hand).
    Fingers flex about the axis that turns each bone towards the palm (-y in the T-pose)."""
    prefix = "L" if side > 0 else "R"
    if shape == "relaxed":
        return {}
    segments = _flat_segments()
    palm = np.array([0.0, -1.0, 0.0])
    curl = {"open": (0.0, 0.0, 0.0), "fist": (1.5, 1.65, 1.1)}
    target: dict[str, np.ndarray] = {}
    for finger in _FINGERS:
        bends = curl["open" if shape == "open" or (shape == "point" and finger == "Index") else "fist"]
        spread = {"Index": 0.10, "Middle": 0.0, "Ring": -0.08, "Pinky": -0.18}[finger] if shape == "open" else 0.0
        for k, bend in enumerate(bends, start=1):
            name = f"{prefix}_{finger}{k}"
            axis = np.cross(segments[name], palm)
            target[name] = bend * axis / np.linalg.norm(axis) + (np.array([0.0, side * spread, 0.0]) if k == 1 else 0.0)
    thumb = {"open": ((0.0, side * 0.2, 0.0), (0, 0, 0), (0, 0, 0)),
             # folded across the front of the curled fingers
             "fist": ((0.55, side * 0.85, -side * 0.2), (0.15, side * 0.45, -side * 0.25),
                      (0.1, side * 0.6, -side * 0.2))}
    thumb["point"] = thumb["fist"]
    for k, aa in enumerate(thumb[shape], start=1):
        target[f"{prefix}_Thumb{k}"] = np.array(aa, float)
    return {name: axis_angle_to_matrix(aa - hand_mean()[HAND_JOINTS.index(name)]) for name, aa in target.items()}


def compose_pose(rotations: dict[str, np.ndarray], translation=(0.0, 0.0, 0.0)) -> np.ndarray:
    """A (315,) pose vector from {joint name: local 3x3 rotation}; unnamed joints at rest."""
    joints = np.broadcast_to(np.eye(3), (51, 3, 3)).copy()
    for name, rot in rotations.items():
        joints[posed_joint_index(name)] = rot
    return rig_pose.compose(np.asarray(translation, float), np.eye(3), joints)


def _direction(x: float, y: float, z: float) -> np.ndarray:
    v = np.array([x, y, z], float)
    return v / np.linalg.norm(v)


def resting_pose(hands: HandShape = "relaxed") -> np.ndarray:
    """Standing with the arms down by the sides, elbows soft."""
    rotations: dict[str, np.ndarray] = {}
    for side in (1, -1):
        rotations |= arm_rotations(side, _direction(0.22 * side, -1.0, 0.02), _direction(0.12 * side, -1.0, 0.22),
                                   _direction(-side, 0.0, 0.15))
        rotations |= hand_rotations(hands, side)
    return compose_pose(rotations)


def gesture_pose(hands: HandShape = "open", *, left: HandShape | None = None) -> np.ndarray:
    """Both hands raised in front of the chest, palms to the camera, so the fingers show.
    `hands` sets the right hand (and the left unless `left` is given)."""
    rotations: dict[str, np.ndarray] = {}
    for side in (1, -1):
        shape = hands if side < 0 or left is None else left
        rotations |= arm_rotations(side, _direction(0.45 * side, -0.8, 0.35), _direction(0.25 * side, 0.9, 0.45),
                                   _direction(0.0, 0.0, 1.0))
        rotations |= hand_rotations(shape, side)
    return compose_pose(rotations)
