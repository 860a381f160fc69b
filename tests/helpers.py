"""Shared test helpers: the test stage and its lights, the reference check, probes, fresh Blender
processes and dumps; the scene builders and renderers are dev/scenes.py's (importable from here)."""

import math
import os
import pathlib
import subprocess
import sys
import tempfile

import bpy
import numpy as np

from scenes import (EEVEE_ENGINE, add_camera, add_light, add_plane, add_sphere, add_uv_plane,  # noqa: F401
                    exact_cycles, known_colors_scene, load_pixels, new_material, render,  # (helpers.NAME in tests)
                    standard_view)

LIGHT_TYPES = ("POINT", "SUN", "SPOT", "AREA")
"""Every type of Blender light. Test matrices parametrize over this one list (a test about
one type says so), so a type added here is covered everywhere."""

STAGE_LIGHTS = {
    "POINT": dict(location=(2.0, 1.0, 2.5)),
    "SUN": dict(rotation=(0.4, 0.7, 0.0)),
    "SPOT": dict(location=(0.6, 0.4, 4.0), rotation=(0.1, 0.15, 0.0), spot_size=math.radians(60), spot_blend=0.4),
    "AREA": dict(location=(1.5, 0.8, 3.0), rotation=(-0.25, 0.45, 0.0), size=0.5),
}
"""A placement of each light type that lights the test stage (sphere and back plane) with
some of it, the spot's cone edge and the area's lobe, in view."""
assert set(STAGE_LIGHTS) == set(LIGHT_TYPES)


def add_stage_light(scene, kind, **overrides):
    """A light of the given type placed as STAGE_LIGHTS says (overrides replace settings)."""
    return add_light(scene, kind, **{**STAGE_LIGHTS[kind], **overrides})


COLOURED_LIGHTS_MATERIAL = dict(ambient=(0.05, 0.02, 0.08), ambient_light=(0.9, 1.0, 0.6),
                                diffuse=(0.7, 0.3, 0.2), specular=(0.3, 0.6, 0.9), shininess=20.0)
"""The material the coloured-lights scenes use (every term visible, no channel saturated)."""

COLOURED_LIGHTS = {
    "SUN": dict(rotation=(0.5, -0.6, 0.0), color=(1.0, 0.8, 0.6), diffuse_factor=0.7),
    "POINT": dict(location=(-2.0, 1.5, 2.0), color=(0.3, 0.5, 1.0), specular_factor=1.8),
    "SPOT": dict(location=(1.0, -1.0, 3.0), rotation=(0.3, 0.2, 0.0), color=(0.2, 1.0, 0.4),
                 spot_size=math.radians(50), spot_blend=0.2, diffuse_factor=1.3, specular_factor=0.4),
    "AREA": dict(location=(-0.4, -1.6, 2.2), rotation=(0.7, -0.3, 0.0), color=(1.0, 0.45, 0.8),
                 shape="RECTANGLE", size=0.8, size_y=0.3, diffuse_factor=0.9, specular_factor=1.2),
}
"""One light of each type, each its own colour and per-light factors; the area light's lobe
edge (its plane) crosses the back plane."""
assert set(COLOURED_LIGHTS) == set(LIGHT_TYPES)

COLOURED_LIGHTS_CLASSIC = {
    "POINT": dict(intensity=2.0, quadratic=0.1),
    "SPOT": dict(intensity=1.5, linear=0.2),
    "AREA": dict(intensity=1.8, constant=0.8, linear=0.1, quadratic=0.05),
}
"""Classic intensity and attenuation of the coloured lights (a sun has no attenuation)."""


def add_coloured_lights(api, scene):
    """One light of every type (COLOURED_LIGHTS, with COLOURED_LIGHTS_CLASSIC); {type: object}."""
    lights = {}
    for kind in LIGHT_TYPES:
        lights[kind] = add_light(scene, kind, **COLOURED_LIGHTS[kind])
        if kind in COLOURED_LIGHTS_CLASSIC:
            api.set_classic_light(lights[kind], **COLOURED_LIGHTS_CLASSIC[kind])
    return lights


def add_light_ring(api, scene, count):
    """count lights on a ring above the stage, points and spots by turns, coloured around the
    hue circle; their classic intensities add up to 3.2."""
    lights = []
    for index in range(count):
        angle = 2 * math.pi * index / count
        kind, more = ("SPOT", dict(spot_size=math.radians(60), spot_blend=0.3)) if index % 2 else ("POINT", {})
        light = add_light(scene, kind, location=(3 * math.cos(angle), 3 * math.sin(angle), 2.5),
                          rotation=(0.6 * math.sin(angle), -0.6 * math.cos(angle), 0.0),
                          color=(0.5 + 0.5 * math.cos(angle), 0.5, 0.5 + 0.5 * math.sin(angle)), **more)
        api.set_classic_light(light, intensity=3.2 / count)
        lights.append(light)
    return lights


