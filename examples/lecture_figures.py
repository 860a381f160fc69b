"""Render the lecture's figures with Shading Lab into a folder, with a contact sheet and an
index.html:

    .venv/bin/python examples/lecture_figures.py [--out DIR]          (default: out/)
    blender -b -P examples/lecture_figures.py -- --out DIR

Each figure's scenes are the add-on's lecture scenes (addon/scene/lecture.py: the definitions
the Lecture Scenes command builds in a file), rendered here with the add-on's API (colour pass,
cvd sheet, chromaticity diagram); Pillow (from the development environment) lays out panels and
writes the captions, matplotlib (also from the development environment, requirements-dev.txt)
draws the plots, each with axis titles and units, tick values and a legend or labels on its
curves. The plots' data come from the add-on's maths modules, which read colour-science's tables.
"""

import argparse
import functools
import html
import importlib
import math
import pathlib
import sys
import time

import bpy
import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from PIL import Image, ImageDraw, ImageFont

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "dev"))  # the development loader (shared with tests/)

from scratch import scratch_dir  # noqa: E402

SCRATCH = pathlib.Path(scratch_dir("shading-lab-figures-"))


def load_api():
    """The installed extension's API if Blender has one, else the checkout's."""
    for name in list(sys.modules):
        if name.startswith("bl_ext.") and name.endswith(".shading_lab"):
            return importlib.import_module(f"{name}.api")
    import extension_loader

    extension_loader.add_checkout_repository()
    return importlib.import_module(f"{extension_loader.enable().__name__}.api")


api = load_api()
lecture = importlib.import_module(api.__name__.rsplit(".", 1)[0] + ".addon.scene.lecture")
PANEL = lecture.PANEL
RAMP_SIZE = lecture.RAMP_SIZE
LAYOUT = (8, 18, 22)  # padding, label height, caption height (pixels)
FONT = ImageFont.load_default()


# -- rendering ----------------------------------------------------------------------------------
def built(key):
    """A fresh file whose scene is the lecture scene of this key (addon/scene/lecture.py, the
    definitions the Lecture Scenes command builds), unmarked."""
    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    scene = bpy.context.scene
    lecture.BY_KEY[key].build(scene)
    return scene


def render(scene):
    """The render as its 8-bit PNG's codes (H, W, 3) uint8."""
    path = SCRATCH / "render.png"
    path.unlink(missing_ok=True)  # a render that fails writes nothing: never read the last one
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGB"
    scene.render.image_settings.color_depth = "8"
    scene.render.filepath = str(path)
    bpy.ops.render.render(write_still=True, scene=scene.name)
    return np.asarray(Image.open(path).convert("RGB"))


def panels(*keys):
    """[(label, render)] of these lecture scenes, each in a fresh file."""
    return [(lecture.BY_KEY[key].label, render(built(key))) for key in keys]


def pass_panels(key):
    """[(label, render)] of one lecture scene through each of its colour passes."""
    scene = built(key)
    rendered = []
    for label, settings in lecture.BY_KEY[key].passes:
        api.color_pass(scene, **settings)
        rendered.append((label, render(scene)))
    return rendered


# -- layout ---------------------------------------------------------------------------------------
def cell_sizes(panels, columns, sizes):
    """(widths of the columns, heights of the rows): every cell as large as the largest panel,
    or (sizes=True) each column as wide and each row as high as its largest panel."""
    rows = math.ceil(len(panels) / columns)
    shapes = [image.shape[:2] for _, image in panels]
    if not sizes:
        assert len(set(shapes)) == 1, shapes
        return [shapes[0][1]] * columns, [shapes[0][0]] * rows
    widths = [max(shape[1] for shape in shapes[column::columns]) for column in range(columns)]
    heights = [max(shape[0] for shape in shapes[row * columns:(row + 1) * columns]) for row in range(rows)]
    return widths, heights


def panel_origin(widths, heights, index, columns):
    """(x, y) of panel index's top-left pixel in a figure of these column widths and row heights."""
    pad, label_h, caption_h = LAYOUT
    column, row = index % columns, index // columns
    return pad + sum(w + pad for w in widths[:column]), caption_h + sum(h + label_h + pad for h in heights[:row])


