"""Render a saved .blend in a fresh Blender without Shading Lab and with Python auto-run off,
as a render farm would, after what a farm script or job might change:

    render_file.py -- FILE.blend OUTPUT_PATH [STEP...]

The steps run in order, right after the file opens; OUTPUT_PATH is rendered after the last:
    --frame N                       scene.frame_set(N)
    --place OBJECT X Y Z RX RY RZ   the object's location and Euler rotation (radians)
    --add-light TYPE X Y Z          a new light of that type (POINT, SUN, SPOT, AREA) linked to the scene
    --render PATH                   a render of the state so far
"""

import sys

import bpy

arguments = sys.argv[sys.argv.index("--") + 1:]
blend, output, steps = arguments[0], arguments[1], arguments[2:]
bpy.ops.wm.open_mainfile(filepath=blend, load_ui=False, use_scripts=False)
scene = bpy.context.scene
assert not any(name.endswith("shading_lab") for name in bpy.context.preferences.addons.keys()), \
    "this process must not have the add-on"


def render(path):
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)


while steps:
    step = steps.pop(0)
    if step == "--frame":
        scene.frame_set(int(steps.pop(0)))
    elif step == "--place":
        obj = bpy.data.objects[steps.pop(0)]
        values = [float(steps.pop(0)) for _ in range(6)]
        obj.location, obj.rotation_euler = values[:3], values[3:]
    elif step == "--add-light":
        kind = steps.pop(0)
        added = bpy.data.objects.new(f"Farm {kind}", bpy.data.lights.new(f"Farm {kind}", kind))
        added.location = [float(steps.pop(0)) for _ in range(3)]
        scene.collection.objects.link(added)
    elif step == "--render":
        render(steps.pop(0))
    else:
        sys.exit(f"render_file.py: unknown step {step!r}")
render(output)
