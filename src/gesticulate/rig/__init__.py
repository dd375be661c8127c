"""The open avatar: skeleton, pose vector layout, face parameters, lip keypoints, kinematics."""

from gesticulate.rig.blendshapes import ARKIT_BLENDSHAPES, FACE_DIM, blendshape_index
from gesticulate.rig.metadata import FPS, MANNEQUIN, RigMetadata
from gesticulate.rig.pose import POSE_DIM, POSE_LAYOUT
from gesticulate.rig.skeleton import JOINT_NAMES, POSED_JOINTS

__all__ = [
    "ARKIT_BLENDSHAPES", "FACE_DIM", "FPS", "JOINT_NAMES", "MANNEQUIN", "POSED_JOINTS", "POSE_DIM",
    "POSE_LAYOUT", "RigMetadata", "blendshape_index",
]
