"""Train one model of the paper, or all five in order, into a pipeline bundle directory.

    train_model("lip", "data/synth", "out/bundle")      # then "face" (needs OUT/lip), "vq",
    train_model("guide", ...)                           # "guide" (needs OUT/vq), "body"
    train_all("data/synth", "out/bundle")               # the five in that order

Running the same call again resumes from the last checkpoint; a finished model is skipped
(unless force=True, which retrains it from scratch); asking a finished model for more steps
continues its run. Ablations train beside the full model (OUT/body-wo-P, ...).

DATA may be a people directory (DATA/<name>/, a corpus each: `gesticulate synth --people P`): then
one person-conditioned model of them all is trained (beyond the paper's model per person), on
every person's train scenes, normalised with their pooled statistics; the bundle lists the people
(people.json) in the order of the models' person indices.
"""

from __future__ import annotations

import json
import logging
import shutil
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import torch
from lightning.pytorch.callbacks import Callback
from lightning.pytorch.utilities.rank_zero import rank_zero_only
from torch import nn

from gesticulate.audio.features import LogMelConfig
from gesticulate.bundle import BundleError, finished_steps, model_dir, train_command, write_bundle_files
from gesticulate.bundle.layout import LIP_STATS_FILE, RUN_DIR, TRAINING_FILE, WEIGHTS_FILE, distilled_dir, fingerprint
from gesticulate.bundle.write import write_feature_stats, write_training_record
from gesticulate.data.corpus import Corpus
from gesticulate.data.feature_cache import cache_corpus, scenes_feature_stats
from gesticulate.data.layout import CorpusError
from gesticulate.data.windows import WindowConfig
from gesticulate.models import (
    ABLATIONS,
    KINDS,
    ModelKind,
    ModelPreset,
    count_parameters,
    load_model,
    preset as model_preset,
    save_model,
    set_feature_stats,
)
from gesticulate.models.config import BodyFewStepConfig, FewStepConfig, config_from_dict, config_to_dict, with_people
from gesticulate.models.kinds import FULL
from gesticulate.training.data import TrainingData, check_fits_memory, open_training_data
from gesticulate.training.datasets import ModelWindows, PeopleWindows, WindowInputs, train_loader, val_loader
from gesticulate.training.lip_targets import (
    LipKeypointStats,
    has_lip_keypoints,
    lip_keypoint_stats,
    no_lip_keypoints_reason,
    num_lip_keypoints,
    scene_lip_keypoints,
)
from gesticulate.training.modules import TrainingModule, audio_input, distil_module_class, module_class
from gesticulate.training.recipes import Recipe, recipe as default_recipe
from gesticulate.training.trainer import TrainSettings, fit

log = logging.getLogger("gesticulate.training")

ORDER = tuple(KINDS)  # lip, face, vq, guide, body: each needs only models before it
RUN_CONFIG_FILE = "model.json"
FEATURES = LogMelConfig()


class TrainingError(RuntimeError):
    """Training cannot start (or go on); the message says why and what to run instead."""


@dataclass
class TrainResult:
    kind: str
    ablation: str
    directory: Path  # the exported model
    steps: int
    batch_size: int
    skipped: bool = False  # it was finished already: nothing trained
    seconds_per_step: float | None = None
    metrics: dict[str, float] = field(default_factory=dict)


def _resolve_ablation(kind: ModelKind, ablation: str, corpus: Corpus, configs: ModelPreset) -> str:
    """The ablation actually trained; a model that needs the lip regressor, on a corpus without lip keypoints,
    can only be trained without it ("w/o L")."""
    if ablation not in ABLATIONS:
        raise TrainingError(f"unknown ablation {ablation!r}; choose from {', '.join(map(repr, ABLATIONS))}")
    if ablation not in kind.ablation_names:
        raise TrainingError(f"ablation {ablation!r} does not apply to the {kind.name} model; "
                            f"it takes {', '.join(map(repr, kind.ablation_names))}")
    if has_lip_keypoints(corpus):
        return ablation
    if kind.learns_lip_keypoints:
        raise TrainingError(
            f"{no_lip_keypoints_reason(corpus)}, so the lip regressor cannot be trained on it. Train the face "
            "model without it instead: `gesticulate train face` does so (the paper's \"w/o L\") on such a corpus.")
    lip_kinds = {k.name for k in KINDS.values() if k.learns_lip_keypoints}

    def needs_lips(a: str) -> bool:
        return bool(lip_kinds & set(kind.needs(kind.preset_config(configs, a))))

    if not needs_lips(ablation):
        return ablation
    without = next(a for a in kind.ablations if not needs_lips(a) and a != "uncond")
    if ablation != FULL:
        raise TrainingError(f"{no_lip_keypoints_reason(corpus)}: a {kind.name} model {ablation!r} (with the lip "
                            f"regressor) cannot be trained on it; {without!r} can.")
    log.warning("%s; the %s model is trained WITHOUT a lip regressor (the paper's %r ablation), as the %s model of "
                "this bundle.", no_lip_keypoints_reason(corpus), kind.name, without, kind.name)
    return without


