"""The ARKit-driven head: lip keypoints, mouth metrics, jaw, eyes, lids, one-sided shapes."""

from __future__ import annotations

import numpy as np
import pytest

from gesticulate.rig import face as rig_face
from gesticulate.rig import head_mesh
from gesticulate.rig.blendshapes import ARKIT_BLENDSHAPES, FACE_DIM, blendshape_index

LEFT = rig_face.lip_keypoint_index("mouth_corner_left")
RIGHT = rig_face.lip_keypoint_index("mouth_corner_right")


def frame(**weights: float) -> np.ndarray:
    face = np.zeros(FACE_DIM)
    for name, value in weights.items():
        face[blendshape_index(name)] = value
    return face


def test_lip_keypoint_names_and_shapes():
    names = rig_face.LIP_KEYPOINT_NAMES
    assert len(names) == len(set(names)) == 24
    for landmark in ("mouth_corner_left", "mouth_corner_right", "upper_lip_mid", "lower_lip_mid"):
        assert landmark in names
    assert rig_face.lip_keypoints(np.zeros(FACE_DIM)).shape == (24, 3)
    batch = np.random.default_rng(0).uniform(0, 1, (2, 3, FACE_DIM))
    assert rig_face.lip_keypoints(batch).shape == (2, 3, 24, 3)
    assert rig_face.mouth_opening(batch).shape == (2, 3)
    assert rig_face.mouth_width(batch).shape == (2, 3)


def test_keypoints_are_vertices_of_the_rendered_mesh():
    faces = np.random.default_rng(1).uniform(0, 1, (4, FACE_DIM)) ** 3
    vertices, _, _ = rig_face.head_mesh(faces)
    ids = rig_face.face_rig().keypoint_vertices
    np.testing.assert_allclose(rig_face.lip_keypoints(faces), vertices[:, ids], atol=1e-6)


def test_neutral_mouth_is_closed_and_symmetric():
    k = rig_face.lip_keypoints(np.zeros(FACE_DIM))
    assert abs(rig_face.mouth_opening(np.zeros(FACE_DIM))) < 1e-4
    assert 0.045 < rig_face.mouth_width(np.zeros(FACE_DIM)) < 0.055
    assert k[LEFT, 0] > 0 > k[RIGHT, 0]  # +x is the avatar's left
    np.testing.assert_allclose(k[LEFT] * (-1, 1, 1), k[RIGHT], atol=1e-9)


def test_jaw_open_increases_mouth_opening_monotonically():
    amounts = np.linspace(0, 1, 11)
    opening = rig_face.mouth_opening(np.stack([frame(jawOpen=a) for a in amounts]))
    assert np.all(np.diff(opening) > 0)
    assert opening[-1] > 0.02  # a wide-open jaw parts the lips by centimetres


def test_mouth_close_and_press_reduce_opening():
    open_ = rig_face.mouth_opening(frame(jawOpen=0.6))
    assert rig_face.mouth_opening(frame(jawOpen=0.6, mouthClose=0.3)) < open_
    assert abs(rig_face.mouth_opening(frame(jawOpen=0.6, mouthClose=0.6))) < 1e-4  # lips meet
    pressed = rig_face.mouth_opening(frame(jawOpen=0.6, mouthPressLeft=1.0, mouthPressRight=1.0))
    assert pressed < open_
    assert abs(rig_face.mouth_opening(frame(mouthClose=1.0))) < 1e-4  # nothing to close


def test_smile_left_raises_the_left_corner_only():
    rest = rig_face.lip_keypoints(np.zeros(FACE_DIM))
    smile = rig_face.lip_keypoints(frame(mouthSmileLeft=1.0))
    assert smile[LEFT, 1] - rest[LEFT, 1] > 0.005
    np.testing.assert_array_equal(smile[RIGHT], rest[RIGHT])
    mirrored = rig_face.lip_keypoints(frame(mouthSmileRight=1.0))
    np.testing.assert_allclose(mirrored[RIGHT] * (-1, 1, 1), smile[LEFT], atol=1e-6)


def test_frown_and_stretch_move_corners():
    rest = rig_face.lip_keypoints(np.zeros(FACE_DIM))
    assert rig_face.lip_keypoints(frame(mouthFrownLeft=1.0))[LEFT, 1] < rest[LEFT, 1] - 0.004
    assert rig_face.mouth_width(frame(mouthStretchLeft=1.0, mouthStretchRight=1.0)) > rig_face.mouth_width(
        np.zeros(FACE_DIM)) + 0.01
    assert rig_face.mouth_width(frame(mouthPucker=1.0)) < rig_face.mouth_width(np.zeros(FACE_DIM)) - 0.01


@pytest.mark.parametrize(
    "name, eye, axis, sign",
    [
        ("eyeLookInLeft", 0, 0, -1),  # towards the nose: the left eye turns to -x
        ("eyeLookOutLeft", 0, 0, 1),
        ("eyeLookInRight", 1, 0, 1),  # the right eye's nose side is +x
        ("eyeLookOutRight", 1, 0, -1),
        ("eyeLookUpLeft", 0, 1, 1),
        ("eyeLookDownRight", 1, 1, -1),
    ],
)
def test_eye_look_rotates_the_eyeball(name, eye, axis, sign):
    gaze = rig_face.eye_rotations(frame(**{name: 1.0}))[eye] @ [0.0, 0.0, 1.0]
    assert sign * gaze[axis] > np.sin(np.radians(20))
    other = 1 - eye
    np.testing.assert_allclose(rig_face.eye_rotations(frame(**{name: 1.0}))[other], np.eye(3), atol=1e-12)
    # the iris moves in the mesh too
    g = rig_face.face_rig().geometry
    part = g.parts["eye_left" if eye == 0 else "eye_right"]
    moved = rig_face.head_mesh(frame(**{name: 1.0}))[0][part]
    assert np.abs(moved - g.vertices[part]).max() > 0.004


