"""What free light slots cost Cycles: the same scene and code, its lights group rebuilt with
and without free slots, rendered alternately in one process (so machine load hits both alike).

    .venv/bin/python dev/free_slot_cost_probe.py -- COUNT FREE REPEATS [EEVEE]

Bench 2's scene with COUNT lights, with bench 1's render settings (bench/common.py: Cycles
CPU, 512x512, 16 samples) or, with EEVEE, bench 9's (32x32, one TAA sample; the warm-up
round compiles both shaders, which EEVEE then finds in its pass cache). Prints one line
"PROBE{json}": median process CPU seconds of an F12 render with 0 and with FREE free slots.
"""

import json
import pathlib
import statistics
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))
import common  # noqa: E402

bpy = common.bpy


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    count, free, repeats = (int(arg) for arg in args[:3])
    engine = args[3] if len(args) > 3 else "CYCLES"
    api = common.load_extension()
    package = common.PACKAGE
    sys.modules[f"{package}.addon.ui.handlers"].unregister()  # the probe chooses the slots
    builder = sys.modules[f"{package}.node_groups.builder"]
    bp_spec = sys.modules[f"{package}.node_groups.blinn_phong"]
    if engine == "EEVEE":
        scene = common.eevee_lights_scene("blinn_phong", count, 32)
        lights = [obj for obj in scene.objects if obj.type == "LIGHT"]
    else:
        scene = common.empty_scene()
        common.render_settings(scene)
        objects = common.add_scene_geometry(scene)
        lights = common.add_many_lights(scene, count)
        common.assign(objects, api.blinn_phong_material("Blinn-Phong", scene=scene))
    tree = scene["shading_lab_group_scene_lights"]
    cpu = {0: [], free: []}
    for repeat in range(repeats + 1):
        for slots in ((0, free) if repeat % 2 == 0 else (free, 0)):
            builder.build(bp_spec.LIGHTS, tree, light_objects=list(lights) + [None] * slots)
            common.time_render(scene)
            if repeat:  # the first round warms up
                cpu[slots].append(common.LAST_CPU_SECONDS[0])
    print("PROBE" + json.dumps({"engine": engine, "lights": count, "free_slots": free, "blender": bpy.app.version_string,
                                "cpu_median": {str(k): statistics.median(v) for k, v in cpu.items()},
                                "cpu": {str(k): v for k, v in cpu.items()}}), flush=True)


main()
