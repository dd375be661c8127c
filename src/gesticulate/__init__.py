"""gesticulate: audio of a two-person conversation to face, body and hand motion."""

__version__ = "0.1.0"
