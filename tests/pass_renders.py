"""Rendering test colours through the colour pass and the 8-bit codes they should give, shared
by the pass's pixel tests (test_cvd_pass.py, test_daltonize_pass.py)."""

import numpy as np

import helpers
from conftest import extension_module

colour = extension_module("addon.maths.colour_science").import_colour()


def render(api, scene, name, exr=False, **settings):
    """The pass's output for every test colour: 8-bit codes (N, 3), or EXR linear values."""
    api.color_pass(scene, **settings)
    if exr:
        pixels, _ = helpers.render(scene, name)
        return pixels[..., :3].reshape(-1, 3).astype(np.float64)
    pixels, _ = helpers.render_codes(scene, name)
    return np.floor(pixels.reshape(-1, 3) * 255.0 + 0.5)


def codes_of(linear):
    """colour-science's sRGB encoding of linear values clipped to [0, 1], rounded to 8-bit codes."""
    return np.floor(255.0 * colour.cctf_encoding(np.clip(linear, 0.0, 1.0), function="sRGB") + 0.5)
