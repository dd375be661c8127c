"""Interjections ('mm-hmm', 'hmm') the engines would otherwise spell out letter by letter.

Backchannels matter most for listening behaviour, and 'mm-hmm' read as "em em aitch em em" is
not one. These tokens are given as phones: espeak-ng and piper take them inline ([[...]]); flite
cannot mix phones and text in one call, so its lines are split into pieces (see `split`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass


@dataclass(frozen=True)
class Pronunciation:
    arpabet: str  # flite `-p`
    espeak: str  # espeak-ng phoneme mnemonics
    ipa: str  # piper phonemes


INTERJECTIONS: dict[str, Pronunciation] = {
    "mm-hmm": Pronunciation("m hh m", "m'hm", "mˈhm"),
    "mhm": Pronunciation("m hh m", "m'hm", "mˈhm"),
    "hmm": Pronunciation("hh m", "hm:", "hmː"),
    "mm": Pronunciation("m", "m:", "mː"),
    "mmm": Pronunciation("m", "m::", "mːː"),
    "mmkay": Pronunciation("m k ey", "mk'eI", "mkˈeɪ"),
    "ooh": Pronunciation("uw", "u:", "ˈuː"),
}
_TOKEN = re.compile(r"(?<![\w-])(" + "|".join(sorted(map(re.escape, INTERJECTIONS), key=len, reverse=True))
                    + r")(?![\w-])", re.IGNORECASE)


def inline(text: str, engine: str) -> str:
    """Text with interjections replaced by the engine's inline phoneme blocks ('espeak' or 'ipa')."""
    return _TOKEN.sub(lambda m: f"[[{getattr(INTERJECTIONS[m.group(1).lower()], engine)}]]", text)


def split(text: str) -> list[tuple[str, bool]]:
    """Text -> pieces (piece, is_arpabet_phones) in order, for engines without inline phonemes."""
    pieces: list[tuple[str, bool]] = []
    pos = 0
    for m in _TOKEN.finditer(text):
        before = text[pos:m.start()].strip(" ,.;")
        if re.search(r"\w", before):
            pieces.append((before, False))
        pieces.append((INTERJECTIONS[m.group(1).lower()].arpabet, True))
        pos = m.end()
    rest = text[pos:].strip(" ,;")
    if re.search(r"\w", rest):
        pieces.append((rest, False))
    return pieces


def has_interjection(text: str) -> bool:
    return _TOKEN.search(text) is not None