def test_blink_closes_the_lids_and_squint_narrows_them():
    opened = rig_face.lid_openings(frame()[None])[0]
    assert np.all(opened[:, 0] - opened[:, 1] > np.radians(40))
    closed = rig_face.lid_openings(frame(eyeBlinkLeft=1.0)[None])[0]
    assert abs(closed[0, 0] - closed[0, 1]) < 1e-9  # left lids meet
    assert closed[1, 0] - closed[1, 1] > np.radians(40)  # right eye still open
    squint = rig_face.lid_openings(frame(eyeSquintLeft=1.0, eyeSquintRight=1.0)[None])[0]
    wide = rig_face.lid_openings(frame(eyeWideLeft=1.0, eyeWideRight=1.0)[None])[0]
    assert np.all(np.diff(squint, axis=1) > np.diff(opened, axis=1))  # narrower
    assert np.all(np.diff(wide, axis=1) < np.diff(opened, axis=1))  # wider
    # in the mesh: the upper lid's edge row comes down onto the lower lid's edge
    g = rig_face.face_rig().geometry
    vertices = rig_face.head_mesh(frame(eyeBlinkLeft=1.0))[0]
    middle = head_mesh.LID_COLUMNS + head_mesh.LID_COLUMNS // 2  # edge row, middle column
    upper = vertices[g.parts["lid_upper_left"]][middle]
    lower = vertices[g.parts["lid_lower_left"]][middle]
    assert np.linalg.norm(upper - lower) < 0.0005


def test_every_blendshape_moves_the_head():
    rest = rig_face.head_mesh(np.zeros(FACE_DIM))[0]
    for i, name in enumerate(ARKIT_BLENDSHAPES):
        face = np.zeros(FACE_DIM)
        face[i] = 1.0
        if name == "mouthClose":  # closes an open jaw; alone it has nothing to do
            face[blendshape_index("jawOpen")] = 1.0
        moved = np.abs(rig_face.head_mesh(face)[0] - rest).max()
        assert moved > 0.002, name


def test_one_sided_shapes_differ_from_symmetric_ones():
    smile = rig_face.lip_keypoints(frame(mouthSmileLeft=1.0, mouthSmileRight=1.0))
    smirk = rig_face.lip_keypoints(frame(mouthSmileLeft=1.0))
    grimace = rig_face.lip_keypoints(frame(mouthStretchLeft=1.0, mouthStretchRight=1.0, mouthFrownLeft=1.0,
                                           mouthFrownRight=1.0, browDownLeft=1.0, browDownRight=1.0))
    assert smirk[LEFT, 1] > smirk[RIGHT, 1] + 0.005  # lopsided
    assert abs(smile[LEFT, 1] - smile[RIGHT, 1]) < 1e-6
    assert grimace[LEFT, 1] < 0 and abs(grimace[LEFT, 1] - grimace[RIGHT, 1]) < 1e-6


def test_coefficients_are_clipped_and_shapes_checked():
    np.testing.assert_allclose(rig_face.lip_keypoints(frame(jawOpen=3.0)), rig_face.lip_keypoints(frame(jawOpen=1.0)))
    with pytest.raises(ValueError, match="52"):
        rig_face.lip_keypoints(np.zeros(51))
    with pytest.raises(ValueError, match="52"):
        rig_face.head_mesh(np.zeros((10, 50)))


def test_head_mesh_is_vectorised_and_consistent():
    faces = np.random.default_rng(2).uniform(0, 1, (3, FACE_DIM))
    vertices, tri, colors = rig_face.head_mesh(faces)
    assert vertices.shape == (3, rig_face.face_rig().geometry.n_vertices, 3)
    assert vertices.dtype == np.float32 and tri.dtype == np.int32 and colors.shape == (vertices.shape[1], 3)
    assert tri.max() < vertices.shape[1]
    np.testing.assert_allclose(vertices[1], rig_face.head_mesh(faces[1])[0], atol=1e-6)
    transforms = rig_face.eye_transforms(faces)
    assert transforms.shape == (3, 2, 4, 4)


def test_coarse_head_is_a_subset_of_the_full_one():
    faces = np.random.default_rng(3).uniform(0, 1, (2, FACE_DIM))
    full, _, _ = rig_face.head_mesh(faces)
    coarse, tri, colors = rig_face.head_mesh(faces, "coarse")
    ids = rig_face.head_vertex_ids("coarse")
    np.testing.assert_allclose(coarse, full[:, ids], atol=1e-6)
    assert len(tri) < 0.5 * len(rig_face.face_rig().geometry.faces) and tri.max() < len(ids)
    assert set(rig_face.face_rig().keypoint_vertices) <= set(ids)
    assert colors.shape == (len(ids), 3)
