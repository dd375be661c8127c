"""Conversation audio -> several takes of face and body motion, with the paper's models (Fig. 3).

    audio -> log-mel features (once per window, shared by every model)
          -> guide transformer: 1 fps guide-pose tokens, nucleus (top-p) sampling
          -> RVQ-VAE decode -> guide poses
          -> body diffusion (audio + guide poses, classifier-free guidance)
          -> face diffusion (audio + the frozen lip regressor inside it)
          -> de-normalise with the training corpus' statistics

Any length: clips longer than the 20 s the models were trained on run as overlapping windows
(generation/windows.py) whose guide tokens continue from the previous window and whose diffusion
samples in-paint the previous window's overlap, then crossfade; results go into preallocated
(S, T, D) arrays, so memory grows only with the clip's own audio and motion arrays (model work is
per window: benchmarks/long_audio_memory.py). The S samples of a clip run as
one batch: they differ through their own noise and their own nucleus draws. A person-conditioned
bundle (people.json) moves the person `settings.person` names, in guide, body and face alike.
"""

from __future__ import annotations

import time
from collections import defaultdict
from collections.abc import Callable, Iterable, Iterator
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

import numpy as np
import torch

from gesticulate.audio.load import SAMPLE_RATE, SAMPLES_PER_FRAME, AudioError
from gesticulate.audio.noise import NOISE_DB, room_noise
from gesticulate.bundle import Bundle, BundleError, load_bundle, model_dir
from gesticulate.bundle.layout import distilled_dir
from gesticulate.generation.audio_input import AudioInput, conversation
from gesticulate.generation.defaults import FADE, OVERLAP, WINDOW
from gesticulate.generation.features import InputSpec, WindowInputs, window_input
from gesticulate.generation.guide_track import GuideTrack
from gesticulate.generation.settings import PARTS, SamplingSettings
from gesticulate.generation.streaming import MotionChunk, StreamAudio
from gesticulate.generation.windows import Window, blend, known_frames, plan_windows, window_plan
from gesticulate.models import BodyDiffusion, FaceDiffusion, num_guide_poses
from gesticulate.models.guidance import face_scale
from gesticulate.motion import Motion
from gesticulate.progress import ProgressFn
from gesticulate.rig.metadata import RigMetadata

__all__ = ["PARTS", "MotionChunk", "Pipeline", "SamplingSettings"]


def _face_spec(bundle: Bundle) -> InputSpec | None:
    face = bundle.face
    if face.audio_encoder is not None:
        return InputSpec.of(face.config.audio)
    if face.lip_regressor is not None:
        return InputSpec.of(face.config.lip.audio)
    return None


@dataclass
class _Clip:
    """Everything one clip accumulates over its windows: the joined outputs, normalised, and the guide tokens."""

    body: np.ndarray  # (S, T, body_dim)
    face: np.ndarray  # (S, T, face_dim)
    guide: np.ndarray | None  # (S, K, body_dim) guide poses
    track: GuideTrack | None


