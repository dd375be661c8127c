"""The web app, as its users reach it: over HTTP with gradio_client, and in a real browser (slow)."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf

gradio_client = pytest.importorskip("gradio_client")

from conftest import free_port  # noqa: E402
from gesticulate.generation import defaults  # noqa: E402
from gesticulate.generation.random_bundle import write_random_bundle  # noqa: E402

JS = Path(__file__).parent / "js"
ROOT = Path(__file__).resolve().parents[1]
SECONDS = 3.0


@pytest.fixture(scope="module")
def web_bundle(tmp_path_factory) -> Path:
    return write_random_bundle(tmp_path_factory.mktemp("web") / "bundle", people=("ada", "bram"), distilled=True)


@pytest.fixture(scope="module")
def server(tmp_path_factory, web_bundle: Path):
    """`gesticulate serve` on a tiny random bundle (the page and the API are what is tested, not the motion)."""
    bundle = web_bundle
    port = free_port()
    env = {**os.environ, "OMP_NUM_THREADS": "1", "GRADIO_ANALYTICS_ENABLED": "False"}
    log = tmp_path_factory.mktemp("log") / "serve.log"
    with open(log, "w") as out:
        process = subprocess.Popen([sys.executable, "-m", "gesticulate.cli", "serve", "--model", str(bundle),
                                    "--port", str(port), "--queue", "1", "--max-seconds", "30"],
                                   stdout=out, stderr=subprocess.STDOUT, env=env, cwd=ROOT)
    url = f"http://127.0.0.1:{port}/"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and "Running on" not in log.read_text():
        assert process.poll() is None, log.read_text()
        time.sleep(0.5)
    assert "Running on" in log.read_text(), log.read_text()
    yield url, process
    process.terminate()
    process.wait(timeout=30)


@pytest.fixture(scope="module")
def talk(tmp_path_factory) -> Path:
    rng = np.random.default_rng(0)
    path = tmp_path_factory.mktemp("audio") / "talk.wav"
    sf.write(path, (0.1 * rng.standard_normal((int(SECONDS * 16_000), 2))).astype(np.float32), 16_000)
    return path


def _chromium() -> str:
    """Debian's chromium for playwright-core (skips without it and tests/js/node_modules; CI must have both)."""
    chromium = shutil.which("chromium")
    if chromium is None or not (JS / "node_modules" / "playwright-core").is_dir():
        if os.environ.get("GESTICULATE_REQUIRE_JS"):
            pytest.fail("chromium or tests/js/node_modules is missing (.ci/run installs them)")
        pytest.skip("needs Debian's chromium and `npm ci --prefix tests/js`")
    return chromium


def _generate(url: str, audio: Path, **settings):
    client = gradio_client.Client(url, verbose=False)
    args = dict(partner=None, samples=2, guidance_face=10, guidance_mouth=10, guidance_gaze=10, guidance_body=2,
                top_p=0.94, steps=2, sampler="ddim", seed=0, person="bram") | settings
    return client.predict(gradio_client.handle_file(str(audio)), *args.values(), api_name="/generate")


def test_the_api_returns_the_video_first_then_the_files(server, talk: Path) -> None:
    from imageio_ffmpeg import count_frames_and_secs

    url, _ = server
    video, glb, files, plot = _generate(url, talk)
    frames, seconds = count_frames_and_secs(video)
    assert frames == int(SECONDS * 30) and abs(seconds - SECONDS) < 0.1
    assert Path(glb).suffix == ".glb" and Path(glb).stat().st_size > 0
    names = sorted(Path(f).name for f in files)
    assert names == ["talk.npz", "talk.take0.bvh", "talk.take0.csv", "talk.take0.glb", "talk.take1.bvh",
                     "talk.take1.csv", "talk.take1.glb"]
    assert plot is not None


def test_a_bad_file_gets_the_clis_message_and_the_server_stays_up(server, talk: Path, tmp_path: Path) -> None:
    url, process = server
    corrupt = tmp_path / "corrupt.wav"
    corrupt.write_bytes(b"RIFF" + os.urandom(200))
    with pytest.raises(Exception, match="not a readable audio file"):
        _generate(url, corrupt)
    long = tmp_path / "long.wav"
    sf.write(long, np.zeros((16_000 * 40, 2), np.float32), 16_000)
    with pytest.raises(Exception, match="at most 30 s"):
        _generate(url, long)
    with pytest.raises(Exception, match="zed.*ada.*bram"):  # the page's own check of its choices
        _generate(url, talk, person="zed")
    assert process.poll() is None
    assert Path(_generate(url, talk, samples=1)[0]).is_file()


