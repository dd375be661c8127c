"""The face parameters: the 52 ARKit blendshape coefficients, each in [0, 1].

ARKit names make a face track usable in Unity, Unreal Live Link and Blender shape keys as it is.
The order below is the order of the face vector the models learn (`FACE_DIM` numbers per frame).
"""

from __future__ import annotations

from gesticulate.rig.names import index_of

ARKIT_BLENDSHAPES: tuple[str, ...] = (
    # eyes
    "eyeBlinkLeft", "eyeLookDownLeft", "eyeLookInLeft", "eyeLookOutLeft", "eyeLookUpLeft",
    "eyeSquintLeft", "eyeWideLeft",
    "eyeBlinkRight", "eyeLookDownRight", "eyeLookInRight", "eyeLookOutRight", "eyeLookUpRight",
    "eyeSquintRight", "eyeWideRight",
    # jaw
    "jawForward", "jawLeft", "jawRight", "jawOpen",
    # mouth
    "mouthClose", "mouthFunnel", "mouthPucker", "mouthLeft", "mouthRight",
    "mouthSmileLeft", "mouthSmileRight", "mouthFrownLeft", "mouthFrownRight",
    "mouthDimpleLeft", "mouthDimpleRight", "mouthStretchLeft", "mouthStretchRight",
    "mouthRollLower", "mouthRollUpper", "mouthShrugLower", "mouthShrugUpper",
    "mouthPressLeft", "mouthPressRight", "mouthLowerDownLeft", "mouthLowerDownRight",
    "mouthUpperUpLeft", "mouthUpperUpRight",
    # brows
    "browDownLeft", "browDownRight", "browInnerUp", "browOuterUpLeft", "browOuterUpRight",
    # cheeks, nose, tongue
    "cheekPuff", "cheekSquintLeft", "cheekSquintRight", "noseSneerLeft", "noseSneerRight",
    "tongueOut",
)
FACE_DIM = len(ARKIT_BLENDSHAPES)
# the parts of the face that its sampling guides on scales of their own (SamplingSettings.guidance_mouth, _gaze)
MOUTH: tuple[int, ...] = tuple(i for i, name in enumerate(ARKIT_BLENDSHAPES) if name.startswith(("jaw", "mouth")))
GAZE: tuple[int, ...] = tuple(i for i, name in enumerate(ARKIT_BLENDSHAPES) if name.startswith("eyeLook"))
# "Left"/"Right" are the avatar's own left and right, as in ARKit.


def blendshape_index(name: str) -> int:
    """Index of an ARKit blendshape in the face vector (the 52 ARKit names)."""
    return index_of(ARKIT_BLENDSHAPES, name, "blendshape")
