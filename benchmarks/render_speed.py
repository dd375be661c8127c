"""Rendering speed: frames per second at 512x512 for one avatar and for the dyad, with FXAA (the default)
and 4x MSAA, drawn in one process and in one worker process per core (the default), where the time goes
(skinning, face mesh, normals, GL draw + readback, H.264 encoding), and how close each edge smoothing
comes to a 16-sample supersampled image of the same frame. With --corpus, also the whole `gesticulate
render CORPUS --seconds 20` command (single and --dyadic), start-up included.

    python benchmarks/render_speed.py [--frames 300] [--size 512] [--corpus DIR]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from gesticulate.render import MannequinAvatar, render_video
from gesticulate.render.demo_poses import gesture_pose, resting_pose
from gesticulate.render.encode import VideoWriter
from gesticulate.render.gl import ANTIALIAS, GLRenderer
from gesticulate.render.mesh import NormalEstimator
from gesticulate.render.scene import DyadicScene, SingleScene
from gesticulate.render.video import BLOCK, PARTNER_SHIRT
from gesticulate.rig import face as rig_face
from gesticulate.rig.blendshapes import FACE_DIM, blendshape_index


def motion(frames: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A clip that moves: arms between rest and a gesture, jaw and blinks going, with audio."""
    t = np.linspace(0.0, 1.0, frames)[:, None]
    w = 0.5 - 0.5 * np.cos(2 * np.pi * 2 * t)
    body = ((1 - w) * resting_pose() + w * gesture_pose("open")).astype(np.float32)
    face = np.zeros((frames, FACE_DIM), np.float32)
    face[:, blendshape_index("jawOpen")] = 0.5 + 0.5 * np.sin(np.arange(frames) / 2.0)
    face[::40, blendshape_index("eyeBlinkLeft")] = 1.0
    audio = (0.05 * np.random.default_rng(0).standard_normal((frames * 1600, 2))).astype(np.float32)
    return body, face, audio


def _per_frame_ms(run, items) -> float:
    start = time.perf_counter()
    out = [run(item) for item in items]
    return 1000 * (time.perf_counter() - start) / len(items), out


def stage_times(body: np.ndarray, face: np.ndarray, size: int) -> dict[str, float]:
    """Milliseconds per frame of each stage of the single-avatar pipeline, each stage run on its
    own over the whole clip (in render_video the encoder works alongside, in its own process)."""
    avatar = MannequinAvatar()
    scene = SingleScene(avatar, 0.0)
    frames = range(len(body))
    times = {}
    times["skinning (body + normals)"], _ = _per_frame_ms(lambda t: avatar._skin.skin(body[t]), frames)
    blocks = [slice(t, t + BLOCK) for t in range(0, len(body), BLOCK)]
    block_ms, _ = _per_frame_ms(lambda s: avatar._skin.skin(body[s]), blocks)
    times[f"  the same, {BLOCK} at once"] = block_ms * len(blocks) / len(body)
    meshes_ms, scenes = _per_frame_ms(lambda t: scene.frame(body[t], face[t]), frames)
    times["face head mesh"] = meshes_ms - times["skinning (body + normals)"]
    head = scenes[0][0][1]
    estimator = NormalEstimator(head.faces, len(head.vertices))

    def head_normals(item):
        item[0][1].normals = estimator(item[0][1].vertices)

    times["head normals"], _ = _per_frame_ms(head_normals, scenes)
    with GLRenderer((size, size)) as renderer:
        renderer.draw(*scenes[0])  # compile shaders, allocate buffers
        times["GL draw + readback"], images = _per_frame_ms(lambda item: renderer.draw(*item), scenes)
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        with VideoWriter(Path(tmp) / "encode.mp4", (size, size), 30) as out:
            for image in images:
                out.write(image)
        times["H.264 encode"] = 1000 * (time.perf_counter() - start) / len(images)  # until ffmpeg is done
    return times


