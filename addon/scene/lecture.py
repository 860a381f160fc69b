"""The lecture's scenes, defined once: examples/lecture_figures.py renders its figures from
these definitions, and the Lecture Scenes command (api.lecture_scenes) builds them as named
scenes of the current file, each with its camera and a note of what it shows, for a lecturer
to open in class and change live.

A scene made here carries MARK (its definition's key) and NOTE; every datablock made for it
carries MARK too, so that making it again replaces only what this module made: a scene of the
same name that is not marked (the user's) is never touched, and the current scene is kept."""

import math
from dataclasses import dataclass, field
from typing import Callable

import bmesh
import bpy
import numpy as np

from . import color_pass, demo, lights
from .. import compat
from ..params import color_pass as pass_params

MARK = "shading_lab_lecture"
"""Custom property: the lecture definition's key, on the scene and on each datablock made for it."""
NOTE = "shading_lab_lecture_note"
"""Custom property of a lecture scene: what it shows (the 3D view's sidebar shows it)."""
PREFIX = "Lecture"

PANEL = (256, 256)
RAMP_SIZE = (352, 64)
MADE_TYPES = ("objects", "meshes", "materials", "lights", "cameras", "images", "node_groups")
"""The bpy.data collections a definition adds to (and a replacement removes unused marks from)."""


@dataclass(frozen=True)
class Definition:
    """One lecture scene: build(scene) fills a new scene with it (its objects, camera and
    render settings); passes are the colour-pass settings the figure shows it with, as
    [(panel label, api.color_pass keywords)], the lecture scene opening with passes[opening]."""

    key: str
    title: str
    label: str
    note: str
    build: Callable
    passes: tuple = field(default=())
    opening: int = 0


# -- building blocks ----------------------------------------------------------------------------
def configure(scene, size=PANEL, samples=8):
    """The figures' render settings: Cycles without denoising, the factory startup file's
    sampling pattern (a new scene's can differ), Standard view, no world."""
    scene.render.engine = "CYCLES"
    scene.cycles.sampling_pattern = compat.FACTORY_SAMPLING_PATTERN
    scene.cycles.samples = samples
    scene.cycles.use_denoising = False
    scene.render.resolution_x, scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.dither_intensity = 0.0
    scene.view_settings.view_transform = "Standard"
    scene.world = None


def camera(scene, location=(0.0, 0.0, 6.0), rotation=(0.0, 0.0, 0.0), ortho_scale=None, lens=50.0):
    data = bpy.data.cameras.new("Camera")
    if ortho_scale:
        data.type, data.ortho_scale = "ORTHO", ortho_scale
    else:
        data.lens = lens
    obj = bpy.data.objects.new("Camera", data)
    scene.collection.objects.link(obj)
    obj.location, obj.rotation_euler = location, rotation
    scene.camera = obj
    return obj


def sphere(scene, material, location=(0.0, 0.0, 0.0), radius=1.0):
    """Blender's UV sphere primitive (64 segments, 32 rings), smooth shaded."""
    return demo.mesh_object(scene, "Sphere", lambda bm: bmesh.ops.create_uvsphere(
        bm, u_segments=64, v_segments=32, radius=radius), material, location)


def plane(scene, material, size, location):
    """Blender's plane primitive of this size."""
    return demo.mesh_object(scene, "Plane", lambda bm: bmesh.ops.create_grid(
        bm, x_segments=1, y_segments=1, size=size / 2), material, location)


def light(scene, kind, location=(0.0, 0.0, 0.0), rotation=(0.0, 0.0, 0.0), color=(1.0, 1.0, 1.0), **settings):
    return demo.light(scene, kind, kind.title(), location, rotation, color, **settings)


def lecture_sphere(scene, **material):
    """The lecture's sphere, lit by a sun from the right (+X), seen head-on."""
    configure(scene)
    sphere(scene, demo.blinn_phong("Blinn-Phong", scene, **material))
    camera(scene, ortho_scale=2.4)
    light(scene, "SUN", rotation=(0.0, math.radians(80), 0.0))


