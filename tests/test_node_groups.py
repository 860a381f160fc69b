"""The node groups are built idempotently, upgraded in place from older versions (keeping the
user's values and links), readable, and their inputs can be linked (textures, normal maps)."""


import bpy
import numpy as np
import pytest

import helpers
from conftest import extension_module
from helpers import TOLERANCE_FLOAT32, make, stage

builder = extension_module("node_groups.builder")
bp_spec = extension_module("node_groups.blinn_phong")
lights = extension_module("addon.scene.lights")
srgb_spec = extension_module("node_groups.srgb")


def group_names():
    return sorted(group.name for group in bpy.data.node_groups)


def test_building_again_updates_in_place(api, scene):
    helpers.add_light(scene, "SUN")
    api.blinn_phong_material(scene=scene)
    names = group_names()
    api.blinn_phong_material("Second", scene=scene)
    for spec in lights.STATIC_SPECS:
        builder.build(spec)
    assert group_names() == names
    assert not [name for name in names if name.endswith(".001")]


def test_every_socket_has_a_description_and_panels_group_the_inputs(api, scene):
    api.blinn_phong_material(scene=scene)
    tree = bpy.data.node_groups[bp_spec.BLINN_PHONG_NAME]
    sockets = [item for item in tree.interface.items_tree if item.item_type == "SOCKET"]
    assert all(item.description for item in sockets)
    panels = {item.name for item in tree.interface.items_tree if item.item_type == "PANEL"}
    assert panels == {"Material", "Terms", "Options"}
    frames = {node.label for node in tree.nodes if node.bl_idname == "NodeFrame"}
    assert "Ambient ka Ia" in frames and any(label.startswith("Lights") for label in frames)


def test_older_group_in_a_saved_file_is_upgraded_keeping_values_and_links(api, scene, tmp_path):
    helpers.add_light(scene, "POINT", location=(1.0, 1.0, 2.0))
    material = api.blinn_phong_material(scene=scene, shininess=12.0, diffuse=(0.2, 0.4, 0.6))
    helpers.add_sphere(scene, material)
    tree = material.node_tree
    group_node = next(node for node in tree.nodes if node.bl_idname == "ShaderNodeGroup")
    checker = tree.nodes.new("ShaderNodeTexChecker")
    tree.links.new(checker.outputs["Color"], group_node.inputs["Specular"])
    old = bpy.data.node_groups[bp_spec.BLINN_PHONG_NAME]
    old[builder.VERSION_KEY] = 0  # as an older release made it
    old.nodes.clear()             # and with an older graph
    for internal in (bp_spec.LIGHT_NAME, bp_spec.LIGHTS_NAME):  # 0.1 named them without the dot
        group = bpy.data.node_groups[internal]
        group.name = internal.lstrip(".")
        group[builder.VERSION_KEY] = 0
    path = tmp_path / "old.blend"
    material_name = material.name
    bpy.ops.wm.save_as_mainfile(filepath=str(path))
    bpy.ops.wm.open_mainfile(filepath=str(path))  # the add-on meets the file

    upgraded = bpy.data.node_groups[bp_spec.BLINN_PHONG_NAME]
    assert upgraded[builder.VERSION_KEY] == bp_spec.BLINN_PHONG.version
    assert len(upgraded.nodes) > 20
    assert not [name for name in group_names() if name.endswith(".001")]
    for internal in (bp_spec.LIGHT_NAME, bp_spec.LIGHTS_NAME):
        assert bpy.data.node_groups[internal][builder.VERSION_KEY] > 0
        assert internal.lstrip(".") not in bpy.data.node_groups
    material = bpy.data.materials[material_name]
    group_node = next(node for node in material.node_tree.nodes if node.bl_idname == "ShaderNodeGroup")
    assert group_node.node_tree == upgraded
    assert group_node.inputs["Shininess"].default_value == 12.0
    assert tuple(group_node.inputs["Diffuse"].default_value)[:3] == pytest.approx((0.2, 0.4, 0.6), abs=1e-7)
    assert group_node.inputs["Specular"].links[0].from_node.bl_idname == "ShaderNodeTexChecker"


