"""Tests for addon/maths/reflectance.py (bpy-free): reflectance colours against colour-science."""

import math

import numpy as np
import pytest

import bad_input
from reflectance_reference import OHTA, colour_reflectance_xyz, colour_spectrum, patch

from shading_lab.addon.maths import reflectance, spectral, colour_science

# Against colour-science's integration of the same product at 1 nm: the same sums, measured at
# most 1.1e-15 (XYZ) and 6.7e-15 (kd), every patch and illuminant below.
TOLERANCE_COLOUR_SCIENCE = 1e-6
# The perfect white: rgb(S) / rgb(S), measured within 2.8e-14 of 1.
TOLERANCE_WHITE = 1e-12

ILLUMINANTS = ("D65", "A", "FL2", "FL11", "LED-B3", 2856.0, 4000, 10000.0)


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


def colour_kd(colour, xyz, white):
    def rgb(value):
        return colour.XYZ_to_RGB(value, "sRGB", chromatic_adaptation_transform=None, apply_cctf_encoding=False)
    light = rgb(white)
    return np.where(light > 0, rgb(xyz) / np.where(light > 0, light, 1.0), 0.0)


@pytest.mark.parametrize("illuminant", ILLUMINANTS)
@pytest.mark.parametrize("checker", (OHTA, "BabelColor Average"))
def test_colorchecker_matches_colour_science(colour, checker, illuminant):
    light = colour_spectrum(colour, illuminant)
    worst = 0.0
    for name in colour.SDS_COLOURCHECKERS[checker]:
        xyz, white = colour_reflectance_xyz(colour, patch(colour, checker, name), light)
        ours_xyz, ours_white = reflectance.reflectance_xyz(f"{checker}/{name}", illuminant)
        np.testing.assert_allclose(ours_xyz, xyz, rtol=0, atol=TOLERANCE_COLOUR_SCIENCE)
        np.testing.assert_allclose(ours_white, white, rtol=0, atol=TOLERANCE_COLOUR_SCIENCE)
        kd = reflectance.reflectance_color(f"{checker}/{name}", illuminant=illuminant)
        assert isinstance(kd, tuple) and len(kd) == 3 and all(type(c) is float for c in kd)
        np.testing.assert_allclose(kd, colour_kd(colour, xyz, white), rtol=0, atol=TOLERANCE_COLOUR_SCIENCE)
        worst = max(worst, np.abs(np.subtract(kd, colour_kd(colour, xyz, white))).max())
    print(f"{checker} under {illuminant}: kd within {worst:.1e} of colour-science")


def test_irregular_pair_under_an_irregular_illuminant_matches_colour_science(colour):
    """The two grids differ and only partly overlap: both go to the 1 nm wavelengths they share."""
    rng = np.random.default_rng(13)
    wavelengths = np.unique(np.round(np.concatenate([[395.3, 742.8], rng.uniform(395.3, 742.8, 30)]), 1))
    values = rng.uniform(0.0, 1.0, wavelengths.size)
    light_wavelengths = np.arange(402.5, 800.0, 7.5)
    a = colour.SDS_ILLUMINANTS["A"]
    light = (light_wavelengths, np.interp(light_wavelengths, a.wavelengths, a.values))
    xyz, white = colour_reflectance_xyz(colour, (wavelengths, values), light)
    kd = reflectance.reflectance_color((wavelengths.tolist(), values.tolist()), illuminant=light)
    np.testing.assert_allclose(kd, colour_kd(colour, xyz, white), rtol=0, atol=TOLERANCE_COLOUR_SCIENCE)
    np.testing.assert_array_equal(reflectance.summation_wavelengths(wavelengths, light_wavelengths),
                                  np.arange(403.0, 743.0))


@pytest.mark.parametrize("illuminant", spectral.illuminant_names() + (1500.0, 2856, 6500.0, 25000.0))
def test_white_is_one_under_every_illuminant(illuminant):
    """(1, 1, 1), except in a channel the light's colour clips to 0: outside the Rec.709 gamut,
    high-pressure sodium HP1 and a 1500 K blackbody have no blue, the ISO 7589 printer no red."""
    key = "illuminant" if isinstance(illuminant, str) else "temperature"
    lit = np.array(spectral.light_color(**{key: illuminant})) > 0
    assert lit.all() == (illuminant not in ("HP1", "ISO 7589 Sensitometric Printer", 1500.0))
    kd = reflectance.reflectance_color(([300.0, 900.0], [1.0, 1.0]), illuminant=illuminant)
    np.testing.assert_allclose(kd, np.where(lit, 1.0, 0.0), rtol=0, atol=TOLERANCE_WHITE)


def test_a_light_channel_at_zero_gives_zero():
    """A 1000 K blackbody lies outside the gamut: its blue is negative, the light's blue 0."""
    assert spectral.light_color(temperature=1000.0)[2] == 0.0
    kd = reflectance.reflectance_color(([300.0, 900.0], [1.0, 1.0]), illuminant=1000.0)
    assert kd[2] == 0.0
    np.testing.assert_allclose(kd[:2], (1.0, 1.0), rtol=0, atol=TOLERANCE_WHITE)


