"""Default generation settings, apart from the models so the CLI can show them without importing torch."""

from pathlib import Path
from types import MappingProxyType

# Guidance scales chosen on the validation scenes (benchmarks/settings_sweep.py): the official
# README's face 10 exaggerates our face (Div_g 1.5x the data's, FD_g 4x that at 3); the bundled face, trained on
# to draw the eyes' events, spreads wider and is best guided a little less: FD_g 0.0134 / 0.0094 / 0.0100 at
# 2 / 2.5 / 3, lip errors 3.83 / 2.74 / 3.09, 4.02 / 3.37 / 3.47 and 4.21 / 4.18 / 3.95 mm^2. The body, a residual on its
# guide poses' track, is best unguided, and the harder it is guided the more it jerks: body FD_g / FD_k 0.292 /
# 0.00176 at 1 (no guidance, and half the work), 0.305 / 0.00200 at 1.5, 0.321 / 0.00297 at 2 (the official's)
GUIDANCE_FACE = 2.5
GUIDANCE_BODY = 1.0
# beyond the paper: the mouth (jaw* and mouth*) and the eye gaze (eyeLook*) each on a scale of their own, the rest
# of the face on GUIDANCE_FACE (36 validation chunks, 2 samples; docs/models.md "The mouth and the gaze on scales of
# their own"). Guidance widens the gaze, which 2.5 leaves too tame (variance 0.057 against the data's 0.077), and
# the lips come nearer with less of it: face FD_g 0.0094 and lips 4.02 / 3.37 / 3.47 mm^2 at 2.5 for all, 0.0070
# and 3.64 / 2.44 / 2.87 with the mouth at 1.5 and the gaze at 3 (gaze variance 0.078). On all 72 validation chunks
# (18 a person, 2 samples) the gaze at 2.25 / 2.5 / 2.75 / 3 gives face FD_g 0.0046 / 0.0042 / 0.0044 / 0.0050, lips
# 3.66 / 2.62 / 2.91, 3.60 / 2.62 / 2.88, 3.56 / 2.62 / 2.86, 3.52 / 2.61 / 2.85 mm^2: 2.5
GUIDANCE_MOUTH = 1.5
GUIDANCE_GAZE = 2.5
# beyond the paper (the official samples its guide tokens unguided): guidance on the guide transformer's token
# logits brings the sampled guide poses nearer the data, and since the body follows them closely (a residual on
# their track) the whole body too: on the validation scenes body FD_g 0.363 at 1, 0.263 at 2, 0.318 at 3
# (an earlier bundle); the bundled guide's sampled guide poses alone: 0.272 at 1.5, 0.258 at 2, 0.248 at 3
GUIDANCE_GUIDE = 2.0
# generate.py's top-p
TOP_P = 0.94
# DPM-Solver++(2M) in 20 steps lands as close to a 1000-step solve of the sampling ODE as DDIM does
# in 50 (RMS 0.10 of the data's spread on a Gaussian mixture with an exact denoiser; 10 steps double
# the error, 50 cost 2.5x for 0.04): benchmarks/generate_speed.py --solvers
STEPS = 20
SAMPLER = "dpmsolver++"
WINDOW = 600  # 20 s: the training window
OVERLAP = 90  # 3 guide keyframes shared by consecutive windows
FADE = 30  # of which the last second crossfades; the first two are in-painted
# live streaming's windows: 15 s every second at 8 solver steps, so a frame's motion comes out 1 to 2 s after its
# audio (plus the time to generate a window) instead of up to 20 s. Short windows, not few steps, cost the lips: on
# 36 validation chunks lip vertical 3.41 mm^2 in 10 s windows, 2.63 in 15 s, 2.56 offline, for 1.43 cores of 2
# instead of 1.11 (docs/models.md, "Streaming windows", "Live streaming's joins")
STREAM_WINDOW = 450
STREAM_HOP = 30
STREAM_STEPS = 8
# beyond that: the face's 8 steps spaced more densely at high noise, and each window's last second (past its last
# keyframe and its audio) dropped for the next window's instead of crossfaded into it. In 10 s windows on 36
# validation chunks face FD_g 0.0288 -> 0.0152 (offline at 20 steps 0.0073), the body's keyframe speed peak 2.66 ->
# 1.72 (offline 1.63), lip vertical 3.27 -> 3.41 mm^2 (offline 2.56): docs/models.md, "Few solver steps" and "Live
# streaming's joins".
STREAM_SPACING_FACE = 0.6
STREAM_CROSSFADE = False
# beyond those: the face distilled into 4 single passes (the guided face's 8 steps run 16; on the 36 validation
# chunks in these windows face FD_g 0.0142 -> 0.0115, the lips the same), and the first windows growing from the
# stream's start by a second each, so that its first motion waits a second, not 15 (the first minute's latency p95
# 13.6 -> 2.6 s; the first 20 s's lip vertical 2.63 -> 5.12 mm^2, their windows short, and 2.85 with the face
# distilled from windows' prefixes; offline 2.56): docs/models.md, "A face distilled for live streaming", "Windows
# that grow" and "A distilled face for a stream's short windows"
STREAM_DISTILLED_FACE = True
STREAM_GROW = True
# live streaming put together once: the Pipeline's windows, the settings of its runs, and its command line
STREAM_PIPELINE = MappingProxyType({"window": STREAM_WINDOW, "overlap": STREAM_WINDOW - STREAM_HOP,
                                    "crossfade": STREAM_CROSSFADE, "grow": STREAM_GROW})
