"""Where the EEVEE cost of adding a light goes: one action, then renders, in a fresh process.

    .venv/bin/python dev/light_add_cost_probe.py -- MATERIAL COUNT ACTION [SIZE]

MATERIAL is blinn_phong or principled; ACTION one of ACTIONS below. The scene is bench 2's
(bench/common.py) with COUNT lights, EEVEE, one TAA sample, SIZE x SIZE (default 32). Three
renders, then the action, then two renders. Each render reports the process's CPU seconds
(itself and its children) and the number of distinct GLSL sources Mesa was handed during it
(files Mesa wrote to MESA_SHADER_DUMP_PATH, named by the source's SHA-1, counted by mtime):
that count is the number of shader stages compiled, independent of the machine's load.
Run with MESA_SHADER_CACHE_DISABLE=true. Prints one line "PROBE{json}".
"""

import json
import os
import pathlib
import resource
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))
import common  # noqa: E402

bpy = common.bpy


def cpu_seconds():
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def lights_tree(scene):
    return scene.get("shading_lab_group_scene_lights")


def add_light(scene, name="Added Light", light_type="POINT"):
    data = bpy.data.lights.new(name, light_type)
    data.energy = 100.0
    obj = bpy.data.objects.new(name, data)
    obj.location = (1.5, -2.0, 3.0)
    scene.collection.objects.link(obj)
    return obj


def disable_sync():
    sys.modules[f"{common.PACKAGE}.addon.ui.handlers"].unregister()


def first_light_node(scene):
    return next(n for n in lights_tree(scene).nodes if n.bl_idname == "ShaderNodeGroup")


def driver_of(tree, node, socket):
    path = f'nodes["{node.name}"].inputs[{list(node.inputs).index(node.inputs[socket])}].default_value'
    return next(fc for fc in tree.animation_data.drivers if fc.data_path == path)


ACTIONS = {}


def action(function):
    ACTIONS[function.__name__] = function
    return function


@action
def nothing(scene):
    """Control: render again."""


@action
def add(scene):
    """Add a point light; the add-on's handlers sync as usual."""
    add_light(scene)


@action
def add_sun(scene):
    """Add a sun light (its slot's type changes: one recompile expected)."""
    add_light(scene, light_type="SUN")


@action
def move_light(scene):
    """Move a light and change its power and colour, as a user does in the viewport."""
    light = next(obj for obj in scene.objects if obj.type == "LIGHT")
    light.location.x += 0.5
    light.data.energy *= 2.0
    light.data.color = (1.0, 0.5, 0.25)


@action
def delete_light(scene):
    """Delete a light (its slot becomes free)."""
    bpy.data.objects.remove(next(obj for obj in scene.objects if obj.type == "LIGHT"))


@action
def add_nosync(scene):
    """Add a point light with the add-on's handlers removed: the node graph stays the same."""
    disable_sync()
    add_light(scene)


@action
def socket_value(scene):
    """Change an undriven input value of a light node (a point's Spot Blend)."""
    disable_sync()
    node = next(n for n in lights_tree(scene).nodes
                if n.bl_idname == "ShaderNodeGroup" and n.get("shading_lab_light_type") != "SPOT")
    node.inputs["Spot Blend"].default_value = 0.25


@action
def custom_property(scene):
    """Set a custom property on the lights tree and on one of its nodes."""
    disable_sync()
    tree = lights_tree(scene)
    tree["probe"] = 1.0
    first_light_node(scene)["probe"] = 1.0


@action
def driver_target(scene):
    """Point one driver variable of a light node at another light's datablock."""
    disable_sync()
    tree = lights_tree(scene)
    nodes = [n for n in tree.nodes if n.bl_idname == "ShaderNodeGroup"]
    driver = driver_of(tree, nodes[0], "Power").driver
    driver.variables[0].targets[0].id = nodes[1]["shading_lab_light_data"]


@action
def driver_target_new_light(scene):
    """Add a light (handlers off) and point one node's drivers at it: the slot design's step."""
    disable_sync()
    obj = add_light(scene)
    tree = lights_tree(scene)
    node = first_light_node(scene)
    for fcurve in tree.animation_data.drivers:
        if fcurve.data_path.startswith(f'nodes["{node.name}"]'):
            for variable in fcurve.driver.variables:
                target = variable.targets[0]
                target.id = obj if target.id_type == "OBJECT" else obj.data


@action
def unlinked_node(scene):
    """Add a Math node linked to nothing to the lights tree."""
    disable_sync()
    lights_tree(scene).nodes.new("ShaderNodeMath")


@action
def tree_update_tag(scene):
    """Tag the lights tree for update (what an RNA write to it does)."""
    disable_sync()
    lights_tree(scene).update_tag()


@action
def material_update_tag(scene):
    """Tag the materials for update."""
    for material in bpy.data.materials:
        material.update_tag()


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    which, count, what = args[0], int(args[1]), args[2]
    size = int(args[3]) if len(args) > 3 else 32
    dump = pathlib.Path(os.environ.get("MESA_SHADER_DUMP_PATH") or tempfile.mkdtemp())
    scene = common.eevee_lights_scene(which, count, size)
    steps = []

    def render(key):
        start_wall, start_cpu = time.time(), cpu_seconds()
        result = bpy.ops.render.render(write_still=False, scene=scene.name)
        assert result == {"FINISHED"}, result
        sources = sum(1 for f in dump.iterdir() if f.stat().st_mtime >= start_wall - 0.01)
        steps.append({"step": key, "cpu": cpu_seconds() - start_cpu, "wall": time.time() - start_wall,
                      "glsl_sources": sources})

    for key in ("first", "steady", "steady_again"):
        render(key)
    start_cpu = cpu_seconds()
    ACTIONS[what](scene)
    action_cpu = cpu_seconds() - start_cpu
    render("after")
    render("steady_after")
    tree = lights_tree(scene)
    print("PROBE" + json.dumps({
        "material": which, "lights": count, "action": what, "size": size,
        "blender": bpy.app.version_string, "action_cpu": action_cpu, "steps": steps,
        "light_nodes": None if tree is None else sum(n.bl_idname == "ShaderNodeGroup" for n in tree.nodes),
    }), flush=True)


main()
