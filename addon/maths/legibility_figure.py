"""The legibility check's figure: the render under normal vision and under each deficiency
side by side (the sheet's labelled tiles), the regions of every confusable pair outlined in
each deficiency's panel, and the worst pairs' numbers (their 1-based place in the report's
"pairs") written on their regions.

Images are display-linear sRGB float arrays H x W x 3 with row 0 at the TOP; the figure is
uint8 sRGB codes for png_io.
"""

import numpy as np

from . import legibility, sheet, srgb

OUTLINE = (255, 0, 255)
"""Magenta: far from the colours that the deficiencies collapse (red-green, blue-yellow)."""
NUMBER_INK, NUMBER_BACKGROUND = (255, 255, 255), (0, 0, 0)
MAX_NUMBERED = 9
"""The worst pairs numbered in a panel (by CIEDE2000 under its deficiency, smallest first)."""


def _boundary(mask):
    """The pixels of mask with a 4-neighbour outside it (or at the image's edge)."""
    padded = np.pad(mask, 1, constant_values=False)
    inside = padded[:-2, 1:-1] & padded[2:, 1:-1] & padded[1:-1, :-2] & padded[1:-1, 2:]
    return mask & ~inside


def _anchor(mask):
    """The region's pixel nearest its centroid, (y, x)."""
    ys, xs = np.nonzero(mask)
    nearest = np.argmin((ys - ys.mean()) ** 2 + (xs - xs.mean()) ** 2)
    return int(ys[nearest]), int(xs[nearest])


def _write(tile, text, y, x):
    """Draw text centred on (y, x), white on a black box, kept inside the tile."""
    mask = sheet.text_mask([text])
    height, width = mask.shape[0] + 2, mask.shape[1] + 2
    top = min(max(y - height // 2, 0), tile.shape[0] - height)
    left = min(max(x - width // 2, 0), tile.shape[1] - width)
    if top < 0 or left < 0:
        return  # the tile is smaller than the number
    tile[top:top + height, left:left + width] = NUMBER_BACKGROUND
    tile[top + 1:top + height - 1, left + 1:left + width - 1][mask] = NUMBER_INK


def worst_pairs(report, deficiency) -> list:
    """The (number, pair) of the pairs confusable for deficiency, worst (smallest CIEDE2000
    under it) first, at most MAX_NUMBERED."""
    confusable = [(number, pair) for number, pair in enumerate(report["pairs"], start=1)
                  if pair["confusable"][deficiency]]
    return sorted(confusable, key=lambda item: item[1]["delta_e"][deficiency])[:MAX_NUMBERED]


def panel(image, labels, report, deficiency):
    """One tile: the image as the deficiency shows it (legibility.NORMAL: as it is), uint8,
    with the confusable regions outlined and numbered."""
    settings = report["settings"]
    seen = legibility.simulate_display(image, deficiency, settings["severity"], settings["method"])
    tile = srgb.code8(srgb.srgb_encode(seen)).astype(np.uint8)
    if deficiency == legibility.NORMAL:
        return tile
    label_of = {region["name"]: region["label"] for region in report["regions"]}
    numbers = {}
    for number, pair in worst_pairs(report, deficiency):
        for name in (pair["a"], pair["b"]):
            numbers.setdefault(name, []).append(str(number))
    masks = {name: labels == label_of[name] for name in numbers}
    for mask in masks.values():
        tile[_boundary(mask)] = OUTLINE
    for name, mask in masks.items():
        _write(tile, ",".join(numbers[name]), *_anchor(mask))
    return tile


def figure(image, labels, report, panel_labels):
    """The figure (uint8 H x W x 3): a panel for NORMAL and each of the report's deficiencies,
    each captioned by panel_labels[vision] (lines) and, under a deficiency, its confusable
    pairs' numbers or "legible"."""
    visions = [legibility.NORMAL] + report["settings"]["deficiencies"]
    tiles, captions = [], []
    for vision in visions:
        tiles.append(panel(image, labels, report, vision))
        caption = list(panel_labels[vision])
        if vision != legibility.NORMAL:
            worst = [str(number) for number, _pair in worst_pairs(report, vision)]
            caption.append("confusable " + " ".join(worst) if worst else "legible")
        captions.append(caption)
    scale = 2 if tiles[0].shape[1] >= 240 else 1
    composed, _cells = sheet.compose(tiles, captions, columns=len(tiles), scale=scale)
    return composed
