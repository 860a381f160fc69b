"""Colour pairs with known legibility verdicts, shared by the legibility, fix and daltonize tests.

All colours are display-linear sRGB. The red and the green have equal Rec.709 luminance and are
muted on purpose: a saturated red looks dark to a protanope, who then tells it from an
equally luminous green by lightness (pure red against a green of its luminance: CIEDE2000 18.5
under Viénot's protan model), so the red-green confusions of everyday objects are muted ones.
The green and the blue differ only along the S-cone axis, the direction along which Brettel's
tritan model projects (the separation plane contains that axis, so both use one half-plane):
a tritanope sees them as one colour.
"""

import numpy as np

REC709 = np.array([0.2126, 0.7152, 0.0722])

RED = np.array([0.70, 0.40, 0.35])
GREEN = np.array([0.45, (RED @ REC709 - REC709[0] * 0.45 - REC709[2] * 0.35) / REC709[1], 0.35])

# The S-cone direction in linear RGB, (LINEAR_RGB_FROM_LMS[:, 2] scaled to blue = 1), to 8 digits.
S_CONE_RGB = np.array([0.16830387, -0.16382519, 1.0])
TEAL_GREEN = np.array([0.0, 0.35, 0.2])
TRITAN_BLUE = TEAL_GREEN + 0.6 * S_CONE_RGB

BLACK = np.zeros(3)
WHITE = np.ones(3)

# No pair of these is confusable for any deficiency (CIEDE2000 >= 19.6 under each at severity 1).
NO_PROBLEM = {
    "black": BLACK,
    "white": WHITE,
    "grey": np.full(3, 0.18),
    "blue": np.array([0.05, 0.10, 0.80]),
    "orange": np.array([0.90, 0.30, 0.02]),
}


def regions(colors: dict, pixel_count=1000) -> list:
    """Report regions (as region_statistics returns them) of the named colours."""
    return [{"name": name, "pixel_count": pixel_count, "color": [float(c) for c in color]}
            for name, color in colors.items()]
