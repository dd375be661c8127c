"""Rotation conversions: axis-angle, matrices, the continuous 6D representation, Euler angles.

Models learn in 6D (Zhou et al. 2019: the first two columns of the rotation matrix), which is
continuous, unlike axis-angle or Euler; exporters convert back.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

EULER_ORDER = "XYZ"  # intrinsic X then Y then Z, the convention of the official corpus' root


def axis_angle_to_matrix(aa: np.ndarray) -> np.ndarray:
    """(..., 3) axis-angle -> (..., 3, 3)."""
    aa = np.asarray(aa, dtype=np.float64)
    return Rotation.from_rotvec(aa.reshape(-1, 3)).as_matrix().reshape(*aa.shape[:-1], 3, 3)


def matrix_to_axis_angle(m: np.ndarray) -> np.ndarray:
    """(..., 3, 3) -> (..., 3) axis-angle with angle in [0, pi]."""
    m = np.asarray(m, dtype=np.float64)
    return Rotation.from_matrix(m.reshape(-1, 3, 3)).as_rotvec().reshape(*m.shape[:-2], 3)


def matrix_to_6d(m: np.ndarray) -> np.ndarray:
    """(..., 3, 3) -> (..., 6): the first two columns, column after column."""
    m = np.asarray(m)
    return np.concatenate([m[..., :, 0], m[..., :, 1]], axis=-1)


def sixd_to_matrix(d6: np.ndarray) -> np.ndarray:
    """(..., 6) -> (..., 3, 3) by Gram-Schmidt, so any 6-vector a network emits is a rotation."""
    d6 = np.asarray(d6, dtype=np.float64)
    a1, a2 = d6[..., :3], d6[..., 3:]
    b1 = a1 / np.maximum(np.linalg.norm(a1, axis=-1, keepdims=True), 1e-8)
    a2 = a2 - np.sum(b1 * a2, axis=-1, keepdims=True) * b1
    b2 = a2 / np.maximum(np.linalg.norm(a2, axis=-1, keepdims=True), 1e-8)
    b3 = np.cross(b1, b2)
    return np.stack([b1, b2, b3], axis=-1)


def axis_angle_to_6d(aa: np.ndarray) -> np.ndarray:
    return matrix_to_6d(axis_angle_to_matrix(aa))


def sixd_to_axis_angle(d6: np.ndarray) -> np.ndarray:
    return matrix_to_axis_angle(sixd_to_matrix(d6))


def matrix_to_euler(m: np.ndarray, order: str = EULER_ORDER, degrees: bool = False) -> np.ndarray:
    """(..., 3, 3) -> (..., 3) intrinsic Euler angles in `order` (upper case = intrinsic)."""
    m = np.asarray(m, dtype=np.float64)
    return Rotation.from_matrix(m.reshape(-1, 3, 3)).as_euler(order, degrees=degrees).reshape(*m.shape[:-2], 3)


def euler_to_matrix(e: np.ndarray, order: str = EULER_ORDER, degrees: bool = False) -> np.ndarray:
    e = np.asarray(e, dtype=np.float64)
    return Rotation.from_euler(order, e.reshape(-1, 3), degrees=degrees).as_matrix().reshape(*e.shape[:-1], 3, 3)
