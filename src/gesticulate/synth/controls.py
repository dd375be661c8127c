"""Body controls: a few dozen named, human-sized parameters that become the 315-d pose.

Animating joint rotations directly makes it easy to go through the body or bend the wrong way.
Instead the body is animated as curves over controls like `L_elbow` (flexion, rad) or `R_index`
(curl: -1 straight, 0 relaxed, 1 fist), linear interpolation between any two sets of which
is a plausible motion; `to_pose` turns them into joint rotations. Controls are written for the
left side; the right side is the mirror image (x -> -x), so one definition serves both hands.

Signs (SMPL-X local frames, aligned with the world at rest; the avatar faces +z, left is +x):
shoulder `down` lowers the arm from the T-pose, `forward` raises it to the front, `twist` turns
the upper arm inward (brings a bent forearm across the belly), `elbow` bends the forearm forward,
`pronation` turns the palm down (negative: up), `wrist_flex` bends the hand toward the palm.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from gesticulate.rig.pose import compose
from gesticulate.rig.skeleton import POSED_JOINTS

SIDES = ("L", "R")
ARM = ("shrug", "down", "forward", "twist", "elbow", "pronation", "wrist_flex", "wrist_dev")
FINGERS = ("index", "middle", "ring", "pinky")
HAND = FINGERS + ("spread", "thumb_curl", "thumb_opp")
TRUNK = (
    "root_x", "root_y", "root_z", "root_yaw", "root_pitch", "root_roll",
    "spine_pitch", "spine_roll", "spine_yaw", "breath", "head_pitch", "head_yaw", "head_roll", "weight",
)
CONTROLS: tuple[str, ...] = TRUNK + tuple(f"{s}_{c}" for s in SIDES for c in ARM + HAND)
INDEX = {name: i for i, name in enumerate(CONTROLS)}
N_CONTROLS = len(CONTROLS)

# How a control spreads over joints: a chain's bend is shared, as a real spine or neck shares it.
_SPINE_SHARE = {"Spine1": 0.3, "Spine2": 0.3, "Spine3": 0.4}
_HEAD_SHARE = {"Neck": 0.4, "Head": 0.6}
# A finger's curl: 0 is the rig's relaxed hand, 1 a fist, -1 straight. Straightening takes a
# different amount at each joint (the relaxed hand is most bent in the middle); measured on the
# rig by forward kinematics: the rad of extension that lines each phalanx up with the palm.
_FIST = (1.2, 0.5, 0.6)
_FLAT = {"index": (0.27, 0.93, 0.5), "middle": (0.46, 0.86, 0.5), "ring": (0.51, 0.84, 0.5), "pinky": (0.79, 0.6, 0.5)}
_SPREAD = {"index": -0.25, "middle": 0.0, "ring": 0.15, "pinky": 0.35}  # rad per unit spread
_FINGER_JOINT = {"index": "Index", "middle": "Middle", "ring": "Ring", "pinky": "Pinky"}
_THUMB_CURL = (0.0, 0.7, 0.9)  # rad per unit curl at Thumb1..3
_THUMB_OPPOSE = 0.9  # rad per unit opposition at Thumb1
_BREATH_SPINE = 0.03  # rad of chest extension at full inhale
_BREATH_SHRUG = 0.03  # rad of collar lift at full inhale
_HIP_SHIFT = 0.04  # rad of hip roll per unit weight shift
_KNEE_SOFT = 0.08  # rad the unloaded knee bends per unit weight shift


def neutral() -> np.ndarray:
    """All controls at zero: the T-pose with relaxed hands."""
    return np.zeros(N_CONTROLS)


def _x(a: np.ndarray) -> Rotation:
    return Rotation.from_rotvec(np.stack([a, np.zeros_like(a), np.zeros_like(a)], -1))


def _y(a: np.ndarray) -> Rotation:
    return Rotation.from_rotvec(np.stack([np.zeros_like(a), a, np.zeros_like(a)], -1))


def _z(a: np.ndarray) -> Rotation:
    return Rotation.from_rotvec(np.stack([np.zeros_like(a), np.zeros_like(a), a], -1))


def _mirror(r: Rotation) -> Rotation:
    """The left side's rotation reflected to the right side (x -> -x)."""
    v = r.as_rotvec()
    return Rotation.from_rotvec(v * np.array([1.0, -1.0, -1.0]))


def _side_rotations(c: np.ndarray, side: str) -> dict[str, Rotation]:
    """Left-side-convention rotations of one side's arm and hand joints."""
    g = lambda name: c[:, INDEX[f"{side}_{name}"]]  # noqa: E731
    breath = c[:, INDEX["breath"]]
    rots = {
        f"{side}_Collar": _z(g("shrug") + _BREATH_SHRUG * breath),
        f"{side}_Shoulder": _x(-g("forward")) * _z(-g("down")) * _x(g("twist")),
        f"{side}_Elbow": _y(-g("elbow")) * _x(g("pronation")),
        f"{side}_Wrist": _z(-g("wrist_flex")) * _y(g("wrist_dev")),
    }
    for finger in FINGERS:
        curl, spread = g(finger), g("spread") * _SPREAD[finger]
        for k, (fist, flat) in enumerate(zip(_FIST, _FLAT[finger]), start=1):
            r = _z(-np.where(curl > 0, fist, flat) * curl)
            rots[f"{side}_{_FINGER_JOINT[finger]}{k}"] = (_y(spread) * r) if k == 1 else r
    for k, bend in enumerate(_THUMB_CURL, start=1):
        r = _z(-bend * g("thumb_curl"))
        rots[f"{side}_Thumb{k}"] = (_x(_THUMB_OPPOSE * g("thumb_opp")) * r) if k == 1 else r
    return rots


def to_pose(controls: np.ndarray) -> np.ndarray:
    """(T, N_CONTROLS) controls -> (T, 315) pose vectors."""
    c = np.atleast_2d(np.asarray(controls, dtype=np.float64))
    t = len(c)
    get = lambda name: c[:, INDEX[name]]  # noqa: E731
    rots: dict[str, Rotation] = {}
    for joint, share in _SPINE_SHARE.items():
        extension = -_BREATH_SPINE * get("breath") if joint == "Spine3" else 0.0
        rots[joint] = _x(share * get("spine_pitch") + extension) * _y(share * get("spine_yaw")) \
            * _z(share * get("spine_roll"))
    for joint, share in _HEAD_SHARE.items():
        rots[joint] = _y(share * get("head_yaw")) * _x(share * get("head_pitch")) * _z(share * get("head_roll"))
    w = get("weight")
    rots["L_Hip"] = _z(_HIP_SHIFT * w)
    rots["R_Hip"] = _z(_HIP_SHIFT * w)
    rots["L_Knee"] = _x(_KNEE_SOFT * np.clip(-w, 0, None))
    rots["R_Knee"] = _x(_KNEE_SOFT * np.clip(w, 0, None))
    rots.update(_side_rotations(c, "L"))
    for name, r in _side_rotations(c, "R").items():
        rots[name] = _mirror(r)
    joints = np.broadcast_to(np.eye(3), (t, len(POSED_JOINTS), 3, 3)).copy()
    for name, r in rots.items():
        joints[:, POSED_JOINTS.index(name)] = r.as_matrix()
    root = _y(get("root_yaw")) * _x(get("root_pitch")) * _z(get("root_roll"))
    translation = np.stack([get("root_x"), get("root_y"), get("root_z")], -1)
    return compose(translation, root.as_matrix(), joints)
