"""Spectral light colours, the Blender side: set a light's colour from a spectrum
(the maths is addon/maths/spectral.py and spectra.py)."""

import bpy

from . import lights
from ..maths import spectral


def set_light_color(light_object, *, illuminant=None, temperature=None, spd_csv=None,
                    scale="MAX") -> tuple:
    """Compute the colour first (every check), then set light.data.color; with Blender's own
    temperature mode on the light (use_temperature, 4.x/5.x) the rendered colour would be
    color x temperature_color, so it is switched off."""
    data = lights.light_data(light_object)
    if isinstance(spd_csv, str) and spd_csv.startswith("//"):
        spd_csv = bpy.path.abspath(spd_csv)
    rgb = spectral.light_color(illuminant=illuminant, temperature=temperature, spd_csv=spd_csv, scale=scale)
    data.color = rgb
    if getattr(data, "use_temperature", False):
        data.use_temperature = False
    return rgb
