"""Tests for addon/maths/chromaticity.py (bpy-free): the CIE 1931 xy diagram and its rasteriser."""

import importlib

import numpy as np
import pytest

import bad_input
from conftest import PACKAGE

chromaticity = importlib.import_module(f"{PACKAGE}.addon.maths.chromaticity")
srgb = importlib.import_module(f"{PACKAGE}.addon.maths.srgb")
colour_science = importlib.import_module(f"{PACKAGE}.addon.maths.colour_science")

TOLERANCE_EXACT = 1e-12
TOLERANCE_MATRIX_4_DECIMALS = 5e-5
# colour-science's CIE RGB matrix is derived from the primaries and rounded to 4 decimals;
# the lecture prints 5 (0.17697 vs 0.1769, 0.01 vs 0.0099, ...).
TOLERANCE_CIE_RGB_MATRIX = 1e-4
# The lecture's CIE RGB primaries vs the spectral locus at 700, 546.1, 435.8 nm (the locus
# interpolated linearly between its 1 nm entries).
TOLERANCE_CIE_RGB_PRIMARIES = 2e-4
# Chromaticities of the inverted 4-decimal matrix vs the nominal sRGB primaries and D65.
TOLERANCE_SRGB_XY_FROM_MATRIX = 1e-4

FRAME = chromaticity.Frame()
COLORS = chromaticity.COLORS
# (row, column) of the default 513 x 569 frame's pixels: 560 pixels a unit, a 32-pixel margin,
# x from 0, y from 0.9 down, multiples of 1/560 at pixel centres:
# column = floor(32.5 + 560 x), row = floor(32.5 + 560 (0.9 - y)).
PIXEL_RED = (351, 390)  # (0.64, 0.33)
PIXEL_GREEN = (200, 200)  # (0.30, 0.60)
PIXEL_BLUE = (502, 116)  # (0.15, 0.06)
PIXEL_D65 = (352, 207)  # (0.3127, 0.3290)
PIXEL_ORIGIN = (536, 32)  # (0, 0)


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


@pytest.fixture(scope="module")
def bare():
    return chromaticity.diagram()


def color_at(canvas, pixel):
    return tuple(canvas[pixel])


# -- Colorimetry --------------------------------------------------------------------------------
def test_spectral_locus_is_colour_xyz_to_xy_of_the_cmfs(colour):
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    wavelengths, xy = chromaticity.spectral_locus_xy()
    np.testing.assert_array_equal(wavelengths, cmfs.wavelengths)
    np.testing.assert_allclose(xy, colour.XYZ_to_xy(cmfs.values), rtol=0, atol=TOLERANCE_EXACT)


def test_xyz_to_xy_matches_colour_science(colour):
    xyz = np.random.default_rng(3).random((50, 3))
    np.testing.assert_allclose(chromaticity.xyz_to_xy(xyz), colour.XYZ_to_xy(xyz), rtol=0, atol=TOLERANCE_EXACT)
    assert np.all(np.isnan(chromaticity.xyz_to_xy([[0, 0, 0], [-1, 0, 0]])))


def test_xyz_to_srgb_matrix_agrees_with_colour_science_to_4_decimals(colour):
    space = colour.RGB_COLOURSPACES["sRGB"]
    np.testing.assert_allclose(chromaticity.XYZ_TO_LINEAR_SRGB, space.matrix_XYZ_to_RGB, rtol=0,
                               atol=TOLERANCE_MATRIX_4_DECIMALS)
    np.testing.assert_allclose(chromaticity.LINEAR_SRGB_TO_XYZ, space.matrix_RGB_to_XYZ, rtol=0,
                               atol=TOLERANCE_MATRIX_4_DECIMALS)


def test_lecture_cie_rgb_matrix_against_colour_science(colour):
    lecture = chromaticity.CIE_RGB_TO_XYZ
    theirs = colour.RGB_COLOURSPACES["CIE RGB"].matrix_RGB_to_XYZ
    np.testing.assert_allclose(lecture, theirs, rtol=0, atol=TOLERANCE_CIE_RGB_MATRIX)
    # Equal-energy RGB is equal-energy XYZ (white E) in both ...
    np.testing.assert_allclose(lecture.sum(axis=1), 1.0, rtol=0, atol=TOLERANCE_EXACT)
    # ... and the 1/0.17697 normalisation of some texts gives the red primary unit luminance.
    np.testing.assert_allclose((lecture / 0.17697)[1], (1.0, 4.5907, 0.0601), rtol=0, atol=TOLERANCE_CIE_RGB_MATRIX)


