"""Render the lecture's figures with Shading Lab into a folder, with a contact sheet and an
index.html:

    .venv/bin/python examples/lecture_figures.py [--out DIR]          (default: out/)
    blender -b -P examples/lecture_figures.py -- --out DIR

Each figure's scenes are the add-on's lecture scenes (addon/scene/lecture.py: the definitions
the Lecture Scenes command builds in a file), rendered here with the add-on's API (colour pass,
cvd sheet, chromaticity diagram); Pillow (from the development environment) lays out panels and
writes the captions.
"""

import argparse
import html
import importlib
import math
import pathlib
import sys
import time

import bpy
import numpy as np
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
def figure(panels, caption, columns=None, sizes=False):
    """Panels [(label, image)] side by side with their labels, the caption above; every cell as
    large as the largest panel (sizes=True lets panels differ; otherwise they must not)."""
    columns = columns or len(panels)
    rows = math.ceil(len(panels) / columns)
    width = max(image.shape[1] for _, image in panels)
    height = max(image.shape[0] for _, image in panels)
    assert sizes or all(image.shape[:2] == (height, width) for _, image in panels)
    pad, label_h, caption_h = LAYOUT
    sheet = Image.new("RGB", (columns * (width + pad) + pad, caption_h + rows * (height + label_h + pad) + pad),
                      (32, 32, 32))
    draw = ImageDraw.Draw(sheet)
    draw.text((pad, 5), caption, fill=(235, 235, 235), font=FONT)
    for index, (label, image) in enumerate(panels):
        x = pad + (index % columns) * (width + pad)
        y = caption_h + (index // columns) * (height + label_h + pad)
        sheet.paste(Image.fromarray(image), (x, y))
        draw.text((x, y + image.shape[0] + 3), label, fill=(210, 210, 210), font=FONT)
    sheet.info["caption"] = caption
    return sheet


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
LECTURE_INCANDESCENT = (255, 220, 160)


def srgb8(linear):
    linear = np.clip(np.asarray(linear, dtype=float), 0.0, 1.0)
    encoded = np.where(linear <= 0.0031308, 12.92 * linear, 1.055 * linear ** (1 / 2.4) - 0.055)
    return tuple(int(v) for v in np.floor(255 * encoded + 0.5))


def fig_spectra():
    spectral = spectral_module()
    width, height, pad = 560, 300, 40
    plot = Image.new("RGB", (width, height), (24, 24, 24))
    draw = ImageDraw.Draw(plot)
    draw.rectangle((pad, 10, width - 10, height - pad), outline=(120, 120, 120))
    low, high = 380.0, 780.0
    rows = []
    for label, source in LIGHT_SOURCES:
        wavelengths, values = (spectral.blackbody_spectrum(source["temperature"]) if "temperature" in source
                               else spectral.illuminant_spectrum(source["illuminant"]))
        inside = (wavelengths >= low) & (wavelengths <= high)
        wavelengths, values = wavelengths[inside], values[inside] / values[inside].max()
        colour = srgb8(spectral.light_color(**source))
        xs = pad + (wavelengths - low) / (high - low) * (width - 10 - pad)
        ys = height - pad - values * (height - pad - 20)
        draw.line(list(zip(xs, ys)), fill=colour, width=2)
        rows.append((label, colour))
    for nm in range(400, 800, 50):
        x = pad + (nm - low) / (high - low) * (width - 10 - pad)
        draw.text((x - 10, height - pad + 6), f"{nm} nm", fill=(180, 180, 180), font=FONT)
    swatches = Image.new("RGB", (width, 28 * (len(rows) + 1) + 8), (24, 24, 24))
    draw = ImageDraw.Draw(swatches)
    for index, (label, colour) in enumerate(rows + [("The lecture's incandescent RGB", LECTURE_INCANDESCENT)]):
        y = 6 + index * 28
        draw.rectangle((8, y, 60, y + 22), fill=colour)
        draw.text((70, y + 6), f"{label}: {colour}", fill=(220, 220, 220), font=FONT)
    return figure([("Spectra, each scaled to its peak (line colour: the light's colour)", np.asarray(plot)),
                   ("Their colours in 8-bit sRGB (CIE 1931 observer, no adaptation, largest = 255)",
                    np.asarray(swatches))],
                  "Light colours from spectra: incandescent light is not (255, 220, 160) but redder", columns=1,
                  sizes=True)


def fig_chromaticity():
    scene = built("chromaticity")
    folder = SCRATCH
    scene.render.image_settings.file_format = "PNG"
    scene.render.filepath = str(folder / "render.png")
    bpy.ops.render.render(write_still=True, scene=scene.name)
    diagram = api.chromaticity_diagram(str(folder / "render.png"), str(folder / "diagram.png"))
    return figure([("The demo render", render(scene)),
                   ("Its pixels on the CIE 1931 xy diagram, with the sRGB gamut and D65",
                    np.asarray(Image.open(diagram).convert("RGB")))],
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
METAMER_PLOT = (384, 192)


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


def metamer_plot(pair):
    width, height = METAMER_PLOT
    left, right, top, bottom = 40, 10, 10, 30
    image = Image.new("RGB", (width, height), (24, 24, 24))
    draw = ImageDraw.Draw(image)
    draw.rectangle((left, top, width - right, height - bottom), outline=(120, 120, 120))
    reflectance = maths_module("reflectance")

    def point(wavelength, value):
        return (left + (wavelength - 380.0) / 400.0 * (width - right - left),
                height - bottom - value * (height - bottom - top))

    for value in (0.0, 0.5, 1.0):
        draw.text((6, point(380.0, value)[1] - 5), f"{value:.1f}", fill=(180, 180, 180), font=FONT)
    for nm in range(400, 800, 100):
        draw.text((point(nm, 0.0)[0] - 14, height - bottom + 4), f"{nm} nm", fill=(180, 180, 180), font=FONT)
    draw.text(point(650.0, 0.95), "reflectance", fill=(180, 180, 180), font=FONT)  # the y axis, in an empty corner
    for (label, colour), spectrum in zip((("the patch", (235, 235, 235)), ("its metamer", (255, 150, 60))), pair):
        wavelengths, values = reflectance.reflectance_spectrum(spectrum)
        inside = (wavelengths >= 380.0) & (wavelengths <= 780.0)
        draw.line([point(w, v) for w, v in zip(wavelengths[inside], values[inside])], fill=colour, width=2)
        draw.text(point(680.0, 0.32 - 0.1 * (label != "the patch")), label, fill=colour, font=FONT)  # an empty corner
    return np.asarray(image)


def fig_metamers():
    pair = metamer_pair()
    panels = [(f"Lit by {lamp}: left the patch, right its metamer", render(metamer_scene(lamp, pair)))
              for lamp in METAMER_LAMPS]
    panels.append(("Their reflectances (same XYZ under D65)", metamer_plot(pair)))
    return figure(panels, "Metamers: one colour under D65, two under incandescent A", columns=1, sizes=True)


FIGURES = [
    ("ambient", fig_ambient), ("terms", fig_terms), ("exponent", fig_exponent),
    ("coloured_lights", fig_coloured_lights), ("phong_vs_blinn_phong", fig_phong),
    ("linear_vs_gamma_shading", fig_gamma_shading), ("local_model", fig_local_model),
    ("grey_ramp", fig_ramp), ("banding", fig_banding), ("srgb_vs_gamma", fig_difference),
    ("split_comparison", fig_split), ("colour_blindness", fig_cvd), ("severity", fig_severity),
    ("light_spectra", fig_spectra), ("chromaticity", fig_chromaticity), ("rgb_shortcut", fig_rgb_shortcut),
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
