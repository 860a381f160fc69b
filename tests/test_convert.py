"""A faithful Convert (issue #15): a user's Principled BSDF, Diffuse BSDF, Glossy BSDF or
Emission becomes a Blinn-Phong material with the coefficients the README's material section
documents (links stay links), what cannot be carried is reported in the UI's words, Switch Back
is exact and Undo works. The textured case is rendered with Cycles and compared, pixel for
pixel, with the reference model fed the texture's own colours (tests/helpers.py's settings)."""


import bpy
import numpy as np
import pytest

import helpers
from extension_loader import extension_module
from test_undo import assert_undo_and_redo, button

materials = extension_module("addon.scene.materials")
bp_spec = extension_module("node_groups.blinn_phong")

TEXELS = np.array([  # 4 x 4 linear colours, row 0 at the top of the image as the camera sees it
    [(0.9, 0.1, 0.1), (0.1, 0.8, 0.2), (0.2, 0.3, 0.9), (0.9, 0.9, 0.1)],
    [(0.5, 0.5, 0.5), (0.05, 0.05, 0.05), (0.8, 0.4, 0.0), (0.0, 0.6, 0.7)],
    [(0.3, 0.1, 0.6), (1.0, 1.0, 1.0), (0.6, 0.2, 0.3), (0.2, 0.9, 0.9)],
    [(0.7, 0.7, 0.2), (0.1, 0.3, 0.1), (0.4, 0.0, 0.8), (0.25, 0.5, 0.75)],
])
PIXELS_PER_TEXEL = 12
SIZE = TEXELS.shape[0] * PIXELS_PER_TEXEL
ROUGHNESS = 0.3
EXPECTED_SHININESS = 2.0 / ROUGHNESS**4 - 2.0  # 244.91: Walter et al. 2007, alpha = roughness^2
EMISSION_COLOR, EMISSION_STRENGTH = (0.1, 0.05, 0.02), 2.0
NORMAL_MAP_COLOR = (0.8, 0.5, 0.9)  # tangent space (0.6, 0, 0.8): the plane's T = +X, B = +Y, N = +Z
MAPPED_NORMAL = (0.6, 0.0, 0.8)
# Socket values are float32 (roughness 0.3 is 0.30000001): p is within 2e-7 of the hand value.
TOLERANCE_SOCKET = 1e-6
TOLERANCE_RENDER = helpers.TOLERANCE_HIGH_EXPONENT  # p = 245: float32 n.h error times p; measured 6.7e-5
# (a quarter of what this allows) on 4.5.17 and 5.0.1


def texture_image():
    image = bpy.data.images.new("Texels", 4, 4, float_buffer=True, alpha=True)
    rgba = np.concatenate([TEXELS, np.ones((4, 4, 1))], axis=-1)[::-1]  # Blender's row 0 is the bottom
    image.pixels.foreach_set(rgba.astype(np.float32).ravel())
    return image


def textured_principled():
    """The issue's material: an image on Base Color (Closest), a normal map, roughness 0.3, emission."""
    material, tree = helpers.new_material("Textured")
    principled = tree.nodes.new("ShaderNodeBsdfPrincipled")
    texture = tree.nodes.new("ShaderNodeTexImage")
    texture.image = texture_image()
    texture.interpolation = "Closest"
    texture.extension = "EXTEND"
    normal_map = tree.nodes.new("ShaderNodeNormalMap")
    normal_map.uv_map = "UVMap"
    normal_map.inputs["Color"].default_value = (*NORMAL_MAP_COLOR, 1.0)
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(texture.outputs["Color"], principled.inputs["Base Color"])
    tree.links.new(normal_map.outputs["Normal"], principled.inputs["Normal"])
    tree.links.new(principled.outputs["BSDF"], output.inputs["Surface"])
    principled.inputs["Roughness"].default_value = ROUGHNESS
    principled.inputs["Emission Color"].default_value = (*EMISSION_COLOR, 1.0)
    principled.inputs["Emission Strength"].default_value = EMISSION_STRENGTH
    texture.location, normal_map.location, output.location = (-400, 200), (-400, -200), (300, 0)
    return material


def textured_scene(scene, material):
    helpers.exact_cycles(scene, SIZE, SIZE)
    helpers.add_uv_plane(scene, material, size=(2.0, 2.0))
    helpers.add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=2.0)
    # The mirror direction of v = +Z about the mapped normal is (0.96, 0, 0.28): a light along it
    # from the plane's centre puts the highlight there.
    helpers.add_light(scene, "POINT", location=(1.92, 0.0, 0.56))


