"""Tests for addon/maths/spectral.py (bpy-free): spectral light colours against colour-science."""

import math
import warnings

import numpy as np
import pytest

import bad_input

from shading_lab.addon.maths import spectral, srgb, colour_science, srgb_colour_space

# Against colour-science's sum of the same spectrum at 1 nm: the same arithmetic, measured at
# most 2.3e-16 (XYZ and light colours, every illuminant, blackbody and grid_spectra case).
TOLERANCE_COLOUR_SCIENCE = 1e-6
TOLERANCE_PLANCK_RELATIVE = 1e-12
TOLERANCE_MATRIX_4_DECIMALS = 5e-5
TOLERANCE_MATRIX_PRODUCT = 1e-12
# 0.2126 R + 0.7152 G + 0.0722 B of XYZ -> RGB with the 4-decimal matrix, for Y = 1.
TOLERANCE_LUMINANCE_MATRIX_ROUNDING = 1e-4
# ASTM E308 (colour-science's default method) vs linear interpolation and summation at 1 nm:
# measured 5.8e-5 (A), 1.4e-4 (D65), 8.2e-4 (FL2, whose mercury lines E308 weights differently).
TOLERANCE_ASTM_E308 = 1e-3
# Tabulated D65 (CIE 15, 5 nm, summed at 1 nm) vs the white of the 4-decimal sRGB matrix:
# measured 2.4e-4.
TOLERANCE_D65_TABLE_WHITE = 3e-4

ILLUMINANTS = ("A", "D65", "D50", "FL2", "FL11", "LED-B3", "HP1")
TEMPERATURES = (1000.0, 1500.0, 2856.0, 4000.0, 4500.0, 6500.0, 10000.0, 25000.0)

# 8-bit sRGB codes of the light colours (scale "MAX"), as the brief quotes them and as
# computed: illuminant A, and blackbodies at 4000 and 4500 K.
CODES_A = (255, 178, 100)
CODES_4000K = (255, 211, 165)
CODES_4500K = (255, 222, 188)
# The lecture's "RGB (255, 220, 160)" for incandescent light is not illuminant A (2856 K):
# its green is between a 4000 K and a 4500 K blackbody's, its blue below both.
LECTURE_INCANDESCENT = (255, 220, 160)


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


@pytest.fixture(scope="module")
def cmfs(colour):
    return colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]


def colour_emitter_xyz(colour, cmfs, sd):
    """colour-science's XYZ of a spectral distribution as the extension integrates it."""
    return colour_emitter_xyz_at_1nm(colour, cmfs, sd.wavelengths, sd.values)


def colour_emitter_xyz_at_1nm(colour, cmfs, wavelengths, values):
    """colour-science's XYZ of a tabulated emitter, interpolated linearly to the CMFs' 1 nm
    wavelengths within the data's range, integrated there under illuminant E, Y = 1."""
    shape = colour.SpectralShape(max(math.ceil(wavelengths[0]), cmfs.shape.start),
                                 min(math.floor(wavelengths[-1]), cmfs.shape.end), 1)
    with warnings.catch_warnings():  # colour-science's note that irregular data has no single interval
        warnings.filterwarnings("ignore", "\".*\" spectral distribution is not uniform")
        sd = colour.SpectralDistribution(dict(zip(wavelengths, values)), interpolator=colour.LinearInterpolator)
        sd.interpolate(shape, interpolator=colour.LinearInterpolator)
    xyz = colour.sd_to_XYZ(sd, cmfs.copy().trim(shape), illuminant=colour.sd_ones(shape), method="Integration")
    return xyz / xyz[1]


def colour_light_color(colour, xyz, scale="MAX"):
    rgb = colour.XYZ_to_RGB(xyz, "sRGB", chromatic_adaptation_transform=None, apply_cctf_encoding=False)
    rgb = np.maximum(rgb, 0.0)
    return rgb / rgb.max() if scale == "MAX" else rgb


def codes8(colour, rgb):
    return tuple(int(c) for c in np.round(255 * colour.cctf_encoding(np.asarray(rgb), function="sRGB")))