def test_cie_rgb_primaries_lie_on_the_spectral_locus():
    wavelengths, locus = chromaticity.spectral_locus_xy()
    on_locus = np.stack([[np.interp(w, wavelengths, locus[:, i]) for i in range(2)]
                         for w in chromaticity.CIE_RGB_PRIMARY_WAVELENGTHS])
    np.testing.assert_allclose(chromaticity.cie_rgb_primaries_xy(), on_locus, rtol=0,
                               atol=TOLERANCE_CIE_RGB_PRIMARIES)


def test_srgb_primaries_and_white_from_the_lecture_matrix():
    columns = chromaticity.xyz_to_xy(chromaticity.LINEAR_SRGB_TO_XYZ.T)
    np.testing.assert_allclose(columns, chromaticity.gamut_triangle_xy("sRGB"), rtol=0,
                               atol=TOLERANCE_SRGB_XY_FROM_MATRIX)
    np.testing.assert_allclose(chromaticity.xyz_to_xy(chromaticity.LINEAR_SRGB_TO_XYZ @ np.ones(3)),
                               chromaticity.white_point_xy("sRGB"), rtol=0, atol=TOLERANCE_SRGB_XY_FROM_MATRIX)
    np.testing.assert_array_equal(chromaticity.gamut_triangle_xy(), [[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]])
    np.testing.assert_array_equal(chromaticity.white_point_xy(), [0.3127, 0.3290])


# -- Pixels to chromaticities -------------------------------------------------------------------
def test_pixel_chromaticities_match_colour_science(colour):
    rgb = np.random.default_rng(5).random((20, 20, 3))
    xy = chromaticity.pixel_chromaticities(rgb)
    theirs = colour.XYZ_to_xy(colour.RGB_to_XYZ(rgb.reshape(-1, 3), "sRGB", apply_cctf_decoding=False,
                                                chromatic_adaptation_transform=None))
    # colour-science's RGB -> XYZ matrix is the published one, not the 4-decimal inverse's inverse.
    np.testing.assert_allclose(xy, theirs, rtol=0, atol=TOLERANCE_SRGB_XY_FROM_MATRIX)


