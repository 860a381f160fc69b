"""Spectral light colours and the chromaticity diagram through the API and the operators
(addon/scene/spectral.py, addon/scene/chromaticity.py, addon/ui/spectral_operators.py, addon/ui/chromaticity_operators.py)."""

import os
import types

import bpy
import numpy as np
import pytest

import bad_input
import helpers
from conftest import extension_module

spectral = extension_module("addon.maths.spectral")
chromaticity = extension_module("addon.maths.chromaticity")
chromaticity_diagram = extension_module("addon.maths.chromaticity_diagram")
chromaticity_labels = extension_module("addon.maths.chromaticity_labels")
srgb = extension_module("addon.maths.srgb")
operators = extension_module("addon.ui.spectral_operators")
chromaticity_operators = extension_module("addon.ui.chromaticity_operators")
colour_science = extension_module("addon.maths.colour_science")

TOLERANCE_FLOAT32 = 1e-6  # light.color is stored in float32
TOLERANCE_CODE = 1  # 8-bit PNG: Blender's float -> byte conversion rounds; allow one code
MIN_DISTINCT_COLORS = 1000  # the filled horseshoe alone has thousands

COLORS = chromaticity_diagram.COLORS
FRAME = chromaticity_diagram.Frame()
PIXEL_RED = (351, 390)
PIXEL_GREEN = (200, 200)
PIXEL_D65 = (352, 207)


def codes(rgba):
    return np.round(np.asarray(rgba, dtype=np.float64) * 255).astype(int)


def light_state(obj):
    """The light datablock's properties and custom properties (not Cycles' property group,
    which 4.5 creates when it is first read)."""
    custom = {key: value.to_dict() if hasattr(value, "to_dict") else value for key, value in obj.data.items()
              if key != "cycles"}
    return helpers.dump_rna(obj.data), custom


@pytest.fixture
def light(scene):
    obj = helpers.add_light(scene, "POINT", color=(0.3, 0.6, 0.9))
    bpy.context.view_layer.objects.active = obj
    return obj


@pytest.fixture(scope="module")
def registered():
    """The operators, as the add-on registers them."""
    assert all(cls.is_registered for cls in operators.CLASSES + chromaticity_operators.CLASSES)


def new_image(name, rgb, *, float_buffer=False, alpha=None):
    """An image whose pixels (row 0 top) are rgb: for byte images the sRGB encoding of the
    linear values (codes / 255), for float images the linear values."""
    height, width = rgb.shape[:2]
    image = bpy.data.images.new(name, width, height, alpha=True, float_buffer=float_buffer)
    values = rgb if float_buffer else srgb.srgb_encode(np.clip(rgb, 0, 1))
    a = np.ones((height, width, 1)) if alpha is None else alpha[..., None]
    image.pixels.foreach_set(np.concatenate([values, a], axis=-1)[::-1].astype(np.float32).ravel())
    return image


def saved_png(image, path):
    image.filepath_raw = str(path)
    image.file_format = "PNG"
    image.save()
    return path


def pure(channel, value=1.0, size=8):
    rgb = np.zeros((size, size, 3))
    rgb[..., channel] = value
    return rgb


# -- Light colours --------------------------------------------------------------------------------
@pytest.mark.parametrize("source", [{"illuminant": "A"}, {"illuminant": "FL2"}, {"illuminant": "D65"},
                                    {"temperature": 4000}, {"temperature": 4500.0}, {"temperature": 1200}])
@pytest.mark.parametrize("scale", ("MAX", "Y"))
def test_light_color_is_set_and_returned(api, light, source, scale):
    rgb = api.light_color_from_spectrum(light, **source, scale=scale)
    assert rgb == spectral.light_color(**source, scale=scale)
    np.testing.assert_allclose(tuple(light.data.color), rgb, rtol=TOLERANCE_FLOAT32, atol=TOLERANCE_FLOAT32)


def test_8bit_figures_through_the_api(api, light):
    for source, expected in [({"illuminant": "A"}, (255, 178, 100)), ({"temperature": 4000}, (255, 211, 165)),
                             ({"temperature": 4500}, (255, 222, 188))]:
        api.light_color_from_spectrum(light, **source)
        assert tuple(srgb.code8(srgb.srgb_encode(np.array(light.data.color, dtype=np.float64)))) == expected


