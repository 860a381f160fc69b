"""Tests for addon/maths/colour_matching.py and closest_light.py (bpy-free): the colour matching
experiment, the CIE RGB matrix, cone fundamentals and the lecture's incandescent light."""

import math

import numpy as np
import pytest

import bad_input

from shading_lab.addon.maths import colour_matching as matching, cone_model
from shading_lab.addon.maths import closest_light, chromaticity, colour_science

# The primaries' mix against the test light's XYZ from colour-science's CMFs: measured 2.7e-15
# (every whole nm, 360 - 830) and 1.6e-11 on sums near 1e4 (spectra, unit power at 1 nm).
TOLERANCE_MATCH = 1e-6
# The lecture's CIE RGB -> XYZ matrix (5 decimals) against the one the monochromatic primaries
# give: measured 1.87e-4 (the CIE 1931 tables' rounding; 546.1 and 435.8 nm interpolated).
TOLERANCE_LECTURE_DERIVED = 2e-4
# ... against colour.RGB_COLOURSPACES["CIE RGB"] (its primaries rounded): measured 1.0e-4.
TOLERANCE_LECTURE_COLOURSPACE = 1.5e-4
# ... against the least-squares map from colour-science's Wright & Guild table to the CIE 1931
# XYZ table (at the table's 81 wavelengths), rows normalised to 1: measured 3.93e-5; its Y row's
# sum is 1 / 0.17697337 (the lecture's 1/0.17697); s M reproduces the XYZ table (peak 1.78) within
# 9.6e-4 (one scale for three rows whose sums differ by up to 1e-4 relative).
TOLERANCE_LECTURE_FIT = 5e-5
TOLERANCE_LUMINANCE_FACTOR = 1e-5
TOLERANCE_FIT_RESIDUAL = 1.5e-3
# ... against colour-science's normalised_primary_matrix of the CIE 1931 xy at the primaries'
# wavelengths and E (rows normalised): measured 1.96e-4 to the lecture's, 1.67e-4 to the fit's,
# 1.2e-5 to cie_rgb_to_xyz_matrix (which interpolates the 1 nm table linearly, colour-science not).
TOLERANCE_LECTURE_PRIMARIES = 2.5e-4
TOLERANCE_PRIMARY_INTERPOLATION = 2e-5
# The derived RGB CMFs against colour-science's Wright & Guild table (5 decimals): measured
# 3.55e-4 (r at 500 nm).
TOLERANCE_WRIGHT_GUILD = 4e-4
# The CIE 1931 luminances of the units, 1 : 4.5907 : 0.0601: derived 4.5890 and 0.0603.
CIE_UNIT_LUMINANCES = (1.0, 4.5907, 0.0601)
TOLERANCE_UNIT_LUMINANCES = 2e-3
# cvd.py's Smith & Pokorny matrix on Judd-Vos chromaticities against colour-science's Smith &
# Pokorny table: L / (L + M) within 3.37e-3 from 400 to 700 nm (the table's own L/M scale fitted).
TOLERANCE_SMITH_POKORNY_RATIO = 4e-3
# The lecture's incandescent RGB (255, 220, 160): the nearest blackbody against colour-science's
# uv_to_CCT "Ohno 2013": measured 0.03 K and 6e-9 in Duv.
TOLERANCE_CCT_KELVIN = 0.1
TOLERANCE_DUV = 1e-6
# ... and against a brute-force search with colour.sd_blackbody to 0.01 K: measured 0.005 K.
TOLERANCE_BRUTE_FORCE_KELVIN = 0.01
LECTURE_INCANDESCENT_CCT = 4079.5  # K, CIE 1960 UCS, as measured
LECTURE_INCANDESCENT_ILLUMINANT = "FL6"


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


@pytest.fixture(scope="module")
def cmfs(colour):
    return colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]


