"""The quiet room-noise floor of a close-talk microphone: the corpus mixes it under every recording, and a
stream's guide hears it as the silence before a conversation (Pipeline's guide_preroll)."""

from __future__ import annotations

import numpy as np
from scipy.ndimage import gaussian_filter1d

NOISE_DB = (-66.0, -58.0)  # dBFS RMS of the noise floor
NOISE_COLOUR = 3.0  # samples of Gaussian smoothing: room noise is mostly low frequency


def room_noise(n_samples: int, rng: np.random.Generator, level_db: float | None = None) -> np.ndarray:
    """(n_samples,) float64 room noise at `level_db` dBFS RMS (None: a level drawn from NOISE_DB)."""
    noise = gaussian_filter1d(rng.standard_normal(n_samples), NOISE_COLOUR)
    level = rng.uniform(*NOISE_DB) if level_db is None else level_db
    return noise * (10.0 ** (level / 20.0) / max(np.std(noise), 1e-12))
