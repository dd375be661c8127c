"""Writing a bundle (bundle.layout says what is where): the files training shares between its models,
the training records, and the half-precision release copy.

Every model in a bundle must come from the same data: the shared files are written once and a
later run on different data is refused instead of silently mixing normalisations.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import torch

from gesticulate.bundle.layout import (
    FEATURE_STATS_FILE,
    PEOPLE_FILE,
    RIG_FILE,
    SHARED_FILES,
    STATS_FILE,
    TRAINING_FILE,
    WEIGHTS_FILE,
    distilled_dir,
    model_dir,
)
from gesticulate.bundle.layout import BundleError
from gesticulate.bundle.people import read_people
from gesticulate.data.corpus import Corpus
from gesticulate.data.stats import Stats
from gesticulate.io import atomic_write, atomic_write_text, read_npz
from gesticulate.models.kinds import KINDS, PAPER_ABLATIONS
from gesticulate.rig.metadata import RigMetadata


def write_training_record(directory: Path, record: dict) -> Path:
    return atomic_write_text(directory / TRAINING_FILE, json.dumps(record, indent=2, default=str) + "\n")


def _refuse(out_dir: Path, name: str, why: str) -> None:
    raise BundleError(
        f"{out_dir / name}: {why}; the models already in {out_dir} were trained on other data. "
        f"Train into a new --out directory (or delete {out_dir} to start over)."
    )


def _save_npz(path: Path, arrays: dict[str, np.ndarray]) -> None:
    atomic_write(path, lambda p: np.savez(open(p, "wb"), **arrays))


def _write_or_check_arrays(out_dir: Path, name: str, arrays: dict[str, np.ndarray]) -> None:
    path = out_dir / name
    if path.is_file():
        try:
            old = read_npz(path)
        except ValueError as err:
            raise BundleError(f"{err}; remove it and train again") from None
        same = set(old) == set(arrays) and all(
            old[k].shape == np.shape(v) and np.allclose(old[k], v, rtol=1e-5, atol=1e-6) for k, v in arrays.items())
        if not same:
            _refuse(out_dir, name, "differs from the one of this corpus")
        return
    _save_npz(path, arrays)


def corpus_rig(corpus: Corpus) -> RigMetadata:
    """The corpus' rig, or a bare description of its vectors (the official layout has no rig.json)."""
    if corpus.rig is not None:
        return corpus.rig
    return RigMetadata(name="unknown", fps=corpus.fps, body_dim=corpus.body_dim, face_dim=corpus.face_dim)


def write_people(out_dir: str | Path, people: tuple[str, ...] | list[str], default: str | None = None) -> Path:
    """people.json: the names of a person-conditioned bundle's people, in index order, and whom it moves when
    a generation names nobody (left out: the first)."""
    record = {"people": list(people), **({"default": default} if default is not None else {})}
    return atomic_write_text(Path(out_dir) / PEOPLE_FILE, json.dumps(record, indent=2) + "\n")