def output_state(tree):
    return {node.name: (node.is_active_output, node.target) for node in tree.nodes
            if node.bl_idname == "ShaderNodeOutputMaterial"}


def material_state(material):
    return (helpers.dump_tree(material.node_tree), output_state(material.node_tree),
            helpers.dump_rna(material.cycles), sorted(material.keys()))


def linked_from(socket):
    return socket.links[0].from_node if socket.is_linked else None


def rgb(socket):
    return tuple(socket.default_value)[:3]


# -- the textured Principled material --------------------------------------------------
def test_textured_principled_converts_and_renders_the_texture_under_the_formula(api, scene):
    material = textured_principled()
    textured_scene(scene, material)
    not_carried = api.convert_material(material, scene=scene)
    assert not_carried == []
    node = materials.group_node(material)
    tree = material.node_tree
    shininess = node.inputs["Shininess"].default_value
    assert shininess == pytest.approx(EXPECTED_SHININESS, rel=TOLERANCE_SOCKET)
    assert 0.0 <= shininess <= bp_spec.SHININESS_UI_MAX
    assert linked_from(node.inputs["Diffuse"]) == tree.nodes["Image Texture"]
    assert linked_from(node.inputs["Normal"]) == tree.nodes["Normal Map"]
    ambient = linked_from(node.inputs["Ambient"])  # ka = kd / 4: a Scale node fed by the same texture
    assert ambient.operation == "SCALE" and linked_from(ambient.inputs[0]) == tree.nodes["Image Texture"]
    assert ambient.inputs["Scale"].default_value == pytest.approx(0.25)
    specular = 0.04 * (shininess + 2.0) / 8.0  # F0 of IOR 1.5, level 0.5, white tint; ks = F0 (p + 2) / 8
    assert rgb(node.inputs["Specular"]) == pytest.approx((specular,) * 3, rel=TOLERANCE_SOCKET)
    emission = tuple(c * EMISSION_STRENGTH for c in EMISSION_COLOR)
    assert rgb(node.inputs["Emission"]) == pytest.approx(emission, rel=TOLERANCE_SOCKET)

    pixels, _ = helpers.render(scene, "convert-textured")
    probes = helpers.probe(scene, "convert-textured")
    scene.view_layers[0].update()
    kd = np.repeat(np.repeat(TEXELS, PIXELS_PER_TEXEL, axis=0), PIXELS_PER_TEXEL, axis=1)
    bp = helpers.reference_model()
    model = bp.Material(ambient=0.25 * kd, diffuse=kd, specular=(specular,) * 3, shininess=EXPECTED_SHININESS,
                        emission=emission)
    normal = np.broadcast_to(MAPPED_NORMAL, probes["Normal"].shape)
    lights = [helpers.reference_light(o) for o in scene.objects if o.type == "LIGHT"]
    reference = bp.shade(probes["Position"], normal, probes["Incoming"], probes["Backfacing"], lights, model,
                         bp.Options())["color"]
    assert probes["hit"].all(), "the plane fills the frame"
    error = np.abs(pixels[..., :3] - reference)
    allowed = TOLERANCE_RENDER * np.maximum(1.0, np.abs(reference))
    assert np.all(error <= allowed), f"max |error| {error.max():.3g}"
    highlight = reference - bp.shade(probes["Position"], normal, probes["Incoming"], probes["Backfacing"], lights,
                                     bp.Material(ambient=0.25 * kd, diffuse=kd, specular=(0.0,) * 3,
                                                 emission=emission), bp.Options())["color"]
    assert highlight.max() > 0.5, "the highlight of p = 245 is in view"
    texel_means = pixels[..., :3].reshape(4, PIXELS_PER_TEXEL, 4, PIXELS_PER_TEXEL, 3).mean(axis=(1, 3))
    assert np.argmax(texel_means[0, 0]) == 0 and np.argmax(texel_means[0, 1]) == 1  # red, green texels


def test_restore_after_a_textured_convert_is_exact(api, scene):
    material = textured_principled()
    textured_scene(scene, material)
    before = material_state(material)
    api.convert_material(material, scene=scene)
    assert material_state(material) != before
    api.restore_material(material)
    assert material_state(material) == before