def emission_material(name, color):
    material = bpy.data.materials.new(name)
    tree = compat.material_node_tree(material)
    tree.nodes.clear()
    emission = tree.nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = color
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(emission.outputs[0], output.inputs["Surface"])
    return material, tree, emission


# -- the scenes ---------------------------------------------------------------------------------
def coloured_lights(scene):
    configure(scene, (384, 256))
    sphere(scene, demo.blinn_phong("Blinn-Phong", scene, diffuse=(0.8, 0.8, 0.8), specular=(0.6, 0.6, 0.6)))
    camera(scene, ortho_scale=2.6)
    light(scene, "SUN", rotation=(0.0, math.radians(60), 0.0), color=(1.0, 0.25, 0.2))
    light(scene, "SUN", rotation=(0.0, math.radians(-60), 0.0), color=(0.2, 0.35, 1.0))
    light(scene, "SUN", rotation=(math.radians(-55), 0.0, 0.0), color=(0.25, 1.0, 0.3))


LOCAL_MODEL_COLOR = (0.7, 0.35, 0.2)


def local_model(scene, *, path_tracing=False):
    """A sphere on a floor under a point light; path_tracing: Principled BSDFs instead, which
    Cycles path traces (shadows, bounced light), at 64 samples."""
    configure(scene, (384, 256), samples=64 if path_tracing else 16)
    if path_tracing:
        principled = bpy.data.materials.new("Principled")
        tree = compat.material_node_tree(principled)
        bsdf = next(node for node in tree.nodes if node.bl_idname == "ShaderNodeBsdfPrincipled")
        bsdf.inputs["Base Color"].default_value = (*LOCAL_MODEL_COLOR, 1.0)
        bsdf.inputs["Roughness"].default_value = 0.4
        ours = floor = principled
    else:
        ours = demo.blinn_phong("Blinn-Phong", scene, diffuse=LOCAL_MODEL_COLOR)
        floor = demo.blinn_phong("Floor", scene, diffuse=(0.6, 0.6, 0.6), specular=(0.0, 0.0, 0.0))
    sphere(scene, ours)
    plane(scene, floor, 12.0, (0.0, 0.0, -1.0))
    camera(scene, location=(0.0, -6.5, 2.2), rotation=(math.radians(75), 0.0, 0.0), lens=40.0)
    point = light(scene, "POINT", location=(2.5, -1.5, 3.0), shadow_soft_size=0.1, energy=800.0)
    lights.set_classic_light(point, intensity=12.0, constant=1.0, linear=0.0, quadratic=1.0)


def grey_ramp(scene, values=np.round(np.arange(11) * 0.1, 1)):
    """An orthographic view of emission patches with these linear values."""
    width, height = RAMP_SIZE
    configure(scene, RAMP_SIZE, samples=1)
    camera(scene, location=(0.0, 0.0, 5.0), ortho_scale=2.0 * width / height)
    patch = width / height * 2.0 / len(values)
    for index, value in enumerate(values):
        material, _tree, _emission = emission_material(f"Value {value}", (value, value, value, 1.0))
        obj = plane(scene, material, 1.0, (-width / height + patch * (index + 0.5), 0.0, 0.0))
        obj.scale = (patch, 2.0, 1.0)