def _recipe(r: Recipe, steps: int | None, steps_scale: float, batch_size: int | None, lr: float | None = None,
            warmup_steps: int | None = None) -> Recipe:
    if steps_scale != 1.0:
        r = r.scaled(steps_scale)
    if steps is not None:
        r = r.with_steps(steps)
    if batch_size is not None:
        if batch_size < 1:
            raise TrainingError(f"batch size must be >= 1, got {batch_size}")
        r = replace(r, batch_size=batch_size)
    if lr is not None:
        if not lr > 0:
            raise TrainingError(f"the learning rate must be > 0, got {lr}")
        r = replace(r, lr=lr)
    if warmup_steps is not None:
        if not 0 <= warmup_steps < r.steps:
            raise TrainingError(f"warm-up steps must be >= 0 and fewer than the {r.steps} steps, got {warmup_steps}")
        r = replace(r, warmup_steps=warmup_steps)
    return r


def _dependencies(kind: ModelKind, config: Any, out_dir: Path) -> dict[str, str | None]:
    """The bundle models a `kind` model of `config` trains on top of, with their current fingerprints (None: not
    there)."""
    out = {}
    for dep in kind.needs(config):
        directory = model_dir(out_dir, dep)
        out[dep] = fingerprint(directory) if finished_steps(directory) is not None else None
    return out


def _recorded_dependencies(directory: Path) -> dict:
    try:
        return json.loads((directory / TRAINING_FILE).read_text()).get("depends_on", {})
    except (OSError, ValueError):
        return {}


def _dependency(out_dir: Path, data_dir: Path, kind: ModelKind, needed_by: str) -> nn.Module:
    """A finished model of the bundle that `needed_by` trains on top of."""
    directory = model_dir(out_dir, kind.name)
    if finished_steps(directory) is None:
        raise TrainingError(f"the {needed_by} model needs the trained {kind.name} model in {directory}, which is not "
                            f"there (or not finished); run `{train_command(kind.name, out_dir, data_dir)}` first")
    model = load_model(directory)
    if not isinstance(model, kind.network):
        raise TrainingError(f"{directory} holds a {type(model).__name__}, not a {kind.network.__name__}")
    return model


def _build(kind: ModelKind, config: Any, out_dir: Path, data_dir: Path,
           corpus: Corpus) -> tuple[nn.Module, dict[str, nn.Module]]:
    """The fresh network to train, and the frozen models it is built on."""
    frozen = {dep: _dependency(out_dir, data_dir, KINDS[dep], kind.name) for dep in kind.needs(config)}
    for dep, model in frozen.items():
        pose_dim = getattr(model.config, "pose_dim", corpus.body_dim)
        if pose_dim != corpus.body_dim:
            raise TrainingError(f"{model_dir(out_dir, dep)} is for {pose_dim}-d poses, the corpus has {corpus.body_dim}")
    return kind.make(config, frozen), frozen


def _load_start(model: nn.Module, weights: dict, frozen: dict[str, nn.Module]) -> None:
    """The start's weights but for the frozen models inside it, which stay OUT's: a face started from another trains on
    OUT/lip's regressor, the one its training record names, even where the start was trained on another."""
    inside = tuple(f"{name}." for name, m in model.named_modules() if any(m is f for f in frozen.values()))
    state = model.state_dict()
    state.update({k: v for k, v in weights.items() if not k.startswith(inside)})
    model.load_state_dict(state)


def _check_run_config(run_dir: Path, model: nn.Module, depends_on: dict) -> None:
    """A resumed run must rebuild the network it checkpointed, on the same frozen models; the first start
    records both."""
    from gesticulate.io import atomic_write_text

    current = {"model": type(model).__name__, "config": config_to_dict(model.config), "depends_on": depends_on}
    path = run_dir / RUN_CONFIG_FILE
    if path.is_file():
        if _as_current(json.loads(path.read_text()), type(model.config)) != json.loads(json.dumps(current)):
            raise TrainingError(f"{run_dir} was started with a different model config (another preset, ablation or "
                                f"size) or on other {' / '.join(depends_on) or 'frozen'} weights; rerun with "
                                "--no-resume to start it over, or use another --out")
    elif rank_zero_only.rank == 0:
        atomic_write_text(path, json.dumps(current, indent=2) + "\n")


