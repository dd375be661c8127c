"""USD (.usd / .usdc / .usda) and USDZ: the avatar (`export.rigged`) as UsdSkel with the motion.

/Avatar is a SkelRoot holding the Skeleton (the rig's 54 joints and the head's, bind and rest
transforms), its SkelAnimation (every joint's translation and rotation, the blend shape weights,
at the motion's 30 time codes per second), and the body and head meshes bound to the skeleton, the
head's ARKit and eyelid shapes as sparse BlendShapes. y is up, metres. USDZ packages the binary
layer (`UsdUtils.CreateNewUsdzPackage`).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
from pxr import Gf, Sdf, Usd, UsdGeom, UsdShade, UsdSkel, UsdUtils, Vt

from gesticulate.export import rigged
from gesticulate.io import atomic_write


def _joint_paths() -> list[str]:
    parents = rigged.joint_parents()
    paths: list[str] = []
    for j, name in enumerate(rigged.JOINTS):  # parents come before their children
        paths.append(name if parents[j] < 0 else f"{paths[parents[j]]}/{name}")
    return paths


def _matrices(m: np.ndarray) -> Vt.Matrix4dArray:
    """(J, 4, 4) column-vector transforms -> USD's row-vector matrices."""
    return Vt.Matrix4dArray.FromNumpy(np.ascontiguousarray(np.asarray(m, np.float64).transpose(0, 2, 1)))


def _material(stage: Usd.Stage) -> UsdShade.Material:
    material = UsdShade.Material.Define(stage, "/Avatar/Looks/avatar")
    surface = UsdShade.Shader.Define(stage, "/Avatar/Looks/avatar/surface")
    surface.CreateIdAttr("UsdPreviewSurface")
    surface.CreateInput("roughness", Sdf.ValueTypeNames.Float).Set(rigged.ROUGHNESS)
    surface.CreateInput("metallic", Sdf.ValueTypeNames.Float).Set(0.0)
    color = UsdShade.Shader.Define(stage, "/Avatar/Looks/avatar/color")
    color.CreateIdAttr("UsdPrimvarReader_float3")
    color.CreateInput("varname", Sdf.ValueTypeNames.String).Set("displayColor")
    surface.CreateInput("diffuseColor", Sdf.ValueTypeNames.Color3f).ConnectToSource(
        color.CreateOutput("result", Sdf.ValueTypeNames.Float3))
    material.CreateSurfaceOutput().ConnectToSource(surface.ConnectableAPI(), "surface")
    return material


def _mesh(stage: Usd.Stage, mesh: rigged.SkinnedMesh, skeleton: UsdSkel.Skeleton,
          material: UsdShade.Material) -> UsdGeom.Mesh:
    prim = UsdGeom.Mesh.Define(stage, f"/Avatar/{mesh.name}")
    prim.CreatePointsAttr(Vt.Vec3fArray.FromNumpy(mesh.points))
    prim.CreateFaceVertexCountsAttr(Vt.IntArray.FromNumpy(np.full(len(mesh.faces), 3, np.int32)))
    prim.CreateFaceVertexIndicesAttr(Vt.IntArray.FromNumpy(mesh.faces.ravel()))
    prim.CreateNormalsAttr(Vt.Vec3fArray.FromNumpy(mesh.normals))
    prim.SetNormalsInterpolation(UsdGeom.Tokens.vertex)
    prim.CreateSubdivisionSchemeAttr(UsdGeom.Tokens.none)
    prim.CreateExtentAttr(Vt.Vec3fArray.FromNumpy(np.stack([mesh.points.min(0), mesh.points.max(0)])))
    UsdGeom.PrimvarsAPI(prim).CreatePrimvar("displayColor", Sdf.ValueTypeNames.Color3fArray,
                                            UsdGeom.Tokens.vertex).Set(Vt.Vec3fArray.FromNumpy(mesh.colors))
    binding = UsdSkel.BindingAPI.Apply(prim.GetPrim())
    binding.CreateJointIndicesPrimvar(False, 4).Set(Vt.IntArray.FromNumpy(mesh.joints.astype(np.int32).ravel()))
    binding.CreateJointWeightsPrimvar(False, 4).Set(Vt.FloatArray.FromNumpy(mesh.weights.ravel()))
    binding.CreateGeomBindTransformAttr(Gf.Matrix4d(1.0))
    binding.CreateSkeletonRel().SetTargets([skeleton.GetPath()])
    UsdShade.MaterialBindingAPI.Apply(prim.GetPrim()).Bind(material)
    if mesh.targets is not None:
        paths = []
        for name, offsets in zip(mesh.target_names, mesh.targets, strict=True):
            shape = UsdSkel.BlendShape.Define(stage, prim.GetPath().AppendChild(_token(name)))
            moved = np.flatnonzero(np.abs(offsets).max(-1) > 0).astype(np.int32)
            shape.CreateOffsetsAttr(Vt.Vec3fArray.FromNumpy(np.ascontiguousarray(offsets[moved])))
            shape.CreatePointIndicesAttr(Vt.IntArray.FromNumpy(moved))
            paths.append(shape.GetPath())
        binding.CreateBlendShapesAttr([_token(n) for n in mesh.target_names])
        binding.CreateBlendShapeTargetsRel().SetTargets(paths)
    return prim


