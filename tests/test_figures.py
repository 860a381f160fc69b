"""The README's main job: examples/lecture_figures.py writes every figure, the contact sheet and
index.html, and each figure shows what the lecture's formulas say. Every figure is compared
with an expectation derived here, independently of the add-on's code: the spheres with the
shading formula in closed form for the figure's geometry, the colour pass's panels with the
sRGB formulas, the colour-vision panels with DaltonLens, the light colours with the CIE
observer's tables, the chromaticity diagram with the xy of the render's own pixels."""

import importlib
import math
import pathlib
import re
import sys

import numpy as np
import pytest
from PIL import Image

import cvd_reference
from conftest import extension_module

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"
sheet = extension_module("addon.maths.sheet")
comparison = extension_module("addon.scene.comparison")
colour_science = extension_module("addon.maths.colour_science")
closest_light = extension_module("addon.maths.closest_light")
chromaticity_diagram = extension_module("addon.maths.chromaticity_diagram")

# Flat emission patches at 1 sample: the code is exact up to rounding.
TOLERANCE_CODES = 1
# Shaded spheres (8-16 samples spread over each pixel) against the closed form at the pixel
# centre, away from the silhouette: measured at most 4 codes on 5.0 and 5 on 4.5 (on the
# diffuse panels' terminator, where sRGB's slope is 13x its mid-grey slope) and 0.16 codes on
# average. A wrong constant in the figure script fails it: e.g. the terms figure's ka
# (0.15, 0.15, 0.25) gives 13 codes, p = 384 for 512 13 codes.
TOLERANCE_SPHERE_MAX_CODES = 5
TOLERANCE_SPHERE_MEAN_CODES = 0.25
# The exponent figure's highlight radius at quarter maximum against the closed form: measured
# at most 0.22 pixel (8 samples a pixel); p and p / 1.5 differ by 1.75 pixels or more.
TOLERANCE_HIGHLIGHT_RADIUS_PIXELS = 0.5
# Colour-vision panels against DaltonLens (its Vienot, its Machado table) applied to the
# normal-vision panel's 8-bit codes: cvd_reference's 2 codes (measured 2 for Vienot protan,
# 1 elsewhere: the input is the 8-bit normal panel, not the render's float values).
TOLERANCE_CVD_CODES = cvd_reference.TOLERANCE_CODES_VIENOT_VS_DALTONLENS
# Brettel 1997 (tritan) differs from DaltonLens 0.1.5 near its separation plane (cvd_reference's
# measured share within 2 codes on the RGB cube: 0.93); on the demo render measured 0.9995.
SHARE_TRITAN_WITHIN_TOLERANCE = 0.99
# A light's colour from its spectrum (summed at 1 nm here, colour-science's integration in the
# add-on): measured 0 codes on all five; 1 allows rounding a value that falls between codes.
TOLERANCE_SPECTRUM_CODES = 1
# A plotted spectrum (scaled to its peak) against colour-science's sd_blackbody and its tables:
# the same formula and numbers in another order.
TOLERANCE_PLOTTED_RELATIVE = 1e-9
# Chromaticity diagram: share of the render's pixels whose xy falls on a drawn point (measured
# 0.9989, the rest under the gamut's lines); shifted by 0.02 in x only 0.15 would.
SHARE_POINTS_ON_DIAGRAM = 0.995
POINT_MIN_CODE = 150  # a plotted point: white over the dim fill, every channel at least this


@pytest.fixture(scope="module")
def figures(tmp_path_factory):
    sys.path.insert(0, str(EXAMPLES))
    try:
        module = importlib.import_module("lecture_figures")
    finally:
        sys.path.remove(str(EXAMPLES))
    out = tmp_path_factory.mktemp("figures")
    assert module.main(["--out", str(out)]) == 0
    return module, out


def load(out, name):
    return np.asarray(Image.open(out / f"{name}.png").convert("RGB")).astype(int)


def panel(module, image, index, columns, size=None, sizes=None):
    """Panel index of a figure laid out by lecture_figures.figure (its own geometry): panels of
    one size, or of these sizes [(width, height)] (each column and row as large as its largest)."""
    sizes = sizes or [size or module.PANEL] * max(index + 1, columns)
    widths = [max(w for w, _h in sizes[column::columns]) for column in range(columns)]
    heights = [max(h for _w, h in sizes[row * columns:(row + 1) * columns]) for row in range(math.ceil(len(sizes) / columns))]
    x, y = module.panel_origin(widths, heights, index, columns)
    width, height = sizes[index]
    return image[y:y + height, x:x + width]


def srgb_encode(linear):
    linear = np.clip(np.asarray(linear, dtype=float), 0.0, 1.0)
    return np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055)


def srgb_decode(encoded):
    encoded = np.asarray(encoded, dtype=float)
    return np.where(encoded <= 0.04045, encoded / 12.92, ((encoded + 0.055) / 1.055) ** 2.4)


def srgb_code(linear):
    return np.floor(255 * srgb_encode(linear) + 0.5)


def codes_to_linear(codes):
    return srgb_decode(np.asarray(codes) / 255)


# -- the lecture's model in closed form, for the figures' spheres -------------------------------------
def unit(vector):
    vector = np.asarray(vector, dtype=float)
    return vector / np.linalg.norm(vector, axis=-1, keepdims=True)


def sun_direction(rotation_degrees):
    """The unit vector toward a sun with this XYZ Euler rotation: its local +Z in the world."""
    a, b, _ = (math.radians(angle) for angle in rotation_degrees)
    z = np.array([0.0, 0.0, 1.0])
    about_x = np.array([z[0], z[1] * math.cos(a) - z[2] * math.sin(a), z[1] * math.sin(a) + z[2] * math.cos(a)])
    return np.array([about_x[0] * math.cos(b) + about_x[2] * math.sin(b), about_x[1],
                     -about_x[0] * math.sin(b) + about_x[2] * math.cos(b)])


SUN_FROM_RIGHT = (0.0, 80.0, 0.0)  # lecture_figures.sun_from_right
PANEL_SIZE = (256, 256)  # lecture_figures.PANEL


def unit_sphere_seen_from_above(width, height, ortho_scale):
    """Normals of the unit sphere at each pixel centre of an orthographic camera looking down -Z
    (v = (0, 0, 1)), and a mask of pixels well inside the silhouette."""
    column = (np.arange(width) + 0.5 - width / 2) / max(width, height) * ortho_scale
    row = (height / 2 - np.arange(height) - 0.5) / max(width, height) * ortho_scale
    x, y = np.meshgrid(column, row)
    r2 = x * x + y * y
    normals = np.stack([x, y, np.sqrt(np.clip(1.0 - r2, 0.0, None))], axis=-1)
    return normals, r2 < 0.95 ** 2


