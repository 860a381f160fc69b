"""Shading Lab's scripting API. Colours are scene-linear RGB triples; bad input raises
ValueError naming the parameter, its value and what is allowed, and changes nothing."""

import inspect

import bpy

from .scene import color_pass as color_pass_setup
from .scene import chromaticity as chromaticity_setup
from .scene import spectral as spectral_setup
from .scene import reflectance as reflectance_setup
from .scene import color_matching as color_matching_setup
from .scene import lecture, lights, materials, viewport
from .maths import checks
from .maths import legibility as legibility_maths
from .maths import metamers
from .maths import reflectance as reflectance_maths
from .params import color_pass as pass_params
from .params import material as material_params

__all__ = ["blinn_phong_material", "update_blinn_phong_material", "set_classic_light", "convert_material",
           "restore_material", "color_pass", "remove_color_pass", "cvd_sheet", "light_color_from_spectrum",
           "chromaticity_diagram", "lecture_scenes", "legibility_report", "legibility_report_steps",
           "apply_legibility_fix", "batch", "reflectance_color", "material_color_from_spectrum", "metamer",
           "metamerism_index", "color_matching_experiment", "update_color_matching", "match_colors",
           "relight_from_scene_light"]

_MATERIAL = material_params.DEFAULTS  # the defaults, as addon/params declares them
_PASS = pass_params.DEFAULTS


def blinn_phong_material(name="Blinn-Phong", *, scene=None, ambient=_MATERIAL["ambient"],
                         ambient_light=_MATERIAL["ambient_light"], diffuse=_MATERIAL["diffuse"],
                         specular=_MATERIAL["specular"], shininess=_MATERIAL["shininess"],
                         emission=_MATERIAL["emission"], units=_MATERIAL["units"],
                         specular_model=_MATERIAL["specular_model"], gate_specular=_MATERIAL["gate_specular"],
                         normalize=_MATERIAL["normalize"], shading_space=_MATERIAL["shading_space"],
                         viewer=_MATERIAL["viewer"], two_sided=_MATERIAL["two_sided"],
                         terms=_MATERIAL["terms"]) -> bpy.types.Material:
    """A new material shaded by ambient + Lambert + Blinn-Phong, lit by the lights of scene.

    L = ka Ia + sum_i [kd I_i max(0, n.l_i) + ks I_i max(0, n.h_i)^p], with ka = ambient,
    Ia = ambient_light, kd = diffuse, ks = specular, p = shininess; see the README for the
    switches. The material follows the scene's lights live (default scene: the context's).
    """
    if not isinstance(name, str) or not name:
        raise ValueError(f"name={name!r}: expected a non-empty string")
    scene = checks.editable(scene or bpy.context.scene, "scene")
    values = material_params.socket_values(
        ambient=ambient, ambient_light=ambient_light, diffuse=diffuse, specular=specular,
        shininess=shininess, emission=emission, units=units, specular_model=specular_model,
        gate_specular=gate_specular, normalize=normalize, shading_space=shading_space,
        viewer=viewer, two_sided=two_sided, terms=terms,
    )
    return materials.new_material(name, scene, values)


def update_blinn_phong_material(material, **keywords) -> None:
    """Change any of blinn_phong_material's keywords (except name and scene) on material."""
    materials.update(material, keywords)


def convert_material(material, *, scene=None, **keywords) -> list[str]:
    """Turn an existing material into a Blinn-Phong one (blinn_phong_material's keywords but
    name), keeping its nodes: they stay in its node tree, in a frame labelled "Original
    (Shading Lab)", with their Material Output inactive; restore_material switches back.

    The coefficients are carried from its Principled, Diffuse or Glossy BSDF or Emission (a
    link stays a link; the README's material section gives the mapping); keywords given here
    win. Returns what could not be carried, as Blender's UI names it (e.g. ["Alpha",
    "Transmission Weight"]; empty when everything was)."""
    if not isinstance(material, bpy.types.Material):
        raise ValueError(f"material={material!r}: expected a bpy.types.Material")
    checks.editable(material, "material")
    scene = checks.editable(scene or bpy.context.scene, "scene")
    not_carried = []
    materials.convert(material, scene, material_params.socket_values(**keywords), report=not_carried)
    return not_carried


