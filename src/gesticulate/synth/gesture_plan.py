"""When the self gestures: gesture units timed so that each stroke's apex lands on a stressed
syllable (McNeill; Loehr 2004: apexes align with pitch accents), with preparation before and a
hold and retraction after; beats repeat on the following stresses. Listening brings only the
occasional self-touch. The person decides how often, how big, how fast, with which hand and
which gestures and hand shapes; a take re-draws the choices within that. People tend to make the
same gesture with the same words (McNeill's catchments), so each line has a habitual gesture of
the person's, which a take's first gesture of the line is more often than not.
"""

from __future__ import annotations

import zlib
from dataclasses import dataclass, replace

import numpy as np

from gesticulate.data.layout import FPS
from gesticulate.synth.behaviour import Plan
from gesticulate.synth.conversation import SELF
from gesticulate.synth.gestures import (
    GESTURES,
    REST_POSTURES,
    GestureType,
    draw_gesture,
)
from gesticulate.synth.handshapes import handshape
from gesticulate.synth.people import Person
from gesticulate.synth.session import Session

PREP = (0.3, 1.0)  # s from rest (or the last gesture) to the stroke's start
STROKE = (0.15, 0.5)  # s of the stroke itself, ending at the apex
MEAN_RATE = 2.0  # rad/s (x the person's tempo): a movement takes (largest joint-angle change) / rate, within the ranges
SHAPE_RATE = 4.0  # curl units/s: the fingers change shape at about this rate
RETRACT = (0.4, 0.7)  # s back to rest
APEX_JITTER = 0.03  # s: apexes scatter around the syllable's peak
REPEAT_WITHIN = (0.3, 1.2)  # s: a beat repeats on a stressed syllable this far from the last stroke
REPEAT_P = 0.7
MAX_STROKES = 4
MIN_GAP = 0.1  # s between one unit's hold and the next unit's preparation
OPENER_THINKING_P = 0.35  # chin touch while saying "hmm, let me think" (x the person's self-touch)
SELF_TOUCH_WHILE_LISTENING_PER_S = 0.008
SELF_TOUCH_HOLD = (2.0, 5.0)
STROKE_AMPLITUDE = (0.5, 0.5)  # a + b * loudness
STROKE_AMPLITUDE_RANGE = (0.4, 1.2)
CHAIN_WITHIN = 1.0  # s: a unit this soon after the last one starts from its pose, not from rest
HABIT_P = 0.7  # the first unit of a line is the person's habitual gesture for that line
_RESTS = np.array([pose.vector() for pair in REST_POSTURES.values() for pose in pair[:2]])


@dataclass
class Unit:
    gesture: GestureType
    hands: tuple[str, ...]  # "L" and/or "R"
    prep_start: float
    stroke_start: float
    apexes: list[float]
    amplitudes: list[float]
    hold_end: float
    retract_end: float
    size: float  # how far from rest the preparation goes
    jitter: np.ndarray  # offsets added to the arm poses (controls.ARM order)
    sign: float  # mirror of the trunk extras (head tilt to one side or the other)


def _jitter(rng: np.random.Generator) -> np.ndarray:
    # down, forward, twist, elbow, pronation, wrist flex, wrist deviation, shrug
    return rng.normal(0.0, [0.05, 0.06, 0.06, 0.08, 0.1, 0.06, 0.05, 0.0])


def _amplitude(loudness: np.ndarray, t: float) -> float:
    f = int(np.clip(t * FPS, 0, len(loudness) - 1))
    return float(np.clip(STROKE_AMPLITUDE[0] + STROKE_AMPLITUDE[1] * loudness[f], *STROKE_AMPLITUDE_RANGE))


def _hands(rng: np.random.Generator, g: GestureType, person: Person) -> tuple[str, ...]:
    if g.both_hands or (g.name in ("beat", "open_palm") and rng.random() < person.both_hands):
        return ("L", "R")
    other = "L" if person.dominant == "R" else "R"
    return (person.dominant,) if rng.random() < person.dominance else (other,)


def _travel(a: np.ndarray, b: np.ndarray, limits: tuple[float, float], rng: np.random.Generator,
            tempo: float) -> float:
    """Seconds to move between two arm poses (or from the farthest of several) at about MEAN_RATE x tempo."""
    return float(np.clip(np.abs(np.atleast_2d(a) - b).max() / (MEAN_RATE * tempo) * rng.uniform(0.85, 1.15),
                         *limits))


def _habitual(person: Person, text: str, act: str) -> GestureType | None:
    """The gesture this person tends to make with these words: the same in every scene and take."""
    key = zlib.crc32(f"{person!r}|{text}".encode())
    return draw_gesture(np.random.default_rng(key), act, person.repertoire)


def _own(g: GestureType, person: Person) -> GestureType:
    """The gesture type with the person's own hand shapes for it."""
    return replace(g, shapes=person.hand_shapes[g.name]) if g.name in person.hand_shapes else g


