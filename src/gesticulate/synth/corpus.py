"""`synthesize_corpus`: a synthetic dyadic corpus in the official layout, plus rig.json;
`synthesize_people`: one such corpus per person (DIR/<name>/), as the official release has.

Without people, the self of every scene is a stranger met once, and two voices are held out for
the test scenes. With people, each corpus is one person in every scene (their own voice, test =
the same person in other conversations, as in the paper), so no voice is held out there.

Each scene is made by a fresh Python process (`synth.worker`), as many at a time as there are
cores. Fresh, because espeak-ng's synthesiser carries state from one utterance to the next inside
a process (its voice "flutter" runs on), so a scene's audio would otherwise depend on what the
same process spoke before; in a fresh process the same seed gives the same bytes, however the
scenes are spread over the workers. (A subprocess rather than multiprocessing, which would
re-import the caller's main module and inherit whatever the parent process had set up.)
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import asdict
from pathlib import Path

import numpy as np

from gesticulate.data.layout import FPS, N_TEST, N_VAL, split_scenes
from gesticulate.data.people import is_corpus, person_corpora
from gesticulate.io import atomic_write_text, available_memory, free_cores, free_disk
from gesticulate.rig.metadata import MANNEQUIN
from gesticulate.synth.people import PEOPLE, Person, person
from gesticulate.synth.scene import SceneSpec
from gesticulate.synth.voices import HELD_OUT_VOICES, TRAIN_VOICES, VOICES

INFO_FILE = "synth.json"
_VOICES = 3  # SeedSequence key of the voice casting
_PEOPLE = 4  # SeedSequence key of the person corpora's seeds
DEMO_SELF = "piper/joe"  # the neural voice, the most natural of the engines
DEMO_PARTNERS = ("flite/slt", "flite/awb", "espeak/en-us+f2")


def scene_name(index: int, count: int) -> str:
    """scene01, scene02, ... zero-padded so that names sort in order."""
    return f"scene{index + 1:0{max(2, len(str(count)))}d}"


def splits(names: list[str]) -> dict[str, str]:
    """Scene -> split; a corpus too small for the official split is all training scenes."""
    if len(names) < N_TEST + N_VAL + 1:
        return {n: "train" for n in names}
    return {n: split for split, members in split_scenes(names).items() for n in members}


def cast(names: list[str], split_of: dict[str, str], seed: int, me: Person | None = None) -> dict[str, tuple[str, str]]:
    """(self voice, partner voice) of each scene. A person speaks with their own voice, their
    partners with any other. Without a person, the self of a test scene speaks with a held-out
    voice (in turn), their partner with any other voice; other scenes use training voices only."""
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(_VOICES,)))
    out: dict[str, tuple[str, str]] = {}
    if me is not None:
        others = [v.name for v in VOICES if v.name != me.voice]
        return {name: (me.voice, others[int(rng.integers(len(others)))]) for name in names}
    held = 0
    for name in names:
        if split_of[name] == "test":
            me = HELD_OUT_VOICES[held % len(HELD_OUT_VOICES)]
            held += 1
            pool = [v for v in TRAIN_VOICES + HELD_OUT_VOICES if v != me]
            out[name] = (me, pool[int(rng.integers(len(pool)))])
        else:
            a, b = rng.choice(len(TRAIN_VOICES), size=2, replace=False)
            out[name] = (TRAIN_VOICES[a], TRAIN_VOICES[b])
    return out


def corpus_specs(scenes: int, minutes: float, seed: int, takes: int = 1, person_name: str = "") -> list[SceneSpec]:
    """What each scene of a corpus will be (names, split, voices, length, takes, the self)."""
    if scenes < 1:
        raise ValueError(f"scenes must be at least 1, got {scenes}")
    frames = int(round(minutes * 60 * FPS))
    if frames < FPS:
        raise ValueError(f"a scene must last at least a second, got {minutes} minutes")
    if takes < 1:
        raise ValueError(f"takes must be at least 1 (take 0 is the scene itself), got {takes}")
    names = [scene_name(i, scenes) for i in range(scenes)]
    split_of = splits(names)
    voices = cast(names, split_of, seed, person(person_name) if person_name else None)
    return [
        SceneSpec(name, i, seed, frames, split_of[name], *voices[name], takes if split_of[name] == "test" else 1,
                  person_name)
        for i, name in enumerate(names)
    ]


def cast_people(count: int) -> tuple[Person, ...]:
    """The first `count` people of the cast."""
    if not 1 <= count <= len(PEOPLE):
        raise ValueError(f"people must be 1 to {len(PEOPLE)} (the cast: {', '.join(p.name for p in PEOPLE)}), "
                         f"got {count}")
    return PEOPLE[:count]


def person_seed(seed: int, index: int) -> int:
    """The seed of the corpus of the `index`-th person of a people directory made with `seed`."""
    return int(np.random.SeedSequence(seed, spawn_key=(_PEOPLE, index)).generate_state(1)[0])


def _stale_files(out: Path, specs: list[SceneSpec]) -> list[Path]:
    """Files of an earlier corpus in `out` that this one would not overwrite (they would mix in)."""
    wanted = {s.name: s for s in specs}
    stale = [p for p in out.glob("scene*_*") if p.name.split("_")[0] not in wanted]
    for p in (out / "takes").glob("*/take*_*.npy"):
        spec = wanted.get(p.parent.name)
        take = int(p.name[4:6]) if p.name[4:6].isdigit() else -1
        if spec is None or not 0 < take < spec.takes:
            stale.append(p)
    return sorted(stale)


def run_scene(spec: SceneSpec, out: Path) -> dict:
    """Make one scene in a fresh interpreter; its description comes back on stdout."""
    cmd = [sys.executable, "-m", "gesticulate.synth.worker", json.dumps(asdict(spec)), str(out)]
    env = dict(os.environ, OMP_NUM_THREADS="1")  # one core a scene
    done = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if done.returncode != 0:
        raise RuntimeError(f"synthesising {spec.name} failed:\n{done.stderr.strip()}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def _run_all(jobs: list[tuple[SceneSpec, Path]], workers: int | None,
             progress: Callable[[int, int], None] | None) -> dict[tuple[Path, str], dict]:
    """Every scene of every corpus in one pool, so the cores stay busy across corpora."""
    info: dict[tuple[Path, str], dict] = {}
    workers = min(workers or free_cores(), len(jobs))
    if progress:
        progress(0, len(jobs))
    with ThreadPoolExecutor(max_workers=workers) as pool:
        running = {pool.submit(run_scene, spec, out): (out, spec.name) for spec, out in jobs}
        for done, job in enumerate(as_completed(running), start=1):
            info[running[job]] = job.result()
            if progress:
                progress(done, len(jobs))
    return info


# Measured on `synth --people 1 --scenes 1`: 16.8 MB on disk per scene-minute (48 kHz stereo audio and both
# people's motion), 2.7 MB more per extra take; a scene's worker peaks at 0.56 GB for 2 minutes, 1.04 GB for 4.
DISK_PER_MINUTE = 17e6
DISK_PER_TAKE_MINUTE = 2.7e6
MEMORY_PER_MINUTE = 250e6
MEMORY_PER_SCENE = 1e8


def check_resources(out: Path, corpora: int, scenes: int, minutes: float, takes: int, workers: int | None) -> None:
    """Refuse, before any work, a corpus that would not fit on the disk or a scene that would not fit in memory."""
    running = min(workers or free_cores(), corpora * scenes)
    memory, available = running * (minutes * MEMORY_PER_MINUTE + MEMORY_PER_SCENE), available_memory()
    if available is not None and memory > available:
        raise ValueError(f"{running} scene(s) of {minutes:g} minutes at once need about {memory / 1e9:,.1f} GB of memory "
                         f"and {available / 1e9:,.1f} GB of memory is free; write shorter scenes")
    test = min(N_TEST, scenes)
    disk = corpora * minutes * (scenes * DISK_PER_MINUTE + test * (takes - 1) * DISK_PER_TAKE_MINUTE)
    free = free_disk(out)
    if disk > free:
        raise ValueError(f"{corpora * scenes} scenes of {minutes:g} minutes need about {disk / 1e9:,.1f} GB and "
                         f"{free / 1e9:,.1f} GB is free under {out}; write fewer or shorter scenes")


def _check_empty(out: Path, specs: list[SceneSpec]) -> None:
    stale = _stale_files(out, specs)
    if stale:
        raise FileExistsError(f"{out} holds {len(stale)} files of another corpus (e.g. {stale[0].name}) that this one "
                              "would not overwrite; write to an empty directory or remove them")


def _finish(out: Path, specs: list[SceneSpec], seed: int, minutes: float, takes: int, info: dict[str, dict]) -> None:
    """rig.json and synth.json (how the corpus was made, who the self is, and every scene) of a written corpus."""
    MANNEQUIN.save(out)
    me = specs[0].person
    who = {"person": asdict(person(me))} if me else {"held_out_voices": list(HELD_OUT_VOICES)}
    summary = {"generator": "gesticulate.synth", "seed": seed, "minutes_per_scene": minutes, "takes": takes, **who,
               "scenes": {name: info[name] for name in sorted(info)}}
    atomic_write_text(out / INFO_FILE, json.dumps(summary, indent=2) + "\n")


def synthesize_corpus(
    out_dir: str | Path,
    scenes: int,
    minutes: float,
    seed: int,
    takes: int = 1,
    progress: Callable[[int, int], None] | None = None,
    workers: int | None = None,
    person_name: str = "",
) -> list[str]:
    """Write a synthetic corpus of `scenes` conversations of `minutes` each; returns the scene names.

    Test scenes (the official split's last 4) get `takes - 1` extra motion takes of the same audio.
    `person_name` (one of people.PEOPLE) makes it that person's corpus; else each self is a stranger.
    """
    out = Path(out_dir)
    check_resources(out, 1, scenes, minutes, takes, workers)
    specs = corpus_specs(scenes, minutes, seed, takes, person_name)
    _check_empty(out, specs)
    out.mkdir(parents=True, exist_ok=True)
    info = _run_all([(spec, out) for spec in specs], workers, progress)
    _finish(out, specs, seed, minutes, takes, {name: v for (_, name), v in info.items()})
    return [spec.name for spec in specs]


def synthesize_people(
    out_dir: str | Path,
    people: int,
    scenes: int,
    minutes: float,
    seed: int,
    takes: int = 1,
    progress: Callable[[int, int], None] | None = None,
    workers: int | None = None,
) -> dict[str, list[str]]:
    """Write OUT/<name>/ for each of the first `people` people of the cast, each a complete corpus of
    `scenes` conversations (its own split, takes, rig.json, synth.json); returns {name: scene names}.

    Person k's corpus is `synthesize_corpus(OUT/<name>, ..., seed=person_seed(seed, k), person_name=name)`.
    """
    out = Path(out_dir)
    cast_ = cast_people(people)
    check_resources(out, people, scenes, minutes, takes, workers)
    if is_corpus(out):
        raise FileExistsError(f"{out} is a corpus itself; a people directory holds one corpus per person: "
                              "write to an empty directory")
    others = sorted(set(person_corpora(out)) - {p.name for p in cast_}) if out.is_dir() else []
    if others:
        raise FileExistsError(f"{out} holds corpora of other people ({', '.join(others)}) that this one would not "
                              "overwrite; write to an empty directory or remove them")
    seeds = {p.name: person_seed(seed, k) for k, p in enumerate(cast_)}
    plans = {name: (s, corpus_specs(scenes, minutes, s, takes, name)) for name, s in seeds.items()}
    for name, (_, specs) in plans.items():
        _check_empty(out / name, specs)
    for name in plans:
        (out / name).mkdir(parents=True, exist_ok=True)
    info = _run_all([(spec, out / name) for name, (_, specs) in plans.items() for spec in specs], workers, progress)
    for name, (person_corpus_seed, specs) in plans.items():
        _finish(out / name, specs, person_corpus_seed, minutes, takes,
                {scene: v for (d, scene), v in info.items() if d == out / name})
    return {name: [spec.name for spec in specs] for name, (_, specs) in plans.items()}


def synthesize_conversation(
    out_dir: str | Path,
    seconds: float = 20.0,
    seed: int = 0,
    progress: Callable[[int, int], None] | None = None,
) -> str:
    """One short conversation (a one-scene corpus, partner motion included) for demos; returns its
    scene name. The self speaks with piper's voice, the partner with a voice picked by `seed`."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    frames = int(round(seconds * FPS))
    if frames < FPS:
        raise ValueError(f"a conversation must last at least a second, got {seconds} s")
    spec = SceneSpec(scene_name(0, 1), 0, seed, frames, "train", DEMO_SELF, DEMO_PARTNERS[seed % len(DEMO_PARTNERS)])
    if progress:
        progress(0, 1)
    info = run_scene(spec, out)
    MANNEQUIN.save(out)
    summary = {"generator": "gesticulate.synth", "seed": seed, "seconds": seconds, "scenes": {spec.name: info}}
    atomic_write_text(out / INFO_FILE, json.dumps(summary, indent=2) + "\n")
    if progress:
        progress(1, 1)
    return spec.name
