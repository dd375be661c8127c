"""How the pipeline runs the models over a clip: bundles, audio input, per-window features, long-audio windows.

Names are imported on first use, so `generation.defaults` (what the CLI shows) needs no torch.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "Bundle": "bundle", "BundleError": "bundle", "load_bundle": "bundle",
    "Window": "windows", "plan_windows": "windows", "conversation": "audio_input",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(f"{__name__}.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
