"""Tests for addon/maths/matching_disc.py (bpy-free): what the colour matching experiment's two
halves show, checked with colour-science's colour matching functions and sRGB matrix."""

import numpy as np
import pytest

import bad_input

from shading_lab.addon.maths import colour_matching as matching
from shading_lab.addon.maths import colour_science, matching_disc

CMFS = "CIE 1931 2 Degree Standard Observer"
TOLERANCE_MATCH = 1e-6  # the issue's bound; measured 2.7e-15 (the halves' XYZ, every whole nm 360 - 830)


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


def test_the_halves_have_the_test_lights_xyz_at_the_match_at_every_wavelength(colour):
    cmfs = colour.MSDS_CMFS[CMFS]
    worst = 0.0
    for wavelength in cmfs.wavelengths:
        test, mix = matching_disc.sides_xyz(cmfs[wavelength], matching.match_weights(float(wavelength)))
        worst = max(worst, np.abs(test - mix).max())
    print(f"halves at the match: {worst:.1e}")
    assert worst <= TOLERANCE_MATCH


def test_negative_weights_go_to_the_test_half_and_positive_ones_to_the_mix(colour):
    primaries = matching.primaries_xyz()
    test_xyz = colour.wavelength_to_XYZ(500)
    test, mix = matching_disc.sides_xyz(test_xyz, (-0.25, 0.5, 0.0))
    np.testing.assert_allclose(test, test_xyz + 0.25 * primaries[:, 0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(mix, 0.5 * primaries[:, 1], rtol=0, atol=1e-15)


@pytest.mark.parametrize("wavelength", [450.0, 500.0, 580.0, 700.0])
def test_the_colours_are_the_xyz_in_linear_rec709_clipped_and_scaled(colour, wavelength):
    """The matched colour (both halves) has a largest component of 1; the halves are
    colour-science's sRGB matrix applied to their XYZ, negative components clipped to 0, times
    that one factor."""
    test_xyz = colour.wavelength_to_XYZ(wavelength)
    to_rgb = colour.RGB_COLOURSPACES["sRGB"].matrix_XYZ_to_RGB
    test, mix = matching_disc.disc_colors(test_xyz, matching.match_weights(wavelength))
    np.testing.assert_allclose(test, mix, rtol=0, atol=TOLERANCE_MATCH)
    assert max(test) == pytest.approx(1.0, abs=1e-12) and min(test) >= 0
    weights = (0.02, 0.1, 0.05)
    scale = matching_disc.display_scale(test_xyz)
    for ours, side in zip(matching_disc.disc_colors(test_xyz, weights), matching_disc.sides_xyz(test_xyz, weights)):
        np.testing.assert_allclose(ours, scale * np.maximum(to_rgb @ side, 0), rtol=0, atol=1e-12)


@pytest.mark.parametrize("weights, allowed", [
    ((1.0, 2.0), r"expected 3 finite real numbers \(red, green, blue\)"),
    ((np.inf, 0.0, 0.0), "expected 3 finite real numbers"),
    ("rgb", "expected a real number or an array of real numbers"),
])
def test_bad_weights_raise_naming_them(weights, allowed):
    with pytest.raises(ValueError, match=bad_input.named("weights", weights, allowed)):
        matching_disc.disc_colors(matching.stimulus_xyz(550), weights)


def test_a_test_the_observer_cannot_see_is_refused():
    with pytest.raises(ValueError, match=bad_input.named("test_xyz", (0.0, 0.0, 0.0), r"\(Y > 0\)")):
        matching_disc.display_scale((0.0, 0.0, 0.0))
