"""The colour matching experiment as a scene: a disc split in two, the test light (a wavelength
or a spectrum) on the left half, a mix of the three CIE 1931 primaries (700, 546.1, 435.8 nm)
on the right, at weights the user moves; matching solves the weights from the colour matching
functions. A primary whose weight is negative is light added to the test half, as in Wright's
and Guild's experiment (the maths: addon/maths/colour_matching.py and matching_disc.py).

The scene's record (RECORD, JSON: the test, its XYZ and the weights) is the one source of
truth; every change rewrites the two halves' emission colours (and their viewport colours) and
the labels under them from it, so the disc follows the weights live."""

import json
import math
import numbers

import bpy
import numpy as np

from . import lecture
from .spectral import spectrum_record
from ..maths import checks, matching_disc
from ..maths import colour_matching as matching

RECORD = "shading_lab_color_matching"
"""Custom property of an experiment's scene: JSON {"test": {"wavelength": nm} or {"wavelengths":
[...], "values": [...]}, "test_xyz": [X, Y, Z], "weights": [r, g, b]}."""
ROLE = "shading_lab_color_matching_role"
"""Custom property of the objects the experiment updates: one of ROLES."""
ROLES = ("TEST", "MIX", "TEST_LABEL", "MIX_LABEL")
PRIMARY_NAMES = ("Red", "Green", "Blue")
SIZE = (480, 320)
RADIUS = 1.0
GAP = 0.03
"""The dark line between the halves, in scene units (the disc's radius is 1)."""
LABEL_SIZE = 0.13
LABEL_COLOR = (0.8, 0.8, 0.8, 1.0)
SEGMENTS = 48
"""Segments of each half's arc."""
NOTE = ("Color matching: the left half is the test light, the right half a mix of the CIE 1931 primaries "
        "700, 546.1 and 435.8 nm. Move the sliders until the halves match, or press Match. A negative weight "
        "is that primary's light added to the test half, as in the real experiment.")


def make(test, name) -> bpy.types.Scene:
    """A new scene with the experiment for this test light, the weights at 0 (every check first)."""
    if not isinstance(name, str) or not name:
        raise ValueError(f"name={checks.describe(name)}: expected a non-empty string")
    record = _test_record(test) | {"weights": [0.0, 0.0, 0.0]}
    scene = bpy.data.scenes.new(name)
    lecture.configure(scene, SIZE, samples=16)
    lecture.camera(scene, location=(0.0, -0.35 * RADIUS, 5.0), ortho_scale=2.9 * RADIUS * SIZE[0] / SIZE[1])
    for side, sign in (("TEST", -1.0), ("MIX", 1.0)):
        material, _tree, _emission = lecture.emission_material(
            "Test Light" if side == "TEST" else "Primaries Mix", (0.0, 0.0, 0.0, 1.0))
        _half_disc(scene, side, sign, material)
    label_material, _tree, _emission = lecture.emission_material("Label", LABEL_COLOR)
    for side, sign in (("TEST", -1.0), ("MIX", 1.0)):
        _label(scene, f"{side}_LABEL", sign, label_material)
    scene[RECORD] = json.dumps(record)
    scene[lecture.NOTE] = NOTE
    _show(scene, record)
    return scene


def is_experiment(scene) -> bool:
    return scene is not None and isinstance(scene.get(RECORD), str)


def record(scene) -> dict:
    """The experiment's record; ValueError naming the scene if it is not an experiment."""
    if not is_experiment(scene):
        raise ValueError(f"scene={checks.describe(getattr(scene, 'name', scene))}: is not a color matching "
                         "experiment (make one with color_matching_experiment)")
    return json.loads(scene[RECORD])


def update(scene, *, test=None, weights=None) -> None:
    """Change the test light and/or the weights (every check first), then show them."""
    checks.editable(scene, "scene")
    changed = record(scene)
    if test is not None:
        changed |= _test_record(test)
    if weights is not None:
        changed["weights"] = matching_disc.check_weights(weights).tolist()
    scene[RECORD] = json.dumps(changed)
    _show(scene, changed)