def _as_current(recorded: dict, config_class: type) -> dict:
    """A run's recorded model.json with its config rebuilt by today's config class: a field added since (with a
    default that keeps the old model, like num_people = 0) does not stop an old run from resuming."""
    try:
        config = config_to_dict(config_from_dict(config_class, recorded.get("config", {})))
    except (TypeError, ValueError):
        return recorded
    return json.loads(json.dumps({**recorded, "config": config}))


def _lip_stats(*corpora: Corpus) -> LipKeypointStats:
    """Over the train scenes of every corpus given (every person's, for a model of several)."""
    scenes = [(c, n) for c in corpora for n in c.split["train"]]
    return lip_keypoint_stats([scene_lip_keypoints(c, n) for c, n in scenes], [~c.missing_face(n) for c, n in scenes])


def _people_windows(data: TrainingData, split: str, window: WindowConfig, inputs: WindowInputs, seed: int,
                    length: int | None = None) -> PeopleWindows:
    """Every person's windows of a split, normalised alike; a person without such scenes is left out of it."""
    windows, errors = {}, []
    for index, corpus in enumerate(data.corpora.values()):
        try:
            windows[index] = ModelWindows(corpus, split, window, inputs, seed=seed, length=length, stats=data.stats)
        except CorpusError as err:
            errors.append(str(err))
    if not windows:
        raise CorpusError("; ".join(errors))
    return PeopleWindows(windows, seed=seed, length=length)


def _loaders(kind: ModelKind, model: nn.Module, data: TrainingData, r: Recipe, lip: LipKeypointStats | None,
             seed: int, num_workers: int, window: WindowConfig):
    key = audio_input(model)
    inputs = WindowInputs(features=FEATURES if key == "features" else None, waveform=key == "audio", lip=lip)
    stride = getattr(model.config, "guide_stride", window.keyframe_step)
    if stride != window.keyframe_step:
        raise TrainingError(f"the {kind.name} model takes guide poses every {stride} frames, the windows have keyframes "
                            f"every {window.keyframe_step}")
    # the diffusion models see 400-599 frames padded to 600 (so they learn to stop anywhere), VQ and guide whole windows
    # unless told to pad (a guide for a stream's first, short windows)
    if window.padding is None:
        window = replace(window, padding=not kind.whole_windows)
    if data.people:
        def windows(split: str, seed: int, length: int | None = None) -> PeopleWindows:
            return _people_windows(data, split, window, inputs, seed, length)
    else:
        def windows(split: str, seed: int, length: int | None = None) -> ModelWindows:
            return ModelWindows(data.corpus, split, window, inputs, seed=seed, length=length)
    train = windows("train", seed)
    loaders = [train_loader(train, r.batch_size, num_workers=num_workers)]
    try:
        val = windows("val", seed + 1, r.val_batches * r.batch_size)
        loaders.append(val_loader(val, r.batch_size))
    except CorpusError as err:
        log.warning("no validation for the %s model: %s", kind.name, err)
        loaders.append(None)
    return loaders


