"""The colour pass: a compositor group that shows sRGB and gamma encoding, their classic
mistakes, storage quantisation and colour-vision deficiencies on any render.

Input ``Image`` is the render; for any view but a plain 'Standard' it comes display-encoded,
from the view-transform nodes in front of the group (``encoded_input``). Every pixel's
display-linear value x (clip(srgb_decode(Image), 0, 1), or clip(Image, 0, 1)) is then
  1. seen by the chosen colour-vision model (a 3x3 matrix, or Brettel's two half-planes), or
     daltonized for it (addon/maths/daltonize.py: I + M (I - S) for each of those matrices S,
     in the same form; clipped to [0, 1] as daltonize_linear clips),
  2. stored with N bits in LINEAR or SRGB storage encoding (N = 0: not quantised),
  3. shown with the chosen encoding, giving the display code c,
and the group outputs srgb_decode(c), so that the scene's 'Standard' view writes c (written
without the decode where it cancels an encode: exact, and cheaper), with the input's alpha
(the maths nodes work on RGB and would make it 1: a transparent background, such as Material
Preview's in the viewport, would turn black).

With a split (``compare``) the left shows the input unprocessed, with a two-pixel divider at
the split and, with ``labels``, the sides' names at the bottom corners (clear of the 3D
view's toolbar and navigation gizmo; addon/maths/split_labels.py says why), read from a packed
image (split_labels.py draws them) at the pixel's position: all of it in the
graph, so the viewport compositor and a render farm without the add-on show the same.

The graph is generated for the pass's settings (only the steps in use), so the numbers it
holds are the pass's own and nothing is computed that is not shown.
"""

from ..addon import compat
from ..addon.maths import split_labels as labels_math
from ..addon.maths import srgb as srgb_math
from .builder import GroupSpec, Socket
from .srgb import decode, encode

COLOR_PASS_NAME = "Shading Lab Color Pass"

_ZERO = (0.0, 0.0, 0.0)
_ONE = (1.0, 1.0, 1.0)

DIVIDER_CODES = (32, 224)
"""The split's divider: 8-bit display codes of its two columns, dark on the left side's last
column, light on the right side's first (the split column), so it shows on light and on dark
images alike."""


def clip01(g, color):
    return g.vmath("MINIMUM", g.vmath("MAXIMUM", color, _ZERO), _ONE)


def apply_matrix(g, matrix, color):
    """matrix @ color, one dot product per row."""
    rows = [g.vmath("DOT_PRODUCT", color, tuple(row)) for row in matrix]
    return g.combine_xyz(*rows).out


def _vision(g, x, cvd):
    matrix_1, matrix_2, normal = cvd
    first = apply_matrix(g, matrix_1, x)
    if matrix_2 is None:
        return first
    second = apply_matrix(g, matrix_2, x)
    behind = g.math("LESS_THAN", g.vmath("DOT_PRODUCT", x, tuple(normal)), 0.0)
    return g.mix("VECTOR", behind, first, second)


def _quantize(g, x, bits, storage_encoding):
    levels = float(2**bits - 1)
    stored = encode(g, x) if storage_encoding == "SRGB" else x
    codes = g.vmath("FLOOR", g.vmath("MULTIPLY_ADD", stored, (levels,) * 3, (0.5,) * 3))
    quantized = g.vmath("SCALE", codes, scale=1.0 / levels)
    return decode(g, quantized) if storage_encoding == "SRGB" else quantized


def _shown(g, q, encoding, gamma, difference_gain):
    """srgb_decode(code) for the encoding's display code of q."""
    if encoding == "SRGB":
        return q
    if encoding == "DOUBLE":
        return encode(g, q)
    if encoding == "LINEAR":
        return decode(g, q)
    power = g.vmath("POWER", q, (1.0 / gamma,) * 3)
    if encoding == "GAMMA":
        return decode(g, power)
    difference = g.vmath("ABSOLUTE", g.vmath("SUBTRACT", encode(g, q), power))
    return decode(g, clip01(g, g.vmath("SCALE", difference, scale=difference_gain)))


def _step(g, alpha, compare):
    """0 left of the split, 1 right of it: a Split node like the comparison's, so its columns are the same."""
    zeros = g.math("MULTIPLY", alpha, 0.0)
    inputs, properties = compat.split_node_settings(left=zeros, right=g.math("ADD", zeros, 1.0), position=compare)
    return g.add("CompositorNodeSplit", inputs, **properties).out


def _divider(g, image, alpha, step):
    """image with the divider's two columns either side of the split. Their masks are the step
    minus the step moved one pixel; the divider's colours are premultiplied by the input's
    alpha, so a transparent background stays transparent."""
    right = g.add("CompositorNodeTranslate", {"Image": step, "X": 1.0}).out
    light = g.vmath("SUBTRACT", step, right)  # 1 on the split column only
    left = g.add("CompositorNodeTranslate", {"Image": light, "X": -1.0}).out
    for column, code in zip((left, light), DIVIDER_CODES):
        color = g.vmath("SCALE", (float(srgb_math.srgb_decode(code / 255.0)),) * 3, scale=alpha)
        image = g.mix("VECTOR", column, image, color, per_component=True)
    return image


