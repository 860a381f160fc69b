"""The CIE 1931 chromaticity diagram of an image, the Blender side: read an image's pixels
as linear RGB, draw the diagram (addon/maths/chromaticity_diagram.py) into a Blender image and save
it as a PNG."""

import os

import bpy
import numpy as np

from .. import compat
from ..maths import checks
from ..maths import chromaticity, chromaticity_labels

# Byte-image colour spaces and how their stored values (codes / 255) become linear Rec.709.
BYTE_TRANSFERS = {"sRGB": "SRGB", "Linear Rec.709": "LINEAR", "Linear": "LINEAR", "Non-Color": "LINEAR"}
# Scene-linear working spaces whose float pixels are linear Rec.709.
REC709_WORKING_SPACES = ("Linear Rec.709",)
SUFFIX = "_chromaticity.png"


def _transfer(image) -> str:
    """How the image's pixel values become linear Rec.709, or ValueError."""
    space = image.colorspace_settings.name
    if image.is_float or space == "Working Space":
        current = compat.working_space()
        if current not in REC709_WORKING_SPACES:
            raise ValueError(f"image={image.name!r}: its float pixels are in the working space {current!r}; "
                             f"expected one of {', '.join(REC709_WORKING_SPACES)} (color_space 'sRGB')")
        return "LINEAR"
    if space not in BYTE_TRANSFERS:
        raise ValueError(f"image={image.name!r} has colour space {space!r}: expected one of "
                         f"{', '.join(BYTE_TRANSFERS)} (or a float image)")
    return BYTE_TRANSFERS[space]


def image_linear_pixels(image):
    """(rgb, alpha): the image's pixels as linear Rec.709, shapes (n, 3) and (n,)."""
    width, height = image.size
    channels = image.channels
    if width * height == 0 or channels not in (3, 4) or len(image.pixels) != width * height * channels:
        raise ValueError(f"image={image.name!r} has no pixels to read (a missing file or a render result?)")
    transfer = _transfer(image)
    pixels = np.empty(width * height * channels, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    pixels = pixels.reshape(-1, channels).astype(np.float64)
    alpha = pixels[:, 3] if channels == 4 else None
    return chromaticity.linear_pixels(pixels, transfer), alpha


def _image_path(image):
    if not image.filepath or image.packed_file is not None or image.source not in {"FILE", "SEQUENCE", "MOVIE"}:
        return None
    return os.path.normpath(bpy.path.abspath(image.filepath, library=image.library))


def default_path(image) -> str:
    """Where the diagram of an image goes by default: next to its file as NAME_chromaticity.png;
    for an image without a file, next to the blend file, or in the temporary directory."""
    path = _image_path(image)
    if path:
        return os.path.splitext(path)[0] + SUFFIX
    folder = os.path.dirname(bpy.data.filepath) if bpy.data.filepath else bpy.app.tempdir
    return os.path.join(folder, bpy.path.clean_name(image.name) + SUFFIX)


def check_filepath(filepath, source=None) -> str:
    if not isinstance(filepath, (str, os.PathLike)) or not os.fspath(filepath):
        raise ValueError(f"filepath={filepath!r}: expected the path of a .png file to write")
    path = os.path.normpath(bpy.path.abspath(os.fspath(filepath)))
    if os.path.splitext(path)[1].lower() != ".png":
        raise ValueError(f"filepath={os.fspath(filepath)!r}: expected a path ending in .png")
    if not os.path.isdir(os.path.dirname(path) or "."):
        raise ValueError(f"filepath={os.fspath(filepath)!r}: the folder {os.path.dirname(path)!r} does not exist")
    if source is not None and os.path.exists(source) and os.path.exists(path) and os.path.samefile(path, source):
        raise ValueError(f"filepath={os.fspath(filepath)!r} is the image's own file: choose another path")
    return path


def write_png(canvas, path) -> None:
    """Save a display-encoded RGBA canvas (row 0 top) as an 8-bit PNG through a temporary
    Blender image, removed afterwards."""
    height, width = canvas.shape[:2]
    image = bpy.data.images.new("Shading Lab chromaticity", width, height, alpha=True, float_buffer=False)
    try:
        image.pixels.foreach_set(np.clip(canvas[::-1], 0.0, 1.0).astype(np.float32).ravel())
        image.filepath_raw = path
        image.file_format = "PNG"
        try:
            image.save()
        except RuntimeError as error:
            raise ValueError(f"filepath={path!r}: cannot write the file ({error})") from None
    finally:
        bpy.data.images.remove(image)


def write_diagram(image, filepath, *, color_space="sRGB") -> str:
    """Check everything, read the pixels, draw and write the diagram; return the path written."""
    color_space = checks.choice(color_space, "color_space", chromaticity.COLOR_SPACES)
    if isinstance(image, bpy.types.Image):
        path = check_filepath(filepath, _image_path(image))
        rgb, alpha = image_linear_pixels(image)
    elif isinstance(image, (str, os.PathLike)) and os.fspath(image):
        source = os.path.normpath(bpy.path.abspath(os.fspath(image)))
        if not os.path.isfile(source):
            raise ValueError(f"image={os.fspath(image)!r}: no such image file")
        path = check_filepath(filepath, source)
        try:
            loaded = bpy.data.images.load(source, check_existing=False)
        except RuntimeError as error:
            raise ValueError(f"image={os.fspath(image)!r}: cannot load it as an image ({error})") from None
        try:
            if loaded.size[0] * loaded.size[1] == 0:
                raise ValueError(f"image={os.fspath(image)!r}: cannot load it as an image")
            rgb, alpha = image_linear_pixels(loaded)
        finally:
            bpy.data.images.remove(loaded)
    else:
        raise ValueError(f"image={image!r}: expected a bpy.types.Image or the path of an image file")
    write_png(chromaticity_labels.labelled_diagram(rgb, alpha, color_space=color_space), path)
    return path