def train_model(
    kind: str,
    data_dir: str | Path,
    out_dir: str | Path,
    preset: str = "small",
    *,
    steps: int | None = None,
    steps_scale: float = 1.0,
    batch_size: int | None = None,
    lr: float | None = None,
    warmup_steps: int | None = None,
    ablation: str = "full",
    resume: bool = True,
    force: bool = False,
    configs: ModelPreset | None = None,
    recipe: Recipe | None = None,
    accelerator: str = "auto",
    devices: int | str = "auto",
    strategy: str = "auto",
    precision: str = "32-true",
    num_workers: int = 0,
    seed: int = 0,
    progress: bool = True,
    callbacks: list[Callback] | None = None,
    window: WindowConfig = WindowConfig(),
    start_from: str | Path | None = None,
    distil_from: str | Path | None = None,
    few_step: FewStepConfig | BodyFewStepConfig | None = None,
) -> TrainResult:
    """Train `kind` (a name of models.KINDS: "lip", "face", "vq", "guide", "body") on the corpus in `data_dir` into `out_dir`.

    preset picks the model sizes and the recipe (`small` for CPUs, `paper` for the paper's);
    `configs` replaces the preset's model configs (same data dims), `recipe` its hyper-parameters.
    steps / steps_scale / batch_size / lr (the peak) / warmup_steps adjust the recipe. resume=False starts the run
    over; force=True retrains a finished model from scratch. devices > 1 trains with DDP; precision is
    Lightning's ("bf16-mixed" speeds up recent GPUs). `window` sets
    the training window lengths (the paper's: 400-600 frames, keyframes every 30). `data_dir` may be a people
    directory: one person-conditioned model of all its people (num_people set from it). `start_from`: a finished
    model directory of this kind and config (a release's too) whose weights a new run starts from instead of
    random ones (its steps come on top; a resumed run's checkpoint wins), but for the frozen models inside it (the
    face's lip regressor), which are OUT's. `distil_from`: a finished face or body model
    of this config to distil into the few-step sampler `few_step` says (its timesteps and the teacher's guidance;
    models/distillation.py), which starts from its weights, into OUT/face-distilled (OUT/face-wo-L-distilled) or
    OUT/body-distilled.
    """
    try:
        default = default_recipe(kind, preset)  # checks both names
    except ValueError as err:
        raise TrainingError(str(err)) from None
    what = KINDS[kind]
    data_dir, out_dir = Path(data_dir), Path(out_dir)
    data = open_training_data(data_dir)
    check_fits_memory(data, num_lip_keypoints() if what.learns_lip_keypoints else 0)
    corpus = data.corpus
    configs = configs or model_preset(preset, body_dim=corpus.body_dim, face_dim=corpus.face_dim,
                                      num_lip_keypoints=num_lip_keypoints())
    requested, ablation = ablation, _resolve_ablation(what, ablation, corpus, configs)
    config = what.preset_config(configs, ablation)
    if data.people:
        config = with_people(config, len(data.people))
    r = _recipe(recipe or default, steps, steps_scale, batch_size, lr, warmup_steps)
    if distil_from is not None and (what.few_step is None or start_from is not None
                                    or not isinstance(few_step, what.few_step)):
        raise TrainingError("--distil-from distils a face or body model into a few-step sampler (and starts from it: "
                            "no --start-from)")
    teacher = None if distil_from is None else Path(distil_from)
    start = _start_weights(Path(start_from or teacher), what, config) if (start_from or teacher) else None
    directory = model_dir(out_dir, kind, requested)  # a forced "w/o L" face is still this bundle's face
    if teacher is not None:
        config, directory = replace(config, few_step=few_step), distilled_dir(directory)
    run_dir = directory / RUN_DIR
    if rank_zero_only.rank == 0:
        try:  # refuses a bundle of other data, even when nothing is left to train
            write_bundle_files(out_dir, corpus, stats=data.stats, people=data.people)
        except BundleError as err:
            raise TrainingError(str(err)) from None
    done = finished_steps(directory)
    depends_on = _dependencies(what, config, out_dir)
    if teacher is not None:  # a retrained teacher makes its student stale, as any dependency does
        depends_on["teacher"] = fingerprint(teacher)
    if done is not None and done >= r.steps and not force:
        if _recorded_dependencies(directory) == depends_on:
            log.info("%s: finished already (%d steps); skipped (force=True retrains it)", directory, done)
            return TrainResult(kind, ablation, directory, done, r.batch_size, skipped=True)
        log.warning("%s was trained on top of another %s model than the one now in %s; retraining it from scratch",
                    directory, " / ".join(depends_on), out_dir)
        force = True
    if rank_zero_only.rank == 0:  # DDP: the other ranks re-run this command; only rank 0 touches files
        if (force or not resume) and run_dir.exists():
            shutil.rmtree(run_dir)
        (directory / TRAINING_FILE).unlink(missing_ok=True)  # not finished until this run is

    torch.manual_seed(seed)  # the initial weights too are the seed's, whatever ran before in this process
    model, frozen = _build(what, config, out_dir, data_dir, corpus)
    if start is not None:
        _load_start(model, start[0], frozen)
    needs_features = audio_input(model) == "features"
    if needs_features:
        for c in data.corpora.values():
            names = c.split["train"] + c.split["val"]
            log.info("log-mel features of %d scenes (cached in %s)", len(names), c.directory / "cache")
            cache_corpus(c, FEATURES, names)
        mean, std = scenes_feature_stats(data.split("train"), FEATURES)  # every person's, pooled
        set_feature_stats(model, torch.from_numpy(mean), torch.from_numpy(std))
        if rank_zero_only.rank == 0:
            write_feature_stats(out_dir, mean, std)
    run_dir.mkdir(parents=True, exist_ok=True)
    _check_run_config(run_dir, model, depends_on)

    lip = _lip_stats(*data.corpora.values()) if what.learns_lip_keypoints else None
    train, val = _loaders(what, model, data, r, lip, seed, num_workers, window)
    if teacher is None:
        module: TrainingModule = module_class(what)(model, r, frozen)
    else:
        module = distil_module_class(what)(model, r, {**frozen, "teacher": load_model(teacher)})
    log.info("training %s (%s, %s): %s parameters, %d steps of batch %d%s", kind, preset, ablation,
             f"{count_parameters(model):,}", r.steps, r.batch_size,
             f", {len(data.people)} people ({', '.join(data.people)})" if data.people else "")
    settings = TrainSettings(
        max_steps=r.steps, checkpoint_every=r.checkpoint_every, gradient_clip=r.gradient_clip, ema_decay=r.ema_decay,
        val_every=r.val_every, val_batches=r.val_batches if val is not None else 0, seed=seed,
        accelerator=accelerator, devices=devices, strategy=strategy, precision=precision, progress=progress,
        callbacks=list(callbacks or []),
    )
    result = fit(module, train, run_dir, settings, val)
    if not result.finished:
        raise TrainingError(f"{kind} training stopped at step {result.global_step} of {r.steps}; "
                            "run the same command again to resume")
    metrics = {k: float(v) for k, v in result.trainer.callback_metrics.items() if v.numel() == 1}
    if result.trainer.is_global_zero:
        _export(directory, module.model, lip, {
            "kind": kind, "ablation": ablation, "preset": preset, "steps": result.global_step,
            "batch_size": r.batch_size, "devices": result.trainer.world_size, "corpus": str(data_dir.resolve()),
            **({"people": list(data.people)} if data.people else {}),
            "depends_on": depends_on,
            **({"distilled_from" if teacher else "start_from": start[1]} if start is not None else {}),
            "recipe": r.__dict__, "window": window.__dict__, "precision": precision,
            "seconds_per_step": result.seconds_per_step, "metrics": metrics,
        })
    result.trainer.strategy.barrier("exported")
    log.info("%s model written to %s", kind, directory)
    return TrainResult(kind, ablation, directory, result.global_step, r.batch_size, False, result.seconds_per_step,
                       metrics)


