"""The colour pass's split (compare=...): the image without the pass on the left, with it on
the right, a two-pixel divider between them, rendered and read back as 8-bit codes. The two
halves are checked against renders of the same scene without the split (the pass off and
the pass on), so every pixel but the divider's is what the split promises, exactly."""

import math

import numpy as np
import pytest

import helpers
from conftest import extension_module

pass_spec = extension_module("node_groups.color_pass")

WIDTH, HEIGHT = 64, 16
SETTINGS = dict(encoding="LINEAR", deficiency="DEUTAN")
"""A pass that changes every colour of the scene below (so the halves tell themselves apart)."""


def random_colors():
    rng = np.random.default_rng(15)
    return rng.uniform(0.05, 0.95, size=(HEIGHT, WIDTH, 3))


def codes(scene, name):
    pixels, _ = helpers.render_codes(scene, name)
    return np.floor(pixels * 255.0 + 0.5)


@pytest.fixture
def halves(api, scene):
    """(scene, codes without the pass, codes with it, over the whole width)."""
    helpers.known_colors_scene(scene, random_colors())
    without = codes(scene, "split-without")
    api.color_pass(scene, **SETTINGS)
    with_pass = codes(scene, "split-with")
    assert np.abs(with_pass - without).max(axis=-1).min() > 0, "the pass must change every pixel"
    return scene, without, with_pass


@pytest.mark.parametrize("position", [0.25, 0.5, 0.71])
def test_the_split_shows_both_halves_and_a_divider_between(api, halves, position):
    scene, without, with_pass = halves
    api.color_pass(scene, compare=position, **SETTINGS)
    split = codes(scene, f"split-{position}")
    column = math.ceil(position * WIDTH)  # the split column: the first pixel whose left edge is at or right of it
    dark, light = pass_spec.DIVIDER_CODES
    assert np.array_equal(split[:, :column - 1], without[:, :column - 1]), "left of the divider: without the pass"
    assert np.all(split[:, column - 1] == dark), "the left side's last column: the divider's dark line"
    assert np.all(split[:, column] == light), "the split column: the divider's light line"
    assert np.array_equal(split[:, column + 1:], with_pass[:, column + 1:]), "right of the divider: with the pass"

