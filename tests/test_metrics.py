from __future__ import annotations

import warnings

import numpy as np
import pytest

from gesticulate.evaluation import metrics
from gesticulate.evaluation.lip_metrics import lip_errors

rng = np.random.default_rng(0)


def test_identical_sets_have_zero_fd() -> None:
    x = rng.standard_normal((3, 4, 200, 5))
    assert metrics.fd_g(x, x) == pytest.approx(0.0, abs=1e-8)
    assert metrics.fd_k(x, x) == pytest.approx(0.0, abs=1e-8)


def test_fd_matches_closed_form_for_gaussians() -> None:
    # N(0, I) vs N(mu, s^2 I): FD = |mu|^2 + D (1 - s)^2
    d, mu, s = 4, np.array([1.0, -2.0, 0.5, 0.0]), 2.0
    a = rng.standard_normal((1, 1, 200_000, d))
    b = mu + s * rng.standard_normal((1, 1, 200_000, d))
    assert metrics.fd_g(a, b) == pytest.approx(np.sum(mu**2) + d * (1 - s) ** 2, rel=0.02)


def test_fd_with_a_dim_that_never_moves_is_exact_and_quiet() -> None:
    # like the rig's fixed translation axis: singular covariances, yet the closed form holds
    d, mu = 3, np.array([1.0, -0.5, 0.0])
    a = rng.standard_normal((1, 1, 100_000, d))
    b = mu + rng.standard_normal((1, 1, 100_000, d))
    a[..., 2] = b[..., 2] = 0.0
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert metrics.fd_g(a, b) == pytest.approx(np.sum(mu**2), rel=0.02)


def test_fd_k_sees_speed_not_position() -> None:
    t = np.arange(300)[:, None]
    slow, fast = np.sin(t / 20.0)[None], np.sin(t / 5.0)[None]
    assert metrics.fd_g(slow, fast) < 0.01
    assert metrics.fd_k(slow, fast) > 10 * metrics.fd_k(slow, slow + 1.0) + 1e-3


def test_div_g_closed_form() -> None:
    # two independent N(0, I) rows in D dims: E|x - y| = 2 Gamma((D+1)/2) / Gamma(D/2) for |N(0, 2I)|
    from math import gamma, sqrt

    d = 3
    x = rng.standard_normal((1, 20, 1000, d))
    expected = sqrt(2) * sqrt(2) * gamma((d + 1) / 2) / gamma(d / 2)
    assert metrics.div_g(x) == pytest.approx(expected, rel=0.03)
    assert metrics.div_g(np.ones((1, 2, 6000, d))) == 0.0


def test_div_k_and_div_sample() -> None:
    still = np.ones((5, 3, 100, 4))
    assert metrics.div_k(still) == 0.0 and metrics.div_sample(still) == 0.0
    x = rng.normal(0, 3.0, (2000, 2, 50, 2))
    assert metrics.div_sample(x) == pytest.approx(9.0, rel=0.05)
    assert metrics.div_k(x) == pytest.approx(9.0 * 49 / 50, rel=0.05)  # per-sequence population variance
    with pytest.raises(ValueError, match="at least two samples"):
        metrics.div_sample(x[:1])
    row = metrics.table1(x[:, :1], x[:5])
    assert set(row) == {"FD_g", "FD_k", "Div_g", "Div_k", "Div_sample"}


def test_lip_errors_known_answer() -> None:
    # keypoints: 0 upper, 1 lower, 2 left corner, 3 right corner
    gt = np.zeros((10, 4, 3)); gt[:, 1, 1] = -0.010; gt[:, 2, 0] = 0.025; gt[:, 3, 0] = -0.025
    pred = gt.copy(); pred[:, 1, 1] = -0.013  # mouth 3 mm more open
    err = lip_errors(gt, pred, upper=0, lower=1, left=2, right=3)
    assert err["vertical"] == pytest.approx(9.0)  # (3 mm)^2
    assert err["horizontal"] == pytest.approx(0.0)
    assert err["mesh_l2"] == pytest.approx(9.0 / 4)
    assert lip_errors(gt, gt, upper=0, lower=1, left=2, right=3) == {"horizontal": 0.0, "vertical": 0.0, "mesh_l2": 0.0}