def write_csv(path, rows, header=None):
    lines = ([header] if header else []) + [",".join(map(str, row)) for row in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


# -- Spectra -----------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ILLUMINANTS)
def test_illuminant_spectrum_is_colour_sds_illuminants(colour, name):
    wavelengths, values = spectral.illuminant_spectrum(name)
    sd = colour.SDS_ILLUMINANTS[name]
    np.testing.assert_array_equal(wavelengths, sd.wavelengths)
    np.testing.assert_array_equal(values, sd.values)


def test_illuminant_names_are_colour_sds_illuminants(colour):
    assert spectral.illuminant_names() == tuple(sorted(colour.SDS_ILLUMINANTS))


@pytest.mark.parametrize("kelvin", TEMPERATURES)
def test_blackbody_spectrum_matches_colour_sd_blackbody(colour, cmfs, kelvin):
    wavelengths, values = spectral.blackbody_spectrum(kelvin)
    sd = colour.sd_blackbody(kelvin, cmfs.shape)
    np.testing.assert_allclose(wavelengths, sd.wavelengths, rtol=0, atol=1e-9)
    np.testing.assert_allclose(values, sd.values, rtol=TOLERANCE_PLANCK_RELATIVE, atol=0)


def test_cmfs_are_colour_cie_1931_2_degree(cmfs):
    wavelengths, xyz_bar = spectral.cmfs_cie1931()
    np.testing.assert_array_equal(wavelengths, cmfs.wavelengths)
    np.testing.assert_array_equal(xyz_bar, cmfs.values)
    assert (wavelengths[0], wavelengths[-1]) == spectral.CMFS_RANGE


# -- Integration and conversion ----------------------------------------------------------------
@pytest.mark.parametrize("name", spectral.illuminant_names())  # every one, on its own grid (5 or 10 nm)
def test_illuminant_xyz_matches_colour_science(colour, cmfs, name):
    ours = spectral.emitter_xyz(*spectral.illuminant_spectrum(name))
    theirs = colour_emitter_xyz(colour, cmfs, colour.SDS_ILLUMINANTS[name])
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=TOLERANCE_COLOUR_SCIENCE)


@pytest.mark.parametrize("name", ("A", "D65", "FL2"))
def test_illuminant_xyz_is_close_to_colour_science_default_astm_e308(colour, name):
    theirs = colour.sd_to_XYZ(colour.SDS_ILLUMINANTS[name])
    np.testing.assert_allclose(spectral.emitter_xyz(*spectral.illuminant_spectrum(name)), theirs / theirs[1],
                               rtol=0, atol=TOLERANCE_ASTM_E308)


def test_d65_xyz_is_the_d65_white(colour):
    xyz = spectral.emitter_xyz(*spectral.illuminant_spectrum("D65"))
    xy = xyz[:2] / xyz.sum()
    np.testing.assert_allclose(xy, colour.CCS_ILLUMINANTS["CIE 1931 2 Degree Standard Observer"]["D65"],
                               atol=TOLERANCE_MATRIX_4_DECIMALS)


@pytest.mark.parametrize("kelvin", TEMPERATURES)
def test_blackbody_xyz_matches_colour_science(colour, cmfs, kelvin):
    ours = spectral.emitter_xyz(*spectral.blackbody_spectrum(kelvin))
    theirs = colour_emitter_xyz(colour, cmfs, colour.sd_blackbody(kelvin, cmfs.shape))
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=TOLERANCE_COLOUR_SCIENCE)


def test_xyz_to_srgb_matrix_is_the_lectures_and_colour_sciences(colour):
    matrix = colour.RGB_COLOURSPACES["sRGB"].matrix_XYZ_to_RGB
    np.testing.assert_allclose(srgb_colour_space.XYZ_TO_LINEAR_SRGB, matrix, rtol=0, atol=TOLERANCE_MATRIX_4_DECIMALS)
    xyz = np.random.default_rng(7).random((100, 3))
    theirs = colour.XYZ_to_RGB(xyz, "sRGB", chromatic_adaptation_transform=None, apply_cctf_encoding=False)
    np.testing.assert_allclose(spectral.linear_rec709_from_xyz(xyz), theirs, rtol=0, atol=TOLERANCE_MATRIX_PRODUCT)


