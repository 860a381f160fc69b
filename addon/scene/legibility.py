"""The legibility check of a scene (issue #14): one render with the user's engine and view
transform, each material's (or object's) visible pixels from Cycles' index pass made for it,
and the verdicts of addon/maths/legibility.py on the regions' colours.

The render's colours are display-linear: the Combined pass saved as a 16-bit PNG through the
scene's view transform (on the sRGB display), decoded with the piecewise sRGB curve; the
compositor is off for that render (the colour pass would show simulated colours, and another
compositor would move pixels away from the index pass). The index pass comes from the same
render, saved as an uncompressed multilayer EXR. Every setting changed for it (pass indices,
the view layer's index pass, compositing, dithering, output format) is put back
exactly, whatever happens.
"""

import contextlib
import functools
import json
import os
import tempfile

import bpy
import numpy as np

from .. import compat
from . import comparison
from . import legibility_fixes as fix_targets
from ..maths import checks, exr_io, legibility, legibility_figure, legibility_fixes, png_io, regions, srgb

BY = ("MATERIAL", "OBJECT")
PNG_MAX_CODE = 65535
IMAGE_SETTINGS = ("media_type", "file_format", "color_mode", "color_depth", "compression", "exr_codec")
"""The output settings the check changes, in the order they are put back (5.x's media_type
first: setting it changes file_format)."""


def _visible_objects(scene, view_layer):
    return [obj for obj in scene.objects
            if obj.type in {"MESH", "CURVE", "SURFACE", "META", "FONT"}
            and not obj.hide_render and obj.visible_get(view_layer=view_layer)]


def _region_ids(scene, view_layer, by):
    """The datablocks whose pixels are regions, in a stable order (materials by first use)."""
    objects = _visible_objects(scene, view_layer)
    if by == "OBJECT":
        return objects
    materials = []
    for obj in objects:
        for slot in obj.material_slots:
            if slot.material is not None and slot.material not in materials:
                materials.append(slot.material)
    return materials


def check(scene, deficiencies, severity, method, by, min_pixels, distinct_at, confusable_below, filepath, figure,
          fixes):
    """Check every argument before anything is changed; ValueError names the first at fault."""
    checks.editable(scene, "scene")
    if scene.camera is None:
        raise ValueError(f"scene={scene.name!r}: the scene has no camera to render with")
    if scene.render.engine != "CYCLES":
        raise ValueError(f"scene.render.engine={scene.render.engine!r}: the legibility check finds regions "
                         "from Cycles' index passes; render with 'CYCLES'")
    if scene.display_settings.display_device != "sRGB":
        raise ValueError(f"scene.display_settings.display_device={scene.display_settings.display_device!r}: "
                         "the check decodes display-linear values of the 'sRGB' display only")
    checks.choice(by, "by", BY)
    checks.flag(fixes, "fixes")
    distinct_at = checks.real(distinct_at, "distinct_at", 0.0)
    checks.real(confusable_below, "threshold", 0.0, distinct_at)  # the API's name for it
    # The maths checks every other setting the same way on no regions, before the render.
    legibility.legibility_report([], deficiencies=deficiencies, severity=severity, method=method,
                                 min_pixels=min_pixels, distinct_at=distinct_at,
                                 confusable_below=confusable_below)
    for name, path, extension in (("filepath", filepath, ".json"), ("figure", figure, ".png")):
        if path is None:
            continue
        if not isinstance(path, (str, os.PathLike)) or not os.fspath(path).lower().endswith(extension):
            raise ValueError(f"{name}={path!r}: expected None or a path ending in {extension}")
        folder = os.path.dirname(_absolute(path))
        if not os.path.isdir(folder):
            raise ValueError(f"{name}={path!r}: the folder {folder!r} does not exist")


def _absolute(path) -> str:
    return os.path.abspath(bpy.path.abspath(os.fspath(path)))


@contextlib.contextmanager
def _kept(items):
    """Put back each (owner, attribute) as it was, in the given order, whatever happens."""
    kept = [(owner, name, getattr(owner, name)) for owner, name in items if hasattr(owner, name)]
    try:
        yield
    finally:
        for owner, name, value in kept:
            if getattr(owner, name) != value:
                setattr(owner, name, value)


def _save_render(scene, path, set_output):
    image_settings = scene.render.image_settings
    set_output(image_settings)
    bpy.data.images["Render Result"].save_render(path, scene=scene)


def _display_linear_png(scene, path):
    def png16(image_settings):
        compat.set_still_image_output(image_settings)
        image_settings.file_format, image_settings.color_mode, image_settings.color_depth = "PNG", "RGB", "16"
        image_settings.compression = 0  # a file read once: saving fast matters, its size not

    _save_render(scene, path, png16)
    image = bpy.data.images.load(path, check_existing=False)
    try:
        image.colorspace_settings.name = "Non-Color"  # the stored codes, decoded below
        pixels = np.empty(image.size[0] * image.size[1] * image.channels, dtype=np.float32)
        image.pixels.foreach_get(pixels)
        channels = image.channels
        width, height = image.size
    finally:
        bpy.data.images.remove(image)
    codes = np.rint(pixels.reshape(height, width, channels)[::-1, :, :3] * PNG_MAX_CODE).astype(np.int64)
    return _decoded_codes()[codes]


@functools.cache
def _decoded_codes():
    """srgb_decode of every 16-bit code (one table lookup per pixel instead of a power)."""
    return srgb.srgb_decode(np.arange(PNG_MAX_CODE + 1) / PNG_MAX_CODE)


