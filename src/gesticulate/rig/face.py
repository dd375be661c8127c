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

import numpy as np

from gesticulate.rig import head_mesh as hm
from gesticulate.rig.blendshapes import ARKIT_BLENDSHAPES, FACE_DIM, blendshape_index

JAW_OPEN_ANGLE = np.radians(19.0)  # jaw rotation at jawOpen = 1
GAZE_HORIZONTAL = np.radians(32.0)  # eyeLookIn/Out = 1
GAZE_UP = np.radians(25.0)
GAZE_DOWN = np.radians(28.0)
PRESS_CLOSURE = 0.5  # how much of an open jaw mouthPress = 1 closes on its side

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


def lip_keypoint_index(name: str) -> int:
    try:
        return LIP_KEYPOINT_NAMES.index(name)
    except ValueError:
        raise KeyError(f"unknown lip keypoint {name!r}; keypoints are {', '.join(LIP_KEYPOINT_NAMES)}") from None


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
        self.side_weight = {s: 0.5 + 0.5 * np.tanh(s * self.p[:, 0] / 0.008) for s in (1, -1)}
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
        p, m = self.p, self.mouth
        dx = (p[:, 0] - m[0])
        jaw = self.g.jaw
        self.add("jawForward", jaw, (0.0, 0.0, 0.008))
        self.add("jawLeft", jaw, (0.009, 0.0, 0.0))
        self.add("jawRight", jaw, (-0.009, 0.0, 0.0))

        region = self.mouth_region
        opening = (self.upper - self.lower) * self.inner * region
        for name, gather, open_, forward in (("mouthFunnel", 0.36, 0.0065, 0.008), ("mouthPucker", 0.40, 0.0, 0.011)):
            self.deltas[blendshape_index(name), :, 0] += -gather * dx * region
            self.deltas[blendshape_index(name), :, 1] += open_ * opening
            self.deltas[blendshape_index(name), :, 2] += forward * self.lip * region + 0.003 * region
        wide_region = self.bump(m, (0.05, 0.036, 0.05))
        self.add("mouthLeft", wide_region, (0.008, 0.0, 0.0))
        self.add("mouthRight", wide_region, (-0.008, 0.0, 0.0))

        for side, suffix in ((1, "Left"), (-1, "Right")):
            c = self.corner[side]
            self.add(f"mouthSmile{suffix}", self.bump(c, (0.021, 0.019, 0.025)), (side * 0.0045, 0.0080, -0.003))
            self.add(f"mouthSmile{suffix}", self.bump(c + (side * 0.012, 0.024, -0.01), (0.02, 0.02, 0.025)),
                     (side * 0.001, 0.003, 0.0015))
            self.add(f"mouthFrown{suffix}", self.bump(c, (0.019, 0.02, 0.025)), (side * 0.001, -0.0075, -0.001))
            self.add(f"mouthFrown{suffix}", self.bump(c + (0, -0.016, 0), (0.016, 0.016, 0.02)), (0, -0.002, 0))
            self.add(f"mouthDimple{suffix}", self.bump(c, (0.013, 0.013, 0.02)), (side * 0.002, 0.0005, -0.004))
            self.add(f"mouthStretch{suffix}", self.bump(c, (0.022, 0.018, 0.025)), (side * 0.0080, -0.0025, -0.003))
            self.thin(f"mouthStretch{suffix}", 0.3, region * self.side_weight[side])
            self.thin(f"mouthPress{suffix}", 0.45, region * self.side_weight[side])
            self.add(f"mouthPress{suffix}", self.lip * region * self.side_weight[side], (0, 0, -0.0015))
            lower_side = self.lower * self.bump(self.lower_mid + (side * 0.012, 0, 0), (0.018, 0.02, 0.03))
            self.add(f"mouthLowerDown{suffix}", lower_side, (0.0, -0.0055, 0.001))
            upper_side = self.upper * self.bump(self.upper_mid + (side * 0.011, 0, 0), (0.017, 0.02, 0.03))
            self.add(f"mouthUpperUp{suffix}", upper_side, (0.0, 0.0055, 0.001))

            # brows
            z = self.brow_z
            self.add(f"browDown{suffix}", self.bump((side * 0.034, 0.072, z), (0.033, 0.022, 0.04)),
                     (-side * 0.003, -0.0065, 0.001))
            self.add(f"browDown{suffix}", self.bump((side * 0.014, 0.068, z), (0.016, 0.016, 0.03)),
                     (-side * 0.002, -0.002, 0.002))
            self.add("browInnerUp", self.bump((side * 0.015, 0.068, z), (0.028, 0.026, 0.04)), (0, 0.0075, 0))
            self.add(f"browOuterUp{suffix}", self.bump((side * 0.05, 0.07, z), (0.03, 0.026, 0.04)), (0, 0.0075, 0))

            # cheeks, nose, eyes
            self.add("cheekPuff", self.bump((side * 0.042, -0.03, 0.07), (0.026, 0.026, 0.03)), (side * 0.009, 0, 0.004))
            self.add(f"cheekSquint{suffix}", self.bump((side * 0.038, 0.02, 0.085), (0.02, 0.018, 0.025)),
                     (0, 0.0035, 0.0015))
            self.add(f"noseSneer{suffix}", self.bump((side * 0.011, 0.0, 0.1), (0.012, 0.012, 0.02)), (0, 0.004, 0.0005))
            self.add(f"noseSneer{suffix}", self.bump((side * 0.016, 0.025, 0.09), (0.012, 0.015, 0.02)), (0, 0.0025, 0))
            self.add(f"noseSneer{suffix}", self.bump((side * 0.014, 0.068, z), (0.015, 0.015, 0.03)), (0, -0.002, 0))
            self.add(f"noseSneer{suffix}", self.upper * self.bump(self.upper_mid + (side * 0.008, 0.005, 0), (0.012,) * 3),
                     (0, 0.0015, 0))
            eye = hm.EYE_CENTER * (side, 1, 1)
            self.add(f"eyeSquint{suffix}", self.bump(eye + (0, -0.016, 0.01), (0.02, 0.011, 0.02)), (0, 0.002, 0.001))
            self.add(f"eyeWide{suffix}", self.bump(eye + (0, 0.017, 0.01), (0.02, 0.011, 0.02)), (0, 0.0015, 0))

        self.add("browInnerUp", self.bump((0.0, 0.1, self.brow_z), (0.035, 0.03, 0.05)), (0, 0.002, 0))
        self.add("cheekPuff", self.lip * region, (0, 0, 0.002))
        self.thin("mouthRollLower", 0.7, self.lower * region)
        self.add("mouthRollLower", self.lower * self.lip * region, (0, 0, -0.004))
        self.thin("mouthRollUpper", 0.7, self.upper * region)
        self.add("mouthRollUpper", self.upper * self.lip * region, (0, 0, -0.003))
        lower_lip_band = self.lower * self.lip * region
        self.deltas[blendshape_index("mouthShrugLower"), :, 1] += 0.0025 * self.lam * lower_lip_band
        self.add("mouthShrugLower", lower_lip_band, (0, 0, 0.004))
        chin = np.array([0.0, -0.066, 0.095])
        self.add("mouthShrugLower", self.bump(chin, (0.025, 0.02, 0.03)), (0, 0.003, 0.002))
        self.add("mouthShrugUpper", self.upper * self.lip * region, (0, 0.002, 0.0025))

        tongue = self.g.parts["tongue"]
        tz = p[tongue, 2]
        t = (tz - tz.min()) / (tz.max() - tz.min())
        self.deltas[blendshape_index("tongueOut"), tongue] = np.stack(
            [np.zeros_like(t), 0.001 - 0.003 * t, 0.014 + 0.022 * t], -1)
        return self.deltas.astype(np.float32)