def edge_errors(body: np.ndarray, face: np.ndarray, size: int) -> dict[str, float]:
    """Each antialias mode's image of one dyadic frame against the same frame drawn at 4x the size
    without smoothing and averaged down 4 x 4 (the reference an antialiaser approximates), on the
    pixels an edge crosses."""
    t = len(body) // 3
    partner = body[::-1].copy()
    scene = DyadicScene(MannequinAvatar(), MannequinAvatar(PARTNER_SHIRT, key="partner"), body, partner)
    meshes, camera = scene.frame(body[t], face[t], partner[t], face[t])
    with GLRenderer((4 * size, 4 * size), "none") as renderer:
        blocks = renderer.draw(meshes, camera).reshape(size, 4, size, 4, 3).astype(float)
    reference = blocks.mean((1, 3))
    edges = blocks.std((1, 3)).max(-1) > 8  # pixels whose 16 samples disagree: where aliasing shows
    errors = {}
    for mode in ANTIALIAS:
        with GLRenderer((size, size), mode) as renderer:
            errors[mode] = float(np.abs(renderer.draw(meshes, camera) - reference)[edges].mean())
    return errors


def timed_render(frames: int, size: int, dyadic: bool, antialias: str, workers: int | None) -> float:
    """Seconds of one `render_video` call (audio muxed) in a fresh process, as a user's command gets it:
    a process that has drawn before cannot fork workers."""
    args = [sys.executable, __file__, "--frames", str(frames), "--size", str(size), "--one", antialias,
            str(workers or 0)] + (["--dyadic"] if dyadic else [])
    return float(subprocess.run(args, check=True, capture_output=True, text=True).stdout)


def _one(frames: int, size: int, dyadic: bool, antialias: str, workers: int | None) -> None:
    body, face, audio = motion(frames)
    rig_face.face_rig()  # build the head once, outside the timing
    partner = (body[::-1].copy(), face) if dyadic else None
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        render_video(Path(tmp) / "clip.mp4", body, face, audio, partner=partner, size=size, antialias=antialias,
                     workers=workers)
        print(time.perf_counter() - start)


def whole_command(corpus: str, dyadic: bool) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        subprocess.run([str(Path(sys.executable).parent / "gesticulate"), "render", corpus, "--seconds", "20",
                        "--out", str(Path(tmp) / "x.mp4")] + (["--dyadic"] if dyadic else []),
                       check=True, capture_output=True)
        return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--corpus", help="a corpus (or one person's) to time `gesticulate render` on")
    parser.add_argument("--one", nargs=2, metavar=("ANTIALIAS", "WORKERS"), help=argparse.SUPPRESS)
    parser.add_argument("--dyadic", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.one:
        return _one(args.frames, args.size, args.dyadic, args.one[0], int(args.one[1]) or None)

    print(f"{args.frames} frames at {args.size}x{args.size}, each run a fresh process")
    runs = (("single avatar", False, "fxaa", 1), ("single avatar", False, "fxaa", None),
            ("dyadic scene", True, "fxaa", 1), ("dyadic scene", True, "fxaa", None),
            ("single, MSAA", False, "msaa", None), ("dyadic, MSAA", True, "msaa", None),
            ("single, no AA", False, "none", None))
    for name, dyadic, antialias, workers in runs:
        elapsed = timed_render(args.frames, args.size, dyadic, antialias, workers)
        how = "1 process" if workers == 1 else "workers  "
        print(f"  render_video, {name:15s} {how}: {args.frames / elapsed:6.1f} frames/s ({elapsed:.1f} s, with audio)")
    body, face, _ = motion(90)
    rig_face.face_rig()
    MannequinAvatar()
    print("  edge pixels' mean absolute error (0-255) against 16 samples per pixel, one dyadic frame:",
          ", ".join(f"{mode} {err:.3f}" for mode, err in edge_errors(body, face, args.size).items()))

    print("  per frame, single avatar, one process:")
    for stage, ms in stage_times(body, face, args.size).items():
        print(f"    {stage:26s} {ms:6.1f} ms")
    start = time.perf_counter()
    rig_face.lip_keypoints(np.tile(face, (100, 1)))
    print(f"  lip_keypoints: {100 * len(face) / (time.perf_counter() - start):,.0f} frames/s")
    if args.corpus:
        for name, dyadic in (("single", False), ("--dyadic (910x512)", True)):
            elapsed = whole_command(args.corpus, dyadic)
            print(f"  gesticulate render CORPUS --seconds 20 {name}: {elapsed:.1f} s for 600 frames "
                  f"({600 / elapsed:.1f} frames/s, start-up included)")


if __name__ == "__main__":
    main()
