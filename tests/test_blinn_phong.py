"""The Blinn-Phong group in Cycles against the bpy-free reference, pixel by pixel.

Each test renders a small scene at 1 sample per pixel (the shader evaluated at pixel centres),
renders probes of the position, normal and incoming vectors with the same settings, evaluates
tests/blinn_phong_reference.py on them and compares.
"""

import math

import bpy
import numpy as np
import pytest

import helpers
from helpers import TOLERANCE_FLOAT32, TOLERANCE_HIGH_EXPONENT, assert_matches_reference, make, stage

@pytest.mark.parametrize("kind", helpers.LIGHT_TYPES)
def test_one_light_of_each_type(api, scene, kind):
    stage(scene)
    make(api, scene)
    light = helpers.add_stage_light(scene, kind)
    if kind != "SUN":
        api.set_classic_light(light, intensity=3.0, constant=0.5, linear=0.25, quadratic=0.125)
    assert_matches_reference(scene, {}, f"one-{kind.lower()}")


def test_spot_with_blend(api, scene):
    stage(scene)
    make(api, scene)
    helpers.add_light(scene, "SPOT", location=(0.0, 0.0, 4.0), spot_size=math.radians(30), spot_blend=0.4)
    _, reference, hit = assert_matches_reference(scene, {}, "spot")
    lit = reference[hit].sum(axis=-1)
    assert (lit > 0.5).any() and (lit < 0.35).any(), "the cone edge should cross the frame"


COLOURED = helpers.COLOURED_LIGHTS_MATERIAL


def test_coloured_lights_of_every_type_and_factors(api, scene):
    stage(scene)
    make(api, scene, **COLOURED)
    helpers.add_coloured_lights(api, scene)
    assert_matches_reference(scene, COLOURED, "coloured-lights")


def test_parented_light(api, scene):
    stage(scene)
    make(api, scene)
    parent = bpy.data.objects.new("Rig", None)
    scene.collection.objects.link(parent)
    parent.location = (1.0, 0.5, 0.5)
    parent.rotation_euler = (0.3, -0.4, 0.8)
    light = helpers.add_light(scene, "SPOT", location=(0.0, 0.0, 3.0), spot_size=math.radians(70))
    light.parent = parent
    bpy.context.view_layer.update()
    assert_matches_reference(scene, {}, "parented")


def test_orthographic_camera(api, scene):
    stage(scene, ortho=True)
    make(api, scene)
    helpers.add_coloured_lights(api, scene)
    assert_matches_reference(scene, {}, "ortho")


@pytest.mark.parametrize("terms", [("AMBIENT",), ("DIFFUSE",), ("SPECULAR",), ("AMBIENT", "SPECULAR")])
def test_each_term(api, scene, terms):
    stage(scene)
    keywords = dict(COLOURED, terms=terms)
    make(api, scene, **keywords)
    helpers.add_coloured_lights(api, scene)
    assert_matches_reference(scene, keywords, "terms-" + "-".join(terms))


SWITCHES = [
    dict(specular_model="PHONG"),
    dict(gate_specular=True),
    dict(normalize=True),
    dict(normalize=True, specular_model="PHONG"),
    dict(units="PHYSICAL"),
    dict(shading_space="GAMMA"),
    dict(viewer="INFINITE"),
    dict(two_sided=False),
    dict(emission=(0.2, 0.1, 0.0)),
]


@pytest.mark.parametrize("switch", SWITCHES, ids=lambda s: "-".join(f"{k}={v}" for k, v in s.items()))
def test_every_switch(api, scene, switch):
    stage(scene)
    keywords = dict(COLOURED, **switch)
    make(api, scene, **keywords)
    helpers.add_coloured_lights(api, scene)
    if switch.get("units") == "PHYSICAL":
        for light in scene.objects:
            if light.type == "LIGHT":
                light.data.energy = 5.0 if light.data.type == "SUN" else 400.0
    assert_matches_reference(scene, keywords, "switch-" + "-".join(f"{k}" for k in switch))


@pytest.mark.parametrize("shininess", [0.0, 1.0, 8.0, 32.0, 128.0, 1000.0])
def test_shininess(api, scene, shininess):
    """Every light type at once: each one's highlight at each exponent, in one render."""
    stage(scene)
    keywords = dict(shininess=shininess, specular=(0.9, 0.9, 0.9), diffuse=(0.2, 0.2, 0.2))
    make(api, scene, **keywords)
    for kind in helpers.LIGHT_TYPES:
        helpers.add_stage_light(scene, kind)
    tolerance = TOLERANCE_FLOAT32 if shininess <= 32 else TOLERANCE_HIGH_EXPONENT
    assert_matches_reference(scene, keywords, f"shininess-{shininess:g}", tolerance=tolerance)