@pytest.mark.parametrize("scale", spectral.SCALES)
@pytest.mark.parametrize("source", [("illuminant", name) for name in ILLUMINANTS]
                         + [("temperature", kelvin) for kelvin in TEMPERATURES])
def test_light_color_matches_colour_science(colour, cmfs, source, scale):
    key, value = source
    sd = colour.SDS_ILLUMINANTS[value] if key == "illuminant" else colour.sd_blackbody(value, cmfs.shape)
    theirs = colour_light_color(colour, colour_emitter_xyz(colour, cmfs, sd), scale)
    ours = spectral.light_color(**{key: value}, scale=scale)
    assert isinstance(ours, tuple) and len(ours) == 3 and all(type(c) is float for c in ours)
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=TOLERANCE_COLOUR_SCIENCE)
    if scale == "MAX":
        assert max(ours) == 1.0


@pytest.mark.parametrize("source, codes", [({"illuminant": "A"}, CODES_A), ({"temperature": 4000}, CODES_4000K),
                                           ({"temperature": 4500}, CODES_4500K)])
def test_8bit_srgb_figures(colour, source, codes):
    rgb = spectral.light_color(**source)
    assert codes8(colour, rgb) == codes
    assert tuple(int(c) for c in srgb.code8(srgb.srgb_encode(np.array(rgb)))) == codes


def test_lecture_incandescent_figure_is_cooler_than_illuminant_a(colour):
    a = codes8(colour, spectral.light_color(illuminant="A"))
    assert a[1] < LECTURE_INCANDESCENT[1] and a[2] < LECTURE_INCANDESCENT[2]
    assert CODES_4000K[1] <= LECTURE_INCANDESCENT[1] <= CODES_4500K[1]
    assert LECTURE_INCANDESCENT[2] < CODES_4000K[2]


@pytest.mark.parametrize("source", [{"illuminant": "A"}, {"illuminant": "FL2"}, {"temperature": 4000}])
def test_scale_y_is_unit_luminance(source):
    rgb = np.array(spectral.light_color(**source, scale="Y"))
    assert float(rgb @ srgb_colour_space.REC709_LUMINANCE_WEIGHTS) == pytest.approx(
        1.0, abs=TOLERANCE_LUMINANCE_MATRIX_ROUNDING)
    maximum = np.array(spectral.light_color(**source, scale="MAX"))
    np.testing.assert_allclose(rgb / rgb.max(), maximum, rtol=0, atol=1e-12)


def test_d65_is_white():
    np.testing.assert_allclose(spectral.light_color(illuminant="D65"), (1, 1, 1), rtol=0,
                               atol=TOLERANCE_D65_TABLE_WHITE)


# -- Out of gamut: negative components are clipped to 0 before scaling -------------------------
def test_low_temperature_blackbody_is_out_of_gamut_and_clipped():
    xyz = spectral.emitter_xyz(*spectral.blackbody_spectrum(1000))
    raw = spectral.linear_rec709_from_xyz(xyz)
    assert raw[2] < 0, "a 1000 K blackbody lies outside the sRGB gamut (negative blue)"
    rgb = spectral.light_color(temperature=1000)
    assert rgb[2] == 0.0
    np.testing.assert_allclose(rgb[:2], raw[:2] / raw[0], rtol=0, atol=1e-12)


def test_monochromatic_light_is_clipped_to_the_gamut():
    wavelengths = np.arange(360.0, 831.0)
    values = np.where(wavelengths == 520.0, 1.0, 0.0)
    raw = spectral.linear_rec709_from_xyz(spectral.emitter_xyz(wavelengths, values))
    assert raw[0] < 0 and raw[2] < 0
    rgb = spectral.light_color(spectrum=(wavelengths, values))
    assert rgb == (0.0, 1.0, 0.0)


