"""Anchors for addon/maths/material_conversion.py (Convert's mapping), every expected value
derived by hand from the formulas its docstrings cite (Walter et al. 2007, Blender's Principled
BSDF manual, OpenGL's material defaults), never from the module. bpy-free (make test-plain)."""

import math

import pytest

from shading_lab.addon.maths import material_conversion as conversion


# Hand values in float64 (a few roundings): the largest difference measured is 3e-14.
TOLERANCE_FLOAT64 = 1e-12
SHININESS_MAX = 1024.0  # the Blinn-Phong group's p range is [0, 1024] (node_groups/blinn_phong.py)


@pytest.mark.parametrize("roughness, expected", [
    (0.3, 2.0 / 0.0081 - 2.0),  # 0.3^4 = 0.0081: p = 244.91...
    (0.5, 30.0),                # 0.5^4 = 1/16: 32 - 2
    (1.0, 0.0),                 # alpha = 1: 2 - 2
    (0.1, SHININESS_MAX),       # 2 / 1e-4 - 2 = 19998, above the group's range
    (0.0, SHININESS_MAX),       # a mirror: no finite p
    (-0.2, SHININESS_MAX),      # clamped to 0 first, as Cycles clamps roughness
    (1.5, 0.0),                 # clamped to 1 first
])
def test_shininess_is_the_beckmann_phong_equivalence_in_the_groups_range(roughness, expected):
    assert conversion.shininess_from_roughness(roughness, SHININESS_MAX) == pytest.approx(expected,
                                                                                          abs=TOLERANCE_FLOAT64)


def test_shininess_at_the_range_end_is_the_range_end():
    # p = 30 exactly at roughness 0.5: a range ending at 30 gives 30 from either side of the clamp.
    assert conversion.shininess_from_roughness(0.5, 30.0) == pytest.approx(30.0, abs=TOLERANCE_FLOAT64)
    assert conversion.shininess_from_roughness(0.49, 30.0) == 30.0
    assert conversion.shininess_from_roughness(0.3, 244.0) == 244.0


@pytest.mark.parametrize("ior, level, expected", [
    (1.5, 0.5, 0.04),    # (0.5 / 2.5)^2, Blender's default
    (1.5, 1.0, 0.08),    # level 1 doubles it
    (1.5, 0.0, 0.0),     # level 0 removes it
    (1.0, 0.5, 0.0),     # no interface, no reflection
    (2.0, 0.5, 1.0 / 9.0),
    (3.0, 4.0, 1.0),     # (2/4)^2 x 8 = 2: kept within [0, 1]
])
def test_dielectric_reflectance_is_fresnel_at_normal_incidence_times_twice_the_level(ior, level, expected):
    assert conversion.dielectric_reflectance(ior, level) == pytest.approx(expected, abs=TOLERANCE_FLOAT64)


@pytest.mark.parametrize("base, tint, metallic, expected", [
    ((0.9, 0.5, 0.1), (1.0, 1.0, 1.0), 0.0, (0.04, 0.04, 0.04)),  # a dielectric: F0 alone
    ((0.9, 0.5, 0.1), (1.0, 0.5, 0.0), 0.0, (0.04, 0.02, 0.0)),   # tinted
    ((0.9, 0.5, 0.1), (1.0, 1.0, 1.0), 1.0, (0.9, 0.5, 0.1)),     # a metal: its base colour
    ((0.9, 0.5, 0.1), (1.0, 1.0, 1.0), 0.5, (0.47, 0.27, 0.07)),  # half way: 0.02 + base / 2
])
def test_principled_reflectance_mixes_the_dielectric_and_the_metal_by_metallic(base, tint, metallic, expected):
    assert conversion.principled_reflectance(base, tint, metallic, 1.5, 0.5) == pytest.approx(
        expected, abs=TOLERANCE_FLOAT64)


@pytest.mark.parametrize("shininess, plain, normalized", [
    (8.0, 10.0 / 8.0, math.pi * 10.0 / 16.0),
    (30.0, 4.0, math.pi * 32.0 / 38.0),
    (0.0, 0.25, math.pi / 4.0),
])
def test_specular_scale_by_hand(shininess, plain, normalized):
    assert conversion.specular_scale(shininess, False) == pytest.approx(plain, abs=TOLERANCE_FLOAT64)
    assert conversion.specular_scale(shininess, True) == pytest.approx(normalized, abs=TOLERANCE_FLOAT64)


def test_specular_scale_matches_the_microfacet_highlight_at_normal_incidence():
    """Walter's f = F G D / (4 n.l n.v), D = (p + 2) / (2 pi) (n.h)^p, G = (n.l)(n.v), at
    n.l = n.v = n.h = 1 under irradiance E = pi I reflects F (p + 2) / (8 pi) pi I; the classic
    term there is ks I, or ks (p + 8) / (8 pi) I normalised. F = 0.04, p = 30: 0.16 I."""
    fresnel, p, intensity = 0.04, 30.0, 1.0
    microfacet = fresnel * 1.0 * ((p + 2.0) / (2.0 * math.pi)) / 4.0 * (math.pi * intensity)
    assert microfacet == pytest.approx(0.16, abs=TOLERANCE_FLOAT64)
    assert fresnel * conversion.specular_scale(p, False) * intensity == pytest.approx(microfacet,
                                                                                      abs=TOLERANCE_FLOAT64)
    normalised_lobe = (p + 8.0) / (8.0 * math.pi)
    assert fresnel * conversion.specular_scale(p, True) * normalised_lobe * intensity == pytest.approx(
        microfacet, abs=TOLERANCE_FLOAT64)


def test_ambient_fraction_is_opengls_material_default_ratio():
    assert conversion.AMBIENT_FRACTION == pytest.approx(0.2 / 0.8, abs=TOLERANCE_FLOAT64)
