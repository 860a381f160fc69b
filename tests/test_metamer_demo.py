"""The metamer demo through the batch command (README, "Batch renders": --vary illuminant): two
spheres whose kd come from a ColorChecker patch and its metamer (api.metamer) under the lamp, lit
by a sun whose colour is the lamp's; the batch re-lights the saved file with each illuminant and
the two spheres are the same colour under D65 and clearly different under A, measured on the
renders with colour-science's CIELAB and CIEDE2000. Also scene/reflectance.relight directly."""

import json
import bpy
import numpy as np
import pytest

import helpers
from conftest import extension_module
from test_batch import codes, run_ok
from test_figures import light_white_xyz

colour_science = extension_module("addon.maths.colour_science")
srgb = extension_module("addon.maths.srgb")
srgb_colour_space = extension_module("addon.maths.srgb_colour_space")
scene_reflectance = extension_module("addon.scene.reflectance")
scene_spectral = extension_module("addon.scene.spectral")

PATCH = "ColorChecker N Ohta/neutral 8 (.23 D)"
SIZE = 48
CENTRES = (-1.05, 1.05)
ORTHO_SCALE = 4.4
# The issue's bounds, CIEDE2000 between the spheres' centre pixels (n.l = 1): measured 0 under D65
# (identical codes), 18.7 under A and 10.3 under FL2 on 5.0.1.
MATCH_DELTA_E = 0.5
DIFFER_DELTA_E = 5.0
TOLERANCE_FLOAT32 = 1e-6  # colours held in float32


def metamer_scene(api, scene):
    helpers.exact_cycles(scene, 2 * SIZE, SIZE)
    helpers.standard_view(scene)
    helpers.add_camera(scene, ortho_scale=ORTHO_SCALE)
    sun = helpers.add_light(scene, "SUN", name="Lamp")
    api.light_color_from_spectrum(sun, illuminant="D65")
    metamer = api.metamer(PATCH, illuminant="D65", method="BLACK", test="A")
    for name, x, reflectance in zip(("Patch", "Metamer"), CENTRES, (PATCH, metamer)):
        material = api.blinn_phong_material(name, scene=scene, terms=("DIFFUSE",))
        api.material_color_from_spectrum(material, reflectance=reflectance, illuminant="D65")
        helpers.add_sphere(scene, material, location=(x, 0.0, 0.0), radius=0.95, name=name)
    return sun


def sphere_difference(image, lamp):
    """CIEDE2000 between the two spheres' centre pixels, in CIELAB with the lamp's white (the sun's
    colour at its largest component 1, by colour-science: test_figures.light_white_xyz)."""
    colour = colour_science.import_colour()
    matrix = srgb_colour_space.XYZ_TO_LINEAR_SRGB
    white = light_white_xyz(lamp)
    height, width = image.shape[:2]
    labs = []
    for x in CENTRES:
        linear = srgb.srgb_decode(image[height // 2, int(width / 2 + x / ORTHO_SCALE * width)] / 255)
        labs.append(colour.XYZ_to_Lab(np.linalg.solve(matrix, linear) / white[1], colour.XYZ_to_xy(white)))
    return float(colour.delta_E(*labs, method="CIE 2000"))


def test_the_batch_varies_the_illuminant_of_the_metamer_demo(api, scene, tmp_path):
    metamer_scene(api, scene)
    path = tmp_path / "metamers.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path), copy=True)
    out = tmp_path / "out"
    run_ok("render", "--blend", path, "--out", out, "--vary", "illuminant=D65,A,FL2")
    manifest = json.loads((out / "manifest.json").read_text())
    assert [v["parameters"] for v in manifest["variants"]] == [
        {"illuminant": "D65"}, {"illuminant": "A"}, {"illuminant": "FL2"}]
    d65, a, fl2 = (codes(out / v["file"]) for v in manifest["variants"])
    assert sphere_difference(d65, "D65") < MATCH_DELTA_E
    assert sphere_difference(a, "A") > DIFFER_DELTA_E
    assert sphere_difference(fl2, "FL2") > DIFFER_DELTA_E


def test_relight_sets_every_light_and_re_evaluates_every_spectral_coefficient(api, scene):
    sun = metamer_scene(api, scene)
    sun.data[scene_spectral.SPECTRUM_KEY] = json.dumps({**json.loads(sun.data[scene_spectral.SPECTRUM_KEY]),
                                                        "scale": "Y"})
    scene_reflectance.relight(scene, "A")
    np.testing.assert_allclose(tuple(sun.data.color), extension_module("addon.maths.spectral").light_color(
        illuminant="A", scale="Y"), rtol=0, atol=TOLERANCE_FLOAT32)  # its remembered scale kept
    material = bpy.data.materials["Patch"]
    record = json.loads(material[scene_spectral.SPECTRUM_KEY])["DIFFUSE"]
    assert record["reflectance"]["source"] == PATCH and record["illuminant"]["source"] == "A"
    socket = extension_module("addon.params.material").BY_KEYWORD["diffuse"].socket
    kd = tuple(extension_module("addon.scene.materials").group_node(material).inputs[socket].default_value)[:3]
    np.testing.assert_allclose(kd, api.reflectance_color(PATCH, illuminant="A"), rtol=0, atol=TOLERANCE_FLOAT32)
    scene_reflectance.relight(scene, 3000.0)
    assert json.loads(sun.data[scene_spectral.SPECTRUM_KEY])["source"] == {"temperature": 3000.0}


def test_relight_with_a_bad_illuminant_changes_nothing(api, scene):
    sun = metamer_scene(api, scene)
    before = dict(sun.data.items()), tuple(sun.data.color), bpy.data.materials["Patch"][scene_spectral.SPECTRUM_KEY]
    with pytest.raises(ValueError, match="illuminant='D99'"):
        scene_reflectance.relight(scene, "D99")
    assert (dict(sun.data.items()), tuple(sun.data.color), bpy.data.materials["Patch"][scene_spectral.SPECTRUM_KEY]) \
        == before