def restore_material(material) -> None:
    """Put back the surface convert_material replaced, exactly (its nodes, links, locations,
    active output and render settings); the Blinn-Phong nodes it added are removed."""
    if not isinstance(material, bpy.types.Material):
        raise ValueError(f"material={material!r}: expected a bpy.types.Material")
    materials.restore(material)


def set_classic_light(light_object, *, intensity=1.0, constant=1.0, linear=0.0, quadratic=0.0) -> None:
    """Store the classic intensity I and attenuation 1 / (constant + linear d + quadratic d^2)
    on the light's datablock (shared by every object that uses that datablock)."""
    lights.set_classic_light(light_object, intensity=intensity, constant=constant, linear=linear,
                            quadratic=quadratic)


def color_pass(scene, *, encoding=_PASS["encoding"], gamma=_PASS["gamma"],
               difference_gain=_PASS["difference_gain"], storage_bits=_PASS["storage_bits"],
               storage_encoding=_PASS["storage_encoding"], compare=_PASS["compare"],
               deficiency=_PASS["deficiency"], severity=_PASS["severity"], method=_PASS["method"],
               split_labels=_PASS["split_labels"], daltonize=_PASS["daltonize"], show_in_viewport=None) -> None:
    """Add the colour pass to the scene's compositor, or update it in place.

    For each pixel's display-linear value x (the render as the scene's view transform shows
    it), the pass simulates a colour-vision deficiency (deficiency "PROTAN", "DEUTAN",
    "TRITAN" or "ACHROMAT" at severity 0..1, by method "AUTO", "VIENOT1999", "BRETTEL1997" or
    "MACHADO2009"; None: normal vision), stores the result with storage_bits bits (0: off) in
    storage_encoding "LINEAR" or "SRGB", and shows it with encoding "SRGB" (correct),
    "GAMMA" (x^(1/gamma)), "LINEAR" (not encoded), "DOUBLE" (encoded twice) or "DIFFERENCE"
    (|srgb(x) - x^(1/gamma)| * difference_gain). compare: None, or a split position in (0, 1)
    with the image as without the pass on its left, a thin divider at the split, and with
    split_labels=True the sides named at the bottom corners, clear of the 3D view's toolbar
    and navigation gizmo ("Normal Vision", "Deuteranopia, Viénot 1999"; False, the default:
    a clean image). daltonize=True shows the image corrected for the deficiency instead of
    simulated (Fidaner et al. 2005: x + M (x - S(x)), clipped; PROTAN, DEUTAN or TRITAN, at the
    same severity and method), at the same place in the chain; the split's right side is then
    "Daltonized for Deuteranopia, Viénot 1999". show_in_viewport: True turns on the viewport
    compositor of the 3D views showing the scene (so they show the pass live), False puts their
    own settings back, None leaves the views as they are (a new pass: not shown).
    """
    if show_in_viewport is not None and not isinstance(show_in_viewport, bool):
        raise ValueError(f"show_in_viewport={checks.describe(show_in_viewport)}: expected None, True or False")
    color_pass_setup.apply(scene, dict(
        encoding=encoding, gamma=gamma, difference_gain=difference_gain, storage_bits=storage_bits,
        storage_encoding=storage_encoding, compare=compare, deficiency=deficiency, severity=severity,
        method=method, split_labels=split_labels, daltonize=daltonize))
    if show_in_viewport is not None:
        (viewport.show if show_in_viewport else viewport.hide)(scene)


def cvd_sheet(scene, filepath, *, deficiencies=(None, "PROTAN", "DEUTAN", "TRITAN"), severity=1.0,
              method="AUTO") -> str:
    """Render the scene once per deficiency (None: normal vision) through the colour pass and
    write them side by side with labels as a PNG; return the path written. The scene's own
    colour pass (or none) is put back afterwards."""
    from .scene import comparison

    return comparison.cvd_sheet(scene, filepath, deficiencies, severity, method)