def figure(panels, caption, columns=None, sizes=False):
    """Panels [(label, image)] in a grid with their labels, the caption above; every cell as
    large as the largest panel (sizes=True: each column and row as large as its largest; otherwise
    the panels must be of one size)."""
    columns = columns or len(panels)
    widths, heights = cell_sizes(panels, columns, sizes)
    pad, label_h, caption_h = LAYOUT
    sheet = Image.new("RGB", (sum(widths) + pad * (len(widths) + 1),
                              caption_h + sum(heights) + (label_h + pad) * len(heights) + pad), (32, 32, 32))
    draw = ImageDraw.Draw(sheet)
    draw.text((pad, 5), caption, fill=(235, 235, 235), font=FONT)
    for index, (label, image) in enumerate(panels):
        x, y = panel_origin(widths, heights, index, columns)
        sheet.paste(Image.fromarray(image), (x, y))
        draw.text((x, y + image.shape[0] + 3), label, fill=(210, 210, 210), font=FONT)
    sheet.info["caption"] = caption
    return sheet


# -- plots (matplotlib) ---------------------------------------------------------------------------
PLOT_DPI = 100
PLOT_STYLE = {  # light on the figures' dark grey, as the renders' labels
    "figure.facecolor": "#181818", "axes.facecolor": "#181818", "savefig.facecolor": "#181818",
    "axes.edgecolor": "#909090", "axes.labelcolor": "#e0e0e0", "text.color": "#e0e0e0",
    "xtick.color": "#c8c8c8", "ytick.color": "#c8c8c8", "grid.color": "#3a3a3a", "axes.grid": True,
    "legend.facecolor": "#202020", "legend.edgecolor": "#606060", "legend.framealpha": 0.9,
    "font.size": 8.5, "axes.titlesize": 9.5, "lines.linewidth": 1.6,
}
# Curves told apart by line style as well as colour (legible in grey and for colour-blind readers).
CURVE_STYLES = ("-", "--", ":", "-.", (0, (6, 2, 1, 2, 1, 2)), (0, (1, 1)))
CURVE_COLOURS = ("#f0a040", "#e05050", "#60b0f0", "#70d070", "#d0d0d0", "#c080f0")
LMS_COLOURS = ("#f06060", "#60d060", "#7090ff")  # L, M, S (and r, g, b; x, y, z)


def styled(make_plot):
    """Build (and later draw) a plot in PLOT_STYLE: matplotlib reads its settings when an artist
    is made, so the whole plot function runs inside them."""
    @functools.wraps(make_plot)
    def make_styled(*args, **kwargs):
        with matplotlib.rc_context(PLOT_STYLE):
            return make_plot(*args, **kwargs)
    return make_styled


def new_plot(size, rows=1, columns=1, **grid):
    """A matplotlib Figure of size (width, height) pixels and its axes, laid out by matplotlib's
    constrained layout (labels inside the figure, no empty margins); call it within @styled."""
    fig = Figure(figsize=(size[0] / PLOT_DPI, size[1] / PLOT_DPI), dpi=PLOT_DPI, layout="constrained")
    return fig, fig.subplots(rows, columns, squeeze=False, **grid)


def plot_image(fig):
    """The figure drawn by Agg as (H, W, 3) uint8."""
    canvas = FigureCanvasAgg(fig)
    with matplotlib.rc_context(PLOT_STYLE):
        canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()


def wavelength_axis(ax, low=380.0, high=780.0):
    ax.set_xlim(low, high)
    ax.set_xlabel("wavelength (nm)")


# -- the figures ----------------------------------------------------------------------------------
def fig_ambient():
    return figure(panels("ambient_without", "ambient_with"),
                  "Light is coming from the right: ambient light lifts the unlit side to ka Ia")


def fig_terms():
    return figure(panels("term_ambient", "term_diffuse", "term_specular", "term_sum"),
                  "Ambient + Diffuse + Specular = Blinn-Phong reflectance model")


def fig_exponent():
    return figure(panels(*(f"exponent_{p}" for p in lecture.EXPONENTS)),
                  "The Phong exponent p: a larger p gives a smaller, sharper highlight")


def fig_coloured_lights():
    return figure(panels("coloured_lights"),
                  "Several lights: diffuse and specular terms add up per light, colours componentwise")


def fig_phong():
    return figure(panels("phong", "blinn_phong"),
                  "Phong against Blinn-Phong: the same highlight size needs about 4x the exponent")


def fig_gamma_shading():
    return figure(panels("linear_shading", "gamma_shading"),
                  "Shading must be computed in linear space: shaded in gamma space the falloff is wrong")


def fig_local_model():
    return figure(panels("local_model", "path_tracing"),
                  "What a local model does not capture: shadows and light bounced between objects")


def fig_ramp():
    return figure(pass_panels("grey_ramp"),
                  "A grey ramp in 0.1 steps: linear encoding against gamma (sRGB) encoding", columns=1)


