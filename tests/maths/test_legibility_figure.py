"""The legibility figure (addon/maths/legibility_figure.py) on a synthetic two-region image:
panels in order, the confusable regions outlined only where a deficiency confuses them, their
pair number written on them, and the normal panel the image's own sRGB codes."""

import numpy as np

from shading_lab.addon.maths import legibility, legibility_figure, regions, sheet

ORANGE, GREEN = (0.9, 0.5, 0.05), (0.36, 0.67, 0.05)  # confusable for PROTAN and DEUTAN only
HEIGHT, WIDTH = 20, 30


def two_regions():
    image = np.zeros((HEIGHT, WIDTH, 3))
    labels = np.zeros((HEIGHT, WIDTH), dtype=np.int64)
    image[2:18, 2:14], labels[2:18, 2:14] = ORANGE, 1
    image[2:18, 16:28], labels[2:18, 16:28] = GREEN, 2
    found = regions.region_statistics(image, labels, {1: "Orange", 2: "Green"})
    return image, labels, legibility.legibility_report(found)


def srgb_codes_by_hand(rgb):
    """IEC 61966-2-1's encoding, rounded to 8 bits (independent of srgb.py)."""
    rgb = np.asarray(rgb)
    encoded = np.where(rgb <= 0.0031308, 12.92 * rgb, 1.055 * rgb ** (1 / 2.4) - 0.055)
    return np.floor(255 * encoded + 0.5).astype(np.uint8)


def test_normal_panel_is_the_image_and_not_outlined():
    image, labels, report = two_regions()
    tile = legibility_figure.panel(image, labels, report, legibility.NORMAL)
    assert (tile[labels == 1] == srgb_codes_by_hand(ORANGE)).all()
    assert (tile[labels == 2] == srgb_codes_by_hand(GREEN)).all()


def test_confusable_regions_outlined_and_numbered_only_where_confused():
    image, labels, report = two_regions()
    assert report["pairs"][0]["confusable"] == {"PROTAN": True, "DEUTAN": True, "TRITAN": False}
    outline = np.all(legibility_figure.panel(image, labels, report, "DEUTAN") == legibility_figure.OUTLINE, axis=-1)
    expected = np.zeros_like(outline)
    for region in (labels == 1, labels == 2):
        ys, xs = np.nonzero(region)
        box = np.zeros_like(outline)
        box[ys.min():ys.max() + 1, xs.min():xs.max() + 1] = True
        interior = np.zeros_like(outline)
        interior[ys.min() + 1:ys.max(), xs.min() + 1:xs.max()] = True
        expected |= box & ~interior
    assert (outline == expected).all()
    tritan = legibility_figure.panel(image, labels, report, "TRITAN")
    assert not np.all(tritan == legibility_figure.OUTLINE, axis=-1).any()
    deutan = legibility_figure.panel(image, labels, report, "DEUTAN")
    ink = np.all(deutan == legibility_figure.NUMBER_INK, axis=-1)
    one = sheet.text_mask(["1"])
    assert ink.sum() == 2 * one.sum()  # "1" (the pair's number) on each of the two regions


def test_figure_has_a_panel_per_vision_side_by_side():
    image, labels, report = two_regions()
    names = {vision: [vision] for vision in ("NORMAL", "PROTAN", "DEUTAN", "TRITAN")}
    composed = legibility_figure.figure(image, labels, report, names)
    assert composed.shape[1] >= 4 * WIDTH
    normal = legibility_figure.panel(image, labels, report, "NORMAL")
    found = [(x, y) for y in range(composed.shape[0] - HEIGHT + 1) for x in range(composed.shape[1] - WIDTH + 1)
             if (composed[y:y + HEIGHT, x:x + WIDTH] == normal).all()]
    assert found and found[0][0] < composed.shape[1] // 4  # the normal panel first, on the left
