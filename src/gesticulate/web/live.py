"""The live page (`/live` beside the web app): the browser's microphone streams to the server over a
WebSocket, `Pipeline.stream` turns it into motion as it comes (low latency: a window ending at the
newest audio every `every` seconds), and the page's three.js avatar, the glb export's rig, moves
with each chunk of frames; the page shows how long after its audio each frame arrived.

The WebSocket `/live/ws`, one conversation per connection:
  page -> server  first a text message, JSON: {"rate": Hz, "every": s, "steps": n, "immediate": bool, "delay": s,
                  "person": name} (all but rate optional; immediate, delay: Pipeline.stream's); then binary messages of
                  little-endian float32 mono PCM at that rate (the self's voice; the partner is silent); the text
                  "end" when the audio has ended.
  server -> page  {"ready": {"fps", "every", "steps", "immediate", "delay", "person"}} once the stream starts, then per
                  chunk of motion {"start": first frame, "root": (F, 3) metres, "rotations": (F, J, 4) xyzw
                  quaternions of the joints that /live/settings.json names, each in its parent, "weights":
                  (F, W) the head's morph targets},
                  {"end": frames} when all of the audio has its motion; {"error": "..."} (then it closes)
                  for a bad start message or audio, or when another stream is running.
"""

from __future__ import annotations

import asyncio
import json
import threading
from dataclasses import dataclass, fields
from pathlib import Path

import numpy as np
from fastapi import FastAPI, Response, WebSocket, WebSocketDisconnect
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles

from gesticulate.audio.load import MAX_RATE, MIN_RATE, AudioError
from gesticulate.export import rigged
from gesticulate.export.skeleton import skeleton_track
from gesticulate.generation import defaults
from gesticulate.stream.feed import Backlog
from gesticulate.timebase import FPS

STATIC = Path(__file__).parent / "static"
ANIMATED = tuple(j for j in rigged.JOINTS if j not in rigged.STATIC_JOINTS)
_ANIMATED_INDEX = np.array([rigged.JOINTS.index(j) for j in ANIMATED])
MAX_EVERY_S = (defaults.LIVE_WINDOW - defaults.STREAM_HOP) / FPS / 2  # Pipeline.stream's: half the overlap


class LiveError(ValueError):
    """What was wrong with a live stream's start message or audio, in one line for the page."""


@dataclass(frozen=True)
class LiveSettings:
    rate: int
    every: float = defaults.LIVE_EVERY / FPS
    steps: int = defaults.LIVE_STEPS
    immediate: bool = defaults.LIVE_IMMEDIATE
    delay: float = 0.0  # with immediate: seconds of each window's newest frames held back for the next
    person: str | None = None


def parse_start(text: str, people: tuple[str, ...]) -> LiveSettings:
    """The page's first message -> LiveSettings, or a LiveError saying what is wrong and what is accepted."""
    try:
        message = json.loads(text)
    except (TypeError, ValueError):
        raise LiveError('the first message must be JSON: {"rate": Hz, "every": s, "steps": n, "immediate": bool, '
                        '"delay": s, "person": name}') from None
    if not isinstance(message, dict):
        raise LiveError('the first message must be a JSON object: {"rate": Hz, ...}')
    names = [f.name for f in fields(LiveSettings)]
    unknown = set(message) - set(names)
    if unknown:
        raise LiveError(f"unknown settings {sorted(unknown)}; give {', '.join(names[:-1])} and {names[-1]}")
    rate, every = message.get("rate"), message.get("every", LiveSettings.every)
    steps, person = message.get("steps", LiveSettings.steps), message.get("person")
    immediate, delay = message.get("immediate", LiveSettings.immediate), message.get("delay", LiveSettings.delay)
    if not isinstance(rate, int) or not MIN_RATE <= rate <= MAX_RATE:
        raise LiveError(f"rate {rate!r}: give the audio's sample rate in Hz, {MIN_RATE} to {MAX_RATE}")
    if not isinstance(every, (int, float)) or not 1 <= round(every * FPS) <= MAX_EVERY_S * FPS:
        raise LiveError(f"every {every!r}: give seconds from 1/{FPS} to {MAX_EVERY_S:g}")
    if not isinstance(steps, int) or not 1 <= steps <= 100:
        raise LiveError(f"steps {steps!r}: give a whole number of diffusion steps, 1 to 100")
    if not isinstance(immediate, bool):
        raise LiveError(f"immediate {immediate!r}: give true (each window's frames out at once) or false")
    number = isinstance(delay, (int, float)) and not isinstance(delay, bool)
    if not number or delay and not (immediate and 1 <= round(delay * FPS) < round(every * FPS)):
        raise LiveError(f"delay {delay!r}: give seconds from 1/{FPS} to less than every ({every:g} s), with immediate "
                        f"true, or 0")
    if person is not None and person not in people:
        raise LiveError(f"person {person!r}: " + (f"choose from {', '.join(people)}" if people else
                                                  "this model moves one person; leave it out"))
    return LiveSettings(rate, float(every), steps, immediate, float(delay), person)


