"""`gesticulate evaluate`: the paper's Table 1 and Table 2 on the test chunks of a corpus, as JSON.

Beside the full model:
- Random and KNN (evaluation/baselines.py);
- VQ-only: the guide poses the model samples, decoded by the VQ-VAE and linearly upsampled to
  30 fps (the coarse stage alone);
- the ablation models the bundle holds (models.kinds.PAPER_ABLATIONS): body "uncond", "w/o P"
  (= the diffusion-only, LDA-like baseline), "w/o A", and face "w/o L", each swapped into the full
  pipeline and run with the same seeds;
- "Ours (GT guide poses)": the body driven by the ground truth's own 1 fps poses, a perfect guide
  transformer;
- "Ours (streaming)": the full model in live streaming's short windows (generation.defaults.STREAM_*),
  which `Pipeline.stream` reproduces exactly (tests/test_stream.py): what real time costs the motion.
The ground truth gives each metric's floor and ceiling: FD between independent ground-truth takes
of the same audio (the best FD any model can reach) and the takes' own Div_sample.

A people directory (data.people) is evaluated person by person, as the paper's per-person test sets
are, and its figures pooled over everyone's chunks: each person's test chunks, generated as that
person (a person-conditioned bundle) and compared with their own ground truth; Random and KNN draw
from that person's own training scenes.
"""

from __future__ import annotations

import hashlib
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from gesticulate.analysis import joint_speed, keyframe_speed_peak, keyframe_step, motion_figures
from gesticulate.bundle.layout import CONFIG_FILE, model_dir as bundle_model_dir
from gesticulate.data.corpus import Corpus
from gesticulate.data.people import is_corpus, open_people
from gesticulate.data.windows import evaluation_chunks
from gesticulate.evaluation import metrics
from gesticulate.evaluation.baselines import SegmentBank
from gesticulate.evaluation.beat import audio_onsets, beat_consistency, motion_beats
from gesticulate.evaluation.lip_metrics import lip_errors
from gesticulate.io import free_cores
from gesticulate.generation.defaults import STREAM_PIPELINE, STREAM_SETTINGS
from gesticulate.generation.settings import SamplingSettings
from gesticulate.models.kinds import PAPER_ABLATIONS
from gesticulate.rig import face as face_rig
from gesticulate.timebase import FPS

if TYPE_CHECKING:
    from gesticulate.pipeline import Pipeline

CHUNK = 600  # 20 s, as in the paper
DIFFUSION_ONLY = "Diffusion-only (w/o P)"  # audio-conditioned body diffusion without guide poses, LDA-like
ABLATION_ROWS = {("body", "uncond"): "Ours Uncond", ("body", "w/o P"): DIFFUSION_ONLY, ("body", "w/o A"): "Ours w/o A",
                 ("face", "w/o L"): "Ours w/o L"}
# a diagnostic beyond the paper: the body model driven by the ground truth's own poses at 1 fps, i.e. a
# perfect guide transformer; its gap to "Ours" is what the sampled guide poses cost
ORACLE = "Ours (GT guide poses)"
STREAMING = "Ours (streaming)"
ROWS = ("Random", "KNN", "VQ-only", DIFFUSION_ONLY, "Ours Uncond", "Ours w/o A", "Ours w/o L", "Ours", STREAMING,
        ORACLE)
FIGURE7 = ("Ours", DIFFUSION_ONLY, "VQ-only")