def emission_material(name, color, strength=1.0):
    """A material that emits color at strength: in Cycles at 1 sample, exactly that value."""
    material, tree = new_material(name)
    emission = tree.nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (*color, 1.0)
    emission.inputs["Strength"].default_value = strength
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(emission.outputs[0], output.inputs["Surface"])
    return material


def probe_material(output):
    """An emission material showing one Geometry output (or 'Backfacing' as grey)."""
    material, tree = new_material(f"Probe {output}")
    geometry = tree.nodes.new("ShaderNodeNewGeometry")
    emission = tree.nodes.new("ShaderNodeEmission")
    out = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(geometry.outputs[output], emission.inputs["Color"])
    tree.links.new(emission.outputs[0], out.inputs["Surface"])
    return material


def probe(scene, name):
    """Per-pixel world-space position, normal (as shading sees it), incoming and backfacing,
    rendered with the same settings, and a mask of the pixels that hit geometry."""
    view_layer = scene.view_layers[0]
    saved = view_layer.material_override
    result = {}
    try:
        for output in ("Position", "Normal", "Incoming", "Backfacing"):
            view_layer.material_override = probe_material(output)
            pixels, _ = render(scene, f"{name}-probe-{output}")
            result[output] = pixels[..., :3].astype(np.float64)
    finally:
        view_layer.material_override = saved
    result["Backfacing"] = result["Backfacing"][..., 0]
    result["hit"] = np.linalg.norm(result["Normal"], axis=-1) > 0.5
    return result


def world_axis(obj, column):
    """A column of the object's world matrix (0..2: local axes, 3: location), as float64."""
    return np.array(obj.matrix_world, dtype=np.float64)[:3, column]


def radians(degrees):
    return math.radians(degrees)


def reference_light(obj):
    """The reference model's description of a Blender light object (read from bpy)."""
    data = obj.data
    bp = reference_model()
    color = np.array(data.color, dtype=np.float64)
    if getattr(data, "use_temperature", False):
        color = color * np.array(data.temperature_color, dtype=np.float64)
    return bp.Light(
        kind=data.type,
        location=world_axis(obj, 3),
        axis=world_axis(obj, 2),
        color=color,
        intensity=data.get("shading_lab_intensity", 1.0),
        attenuation=tuple(data.get(f"shading_lab_{k}", d) for k, d in
                          (("constant", 1.0), ("linear", 0.0), ("quadratic", 0.0))),
        power=data.energy,
        exposure=data.exposure,
        spot_size=getattr(data, "spot_size", 0.0),
        spot_blend=getattr(data, "spot_blend", 0.0),
        diffuse_factor=data.diffuse_factor,
        specular_factor=data.specular_factor,
        visible=not obj.hide_render,
    )


# -- Blinn-Phong scenes and their check against the reference --------------------------------
def reference_model():
    """The bpy-free reference model (tests/blinn_phong_reference.py; it imports the checkout as
    shading_lab, which conftest.py puts on sys.path)."""
    import blinn_phong_reference

    return blinn_phong_reference

TOLERANCE_FLOAT32 = 1e-5
"""|error| <= TOLERANCE_FLOAT32 * max(1, |L|) for p <= 32: float32 rounding in Cycles."""
TOLERANCE_HIGH_EXPONENT = 2e-4
"""For p up to 1000: float32 error in n.h is multiplied by p."""

SIZE = 48


def reference_options(scene, keywords):
    bp = reference_model()
    material = bp.Material(**{k: keywords[k] for k in ("ambient", "ambient_light", "diffuse", "specular",
                                                       "shininess", "emission") if k in keywords})
    options = bp.Options(**{k: keywords[k] for k in ("units", "specular_model", "gate_specular", "normalize",
                                                     "shading_space", "viewer", "two_sided", "terms")
                            if k in keywords})
    options.camera_axis = world_axis(scene.camera, 2)
    return material, options


def assert_matches_reference(scene, keywords, name, *, tolerance=TOLERANCE_FLOAT32, lights=None):
    pixels, _ = render(scene, name)
    probes = probe(scene, name)
    scene.view_layers[0].update()  # world matrices of a scene that is not the window's are stale
    light_objects = lights if lights is not None else [o for o in scene.objects if o.type == "LIGHT"]
    material, options = reference_options(scene, keywords)
    reference = reference_model().shade(probes["Position"], probes["Normal"], probes["Incoming"], probes["Backfacing"],
                         [reference_light(o) for o in light_objects], material, options)["color"]
    hit = probes["hit"]
    assert hit.sum() > 0.3 * hit.size, "the scene should fill most of the frame"
    error = np.abs(pixels[..., :3] - reference)[hit]
    allowed = tolerance * np.maximum(1.0, np.abs(reference[hit]))
    worst = np.unravel_index(np.argmax(error / allowed), error.shape)
    assert np.all(error <= allowed), (
        f"{name}: max |error| {error.max():.3g}, worst ratio {(error / allowed).max():.3g} "
        f"at L = {reference[hit][worst[0]]}")
    assert reference[hit].max() > 0.01, "the reference should not be black"
    return pixels, reference, hit


