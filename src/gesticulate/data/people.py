"""A people directory: one corpus per person, as the official release has it (`dataset/PXB184/`, ...).

    DIR/<person>/sceneNN_audio.wav ...   each person's corpus in the official layout, own split

The paper trains a model per person; `person_corpora` is how training and evaluation find them.
One person-conditioned model of them all normalises every person alike: `people_stats` pools the
motion statistics of all people's train scenes (kept in DIR/data_stats.npz with the people and
scenes they are of).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from gesticulate.data.corpus import Corpus
from gesticulate.data.layout import CorpusError, scene_names
from gesticulate.data.stats import STATS_FILE, Stats, pooled_stats
from gesticulate.io import atomic_write, read_npz

PEOPLE_KEY = "people"  # in DIR/data_stats.npz: the names, in order, whose train scenes the stats pool
# and those train scenes ("person/sceneNN"): a corpus written again with more scenes makes them anew
SCENES_KEY = "train_scenes"


def is_corpus(directory: str | Path) -> bool:
    """True for a directory holding scenes (sceneNN_audio.wav) itself."""
    directory = Path(directory)
    return directory.is_dir() and bool(scene_names(directory))


def person_corpora(directory: str | Path) -> dict[str, Path]:
    """{person name: corpus directory} of the sub-directories of `directory` that are corpora, by name;
    empty when there are none (a corpus itself, or an unrelated directory)."""
    directory = Path(directory)
    if not directory.is_dir():
        raise CorpusError(f"{directory}: not a directory; a people directory holds one corpus directory per person")
    return {d.name: d for d in sorted(directory.iterdir()) if d.is_dir() and is_corpus(d)}


def open_people(directory: str | Path, *, validate: bool = True) -> dict[str, Corpus]:
    """{person name: Corpus} of a people directory; raises CorpusError when it holds no person corpus."""
    found = person_corpora(directory)
    if not found:
        hint = " (it is a corpus itself: open it with Corpus)" if is_corpus(directory) else ""
        raise CorpusError(f"{directory}: no person corpus (sub-directory with sceneNN_audio.wav files){hint}")
    return {name: Corpus(path, validate=validate) for name, path in found.items()}


def people_stats(directory: str | Path, corpora: Mapping[str, Corpus]) -> Stats:
    """Motion and audio normalisation of all people's train scenes pooled: from DIR/data_stats.npz when it is of
    these people, else computed (scene by scene) and saved there, so it is computed once."""
    path = Path(directory) / STATS_FILE
    key = {PEOPLE_KEY: list(corpora), SCENES_KEY: [f"{p}/{n}" for p, c in corpora.items() for n in c.split["train"]]}
    if path.is_file():
        try:
            raw = read_npz(path)
        except ValueError:
            raw = {}  # a broken cache is made again
        if all(k in raw and raw[k].tolist() == v for k, v in key.items()):
            return Stats.from_dict(raw, path)
    scenes = ((np.asarray(c.body(n)), np.asarray(c.face(n)), ~c.missing_face(n), c.audio(n))
              for c in corpora.values() for n in c.split["train"])
    stats = Stats.from_dict(pooled_stats(scenes).as_dict(), path)  # float32, as it reads back
    atomic_write(path, lambda p: np.savez(open(p, "wb"), **stats.as_dict(), **{k: np.asarray(v) for k, v in key.items()}))
    return stats