def _labels(g, image, alpha, step, labels):
    """image with the split's labels over it, as addon/maths/split_labels.overlay draws them.

    labels: (the atlas image, its (width, height), and each label's (x in the atlas, width));
    the labels are one line high, the atlas's height. Each pixel finds its font pixel in the
    label's box at its corner (the font scale from the image's own width), reads that texel
    of the atlas with the nearest texel, and is the texel over the image (premultiplied).
    """
    atlas, (atlas_width, height), boxes = labels
    texture = g.add("CompositorNodeImage", image=atlas)["Image"]
    size = g.add("ShaderNodeSeparateXYZ", {"Vector": g.add("CompositorNodeImageInfo", {"Image": image})["Dimensions"]})
    pixel = g.add("CompositorNodeImageCoordinates", {"Image": image})["Pixel"]
    scale = g.math("MAXIMUM", g.math("FLOOR", g.math("DIVIDE", size["X"], labels_math.WIDTH_PER_FONT_PIXEL)), 1.0)
    margin = g.math("MULTIPLY", scale, labels_math.MARGIN)  # from the bottom edge (pixel y is up) and the sides
    step_value = g.add("CompositorNodeSeparateColor", {"Image": step})["Red"]
    sides = (g.math("SUBTRACT", 1.0, step_value), step_value)
    right_width = boxes[1][1]
    lefts = (margin,  # split_labels.placements: bottom left, bottom right right-aligned
             g.math("SUBTRACT", size["X"], g.math("MULTIPLY", scale, labels_math.MARGIN + right_width)))
    for (offset, width), side, left in zip(boxes, sides, lefts):
        corner = g.combine_xyz(left, margin).out
        texel = g.add("ShaderNodeSeparateXYZ", {"Vector": g.vmath("FLOOR", g.vmath(
            "DIVIDE", g.vmath("SUBTRACT", pixel, corner), g.combine_xyz(scale, scale, 1.0).out))})
        inside = side
        for axis, extent in (("X", width), ("Y", height)):
            inside = g.math("MULTIPLY", inside, g.math("GREATER_THAN", texel[axis], -0.5))
            inside = g.math("MULTIPLY", inside, g.math("LESS_THAN", texel[axis], extent - 0.5))
        uv = g.combine_xyz(g.math("DIVIDE", g.math("ADD", texel["X"], offset + 0.5), atlas_width),
                           g.math("DIVIDE", g.math("ADD", texel["Y"], 0.5), height), 1.0).out
        inputs, properties = compat.map_uv_settings(image=texture, uv=uv)
        sample = g.add("CompositorNodeMapUV", inputs, **properties).out
        weight = g.math("MULTIPLY", inside, alpha)
        cover = g.math("MULTIPLY", g.add("CompositorNodeSeparateColor", {"Image": sample})["Alpha"], weight)
        image = g.vmath("MULTIPLY_ADD", image, g.math("SUBTRACT", 1.0, cover), g.vmath("SCALE", sample, scale=weight))
    return image


def _color_pass_graph(g, *, encoded_input, encoding, gamma, difference_gain, storage_bits, storage_encoding, cvd,
                      cvd_label, compare, labels=None):
    if encoded_input:
        g.frame("Display-linear x = clip(srgb_decode(image))")
        unprocessed = decode(g, g.input("Image"))
    else:
        g.frame("Display-linear x = clip(image)")
        unprocessed = g.input("Image")
    x = clip01(g, unprocessed)
    if cvd is not None:
        g.frame(f"Colour vision: {cvd_label}")
        x = clip01(g, _vision(g, x, cvd))
    if storage_bits:
        g.frame(f"Storage: {storage_bits}-bit {storage_encoding}")
        x = _quantize(g, x, storage_bits, storage_encoding)
    g.frame(f"Encoding: {encoding}")
    shown = _shown(g, x, encoding, gamma, difference_gain)
    if compare is not None:
        g.frame("Comparison: without the pass | with it")
        inputs, properties = compat.split_node_settings(left=unprocessed, right=shown, position=compare)
        shown = g.add("CompositorNodeSplit", inputs, **properties).out
    alpha = g.add("CompositorNodeSeparateColor", {"Image": g.input("Image")})["Alpha"]
    if compare is not None:
        step = _step(g, alpha, compare)
        if labels is not None:
            g.frame("Labels of the split's sides")
            shown = _labels(g, shown, alpha, step, labels)
        g.frame("Divider at the split")
        shown = _divider(g, shown, alpha, step)
    inputs, properties = compat.set_alpha_settings(color=shown, alpha=alpha)
    g.output(Image=g.add("CompositorNodeSetAlpha", inputs, **properties).out)


COLOR_PASS = GroupSpec(
    id="color_pass",
    name=COLOR_PASS_NAME,
    version=4,
    tree_type="CompositorNodeTree",
    inputs=(Socket("Image", "COLOR", (0.0, 0.0, 0.0, 1.0),
                   description="The render (display-encoded when a view transform node comes first)"),),
    outputs=(Socket("Image", "COLOR", description="Scene-linear values the Standard view writes as the codes shown"),),
    graph=_color_pass_graph,
    description="Shading Lab colour pass: sRGB/gamma encoding, storage quantisation, colour-vision deficiency "
                "(simulated or daltonized)",
)