def _token(name: str) -> str:
    """A target name as a USD identifier: lid_upper_left@-5 -> lid_upper_left_m5."""
    return name.replace("@-", "_m").replace("@", "_")


def build_stage(stage: Usd.Stage, face: np.ndarray, body: np.ndarray, fps: int) -> None:
    """Fill an empty stage with one take."""
    frames = len(body)
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.y)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    stage.SetTimeCodesPerSecond(fps)
    stage.SetStartTimeCode(0)
    stage.SetEndTimeCode(frames - 1)
    root = UsdSkel.Root.Define(stage, "/Avatar")
    stage.SetDefaultPrim(root.GetPrim())
    translations, rotations = rigged.local_transforms(face, body)
    paths = _joint_paths()
    skeleton = UsdSkel.Skeleton.Define(stage, "/Avatar/Skeleton")
    skeleton.CreateJointsAttr(paths)
    skeleton.CreateBindTransformsAttr(_matrices(rigged.bind_transforms()))
    rest = np.broadcast_to(np.eye(4), (len(paths), 4, 4)).copy()
    rest[:, :3, :3], rest[:, :3, 3] = rotations[0], translations[0]
    skeleton.CreateRestTransformsAttr(_matrices(rest))
    material = _material(stage)
    head = rigged.head_mesh()
    for mesh in (rigged.body_mesh(), head):
        _mesh(stage, mesh, skeleton, material)

    animation = UsdSkel.Animation.Define(stage, "/Avatar/Skeleton/Motion")
    animation.CreateJointsAttr(paths)
    animation.CreateBlendShapesAttr([_token(n) for n in head.target_names])
    animation.CreateScalesAttr().Set(Vt.Vec3hArray.FromNumpy(np.ones((len(paths), 3), np.float16)))
    moves, turns, weights = (animation.CreateTranslationsAttr(), animation.CreateRotationsAttr(),
                             animation.CreateBlendShapeWeightsAttr())
    quaternions = rigged.quaternions(rotations)  # xyzw: Vt.QuatfArray's memory layout too (imaginary, real)
    shape_weights = rigged.morph_weights(face)
    for k in range(frames):
        moves.Set(Vt.Vec3fArray.FromNumpy(translations[k].astype(np.float32)), k)
        turns.Set(Vt.QuatfArray.FromNumpy(np.ascontiguousarray(quaternions[k])), k)
        weights.Set(Vt.FloatArray.FromNumpy(shape_weights[k]), k)
    UsdSkel.BindingAPI.Apply(skeleton.GetPrim()).CreateAnimationSourceRel().SetTargets([animation.GetPath()])


def write_usd(face: np.ndarray, body: np.ndarray, path: str | Path, fps: int) -> Path:
    """.usd / .usdc (binary), .usda (text) or .usdz (a package of the binary layer)."""
    path = Path(path)
    suffix = path.suffix.lower()

    def write(tmp: Path) -> None:
        with tempfile.TemporaryDirectory() as folder:
            layer = Path(folder) / ("take.usda" if suffix == ".usda" else "take.usdc")
            stage = Usd.Stage.CreateNew(str(layer))
            build_stage(stage, face, body, fps)
            stage.GetRootLayer().Save()
            if suffix != ".usdz":
                tmp.write_bytes(layer.read_bytes())
            elif not UsdUtils.CreateNewUsdzPackage(Sdf.AssetPath(str(layer)), str(tmp)):
                raise OSError(f"usd-core could not package {path}")

    return atomic_write(path, write)
