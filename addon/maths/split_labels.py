"""The split's labels ("Normal Vision" | what the pass shows) as the colour pass draws them:
the built-in 3x5 font (sheet.py), white with a one-pixel black outline, at the BOTTOM corners
of the image, each clipped to its side of the split.

Bottom, not top: in the 3D view's default layout the toolbar (the tool shelf) overlaps the
top-left of the view and the navigation gizmo its top-right, and both are drawn over the
viewport compositor's image, so labels at the top corners were partly hidden there; nothing
of the default layout sits in the bottom corners (only the Adjust Last Operation panel, for a
moment after an operator, at the bottom left). In renders the labels are captions under each
side, as readable as at the top.

Label images are RGBA float arrays, row 0 at the TOP, premultiplied (ink and outline are
opaque, the rest transparent). :func:`overlay` is the reference the render tests compare
with; node_groups/color_pass.py draws the same with nodes.
"""

import numpy as np

from . import sheet

WIDTH_PER_FONT_PIXEL = 480
"""The text grows one step for every this many pixels of image width: 1 font pixel a pixel
below 960 wide, 4 at 1920 (glyphs 12 x 20 pixels)."""
MARGIN = 2
"""Font pixels between a label and the image's bottom edge and its own side edge."""


def font_scale(width: int) -> int:
    """Image pixels per font pixel for an image this many pixels wide."""
    return max(1, width // WIDTH_PER_FONT_PIXEL)


def label_image(text: str) -> np.ndarray:
    """The text as an RGBA image: white glyphs, a black outline one font pixel wide around them."""
    ink = np.pad(sheet.text_mask([text]), 1)
    height, width = ink.shape
    padded = np.pad(ink, 1)
    outlined = np.zeros_like(ink)
    for dy in range(3):
        for dx in range(3):
            outlined |= padded[dy:dy + height, dx:dx + width]
    image = np.zeros((height, width, 4))
    image[outlined, 3] = 1.0
    image[ink, :3] = 1.0
    return image


def atlas(texts) -> tuple:
    """Both labels side by side in one image (what the pass's graph reads): (the RGBA image,
    row 0 top, one label high; each label's (x in it, width))."""
    labels = [label_image(text) for text in texts]
    boxes = [(0, labels[0].shape[1]), (labels[0].shape[1], labels[1].shape[1])]
    return np.concatenate(labels, axis=1), boxes


def placements(width: int, height: int, right_label_width: int, label_height: int) -> list:
    """(x, y) of each label's top-left image pixel (row 0 top) in a width x height image: the
    first at the bottom-left corner, the second (right_label_width font pixels wide)
    right-aligned at the bottom-right corner, both label_height font pixels high, MARGIN font
    pixels in from the bottom and side edges."""
    scale = font_scale(width)
    y = height - (MARGIN + label_height) * scale
    return [(MARGIN * scale, y), (width - (MARGIN + right_label_width) * scale, y)]


def overlay(image: np.ndarray, texts, split_column: int) -> np.ndarray:
    """image (H x W x C, row 0 top, display values) with the two labels over it, the first
    clipped to the columns left of split_column, the second to the rest."""
    height, width = image.shape[:2]
    scale = font_scale(width)
    labels = [label_image(text) for text in texts]
    result = image.astype(np.float64).copy()
    sides = (slice(0, split_column), slice(split_column, width))
    corners = placements(width, height, labels[1].shape[1], labels[0].shape[0])
    for label, (x, y), side in zip(labels, corners, sides):
        scaled = np.kron(label, np.ones((scale, scale, 1)))
        layer = np.zeros((height, width, 4))
        rows, columns = scaled.shape[:2]
        top, left = max(y, 0), max(x, 0)
        bottom, right = min(y + rows, height), min(x + columns, width)
        layer[top:bottom, left:right] = scaled[top - y:bottom - y, left - x:right - x]
        clipped = np.zeros_like(layer)
        clipped[:, side] = layer[:, side]
        alpha = clipped[..., 3:]
        result[..., :3] = clipped[..., :3] + result[..., :3] * (1.0 - alpha)
    return result
