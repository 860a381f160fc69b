"""PHYSICAL units: the diffuse term equals what Cycles' Diffuse BSDF renders under the same
unshadowed light (radius and angle 0), within 1% on every lit pixel.

Cycles ignores Blender's per-light Diffuse factor (an EEVEE setting); Shading Lab applies it in
both units, as OpenGL's per-light diffuse colour. So with a factor f the reference is f times
Cycles' render, and the test also checks that Cycles really ignores f.
"""

import math

import numpy as np
import pytest

import helpers

TOLERANCE_RELATIVE = 0.01
COLOR = (0.6, 0.45, 0.3)
DIFFUSE_FACTOR = 0.7


def diffuse_bsdf_material():
    material, tree = helpers.new_material("Diffuse BSDF")
    bsdf = tree.nodes.new("ShaderNodeBsdfDiffuse")
    bsdf.inputs["Color"].default_value = (*COLOR, 1.0)
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(bsdf.outputs[0], output.inputs["Surface"])
    return material


LIGHTS = {
    "sun": dict(kind="SUN", rotation=(0.5, 0.4, 0.0), energy=3.0),
    "point": dict(kind="POINT", location=(1.5, 1.0, 2.5), energy=300.0),
    "spot": dict(kind="SPOT", location=(0.5, 0.0, 3.0), rotation=(0.1, 0.1, 0.0), energy=500.0,
                 spot_size=math.radians(35), spot_blend=0.3),
}


@pytest.mark.parametrize("light_name", LIGHTS)
def test_diffuse_term_equals_cycles_diffuse_bsdf(api, scene, light_name):
    settings = dict(LIGHTS[light_name])
    helpers.exact_cycles(scene, 48, 48)
    scene.cycles.max_bounces = 0  # direct light only: the local model has no interreflection
    helpers.add_camera(scene, (0.0, 0.0, 6.0), lens=40.0)
    sphere = helpers.add_sphere(scene, radius=1.5)
    light = helpers.add_light(scene, settings.pop("kind"), **settings)
    light.data.exposure = 0.5
    light.data.use_shadow = False  # unshadowed, as the local model (no shadow-ray acne at edges)

    sphere.data.materials.append(diffuse_bsdf_material())
    cycles_unit_factor, _ = helpers.render(scene, f"physical-{light_name}-cycles-factor-1")
    light.data.diffuse_factor = DIFFUSE_FACTOR
    cycles, _ = helpers.render(scene, f"physical-{light_name}-cycles")
    assert np.array_equal(cycles, cycles_unit_factor), "Cycles now uses the Diffuse factor: update the docs"
    cycles = cycles * DIFFUSE_FACTOR
    sphere.data.materials[0] = api.blinn_phong_material(
        "Physical", scene=scene, diffuse=COLOR, units="PHYSICAL", terms=("DIFFUSE",))
    ours, _ = helpers.render(scene, f"physical-{light_name}-ours")

    lit = cycles[..., :3].max(axis=-1) > 1e-3
    assert lit.sum() > 100, "the light should light a good part of the sphere"
    relative = np.abs(ours[..., :3] - cycles[..., :3])[lit] / cycles[..., :3][lit]
    assert relative.max() <= TOLERANCE_RELATIVE, f"max relative difference {relative.max():.4g}"
    assert np.all(ours[..., :3][~lit] <= 1e-3), "what Cycles leaves unlit stays unlit"
