"""README promises no other file held (docs/testing.md lists them): the factory scene's 1000 W
light gives I = its colour; the colour pass applies the colour-vision model, then storage
quantisation, then the encoding, in that order; restore_material puts back the material's own
render settings."""

import importlib

import bpy
import numpy as np

import helpers
from conftest import PACKAGE
from helpers import assert_matches_reference, make, stage
from test_color_pass import TOLERANCE_CODES, assert_codes, contract, known_linear_colors

colour = importlib.import_module(f"{PACKAGE}.addon.maths.colour_science").import_colour()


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
