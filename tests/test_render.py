"""Headless rendering: frames, MP4 with audio of the right length, dyad and takes, avatars."""

from __future__ import annotations

import json
import shutil
import subprocess

import numpy as np
import pytest

from gesticulate.render import Avatar, MannequinAvatar, Mesh, render_frame, render_takes, render_video
from gesticulate.render.demo_poses import gesture_pose, resting_pose
from gesticulate.render.skinning import skinner
from gesticulate.rig import pose as rig_pose
from gesticulate.rig.blendshapes import FACE_DIM, blendshape_index

SIZE = 128
FPS = 30


def face(**weights: float) -> np.ndarray:
    out = np.zeros(FACE_DIM, np.float32)
    for name, value in weights.items():
        out[blendshape_index(name)] = value
    return out


def clip(frames: int) -> tuple[np.ndarray, np.ndarray]:
    body = np.repeat(resting_pose()[None], frames, axis=0)
    faces = np.zeros((frames, FACE_DIM), np.float32)
    faces[:, blendshape_index("jawOpen")] = 0.5 + 0.5 * np.sin(np.arange(frames) / 3)
    return body, faces


def probe(path) -> dict[str, dict]:
    ffprobe = shutil.which("ffprobe")
    if ffprobe is None:
        pytest.skip("ffprobe not on PATH")
    out = subprocess.run(
        [ffprobe, "-v", "error", "-show_entries", "stream=codec_type,codec_name,duration,width,height,pix_fmt",
         "-of", "json", str(path)], check=True, capture_output=True, text=True).stdout
    return {s["codec_type"]: s for s in json.loads(out)["streams"]}


def test_fast_skinning_matches_the_rig():
    rng = np.random.default_rng(0)
    body = gesture_pose("fist") + rng.normal(0, 0.05, rig_pose.POSE_DIM).astype(np.float32)
    vertices, _ = skinner()(body)
    np.testing.assert_allclose(vertices, rig_pose.skin(body), atol=1e-5)


def test_render_frame_is_not_blank_and_shows_the_face():
    neutral = render_frame(resting_pose(), face(), SIZE)
    assert neutral.shape == (SIZE, SIZE, 3) and neutral.dtype == np.uint8
    assert neutral.std() > 10  # not a flat background
    assert len(np.unique(neutral.reshape(-1, 3), axis=0)) > 100
    close = {name: render_frame(resting_pose(), f, SIZE, close_up=True).astype(int)
             for name, f in {"neutral": face(), "jaw": face(jawOpen=0.7), "smile": face(mouthSmileLeft=1.0,
                                                                                          mouthSmileRight=1.0)}.items()}
    assert np.abs(close["jaw"] - close["neutral"]).sum(-1).astype(bool).sum() > 100
    assert np.abs(close["smile"] - close["neutral"]).sum(-1).astype(bool).sum() > 50
    # the open mouth shows its dark inside
    dark = {name: int((image.sum(-1) < 200).sum()) for name, image in close.items()}
    assert dark["jaw"] > dark["neutral"] + 20


def test_render_frame_differs_in_the_default_view():
    neutral = render_frame(resting_pose(), face(), 256).astype(int)
    jaw = render_frame(resting_pose(), face(jawOpen=1.0), 256).astype(int)
    blink = render_frame(resting_pose(), face(eyeBlinkLeft=1.0, eyeBlinkRight=1.0), 256).astype(int)
    hands = render_frame(gesture_pose("point"), face(), 256).astype(int)
    for other in (jaw, blink, hands):
        assert np.abs(other - neutral).sum(-1).astype(bool).sum() > 10


def test_wrong_shapes_raise_clear_errors():
    with pytest.raises(ValueError, match=r"\(315,\)"):
        render_frame(np.zeros(314), face())
    with pytest.raises(ValueError, match="52"):
        render_frame(resting_pose(), np.zeros(51))
    with pytest.raises(ValueError, match=r"\(T, 315\)"):
        render_video("unused.mp4", np.zeros((10, 300)), None)
    body, faces = clip(5)
    with pytest.raises(ValueError, match="frames"):
        render_video("unused.mp4", body, faces[:4])
    with pytest.raises(ValueError, match="even"):
        render_frame(resting_pose(), face(), 101)


