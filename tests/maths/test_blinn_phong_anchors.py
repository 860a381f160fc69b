"""Anchors for tests/blinn_phong_reference.py: values derived by hand, in closed form, at points
chosen so that every vector and cosine is known exactly, and the normalisation constants checked
by integrating the module's own output over the hemisphere (numpy Gauss-Legendre, no scipy).

The render tests compare Cycles with this module; these tests make sure the module is the
lecture's model and not a mistake copied into both. Every expected value below is written from
the formula, never from the module. Runs under bpy's Python with the suite and on a plain CPython
with numpy: ``python -m pytest --noconftest tests/maths/test_blinn_phong_anchors.py``.
"""

import math

import numpy as np
import pytest


import blinn_phong_reference as bp

# Closed-form values in float64: the largest difference measured is 1.8e-15.
TOLERANCE_FLOAT64 = 1e-12
# Gauss-Legendre with QUADRATURE_NODES nodes in theta: the integrals are exact to 4.9e-15 (p = 128).
TOLERANCE_QUADRATURE = 1e-12
QUADRATURE_NODES = 256
AZIMUTHS = 6  # the lobes are symmetric about n at normal incidence; a few azimuths check that
# Real-Time Rendering's (p+8)/(8 pi) over-normalises the n.h lobe by at most 7.5% (p = 8, 9);
# the measured worst over 1..512 is 1.0752.
BLINN_PHONG_APPROXIMATION_WORST = 1.076

DEG = math.pi / 180
UP = (0.0, 0.0, 1.0)
WHITE = (1.0, 1.0, 1.0)
ONLY_DIFFUSE = ("DIFFUSE",)
ONLY_SPECULAR = ("SPECULAR",)

# A sRGB encode and decode at single points, written out from IEC 61966-2-1 for Gamma Space.
SRGB_OF_0_5 = 1.055 * 0.5 ** (1 / 2.4) - 0.055    # 0.735356983...
SRGB_OF_0_2 = 1.055 * 0.2 ** (1 / 2.4) - 0.055    # 0.484529...
SRGB_OF_0_002 = 12.92 * 0.002                      # the linear segment below 0.0031308


def srgb_decode_point(v):
    return v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4


def direction(theta_degrees, phi_degrees=0.0):
    """The unit vector at polar angle theta from +Z, azimuth phi from +X."""
    theta, phi = theta_degrees * DEG, phi_degrees * DEG
    return (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))


def sun(axis=UP, **keywords):
    return bp.Light("SUN", axis=axis, **keywords)


def material(**keywords):
    return bp.Material(**{"ambient": (0.0, 0.0, 0.0), "emission": (0.0, 0.0, 0.0), **keywords})


def shade(lights, mtl, *, normal=UP, incoming=UP, position=(0.0, 0.0, 0.0), backfacing=0.0, **options):
    """The model at one point (or at arrays of points: normal, incoming (..., 3))."""
    normal, incoming = np.asarray(normal, dtype=float), np.asarray(incoming, dtype=float)
    shape = np.broadcast_shapes(normal.shape, incoming.shape)
    position = np.broadcast_to(np.asarray(position, dtype=float), shape)
    backfacing = np.broadcast_to(np.asarray(backfacing, dtype=float), shape[:-1])
    return bp.shade(position, np.broadcast_to(normal, shape), np.broadcast_to(incoming, shape), backfacing,
                    lights, mtl, bp.Options(**options))


def close(actual, expected):
    np.testing.assert_allclose(actual, expected, rtol=0, atol=TOLERANCE_FLOAT64)


# --- diffuse -------------------------------------------------------------------------------------

def test_diffuse_at_the_pole_facing_a_point_light_is_kd_i():
    """The sphere's pole (0, 0, 1) under a light straight above: n.l = 1, no attenuation."""
    light = bp.Light("POINT", location=(0.0, 0.0, 5.0), color=(1.0, 0.5, 0.25), intensity=0.8)
    result = shade([light], material(diffuse=(0.5, 0.4, 0.2)), position=UP)
    close(result["diffuse"], [0.5 * 1.0 * 0.8, 0.4 * 0.5 * 0.8, 0.2 * 0.25 * 0.8])


