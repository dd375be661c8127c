"""Run by Blender's Python (PyPI `bpy`, in its own virtual environment), never imported by gesticulate.

    python blender_script.py fbx IN.glb OUT.fbx FPS      # the glb as FBX, through Blender's importer and exporter
    python blender_script.py inspect FILE OUT.json FPS   # import a glb, fbx, bvh or usd and say what Blender found
    python blender_script.py still IN.glb OUT.png FRAME EYE_X EYE_Y EYE_Z TARGET_X TARGET_Y TARGET_Z FOV_Y SIZE
                                                         # Cycles renders a frame from our renderer's camera

It imports nothing of gesticulate (that environment has only bpy), so it can run from any checkout.
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import bpy
from mathutils import Vector

IMPORTERS = {
    ".glb": lambda path: bpy.ops.import_scene.gltf(filepath=path),
    ".fbx": lambda path: bpy.ops.import_scene.fbx(filepath=path),
    ".bvh": lambda path: bpy.ops.import_anim.bvh(filepath=path, update_scene_fps=True, update_scene_duration=True),
    ".usd": lambda path: bpy.ops.wm.usd_import(filepath=path),
    ".usdz": lambda path: bpy.ops.wm.usd_import(filepath=path),
}


def _import(path: str, fps: str) -> None:
    """Into an empty scene at the motion's frame rate (glTF stores seconds: the importer places keys by it)."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.context.scene.render.fps = int(fps)
    IMPORTERS[Path(path).suffix.lower()](path)


def to_fbx(source: str, target: str, fps: str) -> None:
    _import(source, fps)
    bpy.ops.export_scene.fbx(filepath=target, add_leaf_bones=False, bake_anim=True, bake_anim_use_all_actions=False,
                             bake_anim_use_nla_strips=False, bake_anim_simplify_factor=0.0, use_mesh_modifiers=False)


def inspect(source: str, report: str, fps: str) -> None:
    _import(source, fps)
    objects = list(bpy.data.objects)
    shape_keys = sorted({block.name for key in bpy.data.shape_keys for block in key.key_blocks})
    actions = {}
    for action in bpy.data.actions:
        curves = _fcurves(action)
        actions[action.name] = {"fcurves": len(curves), "keyframes": sum(len(c.keyframe_points) for c in curves),
                                "frame_range": list(action.frame_range)}
    armature = next((o for o in objects if o.type == "ARMATURE"), None)
    heads = {}
    if armature is not None:  # where each bone starts at frame 12 (a BVH's 12th: Blender counts from 1), y up
        bpy.context.scene.frame_set(12)
        for bone in armature.pose.bones:
            x, y, z = armature.matrix_world @ bone.head
            heads[bone.name] = [x, z, -y]
    Path(report).write_text(json.dumps({
        "bone_heads": heads,
        "objects": {o.name: o.type for o in objects}, "shape_keys": shape_keys, "actions": actions,
        "bones": [b.name for b in armature.data.bones] if armature else [],
        "fps": bpy.context.scene.render.fps,
    }))


def still(source: str, image: str, frame: str, *camera: str) -> None:
    _import(source, "30")
    eye, target = [float(v) for v in camera[0:3]], [float(v) for v in camera[3:6]]
    fov, size = float(camera[6]), int(camera[7])
    scene = bpy.context.scene
    scene.frame_set(int(frame))
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    cam.data.sensor_fit, cam.data.angle = "VERTICAL", math.radians(fov)
    # the files are y up; Blender's importers turn them z up: (x, y, z) -> (x, -z, y)
    to_blender = lambda v: Vector((v[0], -v[2], v[1]))  # noqa: E731
    cam.location = to_blender(eye)
    cam.rotation_euler = (to_blender(target) - to_blender(eye)).to_track_quat("-Z", "Y").to_euler()
    scene.camera = cam
    sun = bpy.data.objects.new("sun", bpy.data.lights.new("sun", "SUN"))  # from above the camera, as ours
    sun.data.energy = 3.0
    sun.rotation_euler = (to_blender(target) - to_blender(eye) + Vector((0, 0, -0.6))).to_track_quat("-Z", "Y").to_euler()
    scene.collection.objects.link(sun)
    world = bpy.data.worlds.new("world")
    world.color = (0.45, 0.46, 0.5)
    scene.world = world
    for obj in scene.objects:  # vertex colours as the base colour
        for slot in getattr(obj, "material_slots", []):
            _use_vertex_colors(slot.material)
    scene.render.engine, scene.cycles.samples, scene.cycles.device = "CYCLES", 32, "CPU"
    scene.render.resolution_x = scene.render.resolution_y = size
    scene.render.filepath = image
    bpy.ops.render.render(write_still=True)


def _use_vertex_colors(material) -> None:
    if material is None or not material.use_nodes:
        return
    nodes = material.node_tree.nodes
    shader = next((n for n in nodes if n.type == "BSDF_PRINCIPLED"), None)
    if shader is None or shader.inputs["Base Color"].is_linked:
        return
    links = material.node_tree.links
    links.new(nodes.new("ShaderNodeVertexColor").outputs["Color"], shader.inputs["Base Color"])
    # our renderer culls back faces; Cycles draws both sides unless the back is made transparent
    output = next(n for n in nodes if n.type == "OUTPUT_MATERIAL")
    mix = nodes.new("ShaderNodeMixShader")
    links.new(nodes.new("ShaderNodeNewGeometry").outputs["Backfacing"], mix.inputs["Fac"])
    links.new(shader.outputs["BSDF"], mix.inputs[1])
    links.new(nodes.new("ShaderNodeBsdfTransparent").outputs["BSDF"], mix.inputs[2])
    links.new(mix.outputs["Shader"], output.inputs["Surface"])


def _fcurves(action) -> list:
    """An action's F-curves: Blender 4.4+ keeps them in layers of slots, older ones on the action."""
    if hasattr(action, "layers") and len(action.layers):
        return [c for layer in action.layers for strip in layer.strips for bag in strip.channelbags
                for c in bag.fcurves]
    return list(action.fcurves)


if __name__ == "__main__":
    mode, *args = sys.argv[1:]
    {"fbx": to_fbx, "inspect": inspect, "still": still}[mode](*args)
