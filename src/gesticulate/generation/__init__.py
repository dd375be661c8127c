"""How the pipeline runs the models over a clip: audio input, per-window features, long-audio windows
(and, for convenience, the bundle loader of `gesticulate.bundle`).

Names are imported on first use, so `generation.defaults` (what the CLI shows) needs no torch.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "Bundle": "gesticulate.bundle", "BundleError": "gesticulate.bundle", "load_bundle": "gesticulate.bundle",
    "Window": f"{__name__}.windows", "plan_windows": f"{__name__}.windows", "conversation": f"{__name__}.audio_input",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
