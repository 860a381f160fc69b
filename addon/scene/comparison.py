"""The colour-vision comparison sheet: one render of the scene per deficiency, side by side
with labels (the lecture's "Normal vision / Deuteranopia / Tritanopia" figure)."""

import contextlib
import os
import tempfile

import bpy

from . import color_pass
from ..maths import checks, cvd, png_io, sheet
from ..params import color_pass as pass_params

def label(deficiency, severity, method) -> list:
    """The lines under one panel, e.g. ['DEUTERANOMALY 0.5', 'MACHADO2009']."""
    if deficiency is None:
        return ["Normal vision"]
    name = (pass_params.item_label("deficiency", deficiency) if severity == 1.0
            else f"{pass_params.ANOMALY_LABELS[deficiency]} {severity:g}")
    return [name, cvd.resolve_method(deficiency, severity, method)]


def check(deficiencies, severity, method, filepath):
    if isinstance(deficiencies, str) or not deficiencies:
        raise ValueError(f"deficiencies={deficiencies!r}: expected a non-empty sequence of None and "
                         f"{', '.join(cvd.DEFICIENCIES)}")
    severity = checks.real(severity, "severity", 0.0, 1.0)
    method = checks.choice(method, "method", cvd.METHODS)
    for index, deficiency in enumerate(deficiencies):
        if deficiency is not None:
            checks.choice(deficiency, f"deficiencies[{index}]", cvd.DEFICIENCIES)
            cvd.resolve_method(deficiency, severity, method)
    if not isinstance(filepath, (str, os.PathLike)) or not os.fspath(filepath).lower().endswith(".png"):
        raise ValueError(f"filepath={filepath!r}: expected a path ending in .png")
    folder = os.path.dirname(os.path.abspath(bpy.path.abspath(os.fspath(filepath))))
    if not os.path.isdir(folder):
        raise ValueError(f"filepath={filepath!r}: the folder {folder!r} does not exist")
    return list(deficiencies), severity, method


@contextlib.contextmanager
def _render_settings_kept(scene):
    """Render to 8-bit RGB PNGs inside, then put the output settings back."""
    render, image = scene.render, scene.render.image_settings
    kept = (render.filepath, render.use_file_extension, image.file_format, image.color_mode, image.color_depth)
    try:
        image.file_format, image.color_mode, image.color_depth = "PNG", "RGB", "8"
        render.use_file_extension = True
        yield
    finally:
        render.filepath, render.use_file_extension = kept[:2]
        image.file_format, image.color_mode, image.color_depth = kept[2:]


def cvd_sheet(scene, filepath, deficiencies, severity, method) -> str:
    checks.editable(scene, "scene")
    deficiencies, severity, method = check(deficiencies, severity, method, filepath)
    before = color_pass.state(scene)
    base = dict(color_pass.DEFAULTS, **(before["settings"] if before else {}))
    tiles, labels = [], []
    with tempfile.TemporaryDirectory(prefix="shading-lab-cvd-") as folder, _render_settings_kept(scene):
        try:
            for index, deficiency in enumerate(deficiencies):
                simulated = dict(base, deficiency=deficiency, severity=severity, method=method, daltonize=False)
                color_pass.apply(scene, simulated)
                scene.render.filepath = os.path.join(folder, f"panel-{index}.png")
                bpy.ops.render.render(write_still=True, scene=scene.name)
                tiles.append(png_io.read_png(scene.render.filepath))
                labels.append(label(deficiency, severity, method))
        finally:
            if before:
                color_pass.apply(scene, before["settings"])
            else:
                color_pass.remove(scene)
    image, _cells = sheet.compose(tiles, labels, columns=len(tiles), scale=2 if tiles[0].shape[1] >= 240 else 1)
    path = os.path.abspath(bpy.path.abspath(os.fspath(filepath)))
    png_io.write_atomic(path, png_io.png_bytes(image))
    return path
