"""The self's nonverbal behaviour as events: gaze shifts, nods, brow raises, smiles, blinks.

Face and body read the same plan, so a glance away turns the head too and a nod comes with the
"yeah" it belongs to. All choices are random draws (`rng` is the motion take's): the same
conversation gives different behaviour in different takes, as it does in people. Rates and
probabilities are rough figures from the conversation literature (blinks 15-20/min, more at the end
of a turn; gaze averted at turn starts and while thinking, back on the partner at turn ends; nods
and smiles mostly while listening) for the average person; a `Person`'s habits scale them, and
the `Session` sets the take's baseline smile.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gesticulate.synth.conversation import PARTNER, SELF, Placed, pauses
from gesticulate.synth.people import Person
from gesticulate.synth.session import Session
from gesticulate.synth.timing import Syllable

TURN_JOIN = 1.0  # s: lines of one speaker closer than this belong to one turn
BLINKS_PER_S = 9.0 / 60.0  # spontaneous; line ends and gaze shifts add more (15-20/min in all)
BLINK_REFRACTORY = 0.35
BLINK_AT_LINE_END_P = 0.35
BLINK_WITH_GAZE_SHIFT_P = 0.3
AVERT_AT_TURN_START_P = 0.7
AVERT_WHILE_SPEAKING_PER_S = 0.12
AVERT_WHILE_LISTENING_PER_S = 0.02
LOOK_BACK_BEFORE_TURN_END = 0.8  # s: speakers look at the listener when handing the turn over
NOD_AT_PARTNER_PAUSE_P = 0.35
NOD_AT_PARTNER_TURN_END_P = 0.3
NOD_WITH_BACKCHANNEL_P = 0.7
NOD_ON_STRESS_P = 0.12
BROW_ON_STRESS_P = 0.3
BROW_PROMINENCE = 1.0  # z-score of a syllable strong enough for a brow raise
BROW_ON_QUESTION_P = 0.7
BROW_LISTENING_P = 0.12
FROWN_WHILE_THINKING_P = 0.5
SMILE_ON_BACKCHANNEL_P = 0.6
SMILE_ON_OWN_JOKE_P = 0.85
LAUGH_AT_PARTNER_JOKE_P = 0.8
SMILE_WHILE_LISTENING_PER_S = 0.03
_WARM_WORDS = ("funny", "hilarious", "love", "lovely", "sweet", "nice", "great", "amazing", "lucky", "ha")
SMILE_ON_WARM_REACTION_P = 0.7


@dataclass(frozen=True)
class Span:
    start: float
    end: float


@dataclass(frozen=True)
class GazeShift:
    start: float
    end: float
    yaw: float  # eye rotation towards the avatar's own left (> 0) or right (< 0), in eyeLook units 0..1
    pitch: float  # up (> 0) or down (< 0)


@dataclass(frozen=True)
class Nod:
    time: float  # s, the first down-swing's bottom
    amplitude: float  # rad of head pitch
    count: int
    period: float  # s a nod


@dataclass(frozen=True)
class Brow:
    time: float  # s, when the raise peaks
    amplitude: float  # > 0 raise, < 0 knit (browDown)
    hold: float  # s


@dataclass(frozen=True)
class Smile:
    start: float
    end: float
    amplitude: float
    left: float  # gain of the avatar's left corner (a smirk has one side well above the other)
    right: float


@dataclass
class Plan:
    frames: int
    duration: float
    placed: list[Placed]
    syllables: list[Syllable]
    person: Person  # whose habits
    self_turns: list[Span] = field(default_factory=list)
    partner_turns: list[Span] = field(default_factory=list)
    thinking: list[Span] = field(default_factory=list)  # the self's openers ("hmm, let me think")
    gaze: list[GazeShift] = field(default_factory=list)
    nods: list[Nod] = field(default_factory=list)
    brows: list[Brow] = field(default_factory=list)
    smiles: list[Smile] = field(default_factory=list)
    blinks: list[float] = field(default_factory=list)
    mood: float = 0.0  # the take's baseline smile (the session's)

    def lines(self, speaker: int, backchannels: bool = True) -> list[Placed]:
        return [p for p in self.placed if p.speaker == speaker and (backchannels or p.act != "backchannel")]


def _turns(lines: list[Placed]) -> list[Span]:
    spans: list[Span] = []
    for p in sorted(lines, key=lambda q: q.start):
        if spans and p.start - spans[-1].end < TURN_JOIN:
            spans[-1] = Span(spans[-1].start, max(spans[-1].end, p.end))
        else:
            spans.append(Span(p.start, p.end))
    return spans


def _poisson(rng: np.random.Generator, rate: float, start: float, end: float) -> list[float]:
    n = rng.poisson(max(rate * (end - start), 0.0))
    return sorted(rng.uniform(start, end, n).tolist()) if end > start else []


def _aversion(rng: np.random.Generator, start: float, length: float, upward: float = 0.3) -> GazeShift:
    side = rng.choice([-1.0, 1.0])
    pitch = rng.uniform(-0.3, 0.6) if rng.random() < 0.5 + upward else rng.uniform(-0.5, 0.1)
    return GazeShift(start, start + length, side * rng.uniform(0.25, 0.7), pitch)


def _p(p: float, habit: float) -> float:
    """A probability of the average person, scaled by a person's habit."""
    return min(1.0, p * habit)