def test_light_color_from_csv(api, light, tmp_path):
    colour = colour_science.import_colour()
    sd = colour.SDS_ILLUMINANTS["FL11"]
    path = tmp_path / "fl11.csv"
    path.write_text("wavelength,value\n" + "".join(f"{w},{v}\n" for w, v in zip(sd.wavelengths, sd.values)))
    rgb = api.light_color_from_spectrum(light, spd_csv=str(path))
    assert rgb == spectral.light_color(illuminant="FL11")


def test_blender_light_temperature_is_switched_off(api, light):
    light.data.use_temperature = True
    light.data.temperature = 3000.0
    api.light_color_from_spectrum(light, temperature=3000)
    assert not light.data.use_temperature


def test_light_data_shared_by_two_objects(api, scene, light):
    other = bpy.data.objects.new("Other", light.data)
    scene.collection.objects.link(other)
    rgb = api.light_color_from_spectrum(other, illuminant="A")
    np.testing.assert_allclose(tuple(light.data.color), rgb, atol=TOLERANCE_FLOAT32)


BAD_LIGHT_CALLS = [
    ({}, "expected exactly one of illuminant, temperature or spd_csv; got none"),
    ({"illuminant": "A", "temperature": 4000.0}, "illuminant='A', temperature=4000.0: expected exactly one of"),
    ({"illuminant": "A", "spd_csv": "a.csv"}, "illuminant='A', spd_csv='a.csv': expected exactly one of"),
    ({"temperature": 0}, bad_input.named("temperature", 0, "expected a finite real number > 0")),
    ({"temperature": -5.0}, bad_input.named("temperature", -5.0, "> 0")),
    ({"illuminant": "D99"}, bad_input.named("illuminant", "D99", "expected one of A, B, C")),
    ({"illuminant": "A", "scale": "MIN"}, bad_input.named("scale", "MIN", "expected one of MAX, Y")),
    ({"spd_csv": "/nonexistent/spectrum.csv"}, bad_input.named("spd_csv", "/nonexistent/spectrum.csv", "cannot read")),
]


@pytest.mark.parametrize("keywords, message", BAD_LIGHT_CALLS)
def test_bad_light_calls_change_nothing(api, light, keywords, message):
    before = light_state(light)
    with pytest.raises(ValueError, match=message):
        api.light_color_from_spectrum(light, **keywords)
    assert light_state(light) == before


@pytest.mark.parametrize("text, message", [
    ("400\n500\n", "line 1 has 1 column"), ("400,1\n500,x\n", "line 2 is not numeric"),
    ("500,1\n400,1\n", "strictly increasing"), ("400,1\n500,-1\n", "must be >= 0"),
])
def test_bad_csv_changes_nothing(api, light, tmp_path, text, message):
    path = tmp_path / "bad.csv"
    path.write_text(text)
    before = light_state(light)
    with pytest.raises(ValueError, match=f"spd_csv={str(path)!r}: .*{message}"):
        api.light_color_from_spectrum(light, spd_csv=str(path))
    assert light_state(light) == before


def test_not_a_light_object(api, scene, light):
    mesh = helpers.add_plane(scene)
    before = light_state(light)
    for value, kind in [(mesh, "MESH"), (light.data, "POINT"), (None, "NoneType"), ("Point", "str")]:
        with pytest.raises(ValueError, match=f"light_object=.* is a {kind}, expected a light object"):
            api.light_color_from_spectrum(value, illuminant="A")
    assert light_state(light) == before


# -- Chromaticity diagram ---------------------------------------------------------------------------
def test_diagram_file_of_a_pure_red_image(api, scene, tmp_path):
    image = new_image("Red", pure(0))
    images_before = sorted(i.name for i in bpy.data.images)
    path = api.chromaticity_diagram(image, str(tmp_path / "red.png"))
    assert path == str(tmp_path / "red.png") and os.path.isfile(path)
    assert sorted(i.name for i in bpy.data.images) == images_before
    pixels = helpers.load_pixels(path)
    assert pixels.shape == (FRAME.height, FRAME.width, 4)
    assert len(np.unique(codes(pixels).reshape(-1, 4), axis=0)) >= MIN_DISTINCT_COLORS
    expected = chromaticity_labels.labelled_diagram(pure(0))
    assert np.abs(codes(pixels) - codes(expected)).max() <= TOLERANCE_CODE
    assert tuple(codes(pixels[PIXEL_RED])) == tuple(codes(COLORS["points"]))
    assert tuple(codes(pixels[PIXEL_D65])) == tuple(codes(COLORS["white_point"]))
    assert tuple(codes(pixels[PIXEL_D65[0], PIXEL_D65[1] + 4])) == tuple(codes(COLORS["white_point_ring"]))
    assert tuple(codes(pixels[PIXEL_GREEN])) == tuple(codes(COLORS["gamut"]))


