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


def _set_color(material, term, reflectance_record, illuminant, label=None) -> tuple:
    """Set the term from the reflectance under illuminant; label: the illuminant's source to
    remember (default: source_label(illuminant))."""
    surface = reflectance_record["wavelengths"], reflectance_record["values"]
    light = reflectance_maths.illuminant_source(illuminant)
    color = tuple(max(c, 0.0) for c in reflectance_maths.reflectance_color(surface, light))
    materials.update(material, {TERMS[term]: color})
    records = remembered(material) or {}
    records[term] = {"reflectance": reflectance_record,
                     "illuminant": {"source": source_label(illuminant) if label is None else label}
                     | spectrum_record(*light)}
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
    for material, records in spectral_materials(scene):
        for term, record in records.items():
            _set_color(material, term, record["reflectance"], illuminant)


def spectral_materials(scene) -> list:
    """(material, its records) of each local Blinn-Phong material the scene's objects use that
    has a coefficient set from a reflectance spectrum, by name."""
    used = {slot.material for obj in scene.objects for slot in obj.material_slots if slot.material is not None}
    return [(material, remembered(material)) for material in sorted(used, key=lambda m: m.name_full)
            if material.library is None and materials.group_node(material) is not None and remembered(material)]


def spectral_lights(scene) -> list:
    """(light object, its record) of each light the scene renders (not hidden from renders)
    whose colour came from a spectrum, by name."""
    return [(obj, remembered(obj.data)) for obj in lights.rendered_lights(scene)
            if not obj.hide_render and remembered(obj.data)]


def scene_light_spectrum(scene) -> dict:
    """The spectrum record the scene's spectral lights share; ValueError naming the scene if it
    has none, or several (a coefficient kd can make kd * I exact under one spectrum only)."""
    found = spectral_lights(scene)
    if not found:
        raise ValueError(f"scene={scene.name!r}: no light it renders has a color from a spectrum "
                         "(light_color_from_spectrum)")
    if len({(tuple(r["wavelengths"]), tuple(r["values"])) for _obj, r in found}) > 1:
        names = ", ".join(f"{obj.name!r} ({light_source_label(r)})" for obj, r in found)
        raise ValueError(f"scene={scene.name!r}: its lights {names} have different spectra; a color from a "
                         "reflectance is exact under one spectrum only")
    return found[0][1]


def light_source_label(light_record):
    """A light record's source as a material record keeps it: the illuminant's name, the
    temperature or the CSV file's path."""
    return next(iter(light_record["source"].values()))


def is_under(material_record, light_record) -> bool:
    """Whether a coefficient's record was evaluated under the light's spectrum."""
    illuminant = material_record["illuminant"]
    return (illuminant["wavelengths"], illuminant["values"]) == (light_record["wavelengths"], light_record["values"])


def relight_under_scene_light(scene) -> list:
    """api.relight_from_scene_light: every check first (scene_light_spectrum, and at least one
    coefficient from a reflectance), then re-evaluate each under the lights' spectrum; returns
    [(material, term, colour set)]."""
    light = scene_light_spectrum(scene)
    found = spectral_materials(scene)
    if not found:
        raise ValueError(f"scene={scene.name!r}: none of its Blinn-Phong materials has a color from a "
                         "reflectance spectrum (material_color_from_spectrum)")
    spectrum, label = (light["wavelengths"], light["values"]), light_source_label(light)
    return [(material, term, _set_color(material, term, record["reflectance"], spectrum, label))
            for material, records in found for term, record in records.items()]
