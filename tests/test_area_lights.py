"""Area lights: the documented model (a point at the light's centre with a cosine lobe toward
its -Z axis) in Cycles, for every shape, size, rotation and scale Blender offers, in both units;
and in PHYSICAL units, how far that point model is from what Cycles' own Diffuse BSDF receives
from the real, extended light.

Cycles' area light (intern/cycles/kernel/light/area.h, ``area_light_eval``) has the uniform
radiance P / (pi A) over its area A ("convert radiant flux to radiance": eval_fac = invarea / pi),
a Lambertian emitter of total power P. Seen from far away it is a point of intensity
P cos(theta) / pi, so a Diffuse BSDF of colour kd reflects kd P cos(theta) cos(theta_r) / (pi^2 d^2):
the PHYSICAL scale 1 / pi^2 (the node group's PHYSICAL_SCALE_AREA). Nearer, the light's extent
matters: the exact irradiance of a uniform polygon is Lambert's formula
E = L / 2 sum_i gamma_i n.g_i (the angle each edge subtends at the point, times the cosine of
its plane's normal g_i with the receiver's normal n), with which
POINT_APPROXIMATION_ERROR below was measured: under a square of side s at height d the point
model is off by at most 7.9% at d = 2 s, 3.5% at 3 s, 1.3% at 5 s, 0.31% at 10 s, 0.079% at
20 s, about 0.31 (s / d)^2, so within 1% from d = 5.6 s on (and Cycles' render averages to the
exact irradiance, test_cycles_diffuse_bsdf_is_the_exact_extended_light). Spread: Cycles narrows the lobe for a spread below
180 degrees (``area_light_spread_attenuation``); the model ignores spread.
"""

import math

import bpy
import numpy as np
import pytest

import helpers
from helpers import assert_matches_reference, make, stage
from test_physical_units import COLOR, diffuse_bsdf_material

SHAPES = ("SQUARE", "RECTANGLE", "DISK", "ELLIPSE")

AREA_LIGHTS = {
    "SQUARE": dict(location=(2.0, 0.6, 0.4), rotation=(-0.3, 1.3, 0.2), size=0.25),
    "RECTANGLE": dict(location=(-2.0, 0.3, 0.6), rotation=(0.2, -1.2, 0.0), size=2.0, size_y=0.4,
                      scale=(0.5, 3.0, 1.0)),
    "DISK": dict(location=(0.2, -2.0, 0.5), rotation=(1.3, 0.1, 0.0), size=1.0, scale=(2.0, 2.0, 2.0)),
    "ELLIPSE": dict(location=(0.4, 1.8, 1.6), rotation=(-1.1, 0.0, 0.4), size=0.6, size_y=1.5,
                    scale=(1.0, 0.5, 4.0), parent_scale=(1.5, 0.6, 1.0)),
}
"""One area light of each shape: sizes from 0.25 to 2 (and non-square), rotated, object scales
uniform and non-uniform, and the ellipse under a rotated, non-uniformly scaled parent (a shear).
Each lobe's edge (the light's plane) crosses the stage."""

CLASSIC_ATTENUATION = {"SQUARE": dict(intensity=1.5, quadratic=0.1), "RECTANGLE": dict(intensity=0.8),
                       "DISK": dict(intensity=1.2, linear=0.3), "ELLIPSE": dict(intensity=0.9, constant=0.5)}
PHYSICAL_POWER = {"SQUARE": 300.0, "RECTANGLE": 150.0, "DISK": 200.0, "ELLIPSE": 120.0}

LOBE_VISIBLE = 0.05
"""The lobe must matter: somewhere L differs by more than this from bare points (the bug of 0.2.0)."""