def write_bundle_files(out_dir: str | Path, corpus: Corpus, *, stats: Stats | None = None,
                       people: tuple[str, ...] = ()) -> None:
    """rig.json, data_stats.npz (`stats`, default the corpus') and, for a model of several people, people.json;
    or check that the ones already there are this data's (the same people in the same order, or none)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    rig = corpus_rig(corpus)
    if (out_dir / RIG_FILE).is_file():
        old = RigMetadata.load(out_dir)
        if (old.name, old.body_dim, old.face_dim) != (rig.name, rig.body_dim, rig.face_dim):
            _refuse(out_dir, RIG_FILE, f"is for rig {old.name} ({old.body_dim}/{old.face_dim} dims), "
                                       f"this corpus is {rig.name} ({rig.body_dim}/{rig.face_dim})")
    else:
        rig.save(out_dir)
    old_people = read_people(out_dir)
    if tuple(people) != old_people and ((out_dir / STATS_FILE).is_file() or old_people):
        _refuse(out_dir, PEOPLE_FILE, f"lists {', '.join(old_people) or 'no people'}, this data is of "
                                      f"{', '.join(people) or 'one corpus, no people'}")
    if people and not old_people:  # a fresh bundle: before its stats, which a rerun then finds with their people
        write_people(out_dir, people)
    _write_or_check_arrays(out_dir, STATS_FILE, (corpus.stats if stats is None else stats).as_dict())


def write_feature_stats(out_dir: str | Path, mean: np.ndarray, std: np.ndarray) -> None:
    """feature_stats.npz (the log-mel stats inside every model), or check the one already there."""
    _write_or_check_arrays(Path(out_dir), FEATURE_STATS_FILE, {"mean": np.asarray(mean, np.float32),
                                                               "std": np.asarray(std, np.float32)})


def release_bundle(out_dir: str | Path, release_dir: str | Path, dtype: torch.dtype = torch.float16, *,
                   default_person: str | None = None, ablations: bool = False) -> Path:
    """Copy a trained bundle's full models (not its ablations, not its training runs), floating weights
    stored as `dtype`; `default_person` names whom a person-conditioned release moves by default.
    `ablations`: copy the paper's ablation models instead (BUNDLE/body-wo-P, ...): the companion that
    `evaluate --ablations` reads beside a release.

    Half precision halves the size (what lets the default model live in the repository); models
    load it into their float32 parameters as usual. A distilled student (face-distilled/, body-distilled/) leaves
    out the tensors that equal its teacher's in the release (the face's frozen lip regressor), which loading takes
    from the teacher: the teacher goes into the release first, or is there from an earlier one.
    """
    from safetensors.torch import load_file, save_file

    out_dir, release_dir = Path(out_dir), Path(release_dir)
    if out_dir.resolve() == release_dir.resolve():
        raise BundleError(f"{release_dir}: the release must go to another directory than the bundle")
    people = read_people(out_dir)
    if default_person is not None and default_person not in people:
        raise BundleError(f"{out_dir} has no person {default_person!r} to move by default; "
                          + (f"choose from {', '.join(people)}" if people else "it is not person-conditioned"))
    release_dir.mkdir(parents=True, exist_ok=True)
    for shared in SHARED_FILES:
        if (out_dir / shared).is_file():
            shutil.copyfile(out_dir / shared, release_dir / shared)
    if default_person is not None:
        write_people(release_dir, people, default_person)
    teachers = {distilled_dir(kind).name: kind for kind in ("face", "body")}  # a distilled student: its teacher
    wanted = ({model_dir(out_dir, kind, ablation).name for kind, ablation in PAPER_ABLATIONS} if ablations
              else {*KINDS, *teachers})
    models = sorted(p.parent for p in out_dir.glob(f"*/{WEIGHTS_FILE}") if p.parent.name in wanted)
    if not models:
        raise BundleError(f"{out_dir}: no trained {'ablation ' if ablations else ''}model in it "
                          f"(run `gesticulate train {'KIND --ablation A' if ablations else 'all'}` first)")
    for src in models:
        dst = release_dir / src.name
        dst.mkdir(exist_ok=True)
        for f in src.iterdir():  # config, training record, keypoint stats; not the run/ directory
            if f.name == TRAINING_FILE:  # a release names the corpus, not where it lay on the trainer's disk
                record = json.loads(f.read_text())
                record["corpus"] = Path(record.get("corpus", "")).name
                write_training_record(dst, record)
            elif f.is_file() and f.name != WEIGHTS_FILE:
                shutil.copyfile(f, dst / f.name)
        state = {k: v.to(dtype) if v.is_floating_point() else v for k, v in load_file(src / WEIGHTS_FILE).items()}
        teacher = release_dir / teachers[src.name] / WEIGHTS_FILE if src.name in teachers else None
        if teacher is not None and teacher.is_file():  # a student's tensors equal to its teacher's, kept there once
            kept = load_file(teacher)
            state = {k: v for k, v in state.items() if not (k in kept and torch.equal(kept[k], v))}
        atomic_write(dst / WEIGHTS_FILE, lambda p, s=state: save_file(s, str(p), metadata={"dtype": str(dtype)}))
    return release_dir