@pytest.mark.parametrize("illuminant", ("D65", "A", "FL2", 4000.0))
def test_kd_times_the_light_color_is_the_reflected_light(colour, illuminant):
    """The classic product kd * I equals the colour of R S when I is light_color(S) at scale Y
    (the reflectance spans the light's range, so both sum over the light's wavelengths)."""
    key = "illuminant" if isinstance(illuminant, str) else "temperature"
    light = np.array(spectral.light_color(**{key: illuminant}, scale="Y"))
    wavelengths, values = patch(colour, OHTA, "orange")
    wide = (np.concatenate([[300.0], wavelengths, [900.0]]), np.concatenate([[values[0]], values, [values[-1]]]))
    xyz, _ = reflectance.reflectance_xyz(wide, illuminant)
    kd = np.array(reflectance.reflectance_color(wide, illuminant))
    np.testing.assert_allclose(kd * light, spectral.linear_rec709_from_xyz(xyz), rtol=0, atol=1e-12)


def test_dataset_is_colour_sciences_patch(colour):
    wavelengths, values = reflectance.reflectance_spectrum(f"{OHTA}/dark skin")
    sd = colour.SDS_COLOURCHECKERS[OHTA]["dark skin"]
    np.testing.assert_array_equal(wavelengths, sd.wavelengths)
    np.testing.assert_array_equal(values, sd.values)
    assert OHTA in reflectance.colourchecker_names()


def test_csv_gives_the_same_colour_as_the_pair(colour, tmp_path):
    wavelengths, values = patch(colour, OHTA, "purple")
    path = tmp_path / "purple.csv"
    path.write_text("nm,reflectance\n" + "".join(f"{float(w)!r},{float(v)!r}\n" for w, v in zip(wavelengths, values)))
    expected = reflectance.reflectance_color((wavelengths, values), "A")
    assert reflectance.reflectance_color(str(path), "A") == expected
    assert reflectance.reflectance_color(path, "A") == expected


# -- Bad input ----------------------------------------------------------------------------------
BAD_REFLECTANCES = [
    (([400, 500, 600], [0.2, 1.2, 0.3]), r"values must be in \[0, 1\] \(reflectance\); got 1.2 at 500 nm"),
    (([400, 500, 600], [0.2, -0.1, 0.3]), r"values must be in \[0, 1\] \(reflectance\); got -0.1 at 500 nm"),
    (([400, 600, 500], [0.2, 0.2, 0.3]), "wavelengths must be strictly increasing; got 600 then 500 nm"),
    (([400, 500], [0.2]), "expected two 1-D arrays of the same length"),
    (([400, 500, 600],), "expected a pair"),
    (0.5, "expected a pair"),
    ("ColorChecker X/dark skin", "expected the path of an existing CSV file or a dataset "
                                 "'<ColorChecker>/<patch>' with <ColorChecker> one of BabelColor Average"),
    ("no such file.csv", "expected the path of an existing CSV file or a dataset"),
    (f"{OHTA}/dark skn", f"'{OHTA}' has no patch 'dark skn'; expected one of dark skin, light skin"),
    (OHTA, f"'{OHTA}' has no patch ''"),
]


@pytest.mark.parametrize("value, allowed", BAD_REFLECTANCES)
def test_bad_reflectance_raises_naming_it(value, allowed):
    with pytest.raises(ValueError, match=bad_input.named("reflectance", value) + ".*" + allowed):
        reflectance.reflectance_color(value)


def test_bad_csv_names_reflectance_and_the_file(tmp_path):
    path = tmp_path / "bright.csv"
    path.write_text("400,0.5\n500,1.5\n600,0.5\n")
    with pytest.raises(ValueError, match=bad_input.named("reflectance", str(path), r"in \[0, 1\]")):
        reflectance.reflectance_color(str(path))


BAD_ILLUMINANTS = [
    ("D66", "expected one of A, B, C, D50"),
    (0, "expected a finite real number > 0"),
    (-2856.0, "> 0"),
    (math.nan, "> 0"),
    (True, "expected a key of colour.SDS_ILLUMINANTS, a temperature in kelvin or a pair"),
    (None, "expected a key of colour.SDS_ILLUMINANTS"),
    (([400, 500], [1.0, -1.0]), r"values must be >= 0 \(spectral power\)"),
    (([500, 400], [1.0, 1.0]), "strictly increasing"),
]


@pytest.mark.parametrize("value, allowed", BAD_ILLUMINANTS)
def test_bad_illuminant_raises_naming_it(value, allowed):
    with pytest.raises(ValueError, match=bad_input.named("illuminant", value) + ".*" + allowed):
        reflectance.reflectance_color(f"{OHTA}/dark skin", illuminant=value)


def test_spectra_that_share_too_little_raise():
    with pytest.raises(ValueError, match="share less than 2 whole nanometres"):
        reflectance.reflectance_color(([380.0, 420.0], [0.5, 0.5]), illuminant=([500.0, 600.0], [1.0, 1.0]))