def test_render_video_muxes_audio_of_equal_duration(tmp_path):
    body, faces = clip(30)
    audio = (0.1 * np.random.default_rng(0).standard_normal((30 * 1600 - 700, 2))).astype(np.float32)  # short
    calls = []
    path = render_video(tmp_path / "clip.mp4", body, faces, audio, size=SIZE, progress=lambda i, n: calls.append(i))
    streams = probe(path)
    video, sound = streams["video"], streams["audio"]
    assert video["codec_name"] == "h264" and video["pix_fmt"] == "yuv420p"
    assert (video["width"], video["height"]) == (SIZE, SIZE)
    assert sound["codec_name"] == "aac"
    assert abs(float(video["duration"]) - 1.0) < 1 / FPS
    assert abs(float(video["duration"]) - float(sound["duration"])) < 1 / FPS
    assert calls == list(range(1, 31))


def test_render_video_without_audio(tmp_path):
    body, faces = clip(6)
    streams = probe(render_video(tmp_path / "silent.mp4", body, faces, None, size=SIZE))
    assert "audio" not in streams and streams["video"]["codec_name"] == "h264"


def test_dyadic_scene(tmp_path):
    body, faces = clip(8)
    partner_body = np.repeat(gesture_pose("open")[None], 8, axis=0)
    path = render_video(tmp_path / "dyad.mp4", body, faces, np.zeros((8 * 1600, 2), np.float32),
                        partner=(partner_body, None), size=(192, SIZE))
    streams = probe(path)
    assert (streams["video"]["width"], streams["video"]["height"]) == (192, SIZE)
    assert "audio" in streams


def test_takes_side_by_side(tmp_path):
    body, faces = clip(6)
    takes = [(body, faces), (body, np.zeros_like(faces)), (np.repeat(gesture_pose("fist")[None], 6, 0), faces)]
    path = render_takes(tmp_path / "takes.mp4", takes, None, size=SIZE, labels=["a", "b", "c"])
    assert probe(path)["video"]["width"] == 3 * SIZE
    with pytest.raises(ValueError, match="same number of frames"):
        render_takes(tmp_path / "bad.mp4", [(body, faces), (body[:3], faces[:3])], None, size=SIZE)


class BoxAvatar:
    """A stand-in avatar: a cube at the root, to show other avatars plug in."""

    def __init__(self) -> None:
        corners = np.array([[x, y, z] for x in (-0.2, 0.2) for y in (-0.2, 0.2) for z in (-0.2, 0.2)], np.float32)
        self.corners = corners
        self.faces = np.array([[0, 1, 3], [0, 3, 2], [4, 6, 7], [4, 7, 5], [0, 4, 5], [0, 5, 1],
                               [2, 3, 7], [2, 7, 6], [0, 2, 6], [0, 6, 4], [1, 5, 7], [1, 7, 3]], np.int32)

    def meshes(self, body, face, placement=None):
        vertices = self.corners + np.asarray(body[:3], np.float32)
        colors = np.full((8, 3), 0.8, np.float32)
        return [Mesh("box", vertices, self.faces, colors, cull_back=False)]

    def anchor(self, body, part="chest"):
        return np.asarray(body[:3], float)