def add_area_lights(api, scene, units):
    lights = []
    for shape in SHAPES:
        settings = dict(AREA_LIGHTS[shape])
        scale = settings.pop("scale", (1.0, 1.0, 1.0))
        parent_scale = settings.pop("parent_scale", None)
        light = helpers.add_light(scene, "AREA", name=f"Area {shape}", shape=shape, **settings)
        light.scale = scale
        if parent_scale is not None:
            parent = bpy.data.objects.new(f"Rig {shape}", None)
            scene.collection.objects.link(parent)
            parent.rotation_euler = (0.3, 0.2, -0.5)
            parent.scale = parent_scale
            light.parent = parent
        if units == "PHYSICAL":
            light.data.energy = PHYSICAL_POWER[shape]
        else:
            api.set_classic_light(light, **CLASSIC_ATTENUATION[shape])
        lights.append(light)
    return lights


def test_area_shapes_are_every_shape_blender_offers():
    offered = {item.identifier for item in bpy.types.AreaLight.bl_rna.properties["shape"].enum_items}
    assert offered == set(SHAPES)


@pytest.mark.parametrize("units", ["CLASSIC", "PHYSICAL"])
def test_every_shape_size_rotation_and_scale_matches_the_model(api, scene, units):
    stage(scene)
    keywords = dict(helpers.COLOURED_LIGHTS_MATERIAL, units=units)
    make(api, scene, **keywords)
    lights = add_area_lights(api, scene, units)
    bpy.context.view_layer.update()
    _, reference, hit = assert_matches_reference(scene, keywords, f"area-shapes-{units.lower()}")

    probes = helpers.probe(scene, f"area-shapes-{units.lower()}-points")
    material, options = helpers.reference_options(scene, keywords)
    bare_points = []
    bp = helpers.reference_model()
    for light in lights:
        description = helpers.reference_light(light)
        lobe = bp.light_intensity(description, description.location - probes["Position"][hit], options)
        assert (lobe > 0).any() and (lobe == 0).any(), f"{light.name}: its lobe's edge should cross the stage"
        description.kind = "POINT"
        if units == "PHYSICAL":  # a bare point of the same on-axis intensity P / pi^2
            description.power *= 4.0
        bare_points.append(description)
    without_lobe = bp.shade(probes["Position"], probes["Normal"], probes["Incoming"],
                                                   probes["Backfacing"], bare_points, material, options)["color"]
    assert np.abs(without_lobe - reference)[hit].max() > LOBE_VISIBLE, "the scene should show the lobes"


def test_size_shape_and_spread_change_nothing_in_the_model(api, scene):
    """The model is a point: the light's size, shape and spread do not enter it (bit for bit)."""
    stage(scene)
    make(api, scene, units="PHYSICAL")
    light = helpers.add_stage_light(scene, "AREA")
    first, _ = helpers.render(scene, "area-as-given")
    light.data.shape = "ELLIPSE"
    light.data.size, light.data.size_y = 3.0, 0.2
    light.data.spread = math.radians(40)
    changed, _ = helpers.render(scene, "area-resized")
    assert np.array_equal(first, changed)
    assert first[..., :3].max() > 0.05


# -- PHYSICAL: the point model against Cycles' Diffuse BSDF under the extended light -------------
LIGHT_SIZE = 0.5
LIGHT_POWER = 100.0
LIGHT_TILT = (0.3, -0.2, 0.0)

POINT_APPROXIMATION_ERROR = {2: 7.86e-2, 3: 3.49e-2, 5: 1.26e-2, 10: 3.14e-3, 20: 7.86e-4}
"""max |point model / exact - 1| over the receiver (a plane under a SQUARE light of side s at
height d = ratio s, tilted 0.3 and -0.2 rad, points up to 45 degrees off its axis), measured."""
POINT_APPROXIMATION_MEASURED_REL = 0.02
"""The measured figure is reproduced to float32 (this bounds its change, not the model)."""

