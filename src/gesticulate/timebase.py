"""The one time base of motion and audio: 30 fps motion, 48 kHz audio, 1600 samples a frame (the official layout)."""

FPS = 30
SAMPLE_RATE = 48_000
SAMPLES_PER_FRAME = SAMPLE_RATE // FPS  # 1600