def test_other_avatars_plug_in():
    assert isinstance(MannequinAvatar(), Avatar)
    box = BoxAvatar()
    assert isinstance(box, Avatar)
    image = render_frame(rig_pose.rest_pose(), face(), SIZE, avatar=box)
    center = image[SIZE // 2 - 5: SIZE // 2 + 5, SIZE // 2 - 5: SIZE // 2 + 5]
    assert center.std() < 10 and image.std() > 10


def _frame_meshes(pose: np.ndarray):
    from gesticulate.render.frame import default_avatar
    from gesticulate.render.scene import SingleScene, facing_yaw

    return SingleScene(default_avatar(), facing_yaw(pose)).frame(pose, face())


def test_antialiasing_brings_edges_towards_the_supersampled_image():
    from gesticulate.render.gl import GLRenderer

    meshes, camera = _frame_meshes(gesture_pose("open"))
    size = 128
    with GLRenderer((4 * size, 4 * size), "none") as renderer:
        blocks = renderer.draw(meshes, camera).reshape(size, 4, size, 4, 3).astype(float)
    reference, edges = blocks.mean((1, 3)), blocks.std((1, 3)).max(-1) > 8
    errors = {}
    for mode in ("none", "fxaa", "msaa"):
        with GLRenderer((size, size), mode) as renderer:
            errors[mode] = np.abs(renderer.draw(meshes, camera) - reference)[edges].mean()
    assert errors["msaa"] < errors["fxaa"] < 0.85 * errors["none"], errors
    with pytest.raises(ValueError, match="fxaa, msaa, none"):
        GLRenderer((size, size), "ssaa")


def test_renderers_of_one_process_each_draw_into_their_own_context():
    body = gesture_pose("open")
    first = render_frame(body, face(), 128)
    render_frame(body, face(), (160, 96))  # a second size: a second renderer and context
    np.testing.assert_array_equal(render_frame(body, face(), 128), first)


_WORKERS_SCRIPT = """
import json, sys
from pathlib import Path
import numpy as np
from gesticulate.render import render_takes, render_video, workers
from gesticulate.render.demo_poses import gesture_pose, resting_pose

out = Path(sys.argv[1])
n = 24
w = (0.5 - 0.5 * np.cos(np.linspace(0, 2 * np.pi, n)))[:, None]
body = ((1 - w) * resting_pose() + w * gesture_pose("open")).astype(np.float32)
faces = np.zeros((n, 52), np.float32)
audio = 0.1 * np.random.default_rng(0).standard_normal((n * 1600, 2)).astype(np.float32)
could_fork = workers.can_fork()
calls = []
render_video(out / "workers.mp4", body, faces, audio, size=96, workers=2, progress=lambda i, k: calls.append((i, k)))
render_takes(out / "takes.mp4", [(body, faces), (body[::-1], faces)], audio, size=96, workers=2)

def fails(renderer, t):
    if t == 20:
        raise ValueError("no pose for frame 20")
    return np.zeros((96, 96, 3), np.uint8)

try:
    workers.write_frames(out / "failed.mp4", (96, 96), (96, 96), n, fails, audio=None, fps=30, sample_rate=16000,
                        antialias="fxaa", workers=2)
    failure = None
except RuntimeError as err:
    failure = str(err)
render_video(out / "alone.mp4", body, faces, audio, size=96, workers=1)
render_video(out / "after.mp4", body, faces, audio, size=96, workers=2)  # a GL context exists now: no fork
print(json.dumps(dict(could_fork=could_fork, can_fork_after=workers.can_fork(), last_call=calls[-1], failure=failure)))
"""


def test_worker_processes_draw_the_same_video_as_one_process(tmp_path):
    """Frames drawn in two forked workers and joined: the same frames (up to the encoder) and audio as one
    process; a worker's error comes back in one line and leaves no file; a process that has made a GL
    context draws alone rather than fork (its copy would hang)."""
    import sys

    import imageio_ffmpeg

    run = subprocess.run([sys.executable, "-c", _WORKERS_SCRIPT, str(tmp_path)], capture_output=True, text=True,
                         timeout=300)
    assert run.returncode == 0, run.stderr
    report = json.loads(run.stdout.strip().splitlines()[-1])
    assert report["could_fork"] and not report["can_fork_after"]
    assert report["last_call"] == [24, 24]
    assert report["failure"] == "drawing frames 12-23 failed: ValueError: no pose for frame 20"
    assert not (tmp_path / "failed.mp4").exists()

    def decoded(name):
        reader = imageio_ffmpeg.read_frames(str(tmp_path / name))
        next(reader)
        return np.stack([np.frombuffer(f, np.uint8) for f in reader]).astype(float)

    alone, workers = decoded("alone.mp4"), decoded("workers.mp4")
    assert alone.shape == workers.shape and len(alone) == 24
    assert np.abs(alone - workers).mean() < 1.0
    for name in ("workers.mp4", "takes.mp4", "after.mp4"):
        streams = probe(tmp_path / name)
        assert abs(float(streams["video"]["duration"]) - 24 / FPS) < 1 / FPS
        assert abs(float(streams["audio"]["duration"]) - 24 / FPS) < 1 / FPS
    assert probe(tmp_path / "takes.mp4")["video"]["width"] == 2 * 96


def test_meshes_of_several_frames_at_once_are_each_frames_meshes():
    body, faces = clip(5)
    body[:, :3] += np.linspace(0.0, 0.2, 5)[:, None]  # the root moves
    body[2] = gesture_pose("fist")
    avatar, placement = MannequinAvatar(), np.eye(4)
    placement[:3, 3] = (0.4, 0.0, -0.2)
    batch = avatar.meshes_batch(body, faces, placement)
    for t in range(5):
        for one, many in zip(avatar.meshes(body[t], faces[t], placement), batch[t]):
            assert one.key == many.key
            np.testing.assert_allclose(many.vertices, one.vertices, atol=1e-5)
            if one.normals is not None:
                np.testing.assert_allclose(many.normals, one.normals, atol=1e-5)