def lecture_model(normals, views, lights, *, ambient=(0.1,) * 3, ambient_light=(1.0,) * 3, diffuse=(0.8,) * 3,
                  specular=(0.5,) * 3, shininess=32.0, terms=("AMBIENT", "DIFFUSE", "SPECULAR"), phong=False):
    """L = ka Ia + sum_i [kd I_i max(0, n.l_i) + ks I_i max(0, n.h_i)^p] (or (r.v)^p), the
    blinn_phong_material defaults; lights: [(l, I)], l a unit vector or an array of them."""
    radiance = np.zeros(normals.shape)
    if "AMBIENT" in terms:
        radiance += np.multiply(ambient, ambient_light)
    for to_light, intensity in lights:
        n_dot_l = np.sum(normals * to_light, axis=-1)
        if "DIFFUSE" in terms:
            radiance += np.multiply(diffuse, intensity) * np.clip(n_dot_l, 0.0, None)[..., None]
        if "SPECULAR" in terms:
            if phong:
                mirror = 2 * n_dot_l[..., None] * normals - to_light
                cosine = np.sum(mirror * views, axis=-1)
            else:
                cosine = np.sum(normals * unit(views + to_light), axis=-1)
            lobe = np.clip(cosine, 0.0, None) ** shininess
            radiance += np.multiply(specular, intensity) * lobe[..., None]
    return radiance


def lecture_sphere_expected(**material):
    """The linear radiance of lecture_figures.lecture_sphere (unit sphere, ortho scale 2.4, a
    white sun from the right) at every pixel centre, and the pixels to compare."""
    normals, inside = unit_sphere_seen_from_above(*PANEL_SIZE, 2.4)
    lights = [(sun_direction(SUN_FROM_RIGHT), (1.0, 1.0, 1.0))]
    return lecture_model(normals, np.array([0.0, 0.0, 1.0]), lights, **material), inside



def assert_matches_closed_form(codes, expected_codes, inside, what):
    error = np.abs(codes - expected_codes)[inside]
    assert error.max() <= TOLERANCE_SPHERE_MAX_CODES, (what, error.max())
    assert error.mean() <= TOLERANCE_SPHERE_MEAN_CODES, (what, error.mean())


def test_every_figure_sheet_and_index_are_written(figures):
    """index.html shows every figure; the contact sheet is every figure stacked, as written
    (none is wider than the sheet's 1400 pixels, so none is scaled)."""
    module, out = figures
    assert module.PANEL == PANEL_SIZE
    index = (out / "index.html").read_text()
    contact_sheet = load(out, "contact_sheet")
    assert contact_sheet.shape[1] == 1400
    top = 0
    for name, _make in module.FIGURES:
        assert f'src="{name}.png"' in index
        image = load(out, name)
        height, width = image.shape[:2]
        assert width <= 1400 and np.array_equal(contact_sheet[top:top + height, :width], image), name
        top += height
    assert top == contact_sheet.shape[0]


def test_ambient_figure_unlit_side_is_ka_ia(figures):
    module, out = figures
    image = load(out, "ambient")
    centre = module.PANEL[0] // 2
    unlit = (centre, centre - 80)  # the sphere's left side, facing away from the light on the right
    without, with_ambient = (panel(module, image, i, 2) for i in (0, 1))
    assert np.all(without[unlit] == 0)
    assert np.all(np.abs(with_ambient[unlit] - srgb_code(0.1 * 1.0)) <= TOLERANCE_CODES)  # ka = 0.1, Ia = 1
    for index, terms in enumerate((("DIFFUSE",), ("AMBIENT", "DIFFUSE"))):
        expected, inside = lecture_sphere_expected(terms=terms)
        assert_matches_closed_form(panel(module, image, index, 2), srgb_code(expected), inside, terms)


def test_terms_figure_panels_are_each_term_and_their_sum(figures):
    module, out = figures
    image = load(out, "terms")
    ambient = (0.15, 0.15, 0.2)
    for index, terms in enumerate((("AMBIENT",), ("DIFFUSE",), ("SPECULAR",), ("AMBIENT", "DIFFUSE", "SPECULAR"))):
        expected, inside = lecture_sphere_expected(terms=terms, ambient=ambient)
        assert_matches_closed_form(panel(module, image, index, 4), srgb_code(expected), inside, terms)
    # the ambient panel is flat ka Ia everywhere on the sphere
    flat = panel(module, image, 0, 4)[lecture_sphere_expected()[1]]
    assert np.all(np.abs(flat - srgb_code(np.array(ambient))) <= TOLERANCE_CODES)


EXPONENTS = (1, 8, 32, 128, 512)
QUARTER = 0.25  # the lobe's level measured: its half maximum is hidden where the sum clips at 255
HALF_VECTOR = unit(np.array([0.0, 0.0, 1.0]) + sun_direction(SUN_FROM_RIGHT))  # 40 degrees, in XZ
PEAK_COLUMN = int(HALF_VECTOR[0] / 2.4 * PANEL_SIZE[0] + PANEL_SIZE[0] / 2)  # where n = h (and r = v)
PIXEL = 2.4 / PANEL_SIZE[0]


def quarter_radius_closed_form(p, phong=False):
    """On the image column PEAK_COLUMN (at x), the height y above the highlight's peak where
    the lobe is 1/4: (n.h)^p with n.h = x h_x + z h_z, or (r.v)^p with r.v = 2 (n.l) z - l_z."""
    x = unit_sphere_seen_from_above(*PANEL_SIZE, 2.4)[0][0, PEAK_COLUMN, 0]
    cosine = QUARTER ** (1 / p)
    if phong:  # 2 (x l_x + z l_z) z - l_z = cosine: a quadratic in z
        lx, _, lz = sun_direction(SUN_FROM_RIGHT)
        z = (-2 * x * lx + math.sqrt(4 * x * x * lx * lx + 8 * lz * (lz + cosine))) / (4 * lz)
    else:
        z = (cosine - x * HALF_VECTOR[0]) / HALF_VECTOR[2]
    return math.sqrt(1.0 - x * x - z * z)