CYCLES_SEEDS = 32
"""Cycles at 1 sample per pixel (at the pixel centre), averaged over this many seeds: each seed
samples one point of the light."""
CYCLES_MEAN_TOLERANCE = 2e-3
"""|mean(Cycles / exact) - 1| over the receiver: what the seeds average to (measured 4e-4)."""


def lambert_polygon_irradiance(points, normal, corners, radiance):
    """E at each point (..., 3) with unit normal (3,) from a uniform Lambertian polygon (corners
    (k, 3), wound either way, wholly above every point's horizon) of the given radiance."""
    rays = corners[None, None] - points[..., None, :]
    rays /= np.linalg.norm(rays, axis=-1, keepdims=True)
    following = np.roll(rays, -1, axis=-2)
    edge_normals = np.cross(rays, following)
    edge_normals /= np.linalg.norm(edge_normals, axis=-1, keepdims=True)
    angles = np.arccos(np.clip(np.sum(rays * following, axis=-1), -1.0, 1.0))
    return radiance / 2.0 * np.abs(np.sum(angles * (edge_normals @ normal), axis=-1))


def receiver(api, scene, ratio):
    """An orthographic view straight down on a Diffuse BSDF plane, a SQUARE light above it at
    height ratio * LIGHT_SIZE; returns the light and the plane."""
    distance = ratio * LIGHT_SIZE
    helpers.exact_cycles(scene, 32, 32)
    scene.cycles.max_bounces = 0
    helpers.add_camera(scene, (0.0, 0.0, 10.0 * distance), ortho_scale=2.0 * distance)
    plane = helpers.add_plane(scene, size=4.0 * distance)
    light = helpers.add_light(scene, "AREA", location=(0.3 * distance, 0.2 * distance, distance),
                              rotation=LIGHT_TILT, energy=LIGHT_POWER, size=LIGHT_SIZE, shape="SQUARE")
    light.data.use_shadow = False
    light.data.cycles.use_multiple_importance_sampling = False  # light samples only: no BSDF hits
    bpy.context.view_layer.update()
    return light, plane


def clip_to_horizon(corners, normal):
    """The part of a convex polygon (k, 3) above the plane through the origin with that normal."""
    kept = []
    for start, end in zip(corners, np.roll(corners, -1, axis=0)):
        height_start, height_end = start @ normal, end @ normal
        if height_start >= 0.0:
            kept.append(start)
        if (height_start >= 0.0) != (height_end >= 0.0):
            kept.append(start + (end - start) * height_start / (height_start - height_end))
    return np.array(kept)


def exact_diffuse(light, positions):
    """kd E / pi for Cycles' area light: radiance P / (pi A) over the part of its square above
    the receiver's plane (z = 0, normal +Z)."""
    matrix = np.array(light.matrix_world, dtype=np.float64)
    half = LIGHT_SIZE / 2.0
    corners = np.array([matrix @ (x, y, 0.0, 1.0) for x, y in ((-half, -half), (half, -half),
                                                                (half, half), (-half, half))])[:, :3]
    up = np.array([0.0, 0.0, 1.0])
    irradiance = lambert_polygon_irradiance(positions, up, clip_to_horizon(corners, up),
                                            LIGHT_POWER / (math.pi * LIGHT_SIZE**2))
    return np.asarray(COLOR)[None, None] * (irradiance / math.pi)[..., None]


@pytest.mark.parametrize("ratio", POINT_APPROXIMATION_ERROR)
def test_point_approximation_error_by_distance(api, scene, ratio):
    light, plane = receiver(api, scene, ratio)
    plane.data.materials.append(api.blinn_phong_material("Physical", scene=scene, diffuse=COLOR,
                                                         units="PHYSICAL", terms=("DIFFUSE",)))
    ours, _ = helpers.render(scene, f"area-ratio-{ratio}-ours")
    positions = helpers.probe(scene, f"area-ratio-{ratio}")["Position"]
    exact = exact_diffuse(light, positions)
    error = float(np.abs(ours[..., :3] / exact - 1.0).max())
    print(f"ratio {ratio}: max |point / exact - 1| = {error:.3e}")
    assert error == pytest.approx(POINT_APPROXIMATION_ERROR[ratio], rel=POINT_APPROXIMATION_MEASURED_REL)