def pcm(data: bytes) -> np.ndarray:
    """A binary message -> (n,) float32 samples (LiveError for a torn message or NaN / inf)."""
    if len(data) % 4:
        raise LiveError(f"audio messages hold little-endian float32 samples: {len(data)} bytes is not a multiple of 4")
    x = np.frombuffer(data, "<f4").astype(np.float32)
    if not np.isfinite(x).all():
        raise LiveError("an audio message holds NaN or inf samples")
    return x


def pose_message(start: int, face: np.ndarray, body: np.ndarray) -> dict:
    """A chunk of motion as the page applies it to the avatar: what the glb export animates, per frame."""
    translations, rotations = rigged.local_transforms(face, body)
    q = rigged.quaternions(rotations)[:, _ANIMATED_INDEX]
    return {"start": int(start), "root": np.round(translations[:, 0], 5).tolist(),
            "rotations": np.round(q, 5).tolist(), "weights": np.round(rigged.morph_weights(face), 4).tolist()}


def avatar_glb(pose: np.ndarray) -> bytes:
    """The avatar the page moves: the glb export of one frame of `pose` (315,) with no expression."""
    from gesticulate.export.gltf import glb
    from gesticulate.rig.blendshapes import ARKIT_BLENDSHAPES

    doc = glb(np.zeros((1, len(ARKIT_BLENDSHAPES))), np.asarray(pose)[None], FPS)
    return b"".join(doc.save_to_bytes())


def camera_of(pose: np.ndarray) -> dict:
    """The rendered videos' view of someone in `pose`, as three.js takes it: placed from the root joint (the
    renderer's camera follows the root translation, and so does the page's)."""
    from gesticulate.render.avatar import MannequinAvatar
    from gesticulate.render.scene import facing_yaw, front_camera

    camera = front_camera(MannequinAvatar().anchor(pose), facing_yaw(pose))
    root = skeleton_track(np.asarray(pose)[None]).root_positions[0]
    return {"eye_from_root": (np.asarray(camera.eye) - root).tolist(),
            "target_from_root": (np.asarray(camera.target) - root).tolist(), "fov": camera.fov_y}


