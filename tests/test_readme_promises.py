"""README promises no other file held (docs/testing.md lists them): the factory scene's 1000 W
light gives I = its colour, and a sun has no attenuation; the colour pass applies the
colour-vision model, then storage quantisation, then the encoding, in that order;
restore_material puts back the material's own render settings; the model is local (no shadows,
no bounced light), and a Blinn-Phong surface lights nothing (black to diffuse rays, not sampled
as a light) but shows in a mirror; and the Scripting section's example runs as written."""

import re

import bpy
import numpy as np

import helpers
from conftest import PACKAGE, extension_module
from helpers import assert_matches_reference, make, stage
from test_promise_table import README
from test_color_pass import TOLERANCE_CODES, assert_codes, contract, known_linear_colors

colour = extension_module("addon.maths.colour_science").import_colour()


def test_the_factory_scenes_1000_w_light_gives_i_equal_to_its_colour(api):
    bpy.ops.wm.read_homefile(use_factory_startup=True)
    scene = bpy.context.scene
    light = bpy.data.objects["Light"]
    bpy.data.objects.remove(bpy.data.objects["Cube"])
    light.data.color = (1.0, 0.7, 0.4)  # so that I = its colour shows per channel
    assert (light.data.type, light.data.energy) == ("POINT", 1000.0)
    stage(scene)
    make(api, scene)
    assert {key: light.data[f"shading_lab_{key}"] for key in ("intensity", "constant", "linear", "quadratic")} == \
        dict(intensity=1.0, constant=1.0, linear=0.0, quadratic=0.0)  # I = colour x 1 / 1: the reference's light
    assert_matches_reference(scene, {}, "factory-light", lights=[light])


def test_the_pass_applies_the_deficiency_then_storage_then_the_encoding(api, scene):
    rgb = helpers.known_colors_scene(scene, known_linear_colors())
    settings = dict(encoding="GAMMA", gamma=1.8, storage_bits=4, storage_encoding="LINEAR")
    api.color_pass(scene, deficiency="DEUTAN", severity=0.5, method="MACHADO2009", **settings)
    codes, _ = helpers.render_codes(scene, "pass-order")
    machado = colour.blindness.matrix_cvd_Machado2009("Deuteranomaly", 0.5)  # a table step: exact
    seen = np.clip(np.clip(rgb, 0.0, 1.0) @ machado.T, 0.0, 1.0)
    expected = contract(seen, **settings)
    assert_codes(codes, expected, "deficiency, then 4-bit linear storage, then gamma 1.8")
    stored_first = np.clip(np.floor(np.clip(rgb, 0, 1) * 15 + 0.5) / 15 @ machado.T, 0.0, 1.0)
    wrong_order = np.floor(255.0 * stored_first ** (1 / 1.8) + 0.5)
    assert np.abs(wrong_order - expected).max() > 10 * TOLERANCE_CODES, "the order should show in the codes"


def test_restore_material_puts_back_its_render_settings(api, scene):
    material, _tree = helpers.new_material("Mine", empty=False)
    material.cycles.emission_sampling = "FRONT"
    material.use_backface_culling = True
    before = helpers.dump_rna(material), helpers.dump_rna(material.cycles)
    api.convert_material(material, scene=scene)
    assert material.cycles.emission_sampling == "NONE", "a Blinn-Phong material is not sampled as a light"
    api.restore_material(material)
    assert (helpers.dump_rna(material), helpers.dump_rna(material.cycles)) == before


def diffuse_material(name, color):
    material, tree = helpers.new_material(name)
    bsdf = tree.nodes.new("ShaderNodeBsdfDiffuse")
    bsdf.inputs["Color"].default_value = (*color, 1.0)
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(bsdf.outputs[0], output.inputs["Surface"])
    return material


TOLERANCE_SAME_RENDER = 1e-6
"""Two renders of the same shading in one process (measured: 0 on 5.0.1; the suite's habit for
renders compared across scenes is 1e-6)."""


