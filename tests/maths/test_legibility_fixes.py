"""Tests for addon/maths/legibility_fixes.py (bpy-free): every suggestion is in gamut, changes only
what its stage says, makes the check pass, and is the smallest change of its stage within a
stated tolerance of a brute-force search on a CIELAB grid written here."""


import numpy as np
import pytest

import bad_input
import legibility_cases as cases

from shading_lab.addon.maths import legibility, srgb_colour_space
from shading_lab.addon.maths import legibility_fixes as fixes
from shading_lab.addon.maths import cvd, colour_science

VISIONS = ("NORMAL", "PROTAN", "DEUTAN", "TRITAN")
# Brute-force grid steps: L* in the lightness stage, L* and C*ab in the chroma stage.
BRUTE_FORCE_L_STEP = 0.01
BRUTE_FORCE_LC_STEP = 0.1
# The search may miss the optimum by its last step, fixes.SEARCH_TOLERANCE (CIEDE2000 grows by
# at most about 1 per unit of L* or C*ab here); the grid misses it by up to half its diagonal.
# Measured (search - brute force): -0.0027 (red_green), -0.0026 (tritan), -0.052 (gamut_edge,
# where the feasible colours are a thin sliver that the 0.1 grid samples coarsely).
TOLERANCE_SEARCH_OVER_GRID = fixes.SEARCH_TOLERANCE
TOLERANCE_GRID_OVER_SEARCH = {"LIGHTNESS": BRUTE_FORCE_L_STEP / 2,
                              "LIGHTNESS_CHROMA": BRUTE_FORCE_LC_STEP * np.sqrt(2) / 2}
TOLERANCE_KEPT = 1e-9  # a* and b*, or the hue angle, kept by the stage (round trip through RGB)

# A yellow-green at the gamut's edge against a pale yellow: no lightness change alone helps.
GAMUT_EDGE_YELLOW_GREEN = np.array([0.707, 0.823, 0.006])
PALE_YELLOW = np.array([0.805, 0.808, 0.515])
PAIRS = {
    "red_green": (cases.GREEN, cases.RED, "LIGHTNESS"),
    "tritan": (cases.TEAL_GREEN, cases.TRITAN_BLUE, "LIGHTNESS"),
    "gamut_edge": (GAMUT_EDGE_YELLOW_GREEN, PALE_YELLOW, "LIGHTNESS_CHROMA"),
}


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


def lch(colour, rgb):
    return colour.Lab_to_LCHab(legibility.cielab(rgb))


def brute_force_smallest_change(colour, color, other, stage, distinct_at=legibility.DISTINCT_DELTA_E):
    """Smallest CIEDE2000 change over a CIELAB grid of the stage's free coordinates."""
    lightness, chroma, hue = lch(colour, color)
    if stage == "LIGHTNESS":
        grid = np.stack(np.broadcast_arrays(np.arange(0, 100, BRUTE_FORCE_L_STEP), chroma, hue), axis=-1)
    else:
        ls, cs = np.meshgrid(np.arange(0, 100, BRUTE_FORCE_LC_STEP), np.arange(0, 140, BRUTE_FORCE_LC_STEP))
        grid = np.stack(np.broadcast_arrays(ls.ravel(), cs.ravel(), hue), axis=-1)
    lab = colour.LCHab_to_Lab(grid)
    xyz_to_rgb = np.linalg.inv(colour.normalised_primary_matrix(
        colour.RGB_COLOURSPACES["sRGB"].primaries, colour.RGB_COLOURSPACES["sRGB"].whitepoint))
    rgb = colour.Lab_to_XYZ(lab, srgb_colour_space.D65_WHITE_XY) @ xyz_to_rgb.T
    keep = np.all((rgb >= 0) & (rgb <= 1), axis=-1)
    lab, rgb = lab[keep], rgb[keep]
    for vision in VISIONS:
        def seen(c):
            return c if vision == "NORMAL" else np.clip(cvd.simulate_linear(c, vision), 0, 1)
        delta_e = colour.delta_E(legibility.cielab(seen(rgb)), legibility.cielab(seen(other)),
                                 method="CIE 2000")
        lab, rgb = lab[delta_e >= distinct_at], rgb[delta_e >= distinct_at]
    return float(colour.delta_E(legibility.cielab(color), lab, method="CIE 2000").min())


