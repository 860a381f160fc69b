"""Render a saved .blend in a fresh Blender without Shading Lab and with Python auto-run off:

    render_file.py -- FILE.blend OUTPUT_PATH [FRAME]
"""

import sys

import bpy

blend, output = sys.argv[sys.argv.index("--") + 1:][:2]
bpy.ops.wm.open_mainfile(filepath=blend, load_ui=False, use_scripts=False)
scene = bpy.context.scene
assert not any(name.endswith("shading_lab") for name in bpy.context.preferences.addons.keys()), \
    "this process must not have the add-on"
scene.render.filepath = output
bpy.ops.render.render(write_still=True)
