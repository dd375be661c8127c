"""The synthetic dyadic corpus: two people talking (real TTS voices), the self's face and body.

    from gesticulate.synth import sanity_figures, synthesize_corpus, synthesize_people
    names = synthesize_corpus("corpus/", scenes=8, minutes=5, seed=0, takes=3)
    print(sanity_figures("corpus/"))
    synthesize_people("people/", people=4, scenes=8, minutes=5, seed=0, takes=3)  # people/<name>/, a corpus each

`VOICES` lists the voices (engine/voice), `HELD_OUT_VOICES` those heard only in the test scenes of
a corpus without people; `PEOPLE` is the cast of people corpora (people.py).
Besides the official layout, a synthetic corpus holds the partner's motion (`partner_motion`),
extra ground-truth takes of its test scenes (takes/) and what each scene is (synth.json).
"""

from gesticulate.analysis import SanityFigures, sanity_figures
from gesticulate.synth.corpus import (
    synthesize_conversation,
    synthesize_corpus,
    synthesize_people,
)
from gesticulate.synth.partner import partner_motion
from gesticulate.synth.people import PEOPLE
from gesticulate.synth.voices import HELD_OUT_VOICES, TRAIN_VOICES, VOICES

__all__ = [
    "HELD_OUT_VOICES", "PEOPLE", "TRAIN_VOICES", "VOICES", "SanityFigures", "partner_motion", "sanity_figures",
    "synthesize_conversation", "synthesize_corpus", "synthesize_people",
]
