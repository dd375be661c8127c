"""The face's head mesh, built in code: rest geometry plus the per-vertex fields blendshapes use.

Head frame: metres, y up, the face looks towards +z, +x is the avatar's own left; the origin is
the head's pivot on the neck (the mannequin's Head joint). Everything here is the neutral face;
`rig.face` deforms it.

The skin is one closed surface with a hole at the mouth: a polar grid of loops around the mouth
(the lip line is loop 0), so lip contours are exact rows of vertices and the mouth can open onto
a dark mouth bag. Its shape is a smooth union of ellipsoids (cranium, jaw, chin, cheeks, nose,
neck) with eye sockets carved out, found by casting rays from a centre inside the head. Eyes,
eyelids, brows, teeth, tongue and ears are separate small meshes.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

# --- colours (sRGB) ---------------------------------------------------------------------------
SKIN = (0.87, 0.68, 0.57)
LID = (0.82, 0.62, 0.52)
LIP = (0.72, 0.36, 0.37)
HAIR = (0.23, 0.15, 0.10)
BROW = (0.16, 0.10, 0.07)
LASH = (0.10, 0.07, 0.06)
SCLERA = (0.96, 0.95, 0.92)
IRIS = (0.30, 0.45, 0.62)
LIMBUS = (0.12, 0.17, 0.24)
PUPIL = (0.02, 0.02, 0.03)
MOUTH_INSIDE = (0.33, 0.09, 0.10)
THROAT = (0.10, 0.02, 0.03)
TEETH = (0.95, 0.94, 0.88)
TONGUE = (0.80, 0.42, 0.45)
EAR = (0.84, 0.63, 0.53)

# --- landmarks of the neutral face (head frame, metres; left side, right side mirrors x) -----
RAY_CENTER = np.array([0.0, -0.004, 0.0])  # the skin is star-shaped around this point
EYE_CENTER = np.array([0.032, 0.045, 0.072])
EYE_RADIUS = 0.0125
UPPER_LID_RADIUS = EYE_RADIUS + 0.0011
LOWER_LID_RADIUS = EYE_RADIUS + 0.0009
MOUTH_Y = -0.030  # height of the lip line
MOUTH_HALF_WIDTH = 0.025
UPPER_LIP_HEIGHT = 0.0085
LOWER_LIP_HEIGHT = 0.0105
LIP_BULGE = 0.0032
JAW_PIVOT = np.array([0.0, 0.006, 0.006])  # the jaw opens about the x axis through this point

# --- resolution ---------------------------------------------------------------------------------
AZIMUTHS = 120  # vertices per loop around the mouth; loop vertex 0 is the left corner
LIP_LOOPS = 9  # inner contour (0) .. outer contour / vermilion border (8)
SKIN_LOOPS = 100
BAG_LOOPS = 7
LID_COLUMNS = 25
LID_ROW_FRACTIONS = np.array([0.0, 0.05, 0.14, 0.28, 0.46, 0.7, 1.0])  # edge .. far side of the eyeball
LID_ROWS = len(LID_ROW_FRACTIONS)
LID_AZIMUTH = np.radians(82.0)  # half-width of the lid shells around the eye
CANTHUS_AZIMUTH = np.radians(68.0)  # where upper and lower lid edges meet

# --- keypoints --------------------------------------------------------------------------------
CONTOUR_POINTS = 12  # per lip contour, every 30 degrees around the mouth from the left corner


def _ellipsoid(p: tuple[np.ndarray, ...], center, radii) -> np.ndarray:
    """Approximate signed distance to an ellipsoid (negative inside), coordinates split for speed."""
    qx, qy, qz = ((p[i] - center[i]) / radii[i] for i in range(3))
    k0 = np.sqrt(qx * qx + qy * qy + qz * qz)
    k1 = np.sqrt((qx / radii[0]) ** 2 + (qy / radii[1]) ** 2 + (qz / radii[2]) ** 2)
    return k0 * (k0 - 1.0) / np.maximum(k1, 1e-9)


def _capsule(p, a, b, radius_a, radius_b) -> np.ndarray:
    """Signed distance to a cone-ish capsule from a (radius_a) to b (radius_b)."""
    a, b = np.asarray(a), np.asarray(b)
    ab = b - a
    rel = [p[i] - a[i] for i in range(3)]
    t = np.clip((rel[0] * ab[0] + rel[1] * ab[1] + rel[2] * ab[2]) / (ab @ ab), 0.0, 1.0)
    d = np.sqrt(sum((rel[i] - t * ab[i]) ** 2 for i in range(3)))
    return d - (radius_a + t * (radius_b - radius_a))


def _smooth_union(a: np.ndarray, b: np.ndarray, k: float) -> np.ndarray:
    h = np.clip(0.5 + 0.5 * (b - a) / k, 0.0, 1.0)
    return b + (a - b) * h - k * h * (1.0 - h)


def _smooth_subtract(a: np.ndarray, cut: np.ndarray, k: float) -> np.ndarray:
    return -_smooth_union(-a, cut, k)


def head_sdf(p: tuple[np.ndarray, np.ndarray, np.ndarray]) -> np.ndarray:
    """The neutral head as an implicit surface (approximate distance, negative inside)."""
    x, y, z = p
    ax = np.abs(x)
    mirrored = (ax, y, z)
    # the jaw narrows towards the chin
    taper = 0.74 + 0.26 * np.clip((y + 0.075) / 0.09, 0.0, 1.0)
    d = _ellipsoid(p, (0.0, 0.047, -0.010), (0.079, 0.106, 0.100))  # cranium
    d = _smooth_union(d, _ellipsoid((x / taper, y, z), (0.0, -0.012, 0.026), (0.057, 0.062, 0.070)), 0.03)  # jaw
    d = _smooth_union(d, _ellipsoid(p, (0.0, -0.062, 0.073), (0.021, 0.015, 0.022)), 0.014)  # chin
    d = _smooth_union(d, _ellipsoid(p, (0.0, -0.027, 0.072), (0.031, 0.027, 0.034)), 0.016)  # muzzle
    d = _smooth_union(d, _ellipsoid(mirrored, (0.045, 0.022, 0.056), (0.026, 0.018, 0.028)), 0.022)  # cheekbones
    d = _smooth_union(d, _ellipsoid(p, (0.0, 0.069, 0.070), (0.060, 0.015, 0.024)), 0.012)  # brow ridge
    nose = _capsule(p, (0.0, 0.050, 0.092), (0.0, 0.010, 0.110), 0.0062, 0.0078)
    nose = _smooth_union(nose, _ellipsoid(p, (0.0, 0.005, 0.1085), (0.0095, 0.0085, 0.0095)), 0.006)
    nose = _smooth_union(nose, _ellipsoid(mirrored, (0.0105, 0.001, 0.098), (0.0078, 0.0068, 0.0078)), 0.005)
    d = _smooth_union(d, nose, 0.009)
    d = _smooth_union(d, _capsule(p, (0.0, -0.03, -0.012), (0.0, -0.17, -0.012), 0.052, 0.054), 0.02)  # neck
    socket = _ellipsoid(mirrored, EYE_CENTER + (0.0, 0.0, 0.003), (0.0185, 0.0135, 0.0135))
    return _smooth_subtract(d, socket, 0.004)


def cast_rays(origin: np.ndarray, directions: np.ndarray, near: float = 0.02, far: float = 0.3,
              step: float = 0.0015) -> np.ndarray:
    """Distance along each ray to the outermost crossing of the head surface: march in from
    `far` until inside, then bisect. (Outermost, so folds a ray crosses twice stay clean.)"""
    directions = np.asarray(directions, np.float64)
    origin = np.broadcast_to(np.asarray(origin, np.float64), directions.shape)
    hit = np.full(len(directions), np.nan)
    todo = np.arange(len(directions))
    for t in np.arange(far, near - 1e-12, -step):
        point = origin[todo] + directions[todo] * t
        inside = head_sdf(tuple(point.T)) < 0.0
        hit[todo[inside]] = t
        todo = todo[~inside]
        if len(todo) == 0:
            break
    if len(todo):
        raise RuntimeError(f"{len(todo)} rays missed the head surface")
    lo, hi = hit, hit + step
    for _ in range(10):
        mid = 0.5 * (lo + hi)
        inside = head_sdf(tuple((origin + directions * mid[:, None]).T)) < 0.0
        lo, hi = np.where(inside, mid, lo), np.where(inside, hi, mid)
    return 0.5 * (lo + hi)


def smoothstep(edge0: float, edge1: float, x: np.ndarray) -> np.ndarray:
    """0 below edge0, 1 beyond edge1, a smooth cubic between (edges may run either way)."""
    t = np.clip((x - edge0) / (edge1 - edge0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


class _Builder:
    """Accumulates parts (vertices, faces, colours) and remembers where each part lives."""

    def __init__(self) -> None:
        self.vertices: list[np.ndarray] = []
        self.faces: list[np.ndarray] = []
        self.colors: list[np.ndarray] = []
        self.parts: dict[str, slice] = {}
        self.count = 0

    def add(self, name: str, vertices: np.ndarray, faces: np.ndarray, colors: np.ndarray,
            center: np.ndarray | None = None) -> slice:
        """Add a part, its triangles turned to face away from `center` (default: its centroid)
        overall, so the renderer can cull back faces."""
        n = len(vertices)
        faces = _orient_outward(np.asarray(vertices, np.float64), np.asarray(faces), center)
        self.vertices.append(np.asarray(vertices, np.float64))
        self.faces.append(np.asarray(faces, np.int64) + self.count)
        self.colors.append(np.broadcast_to(np.asarray(colors, np.float32), (n, 3)))
        self.parts[name] = slice(self.count, self.count + n)
        self.count += n
        return self.parts[name]


def _orient_outward(vertices: np.ndarray, faces: np.ndarray, center: np.ndarray | None) -> np.ndarray:
    center = vertices.mean(0) if center is None else center
    a, b, c = (vertices[faces[:, i]] - center for i in range(3))
    signed_volume = np.einsum("fi,fi->", a, np.cross(b, c))  # > 0 when triangles wind outwards
    return faces if signed_volume >= 0 else faces[:, ::-1]


def _grid_faces(rows: int, cols: int, closed: bool) -> np.ndarray:
    """Quads (as triangle pairs) between consecutive rows of a rows x cols vertex grid."""
    r, c = np.meshgrid(np.arange(rows - 1), np.arange(cols if closed else cols - 1), indexing="ij")
    a = r * cols + c
    b = r * cols + (c + 1) % cols
    d, e = a + cols, b + cols
    return np.concatenate([np.stack([a, b, e], -1).reshape(-1, 3), np.stack([a, e, d], -1).reshape(-1, 3)])


def _fan(center: int, ring: np.ndarray, flip: bool = False) -> np.ndarray:
    nxt = np.roll(ring, -1)
    tri = np.stack([np.full_like(ring, center), nxt, ring] if not flip else [np.full_like(ring, center), ring, nxt], -1)
    return tri


def _polar_sphere(
    rings: np.ndarray, segments: int, radius: float | np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """A sphere around +z: `rings` polar angles (radians, first 0 = pole, last pi), closed by poles."""
    theta = rings[1:-1]
    phi = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    t, f = np.meshgrid(theta, phi, indexing="ij")
    body = np.stack([np.sin(t) * np.cos(f), np.sin(t) * np.sin(f), np.cos(t)], -1).reshape(-1, 3)
    vertices = np.concatenate([[[0, 0, 1]], body, [[0, 0, -1]]]) * radius
    n = len(theta)
    faces = [_fan(0, 1 + np.arange(segments), flip=True), 1 + _grid_faces(n, segments, closed=True)]
    faces.append(_fan(len(vertices) - 1, 1 + (n - 1) * segments + np.arange(segments)))
    return vertices, np.concatenate(faces)


@dataclass(frozen=True)
class HeadGeometry:
    """The neutral head and the fields that drive it (all arrays per vertex unless noted)."""

    vertices: np.ndarray  # (V, 3) rest positions
    faces: np.ndarray  # (F, 3) int32
    colors: np.ndarray  # (V, 3) float32 sRGB
    parts: dict[str, slice]
    jaw: np.ndarray  # (V,) how much of jawOpen's rotation a vertex follows
    lip_close: np.ndarray  # (V,) how much of that rotation mouthClose/mouthPress take back
    upper: np.ndarray  # (V,) 1 on the upper lip side of the mouth line, 0 below
    lip: np.ndarray  # (V,) 1 on the lips, fading to 0 a few mm into the skin
    lip_param: np.ndarray  # (V,) 0 at the inner lip contour, 1 at the vermilion border, >1 skin, <0 bag
    vermilion: np.ndarray  # (V, 3) outer-minus-inner lip contour at the vertex's azimuth
    inner_contour: np.ndarray  # (AZIMUTHS,) vertex ids of the inner lip contour, from the left corner
    outer_contour: np.ndarray  # (AZIMUTHS,) vertex ids of the vermilion border
    landmarks: dict[str, np.ndarray] = field(default_factory=dict)
    lid_azimuth: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (LID_COLUMNS,)

    @property
    def n_vertices(self) -> int:
        return len(self.vertices)


def _mouth_frame() -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Axis from the ray centre through the mouth, and two unit vectors across it (left, up)."""
    mouth_front = np.array([0.0, MOUTH_Y, 0.10])
    direction = mouth_front - RAY_CENTER
    direction /= np.linalg.norm(direction)
    distance = cast_rays(RAY_CENTER, direction[None])[0]
    left = np.array([1.0, 0.0, 0.0])
    up = np.cross(direction, left)
    return direction, left, up, float(distance)