def quarter_radius_measured(codes, specular):
    """The same height read off a panel: the lobe is the decoded red channel less the closed
    form's ambient and diffuse, over ks, interpolated between the two rows around 1/4."""
    normals = unit_sphere_seen_from_above(*PANEL_SIZE, 2.4)[0]
    without_lobe = lecture_sphere_expected(terms=("AMBIENT", "DIFFUSE"))[0][:, PEAK_COLUMN, 0]
    lobe = (codes_to_linear(codes[:, PEAK_COLUMN, 0]) - without_lobe) / specular
    peak = PANEL_SIZE[1] // 2  # the peak is at y = 0: h lies in the XZ plane
    above = np.nonzero(lobe[:peak] < QUARTER)[0][-1]  # the last row above the peak below 1/4
    assert codes[above, PEAK_COLUMN, 0] < 255 and codes[above + 1, PEAK_COLUMN, 0] < 255, "clipped"
    fraction = (QUARTER - lobe[above]) / (lobe[above + 1] - lobe[above])
    return normals[above, PEAK_COLUMN, 1] - fraction * PIXEL


def test_exponent_figure_highlight_shrinks_as_the_formula_says(figures):
    module, out = figures
    image = load(out, "exponent")
    for index, p in enumerate(EXPONENTS):
        codes = panel(module, image, index, 5)
        expected, inside = lecture_sphere_expected(shininess=float(p), specular=(0.8,) * 3)
        assert_matches_closed_form(codes, srgb_code(expected), inside, f"p = {p}")
        if p == 1:
            continue  # (n.h)^1 = 1/4 lies beyond the visible hemisphere on that column
        error = (quarter_radius_measured(codes, 0.8) - quarter_radius_closed_form(p)) / PIXEL
        assert abs(error) <= TOLERANCE_HIGHLIGHT_RADIUS_PIXELS, (p, error)


def test_coloured_lights_figure_adds_three_suns_per_channel(figures):
    module, out = figures
    image = load(out, "coloured_lights")
    codes = panel(module, image, 0, 1, (384, 256))
    normals, inside = unit_sphere_seen_from_above(384, 256, 2.6)
    lights = [(sun_direction((0.0, 60.0, 0.0)), (1.0, 0.25, 0.2)), (sun_direction((0.0, -60.0, 0.0)), (0.2, 0.35, 1.0)),
              (sun_direction((-55.0, 0.0, 0.0)), (0.25, 1.0, 0.3))]
    expected = lecture_model(normals, np.array([0.0, 0.0, 1.0]), lights, specular=(0.6,) * 3)
    assert_matches_closed_form(codes, srgb_code(expected), inside, "three suns")


def test_phong_figure_has_the_phong_and_blinn_phong_lobes(figures):
    module, out = figures
    image = load(out, "phong_vs_blinn_phong")
    for index, material in enumerate((dict(phong=True, shininess=16.0), dict(shininess=64.0))):
        codes = panel(module, image, index, 2)
        expected, inside = lecture_sphere_expected(**material)
        assert_matches_closed_form(codes, srgb_code(expected), inside, material)
        error = (quarter_radius_measured(codes, 0.5) - quarter_radius_closed_form(material["shininess"],
                                                                                  material.get("phong", False))) / PIXEL
        assert abs(error) <= TOLERANCE_HIGHLIGHT_RADIUS_PIXELS, (material, error)


def test_gamma_shading_figure_shades_encoded_colours_and_shows_them_unencoded(figures):
    module, out = figures
    image = load(out, "linear_vs_gamma_shading")
    diffuse = (0.6, 0.3, 0.1)
    expected, inside = lecture_sphere_expected(diffuse=diffuse)
    assert_matches_closed_form(panel(module, image, 0, 2), srgb_code(expected), inside, "linear")
    # README: "every colour c replaced by srgb(c), the result shown as if encoded"
    normals, inside = unit_sphere_seen_from_above(*PANEL_SIZE, 2.4)
    lights = [(sun_direction(SUN_FROM_RIGHT), srgb_encode((1.0, 1.0, 1.0)))]
    gamma = lecture_model(normals, np.array([0.0, 0.0, 1.0]), lights, ambient=srgb_encode((0.1,) * 3),
                          ambient_light=srgb_encode((1.0,) * 3), diffuse=srgb_encode(diffuse),
                          specular=srgb_encode((0.5,) * 3))
    assert_matches_closed_form(panel(module, image, 1, 2), np.floor(255 * np.clip(gamma, 0.0, 1.0) + 0.5), inside,
                               "gamma")


# -- the local-model figure: a perspective view of a sphere on a floor, one point light --------------
def local_model_expected():
    """Closed form of the figure's Blinn-Phong panel (no shadows), what each pixel sees, and
    the pixels away from every silhouette and edge."""
    width, height = 384, 256
    camera = np.array([0.0, -6.5, 2.2])
    tilt = math.radians(75)
    forward = np.array([0.0, math.sin(tilt), -math.cos(tilt)])
    up = np.array([0.0, math.cos(tilt), math.sin(tilt)])
    sensor = 36.0  # Blender's default sensor width, fitted to the wider side; lens 40 mm
    u = (np.arange(width) + 0.5 - width / 2) / width * sensor
    v = (height / 2 - np.arange(height) - 0.5) / width * sensor
    u, v = np.meshgrid(u, v)
    rays = unit(forward * 40.0 + np.array([1.0, 0.0, 0.0]) * u[..., None] + up * v[..., None])
    b = rays @ camera
    discriminant = b * b - (camera @ camera - 1.0)
    t_sphere = np.where(discriminant > 0, -b - np.sqrt(np.clip(discriminant, 0.0, None)), np.inf)
    t_floor = (-1.0 - camera[2]) / rays[..., 2]
    floor_point = camera + t_floor[..., None] * rays
    on_floor = (t_floor > 0) & np.all(np.abs(floor_point[..., :2]) < 6.0, axis=-1)
    on_sphere = t_sphere < t_floor
    points = np.where(on_sphere[..., None], camera + t_sphere[..., None] * rays, floor_point)
    normals = np.where(on_sphere[..., None], points, np.array([0.0, 0.0, 1.0]))
    to_light = np.array([2.5, -1.5, 3.0]) - points
    distance = np.linalg.norm(to_light, axis=-1)
    intensity = 12.0 / (1.0 + distance ** 2)  # set_classic_light(intensity=12, quadratic=1)
    views = unit(camera - points)
    lit = [(to_light / distance[..., None], intensity[..., None] * np.ones(3))]
    sphere = lecture_model(normals, views, lit, diffuse=(0.7, 0.35, 0.2))
    floor = lecture_model(normals, views, lit, diffuse=(0.6,) * 3, specular=(0.0,) * 3)
    radiance = np.where(on_sphere[..., None], sphere, np.where(on_floor[..., None], floor, 0.0))
    seen = on_sphere.astype(int) + on_floor
    steady = np.ones_like(on_sphere)
    for shift_row in range(-2, 3):
        for shift_column in range(-2, 3):
            moved = np.roll(np.roll(seen, shift_row, 0), shift_column, 1)
            steady &= moved == seen
    return radiance, on_sphere, on_floor & ~on_sphere, steady, points


