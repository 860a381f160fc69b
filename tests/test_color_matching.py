"""The colour matching experiment in Blender (addon/scene/color_matching.py, addon/api.py,
addon/ui/color_matching_ui.py): Match's weights reproduce the test light's XYZ (checked with
colour-science's own colour matching functions and primaries built from them), a test outside
the primaries' gamut puts the negative primary on the test half, the rendered halves match
after Match, the sliders, bad input, the greyed-out Match and its undo."""

import json
import math

import bpy
import numpy as np
import pytest
from bpy_extras.object_utils import world_to_camera_view
from mathutils import Vector

import bad_input
import helpers
from conftest import extension_module
from test_undo import assert_undo_and_redo, button

colour_science = extension_module("addon.maths.colour_science")
color_matching = extension_module("addon.scene.color_matching")

CMFS = "CIE 1931 2 Degree Standard Observer"
PRIMARY_WAVELENGTHS = (700.0, 546.1, 435.8)  # CIE 1931
TOLERANCE_MATCH = 1e-6  # the bound; measured 7.8e-16 (wavelengths) and 1.8e-12 (spectra A, FL2: sums ~1e4)
TOLERANCE_FLOAT32 = 1e-6  # emission colours are float32: 0.5 ulp of values <= 1 is 6e-8
TOLERANCE_RENDER = 1e-6  # Cycles at 1 sample shows a flat emission exactly (float32); the halves measured 0 apart
RENDER_SIZE = (48, 32)


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


def colour_primaries(colour):
    """XYZ of one unit of each CIE 1931 primary, as columns, from colour-science: its CMFs at
    700, 546.1 and 435.8 nm (linear interpolation), in the amounts that together match the
    equal-energy white (colour.normalised_primary_matrix), red's luminance 1."""
    cmfs = colour.MSDS_CMFS[CMFS].copy()
    cmfs.interpolator = colour.LinearInterpolator
    monochromatic = np.array([cmfs[w] for w in PRIMARY_WAVELENGTHS])
    matrix = colour.normalised_primary_matrix(colour.XYZ_to_xy(monochromatic), np.array([1 / 3, 1 / 3]))
    return matrix / matrix[1, 0]


def colour_test_xyz(colour, test):
    """colour-science's XYZ of the test: the CMFs at a whole wavelength, or the unnormalised sum
    of a spectrum with them at its 1 nm wavelengths (sd_to_XYZ under sd_ones, k = 100: the sum)."""
    if isinstance(test, float):
        return colour.wavelength_to_XYZ(test)
    sd = colour.SpectralDistribution(test[1], test[0])  # a new one: interpolated in place
    shape = colour.SpectralShape(max(math.ceil(sd.wavelengths[0]), 360), min(math.floor(sd.wavelengths[-1]), 830), 1)
    sd.interpolate(shape, interpolator=colour.LinearInterpolator)
    cmfs = colour.MSDS_CMFS[CMFS].copy().trim(shape)
    return colour.sd_to_XYZ(sd, cmfs, illuminant=colour.sd_ones(shape), method="Integration", k=100)


def colour_disc_colors(colour, test_xyz, weights):
    """Each half's colour as the README says it is shown, from colour-science: the halves' XYZ
    (negative weights on the test half) in linear Rec.709 (IEC's matrix), clipped at 0, scaled
    so that the matched colour's largest component is 1."""
    primaries, weights = colour_primaries(colour), np.asarray(weights)
    to_rgb = colour.RGB_COLOURSPACES["sRGB"].matrix_XYZ_to_RGB
    matched = test_xyz + primaries @ np.maximum(-np.linalg.solve(primaries, test_xyz), 0)
    scale = 1 / np.maximum(to_rgb @ matched, 0).max()
    test = test_xyz + primaries @ np.maximum(-weights, 0)
    mix = primaries @ np.maximum(weights, 0)
    return tuple(scale * np.maximum(to_rgb @ side, 0) for side in (test, mix))


def emission_color(scene, role):
    (obj,) = color_matching.objects(scene, role)
    (node,) = [n for n in obj.active_material.node_tree.nodes if n.bl_idname == "ShaderNodeEmission"]
    return np.array(node.inputs["Color"].default_value)[:3]


def illuminant(colour, name):
    sd = colour.SDS_ILLUMINANTS[name]
    return (sd.wavelengths.tolist(), sd.values.tolist())


