"""Colour-vision-deficiency filters in the colour pass, on rendered pixels: a 16x16x16 cube of
8-bit sRGB codes plus the greys, rendered through the pass to 8-bit PNG and EXR, against
colour-science, DaltonLens 0.1.5 and the bpy-free numpy models."""


import numpy as np
import pytest

import helpers
from conftest import extension_module
from cvd_reference import (BRETTEL_VS_DALTONLENS_0_1_5, CODES, LINEAR, TOLERANCE_CODES_BRETTEL_VS_DALTONLENS,
                           TOLERANCE_CODES_VIENOT_VS_DALTONLENS, daltonlens_linear)
from pass_renders import codes_of, render

cvd = extension_module("addon.maths.cvd")
srgb = extension_module("addon.maths.srgb")
colour = extension_module("addon.maths.colour_science").import_colour()

TOLERANCE_CODES = 1
"""8-bit codes against a float64 model: measured 1 code at up to 9 of 4352 colours (float32 in the
compositor at half-code boundaries), 0 on the greys, on 4.5.17, 5.0.1 and 5.2.2."""
TOLERANCE_LINEAR = 1e-6
"""EXR values against the float64 numpy model: measured 1.8e-7 (4.5.17, 5.0.1) and 2.4e-7
(5.2.2), a few float32 rounding steps of the 3x3 products."""
WIDTH, HEIGHT = 68, 64  # 4096 cube colours + 256 greys
MACHADO_NAMES = {"PROTAN": "Protanomaly", "DEUTAN": "Deuteranomaly", "TRITAN": "Tritanomaly"}


def test_colours_fill_the_image():
    assert len(CODES) == WIDTH * HEIGHT


@pytest.fixture
def cube_scene(scene):
    helpers.known_colors_scene(scene, LINEAR.reshape(HEIGHT, WIDTH, 3))
    return scene


def assert_within(actual_codes, expected_codes, tolerance, what):
    difference = np.abs(actual_codes - expected_codes).max(axis=-1)
    assert difference.max() <= tolerance, f"{what}: max {difference.max():.0f} codes"


TABLE_SEVERITIES = [round(0.1 * step, 1) for step in range(11)]


@pytest.mark.parametrize("deficiency", ["PROTAN", "DEUTAN", "TRITAN"])
def test_machado_matches_colour_science_at_the_table_steps(api, cube_scene, deficiency):
    for severity in TABLE_SEVERITIES:
        theirs = colour.blindness.matrix_cvd_Machado2009(MACHADO_NAMES[deficiency], severity)
        ours = render(api, cube_scene, f"machado-{deficiency}-{severity}", deficiency=deficiency,
                      severity=severity, method="MACHADO2009")
        assert_within(ours, codes_of(LINEAR @ theirs.T), TOLERANCE_CODES, f"{deficiency} at {severity}")


def table_interpolation(deficiency, severity):
    """Linear interpolation of colour-science's published 11-step table, element by element."""
    table = colour.blindness.CVD_MATRICES_MACHADO2010[MACHADO_NAMES[deficiency]]
    steps = sorted(table)
    stacked = np.array([table[step] for step in steps])
    return np.array([[np.interp(severity, steps, stacked[:, row, column]) for column in range(3)]
                     for row in range(3)])


@pytest.mark.parametrize("deficiency", ["PROTAN", "DEUTAN", "TRITAN"])
def test_machado_between_steps_interpolates_the_table(api, cube_scene, deficiency):
    for severity in (0.25, 0.55, 0.95):
        ours = render(api, cube_scene, f"machado-{deficiency}-{severity}", deficiency=deficiency,
                      severity=severity, method="MACHADO2009")
        expected = codes_of(LINEAR @ table_interpolation(deficiency, severity).T)
        assert_within(ours, expected, TOLERANCE_CODES, f"{deficiency} at {severity}")


@pytest.mark.parametrize("deficiency", ["PROTAN", "DEUTAN"])
def test_vienot_matches_daltonlens(api, cube_scene, deficiency):
    from daltonlens import simulate

    theirs = codes_of(daltonlens_linear(simulate.Simulator_Vienot1999(), deficiency))
    ours = render(api, cube_scene, f"vienot-{deficiency}", deficiency=deficiency, method="VIENOT1999")
    assert_within(ours, theirs, TOLERANCE_CODES_VIENOT_VS_DALTONLENS, f"Vienot {deficiency}")