def test_diagram_of_an_image_file_path(api, scene, tmp_path):
    rng = np.random.default_rng(11)
    rgb = rng.random((16, 24, 3)) ** 2.2
    source = saved_png(new_image("Noise", rgb), tmp_path / "noise.png")
    images_before = sorted(i.name for i in bpy.data.images)
    path = api.chromaticity_diagram(str(source), tmp_path / "noise_diagram.png")
    assert sorted(i.name for i in bpy.data.images) == images_before
    # The file's pixels are 8-bit sRGB codes; the diagram decodes them.
    loaded = helpers.load_pixels(source)[..., :3].astype(np.float64)
    expected = chromaticity_labels.labelled_diagram(srgb.srgb_decode(loaded))
    assert np.abs(codes(helpers.load_pixels(path)) - codes(expected)).max() <= TOLERANCE_CODE


def test_float_pixels_are_used_as_linear(api, scene, tmp_path):
    rgb = np.array([[[0.2, 0.5, 0.05], [0.6, 0.1, 0.4]]])
    float_path = api.chromaticity_diagram(new_image("Float", rgb, float_buffer=True), tmp_path / "float.png")
    assert np.abs(codes(helpers.load_pixels(float_path)) - codes(chromaticity_labels.labelled_diagram(rgb))).max() <= TOLERANCE_CODE
    byte_path = api.chromaticity_diagram(new_image("Byte", rgb), tmp_path / "byte.png")
    counts_float, _ = chromaticity_diagram.chromaticity_histogram(FRAME, chromaticity.pixel_chromaticities(rgb))
    points = np.argwhere(counts_float > 0)
    byte = helpers.load_pixels(byte_path)
    for row, column in points:  # the decoded 8-bit pixels land on the same points, give or take
        near = codes(byte[row - 1:row + 2, column - 1:column + 2]).reshape(-1, 4)  # 8-bit rounding
        assert (near == codes(COLORS["points"])).all(axis=-1).any()


def test_transparent_and_black_pixels_are_left_out(api, scene, tmp_path):
    rgb = pure(1, 0.5, size=4)
    rgb[0, 0] = (1.0, 0.0, 0.0)
    alpha = np.ones((4, 4))
    alpha[0, 0] = 0.0
    rgb[1] = 0.0
    path = api.chromaticity_diagram(new_image("Masked", rgb, alpha=alpha), tmp_path / "masked.png")
    pixels = helpers.load_pixels(path)
    assert tuple(codes(pixels[PIXEL_RED])) == tuple(codes(COLORS["gamut"]))
    assert tuple(codes(pixels[PIXEL_GREEN])) == tuple(codes(COLORS["points"]))


def test_bad_diagram_calls_write_nothing(api, scene, tmp_path):
    image = new_image("Red", pure(0))
    own = saved_png(new_image("Own", pure(2)), tmp_path / "own.png")
    own_image = bpy.data.images.load(str(own))
    target = tmp_path / "out.png"
    images_before = sorted(i.name for i in bpy.data.images)
    cases = [
        ((image, target), {"color_space": "Display P3"},
         bad_input.named("color_space", "Display P3", "expected one of sRGB")),
        ((image, target), {"color_space": "Linear Rec.709"},
         bad_input.named("color_space", "Linear Rec.709", "expected one of sRGB")),
        ((image, tmp_path / "out.jpg"), {}, r"filepath=.*out\.jpg.*: expected a path ending in \.png"),
        ((image, tmp_path / "missing" / "out.png"), {}, "filepath=.*the folder .* does not exist"),
        ((image, ""), {}, "filepath='': expected the path of a .png file"),
        ((image, None), {}, "filepath=None: expected the path of a .png file"),
        ((own_image, own), {}, "is the image's own file"),
        ((str(own), str(own)), {}, "is the image's own file"),
        ((42, target), {}, "image=42: expected a bpy.types.Image or the path of an image file"),
        ((str(tmp_path / "nothing.png"), target), {}, "image=.*nothing.png.*: no such image file"),
    ]
    not_an_image = tmp_path / "text.png"
    not_an_image.write_text("not an image")
    cases.append(((str(not_an_image), target), {}, "image=.*text.png.*: cannot load it as an image"))
    for args, keywords, message in cases:
        with pytest.raises(ValueError, match=message):
            api.chromaticity_diagram(*args, **keywords)
        assert not target.exists() and not (tmp_path / "out.jpg").exists()
    assert sorted(i.name for i in bpy.data.images) == images_before
    assert helpers.load_pixels(own)[0, 0, 2] == 1.0  # not overwritten


