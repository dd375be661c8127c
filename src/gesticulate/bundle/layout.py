"""Where a bundle keeps what: the one description of its paths, file names and markers.

    DIR/rig.json              what the motion vectors mean (optional: without it, dims come from the models)
    DIR/data_stats.npz        motion normalisation statistics of the training corpus
    DIR/feature_stats.npz     the log-mel statistics inside every model
    DIR/people.json           a person-conditioned bundle's people, in index order ({"people": [names]});
                              its data_stats.npz pools all of theirs. Absent: not person-conditioned
    DIR/<kind>/               one trained model: config.json + model.safetensors, and
        training.json         the marker that it finished (steps, recipe, timings, last losses)
        run/                  its Lightning checkpoints (run/checkpoints/last.ckpt) and CSV logs
    DIR/lip/lip_keypoint_stats.npz   the lip regressor's target statistics
    DIR/<kind>-<ablation>/    ablation models beside the full ones, e.g. DIR/body-wo-P
    DIR/face-distilled/       the face distilled into a few-step sampler (optional; live streaming's face)
    DIR/body-distilled/       the body distilled alike (optional)

The pipeline loads face/, vq/, guide/ and body/; the lip regressor is read from inside the face model.
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

from gesticulate.data.stats import STATS_FILE
from gesticulate.models.files import CONFIG_FILE, WEIGHTS_FILE
from gesticulate.models.kinds import FULL
from gesticulate.rig.metadata import RIG_FILE

FEATURE_STATS_FILE = "feature_stats.npz"
LIP_STATS_FILE = "lip_keypoint_stats.npz"
PEOPLE_FILE = "people.json"


class BundleError(ValueError):
    """The bundle directory cannot be used; the message names the file and what makes it."""
TRAINING_FILE = "training.json"
DISTILLED = "distilled"
RUN_DIR = "run"
# written once per bundle, by the first model trained
SHARED_FILES = (RIG_FILE, STATS_FILE, FEATURE_STATS_FILE, PEOPLE_FILE)

__all__ = ["CONFIG_FILE", "FEATURE_STATS_FILE", "LIP_STATS_FILE", "PEOPLE_FILE", "RIG_FILE", "RUN_DIR", "SHARED_FILES",
           "STATS_FILE", "TRAINING_FILE", "WEIGHTS_FILE", "ablation_slug", "distilled_dir", "finished_steps",
           "fingerprint", "model_dir", "train_command"]


def ablation_slug(ablation: str) -> str:
    """"w/o P" -> "wo-P", "uncond" -> "uncond": a directory-name form of an ablation."""
    return re.sub(r"[^A-Za-z0-9]+", "-", ablation.replace("w/o", "wo")).strip("-")


def model_dir(bundle: str | Path, kind: str, ablation: str = FULL) -> Path:
    """Where a bundle keeps the `kind` model ("body", ...) of an ablation: BUNDLE/body-wo-P."""
    return Path(bundle) / (kind if ablation == FULL else f"{kind}-{ablation_slug(ablation)}")


def distilled_dir(directory: str | Path) -> Path:
    """Where the model in `directory` (BUNDLE/face) has its distilled student: BUNDLE/face-distilled."""
    directory = Path(directory)
    return directory.with_name(f"{directory.name}-{DISTILLED}")


def train_command(kind: str, bundle: str | Path, data: str | Path = "CORPUS") -> str:
    """The command that makes a bundle's `kind` model."""
    return f"gesticulate train {kind} --data {data} --out {bundle}"


def finished_steps(directory: Path) -> int | None:
    """Steps of the finished, exported model in `directory`, or None when there is none."""
    marker = directory / TRAINING_FILE
    if not (marker.is_file() and (directory / CONFIG_FILE).is_file() and (directory / WEIGHTS_FILE).is_file()):
        return None
    try:
        return int(json.loads(marker.read_text())["steps"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def fingerprint(directory: Path) -> str:
    """Identity of an exported model's weights (a retrained dependency makes its dependants stale)."""
    digest = hashlib.sha256()
    with open(directory / WEIGHTS_FILE, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()[:16]