def smooth_ramp(scene, top):
    """A horizontal ramp of linear values 0 ... top, one value per pixel column: a plane whose
    emission shows an image texel for pixel, rendered at one sample (exact)."""
    width, height = RAMP_SIZE
    configure(scene, RAMP_SIZE, samples=1)
    scene.cycles.device = "CPU"
    scene.cycles.use_adaptive_sampling = False
    scene.render.film_transparent = False
    scene.display_settings.display_device = "sRGB"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    values = np.linspace(0.0, top, width)
    image = bpy.data.images.new("Known colours", width, height, float_buffer=True, alpha=True)
    pixels = np.ones((height, width, 4))
    pixels[..., :3] = values[None, :, None]
    image.pixels.foreach_set(pixels.astype(np.float32).ravel())
    material, tree, emission = emission_material("Known colours", (1.0, 1.0, 1.0, 1.0))
    texture = tree.nodes.new("ShaderNodeTexImage")
    texture.image = image
    texture.interpolation = "Closest"
    texture.extension = "EXTEND"
    tree.links.new(texture.outputs["Color"], emission.inputs["Color"])
    half_width, half_height = 1.0, height / width
    mesh = bpy.data.meshes.new("Screen")
    mesh.from_pydata([(-half_width, -half_height, 0), (half_width, -half_height, 0), (half_width, half_height, 0),
                      (-half_width, half_height, 0)], [], [(0, 1, 2, 3)])
    uv = mesh.uv_layers.new(name="UVMap")
    for loop, coordinate in zip(uv.data, ((0, 0), (1, 0), (1, 1), (0, 1))):
        loop.uv = coordinate
    mesh.materials.append(material)
    obj = bpy.data.objects.new("Screen", mesh)
    scene.collection.objects.link(obj)
    camera(scene, (0.0, 0.0, 5.0), ortho_scale=2.0)


def demo_scene(scene, size, samples=8):
    """The add-on's demo scene (addon/scene/demo.py) at this size."""
    configure(scene, size, samples)
    demo.build_demo_scene(scene, resolution=size)
    scene.cycles.samples = samples


def _sphere(**material):
    return lambda scene: lecture_sphere(scene, **material)


EXPONENTS = (1, 8, 32, 128, 512)
PHONG_EXPONENT = 16.0
SEVERITIES = (0.0, 0.25, 0.5, 0.75, 1.0)
GAMMA_DIFFUSE = (0.6, 0.3, 0.1)
TERMS_AMBIENT = (0.15, 0.15, 0.2)