@dataclass(frozen=True)
class TestChunk:
    """20 s of a test scene: whose corpus (person None: a corpus without people), which scene, from which frame."""

    corpus: Corpus
    person: str | None
    scene: str
    start: int

    def audio(self) -> np.ndarray:
        return self.corpus.audio(self.scene, self.start, self.start + CHUNK)

    def takes(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """(body, face) of every ground-truth take; take 0's lost face frames are NaN (the measures leave them out)."""
        s, e = self.start, self.start + CHUNK
        return [(b[s:e], self.corpus.tracked_face(self.scene, s, e) if r == 0 else f[s:e])
                for r, (b, f) in enumerate(self.corpus.takes(self.scene))]


def test_set(data_dir: str | Path) -> tuple[dict[str | None, Corpus], list[TestChunk]]:
    """The corpora (by person; {None: corpus} without people) and their test chunks, round robin: the first chunk
    of everyone's first test scene, of everyone's second, ..., then the second chunks (so that --chunks N spreads
    over people and scenes)."""
    corpora: dict[str | None, Corpus] = ({None: Corpus(data_dir)} if is_corpus(data_dir)
                                         else dict(open_people(data_dir)))
    for person, corpus in corpora.items():
        if not corpus.rig or not corpus.rig.is_mannequin:
            raise ValueError(f"{corpus.directory}: evaluation needs a corpus of our rig (lip keypoints, joints)")
    chunks = [TestChunk(corpus, person, name, start) for person, corpus in corpora.items()
              for name, start in evaluation_chunks(corpus, "test", CHUNK)]
    people = list(corpora)
    nth = {(p, name): i for p, corpus in corpora.items() for i, name in enumerate(corpus.split["test"])}
    return corpora, sorted(chunks, key=lambda c: (c.start, nth[c.person, c.scene], people.index(c.person)))


@dataclass
class MethodMotion:
    """(S, N, T, D) body and face of one method over the N chunks; None for a part it does not make."""

    body: np.ndarray | None
    face: np.ndarray | None


def chunks_sha256(audio: list[np.ndarray], takes: MethodMotion) -> str:
    """SHA-256 of the test chunks' audio and every ground-truth take: two reports rest on the same test set only if
    it is the same (a corpus synthesised again need not be, byte for byte: docs/models.md, "The evaluation")."""
    digest = hashlib.sha256()
    for a in (*audio, takes.body, takes.face):
        digest.update(np.ascontiguousarray(a).tobytes())
    return digest.hexdigest()


def upsample_guide_poses(guide: np.ndarray, frames: int, stride: int = 30) -> np.ndarray:
    """(S, K, D) 1 fps guide poses -> (S, frames, D) by linear interpolation (held after the last)."""
    keys = np.arange(guide.shape[1]) * stride
    t = np.arange(frames)
    return np.stack([np.stack([np.interp(t, keys, g[:, d]) for d in range(g.shape[1])], -1) for g in guide])


def _lip_table(gt_face: np.ndarray, face: np.ndarray) -> dict[str, float]:
    idx = {k: face_rig.lip_keypoint_index(n) for k, n in
           (("upper", "upper_lip_mid"), ("lower", "lower_lip_mid"), ("left", "mouth_corner_left"),
            ("right", "mouth_corner_right"))}
    pred = face_rig.lip_keypoints(face)  # (S, N, T, K, 3)
    return lip_errors(np.broadcast_to(face_rig.lip_keypoints(gt_face), pred.shape), pred, **idx)


def _behaviour(audio: list[np.ndarray], onsets: list[np.ndarray], m: MethodMotion) -> dict[str, float]:
    """Listener/speaker motion ratio, beat consistency and mouth/loudness correlation, samples pooled.

    onsets: the self's audio onsets of each chunk (audio_onsets); a part the method lacks has no figures.
    """
    s, n_chunks = len(m.body if m.body is not None else m.face), len(audio)
    clips = [(i, n) for i in range(s) for n in range(n_chunks)]
    figures = motion_figures((audio[n], None if m.face is None else m.face[i, n],
                              None if m.body is None else m.body[i, n],
                              None if m.face is None else np.isfinite(m.face[i, n]).all(-1)) for i, n in clips)
    row = {}
    if m.body is not None:
        row["listener/speaker"] = figures.listener_speaker_motion_ratio
        row["beat"] = float(np.nanmean([beat_consistency(motion_beats(joint_speed(m.body[i, n])), onsets[n])
                                        for i, n in clips]))
        row["keyframe speed peak"] = keyframe_speed_peak(m.body[i, n] for i, n in clips)
        row["keyframe step"] = keyframe_step(m.body[i, n] for i, n in clips)
    if m.face is not None:
        row["mouth~loudness"] = figures.mouth_loudness_correlation
    return row


def _ablation_pipelines(model_dir: Path, ablations_dir: Path) -> tuple[dict[str, tuple["Pipeline", str]], list[str]]:
    """{row: (the model's pipeline with that ablation swapped in, the part it makes)}, and the ablations not found."""
    from gesticulate.pipeline import Pipeline

    found, missing = {}, []
    for kind, ablation in PAPER_ABLATIONS:
        sub = bundle_model_dir(ablations_dir, kind, ablation)
        if (sub / CONFIG_FILE).is_file():
            swapped = Pipeline.from_pretrained(model_dir, **{kind: str(sub.resolve())})
            found[ABLATION_ROWS[kind, ablation]] = (swapped, kind)
        else:
            missing.append(sub.name)
    return found, missing


@dataclass
class _Models:
    """The pipelines one evaluation runs: the model, its streaming twin (None: not asked for), its ablations."""

    pipe: "Pipeline"
    live: "Pipeline | None"
    ablated: dict[str, tuple["Pipeline", str]]
    missing: list[str]


def _load_models(model_dir: Path, ablations_dir: Path, streaming: bool) -> _Models:
    from gesticulate.pipeline import Pipeline

    pipe = Pipeline.from_pretrained(model_dir)
    live = Pipeline.from_pretrained(model_dir, **STREAM_PIPELINE) if streaming else None
    if live is not None:
        live.face_for(SamplingSettings(**STREAM_SETTINGS))  # a bundle without live streaming's face is refused now
    return _Models(pipe, live, *_ablation_pipelines(model_dir, ablations_dir))


def _chunk_motion(models: _Models, person: str | None, audio: np.ndarray, gt_keyframes: np.ndarray, samples: int,
                  seed: int, sampling: dict) -> dict[str, dict[str, np.ndarray]]:
    """Every model's motion for one chunk: row -> part -> (S, T, D)."""
    pipe = models.pipe
    # the same seed for every model: "w/o A" gets the guide poses of "Ours"; the chunk's own person moves
    common = dict(samples=samples, seed=seed, person=person if pipe.people else None, **sampling)
    motion = pipe(audio, **common)
    rows = {"Ours": {"body": motion.body, "face": motion.face},
            "VQ-only": {"body": upsample_guide_poses(motion.guide_poses, CHUNK, pipe.stride)}}
    if models.live is not None:
        live = models.live(audio, **{**common, **STREAM_SETTINGS})
        rows[STREAMING] = {"body": live.body, "face": live.face}
    rows[ORACLE] = {"body": pipe(audio, parts=("body",), guide_poses=gt_keyframes, **common).body}
    for name, (ablation, kind) in models.ablated.items():
        rows[name] = {kind: getattr(ablation(audio, parts=(kind,), **common), kind)}
    return rows


_WORKER: _Models | None = None  # a worker process's pipelines, loaded once by _start_worker


def _start_worker(model_dir: Path, ablations_dir: Path, streaming: bool, threads: int) -> None:
    import torch

    global _WORKER
    torch.set_num_threads(threads)
    _WORKER = _load_models(model_dir, ablations_dir, streaming)


def _worker_chunk_motion(*args) -> dict[str, dict[str, np.ndarray]]:
    assert _WORKER is not None
    return _chunk_motion(_WORKER, *args)


def _all_motion(models: _Models | None, load: tuple, todo: list[TestChunk], audio: list[np.ndarray],
                gt: MethodMotion, stride: int, samples: int, seeds: list[int], sampling: dict, workers: int,
                report: Callable[[int], None] | None) -> dict[tuple[int, int], dict[str, dict[str, np.ndarray]]]:
    """(repeat, chunk) -> the models' motion, in this process (workers 1) or spread over worker processes that each
    load the pipelines once; every chunk has its own seed, so both ways draw the same motion."""
    jobs = {(r, i): (c.person, audio[i], gt.body[i, ::stride], samples, seed + i, sampling)
            for r, seed in enumerate(seeds) for i, c in enumerate(todo)}
    out, done = {}, 0
    if workers <= 1:
        for key, args in jobs.items():
            out[key] = _chunk_motion(models, *args)
            done += 1
            if report:
                report(done)
        return out
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    import torch

    threads = max(1, torch.get_num_threads() // workers)
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"), initializer=_start_worker,
                             initargs=(*load, threads)) as pool:
        running = {pool.submit(_worker_chunk_motion, *args): key for key, args in jobs.items()}
        for future in as_completed(running):
            out[running[future]] = future.result()
            done += 1
            if report:
                report(done)
    return out


def _one_repeat(motion: dict[int, dict[str, dict[str, np.ndarray]]], banks: dict[str | None, SegmentBank],
                todo: list[TestChunk], audio: list[np.ndarray], samples: int, bank_seed: int) -> dict[str, MethodMotion]:
    """Every method's motion for every chunk, in the order of ROWS; motion: chunk -> the models' motion."""
    rng = np.random.default_rng(bank_seed)
    parts: dict[str, dict[str, list[np.ndarray]]] = defaultdict(lambda: defaultdict(list))  # row -> part -> chunks
    for i, (chunk, a) in enumerate(zip(todo, audio, strict=True)):
        for name, row in motion[i].items():
            for part, m in row.items():
                parts[name][part].append(m)
        bank = banks[chunk.person]
        for name, (b, f) in (("Random", bank.random(samples, rng)), ("KNN", bank.nearest(a, samples))):
            parts[name]["body"].append(b)
            parts[name]["face"].append(f)
    return {name: MethodMotion(*(np.stack(parts[name][k], 1) if k in parts[name] else None for k in ("body", "face")))
            for name in ROWS if name in parts}


def evaluate(model_dir, data_dir, *, samples: int = 5, steps: int | None = None, chunks: int | None = None,
             repeats: int = 1, seed: int = 0, ablations_dir=None, streaming: bool = False, workers: int | None = None,
             progress: Callable[[int, int], None] | None = None) -> dict:
    """Table 1 (body, face), Table 2 (lips) and behaviour figures for the model, its ablations and the baselines.

    data_dir: a corpus, or a people directory (every person's test chunks, figures pooled over them).
    ablations_dir: the bundle whose body-uncond, body-wo-P, body-wo-A and face-wo-L models are
    evaluated in place of the model's own body / face (default: model_dir); absent ones are skipped.
    streaming: also the STREAMING row (its short windows cost about three times the full model's time).
    workers: processes generating the chunks side by side (default: one per free core); the figures do not depend
    on it.
    """

    corpora, todo = test_set(data_dir)
    todo = todo[:chunks]
    banks = {person: SegmentBank(corpus, CHUNK) for person, corpus in corpora.items()}  # the data, before the models
    for person, bank in banks.items():
        if len(bank.segments) < samples:
            raise ValueError(f"{bank.corpus.directory}: its train scenes hold {len(bank.segments)} segments of "
                             f"{CHUNK / FPS:g} s and Random and KNN draw one per sample; use --samples "
                             f"{len(bank.segments)} or less, or a corpus with more training motion")
    load = (Path(model_dir), Path(ablations_dir or model_dir), streaming)
    models = _load_models(*load)  # here too: a bundle that does not load fails before any worker starts
    missing, stride = models.missing, models.pipe.stride
    workers = min(workers or free_cores(), len(todo) * repeats)
    if workers > 1:
        models = None  # the workers load their own; this process only gathers
    audio = [c.audio() for c in todo]
    takes = [c.takes() for c in todo]
    n_takes = min(len(t) for t in takes)
    gt_takes = MethodMotion(np.stack([np.stack([t[r][0] for t in takes]) for r in range(n_takes)]),
                            np.stack([np.stack([t[r][1] for t in takes]) for r in range(n_takes)]))
    gt = MethodMotion(gt_takes.body[0], gt_takes.face[0])
    sampling = {} if steps is None else {"steps": steps}
    report = None if progress is None else lambda done: progress(done, repeats * len(audio))
    motion = _all_motion(models, load, todo, audio, gt, stride, samples, [seed + 1000 * r for r in range(repeats)],
                         sampling, workers, report)
    runs: dict[str, list[MethodMotion]] = defaultdict(list)
    for r in range(repeats):
        for name, m in _one_repeat({i: motion[r, i] for i in range(len(todo))}, banks, todo, audio, samples,
                                   seed + r).items():
            runs[name].append(m)

    def summary(rows: list[dict[str, float]]) -> dict[str, dict[str, float]]:
        return {k: {"mean": float(np.mean([r[k] for r in rows])), "std": float(np.std([r[k] for r in rows]))}
                for k in rows[0]}

    onsets = [audio_onsets(a) for a in audio]
    people = [p for p in corpora if p is not None]
    result: dict = {"chunks": len(todo), "samples": samples, "repeats": repeats, "ground_truth_takes": n_takes,
                    "people": {p: sum(c.person == p for c in todo) for p in people},
                    "test_scenes": len({(c.person, c.scene) for c in todo}), "seconds": len(todo) * CHUNK / 30,
                    "ablations_missing": missing, "test_set_sha256": chunks_sha256(audio, gt_takes),
                    "table1": {"body": {}, "face": {}}, "table2": {}, "behaviour": {}}
    if n_takes > 1:  # the floor of FD and the ceiling of Div_sample
        for part in ("body", "face"):
            other = getattr(gt_takes, part)[1:]
            result["table1"][part]["GT (other takes)"] = summary([metrics.table1(getattr(gt, part), other, seed)])
    for name, method_runs in runs.items():
        for part in ("body", "face"):
            if getattr(method_runs[0], part) is not None:
                result["table1"][part][name] = summary([metrics.table1(getattr(gt, part), getattr(m, part), seed)
                                                        for m in method_runs])
        if method_runs[0].face is not None:
            result["table2"][name] = summary([_lip_table(gt.face, m.face) for m in method_runs])
        result["behaviour"][name] = summary([_behaviour(audio, onsets, m) for m in method_runs])
    result["behaviour"]["GT"] = summary([_behaviour(audio, onsets, MethodMotion(gt.body[None], gt.face[None]))])
    # the paper's Figure 7: distance of each pose to the mean pose over the first chunk, GT vs ours vs diffusion-only
    mean_pose = gt.body.reshape(-1, gt.body.shape[-1]).mean(0)
    distance = lambda body: np.linalg.norm(body - mean_pose, axis=-1).tolist()  # noqa: E731
    result["figure7"] = {"audio": audio[0][::160, 0].tolist(), "GT": distance(gt.body[0]),
                         **{name: distance(runs[name][0].body[0, 0]) for name in FIGURE7 if name in runs}}
    return result
