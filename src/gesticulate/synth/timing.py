"""What the self's speech looks like frame by frame: when they talk, how loud, which syllables
carry the stress (where beat gestures, nods and brow raises land).

Stress is measured, not guessed from text: a vowel is prominent when it is louder and longer than
the vowels around it in its line (that is what listeners hear as stress); lexical stress, where
the engine reports it (piper), adds to it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.ndimage import uniform_filter1d

from gesticulate.analysis import frame_rms
from gesticulate.synth.conversation import Placed
from gesticulate.synth.phones import SILENCE
from gesticulate.timebase import FPS, SAMPLE_RATE

LEXICAL_STRESS_BONUS = 0.6  # in units of the line's prominence spread
STRESS_THRESHOLD = 0.35  # prominence z-score above which a syllable counts as stressed
MIN_STRESS_SPACING = 0.25  # s between two stressed syllables
APEX_INTO_VOWEL = 0.3  # where in the vowel the stress peaks, as a fraction of it
LOUDNESS_SMOOTHING = 0.1  # s: the loudness envelope's window
_EPS = 1e-8


@dataclass(frozen=True)
class Syllable:
    time: float  # s, the stress peak
    start: float
    end: float
    prominence: float  # z-score within its line
    stressed: bool
    line: int  # index into the scene's placed lines


def frame_times(frames: int) -> np.ndarray:
    """Centre of each frame, s."""
    return (np.arange(frames) + 0.5) / FPS


def activity(placed: list[Placed], speaker: int, frames: int) -> np.ndarray:
    """(frames,) fraction of each frame in which `speaker` voices a phone."""
    out = np.zeros(frames)
    edges = np.arange(frames + 1) / FPS
    for p in placed:
        if p.speaker != speaker:
            continue
        for ph in p.phones():
            if ph.label == SILENCE:
                continue
            a, b = int(ph.start * FPS), min(frames - 1, int(ph.end * FPS))
            for f in range(max(a, 0), b + 1):
                out[f] += max(0.0, min(ph.end, edges[f + 1]) - max(ph.start, edges[f])) * FPS
    return np.clip(out, 0.0, 1.0)


def loudness(track: np.ndarray, frames: int) -> np.ndarray:
    """Smoothed RMS per frame, relative to the median over the frames where there is speech."""
    rms = uniform_filter1d(frame_rms(track, frames), max(1, int(round(LOUDNESS_SMOOTHING * FPS))))
    loud = rms[rms > rms.max() * 0.05] if rms.max() > 0 else rms
    return rms / max(float(np.median(loud)) if len(loud) else 1.0, _EPS)


def syllables(placed: list[Placed], speaker: int, track: np.ndarray) -> list[Syllable]:
    """The speaker's syllable nuclei (vowels), with prominence and stress."""
    out: list[Syllable] = []
    for i, p in enumerate(placed):
        if p.speaker != speaker:
            continue
        vowels = [ph for ph in p.phones() if ph.is_vowel]
        if not vowels:
            continue
        energy = []
        for ph in vowels:
            a, b = int(ph.start * SAMPLE_RATE), max(int(ph.end * SAMPLE_RATE), int(ph.start * SAMPLE_RATE) + 1)
            seg = track[a:b].astype(np.float64)
            db = 10 * np.log10(np.mean(seg**2) + _EPS) if len(seg) else -80.0
            energy.append(db + 10 * np.log10(max(ph.duration, 0.01)))
        energy = np.array(energy)
        z = (energy - energy.mean()) / (energy.std() + 1.0)
        z = z + LEXICAL_STRESS_BONUS * np.array([ph.stressed for ph in vowels])
        last_stress = -np.inf
        for ph, score in zip(vowels, z):
            t = ph.start + APEX_INTO_VOWEL * ph.duration
            stressed = bool(score > STRESS_THRESHOLD and t - last_stress >= MIN_STRESS_SPACING)
            if stressed:
                last_stress = t
            out.append(Syllable(t, ph.start, ph.end, float(score), stressed, i))
    return sorted(out, key=lambda s: s.time)
