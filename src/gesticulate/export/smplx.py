"""SMPL-X parameters in the AMASS layout (`poses` (T, 165), `trans`, `betas`, `gender`, the frame rate),
as the Blender SMPL-X add-on and the `smplx` Python package read them.

Exact: the 21 body joints and the 30 finger joints (our skeleton has SMPL-X's joint layout and
order; the finger rotations include the hand mean mannequin-x adds, so they are the fingers'
whole rotation, AMASS's flat-hand convention), the root orientation, and the pelvis position (our
rest pelvis is SMPL-X's neutral one). Approximate: the jaw (jawOpen as a rotation about the jaw's x
axis, as our head opens it; jawLeft/Right/Forward are left out) and the eyes (our gaze angles);
the body shape (`betas` zero: the neutral SMPL-X body, not our mannequin's proportions) and
everything else of the face (SMPL-X's expression space is not ARKit's). The world is y up with the
avatar facing +z, SMPL-X's own frame (AMASS files are z up; rotate by -90 degrees about x for them).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from gesticulate.io import atomic_write
from gesticulate.rig.blendshapes import blendshape_index
from gesticulate.rig.face import JAW_OPEN_ANGLE, eye_rotations
from gesticulate.rig.mannequin_internals import hand_mean
from gesticulate.rig.pose import forward_kinematics, rest_pose, to_axis_angle
from gesticulate.rig import rotations

NUM_BETAS = 16


def smplx_arrays(face: np.ndarray, body: np.ndarray, fps: int) -> dict[str, np.ndarray]:
    params = to_axis_angle(body)
    t = len(body)
    hands = (params["hand_pose"] + hand_mean()).reshape(t, 90)  # mannequin-x adds the mean in axis-angle
    jaw = np.zeros((t, 3))
    jaw[:, 0] = JAW_OPEN_ANGLE * np.clip(face[:, blendshape_index("jawOpen")], 0, 1)
    eyes = rotations.matrix_to_axis_angle(eye_rotations(face)).reshape(t, 6)
    # SMPL-X turns the body about its rest pelvis J0 and adds `trans`: pelvis = J0 + trans
    rest_pelvis = forward_kinematics(rest_pose())[0, :3, 3]
    trans = forward_kinematics(np.asarray(body, np.float64))[:, 0, :3, 3] - rest_pelvis
    poses = np.concatenate([params["global_rotation"], params["body_pose"].reshape(t, 63), jaw, eyes, hands], axis=1)
    return {
        "poses": poses.astype(np.float32), "trans": trans.astype(np.float32),
        "betas": np.zeros(NUM_BETAS, np.float32), "gender": np.asarray("neutral"),
        "surface_model_type": np.asarray("smplx"), "mocap_frame_rate": np.asarray(float(fps)),
        "mocap_framerate": np.asarray(float(fps)), "mocap_time_length": np.asarray(t / fps),
        "root_orient": poses[:, :3].astype(np.float32), "pose_body": poses[:, 3:66].astype(np.float32),
        "pose_jaw": jaw.astype(np.float32), "pose_eye": eyes.astype(np.float32), "pose_hand": hands.astype(np.float32),
    }


def write_smplx(face: np.ndarray, body: np.ndarray, path: str | Path, fps: int) -> Path:
    arrays = smplx_arrays(face, body, fps)

    def write(p: Path) -> None:
        with open(p, "wb") as f:
            np.savez(f, **arrays)

    return atomic_write(path, write)
