"""Hand shapes as finger controls (see `controls`): curl -1 straight .. 0 relaxed .. 1 fist.

Thumb values were set by forward kinematics on the rig: `pinch` puts the thumb tip on the index
tip, `fist` and `point` lay the thumb over the curled fingers.
"""

from __future__ import annotations

from gesticulate.synth.controls import HAND

#              index middle ring  pinky spread thumb_curl thumb_opp
_TABLE: dict[str, tuple[float, ...]] = {
    "relaxed": (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    "rest": (0.15, 0.2, 0.25, 0.3, 0.0, 0.1, 0.2),
    "cupped": (0.25, 0.3, 0.35, 0.4, 0.2, 0.2, 0.3),
    "open_palm": (-0.9, -0.9, -0.85, -0.8, 0.5, -0.3, -0.4),
    "flat": (-1.0, -1.0, -1.0, -1.0, 0.0, 0.0, 0.1),
    "spread": (-1.0, -1.0, -1.0, -1.0, 1.0, -0.4, -0.5),
    "point": (-0.9, 1.0, 1.0, 1.0, 0.0, 0.6, 0.9),
    "fist": (1.0, 1.0, 1.0, 1.0, 0.0, 0.6, 0.9),
    "pinch": (0.6, -0.3, -0.2, -0.1, 0.3, 0.6, 0.6),
    "count1": (-0.9, 1.0, 1.0, 1.0, 0.0, 0.6, 0.9),
    "count2": (-0.9, -0.9, 1.0, 1.0, 0.5, 0.6, 0.9),
    "count3": (-0.9, -0.9, -0.9, 1.0, 0.5, 0.6, 0.9),
    "chin": (0.0, 0.8, 0.9, 1.0, 0.0, 0.0, 0.0),
}
HANDSHAPES: dict[str, dict[str, float]] = {name: dict(zip(HAND, v)) for name, v in _TABLE.items()}


def handshape(name: str) -> dict[str, float]:
    try:
        return HANDSHAPES[name]
    except KeyError:
        raise KeyError(f"unknown hand shape {name!r}; shapes are {', '.join(HANDSHAPES)}") from None
