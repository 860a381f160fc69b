"""The tests' reference implementation of the lecture's reflectance model, in float64 numpy.

    L = ka Ia + sum_i [ kd I_i max(0, n.l_i) + ks I_i max(0, n.h_i)^p ],  h_i = (v + l_i) / |v + l_i|

with the switches of the Shading Lab Blinn-Phong node group. It is written independently of
the node group (from the formulas, not from the graph) so tests can compare the two; it is
test code, so it does not ship (the product is the node group, node_groups/blinn_phong.py).

References
----------
Blinn, J. F. (1977). Models of light reflection for computer synthesized pictures. SIGGRAPH.
Phong, B. T. (1975). Illumination for computer generated pictures. CACM 18(6).
Segal, M., Akeley, K. The OpenGL Graphics System 2.1, section 2.14.1 (Lighting): gating,
attenuation 1 / (k0 + k1 d + k2 d^2), the infinite viewer.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from shading_lab.addon.maths.srgb import srgb_decode, srgb_encode

# Physical units: what kd I n.l needs for I so that it equals Cycles' Diffuse BSDF (colour kd,
# which reflects kd E / pi for irradiance E): a sun of strength S gives E = S cos, a point
# light of power P radiates P / (4 pi) per steradian, so E = P cos / (4 pi d^2).
SUN_RADIANCE_PER_STRENGTH = 1.0 / np.pi
POINT_RADIANCE_PER_WATT = 1.0 / (4.0 * np.pi * np.pi)
# An area light of power P and area A is a uniform Lambertian emitter of radiance P / (pi A) in
# Cycles; as a point source it has the intensity P cos(theta) / pi (theta from its -Z axis), so
# E = P cos(theta) cos / (pi d^2). Exact from afar; tests/test_area_lights.py measures how near.
AREA_RADIANCE_PER_WATT = 1.0 / (np.pi * np.pi)


@dataclasses.dataclass
class Light:
    """One light, in world space. axis is the light object's local +Z (need not be unit)."""

    kind: str
    location: tuple = (0.0, 0.0, 0.0)
    axis: tuple = (0.0, 0.0, 1.0)
    color: tuple = (1.0, 1.0, 1.0)
    intensity: float = 1.0
    attenuation: tuple = (1.0, 0.0, 0.0)
    power: float = 1000.0
    exposure: float = 0.0
    spot_size: float = np.pi / 4
    spot_blend: float = 0.15
    diffuse_factor: float = 1.0
    specular_factor: float = 1.0
    visible: bool = True


@dataclasses.dataclass
class Material:
    ambient: tuple = (0.1, 0.1, 0.1)
    ambient_light: tuple = (1.0, 1.0, 1.0)
    diffuse: tuple = (0.8, 0.8, 0.8)
    specular: tuple = (0.5, 0.5, 0.5)
    shininess: float = 32.0
    emission: tuple = (0.0, 0.0, 0.0)


@dataclasses.dataclass
class Options:
    units: str = "CLASSIC"
    specular_model: str = "BLINN_PHONG"
    gate_specular: bool = False
    normalize: bool = False
    shading_space: str = "LINEAR"
    viewer: str = "LOCAL"
    two_sided: bool = True
    terms: tuple = ("AMBIENT", "DIFFUSE", "SPECULAR")
    camera_axis: tuple = (0.0, 0.0, 1.0)  # the camera's local +Z, for the INFINITE viewer


def _encode(c):
    """sRGB-encode a colour as the node group does (node_groups/srgb.py): negatives clip to 0 first."""
    return srgb_encode(np.maximum(np.asarray(c, dtype=np.float64), 0.0))


def _unit(v):
    v = np.asarray(v, dtype=np.float64)
    length = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, length, out=np.zeros_like(v), where=length > 0)


def _dot(a, b):
    return np.sum(a * b, axis=-1, keepdims=True)