def test_pixels_without_chromaticity_are_left_out():
    rgb = np.array([[1.0, 0, 0], [0, 0, 0], [np.nan, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [-1, -1, -1]])
    alpha = np.array([1.0, 1.0, 1.0, 0.0, 0.5, 1.0])
    xy = chromaticity.pixel_chromaticities(rgb, alpha)
    np.testing.assert_allclose(xy, chromaticity.xyz_to_xy(chromaticity.LINEAR_SRGB_TO_XYZ.T[[0, 2]]),
                               atol=TOLERANCE_EXACT)


def test_linear_pixels_decodes_srgb_codes():
    codes = np.array([[255, 128, 0, 255], [10, 200, 30, 128]]) / 255
    np.testing.assert_array_equal(chromaticity.linear_pixels(codes, "SRGB"), srgb.srgb_decode(codes[:, :3]))
    np.testing.assert_array_equal(chromaticity.linear_pixels(codes, "LINEAR"), codes[:, :3])
    with pytest.raises(ValueError, match=bad_input.named("transfer", "GAMMA", "expected one of SRGB, LINEAR")):
        chromaticity.linear_pixels(codes, "GAMMA")


# -- Canvas geometry ------------------------------------------------------------------------------
def test_frame_size_and_key_pixels():
    assert (FRAME.width, FRAME.height) == (513, 569)
    for xy, pixel in [((0.64, 0.33), PIXEL_RED), ((0.30, 0.60), PIXEL_GREEN), ((0.15, 0.06), PIXEL_BLUE),
                      ((0.3127, 0.3290), PIXEL_D65), ((0.0, 0.0), PIXEL_ORIGIN)]:
        assert tuple(int(i) for i in FRAME.pixel_index(np.array(xy))) == pixel, xy
    centres = FRAME.pixel_centres_xy()
    assert tuple(int(i) for i in FRAME.pixel_index(centres[PIXEL_D65])) == PIXEL_D65


def test_gamut_triangle_vertices_and_white_point_land_at_their_pixels(bare):
    for pixel in (PIXEL_RED, PIXEL_GREEN, PIXEL_BLUE):
        assert color_at(bare, pixel) == COLORS["gamut"], pixel
    assert color_at(bare, PIXEL_D65) == COLORS["white_point"]
    ring = (PIXEL_D65[0], PIXEL_D65[1] + 4)
    assert color_at(bare, ring) == COLORS["white_point_ring"]
    assert color_at(bare, (PIXEL_D65[0], PIXEL_D65[1] + 6)) not in (COLORS["white_point_ring"], COLORS["white_point"])


def test_spectral_locus_is_drawn_and_filled(bare):
    wavelengths, locus = chromaticity.spectral_locus_xy()
    for wavelength in (380, 470, 520, 560, 600, 700):
        pixel = tuple(int(i) for i in FRAME.pixel_index(locus[wavelengths == wavelength][0]))
        assert color_at(bare, pixel) == COLORS["locus"], wavelength
    # Inside: the chromaticity's own colour (dim); outside: background or grid.
    inside = tuple(int(i) for i in FRAME.pixel_index(np.array([0.2, 0.5])))
    assert color_at(bare, inside)[3] == 1.0 and bare[inside][1] > bare[inside][0]
    outside = tuple(int(i) for i in FRAME.pixel_index(np.array([0.65, 0.75])))
    assert color_at(bare, outside) == COLORS["background"]
    assert color_at(bare, PIXEL_ORIGIN) == COLORS["axes"]
    assert np.all((bare >= 0) & (bare <= 1))


def test_locus_fill_colour_is_the_chromaticity_as_srgb():
    xy = np.array([0.25, 0.45])
    pixel = tuple(int(i) for i in FRAME.pixel_index(xy))
    mask = np.zeros((FRAME.height, FRAME.width), dtype=bool)
    mask[pixel] = True
    fill = chromaticity.locus_fill(FRAME, mask)[pixel]
    centre = FRAME.pixel_centres_xy()[pixel]
    x, y = centre
    rgb = np.maximum(chromaticity.XYZ_TO_LINEAR_SRGB @ np.array([x / y, 1.0, (1 - x - y) / y]), 0)
    np.testing.assert_allclose(srgb.srgb_decode(fill), rgb / rgb.max() * chromaticity.FILL_BRIGHTNESS,
                               rtol=0, atol=TOLERANCE_EXACT)


def test_polygon_mask_of_the_srgb_triangle_has_its_area():
    mask = chromaticity.polygon_mask(FRAME, chromaticity.SRGB_PRIMARIES_XY)
    (x1, y1), (x2, y2), (x3, y3) = chromaticity.SRGB_PRIMARIES_XY
    area = abs((x2 - x1) * (y3 - y1) - (x3 - x1) * (y2 - y1)) / 2 * FRAME.pixels_per_unit ** 2
    perimeter = sum(np.hypot(*(chromaticity.SRGB_PRIMARIES_XY[i] - chromaticity.SRGB_PRIMARIES_XY[i - 1]))
                    for i in range(3)) * FRAME.pixels_per_unit
    assert abs(mask.sum() - area) <= perimeter / 2
    assert mask[tuple(int(i) for i in FRAME.pixel_index(np.array([0.3127, 0.329])))]
    assert not mask[tuple(int(i) for i in FRAME.pixel_index(np.array([0.1, 0.8])))]


def test_draw_polyline_width_and_ends():
    canvas = chromaticity.new_canvas(FRAME)
    chromaticity.draw_polyline(canvas, FRAME, [(0.1, 0.5), (0.5, 0.5)], (1, 0, 0, 1))
    row = int(FRAME.pixel_index(np.array([0.1, 0.5]))[0])
    red = np.all(canvas == (1, 0, 0, 1), axis=-1)
    first, last = (int(i) for i in FRAME.pixel_index(np.array([[0.1, 0.5], [0.5, 0.5]]))[1])
    assert red.sum() == last - first + 1 and red[row, first:last + 1].all()
    thick = chromaticity.new_canvas(FRAME)
    chromaticity.draw_polyline(thick, FRAME, [(0.1, 0.5), (0.5, 0.5)], (1, 0, 0, 1), width=3.0)
    assert np.all(thick == (1, 0, 0, 1), axis=-1)[row - 1:row + 2, first:last + 1].all()


# -- Points ---------------------------------------------------------------------------------------
def test_pure_red_image_points_land_at_the_red_vertex():
    red = np.zeros((8, 8, 3))
    red[..., 0] = 1.0
    xy = chromaticity.pixel_chromaticities(red)
    counts, outside = chromaticity.chromaticity_histogram(FRAME, xy)
    assert outside == 0 and counts[PIXEL_RED] == 64 and counts.sum() == 64
    canvas = chromaticity.diagram(red)
    assert color_at(canvas, PIXEL_RED) == COLORS["points"]


@pytest.mark.parametrize("channel, pixel", [(1, PIXEL_GREEN), (2, PIXEL_BLUE)])
def test_pure_primary_points_land_at_their_vertex(channel, pixel):
    rgb = np.zeros((4, 4, 3))
    rgb[..., channel] = 0.25
    counts, _ = chromaticity.chromaticity_histogram(FRAME, chromaticity.pixel_chromaticities(rgb))
    assert counts[pixel] == 16


def test_grey_image_points_land_at_the_white_point_under_the_marker():
    grey = np.full((5, 5, 3), 0.18)
    counts, _ = chromaticity.chromaticity_histogram(FRAME, chromaticity.pixel_chromaticities(grey))
    assert counts[PIXEL_D65] == 25
    assert color_at(chromaticity.diagram(grey), PIXEL_D65) == COLORS["white_point"]


def test_point_opacity_grows_with_count():
    counts = np.zeros((FRAME.height, FRAME.width), dtype=np.int64)
    counts[10, 10], counts[10, 20] = 1, 100
    canvas = chromaticity.new_canvas(FRAME, (0, 0, 0, 1))
    chromaticity.draw_points(canvas, counts)
    one = chromaticity.POINT_MIN_ALPHA + (1 - chromaticity.POINT_MIN_ALPHA) * np.log(2) / np.log(101)
    np.testing.assert_allclose(canvas[10, 10], (one, one, one, 1), atol=TOLERANCE_EXACT)
    assert color_at(canvas, (10, 20)) == COLORS["points"]
    assert color_at(canvas, (10, 30)) == (0, 0, 0, 1)


def test_points_outside_the_canvas_are_counted_and_left_out():
    counts, outside = chromaticity.chromaticity_histogram(FRAME, [[0.3, 0.3], [-0.2, 0.3], [0.9, 0.95]])
    assert outside == 2 and counts.sum() == 1


def test_bare_diagram_equals_an_image_without_chromaticities(bare):
    black = np.zeros((3, 3, 3))
    np.testing.assert_array_equal(chromaticity.diagram(black), bare)


@pytest.mark.parametrize("function, args", [
    (chromaticity.diagram, ()), (chromaticity.gamut_triangle_xy, ()), (chromaticity.white_point_xy, ()),
])
def test_only_srgb_is_supported(function, args):
    with pytest.raises(ValueError, match=bad_input.named("color_space", "Display P3", "expected one of sRGB")):
        function(*args, color_space="Display P3")
    with pytest.raises(ValueError, match=bad_input.named("color_space", "srgb", "expected one of sRGB")):
        function(*args, color_space="srgb")


def test_bad_pixel_arrays():
    with pytest.raises(ValueError, match=r"rgb has shape \(4, 2\): expected shape \(\.\.\., 3\)"):
        chromaticity.pixel_chromaticities(np.zeros((4, 2)))
    with pytest.raises(ValueError, match=r"alpha has 3 values: expected one a pixel \(4\)"):
        chromaticity.pixel_chromaticities(np.zeros((4, 3)), np.zeros(3))
    with pytest.raises(ValueError, match=bad_input.named("rgb", "red", "expected a real number or an array")):
        chromaticity.pixel_chromaticities("red")