@pytest.mark.parametrize("theta, cosine", [(60.0, 0.5), (90.0, 0.0), (120.0, 0.0), (180.0, 0.0)])
def test_diffuse_is_kd_i_cosine_clamped_at_zero(theta, cosine):
    result = shade([sun(intensity=2.0)], material(diffuse=(0.25, 0.25, 0.25)), normal=direction(theta))
    close(result["diffuse"], [0.25 * 2.0 * cosine] * 3)


# --- specular lobes ------------------------------------------------------------------------------

@pytest.mark.parametrize("shininess", [1.0, 7.0, 32.0, 200.0])
@pytest.mark.parametrize("model", ["BLINN_PHONG", "PHONG"])
def test_specular_peak_is_ks_i_whatever_the_exponent(model, shininess):
    """v = l = n: h = n (n.h = 1) and the mirror direction r = n (r.v = 1)."""
    result = shade([sun(intensity=0.6)], material(specular=(0.5, 0.25, 1.0), shininess=shininess),
                   specular_model=model)
    close(result["specular"], [0.5 * 0.6, 0.25 * 0.6, 1.0 * 0.6])


def test_blinn_phong_half_vector_bisects_v_and_l():
    """v = n, l at 60 degrees: h is at 30 degrees, n.h = cos 30 = sqrt(3)/2, (n.h)^10 = (3/4)^5."""
    result = shade([sun(direction(60.0))], material(specular=WHITE, shininess=10.0), terms=ONLY_SPECULAR)
    close(result["specular"], [243.0 / 1024.0] * 3)


def test_phong_mirror_direction():
    """l at 60 degrees in the xz plane: r = 2(n.l)n - l = (-sin 60, 0, cos 60); with v = n,
    r.v = cos 60 = 1/2 and (r.v)^4 = 1/16 (Blinn-Phong at the same point gives (3/4)^2)."""
    lights, mtl = [sun(direction(60.0))], material(specular=WHITE, shininess=4.0)
    close(shade(lights, mtl, specular_model="PHONG")["specular"], [1.0 / 16.0] * 3)
    close(shade(lights, mtl, specular_model="BLINN_PHONG")["specular"], [9.0 / 16.0] * 3)
    # Looking along r itself: r.v = 1, the peak.
    close(shade(lights, mtl, specular_model="PHONG", incoming=direction(60.0, 180.0))["specular"], [1.0] * 3)
    # v 20 degrees past r (80 degrees from n, on r's side): r.v = cos 20.
    close(shade(lights, mtl, specular_model="PHONG", incoming=direction(80.0, 180.0))["specular"],
          [math.cos(20 * DEG) ** 4] * 3)
    # v on l's side at 60 degrees: 120 degrees from r, r.v = -1/2, clamped to 0 (an odd p would
    # otherwise give a negative or, through |r.v|, a positive highlight).
    odd = material(specular=WHITE, shininess=3.0)
    close(shade(lights, odd, specular_model="PHONG", incoming=direction(60.0))["specular"], [0.0] * 3)