def colour_sum_xyz(colour, cmfs, sd):
    """colour-science's unnormalised sum of a spectrum with the CMFs at its 1 nm wavelengths."""
    shape = colour.SpectralShape(max(math.ceil(sd.wavelengths[0]), 360), min(math.floor(sd.wavelengths[-1]), 830), 1)
    sd = sd.copy().interpolate(shape, interpolator=colour.LinearInterpolator)
    # with k given, colour-science divides the sum by 100 (k as a percentage): k = 100 is the sum
    return colour.sd_to_XYZ(sd, cmfs.copy().trim(shape), illuminant=colour.sd_ones(shape), method="Integration", k=100)


# -- Matching -----------------------------------------------------------------------------------
@pytest.mark.parametrize("wavelength", (380, 435, 450, 475, 500, 520, 546, 580, 600, 650, 700, 760))
def test_weights_reproduce_a_monochromatic_light(cmfs, wavelength):
    weights = matching.match_weights(wavelength)
    np.testing.assert_allclose(matching.primaries_xyz() @ weights, cmfs[wavelength], rtol=0, atol=TOLERANCE_MATCH)


def test_the_negative_lobe_is_light_added_to_the_test_side(cmfs):
    """At 500 nm no mix of the primaries matches: red must be added to the test light."""
    red, green, blue = matching.match_weights(500)
    assert red < 0 < green and blue > 0
    primaries = matching.primaries_xyz()
    np.testing.assert_allclose(cmfs[500] + abs(red) * primaries[:, 0], green * primaries[:, 1] + blue * primaries[:, 2],
                               rtol=0, atol=TOLERANCE_MATCH)
    wavelengths, rgb_bar = matching.cie_rgb_cmfs()
    negative = wavelengths[rgb_bar[:, 0] < 0]
    assert (negative[0], negative[-1]) == (436.0, 546.0)
    assert np.all(np.diff(negative) == 1.0)


@pytest.mark.parametrize("name", ("A", "D65", "FL2", "FL11", "LED-B3"))
def test_weights_reproduce_a_spectrum(colour, cmfs, name):
    sd = colour.SDS_ILLUMINANTS[name]
    weights = matching.match_weights((sd.wavelengths, sd.values))
    print(f"{name}: {np.abs(matching.primaries_xyz() @ weights - colour_sum_xyz(colour, cmfs, sd)).max():.1e}")
    np.testing.assert_allclose(matching.primaries_xyz() @ weights, colour_sum_xyz(colour, cmfs, sd),
                               rtol=0, atol=TOLERANCE_MATCH)
    np.testing.assert_allclose(matching.stimulus_xyz((sd.wavelengths, sd.values)), colour_sum_xyz(colour, cmfs, sd),
                               rtol=0, atol=TOLERANCE_MATCH)


def test_equal_amounts_match_the_equal_energy_white():
    primaries = matching.primaries_xyz()
    white = primaries @ np.ones(3)
    np.testing.assert_allclose(white / white[1], (1.0, 1.0, 1.0), rtol=0, atol=1e-12)
    np.testing.assert_allclose(primaries[1], CIE_UNIT_LUMINANCES, rtol=0, atol=TOLERANCE_UNIT_LUMINANCES)


def test_rgb_cmfs_agree_with_wright_and_guild(colour):
    table_wavelengths, table = matching.wright_guild_rgb_cmfs()
    ours_wavelengths, ours = matching.cie_rgb_cmfs()
    msds = colour.MSDS_CMFS[matching.WRIGHT_GUILD_NAME]
    np.testing.assert_array_equal(table, msds.values)
    assert table[:, 0].min() < 0
    rows = np.searchsorted(ours_wavelengths, table_wavelengths)
    print(f"derived RGB CMFs vs Wright & Guild: {np.abs(ours[rows] - table).max():.2e}")
    np.testing.assert_allclose(ours[rows], table, rtol=0, atol=TOLERANCE_WRIGHT_GUILD)


