"""espeak-ng through its C library, which reports when each phoneme starts as it synthesises.

The command line cannot tell us phoneme times; the library's phoneme events can (sample-exact), so
we bind the few calls we need with ctypes. espeak-ng keeps global state, so one engine a process.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import threading
from functools import lru_cache

import numpy as np

from gesticulate.synth.phones import from_espeak
from gesticulate.synth.pronounce import inline
from gesticulate.synth.utterance import Utterance, phones_from_boundaries, resample, trim_silence

# speak_lib.h constants
_AUDIO_OUTPUT_SYNCHRONOUS = 2
_INITIALIZE_PHONEME_EVENTS = 0x0001
_INITIALIZE_DONT_EXIT = 0x8000
_EVENT_LIST_TERMINATED, _EVENT_PHONEME = 0, 7
_RATE, _VOLUME, _PITCH, _RANGE = 1, 2, 3, 4
_POS_CHARACTER = 1
_CHARS_UTF8 = 1
_PHONEMES = 0x100  # accept [[phoneme mnemonics]] inline
_PCM_SCALE = 32768.0


class _EventId(ctypes.Union):
    _fields_ = [("number", ctypes.c_int), ("name", ctypes.c_char_p), ("string", ctypes.c_char * 8)]


class _Event(ctypes.Structure):
    _fields_ = [
        ("type", ctypes.c_int), ("unique_identifier", ctypes.c_uint), ("text_position", ctypes.c_int),
        ("length", ctypes.c_int), ("audio_position", ctypes.c_int), ("sample", ctypes.c_int),
        ("user_data", ctypes.c_void_p), ("id", _EventId),
    ]


_Callback = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.POINTER(ctypes.c_short), ctypes.c_int, ctypes.POINTER(_Event))


class EspeakEngine:
    """Synthesises text with an espeak-ng voice ('en-us+m3') and returns phone timings with it."""

    def __init__(self) -> None:
        name = ctypes.util.find_library("espeak-ng")
        if name is None:
            raise RuntimeError("espeak-ng's library was not found; install it (apt install espeak-ng)")
        self._lib = ctypes.CDLL(name)
        self.sample_rate = self._lib.espeak_Initialize(
            _AUDIO_OUTPUT_SYNCHRONOUS, 0, None, _INITIALIZE_PHONEME_EVENTS | _INITIALIZE_DONT_EXIT
        )
        if self.sample_rate <= 0:
            raise RuntimeError("espeak-ng failed to initialise (is espeak-ng-data installed?)")
        self._chunks: list[np.ndarray] = []
        self._events: list[tuple[int, str]] = []
        self._callback = _Callback(self._on_audio)  # keep a reference: C holds the pointer
        self._lib.espeak_SetSynthCallback(self._callback)
        self._lock = threading.Lock()

    def _on_audio(self, wav, n, events) -> int:  # noqa: ANN001 (ctypes pointers)
        if n > 0:
            self._chunks.append(np.ctypeslib.as_array(wav, (n,)).astype(np.float32) / _PCM_SCALE)
        i = 0
        while events[i].type != _EVENT_LIST_TERMINATED:
            e = events[i]
            if e.type == _EVENT_PHONEME:
                self._events.append((e.sample, bytes(e.id.string).split(b"\0")[0].decode("ascii", "replace")))
            i += 1
        return 0

    def speak(self, text: str, voice: str, rate: int, pitch: int, pitch_range: int) -> Utterance:
        """`rate` in words a minute, `pitch` and `pitch_range` on espeak's 0-99 scale."""
        with self._lock:
            self._chunks, self._events = [], []
            if self._lib.espeak_SetVoiceByName(voice.encode()) != 0:
                raise ValueError(f"espeak-ng has no voice {voice!r} (see espeak-ng --voices)")
            for param, value in ((_RATE, rate), (_PITCH, pitch), (_RANGE, pitch_range), (_VOLUME, 100)):
                self._lib.espeak_SetParameter(param, int(value), 0)
            data = inline(text, "espeak").encode("utf-8")
            self._lib.espeak_Synth(data, len(data) + 1, 0, _POS_CHARACTER, 0, _CHARS_UTF8 | _PHONEMES, None, None)
            self._lib.espeak_Synchronize()
            audio = np.concatenate(self._chunks) if self._chunks else np.zeros(0, np.float32)
            events = sorted(self._events)
        duration = len(audio) / self.sample_rate
        labels = [from_espeak(m) for _, m in events]
        starts = [s / self.sample_rate for s, _ in events]
        utt = Utterance(text, resample(audio, self.sample_rate),
                        phones_from_boundaries(labels, starts, duration))
        return trim_silence(utt)


@lru_cache(maxsize=1)
def espeak_engine() -> EspeakEngine:
    return EspeakEngine()
