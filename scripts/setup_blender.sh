#!/usr/bin/env bash
# Blender as a Python module (PyPI bpy) in its own virtual environment, .venv-blender/, for the FBX export and
# the Blender checks of the exports (bpy pins its own numpy, so it cannot share .venv/). About 400 MB.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x .venv-blender/bin/python ] || ! .venv-blender/bin/python -c "import bpy" 2>/dev/null; then
    python3 -m venv .venv-blender
    .venv-blender/bin/python -m pip install -q --upgrade pip
    .venv-blender/bin/python -m pip install -q "bpy>=4.2"
fi
.venv-blender/bin/python -c "import bpy; print('bpy', bpy.app.version_string)"
