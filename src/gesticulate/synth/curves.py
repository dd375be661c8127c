"""Smooth curves for animation: eased keyframes, bumps and slow noise; nothing here jumps."""

from __future__ import annotations

import numpy as np
from scipy.ndimage import gaussian_filter1d


def min_jerk(u: np.ndarray) -> np.ndarray:
    """The minimum-jerk ease 0 -> 1 (zero velocity and acceleration at both ends), human reaching."""
    u = np.clip(u, 0.0, 1.0)
    return u * u * u * (10.0 + u * (-15.0 + 6.0 * u))


def keyframes(times: np.ndarray, values: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Values (K, D) at sorted key times (K,), eased between keys, held outside: (len(t), D)."""
    times = np.asarray(times, np.float64)
    values = np.asarray(values, np.float64)
    if len(times) == 1:
        return np.repeat(values[:1], len(t), axis=0)
    k = np.clip(np.searchsorted(times, t, side="right") - 1, 0, len(times) - 2)
    span = np.maximum(times[k + 1] - times[k], 1e-9)
    w = min_jerk((t - times[k]) / span)[:, None]
    return values[k] * (1.0 - w) + values[k + 1] * w


def bump(t: np.ndarray, start: float, attack: float, hold: float, release: float) -> np.ndarray:
    """0 -> 1 over `attack`, held for `hold`, back to 0 over `release` (seconds), eased."""
    rise = min_jerk((t - start) / max(attack, 1e-6))
    fall = 1.0 - min_jerk((t - start - attack - hold) / max(release, 1e-6))
    return np.minimum(rise, fall)


def slow_noise(rng: np.random.Generator, n: int, smoothness: float, dims: int = 1) -> np.ndarray:
    """(n, dims) smooth random signal with unit standard deviation; `smoothness` in frames."""
    pad = int(4 * smoothness) + 1
    x = gaussian_filter1d(rng.standard_normal((n + 2 * pad, dims)), smoothness, axis=0, mode="wrap")[pad:pad + n]
    return x / (x.std(axis=0, keepdims=True) + 1e-12)


def active_window(t: np.ndarray, start: float, end: float) -> slice:
    """Indices of `t` (sorted) within [start, end)."""
    return slice(int(np.searchsorted(t, start)), int(np.searchsorted(t, end)))