# -- The lecture's CIE RGB -> XYZ matrix ----------------------------------------------------------
def test_lecture_matrix_is_what_the_primaries_give():
    derived = matching.cie_rgb_to_xyz_matrix()
    print(f"lecture vs derived: {np.abs(derived - chromaticity.CIE_RGB_TO_XYZ).max():.2e}")
    np.testing.assert_allclose(derived, chromaticity.CIE_RGB_TO_XYZ, rtol=0, atol=TOLERANCE_LECTURE_DERIVED)
    # its 1/0.17697 form is the primaries' matrix with red's luminance 1
    np.testing.assert_allclose(matching.primaries_xyz() / matching.primaries_xyz().sum(axis=1, keepdims=True),
                               derived, rtol=0, atol=1e-12)


def test_lecture_matrix_is_colour_sciences_cie_rgb(colour):
    theirs = colour.RGB_COLOURSPACES["CIE RGB"].matrix_RGB_to_XYZ
    np.testing.assert_allclose(theirs, chromaticity.CIE_RGB_TO_XYZ, rtol=0, atol=TOLERANCE_LECTURE_COLOURSPACE)


def test_lecture_matrix_is_the_fit_of_wright_and_guild_to_the_cie_1931_observer(colour, cmfs):
    """The fitted matrix maps colour-science's Wright & Guild table onto its CIE 1931 XYZ table,
    is the lecture's within TOLERANCE_LECTURE_FIT and carries the lecture's 1/0.17697 scale."""
    matrix, scale = matching.fitted_cie_rgb_to_xyz_matrix()
    msds = colour.MSDS_CMFS[matching.WRIGHT_GUILD_NAME]
    residual = np.abs(msds.values @ (scale * matrix).T - cmfs[msds.wavelengths]).max()
    print(f"lecture vs fit: {np.abs(matrix - chromaticity.CIE_RGB_TO_XYZ).max():.2e}, 1/s = {1 / scale:.6f}, "
          f"residual {residual:.2e}")
    np.testing.assert_allclose(matrix.sum(axis=1), 1.0, rtol=0, atol=1e-12)
    np.testing.assert_allclose(matrix, chromaticity.CIE_RGB_TO_XYZ, rtol=0, atol=TOLERANCE_LECTURE_FIT)
    assert 1 / scale == pytest.approx(0.17697, abs=TOLERANCE_LUMINANCE_FACTOR)
    assert residual < TOLERANCE_FIT_RESIDUAL


def test_lecture_matrix_is_colour_sciences_primary_matrix(colour, cmfs):
    """colour-science alone: its normalised primary matrix of the CIE 1931 observer's xy at
    700, 546.1 and 435.8 nm (its own interpolation) and the equal-energy white, rows normalised
    to 1 as printed, is the lecture's matrix and the fitted one within their tolerances."""
    xy = colour.XYZ_to_xy(np.array([cmfs[wavelength] for wavelength in chromaticity.CIE_RGB_PRIMARY_WAVELENGTHS]))
    npm = colour.normalised_primary_matrix(xy, [1 / 3, 1 / 3])
    npm /= npm.sum(axis=1, keepdims=True)
    fitted, _scale = matching.fitted_cie_rgb_to_xyz_matrix()
    print(f"colour-science's primaries vs lecture {np.abs(npm - chromaticity.CIE_RGB_TO_XYZ).max():.2e}, "
          f"vs fit {np.abs(npm - fitted).max():.2e}, vs derived {np.abs(npm - matching.cie_rgb_to_xyz_matrix()).max():.2e}")
    np.testing.assert_allclose(npm, chromaticity.CIE_RGB_TO_XYZ, rtol=0, atol=TOLERANCE_LECTURE_PRIMARIES)
    np.testing.assert_allclose(npm, fitted, rtol=0, atol=TOLERANCE_LECTURE_PRIMARIES)
    np.testing.assert_allclose(npm, matching.cie_rgb_to_xyz_matrix(), rtol=0, atol=TOLERANCE_PRIMARY_INTERPOLATION)