# -- the other surfaces ------------------------------------------------------------------------
def single_shader(kind, **values):
    material, tree = helpers.new_material(kind)
    shader = tree.nodes.new(kind)
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(shader.outputs[0], output.inputs["Surface"])
    for name, value in values.items():
        shader.inputs[name].default_value = value
    return material, tree, shader


def test_diffuse_bsdf_gives_kd_and_ka_and_reports_its_roughness(api, scene):
    material, _tree, _shader = single_shader("ShaderNodeBsdfDiffuse", Color=(0.2, 0.5, 0.7, 1.0), Roughness=0.4)
    assert api.convert_material(material, scene=scene) == ["Roughness"]
    node = materials.group_node(material)
    assert rgb(node.inputs["Diffuse"]) == pytest.approx((0.2, 0.5, 0.7), rel=TOLERANCE_SOCKET)
    assert rgb(node.inputs["Ambient"]) == pytest.approx((0.05, 0.125, 0.175), rel=TOLERANCE_SOCKET)
    assert rgb(node.inputs["Specular"]) == (0.0, 0.0, 0.0) and rgb(node.inputs["Emission"]) == (0.0, 0.0, 0.0)


def test_glossy_bsdf_gives_ks_and_p_and_a_linked_color_stays_linked(api, scene):
    material, tree, shader = single_shader("ShaderNodeBsdfGlossy", Roughness=0.5)
    color = tree.nodes.new("ShaderNodeRGB")
    color.outputs[0].default_value = (0.9, 0.6, 0.3, 1.0)
    tree.links.new(color.outputs[0], shader.inputs["Color"])
    assert api.convert_material(material, scene=scene) == []
    node = materials.group_node(material)
    assert node.inputs["Shininess"].default_value == pytest.approx(30.0, rel=TOLERANCE_SOCKET)  # 2 / 0.5^4 - 2
    scale = linked_from(node.inputs["Specular"])  # ks = Color (p + 2) / 8 = 4 Color
    assert linked_from(scale.inputs[0]) == color and scale.inputs["Scale"].default_value == pytest.approx(4.0)
    for name in ("Diffuse", "Ambient", "Emission"):
        assert rgb(node.inputs[name]) == (0.0, 0.0, 0.0) and not node.inputs[name].is_linked


def test_emission_gives_e_and_a_linked_strength_stays_linked(api, scene):
    material, _tree, _shader = single_shader("ShaderNodeEmission", Color=(1.0, 0.5, 0.25, 1.0), Strength=3.0)
    assert api.convert_material(material, scene=scene) == []
    node = materials.group_node(material)
    assert rgb(node.inputs["Emission"]) == pytest.approx((3.0, 1.5, 0.75), rel=TOLERANCE_SOCKET)
    for name in ("Diffuse", "Ambient", "Specular"):
        assert rgb(node.inputs[name]) == (0.0, 0.0, 0.0)
    linked, tree, shader = single_shader("ShaderNodeEmission", Color=(1.0, 0.5, 0.25, 1.0))
    strength = tree.nodes.new("ShaderNodeValue")
    tree.links.new(strength.outputs[0], shader.inputs["Strength"])
    api.convert_material(linked, scene=scene)
    scale = linked_from(materials.group_node(linked).inputs["Emission"])
    assert linked_from(scale.inputs["Scale"]) == strength
    assert tuple(scale.inputs[0].default_value) == pytest.approx((1.0, 0.5, 0.25))


def test_metallic_weights_kd_and_mixes_f0_with_the_base_color(api, scene):
    base = (0.9, 0.5, 0.1, 1.0)
    material, tree, shader = single_shader("ShaderNodeBsdfPrincipled", **{
        "Base Color": base, "Metallic": 0.5, "Roughness": 0.5})
    assert api.convert_material(material, scene=scene) == []
    node = materials.group_node(material)
    assert rgb(node.inputs["Diffuse"]) == pytest.approx((0.45, 0.25, 0.05), rel=TOLERANCE_SOCKET)  # (1 - m) base
    assert rgb(node.inputs["Ambient"]) == pytest.approx((0.1125, 0.0625, 0.0125), rel=TOLERANCE_SOCKET)
    # F0 = 0.5 x 0.04 + 0.5 x base = (0.47, 0.27, 0.07); ks = F0 (p + 2) / 8 = 4 F0 at p = 30
    assert rgb(node.inputs["Specular"]) == pytest.approx((1.88, 1.08, 0.28), rel=TOLERANCE_SOCKET)
    textured, tree, shader = single_shader("ShaderNodeBsdfPrincipled", Metallic=0.5)
    tree.links.new(tree.nodes.new("ShaderNodeRGB").outputs[0], shader.inputs["Base Color"])
    assert api.convert_material(textured, scene=scene) == ["Metallic (with a linked Base Color or Specular Tint)"]
    scale = linked_from(materials.group_node(textured).inputs["Diffuse"])
    assert scale.inputs["Scale"].default_value == pytest.approx(0.5)


