"""The self's body: a standing conversational posture, breathing, sway, head motion, gestures.

Built in control space (`controls`) as layers over time, then turned into the 315-d pose:
  rest     the arms' resting posture, changed now and then while listening (a posture shift)
  gesture  per arm, a target (prep -> stroke -> hold) and a weight easing it in and out of rest
  trunk    breathing, sway, a slight lean in while listening, the head: nods, following the
           eyes when they look away, idle motion (larger while speaking)
  fidgets  finger taps while listening
Every layer is smooth (eased keyframes, smoothed noise), so the pose never jumps. Who moves
(handedness, gesture habits, posture, head habits) is the plan's `Person`; how they stand at the
start is the `Session`'s.
"""

from __future__ import annotations

import numpy as np
from scipy.ndimage import uniform_filter1d

from gesticulate.data.layout import FPS
from gesticulate.synth.behaviour import Plan
from gesticulate.synth.controls import ARM, HAND, INDEX, N_CONTROLS, SIDES, to_pose
from gesticulate.synth.conversation import SELF
from gesticulate.synth.curves import bump, keyframes, min_jerk, slow_noise
from gesticulate.synth.gesture_plan import Unit, plan_units
from gesticulate.synth.gestures import REST_POSTURES, ArmPose
from gesticulate.synth.handshapes import handshape
from gesticulate.synth.people import Person
from gesticulate.synth.session import Session, weighted_choice
from gesticulate.synth.timing import activity, frame_times

POSTURE_SHIFT_PER_S = 1.0 / 25.0  # while listening
POSTURE_SHIFT_TIME = (1.0, 1.6)  # s
BREATH_SLOWER_SPEAKING = 0.7  # speech stretches the breathing cycle
ACTIVITY_WINDOW = 1.0  # s: how quickly the body settles from speaking to listening
TALKING_HALF_THE_TIME = 0.5  # voicing this fraction of the window counts as fully speaking
POSTURE_SHIFT_CLEAR = (0.5, 1.0, 2.0)  # s kept clear of gestures, of own turns, of the last shift
SWAY = 0.004  # m of sway (root), x the person's
SWAY_SMOOTHNESS = 90.0  # frames
HEAD_IDLE = {"head_yaw": (0.015, 0.06), "head_pitch": (0.012, 0.035), "head_roll": (0.012, 0.03)}  # rad (listen, speak), x the person's
HEAD_SMOOTHNESS = 25.0  # frames
SPINE_IDLE = {"spine_yaw": (0.005, 0.03), "spine_roll": (0.005, 0.015)}
GAZE_TO_RAD = 0.6  # an eyeLook of 1 is about this many rad
HEAD_TURN_TIME = 0.25  # s for the head to follow the eyes
HEAD_BEAT_P = 0.3  # a small head beat on a stressed syllable (x the person's nods)
HEAD_BEAT = (0.015, 0.035)
NOD_DECAY = 0.7  # each further nod of a series is smaller
FINGER_TAPS_PER_S = 0.02  # x the person's fidget
FINGER_TAP_RATE = (2.5, 4.0)  # Hz
FINGER_TAP_TIME = (1.0, 2.5)  # s
WEIGHT_SHIFT = 0.015  # m of root shift per unit of weight on one leg
STANCE_SHIFT = 0.5  # +- weight change of a posture shift around the person's favourite stance


def _side_vector(pose: ArmPose, shape: str) -> np.ndarray:
    hand = handshape(shape)
    return np.concatenate([pose.vector(), [hand[k] for k in HAND]])


def _posture(name: str, person: Person) -> dict[str, np.ndarray]:
    """A rest posture; where one hand waits in front, it is the dominant one."""
    left, right, shape = REST_POSTURES[name]
    if person.dominant == "R":
        left, right = right, left
    return {"L": _side_vector(left, shape), "R": _side_vector(right, shape)}


def animate_body(pl: Plan, loudness: np.ndarray, rng: np.random.Generator, session: Session) -> np.ndarray:
    """(frames, 315) body poses for one take."""
    t = frame_times(pl.frames)
    person = pl.person
    speaking = uniform_filter1d(activity(pl.placed, SELF, pl.frames), max(1, int(ACTIVITY_WINDOW * FPS)))
    speaking = np.clip(speaking / TALKING_HALF_THE_TIME, 0.0, 1.0)
    units = plan_units(rng, pl, loudness, person, session)
    c = np.zeros((pl.frames, N_CONTROLS))
    rest, weight = _rest_layer(rng, pl, t, units, session)
    arms = _gesture_layer(t, units, rest)
    width = len(ARM) + len(HAND)
    for k, side in enumerate(SIDES):
        names = [f"{side}_{n}" for n in ARM + HAND]
        c[:, [INDEX[n] for n in names]] = arms[:, k * width:(k + 1) * width]
    c[:, INDEX["weight"]] = weight
    _trunk(c, rng, pl, t, person, speaking, units)
    _finger_taps(c, rng, pl, t, units)
    return to_pose(c)