# -- Cone fundamentals ----------------------------------------------------------------------------
@pytest.mark.parametrize("name, shape, peaks", [
    # peak wavelengths, nm: Stockman & Sharpe (2000) 2 degree; Smith & Pokorny (1975) at 5 nm
    ("STOCKMAN_SHARPE_2", (390.0, 830.0, 441), (570.0, 543.0, 442.0)),
    ("SMITH_POKORNY_1975", (380.0, 780.0, 81), (565.0, 545.0, 440.0)),
])
def test_cone_fundamentals_are_colour_sciences(colour, name, shape, peaks):
    wavelengths, lms_bar = matching.cone_fundamentals(name)
    msds = colour.MSDS_CMFS[matching.CONE_FUNDAMENTALS[name]]
    np.testing.assert_array_equal(wavelengths, msds.wavelengths)
    np.testing.assert_array_equal(lms_bar, msds.values)
    assert (wavelengths[0], wavelengths[-1], len(wavelengths)) == shape
    np.testing.assert_allclose(lms_bar.max(axis=0), 1.0, rtol=0, atol=1.5e-3)  # Smith & Pokorny's M: 0.999
    assert tuple(wavelengths[np.argmax(lms_bar, axis=0)]) == peaks


def test_smith_pokorny_table_is_the_cvd_model(cmfs):
    """cvd.py's LMS matrix on the spectral colours' Judd-Vos chromaticities gives the table's
    L / (L + M), up to the table's own scale of L against M."""
    wavelengths, lms_bar = matching.cone_fundamentals("SMITH_POKORNY_1975")
    inside = (wavelengths >= 400) & (wavelengths <= 700)
    xyz = cmfs[wavelengths[inside]]
    xy = cone_model.judd_vos_xy(xyz[:, :2] / xyz.sum(axis=1, keepdims=True))
    judd_vos_xyz = np.stack([xy[:, 0] / xy[:, 1], np.ones(len(xy)), (1 - xy.sum(axis=1)) / xy[:, 1]], axis=1)
    lms = judd_vos_xyz @ cone_model.LMS_FROM_XYZ_JUDD_VOS_SMITH_POKORNY_1975.T
    ratio_model = lms[:, 0] / (lms[:, 0] + lms[:, 1])
    l_bar, m_bar = lms_bar[inside, 0], lms_bar[inside, 1]
    # the L/M scale k of the table that fits best (minimax, to 1e-4)
    scales = np.linspace(1.5, 1.7, 2001)
    errors = np.abs(scales[:, None] * l_bar / (scales[:, None] * l_bar + m_bar) - ratio_model).max(axis=1)
    k, error = scales[np.argmin(errors)], errors.min()
    print(f"Smith & Pokorny: L/(L+M) within {error:.2e} (k = {k:.4f})")
    assert error < TOLERANCE_SMITH_POKORNY_RATIO


# -- The lecture's incandescent light --------------------------------------------------------------
def test_lecture_incandescent_closest_lights(colour):
    lights = closest_light.closest_lights((255, 220, 160))
    # colour-science's sRGB decoding and 4-decimal XYZ -> sRGB matrix (its RGB_to_XYZ matrix is the
    # exact inverse of the primaries', 4e-6 away in uv)
    linear = colour.cctf_decoding(np.array([255, 220, 160]) / 255, function="sRGB")
    xyz = np.linalg.solve(colour.RGB_COLOURSPACES["sRGB"].matrix_XYZ_to_RGB, linear)
    uv = colour.xy_to_UCS_uv(colour.XYZ_to_xy(xyz))
    np.testing.assert_allclose(lights.uv, uv, rtol=0, atol=1e-6)
    cct, duv = colour.uv_to_CCT(uv, method="Ohno 2013")
    print(f"(255, 220, 160): {lights.temperature:.2f} K, |Duv| {lights.temperature_distance:.5f}; "
          f"Ohno 2013 {cct:.2f} K, Duv {duv:.5f}; nearest illuminant {lights.illuminant} at "
          f"{lights.illuminant_distance:.5f}")
    assert lights.temperature == pytest.approx(cct, abs=TOLERANCE_CCT_KELVIN)
    assert lights.temperature_distance == pytest.approx(abs(duv), abs=TOLERANCE_DUV)
    assert lights.temperature == pytest.approx(LECTURE_INCANDESCENT_CCT, abs=0.1)
    assert lights.illuminant == LECTURE_INCANDESCENT_ILLUMINANT