def remove_color_pass(scene) -> None:
    """Remove the colour pass and put the scene's compositor and view settings, and the 3D
    views' compositor settings, back exactly."""
    viewport.remove_pass(scene)


def lecture_scenes(names=None) -> list:
    """Add the lecture figures' scenes to the current file, each a scene named "Lecture NN:
    Title" with its camera, lights, Blinn-Phong materials (or colour pass) and a note of what it
    shows (the custom property "shading_lab_lecture_note"); return them in order. names: None
    (all) or a list of their keys ("ambient_without", "ambient_with", "term_ambient", ... as
    addon/scene/lecture.py's DEFINITIONS). Making a scene again replaces the one this function
    made before (it is marked), except the current scene, which is kept as it is; a scene of
    yours with the same name is never touched (the new one gets Blender's ".001" name)."""
    return lecture.make_scenes(lecture.check_keys(names), current=bpy.context.scene)

def legibility_report(scene, *, deficiencies=("PROTAN", "DEUTAN", "TRITAN"), severity=1.0, method="AUTO",
                      by="MATERIAL", min_pixels=legibility_maths.DEFAULT_MIN_PIXELS,
                      threshold=legibility_maths.CONFUSABLE_DELTA_E, distinct_at=legibility_maths.DISTINCT_DELTA_E,
                      filepath=None, figure=None, fixes=False) -> dict:
    """Render the scene once (Cycles or EEVEE, its own view transform, the compositor off) and say which
    pairs of its materials (by="MATERIAL") or objects (by="OBJECT") become confusable for a
    viewer with each deficiency (PROTAN, DEUTAN, TRITAN, ACHROMAT at severity 0..1, by method).

    Each region's pixels come from Cycles' index pass or EEVEE's Cryptomatte pass; its colour
    is the per-channel median of its scene-linear pixels shown through the view transform
    (display-linear sRGB); a region with fewer than min_pixels is "TOO_SMALL", one with none
    (hidden, or seen only in a mirror: the pass names the mirror) "HIDDEN", and both are left out of the
    pairs. For every other pair: CIEDE2000 ("delta_e") and the WCAG 2 contrast ratio
    ("contrast_ratio"), keyed "NORMAL" and by deficiency; a pair is confusable for a deficiency
    when its CIEDE2000 is at least distinct_at (default 10) in normal vision and below
    threshold (default 5) under the deficiency. fixes=True adds "fixes": for each confusable
    pair, the smallest change to one of its colours (display-linear RGB, lightness first) that
    makes it distinct for every deficiency, and where apply_legibility_fix would put it
    ("apply": the material, node, input and its values from and to; None, with
    "apply_refused" saying why, when it cannot). Returns the JSON-ready dict ("regions", "pairs",
    "confusable", "settings", "thresholds"; "figure", "fixes" when asked), also written to filepath (.json) if
    given; figure (.png): normal vision and each deficiency side by side, the regions of
    confusable pairs outlined in magenta and the worst pairs' numbers (their place in "pairs",
    from 1) on them. The scene's settings are put back exactly."""
    from .scene import legibility as legibility_check

    return legibility_check.run(legibility_report_steps(
        scene, deficiencies=deficiencies, severity=severity, method=method, by=by, min_pixels=min_pixels,
        threshold=threshold, distinct_at=distinct_at, filepath=filepath, figure=figure, fixes=fixes))


def legibility_report_steps(scene, **keywords):
    """legibility_report as a generator, for a progress display: yields (step, done, text)
    before each step ("RENDER", "REGIONS", "PAIRS", "FIXES" once per confusable pair, "FILES"),
    done the fraction of the check done (0 to 1, increasing) and text the step in the UI's
    words ("Suggesting fixes 1/2"); its return value (StopIteration.value) is the report.
    keywords: legibility_report's; the first next() checks them (ValueError, nothing changed)."""
    from .scene import legibility as legibility_check

    settings = inspect.signature(legibility_report).bind(scene, **keywords)  # TypeError as legibility_report's
    settings.apply_defaults()
    settings = dict(settings.arguments)
    settings["confusable_below"] = settings.pop("threshold")
    return legibility_check.report_steps(**settings)


