"""The self's face: 52 ARKit coefficients a frame, from the speech timing and the behaviour plan.

Layers, each written into its own channels (or added, then clipped to [0, 1]): lip sync from the
self's phones (`visemes`), louder speech opening the jaw further; blinks; gaze (eyeLook*), on the
partner (straight ahead) unless averted; brows; smiles and smirks with the cheeks and eyes that
come with them; a little idle motion so the face is never frozen. How wide the mouth opens, how
the brows share a raise and how the lids rest are the person's (and the session's).
"""

from __future__ import annotations

import numpy as np

from gesticulate.rig.blendshapes import FACE_DIM, blendshape_index
from gesticulate.synth.behaviour import Plan
from gesticulate.synth.conversation import SELF
from gesticulate.synth.curves import bump, keyframes, slow_noise
from gesticulate.synth.session import Session
from gesticulate.synth.timing import frame_times
from gesticulate.synth.visemes import SHAPE, mouth_shapes, write_mouth

JAW_LOUDNESS = (0.6, 0.4)  # jaw opening x (a + b * relative loudness): louder speech opens wider
JAW_LOUDNESS_RANGE = (0.4, 1.5)
JAW_TAKE = (0.97, 1.03)  # a take's jaw opening around the person's
BLINK_CLOSE, BLINK_HOLD, BLINK_OPEN = 0.07, 0.03, 0.13  # s
BLINK_ASYMMETRY = 0.97  # the right lid closes a little less far
SACCADE = 0.05  # s for the eyes to jump to a new target
MICROSACCADE_EVERY = (0.4, 1.5)  # s between small shifts while looking at the partner (eyes <-> mouth)
MICROSACCADE_SIZE = 0.04
BROW_ATTACK, BROW_RELEASE = 0.12, 0.35
SMILE_ATTACK, SMILE_RELEASE = 0.3, 0.6
DUCHENNE = 0.5  # smiles above this involve the eyes (cheekSquint, eyeSquint)
IDLE_LIPS = 0.03  # lips part slightly now and then while silent
IDLE_BROWS = 0.04


def _set(face: np.ndarray, name: str, values: np.ndarray) -> None:
    face[:, blendshape_index(name)] = values


def _add(face: np.ndarray, name: str, values: np.ndarray) -> None:
    face[:, blendshape_index(name)] += values


def animate_face(pl: Plan, loudness: np.ndarray, rng: np.random.Generator, session: Session) -> np.ndarray:
    """(frames, 52) face coefficients in [0, 1] for one take."""
    t = frame_times(pl.frames)
    face = np.zeros((pl.frames, FACE_DIM))
    _lips(face, pl, t, loudness, rng)
    _eyes(face, pl, t, rng, session.lid)
    _brows(face, pl, t, rng)
    _smiles(face, pl, t)
    return np.clip(face, 0.0, 1.0).astype(np.float32)


def _lips(face: np.ndarray, pl: Plan, t: np.ndarray, loudness: np.ndarray, rng: np.random.Generator) -> None:
    phones = [ph for p in pl.lines(SELF) for ph in p.phones()]
    shapes = mouth_shapes(sorted(phones, key=lambda p: p.start), t, pl.duration)
    gain = np.clip(JAW_LOUDNESS[0] + JAW_LOUDNESS[1] * loudness, *JAW_LOUDNESS_RANGE) * pl.person.jaw \
        * rng.uniform(*JAW_TAKE)
    shapes[:, SHAPE.index("jaw")] *= gain
    write_mouth(face, shapes)
    idle = IDLE_LIPS * np.clip(slow_noise(rng, pl.frames, 60.0)[:, 0], 0, None)
    _add(face, "jawOpen", idle)
    _add(face, "mouthClose", idle * rng.uniform(0.5, 1.0))


