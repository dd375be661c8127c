"""Audio in: loading, resampling, features."""

from gesticulate.audio.load import SAMPLE_RATE, AudioError, load_conversation

__all__ = ["SAMPLE_RATE", "AudioError", "load_conversation"]