def _start_weights(directory: Path, kind: ModelKind, config: Any) -> tuple[dict, dict]:
    """The weights of a finished model to start a run from, and what the training record says of them; refused
    unless it is a model of this kind with this very config."""
    from safetensors.torch import load_file

    from gesticulate.models.checkpoint import load_config

    steps = finished_steps(directory)
    if steps is None:
        raise TrainingError(f"--start-from {directory}: no finished model there (config.json, {WEIGHTS_FILE} and "
                            f"{TRAINING_FILE})")
    try:
        name, trained = load_config(directory)
    except ValueError as err:
        raise TrainingError(f"--start-from: {err}") from None
    if name != kind.network_name:
        raise TrainingError(f"--start-from {directory}: a {name}, not a {kind.network_name} ({kind.name} model)")
    if config_to_dict(trained) != config_to_dict(config):
        raise TrainingError(f"--start-from {directory}: a {name} of another config than the {kind.name} model to "
                            "train (it needs the same preset, ablation and people)")
    return load_file(str(directory / WEIGHTS_FILE)), {"model": directory.name, "steps": steps}


def _export(directory: Path, model: nn.Module, lip: LipKeypointStats | None, record: dict) -> None:
    """The network on the CPU in eval mode (EMA weights where kept), then the marker that it finished."""
    model = model.to("cpu").eval()
    save_model(directory, model)
    if lip is not None:
        lip.save(directory / LIP_STATS_FILE)
    write_training_record(directory, record)


def train_all(data_dir: str | Path, out_dir: str | Path, preset: str = "small", *, steps_scale: float = 1.0,
              force: bool = False, **options) -> list[TrainResult]:
    """lip, face, vq, guide, body in that order, finished ones skipped; a corpus without our rig
    skips the lip regressor and trains the face "w/o L"; a people directory trains each as one model of all its
    people. `options` go to train_model."""
    corpus = open_training_data(data_dir).corpus
    results = []
    for kind in ORDER:
        if KINDS[kind].learns_lip_keypoints and not has_lip_keypoints(corpus):
            log.warning("%s: no lip regressor for this corpus; the face model is trained \"w/o L\"",
                        no_lip_keypoints_reason(corpus))
            continue
        results.append(train_model(kind, data_dir, out_dir, preset, steps_scale=steps_scale, force=force, **options))
    return results


__all__ = ["ORDER", "TrainResult", "TrainingError", "train_all", "train_model"]