# --- the rig ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class FaceRig:
    geometry: hm.HeadGeometry
    deltas: np.ndarray  # (52, V, 3) float32
    jaw_vertices: np.ndarray  # ids of vertices the jaw rotation moves
    side_left: np.ndarray  # (V,) 1 on the avatar's left, 0 on its right (for one-sided press)
    keypoint_vertices: np.ndarray  # (24,) vertex ids of LIP_KEYPOINT_NAMES


@lru_cache(maxsize=1)
def face_rig() -> FaceRig:
    """The head mesh and its blendshape tensor, built once per process (about a second)."""
    g = hm.head_geometry()
    step = hm.AZIMUTHS // hm.CONTOUR_POINTS
    keypoints = np.concatenate([g.inner_contour[::step], g.outer_contour[::step]])
    return FaceRig(
        geometry=g,
        deltas=_Shapes(g).build(),
        jaw_vertices=np.flatnonzero(g.jaw > 1e-6),
        side_left=0.5 + 0.5 * np.tanh(g.vertices[:, 0] / 0.008),
        keypoint_vertices=keypoints,
    )


def _check(face: np.ndarray) -> np.ndarray:
    face = np.asarray(face, dtype=np.float64)
    if face.ndim == 0 or face.shape[-1] != FACE_DIM:
        raise ValueError(f"a face frame holds the {FACE_DIM} ARKit blendshape coefficients "
                         f"(shape (..., {FACE_DIM})), got shape {face.shape}")
    return np.clip(face, 0.0, 1.0)


