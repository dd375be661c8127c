"""Seconds to synthesise 10 minutes of corpus (by default 2 scenes x 5 minutes) on this machine.

    python benchmarks/synth_speed.py [--scenes 2] [--minutes 5] [--seed 0] [--workers N] [--figures]

Training wants a few hours of conversation made on 2 cores, so this should stay well under
the 10 minutes of audio it makes. --figures also prints the corpus' sanity figures.
"""

from __future__ import annotations

import argparse
import tempfile
import time

from gesticulate.synth import sanity_figures, synthesize_corpus


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=2)
    parser.add_argument("--minutes", type=float, default=5.0)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=None, help="parallel scenes (default: the cores)")
    parser.add_argument("--figures", action="store_true", help="also print the sanity figures")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="synth-bench-") as out:
        start = time.perf_counter()
        synthesize_corpus(out, args.scenes, args.minutes, args.seed, workers=args.workers)
        seconds = time.perf_counter() - start
        total = args.scenes * args.minutes
        print(f"{seconds:.1f} s for {total:g} minutes of corpus ({args.scenes} x {args.minutes:g} min): "
              f"{seconds * 10 / total:.1f} s per 10 minutes")
        if args.figures:
            f = sanity_figures(out)
            print(f"mouth/loudness correlation {f.mouth_loudness_correlation:.3f}, "
                  f"listener/speaker motion ratio {f.listener_speaker_motion_ratio:.3f}")


if __name__ == "__main__":
    main()
