"""Exports, read back by readers we did not write (pybvh, the csv module, numpy) and checked against the rig."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation
from typer.testing import CliRunner

from gesticulate.export import FORMATS, ExportError, export_motion
from gesticulate.export.livelink import APPLE_ORDER, HEADER
from gesticulate.motion import Motion
from gesticulate.rig.blendshapes import ARKIT_BLENDSHAPES, blendshape_index
from gesticulate.rig.face import JAW_OPEN_ANGLE
from gesticulate.rig.mannequin_internals import hand_mean
from gesticulate.rig.metadata import MANNEQUIN, RigMetadata
from gesticulate.rig.pose import compose, decompose, forward_kinematics, joint_positions, rest_pose, to_axis_angle
from gesticulate.rig.skeleton import JOINT_NAMES, POSED_JOINTS, posed_joint_index

FRAMES = 90


def _turning_body(frames: int = FRAMES) -> np.ndarray:
    """Random joint rotations, the root turning steadily through two whole turns (exactly 90 degrees at
    frame 11), a shoulder through 90 degrees about x (the gimbal angle of Z-X-Y) to 180; moving through space."""
    rng = np.random.default_rng(0)
    orientation = Rotation.from_euler("y", np.arange(frames)[:, None] * 90 / 11, degrees=True).as_matrix()
    joints = Rotation.from_rotvec(rng.normal(0, 0.3, (frames * len(POSED_JOINTS), 3))).as_matrix()
    joints = joints.reshape(frames, len(POSED_JOINTS), 3, 3)
    joints[:, posed_joint_index("L_Shoulder")] = Rotation.from_euler("x", np.linspace(0, 180, frames)[:, None],
                                                                      degrees=True).as_matrix()
    translation = np.stack([np.linspace(0, 1, frames), np.full(frames, 0.1), np.linspace(0, -2, frames)], 1)
    return compose(translation, orientation, joints)


@pytest.fixture(scope="module")
def motion() -> Motion:
    rng = np.random.default_rng(1)
    face = rng.uniform(0, 1, (2, FRAMES, len(ARKIT_BLENDSHAPES))).astype(np.float32)
    body = np.stack([_turning_body(), rest_pose(FRAMES)])
    return Motion(face=face, body=body, fps=30, rig=MANNEQUIN)


def _bvh_positions(path: Path) -> np.ndarray:
    import pybvh

    bvh = pybvh.read_bvh_file(path, warn_on_world_up_disagreement=False)
    names = [node.name for node in bvh.nodes]
    return pybvh.frames_to_node_positions(bvh)[:, [names.index(n) for n in JOINT_NAMES]]


def test_bvh_read_back_by_pybvh_gives_the_rigs_joint_positions(motion: Motion, tmp_path: Path) -> None:
    pytest.importorskip("pybvh")
    [path] = motion.export(tmp_path / "talk.bvh", take=0)
    error = np.linalg.norm(_bvh_positions(path) - joint_positions(motion.body[0]), axis=-1)
    assert error.max() < 1e-3  # metres: 1 mm, the turn, the gimbal angle and the fingers included
    [cm] = motion.export(tmp_path / "talk_cm.bvh", take=0, scale=100)
    assert np.abs(_bvh_positions(cm) / 100 - _bvh_positions(path)).max() < 1e-4


def test_bvh_angles_do_not_jump(motion: Motion, tmp_path: Path) -> None:
    [path] = motion.export(tmp_path / "talk.bvh", take=0)
    text = path.read_text()
    header, values = text.split("MOTION\n")
    assert header.count("CHANNELS 3 Zrotation Xrotation Yrotation") == len(JOINT_NAMES) - 1
    assert "CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation" in header
    frames = np.array([[float(v) for v in line.split()] for line in values.splitlines()[2:]])
    assert frames.shape == (FRAMES, 3 + 3 * len(JOINT_NAMES))
    channels = {name: frames[:, 6 + 3 * i:9 + 3 * i] for i, name in enumerate(_bvh_order(header))}
    root, shoulder = frames[:, 3:6], channels["L_Shoulder"]
    # the smooth turns stay smooth: no wrap at 180 degrees, no switch to the other Euler triple at the gimbal angle
    assert np.abs(np.diff(root, axis=0)).max() < 9 and np.abs(np.diff(shoulder, axis=0)).max() < 3
    assert abs(root[-1, 2] - (FRAMES - 1) * 90 / 11) < 1e-3  # Y: the yaw, unwrapped past two turns
    assert abs(shoulder[-1, 1] - 180) < 1e-3  # X, through the gimbal angle


def _bvh_order(header: str) -> list[str]:
    """Joint names in the order of their channels, the root left out."""
    return [line.split()[1] for line in header.splitlines() if line.strip().startswith("JOINT")]


def test_every_take_gets_its_own_file(motion: Motion, tmp_path: Path) -> None:
    paths = export_motion(motion, tmp_path / "talk.bvh")
    assert [p.name for p in paths] == ["talk.take0.bvh", "talk.take1.bvh"]
    paths = export_motion(motion, tmp_path / "talk.smplx.npz")
    assert [p.name for p in paths] == ["talk.take0.smplx.npz", "talk.take1.smplx.npz"]


def test_livelink_csv_maps_shapes_by_name(tmp_path: Path) -> None:
    face = np.zeros((4, len(ARKIT_BLENDSHAPES)), np.float32)
    face[1, blendshape_index("jawLeft")] = 1.0
    face[2, blendshape_index("mouthRight")] = 0.5
    joints = np.broadcast_to(np.eye(3), (4, len(POSED_JOINTS), 3, 3)).copy()
    joints[3, posed_joint_index("Head")] = Rotation.from_rotvec([0, 0.3, 0]).as_matrix()
    body = compose(np.zeros((4, 3)), Rotation.from_euler("y", [[0], [0], [0], [np.pi / 2]]).as_matrix(), joints)
    m = Motion(face=face[None], body=body[None], fps=30, rig=MANNEQUIN)
    [path] = m.export(tmp_path / "face.csv")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    assert tuple(rows[0]) == HEADER and len(HEADER) == 2 + 61 and len(APPLE_ORDER) == 52
    table = [dict(zip(rows[0], r, strict=True)) for r in rows[1:]]
    assert [r["Timecode"] for r in table] == ["00:00:00:00.000", "00:00:00:01.000", "00:00:00:02.000",
                                              "00:00:00:03.000"]
    assert all(r["BlendShapeCount"] == "61" for r in table)
    assert float(table[1]["JawLeft"]) == 1.0 and float(table[1]["JawRight"]) == 0.0
    assert float(table[2]["MouthRight"]) == 0.5 and float(table[2]["MouthLeft"]) == 0.0
    # the head turn relative to the body, not the body's own 90-degree turn
    assert abs(float(table[3]["HeadYaw"]) - 0.3) < 1e-5 and abs(float(table[0]["HeadYaw"])) < 1e-6


def test_smplx_parameters_rebuild_the_pose(motion: Motion, tmp_path: Path) -> None:
    [path] = motion.export(tmp_path / "talk.smplx.npz", take=0)
    with np.load(path, allow_pickle=False) as data:
        smplx = {k: data[k] for k in data.files}
    assert smplx["poses"].shape == (FRAMES, 165) and smplx["trans"].shape == (FRAMES, 3)
    assert str(smplx["gender"]) == "neutral" and float(smplx["mocap_frame_rate"]) == 30.0
    body, face = motion.take(0)
    params = to_axis_angle(body)
    poses = smplx["poses"]
    np.testing.assert_allclose(poses[:, :3], params["global_rotation"], atol=1e-5)
    np.testing.assert_allclose(poses[:, 3:66], params["body_pose"].reshape(FRAMES, 63), atol=1e-5)
    np.testing.assert_allclose(poses[:, 75:], (params["hand_pose"] + hand_mean()).reshape(FRAMES, 90), atol=1e-5)
    np.testing.assert_allclose(poses[:, 66], JAW_OPEN_ANGLE * face[:, blendshape_index("jawOpen")], atol=1e-5)
    rest_pelvis = forward_kinematics(rest_pose())[0, :3, 3]
    np.testing.assert_allclose(smplx["trans"] + rest_pelvis, joint_positions(body)[:, 0], atol=1e-5)


def test_bad_exports_are_refused_clearly(motion: Motion, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("GESTICULATE_BLENDER_PYTHON", str(tmp_path / "no-blender"))
    with pytest.raises(ExportError, match="FBX export needs Blender's Python module: bash scripts/setup_blender.sh"):
        motion.export(tmp_path / "x.fbx", take=0)
    with pytest.raises(ExportError, match="unknown export format 'obj'; formats are glb, usd, usdz, bvh, csv, fbx, smplx"):
        motion.export(tmp_path / "x.obj", format="obj")
    with pytest.raises(ExportError, match="say which format"):
        motion.export(tmp_path / "x.dat")
    with pytest.raises(ExportError, match="take 5 does not exist: the motion has 2"):
        motion.export(tmp_path / "x.bvh", take=5)
    other = RigMetadata(name="official", fps=30, body_dim=104, face_dim=256, body_layout="", posed_joints=[],
                        face_names=[])
    with pytest.raises(ExportError, match="exports need gesticulate's rig"):
        Motion(face=np.zeros((1, 3, 256)), body=np.zeros((1, 3, 104)), fps=30, rig=other).export(tmp_path / "o.bvh")
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(ExportError, match="cannot write it"):
        motion.export(blocker / "x.bvh", take=0)
    assert not list(tmp_path.glob("x.*"))


def test_cli_export(motion: Motion, tmp_path: Path) -> None:
    from gesticulate.cli import app

    npz = motion.save(tmp_path / "talk.npz")
    runner = CliRunner()
    for name in set(FORMATS) - {"fbx"}:  # fbx needs Blender: test_blender_imports_every_export
        out = tmp_path / f"one{FORMATS[name].suffix}"
        result = runner.invoke(app, ["export", str(npz), "--format", name, "--take", "1", "--out", str(out)])
        assert result.exit_code == 0, result.output
        assert out.stat().st_size > 0
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"not a zip")
    for args, message in [([str(bad), "--out", str(tmp_path / "b.bvh")], "not a readable motion file"),
                          ([str(npz), "--out", str(tmp_path / "b.bvh"), "--take", "7"], "take 7 does not exist"),
                          ([str(npz), "--out", str(tmp_path / "b.dat")], "say which format")]:
        result = runner.invoke(app, ["export", *args])
        assert result.exit_code == 2 and message in result.output and "Traceback" not in result.output, result.output


# --- glTF, read by the Khronos validator and three.js (node, tests/js) -----------------------------------------

JS = Path(__file__).parent / "js"


def _read_glb(path: Path, seconds: list[float], tmp_path: Path) -> dict:
    import json
    import os
    import shutil
    import subprocess

    if shutil.which("node") is None or not (JS / "node_modules" / "three").is_dir():
        if os.environ.get("GESTICULATE_REQUIRE_JS"):
            pytest.fail("node or tests/js/node_modules is missing (scripts/test.sh installs them with npm)")
        pytest.skip("needs node and `npm install --prefix tests/js` (scripts/test.sh does it)")
    out = tmp_path / "read.json"
    subprocess.run(["node", str(JS / "read_glb.mjs"), str(path), str(out), *map(str, seconds)], check=True,
                   timeout=120)
    return json.loads(out.read_text())


def test_glb_is_valid_and_three_js_poses_it_as_the_renderer_does(tmp_path: Path) -> None:
    from gesticulate.render.avatar import MannequinAvatar
    from gesticulate.rig.avatar import body_vertex_ids

    rng = np.random.default_rng(3)
    face = rng.uniform(0, 1, (FRAMES, len(ARKIT_BLENDSHAPES))).astype(np.float32)
    face[40, blendshape_index("jawOpen")], face[40, blendshape_index("mouthClose")] = 1.0, 0.0  # the widest jaw
    face[50, blendshape_index("eyeBlinkLeft")] = 1.0
    body = _turning_body()
    motion = Motion(face=face[None], body=body[None], fps=30, rig=MANNEQUIN)
    [path] = motion.export(tmp_path / "talk.glb")
    frames = [0, 11, 40, 50, FRAMES - 1]
    read = _read_glb(path, [k / 30 for k in frames], tmp_path)
    assert read["validator"]["errors"] == 0 and read["validator"]["warnings"] == 0, read["validator"]["messages"]
    targets = read["morphTargets"]["head"]
    assert all(name in targets for name in ARKIT_BLENDSHAPES)
    assert abs(read["duration"] - (FRAMES - 1) / 30) < 1e-6
    avatar, ids = MannequinAvatar(head_detail="full"), body_vertex_ids()
    for k, frame in zip(frames, read["frames"], strict=True):
        ours_body, ours_head = avatar.meshes(body[k], face[k])
        theirs = {name: np.asarray(m["vertices"]).reshape(-1, 3) for name, m in frame["meshes"].items()}
        assert np.linalg.norm(theirs["body"] - ours_body.vertices[ids], axis=1).max() < 2e-3  # metres: 2 mm
        assert np.linalg.norm(theirs["head"] - ours_head.vertices, axis=1).max() < 2e-3
        weights = frame["meshes"]["head"]["weights"]
        for name in ("jawOpen", "mouthSmileLeft", "browInnerUp"):
            assert abs(weights[targets[name]] - face[k, blendshape_index(name)]) < 1e-6
        pelvis = Rotation.from_quat(frame["bones"]["Pelvis"]).as_matrix()
        assert np.abs(pelvis - decompose(body[k])[1]).max() < 1e-5


def test_usd_is_valid_and_usdskel_poses_it_as_the_renderer_does(tmp_path: Path) -> None:
    pytest.importorskip("pxr")
    from pxr import Usd, UsdGeom, UsdSkel, UsdValidation

    from gesticulate.render.avatar import MannequinAvatar
    from gesticulate.rig.avatar import body_vertex_ids

    rng = np.random.default_rng(4)
    face = rng.uniform(0, 1, (30, len(ARKIT_BLENDSHAPES))).astype(np.float32)
    body = _turning_body(30)
    motion = Motion(face=face[None], body=body[None], fps=30, rig=MANNEQUIN)
    [usdz] = motion.export(tmp_path / "talk.usdz")
    [usd] = motion.export(tmp_path / "talk.usd")
    avatar, ids = MannequinAvatar(head_detail="full"), body_vertex_ids()
    for path in (usdz, usd):
        stage = Usd.Stage.Open(str(path))
        validators = UsdValidation.ValidationRegistry().GetOrLoadAllValidators()
        assert [e.GetMessage() for e in UsdValidation.ValidationContext(validators).Validate(stage)] == []
        assert stage.GetTimeCodesPerSecond() == 30 and stage.GetEndTimeCode() == 29
    stage = Usd.Stage.Open(str(usd))
    skeleton = UsdSkel.Skeleton(stage.GetPrimAtPath("/Avatar/Skeleton"))
    assert [p.split("/")[-1] for p in skeleton.GetJointsAttr().Get()][:len(JOINT_NAMES)] == list(JOINT_NAMES)
    assert set(ARKIT_BLENDSHAPES) <= set(UsdSkel.BindingAPI(stage.GetPrimAtPath("/Avatar/head")).GetBlendShapesAttr().Get())
    assert UsdSkel.BakeSkinning(stage.Traverse())  # UsdSkel's own skinning and blend shapes, into the points
    for k in (0, 11, 29):
        ours_body, ours_head = avatar.meshes(body[k], face[k])
        baked = {n: np.asarray(UsdGeom.Mesh(stage.GetPrimAtPath(f"/Avatar/{n}")).GetPointsAttr().Get(k))
                 for n in ("body", "head")}
        assert np.linalg.norm(baked["body"] - ours_body.vertices[ids], axis=1).max() < 2e-3
        assert np.linalg.norm(baked["head"] - ours_head.vertices, axis=1).max() < 2e-3


@pytest.mark.slow
def test_blender_imports_every_export(motion: Motion, tmp_path: Path) -> None:
    """Blender (PyPI bpy, scripts/setup_blender.sh) imports the glb, BVH, USD and FBX and finds the animation."""
    import json
    import os

    from gesticulate.export.fbx import blender_python, run_blender

    if blender_python() is None:
        if os.environ.get("GESTICULATE_REQUIRE_BLENDER"):
            pytest.fail("no Blender Python module: bash scripts/setup_blender.sh")
        pytest.skip("needs Blender's Python module: bash scripts/setup_blender.sh")
    for name in ("glb", "bvh", "usd", "fbx"):
        [path] = motion.export(tmp_path / f"talk{FORMATS[name].suffix}", take=0)
        report = tmp_path / f"{name}.json"
        run_blender("inspect", str(path), str(report), "30")
        found = json.loads(report.read_text())
        assert found["fps"] == 30
        assert set(JOINT_NAMES) <= set(found["bones"]), name
        keys = max(a["keyframes"] for a in found["actions"].values())
        assert keys >= FRAMES * len(JOINT_NAMES), (name, found["actions"])  # a key a frame for every joint at least
        if name != "bvh":
            assert {"mouthSmileLeft", "browInnerUp", "jawLeft"} <= set(found["shape_keys"]), name
        else:  # Blender's own BVH importer puts every joint where the rig does
            heads = np.array([found["bone_heads"][n] for n in JOINT_NAMES])
            assert np.linalg.norm(heads - joint_positions(motion.body[0][11]), axis=1).max() < 1e-3  # the 90-degree turn