_I = {name: i for i, name in enumerate(ARKIT_BLENDSHAPES)}


def jaw_rotation_angles(face: np.ndarray, vertices: np.ndarray | None = None) -> np.ndarray:
    """Per-vertex jaw rotation (radians, about +x through JAW_PIVOT) for (N, 52) faces."""
    rig = face_rig()
    g = rig.geometry
    idx = rig.jaw_vertices if vertices is None else vertices
    jaw = face[:, _I["jawOpen"], None]
    left = rig.side_left[idx]
    press = face[:, _I["mouthPressLeft"], None] * left + face[:, _I["mouthPressRight"], None] * (1 - left)
    closure = np.minimum(jaw, face[:, _I["mouthClose"], None] + PRESS_CLOSURE * press)
    return JAW_OPEN_ANGLE * (jaw * g.jaw[idx] - closure * g.lip_close[idx])


def _rotate_about_jaw(points: np.ndarray, angle: np.ndarray) -> np.ndarray:
    pivot = hm.JAW_PIVOT
    y, z = points[..., 1] - pivot[1], points[..., 2] - pivot[2]
    c, s = np.cos(angle), np.sin(angle)
    out = points.copy()
    out[..., 1] = pivot[1] + c * y - s * z
    out[..., 2] = pivot[2] + s * y + c * z
    return out


def _deform(face: np.ndarray, vertices: np.ndarray | None) -> np.ndarray:
    """Blendshapes + jaw for (N, 52) faces on all vertices or a subset -> (N, n, 3) float64."""
    rig = face_rig()
    g = rig.geometry
    if vertices is None:
        rest, deltas = g.vertices, rig.deltas
    else:
        rest, deltas = g.vertices[vertices], rig.deltas[:, vertices]
    n = len(rest)
    out = rest[None] + (face @ deltas.reshape(FACE_DIM, -1).astype(np.float64)).reshape(len(face), n, 3)
    if vertices is None:
        jaw_ids, local = rig.jaw_vertices, rig.jaw_vertices
    else:
        keep = g.jaw[vertices] > 1e-6
        jaw_ids, local = vertices[keep], np.flatnonzero(keep)
    if len(jaw_ids):
        out[:, local] = _rotate_about_jaw(out[:, local], jaw_rotation_angles(face, jaw_ids))
    return out