def apply_legibility_fix(scene, report, pair=None) -> list:
    """Apply the suggested fix of one confusable pair of report (a legibility_report of scene
    made with fixes=True; pair: its two region names (a, b)), or every fix that can be applied
    (pair=None): set the colour input its "apply" names (a Blinn-Phong Diffuse, a Principled
    Base Color, an Emission or Diffuse Color) to its "to" value. Returns what was applied
    (dicts: "a", "b", "material", "node", "input", "from", "to", "reached"), also added to
    report["applied"]. ValueError, before anything changes, for a pair whose fix cannot be
    applied, is applied already, or whose input changed since the check. Check the scene again
    afterwards: the value is exact for flat or diffuse shading under the Standard view (README)."""
    from .scene import legibility_fixes as fix_targets

    return fix_targets.apply(scene, report, pair)


def batch(argv) -> int:
    """Run the batch command line (as `blender -c shading_lab ARGV...`, e.g. ["render", "--demo",
    "--out", DIR, "--vary", "shininess=8,64"]; ["--help"] documents it); return the exit code.
    Rendering opens files, so it runs only in a headless Blender."""
    from .batch import runner as batch_command

    return batch_command.main(argv)




def light_color_from_spectrum(light_object, *, illuminant=None, temperature=None, spd_csv=None,
                              scale="MAX") -> tuple[float, float, float]:
    """Set (and return) the light's colour as the linear Rec.709 colour of exactly one spectral
    source: illuminant, a key of colour.SDS_ILLUMINANTS ("A" incandescent, "D65", "FL2"...);
    temperature, a blackbody in kelvin (> 0); or spd_csv, a two-column CSV file (wavelength in
    nm, value). The spectrum is integrated against the CIE 1931 2-degree observer and converted
    without chromatic adaptation (the colour a D65 sRGB display shows for that light);
    out-of-gamut (negative) components are clipped to 0; then scale "MAX" makes the largest
    component 1, "Y" the luminance 1. Blender's own light temperature (use_temperature) is
    switched off. The colour is on the light's datablock, shared by its users, which also
    remembers the source and its spectrum (custom property "shading_lab_spectrum", JSON)."""
    return spectral_setup.set_light_color(light_object, illuminant=illuminant, temperature=temperature,
                                          spd_csv=spd_csv, scale=scale)


def chromaticity_diagram(image, filepath, *, color_space="sRGB") -> str:
    """Write the CIE 1931 xy chromaticity diagram (spectral locus, the colour space's gamut
    triangle and white point) with the chromaticities of the image's pixels on it, as a PNG
    at filepath (must end in .png; its folder must exist); return the path written. image: a
    bpy.types.Image or the path of an image file. 8-bit sRGB pixels are decoded, float pixels
    used as scene-linear Rec.709; black and fully transparent pixels have no chromaticity and
    are left out. Only color_space "sRGB" is supported. Nothing is added to bpy.data."""
    return chromaticity_setup.write_diagram(image, filepath, color_space=color_space)


def reflectance_color(reflectance, *, illuminant="D65") -> tuple[float, float, float]:
    """The linear Rec.709 kd that makes the Blinn-Phong product kd * I exact for that illuminant:
    the colour of the reflected light R(l) S(l) divided, channel by channel, by the colour of
    the light S(l) (CIE 1931 2-degree observer, no adaptation, as light_color_from_spectrum); a
    channel where the light's colour is 0 gives 0. Not clipped: a reflectance whose reflected
    light is outside the gamut gives components below 0 (or above 1). reflectance: a pair
    (wavelengths, values) of sequences (nm strictly increasing, values 0..1), the path of a
    two-column CSV file (wavelength nm, reflectance), or a dataset "<ColorChecker>/<patch>" of
    colour.SDS_COLOURCHECKERS, e.g. "ColorChecker N Ohta/dark skin". illuminant: a key of
    colour.SDS_ILLUMINANTS, a blackbody temperature in kelvin or a pair (wavelengths, values)."""
    return reflectance_maths.reflectance_color(spectral_setup.absolute_path(reflectance), illuminant)