def socket_probe(scene, material, node_name, output):
    """Render with the material's own node output shown as emission (per-pixel input values)."""
    probe = material.copy()
    tree = probe.node_tree
    emission = tree.nodes.new("ShaderNodeEmission")
    tree.links.new(tree.nodes[node_name].outputs[output], emission.inputs["Color"])
    out = next(node for node in tree.nodes if node.bl_idname == "ShaderNodeOutputMaterial")
    tree.links.new(emission.outputs[0], out.inputs["Surface"])
    view_layer = scene.view_layers[0]
    view_layer.material_override = probe
    try:
        pixels, _ = helpers.render(scene, f"socket-probe-{node_name}-{output}")
    finally:
        view_layer.material_override = None
    return pixels[..., :3].astype(np.float64)


def test_linked_texture_and_normal_map(api, scene):
    stage(scene)
    material = make(api, scene, back_plane=False)
    sphere = next(obj for obj in scene.objects if obj.type == "MESH")
    sphere.data.uv_layers.new(name="UVMap")
    for kind in helpers.LIGHT_TYPES:
        helpers.add_stage_light(scene, kind)
    tree = material.node_tree
    group_node = next(node for node in tree.nodes if node.bl_idname == "ShaderNodeGroup")
    checker = tree.nodes.new("ShaderNodeTexChecker")
    checker.name = "Checker"
    checker.inputs["Color1"].default_value = (0.9, 0.2, 0.1, 1.0)
    checker.inputs["Color2"].default_value = (0.1, 0.3, 0.8, 1.0)
    checker.inputs["Scale"].default_value = 4.0
    waves = tree.nodes.new("ShaderNodeTexWave")
    waves.inputs["Scale"].default_value = 12.0
    waves.inputs["Distortion"].default_value = 4.0
    bump = tree.nodes.new("ShaderNodeBump")
    bump.name = "Bump"
    bump.inputs["Strength"].default_value = 1.0
    bump.inputs["Distance"].default_value = 4.0
    tree.links.new(waves.outputs["Fac"], bump.inputs["Height"])
    tree.links.new(checker.outputs["Color"], group_node.inputs["Diffuse"])
    tree.links.new(bump.outputs["Normal"], group_node.inputs["Normal"])

    pixels, _ = helpers.render(scene, "linked")
    probes = helpers.probe(scene, "linked")
    kd = socket_probe(scene, material, "Checker", "Color")
    normal = socket_probe(scene, material, "Bump", "Normal")
    bp = helpers.reference_model()
    options = bp.Options(camera_axis=helpers.world_axis(scene.camera, 2))
    reference = bp.shade(probes["Position"], normal, probes["Incoming"], probes["Backfacing"],
                         [helpers.reference_light(o) for o in scene.objects if o.type == "LIGHT"],
                         bp.Material(diffuse=kd), options)["color"]
    hit = probes["hit"]
    error = np.abs(pixels[..., :3] - reference)[hit]
    assert error.max() <= TOLERANCE_FLOAT32 * max(1.0, np.abs(reference[hit]).max())
    assert np.ptp(kd[hit], axis=0).max() > 0.5, "the texture should vary across the sphere"
    assert np.abs(normal - probes["Normal"])[hit].max() > 0.05, "the bump should change the normal"


