"""Run by Blender's Python (PyPI `bpy`, in its own virtual environment), never imported by gesticulate.

    python blender_script.py fbx IN.glb OUT.fbx FPS      # the glb as FBX, through Blender's importer and exporter
    python blender_script.py inspect FILE OUT.json FPS   # import a glb, fbx, bvh or usd and say what Blender found

It imports nothing of gesticulate (that environment has only bpy), so it can run from any checkout.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import bpy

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
    Path(report).write_text(json.dumps({
        "objects": {o.name: o.type for o in objects}, "shape_keys": shape_keys, "actions": actions,
        "bones": [b.name for b in armature.data.bones] if armature else [],
        "fps": bpy.context.scene.render.fps,
    }))


def _fcurves(action) -> list:
    """An action's F-curves: Blender 4.4+ keeps them in layers of slots, older ones on the action."""
    if hasattr(action, "layers") and len(action.layers):
        return [c for layer in action.layers for strip in layer.strips for bag in strip.channelbags
                for c in bag.fcurves]
    return list(action.fcurves)


if __name__ == "__main__":
    mode, *args = sys.argv[1:]
    {"fbx": to_fbx, "inspect": inspect}[mode](*args)
