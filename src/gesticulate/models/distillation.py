"""Distilling the guided face and body diffusion into a sampler of a few single passes (beyond the paper: progressive
distillation, Salimans & Ho 2022, in one round, with the guidance folded into the student as in Meng et al. 2023).

The student (a FaceDiffusion or BodyDiffusion whose config has `few_step`) samples by DDIM steps between its
timesteps, the last one to the clean motion, each from one conditional pass. It learns, from the training motion
noised to one of its timesteps s, the x0 whose DDIM step from s lands where the teacher lands from the same x_s in
`teacher_steps` guided DPM-Solver++ steps: x0* = (x_t - sigma_t / sigma_s x_s) / (alpha_t - sigma_t / sigma_s
alpha_s) at the next timestep t, and the teacher's own clean motion for the last step. A student step then costs one
pass where the teacher's cost `teacher_steps` of two (the conditional and the unconditional pass). With
`shortest_prefix` the student sees only a prefix of each window and learns the teacher's targets there from the
whole window, as a stream's windows end at its newest audio.
"""

from __future__ import annotations

import torch
from torch import Tensor

from gesticulate.models.body_diffusion import BodyDiffusion, Reconstruct, num_guide_poses
from gesticulate.models.conditional_diffusion import ConditionalDiffusion
from gesticulate.models.config import BodyFewStepConfig, DiffusionConfig, FewStepConfig
from gesticulate.models.diffusion import Denoiser, NoiseSchedule, make_scheduler
from gesticulate.models.draws import randint, randn
from gesticulate.models.face_diffusion import FaceDiffusion
from gesticulate.models.guidance import face_scale


@torch.no_grad()
def teacher_solve(denoise: Denoiser, x: Tensor, t_from: int, t_to: int | None, steps: int,
                  config: DiffusionConfig = DiffusionConfig()) -> Tensor:
    """Where a solve from x (B, T, C) at timestep t_from lands at t_to (None: the clean x0, the last evaluation at
    t = 0 as in diffusion.solver_timesteps), in `steps` DPM-Solver++ steps of `denoise`."""
    end = 0 if t_to is None else t_to
    points = steps if t_to is None else steps + 1  # to the clean x0, the evaluation at 0 is the last step
    timesteps = list(dict.fromkeys(torch.linspace(t_from, end, points).round().long().tolist()))
    scheduler = make_scheduler("dpmsolver++", config)
    scheduler.set_timesteps(timesteps=timesteps, device=x.device)
    run = scheduler.timesteps if t_to is None else scheduler.timesteps[:-1]
    for t in run:
        x = scheduler.step(denoise(x, t.expand(x.shape[0]).long()), t, x).prev_sample
    return x


def ddim_x0(x_s: Tensor, x_t: Tensor, s: int, t: int, schedule: NoiseSchedule) -> Tensor:
    """The x0 whose DDIM step from x_s at timestep s lands on x_t at timestep t < s."""
    abar = schedule.alphas_cumprod.to(x_s.device)
    alpha_s, alpha_t, sigma_s, sigma_t = abar[s].sqrt(), abar[t].sqrt(), (1 - abar[s]).sqrt(), (1 - abar[t]).sqrt()
    ratio = sigma_t / sigma_s
    return (x_t - ratio * x_s) / (alpha_t - ratio * alpha_s)


def _student_step(timesteps: tuple[int, ...], generator: torch.Generator | None,
                  device: torch.device) -> tuple[int, int | None]:
    """One of the student's timesteps s, drawn at random for the whole batch, and the next (None after the last)."""
    i = int(randint(len(timesteps), (1,), generator, device))
    return timesteps[i], (timesteps[i + 1] if i + 1 < len(timesteps) else None)


def _target(denoise: Denoiser, x_s: Tensor, s: int, t: int | None, teacher_steps: int, student: ConditionalDiffusion,
            teacher: ConditionalDiffusion) -> Tensor:
    """The x0 the student should give at x_s (module docstring): the teacher's solve to t, as a DDIM step's x0."""
    x_t = teacher_solve(denoise, x_s, s, t, teacher_steps, teacher.diffusion)
    return x_t if t is None else ddim_x0(x_s, x_t, s, t, student.schedule)


