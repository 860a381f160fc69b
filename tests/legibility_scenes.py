"""The legibility check's test scenes, built the same way for Cycles (in the test process) and
EEVEE (in a fresh process, tests/scripts/legibility_eevee.py): each case of CASES builds a
scene and says how to call api.legibility_report on it; a snapshot of everything the check may
touch, to show that it puts the scene back exactly."""

import json
import math
import pathlib
import sys

import helpers

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from maths import legibility_cases  # noqa: E402 - the colours tests/maths/test_legibility.py derives

sys.path.insert(0, str(helpers.SCRIPTS))
from eevee_render import exact_eevee  # noqa: E402

# An orange and a green of similar lightness that protan and deutan simulations map to nearly
# one colour (CIEDE2000 25.8 apart in normal vision, 3.7 for PROTAN, 2.0 for DEUTAN, 30.4 for TRITAN).
ORANGE, GREEN = (0.9, 0.5, 0.05), (0.36, 0.67, 0.05)
BLACK, WHITE = (0.0, 0.0, 0.0), (1.0, 1.0, 1.0)
SIZE = (48, 24)
ENGINES = ("CYCLES", "EEVEE")


def set_engine(scene, engine):
    """Cycles at one sample per pixel centre, or EEVEE as close to it as it gets (one TAA
    sample, filter 0): region edges fall on pixel edges alike."""
    if engine == "EEVEE":
        exact_eevee(scene, helpers.EEVEE_ENGINE)


def two_plane_scene(scene, left, right, engine="CYCLES"):
    """Two flat-coloured planes side by side filling the view, each its own material."""
    return plane_row(scene, (left, right), engine)


def plane_row(scene, named_colors, engine="CYCLES"):
    """Flat-coloured planes side by side filling the view, each its own material."""
    helpers.exact_cycles(scene, *SIZE)
    set_engine(scene, engine)
    helpers.add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=4.0)
    width = 4.0 / len(named_colors)
    planes = []
    for index, (name, rgb) in enumerate(named_colors):
        x = -2.0 + width * (index + 0.5)
        planes.append(helpers.add_plane(scene, helpers.emission_material(name, rgb), location=(x, 0.0, 0.0),
                                        size=width, name=f"{name} plane"))
        planes[-1].scale.y = 2.0 / width  # each fills the view's height
    return planes


def hidden_and_tiny_scene(scene, engine):
    planes = two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN), engine)
    behind = helpers.add_plane(scene, helpers.emission_material("Behind", WHITE), location=(0.0, 0.0, -1.0),
                               size=1.0, name="Behind")
    tiny = helpers.add_plane(scene, helpers.emission_material("Tiny", WHITE), location=(0.0, 0.0, 0.5), size=0.2,
                             name="Tiny")
    return planes + [behind, tiny]


def mirror_scene(scene, engine):
    """A mirror at 45 degrees showing an orange plane outside the frame."""
    helpers.exact_cycles(scene, *SIZE)
    set_engine(scene, engine)
    helpers.add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=4.0)
    mirror_material, tree = helpers.new_material("Mirror")
    glossy = tree.nodes.new("ShaderNodeBsdfGlossy")
    glossy.inputs["Roughness"].default_value = 0.0
    glossy.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    tree.links.new(glossy.outputs[0], tree.nodes.new("ShaderNodeOutputMaterial").inputs["Surface"])
    mirror = helpers.add_plane(scene, mirror_material, size=1.0, name="Mirror")
    mirror.rotation_euler = (0.0, math.radians(45.0), 0.0)  # reflects the view rays (-Z) to +X
    seen = helpers.add_plane(scene, helpers.emission_material("Seen", ORANGE), location=(4.0, 0.0, 0.0), size=4.0,
                             name="Seen")  # outside the frame (x in [-2, 2]), facing the mirror
    seen.rotation_euler = (0.0, math.radians(-90.0), 0.0)
    return [mirror, seen]


def put_back_scene(api, scene, engine):
    """Two planes with pass indices, an output path and format of the user's, and a colour pass."""
    orange_plane, _green = two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN), engine)
    orange_plane.pass_index, orange_plane.active_material.pass_index = 7, 4
    scene.render.filepath = "//frames/shot_"
    scene.render.image_settings.file_format = "JPEG"
    api.color_pass(scene, deficiency="DEUTAN")