@pytest.mark.slow
def test_four_requests_at_once_all_end(server, talk: Path) -> None:
    """One worker and one queue place: the others are told the server is busy; none hangs."""
    url, _ = server

    def one(i: int) -> str:
        try:
            _generate(url, talk, samples=1, seed=i)
            return "done"
        except Exception as err:  # noqa: BLE001 -- the client's queue-full error is what is looked for
            assert "queue is full" in str(err).lower(), err
            return "busy"

    with ThreadPoolExecutor(4) as pool:
        ends = list(pool.map(one, range(4), timeout=600))
    assert ends.count("done") >= 1 and set(ends) <= {"done", "busy"}, ends


@pytest.mark.slow
def test_the_page_in_a_real_browser(server, tmp_path: Path) -> None:
    """Debian's chromium (playwright-core): upload the demo conversation, Generate, the video plays as long as the
    audio. (docs/images/web_app.png is the same script against `gesticulate serve` with the bundled model.)"""
    chromium = _chromium()
    url, _ = server
    screenshot, report = tmp_path / "web_app.png", tmp_path / "page.json"
    subprocess.run(["node", str(JS / "web_page.mjs"), url, str(defaults.DEMO_AUDIO), str(screenshot), str(report)],
                   check=True, timeout=900, env={**os.environ, "CHROMIUM": chromium})
    page = json.loads(report.read_text())
    audio_seconds = sf.info(defaults.DEMO_AUDIO).duration
    assert abs(page["duration"] - audio_seconds) < 0.1, page
    assert page["currentTime"] > 0 and not page["errors"], page


def test_another_requests_files_and_the_servers_own_cannot_be_fetched_by_path(server, talk: Path) -> None:
    import httpx

    url, _ = server
    for path in ("/etc/passwd", str(ROOT / "pyproject.toml"), str(talk)):
        for route in ("gradio_api/file=", "file="):
            assert httpx.get(f"{url}{route}{path}", timeout=30).status_code in (403, 404)


def test_a_request_past_its_time_limit_stops_and_its_files_are_removed(tmp_path: Path) -> None:
    from gesticulate.web.jobs import Deadline, RequestError, Workspace

    with pytest.raises(RequestError, match="ran past this server's limit of 0 s"):
        Deadline(0.0)(1, 10)
    workspace = Workspace(keep_s=0.0)
    first = workspace.new()
    (first / "talk.mp4").write_bytes(b"x")
    workspace.finished(first)
    second = workspace.new()  # a new request sweeps the finished ones
    assert not first.exists() and second.exists()
    workspace.close()
    assert not workspace.root.exists()


# --- the live page ---------------------------------------------------------------------------------------

def _speech(seconds: float, rate: int) -> np.ndarray:
    """The start of the demo conversation's self channel at `rate`: real speech."""
    import soxr

    wave, source_rate = sf.read(str(defaults.DEMO_AUDIO), dtype="float32", frames=int(seconds * 48_000))
    return soxr.resample(wave[:, 0], source_rate, rate).astype("<f4")


def _live(url: str, start: dict | str, audio: np.ndarray | None = None, chunk: int = 1600) -> list[dict]:
    """One conversation over the live page's WebSocket: the start message, `audio` in chunks, "end"; what came back."""
    from websockets.sync.client import connect

    with connect(url.replace("http", "ws", 1) + "live/ws", open_timeout=30) as ws:
        ws.send(start if isinstance(start, str) else json.dumps(start))
        replies = [json.loads(ws.recv(timeout=60))]
        if audio is not None and "ready" in replies[0]:
            for i in range(0, len(audio), chunk):
                ws.send(audio[i : i + chunk].tobytes())
            ws.send("end")
            while not {"end", "error"} & set(replies[-1]):
                replies.append(json.loads(ws.recv(timeout=120)))
        return replies


def test_the_live_stream_hands_out_every_frame_once_in_order_in_the_avatars_terms(server) -> None:
    """Sent faster than real time, the stream catches up (Pipeline.stream's catch_up) and still hands out each
    frame once: root positions, unit quaternions of the glb rig's turning joints, morph weights in [0, 1]."""
    from gesticulate.web.live import ANIMATED

    url, _ = server
    start = {"rate": 16_000, "every": 0.3, "steps": 2, "immediate": True, "delay": 0.1, "person": "bram"}
    replies = _live(url, start, _speech(2.5, 16_000))
    ready = {"fps": 30, "every": 0.3, "steps": 2, "immediate": True, "delay": 0.1, "person": "bram",
             "distilled_face": True}
    assert replies[0] == {"ready": ready}, replies[0]
    chunks, end = replies[1:-1], replies[-1]
    assert end == {"end": 75}, end
    assert [c["start"] for c in chunks] == list(np.cumsum([0] + [len(c["root"]) for c in chunks[:-1]]))
    root, rotations, weights = (np.concatenate([c[key] for c in chunks]) for key in ("root", "rotations", "weights"))
    assert root.shape == (75, 3) and rotations.shape == (75, len(ANIMATED), 4) and len(weights) == 75
    np.testing.assert_allclose(np.linalg.norm(rotations, axis=-1), 1.0, atol=1e-3)
    assert 0 <= weights.min() and weights.max() <= 1 and np.ptp(rotations, axis=0).max() > 0