def test_light_type_codes_are_what_blender_reports_for_every_type(api, scene):
    """LIGHT_TYPE_CODES against Blender itself: the Light.type enum's values (its DNA values,
    with a gap where the removed Hemi light was), and what the lights group's drivers put on
    each light node's Type socket. Every type Blender offers is in helpers.LIGHT_TYPES."""
    enum_values = {item.identifier: item.value for item in bpy.types.Light.bl_rna.properties["type"].enum_items}
    assert set(enum_values) == set(helpers.LIGHT_TYPES) == set(bp_spec.LIGHT_TYPE_CODES)
    for kind in helpers.LIGHT_TYPES:
        helpers.add_stage_light(scene, kind, name=f"{kind} light")
    material = api.blinn_phong_material(scene=scene)
    helpers.add_sphere(scene, material)
    scene.frame_set(scene.frame_current)  # evaluates the drivers
    lights_tree = bpy.data.node_groups[bp_spec.LIGHTS_NAME]
    driven = {node.label: node.inputs["Type"].default_value for node in lights_tree.nodes
              if bp_spec.LIGHT_NODE_KEYS[0] in node}  # the slots that hold a light
    assert driven == {f"{kind} light": bp_spec.LIGHT_TYPE_CODES[kind] for kind in helpers.LIGHT_TYPES}
    assert {kind: float(enum_values[kind]) for kind in helpers.LIGHT_TYPES} == bp_spec.LIGHT_TYPE_CODES


def test_the_engine_switch_reads_eevee_as_zero_and_cycles_as_one(api, scene):
    """The Blinn-Phong group's engine switch (EEVEE: L as one emission of its value, so EEVEE
    need not prepare every light's closures): its driver reads RenderSettings.engine as the
    enum's value, which for EEVEE is EEVEE_ENGINE_VALUE on every supported Blender. Both
    branches emit L: the pixels of both engines are checked by test_eevee and test_blinn_phong."""
    material = api.blinn_phong_material(scene=scene)
    helpers.add_sphere(scene, material)
    switch = next(node for node in bpy.data.node_groups[bp_spec.BLINN_PHONG_NAME].nodes
                  if node.bl_idname == "ShaderNodeMixShader" and node.label.startswith("EEVEE"))
    read = {}
    for engine in (helpers.EEVEE_ENGINE, "CYCLES", "BLENDER_WORKBENCH"):
        scene.render.engine = engine
        scene.frame_set(scene.frame_current)  # evaluates the drivers
        read[engine] = switch.inputs["Fac"].default_value
    assert read == {helpers.EEVEE_ENGINE: 0.0, "CYCLES": 1.0, "BLENDER_WORKBENCH": 1.0}


SRGB_PROBE_VALUES = np.array([-0.5, -0.01, 0.0, 0.002, 0.0031308, 0.04045, 0.2, 1.0])
"""Negatives (the groups clip them to 0), both pieces and both thresholds of IEC 61966-2-1."""


@pytest.mark.parametrize("spec_name, function", [("ENCODE", "cctf_encoding"), ("DECODE", "cctf_decoding")])
def test_srgb_groups_clip_negatives_and_follow_the_standard(scene, spec_name, function):
    colour = extension_module("addon.maths.colour_science").import_colour()
    rgb = np.broadcast_to(SRGB_PROBE_VALUES[np.newaxis, :, np.newaxis], (8, 8, 3))  # square: every pixel a texel
    helpers.known_colors_scene(scene, rgb)
    lights.ensure_static_groups()
    spec = getattr(srgb_spec, spec_name)
    tree = bpy.data.materials["Known colours"].node_tree
    texture, emission = tree.nodes["Image Texture"], tree.nodes["Emission"]
    group = tree.nodes.new("ShaderNodeGroup")
    group.node_tree = builder.find(spec.id, spec.tree_type)
    tree.links.new(texture.outputs["Color"], group.inputs["Color"])
    tree.links.new(group.outputs["Color"], emission.inputs["Color"])  # Cycles emits negatives as they are
    pixels, _ = helpers.render(scene, f"srgb-{spec_name}")
    expected = getattr(colour, function)(np.maximum(rgb, 0.0), function="sRGB")
    np.testing.assert_allclose(pixels[..., :3], expected, rtol=0, atol=TOLERANCE_FLOAT32)