def test_beat_consistency_known_answers() -> None:
    from gesticulate.evaluation.beat import audio_onsets, beat_consistency, motion_beats

    onsets = np.array([0.5, 1.3, 2.0])
    assert beat_consistency(onsets, onsets) == pytest.approx(1.0)
    assert beat_consistency(onsets + 0.1, onsets) == pytest.approx(np.exp(-0.5))  # one sigma off
    assert beat_consistency(onsets + 5.0, onsets) < 1e-6
    assert np.isnan(beat_consistency(np.zeros(0), onsets))
    # a speed signal with dips at 1 s and 2 s has its beats there
    t = np.arange(90) / 30
    speed = 1.0 - np.exp(-((t - 1.0) ** 2) / 0.01) - np.exp(-((t - 2.0) ** 2) / 0.01)
    np.testing.assert_allclose(motion_beats(speed), [1.0, 2.0], atol=1 / 30)
    # clicks every 0.5 s in the self channel are found as onsets, the partner channel is not heard
    audio = np.zeros((3 * 48_000, 2), np.float32)
    for k in range(1, 6):
        audio[k * 24_000 : k * 24_000 + 2000, 0] = 0.5 * np.sin(np.arange(2000) * 0.3)
    audio[:, 1] = 0.5 * rng.standard_normal(len(audio)).astype(np.float32)
    np.testing.assert_allclose(audio_onsets(audio), [0.5, 1.0, 1.5, 2.0, 2.5], atol=0.02)


def test_keyframe_speed_peak_finds_a_body_that_jumps_between_keyframes() -> None:
    from gesticulate.analysis import keyframe_speed_peak, keyframe_step
    from gesticulate.rig import pose, rotations

    def body(angle: np.ndarray) -> np.ndarray:  # the left arm raised by `angle` (T,) radians
        out = np.repeat(pose.rest_pose()[None], len(angle), 0)
        axis = np.zeros((len(angle), 3))
        axis[:, 2] = -angle
        out[:, pose.POSE_LAYOUT.joint_slice("L_Shoulder")] = rotations.axis_angle_to_6d(axis)
        return out

    t = np.arange(600)
    smooth = body(0.5 + 0.4 * np.sin(2 * np.pi * t / 47))  # a rhythm unrelated to the keyframes
    keys = np.random.default_rng(0).uniform(0, 1, 21)
    phase = (t % 30) / 30
    ease = np.clip((phase - 0.4) / 0.2, 0, 1)  # holds each keyframe, then jumps to the next mid-way
    held = body(keys[t // 30] + (keys[t // 30 + 1] - keys[t // 30]) * ease)
    assert keyframe_speed_peak([smooth]) < 2.0
    assert keyframe_speed_peak([held]) > 10 * keyframe_speed_peak([smooth])
    # keyframes alternating between two poses: each step is the joints' mean travel between them
    swing = body(np.where((t // 30) % 2 == 0, 0.0, 1.0))
    two = pose.joint_positions(body(np.array([0.0, 1.0])))
    assert keyframe_step([swing]) == pytest.approx(np.linalg.norm(two[1] - two[0], axis=-1).mean())
    assert keyframe_step([body(np.zeros(600))]) == 0.0


def test_frames_without_a_face_count_for_nothing() -> None:
    rng = np.random.default_rng(0)
    gt, pred = rng.standard_normal((4, 200, 3)), rng.standard_normal((2, 4, 200, 3))
    lost = gt.copy()
    lost[:, 50:60] = 1e6  # what a lost face may hold
    lost[:, 50:60] = np.nan  # ... and how the evaluation marks it
    kept = np.concatenate([gt[:, :50], gt[:, 60:]], axis=1)
    assert metrics.fd_g(lost, pred) == pytest.approx(metrics.fd_g(kept, pred))
    assert np.isfinite(metrics.fd_k(lost, pred)) and np.isfinite(metrics.div_k(lost))
    row = metrics.table1(gt, np.stack([lost, lost]))
    assert all(np.isfinite(v) for v in row.values())
    keypoints = rng.standard_normal((10, 4, 3)) * 0.01
    holed = keypoints.copy()
    holed[3] = np.nan
    errors = lip_errors(keypoints, holed, upper=0, lower=1, left=2, right=3)
    assert errors == {"horizontal": 0.0, "vertical": 0.0, "mesh_l2": 0.0}