TESTS = [450.0, 500.0, 520.0, 550.0, 600.0, 650.0, "A", "FL2", "narrow"]


def light_of(colour, key):
    if isinstance(key, float):
        return key
    if key == "narrow":  # a green from 510 to 520 nm: outside the primaries' gamut
        wavelengths = np.arange(400.0, 701.0)
        return (wavelengths.tolist(), ((wavelengths >= 510) & (wavelengths <= 520)).astype(float).tolist())
    return illuminant(colour, key)


# -- the weights ------------------------------------------------------------------------------------
@pytest.mark.parametrize("key", TESTS)
def test_match_weights_reproduce_the_test_lights_xyz(api, colour, scene, key):
    test = light_of(colour, key)
    experiment = api.color_matching_experiment(test)
    weights = api.match_colors(experiment)
    expected = colour_test_xyz(colour, test)
    print(f"{key}: {np.abs(colour_primaries(colour) @ weights - expected).max():.1e}")
    np.testing.assert_allclose(colour_primaries(colour) @ weights, expected, rtol=0, atol=TOLERANCE_MATCH)
    assert color_matching.record(experiment)["weights"] == list(weights)
    assert experiment.shading_lab_matching_settings.red == pytest.approx(weights[0], rel=1e-7)


@pytest.mark.parametrize("key", TESTS)
def test_the_halves_show_their_xyz_in_linear_rec709(api, colour, scene, key):
    test = light_of(colour, key)
    experiment = api.color_matching_experiment(test)
    weights = (0.05, 0.1, 0.02)
    api.update_color_matching(experiment, weights=weights)
    expected_test, expected_mix = colour_disc_colors(colour, colour_test_xyz(colour, test), weights)
    np.testing.assert_allclose(emission_color(experiment, "TEST"), expected_test, rtol=1e-6, atol=TOLERANCE_FLOAT32)
    np.testing.assert_allclose(emission_color(experiment, "MIX"), expected_mix, rtol=1e-6, atol=TOLERANCE_FLOAT32)


@pytest.mark.parametrize("key, negative", [(500.0, "Red"), (480.0, "Red"), ("narrow", "Red")])
def test_a_test_outside_the_gamut_has_a_negative_weight_added_to_the_test_half(api, colour, scene, key, negative):
    """At 500 nm the CIE 1931 red function is negative: the match is test + |r| red = g green +
    b blue, so the test half shows the test light plus that much red, and the mix half only
    green and blue; both have the same XYZ."""
    test = light_of(colour, key)
    experiment = api.color_matching_experiment(test)
    red, green, blue = api.match_colors(experiment)
    assert red < 0 < green and blue > 0
    primaries, test_xyz = colour_primaries(colour), colour_test_xyz(colour, test)
    np.testing.assert_allclose(test_xyz + abs(red) * primaries[:, 0], green * primaries[:, 1] + blue * primaries[:, 2],
                               rtol=0, atol=TOLERANCE_MATCH)
    expected_test, expected_mix = colour_disc_colors(colour, test_xyz, (red, green, blue))
    alone, _mix = colour_disc_colors(colour, test_xyz, (0.0, green, blue))
    assert np.abs(expected_test - alone).max() > 0.01, "the red added must change the test half"
    np.testing.assert_allclose(emission_color(experiment, "TEST"), expected_test, rtol=0, atol=TOLERANCE_FLOAT32)
    np.testing.assert_allclose(emission_color(experiment, "MIX"), expected_mix, rtol=0, atol=TOLERANCE_FLOAT32)
    (test_label,) = color_matching.objects(experiment, "TEST_LABEL")
    (mix_label,) = color_matching.objects(experiment, "MIX_LABEL")
    assert test_label.data.body.endswith(f"\n+ {abs(red):.4g} {negative}")
    assert negative not in mix_label.data.body and "Green" in mix_label.data.body


def pixel(scene, point):
    """The (row from the top, column) of the pixel a world point falls in."""
    scene.view_layers[0].update()
    x, y, _depth = world_to_camera_view(scene, scene.camera, Vector(point))
    width, height = scene.render.resolution_x, scene.render.resolution_y
    return int((1 - y) * height), int(x * width)