def _directions(axis, left, up, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Exponential map: angular offsets (a to the left, b up) from `axis` -> unit directions."""
    r = np.hypot(a, b)
    s = np.where(r > 1e-12, np.sin(r) / np.maximum(r, 1e-12), 1.0)
    return np.cos(r)[..., None] * axis + s[..., None] * (a[..., None] * left + b[..., None] * up)


@dataclass(frozen=True)
class _MouthGrid:
    """Skin rows around the mouth: lips (inner contour first), then skin out to the back pole."""

    points: np.ndarray  # (rows, AZIMUTHS, 3)
    directions: np.ndarray  # (rows, AZIMUTHS, 3) unit rays from RAY_CENTER
    lip_param: np.ndarray  # (rows, AZIMUTHS): 0 inner contour .. 1 vermilion border, then 2, 3, ...
    beyond: np.ndarray  # (rows, AZIMUTHS): about how many metres past the vermilion border
    phi: np.ndarray  # (AZIMUTHS,) azimuth around the mouth, 0 = the avatar's left corner, pi/2 = up


def _mouth_grid() -> _MouthGrid:
    axis, left, up, dist = _mouth_frame()
    phi = np.linspace(0.0, 2 * np.pi, AZIMUTHS, endpoint=False)
    sin_phi, cos_phi = np.sin(phi), np.cos(phi)
    # lips: elliptic loops (angular half-axes) from the closed inner contour to the vermilion border
    ax0 = MOUTH_HALF_WIDTH / dist
    ax1 = ax0 + 0.0012 / dist
    ay0 = 0.00001 / dist
    cupid = 1.0 - 0.16 * np.exp(-(((phi - np.pi / 2) / 0.10) ** 2))  # the dip of the cupid's bow
    ay1 = np.where(sin_phi >= 0, UPPER_LIP_HEIGHT * cupid, LOWER_LIP_HEIGHT) / dist
    lam = np.linspace(0.0, 1.0, LIP_LOOPS)[:, None]
    a_lip = (ax0 + lam * (ax1 - ax0)) * cos_phi
    b_lip = (ay0 + lam * (ay1 - ay0)) * sin_phi
    # skin: loops growing from the vermilion border to the back of the head, turning circular
    s = (np.arange(1, SKIN_LOOPS + 1) / SKIN_LOOPS)[:, None]
    a1, b1 = ax1 * cos_phi, ay1 * sin_phi
    r1, psi1 = np.hypot(a1, b1), np.arctan2(b1, a1)
    psi1 = np.where(psi1 < 0, psi1 + 2 * np.pi, psi1)
    psi = psi1 + (phi - psi1) * smoothstep(0.0, 0.3, s)
    rho = r1 + (np.pi - 0.002 - r1) * s**1.25
    a = np.concatenate([a_lip, rho * np.cos(psi)])
    b = np.concatenate([b_lip, rho * np.sin(psi)])

    directions = _directions(axis, left, up, a, b)
    radius = cast_rays(RAY_CENTER, directions.reshape(-1, 3)).reshape(a.shape)
    lip_param = np.concatenate([lam[:, 0], 1.0 + np.arange(1, SKIN_LOOPS + 1)])[:, None] * np.ones(AZIMUTHS)
    beyond = np.maximum(np.hypot(a, b) - r1, 0.0) * dist
    points = RAY_CENTER + directions * radius[..., None]
    return _MouthGrid(points, directions, lip_param, beyond, phi)


def _shape_lips_and_hair(grid: _MouthGrid) -> np.ndarray:
    """Push the lips forward (less at the corners) and the hair out; returns the hair weight."""
    profile = np.where(grid.lip_param <= 1.0, 0.45 + 0.55 * np.sin(np.pi * np.clip(grid.lip_param, 0, 1)) ** 0.7,
                       0.45 * np.exp(-((grid.beyond / 0.004) ** 2)))
    corner_fade = 1.0 - 0.75 * np.abs(np.cos(grid.phi)) ** 8
    grid.points[:] += (LIP_BULGE * profile * corner_fade)[..., None] * grid.directions

    x, y, z = grid.points[..., 0], grid.points[..., 1], grid.points[..., 2]
    hairline = 0.088 - 0.13 * smoothstep(0.05, -0.075, z)
    side = np.abs(x) > 0.05  # sideburns down to the top of the ears, then round behind them
    hairline = np.minimum(hairline, np.where(side, 0.088 - 0.045 * smoothstep(0.06, 0.03, z), 1.0))
    hairline = np.maximum(hairline, np.where(side, 0.055 * smoothstep(-0.045, -0.015, z), -1.0))
    hair = smoothstep(-0.004, 0.012, y - hairline) * (grid.lip_param > 8)
    grid.points[:] += (0.005 * smoothstep(0.0, 1.0, hair))[..., None] * grid.directions
    return hair


def _mouth_bag(inner: np.ndarray, phi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows from the inner lip contour back into the head, opening up inside; and its back point."""
    depth = np.array([0.0018, 0.004, 0.009, 0.017, 0.027, 0.037, 0.045])
    spread = np.array([0.0012, 0.003, 0.008, 0.013, 0.016, 0.015, 0.010])
    squeeze = np.array([0.99, 0.97, 0.94, 0.88, 0.78, 0.62, 0.42])
    up = np.tanh(8 * np.sin(phi))
    center = inner.mean(0)
    bag = np.empty((BAG_LOOPS, AZIMUTHS, 3))
    bag[..., 0] = center[0] + (inner[:, 0] - center[0]) * squeeze[:, None]
    bag[..., 1] = inner[:, 1] + spread[:, None] * up
    bag[..., 2] = inner[:, 2] - depth[:, None]
    return bag, center + (0.0, 0.0, -depth[-1] - 0.006)


def _skin(builder: _Builder) -> dict[str, np.ndarray]:
    """The skin part (bag rows, lip rows, skin rows, then the bag's back point and the back
    pole) and its per-vertex fields."""
    grid = _mouth_grid()
    hair = _shape_lips_and_hair(grid)
    bag, back = _mouth_bag(grid.points[0], grid.phi)
    rows = np.concatenate([bag[::-1], grid.points])  # deepest bag row first
    n_rows = len(rows)
    axis = _mouth_frame()[0]
    pole = RAY_CENTER - axis * cast_rays(RAY_CENTER, -axis[None])[0]
    vertices = np.concatenate([rows.reshape(-1, 3), [back], [pole]])
    faces = np.concatenate([
        _grid_faces(n_rows, AZIMUTHS, closed=True),
        _fan(len(vertices) - 2, np.arange(AZIMUTHS)),
        _fan(len(vertices) - 1, (n_rows - 1) * AZIMUTHS + np.arange(AZIMUTHS), flip=True),
    ])

    colors = np.empty((n_rows, AZIMUTHS, 3))
    colors[BAG_LOOPS:] = (1 - hair[..., None]) * np.array(SKIN) + hair[..., None] * np.array(HAIR)
    colors[BAG_LOOPS:BAG_LOOPS + LIP_LOOPS] = LIP
    colors[BAG_LOOPS - 1] = np.array(LIP) * 0.8  # the wet inner side of the lips
    deep = ((np.arange(BAG_LOOPS - 1)[::-1] + 1) / (BAG_LOOPS - 1))[:, None, None]
    colors[: BAG_LOOPS - 1] = (1 - deep) * np.array(MOUTH_INSIDE) + deep * np.array(THROAT)
    builder.add("skin", vertices, faces, np.concatenate([colors.reshape(-1, 3), [THROAT], [HAIR]]), RAY_CENTER)

    # fields: which side of the mouth line (sharp at the lips, soft out on the cheeks), how much
    # of the jaw rotation (none behind the jaw hinge or down the neck), how much "lip"
    no_bag = np.zeros((BAG_LOOPS, AZIMUTHS))
    beyond = np.concatenate([no_bag, grid.beyond])
    param = np.concatenate([-np.arange(BAG_LOOPS, 0, -1)[:, None] + no_bag, grid.lip_param])
    sharpness = 2.5 + 9.5 * np.exp(-beyond / 0.012)
    upper = 0.5 + 0.5 * np.tanh(sharpness * np.sin(grid.phi)) / np.tanh(sharpness)
    jaw = (1.0 - upper) * smoothstep(JAW_PIVOT[2] - 0.005, JAW_PIVOT[2] + 0.035, rows[..., 2])
    jaw *= 1.0 - smoothstep(-0.08, -0.13, rows[..., 1])
    lip = np.where(param <= 1.0, 1.0, np.exp(-((beyond / 0.006) ** 2)))
    vermilion = grid.points[LIP_LOOPS - 1] - grid.points[0]
    return {  # the two extra vertices: the bag's back point, the back pole
        "upper": np.concatenate([upper.ravel(), [0.5, 0.5]]),
        "jaw": np.concatenate([jaw.ravel(), [0.5, 0.0]]),
        "lip": np.concatenate([lip.ravel(), [1.0, 0.0]]),
        "lip_param": np.concatenate([param.ravel(), [-BAG_LOOPS - 1, 1e3]]),
        "vermilion": np.concatenate([np.tile(vermilion, (n_rows, 1)), np.zeros((2, 3))]),
        "inner_contour": BAG_LOOPS * AZIMUTHS + np.arange(AZIMUTHS),
        "outer_contour": (BAG_LOOPS + LIP_LOOPS - 1) * AZIMUTHS + np.arange(AZIMUTHS),
        "mouth_center": grid.points[0].mean(0),
    }


def surface_z(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Height (z) of the front of the skin at head-frame (x, y), by casting rays along -z."""
    origin = np.stack([x, y, np.zeros_like(x)], -1)
    directions = np.broadcast_to([0.0, 0.0, 1.0], origin.shape)
    return cast_rays(origin, directions, 0.0, 0.2)


def _brow(builder: _Builder, side: int) -> None:
    """A dark strip following the brow ridge, inner end thick, outer end thin."""
    u = np.linspace(0.0, 1.0, 16)
    x = side * (0.011 + 0.046 * u)
    y = 0.066 + 0.0085 * np.sin(np.pi * np.clip(0.2 + 0.8 * u, 0, 1) ** 0.9) - 0.004 * u
    z = surface_z(x, y)
    half_height = 0.0034 * (1 - u) + 0.0017 * u
    tangent = np.gradient(np.stack([x, y, z], -1), axis=0)
    tangent /= np.linalg.norm(tangent, axis=1, keepdims=True)
    radial = np.stack([x, y - 0.02, z + 0.02], -1)  # roughly the skin normal on the brow ridge
    normal = 0.7 * np.array([0.0, 0.0, 1.0]) + 0.3 * radial / np.linalg.norm(radial, axis=1, keepdims=True)
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    vertical = np.cross(normal, tangent) * side
    base = np.stack([x, y, z], -1) + normal * 0.0006
    corners = [(-1, -0.2), (1, -0.2), (1, 1.0), (-1, 1.0)]  # (vertical, outward) in half-sizes
    ring = np.stack([base + vertical * (v * half_height)[:, None] + normal * (o * 0.0016) for v, o in corners], 1)
    vertices = ring.reshape(-1, 3)
    faces = _grid_faces(len(u), 4, closed=True)
    n = len(vertices)
    caps = np.array([[0, 1, 2], [0, 2, 3], [n - 4, n - 2, n - 3], [n - 4, n - 1, n - 2]])
    faces = np.concatenate([faces, caps])
    builder.add("brow_left" if side > 0 else "brow_right", vertices, faces, BROW)


def _ear(builder: _Builder, side: int) -> None:
    vertices, faces = _polar_sphere(np.linspace(0, np.pi, 12), 16, 1.0)
    tilt = np.radians(12.0)
    rot = np.array([[1, 0, 0], [0, np.cos(tilt), -np.sin(tilt)], [0, np.sin(tilt), np.cos(tilt)]])
    # pole along x (outwards), flattened
    vertices = vertices[:, [2, 0, 1]] * (side * 0.0085, 0.028, 0.017)
    vertices = vertices @ rot.T + (side * 0.077, 0.030, -0.008)
    builder.add("ear_left" if side > 0 else "ear_right", vertices, faces, EAR)


def _teeth(builder: _Builder, center: np.ndarray, lower: bool) -> None:
    """A row of teeth as a thin curved band behind the lips."""
    angle = np.linspace(-np.radians(58), np.radians(58), 17)
    arc_radius = 0.029
    height = 0.0095
    front_z = center[2] - (0.0095 if lower else 0.0072)
    sign = -1.0 if lower else 1.0
    edge_y = center[1] - (0.0004 if lower else 0.0012)
    xs = arc_radius * np.sin(angle)
    zs = front_z + arc_radius * (np.cos(angle) - 1.0)
    rows = []
    for dy, inset in ((0.0, 0.0), (sign * height, 0.0), (sign * height, 0.0025), (0.0, 0.0025)):
        scale = (arc_radius - inset) / arc_radius
        z = front_z - arc_radius + (zs - front_z + arc_radius) * scale
        rows.append(np.stack([xs * scale, np.full_like(xs, edge_y + dy), z], -1))
    ring = np.stack(rows, 1)  # (columns, 4, 3)
    vertices = ring.reshape(-1, 3)
    faces = _grid_faces(len(angle), 4, closed=True)
    builder.add("teeth_lower" if lower else "teeth_upper", vertices, faces, TEETH)


def _tongue(builder: _Builder, center: np.ndarray) -> None:
    vertices, faces = _polar_sphere(np.linspace(0, np.pi, 10), 16, 1.0)
    vertices = vertices * (0.017, 0.0065, 0.024) + (0.0, center[1] - 0.0065, center[2] - 0.034)
    builder.add("tongue", vertices, faces, TONGUE)


def eyeball_mesh() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A unit-free eyeball around +z (its gaze): vertices (radius EYE_RADIUS), faces, colours.
    Rings are doubled at the pupil and iris edges so the colours change sharply."""
    deg = np.radians
    rings = np.array([0, 6, 13, 13, 20, 27, 31, 31, 34, 34, 42, 60, 80, 100, 130, 155, 180], float)
    ring_colors = [PUPIL, PUPIL, PUPIL, IRIS, IRIS, IRIS, IRIS, LIMBUS, LIMBUS, SCLERA] + [SCLERA] * 7
    vertices, faces = _polar_sphere(deg(rings), 24, EYE_RADIUS)
    colors = np.concatenate([[ring_colors[0]], np.repeat(ring_colors[1:-1], 24, axis=0), [ring_colors[-1]]])
    return vertices, faces, np.asarray(colors, np.float32)


def lid_edge_profile(opening: np.ndarray, azimuth: np.ndarray, canthus: np.ndarray) -> np.ndarray:
    """Lid edge elevation (radians) across the eye: `opening` at the middle, meeting the other
    lid at the corners (`canthus` elevation). opening: (...,), azimuth/canthus: (C,) -> (..., C)."""
    shape = np.cos(0.5 * np.pi * np.clip(np.abs(azimuth) / CANTHUS_AZIMUTH, 0.0, 1.0)) ** 0.6
    return canthus + (np.asarray(opening)[..., None] - canthus) * shape


def eyelid_vertices(edge: np.ndarray, eye_center: np.ndarray, upper: bool) -> np.ndarray:
    """Lid shell vertices from edge elevations (..., LID_COLUMNS): a margin row on the eyeball,
    the edge row, then rows sweeping over the eyeball to its far side. -> (..., rows*cols, 3)."""
    azimuth = lid_azimuths()
    radius = UPPER_LID_RADIUS if upper else LOWER_LID_RADIUS
    far = np.radians(100.0) * (1 if upper else -1)
    frac = LID_ROW_FRACTIONS
    elevation = edge[..., None, :] + (far - edge[..., None, :]) * frac[:, None]  # (..., rows, cols)
    elevation = np.concatenate([edge[..., None, :], elevation], axis=-2)
    radii = np.concatenate([[EYE_RADIUS * 1.01], np.full(LID_ROWS, radius)])[:, None]
    ce, se = np.cos(elevation), np.sin(elevation)
    sa, ca = np.sin(azimuth), np.cos(azimuth)
    out = np.stack([radii * ce * sa, radii * se, radii * ce * ca], -1) + eye_center
    return out.reshape(*edge.shape[:-1], -1, 3)


def lid_azimuths() -> np.ndarray:
    return np.linspace(-LID_AZIMUTH, LID_AZIMUTH, LID_COLUMNS)


def canthus_elevation(side: int) -> np.ndarray:
    """Elevation of the lid corners: the outer corner sits a little higher than the inner one."""
    outward = side * lid_azimuths() / LID_AZIMUTH
    return np.radians(-2.0 + 3.5 * outward)


NEUTRAL_UPPER_LID = np.radians(36.0)
NEUTRAL_LOWER_LID = np.radians(-27.0)


def _eyelids(builder: _Builder, side: int) -> None:
    center = EYE_CENTER * (side, 1, 1)
    canthus = canthus_elevation(side)
    azimuth = lid_azimuths()
    rows = LID_ROWS + 1
    for upper in (True, False):
        edge = lid_edge_profile(NEUTRAL_UPPER_LID if upper else NEUTRAL_LOWER_LID, azimuth, canthus)
        vertices = eyelid_vertices(edge, center, upper)
        faces = _grid_faces(rows, LID_COLUMNS, closed=False)
        row_color = np.array([LASH, LASH] + [LID] * (rows - 2), np.float32)
        if not upper:
            row_color[0] = np.array(LID) * 0.7
            row_color[1] = np.array(LASH) * 0.5 + np.array(LID) * 0.5
        colors = np.repeat(row_color, LID_COLUMNS, axis=0)
        name = f"lid_{'upper' if upper else 'lower'}_{'left' if side > 0 else 'right'}"
        builder.add(name, vertices, faces, colors, center)


def coarse_subset(g: HeadGeometry, step: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """A lighter head for small on-screen sizes: the skin keeps every `step`-th azimuth and skin
    loop (all lip and mouth-bag loops, so the lip keypoints stay), every other part is whole.
    -> (ids of the kept vertices in the full head, faces indexing the kept vertices)."""
    if AZIMUTHS % (step * CONTOUR_POINTS):
        raise ValueError(f"step {step} would drop lip keypoints")
    skin = g.parts["skin"]
    n_rows = BAG_LOOPS + LIP_LOOPS + SKIN_LOOPS
    skin_rows = np.arange(BAG_LOOPS + LIP_LOOPS, n_rows)
    kept_skin = skin_rows[(skin_rows - BAG_LOOPS - LIP_LOOPS + 1) % step == 0]
    rows = np.concatenate([np.arange(BAG_LOOPS + LIP_LOOPS), kept_skin])
    if rows[-1] != n_rows - 1:
        rows = np.append(rows, n_rows - 1)
    columns = np.arange(0, AZIMUTHS, step)
    grid = (rows[:, None] * AZIMUTHS + columns).ravel()
    ids = np.concatenate([grid, [skin.stop - 2, skin.stop - 1]])  # + the bag's back point, the pole
    n, cols = len(ids), len(columns)
    faces = np.concatenate([
        _grid_faces(len(rows), cols, closed=True),
        _fan(n - 2, np.arange(cols)),
        _fan(n - 1, (len(rows) - 1) * cols + np.arange(cols), flip=True),
    ])
    faces = _orient_outward(g.vertices[ids], faces, RAY_CENTER)
    others = g.faces[g.faces.min(axis=1) >= skin.stop]  # skin comes first
    ids = np.concatenate([ids, np.arange(skin.stop, g.n_vertices)])
    return ids, np.concatenate([faces, others - skin.stop + n]).astype(np.int32)


@lru_cache(maxsize=1)
def head_geometry() -> HeadGeometry:
    """The neutral head (built once, about a tenth of a second)."""
    builder = _Builder()
    skin = _skin(builder)
    for side in (1, -1):
        _brow(builder, side)
    for side in (1, -1):
        _ear(builder, side)
    mouth_center = skin["mouth_center"]
    _teeth(builder, mouth_center, lower=False)
    _teeth(builder, mouth_center, lower=True)
    _tongue(builder, mouth_center)
    eye_v, eye_f, eye_c = eyeball_mesh()
    for side in (1, -1):
        builder.add("eye_left" if side > 0 else "eye_right", eye_v + EYE_CENTER * (side, 1, 1), eye_f, eye_c)
    for side in (1, -1):
        _eyelids(builder, side)

    n = builder.count
    skin_part = builder.parts["skin"]

    def per_vertex(name: str, default: float, overrides: dict[str, float]) -> np.ndarray:
        out = np.full(n, default)
        out[skin_part] = skin[name]
        for part, value in overrides.items():
            out[builder.parts[part]] = value
        return out

    jaw = per_vertex("jaw", 0.0, {"teeth_lower": 1.0, "tongue": 1.0})
    upper = per_vertex("upper", 0.5, {"teeth_upper": 1.0, "teeth_lower": 0.0, "tongue": 0.0})
    lip = per_vertex("lip", 0.0, {})
    lip_param = per_vertex("lip_param", 1e3, {})
    vermilion = np.zeros((n, 3))
    vermilion[skin_part] = skin["vermilion"]
    vertices = np.concatenate(builder.vertices)
    inner, outer = skin["inner_contour"], skin["outer_contour"]
    quarter = AZIMUTHS // 4
    landmarks = {
        "mouth_center": mouth_center,
        "mouth_corner_left": vertices[inner[0]],
        "mouth_corner_right": vertices[inner[2 * quarter]],
        "upper_lip_mid": vertices[inner[quarter]],
        "lower_lip_mid": vertices[inner[3 * quarter]],
        "outer_upper_lip_mid": vertices[outer[quarter]],
        "outer_lower_lip_mid": vertices[outer[3 * quarter]],
        "eye_left": EYE_CENTER.copy(),
        "eye_right": EYE_CENTER * (-1, 1, 1),
        "jaw_pivot": JAW_PIVOT.copy(),
    }
    return HeadGeometry(
        vertices=vertices,
        faces=np.concatenate(builder.faces).astype(np.int32),
        colors=np.concatenate(builder.colors).astype(np.float32),
        parts=dict(builder.parts),
        jaw=jaw,
        lip_close=jaw * lip,
        upper=upper,
        lip=lip,
        lip_param=lip_param,
        vermilion=vermilion,
        inner_contour=inner,
        outer_contour=outer,
        landmarks=landmarks,
        lid_azimuth=lid_azimuths(),
    )
