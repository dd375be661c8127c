"""Training on Lightning: one module per model of the paper, checkpoint/resume, logs, EMA, DDP.

Library entry points: train_model(kind, data_dir, out_dir, ...) and train_all(data_dir, out_dir, ...);
the CLI (`gesticulate train ...`) is a thin layer over them.
"""

from gesticulate.bundle import ablation_slug, model_dir
from gesticulate.models.kinds import KINDS
from gesticulate.training.recipes import RECIPES, Recipe, recipe
from gesticulate.training.train import ORDER, TrainingError, TrainResult, train_all, train_model

__all__ = ["KINDS", "ORDER", "RECIPES", "Recipe", "TrainResult", "TrainingError", "ablation_slug", "model_dir",
           "recipe", "train_all", "train_model"]
