"""Peak memory of generating long audio: does it stay bounded as the clip grows?

    python benchmarks/long_audio_memory.py [BUNDLE] [--minutes 1 10] [--samples 1] [--steps 20] [--threads N]

Each length runs in a fresh subprocess (so one run's peak cannot hide another's) that loads the
bundle, reads a 48 kHz stereo WAV of that length from disk the way `gesticulate generate` does,
and generates; it reports its peak RSS (resource.getrusage ru_maxrss) after loading the models,
after reading the audio and after generating. Without BUNDLE a tiny random bundle is written to a temporary directory:
enough for the mechanism (windows, buffers), as model activations are per window anyway.
Besides the measured difference it prints what the clip itself must take (the audio as loaded
plus the (S, T, D) result), so the pipeline's own share of the growth is visible.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import soundfile as sf

from gesticulate.audio.load import SAMPLE_RATE


def _peak_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # Linux: KiB


def _status_mib(key: str) -> float | None:
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith(key + ":"):
                return int(line.split()[1]) / 1024
    except OSError:
        pass
    return None


def _reset_peak() -> bool:
    """Linux: restart the VmHWM high-water mark, so a phase's own peak can be read (kernel >= 4.0)."""
    try:
        Path("/proc/self/clear_refs").write_text("5")
        return True
    except OSError:
        return False


def write_clip(path: Path, minutes: float, seed: int = 0) -> Path:
    """Stereo noise bursts (turn-taking-like), written a minute at a time."""
    rng = np.random.default_rng(seed)
    with sf.SoundFile(path, "w", SAMPLE_RATE, 2, subtype="PCM_16") as f:
        left = int(minutes * 60 * SAMPLE_RATE)
        while left > 0:
            n = min(left, 60 * SAMPLE_RATE)
            t = np.arange(n) / SAMPLE_RATE
            gate = np.stack([np.sin(t * 1.3) > 0, np.sin(t * 1.3) <= 0], 1)
            f.write((0.1 * rng.standard_normal((n, 2)) * gate).astype(np.float32))
            left -= n
    return path


def child(bundle: str, wav: str, samples: int, steps: int, threads: int | None) -> None:
    import torch

    from gesticulate.pipeline import Pipeline

    if threads:
        torch.set_num_threads(threads)
    pipe = Pipeline.from_pretrained(bundle)
    loaded = _peak_mib()
    wave = pipe.load_audio(wav)  # what `gesticulate generate` does: read the file, then generate
    audio_peak = _peak_mib()
    before = _status_mib("VmRSS")
    phase = _reset_peak()
    motion = pipe(wave, samples=samples, steps=steps)
    gen_peak = _status_mib("VmHWM") if phase else None
    peak = max(audio_peak, _peak_mib())  # clear_refs restarts ru_maxrss too
    result = {"frames": motion.num_frames, "windows": motion.settings["windows"], "loaded_mib": loaded,
              "audio_peak_mib": audio_peak, "peak_mib": peak, "seconds": motion.timings["total"],
              "gen_rise_mib": None if gen_peak is None or before is None else gen_peak - before,
              "motion_mib": (motion.body.nbytes + motion.face.nbytes) / 2**20}
    print(json.dumps(result))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bundle", nargs="?", help="bundle directory (default: a tiny random bundle)")
    parser.add_argument("--minutes", type=float, nargs="+", default=[1.0, 10.0])
    parser.add_argument("--samples", type=int, default=1)
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--threads", type=int, help="torch CPU threads (default: torch's)")
    parser.add_argument("--child", nargs=2, metavar=("BUNDLE", "WAV"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        return child(args.child[0], args.child[1], args.samples, args.steps, args.threads)
    with tempfile.TemporaryDirectory() as tmp:
        bundle = args.bundle
        if bundle is None:
            from gesticulate.generation.random_bundle import write_random_bundle

            bundle = str(write_random_bundle(Path(tmp) / "bundle"))
        rows = []
        for minutes in args.minutes:
            wav = write_clip(Path(tmp) / f"clip_{minutes:g}min.wav", minutes)
            cmd = [sys.executable, __file__, "--child", bundle, str(wav), "--samples", str(args.samples),
                   "--steps", str(args.steps)] + (["--threads", str(args.threads)] if args.threads else [])
            out = subprocess.run(cmd, check=True, capture_output=True, text=True)
            row = json.loads(out.stdout.strip().splitlines()[-1])
            row["audio_mib"] = minutes * 60 * SAMPLE_RATE * 2 * 4 / 2**20  # (N, 2) float32 as loaded
            rows.append((minutes, row))
            wav.unlink()
    print(f"bundle {args.bundle or 'tiny random'}, {args.samples} sample(s), {args.steps} steps")
    print("peak RSS (MiB) after loading the models / after reading the audio / overall; 'rise': how far")
    print("generation alone climbs above the RSS it started from (results included); arrays: the clip's audio + motion")
    print(f"{'minutes':>7} {'frames':>7} {'windows':>7} {'models':>7} {'audio':>7} {'overall':>9} {'rise':>6} "
          f"{'arrays':>7} {'gen s':>7}")
    for minutes, r in rows:
        rise = "n/a" if r["gen_rise_mib"] is None else f"{r['gen_rise_mib']:.0f}"
        print(f"{minutes:7g} {r['frames']:7d} {r['windows']:7d} {r['loaded_mib']:7.0f} {r['audio_peak_mib']:7.0f} "
              f"{r['peak_mib']:9.0f} {rise:>6} {r['audio_mib'] + r['motion_mib']:7.0f} {r['seconds']:7.1f}")
    if len(rows) >= 2:
        (m0, a), (m1, b) = rows[0], rows[-1]
        diff = b["peak_mib"] - a["peak_mib"]
        inherent = (b["audio_mib"] + b["motion_mib"]) - (a["audio_mib"] + a["motion_mib"])
        print(f"peak RSS {m1:g} min: {b['peak_mib']:.0f} MiB, {m0:g} min: {a['peak_mib']:.0f} MiB, "
              f"difference {diff:.0f} MiB; "
              f"the longer clip's own audio + motion arrays account for {inherent:.0f} MiB of it")
        if a["gen_rise_mib"] is not None and b["gen_rise_mib"] is not None:
            extra = b["motion_mib"] - a["motion_mib"]
            print(f"generation's own rise: {a['gen_rise_mib']:.0f} vs {b['gen_rise_mib']:.0f} MiB "
                  f"({b['gen_rise_mib'] - a['gen_rise_mib']:.0f} MiB apart, "
                  f"of which the larger motion result is {extra:.0f})")


if __name__ == "__main__":
    main()
