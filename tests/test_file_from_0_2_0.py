"""A .blend saved by Shading Lab 0.2.0 (tests/data/shading_lab_0.2.0-<Blender>.blend, made on
4.5 and on 5.0 by tests/data/make_0_2_0_file.py from commit 3cba3c9: a Phong sphere under one classic light
of each type, with the colour pass at Deuteranopia and a split) opens in this version: its groups
are upgraded in place, its values, classic lights and pass record are kept, it renders as the
model says, and the API edits it and removes its pass as if this version had made it."""

import pathlib

import bpy
import pytest

import helpers
from conftest import extension_module

builder = extension_module("node_groups.builder")
bp_spec = extension_module("node_groups.blinn_phong")
srgb_spec = extension_module("node_groups.srgb")
pass_spec = extension_module("node_groups.color_pass")

SAVED_ON = "4.5" if bpy.app.version < (5, 0, 0) else "5.0"  # 5.2 opens the file 5.0 saved, as a user's would
FILE = pathlib.Path(__file__).resolve().parent / "data" / f"shading_lab_0.2.0-{SAVED_ON}.blend"
MATERIAL = "Made by 0.2.0"
KEYWORDS = dict(diffuse=(0.6, 0.3, 0.2), specular=(0.5, 0.5, 0.5), ambient=(0.1, 0.05, 0.02),
                ambient_light=(0.3, 0.3, 0.3), shininess=77.0, specular_model="PHONG")
"""What make_0_2_0_file.py gave api.blinn_phong_material."""
CLASSIC = {"Point": dict(intensity=0.7, constant=1.0, linear=0.1, quadratic=0.05),
           "Sun": dict(intensity=0.4, constant=1.0, linear=0.0, quadratic=0.0),
           "Spot": dict(intensity=0.5, constant=1.0, linear=0.0, quadratic=0.02),
           "Area": dict(intensity=0.3, constant=1.0, linear=0.05, quadratic=0.0)}
"""One light of each type; 0.2.0 shaded its area light as a bare point (type code 3), the
upgraded group as an area light (4)."""
FLOAT32 = 1e-7  # socket and ID property values are float32: 0.7 is stored as 0.699999988


@pytest.fixture
def opened():
    bpy.ops.wm.open_mainfile(filepath=str(FILE))  # the add-on meets the file (its load handler)
    return bpy.data.scenes["From 0.2.0"]


def test_its_groups_are_upgraded_in_place_without_copies(opened):
    specs = {spec.id: spec for spec in (bp_spec.BLINN_PHONG, bp_spec.LIGHT, bp_spec.LIGHTS, srgb_spec.ENCODE,
                                        srgb_spec.DECODE)}
    found = {tree[builder.TAG]: tree for tree in bpy.data.node_groups if tree.get(builder.TAG) in specs}
    assert set(found) == set(specs)
    for spec_id, tree in found.items():
        assert tree[builder.VERSION_KEY] == specs[spec_id].version, spec_id
    assert not [tree.name for tree in bpy.data.node_groups if tree.name[-4:-3] == "." and tree.name[-3:].isdigit()]


def test_its_colour_pass_group_is_upgraded_on_load_from_its_record(opened):
    color_pass = extension_module("addon.scene.color_pass")
    tree = color_pass.pass_group(opened)
    assert tree[builder.VERSION_KEY] == pass_spec.COLOR_PASS.version
    frames = {node.label for node in tree.nodes if node.bl_idname == "NodeFrame"}
    assert {"Colour vision: DEUTAN 1 (VIENOT1999)", "Comparison: without the pass | with it"} <= frames
    assert "Divider at the split" in frames  # 0.2.0's group (version 1) had no divider: rebuilt from the record
    assert color_pass.state(opened)["settings"]["deficiency"] == "DEUTAN"


def test_its_material_and_classic_lights_keep_their_values(opened):
    node = next(node for node in bpy.data.materials[MATERIAL].node_tree.nodes if node.bl_idname == "ShaderNodeGroup")
    assert node.node_tree[builder.TAG] == bp_spec.BLINN_PHONG.id
    assert node.inputs["Shininess"].default_value == pytest.approx(77.0, abs=FLOAT32)
    assert tuple(node.inputs["Diffuse"].default_value)[:3] == pytest.approx(KEYWORDS["diffuse"], abs=FLOAT32)
    for name, values in CLASSIC.items():
        data = bpy.data.objects[name].data
        for key, value in values.items():
            assert data[bp_spec.CLASSIC_KEYS[key]] == pytest.approx(value, abs=FLOAT32), (name, key)


def test_it_renders_as_the_model_says(opened):
    helpers.exact_cycles(opened, 48, 48)
    opened.render.use_compositing = False  # the pass is checked below; here the shading
    bpy.context.window.scene = opened
    helpers.assert_matches_reference(opened, KEYWORDS, "from-0.2.0")


def test_the_api_edits_it_and_removes_its_pass_exactly(api, opened):
    color_pass = extension_module("addon.scene.color_pass")
    assert color_pass.state(opened)["settings"]["deficiency"] == "DEUTAN"
    node = next(node for node in bpy.data.materials[MATERIAL].node_tree.nodes if node.bl_idname == "ShaderNodeGroup")
    api.update_blinn_phong_material(bpy.data.materials[MATERIAL], shininess=8.0)
    assert node.inputs["Shininess"].default_value == 8.0
    api.color_pass(opened, deficiency="PROTAN", compare=0.5)
    assert color_pass.state(opened)["settings"]["deficiency"] == "PROTAN"
    assert color_pass.pass_group(opened)[builder.VERSION_KEY] == pass_spec.COLOR_PASS.version
    api.remove_color_pass(opened)
    assert color_pass.state(opened) is None
    assert opened.view_settings.view_transform == "Standard"  # what the file had before 0.2.0 added the pass
    assert not [tree.name for tree in bpy.data.node_groups if tree.get(builder.TAG) == pass_spec.COLOR_PASS.id]