class Pipeline:
    """The five trained models of a bundle, composed; call it on audio to get a Motion."""

    def __init__(self, bundle: Bundle, device: torch.device | str = "cpu", *, window: int = WINDOW,
                 overlap: int = OVERLAP, fade: int = FADE, crossfade: bool = True, grow: bool = False,
                 lead: int = 0, guide_window: int = 0, guide_preroll: int = 0):
        self.bundle, self.device = bundle, torch.device(device)
        self.window, self.overlap, self.fade, self.crossfade, self.grow = window, overlap, fade, crossfade, grow
        self.stride = bundle.body.config.guide_stride
        plan_windows(1, window, overlap, fade, self.stride)  # validate the window settings now
        if not (isinstance(lead, int) and 0 <= lead <= self.stride):
            raise ValueError(f"lead={lead!r}: give a whole number of frames from 0 to {self.stride}")
        self.lead = lead
        if not (isinstance(guide_window, int) and guide_window >= 0):
            raise ValueError(f"guide_window={guide_window!r}: give a whole number of frames, 0 or more")
        self.guide_window = guide_window
        if not (isinstance(guide_preroll, int) and guide_preroll >= 0 and guide_preroll % self.stride == 0):
            raise ValueError(f"guide_preroll={guide_preroll!r}: give a whole number of guide keyframes' frames "
                             f"(a multiple of {self.stride}), 0 or more")
        self.guide_preroll, self._preroll_input = guide_preroll, None
        self.specs = {
            "guide": InputSpec.of(bundle.guide.config.audio) if bundle.guide is not None else None,
            "body": InputSpec.of(bundle.body.config.audio) if bundle.body.audio_encoder is not None else None,
            "face": _face_spec(bundle),
        }

    @classmethod
    def from_pretrained(cls, directory: str | Path, device: torch.device | str = "cpu", *, face: str | None = None,
                        body: str | None = None, **kwargs) -> "Pipeline":
        """Load a bundle directory (raises generation.BundleError naming what is missing or wrong).

        face / body: other sub-directories to take those models from (ablations, e.g. "body-wo-P");
        kwargs: window, overlap, fade (frames) of long-audio generation, and crossfade: whether a window's `fade`
        frames crossfade from the previous window's into its own (default) or are its own alone. Those are the
        previous window's last frames, past its last guide keyframe and its audio's end, and the new window's have
        a second of audio past them: live streaming's windows, one every second, join better without the
        crossfade (docs/models.md, "Live streaming's joins"). grow: the windows before the first whole one grow from
        the clip's start by the windows' stride (generation.windows.window_plan): a stream's first frames then come
        out a stride after their audio instead of once a whole window is in. lead (frames, 0 to the guide stride):
        each window also samples the guide keyframes of the `lead` frames after it, its audio's last frame held over
        them (the audio so far is all a stream has), and its body moves towards them. A stream's newest frames then
        head for their next keyframe instead of holding the last one and jumping when it comes (docs/models.md,
        "Keyframes ahead of the stream"). guide_window (frames): the guide transformer of a shorter window reads
        this much audio, the window's last frame held over the rest as over the lead (a stream's windows end at
        the audio so far; the clip's last window, after which the conversation is over, reads its own alone; 0:
        every window its own). A stream's first windows then give the guide a whole window of audio, as it was
        trained on, not 1, 2, 3 ... s (docs/models.md, "The guide's whole window"). guide_preroll (frames, whole
        keyframes): before the conversation the guide hears this much of a quiet room (audio.noise), samples its
        keyframes there once a clip from that alone, and the windows that begin at the conversation's start read it
        before their audio, those keyframes their history: a conversation's first keyframe is then not sampled from
        nothing before it (docs/models.md, "A silence before the guide"; 0: off, as the test scenes chose).
        """
        return cls(load_bundle(directory, device, face=face, body=body), device, **kwargs)

    @property
    def people(self) -> tuple[str, ...]:
        """Who a person-conditioned bundle can move (the `person` setting); () for a bundle of one person."""
        return self.bundle.people

    @property
    def rig(self) -> RigMetadata:
        return self.bundle.rig

    @property
    def fps(self) -> int:
        return self.bundle.rig.fps

    def load_audio(self, audio: AudioInput, partner: AudioInput | None = None) -> np.ndarray:
        """The (N, 2) 48 kHz conversation the pipeline would generate for (raises AudioError)."""
        return conversation(audio, partner)

    @torch.inference_mode()
    def __call__(self, audio: AudioInput, settings: SamplingSettings | None = None, *,
                 partner: AudioInput | None = None, guide_poses: np.ndarray | None = None,
                 progress: ProgressFn | None = None, **overrides) -> Motion:
        """Motion (S = `samples` takes) for `audio`: a file, or an (N, 2) / (N,) array at 48 kHz.

        settings: the knobs (generation.settings.SamplingSettings; its defaults when None), and
        `overrides` any of its fields by name, e.g. `pipe(audio, samples=3, seed=1)`: samples; guidance_*
        (classifier-free guidance scales, 1 = conditional model alone; guide: on the token logits, off by
        default as in the paper); top_p / temperature (nucleus sampling of the guide poses, the main
        diversity knob); steps / sampler (the diffusion solver); seed; parts ("body" or "face" alone: the
        other stays the training mean, a neutral rest); person (who moves, for a person-conditioned bundle:
        one of `people`, default the first; a BundleError names the choices).
        guide_poses: (K, body_dim) or (S, K, body_dim) raw poses at frames 0, 30, 60, ... to drive the
        body with instead of sampled ones (keyframes; K = ceil(frames / 30)).
        """
        opts = _settings(settings, overrides)
        samples = opts.samples
        index = self.bundle.person_index(opts.person)  # a bad name is refused before any model work
        self.face_for(opts)
        self.body_for(opts)
        person = None if index is None else torch.full((samples,), index, dtype=torch.long, device=self.device)
        t_start = time.perf_counter()
        timings: dict[str, float] = defaultdict(float)
        clock = _Clock(timings, self.device)
        with clock("audio"):
            wave = conversation(audio, partner)
        frames = len(wave) // SAMPLES_PER_FRAME  # whole frames: conversation() pads the last one
        windows = plan_windows(frames, self.window, self.overlap, self.fade, self.stride, self.grow)
        clip = self._new_clip(samples, frames, "body" in opts.parts, guide_poses)
        gen = torch.Generator(device=self.device).manual_seed(opts.seed)
        stages = len(opts.parts) + (clip.track is not None)
        for i, win in enumerate(windows):
            self._window(clip, WindowInputs(wave, win.start, win.stop, samples, self.device), win, opts, gen, clock,
                         lambda done: _report(progress, i * stages + done, len(windows) * stages), person,
                         end=i == len(windows) - 1)
        with clock("denormalise"):
            st = self.bundle.stats
            _denormalise(clip.body, st.pose_mean, st.pose_std)
            _denormalise(clip.face, st.code_mean, st.code_std)
            if clip.guide is not None:
                _denormalise(clip.guide, st.pose_mean, st.pose_std)
        timings["total"] = time.perf_counter() - t_start
        settings = {**asdict(opts), "parts": list(opts.parts), "person": None if index is None else self.people[index],
                    "window": self.window, "overlap": self.overlap,
                    "fade": self.fade, "crossfade": self.crossfade, "grow": self.grow, "lead": self.lead,
                    "guide_window": self.guide_window, "guide_preroll": self.guide_preroll,
                    "windows": len(windows),
                    "frames": frames,
                    "bundle": str(self.bundle.directory),
                    "guide_poses_given": guide_poses is not None,
                    "audio": _describe(audio), "partner": _describe(partner)}
        return Motion(face=clip.face, body=clip.body, fps=self.fps, rig=self.rig, settings=settings,
                      guide_poses=clip.guide, timings=dict(timings))

    def stream(self, chunks: Iterable[np.ndarray], sample_rate: int = SAMPLE_RATE,
               settings: SamplingSettings | None = None, *, every: int | None = None, catch_up: bool = False,
               immediate: bool = False, delay: int = 0, **overrides) -> Iterator[MotionChunk]:
        """One take of motion for audio that arrives in chunks, handed out as it becomes final.

        chunks: float32 arrays of any size, (n,) for the self alone or (n, 2) for self and partner, at
        `sample_rate`; the stream ends with them (any length, memory stays bounded). The MotionChunks
        (start, face (F, face_dim), body (F, body_dim), raw values) join into one gap-free motion,
        each frame once, in order; with the same settings it is exactly what calling the pipeline on
        the whole audio gives (generation/streaming.py). A window's motion comes out once its audio and
        one frame more have arrived, so the pipeline's window length sets the latency.

        every (frames, 1 to half the overlap): low latency instead. A window ending at the newest audio runs
        each time `every` frames more have arrived; it in-paints all the motion already handed out, crossfades
        from the previous window's newest `every` frames into its own and hands those out, so a frame comes
        out about 2 x `every` frames plus one window's run after its audio, having been seen by two windows;
        the motion is then not the offline one (windows of the pipeline's length at most, no more look-ahead).
        catch_up (with every): for a live source, where a stream that ran one window per `every` frames would stay
        behind for good once it had fallen behind: when more than `every` frames of new audio are in, one window
        takes all of it (up to half the overlap at once, in whole `every`s), so the motion then depends on when
        the audio came, not only on the audio.
        immediate (with every): each window's new frames go out as soon as it has run, instead of waiting to
        crossfade into the next window: `every` frames less latency, the joins held by the in-painting alone.
        delay (with immediate, frames, 0 to `every` - 1): all but each window's newest `delay` frames go out at once,
        and the next window crossfades from those into its own: the mouth then hears `delay` frames past each frame.
        """
        opts = _settings(settings, overrides)
        if opts.samples != 1:
            raise ValueError(f"a stream makes one take, got samples={opts.samples}")
        if every is not None and not (isinstance(every, int) and 1 <= every <= self.overlap // 2):
            raise ValueError(f"every={every!r}: give a whole number of frames from 1 to half the overlap "
                             f"({self.overlap // 2})")
        if catch_up and every is None:
            raise ValueError("catch_up is for the low-latency stream: give `every` too")
        if immediate and every is None:
            raise ValueError("immediate is for the low-latency stream: give `every` too")
        if delay and not (immediate and isinstance(delay, int) and 0 < delay < every):
            raise ValueError(f"delay={delay!r}: give a whole number of frames below `every` ({every}), with immediate")
        index = self.bundle.person_index(opts.person)  # checked now, not at the first chunk
        self.face_for(opts)
        self.body_for(opts)
        person = None if index is None else torch.full((1,), index, dtype=torch.long, device=self.device)
        return self._stream(iter(chunks), StreamAudio(sample_rate), opts, person, every, catch_up,
                            delay if immediate else None)

    def _stream(self, chunks: Iterator[np.ndarray], audio: StreamAudio, opts: SamplingSettings,
                person: torch.Tensor | None, every: int | None, catch_up: bool,
                delay: int | None) -> Iterator[MotionChunk]:
        """delay: the frames each low-latency window holds back for the next (immediate); None: all it made (the
        crossfading stream)."""
        w, hop, st = self.window, self.window - self.overlap, self.bundle.stats
        clip = self._new_clip(1, w, "body" in opts.parts, None)  # the buffers hold clip frames [origin, origin + w)
        gen = torch.Generator(device=self.device).manual_seed(opts.seed)
        clock = _Clock(defaultdict(float), self.device)
        origin = final = 0
        computed = 0  # the clip frames the last window made: [origin, computed)

        def run(stop: int, known: int, fade: int, end: bool = False) -> None:
            """The window of clip frames [origin, stop), its first `known` in-painted, then `fade` crossfading; end:
            the stream's last, ending with its audio."""
            context = min(1, origin)  # the frame before the window, which its features read
            inputs = WindowInputs(audio.samples, context, context + stop - origin, 1, self.device)
            with torch.inference_mode():  # per window: a generator must not leave it on between yields
                self._window(clip, inputs, Window(0, stop - origin, known, fade), opts, gen, clock,
                             lambda done: None, person, origin, end)

        plan = window_plan(w, self.overlap, self.fade, self.stride, self.grow)  # offline generation's windows
        upcoming, ran = next(plan), None

        def planned(win: Window, end: bool = False) -> None:  # a window of the plan, in clip frames
            while origin < win.start:
                shift()
            run(win.stop, win.known, win.fade, end)

        def hand_out(stop: int) -> MotionChunk:
            nonlocal final
            a, b = final - origin, stop - origin
            body = clip.body[0, a:b] * st.pose_std + st.pose_mean
            face = clip.face[0, a:b] * st.code_std + st.code_mean
            out, final = MotionChunk(final, face.astype(np.float32), body.astype(np.float32)), stop
            return out

        def shift() -> None:  # the next window starts `hop` frames on: keep only what it overlaps
            nonlocal origin
            for buffer, step in ((clip.body, hop), (clip.face, hop), (clip.guide, hop // self.stride)):
                if buffer is not None:
                    buffer[:, :-step] = buffer[:, step:].copy()
                    buffer[:, -step:] = 0
            origin += hop
            audio.forget_before(origin - 1)
            if clip.track is not None:
                clip.track.keep_for(self.bundle.vq, origin // self.stride)

        def live(stop: int, out: int, end: bool = False) -> Iterator[MotionChunk]:
            """A window ending at `stop`; frames up to `out` go out."""
            nonlocal computed
            while stop - origin > w:
                shift()
            run(stop, final - origin, computed - final, end)  # what is out in-painted, the last one's rest crossfaded
            computed = stop
            if out > final:
                yield hand_out(out)

        def ready() -> Iterator[MotionChunk]:  # what the audio so far completes (and the frame features look into)
            nonlocal upcoming, ran
            if every is not None:
                # `every`s one window may move on: half the overlap, as `every` itself, keeps what is out in the window
                most = self.overlap // 2 // every if catch_up else 1
                while audio.frames > computed + every:
                    stop = computed + every * min(most, (audio.frames - computed - 1) // every)
                    yield from live(stop, computed if delay is None else stop - delay)
                return
            while audio.frames > upcoming.stop:
                planned(upcoming)
                ran, upcoming = upcoming, next(plan)
                if upcoming.start + upcoming.known > final:  # the rest crossfades into the next window
                    yield hand_out(upcoming.start + upcoming.known)

        for chunk in chunks:
            audio.add(chunk)
            yield from ready()
        audio.close()
        yield from ready()  # the silence that completes the last frame may complete a window too
        total = audio.frames
        if total == 0:
            raise AudioError("the stream held no audio")
        if every is not None:
            if total > final:
                yield from live(total, total, end=True)
            return
        if ran is None or total > ran.stop:  # where offline generation plans one more window, cut at the end
            planned(Window(upcoming.start, total, upcoming.known, upcoming.fade), end=True)
        if total > final:
            yield hand_out(total)

    def _new_clip(self, samples: int, frames: int, body: bool, given: np.ndarray | None) -> _Clip:
        b = self.bundle
        track = guide = None
        keyframes = num_guide_poses(frames, self.stride)
        if given is not None:
            guide = self._given_guide_poses(given, samples, keyframes)
        elif b.guide is not None and body:
            preroll = self.guide_preroll // self.stride  # keyframes -preroll .. -1: the room before the conversation
            track = GuideTrack(samples, preroll + keyframes, b.guide.config.num_quantizers, self.device, -preroll)
            guide = np.zeros((samples, keyframes, b.body_dim), np.float32)
        return _Clip(np.zeros((samples, frames, b.body_dim), np.float32),
                     np.zeros((samples, frames, b.face_dim), np.float32), guide, track)

    def _given_guide_poses(self, given: np.ndarray, samples: int, keyframes: int) -> np.ndarray:
        """(S, K, body_dim) normalised copies of the caller's raw guide poses, after checking them."""
        if not self.bundle.body.config.use_guide_poses:
            raise ValueError(f"the body model of {self.bundle.directory} takes no guide poses")
        given = np.asarray(given, np.float32)
        want = f"({keyframes}, {self.bundle.body_dim}) or (S, {keyframes}, {self.bundle.body_dim})"
        if given.ndim not in (2, 3) or given.shape[-2:] != (keyframes, self.bundle.body_dim):
            raise ValueError(f"guide_poses must be {want} for this clip (one pose every {self.stride} frames), "
                             f"got {given.shape}")
        if given.ndim == 3 and len(given) not in (1, samples):
            raise ValueError(f"guide_poses holds {len(given)} sets for {samples} samples")
        if not np.isfinite(given).all():
            raise ValueError("guide_poses holds NaN or infinite values")
        st = self.bundle.stats
        normalised = (given - st.pose_mean) / st.pose_std
        return np.broadcast_to(normalised, (samples, keyframes, normalised.shape[-1])).copy()  # a writable copy

    def _window(self, clip: _Clip, inputs: WindowInputs, win: Window, opts: SamplingSettings, gen: torch.Generator,
                clock: "_Clock", report: Callable[[int], None], person: torch.Tensor | None = None,
                origin: int = 0, end: bool = False) -> None:
        """Guide poses, then body, then face for one window, joined into the clip's buffers; person (S,): who moves
        (a person-conditioned bundle), None otherwise. `win` is in the buffers' frames, whose first is frame
        `origin` of the clip (a stream keeps only its recent frames; a multiple of the guide stride); end: the
        clip's last window, which ends where its audio does."""
        done = 0
        diffusion = dict(sampler=opts.sampler, steps=opts.steps, generator=gen, batch_size=opts.samples)
        used = {"guide": clip.track is not None, "body": "body" in opts.parts, "face": "face" in opts.parts}
        with clock("features"):  # the inputs of the models this call runs
            for spec in {s for model, s in self.specs.items() if s is not None and used[model]}:
                inputs(spec)
        guide_poses = None
        if clip.track is not None:
            with clock("guide"):
                guide_poses = self._guide_poses(clip.track, inputs, win, opts, gen, person, origin, end)
                first, inside = win.start // self.stride, num_guide_poses(win.frames, self.stride)
                clip.guide[:, first : first + inside] = guide_poses[:, :inside].cpu().numpy()  # not the lead's
            done += 1
            report(done)
        elif clip.guide is not None:  # the caller's guide poses
            first = win.start // self.stride
            guide_poses = torch.from_numpy(clip.guide[:, first : first + num_guide_poses(win.frames, self.stride)])
            guide_poses = guide_poses.to(self.device)
        if "body" in opts.parts:
            with clock("body"):
                body = self.body_for(opts).sample(self._input(inputs, "body"), win.frames, guide_poses,
                                     guidance_scale=opts.guidance_body, **diffusion,
                                     **_known(clip.body, win, self.device), person=person)
                blend(clip.body, body.float().cpu().numpy(), win, self.crossfade)
            done += 1
            report(done)
        if "face" in opts.parts:
            with clock("face"):
                face = self.face_for(opts).sample(self._input(inputs, "face"), win.frames,
                                                     guidance_scale=self._face_guidance(opts), **diffusion,
                                                     **_known(clip.face, win, self.device), person=person,
                                                     spacing=opts.spacing_face)
                blend(clip.face, face.float().cpu().numpy(), win, self.crossfade)
            report(done + 1)

    def face_for(self, settings: SamplingSettings) -> FaceDiffusion:
        """The face model the settings ask for: the bundle's, or its distilled one (a BundleError if it has none)."""
        return self._model_for("face", settings.distilled_face)

    def body_for(self, settings: SamplingSettings) -> BodyDiffusion:
        """The body model the settings ask for: the bundle's, or its distilled one (a BundleError if it has none)."""
        return self._model_for("body", settings.distilled_body)

    def _model_for(self, part: str, distilled: bool) -> FaceDiffusion | BodyDiffusion:
        if not distilled:
            return getattr(self.bundle, part)
        model = getattr(self.bundle, f"{part}_distilled")
        if model is None:
            teacher = model_dir(self.bundle.directory, part)
            raise BundleError(f"{self.bundle.directory} has no distilled {part} ({distilled_dir(teacher).name}/) for "
                              f"distilled_{part}; make one with `gesticulate train {part} --data CORPUS --out "
                              f"{self.bundle.directory} --distil-from {teacher}`")
        return model

    def _face_guidance(self, opts: SamplingSettings) -> float | torch.Tensor:
        return face_scale(self.bundle.face_dim, opts.guidance_face, opts.guidance_mouth, opts.guidance_gaze,
                          self.device)

    def _input(self, inputs: WindowInputs, model: str) -> torch.Tensor | None:
        spec = self.specs[model]
        return None if spec is None else inputs(spec)

    def _guide_poses(self, track: GuideTrack, inputs: WindowInputs, win: Window, opts: SamplingSettings,
                     gen: torch.Generator, person: torch.Tensor | None = None, origin: int = 0,
                     end: bool = False) -> torch.Tensor:
        """Sample this window's guide tokens (and those of the `lead` frames after it), continuing the overlap's, and
        decode them to guide poses; end: the clip's last window (no guide_window held after it)."""
        first, count = (origin + win.start) // self.stride, num_guide_poses(win.frames + self.lead, self.stride)
        if track.filled >= first + count:  # a low-latency stream's window that reached no new keyframe
            return track.poses(self.bundle.vq, first, count)
        audio, frames = self._input(inputs, "guide"), win.frames
        held = max(self.lead, 0 if end else self.guide_window - frames)  # the lead's audio, the rest: not in yet
        if held:  # the conversation as it is now (its last frame's input) held over them
            last = audio[:, -(audio.shape[1] // frames) :]
            audio = torch.cat([audio, last.repeat(1, held, *[1] * (last.dim() - 2))], 1)
            frames += held
        sample = dict(top_p=opts.top_p, temperature=opts.temperature, generator=gen,
                      guidance_scale=opts.guidance_guide, person=person)
        own = first  # the window's own first keyframe
        if first == 0 and self.guide_preroll:  # a window from the conversation's start: the room before it first
            room, before = self._room(audio.shape[0]), self.guide_preroll // self.stride
            if track.filled < 0:  # its keyframes, once a clip: the guide has heard nothing else yet
                track.write(-before, self.bundle.guide.sample(room, before, num_frames=self.guide_preroll, **sample))
            audio, frames = torch.cat([room, audio], 1), frames + self.guide_preroll
            first, count = -before, count + before
        tokens = self.bundle.guide.sample(audio, count, num_frames=frames, prefix=track.prefix(first, count), **sample)
        track.write(first, tokens)
        return track.poses(self.bundle.vq, own, first + count - own)

    def _room(self, samples: int) -> torch.Tensor:
        """The guide's input for guide_preroll frames of a quiet room on both channels, batched to `samples`."""
        if self._preroll_input is None:  # the same room for every clip: its own seed, at the noise floor's middle
            spec, rng = self.specs["guide"], np.random.default_rng(0)
            n = self.guide_preroll * spec.samples_per_frame
            room = np.stack([room_noise(n, rng, float(np.mean(NOISE_DB))) for _ in range(2)], 1).astype(np.float32)
            self._preroll_input = window_input(room, 0, self.guide_preroll, spec).to(self.device)
        return self._preroll_input[None].expand(samples, *self._preroll_input.shape)


class _Clock:
    """Adds the wall time of `with clock(stage):` blocks to timings[stage] (waiting for the GPU first)."""

    def __init__(self, timings: dict[str, float], device: torch.device):
        self.timings, self.device, self.stage, self.t0 = timings, device, "", 0.0

    def __call__(self, stage: str) -> "_Clock":
        self.stage = stage
        return self

    def __enter__(self) -> None:
        self.t0 = time.perf_counter()

    def __exit__(self, *exc) -> None:
        if self.device.type == "cuda":
            torch.cuda.synchronize(self.device)
        self.timings[self.stage] += time.perf_counter() - self.t0


def _settings(settings: SamplingSettings | None, overrides: dict) -> SamplingSettings:
    names = {f.name for f in fields(SamplingSettings)}
    unknown = sorted(set(overrides) - names)
    if unknown:
        raise TypeError(f"unknown sampling setting(s) {', '.join(unknown)}; the settings are {', '.join(sorted(names))}")
    if "parts" in overrides:
        overrides = {**overrides, "parts": tuple(overrides["parts"])}
    return replace(settings or SamplingSettings(), **overrides)


def _known(buffer: np.ndarray, win: Window, device: torch.device) -> dict[str, torch.Tensor]:
    known = known_frames(buffer, win)
    if known is None:
        return {}
    return {"known": torch.from_numpy(known[0]).to(device), "known_mask": torch.from_numpy(known[1]).to(device)}


def _denormalise(x: np.ndarray, mean: np.ndarray, std: np.ndarray, chunk: int = 4096) -> np.ndarray:
    """In place, a chunk of frames at a time (no full-size temporaries for long clips)."""
    for s in range(x.shape[0]):
        for a in range(0, x.shape[1], chunk):
            piece = x[s, a : a + chunk]
            piece *= std
            piece += mean
    return x


def _describe(audio: AudioInput | None) -> str | None:
    return None if audio is None else "<array>" if isinstance(audio, np.ndarray) else str(audio)


def _report(progress: ProgressFn | None, done: int, total: int) -> None:
    if progress is not None:
        progress(done, total)