# -- CSV files ----------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ("A", "FL2", "LED-B3"))
def test_csv_of_an_illuminant_gives_its_colour(colour, tmp_path, name):
    sd = colour.SDS_ILLUMINANTS[name]
    path = write_csv(tmp_path / f"{name}.csv", zip(sd.wavelengths, sd.values), header="wavelength,power")
    wavelengths, values = spectral.read_spectrum_csv(path)
    np.testing.assert_array_equal(wavelengths, sd.wavelengths)
    np.testing.assert_array_equal(values, sd.values)
    assert spectral.light_color(spd_csv=str(path)) == spectral.light_color(illuminant=name)


def test_csv_formats(tmp_path):
    rows = [(400, 0.5), (500, 1.0), (600, 0.75), (700, 0.25)]
    expected = spectral.light_color(spectrum=(np.array([r[0] for r in rows], float), np.array([r[1] for r in rows])))
    variants = {
        "semicolon.csv": "\ufeffnm;W\n" + "".join(f"{w};{v}\n" for w, v in rows),
        "tabs.tsv": "# measured\n\n" + "".join(f"{w}\t{v}\n" for w, v in rows),
        "spaces.txt": "".join(f"  {w}   {v:e}  \n" for w, v in rows),
        "comma_crlf.csv": "Wavelength (nm), Value\r\n" + "".join(f"{w}.0, {v}\r\n" for w, v in rows),
    }
    for name, text in variants.items():
        path = tmp_path / name
        path.write_text(text, encoding="utf-8", newline="")
        assert spectral.light_color(spd_csv=path) == expected, name


def grid_spectra(colour):
    """Spectra as datasheets and hand-typed files give them, (wavelengths, values) each: on
    irregular, coarse and dense grids, and single peaks narrower than the CMFs' 5 nm detail."""
    rng = np.random.default_rng(2004)
    table = {name: colour.SDS_ILLUMINANTS[name] for name in ("A", "FL2", "FL11", "LED-B3")}

    def sampled(name, wavelengths):
        sd = table[name]
        return wavelengths, np.interp(wavelengths, sd.wavelengths, sd.values)

    def irregular(count, low=380.0, high=780.0):
        inner = np.round(rng.uniform(low, high, count - 2), 1)
        return np.unique(np.concatenate([[low], inner, [high]]))

    dense = 380.37 + np.cumsum(rng.uniform(0.3, 0.7, 790))
    peak = np.unique(np.round(np.concatenate([rng.uniform(380.0, 780.0, 15), rng.uniform(575.0, 605.0, 20)]), 2))
    return {
        "irregular 40, A": sampled("A", irregular(40)),
        "irregular 40, FL2": sampled("FL2", irregular(40)),
        "irregular 40, LED-B3": sampled("LED-B3", irregular(40)),
        "irregular 40, FL11 from 365.5 nm": sampled("FL11", irregular(40, 365.5, 800.0)),
        "10 nm, FL2": sampled("FL2", np.arange(380.0, 781.0, 10.0)),
        "10 nm, FL11": sampled("FL11", np.arange(380.0, 781.0, 10.0)),
        "20 nm, FL2": sampled("FL2", np.arange(380.0, 781.0, 20.0)),
        "20 nm, LED-B3": sampled("LED-B3", np.arange(380.0, 781.0, 20.0)),
        "dense 0.5 nm irregular, FL11": sampled("FL11", dense[dense < 780.0]),
        "single peak, 589.3 nm gaussian on a floor": (peak, 0.05 + np.exp(-0.5 * ((peak - 589.3) / 4.0) ** 2)),
        "single peak, 3-point triangle at 532.4 nm": (np.array([529.6, 532.4, 535.2]), np.array([0.0, 1.0, 0.0])),
    }


@pytest.mark.parametrize("case", grid_spectra(colour_science.import_colour()))
def test_csv_on_any_grid_matches_colour_science_at_1nm(colour, cmfs, tmp_path, case):
    wavelengths, values = grid_spectra(colour)[case]
    path = write_csv(tmp_path / "spectrum.csv", zip(wavelengths, values), header="nm,power")
    theirs = colour_emitter_xyz_at_1nm(colour, cmfs, wavelengths, values)
    np.testing.assert_allclose(spectral.emitter_xyz(*spectral.read_spectrum_csv(path)), theirs,
                               rtol=0, atol=TOLERANCE_COLOUR_SCIENCE)
    ours = spectral.light_color(spd_csv=str(path))
    print(f"{case}: {np.abs(np.subtract(ours, colour_light_color(colour, theirs))).max():.2e}")
    np.testing.assert_allclose(ours, colour_light_color(colour, theirs), rtol=0, atol=TOLERANCE_COLOUR_SCIENCE)


