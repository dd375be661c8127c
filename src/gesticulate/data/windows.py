"""Training windows as in the paper: random 400-599 frames padded to 600, masks, 1 fps keyframes.

Motion is z-scored with the corpus stats (or stats shared by several corpora: one model of several
people); audio is cut to the same frames (1600 samples each).
A window is re-drawn until it holds at least one frame with a face, as the official loader does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from torch.utils.data import Dataset

from gesticulate.data.corpus import Corpus
from gesticulate.data.layout import CorpusError
from gesticulate.data.stats import Stats
from gesticulate.timebase import SAMPLES_PER_FRAME


@dataclass(frozen=True)
class WindowConfig:
    min_frames: int = 400
    max_frames: int = 600  # 20 s at 30 fps
    keyframe_step: int = 30  # 1 fps guide poses
    # True: every model's windows padded; None (training's default): all but the VQ-VAE's and the guide's, which
    # take whole ones; False: always max_frames
    padding: bool | None = None
    with_audio: bool = True
    whole_share: float = 0.0  # padded windows: this share of them whole instead (what a model keeps of whole ones)

    def __post_init__(self) -> None:
        if not 1 <= self.min_frames < self.max_frames:
            raise ValueError(f"training windows need 1 <= min_frames ({self.min_frames}) < max_frames "
                             f"({self.max_frames})")
        if not 0 <= self.whole_share <= 1:
            raise ValueError(f"whole_share must be between 0 and 1, got {self.whole_share}")

    @property
    def keyframes(self) -> int:
        return -(-self.max_frames // self.keyframe_step)


def pad_to(x: np.ndarray, frames: int) -> np.ndarray:
    out = np.zeros((frames, *x.shape[1:]), dtype=np.float32)
    out[: len(x)] = x
    return out


class TrainingWindows(Dataset):
    """Random windows of one split. Item i draws from the scene that frame i falls in (sampling
    proportional to length); the draw is seeded by (seed, epoch, i), so runs are reproducible.
    `stats`: the normalisation (default the corpus' own; pooled ones when several corpora train one model)."""

    def __init__(self, corpus: Corpus, split: str = "train", config: WindowConfig = WindowConfig(), seed: int = 0,
                 length: int | None = None, stats: Stats | None = None) -> None:
        self.corpus, self.config, self.seed, self.epoch = corpus, config, seed, 0
        self.names = [n for n in corpus.split[split] if corpus.frames(n) >= config.max_frames]
        if not self.names:
            raise CorpusError(
                f"{corpus.directory}: no {split} scene has the {config.max_frames} frames a training window needs"
            )
        self.stats = corpus.stats if stats is None else stats
        self.bodies = {n: self.stats.normalise_body(np.asarray(corpus.body(n))) for n in self.names}
        self.faces = {n: self.stats.normalise_face(np.asarray(corpus.face(n))) for n in self.names}
        self.face_valid = {n: ~corpus.missing_face(n) for n in self.names}
        self.cumulative = np.cumsum([len(self.bodies[n]) for n in self.names])
        self.length = int(self.cumulative[-1] // config.max_frames) if length is None else length

    def __len__(self) -> int:
        return self.length

    def _draw(self, rng: np.random.Generator, name: str) -> tuple[int, int]:
        frames, cfg = len(self.bodies[name]), self.config
        for _ in range(100):
            start = int(rng.integers(0, frames - cfg.max_frames + 1))
            # no draw for the share unless asked: the windows of a run without one stay as they were
            whole = cfg.padding is False or (cfg.whole_share > 0 and rng.random() < cfg.whole_share)
            n = cfg.max_frames if whole else int(rng.integers(cfg.min_frames, cfg.max_frames))
            if self.face_valid[name][start : start + n].any():
                return start, n
        raise CorpusError(f"{self.corpus.directory}/{name}: no window with a visible face in 100 draws")

    def locate(self, index: int) -> tuple[str, int, int]:
        """(scene, start frame, frames) of item `index`."""
        rng = np.random.default_rng((self.seed, self.epoch, index))
        frame = (index * self.config.max_frames + int(rng.integers(self.config.max_frames))) % self.cumulative[-1]
        name = self.names[int(np.searchsorted(self.cumulative, frame, side="right"))]
        start, n = self._draw(rng, name)
        return name, start, n

    def __getitem__(self, index: int) -> dict[str, torch.Tensor]:
        name, start, n = self.locate(index)
        return window_item(self.corpus, name, self.bodies[name], self.faces[name], self.face_valid[name], start, n,
                           self.config, self.stats)


def window_item(corpus: Corpus, name: str, body: np.ndarray, face: np.ndarray, face_valid: np.ndarray,
                start: int, n: int, config: WindowConfig, stats: Stats | None = None) -> dict[str, torch.Tensor]:
    """One padded window of normalised motion with its masks, keyframes and (optionally) audio (normalised with
    `stats`, default the corpus')."""
    cfg, stop, stats = config, start + n, corpus.stats if stats is None else stats
    valid = face_valid[start:stop]
    keys = body[start:stop][:: cfg.keyframe_step]
    item = {
        "body": torch.from_numpy(pad_to(body[start:stop], cfg.max_frames)),
        # missing face frames are zeroed in normalised space, as the official loader does
        "face": torch.from_numpy(pad_to(face[start:stop] * valid[:, None], cfg.max_frames)),
        "length": torch.tensor(n),
        "mask": torch.arange(cfg.max_frames) < n,
        "face_valid": torch.from_numpy(pad_to(valid[:, None], cfg.max_frames)[:, 0] > 0),
        "keyframes": torch.from_numpy(pad_to(keys, cfg.keyframes)),
        "keyframe_length": torch.tensor(len(keys)),
        "start": torch.tensor(start),
    }
    if cfg.with_audio:
        audio = (corpus.audio(name, start, stop) - stats.audio_mean) / stats.audio_std_flat
        item["audio"] = torch.from_numpy(pad_to(audio, cfg.max_frames * SAMPLES_PER_FRAME))
    return item


def evaluation_chunks(corpus: Corpus, split: str = "test", frames: int = 600) -> list[tuple[str, int]]:
    """Non-overlapping evaluation chunks (scene, start frame) that fit whole in each scene.

    The official code also drops the last full chunk when the scene length minus 600 is a multiple
    of 600 (an off-by-one); we keep every chunk that fits.
    """
    return [(n, s) for n in corpus.split[split] for s in range(0, corpus.frames(n) - frames + 1, frames)]
