"""`gesticulate serve`: a local web page (Gradio) that turns a conversation into motion, its API, and the
live page (`/live`, web.live: the microphone in, a 3D avatar moving as you speak).

The page: the conversation's audio (a file, two files, or the microphone; the bundled demo
conversation as an example), the settings with the CLI's defaults, and what comes back: the takes
side by side with the conversation's sound, take 1 in a 3D viewer (the exported glb), the files
(.npz, glb, BVH, Live Link CSV) and a plot of the motion over time. The same function is the API
endpoint `generate`: `Client(url).predict(handle_file("talk.wav"), api_name="/generate")` returns
the video's path first, then the glb, the files and the plot.

Offline by design: no analytics, no share link, no web fonts, nothing from a hub. It binds to
127.0.0.1 unless told otherwise, and limits uploads, audio length, waiting requests and time per
request (`jobs.Limits`).
"""

from __future__ import annotations

import os
from pathlib import Path

from gesticulate.generation import defaults
from gesticulate.generation.settings import SamplingSettings
from gesticulate.web.jobs import Limits, RequestError, Workspace, read_conversation, run, settings_of

def build(pipe, limits: Limits = Limits()):
    """The Gradio Blocks of the page (queue set up) for a loaded Pipeline."""
    os.environ.setdefault("GRADIO_ANALYTICS_ENABLED", "False")
    import gradio as gr

    workspace = Workspace()
    people = list(pipe.people)
    default_person = pipe.bundle.default_person or (people[0] if people else None)
    knobs = SamplingSettings()

    def generate(audio, partner, samples, guidance_face, guidance_mouth, guidance_gaze, guidance_body, top_p, steps,
                 sampler, seed, person, progress=gr.Progress()):
        try:
            wave = read_conversation(audio, partner, limits)
            settings = settings_of(dict(samples=int(samples), guidance_face=float(guidance_face),
                                        guidance_mouth=float(guidance_mouth), guidance_gaze=float(guidance_gaze),
                                        guidance_body=float(guidance_body), top_p=float(top_p), steps=int(steps),
                                        sampler=sampler, seed=int(seed), person=person if people else None))
            directory = workspace.new()
            try:
                stem = Path(audio).stem[:60] or "conversation"
                result = run(pipe, wave, settings, limits, directory, stem,
                             progress=lambda d, n: progress(d / max(n, 1), desc="generating and rendering"))
            finally:
                workspace.finished(directory)
        except RequestError as err:
            raise gr.Error(str(err)) from None
        return str(result.video), str(result.glb), [str(p) for p in result.files], result.figure

    with gr.Blocks(title="gesticulate", analytics_enabled=False, delete_cache=(60, 600)) as page:
        gr.Markdown("# gesticulate\nThe audio of a two-person conversation in, the face, body and hand motion of "
                    "the first speaker (the self) out: several takes, side by side. The [live page](live): "
                    "speak into the microphone and an avatar moves as you speak.")
        with gr.Row():
            with gr.Column():
                audio = gr.Audio(sources=["upload", "microphone"], type="filepath",
                                 label="Conversation: stereo (self, partner) or mono (the self alone)")
                partner = gr.Audio(sources=["upload", "microphone"], type="filepath",
                                   label="Partner (optional: when the conversation above is the self alone)")
                gr.Examples([[str(defaults.DEMO_AUDIO)]], inputs=[audio], label="The demo conversation")
                with gr.Accordion("Settings", open=False):
                    samples = gr.Slider(1, 5, value=3, step=1, label="takes")
                    guidance_face = gr.Number(knobs.guidance_face, label="guidance, face")
                    guidance_mouth = gr.Number(knobs.guidance_mouth, label="guidance, mouth")
                    guidance_gaze = gr.Number(knobs.guidance_gaze, label="guidance, eye gaze")
                    guidance_body = gr.Number(knobs.guidance_body, label="guidance, body")
                    top_p = gr.Slider(0.05, 1.0, value=knobs.top_p, step=0.01, label="top-p (guide poses)")
                    steps = gr.Slider(1, 100, value=knobs.steps, step=1, label="diffusion steps")
                    sampler = gr.Dropdown(["dpmsolver++", "ddim"], value=knobs.sampler, label="sampler")
                    seed = gr.Number(0, precision=0, label="seed")
                    person = gr.Dropdown(people or ["(one person)"], value=default_person or "(one person)",
                                         label="person", interactive=bool(people))
                button = gr.Button("Generate", variant="primary")
            with gr.Column():
                video = gr.Video(label="The takes, with the conversation's sound", elem_id="takes")
                viewer = gr.Model3D(label="Take 1 in 3D (glb)")
                files = gr.File(file_count="multiple", label="Downloads: motion .npz, glb, BVH, Live Link CSV")
                plot = gr.Plot(label="Motion over time (distance to the mean pose)")
        button.click(generate, [audio, partner, samples, guidance_face, guidance_mouth, guidance_gaze, guidance_body,
                                top_p, steps, sampler, seed, person], [video, viewer, files, plot], api_name="generate")
    page.queue(max_size=limits.queue, default_concurrency_limit=limits.workers)
    page.workspace = workspace
    return page


def create_app(model_dir: str | Path = defaults.DEFAULT_MODEL, limits: Limits = Limits(), device: str = "cpu"):
    """The FastAPI app: the live page's routes, then the Gradio page and its API at /; the pipeline loads once, here."""
    import gradio as gr
    from fastapi import FastAPI

    from gesticulate.pipeline import Pipeline
    from gesticulate.web.live import add_routes

    pipe = Pipeline.from_pretrained(model_dir, device=device)
    page = build(pipe, limits)
    app = FastAPI(openapi_url=None, docs_url=None, redoc_url=None)
    add_routes(app, pipe)  # before the page: its mount at / takes every path left
    app = gr.mount_gradio_app(app, page, path="/", max_file_size=int(limits.max_upload_mb * 1e6), footer_links=["api"],
                              show_error=True, theme=gr.themes.Default(font=["ui-sans-serif", "system-ui", "sans-serif"],
                                                                       font_mono=["ui-monospace", "monospace"]))
    app.state.workspace = page.workspace
    return app


def serve(host: str = "127.0.0.1", port: int = 7860, model_dir: str | Path = defaults.DEFAULT_MODEL,
          limits: Limits = Limits(), device: str = "cpu") -> None:
    import uvicorn

    app = create_app(model_dir, limits, device)

    class Server(uvicorn.Server):
        async def startup(self, sockets=None) -> None:
            await super().startup(sockets)
            if self.started:  # listening now
                print(f"Running on http://{host}:{port}/ (the live page: http://{host}:{port}/live)", flush=True)

    try:
        Server(uvicorn.Config(app, host=host, port=port, log_level="warning", ws="websockets-sansio")).run()
    finally:
        app.state.workspace.close()