def fig_banding():
    return figure(pass_panels("banding"), "Why gamma encoding: 5-bit storage bands the darks when stored linearly",
                  columns=1)


def fig_difference():
    return figure(pass_panels("srgb_vs_gamma"),
                  "sRGB is not a pure gamma 2.2: their difference is largest in the darks", columns=1)


def demo_scene():
    """The split comparison's scene (the demo at 448 x 252) without its colour pass."""
    return built("split_comparison")


def fig_split():
    return figure(pass_panels("split_comparison"),
                  "A split comparison on a shaded scene: forgetting the output encoding darkens everything")


def fig_cvd():
    scene = built("colour_blindness")
    path = SCRATCH / "cvd_sheet.png"
    api.cvd_sheet(scene, str(path), deficiencies=(None, "DEUTAN", "TRITAN"))
    return figure([("api.cvd_sheet: the add-on's own labelled comparison", np.asarray(Image.open(path).convert("RGB")))],
                  "Colour blindness: normal vision, deuteranopia (Vienot 1999), tritanopia (Brettel 1997)")


def fig_severity():
    return figure(pass_panels("severity"),
                  "Severity: anomalous trichromacy (Machado 2009) up to dichromacy (Vienot 1999)", columns=5)


def maths_module(name):
    return importlib.import_module(api.__name__.rsplit(".", 1)[0] + f".addon.maths.{name}")


def spectral_module():
    return maths_module("spectral")


LIGHT_SOURCES = (("Illuminant A (incandescent)", dict(illuminant="A")), ("Blackbody 4000 K", dict(temperature=4000)),
                 ("Blackbody 4500 K", dict(temperature=4500)), ("FL2 (fluorescent)", dict(illuminant="FL2")),
                 ("D65 (daylight)", dict(illuminant="D65")))
SPECTRA_PLOT = (540, 330)
UV_PLOT = (420, 330)
SWATCH_ROW, SWATCH_HEIGHT, SWATCH_PANEL_WIDTH = 40, 30, 400
UV_TEMPERATURE_MARKS = (2000, 2500, 3000, 4000, 5000, 6500, 10000)  # K, on the Planckian locus
UV_NAMED_ILLUMINANTS = ("A", "D65", "FL2")


def srgb8(linear):
    linear = np.clip(np.asarray(linear, dtype=float), 0.0, 1.0)
    encoded = np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055)
    return tuple(int(v) for v in np.floor(255 * encoded + 0.5))


def lecture_incandescent():
    """closest_light's answer for the lecture's incandescent RGB: the codes, the nearest
    blackbody and CIE illuminant (ClosestLights)."""
    closest_light = maths_module("closest_light")
    return closest_light.LECTURE_INCANDESCENT, closest_light.closest_lights(closest_light.LECTURE_INCANDESCENT)


def source_spectrum(source):
    spectral = spectral_module()
    return (spectral.blackbody_spectrum(source["temperature"]) if "temperature" in source
            else spectral.illuminant_spectrum(source["illuminant"]))


@styled
def spectra_plot():
    """The light sources' spectra over 380 - 780 nm, each scaled to its peak there, told apart by
    colour and line style, in a legend."""
    fig, axes = new_plot(SPECTRA_PLOT)
    ax = axes[0, 0]
    for (label, source), style, colour in zip(LIGHT_SOURCES, CURVE_STYLES, CURVE_COLOURS):
        wavelengths, values = source_spectrum(source)
        inside = (wavelengths >= 380.0) & (wavelengths <= 780.0)
        ax.plot(wavelengths[inside], values[inside] / values[inside].max(), linestyle=style, color=colour, label=label)
    wavelength_axis(ax)
    ax.set_ylim(0.0, 1.05)
    ax.set_ylabel("relative spectral power (peak in 380-780 nm = 1)")
    ax.set_title("Spectral power distributions")
    ax.legend(loc="lower right", fontsize=7.5)
    return fig


