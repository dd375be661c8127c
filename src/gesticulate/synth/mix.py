"""Two close-talk microphones: each person's speech at their own level, a little of the other
person's voice leaking in (delayed, muffled), and a quiet room-noise floor on both channels."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import uniform_filter1d

from gesticulate.audio.noise import room_noise
from gesticulate.data.layout import SAMPLE_RATE
from gesticulate.synth.conversation import Placed
from gesticulate.synth.phones import SILENCE

LINE_LEVEL_JITTER_DB = 2.0  # line-to-line loudness variation of one person
BACKCHANNEL_DB = -3.0  # backchannels are said more quietly
CROSSTALK_DB = (-30.0, -24.0)  # the other person in your microphone, re your own level
CROSSTALK_DELAY = (0.001, 0.004)  # s: the extra distance to the other microphone
CROSSTALK_MUFFLE = 5  # samples of box filter: the leaked voice is duller (first null near 10 kHz)
PEAK = 0.99


@dataclass
class Mix:
    audio: np.ndarray  # (n, 2) float32, channel 0 self, 1 partner
    clean: np.ndarray  # (2, n) float32, each person's own speech alone (what the motion follows)


def _db(x: float) -> float:
    return float(10.0 ** (x / 20.0))


def _active_rms(p: Placed) -> float:
    mask = np.zeros(len(p.utt.audio), bool)
    for ph in p.utt.phones:
        if ph.label != SILENCE:
            mask[int(ph.start * SAMPLE_RATE):int(ph.end * SAMPLE_RATE)] = True
    x = p.utt.audio[mask] if mask.any() else p.utt.audio
    return float(np.sqrt(np.mean(np.square(x, dtype=np.float64)))) if len(x) else 0.0


def mix(placed: list[Placed], n_samples: int, levels_db: tuple[float, float], rng: np.random.Generator) -> Mix:
    """Render the scene's lines into a (n_samples, 2) recording."""
    clean = np.zeros((2, n_samples), np.float64)
    for p in placed:
        rms = _active_rms(p)
        if rms <= 0:
            continue
        level = levels_db[p.speaker] + rng.uniform(-LINE_LEVEL_JITTER_DB, LINE_LEVEL_JITTER_DB)
        level += BACKCHANNEL_DB if p.act == "backchannel" else 0.0
        a = int(round(p.start * SAMPLE_RATE))
        x = p.utt.audio[: max(0, n_samples - a)] * (_db(level) / rms)
        clean[p.speaker, a:a + len(x)] += x
    out = clean.copy()
    for ch in (0, 1):
        other = clean[1 - ch]
        delay = int(rng.uniform(*CROSSTALK_DELAY) * SAMPLE_RATE)
        leak = uniform_filter1d(np.concatenate([np.zeros(delay), other[: n_samples - delay]]), CROSSTALK_MUFFLE)
        out[ch] += _db(rng.uniform(*CROSSTALK_DB)) * leak
        out[ch] += room_noise(n_samples, rng)
    peak = np.abs(out).max()
    if peak > PEAK:
        out *= PEAK / peak
        clean *= PEAK / peak
    return Mix(out.T.astype(np.float32), clean.astype(np.float32))
