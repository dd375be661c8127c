"""The conversation script: who says what kind of thing next.

A small dialogue-act grammar: a question is answered, a story draws a reaction, a joke a laugh;
turns often open with a filler while the speaker thinks, and run to a few lines. Timing (pauses,
overlaps, interruptions, backchannels) is the scheduler's job (`conversation.py`).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from gesticulate.synth.lines import LineDeck

# What the next speaker's turn is built around, given the act that ended the previous turn.
_REPLIES: dict[str, dict[str, float]] = {
    "start": {"question": 0.6, "opinion": 0.25, "story": 0.15},
    "question": {"answer": 1.0},
    "answer": {"reaction": 0.35, "question": 0.35, "opinion": 0.2, "story": 0.1},
    "opinion": {"reaction": 0.35, "opinion": 0.3, "question": 0.2, "joke": 0.15},
    "story": {"reaction": 0.6, "question": 0.25, "story": 0.15},
    "reaction": {"opinion": 0.3, "story": 0.25, "question": 0.3, "joke": 0.15},
    "joke": {"reaction": 0.6, "joke": 0.2, "opinion": 0.2},
}
# Lines that may follow the core line within the same turn.
_FOLLOW_UPS: dict[str, dict[str, float]] = {
    "answer": {"opinion": 0.3, "story": 0.2, "question": 0.25},
    "reaction": {"question": 0.35, "opinion": 0.25, "story": 0.1},
    "opinion": {"opinion": 0.2, "joke": 0.1, "question": 0.2},
    "story": {"opinion": 0.2, "question": 0.15},
    "joke": {"reaction": 0.1, "question": 0.15},
    "question": {},
}
_OPENER_P = {"answer": 0.35, "opinion": 0.3, "story": 0.3, "question": 0.15, "reaction": 0.05, "joke": 0.1}
_MAX_LINES = 3


@dataclass(frozen=True)
class Line:
    text: str
    act: str  # one of lines.ACTS


@dataclass(frozen=True)
class Turn:
    speaker: int  # 0 = self, 1 = partner
    lines: tuple[Line, ...]

    @property
    def last_act(self) -> str:
        return self.lines[-1].act


def _pick(rng: np.random.Generator, weights: dict[str, float]) -> str:
    acts = list(weights)
    p = np.array([weights[a] for a in acts])
    return acts[rng.choice(len(acts), p=p / p.sum())]


def turns(rng: np.random.Generator, deck: LineDeck, first_speaker: int) -> Iterator[Turn]:
    """An endless, alternating sequence of turns."""
    speaker, previous = first_speaker, "start"
    while True:
        core = _pick(rng, _REPLIES[previous])
        lines: list[Line] = []
        if rng.random() < _OPENER_P.get(core, 0.0):
            lines.append(Line(deck.draw("opener"), "opener"))
        lines.append(Line(deck.draw(core), core))
        act = core
        while len(lines) < _MAX_LINES + (lines[0].act == "opener"):
            options = _FOLLOW_UPS.get(act, {})
            stop = 1.0 - sum(options.values())
            nxt = _pick(rng, {**options, "": max(stop, 0.0)}) if options else ""
            if not nxt:
                break
            lines.append(Line(deck.draw(nxt), nxt))
            act = nxt
        turn = Turn(speaker, tuple(lines))
        yield turn
        speaker, previous = 1 - speaker, turn.last_act
