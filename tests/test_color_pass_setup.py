"""The colour pass keeps the user's compositor and settings, and puts them back exactly;
it marks files written under it; files render the same without the add-on; bad input is
refused without changing anything."""

import math
import struct

import bpy
import numpy as np
import pytest
from PIL import Image as PILImage

import bad_input
import helpers
from conftest import extension_module

compat = extension_module("addon.compat")


def user_compositor(scene, *, effects=True):
    """A compositor set up by the user: Render Layers -> Glare -> Color Balance -> output
    (effects=False: Render Layers -> output)."""
    if compat.IS_5:
        tree = bpy.data.node_groups.new("My Compositor", "CompositorNodeTree")
        tree.interface.new_socket("Image", in_out="OUTPUT", socket_type="NodeSocketColor")
        scene.compositing_node_group = tree
        output = tree.nodes.new("NodeGroupOutput")
    else:
        scene.use_nodes = True
        tree = scene.node_tree
        tree.nodes.clear()
        output = tree.nodes.new("CompositorNodeComposite")
    layers = tree.nodes.new("CompositorNodeRLayers")
    if not effects:
        tree.links.new(layers.outputs["Image"], output.inputs[0])
        return tree
    glare = tree.nodes.new("CompositorNodeGlare")
    balance = tree.nodes.new("CompositorNodeColorBalance")
    glare.location, balance.location, output.location = (200, 0), (400, 0), (600, 0)
    for node, name in ((glare, "My Glare"), (balance, "My Balance")):
        node.name = node.label = name
    if compat.IS_5:
        glare.inputs["Threshold"].default_value = 0.7
        balance.inputs["Factor"].default_value = 0.6
    else:
        glare.threshold = 0.7
        balance.inputs["Fac"].default_value = 0.6
    tree.links.new(layers.outputs["Image"], glare.inputs["Image"])
    tree.links.new(glare.outputs["Image"], balance.inputs["Image"])
    tree.links.new(balance.outputs["Image"], output.inputs[0])
    return tree


def small_scene(scene):
    helpers.exact_cycles(scene, 16, 16)
    helpers.add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=2.0)
    scene.view_settings.view_transform = "AgX"
    scene.view_settings.exposure = 0.5
    scene.render.use_stamp_note = False
    scene.render.stamp_note_text = "my own note"


def test_user_compositor_is_kept_and_restored_exactly(api, scene):
    small_scene(scene)
    tree = user_compositor(scene)
    before = helpers.dump_compositing(scene)
    api.color_pass(scene, encoding="GAMMA")
    names = {node.name for node in tree.nodes}
    assert {"My Glare", "My Balance"} <= names and "Shading Lab Color Pass" in names
    balance = tree.nodes["My Balance"]
    assert balance.outputs["Image"].links[0].to_node.bl_idname != ("NodeGroupOutput" if compat.IS_5
                                                                   else "CompositorNodeComposite")
    api.color_pass(scene, encoding="DOUBLE", storage_bits=4)  # update in place
    assert sum(node.bl_idname == "CompositorNodeGroup" for node in tree.nodes) == 1
    assert scene.view_settings.view_transform == "Standard"
    api.remove_color_pass(scene)
    assert helpers.dump_compositing(scene) == before


def test_the_pass_goes_before_the_output_blender_renders(api, scene):
    """A compositor with a second output node of the same kind, fed a constant green: the pass
    goes before the output Blender renders (on 4.5 the first Composite node in the tree, as
    measured by rendering two; on 5.x the active Group Output), so the render equals that of the
    same compositor without the second output; removing the pass keeps both outputs."""
    small_scene(scene)
    tree = user_compositor(scene, effects=False)
    plain, _ = helpers.render(scene, "two-outputs-plain")
    api.color_pass(scene, encoding="LINEAR")
    one_output, _ = helpers.render(scene, "one-output-pass")
    api.remove_color_pass(scene)
    rendered = next(node for node in tree.nodes if node.bl_idname in ("NodeGroupOutput", "CompositorNodeComposite"))
    second = tree.nodes.new(rendered.bl_idname)
    green = tree.nodes.new("CompositorNodeRGB")
    green.outputs[0].default_value = (0.0, 1.0, 0.0, 1.0)
    tree.links.new(green.outputs[0], second.inputs[0])
    before = helpers.dump_compositing(scene)
    api.color_pass(scene, encoding="LINEAR")
    two_outputs, _ = helpers.render(scene, "two-outputs-pass")
    assert not np.array_equal(one_output, plain), "the LINEAR pass should change the picture"
    assert np.array_equal(two_outputs, one_output)
    api.remove_color_pass(scene)
    assert helpers.dump_compositing(scene) == before


def test_no_compositor_before_means_none_after(api, scene):
    small_scene(scene)
    before = helpers.dump_compositing(scene)
    api.color_pass(scene, deficiency="DEUTAN")
    assert compat.compositor_tree(scene) is not None
    api.remove_color_pass(scene)
    assert compat.compositor_tree(scene) is None
    if compat.IS_5:
        assert helpers.dump_compositing(scene) == before
    else:  # 4.5 keeps the tree it made for use_nodes, empty and switched off
        after = helpers.dump_compositing(scene)
        assert after["compositor"]["nodes"] == {} and after["use_nodes"] is False
        assert {k: v for k, v in after.items() if k != "compositor"} == \
            {k: v for k, v in before.items() if k != "compositor"}


def test_removing_when_there_is_no_pass_does_nothing(api, scene):
    small_scene(scene)
    before = helpers.dump_compositing(scene)
    api.remove_color_pass(scene)
    assert helpers.dump_compositing(scene) == before


def png_text(path):
    return PILImage.open(path).text