def test_local_model_figure_has_no_shadow_where_path_tracing_has_one(figures):
    module, out = figures
    image = load(out, "local_model")
    ours, cycles = (panel(module, image, index, 2, (384, 256)) for index in (0, 1))
    radiance, on_sphere, on_floor, steady, points = local_model_expected()
    assert_matches_closed_form(ours, srgb_code(radiance), steady, "Blinn-Phong panel")
    # The sphere's shadow on the floor: the point light's ray through the sphere's centre
    # meets z = -1 at (-5/6, 1/2); 0.6 toward the camera (inside the shadow's 1-unit half
    # width) it is in view.
    light = np.array([2.5, -1.5, 3.0])
    shadow = light + (np.zeros(3) - light) * (4.0 / 3.0) + np.array([-0.514, -0.857, 0.0]) * 0.6
    distance = np.linalg.norm(points - shadow, axis=-1) + np.where(on_floor & steady, 0.0, np.inf)
    row, column = np.unravel_index(np.argmin(distance), distance.shape)
    assert distance[row, column] < 0.05
    # Path tracing: the shadow has only bounced light; unshadowed floor has the direct light,
    # in proportion to the local model's diffuse term (kd I n.l).
    direct = radiance[..., 0] - 0.1
    ratio = codes_to_linear(cycles[..., 0]) / np.maximum(direct, 1e-6)
    lit_floor = np.median(ratio[on_floor & steady & (direct > 0.05)])
    assert ratio[row, column] < 0.1 * lit_floor, (ratio[row, column], lit_floor)  # measured 0.011 / 1.78
    # the Principled sphere keeps its base colour's proportions where it is lit but not glossy
    matte = on_sphere & steady & (direct > 0.2) & (ours[..., 0] < 250)
    proportions = np.median(codes_to_linear(cycles[matte]) / codes_to_linear(cycles[matte])[:, :1], axis=0)
    assert np.allclose(proportions, (1.0, 0.5, 0.2 / 0.7), atol=0.08), proportions


def test_grey_ramp_rows_are_the_linear_and_encoded_codes(figures):
    module, out = figures
    image = load(out, "grey_ramp")
    size = module.RAMP_SIZE
    linear, encoded = (panel(module, image, i, 1, size) for i in (0, 1))
    values = np.round(np.arange(11) * 0.1, 1)
    centres = ((np.arange(11) + 0.5) * size[0] / 11).astype(int)
    row = size[1] // 2
    assert np.all(np.abs(linear[row, centres, 0] - np.floor(255 * values + 0.5)) <= TOLERANCE_CODES)
    assert np.all(np.abs(encoded[row, centres, 0] - srgb_code(values)) <= TOLERANCE_CODES)


def ramp_values(module, top):
    """lecture_figures.smooth_ramp_scene: one linear value per column, 0 ... top."""
    return np.linspace(0.0, top, module.RAMP_SIZE[0])


def test_banding_figure_rows_are_the_5_bit_codes(figures):
    module, out = figures
    image = load(out, "banding")
    values = ramp_values(module, 0.25)
    levels = 2 ** 5 - 1
    stored_linear = np.floor(values * levels + 0.5) / levels
    stored_srgb = srgb_decode(np.floor(srgb_encode(values) * levels + 0.5) / levels)
    for index, stored in enumerate((stored_linear, stored_srgb)):
        rows = panel(module, image, index, 1, module.RAMP_SIZE)
        assert np.all(np.abs(rows - srgb_code(stored)[None, :, None]) <= TOLERANCE_CODES), index
    # the point of the figure: 5-bit linear storage has 9 levels in 0 ... 0.25, sRGB storage 18
    assert len(np.unique(stored_linear)) == 9 and len(np.unique(stored_srgb)) == 18


def test_difference_figure_row_is_srgb_less_gamma_amplified(figures):
    module, out = figures
    image = load(out, "srgb_vs_gamma")
    values = ramp_values(module, 1.0)
    difference = np.clip(np.abs(srgb_encode(values) - values ** (1 / 2.2)) * 10.0, 0.0, 1.0)
    rows = panel(module, image, 0, 1, module.RAMP_SIZE)
    assert np.all(np.abs(rows - np.floor(255 * difference + 0.5)[None, :, None]) <= TOLERANCE_CODES)


