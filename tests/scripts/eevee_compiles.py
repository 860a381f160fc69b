"""Run in a fresh Blender process by tests/test_live_lights.py: which lights edits make EEVEE
compile a shader. Mesa writes each GLSL source it is handed to MESA_SHADER_DUMP_PATH (a file
named by the source's hash), so the files written during a render are what it compiled.

    eevee_compiles.py -- OUT_DIR

A Blinn-Phong sphere and plane under a ring of 4 lights (8 light slots), rendered in EEVEE at
16x16; after each step below, one render. Writes OUT_DIR/report.json: {step: sources}.
"""

import json
import os
import pathlib
import sys
import time

import bpy

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import eevee_render  # noqa: E402  (puts tests/ and dev/ on the path; loads the extension, EEVEE settings)
import helpers  # noqa: E402

RING = 4


def compiled_during(render, dump: pathlib.Path) -> int:
    before = {path.name: path.stat().st_mtime_ns for path in dump.iterdir()}
    time.sleep(0.05)  # a file rewritten in the same tick would keep its mtime
    render()
    return sum(1 for path in dump.iterdir() if before.get(path.name) != path.stat().st_mtime_ns)


def main(out_dir: pathlib.Path):
    dump = pathlib.Path(os.environ["MESA_SHADER_DUMP_PATH"])
    api, engine = eevee_render.load_extension()
    scene = eevee_render.fresh_scene()
    helpers.stage(scene)
    helpers.make(api, scene)
    helpers.add_light_ring(api, scene, RING)
    eevee_render.exact_eevee(scene, engine)
    scene.render.resolution_x = scene.render.resolution_y = 16

    def render():
        assert bpy.ops.render.render(write_still=False, scene=scene.name) == {"FINISHED"}

    def add_point(name):
        return helpers.add_light(scene, "POINT", name=name, location=(1.0, -2.0, 3.0))

    report = {"first render": compiled_during(render, dump), "steady render": compiled_during(render, dump)}
    added = add_point("Added")
    report["point light added"] = compiled_during(render, dump)
    added.location = (-1.5, 0.5, 2.0)
    added.data.energy *= 2.0
    added.data.color = (1.0, 0.5, 0.25)
    report["light moved, power and color changed"] = compiled_during(render, dump)
    bpy.data.objects.remove(added)
    report["point light deleted"] = compiled_during(render, dump)
    for index in range(2 * RING - RING):  # the last takes the last free slot: the group grows
        add_point(f"Fill {index}")
    report["last free slot taken"] = compiled_during(render, dump)
    report["slots"] = sum(node.bl_idname == "ShaderNodeGroup"
                          for node in scene["shading_lab_group_scene_lights"].nodes)
    report["blender"] = bpy.app.version_string
    (out_dir / "report.json").write_text(json.dumps(report, indent=1))


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[sys.argv.index("--") + 1]))
