from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from gesticulate.data.corpus import Corpus
from gesticulate.evaluation.baselines import SegmentBank
from gesticulate.timebase import SAMPLES_PER_FRAME


def test_random_and_nearest_segments(official_corpus: Path) -> None:
    corpus = Corpus(official_corpus)
    bank = SegmentBank(corpus, frames=90, stride=30)
    assert len(bank.segments) == sum((corpus.frames(n) - 90) // 30 + 1 for n in corpus.split["train"])
    body, face = bank.random(3, np.random.default_rng(0))
    assert body.shape == (3, 90, 104) and face.shape == (3, 90, 256)
    # the audio of a training segment finds that very segment first, and its motion
    seg = bank.segments[7]
    audio = corpus.audio(seg.scene, seg.start, seg.start + 90)
    near_body, near_face = bank.nearest(audio, 2)
    np.testing.assert_array_equal(near_body[0], np.asarray(corpus.body(seg.scene)[seg.start : seg.start + 90]))
    assert not np.array_equal(near_body[1], near_body[0])
    assert len(audio) == 90 * SAMPLES_PER_FRAME
    with pytest.raises(ValueError, match="at least 30 frames"):
        SegmentBank(corpus, frames=10)