def _rest_layer(rng: np.random.Generator, pl: Plan, t: np.ndarray, units: list[Unit],
                session: Session) -> tuple[np.ndarray, np.ndarray]:
    """(T, 2 * 15) resting arm controls (L then R) and (T,) weight shift, with posture shifts."""
    person = pl.person
    current = _posture(session.posture, person)
    w = session.weight
    keys_t, keys_v, keys_w = [0.0], [np.concatenate([current["L"], current["R"]])], [w]
    gesture, turn, spacing = POSTURE_SHIFT_CLEAR
    busy = [(u.prep_start - gesture, u.retract_end + gesture) for u in units]
    busy += [(s.start - turn, s.end + turn) for s in pl.self_turns]
    n = rng.poisson(POSTURE_SHIFT_PER_S * pl.duration)
    for s in sorted(rng.uniform(0.0, pl.duration, n)):
        d = rng.uniform(*POSTURE_SHIFT_TIME)
        if s <= keys_t[-1] + spacing or s + d >= pl.duration or any(a < s + d and s < b for a, b in busy):
            continue
        nxt = _posture(weighted_choice(rng, person.postures), person)
        w_next = float(np.clip(person.stance + rng.uniform(-STANCE_SHIFT, STANCE_SHIFT), -1.0, 1.0))
        keys_t += [s, s + d]
        keys_v += [keys_v[-1], np.concatenate([nxt["L"], nxt["R"]])]
        keys_w += [keys_w[-1], w_next]
    rest = keyframes(np.array(keys_t), np.array(keys_v), t)
    weight = keyframes(np.array(keys_t), np.array(keys_w)[:, None], t)[:, 0]
    return rest, weight


def _gesture_layer(t: np.ndarray, units: list[Unit], rest: np.ndarray) -> np.ndarray:
    """Rest blended towards each unit's target by an eased weight, per side."""
    width = len(ARM) + len(HAND)
    out = rest.copy()
    n_arm = len(ARM)
    for k, side in enumerate(SIDES):
        mine = [u for u in units if side in u.hands]
        if not mine:
            continue
        r = rest[:, k * width:(k + 1) * width]
        weight = np.zeros(len(t))
        keys_t: list[float] = []
        keys_v: list[np.ndarray] = []
        chain_start = 0
        for i, u in enumerate(mine):
            f = int(np.clip(u.prep_start * FPS, 0, len(t) - 1))
            base = r[f]
            g = u.gesture
            designed = g.prep.vector()
            prep = _side_vector(g.prep, g.shapes[0])
            prep[:n_arm] = base[:n_arm] + u.size * (designed - base[:n_arm]) + u.jitter
            chained_in = i > 0 and u.prep_start < mine[i - 1].retract_end
            chained_out = i + 1 < len(mine) and mine[i + 1].prep_start < u.retract_end
            if not chained_in:  # from rest; a chained unit moves on from the last one's hold instead
                chain_start = i
                keys_t.append(u.prep_start)
                keys_v.append(prep)
            keys_t.append(u.stroke_start)
            keys_v.append(prep)
            last = prep
            for j, (apex, amp) in enumerate(zip(u.apexes, u.amplitudes)):
                stroke = _side_vector(g.stroke, g.shapes[j % len(g.shapes)])
                stroke[:n_arm] = prep[:n_arm] + amp * (stroke[:n_arm] - designed)  # the stroke as designed, scaled
                if j:
                    back = prep.copy()
                    back[n_arm:] = stroke[n_arm:]  # the next count's fingers form on the way back
                    keys_t.append(0.5 * (u.apexes[j - 1] + apex))
                    keys_v.append(back)
                keys_t.append(apex)
                keys_v.append(stroke)
                last = stroke
            if g.oscillate:
                dev = ARM.index("wrist_dev")
                for s, when in enumerate(np.arange(u.apexes[-1] + 0.2, u.hold_end - 0.1, 0.2)):
                    wave = last.copy()
                    wave[dev] += g.oscillate * (1 if s % 2 == 0 else -1)
                    keys_t.append(when)
                    keys_v.append(wave)
            keys_t.append(u.hold_end)
            keys_v.append(last)
            if not chained_out:
                keys_t.append(u.retract_end)
                keys_v.append(last)
                first = mine[chain_start]
                weight = np.maximum(weight, bump(t, first.prep_start, first.stroke_start - first.prep_start,
                                                 u.hold_end - first.stroke_start, u.retract_end - u.hold_end))
        order = np.argsort(keys_t, kind="stable")
        times = np.array(keys_t)[order]
        times = np.maximum.accumulate(times)
        target = keyframes(times, np.array(keys_v)[order], t)
        out[:, k * width:(k + 1) * width] = r + weight[:, None] * (target - r)
    return out