def plan(rng: np.random.Generator, placed: list[Placed], syllables: list[Syllable], frames: int,
         duration: float, person: Person, session: Session) -> Plan:
    """Draw the self's behaviour for one take of a scene."""
    pl = Plan(frames, duration, placed, syllables, person, mood=session.mood)
    self_lines = pl.lines(SELF, backchannels=False)
    partner_lines = pl.lines(PARTNER, backchannels=False)
    pl.self_turns, pl.partner_turns = _turns(self_lines), _turns(partner_lines)
    pl.thinking = [Span(p.start, p.end) for p in self_lines if p.act == "opener"]
    _gaze(rng, pl)
    _nods(rng, pl)
    _brows(rng, pl)
    _smiles(rng, pl)
    _blinks(rng, pl)
    return pl


def _gaze(rng: np.random.Generator, pl: Plan) -> None:
    habit = pl.person.aversion
    shifts: list[GazeShift] = []
    thinking_starts = {round(s.start, 3) for s in pl.thinking}
    for turn in pl.self_turns:
        t_end = turn.end - LOOK_BACK_BEFORE_TURN_END
        t = turn.start
        if rng.random() < _p(AVERT_AT_TURN_START_P, habit) or round(turn.start, 3) in thinking_starts:
            length = rng.uniform(0.6, 2.0)
            start = turn.start - rng.uniform(0.1, 0.4)
            g = _aversion(rng, start, min(length, max(t_end - start, 0.4)), upward=0.4)
            shifts.append(g)
            t = g.end
        for s in _poisson(rng, AVERT_WHILE_SPEAKING_PER_S * habit, t + 0.5, t_end):
            if shifts and s < shifts[-1].end + 0.5:
                continue
            shifts.append(_aversion(rng, s, min(rng.uniform(0.3, 1.0), max(t_end - s, 0.3))))
    for s in _poisson(rng, AVERT_WHILE_LISTENING_PER_S * habit, 0.0, pl.duration):
        if not any(t.start - 0.5 < s < t.end for t in pl.self_turns):
            shifts.append(_aversion(rng, s, rng.uniform(0.3, 0.8), upward=0.0))
    pl.gaze = sorted(shifts, key=lambda g: g.start)


def _nods(rng: np.random.Generator, pl: Plan) -> None:
    nods: list[Nod] = []
    habit, size = pl.person.nods, pl.person.nod_size

    def nod(t: float, big: bool) -> None:
        amp = size * (rng.uniform(0.06, 0.14) if big else rng.uniform(0.03, 0.07))
        nods.append(Nod(t, amp, int(rng.choice([1, 1, 2, 2, 3])) if big else 1, rng.uniform(0.35, 0.55)))

    for p in pl.lines(PARTNER, backchannels=False):
        for pause in pauses(p):
            if rng.random() < _p(NOD_AT_PARTNER_PAUSE_P, habit):
                nod(pause + rng.uniform(0.0, 0.2), True)
    for turn in pl.partner_turns:
        if rng.random() < _p(NOD_AT_PARTNER_TURN_END_P, habit):
            nod(turn.end - rng.uniform(0.0, 0.4), True)
    for p in pl.lines(SELF):
        if p.act == "backchannel" and rng.random() < _p(NOD_WITH_BACKCHANNEL_P, habit):
            nod(p.start + rng.uniform(0.0, 0.15), True)
    for s in pl.syllables:
        if s.stressed and rng.random() < _p(NOD_ON_STRESS_P, habit):
            nod(s.time, False)
    nods.sort(key=lambda n: n.time)
    kept: list[Nod] = []
    for n in nods:  # a new nod only once the previous one is over
        if not kept or n.time > kept[-1].time + kept[-1].count * kept[-1].period:
            kept.append(n)
    pl.nods = kept