@pytest.mark.parametrize("name", PAIRS)
def test_suggestion_is_in_gamut_keeps_what_its_stage_keeps_and_passes_the_check(colour, name):
    color, other, stage = PAIRS[name]
    assert legibility.legibility_report(cases.regions({"a": color, "b": other}))["confusable"]
    fix = fixes.suggest_fix(color, other)
    assert fix["stage"] == stage
    rgb = np.array(fix["color"])
    assert rgb.min() >= 0 and rgb.max() <= 1
    before, after = lch(colour, color), lch(colour, rgb)
    kept = {"LIGHTNESS": [1, 2], "LIGHTNESS_CHROMA": [2]}[stage]
    np.testing.assert_allclose(after[kept], before[kept], rtol=0, atol=TOLERANCE_KEPT)
    np.testing.assert_allclose(legibility.cielab(rgb), fix["lab"], rtol=0, atol=TOLERANCE_KEPT)
    assert fix["delta_e"] == pytest.approx(colour.delta_E(legibility.cielab(color), fix["lab"],
                                                          method="CIE 2000"), abs=1e-12)
    report = legibility.legibility_report(cases.regions({"a": rgb, "b": other}))
    assert report["confusable"] is False
    assert min(report["pairs"][0]["delta_e"].values()) >= legibility.DISTINCT_DELTA_E


@pytest.mark.parametrize("name", PAIRS)
def test_suggestion_is_the_smallest_change_of_its_stage_on_a_brute_force_grid(colour, name):
    color, other, stage = PAIRS[name]
    fix = fixes.suggest_fix(color, other)
    brute_force = brute_force_smallest_change(colour, color, other, stage)
    assert brute_force - TOLERANCE_GRID_OVER_SEARCH[stage] <= fix["delta_e"]
    assert fix["delta_e"] <= brute_force + TOLERANCE_SEARCH_OVER_GRID


def test_suggest_fixes_recolours_one_region_per_confusable_pair_and_the_check_then_passes():
    colors = {"red": cases.RED, "green": cases.GREEN, "teal": cases.TEAL_GREEN,
              "blue": cases.TRITAN_BLUE, "white": cases.WHITE}
    report = legibility.legibility_report(cases.regions(colors))
    suggestions = fixes.suggest_fixes(report)
    confusable = [(p["a"], p["b"]) for p in report["pairs"] if any(p["confusable"].values())]
    assert [(s["a"], s["b"]) for s in suggestions] == confusable == [("red", "green"), ("teal", "blue")]
    for suggestion in suggestions:
        assert suggestion["change"] in (suggestion["a"], suggestion["b"])
        colors[suggestion["change"]] = np.array(suggestion["color"])
    assert legibility.legibility_report(cases.regions(colors))["confusable"] is False


def test_no_suggestion_when_no_colour_is_distinct_enough():
    assert fixes.suggest_fix(cases.RED, cases.GREEN, distinct_at=101.0) is None
    report = legibility.legibility_report(cases.regions({"red": cases.RED, "green": cases.GREEN}),
                                          distinct_at=101.0, confusable_below=101.0)
    assert report["confusable"] is False  # nothing is "clearly distinct" at 101 in normal vision


@pytest.mark.parametrize("kwargs, param, allowed", [
    ({"color": [1.2, 0.0, 0.0]}, "color", r"\[0, 1\]"),
    ({"other": [0.1, 0.2]}, "other", "3 display-linear"),
    ({"distinct_at": -2.0}, "distinct_at", ">= 0"),
    ({"deficiencies": ["PROTANOPIA"]}, "deficiencies", "PROTAN"),
    ({"severity": -0.1}, "severity", r"\[0, 1\]"),
])
def test_bad_input_raises_value_error_naming_the_parameter(kwargs, param, allowed):
    arguments = {"color": cases.RED, "other": cases.GREEN, **kwargs}
    with pytest.raises(ValueError, match=bad_input.named(param, arguments[param], allowed)):
        fixes.suggest_fix(arguments.pop("color"), arguments.pop("other"), **arguments)


# -- input_for_color: the colour input Apply sets --------------------------------------------------
def test_input_for_color_solves_the_shading_of_each_channel():
    shading, offset = np.array([0.5, 2.0, 1.25]), np.array([0.02, 0.0, 0.1])
    value = np.array([0.8, 0.3, 0.4])
    new_input = np.array([0.6, 0.1, 0.7])
    solved, reached = fixes.input_for_color(value, offset, offset + value * shading, offset + new_input * shading)
    np.testing.assert_allclose(solved, new_input, rtol=1e-12)
    assert reached is True


def test_input_for_color_takes_white_light_where_a_channel_has_no_shading_and_clips_at_0():
    # blue: a black input, so its shading is the mean of red's 0.5 and green's 1.5 (white light: 1.0)
    solved, reached = fixes.input_for_color([0.4, 0.2, 0.0], [0.0, 0.0, 0.0], [0.2, 0.3, 0.0], [0.1, 0.3, 0.25])
    np.testing.assert_allclose(solved, [0.2, 0.2, 0.25], rtol=1e-12)
    assert reached is True
    solved, reached = fixes.input_for_color([0.5, 0.5, 0.5], [0.1, 0.1, 0.1], [0.6, 0.6, 0.6], [0.05, 0.6, 0.6])
    assert solved[0] == 0.0 and reached is False  # 0.05 is below the offset: not reachable by the input
    assert fixes.input_for_color([0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.5, 0.5, 0.5]) is None
