"""Spectral light colours, the Blender side: set a light's colour from a spectrum and remember
the spectrum on the light (the maths is addon/maths/spectral.py and spectra.py). The record
convention (:data:`SPECTRUM_KEY`) is shared with materials (addon/scene/reflectance.py)."""

import json
import os

import bpy
import numpy as np

from . import lights
from ..maths import spectral

SPECTRUM_KEY = "shading_lab_spectrum"
"""On a light datablock or a material: JSON of the spectra its colour came from, so that the
colour can be re-evaluated (a light: {"source": {"illuminant": "A"}, "scale": "MAX",
"wavelengths": [...], "values": [...]}; a material: addon/scene/reflectance.py)."""


def absolute_path(path):
    """A Blender-relative path ("//spectrum.csv") made absolute; anything else as it is."""
    if isinstance(path, str) and path.startswith("//"):
        return bpy.path.abspath(path)
    return path


def spectrum_record(wavelengths, values) -> dict:
    """A spectrum as JSON can hold it."""
    return {"wavelengths": np.asarray(wavelengths, dtype=float).tolist(),
            "values": np.asarray(values, dtype=float).tolist()}


def remember(datablock, record: dict) -> None:
    datablock[SPECTRUM_KEY] = json.dumps(record)


def remembered(datablock):
    """The spectrum record on a light datablock or material, or None."""
    text = datablock.get(SPECTRUM_KEY)
    return json.loads(text) if text else None


def set_light_color(light_object, *, illuminant=None, temperature=None, spd_csv=None,
                    scale="MAX") -> tuple:
    """Compute the colour first (every check), then set light.data.color and remember the
    spectrum; with Blender's own temperature mode on the light (use_temperature, 4.x/5.x)
    the rendered colour would be color x temperature_color, so it is switched off."""
    data = lights.light_data(light_object)
    spd_csv = absolute_path(spd_csv)
    rgb = spectral.light_color(illuminant=illuminant, temperature=temperature, spd_csv=spd_csv, scale=scale)
    wavelengths, values, _ = spectral.light_source(illuminant=illuminant, temperature=temperature, spd_csv=spd_csv)
    source = {key: value for key, value in (("illuminant", illuminant), ("temperature", temperature),
                                            ("spd_csv", spd_csv and os.fspath(spd_csv))) if value is not None}
    data.color = rgb
    if getattr(data, "use_temperature", False):
        data.use_temperature = False
    remember(data, {"source": source, "scale": scale} | spectrum_record(wavelengths, values))
    return rgb