def _unit(rng: np.random.Generator, g: GestureType, hands: tuple[str, ...], apexes: list[float],
          amplitudes: list[float], size: float, start_from: np.ndarray, tempo: float,
          hold: float | None = None) -> Unit:
    stroke = _travel(g.prep.vector(), g.stroke.vector(), STROKE, rng, tempo)
    prep = _travel(start_from, g.prep.vector(), PREP, rng, tempo)
    stroke_start = apexes[0] - stroke
    hold_end = apexes[-1] + (hold if hold is not None else rng.uniform(*g.hold) / tempo)
    retract = _travel(_RESTS, g.stroke.vector(), RETRACT, rng, tempo)
    return Unit(g, hands, stroke_start - prep, stroke_start, apexes, amplitudes, hold_end,
                hold_end + retract, size, _jitter(rng), float(rng.choice([-1.0, 1.0])))


def plan_units(rng: np.random.Generator, pl: Plan, loudness: np.ndarray, person: Person,
               session: Session) -> list[Unit]:
    """The take's gesture units, in time order, none overlapping the previous one's hold."""
    units: list[Unit] = []
    tempo = person.tempo
    start_p = min(1.0, person.gesture_rate * session.energy)
    last_end = -np.inf  # hold end of the last unit

    def free(start: float) -> bool:
        return start >= last_end + MIN_GAP

    for idx, p in enumerate(pl.placed):
        if p.speaker != SELF or p.act == "backchannel":
            continue
        if p.act == "opener":
            if rng.random() < min(1.0, OPENER_THINKING_P * person.self_touch):
                g = _own(GESTURES["chin_touch"], person)
                hands = _hands(rng, g, person)
                u = _unit(rng, g, hands, [p.start + 0.3], [1.0], person.gesture_size(rng) * session.energy,
                          _start_from(units, p.start, hands), tempo, hold=max(p.end - p.start, 0.5))
                if free(u.prep_start):
                    units.append(u)
                    last_end = u.hold_end
            continue
        stresses = [s for s in pl.syllables if s.line == idx and s.stressed]
        habit = _habitual(person, p.utt.text, p.act)
        i = 0
        while i < len(stresses):
            if rng.random() >= start_p:
                i += 1
                continue
            first = habit is not None and rng.random() < HABIT_P
            g = habit if first else draw_gesture(rng, p.act, person.repertoire)
            habit = None  # the words' gesture comes once; the beats after it vary
            if g is None:
                break
            g = _own(g, person)
            times = [stresses[i].time + rng.normal(0.0, APEX_JITTER)]
            j = i + 1
            shortest = max(REPEAT_WITHIN[0], 2 * _travel(g.prep.vector(), g.stroke.vector(), STROKE, rng, tempo),
                           2 * _shape_change(g) / SHAPE_RATE)
            while (g.repeats and j < len(stresses) and len(times) < MAX_STROKES
                   and shortest <= stresses[j].time - times[-1] < REPEAT_WITHIN[1] and rng.random() < REPEAT_P):
                times.append(stresses[j].time + rng.normal(0.0, APEX_JITTER))
                j += 1
            hands = _hands(rng, g, person)
            u = _unit(rng, g, hands, times, [_amplitude(loudness, a) for a in times],
                      person.gesture_size(rng) * session.energy, _start_from(units, times[0], hands), tempo)
            if free(u.prep_start):
                units.append(u)
                last_end = u.hold_end
                i = j
            else:
                i += 1
    talking = [(t.start - 1.0, t.end + 1.0) for t in pl.self_turns]
    for s in _poisson_times(rng, SELF_TOUCH_WHILE_LISTENING_PER_S * person.self_touch, pl.duration):
        if any(a < s < b for a, b in talking):
            continue
        g = _own(GESTURES["chin_touch"], person)
        u = _unit(rng, g, _hands(rng, g, person), [s], [1.0], 0.9, _RESTS, tempo, hold=rng.uniform(*SELF_TOUCH_HOLD))
        busy = [(v.prep_start - MIN_GAP, v.retract_end + MIN_GAP) for v in units] + talking
        if not any(a < u.retract_end and u.prep_start < b for a, b in busy):
            units.append(u)
    units.sort(key=lambda u: u.prep_start)
    return units


def _shape_change(g: GestureType) -> float:
    """The largest finger-control change between the gesture's successive hand shapes."""
    shapes = [np.array(list(handshape(n).values())) for n in g.shapes]
    return max((np.abs(a - b).max() for a, b in zip(shapes, shapes[1:])), default=0.0)


def _start_from(units: list[Unit], apex: float, hands: tuple[str, ...]) -> np.ndarray:
    """Arm poses a new unit may start from: the last unit's stroke if it was recent and used the
    same hands, else (also) the rest postures."""
    if units and apex - units[-1].hold_end < CHAIN_WITHIN + PREP[1]:
        last = units[-1].gesture.stroke.vector()[None]
        return last if set(hands) <= set(units[-1].hands) else np.concatenate([last, _RESTS])
    return _RESTS


def _poisson_times(rng: np.random.Generator, rate: float, duration: float) -> list[float]:
    return sorted(rng.uniform(0.0, duration, rng.poisson(rate * duration)).tolist())