def test_a_spectrum_is_summed_at_the_observers_whole_nanometres_within_its_range(tmp_path):
    """Two samples around the observer's range: a flat spectrum over all of 360 - 830 nm, the
    equal-energy illuminant E; ends between whole nanometres: only the ones inside count."""
    table_wavelengths, table = spectral.cmfs_cie1931()
    flat = write_csv(tmp_path / "flat.csv", [(300, 2.5), (900, 2.5)])
    np.testing.assert_allclose(spectral.emitter_xyz(*spectral.read_spectrum_csv(flat)),
                               table.sum(axis=0) / table[:, 1].sum(), rtol=0, atol=1e-12)
    np.testing.assert_array_equal(spectral.observer_wavelengths(np.array([400.2, 402.0, 450.9])),
                                  np.arange(401.0, 451.0))
    inside = (table_wavelengths >= 401) & (table_wavelengths <= 450)
    ramp = write_csv(tmp_path / "ramp.csv", [(400.2, 0.0), (450.9, 1.0)])
    expected = ((table_wavelengths[inside] - 400.2) / 50.7) @ table[inside]
    np.testing.assert_allclose(spectral.emitter_xyz(*spectral.read_spectrum_csv(ramp)), expected / expected[1],
                               rtol=0, atol=1e-12)


BAD_CSVS = {
    "one column": ("400\n500\n600\n", "1 column"),
    "three columns": ("400,1,2\n500,1,2\n", "3 column"),
    "missing value": ("400,1\n500,\n600,1\n", "not numeric"),
    "non-numeric value": ("400,1\n500,bright\n600,1\n", "line 2 is not numeric"),
    "non-numeric wavelength": ("400,1\nfive hundred,1\n", "not numeric"),
    "decreasing": ("400,1\n600,1\n500,1\n", "strictly increasing"),
    "repeated wavelength": ("400,1\n500,1\n500,2\n600,1\n", "strictly increasing"),
    "negative value": ("400,1\n500,-0.1\n600,1\n", ">= 0"),
    "nan": ("400,1\n500,nan\n600,1\n", "finite"),
    "infinite": ("400,1\n500,inf\n", "finite"),
    "empty": ("", "at least 2 lines"),
    "header only": ("wavelength,value\n", "at least 2 lines"),
    "one row": ("550,1\n", "at least 2 lines"),
    "micrometres": ("0.4,1\n0.5,1\n0.6,1\n", "in nm"),
    "all zero": ("400,0\n500,0\n600,0\n", "emits nothing"),
    "outside the observer": ("200,1\n300,1\n350,1\n", "within 360 - 830 nm"),
    "less than 2 nm of the observer": ("829.5,1\n831,1\n", "at least 2 whole nanometres within 360 - 830 nm"),
}


@pytest.mark.parametrize("case", BAD_CSVS)
def test_bad_csv_raises_naming_spd_csv(tmp_path, case):
    text, message = BAD_CSVS[case]
    path = tmp_path / "bad.csv"
    path.write_text(text)
    with pytest.raises(ValueError, match=message) as info:
        spectral.light_color(spd_csv=str(path))
    assert f"spd_csv={str(path)!r}" in str(info.value)


def test_missing_or_unreadable_csv(tmp_path):
    with pytest.raises(ValueError, match=bad_input.named("spd_csv", str(tmp_path / "nowhere.csv"), "cannot read")):
        spectral.read_spectrum_csv(tmp_path / "nowhere.csv")
    (tmp_path / "binary.csv").write_bytes(b"\xff\xfe\x00\x81\x00")
    with pytest.raises(ValueError, match=bad_input.named("spd_csv", str(tmp_path / "binary.csv"), "cannot read")):
        spectral.read_spectrum_csv(tmp_path / "binary.csv")