def test_explicit_keywords_win_over_the_carried_values(api, scene):
    material, _tree, _shader = single_shader("ShaderNodeBsdfDiffuse", Color=(0.2, 0.5, 0.7, 1.0))
    api.convert_material(material, scene=scene, diffuse=(0.4, 0.4, 0.4), shininess=8.0)
    node = materials.group_node(material)
    assert rgb(node.inputs["Diffuse"]) == pytest.approx((0.4, 0.4, 0.4))
    assert rgb(node.inputs["Ambient"]) == pytest.approx((0.1, 0.1, 0.1))  # from the kd given
    assert node.inputs["Shininess"].default_value == 8.0


def test_what_cannot_be_carried_is_returned_in_the_uis_words(api, scene):
    material, tree, shader = single_shader("ShaderNodeBsdfPrincipled", **{
        "Alpha": 0.5, "Transmission Weight": 1.0, "Coat Weight": 0.2})
    tree.links.new(tree.nodes.new("ShaderNodeValue").outputs[0], shader.inputs["Roughness"])
    output = next(node for node in tree.nodes if node.bl_idname == "ShaderNodeOutputMaterial")
    tree.links.new(tree.nodes.new("ShaderNodeDisplacement").outputs[0], output.inputs["Displacement"])
    assert api.convert_material(material, scene=scene) == [
        "Displacement", "Alpha", "Transmission Weight", "Coat Weight", "Roughness (linked)"]
    mixed, tree, mix = single_shader("ShaderNodeMixShader")
    for index in (1, 2):
        tree.links.new(tree.nodes.new("ShaderNodeBsdfDiffuse").outputs[0], mix.inputs[index])
    assert api.convert_material(mixed, scene=scene) == ["Surface: Mix Shader"]


# -- the button ----------------------------------------------------------------------------------
def test_the_button_reports_what_was_not_carried(scene, capfd):
    material, *_ = single_shader("ShaderNodeBsdfPrincipled", **{"Alpha": 0.5, "Transmission Weight": 1.0})
    plane = helpers.add_plane(scene, material, name="Cube")
    with bpy.context.temp_override(object=plane, active_object=plane):
        assert bpy.ops.shading_lab.material_convert() == {"FINISHED"}
    reported = capfd.readouterr()
    assert "not carried: Alpha, Transmission Weight" in reported.out + reported.err


def test_undo_of_a_textured_convert(api, scene):
    material = textured_principled()
    textured_scene(scene, material)
    bpy.context.view_layer.objects.active = bpy.data.objects["Screen"]
    bpy.ops.ed.undo_push(message="stage")
    assert_undo_and_redo(lambda: button("material_convert"))
    bpy.ops.ed.undo()
    assert not materials.is_converted(bpy.data.materials["Textured"])


def test_the_buttons_preferences_give_the_options_and_what_the_material_does_not_say(scene):
    prefs = extension_module("addon.ui.preferences").get(bpy.context)
    material, *_ = single_shader("ShaderNodeBsdfDiffuse", Color=(0.2, 0.5, 0.7, 1.0))
    plane = helpers.add_plane(scene, material, name="Cube")
    prefs.diffuse, prefs.ambient_light, prefs.normalize = (0.9, 0.9, 0.9), (0.5, 0.6, 0.7), True
    try:
        with bpy.context.temp_override(object=plane, active_object=plane):
            assert bpy.ops.shading_lab.material_convert() == {"FINISHED"}
    finally:
        for key in ("diffuse", "ambient_light", "normalize"):
            prefs.property_unset(key)
    node = materials.group_node(material)
    assert rgb(node.inputs["Diffuse"]) == pytest.approx((0.2, 0.5, 0.7))  # the material's, not the preference's
    assert rgb(node.inputs["Ambient Light"]) == pytest.approx((0.5, 0.6, 0.7))
    assert node.inputs["Normalize"].default_value is True