def test_unsupported_image_colour_space(api, scene, tmp_path):
    image = new_image("P3", pure(0))
    image.colorspace_settings.name = "Display P3"
    with pytest.raises(ValueError, match="image='P3' has colour space 'Display P3': expected one of sRGB"):
        api.chromaticity_diagram(image, tmp_path / "p3.png")
    assert not (tmp_path / "p3.png").exists()


def test_image_without_pixels(api, scene, tmp_path):
    missing = bpy.data.images.new("Missing", 4, 4)
    missing.source = "FILE"
    missing.filepath = str(tmp_path / "gone.png")
    with pytest.raises(ValueError, match="image='Missing' has no pixels"):
        api.chromaticity_diagram(missing, tmp_path / "gone_diagram.png")
    assert not (tmp_path / "gone_diagram.png").exists()


def test_default_path_is_next_to_the_image(scene, tmp_path):
    setup = extension_module("addon.scene.chromaticity")
    source = saved_png(new_image("Photo", pure(0)), tmp_path / "photo.png")
    image = bpy.data.images.load(str(source))
    assert setup.default_path(image) == str(tmp_path / "photo_chromaticity.png")
    generated = bpy.data.images.new("Generated pic", 2, 2)
    assert setup.default_path(generated) == os.path.join(bpy.app.tempdir, "Generated_pic_chromaticity.png")


# -- Operators ------------------------------------------------------------------------------------
def test_illuminant_enum_lists_colour_science_illuminants():
    assert operators.ILLUMINANTS == spectral.illuminant_names()


def test_light_operator(registered, light):
    bpy.ops.shading_lab.light_color_from_spectrum(source="TEMPERATURE", temperature=4000.0, scale="MAX")
    np.testing.assert_allclose(tuple(light.data.color), spectral.light_color(temperature=4000.0),
                               atol=TOLERANCE_FLOAT32)
    bpy.ops.shading_lab.light_color_from_spectrum(source="ILLUMINANT", illuminant="ISO 7589 Studio Tungsten")
    np.testing.assert_allclose(tuple(light.data.color),
                               spectral.light_color(illuminant="ISO 7589 Studio Tungsten"), atol=TOLERANCE_FLOAT32)