# -- Bad arguments ------------------------------------------------------------------------------
BAD_SOURCES = [
    ({}, "expected exactly one of illuminant, temperature or spd_csv; got none"),
    ({"illuminant": "A", "temperature": 4000}, "illuminant='A', temperature=4000: expected exactly one of"),
    ({"temperature": 4000, "spd_csv": "x.csv"}, "temperature=4000, spd_csv='x.csv': expected exactly one of"),
]


@pytest.mark.parametrize("keywords, message", BAD_SOURCES)
def test_not_exactly_one_source_raises_naming_the_sources(keywords, message):
    with pytest.raises(ValueError, match=message):
        spectral.light_color(**keywords)


# (keywords, the one at fault, what the message says is allowed)
BAD_ARGUMENTS = [
    ({"temperature": 0}, "temperature", "expected a finite real number > 0"),
    ({"temperature": -300.0}, "temperature", "> 0"),
    ({"temperature": math.nan}, "temperature", "> 0"),
    ({"temperature": math.inf}, "temperature", "> 0"),
    ({"temperature": True}, "temperature", "> 0"),
    ({"temperature": "4000"}, "temperature", "> 0"),
    ({"illuminant": "D66"}, "illuminant", "expected one of A, B, C, D50"),
    ({"illuminant": "a"}, "illuminant", "expected one of"),
    ({"illuminant": 65}, "illuminant", "expected one of"),
    ({"illuminant": "A", "scale": "LUMINANCE"}, "scale", "expected one of MAX, Y"),
    ({"illuminant": "A", "scale": None}, "scale", "expected one of MAX, Y"),
    ({"spd_csv": 42}, "spd_csv", "expected the path of a CSV file"),
    ({"spd_csv": ""}, "spd_csv", "expected the path of a CSV file"),
    ({"spectrum": [1, 2, 3]}, "spectrum", "expected a pair"),
]


@pytest.mark.parametrize("keywords, param, allowed", BAD_ARGUMENTS)
def test_bad_arguments_raise_naming_the_parameter(keywords, param, allowed):
    with pytest.raises(ValueError, match=bad_input.named(param, keywords[param], allowed)):
        spectral.light_color(**keywords)


def test_a_bad_spectrum_array_is_named():
    with pytest.raises(ValueError, match="spectrum: wavelengths must be strictly increasing; got 500 then 400 nm"):
        spectral.light_color(spectrum=([500, 400], [1, 1]))


# (wavelengths, values, the message): each names the first offending sample, found by hand.
BAD_SPECTRA = [
    ({400: 1.0, 500: 1.0}, [1.0, 1.0], "expected arrays of real numbers"),  # a dict: TypeError
    (["400", "five hundred"], [1.0, 1.0], "expected arrays of real numbers"),  # ValueError
    ([[400.0, 500.0], [600.0, 700.0]], [[1.0, 1.0], [1.0, 1.0]], r"expected two 1-D arrays .* \(2, 2\)"),
    ([400.0, 500.0, 600.0], [1.0, 1.0], r"same length >= 2; got shapes \(3,\) and \(2,\)"),
    ([400.0, 500.0], [1.0, 1.0, 1.0], r"same length >= 2; got shapes \(2,\) and \(3,\)"),
    ([550.0], [1.0], r"same length >= 2; got shapes \(1,\) and \(1,\)"),
    # Steps of +0.5, +99.5, -0.5, +100.5: the third is the first that does not increase.
    ([400.0, 400.5, 500.0, 499.5, 600.0], [1.0] * 5, "strictly increasing; got 500 then 499.5 nm"),
    ([400.0, 500.0, 500.0, 600.0], [1.0] * 4, "strictly increasing; got 500 then 500 nm"),
    ([400.0, 500.0, 600.0, 700.0, 800.0], [1.0, 0.0, 2.0, -0.5, 1.0], "values must be >= 0 .*; got -0.5 at 700 nm"),
    # Only 830 nm is a whole nanometre of the observer's range within 829.5 - 831 nm.
    ([829.5, 830.2, 831.0], [1.0] * 3, "at least 2 whole nanometres within 360 - 830 nm; got 829.5 - 831"),
]


