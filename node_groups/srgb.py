"""sRGB encode and decode (IEC 61966-2-1), per component, as graph snippets and shader groups.

:func:`encode` and :func:`decode` record the piecewise curves on any graph (shader or
compositor: both accept Vector Math and Mix nodes); the shader groups wrap them for the
Blinn-Phong group's GAMMA shading space. The constants are the standard's (addon/maths/srgb.py).
"""

from ..addon.maths import srgb as srgb_math
from .builder import GroupSpec, Socket

ENCODE_NAME = "Shading Lab sRGB Encode"
DECODE_NAME = "Shading Lab sRGB Decode"

_ZERO = (0.0, 0.0, 0.0)


def encode(g, color):
    """12.92 c for c <= 0.0031308, else 1.055 c^(1/2.4) - 0.055 (negative c clipped to 0)."""
    c = g.vmath("MAXIMUM", color, _ZERO)
    low = g.vmath("SCALE", c, scale=srgb_math.SRGB_LINEAR_SLOPE)
    high = g.vmath(
        "MULTIPLY_ADD",
        g.vmath("POWER", c, (1.0 / srgb_math.SRGB_EXPONENT,) * 3),
        (1.0 + srgb_math.SRGB_OFFSET,) * 3,
        (-srgb_math.SRGB_OFFSET,) * 3,
    )
    return g.mix("VECTOR", _above(g, c, srgb_math.SRGB_LINEAR_THRESHOLD), low, high, per_component=True)


def decode(g, color):
    """v / 12.92 for v <= 0.040449936 (srgb_math.SRGB_ENCODED_THRESHOLD), else ((v + 0.055) / 1.055)^2.4
    (negative v clipped to 0)."""
    v = g.vmath("MAXIMUM", color, _ZERO)
    low = g.vmath("SCALE", v, scale=1.0 / srgb_math.SRGB_LINEAR_SLOPE)
    shifted = g.vmath(
        "MULTIPLY_ADD",
        v,
        (1.0 / (1.0 + srgb_math.SRGB_OFFSET),) * 3,
        (srgb_math.SRGB_OFFSET / (1.0 + srgb_math.SRGB_OFFSET),) * 3,
    )
    high = g.vmath("POWER", shifted, (srgb_math.SRGB_EXPONENT,) * 3)
    return g.mix("VECTOR", _above(g, v, srgb_math.SRGB_ENCODED_THRESHOLD), low, high, per_component=True)


def _above(g, c, threshold):
    """Per component 1 where c > threshold, 0 below (0.5 exactly at it, where both pieces agree)."""
    sign = g.vmath("SIGN", g.vmath("SUBTRACT", c, (threshold,) * 3))
    return g.vmath("MULTIPLY_ADD", sign, (0.5,) * 3, (0.5,) * 3)


def _spec(spec_id, name, curve, description):
    return GroupSpec(
        id=spec_id,
        name=name,
        version=1,
        tree_type="ShaderNodeTree",
        inputs=(Socket("Color", "COLOR", (0.5, 0.5, 0.5, 1.0), description="Input colour"),),
        outputs=(Socket("Color", "COLOR", description=description),),
        graph=lambda g: g.output(Color=curve(g, g.input("Color"))),
        description=description,
    )


ENCODE = _spec("srgb_encode", ENCODE_NAME, encode, "Piecewise sRGB encoding of each component")
DECODE = _spec("srgb_decode", DECODE_NAME, decode, "Piecewise sRGB decoding of each component")
