"""A people directory: one corpus per person, as the official release has it (`dataset/PXB184/`, ...).

    DIR/<person>/sceneNN_audio.wav ...   each person's corpus in the official layout, own split

The paper trains a model per person; `person_corpora` is how training and evaluation find them.
"""

from __future__ import annotations

from pathlib import Path

from gesticulate.data.corpus import Corpus
from gesticulate.data.layout import CorpusError, scene_names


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
