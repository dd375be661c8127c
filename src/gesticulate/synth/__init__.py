"""The synthetic dyadic corpus: two people talking (real TTS voices), the self's face and body.

    from gesticulate.synth import synthesize_corpus, sanity_figures
    names = synthesize_corpus("corpus/", scenes=8, minutes=5, seed=0, takes=3)
    print(sanity_figures("corpus/"))

`VOICES` lists the voices (engine/voice), `HELD_OUT_VOICES` those heard only in test scenes.
Besides the official layout, a synthetic corpus holds the partner's motion (`partner_motion`),
extra ground-truth takes of its test scenes (takes/) and what each scene is (synth.json).
"""

from gesticulate.synth.corpus import synthesize_conversation, synthesize_corpus
from gesticulate.synth.partner import partner_motion
from gesticulate.analysis import SanityFigures, sanity_figures
from gesticulate.synth.voices import HELD_OUT_VOICES, TRAIN_VOICES, VOICES

__all__ = [
    "HELD_OUT_VOICES", "TRAIN_VOICES", "VOICES", "SanityFigures", "partner_motion", "sanity_figures",
    "synthesize_conversation", "synthesize_corpus",
]
