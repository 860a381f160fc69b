"""Run in a fresh process by bench_light_counts.py; prints one JSON line "PROBE{...}".

    light_counts_probe.py -- blinn_phong|principled COUNT CHECKOUT

Bench 9's EEVEE scene (bench/common.eevee_lights_scene: bench 2's scene with COUNT lights,
48x48, one TAA sample) with the extension loaded from CHECKOUT (this one, or an older
release's, to measure before and after), rendered once (EEVEE compiles its shaders) and then
STEADY_RENDERS times with nothing changed. Run with MESA_SHADER_CACHE_DISABLE=true and
MESA_SHADER_DUMP_PATH set to an empty folder: Mesa writes each GLSL source it is handed there
(one file per distinct source), so the files written during a render are its shader compiles.
"""

import json
import os
import pathlib
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402
import extension_loader  # noqa: E402  (dev/, on the path through common)

STEADY_RENDERS = 3
SIZE = 48


def main():
    which, count, checkout = sys.argv[sys.argv.index("--") + 1:][:3]
    extension_loader.ROOT = pathlib.Path(checkout).resolve()
    dump = pathlib.Path(os.environ["MESA_SHADER_DUMP_PATH"])
    scene = common.eevee_lights_scene(which, int(count), SIZE)
    steps = []
    for step in ["first"] + ["steady"] * STEADY_RENDERS:
        start = time.time()
        common.time_render(scene)
        sources = sum(1 for path in dump.iterdir() if path.stat().st_mtime >= start - 0.01)
        steps.append({"step": step, "cpu_seconds": common.LAST_CPU_SECONDS[0], "glsl_sources": sources})
    tree = scene.get("shading_lab_group_scene_lights")
    print("PROBE" + json.dumps({
        "which": which, "lights": int(count), "checkout": str(extension_loader.ROOT),
        "blender": common.bpy.app.version_string, "steps": steps,
        "light_nodes": None if tree is None else sum(node.bl_idname == "ShaderNodeGroup" for node in tree.nodes),
    }), flush=True)


main()