def _pair(left, right):
    return lambda api, scene, engine: two_plane_scene(scene, (left, getattr(legibility_cases, left)),
                                                      (right, getattr(legibility_cases, right)), engine)


CASES = {
    "orange-green": (lambda api, scene, engine: two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN), engine),
                     {}),
    "black-white": (lambda api, scene, engine: two_plane_scene(scene, ("Black", BLACK), ("White", WHITE), engine),
                    dict(deficiencies=("PROTAN", "DEUTAN", "TRITAN", "ACHROMAT"))),
    "no-problem": (lambda api, scene, engine: plane_row(scene, [(name.title(), rgb) for name, rgb in
                                                               legibility_cases.NO_PROBLEM.items()], engine), {}),
    "hidden-tiny": (lambda api, scene, engine: hidden_and_tiny_scene(scene, engine), dict(by="OBJECT", min_pixels=10)),
    "mirror": (lambda api, scene, engine: mirror_scene(scene, engine), dict(min_pixels=1)),
    "red-green": (_pair("RED", "GREEN"), {}),
    "teal-tritan": (_pair("TEAL_GREEN", "TRITAN_BLUE"), {}),
    "put-back-MATERIAL": (put_back_scene, dict(by="MATERIAL")),
    "put-back-OBJECT": (put_back_scene, dict(by="OBJECT")),
}
"""name: (build(api, scene, engine), api.legibility_report's keywords)."""


# -- A snapshot of what the check may touch ----------------------------------------------------
def enabled_sockets_only(compositing):
    """A Render Layers node keeps a pass's socket, disabled, once the pass was switched on and
    off (as Blender's own checkbox leaves it): compare the sockets the user sees."""
    for node in (compositing["compositor"] or {"nodes": {}})["nodes"].values():
        node["outputs"] = [socket for socket in node["outputs"] if socket.get("enabled", True)]
    return compositing


def render_settings(scene):
    """scene.render's settings, but for 5.x's image_settings.linear_colorspace_settings, which
    Blender fills in ('' to its default 'sRGB', a value it cannot be set back to) at the first
    image saved in a session; it is read only when color_management is 'OVERRIDE'."""
    settings = helpers.dump_rna(scene.render)
    if settings["image_settings"].get("color_management") != "OVERRIDE":
        settings["image_settings"].pop("linear_colorspace_settings", None)
    return settings


def scene_state(scene):
    materials = {material.name: material.pass_index for material in helpers.bpy.data.materials}
    objects = {obj.name: obj.pass_index for obj in scene.objects}
    layers = {layer.name: helpers.dump_rna(layer) for layer in scene.view_layers}
    images = sorted(image.name for image in helpers.bpy.data.images if image.type != "RENDER_RESULT")
    return (materials, objects, layers, render_settings(scene), enabled_sockets_only(helpers.dump_compositing(scene)),
            images)


def differences(before, after, path="state"):
    """The paths at which two snapshots differ (an empty list: none)."""
    if isinstance(before, dict) and isinstance(after, dict):
        return [found for key in sorted(set(before) | set(after), key=str)
                for found in differences(before.get(key), after.get(key), f"{path}[{key!r}]")]
    if isinstance(before, (list, tuple)) and isinstance(after, (list, tuple)) and len(before) == len(after):
        return [found for index, (b, a) in enumerate(zip(before, after))
                for found in differences(b, a, f"{path}[{index}]")]
    return [] if before == after else [f"{path}: {before!r} -> {after!r}"]


def run_case(api, scene, engine, case, filepath):
    """Build a case in scene and check it, writing the report to filepath: {"report": ...,
    "not_put_back": what the check left changed, "file_is_report": the file holds the report}."""
    build, keywords = CASES[case]
    build(api, scene, engine)
    before = scene_state(scene)
    report = api.legibility_report(scene, filepath=str(filepath), **keywords)
    return {"report": report, "not_put_back": differences(before, scene_state(scene)),
            "file_is_report": json.loads(pathlib.Path(filepath).read_text()) == report}