def _index_pass(scene, view_layer, by, path):
    def exr(image_settings):
        compat.set_multilayer_exr_output(image_settings)
        image_settings.color_depth, image_settings.exr_codec = "32", "NONE"

    _save_render(scene, path, exr)
    channels = exr_io.read_exr(path)
    return np.rint(channels[f"{view_layer.name}.{compat.INDEX_PASS_CHANNELS[by]}"]).astype(np.int64)


def _render(scene, view_layer, by, ids):
    use_pass = "use_pass_material_index" if by == "MATERIAL" else "use_pass_object_index"
    render = scene.render
    kept = [(view_layer, use_pass), (render, "use_compositing"), (render, "dither_intensity")]
    kept += [(render.image_settings, name) for name in IMAGE_SETTINGS]
    kept += [(datablock, "pass_index") for datablock in ids]
    with _kept(kept), tempfile.TemporaryDirectory(prefix="shading-lab-legibility-") as folder:
        setattr(view_layer, use_pass, True)
        render.use_compositing, render.dither_intensity = False, 0.0
        for label, datablock in enumerate(ids, start=1):
            datablock.pass_index = label
        bpy.ops.render.render(write_still=False, scene=scene.name, layer=view_layer.name)
        image = _display_linear_png(scene, os.path.join(folder, "combined.png"))
        labels = _index_pass(scene, view_layer, by, os.path.join(folder, "index.exr"))
    view_layer.update()  # the evaluated view layer, too, as the settings were put back
    return image, labels


def _view_layer(scene):
    layer = bpy.context.view_layer
    return layer if bpy.context.scene == scene and layer is not None else scene.view_layers[0]


STEPS = ("RENDER", "REGIONS", "PAIRS", "FIXES", "FILES")
"""The check's steps, in order, as report_steps yields them."""
STEP_LABELS = {"RENDER": "Rendering", "REGIONS": "Measuring regions", "PAIRS": "Comparing pairs",
               "FIXES": "Suggesting fixes", "FILES": "Writing files"}
STEP_START = {"RENDER": 0.0, "REGIONS": 0.6, "PAIRS": 0.65, "FIXES": 0.7, "FILES": 0.95}
"""The fraction of the check done when each step starts (the render takes most of it)."""


def report(scene, **settings) -> dict:
    """The check, start to end: report_steps' result (its keywords)."""
    return run(report_steps(scene, **settings))


def run(steps) -> dict:
    """Run the steps of report_steps to the end; return the report."""
    while True:
        try:
            next(steps)
        except StopIteration as done:
            return done.value


def report_steps(scene, *, deficiencies, severity, method, by, min_pixels, distinct_at, confusable_below,
                 filepath=None, figure=None, fixes=False):
    """The check as a generator, so that a caller can show its progress between steps: yields
    (step, done, text) before each step of STEPS ("FIXES" once per confusable pair), done the
    fraction of the check done (from 0, increasing), text the step in the UI's words
    ("Suggesting fixes 1/2"); returns the report. The first next() checks every argument
    (ValueError before anything changes)."""
    check(scene, deficiencies, severity, method, by, min_pixels, distinct_at, confusable_below, filepath, figure,
          fixes)
    yield "RENDER", STEP_START["RENDER"], STEP_LABELS["RENDER"]
    view_layer = _view_layer(scene)
    ids = _region_ids(scene, view_layer, by)
    image, labels = _render(scene, view_layer, by, ids)
    yield "REGIONS", STEP_START["REGIONS"], STEP_LABELS["REGIONS"]
    found = regions.region_statistics(image, labels, {label: datablock.name
                                                      for label, datablock in enumerate(ids, start=1)})
    yield "PAIRS", STEP_START["PAIRS"], STEP_LABELS["PAIRS"]
    result = legibility.legibility_report(found, deficiencies=deficiencies, severity=severity, method=method,
                                          min_pixels=min_pixels, distinct_at=distinct_at,
                                          confusable_below=confusable_below)
    result["settings"].update(by=by, engine=scene.render.engine, view_layer=view_layer.name,
                              view_transform=scene.view_settings.view_transform,
                              look=scene.view_settings.look, resolution=[image.shape[1], image.shape[0]],
                              colors="display-linear sRGB, the view transform's output on the sRGB display")
    if fixes:  # a search per confusable pair (about 0.3 s each): asked for
        count = sum(any(pair["confusable"].values()) for pair in result["pairs"])
        span = STEP_START["FILES"] - STEP_START["FIXES"]
        result["fixes"] = []
        suggestions = legibility_fixes.iter_fixes(result)
        for number in range(1, count + 1):
            yield "FIXES", STEP_START["FIXES"] + span * (number - 1) / count, f"{STEP_LABELS['FIXES']} {number}/{count}"
            result["fixes"].append(next(suggestions))
        fix_targets.add_targets(scene, result)
    yield "FILES", STEP_START["FILES"], STEP_LABELS["FILES"]
    if figure is not None:
        result["figure"] = write_figure(image, labels, result, _absolute(figure))
    if filepath is not None:
        write_json(result, _absolute(filepath))
    return result


def write_figure(image, labels, result, path) -> str:
    """The figure of legibility_figure (each panel labelled as the cvd sheet labels it)."""
    severity, method = result["settings"]["severity"], result["settings"]["method"]
    panel_labels = {legibility.NORMAL: comparison.label(None, severity, method)}
    panel_labels.update({deficiency: comparison.label(deficiency, severity, method)
                         for deficiency in result["settings"]["deficiencies"]})
    png_io.write_atomic(path, png_io.png_bytes(legibility_figure.figure(image, labels, result, panel_labels)))
    return path


def write_json(result: dict, path: str) -> None:
    """The report as indented JSON, written atomically."""
    png_io.write_atomic(path, (json.dumps(result, indent=2) + "\n").encode())