def material_color_from_spectrum(material, *, reflectance, illuminant="D65", term="DIFFUSE") -> tuple:
    """Set (and return) kd (term "DIFFUSE"), ks ("SPECULAR") or ka ("AMBIENT") of a Blinn-Phong
    material to reflectance_color(reflectance, illuminant=illuminant), with negative
    (out-of-gamut) components clipped to 0 (a colour socket cannot hold them; above 1 is kept).
    The material remembers both spectra and their sources per term (custom property
    "shading_lab_spectrum", JSON), as a light from light_color_from_spectrum does."""
    return reflectance_setup.material_color(material, reflectance=reflectance, illuminant=illuminant, term=term)


def metamer(reflectance, *, illuminant="D65", method="BLACK", test="A") -> tuple:
    """A different reflectance with the same XYZ under illuminant: (wavelengths, values), numpy
    arrays (nm at 1 nm steps where the spectra share, values in [0, 1]). method "BLACK": the
    reflectance plus the metameric black that the test illuminant shows most (largest
    CIEDE2000 under test); "OTSU2018": colour-science's Otsu et al. 2018 recovery from XYZ
    (smooth; runs without SciPy), corrected to be exactly metameric. reflectance, illuminant
    and test as in reflectance_color."""
    return metamers.metamer(spectral_setup.absolute_path(reflectance), illuminant, method, test)


def metamerism_index(standard, sample, *, reference="D65", test="A") -> float:
    """The metamerism index of a pair of reflectances for a change of illuminant from reference
    to test: colour-science's XYZ_to_metamerism_index (ISO 18314-4, multiplicative correction,
    CIEDE2000) of their XYZ. standard, sample, reference and test as in reflectance_color."""
    return metamers.metamerism_index(spectral_setup.absolute_path(standard), spectral_setup.absolute_path(sample),
                                     reference, test)


def color_matching_experiment(test=550.0, *, name="Color Matching") -> bpy.types.Scene:
    """A new scene (named name, or Blender's "name.001" if taken) with the colour matching
    experiment: a disc split in two, seen by its camera, the test light on the left half and a
    mix of the CIE 1931 primaries (700, 546.1, 435.8 nm) on the right, the weights at 0, and a
    note (the Lecture panel shows it). test: a wavelength in nm (360 - 830; unit power there) or
    a spectrum (wavelengths, values). Each half shows its XYZ in linear Rec.709 (no adaptation,
    negative components clipped to 0), scaled so that the matched colour's largest component is
    1; a primary with a negative weight is added to the test half. The scene is not made the
    window's scene."""
    return color_matching_setup.make(test, name)


def update_color_matching(scene, *, test=None, weights=None) -> None:
    """Change a colour matching experiment's test light (as color_matching_experiment's test)
    and/or its weights (red, green, blue: the amounts of the primaries in CIE units, any finite
    reals; negative: that primary added to the test half); the disc and its labels follow."""
    color_matching_setup.update(scene, test=test, weights=weights)


def match_colors(scene) -> tuple[float, float, float]:
    """Set (and return) the weights (r, g, b) that match the experiment's test light, solved
    from the colour matching functions: the primaries' XYZ at these weights is the test
    light's XYZ, a negative weight being that primary added to the test half."""
    return color_matching_setup.match(scene)


def relight_from_scene_light(scene) -> list:
    """Re-evaluate every coefficient of the scene's Blinn-Phong materials that was set from a
    reflectance spectrum (material_color_from_spectrum) under the spectrum its lights remember
    (light_color_from_spectrum), as material_color_from_spectrum would with that spectrum as
    the illuminant; the materials then remember it. Only lights the scene renders count (not
    hidden from renders); lights without a spectrum are ignored; several lights must share
    one spectrum (a coefficient is exact under one spectrum only), else ValueError, as with no
    spectral light or no coefficient from a reflectance. Returns [(material, term, color)]."""
    checks.editable(scene, "scene")
    return reflectance_setup.relight_under_scene_light(scene)
