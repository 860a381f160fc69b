"""The colour pass applies the user's view itself (README, "The colour pass"): every view it
claims to reproduce, with exposure, gamma and looks, checked on rendered 8-bit codes against
Blender's own output of the same scene with the pass off, and Standard also against Blender's
display processor written out by hand; what it cannot reproduce (4.5: other views, looks) is
refused with nothing changed; Remove puts the view back exactly."""

import pathlib
import re

import bpy
import numpy as np
import pytest

import helpers
from conftest import extension_module
from test_color_pass_setup import user_compositor

colour = extension_module("addon.maths.colour_science").import_colour()
compat = extension_module("addon.compat")

SRGB_DISPLAY_VIEWS = ("Standard", "Khronos PBR Neutral", "AgX", "Filmic", "Filmic Log", "False Color", "Raw") + (
    ("ACES 1.3", "ACES 2.0") if compat.IS_5 else ())
"""The views of Blender's sRGB display (its config.ocio; checked below)."""
REPRODUCED_VIEWS = SRGB_DISPLAY_VIEWS if compat.IS_5 else ("Standard", "AgX", "Filmic", "Khronos PBR Neutral")
"""README: "Blender 4.5 can reproduce only the Standard, AgX, Filmic and Khronos PBR Neutral views
without looks in the compositor; anything else is refused"; 5.x's Convert to Display does every view."""
A_LOOK = {"AgX": "AgX - Punchy", "False Color": "False Color - Punchy",
          "ACES 1.3": "ACES 1.3 - Reference Gamut Compression", "ACES 2.0": "ACES 2.0 - Reference Gamut Compression"}
"""A look of each view (the others offer the shared contrast looks)."""
SHARED_LOOK = "High Contrast"

EXPOSURE_GAMMA = [(0.0, 1.0), (1.0, 1.0), (-0.5, 1.0), (0.0, 0.6), (0.0, 1.8), (1.0, 1.8), (-0.5, 0.6)]
"""View exposures and gammas: each alone, both, and gammas on both sides of 1 (so 1/gamma
and gamma differ)."""
VIEW_SETTINGS = [(0.0, 1.0), (1.0, 1.8), (-0.5, 0.6)]

TOLERANCE_FORMULA_CODES = 1
"""Blender's own Standard view with exposure and gamma against the formula in float64: measured
1 code at up to 9 of 1536 channel values (exposure -0.5, gamma 0.6), the same on 4.5.17, 5.0.1 and
5.2.2: OCIO's float32 moves values within about 1e-6 of a half code to the other side."""
TOLERANCE_VIEW_CODES = 1
"""The pass against Blender's own view: measured 1 code at up to 9 of 1536 channel values, 0 on
most views (the pass decodes the view's display values to linear and the Standard view encodes
them again, in float32)."""
TOLERANCE_FALSE_COLOR_CODES = 4
"""False Color's heat map is a 1D LUT of luminance with steep band edges, where the float32
differences between Blender's display processor and the pass's Convert to Display move a few
codes: measured 4 codes at 5 of 1536 channel values on 5.2.2 (exposure +1, gamma 1.8); 0 on 5.0.1."""
MINIMUM_VIEW_DIFFERENCE_CODES = 20
"""Any two reproduced views differ somewhere on the ramp by at least this many codes, far more
than TOLERANCE_VIEW_CODES, so applying one view in place of another fails."""


def view_ramp():
    """Black to 16 in 64 geometric steps (where the views differ most: the highlights), in grey
    and seven saturated hues; 8 x 64 texels."""
    levels = np.concatenate([[0.0], np.geomspace(2.0 ** -10, 16.0, 63)])
    hues = np.array([(1.0, 1.0, 1.0), (1.0, 0.05, 0.02), (0.05, 1.0, 0.1), (0.03, 0.06, 1.0), (1.0, 0.5, 0.05),
                     (0.05, 0.8, 1.0), (1.0, 0.1, 0.8), (0.8, 0.5, 0.35)])
    return hues[:, None, :] * levels[None, :, None]