@pytest.mark.parametrize("model, cosine", [
    ("BLINN_PHONG", math.cos(20 * DEG)),   # v at +60, l at -100 degrees: h at -20
    ("PHONG", math.cos(40 * DEG)),         # r at +100 degrees, 40 from v
])
def test_gating_removes_the_highlight_where_n_l_is_negative(model, cosine):
    """l 10 degrees below the horizon (n.l = cos 100 < 0) while the lobe's cosine is positive:
    ungated the highlight is cos^p, OpenGL's gating makes it 0; diffuse is 0 either way."""
    lights, mtl = [sun(direction(100.0, 180.0))], material(diffuse=WHITE, specular=WHITE, shininess=3.0)
    view = direction(60.0)
    ungated = shade(lights, mtl, incoming=view, specular_model=model, gate_specular=False)
    gated = shade(lights, mtl, incoming=view, specular_model=model, gate_specular=True)
    close(ungated["specular"], [cosine**3] * 3)
    close(gated["specular"], [0.0] * 3)
    close(ungated["diffuse"], [0.0] * 3)
    # Above the horizon the gate changes nothing: l at 80 degrees, h at 10.
    above = [sun(direction(80.0, 180.0))]
    close(shade(above, mtl, incoming=view, gate_specular=True)["specular"], [math.cos(10 * DEG) ** 3] * 3)


def test_infinite_viewer_uses_the_camera_axis_not_the_incoming_direction():
    """l = n; the camera's axis at 60 degrees: h at 30, n.h = cos 30 and (n.h)^8 = (3/4)^4.
    The incoming direction (n, which would give the peak) is ignored."""
    lights, mtl = [sun()], material(specular=WHITE, shininess=8.0)
    infinite = shade(lights, mtl, incoming=UP, viewer="INFINITE", camera_axis=direction(60.0))
    close(infinite["specular"], [(3.0 / 4.0) ** 4] * 3)
    close(shade(lights, mtl, incoming=UP, viewer="LOCAL", camera_axis=direction(60.0))["specular"], [1.0] * 3)


# --- attenuation, light kinds --------------------------------------------------------------------

@pytest.mark.parametrize("attenuation, distance, expected", [
    ((1.0, 0.5, 0.25), 2.0, 1.0 / 3.0),    # 1 + 0.5*2 + 0.25*4; linear squared would give 1/4
    ((1.0, 0.5, 0.25), 4.0, 1.0 / 7.0),    # 1 + 2 + 4
    ((2.0, 0.0, 0.0), 3.0, 1.0 / 2.0),     # constant only
    ((0.0, 1.0, 0.0), 4.0, 1.0 / 4.0),     # linear only: 1/d
    ((0.0, 0.0, 1.0), 4.0, 1.0 / 16.0),    # quadratic only: 1/d^2
    ((0.5, 0.25, 0.0), 0.5, 1.0 / 0.625),  # d < 1: brighter than the light's intensity
])
def test_attenuation_is_one_over_k0_k1_d_k2_d_squared(attenuation, distance, expected):
    light = bp.Light("POINT", location=(0.0, 0.0, distance), intensity=3.0, attenuation=attenuation)
    to_light = np.array([[0.0, 0.0, distance]])
    close(bp.light_intensity(light, to_light, bp.Options()), [[3.0 * expected]])
    # Through the model: the pole of a unit sphere at the origin, light on the axis.
    light.location = (0.0, 0.0, 1.0 + distance)
    close(shade([light], material(diffuse=WHITE), position=UP)["diffuse"], [3.0 * expected] * 3)


def test_sun_ignores_distance_and_attenuation():
    light = sun(intensity=0.7, attenuation=(1.0, 1.0, 1.0))
    close(bp.light_intensity(light, np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 100.0]]), bp.Options()), [[0.7], [0.7]])


def test_area_light_in_classic_units_is_a_cosine_lobe():
    """The area's +Z tilted 60 degrees from the direction to the surface: I / att * cos 60."""
    light = bp.Light("AREA", location=(0.0, 0.0, 2.0), axis=direction(60.0), intensity=1.0,
                     attenuation=(0.0, 0.0, 1.0))
    close(bp.light_intensity(light, np.array([[0.0, 0.0, 2.0]]), bp.Options()), [[0.5 / 4.0]])
    behind = bp.Light("AREA", axis=direction(120.0))
    close(bp.light_intensity(behind, np.array([[0.0, 0.0, 2.0]]), bp.Options()), [[0.0]])


def test_hidden_light_contributes_nothing():
    light = sun(visible=False)
    close(shade([light], material(diffuse=WHITE, specular=WHITE))["color"], [0.0] * 3)