def eye_rotations(face: np.ndarray) -> np.ndarray:
    """(..., 52) -> (..., 2, 3, 3) rotations of the left and right eyeball in the head frame
    (identity = looking straight ahead along +z; In = towards the nose)."""
    face = _check(face)
    out = []
    for side, suffix in ((1, "Left"), (-1, "Right")):
        f = lambda name: face[..., _I[f"eyeLook{name}{suffix}"]]  # noqa: E731
        outward = f("Out") - f("In")
        yaw = GAZE_HORIZONTAL * outward * side  # +x (the avatar's left) is positive yaw
        pitch = GAZE_DOWN * f("Down") - GAZE_UP * f("Up")  # positive pitch looks down
        cy, sy, cp, sp = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
        zero, one = np.zeros_like(yaw), np.ones_like(yaw)
        ry = np.stack([np.stack([cy, zero, sy], -1), np.stack([zero, one, zero], -1), np.stack([-sy, zero, cy], -1)], -2)
        rx = np.stack([np.stack([one, zero, zero], -1), np.stack([zero, cp, -sp], -1), np.stack([zero, sp, cp], -1)], -2)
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
        f = lambda name: face[:, _I[name]]  # noqa: E731
        pitch = GAZE_DOWN * f(f"eyeLookDown{suffix}") - GAZE_UP * f(f"eyeLookUp{suffix}")
        squint, wide = f(f"eyeSquint{suffix}"), f(f"eyeWide{suffix}")
        upper = hm.NEUTRAL_UPPER_LID + np.radians(15) * wide - np.radians(13) * squint - 0.6 * pitch
        lower = (hm.NEUTRAL_LOWER_LID - np.radians(4) * wide + np.radians(13) * squint
                 + np.radians(6) * f(f"cheekSquint{suffix}") - 0.3 * pitch)
        blink = f(f"eyeBlink{suffix}")
        meet = lower + 0.2 * (upper - lower)
        upper = (1 - blink) * upper + blink * meet
        lower = (1 - blink) * lower + blink * meet
        out[:, e, 0] = np.maximum(upper, lower)
        out[:, e, 1] = lower
    return out


def head_mesh(face: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Face frames (..., 52) -> (vertices (..., V, 3) float32 in the head frame, faces (F, 3)
    int32, colours (V, 3) float32 sRGB). Faces and colours are the same for every frame."""
    face = _check(face)
    lead = face.shape[:-1]
    flat = face.reshape(-1, FACE_DIM)
    rig = face_rig()
    g = rig.geometry
    out = _deform(flat, None)
    rot = eye_rotations(flat)
    openings = lid_openings(flat)
    azimuth = g.lid_azimuth
    for e, (side, name) in enumerate(((1, "left"), (-1, "right"))):
        center = hm.EYE_CENTER * (side, 1, 1)
        eye = g.parts[f"eye_{name}"]
        out[:, eye] = np.einsum("nij,vj->nvi", rot[:, e], g.vertices[eye] - center) + center
        canthus = hm.canthus_elevation(side)
        for lid, upper in ((0, True), (1, False)):
            edge = hm.lid_edge_profile(openings[:, e, lid], azimuth, canthus)
            out[:, g.parts[f"lid_{'upper' if upper else 'lower'}_{name}"]] = hm.eyelid_vertices(edge, center, upper)
    return out.reshape(*lead, g.n_vertices, 3).astype(np.float32), g.faces, g.colors


def lip_keypoints(face: np.ndarray) -> np.ndarray:
    """Face frames (..., 52) -> (..., 24, 3) lip keypoints (LIP_KEYPOINT_NAMES) in the head frame,
    metres: the lip-vertex targets of the lip regressor and of the lip metrics."""
    face = _check(face)
    lead = face.shape[:-1]
    points = _deform(face.reshape(-1, FACE_DIM), face_rig().keypoint_vertices)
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
