"""Material colours from reflectance spectra, the Blender side: set kd, ks or ka of a Blinn-Phong
material to the colour of a reflectance under an illuminant, and remember both spectra on the
material (addon/scene/spectral.py's record convention; the maths is addon/maths/reflectance.py).

Clipping: maths.reflectance.reflectance_color is exact and unclipped; a saturated reflectance
whose reflected light lies outside the Rec.709 gamut gets a negative component there. A colour
socket cannot hold a negative value (Blender clamps its default at 0) and the material keywords
refuse one, so the material gets that component clipped to 0, as a light's out-of-gamut
component is (maths.spectral.light_color). Components above 1 are kept: kd_c = rgb_c(R S) /
rgb_c(S) can exceed 1 where the light's channel is small, and kd * I is then still exact."""

import os

from . import lights, materials
from .spectral import absolute_path, remember, remembered, set_light_color, spectrum_record
from ..maths import checks
from ..maths import reflectance as reflectance_maths

TERMS = {"DIFFUSE": "diffuse", "SPECULAR": "specular", "AMBIENT": "ambient"}
"""term -> the blinn_phong_material keyword it sets (kd, ks, ka)."""


def source_label(source):
    """What the record keeps as a spectrum's source: a name, a temperature or a path; None for
    a pair (its values are the record's)."""
    if isinstance(source, os.PathLike):
        return os.fspath(source)
    return source if isinstance(source, (str, int, float)) else None


def material_color(material, *, reflectance, illuminant, term) -> tuple:
    """api.material_color_from_spectrum: every check first, then set the term's colour and
    remember the spectra under material[SPECTRUM_KEY][term]; returns the colour set."""
    materials.blinn_phong_node(material)
    term = checks.choice(term, "term", tuple(TERMS))
    reflectance = absolute_path(reflectance)
    surface = reflectance_maths.reflectance_spectrum(reflectance)
    return _set_color(material, term, {"source": source_label(reflectance)} | spectrum_record(*surface), illuminant)


def _set_color(material, term, reflectance_record, illuminant) -> tuple:
    surface = reflectance_record["wavelengths"], reflectance_record["values"]
    light = reflectance_maths.illuminant_source(illuminant)
    color = tuple(max(c, 0.0) for c in reflectance_maths.reflectance_color(surface, light))
    materials.update(material, {TERMS[term]: color})
    records = remembered(material) or {}
    records[term] = {"reflectance": reflectance_record,
                     "illuminant": {"source": source_label(illuminant)} | spectrum_record(*light)}
    remember(material, records)
    return color


def relight(scene, illuminant) -> None:
    """Light the scene with one illuminant (a key of colour.SDS_ILLUMINANTS or a temperature in
    kelvin): every light the scene renders gets that spectrum's colour (its remembered scale, else
    MAX), and every coefficient of the scene's materials set from a reflectance spectrum is
    re-evaluated under it (the reflectance and its source kept). Linked data is left as it is."""
    reflectance_maths.illuminant_source(illuminant)  # every check before anything changes
    source = {"illuminant": illuminant} if isinstance(illuminant, str) else {"temperature": illuminant}
    for obj in lights.rendered_lights(scene):
        if obj.data.library is None:
            set_light_color(obj, **source, scale=(remembered(obj.data) or {}).get("scale", "MAX"))
    used = {slot.material for obj in scene.objects for slot in obj.material_slots if slot.material is not None}
    for material in sorted(used, key=lambda m: m.name_full):
        if material.library is None and materials.group_node(material) is not None:
            for term, record in (remembered(material) or {}).items():
                _set_color(material, term, record["reflectance"], illuminant)