def test_light_operator_reports_errors_and_changes_nothing(registered, light, tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("400,1\n500,-1\n")
    before = light_state(light)
    with pytest.raises(RuntimeError, match="CSV File .*must be >= 0"):  # the API says spd_csv=: the UI its label
        bpy.ops.shading_lab.light_color_from_spectrum(source="CSV", filepath=str(path))
    with pytest.raises(RuntimeError, match="CSV File '': expected the path of a CSV file"):
        bpy.ops.shading_lab.light_color_from_spectrum(source="CSV", filepath="")
    assert light_state(light) == before


def test_light_operator_polls_for_an_editable_light(registered, scene, light):
    assert bpy.ops.shading_lab.light_color_from_spectrum.poll()
    bpy.context.view_layer.objects.active = helpers.add_plane(scene)
    assert not bpy.ops.shading_lab.light_color_from_spectrum.poll()


def image_editor(context):
    window = context.window_manager.windows[0]
    area = max(window.screen.areas, key=lambda a: a.width * a.height)
    return window, area


def test_chromaticity_operator_in_the_image_editor(registered, scene, tmp_path):
    source = saved_png(new_image("Photo", pure(0)), tmp_path / "photo.png")
    image = bpy.data.images.load(str(source))
    window, area = image_editor(bpy.context)
    old_type = area.type
    area.type = "IMAGE_EDITOR"
    try:
        space = area.spaces.active
        region = next(r for r in area.regions if r.type == "WINDOW")
        with bpy.context.temp_override(window=window, area=area, region=region, space_data=space):
            space.image = None
            assert not bpy.ops.shading_lab.chromaticity_diagram.poll()
            space.image = image
            assert bpy.ops.shading_lab.chromaticity_diagram.poll()
            assert bpy.ops.shading_lab.chromaticity_diagram() == {"FINISHED"}
            written = tmp_path / "photo_chromaticity.png"
            assert written.is_file()
            assert os.path.normpath(bpy.path.abspath(space.image.filepath)) == str(written)
            chosen = tmp_path / "chosen.png"
            assert bpy.ops.shading_lab.chromaticity_diagram(filepath=str(chosen)) == {"FINISHED"}
            assert chosen.is_file()
            with pytest.raises(RuntimeError, match="expected a path ending in .png"):
                bpy.ops.shading_lab.chromaticity_diagram(filepath=str(tmp_path / "x.tif"))
    finally:
        area.type = old_type
    pixels = helpers.load_pixels(written)
    assert tuple(codes(pixels[PIXEL_RED])) == tuple(codes(COLORS["points"]))


def test_chromaticity_operator_polls_for_an_image_editor(registered, scene):
    assert not bpy.ops.shading_lab.chromaticity_diagram.poll()


# -- the dialog's preview and Blender's own Temperature -------------------------------------------
DOCUMENTED_COLORS = {("TEMPERATURE", 4000.0): (1.0, 0.6536, 0.3773), ("ILLUMINANT", "A"): (1.0, 0.4478, 0.1265)}
"""light_color's documented values (its docstring's examples, 4 decimals)."""
DOCUMENTED_ROUNDING = 5e-5
"""Half the last decimal of the documented values."""


def test_the_dialog_previews_the_color_its_fields_give(registered, light):
    bpy.ops.shading_lab.light_color_from_spectrum(source="TEMPERATURE", temperature=4000.0)
    fields = bpy.context.window_manager.operator_properties_last(operators.SHADING_LAB_OT_light_color_from_spectrum
                                                                 .bl_idname)
    fields.source, fields.temperature = "TEMPERATURE", 4000.0  # a script's call does not set the last fields
    np.testing.assert_allclose(tuple(fields.preview), tuple(light.data.color), atol=TOLERANCE_FLOAT32)
    for (source, value), documented in DOCUMENTED_COLORS.items():
        fields.source = source
        setattr(fields, source.lower(), value)
        np.testing.assert_allclose(tuple(fields.preview), documented, atol=DOCUMENTED_ROUNDING)
    fields.source, fields.filepath = "CSV", ""
    assert tuple(fields.preview) == (0.0, 0.0, 0.0)
    log = dialog_lines(fields)
    assert log[0] == ("CSV File '': expected the path of a CSV file", "ERROR")
    assert " ".join(text for text, _icon in log[1:]) == operators.TEMPERATURE_NOTE


def dialog_lines(fields):
    """The labels the dialog draws for these fields (text, icon)."""
    lines = []
    layout = types.SimpleNamespace(prop=lambda *_args, **_keywords: None, box=lambda: layout,
                                   column=lambda **_keywords: layout,
                                   label=lambda text, icon="NONE": lines.append((text, icon)))
    dialog = operators.SHADING_LAB_OT_light_color_from_spectrum
    dialog.draw(types.SimpleNamespace(
        layout=layout, properties=fields, FIELDS=dialog.FIELDS, AFTER=dialog.AFTER,
        **{name: getattr(fields, name) for name in ("source", "illuminant", "temperature", "filepath", "scale")}),
        bpy.context)
    return [(text, icon) for text, icon in lines]


TEMPERATURE_TINT = (1.0, 0.5, 0.25)
RENDER_TOLERANCE = 1e-6
"""Relative: Cycles renders in float32 (measured on 4.5.17 and 5.0.1: the ratios differ from the
product by 1.1e-7, a float32 rounding)."""


def test_blenders_temperature_multiplies_the_light_color(scene):
    """What the dialog's note says: with Temperature on, a Cycles render of a Diffuse surface lit
    by a light is Color x temperature_color, channel by channel (4.5, 5.0, 5.2)."""
    helpers.exact_cycles(scene, 8, 8)
    helpers.add_camera(scene)
    material, tree = helpers.new_material("White Diffuse", empty=False)
    tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    helpers.add_plane(scene, material)
    sun = helpers.add_light(scene, "SUN", color=(1.0, 1.0, 1.0))
    untinted, _ = helpers.render(scene, "temperature-off")
    sun.data.color = TEMPERATURE_TINT
    sun.data.use_temperature = True
    sun.data.temperature = 3000.0
    tinted, _ = helpers.render(scene, "temperature-on")
    expected = np.array(TEMPERATURE_TINT) * np.array(sun.data.temperature_color)
    ratio = tinted[..., :3].reshape(-1, 3) / untinted[..., :3].reshape(-1, 3)
    np.testing.assert_allclose(ratio, np.broadcast_to(expected, ratio.shape), rtol=RENDER_TOLERANCE)