DEFINITIONS = (
    Definition("ambient_without", "Without Ambient", "Without ambient",
               "Light from the right, diffuse only: the unlit side is black. Compare With Ambient.",
               _sphere(terms=("DIFFUSE",), specular=(0.0, 0.0, 0.0))),
    Definition("ambient_with", "With Ambient", "With ambient",
               "Ambient light lifts the unlit side to ka Ia (Ambient and Ambient Light in the material).",
               _sphere(terms=("AMBIENT", "DIFFUSE"), specular=(0.0, 0.0, 0.0))),
    Definition("term_ambient", "Ambient Term", "Ambient ka Ia",
               "The ambient term alone: ka Ia, flat. Switch the material's terms to see each one.",
               _sphere(terms=("AMBIENT",), ambient=TERMS_AMBIENT)),
    Definition("term_diffuse", "Diffuse Term", "Diffuse (Lambert)",
               "The diffuse term alone: kd I max(0, n.l), Lambert's cosine law.",
               _sphere(terms=("DIFFUSE",), ambient=TERMS_AMBIENT)),
    Definition("term_specular", "Specular Term", "Specular (Blinn-Phong)",
               "The specular term alone: ks I max(0, n.h)^p, the Blinn-Phong highlight.",
               _sphere(terms=("SPECULAR",), ambient=TERMS_AMBIENT)),
    Definition("term_sum", "All Three Terms", "Sum: Blinn-Phong reflectance",
               "Ambient + diffuse + specular = the Blinn-Phong reflectance model.",
               _sphere(terms=("AMBIENT", "DIFFUSE", "SPECULAR"), ambient=TERMS_AMBIENT)),
    *(Definition(f"exponent_{p}", f"Exponent p = {p}", f"p = {p}",
                 "The Phong exponent p (Shininess): a larger p gives a smaller, sharper highlight.",
                 _sphere(shininess=float(p), specular=(0.8, 0.8, 0.8))) for p in EXPONENTS),
    Definition("coloured_lights", "Colored Lights", "Red, green and blue suns",
               "Three colored suns: diffuse and specular terms add up per light, colors componentwise. "
               "Change a light's color or turn it.", coloured_lights),
    Definition("phong", "Phong", f"Phong (r.v)^{PHONG_EXPONENT:g}",
               f"Phong's specular (r.v)^p with p = {PHONG_EXPONENT:g}: compare Blinn-Phong, which needs "
               "about 4x the exponent for the same highlight.",
               _sphere(specular_model="PHONG", shininess=PHONG_EXPONENT)),
    Definition("blinn_phong", "Blinn-Phong", f"Blinn-Phong (n.h)^{4 * PHONG_EXPONENT:g}",
               f"Blinn-Phong's specular (n.h)^p with p = {4 * PHONG_EXPONENT:g}: the same highlight size as "
               "Phong's p = 16.", _sphere(shininess=4 * PHONG_EXPONENT)),
    Definition("linear_shading", "Linear Space Shading", "Linear space (correct)",
               "Shading computed on linear values (correct). Compare Gamma Space Shading.",
               _sphere(diffuse=GAMMA_DIFFUSE)),
    Definition("gamma_shading", "Gamma Space Shading", "Gamma space (the mistake)",
               "Shading computed on gamma-encoded values (the mistake): the falloff is wrong. "
               "Switch the material's Shading Space.", _sphere(diffuse=GAMMA_DIFFUSE, shading_space="GAMMA")),
    Definition("local_model", "Local Model", "Blinn-Phong: a local model",
               "Blinn-Phong is a local model: no shadow, no light bounced between objects. Compare Path Tracing.",
               local_model),
    Definition("path_tracing", "Path Tracing", "Cycles path tracing (Principled BSDF)",
               "The same scene with Principled BSDFs, path traced by Cycles: shadows and bounced light.",
               lambda scene: local_model(scene, path_tracing=True)),
    Definition("grey_ramp", "Gray Ramp", "",
               "Gray patches 0.0 ... 1.0 in 0.1 steps, through the color pass: not encoded (linear) "
               "against sRGB-encoded. Change the pass's Encoding.", grey_ramp,
               passes=(("Values 0.0 ... 1.0 stored without encoding (linear)", dict(encoding="LINEAR")),
                       ("The same values sRGB-encoded (what the display expects)", dict(encoding="SRGB")))),
    Definition("banding", "Banding", "",
               "Linear values 0 ... 0.25 stored with 5 bits: linear storage bands the darks, sRGB storage "
               "does not. Change the pass's Storage.", lambda scene: smooth_ramp(scene, 0.25),
               passes=tuple((f"Linear values 0 ... 0.25 stored with 5 bits, {storage.lower()} storage",
                             dict(storage_bits=5, storage_encoding=storage)) for storage in ("LINEAR", "SRGB"))),
    Definition("srgb_vs_gamma", "sRGB Against Gamma 2.2", "",
               "|srgb(x) - x^(1/2.2)| x 10 for x = 0 ... 1: sRGB is not a pure gamma 2.2; they differ most "
               "in the darks.", lambda scene: smooth_ramp(scene, 1.0),
               passes=(("|srgb(x) - x^(1/2.2)| x 10 for x = 0 ... 1",
                        dict(encoding="DIFFERENCE", gamma=2.2, difference_gain=10.0)),)),
    Definition("split_comparison", "Split Comparison", "",
               "Left: correct sRGB output; right: not encoded. Forgetting the output encoding darkens "
               "everything. Move the pass's split.", lambda scene: demo_scene(scene, (448, 252)),
               passes=(("Left: correct sRGB output | right: not encoded", dict(encoding="LINEAR", compare=0.5)),)),
    Definition("colour_blindness", "Color Blindness", "",
               "The demo through the color pass's deuteranopia simulation (Vienot 1999). Change the "
               "pass's Deficiency.", lambda scene: demo_scene(scene, (320, 180)),
               passes=(("Deuteranopia", dict(deficiency="DEUTAN")),)),
    Definition("severity", "Severity", "",
               "Severity of a deficiency: anomalous trichromacy (Machado 2009) up to dichromacy (Vienot "
               "1999). Change the pass's Severity.", lambda scene: demo_scene(scene, (192, 108)),
               passes=tuple((f"{deficiency.title()} {severity:g}", dict(deficiency=deficiency, severity=severity))
                            for deficiency in ("PROTAN", "DEUTAN") for severity in SEVERITIES), opening=7),
    Definition("chromaticity", "Chromaticity", "",
               "The demo scene: render it, then Image > Chromaticity Diagram plots its pixels on the CIE "
               "1931 xy diagram.", lambda scene: demo_scene(scene, (320, 180))),
)
BY_KEY = {definition.key: definition for definition in DEFINITIONS}
assert len(BY_KEY) == len(DEFINITIONS)