@styled
def uv_plot():
    """The CIE 1960 UCS around the lecture's incandescent RGB: the Planckian locus (temperatures
    marked), every CIE illuminant of colour-science, the light, and lines to its nearest
    blackbody and illuminant (closest_light)."""
    spectra, closest_light = maths_module("spectra"), maths_module("closest_light")
    codes, lights = lecture_incandescent()
    fig, axes = new_plot(UV_PLOT)
    ax = axes[0, 0]
    kelvins = np.geomspace(1600.0, 12000.0, 200)
    locus = np.array([closest_light.uv_of_spectrum(*spectra.blackbody_spectrum(k)) for k in kelvins])
    ax.plot(*locus.T, color=CURVE_COLOURS[4], label="Planckian locus (blackbodies)")
    for kelvin in UV_TEMPERATURE_MARKS:
        u, v = closest_light.uv_of_spectrum(*spectra.blackbody_spectrum(kelvin))
        ax.plot(u, v, "|", color=CURVE_COLOURS[4], markersize=7, gid="guide")
        ax.annotate(f"{kelvin} K", (u, v), xytext=(0, -11), textcoords="offset points", ha="center", fontsize=7)
    illuminants = {name: closest_light.uv_of_spectrum(*spectra.illuminant_spectrum(name))
                   for name in spectra.illuminant_names()}
    ax.plot(*np.array(list(illuminants.values())).T, "o", color="#8a8a8a", markersize=3,
            label=f"CIE illuminants ({len(illuminants)}, colour-science)")
    for name in UV_NAMED_ILLUMINANTS:
        ax.annotate(name, illuminants[name], xytext=(4, 3), textcoords="offset points", fontsize=7)
    nearest_blackbody = closest_light.uv_of_spectrum(*spectra.blackbody_spectrum(lights.temperature))
    ax.plot(*zip(lights.uv, nearest_blackbody), "-", color=CURVE_COLOURS[0],
            label=f"nearest blackbody {lights.temperature:.0f} K (|Duv| {lights.temperature_distance:.4f})")
    ax.plot(*zip(lights.uv, illuminants[lights.illuminant]), "--", color=CURVE_COLOURS[2],
            label=f"nearest illuminant {lights.illuminant} (distance {lights.illuminant_distance:.4f})")
    ax.plot(*lights.uv, "*", color=np.array(codes) / 255, markersize=11, markeredgecolor="black",
            label=f"the lecture's RGB {codes}")
    ax.set_xlim(0.175, 0.29)
    ax.set_ylim(0.295, 0.365)
    ax.set_xlabel("u (CIE 1960 UCS, unitless)")
    ax.set_ylabel("v (CIE 1960 UCS, unitless)")
    ax.set_title("Which light is (255, 220, 160)?")
    ax.legend(loc="upper left", fontsize=6.5)
    return fig


def swatch_rows():
    """[(label, codes)]: each light source's colour, then the lecture's incandescent RGB and the
    colours of the blackbody and the illuminant nearest to it."""
    spectral = spectral_module()
    codes, lights = lecture_incandescent()
    rows = [(label, srgb8(spectral.light_color(**source))) for label, source in LIGHT_SOURCES]
    return rows + [("The lecture's incandescent RGB", codes),
                   (f"Nearest blackbody to it: {lights.temperature:.0f} K", srgb8(spectral.light_color(
                       temperature=lights.temperature))),
                   (f"Nearest CIE illuminant to it: {lights.illuminant}",
                    srgb8(spectral.light_color(illuminant=lights.illuminant)))]


