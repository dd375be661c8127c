"""Model checkpoints: a directory with config.json + model.safetensors, never a pickle.

load_model() rebuilds the network from its config and loads the tensors, so a checkpoint is
readable without trusting whoever wrote it.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import torch
from safetensors.torch import load_file, save_file
from torch import nn

from gesticulate.models.config import config_from_dict, config_to_dict
from gesticulate.models.files import CONFIG_FILE, WEIGHTS_FILE
from gesticulate.models.kinds import KINDS

FORMAT_VERSION = 1


def _registry() -> dict[str, tuple[type[nn.Module], type]]:
    """Network class name (what config.json records) -> (network, config class)."""
    return {k.network_name: (k.network, k.config) for k in KINDS.values()}


def save_model(directory: str | Path, model: nn.Module, config: Any | None = None) -> Path:
    """Write `directory`/config.json and model.safetensors (frozen sub-models included)."""
    from gesticulate.io import atomic_write, atomic_write_text

    name = type(model).__name__
    if name not in _registry():
        raise TypeError(f"{name} is not a gesticulate model")
    config = config if config is not None else model.config
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    state = {k: v.detach().cpu().contiguous().clone() for k, v in model.state_dict().items()}
    atomic_write(directory / WEIGHTS_FILE, lambda p: save_file(state, str(p), metadata={"model": name}))
    meta = {"model": name, "format_version": FORMAT_VERSION, "config": config_to_dict(config)}
    atomic_write_text(directory / CONFIG_FILE, json.dumps(meta, indent=2) + "\n")
    return directory


def load_config(directory: str | Path) -> tuple[str, Any]:
    path = Path(directory) / CONFIG_FILE
    try:
        meta = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise ValueError(f"{path}: not a readable model config ({err})") from None
    registry = _registry()
    if meta.get("model") not in registry:
        raise ValueError(f"{path}: unknown model {meta.get('model')!r}")
    return meta["model"], config_from_dict(registry[meta["model"]][1], meta["config"])


def load_model(directory: str | Path, device: str | torch.device = "cpu", *,
               shared: nn.Module | None = None) -> nn.Module:
    """Rebuild a model saved by save_model, in eval mode; shared: a model of the same network whose weights fill
    those the file leaves out (a release keeps a distilled student's tensors equal to its teacher's in the teacher)."""
    name, config = load_config(directory)
    model = _registry()[name][0](config)
    state = load_file(str(Path(directory) / WEIGHTS_FILE), device=str(device))
    if shared is not None:
        state = {**shared.state_dict(), **state}
    missing, unexpected = model.load_state_dict(state, strict=False)
    if missing or unexpected:
        raise ValueError(f"{directory}: weights do not match the config (missing {missing[:5]}, unexpected {unexpected[:5]})")
    return model.to(device).eval()