def test_a_light_at_the_shaded_point_has_no_direction_and_no_diffuse():
    """The direction to a light at distance 0 is the zero vector, so n.l = 0: no diffuse, and no
    NaN from 0 / 0 (classic attenuation 1 / k0 stays finite there)."""
    light = bp.Light("POINT", location=(0.0, 0.0, 0.0), intensity=1.0, attenuation=(1.0, 0.0, 0.0))
    close(shade([light], material(diffuse=WHITE), terms=ONLY_DIFFUSE)["color"], [0.0] * 3)


@pytest.mark.parametrize("model", ["BLINN_PHONG", "PHONG"])
def test_a_light_straight_behind_the_surface_has_no_highlight(model):
    """A sun straight below a surface seen straight on: l = -v, so v + l = 0 has no direction
    (Blinn-Phong's half vector is taken as 0, as Blender's Normalize does) and Phong's mirror
    r = 2 (n.l) n - l = -n points away from v: no specular and no diffuse (n.l = -1), not NaN."""
    result = shade([sun(axis=(0.0, 0.0, -1.0))], material(diffuse=WHITE, specular=WHITE),
                   specular_model=model)
    close(result["color"], [0.0] * 3)


def test_spot_cone_values():
    """Blender's cone of size 90 degrees, blend 0.2: 0 outside cos 45, smoothstep over the band
    (1 - cos 45) * 0.2 above it: 1/2 at its middle, 0.25^2 (3 - 0.5) = 0.15625 a quarter in."""
    cos_half = math.cos(45 * DEG)
    band = (1.0 - cos_half) * 0.2
    cosines = np.array([1.0, cos_half + band, cos_half + band / 2, cos_half + band / 4, cos_half, 0.5])
    close(bp.spot_cone(cosines, 90 * DEG, 0.2), [1.0, 1.0, 0.5, 0.15625, 0.0, 0.0])
    light = bp.Light("SPOT", location=(0.0, 0.0, 2.0), axis=UP, intensity=2.0, spot_size=90 * DEG, spot_blend=0.2)
    to_light = np.array([[0.0, 0.0, 2.0], [2.0, 0.0, 2.0]])  # on the axis; 45 degrees off: the edge
    close(bp.light_intensity(light, to_light, bp.Options()), [[2.0], [0.0]])


# --- terms, factors, emission --------------------------------------------------------------------

def test_each_term_alone_and_their_sum():
    """l at 60 degrees, v = n: ambient ka Ia, diffuse kd I / 2, Blinn-Phong specular ks I (3/4)^2."""
    mtl = bp.Material(ambient=(0.2, 0.1, 0.05), ambient_light=(0.5, 1.0, 2.0), diffuse=(0.4, 0.6, 0.8),
                      specular=(0.3, 0.2, 0.1), shininess=4.0, emission=(0.01, 0.02, 0.03))
    lights = [sun(direction(60.0), color=(1.0, 0.5, 0.5), intensity=2.0)]
    ambient = np.array([0.2 * 0.5, 0.1 * 1.0, 0.05 * 2.0])
    diffuse = np.array([0.4 * 1.0, 0.6 * 0.5, 0.8 * 0.5]) * 2.0 * 0.5
    specular = np.array([0.3 * 1.0, 0.2 * 0.5, 0.1 * 0.5]) * 2.0 * (3.0 / 4.0) ** 2
    emission = np.array([0.01, 0.02, 0.03])
    for terms, expected in [(("AMBIENT",), ambient), (ONLY_DIFFUSE, diffuse), (ONLY_SPECULAR, specular)]:
        close(shade(lights, mtl, terms=terms)["color"], expected + emission)
    result = shade(lights, mtl)
    close(result["ambient"], ambient)
    close(result["diffuse"], diffuse)
    close(result["specular"], specular)
    close(result["color"], ambient + diffuse + specular + emission)
    close(shade(lights, mtl, terms=())["color"], emission)