def _brows(rng: np.random.Generator, pl: Plan) -> None:
    brows: list[Brow] = []
    habit = pl.person.brows
    size = min(habit, 1.25)  # livelier brows also raise a little higher
    for s in pl.syllables:
        if s.stressed and s.prominence > BROW_PROMINENCE and rng.random() < _p(BROW_ON_STRESS_P, habit):
            brows.append(Brow(s.time, size * rng.uniform(0.3, 0.7), rng.uniform(0.05, 0.25)))
    for p in pl.lines(SELF, backchannels=False):
        if p.is_question and rng.random() < _p(BROW_ON_QUESTION_P, habit):
            brows.append(Brow(p.end - rng.uniform(0.2, 0.5), size * rng.uniform(0.4, 0.8), rng.uniform(0.5, 1.2)))
    for p in pl.lines(PARTNER, backchannels=False):
        if rng.random() < _p(BROW_LISTENING_P, habit) or (p.is_question and rng.random() < _p(BROW_ON_QUESTION_P / 2, habit)):
            brows.append(Brow(rng.uniform(p.start, p.end), size * rng.uniform(0.2, 0.5), rng.uniform(0.1, 0.5)))
    for span in pl.thinking:
        if rng.random() < _p(FROWN_WHILE_THINKING_P, habit):
            brows.append(Brow(span.start + 0.2, -size * rng.uniform(0.2, 0.5), span.end - span.start))
    pl.brows = sorted(brows, key=lambda b: b.time)


def _sides(rng: np.random.Generator, person: Person) -> tuple[float, float]:
    if rng.random() < person.smirk:
        strong, weak = rng.uniform(0.8, 1.0), rng.uniform(0.0, 0.35)
        return (strong, weak) if rng.random() < person.smirk_left else (weak, strong)
    a = rng.uniform(0.85, 1.0)
    return a, a * rng.uniform(0.85, 1.0)


def _smiles(rng: np.random.Generator, pl: Plan) -> None:
    smiles: list[Smile] = []
    habit = pl.person.smiles

    def smile(start: float, end: float, lo: float, hi: float) -> None:
        left, right = _sides(rng, pl.person)
        smiles.append(Smile(start, end, rng.uniform(lo, hi), left, right))

    for p in pl.lines(SELF):
        warm = any(w in p.utt.text.lower() for w in _WARM_WORDS)
        if p.act == "backchannel" and rng.random() < _p(SMILE_ON_BACKCHANNEL_P, habit):
            smile(p.start - 0.3, p.end + rng.uniform(0.3, 1.0), 0.25, 0.6)
        elif p.act == "joke" and rng.random() < _p(SMILE_ON_OWN_JOKE_P, habit):
            smile(p.start + p.utt.duration * rng.uniform(0.0, 0.6), p.end + rng.uniform(0.8, 2.0), 0.35, 0.8)
        elif p.act == "reaction" and warm and rng.random() < _p(SMILE_ON_WARM_REACTION_P, habit):
            smile(p.start - 0.2, p.end + rng.uniform(0.3, 1.2), 0.3, 0.7)
    for p in pl.lines(PARTNER, backchannels=False):
        if p.act == "joke" and rng.random() < _p(LAUGH_AT_PARTNER_JOKE_P, habit):
            smile(p.end - rng.uniform(0.2, 0.8), p.end + rng.uniform(1.0, 3.0), 0.5, 0.95)
    talking = [(t.start, t.end) for t in pl.self_turns]
    for s in _poisson(rng, SMILE_WHILE_LISTENING_PER_S * habit, 0.0, pl.duration):
        if not any(a - 0.5 < s < b for a, b in talking):
            smile(s, s + rng.uniform(1.0, 3.0), 0.15, 0.4)
    pl.smiles = sorted(smiles, key=lambda s: s.start)


def _blinks(rng: np.random.Generator, pl: Plan) -> None:
    times = _poisson(rng, BLINKS_PER_S * pl.person.blinks, 0.0, pl.duration)
    for p in pl.lines(SELF, backchannels=False):
        if rng.random() < BLINK_AT_LINE_END_P:
            times.append(p.end + rng.uniform(0.0, 0.3))
    for g in pl.gaze:
        if rng.random() < BLINK_WITH_GAZE_SHIFT_P:
            times.append(g.start + rng.uniform(-0.05, 0.1))
    kept: list[float] = []
    for t in sorted(times):
        if 0.0 <= t < pl.duration and (not kept or t - kept[-1] >= BLINK_REFRACTORY):
            kept.append(t)
    pl.blinks = kept
