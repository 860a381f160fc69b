"""Reference data shared by the CVD tests: the test colours and DaltonLens 0.1.5's output."""


import numpy as np

from shading_lab.addon.maths import srgb

TOLERANCE_CODES_VIENOT_VS_DALTONLENS = 2
TOLERANCE_CODES_BRETTEL_VS_DALTONLENS = 2


def cube_and_greys():
    """A 16x16x16 cube of 8-bit sRGB codes plus the 256 greys, uint8 (N, 3)."""
    levels = np.linspace(0, 255, 16).astype(np.uint8)
    cube = np.stack(np.meshgrid(levels, levels, levels, indexing="ij"), axis=-1)
    greys = np.repeat(np.arange(256, dtype=np.uint8)[:, np.newaxis], 3, axis=1)
    return np.concatenate([cube.reshape(-1, 3), greys])


CODES = cube_and_greys()
LINEAR = srgb.srgb_decode(CODES / 255)


def daltonlens_linear(simulator, deficiency):
    """DaltonLens 0.1.5's float output, before its truncating uint8 cast."""
    from daltonlens import convert, simulate

    linear = convert.linearRGB_from_sRGB(convert.as_float32(CODES[np.newaxis]))
    deficiency = simulate.Deficiency[deficiency]
    return simulator._simulate_cvd_linear_rgb(linear, deficiency, 1.0)[0]


# Minimum share of colours within 2 codes of DaltonLens 0.1.5 and the largest
# difference in codes, as measured on this cube (and on all 2^24 colours).
BRETTEL_VS_DALTONLENS_0_1_5 = {"PROTAN": (0.98, 16), "DEUTAN": (0.99, 9),
                               "TRITAN": (0.93, 21)}
