"""A person's state in one conversation: how they stand that day, their mood, their energy.

Drawn once a scene from the person's own ranges and shared by the scene's takes: a take is the
same person in the same conversation again, so it re-draws only the moment-to-moment choices
(which gesture, exact timing, amplitude, blinks, glances), not the day. Another scene of the same
person is another day.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gesticulate.synth.people import Person

STANCE_JITTER = 0.25  # the day's weight shift around the person's favourite
ENERGY = (0.85, 1.15)  # x the person's gesture sizes and rate: livelier some days than others
LID_JITTER = (0.8, 1.25)  # tiredness, x the person's resting lid droop


@dataclass(frozen=True)
class Session:
    posture: str  # the rest posture they stand in at the start (gestures.REST_POSTURES)
    weight: float  # their weight shift at the start
    mood: float  # baseline smile
    energy: float  # x gesture size and rate
    lid: float  # resting lid droop


def weighted_choice(rng: np.random.Generator, weights: dict[str, float]) -> str:
    names = list(weights)
    p = np.array([weights[n] for n in names], float)
    return names[int(rng.choice(len(names), p=p / p.sum()))]


def draw_session(person: Person, rng: np.random.Generator) -> Session:
    """The person's state in one scene."""
    return Session(
        posture=weighted_choice(rng, person.postures),
        weight=float(np.clip(person.stance + rng.normal(0.0, STANCE_JITTER), -1.0, 1.0)),
        mood=float(rng.uniform(*person.mood)),
        energy=float(rng.uniform(*ENERGY)),
        lid=float(person.lid * rng.uniform(*LID_JITTER)),
    )
