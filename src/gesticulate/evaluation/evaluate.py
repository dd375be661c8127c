"""`gesticulate evaluate`: the paper's Table 1 and Table 2 on the test chunks of a corpus, as JSON.

Methods that need no extra training are evaluated beside the full model: Random and KNN
(evaluation/baselines.py) and VQ-only (the guide poses the model samples, decoded by the VQ-VAE
and linearly upsampled to 30 fps: the coarse stage alone). The ground truth gives each metric's
floor and ceiling: FD between independent ground-truth takes of the same audio (the best FD any
model can reach) and the takes' own Div_sample.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gesticulate.data.corpus import Corpus
from gesticulate.data.windows import evaluation_chunks
from gesticulate.evaluation import metrics
from gesticulate.evaluation.baselines import SegmentBank
from gesticulate.evaluation.beat import audio_onsets, beat_consistency, motion_beats
from gesticulate.evaluation.lip_metrics import lip_errors
from gesticulate.rig import FACE_DIM
from gesticulate.rig import face as face_rig
from gesticulate.synth.sanity import joint_speed, motion_figures

CHUNK = 600  # 20 s, as in the paper


@dataclass
class MethodMotion:
    """(S, N, T, D) body, and face or None, of one method over the N chunks."""

    body: np.ndarray
    face: np.ndarray | None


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


def _behaviour(audio: list[np.ndarray], m: MethodMotion) -> dict[str, float]:
    """Listener/speaker motion ratio, mouth/loudness correlation and beat consistency, samples pooled."""
    s = len(m.body)
    faces = m.face if m.face is not None else np.zeros((*m.body.shape[:3], FACE_DIM), np.float32)  # no face: no mouth figure
    figures = motion_figures((audio[n], faces[i, n], m.body[i, n], None) for i in range(s) for n in range(len(audio)))
    beats = [beat_consistency(motion_beats(joint_speed(m.body[i, n])), audio_onsets(audio[n]))
             for i in range(s) for n in range(len(audio))]
    row = {"listener/speaker": figures.listener_speaker_motion_ratio, "beat": float(np.nanmean(beats))}
    if m.face is not None:
        row["mouth~loudness"] = figures.mouth_loudness_correlation
    return row


def evaluate(model_dir, data_dir, *, samples: int = 5, steps: int | None = None, chunks: int | None = None,
             repeats: int = 1, seed: int = 0, progress: Callable[[int, int], None] | None = None) -> dict:
    """Table 1 (body, face), Table 2 (lips) and behaviour figures for the model and the baselines."""
    from gesticulate.pipeline import Pipeline

    corpus, pipe = Corpus(data_dir), Pipeline.from_pretrained(model_dir)
    if not corpus.rig or not corpus.rig.is_mannequin:
        raise ValueError(f"{data_dir}: evaluation needs a corpus of our rig (lip keypoints, joints)")
    # round robin over the test scenes: the first chunk of each, then the second, ...
    todo = sorted(evaluation_chunks(corpus, "test", CHUNK), key=lambda c: (c[1], c[0]))[:chunks]
    audio = [corpus.audio(n, s, s + CHUNK) for n, s in todo]
    takes = [[(b[s:s + CHUNK], f[s:s + CHUNK]) for b, f in corpus.takes(n)] for n, s in todo]
    n_takes = min(len(t) for t in takes)
    gt_takes = MethodMotion(np.stack([np.stack([t[r][0] for t in takes]) for r in range(n_takes)]),
                            np.stack([np.stack([t[r][1] for t in takes]) for r in range(n_takes)]))
    gt = MethodMotion(gt_takes.body[0], gt_takes.face[0])
    bank = SegmentBank(corpus, CHUNK)
    runs: dict[str, list[MethodMotion]] = {"Random": [], "KNN": [], "VQ-only": [], "Ours": []}
    total = repeats * len(todo)
    for r in range(repeats):
        rng = np.random.default_rng(seed + r)
        ours_b, ours_f, vq_b, rnd, knn = [], [], [], [], []
        for i, a in enumerate(audio):
            motion = pipe(a, samples=samples, seed=seed + 1000 * r + i, **({} if steps is None else {"steps": steps}))
            ours_b.append(motion.body)
            ours_f.append(motion.face)
            vq_b.append(upsample_guide_poses(motion.guide_poses, CHUNK, pipe.stride))
            rnd.append(bank.random(samples, rng))
            knn.append(bank.nearest(a, samples))
            if progress:
                progress(r * len(todo) + i + 1, total)
        runs["Ours"].append(MethodMotion(np.stack(ours_b, 1), np.stack(ours_f, 1)))
        runs["VQ-only"].append(MethodMotion(np.stack(vq_b, 1), None))
        runs["Random"].append(MethodMotion(np.stack([b for b, _ in rnd], 1), np.stack([f for _, f in rnd], 1)))
        runs["KNN"].append(MethodMotion(np.stack([b for b, _ in knn], 1), np.stack([f for _, f in knn], 1)))

    def summary(rows: list[dict[str, float]]) -> dict[str, dict[str, float]]:
        return {k: {"mean": float(np.mean([r[k] for r in rows])), "std": float(np.std([r[k] for r in rows]))}
                for k in rows[0]}

    result: dict = {"chunks": len(todo), "samples": samples, "repeats": repeats, "ground_truth_takes": n_takes,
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
        result["behaviour"][name] = summary([_behaviour(audio, m) for m in method_runs])
    result["behaviour"]["GT"] = summary([_behaviour(audio, MethodMotion(gt.body[None], gt.face[None]))])
    # the paper's Figure 7: distance of each pose to the mean pose, over the first chunk
    mean_pose = gt.body.reshape(-1, gt.body.shape[-1]).mean(0)
    distance = lambda body: np.linalg.norm(body - mean_pose, axis=-1).tolist()  # noqa: E731
    result["figure7"] = {"audio": audio[0][::160, 0].tolist(), "GT": distance(gt.body[0]),
                         "Ours": distance(runs["Ours"][0].body[0, 0]), "VQ-only": distance(runs["VQ-only"][0].body[0, 0])}
    return result
