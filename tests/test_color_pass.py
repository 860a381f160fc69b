"""The colour pass (sRGB / gamma / quantisation) in the compositor, checked on rendered pixels
against the contract computed with colour-science's own sRGB functions."""


import numpy as np
import pytest

import helpers
from conftest import extension_module

colour = extension_module("addon.maths.colour_science").import_colour()
compat = extension_module("addon.compat")

TOLERANCE_CODES = 1
"""The pass's 8-bit codes against the contract in float64: measured 1 code at a few channel values
(at most 3 of 1536) in half the modes, 0 in the rest, on 4.5.17, 5.0.1 and 5.2.2: the compositor
evaluates in float32, which moves values within about 1e-6 of a half code to the other side."""
WIDTH, HEIGHT = 32, 16


def known_linear_colors():
    """Every 8-bit code decoded to linear, then the darks densely, and a few values above 1;
    each channel a different arrangement of them, so colours are not all grey."""
    codes = colour.cctf_decoding(np.arange(256) / 255, function="sRGB")
    darks = np.linspace(0.0, 0.02, 256 - 4)
    values = np.concatenate([codes, darks, [1.0, 1.5, 3.0, 0.5]])
    rng = np.random.default_rng(7)
    rgb = np.stack([values, rng.permutation(values), values[::-1]], axis=-1)
    return rgb.reshape(HEIGHT, WIDTH, 3)


def encode(x):
    return colour.cctf_encoding(x, function="sRGB")


def decode(v):
    return colour.cctf_decoding(v, function="sRGB")


def contract(x, encoding="SRGB", gamma=2.2, difference_gain=10.0, storage_bits=0, storage_encoding="SRGB"):
    """The issue's contract for an 8-bit PNG, in colour-science's sRGB functions."""
    x = np.clip(x, 0.0, 1.0)
    if storage_bits:
        levels = 2**storage_bits - 1
        if storage_encoding == "LINEAR":
            x = np.floor(x * levels + 0.5) / levels
        else:
            x = decode(np.floor(encode(x) * levels + 0.5) / levels)
    code = {
        "SRGB": lambda: encode(x),
        "GAMMA": lambda: x ** (1.0 / gamma),
        "LINEAR": lambda: x,
        "DOUBLE": lambda: encode(encode(x)),
        "DIFFERENCE": lambda: np.clip(np.abs(encode(x) - x ** (1.0 / gamma)) * difference_gain, 0.0, 1.0),
    }[encoding]()
    return np.floor(255.0 * code + 0.5)


def assert_codes(actual_unit, expected_codes, name):
    actual = np.floor(actual_unit * 255.0 + 0.5)
    difference = np.abs(actual - expected_codes)
    assert difference.max() <= TOLERANCE_CODES, (
        f"{name}: {int((difference > TOLERANCE_CODES).sum())} channel values differ by more than "
        f"{TOLERANCE_CODES} code (max {difference.max():.0f})")


ENCODINGS = ["SRGB", "GAMMA", "LINEAR", "DOUBLE", "DIFFERENCE"]
STORAGE = [(0, "SRGB"), (2, "LINEAR"), (2, "SRGB"), (5, "LINEAR"), (5, "SRGB"), (8, "LINEAR"), (8, "SRGB")]


@pytest.mark.parametrize("storage_bits,storage_encoding", STORAGE)
@pytest.mark.parametrize("encoding", ENCODINGS)
def test_every_mode_follows_the_contract(api, scene, encoding, storage_bits, storage_encoding):
    rgb = helpers.known_colors_scene(scene, known_linear_colors())
    settings = dict(encoding=encoding, storage_bits=storage_bits, storage_encoding=storage_encoding)
    if encoding == "GAMMA":
        settings["gamma"] = 1.8
    api.color_pass(scene, **settings)
    codes, _ = helpers.render_codes(scene, f"pass-{encoding}-{storage_bits}-{storage_encoding}")
    assert_codes(codes, contract(rgb, **settings), f"{encoding} {storage_bits}-bit {storage_encoding}")


def test_pass_is_neutral_in_srgb_mode(api, scene):
    rgb = helpers.known_colors_scene(scene, known_linear_colors())
    plain, _ = helpers.render_codes(scene, "without-pass")
    api.color_pass(scene)
    with_pass, _ = helpers.render_codes(scene, "with-srgb-pass")
    assert_codes(with_pass, np.floor(plain * 255 + 0.5), "SRGB pass against no pass")
    assert_codes(plain, contract(rgb), "Blender's own Standard view")


@pytest.mark.parametrize("view", ["AgX", "Filmic"])
def test_other_view_transforms(api, scene, view):
    helpers.known_colors_scene(scene, known_linear_colors())
    scene.view_settings.view_transform = view
    reference, _ = helpers.render_codes(scene, f"{view}-reference", color_depth="16")  # decoded to linear
    api.color_pass(scene)
    srgb_mode, _ = helpers.render_codes(scene, f"{view}-srgb")
    assert_codes(srgb_mode, np.floor(255 * encode(np.clip(reference, 0, 1)) + 0.5), f"{view} SRGB mode")
    for settings in (dict(encoding="GAMMA"), dict(encoding="LINEAR", storage_bits=5, storage_encoding="LINEAR"),
                     dict(encoding="DOUBLE")):
        api.color_pass(scene, **dict(api_defaults(), **settings))
        codes, _ = helpers.render_codes(scene, f"{view}-{settings['encoding']}")
        assert_codes(codes, contract(reference, **settings), f"{view} {settings}")
    assert scene.view_settings.view_transform == "Standard"
    api.remove_color_pass(scene)
    assert scene.view_settings.view_transform == view


def api_defaults():
    return dict(encoding="SRGB", storage_bits=0, storage_encoding="SRGB")


SPLIT = 0.25
"""Off the middle, so a split mirrored left to right shows."""


def test_split_comparison(api, scene):
    rgb = helpers.known_colors_scene(scene, known_linear_colors())
    api.color_pass(scene, encoding="LINEAR", compare=SPLIT)
    codes, _ = helpers.render_codes(scene, "split")
    margin, line = 2, round(WIDTH * SPLIT)  # margin: the split line's own pixels
    left, right = slice(0, line - margin), slice(line + margin, WIDTH)
    assert_codes(codes[:, left], contract(rgb[:, left]), "left of the split: without the pass")
    assert_codes(codes[:, right], contract(rgb[:, right], encoding="LINEAR"), "right: with the pass")
