"""What a training run reads: one corpus (the paper's model of one person) or a people directory (one model of
all its people, beyond the paper), and the normalisation its models share.

    open_training_data("data/synth")     # a corpus: its own stats, no people
    open_training_data("data/people")    # DIR/<name>/ corpora: pooled stats, people = their names in order
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

from gesticulate.data.corpus import Corpus
from gesticulate.data.layout import CorpusError
from gesticulate.data.people import is_corpus, open_people, people_stats, person_corpora
from gesticulate.data.stats import Stats
from gesticulate.io import available_memory
from gesticulate.timebase import FPS


@dataclass
class TrainingData:
    directory: Path
    corpora: dict[str, Corpus]  # person name -> corpus, in index order; a plain corpus: its one entry
    people: tuple[str, ...]  # () for a plain corpus: its models are not person-conditioned

    @property
    def corpus(self) -> Corpus:
        """The corpus the rig, dimensions and lip keypoints are read from (every person's are the same)."""
        return next(iter(self.corpora.values()))

    @cached_property
    def stats(self) -> Stats:
        """The motion normalisation of every model of the bundle: the corpus' own, or all people's pooled."""
        return people_stats(self.directory, self.corpora) if self.people else self.corpus.stats

    def split(self, split: str) -> list[tuple[Corpus, str]]:
        """(corpus, scene) of a split, over every person."""
        return [(c, n) for c in self.corpora.values() for n in c.split[split]]


def _check_same_rig(directory: Path, corpora: dict[str, Corpus]) -> None:
    """One model moves one rig: every person's corpus must describe its vectors alike."""
    def rig(c: Corpus) -> tuple:
        return (c.rig.name if c.rig else None, c.body_dim, c.face_dim)

    kinds = {name: rig(c) for name, c in corpora.items()}
    if len(set(kinds.values())) > 1:
        listed = "; ".join(f"{n}: rig {r[0] or 'unknown'}, {r[1]}/{r[2]} body/face dims" for n, r in kinds.items())
        raise CorpusError(f"{directory}: the people's corpora are of different rigs ({listed}); one model of them all "
                          "needs one rig")


def open_training_data(directory: str | Path) -> TrainingData:
    """A corpus, or a people directory (sub-directories that are corpora, see data.people); CorpusError otherwise."""
    directory = Path(directory)
    if not (directory.is_dir() and not is_corpus(directory) and person_corpora(directory)):
        corpus = Corpus(directory)  # the paper's per-person path (and its errors), as it always was
        return TrainingData(directory, {directory.name: corpus}, ())
    corpora = open_people(directory)
    _check_same_rig(directory, corpora)
    return TrainingData(directory, corpora, tuple(corpora))


def check_fits_memory(data: TrainingData, lip_keypoints: int = 0) -> None:
    """Refuse, before any model is built, a corpus whose training copy would not fit in the memory left: the
    windows hold every train and val scene's normalised motion (float32, plus a face-visibility byte and, for the
    lip regressor, `lip_keypoints` 3-d targets per frame); the corpus files themselves are only memory-mapped."""
    frames = sum(c.frames(n) for split in ("train", "val") for c, n in data.split(split))
    needed = frames * ((data.corpus.body_dim + data.corpus.face_dim + 3 * lip_keypoints) * 4 + 1)
    available = available_memory()
    if available is not None and needed > available:
        raise CorpusError(f"{data.directory}: its {frames / FPS / 3600:.1f} hours of train and val motion need "
                          f"{needed / 2**30:.1f} GiB in memory to train on and {available / 2**30:.1f} GiB is free; "
                          "train on fewer scenes (a split of the corpus) or on a machine with more memory")
