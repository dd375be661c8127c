"""The voices the corpus speaks with, which are held out for the test scenes, and how to speak.

Three engines, so a model cannot learn one synthesiser's artefacts: piper (neural, the packaged
`joe` voice), flite (CMU's unit-selection / clustergen voices) and espeak-ng (formant synthesis,
several accents and voice variants). Every person in a scene gets their own pitch and rate on top.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gesticulate.synth.utterance import Utterance


@dataclass(frozen=True)
class Voice:
    name: str  # "engine/voice", what the README and the scene metadata call it
    engine: str  # "piper" | "flite" | "espeak"
    voice: str  # the engine's own voice name
    pitch: float  # the voice's own pitch: Hz for flite, espeak's 0-99 scale, 1.0 for piper


VOICES: tuple[Voice, ...] = (
    Voice("piper/joe", "piper", "en_US-joe-medium", 1.0),
    Voice("flite/slt", "flite", "slt", 167.0),
    Voice("flite/awb", "flite", "awb", 126.0),
    Voice("flite/kal16", "flite", "kal16", 98.0),
    Voice("flite/rms", "flite", "rms", 101.0),
    Voice("espeak/en-us+m3", "espeak", "en-us+m3", 45.0),
    Voice("espeak/en-us+f2", "espeak", "en-us+f2", 55.0),
    Voice("espeak/en+f3", "espeak", "en+f3", 55.0),
    Voice("espeak/en-gb-scotland+m7", "espeak", "en-gb-scotland+m7", 45.0),
    Voice("espeak/en-us-nyc+m5", "espeak", "en-us-nyc+m5", 45.0),
    Voice("espeak/en-029+f4", "espeak", "en-029+f4", 55.0),
    Voice("espeak/en-gb-x-rp+f5", "espeak", "en-gb-x-rp+f5", 55.0),
)
# Never heard in a training or validation scene; the self of every test scene speaks with one.
HELD_OUT_VOICES: tuple[str, ...] = ("flite/rms", "espeak/en-gb-x-rp+f5")
TRAIN_VOICES: tuple[str, ...] = tuple(v.name for v in VOICES if v.name not in HELD_OUT_VOICES)

PERSON_RATE = (0.88, 1.12)  # a person's speaking rate, x the voice's own
PERSON_PITCH = (0.9, 1.1)  # a person's pitch, x the voice's own
PERSON_LEVEL_DB = (-24.0, -18.0)  # RMS of their speech at the microphone, dBFS
LINE_RATE, LINE_PITCH = 0.04, 0.03  # +- variation from line to line
PIPER_NOISE, PIPER_NOISE_W = 0.667, 0.8  # the voice's own VITS noise scales (seeded, see tts_piper)
ESPEAK_RATE = 170  # words a minute at rate 1
ESPEAK_RANGE = (45, 80)  # espeak's pitch range (0-99), per line
FLITE_F0_STD = (0.12, 0.22)  # intonation range as a fraction of the mean pitch, per line


def voice(name: str) -> Voice:
    for v in VOICES:
        if v.name == name:
            return v
    raise KeyError(f"unknown voice {name!r}; voices are {', '.join(v.name for v in VOICES)}")


@dataclass(frozen=True)
class Speaker:
    """A person in a scene: a voice with their own rate, pitch and loudness."""

    voice: Voice
    rate: float  # > 1 speaks faster
    pitch: float  # multiplies the voice's pitch
    level_db: float  # RMS of their speech, dB re full scale


def draw_speaker(name: str, rng: np.random.Generator) -> Speaker:
    """A person speaking with voice `name`, with their own rate, pitch and level."""
    return Speaker(voice(name), rate=float(rng.uniform(*PERSON_RATE)), pitch=float(rng.uniform(*PERSON_PITCH)),
                   level_db=float(rng.uniform(*PERSON_LEVEL_DB)))


class Voicebox:
    """The engines of one scene. piper's noise is seeded here (see tts_piper), so build one a scene."""

    def __init__(self, seed: int) -> None:
        self._seed = seed
        self._engines: dict[str, object] = {}

    def _engine(self, kind: str):  # noqa: ANN202 (three unrelated engine classes)
        if kind not in self._engines:
            if kind == "piper":
                from gesticulate.synth.tts_piper import PiperEngine

                self._engines[kind] = PiperEngine(self._seed)
            elif kind == "flite":
                from gesticulate.synth.tts_flite import FliteEngine

                self._engines[kind] = FliteEngine()
            elif kind == "espeak":
                from gesticulate.synth.tts_espeak import espeak_engine

                self._engines[kind] = espeak_engine()
            else:
                raise ValueError(f"unknown engine {kind!r}")
        return self._engines[kind]

    def speak(self, speaker: Speaker, text: str, rng: np.random.Generator) -> Utterance:
        """One line in the speaker's voice, with a little line-to-line variation of rate and pitch."""
        v = speaker.voice
        rate = speaker.rate * rng.uniform(1 - LINE_RATE, 1 + LINE_RATE)
        pitch = speaker.pitch * rng.uniform(1 - LINE_PITCH, 1 + LINE_PITCH)
        engine = self._engine(v.engine)
        if v.engine == "piper":
            return engine.speak(text, length_scale=1.0 / rate, pitch=pitch, noise_scale=PIPER_NOISE,
                                noise_w=PIPER_NOISE_W)
        if v.engine == "flite":
            return engine.speak(text, v.voice, stretch=1.0 / rate, f0_mean=v.pitch * pitch,
                                f0_std=v.pitch * rng.uniform(*FLITE_F0_STD))
        return engine.speak(text, v.voice, rate=int(round(ESPEAK_RATE * rate)),
                            pitch=int(np.clip(v.pitch * pitch, 0, 99)), pitch_range=int(rng.uniform(*ESPEAK_RANGE)))
