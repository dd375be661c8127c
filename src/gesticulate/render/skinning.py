"""Fast linear-blend skinning of the mannequin for video rendering.

`rig.pose.skin` gathers four 4x4 transforms per vertex (about 40 ms a frame); blending the
per-joint 3x4 matrices through a sparse (V, J) weight matrix first, in float32, gives the same
vertices (within 1e-5 m) in about a millisecond, which is what makes rendering long clips on a CPU
practical.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy import sparse

from gesticulate.render.mesh import vertex_normals
from gesticulate.rig import pose as rig_pose
from gesticulate.rig.mannequin_internals import MannequinChanged, bound_skin
from gesticulate.rig.skeleton import mannequin


class Skinner:
    """Skins pose vectors to mannequin vertices; falls back to `rig.pose.skin` if the
    mannequin's bound skin is not reachable (it is private to mannequin-x)."""

    def __init__(self) -> None:
        model = mannequin()
        try:
            skin = bound_skin()
        except MannequinChanged:
            self._weights = None
            return
        rest, bind, joints, weights = skin.rest_vertices, skin.bind_positions, skin.joint_indices, skin.weights
        n_vertices, n_influences = joints.shape
        rows = np.repeat(np.arange(n_vertices), n_influences)
        self._weights = sparse.csr_matrix(
            (weights.ravel().astype(np.float32), (rows, joints.ravel())), shape=(n_vertices, len(bind))
        )
        self._rest = np.asarray(rest, np.float32)
        self._bind = bind
        self._rest_normals = vertex_normals(rest, np.asarray(model.faces)).astype(np.float32)

    @property
    def fast(self) -> bool:
        return self._weights is not None

    def __call__(self, body: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pose vectors (..., 315) -> (vertices (..., V, 3) float32, joint transforms (..., 54, 4, 4))."""
        vertices, _, transforms = self.skin(body, normals=False)
        return vertices, transforms

    def skin(self, body: np.ndarray, normals: bool = True) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
        """Pose vectors (..., 315) -> (vertices (..., V, 3) float32, normals (..., V, 3) float32 or
        None, joint transforms (..., 54, 4, 4)). Normals are the rest normals turned by each
        vertex's blended rotation (the usual skinning approximation; much cheaper than
        recomputing them from the triangles)."""
        transforms = rig_pose.forward_kinematics(body)
        if self._weights is None:
            vertices = rig_pose.skin(body).astype(np.float32)
            n = None
            if normals:
                faces = np.asarray(mannequin().faces)
                flat = vertices.reshape(-1, *vertices.shape[-2:])
                n = np.stack([vertex_normals(v, faces) for v in flat]).reshape(vertices.shape)
            return vertices, n, transforms
        lead = transforms.shape[:-3]
        rotation = transforms[..., :3, :3]
        translation = transforms[..., :3, 3] - np.einsum("...jab,jb->...ja", rotation, self._bind)
        per_joint = np.concatenate([rotation, translation[..., None]], axis=-1)  # (..., J, 3, 4)
        per_joint = np.moveaxis(per_joint.reshape(-1, per_joint.shape[-3], 12), 0, 1).astype(np.float32)  # (J, N, 12)
        blended = (self._weights @ per_joint.reshape(per_joint.shape[0], -1)).reshape(-1, per_joint.shape[1], 12)
        blended = np.ascontiguousarray(blended.transpose(1, 2, 0))  # (N, 12, V): each vertex's [R | t], row-major
        vertices = _turn(blended, self._rest, translate=True)
        vertices = vertices.reshape(*lead, -1, 3)
        if not normals:
            return vertices, None, transforms
        turned = _turn(blended, self._rest_normals)
        turned /= np.maximum(np.linalg.norm(turned, axis=-1, keepdims=True), 1e-12)
        return vertices, turned.reshape(*lead, -1, 3), transforms


def _turn(blended: np.ndarray, points: np.ndarray, translate: bool = False) -> np.ndarray:
    """(N, V, 3) = each vertex's blended rotation applied to its point (V, 3) (+ its translation), from
    blended (N, 12, V) rows R00 R01 R02 t0 R10 ...: nine float32 multiply-adds over all vertices at once
    (einsum's small-matrix loop took most of a frame)."""
    x, y, z = points[:, 0], points[:, 1], points[:, 2]
    out = np.empty((blended.shape[0], blended.shape[2], 3), np.float32)
    for i in range(3):
        r = blended[:, 4 * i : 4 * i + 4]
        out[..., i] = r[:, 0] * x + r[:, 1] * y + r[:, 2] * z + (r[:, 3] if translate else 0.0)
    return out


@lru_cache(maxsize=1)
def skinner() -> Skinner:
    return Skinner()