STREAM_SETTINGS = MappingProxyType({"steps": STREAM_STEPS, "spacing_face": STREAM_SPACING_FACE,
                                    "distilled_face": STREAM_DISTILLED_FACE})
STREAM_COMMAND = (f"gesticulate stream --window {STREAM_WINDOW // 30} --hop {STREAM_HOP // 30} --steps {STREAM_STEPS}"
                  + (" --distilled-face" if STREAM_DISTILLED_FACE else f" --spacing-face {STREAM_SPACING_FACE:g}")
                  + " --no-crossfade" * (not STREAM_CROSSFADE) + " --grow" * STREAM_GROW)
# the web app's live page: a window ending at the newest audio every 0.3 s, 4 solver steps, each window's newest frames
# crossfading into the next's. Every 0.1 s at 2 steps with the frames out at once brings the 95th percentile of the
# latency to 0.50 s on 2 cores, but the motion jitters (FD_k 51x offline's): README, benchmarks/streaming.py
LIVE_WINDOW = 120  # 4 s: a window runs every `every`, so its length is the page's cost
LIVE_EVERY = 9
LIVE_STEPS = 4
LIVE_IMMEDIATE = False
# and the face distilled from windows' prefixes, where the bundle has it: at the page's setting on 16 validation
# chunks lips 4.47 / 4.76 / 3.94 mm^2 against the full face's 5.52 / 13.77 / 7.45 (offline 4.27 / 2.91 / 3.38), face
# FD_g 0.0288 against 0.0764, for half the face's work (the face distilled before the bundle's faces were trained on
# again; docs/models.md, "A distilled face for a stream's short windows")
LIVE_DISTILLED_FACE = True
# and each guide keyframe sampled a second before its frame, from the audio so far (its own held over the second it
# has not heard), so the body heads for it instead of holding the last one and jumping when it comes: at the page's
# setting on 8 validation chunks the keyframe speed peak 6.37 -> 1.63 (offline 1.75), FD_k 0.00313 -> 0.00274, but
# listener/speaker 0.243 -> 0.357 (offline 0.276): docs/models.md, "Keyframes ahead of the stream"
LIVE_LEAD = 30

# shipped with the package: the default model (trained on the synthetic corpus, docs/models.md)
# and a demo conversation (the start of a held-out test scene of that corpus)
ASSETS = Path(__file__).resolve().parents[1] / "assets"
DEFAULT_MODEL = ASSETS / "default-model"
DEMO_AUDIO = ASSETS / "demo" / "conversation.flac"
