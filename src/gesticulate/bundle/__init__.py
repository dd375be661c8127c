"""A pipeline bundle: the directory that training writes and generation reads (layout, loading, writing).

    from gesticulate.bundle import load_bundle, model_dir
    bundle = load_bundle("out/bundle")          # face, body, vq, guide, stats, rig; checked together
"""

from __future__ import annotations

import importlib
from typing import Any

# names are imported on first use: the layout and the people file need no torch (the CLI checks with them)
_EXPORTS = {
    **{name: f"{__name__}.layout" for name in ("BundleError", "ablation_slug", "finished_steps", "model_dir",
                                               "train_command")},
    **{name: f"{__name__}.load" for name in ("Bundle", "load_bundle")},
    "read_people": f"{__name__}.people",
    **{name: f"{__name__}.write" for name in ("release_bundle", "write_bundle_files", "write_feature_stats",
                                              "write_people", "write_training_record")},
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
