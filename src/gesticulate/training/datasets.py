"""What each model trains on: the corpus' training windows plus the inputs beside the motion.

The windows are `data.windows.TrainingWindows` (random 400-599 frames padded to 600, or always
600 for the VQ and the guide). Next to the motion an item gets the cached log-mel features cut to
the same frames (4 feature frames per motion frame), so no step ever touches the raw audio, and,
for the lip regressor, the normalised lip-keypoint targets. Padding is silence: the features of
zero audio (the log floor), which is what zero-padding the waveform, as the official loader does,
turns into.

Every step draws fresh windows, a function of the step (StepSampler), and each DDP rank draws its own share of them.
A model of several people (a people directory) trains on PeopleWindows: every person's windows,
normalised alike, each item saying whose it is ("person").
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import torch
import torch.distributed as dist
from torch.utils.data import DataLoader, Dataset, Sampler

from gesticulate.audio.features import LogMelConfig
from gesticulate.data.corpus import Corpus
from gesticulate.data.feature_cache import scene_features
from gesticulate.data.stats import Stats
from gesticulate.data.windows import TrainingWindows, WindowConfig, pad_to, window_item
from gesticulate.training.lip_targets import LipKeypointStats, scene_lip_keypoints


@dataclass(frozen=True)
class WindowInputs:
    """Which inputs an item carries beside the motion."""

    features: LogMelConfig | None = None  # log-mel features (the mel audio encoders' input)
    waveform: bool = False  # z-normalised 48 kHz audio (a pretrained speech encoder's input)
    lip: LipKeypointStats | None = None  # normalised lip-keypoint targets (the lip regressor's)


def silence_level(config: LogMelConfig) -> float:
    """The log-mel value of zero audio."""
    return float(np.log10(config.floor))


class ModelWindows(TrainingWindows):
    """TrainingWindows whose items also hold `features` (F*4, 2, n_mels) and/or `lip_keypoints` (F, K, 3)."""

    def __init__(self, corpus: Corpus, split: str, window: WindowConfig, inputs: WindowInputs, seed: int = 0,
                 length: int | None = None, stats: Stats | None = None) -> None:
        window = replace(window, with_audio=inputs.waveform)
        super().__init__(corpus, split, window, seed, length, stats)
        self.inputs = inputs
        self._features: dict[str, np.ndarray] = {}  # memory maps, opened lazily in each worker
        self.lips = {}
        if inputs.lip is not None:
            self.lips = {n: inputs.lip.normalise(scene_lip_keypoints(corpus, n)) for n in self.names}
        if inputs.features is not None:
            for n in self.names:  # compute any missing cache now, not inside a worker
                scene_features(corpus, n, inputs.features)

    def __getstate__(self) -> dict:
        state = dict(self.__dict__)
        state["_features"] = {}  # never pickle a memory map's contents into a worker
        return state

    def scene_features(self, name: str) -> np.ndarray:
        if name not in self._features:
            self._features[name] = scene_features(self.corpus, name, self.inputs.features)
        return self._features[name]

    def __getitem__(self, index: int) -> dict[str, torch.Tensor]:
        name, start, n = self.locate(index)
        item = window_item(self.corpus, name, self.bodies[name], self.faces[name], self.face_valid[name], start, n,
                           self.config, self.stats)
        frames = self.config.max_frames
        if self.inputs.features is not None:
            cfg = self.inputs.features
            r = cfg.frames_per_motion_frame
            cut = np.asarray(self.scene_features(name)[start * r : (start + n) * r], dtype=np.float32)
            feats = np.full((frames * r, *cut.shape[1:]), silence_level(cfg), dtype=np.float32)
            feats[: len(cut)] = cut
            item["features"] = torch.from_numpy(feats)
        if self.inputs.lip is not None:
            item["lip_keypoints"] = torch.from_numpy(pad_to(self.lips[name][start : start + n], frames))
        return item


class PeopleWindows(Dataset):
    """The windows of several people as one dataset; item i is a window of person p, drawn with p's share of all
    the frames (as TrainingWindows draws a scene), and carries "person": p, that person's index.

    windows: {person index: that person's ModelWindows} (a person without scenes of the split is left out). Any
    index works, as for TrainingWindows: the person is drawn from its own stream, seeded by (seed, i)."""

    def __init__(self, windows: dict[int, ModelWindows], seed: int = 0, length: int | None = None) -> None:
        self.windows, self.seed = windows, seed
        self.people = list(windows)
        self.cumulative = np.cumsum([int(w.cumulative[-1]) for w in windows.values()])
        self.length = sum(len(w) for w in windows.values()) if length is None else length

    def __len__(self) -> int:
        return self.length

    def person_of(self, index: int) -> int:
        rng = np.random.default_rng((self.seed, index, 1, 1))  # a 4-key stream: apart from the windows' own draws
        frame = int(rng.integers(int(self.cumulative[-1])))
        return self.people[int(np.searchsorted(self.cumulative, frame, side="right"))]

    def __getitem__(self, index: int) -> dict[str, torch.Tensor]:
        person = self.person_of(index)
        item = self.windows[person][index]
        item["person"] = torch.tensor(person)
        return item


def _rank_and_world() -> tuple[int, int]:
    if dist.is_available() and dist.is_initialized():
        return dist.get_rank(), dist.get_world_size()
    return 0, 1


class StepSampler(Sampler[int]):
    """Window indices by optimizer step, split across DDP ranks: item j of step s's batch on rank r of W is
    window (s * W + r) * batch_size + j, new windows every step (TrainingWindows seeds a window by its index).

    An epoch is `batches` steps from the step it starts at: `steps_done()` when set (trainer.fit sets it to
    the trainer's step, which is where a resumed run resumes), else the steps of the epochs before. A
    resumed run thus draws exactly the windows an uninterrupted run draws at every step.
    """

    def __init__(self, batches: int, batch_size: int) -> None:
        self.batches, self.batch_size, self.epochs = batches, batch_size, 0
        self.steps_done: Callable[[], int] | None = None

    def __len__(self) -> int:
        return self.batches * self.batch_size

    def __iter__(self):
        rank, world = _rank_and_world()
        first = self.steps_done() if self.steps_done is not None else self.epochs * self.batches
        self.epochs += 1
        b = self.batch_size
        return iter([(s * world + rank) * b + j for s in range(first, first + self.batches) for j in range(b)])


def train_loader(dataset: ModelWindows | PeopleWindows, batch_size: int, *, num_workers: int = 0,
                 min_batches_per_epoch: int = 16) -> DataLoader:
    """Fresh windows every step; an epoch is at least `min_batches_per_epoch` batches (tiny corpora)."""
    batches = max(math.ceil(len(dataset) / batch_size), min_batches_per_epoch)
    return DataLoader(dataset, batch_size=batch_size, sampler=StepSampler(batches, batch_size), drop_last=True,
                      num_workers=num_workers, persistent_workers=num_workers > 0)


def val_loader(dataset: ModelWindows | PeopleWindows, batch_size: int, *, num_workers: int = 0) -> DataLoader:
    """The same windows every time, so validation losses of different steps compare."""
    return DataLoader(dataset, batch_size=batch_size, shuffle=False, drop_last=False, num_workers=num_workers,
                      persistent_workers=num_workers > 0)
