"""What Convert puts into the classic model for a physically based surface (bpy-free).

The classic model, as the Blinn-Phong group evaluates it (README, "The shading model"):

    L = e + ka Ia + sum_i [ kd I_i max(0, n.l_i) + ks I_i max(0, n.h_i)^p ]

with I_i chosen (classic or physical units) so that kd I n.l is what Cycles' Diffuse BSDF of
colour kd reflects under the same light: I = E / pi, E the light's irradiance at normal
incidence. The functions below give p, ks and ka for a Principled or Glossy BSDF's roughness,
reflectance and colour; the README's material section quotes them.

References:
- B. Walter, S. Marschner, H. Li, K. Torrance, "Microfacet models for refraction through rough
  surfaces", EGSR 2007: the microfacet BRDF f = F G D / (4 |n.l| |n.v|) (eq. 20) and the
  Phong distribution D = (p + 2) / (2 pi) (n.m)^p that matches a Beckmann distribution of
  width alpha at p = 2 / alpha^2 - 2 (section 5.2, the Phong distribution).
- Blender manual, Principled BSDF: roughness is perceptual, alpha = roughness^2; Specular IOR
  Level 0.5 leaves the reflectance at normal incidence as the IOR gives it, 0 removes it, 1
  doubles it; Specular Tint multiplies it (dielectrics).
- The OpenGL 2.1 specification, section 2.14.1 (the lighting parameters' initial values, as
  glMaterial documents them): material ambient 0.2, diffuse 0.8.
"""

import math

AMBIENT_FRACTION = 0.25
"""ka = AMBIENT_FRACTION kd: OpenGL's default material ratio, ambient 0.2 to diffuse 0.8."""


def shininess_from_roughness(roughness: float, shininess_max: float) -> float:
    """The Blinn-Phong exponent p equivalent to a microfacet roughness (Walter et al. 2007):
    p = 2 / alpha^2 - 2 with alpha = roughness^2, i.e. p = 2 / roughness^4 - 2, clamped to
    [0, shininess_max] (roughness 0, a perfect mirror, has no finite p). roughness outside
    [0, 1] is clamped first, as Cycles clamps it."""
    roughness = min(max(float(roughness), 0.0), 1.0)
    alpha_squared = roughness**4
    if alpha_squared * (shininess_max + 2.0) <= 2.0:
        return float(shininess_max)
    return 2.0 / alpha_squared - 2.0


def dielectric_reflectance(ior: float, specular_ior_level: float = 0.5) -> float:
    """The Principled BSDF's reflectance at normal incidence F0 = ((ior - 1) / (ior + 1))^2,
    scaled by 2 x Specular IOR Level (0.5: unchanged) and kept within [0, 1]."""
    fresnel = ((ior - 1.0) / (ior + 1.0)) ** 2
    return min(max(fresnel * 2.0 * specular_ior_level, 0.0), 1.0)


def principled_reflectance(base_color, specular_tint, metallic: float, ior: float,
                           specular_ior_level: float = 0.5) -> tuple:
    """The Principled BSDF's reflectance at normal incidence, per channel: the dielectric F0
    (:func:`dielectric_reflectance`) times Specular Tint, mixed by Metallic with the metal's
    F0 = Base Color (Blender's metallic lobe): (1 - metallic) F0 tint + metallic base. Its
    diffuse is weighted by 1 - metallic in the same way."""
    dielectric = dielectric_reflectance(ior, specular_ior_level)
    return tuple((1.0 - metallic) * dielectric * tint + metallic * base
                 for base, tint in zip(base_color, specular_tint))


def specular_scale(shininess: float, normalize: bool) -> float:
    """ks / F0: the factor that makes the classic highlight as bright as the microfacet one.

    With the Phong distribution above and Hoffman's implicit geometry term G = (n.l)(n.v),
    Walter's BRDF reflects F (p + 2) / (8 pi) (n.h)^p E (n.l) = F (p + 2) / 8 (n.h)^p I (n.l)
    (I = E / pi). The classic term is ks I (n.h)^p, or ks (p + 8) / (8 pi) I (n.h)^p with the
    group's Normalize on; they agree where light and viewer are along the normal (n.l = 1) for
    ks = F (p + 2) / 8, or ks = F pi (p + 2) / (p + 8) normalised."""
    if normalize:
        return math.pi * (shininess + 2.0) / (shininess + 8.0)
    return (shininess + 2.0) / 8.0