def match(scene) -> tuple:
    """Set the weights to the match the colour matching functions give; return them."""
    weights = matched_weights(scene)
    update(scene, weights=weights)
    return weights


def matched_weights(scene) -> tuple:
    """The weights that match the scene's test light (maths.matching_disc.matched_weights)."""
    return tuple(float(w) for w in matching_disc.matched_weights(record(scene)["test_xyz"]))


def is_matched(scene, tolerance=1e-9) -> bool:
    """Whether the weights are the match, each within tolerance of its size (or of 1 if smaller)."""
    weights, matched = np.array(record(scene)["weights"]), np.array(matched_weights(scene))
    return bool(np.all(np.abs(weights - matched) <= tolerance * np.maximum(1.0, np.abs(matched))))


def objects(scene, role):
    return [obj for obj in scene.objects if obj.get(ROLE) == role]


def light_label(test_record) -> str:
    wavelength = test_record["test"].get("wavelength")
    return "a spectrum" if wavelength is None else f"{wavelength:g} nm"


def side_labels(test_record) -> tuple:
    """What each half shows, as lists of terms: (["Test 500 nm", "0.07169 Red"], ["0.08538 Green",
    "0.04777 Blue"]); ["No light"] for a half without any."""
    weights = test_record["weights"]
    test = [f"Test {light_label(test_record)}"] + [f"{-w:.4g} {name}" for w, name in zip(weights, PRIMARY_NAMES)
                                                  if w < 0]
    mix = [f"{w:.4g} {name}" for w, name in zip(weights, PRIMARY_NAMES) if w > 0]
    return test, mix or ["No light"]


def _test_record(test) -> dict:
    """The test's record (its source and XYZ), or ValueError naming test."""
    xyz = matching.stimulus_xyz(test)
    if not xyz[1] > 0:
        raise ValueError(f"test={checks.describe(test)}: the observer sees nothing of it (Y = 0)")
    if isinstance(test, numbers.Real):
        source = {"wavelength": float(test)}
    else:
        source = spectrum_record(test[0], test[1])
    return {"test": source, "test_xyz": xyz.tolist()}


def _show(scene, test_record) -> None:
    colors = dict(zip(("TEST", "MIX"), matching_disc.disc_colors(test_record["test_xyz"], test_record["weights"])))
    for role, color in colors.items():
        for obj in objects(scene, role):
            material = obj.active_material
            if material is None or material.node_tree is None:
                continue
            for node in material.node_tree.nodes:
                if node.bl_idname == "ShaderNodeEmission":
                    node.inputs["Color"].default_value = (*color, 1.0)
            material.diffuse_color = (*color, 1.0)  # the Solid view's colour
    for role, terms in zip(("TEST_LABEL", "MIX_LABEL"), side_labels(test_record)):
        for obj in objects(scene, role):
            obj.data.body = "\n+ ".join(terms)


def _half_disc(scene, side, sign, material):
    """Half a disc facing the camera (+Z), on the left (sign -1) or right (+1) of a thin gap."""
    angles = np.linspace(-math.pi / 2, math.pi / 2, SEGMENTS + 1)
    offset = sign * GAP / 2
    vertices = [(offset, 0.0, 0.0)] + [(offset + sign * RADIUS * math.cos(a), RADIUS * math.sin(a), 0.0)
                                       for a in angles]
    faces = [(0, i, i + 1) if sign > 0 else (0, i + 1, i) for i in range(1, SEGMENTS + 1)]
    mesh = bpy.data.meshes.new(f"{side.title()} Half")
    mesh.from_pydata(vertices, [], faces)
    mesh.materials.append(material)
    obj = bpy.data.objects.new(mesh.name, mesh)
    obj[ROLE] = side
    scene.collection.objects.link(obj)
    return obj


def _label(scene, role, sign, material):
    curve = bpy.data.curves.new(role.replace("_", " ").title(), "FONT")
    curve.size = LABEL_SIZE
    curve.align_x = "CENTER"
    curve.materials.append(material)
    obj = bpy.data.objects.new(curve.name, curve)
    obj.location = (sign * RADIUS / 2, -RADIUS - 0.2, 0.0)
    obj[ROLE] = role
    scene.collection.objects.link(obj)
    return obj