def test_nearest_illuminant_is_nearest_by_colour_sciences_sums(colour, cmfs):
    lights = closest_light.closest_lights((255, 220, 160))
    distances = {}
    for name, sd in colour.SDS_ILLUMINANTS.items():
        xy = colour.XYZ_to_xy(colour_sum_xyz(colour, cmfs, sd))
        distances[name] = float(np.hypot(*(colour.xy_to_UCS_uv(xy) - lights.uv)))
    assert min(distances, key=distances.get) == lights.illuminant
    assert distances[lights.illuminant] == pytest.approx(lights.illuminant_distance, abs=1e-9)


def test_nearest_blackbody_is_colour_sciences_by_brute_force(colour, cmfs):
    """colour.sd_blackbody at 360 - 830 nm, 1 nm, summed by colour.sd_to_XYZ, searched on a
    logarithmic grid of 300 temperatures over the whole range, then every 1 K and every 0.01 K
    around the best: the same temperature (to the last grid's step) and distance."""
    lights = closest_light.closest_lights(closest_light.LECTURE_INCANDESCENT)
    shape = colour.SpectralShape(360, 830, 1)
    trimmed = cmfs.copy().trim(shape)

    def distance(kelvin):
        xyz = colour.sd_to_XYZ(colour.sd_blackbody(kelvin, shape), trimmed, method="Integration", k=1)
        return float(np.hypot(*(colour.xy_to_UCS_uv(colour.XYZ_to_xy(xyz)) - lights.uv)))

    grid = np.geomspace(*closest_light.TEMPERATURE_RANGE, 300)
    for step in (None, 1.0, 0.01):
        if step is not None:
            grid = np.arange(best - reach, best + reach + step / 2, step)
        distances = [distance(kelvin) for kelvin in grid]
        index = int(np.argmin(distances))
        best, reach = grid[index], (grid[min(index + 1, len(grid) - 1)] - grid[max(index - 1, 0)])
    print(f"brute force: {best:.2f} K at {min(distances):.6f}; closest_lights {lights.temperature:.3f} K")
    assert lights.temperature == pytest.approx(best, abs=TOLERANCE_BRUTE_FORCE_KELVIN)
    assert lights.temperature_distance == pytest.approx(min(distances), abs=1e-9)


def test_an_illuminants_own_color_finds_its_temperature():
    """Illuminant A's 8-bit sRGB colour (255, 178, 100) is a 2856 K blackbody's, but for the 8-bit
    rounding: measured 2848.3 K, |Duv| 3.0e-4 (and LED-BH1 is nearer than A, 1.7e-4 against 4.3e-4)."""
    lights = closest_light.closest_lights((255, 178, 100))
    assert lights.temperature == pytest.approx(2856.0, abs=10.0)
    assert lights.temperature_distance < 5e-4


# -- Bad input ------------------------------------------------------------------------------------
@pytest.mark.parametrize("test, allowed", [
    (300, r"expected a finite real number in \[360, 830\]"),
    (math.nan, r"in \[360, 830\]"),
    ("500", "expected a wavelength in nm or a pair"),
    (([500, 400], [1, 1]), "strictly increasing"),
    (([400, 500], [1, -1]), ">= 0"),
])
def test_bad_test_light_raises_naming_test(test, allowed):
    with pytest.raises(ValueError, match=bad_input.named("test", test, allowed)):
        matching.match_weights(test)


@pytest.mark.parametrize("codes", [(256, 0, 0), (0, 0, 0), (255, 220), "red", (255.0, 220, 160), (True, 0, 0)])
def test_bad_codes_raise_naming_codes(codes):
    with pytest.raises(ValueError, match=bad_input.named("codes", codes, r"expected 3 integers in \[0, 255\]")):
        closest_light.closest_lights(codes)


def test_bad_cone_fundamentals_name():
    with pytest.raises(ValueError, match=bad_input.named("name", "LMS", "expected one of STOCKMAN_SHARPE_2")):
        matching.cone_fundamentals("LMS")
