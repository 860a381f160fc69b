"""Tests for addon/maths/metamers.py (bpy-free): metamers, checked with colour-science."""


import numpy as np
import pytest

import bad_input
from reflectance_reference import OHTA, colour_reflectance_xyz, colour_spectrum, patch

from shading_lab.addon.maths import metamers, colour_science

# Same XYZ under the reference illuminant, relative, colour-science's integration of each:
# measured at most 2.8e-15 (BLACK) and 2.7e-15 (OTSU2018).
TOLERANCE_SAME_XYZ_RELATIVE = 1e-6
# CIEDE2000 and the metamerism index against colour-science's on its own XYZ: measured 1.1e-13.
TOLERANCE_DELTA_E = 1e-6
# A metameric black's XYZ (colour-science's sum of it) against the reflectance's: measured 2.8e-17.
TOLERANCE_BLACK_XYZ = 1e-12
# What BLACK must achieve under A (CIEDE2000), the demo scene's promise: measured 5.9 (white
# 9.5) to 17.7 (neutral 5) over the patches below.
DEMO_DIFFERENCE_UNDER_A = 5.0
# "Different": the largest change of a reflectance value, measured 0.021 (neutral 5, OTSU2018)
# to 0.88 (cyan, BLACK).
DIFFERENT = 0.01
# OTSU2018 differs less (it is not maximised): measured 0.18 (neutral 5) to 2.7 (dark skin).
PATCHES = ("dark skin", "blue sky", "yellow", "cyan", "neutral 5 (.70 D)", "white 9.5 (.05 D)")


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


def colour_lab(colour, xyz, white):
    return colour.XYZ_to_Lab(xyz, colour.XYZ_to_xy(white))


@pytest.mark.parametrize("method", metamers.METHODS)
@pytest.mark.parametrize("name", PATCHES)
def test_metamer_matches_under_d65_and_is_a_valid_different_reflectance(colour, name, method):
    original = patch(colour, OHTA, name)
    wavelengths, values = metamers.metamer(f"{OHTA}/{name}", illuminant="D65", method=method)
    np.testing.assert_array_equal(wavelengths, np.arange(380.0, 781.0))
    assert values.min() >= 0.0 and values.max() <= 1.0
    assert np.abs(values - np.interp(wavelengths, *original)).max() > DIFFERENT
    d65 = colour_spectrum(colour, "D65")
    xyz, _ = colour_reflectance_xyz(colour, original, d65)
    metamer_xyz, _ = colour_reflectance_xyz(colour, (wavelengths, values), d65)
    print(f"{name}, {method}: XYZ within {np.abs(metamer_xyz / xyz - 1).max():.1e} relative; CIEDE2000 under A "
          f"{metamers.color_difference(original, (wavelengths, values), 'A'):.2f}")
    np.testing.assert_allclose(metamer_xyz, xyz, rtol=TOLERANCE_SAME_XYZ_RELATIVE, atol=0)


@pytest.mark.parametrize("name", PATCHES)
def test_black_metamer_differs_under_a_and_reaches_the_bounds(name):
    reflectance = f"{OHTA}/{name}"
    metamer = metamers.metamer(reflectance)
    assert metamers.color_difference(reflectance, metamer, "D65") < TOLERANCE_DELTA_E
    assert metamers.color_difference(reflectance, metamer, "A") > DEMO_DIFFERENCE_UNDER_A
    # scaled as far as [0, 1] allows: it touches 0 or 1
    assert min(metamer[1].min(), 1.0 - metamer[1].max()) < 1e-12
    # and differs more than colour-science's recovery, which is not maximised
    assert metamers.color_difference(reflectance, metamer, "A") > metamers.color_difference(
        reflectance, metamers.metamer(reflectance, method="OTSU2018"), "A")


def test_metamer_of_a_blackbody_reference_for_a_fluorescent_test():
    reflectance = f"{OHTA}/orange"
    metamer = metamers.metamer(reflectance, illuminant=6500.0, test="FL2")
    assert metamers.color_difference(reflectance, metamer, 6500.0) < TOLERANCE_DELTA_E
    assert metamers.color_difference(reflectance, metamer, "FL2") > DEMO_DIFFERENCE_UNDER_A