def swatch_panel(rows):
    swatches = Image.new("RGB", (SWATCH_PANEL_WIDTH, SPECTRA_PLOT[1]), (24, 24, 24))
    draw = ImageDraw.Draw(swatches)
    for index, (label, colour) in enumerate(rows):
        y = 6 + index * SWATCH_ROW
        draw.rectangle((8, y, 60, y + SWATCH_HEIGHT - 1), fill=colour)
        draw.text((70, y + SWATCH_HEIGHT // 2 - 5), f"{label}: {colour}", fill=(220, 220, 220), font=FONT)
    return np.asarray(swatches)


def fig_spectra():
    rows, (codes, lights) = swatch_rows(), lecture_incandescent()
    return figure([("Spectra (matplotlib; data: colour-science's tables, Planck's law)", plot_image(spectra_plot())),
                   ("The incandescent RGB and the lights nearest to it (closest_light)", plot_image(uv_plot())),
                   ("Colours in 8-bit sRGB (CIE 1931, no adaptation, largest = 255)", swatch_panel(rows))],
                  f"Light colours from spectra: incandescent light is redder than {codes}, a colour nearest to a "
                  f"{lights.temperature:.0f} K blackbody and to {lights.illuminant}", sizes=True)


MATCHING_PLOT = (1380, 700)
LECTURE_CIE_RGB_TO_XYZ = ((0.49000, 0.31000, 0.20000), (0.17697, 0.81240, 0.01063), (0.00000, 0.01000, 0.99000))
CONE_MODELS = (("STOCKMAN_SHARPE_2", "Stockman & Sharpe 2°", "-"), ("SMITH_POKORNY_1975", "Smith & Pokorny 1975", "--"))


def matrix_check():
    """The lecture's matrix as printed, the one fitted to colour-science's tables (rows
    normalised, and its scale) and the largest difference."""
    fitted, scale = maths_module("colour_matching").fitted_cie_rgb_to_xyz_matrix()
    lecture_matrix = np.array(LECTURE_CIE_RGB_TO_XYZ)
    return lecture_matrix, fitted, scale, float(np.abs(fitted - lecture_matrix).max())


@styled
def colour_matching_plot():
    """Four panels: colour-science's Wright & Guild CIE 1931 RGB colour matching functions (the
    negative lobe shaded, the primaries marked), its CIE 1931 XYZ ones, the cone fundamentals of
    both models, and the lecture's matrix against the fitted one."""
    matching, spectra = maths_module("colour_matching"), maths_module("spectra")
    chromaticity = maths_module("chromaticity")
    fig, axes = new_plot(MATCHING_PLOT, 2, 2)
    (rgb_ax, xyz_ax), (cone_ax, table_ax) = axes
    wavelengths, rgb_bar = matching.wright_guild_rgb_cmfs()
    for column, (name, colour) in enumerate(zip("rgb", LMS_COLOURS)):
        rgb_ax.plot(wavelengths, rgb_bar[:, column], color=colour, linestyle=CURVE_STYLES[column],
                    label=f"{name}̅(λ)")
    negative = rgb_bar[:, 0] < 0
    rgb_ax.fill_between(wavelengths, rgb_bar[:, 0], 0, where=negative, color=LMS_COLOURS[0], alpha=0.3,
                        label=f"r̅ < 0 ({wavelengths[negative][0]:.0f}-{wavelengths[negative][-1]:.0f} nm): "
                              "red added to the test light")
    for primary, colour in zip(chromaticity.CIE_RGB_PRIMARY_WAVELENGTHS, LMS_COLOURS):
        rgb_ax.axvline(primary, color=colour, linewidth=0.8, linestyle=":", gid="guide")
        rgb_ax.annotate(f"{primary:g} nm", (primary, -0.105), xytext=(3, 0), textcoords="offset points",
                        fontsize=7, color=colour)
    rgb_ax.axhline(0.0, color="#909090", linewidth=0.8, gid="guide")
    wavelength_axis(rgb_ax)
    rgb_ax.set_ylabel("tristimulus value (W&G units)")
    rgb_ax.set_title("CIE 1931 RGB colour matching functions (Wright & Guild data), primaries 700 / 546.1 / 435.8 nm")
    rgb_ax.legend(loc="lower right", fontsize=7.5)

    wavelengths, xyz_bar = spectra.cmfs_cie1931()
    for column, (name, colour) in enumerate(zip("xyz", LMS_COLOURS)):
        xyz_ax.plot(wavelengths, xyz_bar[:, column], color=colour, linestyle=CURVE_STYLES[column],
                    label=f"{name}̅(λ)")
    wavelength_axis(xyz_ax)
    xyz_ax.set_ylim(0.0, None)
    xyz_ax.set_ylabel("tristimulus value (y̅ peak = 1)")
    xyz_ax.set_title("CIE 1931 XYZ colour matching functions (2° observer)")
    xyz_ax.legend(loc="upper right", fontsize=7.5)

    for name, label, style in CONE_MODELS:
        wavelengths, lms_bar = matching.cone_fundamentals(name)
        for column, (cone, colour) in enumerate(zip("LMS", LMS_COLOURS)):
            cone_ax.plot(wavelengths, lms_bar[:, column], color=colour, linestyle=style, label=f"{cone}: {label}")
    wavelength_axis(cone_ax)
    cone_ax.set_ylim(0.0, 1.05)
    cone_ax.set_ylabel("relative sensitivity (peak = 1)")
    cone_ax.set_title("Cone fundamentals: Stockman & Sharpe 2° and Smith & Pokorny 1975 (the CVD simulation's)")
    cone_ax.legend(loc="center right", fontsize=7.5)

    lecture_matrix, fitted, scale, difference = matrix_check()
    table_ax.set_gid("table")
    table_ax.axis("off")

    def rows(matrix):
        return "\n".join("  ".join(f"{value:8.5f}" for value in row) for row in matrix)

    table_ax.text(0.0, 1.0, "CIE RGB → XYZ, rows normalised to 1 (XYZ = 1/0.17697 · M · RGB)\n\n"
                  f"the lecture's M:\n{rows(lecture_matrix)}\n\n"
                  "fitted to colour-science's tables (least squares of x̅y̅z̅ on\n"
                  f"Wright & Guild r̅g̅b̅, 81 wavelengths):\n{rows(fitted)}\n\n"
                  f"largest difference {difference:.1e}; fitted scale 1/{1 / scale:.5f}",
                  family="monospace", fontsize=9, va="top", transform=table_ax.transAxes)
    return fig


def fig_colour_matching():
    *_, difference = matrix_check()
    return figure([("matplotlib; data: colour-science 0.4.7's tables (colour.MSDS_CMFS)",
                    plot_image(colour_matching_plot()))],
                  "Colour matching: the CIE 1931 RGB functions with their negative lobe, XYZ, the cone fundamentals;"
                  f" the lecture's matrix agrees with colour-science's data within {difference:.0e}")


CHROMATICITY_RENDER_ZOOM = 2  # the 320 x 180 render shown at 2x (each pixel repeated)
CHROMATICITY_KEY = (("points", "the render's pixels (brighter: more of them)"), ("white_point", "D65, the sRGB white"),
                    ("gamut", "the sRGB gamut (its primaries)"), ("locus", "the spectral locus, ticks every 20 nm"))


def render_with_key(codes, height):
    """The render at CHROMATICITY_RENDER_ZOOM over a key to the diagram's marks (in its colours),
    as tall as the diagram beside it."""
    colours = maths_module("chromaticity_diagram").COLORS
    zoomed = np.repeat(np.repeat(codes, CHROMATICITY_RENDER_ZOOM, axis=0), CHROMATICITY_RENDER_ZOOM, axis=1)
    panel = Image.new("RGB", (zoomed.shape[1], height), (24, 24, 24))
    panel.paste(Image.fromarray(zoomed), (0, 0))
    draw = ImageDraw.Draw(panel)
    y = zoomed.shape[0] + 16
    draw.text((8, y), "Key to the diagram:", fill=(220, 220, 220), font=FONT)
    fill = (70, 90, 70)  # the gamut's black line shows on the locus fill
    for index, (part, text) in enumerate(CHROMATICITY_KEY, start=1):
        top = y + index * 30
        draw.rectangle((8, top - 4, 48, top + 16), fill=fill)
        ink = tuple(round(255 * value) for value in colours[part][:3])
        if part == "points":
            for dx, dy in ((14, 2), (22, 8), (30, 4), (36, 11), (18, 12)):
                draw.point((8 + dx, top + dy), fill=ink)
        elif part == "white_point":
            draw.ellipse((24, top + 2, 32, top + 10), fill=tuple(round(255 * v) for v in colours["white_point_ring"][:3]))
            draw.ellipse((26, top + 4, 30, top + 8), fill=ink)
        else:
            draw.line((12, top + 6, 44, top + 6), fill=ink, width=2)
        draw.text((60, top + 1), text, fill=(220, 220, 220), font=FONT)
    return np.asarray(panel)


def fig_chromaticity():
    scene = built("chromaticity")
    folder = SCRATCH
    scene.render.image_settings.file_format = "PNG"
    scene.render.filepath = str(folder / "render.png")
    bpy.ops.render.render(write_still=True, scene=scene.name)
    diagram = np.asarray(Image.open(api.chromaticity_diagram(str(folder / "render.png"),
                                                             str(folder / "diagram.png"))).convert("RGB"))
    return figure([(f"The demo render (shown at {CHROMATICITY_RENDER_ZOOM}x) and a key to the diagram",
                    render_with_key(render(scene), diagram.shape[0])),
                   ("Its pixels on the CIE 1931 xy diagram (api.chromaticity_diagram), with the sRGB gamut and D65",
                    diagram)],
                  "The chromaticity diagram: (x, y) = (X, Y) / (X + Y + Z), the spectral locus from the CMFs",
                  sizes=True)


SHORTCUT_CHECKER = "ColorChecker N Ohta"
SHORTCUT_ILLUMINANTS = ("D65", "A", "FL2")
SHORTCUT_CELL = (72, 58)  # one patch: spectral | shortcut swatches over its CIEDE2000
SHORTCUT_SWATCH_HEIGHT = 38
SHORTCUT_COLUMNS = 6


def shortcut_table(illuminant):
    """For each patch of SHORTCUT_CHECKER under the illuminant (its light at Y = 1): the colour of
    the reflected light R S (the spectral product), the RGB shortcut kd_D65 * I_rgb (kd the patch's
    colour under D65, clipped at 0 as a material holds it; I the light's colour, summed where the
    patches are) and their CIEDE2000 (colour-science's delta_E, CIELAB with the light's white)."""
    reflectance, spectral, srgb_space = maths_module("reflectance"), spectral_module(), maths_module("srgb_colour_space")
    colour = maths_module("colour_science").import_colour()
    rgb_to_xyz = np.linalg.inv(srgb_space.XYZ_TO_LINEAR_SRGB)
    rows = []
    for patch in colour.SDS_COLOURCHECKERS[SHORTCUT_CHECKER]:
        name = f"{SHORTCUT_CHECKER}/{patch}"
        xyz, white = reflectance.reflectance_xyz(name, illuminant)
        light = np.maximum(spectral.linear_rec709_from_xyz(white), 0.0)
        shortcut = np.maximum(reflectance.reflectance_color(name, "D65"), 0.0) * light
        lab = [colour.XYZ_to_Lab(value, colour.XYZ_to_xy(white)) for value in (xyz, rgb_to_xyz @ shortcut)]
        rows.append((patch, spectral.linear_rec709_from_xyz(xyz), shortcut,
                     float(colour.delta_E(*lab, method="CIE 2000"))))
    return rows


def shortcut_panel(rows):
    width, height = SHORTCUT_CELL
    image = Image.new("RGB", (SHORTCUT_COLUMNS * width, math.ceil(len(rows) / SHORTCUT_COLUMNS) * height),
                      (32, 32, 32))
    draw = ImageDraw.Draw(image)
    half = (width - 8) // 2
    for index, (_patch, product, shortcut, difference) in enumerate(rows):
        x, y = (index % SHORTCUT_COLUMNS) * width + 4, (index // SHORTCUT_COLUMNS) * height + 2
        draw.rectangle((x, y, x + half - 1, y + SHORTCUT_SWATCH_HEIGHT - 1), fill=srgb8(product))
        draw.rectangle((x + half, y, x + 2 * half - 1, y + SHORTCUT_SWATCH_HEIGHT - 1), fill=srgb8(shortcut))
        draw.text((x + 2, y + SHORTCUT_SWATCH_HEIGHT + 3), f"dE {difference:.2f}", fill=(220, 220, 220), font=FONT)
    return np.asarray(image)


def fig_rgb_shortcut():
    panels = []
    for illuminant in SHORTCUT_ILLUMINANTS:
        rows = shortcut_table(illuminant)
        differences = [row[3] for row in rows]
        panels.append((f"Under {illuminant}: CIEDE2000 mean {np.mean(differences):.2f}, max {max(differences):.2f}"
                       " (left: spectral R S, right: kd_rgb * I_rgb)", shortcut_panel(rows)))
    return figure(panels, "The RGB shortcut's error: the 24 ColorChecker patches, kd from D65, lit by D65, A and FL2",
                  columns=1)


METAMER_PATCH = "ColorChecker N Ohta/neutral 8 (.23 D)"  # a grey whose metamer differs most under A
METAMER_RENDER = (384, 192)
METAMER_ORTHO_SCALE = 4.4
METAMER_CENTRES = (-1.05, 1.05)  # the two spheres' x; radius 0.95, lit head-on (n.l = 1 at their centres)
METAMER_LAMPS = ("D65", "A")
METAMER_PLOT = (384, 230)


def metamer_pair():
    """The patch and its metamer under D65 that A shows most (api.metamer, method BLACK)."""
    wavelengths, values = api.metamer(METAMER_PATCH, illuminant="D65", method="BLACK", test="A")
    return [METAMER_PATCH, (wavelengths, values)]


def metamer_scene(lamp, pair):
    """Two spheres, kd from the pair's reflectances under the lamp, lit head-on by a sun of its colour."""
    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    scene = bpy.context.scene
    lecture.configure(scene, METAMER_RENDER, samples=1)
    lecture.camera(scene, ortho_scale=METAMER_ORTHO_SCALE)
    api.light_color_from_spectrum(lecture.light(scene, "SUN"), illuminant=lamp)
    for x, reflectance in zip(METAMER_CENTRES, pair):
        material = api.blinn_phong_material(scene=scene, terms=("DIFFUSE",))
        api.material_color_from_spectrum(material, reflectance=reflectance, illuminant=lamp)
        lecture.sphere(scene, material, location=(x, 0.0, 0.0), radius=0.95)
    return scene


@styled
def metamer_plot(pair=None):
    """The patch's and its metamer's reflectances over 380 - 780 nm (api.metamer's pair)."""
    reflectance = maths_module("reflectance")
    fig, axes = new_plot(METAMER_PLOT)
    ax = axes[0, 0]
    for label, style, colour, spectrum in zip(("the patch", "its metamer (BLACK method)"), CURVE_STYLES,
                                              (CURVE_COLOURS[4], CURVE_COLOURS[0]), pair or metamer_pair()):
        wavelengths, values = reflectance.reflectance_spectrum(spectrum)
        inside = (wavelengths >= 380.0) & (wavelengths <= 780.0)
        ax.plot(wavelengths[inside], values[inside], linestyle=style, color=colour, label=label)
    wavelength_axis(ax)
    ax.set_ylim(0.0, 1.0)
    ax.set_ylabel("reflectance (0-1)")
    ax.legend(loc="upper right", fontsize=7)
    return fig


def fig_metamers():
    pair = metamer_pair()
    panels = [(f"Lit by {lamp}: left the patch, right its metamer", render(metamer_scene(lamp, pair)))
              for lamp in METAMER_LAMPS]
    panels.append(("Their reflectances (same XYZ under D65)", plot_image(metamer_plot(pair))))
    return figure(panels, "Metamers: one colour under D65, two under incandescent A", columns=1, sizes=True)


PLOTS = {"light_spectra": (spectra_plot, uv_plot), "colour_matching": (colour_matching_plot,),
         "metamers": (metamer_plot,)}
"""The matplotlib plots of each figure (tests/test_figures.py checks that each is readable)."""

FIGURES = [
    ("ambient", fig_ambient), ("terms", fig_terms), ("exponent", fig_exponent),
    ("coloured_lights", fig_coloured_lights), ("phong_vs_blinn_phong", fig_phong),
    ("linear_vs_gamma_shading", fig_gamma_shading), ("local_model", fig_local_model),
    ("grey_ramp", fig_ramp), ("banding", fig_banding), ("srgb_vs_gamma", fig_difference),
    ("split_comparison", fig_split), ("colour_blindness", fig_cvd), ("severity", fig_severity),
    ("light_spectra", fig_spectra), ("colour_matching", fig_colour_matching), ("chromaticity", fig_chromaticity), ("rgb_shortcut", fig_rgb_shortcut),
    ("metamers", fig_metamers),
]


def contact_sheet(images, width=1400):
    """Every figure scaled to one column width, stacked."""
    scaled = [image.resize((width, round(image.height * width / image.width))) if image.width > width else image
              for image in images]
    sheet = Image.new("RGB", (width, sum(image.height for image in scaled)), (20, 20, 20))
    y = 0
    for image in scaled:
        sheet.paste(image, (0, y))
        y += image.height
    return sheet


def write_index(out, entries):
    items = "\n".join(
        f'<figure><img src="{name}.png" alt="{html.escape(caption)}"><figcaption>{html.escape(caption)}'
        f"</figcaption></figure>" for name, caption in entries)
    (out / "index.html").write_text(
        "<!doctype html><meta charset=utf-8><title>Shading Lab: the lecture's figures</title>"
        "<style>body{background:#202020;color:#ddd;font-family:sans-serif}img{max-width:100%}"
        "figure{margin:2em 0}</style>\n<h1>Shading Lab: the lecture's figures</h1>\n"
        f'{items}\n<p><a href="contact_sheet.png">Contact sheet</a></p>\n')


def main(argv):
    parser = argparse.ArgumentParser(description="Render the lecture's figures with Shading Lab.")
    parser.add_argument("--out", default=str(ROOT / "out"), help="output folder (default: out/)")
    parser.add_argument("--only", nargs="*", help="render only these figures (names as in index.html)")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    chosen = [(name, make) for name, make in FIGURES if not args.only or name in args.only]
    start, images, entries = time.perf_counter(), [], []
    for index, (name, make) in enumerate(chosen, start=1):
        image = make()
        image.save(out / f"{name}.png")
        images.append(image)
        entries.append((name, image.info["caption"]))
        elapsed = time.perf_counter() - start
        remaining = elapsed / index * (len(chosen) - index)
        print(f"figure {index} of {len(chosen)}: {name} ({elapsed:.0f} s elapsed, about {remaining:.0f} s left)",
              flush=True)
    contact_sheet(images).save(out / "contact_sheet.png")
    write_index(out, entries)
    print(f"wrote {len(chosen)} figures, contact_sheet.png and index.html to {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]))