@pytest.mark.parametrize("wavelengths, values, message", BAD_SPECTRA)
def test_a_bad_spectrum_names_its_first_bad_sample(wavelengths, values, message):
    with pytest.raises(ValueError, match=f"^spectrum: .*{message}"):
        spectral.light_color(spectrum=(wavelengths, values))


@pytest.mark.parametrize("spectrum", [([400.0, 500.0],), ([400.0, 500.0], [1.0, 1.0], [1.0, 1.0])])
def test_a_spectrum_that_is_not_a_pair_is_refused(spectrum):
    with pytest.raises(ValueError, match=r"expected a pair \(wavelengths, values\)"):
        spectral.light_color(spectrum=spectrum)


@pytest.mark.parametrize("xyz", [0.5, [0.5, 1.0], [0.5, 1.0, 0.5, 1.0]])
def test_xyz_that_is_not_a_triple_is_refused(xyz):
    with pytest.raises(ValueError, match=r"expected shape \(\.\.\., 3\)"):
        spectral.linear_rec709_from_xyz(xyz)


def test_deep_red_light_has_no_z_and_is_the_observers_700nm(cmfs):
    """CIE 1931 z-bar is 0 from 650 nm on: a 700 nm line has Z = 0 but is not dark."""
    wavelengths = np.arange(690.0, 711.0)
    values = np.where(wavelengths == 700.0, 1.0, 0.0)
    row = cmfs[700]
    assert row[2] == 0.0
    np.testing.assert_allclose(spectral.emitter_xyz(wavelengths, values), row / row[1], rtol=0, atol=1e-12)
    assert spectral.light_color(spectrum=(wavelengths, values)) == (1.0, 0.0, 0.0)


def test_csv_header_is_allowed_only_once_and_only_first(tmp_path):
    twice = write_csv(tmp_path / "twice.csv", [("wavelength", "value"), ("nm", "W"), (400, 1), (500, 1)])
    with pytest.raises(ValueError, match="line 2 is not numeric"):
        spectral.read_spectrum_csv(twice)
    late = write_csv(tmp_path / "late.csv", [(400, 1), ("wavelength", "value"), (500, 1)])
    with pytest.raises(ValueError, match="line 2 is not numeric"):
        spectral.read_spectrum_csv(late)


def test_a_reflectance_csv_may_reach_its_maximum_but_not_exceed_it(tmp_path):
    """read_spectrum_csv(..., maximum=1.0) checks a reflectance: 0 (black) and exactly 1 (a
    perfect white) are allowed, the first value above 1 is refused and named."""
    edges = write_csv(tmp_path / "edges.csv", [(400, 0.0), (500, 1.0), (600, 0.5)])
    wavelengths, values = spectral.read_spectrum_csv(edges, "reflectance", maximum=1.0)
    np.testing.assert_array_equal(wavelengths, [400.0, 500.0, 600.0])
    np.testing.assert_array_equal(values, [0.0, 1.0, 0.5])
    above = write_csv(tmp_path / "above.csv", [(400, 1.0), (500, 0.5), (600, 1.5), (700, 2.0)])
    with pytest.raises(ValueError, match=r"^reflectance=.*: values must be in \[0, 1\] \(reflectance\); "
                                         r"got 1\.5 at 600 nm$"):
        spectral.read_spectrum_csv(above, "reflectance", maximum=1.0)


def test_the_shortest_spectrum_allowed_is_summed_at_its_two_whole_nanometres(cmfs):
    """500 - 501 nm spans exactly 2 whole nanometres, the fewest allowed: a flat spectrum there
    is the CIE 1931 table's rows at 500 and 501 nm summed, over their Y."""
    rows = np.array([cmfs[500], cmfs[501]])
    expected = rows.sum(axis=0) / rows[:, 1].sum()
    np.testing.assert_allclose(spectral.emitter_xyz([500.0, 501.0], [1.0, 1.0]), expected,
                               rtol=0, atol=TOLERANCE_COLOUR_SCIENCE)