def stage(scene, *, ortho=False, back_plane=True):
    """A sphere in front of a back-facing plane, seen by a perspective or orthographic camera."""
    exact_cycles(scene, SIZE, SIZE)
    if ortho:
        add_camera(scene, (0.0, 0.0, 6.0), ortho_scale=4.0)
    else:
        add_camera(scene, (0.4, -0.3, 6.0), (math.radians(3), math.radians(4), 0.0), lens=40.0)


def make(api, scene, *, back_plane=True, **keywords):
    material = api.blinn_phong_material("Test", scene=scene, **keywords)
    add_sphere(scene, material, radius=1.2)
    if back_plane:
        plane = add_plane(scene, material, location=(0.0, 0.0, -1.5), size=8.0)
        plane.rotation_euler = (math.pi, 0.0, 0.0)  # the camera sees its back face
    return material


# -- Fresh Blender processes ---------------------------------------------------------------------
SCRIPTS = pathlib.Path(__file__).parent / "scripts"


def blender_command(script, *args):
    """The command that runs a script in a fresh process of this same Blender, without the
    add-on (the bpy module: this Python; a binary: itself, headless, factory settings)."""
    if bpy.app.binary_path:
        return [bpy.app.binary_path, "-b", "--factory-startup", "--disable-autoexec", "--python-exit-code", "1",
                "--python-use-system-env", "-P", str(SCRIPTS / script), "--", *map(str, args)]
    return [sys.executable, str(SCRIPTS / script), "--", *map(str, args)]


def run_blender(script, *args, timeout=300, env=None):
    """Run a script in a fresh Blender process (env: more environment variables for it); fail
    with its output if it fails."""
    with tempfile.TemporaryDirectory(prefix="shading-lab-fresh-user-") as user:
        result = subprocess.run(blender_command(script, *args), capture_output=True, text=True, timeout=timeout,
                                env=dict(os.environ, BLENDER_USER_RESOURCES=user, **(env or {})))
    assert result.returncode == 0, f"{script} failed ({result.returncode}):\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}"
    return result


# -- Dumps, to check that the add-on puts things back exactly -----------------------------------
_SKIPPED_PROPERTIES = {"rna_type", "select", "is_active_output", "dimensions", "internal_links", "bl_static_type",
                       "use_nodes"}  # use_nodes: deprecated on lights and materials in 5.x (scenes: dumped apart)


def dump_rna(struct, depth=0):
    """The struct's writable simple properties (and its sockets' values), comparable with ==."""
    dump = {}
    for prop in struct.bl_rna.properties:
        key = prop.identifier
        if key in _SKIPPED_PROPERTIES:
            continue
        value = getattr(struct, key, None)
        if prop.type in {"BOOLEAN", "INT", "FLOAT", "STRING", "ENUM"}:
            dump[key] = tuple(value) if hasattr(value, "__len__") and not isinstance(value, str) else value
            if isinstance(dump[key], set):
                dump[key] = sorted(dump[key])
        elif prop.type == "POINTER" and value is not None and depth < 2 and key not in ("id_data", "parent"):
            dump[key] = value.name if isinstance(value, bpy.types.ID) else dump_rna(value, depth + 1)
    return dump


def dump_tree(tree):
    if tree is None:
        return None
    nodes = {}
    for node in tree.nodes:
        nodes[node.name] = {
            "node": dump_rna(node),
            "inputs": [dump_rna(socket) for socket in node.inputs],
            "outputs": [dump_rna(socket) for socket in node.outputs],
            "custom": sorted(node.keys()),
        }
    links = sorted((link.from_node.name, link.from_socket.identifier, link.to_node.name, link.to_socket.identifier)
                   for link in tree.links)
    return {"name": tree.name, "nodes": nodes, "links": links}


def dump_compositing(scene):
    """Everything the colour pass may touch: the compositor, view and stamp settings, groups."""
    return {
        "compositor": dump_tree(scene.compositing_node_group if hasattr(scene, "compositing_node_group")
                                else scene.node_tree),
        "use_nodes": getattr(scene, "use_nodes", None) if not hasattr(scene, "compositing_node_group") else None,
        "view": dump_rna(scene.view_settings),
        "display": scene.display_settings.display_device,
        "stamp": (scene.render.use_stamp_note, scene.render.stamp_note_text, scene.render.use_stamp),
        "groups": sorted(group.name for group in bpy.data.node_groups),
        "custom": sorted(scene.keys()),
    }


def render_codes(scene, name, color_depth="8"):
    pixels, path = render(scene, name, file_format="PNG", color_depth=color_depth)
    return pixels[..., :3], path
