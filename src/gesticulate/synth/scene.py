"""One scene: the conversation's audio, then one or more motion takes of the self.

The self is one of `people.PEOPLE` (a people corpus) or a stranger drawn for the scene; the
partner is always a stranger. Each has a `Session` for the scene, which the takes share; a take
re-draws only the moment-to-moment behaviour.

Random streams are keyed by (corpus seed, scene index, role[, take]) so that a scene is the same
whatever else is in the corpus, and take 0 is the same whether or not more takes are drawn.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from pathlib import Path

import numpy as np

from gesticulate.data.layout import FPS, SAMPLES_PER_FRAME, write_scene, write_take
from gesticulate.synth.behaviour import plan
from gesticulate.synth.body import animate_body
from gesticulate.synth.conversation import PARTNER, SELF, schedule
from gesticulate.synth.dropouts import dropouts
from gesticulate.synth.face import animate_face
from gesticulate.synth.mix import mix
from gesticulate.synth.partner import write_partner
from gesticulate.synth.people import Person, person, stranger
from gesticulate.synth.session import draw_session
from gesticulate.synth.timing import loudness, syllables
from gesticulate.synth.voices import Voicebox

_AUDIO, _MOTION, _DROPOUTS, _PARTNER, _PERSON, _SESSION = 0, 1, 2, 3, 4, 5


@dataclass(frozen=True)
class SceneSpec:
    name: str
    index: int
    seed: int  # the corpus seed
    frames: int
    split: str  # "train" | "val" | "test"
    self_voice: str
    partner_voice: str
    takes: int = 1  # motion takes to draw (take 0 is the scene's own)
    person: str = ""  # the self: a name of people.PEOPLE, or "" for a stranger drawn for this scene


@dataclass
class Take:
    body: np.ndarray  # (T, 315)
    face: np.ndarray  # (T, 52), clean


@dataclass
class Scene:
    spec: SceneSpec
    audio: np.ndarray  # (T * 1600, 2)
    takes: list[Take]
    partner: Take  # the other person, animated the same way (see partner.py)
    face: np.ndarray  # take 0's face as the tracker saw it (junk in the dropouts)
    missing: np.ndarray
    info: dict


def _rng(spec: SceneSpec, *key: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence(spec.seed, spawn_key=(spec.index, *key)))


def self_person(spec: SceneSpec) -> Person:
    """Who the self of the scene is."""
    if not spec.person:
        return stranger(_rng(spec, _PERSON, SELF), spec.self_voice)
    me = person(spec.person)
    if me.voice != spec.self_voice:
        raise ValueError(f"{spec.name}: {me.name} speaks with {me.voice}, not {spec.self_voice}")
    return me


def synthesize_scene(spec: SceneSpec) -> Scene:
    """Speak, mix and animate one scene (call in a fresh process: see corpus.py)."""
    me, other = self_person(spec), stranger(_rng(spec, _PERSON, PARTNER), spec.partner_voice, "partner")
    session, other_session = draw_session(me, _rng(spec, _SESSION, SELF)), draw_session(other, _rng(spec, _SESSION, PARTNER))
    rng = _rng(spec, _AUDIO)
    speakers = (me.speaker(), other.speaker())
    box = Voicebox(seed=int(rng.integers(2**31 - 1)))
    duration = spec.frames / FPS
    placed = schedule(rng, duration, lambda who, text: box.speak(speakers[who], text, rng))
    recording = mix(placed, spec.frames * SAMPLES_PER_FRAME, (speakers[0].level_db, speakers[1].level_db), rng)
    loud = loudness(recording.clean[SELF], spec.frames)
    syl = syllables(placed, SELF, recording.clean[SELF])
    takes = []
    for k in range(spec.takes):
        m = _rng(spec, _MOTION, k)
        pl = plan(m, placed, syl, spec.frames, duration, me, session)
        takes.append(Take(animate_body(pl, loud, m, session), animate_face(pl, loud, m, session)))
    # the partner: the same animation with the roles swapped
    swapped = [replace(p, speaker=PARTNER if p.speaker == SELF else SELF) for p in placed]
    m = _rng(spec, _PARTNER)
    loud_p = loudness(recording.clean[PARTNER], spec.frames)
    pl = plan(m, swapped, syllables(swapped, SELF, recording.clean[PARTNER]), spec.frames, duration, other,
              other_session)
    partner = Take(animate_body(pl, loud_p, m, other_session), animate_face(pl, loud_p, m, other_session))
    face, missing = dropouts(_rng(spec, _DROPOUTS), takes[0].face)
    info = {
        "split": spec.split,
        "self": asdict(speakers[0]) | {"voice": spec.self_voice},
        "partner": asdict(speakers[1]) | {"voice": spec.partner_voice},
        "person": spec.person or asdict(me),  # a stranger's traits are written out, a person's are in synth.json
        "session": asdict(session),
        "lines": {"self": sum(p.speaker == SELF for p in placed), "partner": sum(p.speaker == PARTNER for p in placed)},
        "takes": spec.takes,
        "missing_face_frames": int(len(missing)),
    }
    return Scene(spec, recording.audio, takes, partner, face, missing, info)


def write(scene: Scene, directory: str | Path) -> None:
    """The scene in the corpus layout, its extra takes (1..R-1) under takes/, the partner's motion
    under partner/."""
    write_scene(directory, scene.spec.name, scene.audio, scene.takes[0].body, scene.face, scene.missing)
    for k, take in enumerate(scene.takes[1:], start=1):
        write_take(directory, scene.spec.name, k, take.body, take.face)
    write_partner(directory, scene.spec.name, scene.partner.body, scene.partner.face)


def make_scene(spec: SceneSpec, directory: str) -> dict:
    """Worker entry point: synthesise and write a scene, return its description."""
    scene = synthesize_scene(spec)
    write(scene, directory)
    return scene.info
