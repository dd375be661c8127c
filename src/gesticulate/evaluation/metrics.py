"""The paper's Table 1 metrics (section 5.1; defined as in the official eval script) on raw motion.

Motion sets are arrays (S, N, T, D): S samples generated from the same audio, N clips, T frames,
D dims, in de-normalised space. Ground truth is (N, T, D) or (S', N, T, D) for several takes.
Frames holding NaN (a face the capture lost) count for nothing in any measure.
"""

from __future__ import annotations

import warnings

import numpy as np
from scipy import linalg

DIV_G_PAIRS = 10_000


def as_samples(x: np.ndarray) -> np.ndarray:
    """(N, T, D) -> (1, N, T, D); (S, N, T, D) unchanged."""
    x = np.asarray(x, dtype=np.float64)
    if x.ndim == 3:
        return x[None]
    if x.ndim != 4:
        raise ValueError(f"motion sets are (samples, clips, frames, dims) or (clips, frames, dims), got {x.shape}")
    return x


def _finite_rows(rows: np.ndarray) -> np.ndarray:
    return rows[np.isfinite(rows).all(-1)]


def static_features(x: np.ndarray) -> np.ndarray:
    """Every frame's pose/expression as one row."""
    x = as_samples(x)
    return _finite_rows(x.reshape(-1, x.shape[-1]))


def kinetic_features(x: np.ndarray) -> np.ndarray:
    """Every frame's velocity x[t+1] - x[t] as one row (where both frames are there)."""
    x = as_samples(x)
    return _finite_rows(np.diff(x, axis=2).reshape(-1, x.shape[-1]))


def frechet_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Frechet distance between Gaussians fitted to two sets of rows (n, D)."""
    mu1, mu2 = a.mean(0), b.mean(0)
    s1, s2 = np.atleast_2d(np.cov(a, rowvar=False)), np.atleast_2d(np.cov(b, rowvar=False))
    with warnings.catch_warnings():
        # dims that never move (a fixed translation axis) make the covariances singular and scipy
        # warns; its root is still exact to ~1e-15 then, so the root itself is checked instead
        warnings.simplefilter("ignore", linalg.LinAlgWarning)
        covmean = linalg.sqrtm(s1 @ s2)
    if not _is_square_root(covmean, s1 @ s2):
        eps = np.eye(len(s1)) * 1e-6
        covmean = linalg.sqrtm((s1 + eps) @ (s2 + eps))
    if np.iscomplexobj(covmean):
        if not np.allclose(np.diagonal(covmean).imag, 0, atol=1e-3):
            raise ValueError(f"imaginary component {np.abs(covmean.imag).max():.3g} in the Frechet distance")
        covmean = covmean.real
    return float(np.sum((mu1 - mu2) ** 2) + np.trace(s1) + np.trace(s2) - 2 * np.trace(covmean))


def _is_square_root(root: np.ndarray, m: np.ndarray, rtol: float = 1e-6) -> bool:
    return bool(np.isfinite(root).all() and np.linalg.norm(root @ root - m) <= rtol * max(np.linalg.norm(m), 1e-300))


def fd_g(gt: np.ndarray, pred: np.ndarray) -> float:
    """FD of static poses/expressions."""
    return frechet_distance(static_features(gt), static_features(pred))


def fd_k(gt: np.ndarray, pred: np.ndarray) -> float:
    """FD of velocities."""
    return frechet_distance(kinetic_features(gt), kinetic_features(pred))


def div_g(x: np.ndarray, pairs: int = DIV_G_PAIRS, seed: int = 0) -> float:
    """Mean L2 distance between random pairs of static rows (two draws without replacement)."""
    rows = static_features(x)
    n = min(pairs, len(rows))
    rng = np.random.default_rng(seed)
    i, j = rng.choice(len(rows), n, replace=False), rng.choice(len(rows), n, replace=False)
    return float(np.linalg.norm(rows[i] - rows[j], axis=-1).mean())


def div_k(x: np.ndarray) -> float:
    """Variance over time of every (sample, clip, dim) sequence, averaged: the amount of motion."""
    return float(np.nanmean(_nanvar(as_samples(x), axis=2)))


def div_sample(x: np.ndarray) -> float:
    """Variance across samples of the same audio at every (clip, frame, dim), averaged."""
    x = as_samples(x)
    if len(x) < 2:
        raise ValueError("Div_sample needs at least two samples of the same audio")
    return float(np.nanmean(_nanvar(x, axis=0)))


def _nanvar(x: np.ndarray, axis: int) -> np.ndarray:
    """Variance over the finite entries (NaN where there are none, without numpy's warning)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        return np.nanvar(x, axis=axis)


def table1(gt: np.ndarray, pred: np.ndarray, seed: int = 0) -> dict[str, float]:
    """All Table 1 columns for one method; Div_sample only when pred holds several samples."""
    pred = as_samples(pred)
    row = {"FD_g": fd_g(gt, pred), "FD_k": fd_k(gt, pred), "Div_g": div_g(pred, seed=seed), "Div_k": div_k(pred)}
    row["Div_sample"] = div_sample(pred) if len(pred) > 1 else float("nan")
    return row
