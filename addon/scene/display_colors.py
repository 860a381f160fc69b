"""Display-linear colours: what the scene's view transform (look, exposure, gamma, curves)
makes of scene-linear light on the sRGB display, decoded back to linear light. Blender applies
the transform when it saves an image with the render's colour management (save_render); the
image is saved as a 16-bit PNG and its codes decoded with the piecewise sRGB curve.

The caller keeps the scene's output settings and sets dithering to 0 (this module changes
the image settings to a 16-bit PNG).
"""

import functools

import bpy
import numpy as np

from .. import compat
from ..maths import srgb

PNG_MAX_CODE = 65535


def set_png16_output(image_settings):
    compat.set_still_image_output(image_settings)
    image_settings.file_format, image_settings.color_mode, image_settings.color_depth = "PNG", "RGB", "16"
    image_settings.compression = 0  # a file read once: saving fast matters, its size not


def saved_display_linear(image, scene, path) -> np.ndarray:
    """The image (the Render Result, or a scene-linear float image) as the scene's view
    transform shows it, display-linear, H x W x 3, row 0 at the top."""
    set_png16_output(scene.render.image_settings)
    image.save_render(path, scene=scene)
    loaded = bpy.data.images.load(path, check_existing=False)
    try:
        loaded.colorspace_settings.name = "Non-Color"  # the stored codes, decoded below
        pixels = np.empty(loaded.size[0] * loaded.size[1] * loaded.channels, dtype=np.float32)
        loaded.pixels.foreach_get(pixels)
        channels = loaded.channels
        width, height = loaded.size
    finally:
        bpy.data.images.remove(loaded)
    codes = np.rint(pixels.reshape(height, width, channels)[::-1, :, :3] * PNG_MAX_CODE).astype(np.int64)
    return _decoded_codes()[codes]


@functools.cache
def _decoded_codes():
    """srgb_decode of every 16-bit code (one table lookup per pixel instead of a power)."""
    return srgb.srgb_decode(np.arange(PNG_MAX_CODE + 1) / PNG_MAX_CODE)


def display_linear_colors(scene, colors, path) -> np.ndarray:
    """Scene-linear colours (N x 3, in the file's working space) as display-linear colours:
    one pixel each of a float image saved like the render."""
    colors = np.asarray(colors, dtype=np.float32).reshape(-1, 3)
    if not len(colors):
        return np.zeros((0, 3))
    image = bpy.data.images.new(".Shading Lab display colors", len(colors), 1, float_buffer=True, alpha=False)
    try:
        image.colorspace_settings.name = compat.working_space()
        pixels = np.ones((len(colors), 4), dtype=np.float32)
        pixels[:, :3] = colors
        image.pixels.foreach_set(pixels.reshape(-1))
        return saved_display_linear(image, scene, path)[0]
    finally:
        bpy.data.images.remove(image)
