"""PHYSICAL units: the diffuse term equals what Cycles' Diffuse BSDF renders under the same
unshadowed light (radius and angle 0; an area light small and far: a square of side 0.03 at
distance 1.58 or more from the sphere, distance / size >= 53), within 1% on every lit pixel, for
every light type.

An area light is extended, and Cycles samples one point of it per sample: its render is the
mean of AREA_SEEDS renders at one sample per pixel, and only pixels with n.l > AREA_HORIZON
are compared. Measured max relative difference for the area light: 3.7e-3 (5.0.1), 2.3e-3
(4.5.17, 5.2.2), nearly all of it sampling noise (the point model's own error at distance /
size 53 is about 1e-4; tests/test_area_lights.py measures where the point model stops
holding). Point, spot: 2.9e-4 or less; sun: 1.5e-5 or less.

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
    "SUN": dict(rotation=(0.5, 0.4, 0.0), energy=3.0),
    "POINT": dict(location=(1.5, 1.0, 2.5), energy=300.0),
    "SPOT": dict(location=(0.5, 0.0, 3.0), rotation=(0.1, 0.1, 0.0), energy=500.0,
                 spot_size=math.radians(35), spot_blend=0.3),
    "AREA": dict(location=(1.5, 1.0, 2.5), rotation=(-0.33, 0.54, 0.0), energy=200.0, shape="SQUARE", size=0.03),
}
assert set(LIGHTS) == set(helpers.LIGHT_TYPES)

AREA_SEEDS = 64
"""Seeds averaged for an area light (its sampling noise falls as 1 / sqrt(seeds))."""

AREA_HORIZON = 0.3
"""For an area light only pixels with n.l above this are compared. Towards the horizon one
sample's relative error grows as tan(theta) times the light's angular size (0.013 rad at the
nearest point), and right at it part of the light is below the horizon, which the point model
cannot know."""


def render_cycles(scene, light, name):
    """Cycles' render (an area light's: averaged over AREA_SEEDS seeds, light samples only)."""
    if light.data.type != "AREA":
        return helpers.render(scene, name)[0]
    light.data.cycles.use_multiple_importance_sampling = False  # no BSDF rays hitting the light
    total = 0.0
    for seed in range(AREA_SEEDS):
        scene.cycles.seed = seed
        total = total + helpers.render(scene, name)[0].astype(np.float64)
    return total / AREA_SEEDS


@pytest.mark.parametrize("kind", helpers.LIGHT_TYPES)
def test_diffuse_term_equals_cycles_diffuse_bsdf(api, scene, kind):
    light_name = kind.lower()
    helpers.exact_cycles(scene, 48, 48)
    scene.cycles.max_bounces = 0  # direct light only: the local model has no interreflection
    helpers.add_camera(scene, (0.0, 0.0, 6.0), lens=40.0)
    sphere = helpers.add_sphere(scene, radius=1.5)
    light = helpers.add_light(scene, kind, **LIGHTS[kind])
    light.data.exposure = 0.5
    light.data.use_shadow = False  # unshadowed, as the local model (no shadow-ray acne at edges)

    sphere.data.materials.append(diffuse_bsdf_material())
    cycles_unit_factor = render_cycles(scene, light, f"physical-{light_name}-cycles-factor-1")
    light.data.diffuse_factor = DIFFUSE_FACTOR
    cycles = render_cycles(scene, light, f"physical-{light_name}-cycles")
    assert np.array_equal(cycles, cycles_unit_factor), "Cycles now uses the Diffuse factor: update the docs"
    cycles = cycles * DIFFUSE_FACTOR
    sphere.data.materials[0] = api.blinn_phong_material(
        "Physical", scene=scene, diffuse=COLOR, units="PHYSICAL", terms=("DIFFUSE",))
    ours, _ = helpers.render(scene, f"physical-{light_name}-ours")

    lit = cycles[..., :3].max(axis=-1) > 1e-3
    assert np.all(ours[..., :3][~lit] <= 1e-3), "what Cycles leaves unlit stays unlit"
    if kind == "AREA":
        probes = helpers.probe(scene, f"physical-{light_name}")
        to_light = helpers.world_axis(light, 3) - probes["Position"]
        n_dot_l = np.sum(probes["Normal"] * to_light, axis=-1) / np.linalg.norm(to_light, axis=-1)
        lit &= n_dot_l > AREA_HORIZON
    assert lit.sum() > 100, "the light should light a good part of the sphere"
    relative = np.abs(ours[..., :3] - cycles[..., :3])[lit] / cycles[..., :3][lit]
    assert relative.max() <= TOLERANCE_RELATIVE, f"max relative difference {relative.max():.4g}"
