"""Triangle meshes as the renderer sees them, and their smooth vertex normals."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import sparse


@dataclass
class Mesh:
    """One drawable mesh in world coordinates (metres).

    `key` names the topology and colours: meshes with the same key share GPU buffers from frame
    to frame, so only positions and normals travel each frame. Faces and colours are uploaded
    when a key is first drawn (or its vertex or face count changes): use a new key when they
    change. Colours are sRGB in [0, 1].
    """

    key: str
    vertices: np.ndarray  # (V, 3) float32
    faces: np.ndarray  # (F, 3) int32
    colors: np.ndarray  # (V, 3) float32
    normals: np.ndarray | None = None  # (V, 3), computed by the renderer when None
    cull_back: bool = True  # triangles wind counter-clockwise seen from outside


class NormalEstimator:
    """Area-weighted vertex normals for a fixed topology, via one sparse (V, F) product."""

    def __init__(self, faces: np.ndarray, n_vertices: int) -> None:
        faces = np.asarray(faces, np.int64)
        self._faces = faces
        rows = faces.ravel()
        cols = np.repeat(np.arange(len(faces)), 3)
        self._incidence = sparse.csr_matrix(
            (np.ones(len(rows), np.float32), (rows, cols)), shape=(n_vertices, len(faces))
        )

    def __call__(self, vertices: np.ndarray) -> np.ndarray:
        v = np.asarray(vertices, np.float32)
        a, b, c = v[self._faces[:, 0]], v[self._faces[:, 1]], v[self._faces[:, 2]]
        face_normals = np.cross(b - a, c - a)  # length = twice the area: area weighting for free
        normals = self._incidence @ face_normals
        length = np.linalg.norm(normals, axis=1, keepdims=True)
        return (normals / np.maximum(length, 1e-12)).astype(np.float32)


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Smooth normals of one mesh (for one-off use; the renderer caches an estimator per key)."""
    return NormalEstimator(faces, len(vertices))(vertices)


def transform_points(transform: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Apply a (4, 4) rigid transform to (..., 3) points."""
    return points @ transform[:3, :3].T + transform[:3, 3]