def test_split_figure_is_the_render_left_and_its_linear_values_right(figures):
    module, out = figures
    image = load(out, "split_comparison")
    codes = panel(module, image, 0, 1, (448, 252))
    plain = module.render(module.demo_scene()).astype(int)  # no colour pass: Standard's sRGB
    # The Split node's boundary lands in column 224 or 225 depending on the row (5.0, its
    # rotated split line): the columns next to the middle are left out.
    left, right = slice(0, 448 // 2 - 1), slice(448 // 2 + 2, 448)
    assert np.all(np.abs(codes[:, left] - plain[:, left]) <= TOLERANCE_CODES)
    unencoded = np.floor(255 * codes_to_linear(plain[:, right]) + 0.5)
    # one more code: the linear value is read back from the 8-bit sRGB code (up to 2.3 linear codes a step)
    assert np.all(np.abs(codes[:, right] - unencoded) <= TOLERANCE_CODES + 1)


def sheet_tiles(image, module, deficiencies, severity, tile_size):
    """The tiles of api.cvd_sheet pasted as the figure's only panel."""
    pad, _label_h, caption_h = module.LAYOUT
    labels = [comparison.label(deficiency, severity, "AUTO") for deficiency in deficiencies]
    _width, _height, tile_xy, _text_xy = sheet.layout(tile_size, labels, len(labels), 2)
    width, height = tile_size
    return [image[caption_h + y:caption_h + y + height, pad + x:pad + x + width] for x, y in tile_xy]


def daltonlens_codes(normal_codes, simulator_name, deficiency, severity=1.0):
    from daltonlens import simulate

    simulator = getattr(simulate, simulator_name)()
    linear = codes_to_linear(normal_codes).astype(np.float32)
    simulated = simulator._simulate_cvd_linear_rgb(linear, simulate.Deficiency[deficiency], severity)
    return srgb_code(simulated)


def test_colour_blindness_figure_panels_are_the_simulations_of_the_normal_panel(figures):
    module, out = figures
    image = load(out, "colour_blindness")
    normal, deutan, tritan = sheet_tiles(image, module, (None, "DEUTAN", "TRITAN"), 1.0, (320, 180))
    assert np.abs(deutan - normal).max() > 50  # the panels differ
    assert np.abs(deutan - daltonlens_codes(normal, "Simulator_Vienot1999", "DEUTAN")).max() <= TOLERANCE_CVD_CODES
    tritan_error = np.abs(tritan - daltonlens_codes(normal, "Simulator_Brettel1997", "TRITAN")).max(axis=-1)
    assert np.mean(tritan_error <= TOLERANCE_CVD_CODES) >= SHARE_TRITAN_WITHIN_TOLERANCE


SEVERITIES = (0.0, 0.25, 0.5, 0.75, 1.0)


def machado_codes(normal_codes, deficiency, severity):
    """Machado 2009's published table (as DaltonLens holds it, steps 0.0, 0.1 ... 1.0),
    interpolated linearly between its two neighbouring steps. DaltonLens 0.1.5's own
    interpolation weighs the upper step by (severity - step) instead of 10 (severity - step):
    at 0.25 it is 7 codes off on the demo render, so it is not used."""
    from daltonlens import simulate

    table = simulate.machado_2009_matrices[simulate.Deficiency[deficiency]]
    lower = min(int(math.floor(severity * 10)), 9)
    weight = severity * 10 - lower
    matrix = (1 - weight) * np.asarray(table[lower]) + weight * np.asarray(table[lower + 1])
    return srgb_code(codes_to_linear(normal_codes) @ matrix.T)


def test_severity_figure_panels_are_machado_then_vienot(figures):
    module, out = figures
    image = load(out, "severity")
    size = (192, 108)
    normal = panel(module, image, 0, 5, size)
    for row, deficiency in enumerate(("PROTAN", "DEUTAN")):
        for column, severity in enumerate(SEVERITIES):
            codes = panel(module, image, row * 5 + column, 5, size)
            expected = (daltonlens_codes(normal, "Simulator_Vienot1999", deficiency) if severity == 1.0
                        else machado_codes(normal, deficiency, severity))
            assert np.abs(codes - expected).max() <= TOLERANCE_CVD_CODES, (deficiency, severity)


# -- light colours from spectra ------------------------------------------------------------------------
def planck(wavelengths_nm, temperature):
    metres = wavelengths_nm * 1e-9
    c2 = 1.4387769e-2  # h c / k in m K
    return 1.0 / (metres ** 5 * (np.exp(c2 / (metres * temperature)) - 1.0))


XYZ_TO_LINEAR_SRGB = np.array([[3.2406, -1.5372, -0.4986], [-0.9689, 1.8758, 0.0415], [0.0557, -0.2040, 1.0570]])


def light_colour_codes(source):
    """A spectrum summed against the CIE 1931 2-degree tables at 1 nm, no adaptation, negative
    components clipped, the largest made 1, as 8-bit sRGB codes."""
    colour = colour_science.import_colour()
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    wavelengths = np.arange(380.0, 781.0)
    tables = np.stack([np.interp(wavelengths, cmfs.wavelengths, cmfs.values[:, i]) for i in range(3)], axis=-1)
    if "temperature" in source:
        spectrum = planck(wavelengths, source["temperature"])
    else:
        sd = colour.SDS_ILLUMINANTS[source["illuminant"]]
        spectrum = np.interp(wavelengths, sd.wavelengths, sd.values)
    linear = np.clip(XYZ_TO_LINEAR_SRGB @ (spectrum @ tables), 0.0, None)
    return srgb_code(linear / linear.max())


LIGHT_SOURCES = (("Illuminant A (incandescent)", dict(illuminant="A")), ("Blackbody 4000 K", dict(temperature=4000)),
                 ("Blackbody 4500 K", dict(temperature=4500)), ("FL2 (fluorescent)", dict(illuminant="FL2")),
                 ("D65 (daylight)", dict(illuminant="D65")))  # what each swatch's label says it is


def light_spectra_panels(module, out):
    sizes = [module.SPECTRA_PLOT, module.UV_PLOT, (module.SWATCH_PANEL_WIDTH, module.SPECTRA_PLOT[1])]
    image = load(out, "light_spectra")
    return [panel(module, image, index, 3, sizes=sizes) for index in range(3)]


def test_light_colour_swatches_are_the_spectra_colours(figures):
    """Each source's swatch, then the lecture's incandescent RGB and the colours of the blackbody
    and the illuminant closest_light finds nearest to it (their spectra's colours, here)."""
    module, out = figures
    swatches = light_spectra_panels(module, out)[2]
    assert [label for label, _source in module.LIGHT_SOURCES] == [label for label, _source in LIGHT_SOURCES]
    lights = closest_light.closest_lights((255, 220, 160))
    sources = list(LIGHT_SOURCES) + [("The lecture's incandescent RGB", None),
                                     ("nearest blackbody", dict(temperature=lights.temperature)),
                                     ("nearest illuminant", dict(illuminant=lights.illuminant))]
    row, height = module.SWATCH_ROW, module.SWATCH_HEIGHT
    for index, (label, source) in enumerate(sources):
        swatch = swatches[6 + index * row + 2:6 + index * row + height - 2, 10:59].reshape(-1, 3)
        assert np.all(swatch == swatch[0]), label
        expected = np.array((255, 220, 160)) if source is None else light_colour_codes(source)
        assert np.abs(swatch[0] - expected).max() <= TOLERANCE_SPECTRUM_CODES, (label, swatch[0], expected)
    assert 6 + len(sources) * row <= swatches.shape[0]
    # the caption's point: incandescent light (A) is redder than the lecture's (255, 220, 160)
    assert light_colour_codes({"illuminant": "A"})[2] < 160 - 40


def test_light_spectra_plot_curves_are_the_sources_spectra(figures):
    """The spectra plot's curves, one per source in its order, are the spectra scaled to their
    peak in 380 - 780 nm: colour-science's blackbodies (CIE 15's c2 = 1.4388e-2 m K, which defines
    illuminant A) and its tables for the illuminants."""
    module, _out = figures
    colour = colour_science.import_colour()
    ax = module.spectra_plot().axes[0]
    curves = [line for line in ax.lines if line.get_gid() != "guide"]
    assert [line.get_label() for line in curves] == [label for label, _source in LIGHT_SOURCES]
    for line, (label, source) in zip(curves, LIGHT_SOURCES):
        wavelengths, values = line.get_xdata(), line.get_ydata()
        if "temperature" in source:
            sd = colour.sd_blackbody(source["temperature"], colour.SpectralShape(380, 780, 1))
            expected = np.interp(wavelengths, sd.wavelengths, sd.values)
        else:
            sd = colour.SDS_ILLUMINANTS[source["illuminant"]]
            expected = np.interp(wavelengths, sd.wavelengths, sd.values)
        np.testing.assert_allclose(values, expected / expected.max(), rtol=TOLERANCE_PLOTTED_RELATIVE, err_msg=label)


def test_uv_plot_marks_the_lecture_light_and_its_nearest(figures):
    """The star is (255, 220, 160) in the CIE 1960 UCS by colour-science; the two lines join it
    to the blackbody and the illuminant closest_light names, whose labels say them."""
    module, _out = figures
    colour = colour_science.import_colour()
    ax = module.uv_plot().axes[0]
    lines = {line.get_label(): line for line in ax.lines}
    lights = closest_light.closest_lights((255, 220, 160))
    linear = colour.cctf_decoding(np.array([255, 220, 160]) / 255, function="sRGB")
    uv = colour.xy_to_UCS_uv(colour.XYZ_to_xy(np.linalg.solve(XYZ_TO_LINEAR_SRGB, linear)))
    star = lines["the lecture's RGB (255, 220, 160)"]
    np.testing.assert_allclose([star.get_xdata()[0], star.get_ydata()[0]], uv, rtol=0, atol=1e-5)
    blackbody = lines[f"nearest blackbody {lights.temperature:.0f} K (|Duv| {lights.temperature_distance:.4f})"]
    illuminant = lines[f"nearest illuminant {lights.illuminant} (distance {lights.illuminant_distance:.4f})"]
    for line, distance in ((blackbody, lights.temperature_distance), (illuminant, lights.illuminant_distance)):
        assert np.hypot(np.diff(line.get_xdata())[0], np.diff(line.get_ydata())[0]) == pytest.approx(distance, abs=1e-9)
    assert round(lights.temperature) == 4080 and lights.illuminant == "FL6"  # tests/maths check both by brute force


# -- plots people can read ----------------------------------------------------------------------------
# An axis title names its quantity and its unit in parentheses, e.g. "wavelength (nm)".
AXIS_TITLE = re.compile(r"\w.*\(.+\)")
MIN_TICK_LABELS = 3
# The curves' extent over the axes' range, in each direction: below it the plot wastes its area.
MIN_DATA_SHARE = 0.8


def visible_tick_labels(ax, axis):
    low, high = sorted(ax.get_xlim() if axis == "x" else ax.get_ylim())
    labels = ax.get_xticklabels() if axis == "x" else ax.get_yticklabels()
    ticks = ax.get_xticks() if axis == "x" else ax.get_yticks()
    return [label.get_text() for tick, label in zip(ticks, labels) if low <= tick <= high and label.get_visible()]


def assert_readable(fig, what):
    """Every plot axes (those not marked gid "table") has axis titles with units, at least
    MIN_TICK_LABELS tick values on each axis, every curve (lines not marked gid "guide", and
    filled areas) labelled in its legend or by a text on the plot, and its curves spread over
    at least MIN_DATA_SHARE of its range in x and in y."""
    FigureCanvasAgg = importlib.import_module("matplotlib.backends.backend_agg").FigureCanvasAgg
    FigureCanvasAgg(fig).draw()
    plots = [ax for ax in fig.axes if ax.get_gid() != "table"]
    assert plots, what
    for ax in plots:
        where = f"{what}: {ax.get_title()!r}"
        assert AXIS_TITLE.fullmatch(ax.get_xlabel()), (where, ax.get_xlabel())
        assert AXIS_TITLE.fullmatch(ax.get_ylabel()), (where, ax.get_ylabel())
        for axis in "xy":
            texts = visible_tick_labels(ax, axis)
            assert len(texts) >= MIN_TICK_LABELS and all(texts), (where, axis, texts)
        legend = ax.get_legend()
        named = {text.get_text() for text in legend.get_texts()} if legend else set()
        named |= {text.get_text() for text in ax.texts}
        curves = [line for line in ax.lines if line.get_gid() != "guide"] + list(ax.collections)
        assert curves, where
        for curve in curves:
            assert curve.get_label() in named, (where, curve.get_label())
        points = np.concatenate([curve.get_xydata() if hasattr(curve, "get_xydata")
                                 else curve.get_datalim(ax.transData).get_points() for curve in curves])
        for index, limits in enumerate((ax.get_xlim(), ax.get_ylim())):
            low, high = points[:, index].min(), points[:, index].max()
            share = (min(high, max(limits)) - max(low, min(limits))) / abs(limits[1] - limits[0])
            assert share >= MIN_DATA_SHARE, (where, "xy"[index], share)


def test_every_plot_is_readable(figures):
    module, _out = figures
    assert set(module.PLOTS) <= {name for name, _make in module.FIGURES}
    for name, makers in module.PLOTS.items():
        for make in makers:
            assert_readable(make(), f"{name}/{make.__name__}")


def test_readability_check_fails_a_plot_without_units_or_legend(figures):
    """The check above is not vacuous: a plot without a unit, or with an unlabelled curve, fails it."""
    module, _out = figures
    fig = module.spectra_plot()
    fig.axes[0].set_ylabel("power")
    with pytest.raises(AssertionError):
        assert_readable(fig, "no unit")
    fig = module.spectra_plot()
    fig.axes[0].get_legend().remove()
    with pytest.raises(AssertionError):
        assert_readable(fig, "no legend")


# -- colour matching ------------------------------------------------------------------------------------
def test_colour_matching_plot_shows_colour_sciences_tables(figures):
    """The four panels: Wright & Guild's r g b with the negative lobe shaded where r < 0 and the
    primaries marked, the CIE 1931 x y z, both cone models' L M S: colour-science's own tables."""
    module, _out = figures
    colour = colour_science.import_colour()
    rgb_ax, xyz_ax, cone_ax, table_ax = module.colour_matching_plot().axes
    tables = [(rgb_ax, ["Wright & Guild 1931 2 Degree RGB CMFs"]), (xyz_ax, ["CIE 1931 2 Degree Standard Observer"]),
              (cone_ax, ["Stockman & Sharpe 2 Degree Cone Fundamentals", "Smith & Pokorny 1975 Normal Trichromats"])]
    for ax, names in tables:
        curves = [line for line in ax.lines if line.get_gid() != "guide"]
        assert len(curves) == 3 * len(names), ax.get_title()
        for index, line in enumerate(curves):
            msds = colour.MSDS_CMFS[names[index // 3]]
            np.testing.assert_array_equal(line.get_xdata(), msds.wavelengths)
            np.testing.assert_array_equal(line.get_ydata(), msds.values[:, index % 3])
    r_bar = colour.MSDS_CMFS["Wright & Guild 1931 2 Degree RGB CMFs"]
    negative = r_bar.wavelengths[r_bar.values[:, 0] < 0]
    lobe = rgb_ax.collections[0].get_paths()[0].vertices
    assert lobe[:, 0].min() == negative[0] and lobe[:, 0].max() == negative[-1]
    assert lobe[:, 1].min() == pytest.approx(r_bar.values[:, 0].min())
    guides = sorted(line.get_xdata()[0] for line in rgb_ax.lines if line.get_gid() == "guide" and
                    line.get_xdata()[0] == line.get_xdata()[1])
    assert guides == [435.8, 546.1, 700.0]
    assert table_ax.get_gid() == "table"


def test_colour_matching_plot_states_the_matrix_check(figures):
    """The table shows the lecture's matrix as printed and the fitted one; both agree with
    colour-science's normalised primary matrix of the CIE 1931 primaries and E (rows normalised)
    within 2.5e-4, and the stated largest difference is theirs."""
    module, _out = figures
    colour = colour_science.import_colour()
    text = module.colour_matching_plot().axes[3].texts[0].get_text()
    numbers = [[float(value) for value in line.split()] for line in text.splitlines()
               if re.fullmatch(r"\s*(-?\d\.\d{5}\s*){3}", line)]
    lecture, fitted = np.array(numbers[:3]), np.array(numbers[3:])
    assert lecture.tolist() == [[0.49, 0.31, 0.2], [0.17697, 0.8124, 0.01063], [0.0, 0.01, 0.99]]
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    xy = colour.XYZ_to_xy(np.array([cmfs[wavelength] for wavelength in (700.0, 546.1, 435.8)]))
    npm = colour.normalised_primary_matrix(xy, [1 / 3, 1 / 3])
    npm /= npm.sum(axis=1, keepdims=True)
    for matrix in (lecture, fitted):
        np.testing.assert_allclose(matrix, npm, rtol=0, atol=2.5e-4)
    stated = float(re.search(r"largest difference (\S+);", text).group(1))
    assert stated == pytest.approx(np.abs(fitted - lecture).max(), abs=1e-5)
    assert stated < 5e-5


# -- the chromaticity diagram --------------------------------------------------------------------------
LINEAR_SRGB_TO_XYZ = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]])
AXES_CODE, LOCUS_CODE = 140, 230  # the diagram's axes (0.55) and spectral locus (0.9)


