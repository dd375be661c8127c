"""Distilling the guided face diffusion into a sampler of a few single passes (beyond the paper: progressive
distillation, Salimans & Ho 2022, in one round, with the guidance folded into the student as in Meng et al. 2023).

The student (a FaceDiffusion whose config has `few_step`) samples by DDIM steps between its timesteps, the last one
to the clean face, each from one conditional pass. It learns, from the training faces noised to one of its timesteps
s, the x0 whose DDIM step from s lands where the teacher lands from the same x_s in `teacher_steps` guided
DPM-Solver++ steps: x0* = (x_t - sigma_t / sigma_s x_s) / (alpha_t - sigma_t / sigma_s alpha_s) at the next
timestep t, and the teacher's own clean face for the last step. A student step then costs one pass where the
teacher's cost `teacher_steps` of two (the conditional and the unconditional pass). With `shortest_prefix` the
student sees only a prefix of each window and learns the teacher's targets there from the whole window, as a
stream's windows end at its newest audio.
"""

from __future__ import annotations

import torch
from torch import Tensor

from gesticulate.models.config import PREFIX_STRIDE, DiffusionConfig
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


def distillation_loss(student: FaceDiffusion, teacher: FaceDiffusion, face: Tensor, audio: Tensor | None,
                      mask: Tensor | None = None, face_valid: Tensor | None = None, person: Tensor | None = None,
                      generator: torch.Generator | None = None) -> dict[str, Tensor]:
    """The student's loss on a batch of training faces (B, T, face_dim), normalised: its x0 at one of its timesteps
    (one for the whole batch, drawn at random) against the teacher's target there (module docstring); the masks as
    in FaceDiffusion.training_loss."""
    few = student.config.few_step
    if few is None:
        raise ValueError("the student needs config.few_step: the timesteps and guidance it is distilled for")
    b, frames, dim = face.shape
    face, loss_mask = FaceDiffusion.scored(face, mask, face_valid)
    i = int(randint(len(few.timesteps), (1,), generator, face.device))
    s = few.timesteps[i]
    t = few.timesteps[i + 1] if i + 1 < len(few.timesteps) else None
    s_batch = torch.full((b,), s, dtype=torch.long, device=face.device)
    x_s = student.schedule.add_noise(face, randn(tuple(face.shape), generator, face.device, face.dtype), s_batch)
    with torch.no_grad(), teacher.eval_mode():
        feats = teacher.condition_features(audio, frames, mask)
        scale = face_scale(dim, few.guidance_face, few.guidance_mouth, few.guidance_gaze, face.device)
        denoise = teacher.guided(lambda drop: teacher.denoiser.encode_condition(feats, mask, drop, person=person,
                                                                                batch=b), b, face.device, scale, mask)
        x_t = teacher_solve(denoise, x_s, s, t, few.teacher_steps, teacher.diffusion)
        target = x_t if t is None else ddim_x0(x_s, x_t, s, t, student.schedule)
    if few.shortest_prefix:  # the student sees the window's first c frames alone (FewStepConfig.shortest_prefix)
        lengths = max(1, (frames - few.shortest_prefix) // PREFIX_STRIDE + 1)
        c = min(frames, few.shortest_prefix + PREFIX_STRIDE * int(randint(lengths, (1,), generator, face.device)))
        x_s, target, loss_mask = x_s[:, :c], target[:, :c], loss_mask[:, :c]
        mask = None if mask is None else mask[:, :c]
        if audio is not None:
            audio = audio[:, : c * (audio.shape[1] // frames)]
    pred = student(x_s, s_batch, audio, mask, None, person)
    return student.x0_loss(pred, target, loss_mask, student.config.lambda_vel)
