"""Tests for addon/maths/chromaticity.py (bpy-free): the CIE 1931 xy diagram and its rasteriser."""

import dataclasses

import numpy as np
import pytest

import bad_input

from shading_lab.addon.maths import chromaticity, chromaticity_diagram, srgb, colour_science, srgb_colour_space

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

FRAME = chromaticity_diagram.Frame()


# The diagram's look, written out (not read from the module, so a changed colour fails): opaque
# display-encoded greys; the gamut outline and the white point's ring black, the point white.
def opaque_grey(value):
    return (value, value, value, 1.0)


BLACK, WHITE = opaque_grey(0.0), opaque_grey(1.0)
COLORS = dict(background=opaque_grey(0.08), grid=opaque_grey(0.2), axes=opaque_grey(0.55), locus=opaque_grey(0.9),
              gamut=BLACK, points=WHITE, white_point_ring=BLACK, white_point=WHITE)
# A frame where every multiple of 1/64 falls exactly on a pixel centre (64 pixels a unit, no
# margin, 65 x 65 pixels): (x, y) = (k / 64, 1 - j / 64) is pixel (j, k), at continuous
# coordinates (k + 0.5, j + 0.5) with no rounding.
EXACT = chromaticity_diagram.Frame(pixels_per_unit=64.0, margin=0, x_range=(0.0, 1.0), y_range=(0.0, 1.0))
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
    return chromaticity_diagram.diagram()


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
    np.testing.assert_allclose(srgb_colour_space.XYZ_TO_LINEAR_SRGB, space.matrix_XYZ_to_RGB, rtol=0,
                               atol=TOLERANCE_MATRIX_4_DECIMALS)
    np.testing.assert_allclose(srgb_colour_space.LINEAR_SRGB_TO_XYZ, space.matrix_RGB_to_XYZ, rtol=0,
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
    columns = chromaticity.xyz_to_xy(srgb_colour_space.LINEAR_SRGB_TO_XYZ.T)
    np.testing.assert_allclose(columns, chromaticity.gamut_triangle_xy("sRGB"), rtol=0,
                               atol=TOLERANCE_SRGB_XY_FROM_MATRIX)
    np.testing.assert_allclose(chromaticity.xyz_to_xy(srgb_colour_space.LINEAR_SRGB_TO_XYZ @ np.ones(3)),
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
    np.testing.assert_allclose(xy, chromaticity.xyz_to_xy(srgb_colour_space.LINEAR_SRGB_TO_XYZ.T[[0, 2]]),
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
    fill = chromaticity_diagram.locus_fill(FRAME, mask)[pixel]
    centre = FRAME.pixel_centres_xy()[pixel]
    x, y = centre
    rgb = np.maximum(srgb_colour_space.XYZ_TO_LINEAR_SRGB @ np.array([x / y, 1.0, (1 - x - y) / y]), 0)
    np.testing.assert_allclose(srgb.srgb_decode(fill), rgb / rgb.max() * chromaticity_diagram.FILL_BRIGHTNESS,
                               rtol=0, atol=TOLERANCE_EXACT)


def test_polygon_mask_of_the_srgb_triangle_has_its_area():
    mask = chromaticity_diagram.polygon_mask(FRAME, srgb_colour_space.SRGB_PRIMARIES_XY)
    (x1, y1), (x2, y2), (x3, y3) = srgb_colour_space.SRGB_PRIMARIES_XY
    area = abs((x2 - x1) * (y3 - y1) - (x3 - x1) * (y2 - y1)) / 2 * FRAME.pixels_per_unit ** 2
    perimeter = sum(np.hypot(*(srgb_colour_space.SRGB_PRIMARIES_XY[i] - srgb_colour_space.SRGB_PRIMARIES_XY[i - 1]))
                    for i in range(3)) * FRAME.pixels_per_unit
    assert abs(mask.sum() - area) <= perimeter / 2
    assert mask[tuple(int(i) for i in FRAME.pixel_index(np.array([0.3127, 0.329])))]
    assert not mask[tuple(int(i) for i in FRAME.pixel_index(np.array([0.1, 0.8])))]


def test_draw_polyline_width_and_ends():
    canvas = chromaticity_diagram.new_canvas(FRAME)
    chromaticity_diagram.draw_polyline(canvas, FRAME, [(0.1, 0.5), (0.5, 0.5)], (1, 0, 0, 1))
    row = int(FRAME.pixel_index(np.array([0.1, 0.5]))[0])
    red = np.all(canvas == (1, 0, 0, 1), axis=-1)
    first, last = (int(i) for i in FRAME.pixel_index(np.array([[0.1, 0.5], [0.5, 0.5]]))[1])
    assert red.sum() == last - first + 1 and red[row, first:last + 1].all()
    thick = chromaticity_diagram.new_canvas(FRAME)
    chromaticity_diagram.draw_polyline(thick, FRAME, [(0.1, 0.5), (0.5, 0.5)], (1, 0, 0, 1), width=3.0)
    assert np.all(thick == (1, 0, 0, 1), axis=-1)[row - 1:row + 2, first:last + 1].all()


# -- Points ---------------------------------------------------------------------------------------
def test_pure_red_image_points_land_at_the_red_vertex():
    red = np.zeros((8, 8, 3))
    red[..., 0] = 1.0
    xy = chromaticity.pixel_chromaticities(red)
    counts, outside = chromaticity_diagram.chromaticity_histogram(FRAME, xy)
    assert outside == 0 and counts[PIXEL_RED] == 64 and counts.sum() == 64
    canvas = chromaticity_diagram.diagram(red)
    assert color_at(canvas, PIXEL_RED) == COLORS["points"]


@pytest.mark.parametrize("channel, pixel", [(1, PIXEL_GREEN), (2, PIXEL_BLUE)])
def test_pure_primary_points_land_at_their_vertex(channel, pixel):
    rgb = np.zeros((4, 4, 3))
    rgb[..., channel] = 0.25
    counts, _ = chromaticity_diagram.chromaticity_histogram(FRAME, chromaticity.pixel_chromaticities(rgb))
    assert counts[pixel] == 16


def test_grey_image_points_land_at_the_white_point_under_the_marker():
    grey = np.full((5, 5, 3), 0.18)
    counts, _ = chromaticity_diagram.chromaticity_histogram(FRAME, chromaticity.pixel_chromaticities(grey))
    assert counts[PIXEL_D65] == 25
    assert color_at(chromaticity_diagram.diagram(grey), PIXEL_D65) == COLORS["white_point"]


def test_point_opacity_grows_with_count():
    counts = np.zeros((FRAME.height, FRAME.width), dtype=np.int64)
    counts[10, 10], counts[10, 20] = 1, 100
    canvas = chromaticity_diagram.new_canvas(FRAME, (0, 0, 0, 1))
    chromaticity_diagram.draw_points(canvas, counts)
    # Opacity 0.4 for one pixel, growing with log(1 + count) to 1 for the fullest bin (100 pixels).
    one = 0.4 + 0.6 * np.log(2) / np.log(101)
    np.testing.assert_allclose(canvas[10, 10], (one, one, one, 1), atol=TOLERANCE_EXACT)
    assert color_at(canvas, (10, 20)) == COLORS["points"]
    assert color_at(canvas, (10, 30)) == (0, 0, 0, 1)


def test_points_outside_the_canvas_are_counted_and_left_out():
    counts, outside = chromaticity_diagram.chromaticity_histogram(FRAME, [[0.3, 0.3], [-0.2, 0.3], [0.9, 0.95]])
    assert outside == 2 and counts.sum() == 1


def test_bare_diagram_equals_an_image_without_chromaticities(bare):
    black = np.zeros((3, 3, 3))
    np.testing.assert_array_equal(chromaticity_diagram.diagram(black), bare)


@pytest.mark.parametrize("function, args", [
    (chromaticity_diagram.diagram, ()), (chromaticity.gamut_triangle_xy, ()), (chromaticity.white_point_xy, ()),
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


# -- Shapes, inputs and edges -----------------------------------------------------------------------
def test_cie_rgb_primaries_are_the_1931_wavelengths():
    # CIE 1931: monochromatic primaries at 700, 546.1 and 435.8 nm (used by colour_matching).
    assert chromaticity.CIE_RGB_PRIMARY_WAVELENGTHS == (700.0, 546.1, 435.8)


@pytest.mark.parametrize("function, shape", [
    (chromaticity.xyz_to_xy, ()), (chromaticity.xyz_to_xy, (4, 2)), (chromaticity.xyz_to_xy, (4, 4)),
    (chromaticity.pixel_chromaticities, ()), (chromaticity.pixel_chromaticities, (4, 4)),
    (lambda pixels: chromaticity.linear_pixels(pixels, "SRGB"), ()),
    (lambda pixels: chromaticity.linear_pixels(pixels, "SRGB"), (4, 2)),
    (lambda pixels: chromaticity.linear_pixels(pixels, "SRGB"), (4, 5)),
])
def test_wrong_channel_counts_are_refused(function, shape):
    with pytest.raises(ValueError, match=r"has shape \(.*\): expected shape \(\.\.\., 3\)"):
        function(np.full(shape, 0.5))


def test_one_pixel_and_image_shaped_inputs():
    np.testing.assert_allclose(chromaticity.pixel_chromaticities([1.0, 0.0, 0.0]), [[0.64, 0.33]],
                               atol=TOLERANCE_SRGB_XY_FROM_MATRIX)
    assert chromaticity.linear_pixels([0.5, 0.5, 0.5], "LINEAR").tolist() == [0.5, 0.5, 0.5]
    image = np.full((2, 5, 3), 0.5)
    for channels in (3, 4):
        pixels = np.concatenate([image, np.ones((2, 5, 1))], axis=-1)[..., :channels]
        # sRGB code 0.5 decodes to ((0.5 + 0.055) / 1.055) ** 2.4 = 0.21404.
        np.testing.assert_allclose(chromaticity.linear_pixels(pixels, "SRGB"), np.full((2, 5, 3), 0.21404),
                                   rtol=0, atol=1e-5)
    with pytest.raises(ValueError, match=r"alpha has 5 values: expected one a pixel \(4\)"):
        chromaticity.pixel_chromaticities(np.ones((4, 3)), np.ones(5))
    # Negative alpha (float images) is as transparent as 0.
    assert chromaticity.pixel_chromaticities(np.ones((2, 3)), np.array([-0.5, 1.0])).shape == (1, 2)


def test_keyword_arguments_of_the_drawing_calls():
    canvas = chromaticity_diagram.new_canvas(EXACT)
    chromaticity_diagram.draw_polyline(canvas=canvas, frame=EXACT, xy=[(0.25, 0.5), (0.5, 0.5)], color=(1, 0, 0, 1))
    assert canvas[32, 16:33, 0].tolist() == [1.0] * 17
    with pytest.raises(TypeError):
        chromaticity_diagram.draw_polyline(canvas, EXACT, [(0.25, 0.5), (0.5, 0.5)], (1, 0, 0, 1), 3.0)
    np.testing.assert_array_equal(chromaticity_diagram.diagram(rgb=np.zeros((1, 3)), alpha=np.ones(1)),
                                  chromaticity_diagram.diagram())
    with pytest.raises(TypeError):
        chromaticity_diagram.diagram(None, None, "sRGB")


def test_a_frame_not_starting_at_zero():
    frame = chromaticity_diagram.Frame(pixels_per_unit=64.0, margin=2, x_range=(0.25, 0.75), y_range=(0.5, 1.0))
    # 2 * 2 + 1 + 0.5 * 64 = 37 pixels each way; x = 0.25, y = 1.0 at the centre of pixel (2, 2).
    assert (frame.width, frame.height) == (37, 37)
    np.testing.assert_array_equal(frame.to_pixel([(0.25, 1.0), (0.5, 0.75), (0.75, 0.5)]),
                                  [(2.5, 2.5), (18.5, 18.5), (34.5, 34.5)])
    np.testing.assert_array_equal(frame.pixel_centres_xy()[18, 18], (0.5, 0.75))
    with pytest.raises(dataclasses.FrozenInstanceError):
        frame.margin = 0


def test_histogram_at_the_canvas_edges():
    corners = [(0.0, 1.0), (1.0, 1.0), (0.0, 0.0), (1.0, 0.0)]
    just_outside = [(-1 / 64, 0.5), (65 / 64, 0.5), (0.5, 1 + 1 / 64), (0.5, -1 / 64), (0.5, -2 / 64)]
    counts, outside = chromaticity_diagram.chromaticity_histogram(EXACT, corners + just_outside)
    assert outside == 5
    assert counts.sum() == 4 and counts[0, 0] == counts[0, 64] == counts[64, 0] == counts[64, 64] == 1


def test_discs_are_clipped_at_the_canvas_edges():
    canvas = chromaticity_diagram.new_canvas(EXACT, (0, 0, 0, 1))
    for xy in [(0.0, 1.0), (1.0, 0.0)]:
        chromaticity_diagram.draw_disc(canvas, EXACT, xy, 2.0, (1, 1, 1, 1))
    # Radius 2 around the corner pixels (0, 0) and (64, 64): the quarter discs r^2 + c^2 <= 4.
    quarter = {(0, 0), (0, 1), (0, 2), (1, 0), (1, 1), (2, 0)}
    expected = quarter | {(64 - r, 64 - c) for r, c in quarter}
    drawn = {(int(r), int(c)) for r, c in zip(*np.nonzero(canvas[..., 0]))}
    assert drawn == expected


def test_polyline_vertices_caps_and_closing():
    canvas = chromaticity_diagram.new_canvas(EXACT, (0, 0, 0, 1))
    # An open L: (8, 8) -> (8, 24) -> (24, 24) as (row, column); the corner-to-corner closing
    # diagonal is not drawn.
    chromaticity_diagram.draw_polyline(canvas, EXACT, [(8 / 64, 56 / 64), (24 / 64, 56 / 64), (24 / 64, 40 / 64)],
                               (1, 1, 1, 1))
    drawn = {(int(r), int(c)) for r, c in zip(*np.nonzero(canvas[..., 0]))}
    assert drawn == {(8, c) for c in range(8, 25)} | {(r, 24) for r in range(8, 25)}
    closed = chromaticity_diagram.new_canvas(EXACT, (0, 0, 0, 1))
    chromaticity_diagram.draw_polyline(closed, EXACT, [(8 / 64, 56 / 64), (24 / 64, 56 / 64), (24 / 64, 40 / 64)],
                               (1, 1, 1, 1), closed=True)
    assert {(r, r) for r in range(8, 25)} <= {(int(r), int(c)) for r, c in zip(*np.nonzero(closed[..., 0]))}
    # Width 3: three rows, round caps of radius 1 (one more pixel at each end of the middle row).
    thick = chromaticity_diagram.new_canvas(EXACT, (0, 0, 0, 1))
    chromaticity_diagram.draw_polyline(thick, EXACT, [(8 / 64, 0.5), (24 / 64, 0.5)], (1, 1, 1, 1), width=3.0)
    drawn = {(int(r), int(c)) for r, c in zip(*np.nonzero(thick[..., 0]))}
    assert drawn == {(r, c) for r in (31, 32, 33) for c in range(8, 25)} | {(32, 7), (32, 25)}
    # Vertices 0.05 pixel inside their pixels' right edges: the ends' own pixels are drawn, nothing
    # past them (continuous columns 10.95 -> 19.95 are pixels 10 - 19).
    edge = chromaticity_diagram.new_canvas(EXACT, (0, 0, 0, 1))
    chromaticity_diagram.draw_polyline(edge, EXACT, [(10.45 / 64, 0.5), (19.45 / 64, 0.5)], (1, 1, 1, 1))
    assert np.nonzero(edge[32, :, 0])[0].tolist() == list(range(10, 20))
    assert edge[..., 0].sum() == 10


def supercover_chords(start, end):
    """For a segment in continuous pixel coordinates whose x extent is the larger, the x length of
    its chord through every pixel it crosses: {(row, column): length}."""
    (x0, y0), (x1, y1) = start, end
    slope = (y1 - y0) / (x1 - x0)
    chords = {}
    cuts = sorted({x0, x1} | {float(c) for c in range(int(np.ceil(min(x0, x1))), int(np.floor(max(x0, x1))) + 1)}
                  | {x0 + (r - y0) / slope for r in range(int(np.ceil(min(y0, y1))), int(np.floor(max(y0, y1))) + 1)})
    for a, b in zip(cuts[:-1], cuts[1:]):
        middle = (a + b) / 2
        pixel = (int(np.floor(y0 + (middle - x0) * slope)), int(np.floor(middle)))
        chords[pixel] = chords.get(pixel, 0.0) + (b - a)
    return chords


def test_polyline_samples_every_quarter_pixel():
    # A long shallow segment: every pixel it crosses for 0.26 pixel or more (longer than the
    # 1/4-pixel sampling step) is drawn, and nothing it does not cross. (With a 1/3-pixel step,
    # pixels along this one are missed.)
    start, end = (2.3, 24.8), (58.9, 49.8)
    canvas = chromaticity_diagram.new_canvas(EXACT, (0, 0, 0, 1))
    chromaticity_diagram.draw_polyline(canvas, EXACT, [((x - 0.5) / 64, 1 - (y - 0.5) / 64) for x, y in (start, end)],
                               (1, 1, 1, 1))
    drawn = {(int(r), int(c)) for r, c in zip(*np.nonzero(canvas[..., 0]))}
    chords = supercover_chords(start, end)
    assert {pixel for pixel, length in chords.items() if length >= 0.26} <= drawn <= set(chords)


def test_polyline_steps_are_a_quarter_of_the_longer_side_rounded_up():
    # From continuous (column, row) (10.55, 10.8) to (11.2, 11.05): the longer side is 0.65, so
    # ceil(4 * 0.65) = 3 equal steps, samples at columns 10.55, 10.77, 10.98, 11.2 and rows 10.8,
    # 10.88, 10.97, 11.05: pixels (row, column) (10, 10) and (11, 11). The segment clips pixel
    # (10, 11) between the last two samples (columns 11 - 11.07, 0.075 pixel), which stays
    # undrawn; 4 or more steps would land a sample in it.
    start, end = (10.55, 10.8), (11.2, 11.05)
    canvas = chromaticity_diagram.new_canvas(EXACT, (0, 0, 0, 1))
    chromaticity_diagram.draw_polyline(canvas, EXACT, [((x - 0.5) / 64, 1 - (y - 0.5) / 64) for x, y in (start, end)],
                               (1, 1, 1, 1))
    assert {(int(r), int(c)) for r, c in zip(*np.nonzero(canvas[..., 0]))} == {(10, 10), (11, 11)}


def test_polygon_mask_pixel_centres_by_the_even_odd_rule():
    # A U (a concave octagon) with its edges between pixel centres: rows 10 - 29, columns
    # 10 - 39, less the notch rows 10 - 19, columns 20 - 29. Row 15 crosses four edges.
    u = [(9.5, 9.5), (19.5, 9.5), (19.5, 19.5), (29.5, 19.5), (29.5, 9.5), (39.5, 9.5), (39.5, 29.5), (9.5, 29.5)]
    mask = chromaticity_diagram.polygon_mask(EXACT, [(c / 64, 1 - r / 64) for c, r in u])
    expected = np.zeros_like(mask)
    expected[10:30, 10:40] = True
    expected[10:20, 20:30] = False
    np.testing.assert_array_equal(mask, expected)
    # A diamond with its vertices on pixel centres (32, 22), (22, 32), (32, 42), (42, 32): the rows of
    # its top and bottom vertices hold nothing; a row through it holds the pixels from just right of
    # the left edge up to the right edge (a centre on an edge is in when the edge is on its left).
    diamond = [(22, 32), (32, 22), (42, 32), (32, 42)]
    mask = chromaticity_diagram.polygon_mask(EXACT, [(c / 64, 1 - r / 64) for c, r in diamond])
    assert not mask[22].any() and not mask[42].any()
    assert np.nonzero(mask[27])[0].tolist() == list(range(28, 38))
    assert np.nonzero(mask[32])[0].tolist() == list(range(23, 43))


def test_grid_lines_every_tenth_inside_the_ranges(bare):
    # Above the locus (y = 0.88) the vertical lines x = 0.1 ... 0.7 are grid; x = 0.8, the range's
    # end, is not a line. Right of the locus (x = 0.76) the horizontal lines y = 0.1 ... 0.8.
    row = int(FRAME.pixel_index(np.array([0.0, 0.88]))[0])
    for tick in range(1, 8):
        assert color_at(bare, (row, 32 + 56 * tick)) == COLORS["grid"], tick
    assert color_at(bare, (row, 32 + 56 * 8)) == COLORS["background"]
    assert color_at(bare, (row, 32 + 56 * 7 + 1)) == COLORS["background"]
    column = int(FRAME.pixel_index(np.array([0.76, 0.0]))[1])
    for tick in range(1, 9):
        assert color_at(bare, (536 - 56 * tick, column)) == COLORS["grid"], tick
        assert color_at(bare, (536 - 56 * tick + 1, column)) == COLORS["background"], tick
    # A frame ending between ticks: no line in the margin past the ranges' ends (x, y = 0.8); and
    # one ending on a tick (y = 0.8): no line along that end either.
    frame = chromaticity_diagram.Frame(pixels_per_unit=200.0, margin=20, x_range=(0.1, 0.75), y_range=(0.05, 0.75))
    canvas = chromaticity_diagram.diagram(frame=frame)
    x_08, y_08 = (int(i) for i in frame.to_pixel(np.array([0.8, 0.8])))
    assert color_at(canvas, (50, x_08)) == COLORS["background"]
    assert color_at(canvas, (y_08, 90)) == COLORS["background"]
    assert color_at(canvas, (int(frame.to_pixel(np.array([0.0, 0.6]))[1]), frame.width - 25)) == COLORS["grid"]
    top = chromaticity_diagram.diagram(frame=chromaticity_diagram.Frame(y_range=(0.0, 0.8)))
    assert color_at(top, (32, 32 + 56 * 7 + 28)) == COLORS["background"]


@pytest.mark.parametrize("x_range, y_range", [((0.15, 1.05), (-0.05, 1.05)), ((-0.05, 1.05), (0.15, 1.05))])
def test_grid_lines_at_0_1_to_0_9_strictly_inside_a_wider_frame(x_range, y_range):
    # Frames wider than the default, 100 pixels a unit, a 10-pixel margin: column =
    # floor(10.5 + 100 (x - x_range[0])), row = floor(10.5 + 100 (y_range[1] - y)). One range
    # starts at 0.15 (so 0.1 would fall in the margin), the other at -0.05 (0 inside it); both
    # end at 1.05. Above the locus (y = 1.02) the vertical lines, right of it (x = 1.02) the
    # horizontal ones: grid at 0.1 ... 0.9 where they lie inside the range, not at 0, 1 or in the
    # margin.
    frame = chromaticity_diagram.Frame(pixels_per_unit=100.0, margin=10, x_range=x_range, y_range=y_range)
    canvas = chromaticity_diagram.diagram(frame=frame)

    def column(x):
        return int(np.floor(10.5 + 100 * (x - x_range[0])))

    def row(y):
        return int(np.floor(10.5 + 100 * (y_range[1] - y)))

    for tenths in range(11):
        tick = tenths / 10
        for pixel, start in (((row(1.02), column(tick)), x_range[0]), ((row(tick), column(1.02)), y_range[0])):
            if 0 <= pixel[0] < frame.height and 0 <= pixel[1] < frame.width:
                expected = COLORS["grid"] if 1 <= tenths <= 9 and tick > start else COLORS["background"]
                assert color_at(canvas, pixel) == expected, (tick, pixel)


def test_axes_run_along_x_0_and_y_0(bare):
    for x in (0.0, 0.05, 0.4, 0.75, 0.8):
        assert color_at(bare, FRAME.pixel_index(np.array([x, 0.0]))) == COLORS["axes"], x
    for y in (0.05, 0.45, 0.9):
        assert color_at(bare, FRAME.pixel_index(np.array([0.0, y]))) == COLORS["axes"], y
    # Nowhere else: one pixel row and column.
    axes = np.all(bare == COLORS["axes"], axis=-1)
    assert axes.sum() == (FRAME.width - 64) + (FRAME.height - 64) - 1


def test_locus_gamut_and_white_point_outlines(bare, colour):
    # The line of purples closes the locus: its midpoint (between 360 and 830 nm) is drawn.
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    locus = colour.XYZ_to_xy(cmfs.values)
    assert color_at(bare, FRAME.pixel_index((locus[0] + locus[-1]) / 2)) == COLORS["locus"]
    # The outlines are one pixel thin (width 2.0 stamps only the sampled pixel): nothing locus-coloured
    # above the locus's highest point, and the pixel right of the red vertex is not the outline.
    top_row = int(FRAME.pixel_index(locus[np.argmax(locus[:, 1])])[0])
    locus_rows = np.nonzero(np.all(bare == COLORS["locus"], axis=-1).any(axis=1))[0]
    assert locus_rows.min() == top_row
    assert color_at(bare, (PIXEL_RED[0], PIXEL_RED[1] + 1)) != COLORS["gamut"]
    # The gamut triangle is closed: the midpoints of its three edges are black.
    primaries = np.array([[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]])
    for a, b in [(0, 1), (1, 2), (2, 0)]:
        assert color_at(bare, FRAME.pixel_index((primaries[a] + primaries[b]) / 2)) == COLORS["gamut"], (a, b)
    # The white point: a white disc of radius 2 (13 pixels) in a black ring out to radius 4 (49 - 13).
    row, column = PIXEL_D65
    for dr in range(-5, 6):
        for dc in range(-5, 6):
            pixel, squared = (row + dr, column + dc), dr * dr + dc * dc
            if squared <= 4:
                assert color_at(bare, pixel) == COLORS["white_point"], (dr, dc)
            elif squared <= 16:
                assert color_at(bare, pixel) == COLORS["white_point_ring"], (dr, dc)
            else:
                assert color_at(bare, pixel) not in (COLORS["white_point"], COLORS["white_point_ring"]), (dr, dc)