def smoothstep(edge0, edge1, x):
    t = np.clip((x - edge0) / (edge1 - edge0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def spot_cone(cos_angle, spot_size, spot_blend):
    """Blender's spot cone as Cycles shades it: smoothstep over the outer blend * (1 - cos) band."""
    cos_half = np.cos(spot_size / 2)
    spread = max((1.0 - cos_half) * spot_blend, 1e-7)
    return smoothstep(cos_half, cos_half + spread, cos_angle)


def light_intensity(light: Light, to_light, options: Options):
    """I_i at each point (without colour): the intensity, attenuation and cone or lobe."""
    distance = np.linalg.norm(to_light, axis=-1, keepdims=True)
    l = _unit(to_light)
    axis = _unit(light.axis)
    if options.units == "PHYSICAL":
        watts = light.power * 2.0 ** light.exposure
        if light.kind == "SUN":
            intensity = watts * SUN_RADIANCE_PER_STRENGTH * np.ones_like(distance)
        else:
            scale = AREA_RADIANCE_PER_WATT if light.kind == "AREA" else POINT_RADIANCE_PER_WATT
            intensity = watts * scale / distance**2
    elif light.kind == "SUN":
        intensity = light.intensity * np.ones_like(distance)
    else:
        k0, k1, k2 = light.attenuation
        intensity = light.intensity / (k0 + k1 * distance + k2 * distance**2)
    if light.kind == "SPOT":
        intensity = intensity * spot_cone(_dot(l, axis), light.spot_size, light.spot_blend)
    elif light.kind == "AREA":
        intensity = intensity * np.maximum(_dot(l, axis), 0.0)
    return intensity * float(light.visible)


def shade(position, normal, incoming, backfacing, lights, material: Material, options: Options):
    """The model at every point: a dict of 'ambient', 'diffuse', 'specular' and 'color' (L as
    the material emits it), each (..., 3). normal is the normal as the renderer's shading sees
    it (facing the viewer on back faces); incoming points from the surface toward the viewer."""
    gamma = options.shading_space == "GAMMA"
    encode = _encode if gamma else (lambda c: np.asarray(c, dtype=np.float64))
    n = _unit(normal)
    if not options.two_sided:
        n = np.where(np.asarray(backfacing)[..., None] > 0.5, -n, n)
    v = _unit(np.broadcast_to(options.camera_axis, n.shape)) if options.viewer == "INFINITE" else _unit(incoming)
    p = material.shininess
    phong = options.specular_model == "PHONG"
    diffuse_sum = np.zeros_like(n)
    specular_sum = np.zeros_like(n)
    for light in lights:
        to_light = (np.broadcast_to(np.asarray(light.axis, dtype=np.float64), n.shape) if light.kind == "SUN"
                    else np.asarray(light.location, dtype=np.float64) - position)
        l = _unit(to_light)
        intensity = light_intensity(light, to_light, options)
        color = encode(light.color)
        n_dot_l = _dot(n, l)
        diffuse_sum += color * intensity * np.maximum(n_dot_l, 0.0) * light.diffuse_factor
        if phong:
            r = 2.0 * n_dot_l * n - l
            cosine = _dot(r, v)
        else:
            cosine = _dot(n, _unit(v + l))
        lobe = np.maximum(cosine, 0.0) ** p
        if options.gate_specular:
            lobe = np.where(n_dot_l > 0.0, lobe, 0.0)
        specular_sum += color * intensity * lobe * light.specular_factor
    if options.normalize:
        specular_sum *= (p + 2.0) / (2.0 * np.pi) if phong else (p + 8.0) / (8.0 * np.pi)
    terms = options.terms
    shape = n.shape
    ambient = np.broadcast_to(encode(material.ambient) * encode(material.ambient_light), shape)
    ambient = ambient * ("AMBIENT" in terms)
    diffuse = encode(material.diffuse) * diffuse_sum * ("DIFFUSE" in terms)
    specular = encode(material.specular) * specular_sum * ("SPECULAR" in terms)
    total = ambient + diffuse + specular + encode(material.emission)
    color = srgb_decode(np.clip(total, 0.0, 1.0)) if gamma else total
    return {"ambient": ambient, "diffuse": diffuse, "specular": specular, "color": color}
