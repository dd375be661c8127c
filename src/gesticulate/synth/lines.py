"""The bundled conversational lines (synth/lines/*.txt), one bank per dialogue act."""

from __future__ import annotations

from functools import lru_cache
from importlib.resources import files

import numpy as np

ACTS = ("question", "answer", "opinion", "story", "reaction", "joke", "backchannel", "opener")
_FILES = {act: f"{act}s.txt" for act in ACTS} | {"story": "stories.txt"}


@lru_cache(maxsize=None)
def bank(act: str) -> tuple[str, ...]:
    """The lines of one act; '#' starts a comment line."""
    if act not in _FILES:
        raise KeyError(f"unknown dialogue act {act!r}; acts are {', '.join(ACTS)}")
    text = files("gesticulate.synth").joinpath("lines").joinpath(_FILES[act]).read_text(encoding="utf-8")
    lines = tuple(s.strip() for s in text.splitlines() if s.strip() and not s.lstrip().startswith("#"))
    if not lines:
        raise RuntimeError(f"the bundled line bank {_FILES[act]} is empty")
    return lines


class LineDeck:
    """Draws lines of each act without repeats until a bank is used up, then reshuffles."""

    def __init__(self, rng: np.random.Generator) -> None:
        self._rng = rng
        self._decks: dict[str, list[str]] = {}

    def draw(self, act: str) -> str:
        deck = self._decks.get(act)
        if not deck:
            deck = list(bank(act))
            self._rng.shuffle(deck)
            self._decks[act] = deck
        return deck.pop()