@pytest.mark.parametrize("key", [500.0, 600.0, "FL2"])
def test_a_render_after_match_shows_both_halves_the_same_color(api, colour, scene, key):
    test = light_of(colour, key)
    experiment = api.color_matching_experiment(test)
    helpers.exact_cycles(experiment, *RENDER_SIZE)
    places = {side: pixel(experiment, (sign * 0.5, 0.0, 0.0)) for side, sign in (("TEST", -1), ("MIX", 1))}

    def halves(name):
        pixels, _path = helpers.render(experiment, name)
        return {side: pixels[row - 1:row + 2, column - 1:column + 2, :3].reshape(-1, 3)
                for side, (row, column) in places.items()}

    before = halves(f"matching-{key}-before")
    assert np.abs(before["TEST"] - before["MIX"]).max() > 0.1  # the weights start at 0: the mix is black
    weights = api.match_colors(experiment)
    after = halves(f"matching-{key}-after")
    print(f"{key}: halves differ by {np.abs(after['TEST'] - after['MIX']).max():.1e}")
    np.testing.assert_allclose(after["TEST"], after["MIX"], rtol=0, atol=TOLERANCE_RENDER)
    expected, _mix = colour_disc_colors(colour, colour_test_xyz(colour, test), weights)
    np.testing.assert_allclose(after["TEST"], np.broadcast_to(expected, after["TEST"].shape), rtol=0,
                               atol=TOLERANCE_RENDER)
    assert math.isclose(after["TEST"].max(), 1.0, abs_tol=TOLERANCE_RENDER)  # the matched colour's scale


def test_the_scene_has_its_camera_note_and_halves(api, scene):
    experiment = api.color_matching_experiment(520.0, name="Matching")
    assert experiment.name == "Matching" and experiment is not bpy.context.scene
    assert experiment.camera is not None and experiment.camera.data.type == "ORTHO"
    assert experiment[extension_module("addon.scene.lecture").NOTE] == color_matching.NOTE
    assert sorted(obj[color_matching.ROLE] for obj in experiment.objects if color_matching.ROLE in obj) == sorted(
        color_matching.ROLES)
    assert api.color_matching_experiment(520.0, name="Matching").name == "Matching.001"


def test_the_sliders_and_the_wavelength_read_and_write_the_record(api, colour, scene):
    experiment = api.color_matching_experiment(600.0)
    settings = experiment.shading_lab_matching_settings
    settings.green = 0.125
    assert color_matching.record(experiment)["weights"] == [0.0, 0.125, 0.0]
    _test, mix = colour_disc_colors(colour, colour_test_xyz(colour, 600.0), (0.0, 0.125, 0.0))
    np.testing.assert_allclose(emission_color(experiment, "MIX"), mix, rtol=0, atol=TOLERANCE_FLOAT32)
    settings.wavelength = 480.0
    assert color_matching.record(experiment)["test"] == {"wavelength": 480.0}
    np.testing.assert_allclose(color_matching.record(experiment)["test_xyz"], colour.wavelength_to_XYZ(480.0),
                               rtol=0, atol=TOLERANCE_MATCH)
    assert settings.wavelength == 480.0 and settings.green == 0.125


# -- bad input --------------------------------------------------------------------------------------
def file_state():
    return {name: sorted(id_.name_full for id_ in getattr(bpy.data, name))
            for name in ("scenes", "objects", "meshes", "materials", "curves", "cameras")}


@pytest.mark.parametrize("keywords, param, allowed", [
    ({"test": 300.0}, "test", r"in \[360, 830\]"),
    ({"test": "D65"}, "test", "expected a wavelength in nm or a pair"),
    ({"test": True}, "test", r"expected a finite real number in \[360, 830\]"),
    ({"test": ([500.0, 400.0], [1.0, 1.0])}, "test", "strictly increasing"),
    ({"test": ([400.0, 500.0], [-1.0, 1.0])}, "test", ">= 0"),
    ({"test": ([400.0, 500.0], [0.0, 0.0])}, "test", r"sees nothing of it \(Y = 0\)"),
    ({"name": ""}, "name", "expected a non-empty string"),
    ({"name": 3}, "name", "expected a non-empty string"),
])
def test_a_bad_experiment_raises_naming_the_parameter_and_adds_nothing(api, scene, keywords, param, allowed):
    before = file_state()
    with pytest.raises(ValueError, match=bad_input.named(param, keywords[param], allowed)):
        api.color_matching_experiment(**keywords)
    assert file_state() == before