def with_pass(scene, settings):
    """Add or update the scene's colour pass with these keywords (the rest at their defaults)."""
    color_pass.apply(scene, {**pass_params.DEFAULTS, **settings})
    return scene


# -- lecture scenes in the current file ---------------------------------------------------------
def scene_name(definition) -> str:
    return f"{PREFIX} {DEFINITIONS.index(definition) + 1:02d}: {definition.title}"


def made_scene(key):
    """The scene this module made for key (marked), or None."""
    return next((scene for scene in bpy.data.scenes if scene.get(MARK) == key), None)


def check_keys(names):
    """names: None (every scene) or an iterable of definition keys; return the keys."""
    if names is None:
        return [definition.key for definition in DEFINITIONS]
    if isinstance(names, str):
        raise ValueError(f"names={names!r}: expected None or a list of lecture scene keys, e.g. [{names!r}]")
    try:
        keys = list(names)
    except TypeError:
        raise ValueError(f"names={names!r}: expected None or a list of lecture scene keys") from None
    unknown = [key for key in keys if key not in BY_KEY]
    if unknown:
        raise ValueError(f"names={keys!r}: {unknown[0]!r} is not a lecture scene; the keys are {', '.join(BY_KEY)}")
    return list(dict.fromkeys(keys))


def make_scenes(keys, current=None):
    """Make the lecture scenes of these keys in the file, each replacing the one made before
    for its key, except current, which is kept as it is; return them in order. All or
    nothing: if one fails, the scenes made so far are removed and the old ones kept."""
    old = {key: made_scene(key) for key in keys}
    made = {}
    try:
        for key in keys:
            if old[key] is None or old[key] != current:
                made[key] = make(BY_KEY[key])
    except BaseException:
        for scene in made.values():
            remove(scene)
        raise
    for key, scene in made.items():
        if old[key] is not None:
            remove(old[key])
        scene.name = scene_name(BY_KEY[key])  # the old one's name is free now (a user's stays)
    return [made.get(key, old[key]) for key in keys]


def make(definition):
    """A new lecture scene of this definition; it and every datablock made for it marked (if
    building fails, what was made is removed)."""
    before = {name: {id_.as_pointer() for id_ in getattr(bpy.data, name)} for name in MADE_TYPES}
    scene = bpy.data.scenes.new(scene_name(definition))
    scene[MARK] = definition.key
    try:
        definition.build(scene)
        if definition.passes:
            with_pass(scene, definition.passes[definition.opening][1])
    except BaseException:
        _mark_new(before, definition.key)
        remove(scene)
        raise
    _mark_new(before, definition.key)
    scene[NOTE] = definition.note
    return scene


def _mark_new(before, key):
    for name in MADE_TYPES:
        for id_ in getattr(bpy.data, name):
            if id_.as_pointer() not in before[name]:
                id_[MARK] = key


def remove(scene):
    """Remove a lecture scene and the datablocks made for it that nothing else uses now."""
    key = scene[MARK]
    bpy.data.scenes.remove(scene)
    removed = True
    while removed:  # an object removed frees its mesh, a mesh its materials ...
        removed = False
        for name in MADE_TYPES:
            collection = getattr(bpy.data, name)
            for id_ in [id_ for id_ in collection if id_.get(MARK) == key and id_.users == 0]:
                collection.remove(id_)
                removed = True
