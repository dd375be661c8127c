"""The gesture vocabulary and the rest postures, as arm poses in control space (see `controls`).

Poses are written for the left arm (the right one mirrors them). They were placed by solving
for a target wrist position and palm direction on the rig (forward kinematics), with the
elbows kept outside the torso; where the hand ends up is noted with each. A gesture moves from
its `prep` pose to its `stroke` pose, the stroke's end (apex) on a stressed syllable; beats can
repeat the stroke on the following stressed syllables.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gesticulate.synth.controls import ARM


@dataclass(frozen=True)
class ArmPose:
    down: float
    forward: float
    twist: float
    elbow: float
    pronation: float
    wrist_flex: float = 0.0
    wrist_dev: float = 0.0
    shrug: float = 0.0

    def vector(self) -> np.ndarray:
        """In `controls.ARM` order."""
        return np.array([getattr(self, name) for name in ARM])


@dataclass(frozen=True)
class GestureType:
    name: str
    both_hands: bool  # always two-handed
    shapes: tuple[str, ...]  # hand shape during the gesture; successive strokes cycle through them
    prep: ArmPose
    stroke: ArmPose
    repeats: bool = True  # can beat again on the next stressed syllables
    trunk: dict[str, float] = field(default_factory=dict)  # trunk controls at the apex (head tilt...)
    hold: tuple[float, float] = (0.1, 0.4)  # s the apex is held
    oscillate: float = 0.0  # wrist deviation swing during the hold (a wave), rad


# Rest postures: where the hands wait.
REST_POSTURES: dict[str, tuple[ArmPose, ArmPose, str]] = {
    # hands loosely together in front of the belly (wrists ~0.07 m either side, 0.2 m forward)
    "clasped": (ArmPose(1.31, 0.52, 1.2, 1.17, -0.35), ArmPose(1.31, 0.52, 1.2, 1.17, -0.35), "rest"),
    # arms hanging at the sides, elbows soft, palms to the thighs
    "sides": (ArmPose(1.38, 0.12, 0.3, 0.25, -0.3), ArmPose(1.38, 0.12, 0.3, 0.25, -0.3), "relaxed"),
    # one hand in front of the belly, the other hanging
    "one_in_front": (ArmPose(1.31, 0.52, 1.1, 1.17, -0.35), ArmPose(1.38, 0.12, 0.3, 0.25, -0.3), "rest"),
}

_BEAT_HIGH = ArmPose(1.24, 0.57, 0.21, 1.39, -0.3, wrist_flex=-0.25)  # forearm raised, hand in front of the chest
_BEAT_LOW = ArmPose(1.22, 0.44, 0.17, 1.2, -0.3, wrist_flex=0.2)  # 0.1 m lower, the hand flicked down
_PALM_UP_LOW = ArmPose(1.22, 0.44, 0.17, 1.2, -1.1)  # palm up at the waist, 0.3 m in front
_PALM_UP_OUT = ArmPose(1.21, 0.67, 0.05, 1.1, -1.43)  # palm up, offered forward at the lower chest
_FRAME = ArmPose(1.24, 0.72, 0.22, 1.45, -0.23)  # hands in front of the chest, palms facing each other

VOCABULARY: tuple[GestureType, ...] = (
    GestureType("beat", False, ("cupped",), _BEAT_HIGH, _BEAT_LOW),
    GestureType("open_palm", False, ("open_palm",), _PALM_UP_LOW, _PALM_UP_OUT),
    # index towards the partner, the elbow extending
    GestureType("point", False, ("point",), ArmPose(1.28, 0.6, 0.15, 1.3, -0.1),
                ArmPose(1.33, 0.95, 0.11, 0.8, -0.09)),
    # back of the hand flicked outwards from the wrist
    GestureType("wrist_flick", False, ("relaxed",), ArmPose(1.24, 0.72, 0.22, 1.45, 0.3, wrist_flex=0.3),
                ArmPose(1.24, 0.7, 0.1, 1.4, -0.5, wrist_flex=-0.4, wrist_dev=0.3), repeats=False),
    # both hands framing a thing in front of the chest; the stroke sets it down
    GestureType("frame", True, ("flat",), _FRAME, ArmPose(1.3, 0.62, 0.05, 1.3, -0.2, wrist_flex=0.1)),
    # palms up, elbows out, shoulders up, head tilted
    GestureType("shrug", True, ("open_palm",), _PALM_UP_LOW, ArmPose(1.16, 0.2, -0.49, 1.38, -1.6, shrug=0.25),
                repeats=False, trunk={"head_roll": 0.12, "head_pitch": -0.05}, hold=(0.3, 0.6)),
    # the hand raised, palm to the self, showing one, two, three fingers on successive strokes
    GestureType("count", False, ("count1", "count2", "count3"), ArmPose(1.1, 0.95, 1.0, 1.5, -1.0),
                ArmPose(1.01, 1.12, 1.2, 1.6, -1.08)),
    # thinking: fingers to the chin, index along the cheek
    GestureType("chin_touch", False, ("chin",), ArmPose(1.35, 0.9, 0.5, 1.8, -0.8),
                ArmPose(1.45, 1.09, 0.56, 2.03, -0.88), repeats=False, trunk={"head_roll": -0.06},
                hold=(0.8, 2.0)),
    # open hand, palm down, swept from the middle out to the side
    GestureType("sweep", False, ("open_palm",), ArmPose(1.24, 0.72, 0.5, 1.45, 0.9),
                ArmPose(1.1, 0.6, -0.4, 1.3, 0.9), repeats=False),
    # flat hand to the chest: "I think", "me"
    GestureType("self_point", False, ("flat",), ArmPose(1.27, 0.6, 0.6, 1.6, -0.6),
                ArmPose(1.27, 0.78, 0.83, 1.89, -0.83), repeats=False, hold=(0.3, 0.7)),
    # hand raised, palm to the partner, the wrist waving
    GestureType("wave", False, ("spread",), ArmPose(1.26, 0.9, -0.3, 1.5, 1.0),
                ArmPose(1.26, 1.18, -0.6, 1.57, 1.19), repeats=False, hold=(0.5, 0.9), oscillate=0.3),
)
GESTURES: dict[str, GestureType] = {g.name: g for g in VOCABULARY}

# How likely each gesture is, by the dialogue act of the line it goes with.
WEIGHTS: dict[str, dict[str, float]] = {
    "question": {"open_palm": 3, "shrug": 1, "point": 1, "beat": 1, "frame": 1},
    "answer": {"beat": 3, "open_palm": 2, "sweep": 1, "self_point": 1, "count": 0.5, "wrist_flick": 0.5},
    "opinion": {"beat": 3, "point": 2, "frame": 2, "self_point": 1.5, "count": 1, "sweep": 1, "wrist_flick": 1},
    "story": {"beat": 2, "sweep": 2, "frame": 1.5, "open_palm": 1, "count": 1, "wave": 0.5},
    "reaction": {"wrist_flick": 1, "shrug": 1, "open_palm": 1, "beat": 1, "wave": 0.5},
    "joke": {"shrug": 2, "wrist_flick": 2, "self_point": 1, "wave": 1, "beat": 1},
    "opener": {"chin_touch": 1},
}


def draw_gesture(rng: np.random.Generator, act: str, repertoire: dict[str, float] | None = None) -> GestureType | None:
    """A gesture type for a line of this act, the act's weights times the person's preferences (1 where
    `repertoire` does not name the type); None for acts that go without gestures."""
    weights = WEIGHTS.get(act)
    if not weights:
        return None
    names = list(weights)
    p = np.array([weights[n] * (repertoire or {}).get(n, 1.0) for n in names], float)
    return GESTURES[names[rng.choice(len(names), p=p / p.sum())]]