def disc_state(scene):
    return (scene[color_matching.RECORD], emission_color(scene, "TEST").tolist(), emission_color(scene, "MIX").tolist(),
            [obj.data.body for role in ("TEST_LABEL", "MIX_LABEL") for obj in color_matching.objects(scene, role)])


@pytest.mark.parametrize("keywords, param, allowed", [
    ({"weights": (1.0, 2.0)}, "weights", r"expected 3 finite real numbers \(red, green, blue\)"),
    ({"weights": (float("nan"), 0.0, 0.0)}, "weights", "expected 3 finite real numbers"),
    ({"weights": "red"}, "weights", "expected a real number or an array"),
    ({"test": 900.0, "weights": (0.1, 0.1, 0.1)}, "test", r"in \[360, 830\]"),
    ({"test": 500.0, "weights": (0.1, 0.1)}, "weights", "expected 3 finite real numbers"),
])
def test_a_bad_update_raises_naming_the_parameter_and_changes_nothing(api, scene, keywords, param, allowed):
    experiment = api.color_matching_experiment(550.0)
    api.match_colors(experiment)
    before = disc_state(experiment)
    with pytest.raises(ValueError, match=bad_input.named(param, keywords[param], allowed)):
        api.update_color_matching(experiment, **keywords)
    assert disc_state(experiment) == before


@pytest.mark.parametrize("function", ["match_colors", "update_color_matching"])
def test_a_scene_that_is_not_an_experiment_is_refused(api, scene, function):
    keys = list(scene.keys())
    with pytest.raises(ValueError, match=bad_input.named("scene", scene.name, "is not a color matching experiment")):
        getattr(api, function)(scene)
    assert list(scene.keys()) == keys


# -- the buttons ------------------------------------------------------------------------------------
def test_the_experiment_button_adds_the_scene_and_opens_it(scene):
    button("color_matching_experiment", wavelength=500.0)
    opened = bpy.context.window.scene
    assert opened != scene and json.loads(opened[color_matching.RECORD])["test"] == {"wavelength": 500.0}


def test_match_is_undone_exactly(api, scene):
    experiment = api.color_matching_experiment(500.0)
    bpy.context.window.scene = experiment
    bpy.ops.ed.undo_push(message="experiment")

    def state():  # undo replaces the scene: find it again
        return disc_state(bpy.context.window.scene)

    before = state()
    button("color_match")
    after = state()
    assert json.loads(after[0])["weights"][0] < 0
    bpy.ops.ed.undo()
    assert state() == before
    bpy.ops.ed.redo()
    assert state() == after


def test_a_slider_moved_in_the_panel_is_undone(api, scene):
    bpy.context.window.scene = api.color_matching_experiment(550.0)
    bpy.ops.ed.undo_push(message="experiment")
    before = disc_state(bpy.context.window.scene)
    bpy.context.window.scene.shading_lab_matching_settings.blue = 0.25
    bpy.ops.ed.undo_push(message="blue")  # what the UI does after a property changes
    after = disc_state(bpy.context.window.scene)
    assert json.loads(after[0])["weights"] == [0.0, 0.0, 0.25] and after != before
    bpy.ops.ed.undo()
    assert disc_state(bpy.context.window.scene) == before
    bpy.ops.ed.redo()
    assert disc_state(bpy.context.window.scene) == after


def test_the_experiment_button_is_undone(scene):
    bpy.ops.ed.undo_push(message="start")
    assert_undo_and_redo(lambda: button("color_matching_experiment", wavelength=600.0))


def test_the_panel_draws_the_sliders_and_what_each_half_shows(api, scene):
    from test_ui import context_for, draw

    ui = extension_module("addon.ui.color_matching_ui")
    log = draw(ui.SHADING_LAB_PT_view3d_color_matching, context_for(scene))
    assert ("operator", "shading_lab.color_matching_experiment", None) in log
    experiment = api.color_matching_experiment(500.0)
    api.match_colors(experiment)
    log = draw(ui.SHADING_LAB_PT_view3d_color_matching, context_for(experiment))
    assert [entry[1] for entry in log if entry[0] == "prop"] == ["wavelength", "red", "green", "blue"]
    assert ("operator", "shading_lab.color_match", None) in log
    assert ("label", "Left: Test 500 nm + 0.07169 Red") in log
    assert ("label", "Right: 0.08538 Green + 0.04777 Blue") in log