HORIZON_RATIO = 5
HORIZON_ELEVATION = 2.0
"""Degrees of the light's centre above the receiver's horizon, at d = HORIZON_RATIO s: the
square (facing the receiver) spans 5.7 degrees either side of it, so the horizon cuts it."""
HORIZON_ERROR_MIN = 0.15
"""|point model / exact - 1| at every pixel there: measured 0.221 to 0.222 (5.0.1), far more
than the 1.3% at the same distance face-on."""


def test_the_point_model_is_further_off_where_the_horizon_cuts_the_light(api, scene):
    distance = HORIZON_RATIO * LIGHT_SIZE
    helpers.exact_cycles(scene, 8, 8)
    scene.cycles.max_bounces = 0
    helpers.add_camera(scene, (0.0, 0.0, 1.0), ortho_scale=0.02 * distance)
    plane = helpers.add_plane(scene, size=0.1 * distance)
    tilt = math.radians(90.0 - HORIZON_ELEVATION)
    light = helpers.add_light(scene, "AREA", location=(distance * math.sin(tilt), 0.0, distance * math.cos(tilt)),
                              rotation=(0.0, tilt, 0.0), energy=LIGHT_POWER, size=LIGHT_SIZE, shape="SQUARE")
    bpy.context.view_layer.update()
    plane.data.materials.append(api.blinn_phong_material("Physical", scene=scene, diffuse=COLOR,
                                                         units="PHYSICAL", terms=("DIFFUSE",)))
    ours, _ = helpers.render(scene, "area-horizon-ours")
    exact = exact_diffuse(light, helpers.probe(scene, "area-horizon")["Position"])
    error = np.abs(ours[..., :3] / exact - 1.0)
    print(f"light's centre {HORIZON_ELEVATION} degrees above the horizon: |point / exact - 1| "
          f"{error.min():.3f} to {error.max():.3f}")
    assert error.min() > HORIZON_ERROR_MIN


def test_cycles_diffuse_bsdf_is_the_exact_extended_light(api, scene):
    """The anchor of the table above: Cycles' Diffuse BSDF under the square light, near it
    (ratio 2, where the point model is off by POINT_APPROXIMATION_ERROR[2]), averages to
    Lambert's exact irradiance of radiance P / (pi A)."""
    light, plane = receiver(api, scene, 2)
    plane.data.materials.append(diffuse_bsdf_material())
    total = 0.0
    for seed in range(CYCLES_SEEDS):
        scene.cycles.seed = seed
        pixels, _ = helpers.render(scene, "area-cycles-seed")
        total = total + pixels[..., :3].astype(np.float64)
    cycles = total / CYCLES_SEEDS
    exact = exact_diffuse(light, helpers.probe(scene, "area-cycles")["Position"])
    mean_ratio = float(np.mean(cycles / exact))
    print(f"mean Cycles / exact = {mean_ratio:.5f}")
    assert abs(mean_ratio - 1.0) <= CYCLES_MEAN_TOLERANCE


def test_cycles_narrows_the_lobe_for_a_spread_below_180_degrees(api, scene):
    """Spread matters to Cycles (the model ignores it, as documented): at 60 degrees, points more
    than 30 degrees off the light's axis get no light at all."""
    light, plane = receiver(api, scene, 2)
    plane.data.materials.append(diffuse_bsdf_material())
    wide, _ = helpers.render(scene, "area-spread-180")
    light.data.spread = math.radians(60)
    narrow, _ = helpers.render(scene, "area-spread-60")
    assert wide[..., :3].min() > 0.0
    assert (narrow[..., :3].max(axis=-1) == 0.0).mean() > 0.2
