"""A corpus opened for reading: validated once, motion memory-mapped, audio read by slices."""

from __future__ import annotations

from functools import cached_property
from pathlib import Path

import numpy as np
import soundfile as sf

from gesticulate.data.check import check_corpus, corpus_dims, raise_problems
from gesticulate.data.layout import (
    MIN_SCENES,
    SAMPLES_PER_FRAME,
    CorpusError,
    Scene,
    scene_names,
    scene_paths,
    split_scenes,
    take_paths,
)
from gesticulate.data.stats import STATS_FILE, Stats, compute_stats, load_stats
from gesticulate.rig.metadata import FPS


class Corpus:
    """A directory in the official layout. Raises CorpusError listing every problem on open."""

    def __init__(self, directory: str | Path, *, validate: bool = True) -> None:
        self.directory = Path(directory)
        if validate:
            raise_problems(check_corpus(self.directory), f"corpus {self.directory}")
        names = scene_names(self.directory)
        self.rig, self.body_dim, self.face_dim = corpus_dims(self.directory, names)
        # The official loader skips scenes whose every face frame is missing.
        self.names = [n for n in names if not self._all_face_missing(n)]

    @cached_property
    def split(self) -> dict[str, list[str]]:
        return split_scenes(self.names)

    @property
    def default_scene(self) -> str:
        """The first test scene, or the first scene of a corpus too small to split."""
        return self.split["test"][0] if len(self.names) >= MIN_SCENES else self.names[0]

    def _all_face_missing(self, name: str) -> bool:
        missing = np.load(scene_paths(self.directory, name)["missing"])
        return len(np.unique(missing)) >= self.frames(name)

    def frames(self, name: str) -> int:
        return int(np.load(scene_paths(self.directory, name)["body"], mmap_mode="r").shape[0])

    @property
    def fps(self) -> int:
        return self.rig.fps if self.rig else FPS

    def body(self, name: str) -> np.ndarray:
        return np.load(scene_paths(self.directory, name)["body"], mmap_mode="r")

    def face(self, name: str) -> np.ndarray:
        return np.load(scene_paths(self.directory, name)["face"], mmap_mode="r")

    def missing_face(self, name: str) -> np.ndarray:
        """(T,) bool mask, True where the face is missing."""
        mask = np.zeros(self.frames(name), bool)
        mask[np.load(scene_paths(self.directory, name)["missing"])] = True
        return mask

    def tracked_face(self, name: str, start: int = 0, stop: int | None = None) -> np.ndarray:
        """Face of frames [start, stop) as float64, NaN where it is missing: measures leave those frames out."""
        face = np.array(self.face(name)[start:stop], np.float64)
        face[self.missing_face(name)[start:stop]] = np.nan
        return face

    def audio(self, name: str, start: int = 0, stop: int | None = None) -> np.ndarray:
        """Audio of frames [start, stop) as (n*1600, 2) float32, read from disk without the rest."""
        stop = self.frames(name) if stop is None else stop
        audio, _ = sf.read(
            scene_paths(self.directory, name)["audio"],
            start=start * SAMPLES_PER_FRAME, stop=stop * SAMPLES_PER_FRAME, dtype="float32", always_2d=True,
        )
        return audio

    def scene(self, name: str) -> Scene:
        if name not in self.names:
            raise CorpusError(f"{self.directory}: no usable scene {name!r}; scenes are {', '.join(self.names)}")
        return Scene(name, self.audio(name), np.asarray(self.body(name)), np.asarray(self.face(name)), self.missing_face(name))

    def takes(self, name: str) -> list[tuple[np.ndarray, np.ndarray]]:
        """All ground-truth motion takes of a scene: (body, face) for take 0 (the scene) and any extra ones."""
        out = [(np.asarray(self.body(name)), np.asarray(self.face(name)))]
        take = 1
        while (paths := take_paths(self.directory, name, take))["body"].is_file():
            out.append((np.load(paths["body"]), np.load(paths["face"])))
            take += 1
        return out

    @cached_property
    def stats(self) -> Stats:
        """The corpus' stats file, else computed on the train split and saved (so they are computed once)."""
        stats = load_stats(self.directory)
        if stats is None:
            train = self.split["train"]
            stats = compute_stats(
                [np.asarray(self.body(n)) for n in train],
                [np.asarray(self.face(n)) for n in train],
                (self.audio(n) for n in train),
                [~self.missing_face(n) for n in train],
            )
            stats.save(self.directory / STATS_FILE)
        if len(stats.pose_mean) != self.body_dim or len(stats.code_mean) != self.face_dim:
            raise CorpusError(
                f"{self.directory}: stats are for {len(stats.pose_mean)}/{len(stats.code_mean)} body/face dims, "
                f"the corpus has {self.body_dim}/{self.face_dim}"
            )
        return stats

    def describe(self) -> dict:
        frames = {n: self.frames(n) for n in self.names}
        return {
            "scenes": len(self.names),
            "frames": sum(frames.values()),
            "minutes": sum(frames.values()) / self.fps / 60,
            "body_dim": self.body_dim,
            "face_dim": self.face_dim,
            "rig": self.rig.name if self.rig else "unknown (no rig.json: official layout)",
            "split": {k: len(v) for k, v in self.split.items()} if len(self.names) >= MIN_SCENES else "too few scenes to split",
        }