def test_a_local_model_has_no_shadows_and_no_bounced_light(api, scene):
    """A point light to the right, and between it and the sphere (out of the camera's view) a
    bright emitting wall: it blocks the light and would bounce light onto a BSDF; the
    Blinn-Phong sphere and back plane render the same with it and without it, while a Diffuse
    BSDF sphere in the same place does not (the wall really is in the way)."""
    stage(scene, ortho=True)  # sees x, y in [-2, 2]
    material = make(api, scene)
    helpers.add_light(scene, "POINT", location=(5.0, 0.0, 0.0))
    open_, _ = helpers.render(scene, "local-open")
    wall = helpers.add_plane(scene, helpers.emission_material("Wall", (1.0, 1.0, 1.0), 5.0), location=(3.0, 0.0, 0.0),
                             size=6.0)
    wall.rotation_euler = (0.0, np.pi / 2, 0.0)
    blocked, _ = helpers.render(scene, "local-blocked")
    assert np.abs(blocked - open_).max() <= TOLERANCE_SAME_RENDER
    assert open_[..., :3].max() > 0.1, "the light should light the sphere"
    sphere = next(obj for obj in scene.objects if obj.type == "MESH" and obj.data.materials[0] == material
                  and obj.location.z == 0.0)
    sphere.data.materials[0] = diffuse_material("Diffuse", (0.8, 0.8, 0.8))
    with_bsdf, _ = helpers.render(scene, "local-bsdf-blocked")
    wall.hide_render = True
    without_wall, _ = helpers.render(scene, "local-bsdf-open")
    assert np.abs(with_bsdf - without_wall).max() > 0.05, "the wall should shadow and light a BSDF"


def test_a_blinn_phong_surface_is_black_to_diffuse_rays_and_not_a_light(api, scene):
    """A Diffuse BSDF back plane next to a bright Blinn-Phong sphere renders as next to a black
    sphere of the same shape: the sphere lights nothing."""
    stage(scene)
    back = helpers.add_plane(scene, diffuse_material("Floor", (0.8, 0.8, 0.8)), location=(0.0, 0.0, -1.5), size=8.0)
    helpers.add_light(scene, "SUN", rotation=(0.4, 0.7, 0.0))
    bright = api.blinn_phong_material("Bright", scene=scene, ambient=(1.0, 1.0, 1.0), emission=(2.0, 2.0, 2.0))
    sphere = helpers.add_sphere(scene, bright, radius=1.2)
    with_blinn_phong, _ = helpers.render(scene, "seen-blinn-phong")
    sphere.data.materials[0] = helpers.emission_material("Black", (0.0, 0.0, 0.0), 0.0)
    with_black, _ = helpers.render(scene, "seen-black")
    probes = helpers.probe(scene, "seen")
    plane_pixels = probes["Position"][..., 2] < -1.0
    assert plane_pixels.sum() > 0.3 * plane_pixels.size and back.name in scene.objects
    difference = np.abs(with_blinn_phong - with_black)[plane_pixels]
    assert difference.max() <= TOLERANCE_SAME_RENDER
    assert with_blinn_phong[~plane_pixels & probes["hit"]][..., :3].min() > 1.0, "the sphere itself is bright"
    sphere.data.materials[0] = helpers.emission_material("Glow", (1.0, 1.0, 1.0), 3.0)
    with_glow, _ = helpers.render(scene, "seen-glow")
    assert np.abs(with_glow - with_black)[plane_pixels].max() > 0.01, "a plain emission would light the plane"


def test_a_mirror_shows_a_blinn_phong_surface_as_the_camera_sees_it(api, scene):
    """An orthographic camera looks down at a sharp mirror; above the camera a Blinn-Phong
    ceiling (ambient and emission only: L is the same from every side) fills the reflection.
    Each mirrored pixel is L = ka Ia + emission, by hand."""
    helpers.exact_cycles(scene, 32, 32)
    helpers.add_camera(scene, (0.0, 0.0, 4.0), ortho_scale=3.0)
    material, tree = helpers.new_material("Mirror")
    glossy = tree.nodes.new("ShaderNodeBsdfGlossy")
    glossy.inputs["Roughness"].default_value = 0.0
    glossy.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(glossy.outputs[0], output.inputs["Surface"])
    helpers.add_plane(scene, material, size=6.0)
    ambient, ambient_light, emission = (0.3, 0.2, 0.1), (1.0, 0.5, 2.0), (0.05, 0.1, 0.02)
    ceiling = helpers.add_plane(scene, api.blinn_phong_material(
        "Ceiling", scene=scene, ambient=ambient, ambient_light=ambient_light, emission=emission),
        location=(0.0, 0.0, 8.0), size=20.0)
    ceiling.rotation_euler = (np.pi, 0.0, 0.0)
    pixels, _ = helpers.render(scene, "mirror")
    expected = np.multiply(ambient, ambient_light) + emission
    assert np.abs(pixels[..., :3] - expected).max() <= helpers.TOLERANCE_FLOAT32 * max(1.0, expected.max())


