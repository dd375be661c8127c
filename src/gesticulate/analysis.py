"""Motion analysis shared by the corpus generator, the evaluation and the benchmarks.

Two sanity figures, measured from audio and motion alone (a corpus, or generated motion):

(a) does the self's mouth follow the self's own voice? Pearson correlation of a mouth-opening
    signal with the loudness envelope of channel 0, over all frames with a tracked face;
(b) does the self move less while listening? Mean joint speed while only the partner speaks,
    over mean joint speed while the self speaks.

Who speaks when comes from the audio too: an energy threshold on each channel.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import soundfile as sf
from scipy.ndimage import maximum_filter1d, uniform_filter1d

from gesticulate.data.layout import scene_names, scene_paths
from gesticulate.rig.blendshapes import blendshape_index
from gesticulate.rig.pose import joint_positions
from gesticulate.timebase import FPS, SAMPLES_PER_FRAME

SPEECH_BELOW_PEAK_DB = 18.0  # a frame is speech when within this many dB of the channel's loud frames
LOUD_PERCENTILE = 95.0  # "the loud frames": robust while a person talks at least 5 % of the time
HANGOVER = 0.2  # s: gaps this short inside speech still count as speech
ENVELOPE_SMOOTHING = 5  # frames of moving average on the loudness envelope


def frame_rms(track: np.ndarray, frames: int) -> np.ndarray:
    """RMS of a mono track in each frame's 1600 samples."""
    x = np.asarray(track[: frames * SAMPLES_PER_FRAME], np.float64)
    x = np.pad(x, (0, frames * SAMPLES_PER_FRAME - len(x)))
    return np.sqrt(np.mean(x.reshape(frames, SAMPLES_PER_FRAME) ** 2, axis=1))


@dataclass(frozen=True)
class SanityFigures:
    mouth_loudness_correlation: float  # (a), over the whole corpus
    listener_speaker_motion_ratio: float  # (b), over the whole corpus
    scenes: int
    frames: int


def speaking(channel: np.ndarray) -> np.ndarray:
    """(frames,) bool: speech on this channel, by an energy threshold with a short hangover."""
    rms = frame_rms(channel, len(channel) // SAMPLES_PER_FRAME)
    db = 20 * np.log10(rms + 1e-10)
    active = db > np.percentile(db, LOUD_PERCENTILE) - SPEECH_BELOW_PEAK_DB
    return maximum_filter1d(active.astype(np.uint8), size=int(HANGOVER * FPS) * 2 + 1) > 0


def mouth_opening(face: np.ndarray) -> np.ndarray:
    """How far the lips are apart: the jaw, less the lip closure, plus the lips' own opening."""
    g = lambda name: face[:, blendshape_index(name)]  # noqa: E731
    lips = 0.25 * (g("mouthLowerDownLeft") + g("mouthLowerDownRight") + g("mouthUpperUpLeft") + g("mouthUpperUpRight"))
    return g("jawOpen") - g("mouthClose") + lips


def joint_speed(body: np.ndarray) -> np.ndarray:
    """(frames,) mean speed of the joints, m/s (the first frame repeats the second)."""
    pos = joint_positions(body)
    v = np.linalg.norm(np.diff(pos, axis=0), axis=-1).mean(axis=-1) * FPS
    return np.concatenate([v[:1], v]) if len(v) else np.zeros(len(body))


def keyframe_speed_profile(bodies: Iterable[np.ndarray], period: int = 30) -> np.ndarray:
    """(period,) mean joint speed at each frame offset from the guide-pose keyframes (frames 0, 30, ...),
    over clips that start on a keyframe. A body that holds each keyframe and jumps between them peaks
    between keyframes; natural motion has no such rhythm."""
    total, count = np.zeros(period), 0
    for body in bodies:
        speed = joint_speed(body)
        whole = len(speed) // period * period
        total += speed[:whole].reshape(-1, period).sum(0)
        count += whole // period
    return total / max(count, 1)


def keyframe_speed_peak(bodies: Iterable[np.ndarray], period: int = 30) -> float:
    """The keyframe speed profile's peak over its minimum: 1 = no keyframe rhythm at all, infinite for a
    body that stands still at some offset in every period (NaN for one that never moves)."""
    profile = keyframe_speed_profile(bodies, period)
    if profile.max() <= 0:
        return float("nan")
    return float(profile.max() / profile.min()) if profile.min() > 0 else float("inf")


def keyframe_step(bodies: Iterable[np.ndarray], period: int = 30) -> float:
    """Mean distance (m) the joints travel from one 1 fps keyframe to the next, over clips: how far apart
    consecutive guide poses are (for sampled guide poses, against the ground truth's)."""
    steps = [np.linalg.norm(np.diff(joint_positions(body[::period]), axis=0), axis=-1).mean(-1) for body in bodies]
    steps = [s for s in steps if len(s)]
    return float(np.concatenate(steps).mean()) if steps else float("nan")


def motion_figures(clips: Iterable[tuple[np.ndarray, np.ndarray | None, np.ndarray | None, np.ndarray | None]]
                   ) -> SanityFigures:
    """Figures (a) and (b) over clips of (audio (N, 2), face (T, 52), body (T, 315), tracked (T,) or None).

    The same measure serves the ground truth and generated motion of the same audio. Clips without
    a face (None) leave out figure (a), clips without a body figure (b); with none, it is NaN.
    """
    mouth, env = [np.zeros(0)], [np.zeros(0)]
    listen_speed, talk_speed = [np.zeros(0)], [np.zeros(0)]
    frames = count = 0
    for audio, face, body, tracked in clips:
        t = len(face if face is not None else body)
        if face is not None:
            tracked = np.ones(t, bool) if tracked is None else tracked
            loud = uniform_filter1d(frame_rms(audio[:, 0], t), ENVELOPE_SMOOTHING)
            mouth.append(mouth_opening(face)[tracked])
            env.append(loud[tracked])
        if body is not None:
            self_talk, partner_talk = speaking(audio[:, 0])[:t], speaking(audio[:, 1])[:t]
            speed = joint_speed(body)
            listen_speed.append(speed[partner_talk & ~self_talk])
            talk_speed.append(speed[self_talk])
        frames, count = frames + t, count + 1
    m, e = np.concatenate(mouth), np.concatenate(env)
    corr = float(np.corrcoef(m, e)[0, 1]) if len(m) and m.std() > 0 and e.std() > 0 else float("nan")
    listen, talk = np.concatenate(listen_speed), np.concatenate(talk_speed)
    ratio = float(listen.mean() / talk.mean()) if len(listen) and len(talk) and talk.mean() > 0 else float("nan")
    return SanityFigures(corr, ratio, count, frames)


def sanity_figures(corpus: str | Path, scenes: list[str] | None = None) -> SanityFigures:
    """Figures (a) and (b) over the scenes of a corpus directory (all scenes by default)."""
    corpus = Path(corpus)
    names = scenes if scenes is not None else scene_names(corpus)

    def clips():
        for name in names:
            paths = scene_paths(corpus, name)
            audio, _ = sf.read(paths["audio"], dtype="float32", always_2d=True)
            face, body, missing = np.load(paths["face"]), np.load(paths["body"]), np.load(paths["missing"])
            tracked = np.ones(len(face), bool)
            tracked[missing[(missing >= 0) & (missing < len(face))]] = False
            yield audio, face, body, tracked

    return motion_figures(clips())
