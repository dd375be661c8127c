"""The face: 52 ARKit blendshape coefficients driving our head mesh, and the lip keypoints.

A face frame (..., 52) deforms the neutral head (`rig.head_mesh`) as
  rest + coefficients @ deltas           (one precomputed (52, V, 3) tensor: fast, exportable)
  then the jaw rotation                  (jawOpen about the jaw axis; mouthClose/mouthPress
                                          rotate the lips back so they meet while the jaw is open)
  then the eyes and eyelids              (eyeLook* rotate the eyeballs; eyeBlink/Squint/Wide
                                          move the lid edges, which also follow the gaze).
Coefficients are clipped to [0, 1]. Left/Right are the avatar's own sides (+x is its left).

Lip keypoints are exact vertices of the deformed mesh, so what the video shows and what the
lip metrics measure are the same thing.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Literal

import numpy as np

from gesticulate.rig import head_mesh as hm
from gesticulate.rig.blendshapes import ARKIT_BLENDSHAPES, FACE_DIM, blendshape_index
from gesticulate.rig.names import index_of

JAW_OPEN_ANGLE = np.radians(19.0)  # jaw rotation at jawOpen = 1
GAZE_HORIZONTAL = np.radians(32.0)  # eyeLookIn/Out = 1
GAZE_UP = np.radians(25.0)
GAZE_DOWN = np.radians(28.0)
PRESS_CLOSURE = 0.5  # how much of an open jaw mouthPress = 1 closes on its side
SIDE_BLEND = 0.008  # metres over which a one-sided shape fades across the midline


def side_weight(x: np.ndarray, side: int = 1) -> np.ndarray:
    """How much a point at `x` (+x is the avatar's left) belongs to one side (1: left, -1: right), in [0, 1]."""
    return 0.5 + 0.5 * np.tanh(side * np.asarray(x) / SIDE_BLEND)

# --- lip keypoints -------------------------------------------------------------------------------
# Each contour is sampled every 30 degrees around the mouth, starting at the avatar's left corner,
# over the upper lip to the right corner and back along the lower lip. "l1"/"r1" sit 30 degrees
# from the midline, "l2"/"r2" 60 degrees (towards that corner).
_AROUND = ("corner_left", "upper_l2", "upper_l1", "upper_mid", "upper_r1", "upper_r2",
           "corner_right", "lower_r2", "lower_r1", "lower_mid", "lower_l1", "lower_l2")
_INNER_ALIASES = {"corner_left": "mouth_corner_left", "corner_right": "mouth_corner_right",
                  "upper_mid": "upper_lip_mid", "lower_mid": "lower_lip_mid"}
LIP_KEYPOINT_NAMES: tuple[str, ...] = tuple(
    _INNER_ALIASES.get(name, f"inner_{name}") for name in _AROUND
) + tuple(f"outer_{name}" for name in _AROUND)
"""24 lip keypoints: the inner lip contour (where the lips meet; its corners and midpoints are
`mouth_corner_left/right`, `upper_lip_mid`, `lower_lip_mid`) then the outer contour (the
vermilion border)."""


# What each coefficient does on our head (Left/Right = the avatar's own side).
BLENDSHAPE_EFFECTS: dict[str, str] = {
    "eyeBlinkLeft": "left upper lid comes down to meet the lower lid (closed at 1)",
    "eyeLookDownLeft": "left eyeball turns down 28 deg; the lids follow a little",
    "eyeLookInLeft": "left eyeball turns towards the nose 32 deg",
    "eyeLookOutLeft": "left eyeball turns away from the nose 32 deg",
    "eyeLookUpLeft": "left eyeball turns up 25 deg; the upper lid follows",
    "eyeSquintLeft": "left lids narrow (lower lid up, upper down), skin under the eye rises",
    "eyeWideLeft": "left upper lid opens above the iris, showing sclera",
    "eyeBlinkRight": "right eye, as eyeBlinkLeft",
    "eyeLookDownRight": "right eye, as eyeLookDownLeft",
    "eyeLookInRight": "right eyeball turns towards the nose",
    "eyeLookOutRight": "right eyeball turns away from the nose",
    "eyeLookUpRight": "right eye, as eyeLookUpLeft",
    "eyeSquintRight": "right eye, as eyeSquintLeft",
    "eyeWideRight": "right eye, as eyeWideLeft",
    "jawForward": "jaw, chin, lower lip and lower teeth slide forward 8 mm",
    "jawLeft": "jaw slides 9 mm to the avatar's left",
    "jawRight": "jaw slides 9 mm to the avatar's right",
    "jawOpen": "jaw (chin, lower lip, lower teeth, tongue) rotates open about the jaw axis, 19 deg at 1",
    "mouthClose": "lips rotate back together while the jaw stays open (up to the jawOpen amount)",
    "mouthFunnel": "lips flare forward into an O, corners in, opening 13 mm",
    "mouthPucker": "lips push forward and gather (mouth narrows), closed",
    "mouthLeft": "whole mouth shifts 8 mm to the avatar's left",
    "mouthRight": "whole mouth shifts 8 mm to the avatar's right",
    "mouthSmileLeft": "left corner up 9.5 mm, out and back; left cheek lifts",
    "mouthSmileRight": "right corner up, out and back; right cheek lifts",
    "mouthFrownLeft": "left corner down 7.5 mm, skin below it down",
    "mouthFrownRight": "right corner down, skin below it down",
    "mouthDimpleLeft": "left corner pulled back into the cheek",
    "mouthDimpleRight": "right corner pulled back into the cheek",
    "mouthStretchLeft": "left corner pulled out sideways 8 mm and a little down, lips thin",
    "mouthStretchRight": "right corner pulled out sideways, lips thin",
    "mouthRollLower": "lower lip rolls in: red of the lip mostly hidden",
    "mouthRollUpper": "upper lip rolls in",
    "mouthShrugLower": "lower lip pouts out and up, chin rises",
    "mouthShrugUpper": "upper lip lifts and pushes out a little",
    "mouthPressLeft": "lips press thin on the left; closes half of an open jaw on that side",
    "mouthPressRight": "lips press thin on the right; closes half of an open jaw on that side",
    "mouthLowerDownLeft": "left half of the lower lip pulls down 5.5 mm (lower teeth show)",
    "mouthLowerDownRight": "right half of the lower lip pulls down",
    "mouthUpperUpLeft": "left half of the upper lip lifts 5.5 mm (upper teeth show)",
    "mouthUpperUpRight": "right half of the upper lip lifts",
    "browDownLeft": "left brow lowers 6.5 mm and draws towards the nose",
    "browDownRight": "right brow lowers and draws towards the nose",
    "browInnerUp": "inner ends of both brows and the middle of the forehead rise 9 mm",
    "browOuterUpLeft": "outer half of the left brow rises 9 mm",
    "browOuterUpRight": "outer half of the right brow rises 9 mm",
    "cheekPuff": "both cheeks bulge out 9 mm, lips push forward",
    "cheekSquintLeft": "left cheek rises under the eye, lower lid up",
    "cheekSquintRight": "right cheek rises under the eye, lower lid up",
    "noseSneerLeft": "left nostril and the skin beside the nose rise, inner brow dips",
    "noseSneerRight": "right nostril and the skin beside the nose rise, inner brow dips",
    "tongueOut": "tongue slides forward out past the lips (with the jaw open)",
}
assert tuple(BLENDSHAPE_EFFECTS) == ARKIT_BLENDSHAPES


def lip_keypoint_index(name: str) -> int:
    return index_of(LIP_KEYPOINT_NAMES, name, "lip keypoint")


# --- blendshape deltas ------------------------------------------------------------------------------
def _bump(points: np.ndarray, center, radius) -> np.ndarray:
    """Smooth compact falloff: 1 at `center`, exactly 0 beyond the (anisotropic) radius, so a
    one-sided shape leaves the other side exactly at rest."""
    q = (points - np.asarray(center)) / np.asarray(radius)
    d2 = np.sum(q * q, axis=-1)
    return np.clip(1.0 - d2, 0.0, None) ** 2


class _Shapes:
    """Builds the (52, V, 3) delta tensor from a few smooth displacement handles per shape."""

    def __init__(self, g: hm.HeadGeometry) -> None:
        self.g = g
        self.p = g.vertices
        n = g.n_vertices
        follows_skin = np.zeros(n)
        for part in ("skin", "brow_left", "brow_right"):
            follows_skin[g.parts[part]] = 1.0
        self.skin = follows_skin
        self.upper = g.upper
        self.lower = 1.0 - g.upper
        self.lam = np.clip(g.lip_param, 0.0, 1.0)
        self.lip = g.lip * follows_skin
        # lips open from the inner contour: full there, half at the border, fading into the skin
        self.inner = np.where(g.lip_param <= 1.0, 1.0 - 0.5 * self.lam, 0.5 * g.lip) * follows_skin
        lm = g.landmarks
        self.mouth = lm["mouth_center"]
        self.corner = {1: lm["mouth_corner_left"], -1: lm["mouth_corner_right"]}
        self.upper_mid, self.lower_mid = lm["upper_lip_mid"], lm["lower_lip_mid"]
        self.mouth_region = _bump(self.p, self.mouth, (0.036, 0.028, 0.045)) * follows_skin
        self.side_weight = {s: side_weight(self.p[:, 0], s) for s in (1, -1)}
        z_brow = float(hm.surface_z(np.array([0.03]), np.array([0.07]))[0])
        self.brow_z = z_brow
        self.deltas = np.zeros((FACE_DIM, n, 3))

    def add(self, name: str, weight: np.ndarray, displacement) -> None:
        self.deltas[blendshape_index(name)] += weight[:, None] * np.asarray(displacement, float)

    def bump(self, center, radius) -> np.ndarray:
        return _bump(self.p, center, radius) * self.skin

    def thin(self, name: str, amount: float, weight: np.ndarray) -> None:
        """Move the lip band towards the inner contour (thinner, pressed or rolled-in lips)."""
        band = np.where(self.g.lip_param <= 1.0, self.lam, self.g.lip)
        self.deltas[blendshape_index(name)] += (-amount * band * weight)[:, None] * self.g.vermilion

    def build(self) -> np.ndarray:
        self.jaw_shapes()
        self.mouth_shapes()
        for side, suffix in ((1, "Left"), (-1, "Right")):
            self.one_sided_mouth_shapes(side, suffix)
            self.brow_cheek_nose_eye_shapes(side, suffix)
        self.tongue_shape()
        return self.deltas.astype(np.float32)

    def jaw_shapes(self) -> None:  # jawOpen itself is the jaw rotation, in _deform
        self.add("jawForward", self.g.jaw, (0.0, 0.0, 0.008))
        self.add("jawLeft", self.g.jaw, (0.009, 0.0, 0.0))
        self.add("jawRight", self.g.jaw, (-0.009, 0.0, 0.0))

    def mouth_shapes(self) -> None:
        m, region = self.mouth, self.mouth_region
        dx = self.p[:, 0] - m[0]
        gather_region = self.bump(m, (0.05, 0.028, 0.05))  # reaches past the corners
        opening = (self.upper - self.lower) * self.inner * region
        for name, gather, open_, forward in (("mouthFunnel", 0.36, 0.0065, 0.008), ("mouthPucker", 0.40, 0.0, 0.011)):
            i = blendshape_index(name)
            self.deltas[i, :, 0] += -gather * dx * gather_region
            self.deltas[i, :, 1] += open_ * opening
            self.deltas[i, :, 2] += forward * self.lip * region + 0.003 * region
        wide_region = self.bump(m, (0.05, 0.036, 0.05))
        self.add("mouthLeft", wide_region, (0.008, 0.0, 0.0))
        self.add("mouthRight", wide_region, (-0.008, 0.0, 0.0))
        self.add("cheekPuff", self.lip * region, (0, 0, 0.002))
        self.thin("mouthRollLower", 0.7, self.lower * region)
        self.add("mouthRollLower", self.lower * self.lip * region, (0, 0, -0.004))
        self.thin("mouthRollUpper", 0.7, self.upper * region)
        self.add("mouthRollUpper", self.upper * self.lip * region, (0, 0, -0.003))
        lower_lip_band = self.lower * self.lip * region
        self.deltas[blendshape_index("mouthShrugLower"), :, 1] += 0.0025 * self.lam * lower_lip_band
        self.add("mouthShrugLower", lower_lip_band, (0, 0, 0.004))
        self.add("mouthShrugLower", self.bump((0.0, -0.066, 0.095), (0.025, 0.02, 0.03)), (0, 0.003, 0.002))  # chin
        self.add("mouthShrugUpper", self.upper * self.lip * region, (0, 0.002, 0.0025))

    def one_sided_mouth_shapes(self, side: int, suffix: str) -> None:
        c, region, half = self.corner[side], self.mouth_region, self.side_weight[side]
        self.add(f"mouthSmile{suffix}", self.bump(c, (0.022, 0.02, 0.025)), (side * 0.005, 0.0095, -0.004))
        self.add(f"mouthSmile{suffix}", self.bump(c + (side * 0.012, 0.024, -0.01), (0.02, 0.02, 0.025)),
                 (side * 0.001, 0.004, 0.002))  # the cheek lifts
        self.add(f"mouthFrown{suffix}", self.bump(c, (0.019, 0.02, 0.025)), (side * 0.001, -0.0075, -0.001))
        self.add(f"mouthFrown{suffix}", self.bump(c + (0, -0.016, 0), (0.016, 0.016, 0.02)), (0, -0.002, 0))
        self.add(f"mouthDimple{suffix}", self.bump(c, (0.013, 0.013, 0.02)), (side * 0.002, 0.0005, -0.004))
        self.add(f"mouthStretch{suffix}", self.bump(c, (0.022, 0.018, 0.025)), (side * 0.0080, -0.0025, -0.003))
        self.thin(f"mouthStretch{suffix}", 0.3, region * half)
        self.thin(f"mouthPress{suffix}", 0.45, region * half)
        self.add(f"mouthPress{suffix}", self.lip * region * half, (0, 0, -0.0015))
        lower_side = self.lower * self.bump(self.lower_mid + (side * 0.012, 0, 0), (0.018, 0.02, 0.03))
        self.add(f"mouthLowerDown{suffix}", lower_side, (0.0, -0.0055, 0.001))
        upper_side = self.upper * self.bump(self.upper_mid + (side * 0.011, 0, 0), (0.017, 0.02, 0.03))
        self.add(f"mouthUpperUp{suffix}", upper_side, (0.0, 0.0055, 0.001))

    def brow_cheek_nose_eye_shapes(self, side: int, suffix: str) -> None:
        z = self.brow_z
        inner_brow = (side * 0.014, 0.068, z)
        self.add(f"browDown{suffix}", self.bump((side * 0.034, 0.072, z), (0.033, 0.022, 0.04)),
                 (-side * 0.003, -0.0065, 0.001))
        self.add(f"browDown{suffix}", self.bump(inner_brow, (0.016, 0.016, 0.03)), (-side * 0.002, -0.002, 0.002))
        self.add("browInnerUp", self.bump((side * 0.015, 0.068, z), (0.028, 0.026, 0.04)), (0, 0.009, 0))
        if side > 0:  # the middle of the forehead, once
            self.add("browInnerUp", self.bump((0.0, 0.1, z), (0.035, 0.03, 0.05)), (0, 0.002, 0))
        self.add(f"browOuterUp{suffix}", self.bump((side * 0.05, 0.07, z), (0.03, 0.026, 0.04)), (0, 0.009, 0))

        self.add("cheekPuff", self.bump((side * 0.042, -0.03, 0.07), (0.026, 0.026, 0.03)), (side * 0.009, 0, 0.004))
        self.add(f"cheekSquint{suffix}", self.bump((side * 0.038, 0.02, 0.085), (0.02, 0.018, 0.025)),
                 (0, 0.0035, 0.0015))
        sneer = f"noseSneer{suffix}"
        self.add(sneer, self.bump((side * 0.011, 0.0, 0.1), (0.012, 0.012, 0.02)), (0, 0.004, 0.0005))  # nostril
        self.add(sneer, self.bump((side * 0.016, 0.025, 0.09), (0.012, 0.015, 0.02)), (0, 0.0025, 0))
        self.add(sneer, self.bump(inner_brow, (0.015, 0.015, 0.03)), (0, -0.002, 0))
        self.add(sneer, self.upper * self.bump(self.upper_mid + (side * 0.008, 0.005, 0), (0.012,) * 3), (0, 0.0015, 0))

        eye = hm.EYE_CENTER * (side, 1, 1)
        self.add(f"eyeSquint{suffix}", self.bump(eye + (0, -0.016, 0.01), (0.02, 0.011, 0.02)), (0, 0.002, 0.001))
        self.add(f"eyeWide{suffix}", self.bump(eye + (0, 0.017, 0.01), (0.02, 0.011, 0.02)), (0, 0.0015, 0))

    def tongue_shape(self) -> None:
        tongue = self.g.parts["tongue"]
        tz = self.p[tongue, 2]
        t = (tz - tz.min()) / (tz.max() - tz.min())  # the tip moves most
        self.deltas[blendshape_index("tongueOut"), tongue] = np.stack(
            [np.zeros_like(t), 0.001 - 0.003 * t, 0.014 + 0.022 * t], -1)


# --- the rig ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class FaceRig:
    geometry: hm.HeadGeometry
    deltas: np.ndarray  # (52, V, 3) float32
    keypoint_vertices: np.ndarray  # (24,) vertex ids of LIP_KEYPOINT_NAMES


@lru_cache(maxsize=1)
def face_rig() -> FaceRig:
    """The head mesh and its blendshape tensor, built once per process (about a second)."""
    g = hm.head_geometry()
    step = hm.AZIMUTHS // hm.CONTOUR_POINTS
    keypoints = np.concatenate([g.inner_contour[::step], g.outer_contour[::step]])
    return FaceRig(geometry=g, deltas=_Shapes(g).build(), keypoint_vertices=keypoints)


HeadDetail = Literal["full", "coarse"]


@dataclass(frozen=True)
class _VertexSet:
    """Some of the head's vertices with their slice of the blendshape tensor, ready to deform."""

    ids: np.ndarray  # (n,) head vertex ids
    rest: np.ndarray  # (n, 3)
    deltas: np.ndarray  # (52, n * 3) float32
    jaw_local: np.ndarray  # where in the set the vertices the jaw moves are
    jaw: np.ndarray  # and their weights (see HeadGeometry)
    lip_close: np.ndarray
    side_left: np.ndarray  # 1 on the avatar's left, 0 on its right (for one-sided press)
    faces: np.ndarray | None  # triangles over the set, for meshes
    colors: np.ndarray | None

    def part(self, g: hm.HeadGeometry, name: str) -> slice:
        """Where a part that the set keeps whole lies in the set."""
        start = int(np.searchsorted(self.ids, g.parts[name].start))
        return slice(start, start + g.parts[name].stop - g.parts[name].start)


@lru_cache(maxsize=3)
def _vertex_set(name: str) -> _VertexSet:
    rig = face_rig()
    g = rig.geometry
    faces = colors = None
    if name == "full":
        ids, faces = np.arange(g.n_vertices), g.faces
    elif name == "coarse":
        ids, faces = hm.coarse_subset(g)
    elif name == "lips":
        ids = rig.keypoint_vertices
    else:
        raise ValueError(f"head detail must be 'full' or 'coarse', got {name!r}")
    if faces is not None:
        colors = g.colors[ids]
    jaw_local = np.flatnonzero(g.jaw[ids] > 1e-6)
    jaw_ids = ids[jaw_local]
    return _VertexSet(
        ids=ids, rest=g.vertices[ids], deltas=np.ascontiguousarray(rig.deltas[:, ids]).reshape(FACE_DIM, -1),
        jaw_local=jaw_local, jaw=g.jaw[jaw_ids], lip_close=g.lip_close[jaw_ids],
        side_left=side_weight(g.vertices[jaw_ids, 0]), faces=faces, colors=colors,
    )


def _check(face: np.ndarray) -> np.ndarray:
    face = np.asarray(face, dtype=np.float64)
    if face.ndim == 0 or face.shape[-1] != FACE_DIM:
        raise ValueError(f"a face frame holds the {FACE_DIM} ARKit blendshape coefficients "
                         f"(shape (..., {FACE_DIM})), got shape {face.shape}")
    return np.clip(face, 0.0, 1.0)


_I = {name: i for i, name in enumerate(ARKIT_BLENDSHAPES)}


def _jaw_angles(face: np.ndarray, vs: _VertexSet) -> np.ndarray:
    """(N, 52) faces -> (N, n) jaw rotation (radians about +x through JAW_PIVOT) of the set's
    jaw vertices: jawOpen opens, mouthClose and one-sided mouthPress close the lips again."""
    jaw = face[:, _I["jawOpen"], None]
    press = face[:, _I["mouthPressLeft"], None] * vs.side_left + face[:, _I["mouthPressRight"], None] * (
        1 - vs.side_left)
    return JAW_OPEN_ANGLE * (jaw * vs.jaw - lip_closure(jaw, face[:, _I["mouthClose"], None], press) * vs.lip_close)


def lip_closure(jaw_open: np.ndarray, close: np.ndarray, press: np.ndarray) -> np.ndarray:
    """How much of the jaw's opening the lips take back: mouthClose plus PRESS_CLOSURE of mouthPress on that side,
    never more than the jaw opened."""
    return np.minimum(jaw_open, close + PRESS_CLOSURE * press)


def _rotate_about_jaw(points: np.ndarray, angle: np.ndarray) -> np.ndarray:
    pivot = hm.JAW_PIVOT
    y, z = points[..., 1] - pivot[1], points[..., 2] - pivot[2]
    c, s = np.cos(angle), np.sin(angle)
    out = points.copy()
    out[..., 1] = pivot[1] + c * y - s * z
    out[..., 2] = pivot[2] + s * y + c * z
    return out


def _deform(face: np.ndarray, vs: _VertexSet) -> np.ndarray:
    """Blendshapes, then the jaw, for (N, 52) faces on a vertex set -> (N, n, 3) float64."""
    coefficients = face.astype(np.float32)
    # one frame at a time (rendering): einsum's own loop; BLAS threads only pay off on batches
    offsets = np.einsum("nk,kd->nd", coefficients, vs.deltas) if len(face) <= 8 else coefficients @ vs.deltas
    out = vs.rest[None] + offsets.reshape(len(face), len(vs.ids), 3)
    if len(vs.jaw_local):
        out[:, vs.jaw_local] = _rotate_about_jaw(out[:, vs.jaw_local], _jaw_angles(face, vs))
    return out


def eye_rotations(face: np.ndarray) -> np.ndarray:
    """(..., 52) -> (..., 2, 3, 3) rotations of the left and right eyeball in the head frame
    (identity = looking straight ahead along +z; In = towards the nose)."""
    face = _check(face)
    out = []
    for side, suffix in ((1, "Left"), (-1, "Right")):
        look = {d: face[..., _I[f"eyeLook{d}{suffix}"]] for d in ("In", "Out", "Up", "Down")}
        yaw = GAZE_HORIZONTAL * (look["Out"] - look["In"]) * side  # +x (the avatar's left) is positive yaw
        pitch = GAZE_DOWN * look["Down"] - GAZE_UP * look["Up"]  # positive pitch looks down
        cy, sy, cp, sp = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
        zero, one = np.zeros_like(yaw), np.ones_like(yaw)
        ry = np.stack([np.stack(r, -1) for r in ((cy, zero, sy), (zero, one, zero), (-sy, zero, cy))], -2)
        rx = np.stack([np.stack(r, -1) for r in ((one, zero, zero), (zero, cp, -sp), (zero, sp, cp))], -2)
        out.append(ry @ rx)
    return np.stack(out, axis=-3)


def eye_transforms(face: np.ndarray) -> np.ndarray:
    """(..., 52) -> (..., 2, 4, 4) eyeball transforms (left, right) in the head frame."""
    rot = eye_rotations(face)
    out = np.zeros((*rot.shape[:-2], 4, 4))
    out[..., :3, :3] = rot
    out[..., 0, :3, 3] = hm.EYE_CENTER
    out[..., 1, :3, 3] = hm.EYE_CENTER * (-1, 1, 1)
    out[..., 3, 3] = 1.0
    return out


def lid_openings(face: np.ndarray) -> np.ndarray:
    """(N, 52) -> (N, 2 eyes, 2 lids) elevation (radians) of the upper and lower lid edges at the
    middle of each eye. Equal upper and lower = closed."""
    out = np.empty((len(face), 2, 2))
    for e, suffix in enumerate(("Left", "Right")):
        c = {name: face[:, _I[f"{name}{suffix}"]] for name in
             ("eyeLookDown", "eyeLookUp", "eyeSquint", "eyeWide", "cheekSquint", "eyeBlink")}
        pitch = GAZE_DOWN * c["eyeLookDown"] - GAZE_UP * c["eyeLookUp"]
        squint, wide = c["eyeSquint"], c["eyeWide"]
        upper = hm.NEUTRAL_UPPER_LID + np.radians(15) * wide - np.radians(13) * squint - 0.6 * pitch
        lower = (hm.NEUTRAL_LOWER_LID - np.radians(4) * wide + np.radians(13) * squint
                 + np.radians(6) * c["cheekSquint"] - 0.3 * pitch)
        blink = c["eyeBlink"]
        meet = lower + 0.2 * (upper - lower)
        upper = (1 - blink) * upper + blink * meet
        lower = (1 - blink) * lower + blink * meet
        out[:, e, 0] = np.maximum(upper, lower)
        out[:, e, 1] = lower
    return out


def head_mesh(face: np.ndarray, detail: HeadDetail = "full") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Face frames (..., 52) -> (vertices (..., V, 3) float32 in the head frame, faces (F, 3)
    int32, colours (V, 3) float32 sRGB). Faces and colours are the same for every frame.

    detail="coarse" drops every other skin vertex away from the lips (a third of the triangles,
    for heads a hundred pixels tall); lips, eyes and the rest are the same as "full".
    """
    face = _check(face)
    lead = face.shape[:-1]
    flat = face.reshape(-1, FACE_DIM)
    g = face_rig().geometry
    vs = _vertex_set(detail)
    out = _deform(flat, vs)
    rot = eye_rotations(flat)
    openings = lid_openings(flat)
    for e, (side, name) in enumerate(((1, "left"), (-1, "right"))):
        center = hm.EYE_CENTER * (side, 1, 1)
        eye = g.parts[f"eye_{name}"]
        out[:, vs.part(g, f"eye_{name}")] = np.einsum("nij,vj->nvi", rot[:, e], g.vertices[eye] - center) + center
        canthus = hm.canthus_elevation(side)
        for lid, upper in ((0, True), (1, False)):
            edge = hm.lid_edge_profile(openings[:, e, lid], g.lid_azimuth, canthus)
            part = vs.part(g, f"lid_{'upper' if upper else 'lower'}_{name}")
            out[:, part] = hm.eyelid_vertices(edge, center, upper)
    return out.reshape(*lead, len(vs.ids), 3).astype(np.float32), vs.faces, vs.colors


def head_vertex_ids(detail: HeadDetail = "full") -> np.ndarray:
    """Which vertices of the full head `head_mesh(face, detail)` returns, in order."""
    return _vertex_set(detail).ids


def lip_keypoints(face: np.ndarray) -> np.ndarray:
    """Face frames (..., 52) -> (..., 24, 3) lip keypoints (LIP_KEYPOINT_NAMES) in the head frame,
    metres: the lip-vertex targets of the lip regressor and of the lip metrics."""
    face = _check(face)
    lead = face.shape[:-1]
    points = _deform(face.reshape(-1, FACE_DIM), _vertex_set("lips"))
    return points.reshape(*lead, len(LIP_KEYPOINT_NAMES), 3)


_UPPER_MID = LIP_KEYPOINT_NAMES.index("upper_lip_mid")
_LOWER_MID = LIP_KEYPOINT_NAMES.index("lower_lip_mid")
_LEFT = LIP_KEYPOINT_NAMES.index("mouth_corner_left")
_RIGHT = LIP_KEYPOINT_NAMES.index("mouth_corner_right")


def mouth_opening(face: np.ndarray) -> np.ndarray:
    """(..., 52) -> (...) lip vertical distance: head-frame height of the inner upper lip midpoint
    above the inner lower lip midpoint, metres (0 with the lips together)."""
    k = lip_keypoints(face)
    return k[..., _UPPER_MID, 1] - k[..., _LOWER_MID, 1]


def mouth_width(face: np.ndarray) -> np.ndarray:
    """(..., 52) -> (...) lip horizontal distance: corner to corner, metres."""
    k = lip_keypoints(face)
    return np.linalg.norm(k[..., _LEFT, :] - k[..., _RIGHT, :], axis=-1)
