"""The legibility check of a scene (issue #14): one render with the user's engine (Cycles or
EEVEE) and view transform, each material's (or object's) visible pixels from a render pass made
for it (scene/region_passes.py: Cycles' index pass, EEVEE's Cryptomatte), and the verdicts of
addon/maths/legibility.py on the regions' colours.

The render is saved once, as an uncompressed 32-bit multilayer EXR: its Combined pass in
scene-linear light and the region pass. Each region's colour is the per-channel median of its
scene-linear pixels (addon/maths/regions.py), then shown through the scene's view transform on
the sRGB display (scene/display_colors.py: the few colours saved like the render, decoded to
display-linear values); the figure, when asked for, is the whole render saved that way. The
compositor is off for that render (the colour pass would show simulated colours, and another
compositor would move pixels away from the region pass). Every setting changed for it (pass
indices and passes, compositing, dithering, output format) is put back exactly, whatever
happens.
"""

import contextlib
import json
import os
import tempfile

import bpy
import numpy as np

from .. import compat
from . import comparison, display_colors, region_passes
from . import legibility_fixes as fix_targets
from ..maths import checks, exr_io, legibility, legibility_figure, legibility_fixes, png_io, regions

BY = ("MATERIAL", "OBJECT")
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
    if scene.render.engine not in region_passes.PASSES:
        raise ValueError(f"scene.render.engine={scene.render.engine!r}: the legibility check finds regions "
                         f"from Cycles' index passes or EEVEE's Cryptomatte; render with "
                         f"{' or '.join(map(repr, region_passes.PASSES))}")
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


COMBINED = ("Combined.R", "Combined.G", "Combined.B")


def _render(scene, view_layer, by, ids, figure):
    """The render and its regions, a generator of report_steps (it yields the "REGIONS" step
    after the render; closing it there puts the settings back); returns (the regions of regions.region_statistics with display-linear colours, the label map,
    the display-linear render for a figure or None); maps and image row 0 at the top."""
    render = scene.render
    region_pass = region_passes.PASSES[render.engine](view_layer, by, ids)
    kept = region_pass.settings() + [(render, "use_compositing"), (render, "dither_intensity")]
    kept += [(render.image_settings, name) for name in IMAGE_SETTINGS]
    with _kept(kept), tempfile.TemporaryDirectory(prefix="shading-lab-legibility-") as folder:
        region_pass.enable()
        render.use_compositing, render.dither_intensity = False, 0.0
        bpy.ops.render.render(write_still=False, scene=scene.name, layer=view_layer.name)
        yield "REGIONS", STEP_START["REGIONS"], STEP_LABELS["REGIONS"]
        result = bpy.data.images["Render Result"]
        path = os.path.join(folder, "render.exr")
        compat.set_multilayer_exr_output(render.image_settings)
        render.image_settings.color_depth, render.image_settings.exr_codec = "32", "NONE"
        result.save_render(path, scene=scene)
        combined = [f"{view_layer.name}.{name}" for name in COMBINED]
        channels = exr_io.read_exr(path, combined + region_pass.channels())
        linear = np.stack([channels[name] for name in combined], axis=-1)
        labels = region_pass.labels(channels, path)
        found = regions.region_statistics(linear, labels, {label: datablock.name
                                                           for label, datablock in enumerate(ids, start=1)})
        seen = [region for region in found if region["color"] is not None]
        colors = display_colors.display_linear_colors(scene, [region["color"] for region in seen],
                                                      os.path.join(folder, "colors.png"))
        for region, color in zip(seen, colors.tolist()):
            region["color"] = color
        image = None if figure is None else display_colors.saved_display_linear(
            result, scene, os.path.join(folder, "render.png"))
    view_layer.update()  # the evaluated view layer, too, as the settings were put back
    return found, labels, image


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
    found, labels, image = yield from _render(scene, view_layer, by, ids, figure)
    yield "PAIRS", STEP_START["PAIRS"], STEP_LABELS["PAIRS"]
    result = legibility.legibility_report(found, deficiencies=deficiencies, severity=severity, method=method,
                                          min_pixels=min_pixels, distinct_at=distinct_at,
                                          confusable_below=confusable_below)
    result["settings"].update(by=by, engine=scene.render.engine, view_layer=view_layer.name,
                              view_transform=scene.view_settings.view_transform,
                              look=scene.view_settings.look, resolution=[labels.shape[1], labels.shape[0]],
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
