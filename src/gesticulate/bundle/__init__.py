"""A pipeline bundle: the directory that training writes and generation reads (layout, loading, writing).

    from gesticulate.bundle import load_bundle, model_dir
    bundle = load_bundle("out/bundle")          # face, body, vq, guide, stats, rig; checked together
"""

from gesticulate.bundle.layout import ablation_slug, finished_steps, model_dir, train_command
from gesticulate.bundle.load import Bundle, BundleError, load_bundle, read_people
from gesticulate.bundle.write import (
    release_bundle,
    write_bundle_files,
    write_feature_stats,
    write_people,
    write_training_record,
)

__all__ = ["Bundle", "BundleError", "ablation_slug", "finished_steps", "load_bundle", "model_dir", "read_people",
           "release_bundle", "train_command", "write_bundle_files", "write_feature_stats", "write_people",
           "write_training_record"]