@pytest.mark.parametrize("test", ("A", "FL2"))
def test_metamerism_index_is_colour_sciences(colour, test):
    standard = patch(colour, OHTA, "dark skin")
    sample = metamers.metamer(f"{OHTA}/dark skin", test=test)
    std_r, _ = colour_reflectance_xyz(colour, standard, colour_spectrum(colour, "D65"))
    spl_r, _ = colour_reflectance_xyz(colour, sample, colour_spectrum(colour, "D65"))
    std_t, white_t = colour_reflectance_xyz(colour, standard, colour_spectrum(colour, test))
    spl_t, _ = colour_reflectance_xyz(colour, sample, colour_spectrum(colour, test))
    theirs = colour.difference.XYZ_to_metamerism_index(spl_t, std_t, spl_r, std_r, correction="Multiplicative",
                                                       method="CIE 2000", illuminant=colour.XYZ_to_xy(white_t))
    ours = metamers.metamerism_index(standard, sample, reference="D65", test=test)
    assert ours == pytest.approx(float(theirs), abs=TOLERANCE_DELTA_E)
    # the pair matches under D65, so the correction changes nothing: the index is the difference
    difference = colour.delta_E(colour_lab(colour, std_t, white_t), colour_lab(colour, spl_t, white_t),
                                method="CIE 2000")
    assert metamers.color_difference(standard, sample, test) == pytest.approx(float(difference), abs=TOLERANCE_DELTA_E)
    assert ours == pytest.approx(float(difference), abs=TOLERANCE_DELTA_E)


def test_metameric_black_is_invisible_and_shared_by_metamers(colour):
    reflectance = f"{OHTA}/moderate red"
    wavelengths, black = metamers.metameric_black(reflectance, "D65")
    assert black.min() < 0 < black.max()
    d65 = colour_spectrum(colour, "D65")
    black_xyz, _ = colour_reflectance_xyz(colour, (wavelengths, black), d65)
    np.testing.assert_allclose(black_xyz, 0.0, rtol=0, atol=TOLERANCE_BLACK_XYZ)
    # Cohen's fundamental r - black is the same for every metamer of r
    metamer = metamers.metamer(reflectance)
    original = np.interp(wavelengths, *patch(colour, OHTA, "moderate red"))
    np.testing.assert_allclose(original - black, metamer[1] - metamers.metameric_black(metamer, "D65")[1],
                               rtol=0, atol=TOLERANCE_BLACK_XYZ)


BAD_ARGUMENTS = [
    ({"method": "JAKOB2019"}, "method", "expected one of BLACK, OTSU2018"),
    ({"illuminant": "D66"}, "illuminant", "expected one of A, B, C"),
    ({"test": "F2"}, "test", "expected one of A, B, C"),
    ({"test": -1.0}, "test", "> 0"),
    ({"reflectance": ([400, 500], [0.5, 2.0])}, "reflectance", r"in \[0, 1\]"),
]


@pytest.mark.parametrize("keywords, param, allowed", BAD_ARGUMENTS)
def test_bad_arguments_raise_naming_the_parameter(keywords, param, allowed):
    arguments = {"reflectance": f"{OHTA}/dark skin", **keywords}
    with pytest.raises(ValueError, match=bad_input.named(param, keywords[param], allowed)):
        metamers.metamer(**arguments)


def test_the_perfect_white_has_no_metamer():
    white = ([380.0, 780.0], [1.0, 1.0])
    with pytest.raises(ValueError, match=bad_input.named("reflectance", white, "no black the test illuminant "
                                                                               "shows keeps it in")):
        metamers.metamer(white)


def test_bad_metamerism_index_illuminants_are_named():
    with pytest.raises(ValueError, match=bad_input.named("reference", "D66")):
        metamers.metamerism_index(f"{OHTA}/dark skin", f"{OHTA}/cyan", reference="D66")
    with pytest.raises(ValueError, match=bad_input.named("test", 0)):
        metamers.metamerism_index(f"{OHTA}/dark skin", f"{OHTA}/cyan", test=0)