def test_per_light_diffuse_and_specular_factors():
    """Two suns at the peak (v = l = n): each light's factors scale only its own terms."""
    lights = [sun(intensity=0.5, diffuse_factor=0.25, specular_factor=2.0),
              sun(intensity=0.3, color=(0.0, 1.0, 0.0), diffuse_factor=1.0, specular_factor=0.0)]
    result = shade(lights, material(diffuse=WHITE, specular=WHITE, shininess=16.0))
    close(result["diffuse"], [0.5 * 0.25, 0.5 * 0.25 + 0.3, 0.5 * 0.25])
    close(result["specular"], [0.5 * 2.0] * 3)


# --- one- and two-sided ------------------------------------------------------------------------------

def test_one_sided_lights_a_back_face_with_its_front_normal():
    """A back face seen from +Z: the renderer's normal faces the viewer (+Z), the front normal is
    -Z. Two-sided lights it as seen; one-sided (OpenGL's default) with the front normal, so a
    light on the viewer's side leaves it dark and a light behind it lights it."""
    mtl = material(diffuse=WHITE)
    in_front, behind = [sun(UP)], [sun((0.0, 0.0, -1.0))]
    close(shade(in_front, mtl, backfacing=1.0, two_sided=True)["diffuse"], [1.0] * 3)
    close(shade(in_front, mtl, backfacing=1.0, two_sided=False)["diffuse"], [0.0] * 3)
    close(shade(behind, mtl, backfacing=1.0, two_sided=False)["diffuse"], [1.0] * 3)
    close(shade(behind, mtl, backfacing=1.0, two_sided=True)["diffuse"], [0.0] * 3)
    close(shade(in_front, mtl, backfacing=0.0, two_sided=False)["diffuse"], [1.0] * 3)


# --- Gamma Space --------------------------------------------------------------------------------------

def test_gamma_space_encodes_every_colour_and_decodes_the_result():
    """The classic mistake: ka Ia + kd I n.l computed on sRGB-encoded colours, and the sum read
    as sRGB. ka = 0.5, Ia = 0.5, kd = 0.2, a light of colour 0.5 and intensity 0.8 (a number,
    not encoded) at n.l = 1/2, emission 0.002."""
    mtl = material(ambient=(0.5, 0.5, 0.5), ambient_light=(0.5, 0.5, 0.5), diffuse=(0.2, 0.2, 0.2),
                   emission=(0.002, 0.002, 0.002))
    lights = [sun(direction(60.0), color=(0.5, 0.5, 0.5), intensity=0.8)]
    encoded_sum = SRGB_OF_0_5 * SRGB_OF_0_5 + SRGB_OF_0_2 * SRGB_OF_0_5 * 0.8 * 0.5 + SRGB_OF_0_002
    result = shade(lights, mtl, shading_space="GAMMA", terms=("AMBIENT", "DIFFUSE"))
    close(result["color"], [srgb_decode_point(encoded_sum)] * 3)
    close(result["ambient"], [SRGB_OF_0_5**2] * 3)  # the terms stay encoded
    linear = shade(lights, mtl, shading_space="LINEAR", terms=("AMBIENT", "DIFFUSE"))["color"]
    close(linear, [0.25 + 0.2 * 0.5 * 0.8 * 0.5 + 0.002] * 3)


def test_gamma_space_decodes_a_dark_sum_on_the_linear_segment():
    """Emission 0.002 alone: encoded 12.92 * 0.002 = 0.02584, below 0.04045, decoded / 12.92."""
    mtl = material(emission=(0.002, 0.002, 0.002))
    close(shade([sun(visible=False)], mtl, shading_space="GAMMA")["color"], [SRGB_OF_0_002 / 12.92] * 3)


def test_gamma_space_clips_the_encoded_sum_at_one():
    mtl = material(ambient=WHITE, ambient_light=WHITE, diffuse=WHITE)
    close(shade([sun()], mtl, shading_space="GAMMA")["color"], [1.0] * 3)