@pytest.mark.parametrize("start, message", [
    ("hello", "must be JSON"),
    ({"every": 0.3}, "rate None: give the audio's sample rate in Hz, 8000 to"),
    ({"rate": 16_000, "every": 2}, "every 2: give seconds from 1/30 to 1.5"),
    ({"rate": 16_000, "steps": 0}, "steps 0: give a whole number"),
    ({"rate": 16_000, "immediate": "yes"}, "immediate 'yes': give true (each window's frames out at once) or false"),
    ({"rate": 16_000, "delay": 0.1}, "delay 0.1: give seconds from 1/30 to less than every (0.3 s), with immediate"),
    ({"rate": 16_000, "immediate": True, "delay": 0.3}, "delay 0.3: give seconds from 1/30 to less than every"),
    ({"rate": 16_000, "immediate": True, "delay": "a"}, "delay 'a': give seconds"),
    ({"rate": 16_000, "person": "zed"}, "person 'zed': choose from ada, bram"),
    ({"rate": 16_000, "volume": 3}, "unknown settings ['volume']"),
])
def test_the_live_stream_says_what_is_wrong_with_its_start(server, start, message: str) -> None:
    url, process = server
    (reply,) = _live(url, start)
    assert message in reply["error"], reply
    assert process.poll() is None


def test_bad_live_audio_is_refused_a_second_stream_waits_and_a_page_may_leave_mid_stream(server) -> None:
    from websockets.sync.client import connect

    url, _ = server
    ws_url = url.replace("http", "ws", 1) + "live/ws"
    with connect(ws_url, open_timeout=30) as first:
        first.send(json.dumps({"rate": 16_000}))
        assert "ready" in json.loads(first.recv(timeout=60))
        (busy,) = _live(url, {"rate": 16_000})
        assert busy["error"].startswith("busy: another live stream is running"), busy
        first.send(b"\x00" * 6)  # not whole float32 samples
        while "error" not in (reply := json.loads(first.recv(timeout=60))):
            pass
        assert "6 bytes is not a multiple of 4" in reply["error"], reply
    with connect(ws_url, open_timeout=30) as leaving:  # a page that goes away mid-stream
        leaving.send(json.dumps({"rate": 16_000}))
        assert "ready" in json.loads(leaving.recv(timeout=60))
        speech = _speech(3.0, 16_000)
        for i in range(0, len(speech), 1600):  # 100 ms messages, as the page sends them
            leaving.send(speech[i : i + 1600].tobytes())
        assert "start" in json.loads(leaving.recv(timeout=60))
    deadline = time.monotonic() + 10  # free again once the window it was running has ended
    while "ready" not in (reply := _live(url, {"rate": 16_000})[0]) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert "ready" in reply, reply


@pytest.mark.slow
def test_the_live_page_in_a_real_browser(server, tmp_path: Path) -> None:
    """Debian's chromium with real speech as its microphone: Start, 8 s, Stop; the avatar moved with every frame
    of the audio, the page showed the latency, and it drew the avatar."""
    chromium = _chromium()
    url, _ = server
    speech, screenshot, report = tmp_path / "speech.wav", tmp_path / "live.png", tmp_path / "live.json"
    sf.write(speech, _speech(20.0, 48_000), 48_000, subtype="PCM_16")  # chromium's fake microphone plays it
    subprocess.run(["node", str(JS / "live_page.mjs"), url + "live", str(speech), "8", str(screenshot), str(report)],
                   check=True, timeout=600, env={**os.environ, "CHROMIUM": chromium})
    page = json.loads(report.read_text())
    assert not page["errors"] and not page["pageErrors"], page
    assert page["state"] == "ended" and page["ended"] == page["frames"] >= page["streamed"] >= 6 * 30, page
    assert len(page["latencies"]) == page["frames"] and 0 < min(page["latencies"]), page
    assert page["boneTurn"] > 1e-3 and page["weightSpread"] > 1e-2, page  # the avatar moved: body and face
    assert "s at the 95th percentile" in page["shown"], page
    assert page["avatarShare"] > 0.02, page  # the avatar at rest is drawn, not only the background