def set_view(scene, view, look="None", exposure=0.0, gamma=1.0):
    settings = scene.view_settings
    settings.view_transform, settings.look, settings.exposure, settings.gamma = view, look, exposure, gamma


def codes(scene, name):
    pixels, _ = helpers.render_codes(scene, name)
    return np.floor(pixels * 255.0 + 0.5)


def blender_standard_view(linear, exposure, gamma):
    """Blender's display value for Standard on sRGB, as colormanagement.cc builds the OCIO display
    processor: scale by 2^exposure in scene linear, the view (the sRGB encoding), then an exponent
    1/gamma (OCIO clamps negatives first); an 8-bit file clips it to [0, 1] and rounds."""
    scaled = np.maximum(linear * 2.0 ** exposure, 0.0)
    return np.clip(colour.cctf_encoding(scaled, function="sRGB") ** (1.0 / gamma), 0.0, 1.0)


def codes_of(display):
    return np.floor(255.0 * display + 0.5)


def assert_codes_within(actual, expected, tolerance, what):
    difference = np.abs(actual - expected)
    worst = np.unravel_index(np.argmax(difference), difference.shape)
    assert difference.max() <= tolerance, (
        f"{what}: {int((difference > tolerance).sum())} channel values differ by more than {tolerance} "
        f"(max {difference.max():.0f}: {actual[worst[:2]]} against {expected[worst[:2]]})")


def test_the_views_listed_are_those_of_blenders_srgb_display():
    folder = pathlib.Path(bpy.utils.system_resource("DATAFILES", path="colormanagement"))
    text = (folder / "config.ocio").read_text(encoding="utf-8")
    display = re.search(r"^  sRGB:\n((?:    - .*\n)+)", text, re.MULTILINE).group(1)
    assert sorted(re.findall(r"name: ([^,}]+)", display)) == sorted(SRGB_DISPLAY_VIEWS)


@pytest.mark.parametrize("exposure,gamma", EXPOSURE_GAMMA)
def test_standard_view_exposure_and_gamma(api, scene, exposure, gamma):
    linear = helpers.known_colors_scene(scene, view_ramp())
    set_view(scene, "Standard", exposure=exposure, gamma=gamma)
    display = blender_standard_view(linear, exposure, gamma)
    assert_codes_within(codes(scene, "standard-own"), codes_of(display), TOLERANCE_FORMULA_CODES,
                        f"Blender's Standard view, exposure {exposure}, gamma {gamma}, against the formula")
    api.color_pass(scene)
    assert_codes_within(codes(scene, "standard-pass"), codes_of(display), TOLERANCE_VIEW_CODES,
                        f"the SRGB pass, exposure {exposure}, gamma {gamma}")
    api.color_pass(scene, encoding="LINEAR")  # the pass sees what the view shows, decoded to linear
    assert_codes_within(codes(scene, "standard-linear"), codes_of(colour.cctf_decoding(display, function="sRGB")),
                        TOLERANCE_VIEW_CODES, f"the LINEAR pass, exposure {exposure}, gamma {gamma}")


def refused(api, scene, match):
    """The pass and the Add button refuse the scene's view, saying why, and change nothing."""
    before = helpers.dump_compositing(scene)
    with pytest.raises(ValueError, match=match):
        api.color_pass(scene)
    with pytest.raises(RuntimeError, match=match):  # the Add button reports the same reason
        bpy.ops.shading_lab.color_pass_add()
    assert helpers.dump_compositing(scene) == before


