"""One phone alphabet for all engines: lower-case ARPAbet (flite's own), plus `pau` for silence.

Each engine reports phones in its own alphabet (flite ARPAbet, espeak-ng mnemonics, piper IPA
code points); the face only understands these, so every engine maps into this set here.
"""

from __future__ import annotations

from dataclasses import dataclass

SILENCE = "pau"
VOWELS: frozenset[str] = frozenset(
    "aa ae ah ao aw ax axr ay eh er ey ih ix iy ow oy uh uw".split()
)
CONSONANTS: frozenset[str] = frozenset(
    "b ch d dh dx el em en f g hh jh k l m n ng p r s sh t th v w y z zh".split()
)
PHONES: frozenset[str] = VOWELS | CONSONANTS | {SILENCE}


@dataclass(frozen=True)
class Phone:
    """A phone of an utterance, times in seconds from the utterance's first sample."""

    label: str
    start: float
    end: float
    stressed: bool = False  # lexical stress, where the engine reports it (piper, espeak)

    @property
    def is_vowel(self) -> bool:
        return self.label in VOWELS

    @property
    def duration(self) -> float:
        return self.end - self.start


def is_silence(label: str) -> bool:
    return label == SILENCE


# espeak-ng's English phoneme mnemonics, longest match first (their suffixes #, 2, -, / are allophones).
_ESPEAK = {
    "aI@": "ay", "aU@": "aw", "aI": "ay", "aU": "aw", "eI": "ey", "oU": "ow", "OI": "oy",
    "e@": "eh", "i@": "iy", "U@": "uh", "A@": "aa", "O@": "ao", "o@": "ao", "u@": "uw",
    "A:": "aa", "O:": "ao", "i:": "iy", "u:": "uw", "3:": "er", "@L": "el", "tS": "ch", "dZ": "jh",
    "@": "ax", "3": "er", "a": "ae", "A": "aa", "E": "eh", "e": "eh", "I": "ih", "i": "iy",
    "0": "aa", "O": "ao", "o": "ow", "U": "uh", "u": "uw", "V": "ah",
    "p": "p", "b": "b", "t": "t", "d": "d", "k": "k", "g": "g", "f": "f", "v": "v", "T": "th",
    "D": "dh", "s": "s", "z": "z", "S": "sh", "Z": "zh", "h": "hh", "m": "m", "n": "n", "N": "ng",
    "l": "l", "r": "r", "j": "y", "w": "w", "x": "hh", "C": "hh", "?": "t", "W": "w",
}
_ESPEAK_KEYS = sorted(_ESPEAK, key=len, reverse=True)


def from_espeak(mnemonic: str) -> str:
    """An espeak-ng phoneme mnemonic ('aI', 't#', '_:') -> our phone."""
    if not mnemonic or mnemonic.startswith("_"):
        return SILENCE
    for key in _ESPEAK_KEYS:
        if mnemonic.startswith(key):
            return _ESPEAK[key]
    return "ax"  # an unlisted vowel quality: a neutral mouth is the safe guess


# piper's voices are phonemised by espeak-ng into IPA and synthesised one code point at a time.
_IPA = {
    "a": "aa", "æ": "ae", "ɐ": "ah", "ɑ": "aa", "ɒ": "aa", "ʌ": "ah", "ə": "ax", "ɚ": "axr",
    "ɛ": "eh", "ɜ": "er", "ɝ": "er", "e": "ey", "ɪ": "ih", "ᵻ": "ih", "i": "iy", "o": "ow",
    "ɔ": "ao", "ʊ": "uh", "u": "uw", "ɨ": "ih", "y": "uw", "ø": "ow", "œ": "eh",
    "b": "b", "d": "d", "f": "f", "g": "g", "ɡ": "g", "h": "hh", "j": "y", "k": "k", "l": "l",
    "ɫ": "l", "m": "m", "n": "n", "ŋ": "ng", "p": "p", "ɹ": "r", "r": "r", "ɾ": "dx", "s": "s",
    "ʃ": "sh", "t": "t", "θ": "th", "ð": "dh", "v": "v", "w": "w", "z": "z", "ʒ": "zh", "ʔ": "t",
    "x": "hh", "ç": "hh", "ʍ": "w", "ɬ": "l",
}
IPA_STRESS = frozenset("ˈˌ")
IPA_TRANSPARENT = frozenset(" ˈˌː̩̃͡‿-") | {"\u0329", "\u0303"}  # carry no mouth shape of their own


def from_ipa(symbol: str) -> str | None:
    """A piper IPA code point -> our phone; None for marks that belong to their neighbours."""
    if symbol in IPA_TRANSPARENT:
        return None
    return _IPA.get(symbol, SILENCE if not symbol.isalpha() else "ax")


def from_arpabet(symbol: str) -> str:
    """A flite segment name -> our phone (flite already speaks ARPAbet)."""
    s = symbol.lower().rstrip("012")
    return s if s in PHONES else (SILENCE if s in ("pau", "h#", "brth", "") else "ax")