@pytest.mark.parametrize("output", ["Ambient", "Diffuse", "Specular", "Color"])
def test_term_outputs(api, scene, output):
    stage(scene)
    material = make(api, scene, **COLOURED)
    helpers.add_coloured_lights(api, scene)
    tree = material.node_tree
    group_node = next(node for node in tree.nodes if node.bl_idname == "ShaderNodeGroup")
    emission = tree.nodes.new("ShaderNodeEmission")
    tree.links.new(group_node.outputs[output], emission.inputs["Color"])
    surface = next(node for node in tree.nodes if node.bl_idname == "ShaderNodeOutputMaterial").inputs["Surface"]
    tree.links.new(emission.outputs[0], surface)
    pixels, _ = helpers.render(scene, f"term-output-{output}")
    probes = helpers.probe(scene, f"term-output-{output}")
    bp = helpers.reference_model()
    reference_material, options = helpers.reference_options(scene, COLOURED)
    reference = bp.shade(probes["Position"], probes["Normal"], probes["Incoming"], probes["Backfacing"],
                         [helpers.reference_light(o) for o in scene.objects if o.type == "LIGHT"],
                         reference_material, options)[output.lower()]
    hit = probes["hit"]
    error = np.abs(pixels[..., :3] - reference)[hit]
    assert np.all(error <= TOLERANCE_FLOAT32 * np.maximum(1.0, np.abs(reference[hit])))
    assert reference[hit].max() > 0.01


@pytest.mark.parametrize("count, space", [(64, "LINEAR"), (96, "GAMMA")])
def test_many_lights(api, scene, count, space):
    """Points and spots (a spot's cone is a Mix Shader, which holds a value of Cycles' shader
    stack to the end of the shader); in Gamma Space, L is a value and the lights after the
    16th wait for the one before (without that, 4.5 and 5.0 overflow their stack at ~90)."""
    stage(scene)
    keywords = dict(diffuse=(0.3, 0.3, 0.3), specular=(0.2, 0.2, 0.2), shading_space=space)
    make(api, scene, **keywords)
    helpers.add_light_ring(api, scene, count)
    assert_matches_reference(scene, keywords, f"many-{count}-{space.lower()}")


SVM_STACK_MESSAGE = "out of SVM stack space"
OVERFLOW_SPOTS = 4
OVERFLOW_COPIES = 160
"""Copies of the Blinn-Phong group of a material lit by OVERFLOW_SPOTS spots, added together
(each spot holds a stack value to the end of the shader): WITHIN_COPIES render on 4.5.17,
5.0.1 and 5.2.2, OVERFLOW_COPIES overflow on all three (measured: 40 overflow 5.0.1, 80 do not
overflow 5.2.2); a group of as many lights would take minutes to build."""
WITHIN_COPIES = 8
OVERFLOW_SIZE = 8
"""Pixels of each side: what the test checks is the compile, and that every pixel is black."""


def add_group_copies(material, copies):
    """Add `copies` more copies of the material's Blinn-Phong group (its inputs linked and set
    as the group's) to what the surface shows."""
    tree = material.node_tree
    surface = next(node for node in tree.nodes if node.bl_idname == "ShaderNodeOutputMaterial").inputs["Surface"]
    group = next(node for node in tree.nodes if node.bl_idname == "ShaderNodeGroup")
    shader = surface.links[0].from_socket
    for _ in range(copies):
        copy = tree.nodes.new("ShaderNodeGroup")
        copy.node_tree = group.node_tree
        for original, copied in zip(group.inputs, copy.inputs):
            if hasattr(original, "default_value"):
                copied.default_value = original.default_value
            for link in original.links:
                tree.links.new(link.from_socket, copied)
        add = tree.nodes.new("ShaderNodeAddShader")
        tree.links.new(shader, add.inputs[0])
        tree.links.new(next(socket for socket in copy.outputs if socket.type == "SHADER"), add.inputs[1])
        shader = add.outputs[0]
    tree.links.new(shader, surface)


def test_a_material_that_overflows_the_shader_stack_renders_black_and_cycles_says_so(api, scene, capfd):
    stage(scene)
    helpers.exact_cycles(scene, OVERFLOW_SIZE, OVERFLOW_SIZE)
    material = make(api, scene, back_plane=False)
    for index in range(OVERFLOW_SPOTS):
        helpers.add_light(scene, "SPOT", location=(index - 1.5, 0.0, 4.0), spot_size=1.0)
    bpy.context.view_layer.update()
    add_group_copies(material, WITHIN_COPIES - 1)
    within, _ = helpers.render(scene, "within-the-stack")
    output = "".join(capfd.readouterr())
    assert SVM_STACK_MESSAGE not in output and within.max() > 0.1, "the smaller material should render"
    add_group_copies(material, OVERFLOW_COPIES - WITHIN_COPIES)
    overflowing, _ = helpers.render(scene, "overflowing-the-stack")
    output = "".join(capfd.readouterr())
    assert SVM_STACK_MESSAGE in output, output[-2000:]
    assert np.all(overflowing[..., :3] == 0.0), "a material that overflows renders black"
