"""flite (CMU) through its command line, whose `-psdur` prints every segment with its end time."""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

import soundfile as sf

from gesticulate.synth.phones import from_arpabet
from gesticulate.synth.pronounce import has_interjection, split
from gesticulate.synth.utterance import (
    Utterance, concatenate, phones_from_boundaries, resample, trim_silence,
)

_PIECE_GAP = 0.12  # seconds between the pieces of a line that mixes phones and text (a comma's pause)


class FliteEngine:
    """Synthesises with a flite voice ('slt', 'rms', 'awb', 'kal16'); one temporary folder an engine."""

    def __init__(self) -> None:
        self._exe = shutil.which("flite")
        if self._exe is None:
            raise RuntimeError("flite was not found; install it (apt install flite)")
        self._dir = tempfile.TemporaryDirectory(prefix="gesticulate-flite-")

    def speak(self, text: str, voice: str, stretch: float, f0_mean: float, f0_std: float) -> Utterance:
        """`stretch` > 1 speaks slower; `f0_mean` / `f0_std` in Hz set the intonation target."""
        if not has_interjection(text):
            return self._speak(text, False, voice, stretch, f0_mean, f0_std)
        parts = [self._speak(piece, phones, voice, stretch, f0_mean, f0_std) for piece, phones in split(text)]
        return concatenate(text, parts, gap=_PIECE_GAP * stretch)

    def _speak(self, text: str, as_phones: bool, voice: str, stretch: float, f0_mean: float,
               f0_std: float) -> Utterance:
        wav = Path(self._dir.name) / "utt.wav"
        cmd = [
            self._exe, "-voice", voice, "-psdur",
            "--setf", f"duration_stretch={stretch:.4f}",
            "--setf", f"int_f0_target_mean={f0_mean:.2f}",
            "--setf", f"int_f0_target_stddev={f0_std:.2f}",
            "-p" if as_phones else "-t", f"pau {text} pau" if as_phones else text, "-o", str(wav),
        ]
        out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
        audio, rate = sf.read(wav, dtype="float32")
        labels, starts, t = [], [], 0.0
        for item in out.split():
            name, _, end = item.rpartition(":")
            if not name:
                continue
            labels.append(from_arpabet(name))
            starts.append(t)
            t = float(end)
        utt = Utterance(text, resample(audio, rate), phones_from_boundaries(labels, starts, len(audio) / rate))
        return trim_silence(utt)