# --- physical units ----------------------------------------------------------------------------------

def test_physical_sun_is_strength_over_pi():
    """Lambert under irradiance E = S cos reflects kd S cos / pi: I = S / pi (exposure doubles)."""
    light = bp.Light("SUN", axis=UP, power=3.0, exposure=1.0, intensity=99.0, attenuation=(5.0, 5.0, 5.0))
    close(bp.light_intensity(light, np.array([[0.0, 0.0, 1.0]]), bp.Options(units="PHYSICAL")), [[6.0 / math.pi]])


def test_physical_point_is_power_over_4_pi_squared_d_squared():
    """P / (4 pi) W/sr gives E = P cos / (4 pi d^2), Lambert radiance kd E / pi: I = P / (4 pi^2 d^2)."""
    light = bp.Light("POINT", location=(0.0, 0.0, 2.0), power=1000.0, intensity=99.0, attenuation=(5.0, 5.0, 5.0))
    close(bp.light_intensity(light, np.array([[0.0, 0.0, 2.0]]), bp.Options(units="PHYSICAL")),
          [[1000.0 / (4 * math.pi**2 * 4.0)]])
    diffuse = shade([light], material(diffuse=(0.5, 0.5, 0.5)), normal=direction(60.0), units="PHYSICAL")["diffuse"]
    close(diffuse, [0.5 * 1000.0 * 0.5 / (4 * math.pi**2 * 4.0)] * 3)


@pytest.mark.parametrize("exposure, stops", [(1.0, 2.0), (-1.5, 1.0 / (2.0 * math.sqrt(2.0)))])
def test_physical_exposure_is_two_to_the_exposure_times_the_power(exposure, stops):
    """Blender's light exposure is in stops: the power times 2^exposure, so exposure 1 doubles a
    point light and -1.5 divides it by 2^1.5 = 2 sqrt 2."""
    light = bp.Light("POINT", location=(0.0, 0.0, 2.0), power=1000.0, exposure=exposure)
    close(bp.light_intensity(light, np.array([[0.0, 0.0, 2.0]]), bp.Options(units="PHYSICAL")),
          [[stops * 1000.0 / (4 * math.pi**2 * 4.0)]])


def test_physical_area_is_power_cosine_over_pi_squared_d_squared():
    """A cosine emitter of power P radiates P cos / pi per sr: I = P cos / (pi^2 d^2)."""
    light = bp.Light("AREA", location=(0.0, 0.0, 2.0), axis=direction(60.0), power=500.0)
    close(bp.light_intensity(light, np.array([[0.0, 0.0, 2.0]]), bp.Options(units="PHYSICAL")),
          [[500.0 * 0.5 / (math.pi**2 * 4.0)]])


# --- energy normalisation, by quadrature ------------------------------------------------------------

def hemisphere_quadrature():
    """Directions over the upper hemisphere and their weights dω = sin θ dθ dφ
    (Gauss-Legendre in θ on [0, π/2], uniform in φ)."""
    nodes, weights = np.polynomial.legendre.leggauss(QUADRATURE_NODES)
    theta = (nodes + 1.0) * (math.pi / 4)
    theta_weights = weights * (math.pi / 4)
    phi = np.arange(AZIMUTHS) * (2 * math.pi / AZIMUTHS)
    theta, phi = np.meshgrid(theta, phi, indexing="ij")
    directions = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], axis=-1)
    weights = (theta_weights * np.sin(theta[:, 0]))[:, None] * np.full(AZIMUTHS, 2 * math.pi / AZIMUTHS)
    return directions, weights