@pytest.mark.parametrize("deficiency", ["PROTAN", "DEUTAN", "TRITAN"])
def test_brettel_stays_close_to_daltonlens(api, cube_scene, deficiency):
    # DaltonLens 0.1.5 (the PyPI release) predates its Judd-Vos fix; ours is the fixed model
    # (tests/maths/test_cvd.py explains the gap, and checks the fixed DaltonLens values).
    # The measured share within 2 codes and largest difference are bounded here.
    from daltonlens import simulate

    theirs = codes_of(daltonlens_linear(simulate.Simulator_Brettel1997(), deficiency))
    ours = render(api, cube_scene, f"brettel-{deficiency}", deficiency=deficiency, method="BRETTEL1997")
    difference = np.abs(ours - theirs).max(axis=-1)
    minimum_share, largest = BRETTEL_VS_DALTONLENS_0_1_5[deficiency]
    share = np.mean(difference <= TOLERANCE_CODES_BRETTEL_VS_DALTONLENS)
    print(f"Brettel {deficiency} vs DaltonLens 0.1.5: {100 * share:.1f}% within 2 codes, max {difference.max():.0f}")
    assert share >= minimum_share and difference.max() <= largest
    assert_within(ours, codes_of(cvd.simulate_linear(LINEAR, deficiency, 1.0, "BRETTEL1997")), TOLERANCE_CODES,
                  "against our numpy Brettel")


def test_achromatopsia_is_rec709_luminance(api, cube_scene):
    ours = render(api, cube_scene, "achromat", deficiency="ACHROMAT")
    luminance = LINEAR @ np.array([0.2126, 0.7152, 0.0722])
    assert_within(ours, codes_of(np.repeat(luminance[:, None], 3, axis=1)), TOLERANCE_CODES, "ACHROMAT")


CASES = [("PROTAN", 1.0, "VIENOT1999"), ("DEUTAN", 0.5, "VIENOT1999"), ("TRITAN", 1.0, "BRETTEL1997"),
         ("PROTAN", 0.3, "BRETTEL1997"), ("DEUTAN", 0.7, "MACHADO2009"), ("TRITAN", 0.4, "MACHADO2009"),
         ("DEUTAN", 0.6, "AUTO"), ("TRITAN", 0.5, "AUTO"), ("ACHROMAT", 0.5, "AUTO")]


@pytest.mark.parametrize("deficiency,severity,method", CASES)
def test_exr_path_agrees_with_numpy(api, cube_scene, deficiency, severity, method):
    ours = render(api, cube_scene, f"exr-{deficiency}-{severity}-{method}", exr=True, deficiency=deficiency,
                  severity=severity, method=method)
    expected = np.clip(cvd.simulate_linear(LINEAR, deficiency, severity, method), 0.0, 1.0)
    assert np.abs(ours - expected).max() <= TOLERANCE_LINEAR


@pytest.mark.parametrize("deficiency,method", [("PROTAN", "VIENOT1999"), ("DEUTAN", "BRETTEL1997"),
                                               ("TRITAN", "BRETTEL1997"), ("PROTAN", "MACHADO2009")])
def test_severity_zero_is_the_identity(api, cube_scene, deficiency, method):
    ours = render(api, cube_scene, f"identity-{deficiency}-{method}", exr=True, deficiency=deficiency,
                  severity=0.0, method=method)
    assert np.abs(ours - LINEAR).max() <= TOLERANCE_LINEAR


@pytest.mark.parametrize("deficiency,method", [("PROTAN", "VIENOT1999"), ("DEUTAN", "VIENOT1999"),
                                               ("PROTAN", "BRETTEL1997"), ("TRITAN", "BRETTEL1997")])
def test_dichromat_projections_are_idempotent(api, scene, deficiency, method):
    # Colours whose projection stays inside [0, 1], so the pass's clipping does not act.
    projected = cvd.simulate_linear(LINEAR, deficiency, 1.0, method)
    inside = np.all((projected >= 0.0) & (projected <= 1.0), axis=-1)
    colours = LINEAR[inside][: (inside.sum() // 64) * 64]
    image = colours.reshape(-1, 64, 3)
    helpers.known_colors_scene(scene, image)
    once = render(api, scene, f"once-{deficiency}-{method}", exr=True, deficiency=deficiency, method=method)
    helpers.known_colors_scene(scene, once.reshape(image.shape))
    twice = render(api, scene, f"twice-{deficiency}-{method}", exr=True, deficiency=deficiency, method=method)
    assert np.abs(twice - once).max() <= TOLERANCE_LINEAR


@pytest.mark.parametrize("deficiency,method", [("PROTAN", "AUTO"), ("DEUTAN", "MACHADO2009"),
                                               ("TRITAN", "BRETTEL1997"), ("ACHROMAT", "AUTO")])
def test_white_black_and_greys(api, cube_scene, deficiency, method):
    ours = render(api, cube_scene, f"greys-{deficiency}-{method}", deficiency=deficiency, method=method,
                  severity=0.8)
    greys = np.all(CODES == CODES[:, :1], axis=-1)
    assert np.abs(ours[greys] - CODES[greys]).max() <= TOLERANCE_CODES, "greys (white and black too) stay"
    assert np.ptp(ours[greys], axis=-1).max() <= TOLERANCE_CODES, "greys stay grey"
