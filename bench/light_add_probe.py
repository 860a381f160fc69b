"""Run in a fresh process by bench_light_add.py; prints one JSON line "PROBE{...}".

    light_add_probe.py -- blinn_phong|principled COUNT

The benchmark scene of bench 2 with COUNT lights and the named material on every object,
rendered in EEVEE (48x48, one TAA sample): the first render (shader compilation), two
steady renders, then a point light is added and the scene rendered twice more. Run it with
MESA_SHADER_CACHE_DISABLE=true so that a recompile is a real one.
"""

import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

SIZE = 48


def light_nodes(scene):
    """The LIGHT group nodes of the scene's lights group, or None (Principled)."""
    tree = scene.get("shading_lab_group_scene_lights")
    if tree is None:
        return None
    return sum(node.bl_idname == "ShaderNodeGroup" for node in tree.nodes)


def main():
    which, count = sys.argv[sys.argv.index("--") + 1], int(sys.argv[sys.argv.index("--") + 2])
    scene = common.eevee_lights_scene(which, count, SIZE)
    times, cpu = {}, {}

    def render(key):
        times[key] = common.time_render(scene)
        cpu[key] = common.LAST_CPU_SECONDS[0]

    for key in ("first", "steady", "steady_again"):
        render(key)
    nodes_before = light_nodes(scene)
    data = common.bpy.data.lights.new("Added Light", "POINT")
    data.energy = 100.0
    added = common.bpy.data.objects.new("Added Light", data)
    added.location = (1.5, -2.0, 3.0)
    scene.collection.objects.link(added)
    render("after_add")
    render("steady_after_add")
    report = {"which": which, "lights": count, "blender": common.bpy.app.version_string, "seconds": times,
              "cpu_seconds": cpu,
              "light_nodes": [nodes_before, light_nodes(scene)]}
    print("PROBE" + json.dumps(report), flush=True)


main()
