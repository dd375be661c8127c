"""Lip sync: a mouth shape for each phone, blended over time by dominance (Cohen & Massaro 1993).

Every phone pulls the articulators towards its target with a strength (dominance) that is
constant while it is spoken and decays exponentially around it. Each articulator has its own
dominance: /p b m/ dominate the lips (they must close, whatever the vowel), /s/ the jaw (teeth
together), rounded vowels the rounding, which therefore spreads to their neighbours early
("anticipatory rounding"). The blend at time t is sum(D_i T_i) / sum(D_i). Silence is a phone
too, with a closed, relaxed mouth as its target, so the mouth shuts in pauses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gesticulate.rig.blendshapes import blendshape_index
from gesticulate.synth.phones import SILENCE, Phone

# The mouth channels lip sync drives; symmetric pairs move together. "seal" is not a blendshape:
# it is how much of the jaw's opening the lips close over (mouthClose = seal x jawOpen), so that
# /p b m/ shut the lips whatever the jaw does around them.
CHANNELS: dict[str, tuple[str, ...]] = {
    "jaw": ("jawOpen",),
    "seal": (),
    "press": ("mouthPressLeft", "mouthPressRight"),
    "roll_lower": ("mouthRollLower",),
    "roll_upper": ("mouthRollUpper",),
    "lower_down": ("mouthLowerDownLeft", "mouthLowerDownRight"),
    "upper_up": ("mouthUpperUpLeft", "mouthUpperUpRight"),
    "funnel": ("mouthFunnel",),
    "pucker": ("mouthPucker",),
    "stretch": ("mouthStretchLeft", "mouthStretchRight"),
    "tongue": ("tongueOut",),
}
SHAPE = tuple(CHANNELS)
# Which articulator each shape channel belongs to (dominance is per articulator).
ARTICULATOR = {"jaw": "jaw", "seal": "lips", "press": "lips", "roll_lower": "lips", "roll_upper": "lips",
               "lower_down": "lips", "upper_up": "lips", "funnel": "round", "pucker": "round",
               "stretch": "round", "tongue": "tongue"}
ARTICULATORS = ("jaw", "lips", "round", "tongue")
DECAY = {"jaw": 22.0, "lips": 28.0, "round": 15.0, "tongue": 30.0}  # 1/s: how fast dominance fades outside a phone
CLOSURE_DECAY = 40.0  # 1/s for the lips of /p b m f v/: a strong but brief closure
LEAD = 0.02  # s: the mouth shapes a sound a little before it is heard
REACH = 0.4  # s: beyond this a phone's dominance is negligible


@dataclass(frozen=True)
class Viseme:
    target: dict[str, float]  # shape channel -> value
    dominance: dict[str, float]  # articulator -> strength
    decay: dict[str, float]  # articulator -> 1/s


def _v(target: dict[str, float], jaw: float = 1.0, lips: float = 0.5, rnd: float = 0.7, tongue: float = 0.3,
       closure: bool = False) -> Viseme:
    decay = DECAY | ({"lips": CLOSURE_DECAY} if closure else {})
    return Viseme(target, {"jaw": jaw, "lips": lips, "round": rnd, "tongue": tongue}, decay)


_CONS = dict(jaw=0.4, lips=0.2, rnd=0.2)  # most consonants leave the mouth to their neighbours
VISEMES: dict[str, Viseme] = {
    "sil": _v({}, jaw=0.9, lips=0.9, rnd=0.5, tongue=0.9),
    "PP": _v({"jaw": 0.07, "seal": 1.0, "press": 0.45, "roll_lower": 0.15, "roll_upper": 0.1, "pucker": 0.1},
             jaw=0.9, lips=4.0, rnd=0.3, closure=True),
    "FF": _v({"jaw": 0.1, "seal": 0.6, "roll_lower": 0.6, "upper_up": 0.25}, jaw=0.8, lips=3.0, rnd=0.3,
             closure=True),
    "TH": _v({"jaw": 0.15, "tongue": 0.35, "lower_down": 0.1}, jaw=0.6, lips=0.4, tongue=2.0),
    "DD": _v({"jaw": 0.18, "lower_down": 0.1, "upper_up": 0.05}, **_CONS),
    "KK": _v({"jaw": 0.22, "lower_down": 0.05}, **_CONS),
    "CH": _v({"jaw": 0.12, "funnel": 0.45, "pucker": 0.2, "upper_up": 0.2, "lower_down": 0.2},
             jaw=0.8, lips=0.8, rnd=1.2),
    "SS": _v({"jaw": 0.08, "stretch": 0.25, "upper_up": 0.1, "lower_down": 0.1}, jaw=1.3, lips=0.4, rnd=0.5),
    "L": _v({"jaw": 0.2, "lower_down": 0.1}, **_CONS),
    "RR": _v({"jaw": 0.15, "funnel": 0.25, "pucker": 0.25}, jaw=0.5, lips=0.3, rnd=0.8),
    "Y": _v({"jaw": 0.1, "stretch": 0.3}, jaw=0.6, lips=0.3, rnd=0.6),
    "W": _v({"jaw": 0.1, "pucker": 0.7, "funnel": 0.3}, jaw=0.6, lips=0.6, rnd=2.0),
    "HH": _v({"jaw": 0.25}, jaw=0.1, lips=0.1, rnd=0.1, tongue=0.1),
    "AA": _v({"jaw": 0.6, "lower_down": 0.3, "upper_up": 0.1}),
    "AE": _v({"jaw": 0.5, "stretch": 0.25, "lower_down": 0.3, "upper_up": 0.15}),
    "AH": _v({"jaw": 0.38, "lower_down": 0.15}),
    "AX": _v({"jaw": 0.25, "lower_down": 0.1}, jaw=0.7),
    "AO": _v({"jaw": 0.5, "funnel": 0.4, "pucker": 0.1}, rnd=1.0),
    "EH": _v({"jaw": 0.35, "stretch": 0.2, "lower_down": 0.2}),
    "ER": _v({"jaw": 0.2, "funnel": 0.3, "pucker": 0.2}, rnd=0.8),
    "IH": _v({"jaw": 0.2, "stretch": 0.3}),
    "IY": _v({"jaw": 0.12, "stretch": 0.45, "upper_up": 0.1}, rnd=0.7),
    "UH": _v({"jaw": 0.2, "funnel": 0.3, "pucker": 0.3}, rnd=1.0),
    "UW": _v({"jaw": 0.12, "pucker": 0.75, "funnel": 0.45}, rnd=2.0),
}
# Phone -> viseme, or two visemes for the halves of a diphthong.
PHONE_VISEMES: dict[str, tuple[str, ...]] = {
    "pau": ("sil",), "p": ("PP",), "b": ("PP",), "m": ("PP",), "em": ("PP",), "f": ("FF",), "v": ("FF",),
    "th": ("TH",), "dh": ("TH",), "t": ("DD",), "d": ("DD",), "n": ("DD",), "en": ("DD",), "dx": ("DD",),
    "k": ("KK",), "g": ("KK",), "ng": ("KK",), "ch": ("CH",), "jh": ("CH",), "sh": ("CH",), "zh": ("CH",),
    "s": ("SS",), "z": ("SS",), "l": ("L",), "el": ("L",), "r": ("RR",), "y": ("Y",), "w": ("W",),
    "hh": ("HH",), "aa": ("AA",), "ae": ("AE",), "ah": ("AH",), "ax": ("AX",), "ix": ("IH",), "ao": ("AO",),
    "eh": ("EH",), "er": ("ER",), "axr": ("ER",), "ih": ("IH",), "iy": ("IY",), "uh": ("UH",), "uw": ("UW",),
    "ay": ("AA", "IY"), "aw": ("AA", "UW"), "oy": ("AO", "IY"), "ey": ("EH", "IY"), "ow": ("AO", "UW"),
}


def _segments(phones: list[Phone]) -> list[tuple[float, float, Viseme]]:
    out = []
    for ph in phones:
        names = PHONE_VISEMES.get(ph.label, ("AX",))
        if len(names) == 1:
            out.append((ph.start, ph.end, VISEMES[names[0]]))
        else:  # diphthong: the first target held longer, then the glide
            mid = ph.start + 0.6 * ph.duration
            out += [(ph.start, mid, VISEMES[names[0]]), (mid, ph.end, VISEMES[names[1]])]
    return out


def mouth_shapes(phones: list[Phone], times: np.ndarray, duration: float) -> np.ndarray:
    """(len(times), len(SHAPE)) lip-sync channels for a speaker's phones (scene time, sorted).

    Gaps between the given phones (and the scene's ends) count as silence.
    """
    filled: list[Phone] = []
    t = 0.0
    for ph in phones:
        if ph.start > t + 1e-6:
            filled.append(Phone(SILENCE, t, ph.start))
        filled.append(ph)
        t = max(t, ph.end)
    if t < duration:
        filled.append(Phone(SILENCE, t, duration))
    art_index = {a: i for i, a in enumerate(ARTICULATORS)}
    chan_art = np.array([art_index[ARTICULATOR[c]] for c in SHAPE])
    num = np.zeros((len(times), len(SHAPE)))
    den = np.zeros((len(times), len(ARTICULATORS)))
    tt = times + LEAD
    for start, end, vis in _segments(filled):
        a, b = np.searchsorted(tt, start - REACH), np.searchsorted(tt, end + REACH)
        if a >= b:
            continue
        x = tt[a:b]
        outside = np.maximum(0.0, np.maximum(start - x, x - end))
        decay = np.array([vis.decay[art] for art in ARTICULATORS])
        strength = np.array([vis.dominance[art] for art in ARTICULATORS])
        dom = strength[None, :] * np.exp(-outside[:, None] * decay[None, :])
        target = np.array([vis.target.get(c, 0.0) for c in SHAPE])
        den[a:b] += dom
        num[a:b] += dom[:, chan_art] * target[None, :]
    return num / np.maximum(den[:, chan_art], 1e-12)


def write_mouth(face: np.ndarray, shapes: np.ndarray) -> None:
    """Write lip-sync channels (from `mouth_shapes`) into (T, 52) face coefficients, in place."""
    for k, name in enumerate(SHAPE):
        for blendshape in CHANNELS[name]:
            face[:, blendshape_index(blendshape)] = shapes[:, k]
    face[:, blendshape_index("mouthClose")] = shapes[:, SHAPE.index("seal")] * shapes[:, SHAPE.index("jaw")]
