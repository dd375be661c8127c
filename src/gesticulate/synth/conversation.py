"""Lays the script out in time: turns with pauses, small overlaps, interruptions, backchannels.

Every line is synthesised as it is placed (its length decides where the next one goes). Numbers
follow conversation-analysis findings loosely: turn gaps cluster around 200 ms with a long tail
and some overlap, backchannels fall in the speaker's pauses.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from gesticulate.synth.dialogue import turns
from gesticulate.synth.lines import LineDeck, bank
from gesticulate.synth.phones import SILENCE, Phone
from gesticulate.synth.utterance import Utterance

SELF, PARTNER = 0, 1

LEAD_IN = (0.3, 1.2)  # s of silence before the first line
LINE_PAUSE = (0.15, 0.55)  # s between the lines of one turn
TURN_GAP_MEAN, TURN_GAP_STD, TURN_GAP_RANGE = 0.25, 0.3, (-0.4, 1.6)  # s; negative = overlap
INTERRUPT_P = 0.08  # chance the next speaker cuts into the last line of a turn
INTERRUPT_AT = (0.4, 0.8)  # where in that line, as a fraction of it
INTERRUPT_STOP = (0.2, 0.6)  # s the interrupted speaker goes on talking over the interruption
MIN_INTERRUPTIBLE = 1.2  # s: shorter lines are not interrupted
BACKCHANNEL_P = {"story": 0.6, "opinion": 0.35, "answer": 0.3}  # per pause of the speaker
BACKCHANNEL_DEFAULT_P = 0.15
BACKCHANNEL_DELAY = (0.05, 0.3)  # s after a pause starts
BACKCHANNEL_SPACING = 1.5  # s between two backchannels of the listener
MIN_PAUSE = 0.18  # s: a silence inside a line long enough to backchannel into
MID_LINE_BACKCHANNEL_P = 0.15  # chance of an overlapping backchannel in a long line without pauses
LONG_LINE = 3.0  # s


@dataclass(frozen=True, eq=False)
class Placed:
    """A line of a speaker at its place in the scene."""

    speaker: int
    start: float  # s from the scene's first sample
    utt: Utterance
    act: str

    @property
    def end(self) -> float:
        return self.start + self.utt.duration

    def phones(self) -> list[Phone]:
        """The line's phones in scene time."""
        return [replace(p, start=p.start + self.start, end=p.end + self.start) for p in self.utt.phones]

    @property
    def is_question(self) -> bool:
        return self.utt.text.rstrip().endswith("?")


Speak = Callable[[int, str], Utterance]


def pauses(p: Placed) -> list[float]:
    """Scene times where silences long enough for a backchannel start inside a line."""
    inner = p.utt.phones[1:-1]
    return [p.start + ph.start for ph in inner if ph.label == SILENCE and ph.duration >= MIN_PAUSE]


def schedule(rng: np.random.Generator, duration: float, speak: Speak, first_speaker: int | None = None) -> list[Placed]:
    """The scene's lines in time order of their starts, all ending by `duration` seconds."""
    deck = LineDeck(rng)
    first = int(rng.integers(2)) if first_speaker is None else first_speaker
    placed: list[Placed] = []
    busy_until = [0.0, 0.0]  # when each speaker's own speech (lines or backchannels) ends
    last_backchannel = [-np.inf, -np.inf]
    t = rng.uniform(*LEAD_IN)
    for turn in turns(rng, deck, first):
        if t >= duration:
            break
        s, listener = turn.speaker, 1 - turn.speaker
        t = max(t, busy_until[s])
        turn_lines: list[Placed] = []
        for k, line in enumerate(turn.lines):
            if k:
                _maybe_backchannel(rng, placed, speak, listener, t, turn_lines[-1], busy_until, last_backchannel)
                t += rng.uniform(*LINE_PAUSE)
            if t >= duration:
                break
            p = Placed(s, t, speak(s, line.text), line.act)
            turn_lines.append(p)
            placed.append(p)
            for pause in pauses(p):
                _maybe_backchannel(rng, placed, speak, listener, pause, p, busy_until, last_backchannel)
            if not pauses(p) and p.utt.duration > LONG_LINE and rng.random() < MID_LINE_BACKCHANNEL_P:
                _maybe_backchannel(rng, placed, speak, listener, p.start + p.utt.duration * rng.uniform(0.4, 0.7),
                                   p, busy_until, last_backchannel, force=True)
            t = p.end
        if not turn_lines:
            break
        last = turn_lines[-1]
        busy_until[s] = max(busy_until[s], last.end)
        if last.utt.duration > MIN_INTERRUPTIBLE and rng.random() < INTERRUPT_P:
            cut = last.start + last.utt.duration * rng.uniform(*INTERRUPT_AT)
            stop = cut + rng.uniform(*INTERRUPT_STOP)
            if stop < last.end:
                shortened = replace(last, utt=last.utt.truncated(stop - last.start))
                placed[next(i for i, q in enumerate(placed) if q is last)] = shortened
                busy_until[s] = shortened.end
            t = cut
        else:
            t = last.end + float(np.clip(rng.normal(TURN_GAP_MEAN, TURN_GAP_STD), *TURN_GAP_RANGE))
        t = max(t, busy_until[listener])
    return _fit(placed, duration)


def _maybe_backchannel(rng: np.random.Generator, placed: list[Placed], speak: Speak, who: int, at: float,
                       during: Placed, busy_until: list[float], last: list[float], force: bool = False) -> None:
    p = BACKCHANNEL_P.get(during.act, BACKCHANNEL_DEFAULT_P)
    if not force and rng.random() >= p:
        return
    start = at + rng.uniform(*BACKCHANNEL_DELAY)
    if start < busy_until[who] or start - last[who] < BACKCHANNEL_SPACING:
        return
    b = Placed(who, start, speak(who, _backchannel_text(rng)), "backchannel")
    placed.append(b)
    busy_until[who] = b.end
    last[who] = start


def _backchannel_text(rng: np.random.Generator) -> str:
    lines = bank("backchannel")
    return lines[int(rng.integers(len(lines)))]


def _fit(placed: list[Placed], duration: float) -> list[Placed]:
    out: list[Placed] = []
    for p in sorted(placed, key=lambda q: (q.start, q.speaker)):
        if p.start >= duration:
            continue
        if p.end > duration:
            p = replace(p, utt=p.utt.truncated(duration - p.start))
        out.append(p)
    return out
