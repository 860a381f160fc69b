"""sRGB encode and decode (IEC 61966-2-1) as shader node groups, per component.

Used by the Blinn-Phong group's GAMMA shading space; the constants are the standard's.
"""

from ..addon.maths import srgb as srgb_math
from .builder import GroupSpec, Socket

ENCODE_NAME = "Shading Lab sRGB Encode"
DECODE_NAME = "Shading Lab sRGB Decode"


def _encode_graph(g):
    c = g.vmath("MAXIMUM", g.input("Color"), (0.0, 0.0, 0.0))
    low = g.vmath("SCALE", c, scale=srgb_math.SRGB_LINEAR_SLOPE)
    exponent = 1.0 / srgb_math.SRGB_EXPONENT
    high = g.vmath(
        "MULTIPLY_ADD",
        g.vmath("POWER", c, (exponent,) * 3),
        (1.0 + srgb_math.SRGB_OFFSET,) * 3,
        (-srgb_math.SRGB_OFFSET,) * 3,
    )
    g.output(Color=g.mix("VECTOR", _above(g, c, srgb_math.SRGB_LINEAR_THRESHOLD), low, high, per_component=True))


def _decode_graph(g):
    v = g.vmath("MAXIMUM", g.input("Color"), (0.0, 0.0, 0.0))
    low = g.vmath("SCALE", v, scale=1.0 / srgb_math.SRGB_LINEAR_SLOPE)
    shifted = g.vmath(
        "MULTIPLY_ADD",
        v,
        (1.0 / (1.0 + srgb_math.SRGB_OFFSET),) * 3,
        (srgb_math.SRGB_OFFSET / (1.0 + srgb_math.SRGB_OFFSET),) * 3,
    )
    high = g.vmath("POWER", shifted, (srgb_math.SRGB_EXPONENT,) * 3)
    threshold = srgb_math.SRGB_ENCODED_THRESHOLD
    g.output(Color=g.mix("VECTOR", _above(g, v, threshold), low, high, per_component=True))


def _above(g, c, threshold):
    """Per component 1 where c > threshold, 0 below (0.5 exactly at it, where both pieces agree)."""
    sign = g.vmath("SIGN", g.vmath("SUBTRACT", c, (threshold,) * 3))
    return g.vmath("MULTIPLY_ADD", sign, (0.5,) * 3, (0.5,) * 3)


def _spec(spec_id, name, graph, description):
    return GroupSpec(
        id=spec_id,
        name=name,
        version=1,
        tree_type="ShaderNodeTree",
        inputs=(Socket("Color", "COLOR", (0.5, 0.5, 0.5, 1.0), description="Scene-linear colour"),),
        outputs=(Socket("Color", "COLOR", description=description),),
        graph=graph,
        description=description,
    )


ENCODE = _spec("srgb_encode", ENCODE_NAME, _encode_graph, "Piecewise sRGB encoding of each component")
DECODE = _spec("srgb_decode", DECODE_NAME, _decode_graph, "Piecewise sRGB decoding of each component")