def _prefix(few: FewStepConfig | BodyFewStepConfig, frames: int, generator: torch.Generator | None,
            device: torch.device) -> int:
    """How many of the window's first frames the student sees (all of them unless few.shortest_prefix)."""
    if not few.shortest_prefix:
        return frames
    lengths = max(1, (frames - few.shortest_prefix) // few.prefix_stride + 1)
    return min(frames, few.shortest_prefix + few.prefix_stride * int(randint(lengths, (1,), generator, device)))


def _few_step(student: ConditionalDiffusion) -> FewStepConfig | BodyFewStepConfig:
    few = student.config.few_step
    if few is None:
        raise ValueError("the student needs config.few_step: the timesteps and guidance it is distilled for")
    return few


def face_distillation_loss(student: FaceDiffusion, teacher: FaceDiffusion, face: Tensor, audio: Tensor | None,
                           mask: Tensor | None = None, face_valid: Tensor | None = None, person: Tensor | None = None,
                           generator: torch.Generator | None = None) -> dict[str, Tensor]:
    """The student's loss on a batch of training faces (B, T, face_dim), normalised: its x0 at one of its timesteps
    against the teacher's target there (module docstring); the masks as in FaceDiffusion.training_loss."""
    few = _few_step(student)
    b, frames, dim = face.shape
    face, loss_mask = FaceDiffusion.scored(face, mask, face_valid)
    s, t = _student_step(few.timesteps, generator, face.device)
    s_batch = torch.full((b,), s, dtype=torch.long, device=face.device)
    x_s = student.schedule.add_noise(face, randn(tuple(face.shape), generator, face.device, face.dtype), s_batch)
    with torch.no_grad(), teacher.eval_mode():
        feats = teacher.condition_features(audio, frames, mask)
        scale = face_scale(dim, few.guidance_face, few.guidance_mouth, few.guidance_gaze, face.device)
        denoise = teacher.guided(lambda drop: teacher.denoiser.encode_condition(feats, mask, drop, person=person,
                                                                                batch=b), b, face.device, scale, mask)
        target = _target(denoise, x_s, s, t, few.teacher_steps, student, teacher)
    c = _prefix(few, frames, generator, face.device)
    x_s, target, loss_mask = x_s[:, :c], target[:, :c], loss_mask[:, :c]
    pred = student(x_s, s_batch, _frames_of(audio, c, frames), _frames_of(mask, c, frames), None, person)
    return student.x0_loss(pred, target, loss_mask, student.config.lambda_vel)


def body_distillation_loss(student: BodyDiffusion, teacher: BodyDiffusion, body: Tensor, audio: Tensor | None,
                           mask: Tensor | None = None, person: Tensor | None = None,
                           generator: torch.Generator | None = None,
                           vq: Reconstruct | None = None) -> dict[str, Tensor]:
    """The same for a batch of training bodies (B, T, body_dim), normalised, with guide poses made from them as the
    teacher was trained on (BodyDiffusion.training_guides; vq as there). On a prefix the student sees only the
    guide poses inside it, and the track after its last one held: the teacher's targets, on residuals of the whole
    window's track, are moved onto the student's (a noised residual is x_s - alpha_s x the track)."""
    few = _few_step(student)
    b, frames, _ = body.shape
    guide, guide_mask = teacher.training_guides(body, mask, vq, generator)
    s, t = _student_step(few.timesteps, generator, body.device)
    s_batch = torch.full((b,), s, dtype=torch.long, device=body.device)
    track = teacher._guides(guide, frames, mask, guide_mask)[2] if teacher.is_residual else None
    x0 = body if track is None else body - track
    x_s = student.schedule.add_noise(x0, randn(tuple(body.shape), generator, body.device, body.dtype), s_batch)
    with torch.no_grad(), teacher.eval_mode():
        feats = teacher.condition_features(audio, frames, mask)
        denoise = teacher.guided(lambda drop: teacher._encode(feats, guide, frames, mask, drop, drop, guide_mask,
                                                              person, b), b, body.device, few.guidance_body, mask)
        target = _target(denoise, x_s, s, t, few.teacher_steps, student, teacher)
    c = _prefix(few, frames, generator, body.device)
    x_s, target, mask_c = x_s[:, :c], target[:, :c], _frames_of(mask, c, frames)
    keys = None if guide is None else num_guide_poses(c, student.config.guide_stride)
    guide_c = None if guide is None else guide[:, :keys]
    guide_mask_c = None if guide_mask is None else guide_mask[:, :keys]
    if track is not None:  # the student's residuals are on the prefix's own track
        moved = track[:, :c] - student._guides(guide_c, c, mask_c, guide_mask_c)[2]
        x_s, target = x_s + student.schedule.alphas_cumprod[s].sqrt().to(body.device) * moved, target + moved
    pred = student(x_s, s_batch, _frames_of(audio, c, frames), guide_c, mask_c, None, None, guide_mask_c, person)
    return student.x0_loss(pred, target, mask_c, student.config.lambda_vel)


def _frames_of(x: Tensor | None, c: int, frames: int) -> Tensor | None:
    """The first c of `frames` frames of a per-frame input (audio at any whole number of steps a frame, or a mask)."""
    return x if x is None or c == frames else x[:, : c * (x.shape[1] // frames)]
