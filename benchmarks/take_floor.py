"""Are a people corpus' ground-truth takes the floor of FD? For every person's test chunks, FD_g of
the other takes vs take 0 beside Random's (random training segments of the same person) vs take 0.

    python benchmarks/take_floor.py [--people 4] [--scenes 12] [--minutes 1] [--takes 3] [--seed 0]
                                    [--corpus DIR]

Chunks, takes and the Random baseline are taken as `gesticulate evaluate` takes them
(evaluation/evaluate.py; lost face frames left out), and FD is the evaluation's own (evaluation/metrics.py). Random draws as
many samples as there are other takes, so both sides of the comparison have the same number of
frames. --corpus DIR keeps the people directory there (and reuses it when it already holds people);
the sanity figures of each person's corpus are printed too.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from gesticulate.data.corpus import Corpus
from gesticulate.data.people import open_people, person_corpora
from gesticulate.data.windows import evaluation_chunks
from gesticulate.evaluation import metrics
from gesticulate.evaluation.baselines import SegmentBank
from gesticulate.evaluation.evaluate import CHUNK
from gesticulate.synth import sanity_figures, synthesize_people

COLUMNS = ("body", "face")


def take_floor(corpus: Corpus, seed: int = 0) -> dict[str, float]:
    """FD_g of the other takes and of Random vs take 0 over the corpus' test chunks; as in the evaluation,
    frames whose face the capture lost (take 0's, the Random segments') count for nothing."""
    chunks = evaluation_chunks(corpus, "test", CHUNK)
    takes = [[(b[s:s + CHUNK], corpus.tracked_face(n, s, s + CHUNK) if r == 0 else f[s:s + CHUNK])
              for r, (b, f) in enumerate(corpus.takes(n))] for n, s in chunks]
    n_takes = min(len(t) for t in takes)
    if n_takes < 2:
        raise SystemExit(f"{corpus.directory}: its test scenes have no extra takes (synthesise with --takes 2 or more)")
    gt = {k: np.stack([np.stack([t[r][i] for t in takes]) for r in range(n_takes)]) for i, k in enumerate(COLUMNS)}
    bank, rng = SegmentBank(corpus, CHUNK), np.random.default_rng(seed)
    random = dict(zip(COLUMNS, (np.stack(m, 1) for m in zip(*(bank.random(n_takes - 1, rng) for _ in chunks)))))
    return {"chunks": len(chunks),
            **{f"{k} {row}": metrics.fd_g(gt[k][0], other) for k in COLUMNS
               for row, other in (("GT (other takes)", gt[k][1:]), ("Random", random[k]))}}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--people", type=int, default=4)
    parser.add_argument("--scenes", type=int, default=12)
    parser.add_argument("--minutes", type=float, default=1.0)
    parser.add_argument("--takes", type=int, default=3)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--corpus", type=Path, default=None, help="people directory to write, or reuse if it holds people")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="take-floor-") as tmp:
        directory = args.corpus or Path(tmp)
        if not (directory.is_dir() and person_corpora(directory)):
            start = time.perf_counter()
            synthesize_people(directory, args.people, args.scenes, args.minutes, args.seed, takes=args.takes)
            print(f"synthesised {args.people} people x {args.scenes} scenes x {args.minutes:g} min (--takes "
                  f"{args.takes}) in {time.perf_counter() - start:.0f} s")
        rows = {name: take_floor(corpus, args.seed) for name, corpus in open_people(directory).items()}
        figures = {name: sanity_figures(corpus.directory) for name, corpus in open_people(directory).items()}
    columns = [f"{k} {m}" for k in COLUMNS for m in ("GT (other takes)", "Random")]
    print(f"\nFD_g vs take 0 over each person's test chunks of {CHUNK} frames (Random: as many samples as other takes)")
    print(f"{'':8} {'':6} " + " ".join(f"{k:>27}" for k in COLUMNS))
    print(f"{'person':8} {'chunks':>6} " + " ".join(f"{'GT takes':>13} {'Random':>13}" for _ in COLUMNS)
          + f" {'mouth~loud':>10} {'listen/speak':>12}")
    for name, row in rows.items():
        f = figures[name]
        print(f"{name:8} {row['chunks']:6d} " + " ".join(f"{row[c]:13.4f}" for c in columns)
              + f" {f.mouth_loudness_correlation:10.3f} {f.listener_speaker_motion_ratio:12.3f}")
    mean = {c: float(np.mean([r[c] for r in rows.values()])) for c in columns}
    print(f"{'mean':8} {'':6} " + " ".join(f"{mean[c]:13.4f}" for c in columns)
          + f" {np.mean([f.mouth_loudness_correlation for f in figures.values()]):10.3f}"
          + f" {np.mean([f.listener_speaker_motion_ratio for f in figures.values()]):12.3f}")
    for k in COLUMNS:
        ratio = mean[f"{k} GT (other takes)"] / mean[f"{k} Random"]
        wins = sum(r[f"{k} GT (other takes)"] < r[f"{k} Random"] for r in rows.values())
        print(f"{k}: GT (other takes) / Random = {ratio:.2f} (means); below Random for {wins} of {len(rows)} people")


if __name__ == "__main__":
    main()