def reproduced(api, scene, name, *, settings_label):
    """The pass in SRGB mode shows the scene's view as Blender does; Remove puts the user's
    compositor and view back exactly."""
    user_compositor(scene, effects=False)
    scene_view = scene.view_settings.view_transform
    own = codes(scene, f"{name}-own")
    before = helpers.dump_compositing(scene)
    api.color_pass(scene)
    assert scene.view_settings.view_transform == "Standard" and scene.view_settings.look == "None"
    tolerance = TOLERANCE_FALSE_COLOR_CODES if scene_view == "False Color" else TOLERANCE_VIEW_CODES
    assert_codes_within(codes(scene, f"{name}-pass"), own, tolerance, settings_label)
    api.remove_color_pass(scene)
    assert helpers.dump_compositing(scene) == before
    return own


@pytest.mark.parametrize("exposure,gamma", VIEW_SETTINGS)
@pytest.mark.parametrize("view", SRGB_DISPLAY_VIEWS)
def test_each_view_is_reproduced_or_refused(api, scene, view, exposure, gamma):
    helpers.known_colors_scene(scene, view_ramp())
    set_view(scene, view, exposure=exposure, gamma=gamma)
    if view in REPRODUCED_VIEWS:
        reproduced(api, scene, f"view-{view}", settings_label=f"{view}, exposure {exposure}, gamma {gamma}")
    else:
        refused(api, scene, f"view transform '{view}'.*can apply only Standard, AgX, Filmic, Khronos PBR Neutral")


def test_the_ramp_tells_the_reproduced_views_apart(scene):
    helpers.known_colors_scene(scene, view_ramp())
    own = {}
    for view in REPRODUCED_VIEWS:
        set_view(scene, view)
        own[view] = codes(scene, f"apart-{view}")
    for first in REPRODUCED_VIEWS:
        for second in REPRODUCED_VIEWS:
            if first < second:
                difference = np.abs(own[first] - own[second]).max()
                assert difference >= MINIMUM_VIEW_DIFFERENCE_CODES, f"{first} and {second}: {difference:.0f} codes"


@pytest.mark.parametrize("view", REPRODUCED_VIEWS)
def test_a_look_is_applied_on_5_and_refused_on_4_5(api, scene, view):
    helpers.known_colors_scene(scene, view_ramp())
    look = A_LOOK.get(view, SHARED_LOOK)
    set_view(scene, view, look=look, exposure=0.5, gamma=1.2)
    if compat.IS_5:
        with_look = reproduced(api, scene, f"look-{view}", settings_label=f"{view} with look {look!r}")
        set_view(scene, view, exposure=0.5, gamma=1.2)
        assert np.abs(codes(scene, f"look-{view}-none") - with_look).max() > MINIMUM_VIEW_DIFFERENCE_CODES / 4, \
            "the look should change the picture"
    else:
        refused(api, scene, f"look '{look}': Blender 4.5's compositor cannot apply looks")


def test_view_curves_are_refused(api, scene):
    helpers.known_colors_scene(scene, view_ramp())
    scene.view_settings.use_curve_mapping = True
    refused(api, scene, "view curves are on")


NEGATIVE_GAMMA = 0.5
"""1/gamma = 2: a negative display value raised to an even power would come out positive."""


def test_negative_scene_values_stay_black_under_a_view_gamma(api, scene):
    """Scene-linear values below 0 (a float texture, a compositor) show as black, as Blender's own
    display processor clamps them before the gamma; the pass must clamp them too."""
    levels = np.linspace(-0.5, 0.5, 8)
    linear = helpers.known_colors_scene(scene, np.stack(np.broadcast_arrays(
        levels[np.newaxis, :], levels[::-1, np.newaxis], -levels[np.newaxis, :]), axis=-1))
    set_view(scene, "Standard", gamma=NEGATIVE_GAMMA)
    display = blender_standard_view(linear, 0.0, NEGATIVE_GAMMA)
    assert_codes_within(codes(scene, "negative-own"), codes_of(display), TOLERANCE_FORMULA_CODES,
                        "Blender's Standard view on negative values, against the formula")
    api.color_pass(scene)
    assert_codes_within(codes(scene, "negative-pass"), codes_of(display), TOLERANCE_VIEW_CODES,
                        "the SRGB pass on negative values")