def reflected_fraction(model, shininess):
    """Light from the normal (l = n, irradiance I): the fraction of it the module's normalised
    specular radiance returns over the hemisphere, ∫ L(v) cos θ_v dω / I."""
    directions, weights = hemisphere_quadrature()
    result = shade([sun()], material(specular=WHITE, shininess=shininess), incoming=directions,
                   specular_model=model, normalize=True, terms=ONLY_SPECULAR)
    return float(np.sum(result["specular"][..., 0] * directions[..., 2] * weights))


def blinn_phong_exact_normalisation(p):
    """The constant that makes ∫ C (n.h)^p cos θ dω = 1 with v = n (h at θ/2):
    (p+2)(p+4) / (8π (2^(-p/2) + p)) (F. Giesen, 2009)."""
    return (p + 2) * (p + 4) / (8 * math.pi * (2 ** (-p / 2) + p))


def test_hemisphere_quadrature_is_exact_for_the_cosine():
    directions, weights = hemisphere_quadrature()
    assert abs(np.sum(weights) - 2 * math.pi) < TOLERANCE_QUADRATURE
    assert abs(np.sum(directions[..., 2] * weights) - math.pi) < TOLERANCE_QUADRATURE


@pytest.mark.parametrize("shininess", [1.0, 8.0, 32.0, 128.0])
def test_phong_normalisation_conserves_energy_at_normal_incidence(shininess):
    """(p+2)/(2π) ∫ cos^p θ cos θ dω = 1 (with (p+1)/(2π), the constant of ∫ cos^p dω, it
    would be (p+1)/(p+2): 0.992 at p = 128)."""
    assert abs(reflected_fraction("PHONG", shininess) - 1.0) < TOLERANCE_QUADRATURE


@pytest.mark.parametrize("shininess", [1.0, 8.0, 32.0, 128.0])
def test_blinn_phong_normalisation_is_real_time_renderings_approximation(shininess):
    """(p+8)/(8π) (Akenine-Möller et al., Real-Time Rendering) approximates the exact constant of
    the n.h lobe; the fraction returned is their ratio, (p+8)(2^(-p/2)+p) / ((p+2)(p+4))."""
    p = shininess
    exact_ratio = (p + 8) * (2 ** (-p / 2) + p) / ((p + 2) * (p + 4))
    fraction = reflected_fraction("BLINN_PHONG", shininess)
    assert abs(fraction - exact_ratio) < TOLERANCE_QUADRATURE
    assert abs(fraction * blinn_phong_exact_normalisation(p) / ((p + 8) / (8 * math.pi)) - 1.0) < TOLERANCE_QUADRATURE
    assert 1.0 < fraction < BLINN_PHONG_APPROXIMATION_WORST


def test_blinn_phong_exact_normalisation_by_quadrature():
    """Giesen's closed form itself, against the integral of the bare lobe (no module involved)."""
    directions, weights = hemisphere_quadrature()
    half_angle_cosine = np.cos(np.arccos(directions[..., 2]) / 2)
    for p in (1.0, 8.0, 32.0, 128.0):
        integral = np.sum(half_angle_cosine**p * directions[..., 2] * weights)
        assert abs(integral * blinn_phong_exact_normalisation(p) - 1.0) < TOLERANCE_QUADRATURE


def test_blinn_phong_approximation_worst_case():
    p = np.arange(1, 513, dtype=float)
    ratio = (p + 8) / (8 * math.pi) / blinn_phong_exact_normalisation(p)
    assert 1.0 < ratio.min() and ratio.max() < BLINN_PHONG_APPROXIMATION_WORST
    assert ratio.argmax() + 1 in (8, 9)


def test_peak_is_ks_i_times_the_normalisation_constant():
    close(shade([sun()], material(specular=WHITE, shininess=50.0), normalize=False)["specular"], [1.0] * 3)
    close(shade([sun()], material(specular=WHITE, shininess=50.0), normalize=True, specular_model="PHONG")["specular"],
          [52.0 / (2 * math.pi)] * 3)
    close(shade([sun()], material(specular=WHITE, shininess=50.0), normalize=True)["specular"],
          [58.0 / (8 * math.pi)] * 3)
