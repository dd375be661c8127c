"""The live page's latency as a browser sees it: chromium's microphone plays real speech into /live.

    python benchmarks/live_page.py [--model BUNDLE] [--seconds 60] [--audio FILE] [--port 7870] [--screenshot PNG]
                                   [--no-browser [--every S] [--steps N] [--immediate | --no-immediate]
                                    [--delay S]]

Starts `gesticulate serve` with the model, drives the page in Debian's chromium (tests/js/live_page.mjs,
after `npm ci --prefix tests/js`) with AUDIO's self channel (default: the bundled demo conversation's) as
its fake microphone, streams for SECONDS, and prints what the page measured: each frame's time from its
audio being spoken (captured by the page) to the frame arriving back, as p50 / p95 / max and the p95 of
each half of the run (a lag that grows shows there). It counts the 100 ms the page gathers audio for
and the network both ways, so it is the latency a user of the page gets. --screenshot keeps the page as
it looked at the end (docs/images/live_page.png is one). --no-browser: a client in this process instead, which
sends the speech over the page's WebSocket at real-time pace in 100 ms messages and times the frames the same
way (the server's side alone, as with the browser on another machine).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import soundfile as sf

from gesticulate.generation.defaults import DEFAULT_MODEL, DEMO_AUDIO
from gesticulate.timebase import FPS

JS = Path(__file__).resolve().parents[1] / "tests" / "js"


def socket_client(url: str, speech: np.ndarray, rate: int, seconds: float, settings: dict) -> dict:
    """The page's protocol from Python at real-time pace: each 100 ms message is sent once its last sample has
    been spoken; each frame's latency counts from the message that held the last of its audio."""
    import threading

    from websockets.sync.client import connect

    size, total = rate // 10, int(seconds * rate)
    audio = np.resize(speech, total).astype("<f4")
    latencies, streamed = [], 0
    with connect(url.replace("http", "ws", 1) + "/ws", open_timeout=60, max_size=None) as ws:
        ws.send(json.dumps({"rate": rate, **settings}))
        ready = json.loads(ws.recv(timeout=120))["ready"]
        started = time.perf_counter()
        sent_at = lambda end: started + min(end, total) / rate  # noqa: E731 - when the samples up to `end` were out

        def speak() -> None:
            for at in range(0, total, size):
                time.sleep(max(0.0, sent_at(at + size) - time.perf_counter()))
                ws.send(audio[at : at + size].tobytes())
            ws.send("end")

        threading.Thread(target=speak, daemon=True).start()
        while "end" not in (message := json.loads(ws.recv(timeout=600))):
            now = time.perf_counter()
            for f in range(message["start"], message["start"] + len(message["root"])):
                last = -(-(f + 1) * rate // FPS)  # one past its last sample
                latencies.append(now - sent_at(-(-last // size) * size))
            streamed += len(message["root"]) if now < started + seconds else 0
    held = f", {ready['delay']:g} s held back" if ready["delay"] else ""
    return {"latencies": latencies, "streamed": streamed, "errors": [], "pageErrors": [],
            "settings": f"every {ready['every']:g} s, {ready['steps']} steps"
                        f"{', immediate' if ready['immediate'] else ''}{held}"}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, default=DEFAULT_MODEL)
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--audio", type=Path, default=DEMO_AUDIO)
    parser.add_argument("--port", type=int, default=7870)
    parser.add_argument("--screenshot", type=Path, default=None)
    parser.add_argument("--no-browser", action="store_true", help="a Python client over the WebSocket instead")
    parser.add_argument("--every", type=float, default=None, help="--no-browser: seconds (default: the page's)")
    parser.add_argument("--steps", type=int, default=None, help="--no-browser: solver steps (default: the page's)")
    parser.add_argument("--immediate", action=argparse.BooleanOptionalAction, default=None,
                        help="--no-browser: each window's frames out at once, or not (default: the page's)")
    parser.add_argument("--delay", type=float, default=None,
                        help="--no-browser, --immediate: seconds of each window's newest frames held back")
    args = parser.parse_args()
    chromium = shutil.which("chromium")
    if not args.no_browser and (chromium is None or not (JS / "node_modules" / "playwright-core").is_dir()):
        sys.exit("needs Debian's chromium and `npm ci --prefix tests/js` (or --no-browser)")
    with tempfile.TemporaryDirectory() as tmp:
        speech = Path(tmp) / "speech.wav"
        wave, rate = sf.read(str(args.audio), dtype="float32", always_2d=True)
        sf.write(speech, wave[:, 0], rate, subtype="PCM_16")  # the page's microphone loops it
        log = Path(tmp) / "serve.log"
        with open(log, "w") as out:
            server = subprocess.Popen([sys.executable, "-m", "gesticulate.cli", "serve", "--model", str(args.model),
                                       "--port", str(args.port)], stdout=out, stderr=subprocess.STDOUT)
        try:
            while "Running on" not in log.read_text():
                if server.poll() is not None:
                    sys.exit(log.read_text())
                time.sleep(0.5)
            url = f"http://127.0.0.1:{args.port}/live"
            if args.no_browser:
                asked = {k: v for k, v in (("every", args.every), ("steps", args.steps), ("immediate", args.immediate),
                                           ("delay", args.delay)) if v is not None}
                page = socket_client(url, wave[:, 0], rate, args.seconds, asked)
            else:
                report, screenshot = Path(tmp) / "page.json", args.screenshot or Path(tmp) / "page.png"
                subprocess.run(["node", str(JS / "live_page.mjs"), url, str(speech), str(args.seconds), str(screenshot),
                                str(report)], check=True, env={**os.environ, "CHROMIUM": chromium})
                page = json.loads(report.read_text())
        finally:
            server.terminate()
            server.wait(timeout=60)
    if page["errors"] or page["pageErrors"]:
        sys.exit(f"the page reported errors: {page['errors'] + page['pageErrors']}")
    lag = np.asarray(page["latencies"][: page["streamed"]])  # while the microphone was on (not the end's flush)
    halves = np.array_split(lag, 2)
    client = f"a Python client ({page['settings']})" if args.no_browser else "chromium (the page's settings)"
    print(f"{args.model.name}, {args.seconds:g} s of {args.audio.name} from {client}: {page['streamed']} frames "
          f"while streaming; latency p50 {np.percentile(lag, 50):.2f} s, p95 {np.percentile(lag, 95):.2f} s, max "
          f"{lag.max():.2f} s; p95 of each half {', '.join(f'{np.percentile(h, 95):.2f}' for h in halves)} s")


if __name__ == "__main__":
    main()