def test_a_sun_has_no_attenuation(api, scene):
    stage(scene)
    make(api, scene)
    sun = helpers.add_light(scene, "SUN", rotation=(0.4, 0.7, 0.0))
    unattenuated, _ = helpers.render(scene, "sun-unattenuated")
    api.set_classic_light(sun, constant=2.0, linear=0.5, quadratic=0.25)
    attenuated, _ = helpers.render(scene, "sun-with-constants")
    assert np.abs(attenuated - unattenuated).max() <= TOLERANCE_SAME_RENDER
    assert unattenuated[..., :3].max() > 0.1, "the sun should light the stage"


README_MODULE = "bl_ext.user_default.shading_lab"
"""The example imports the installed extension; the suite's copy is PACKAGE."""
EXAMPLE_MATERIAL = dict(diffuse=(0.8, 0.1, 0.05), specular=(0.6, 0.6, 0.6))
"""The example's material, as README.md writes it (the shininess is each render's p)."""
EXAMPLE_SHININESS = (8, 32, 128)
EXAMPLE_SIZE = 16
EXAMPLE_LENS = 120.0
"""The factory camera zoomed in so that the cube fills most of the frame (the reference check's need)."""


def scripting_example():
    code = re.search(r"^## Scripting\n+```python\n(.*?)^```", README.read_text(), re.MULTILINE | re.DOTALL)[1]
    assert code.count(README_MODULE) == 1
    return code.replace(README_MODULE, PACKAGE)


def test_the_scripting_example_runs_as_written(api, tmp_path):
    """The README's example, its one substitution the module path, in the factory scene (the
    active Cube, "Light"), saved so that its "//" paths land in tmp_path, rendered by exact
    Cycles at 16x16 with the Standard view. Each PNG must be the pass's contract (Machado's
    deuteranomaly at 0.6, then sRGB) applied to the render of the plastic at that p, which must
    match the reference model (rendered after the example, so a pass left in place fails it)."""
    bpy.ops.wm.read_homefile(use_factory_startup=True)
    scene = bpy.context.scene
    helpers.exact_cycles(scene, EXAMPLE_SIZE, EXAMPLE_SIZE)
    scene.camera.data.lens = EXAMPLE_LENS
    bpy.ops.wm.save_as_mainfile(filepath=str(tmp_path / "example.blend"))
    exec(compile(scripting_example(), "README.md (Scripting)", "exec"), {})

    written = [tmp_path / f"deutan_p{p}.png" for p in EXAMPLE_SHININESS]
    assert all(path.exists() for path in written), sorted(tmp_path.iterdir())
    plastic = bpy.data.materials["Plastic"]
    assert bpy.data.objects["Cube"].active_material == plastic
    machado = colour.blindness.matrix_cvd_Machado2009("Deuteranomaly", 0.6)  # a table step: AUTO's choice
    for p, path in zip(EXAMPLE_SHININESS, written):
        api.update_blinn_phong_material(plastic, shininess=float(p))
        linear, _reference, _hit = assert_matches_reference(scene, dict(EXAMPLE_MATERIAL, shininess=float(p)),
                                                            f"example-p{p}")
        seen = np.clip(np.clip(linear[..., :3], 0.0, 1.0) @ machado.T, 0.0, 1.0)
        assert_codes(helpers.load_pixels(path)[..., :3], contract(seen), path.name)