def exr_string_attributes(path):
    """The string attributes of an OpenEXR header (name\\0 type\\0 size value ...)."""
    data = open(path, "rb").read()
    position, attributes = 8, {}
    while data[position] != 0:
        name_end = data.index(b"\0", position)
        type_end = data.index(b"\0", name_end + 1)
        size = struct.unpack("<i", data[type_end + 1:type_end + 5])[0]
        value = data[type_end + 5:type_end + 5 + size]
        if data[name_end + 1:type_end] == b"string":
            attributes[data[position:name_end].decode()] = value.decode(errors="replace")
        position = type_end + 5 + size
    return attributes


def test_files_written_under_the_pass_carry_a_note(api, scene):
    small_scene(scene)
    helpers.add_uv_plane(scene, None)
    api.color_pass(scene, encoding="LINEAR", storage_bits=5, storage_encoding="LINEAR", deficiency="TRITAN")
    _, png = helpers.render(scene, "noted", file_format="PNG")
    _, exr = helpers.render(scene, "noted")
    expected = "Shading Lab colour pass: encoding LINEAR, storage 5-bit LINEAR, TRITAN severity 1 (BRETTEL1997)"
    assert png_text(png).get("Note") == expected
    assert expected in exr_string_attributes(exr).values()
    api.remove_color_pass(scene)
    _, png = helpers.render(scene, "not-noted", file_format="PNG")
    assert "Note" not in png_text(png)


def test_saved_file_renders_the_same_without_the_addon(api, scene, tmp_path):
    small_scene(scene)
    material = api.blinn_phong_material(scene=scene, diffuse=(0.8, 0.3, 0.1))
    helpers.add_sphere(scene, material, radius=0.9)
    helpers.add_light(scene, "SUN", rotation=(0.3, 0.4, 0.0))
    api.color_pass(scene, encoding="GAMMA", storage_bits=3, deficiency="PROTAN", severity=0.6, compare=0.4)
    scene.render.image_settings.file_format = "PNG"
    ours, _ = helpers.render(scene, "pass-farm", file_format="PNG")
    blend = tmp_path / "pass.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend), copy=True)
    helpers.run_blender("render_file.py", blend, tmp_path / "farm.png")
    assert np.array_equal(helpers.load_pixels(tmp_path / "farm.png"), ours)


BAD = [
    ("encoding", "SRGB2"), ("storage_encoding", "GAMMA"), ("gamma", 0.0), ("gamma", -2.2), ("gamma", math.nan),
    ("gamma", math.inf), ("storage_bits", -1), ("storage_bits", 17), ("storage_bits", 2.5), ("compare", 0.0),
    ("compare", 1.0), ("compare", 1.5), ("difference_gain", math.nan), ("deficiency", "BLUE"),
    ("method", "GIMP"), ("severity", 1.5), ("severity", -0.1), ("severity", math.nan),
]


@pytest.mark.parametrize("keyword,value", BAD)
def test_bad_input_changes_nothing(api, scene, keyword, value):
    small_scene(scene)
    user_compositor(scene)
    before = helpers.dump_compositing(scene)
    with pytest.raises(ValueError, match=bad_input.named(keyword, value, "expected")):
        api.color_pass(scene, **{keyword: value})
    assert helpers.dump_compositing(scene) == before


def test_unmodelled_method_and_unsupported_view_are_refused(api, scene):
    small_scene(scene)
    before = helpers.dump_compositing(scene)
    with pytest.raises(ValueError, match=bad_input.named("method", "VIENOT1999", "does not model deficiency='TRITAN' "
                                                         r"\(it models PROTAN, DEUTAN\); use method=")):
        api.color_pass(scene, deficiency="TRITAN", method="VIENOT1999")
    with pytest.raises(ValueError, match=bad_input.named("method", "MACHADO2009", "does not model deficiency='ACHROMAT'"
                                                         ".*; use method='AUTO'")):
        api.color_pass(scene, deficiency="ACHROMAT", method="MACHADO2009")
    scene.display_settings.display_device = "Display P3" if compat.IS_5 else "Display P3"
    with pytest.raises(ValueError, match=bad_input.named("scene", scene.name, "display device 'Display P3'")):
        api.color_pass(scene)
    scene.display_settings.display_device = "sRGB"
    assert helpers.dump_compositing(scene) == before


@pytest.mark.parametrize("output_node", ["removed", "unlinked"])
def test_compositor_without_a_connected_output_is_refused(api, scene, output_node):
    """Render Layers feeds a Blur, but nothing reaches the output: the pass has nowhere to go
    (a Blur's bl_idname sorts before both output kinds, so it must not be taken for one)."""
    small_scene(scene)
    tree = user_compositor(scene, effects=False)
    output = next(node for node in tree.nodes if node.bl_idname in ("NodeGroupOutput", "CompositorNodeComposite"))
    blur = tree.nodes.new("CompositorNodeBlur")
    tree.links.new(tree.nodes["Render Layers"].outputs["Image"], blur.inputs["Image"])
    if output_node == "removed":
        tree.nodes.remove(output)
    else:
        tree.links.remove(output.inputs[0].links[0])
    before = helpers.dump_compositing(scene)
    with pytest.raises(ValueError, match=bad_input.named("scene", scene.name,
                                                         "its compositor has no connected output to pass through")):
        api.color_pass(scene)
    assert helpers.dump_compositing(scene) == before


def test_linked_scene_is_refused(api, scene, tmp_path):
    small_scene(scene)
    library = tmp_path / "library.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(library), copy=True)
    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    with bpy.data.libraries.load(str(library), link=True) as (source, target):
        target.scenes = [source.scenes[0]]
    linked = next(s for s in bpy.data.scenes if s.library is not None)
    with pytest.raises(ValueError, match=bad_input.named("scene", linked.name, "is linked from library")):
        api.color_pass(linked)
