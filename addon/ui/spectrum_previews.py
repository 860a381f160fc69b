"""The reflectance pictures the material panel shows: icons of a preview collection
(bpy.utils.previews), drawn with numpy by addon/maths/spectrum_plot.py. They are not datablocks,
so showing them adds nothing to the file and needs no undo; a picture is redrawn only when its
spectrum or colour changes."""

import bpy.utils.previews
import numpy as np

from ..maths import spectrum_plot

_collection = None
_drawn = {}  # preview name -> what it shows (spectrum and fill)


def icon_id(name: str, wavelengths, values, fill) -> int:
    """The icon of the picture of a reflectance with the area under it in ``fill`` (linear RGB)."""
    shown = (tuple(wavelengths), tuple(values), tuple(round(c, 6) for c in fill))
    preview = _collection.get(name) or _collection.new(name)
    if _drawn.get(name) != shown:
        canvas = spectrum_plot.labelled_spectrum_plot(wavelengths, values, fill)
        height, width = canvas.shape[:2]
        preview.image_size = (width, height)
        preview.image_pixels_float = canvas[::-1].astype(np.float32).ravel()  # rows from the bottom
        _drawn[name] = shown
    return preview.icon_id


def register():
    global _collection
    _collection = bpy.utils.previews.new()


def unregister():
    global _collection
    bpy.utils.previews.remove(_collection)
    _collection = None
    _drawn.clear()
