"""The knobs of one generation run, described once: their defaults, checks and help.

The pipeline takes a SamplingSettings (plus keyword overrides); the CLI's options are built from
its fields (`cli.options`); the motion file saves it (Motion.settings). Torch-free, so the CLI can
show them without loading the models.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

from gesticulate.generation.defaults import (GUIDANCE_BODY, GUIDANCE_FACE, GUIDANCE_GAZE, GUIDANCE_GUIDE,
                                             GUIDANCE_MOUTH, SAMPLER, STEPS, STREAM_HOP, TOP_P)
from gesticulate.models.config import SAMPLERS, BodyFewStepConfig, FewStepConfig
from gesticulate.models.kinds import KINDS

PARTS = ("body", "face")


def knob(default: Any, help: str, **limits: float) -> Any:
    """A field that is also a CLI option (`--name-with-dashes`), with its help and typer limits (min, max)."""
    return field(default=default, metadata={"help": help, "limits": limits})


@dataclass(frozen=True)
class SamplingSettings:
    samples: int = knob(1, "Takes to generate (different motion for the same audio).", min=1)
    guidance_face: float = knob(GUIDANCE_FACE, "Classifier-free guidance scale of the face, apart from its mouth and "
                                               "eye gaze.")
    guidance_mouth: float = knob(GUIDANCE_MOUTH, "Classifier-free guidance scale of the mouth and jaw (the mouth* and "
                                                 "jaw* coefficients).")
    guidance_gaze: float = knob(GUIDANCE_GAZE, "Classifier-free guidance scale of the eye gaze (the eyeLook* "
                                               "coefficients).")
    guidance_body: float = knob(GUIDANCE_BODY, "Classifier-free guidance scale of the body.")
    guidance_guide: float = knob(GUIDANCE_GUIDE, "Classifier-free guidance scale of the guide-pose tokens' logits "
                                                 "(1 = none, as in the paper).")
    top_p: float = knob(TOP_P, "Nucleus sampling of the guide poses: higher = more diverse.", min=0.0, max=1.0)
    temperature: float = knob(1.0, "Softmax temperature of the guide-pose sampling.", min=0.0)
    steps: int = knob(STEPS, "Diffusion solver steps.", min=1)
    sampler: str = knob(SAMPLER, f"Diffusion solver: {' or '.join(SAMPLERS)}.")
    spacing_face: float = knob(1.0, "Spacing of the face solve's timesteps, t_i = T (1 - i / (steps - 1)) ** spacing: "
                                    "1 = even; below 1 = more of them at high noise, which few steps need (0.6 at 8).",
                               max=1.0)
    distilled_face: bool = knob(False, "Sample the face with the bundle's distilled face (face-distilled/): a single "
                                       "pass at each of its few timesteps, with the guidance it was distilled at (the "
                                       "guidance_face/mouth/gaze, steps and spacing_face knobs do not apply to it).")
    distilled_body: bool = knob(False, "Sample the body with the bundle's distilled body (body-distilled/): a single "
                                       "pass at each of its few timesteps (guidance_body and steps do not apply).")
    seed: int = knob(0, "Random seed: the same seed gives the same motion.")
    person: str | None = knob(None, "Which person of a person-conditioned bundle moves (its people.json names them; "
                                    "default: the bundle's default person, else its first). A bundle of one person takes "
                                    "none.")
    parts: tuple[str, ...] = PARTS  # generate only "body" or only "face"; the other stays the training mean

    def __post_init__(self) -> None:
        if not self.parts or set(self.parts) - set(PARTS):
            raise ValueError(f"parts must be one or more of {', '.join(PARTS)}, got {', '.join(self.parts) or 'none'}")
        if self.samples < 1 or self.steps < 1:
            raise ValueError(f"samples ({self.samples}) and steps ({self.steps}) must be at least 1")
        if self.sampler not in SAMPLERS:
            raise ValueError(f"unknown sampler {self.sampler!r}; choose from {', '.join(SAMPLERS)}")
        if not 0 < self.spacing_face <= 1:
            raise ValueError(f"spacing_face must be above 0 and at most 1, got {self.spacing_face}")
        if not 0.0 <= self.top_p <= 1.0 or self.temperature < 0:
            raise ValueError(f"need 0 <= top_p <= 1 and temperature >= 0, got {self.top_p}, {self.temperature}")
        if self.person is not None and (not isinstance(self.person, str) or not self.person):
            raise ValueError(f"person must be a person's name, got {self.person!r}")


def default_few_step(kind: str = "face") -> FewStepConfig | BodyFewStepConfig:
    """How a face (or body) is distilled unless told otherwise: at its default guidance scales, for live streaming's
    windows (from its growing windows' first, a hop long; the body's prefixes end at any frame after it)."""
    config = KINDS[kind].few_step
    guidance = {FewStepConfig: (GUIDANCE_FACE, GUIDANCE_MOUTH, GUIDANCE_GAZE), BodyFewStepConfig: (GUIDANCE_BODY,)}
    return config(*guidance[config], shortest_prefix=STREAM_HOP)


def cli_knobs() -> list:
    """The fields of SamplingSettings that are CLI options."""
    return [f for f in fields(SamplingSettings) if "help" in f.metadata]