def diagram_mapping(diagram):
    """(column of x = 0, row of y = 0, pixels per unit) read off the drawn axes and grid."""
    axes = np.all(diagram == AXES_CODE, axis=-1)
    column0 = int(np.nonzero(axes.sum(axis=0) > diagram.shape[0] // 2)[0][0])
    row0 = int(np.nonzero(axes.sum(axis=1) > diagram.shape[1] // 2)[0][-1])
    grid = np.nonzero(np.all(diagram[row0 - 5] == 51, axis=-1))[0]  # the grid's x = 0.1, 0.2 ...
    return column0, row0, (grid[0] - column0) / 0.1


def test_chromaticity_figure_plots_the_render_pixels_at_their_xy(figures):
    module, out = figures
    image = load(out, "chromaticity")
    frame = chromaticity_diagram.Frame()  # the diagram api.chromaticity_diagram writes
    zoom = module.CHROMATICITY_RENDER_ZOOM  # the chromaticity lecture scene's 320 x 180 render, zoomed
    sizes = [(320 * zoom, frame.height), (frame.width, frame.height)]
    zoomed, diagram = (panel(module, image, index, 2, sizes=sizes) for index in (0, 1))
    render = zoomed[:180 * zoom:zoom, :320 * zoom:zoom]
    assert np.array_equal(np.repeat(np.repeat(render, zoom, axis=0), zoom, axis=1), zoomed[:180 * zoom, :320 * zoom])
    column0, row0, scale = diagram_mapping(diagram)
    assert scale == 560.0

    def at(x, y):
        return diagram[int(round(row0 - y * scale)), int(round(column0 + x * scale))]

    assert np.all(at(0.3127, 0.3290) == 255)  # D65's white disc
    for primary in ((0.64, 0.33), (0.30, 0.60), (0.15, 0.06)):  # the sRGB gamut's black corners
        assert np.all(at(*primary) == 0), primary
    assert np.all(at(0.0743, 0.8338) == LOCUS_CODE)  # the locus at 520 nm (CIE 1931 tables)
    assert np.all(at(0.7347, 0.2653) == LOCUS_CODE)  # and at 700 nm
    xyz = codes_to_linear(render.reshape(-1, 3)) @ LINEAR_SRGB_TO_XYZ.T
    total = xyz.sum(axis=1)
    xy = xyz[total > 0, :2] / total[total > 0, None]
    columns = column0 + xy[:, 0] * scale
    rows = row0 - xy[:, 1] * scale
    clear_of_white_point = np.hypot(columns - (column0 + 0.3127 * scale), rows - (row0 - 0.3290 * scale)) > 6
    drawn = diagram[np.round(rows).astype(int), np.round(columns).astype(int)].min(axis=-1)[clear_of_white_point]
    assert np.mean(drawn >= POINT_MIN_CODE) >= SHARE_POINTS_ON_DIAGRAM


# -- the RGB shortcut's error ------------------------------------------------------------------------
# The figure's numbers against colour-science's own integration (1 nm, CIE 1931 2 degree): the same
# sums in another order, measured 7.8e-15 in linear RGB and 6.6e-13 in CIEDE2000 (5.0.1).
TOLERANCE_SHORTCUT_RGB = 1e-9
TOLERANCE_SHORTCUT_DELTA_E = 1e-9
SHORTCUT_OUT_OF_GAMUT = {"cyan"}  # its red under D65 is < 0: the material's kd clips it, so D65 differs there


def colour_science_shortcut(illuminant):
    """{patch: (R S as linear Rec.709, kd_D65 * I, CIEDE2000)} by colour-science alone: sd_to_XYZ of
    each ColorChecker N Ohta patch interpolated linearly at 1 nm, XYZ_to_Lab with the light's
    white, delta_E "CIE 2000"; Rec.709 by IEC 61966-2-1's matrix, kd clipped at 0."""
    colour = colour_science.import_colour()
    shape = colour.SpectralShape(380, 780, 1)
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().trim(shape)

    def xyz(sd, name):
        light = colour.SDS_ILLUMINANTS[name].copy().interpolate(shape, interpolator=colour.LinearInterpolator)
        return colour.sd_to_XYZ(sd, cmfs, light, method="Integration") / 100

    result = {}
    white, white_d65 = xyz(colour.sd_ones(shape), illuminant), xyz(colour.sd_ones(shape), "D65")
    for patch, sd in colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"].items():
        sd = sd.copy().interpolate(shape, interpolator=colour.LinearInterpolator)
        reflected = xyz(sd, illuminant)
        kd = np.maximum((XYZ_TO_LINEAR_SRGB @ xyz(sd, "D65")) / (XYZ_TO_LINEAR_SRGB @ white_d65), 0.0)
        shortcut = kd * np.maximum(XYZ_TO_LINEAR_SRGB @ white, 0.0)
        lab = [colour.XYZ_to_Lab(value, colour.XYZ_to_xy(white))
               for value in (reflected, np.linalg.solve(XYZ_TO_LINEAR_SRGB, shortcut))]
        result[patch] = (XYZ_TO_LINEAR_SRGB @ reflected, shortcut, float(colour.delta_E(*lab, method="CIE 2000")))
    return result


@pytest.mark.parametrize("illuminant", ["D65", "A", "FL2"])
def test_rgb_shortcut_figure_numbers_are_colour_sciences(figures, illuminant):
    module, _out = figures
    assert module.SHORTCUT_ILLUMINANTS == ("D65", "A", "FL2")
    expected = colour_science_shortcut(illuminant)
    rows = module.shortcut_table(illuminant)
    assert [row[0] for row in rows] == list(expected) and len(rows) == 24
    for patch, product, shortcut, difference in rows:
        np.testing.assert_allclose(product, expected[patch][0], rtol=0, atol=TOLERANCE_SHORTCUT_RGB)
        np.testing.assert_allclose(shortcut, expected[patch][1], rtol=0, atol=TOLERANCE_SHORTCUT_RGB)
        assert difference == pytest.approx(expected[patch][2], abs=TOLERANCE_SHORTCUT_DELTA_E), patch
        if illuminant == "D65" and patch not in SHORTCUT_OUT_OF_GAMUT:
            assert difference < TOLERANCE_SHORTCUT_DELTA_E  # under the light kd was made for, it is exact
    if illuminant != "D65":  # what the shortcut costs: a clearly visible error for some patches
        assert max(row[3] for row in rows) > 10


@pytest.mark.parametrize("index, illuminant", enumerate(["D65", "A", "FL2"]))
def test_rgb_shortcut_figure_shows_both_colours_of_each_patch(figures, index, illuminant):
    module, out = figures
    width, height = module.SHORTCUT_CELL
    columns = module.SHORTCUT_COLUMNS
    expected = colour_science_shortcut(illuminant)
    image = panel(module, load(out, "rgb_shortcut"), index, 1, size=(columns * width, 4 * height))
    half = (width - 8) // 2
    for number, (product, shortcut, _difference) in enumerate(expected.values()):
        x, y = (number % columns) * width + 4, (number // columns) * height + 2
        for left, value in ((x, product), (x + half, shortcut)):
            swatch = image[y + 1:y + module.SHORTCUT_SWATCH_HEIGHT - 1, left + 1:left + half - 1].reshape(-1, 3)
            assert np.all(swatch == swatch[0])
            assert np.abs(swatch[0] - srgb_code(value)).max() <= TOLERANCE_CODES, (number, swatch[0])


# -- metamers ------------------------------------------------------------------------------------------
# The bounds on CIEDE2000 between the two spheres, measured on the render's 8-bit codes at
# their centres (n.l = 1): measured 0 under D65 (the same kd * I, so the same codes, 201 201 201) and
# 18.7 under A (201 140 77 against 176 152 66), on 5.0.1.
METAMER_MATCH_DELTA_E = 0.5
METAMER_DIFFER_DELTA_E = 5.0


def light_white_xyz(name):
    """The XYZ of a perfect white under a sun of this illuminant's colour (largest component 1),
    by colour-science: its XYZ at 1 nm over the observer's range it covers, no adaptation."""
    colour = colour_science.import_colour()
    shape = colour.SpectralShape(360, 780, 1)
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().trim(shape)
    light = colour.SDS_ILLUMINANTS[name].copy().interpolate(shape, interpolator=colour.LinearInterpolator)
    xyz = colour.sd_to_XYZ(colour.sd_ones(shape), cmfs, light, method="Integration") / 100
    return xyz / np.maximum(XYZ_TO_LINEAR_SRGB @ xyz, 0.0).max()


@pytest.mark.parametrize("index, lamp, bound", [(0, "D65", METAMER_MATCH_DELTA_E), (1, "A", METAMER_DIFFER_DELTA_E)])
def test_metamer_figure_spheres_match_under_d65_and_differ_under_a(figures, index, lamp, bound):
    module, out = figures
    colour = colour_science.import_colour()
    assert module.METAMER_LAMPS[index] == lamp
    width, height = module.METAMER_RENDER
    image = panel(module, load(out, "metamers"), index, 1, size=(width, height))
    white = light_white_xyz(lamp)
    labs = []
    for x in module.METAMER_CENTRES:
        column = int(width / 2 + x / module.METAMER_ORTHO_SCALE * width)
        xyz = np.linalg.solve(XYZ_TO_LINEAR_SRGB, codes_to_linear(image[height // 2, column]))
        labs.append(colour.XYZ_to_Lab(xyz / white[1], colour.XYZ_to_xy(white)))
    difference = float(colour.delta_E(*labs, method="CIE 2000"))
    assert difference < bound if lamp == "D65" else difference > bound, difference