def _nod_curve(pl: Plan, t: np.ndarray) -> np.ndarray:
    out = np.zeros(len(t))
    for n in pl.nods:
        t0 = n.time - n.period / 2
        u = (t - t0) / n.period
        inside = (u >= 0) & (u < n.count)
        if not inside.any():
            continue
        k = np.floor(u[inside])
        out[inside] += n.amplitude * NOD_DECAY**k * np.sin(np.pi * (u[inside] - k)) ** 2
    return out


def _trunk(c: np.ndarray, rng: np.random.Generator, pl: Plan, t: np.ndarray, person: Person,
           speaking: np.ndarray, units: list[Unit]) -> None:
    n = len(t)
    mix = lambda pair: pair[0] + (pair[1] - pair[0]) * speaking  # noqa: E731 (listen -> speak)
    rate = (1.0 / person.breath_period) * (1.0 - (1.0 - BREATH_SLOWER_SPEAKING) * speaking)
    phase = 2 * np.pi * np.cumsum(rate) / FPS + rng.uniform(0, 2 * np.pi)
    c[:, INDEX["breath"]] = 0.5 - 0.5 * np.cos(phase)
    sway = SWAY * person.sway * slow_noise(rng, n, SWAY_SMOOTHNESS, 3)
    c[:, INDEX["root_x"]] = sway[:, 0] + WEIGHT_SHIFT * c[:, INDEX["weight"]]
    c[:, INDEX["root_z"]] = sway[:, 1]
    c[:, INDEX["root_yaw"]] = 2.0 * sway[:, 2]
    for name, pair in SPINE_IDLE.items():
        c[:, INDEX[name]] = mix(pair) * slow_noise(rng, n, HEAD_SMOOTHNESS * 2)[:, 0]
    c[:, INDEX["spine_pitch"]] = person.lean * (1.0 - speaking)
    for name, pair in HEAD_IDLE.items():
        c[:, INDEX[name]] = person.head_idle * mix(pair) * slow_noise(rng, n, HEAD_SMOOTHNESS)[:, 0]
    c[:, INDEX["head_roll"]] += person.head_tilt
    # the head follows the eyes when they look away
    keys_t, keys_v = [0.0], [(0.0, 0.0)]
    for g in pl.gaze:
        if g.start <= keys_t[-1]:
            continue
        end = max(g.end, g.start + HEAD_TURN_TIME)
        keys_t += [g.start, g.start + HEAD_TURN_TIME, end, end + HEAD_TURN_TIME]
        keys_v += [(0.0, 0.0), (g.yaw, g.pitch), (g.yaw, g.pitch), (0.0, 0.0)]
    look = keyframes(np.array(keys_t), np.array(keys_v), t) * person.head_follow * GAZE_TO_RAD
    c[:, INDEX["head_yaw"]] += look[:, 0]
    c[:, INDEX["head_pitch"]] += -look[:, 1]  # looking up tips the head back
    c[:, INDEX["head_pitch"]] += _nod_curve(pl, t)
    for s in pl.syllables:
        if s.stressed and rng.random() < min(1.0, HEAD_BEAT_P * person.nods):
            c[:, INDEX["head_pitch"]] += person.nod_size * rng.uniform(*HEAD_BEAT) * bump(t, s.time - 0.1, 0.1, 0.0, 0.2)
    for u in units:
        env = bump(t, u.stroke_start, u.apexes[0] - u.stroke_start, u.hold_end - u.apexes[0],
                   u.retract_end - u.hold_end)
        for name, value in u.gesture.trunk.items():
            c[:, INDEX[name]] += (u.sign if name == "head_roll" else 1.0) * value * u.size * env


def _finger_taps(c: np.ndarray, rng: np.random.Generator, pl: Plan, t: np.ndarray, units: list[Unit]) -> None:
    """A few fingers tapping now and then while listening (a fidget), never during a gesture."""
    busy = [(u.prep_start, u.retract_end) for u in units] + [(s.start - 0.5, s.end + 0.5) for s in pl.self_turns]
    for s in sorted(rng.uniform(0.0, pl.duration, rng.poisson(FINGER_TAPS_PER_S * pl.person.fidget * pl.duration))):
        d = rng.uniform(*FINGER_TAP_TIME)
        if any(a < s + d and s < b for a, b in busy):
            continue
        side = SIDES[int(rng.integers(2))]
        hz = rng.uniform(*FINGER_TAP_RATE)
        env = min_jerk((t - s) / 0.3) * (1.0 - min_jerk((t - s - d + 0.3) / 0.3))
        for k, finger in enumerate(("index", "middle", "ring")):
            wave = 0.5 - 0.5 * np.cos(2 * np.pi * hz * (t - s) - 0.8 * k)
            c[:, INDEX[f"{side}_{finger}"]] += 0.25 * env * wave
