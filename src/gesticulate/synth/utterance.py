"""One synthesised line: its audio at the corpus rate and when each phone is spoken.

Engines produce speech at their own rates (flite 16 kHz, espeak-ng and piper 22.05 kHz); all of
it is resampled here once, with soxr, so everything downstream speaks SAMPLE_RATE.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
import soxr

from gesticulate.data.layout import SAMPLE_RATE
from gesticulate.synth.phones import SILENCE, Phone


@dataclass(eq=False)
class Utterance:
    text: str
    audio: np.ndarray  # (n,) float32 at SAMPLE_RATE
    phones: list[Phone] = field(default_factory=list)

    @property
    def duration(self) -> float:
        return len(self.audio) / SAMPLE_RATE

    def truncated(self, seconds: float, fade: float = 0.04) -> "Utterance":
        """The utterance cut off after `seconds` (an interrupted speaker stops), with a short fade."""
        n = int(round(seconds * SAMPLE_RATE))
        if n >= len(self.audio):
            return self
        audio = self.audio[:n].copy()
        k = min(n, int(fade * SAMPLE_RATE))
        if k:
            audio[n - k:] *= np.linspace(1.0, 0.0, k, dtype=np.float32)
        phones = [replace(p, end=min(p.end, seconds)) for p in self.phones if p.start < seconds]
        return Utterance(self.text, audio, phones)


def resample(audio: np.ndarray, rate: float) -> np.ndarray:
    """Mono audio at `rate` Hz -> float32 at SAMPLE_RATE (soxr's high quality, deterministic)."""
    audio = np.asarray(audio, dtype=np.float32)
    if rate == SAMPLE_RATE:
        return audio
    return soxr.resample(audio, rate, SAMPLE_RATE, quality="HQ").astype(np.float32)


def phones_from_boundaries(labels: list[str], starts: list[float], end: float,
                           stressed: list[bool] | None = None) -> list[Phone]:
    """Phones from start times (each ends where the next starts), merging repeated silences."""
    stressed = stressed or [False] * len(labels)
    out: list[Phone] = []
    ends = list(starts[1:]) + [end]
    for label, s, e, st in zip(labels, starts, ends, stressed):
        if e <= s:
            continue
        if out and label == SILENCE and out[-1].label == SILENCE:
            out[-1] = replace(out[-1], end=e)
            continue
        out.append(Phone(label, float(s), float(e), st))
    return out


def trim_silence(utt: Utterance, keep: float = 0.03) -> Utterance:
    """Drop leading/trailing silent phones (engines pad both ends), keeping `keep` seconds of air."""
    phones = utt.phones
    spoken = [p for p in phones if p.label != SILENCE]
    if not spoken:
        return utt
    start = max(0.0, spoken[0].start - keep)
    end = min(utt.duration, spoken[-1].end + keep)
    a, b = int(start * SAMPLE_RATE), int(round(end * SAMPLE_RATE))
    shifted = [
        replace(p, start=max(0.0, p.start - start), end=min(end, p.end) - start)
        for p in phones if p.end > start and p.start < end
    ]
    return Utterance(utt.text, utt.audio[a:b].copy(), [p for p in shifted if p.end > p.start])


def concatenate(text: str, parts: list[Utterance], gap: float) -> Utterance:
    """Utterances joined with `gap` seconds of silence between them (phone times shifted)."""
    silence = np.zeros(int(round(gap * SAMPLE_RATE)), np.float32)
    audio: list[np.ndarray] = []
    phones: list[Phone] = []
    t = 0.0
    for i, part in enumerate(parts):
        if i:
            audio.append(silence)
            phones.append(Phone(SILENCE, t, t + len(silence) / SAMPLE_RATE))
            t += len(silence) / SAMPLE_RATE
        audio.append(part.audio)
        for p in part.phones:
            if phones and p.label == SILENCE and phones[-1].label == SILENCE:
                phones[-1] = replace(phones[-1], end=p.end + t)
            else:
                phones.append(replace(p, start=p.start + t, end=p.end + t))
        t += part.duration
    return Utterance(text, np.concatenate(audio) if audio else np.zeros(0, np.float32), phones)