class LiveServer:
    """The live streams of one server: one at a time (on a CPU a second would only share its cores)."""

    def __init__(self, pipe) -> None:
        from gesticulate.pipeline import Pipeline

        # the low-latency windows of `gesticulate stream --window 4 --hop 1 --every --lead 1`: the last second of each
        # overlap crossfading, each guide keyframe sampled a second ahead
        self.pipe = Pipeline(pipe.bundle, pipe.device, window=defaults.LIVE_WINDOW,
                             overlap=defaults.LIVE_WINDOW - defaults.STREAM_HOP, fade=FPS, lead=defaults.LIVE_LEAD)
        # and its distilled face where the bundle has one (a bundle without still serves the page, with its face)
        self.distilled_face = defaults.LIVE_DISTILLED_FACE and pipe.bundle.face_distilled is not None
        pose = pipe.bundle.stats.pose_mean  # the avatar stands as the data does on average
        self.avatar = avatar_glb(pose)
        self.camera = camera_of(pose)
        self._busy = threading.Lock()

    async def handle(self, ws: WebSocket) -> None:
        """One conversation over a starlette WebSocket, start to end."""
        await ws.accept()
        try:
            start = await ws.receive_text()
        except (WebSocketDisconnect, KeyError):  # gone, or a binary message first
            return
        if not self._busy.acquire(blocking=False):
            await ws.send_json({"error": "busy: another live stream is running on this server; try again later"})
            await ws.close()
            return
        try:
            await self._converse(ws, start)
        finally:
            self._busy.release()

    async def _converse(self, ws: WebSocket, start: str) -> None:
        try:
            settings = parse_start(start, self.pipe.people)
        except LiveError as err:
            await ws.send_json({"error": str(err)})
            await ws.close()
            return
        loop = asyncio.get_running_loop()
        out: asyncio.Queue[dict] = asyncio.Queue()
        audio = Backlog()  # the chunks received; each pull takes all that wait, so a stream that fell behind catches up
        stop = threading.Event()

        def generate() -> None:  # in a thread: the models must not hold up the event loop
            last = {"end": 0}  # always the last message, which ends the sending below
            try:
                chunks = (np.concatenate(got) for got in audio)
                for chunk in self.pipe.stream(chunks, settings.rate, steps=settings.steps, person=settings.person,
                                              every=round(settings.every * FPS), catch_up=True,
                                              immediate=settings.immediate, delay=round(settings.delay * FPS),
                                              distilled_face=self.distilled_face):
                    if stop.is_set():
                        break
                    loop.call_soon_threadsafe(out.put_nowait, pose_message(chunk.start, chunk.face, chunk.body))
                    last = {"end": chunk.stop}
            except (AudioError, ValueError) as err:
                last = {"error": str(err)}
            finally:
                loop.call_soon_threadsafe(out.put_nowait, last)

        worker = threading.Thread(target=generate, name="live-stream", daemon=True)
        await ws.send_json({"ready": {"fps": FPS, "every": settings.every, "steps": settings.steps,
                                      "immediate": settings.immediate, "delay": settings.delay,
                                      "person": settings.person,
                                      "distilled_face": self.distilled_face}})
        worker.start()

        async def receive() -> None:
            try:
                while True:
                    message = await ws.receive()
                    if message["type"] == "websocket.disconnect":  # the page left: its motion is not wanted
                        stop.set()
                        break
                    if message.get("bytes") is not None:
                        audio.put(pcm(message["bytes"]))
                    elif message.get("text") == "end":
                        break
            except LiveError as err:
                await out.put({"error": str(err)})
            finally:
                audio.end()

        receiving = asyncio.create_task(receive())
        try:
            while True:
                message = await out.get()
                await ws.send_json(message)
                if "end" in message or "error" in message:
                    break
        except (WebSocketDisconnect, RuntimeError):  # the page left (or closed) first
            pass
        finally:
            stop.set()
            audio.end()
            receiving.cancel()
            await asyncio.to_thread(worker.join)
        try:
            await ws.close()
        except RuntimeError:  # already closed by the page
            pass


def add_routes(app: FastAPI, pipe) -> LiveServer:
    """The live page, its scripts, its settings, the avatar and the WebSocket, on a FastAPI app."""
    live = LiveServer(pipe)
    app.mount("/live/static", StaticFiles(directory=STATIC), name="live-static")

    @app.get("/live", include_in_schema=False)
    def page() -> FileResponse:
        return FileResponse(STATIC / "live.html")

    @app.get("/live/settings.json", include_in_schema=False)
    def settings() -> dict:
        return {"joints": list(ANIMATED), "people": list(pipe.people), "default_person": pipe.bundle.default_person,
                "every": LiveSettings.every, "steps": LiveSettings.steps, "immediate": LiveSettings.immediate,
                "delay": LiveSettings.delay, "max_every": MAX_EVERY_S, "camera": live.camera}

    @app.get("/live/avatar.glb", include_in_schema=False)
    def avatar() -> Response:
        return Response(live.avatar, media_type="model/gltf-binary")

    @app.websocket("/live/ws")
    async def stream(ws: WebSocket) -> None:
        await live.handle(ws)

    return live
