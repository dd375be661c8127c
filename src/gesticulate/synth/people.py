"""The people of the synthetic corpus: who the self is, in every scene and every take.

The paper's models are per person (its dataset is one directory per person). A `Person` is what
stays put across all of someone's conversations: handedness, how big and how often they gesture
and with which gestures and hand shapes, how they stand, how they nod, smile, raise their brows
and blink, and their voice. What a person does differently in another conversation is their
`Session` (session.py); what they do differently in another take of the same one is drawn there
(which gesture, exact timing, amplitude within their range).

Habits are multipliers of the average person that behaviour.py, body.py, gesture_plan.py and
face.py describe (1.0 = that average), so each rate from the literature stays written once.
`PEOPLE` is the fixed cast of people corpora; `stranger` draws a new person for a one-off scene
(the partner of every scene, and the self of a corpus made without people).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gesticulate.synth.gestures import GESTURES, REST_POSTURES
from gesticulate.synth.handshapes import HANDSHAPES
from gesticulate.synth.voices import (
    PERSON_LEVEL_DB,
    PERSON_PITCH,
    PERSON_RATE,
    Speaker,
    voice,
)

RIGHT_HANDED_P = 0.8
EXPRESSIVENESS = (0.6, 1.0)  # a stranger's typical gesture size (x the designed poses)
EXPRESSIVENESS_SPREAD = (0.8, 1.1)  # one person's range around it
START_P = 0.8  # x expressiveness: a stranger's chance that a stressed syllable starts a gesture unit
BREATH_PERIOD = (3.5, 5.0)  # s at rest
LEAN_IN = (0.02, 0.06)  # rad forward lean while listening
HEAD_FOLLOWS_GAZE = (0.3, 0.5)  # fraction of the eyes' turn the head makes
MOOD = (0.0, 0.12)  # a stranger's baseline smile
LID_REST = (0.03, 0.1)  # resting lid droop (eyeBlink)
JAW = (0.85, 1.15)  # how wide they open the mouth for the same speech
BROW_OUTER = (0.6, 1.0)  # outer brows' share of a raise
BROW_SIDE = (0.85, 1.0)  # each side's share (brows are rarely symmetric)
SMIRK_P = 0.5  # a smile that is one-sided


@dataclass(frozen=True)
class Person:
    """Traits of the self that persist across all their scenes and takes."""

    name: str
    # voice
    voice: str  # a name of synth.voices.VOICES
    rate: float  # speaking rate, x the voice's own
    pitch: float  # x the voice's own
    level_db: float  # RMS of their speech at the microphone, dBFS
    # body
    dominant: str  # "R" | "L"
    expressiveness: tuple[float, float]  # range of a gesture's size, x the designed pose offsets
    gesture_rate: float  # chance that a stressed syllable of theirs starts a gesture unit
    repertoire: dict[str, float]  # preference for each gesture type, x the dialogue act's weights
    hand_shapes: dict[str, tuple[str, ...]]  # their own hand shapes for some gesture types
    both_hands: float  # chance a one-handed beat or open palm is done with both hands
    dominance: float  # chance a one-handed gesture is done with the dominant hand
    tempo: float  # x movement speed of gestures (shorter preparations and strokes)
    self_touch: float  # x chin touches (thinking, listening)
    postures: dict[str, float]  # rest postures they use (gestures.REST_POSTURES), with weights
    stance: float  # weight shift they favour: > 0 onto one leg, < 0 the other
    lean: float  # rad forward lean while listening
    breath_period: float  # s
    sway: float  # x body sway
    fidget: float  # x finger taps while listening
    # head
    nod_size: float  # x nod amplitudes
    nods: float  # x nod probabilities
    head_follow: float  # fraction of the eyes' turn the head makes
    head_idle: float  # x idle head motion
    head_tilt: float  # rad of habitual head roll (> 0 towards their left shoulder)
    # face
    mood: tuple[float, float]  # range of their baseline smile (a session draws within it)
    smiles: float  # x smile probabilities
    smirk: float  # chance a smile is one-sided
    smirk_left: float  # chance a one-sided smile is on their left
    brows: float  # x brow-raise probabilities and sizes
    brow_outer: float  # outer brows' share of a raise
    brow_sides: tuple[float, float]  # left and right share
    blinks: float  # x spontaneous blink rate
    lid: float  # resting lid droop
    jaw: float  # x jaw opening for the same speech
    aversion: float  # x gaze aversion rates

    def __post_init__(self) -> None:
        voice(self.voice)  # raises for an unknown voice
        if self.dominant not in ("L", "R"):
            raise ValueError(f"{self.name}: dominant hand must be 'L' or 'R', got {self.dominant!r}")
        for g in list(self.repertoire) + list(self.hand_shapes):
            if g not in GESTURES:
                raise ValueError(f"{self.name}: unknown gesture type {g!r}; types are {', '.join(GESTURES)}")
        for shapes in self.hand_shapes.values():
            for s in shapes:
                if s not in HANDSHAPES:
                    raise ValueError(f"{self.name}: unknown hand shape {s!r}; shapes are {', '.join(HANDSHAPES)}")
        if not self.postures or any(p not in REST_POSTURES for p in self.postures):
            raise ValueError(f"{self.name}: postures must name rest postures of {', '.join(REST_POSTURES)}")

    def speaker(self) -> Speaker:
        return Speaker(voice(self.voice), self.rate, self.pitch, self.level_db)

    def gesture_size(self, rng: np.random.Generator) -> float:
        return float(rng.uniform(*self.expressiveness))


def _person(name: str, **traits) -> Person:
    neutral = dict(repertoire={}, hand_shapes={}, both_hands=0.25, dominance=0.8, tempo=1.0, self_touch=1.0,
                   stance=0.0, sway=1.0, fidget=1.0, nod_size=1.0, nods=1.0, head_follow=0.4, head_idle=1.0,
                   head_tilt=0.0, smiles=1.0, smirk=SMIRK_P, smirk_left=0.5, brows=1.0, brow_outer=0.8,
                   brow_sides=(1.0, 0.92), blinks=1.0, lid=0.06, jaw=1.0, aversion=1.0)
    return Person(name, **(neutral | traits))


def _cast() -> tuple[Person, ...]:
    """The cast (people.json: each person's traits that differ from the neutral ones). Voices avoid
    HELD_OUT_VOICES, so a single corpus's held-out voices stay unheard in them."""
    data = json.loads((Path(__file__).with_name("people.json")).read_text())
    def typed(key: str, value):  # JSON has lists where the traits hold tuples
        if key == "hand_shapes":
            return {gesture: tuple(shapes) for gesture, shapes in value.items()}
        return tuple(value) if isinstance(value, list) else value

    return tuple(_person(name, **{k: typed(k, v) for k, v in traits.items()}) for name, traits in data.items())


PEOPLE: tuple[Person, ...] = _cast()
PEOPLE_BY_NAME: dict[str, Person] = {p.name: p for p in PEOPLE}


def person(name: str) -> Person:
    try:
        return PEOPLE_BY_NAME[name]
    except KeyError:
        raise KeyError(f"unknown person {name!r}; people are {', '.join(PEOPLE_BY_NAME)}") from None


def stranger(rng: np.random.Generator, voice_name: str, name: str = "stranger") -> Person:
    """A new person with average habits and their own handedness, size, posture and voice traits:
    someone met once (a partner, or the self of a corpus without people)."""
    e = float(rng.uniform(*EXPRESSIVENESS))
    return _person(
        name, voice=voice_name, rate=float(rng.uniform(*PERSON_RATE)), pitch=float(rng.uniform(*PERSON_PITCH)),
        level_db=float(rng.uniform(*PERSON_LEVEL_DB)), dominant="R" if rng.random() < RIGHT_HANDED_P else "L",
        expressiveness=(e * EXPRESSIVENESS_SPREAD[0], e * EXPRESSIVENESS_SPREAD[1]), gesture_rate=START_P * e,
        postures={p: 1.0 for p in REST_POSTURES}, stance=float(rng.uniform(-0.5, 0.5)),
        lean=float(rng.uniform(*LEAN_IN)), breath_period=float(rng.uniform(*BREATH_PERIOD)),
        head_follow=float(rng.uniform(*HEAD_FOLLOWS_GAZE)), mood=MOOD, lid=float(rng.uniform(*LID_REST)),
        jaw=float(rng.uniform(*JAW)), brow_outer=float(rng.uniform(*BROW_OUTER)),
        brow_sides=(float(rng.uniform(*BROW_SIDE)), float(rng.uniform(*BROW_SIDE))),
    )