def _eyes(face: np.ndarray, pl: Plan, t: np.ndarray, rng: np.random.Generator, lid: float) -> None:
    blink = np.zeros(len(t))
    for b in pl.blinks:
        blink = np.maximum(blink, bump(t, b, BLINK_CLOSE, BLINK_HOLD, BLINK_OPEN) * rng.uniform(0.85, 1.0))
    _set(face, "eyeBlinkLeft", lid + (1 - lid) * blink)
    _set(face, "eyeBlinkRight", lid + (1 - lid) * blink * BLINK_ASYMMETRY)

    keys_t, keys_v = [0.0], [(0.0, 0.0)]
    cursor = 0.0
    for g in pl.gaze + [None]:
        stop = g.start if g is not None else pl.duration
        while cursor + MICROSACCADE_EVERY[0] < stop:  # fixating the partner's face
            cursor += rng.uniform(*MICROSACCADE_EVERY)
            if cursor + SACCADE >= stop:
                break
            target = tuple(rng.normal(0.0, MICROSACCADE_SIZE, 2))
            keys_t += [cursor, cursor + SACCADE]
            keys_v += [keys_v[-1], target]
        if g is None:
            break
        if g.start <= keys_t[-1] + SACCADE:
            continue
        keys_t += [g.start, g.start + SACCADE, max(g.end, g.start + 2 * SACCADE),
                   max(g.end, g.start + 2 * SACCADE) + SACCADE]
        keys_v += [keys_v[-1], (g.yaw, g.pitch), (g.yaw, g.pitch), (0.0, 0.0)]
        cursor = keys_t[-1]
    gaze = keyframes(np.array(keys_t), np.array(keys_v), t)
    yaw, pitch = gaze[:, 0], gaze[:, 1]
    left, right = np.clip(yaw, 0, None), np.clip(-yaw, 0, None)  # towards the avatar's left / right
    _set(face, "eyeLookOutLeft", left)
    _set(face, "eyeLookInRight", left)
    _set(face, "eyeLookInLeft", right)
    _set(face, "eyeLookOutRight", right)
    up, down = np.clip(pitch, 0, None), np.clip(-pitch, 0, None)
    for side in ("Left", "Right"):
        _set(face, f"eyeLookUp{side}", up)
        _set(face, f"eyeLookDown{side}", down + 0.3 * blink)  # the eyes roll down a little in a blink


def _brows(face: np.ndarray, pl: Plan, t: np.ndarray, rng: np.random.Generator) -> None:
    raise_ = np.zeros(len(t))
    knit = np.zeros(len(t))
    for b in pl.brows:
        env = bump(t, b.time - BROW_ATTACK, BROW_ATTACK, b.hold, BROW_RELEASE)
        if b.amplitude > 0:
            raise_ = np.maximum(raise_, b.amplitude * env)
        else:
            knit = np.maximum(knit, -b.amplitude * env)
    idle = IDLE_BROWS * np.clip(slow_noise(rng, pl.frames, 45.0)[:, 0], 0, None)
    outer, side = pl.person.brow_outer, pl.person.brow_sides
    _set(face, "browInnerUp", raise_ + idle)
    _set(face, "browOuterUpLeft", outer * side[0] * raise_)
    _set(face, "browOuterUpRight", outer * side[1] * raise_)
    _set(face, "browDownLeft", knit)
    _set(face, "browDownRight", knit * side[1])
    _add(face, "eyeWideLeft", 0.4 * np.clip(raise_ - 0.4, 0, None))
    _add(face, "eyeWideRight", 0.4 * np.clip(raise_ - 0.4, 0, None))
    _add(face, "eyeSquintLeft", 0.3 * knit)
    _add(face, "eyeSquintRight", 0.3 * knit)


def _smiles(face: np.ndarray, pl: Plan, t: np.ndarray) -> None:
    left = np.full(len(t), pl.mood)
    right = np.full(len(t), pl.mood)
    for s in pl.smiles:
        env = s.amplitude * bump(t, s.start, SMILE_ATTACK, max(s.end - s.start - SMILE_ATTACK, 0.0), SMILE_RELEASE)
        left = np.maximum(left, env * s.left)
        right = np.maximum(right, env * s.right)
    _add(face, "mouthSmileLeft", left)
    _add(face, "mouthSmileRight", right)
    _add(face, "mouthDimpleLeft", 0.3 * np.clip(left - right, 0, None))
    _add(face, "mouthDimpleRight", 0.3 * np.clip(right - left, 0, None))
    for side, s in (("Left", left), ("Right", right)):
        eyes = np.clip(s - DUCHENNE, 0, None)
        _add(face, f"cheekSquint{side}", 0.4 * s + 0.6 * eyes)
        _add(face, f"eyeSquint{side}", 0.8 * eyes)
        _add(face, f"noseSneer{side}", 0.3 * np.clip(s - 0.75, 0, None))
        _add(face, f"mouthStretch{side}", 0.15 * s)
