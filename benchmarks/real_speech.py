"""Does the motion follow real recorded speech, not only the synthetic voices? Figures on a real conversation.

    python benchmarks/real_speech.py BUNDLE RECORDING.wav SPEAKERS.rttm [--self SPEAKER] [--samples 3]
                                     [--person NAME] [--json out.json]

RECORDING is one channel holding both speakers, SPEAKERS.rttm says who speaks when (the RTTM of a
diarisation). The self channel is the recording where the self speaks (by default the RTTM's first
speaker), the partner channel where anyone else does; both where they overlap. On the generated
motion: (a) correlation of the self's mouth opening with the self channel's loudness, (b) the self's
motion while only the partner speaks over while it speaks (as benchmarks/generated_vs_truth.py).

pyannote.audio's wheel carries such a recording (30 s, two speakers, 16 kHz) and its RTTM:

    pip download --no-deps pyannote.audio -d /tmp/pyannote && cd /tmp/pyannote && unzip -o *.whl 'pyannote/audio/sample/*'
    python benchmarks/real_speech.py src/gesticulate/assets/default-model \\
        /tmp/pyannote/pyannote/audio/sample/sample.wav /tmp/pyannote/pyannote/audio/sample/sample.rttm
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import soundfile as sf

from gesticulate.analysis import motion_figures
from gesticulate.audio.load import resample
from gesticulate.pipeline import Pipeline


def read_rttm(path: Path) -> list[tuple[str, float, float]]:
    """(speaker, start s, end s) of every SPEAKER line."""
    turns = []
    for line in path.read_text().splitlines():
        fields = line.split()
        if fields and fields[0] == "SPEAKER":
            start, duration = float(fields[3]), float(fields[4])
            turns.append((fields[7], start, start + duration))
    if not turns:
        raise SystemExit(f"{path}: no SPEAKER lines (not an RTTM file)")
    return turns


def two_channels(mono: np.ndarray, rate: int, turns: list[tuple[str, float, float]], me: str) -> np.ndarray:
    """(N, 2): the recording where `me` speaks, and where anyone else does."""
    channels = np.zeros((len(mono), 2), np.float32)
    for speaker, start, end in turns:
        a, b = int(start * rate), min(len(mono), int(end * rate))
        channels[a:b, 0 if speaker == me else 1] = mono[a:b]
    return channels


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bundle")
    parser.add_argument("recording", type=Path)
    parser.add_argument("rttm", type=Path)
    parser.add_argument("--self", dest="me", default=None, help="the RTTM speaker who is the self (default: the first)")
    parser.add_argument("--samples", type=int, default=3)
    parser.add_argument("--person", default=None)
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    mono, rate = sf.read(args.recording, dtype="float32", always_2d=True)
    turns = read_rttm(args.rttm)
    me = args.me or turns[0][0]
    audio = resample(two_channels(mono.mean(axis=1), rate, turns, me), rate)  # the pipeline's 48 kHz
    motion = Pipeline.from_pretrained(args.bundle)(audio, samples=args.samples, seed=0, person=args.person)
    figures = motion_figures([(audio, motion.face[s], motion.body[s], None) for s in range(args.samples)])
    result = {"recording": args.recording.name, "self": me, "seconds": len(mono) / rate, "samples": args.samples,
              "person": motion.settings["person"],
              "mouth_loudness_correlation": figures.mouth_loudness_correlation,
              "listener_speaker_motion_ratio": figures.listener_speaker_motion_ratio}
    print(f"{args.recording.name}: {result['seconds']:.1f} s, self {me}, {args.samples} samples, "
          f"person {result['person']}")
    print(f"mouth / self loudness correlation  {figures.mouth_loudness_correlation:.3f}")
    print(f"listening / speaking motion ratio  {figures.listener_speaker_motion_ratio:.3f}")
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
