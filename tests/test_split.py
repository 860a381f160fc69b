"""The colour pass's split (compare=...): the image without the pass on the left, with it on
the right, a two-pixel divider between them, rendered and read back as 8-bit codes. The two
halves are checked against renders of the same scene without the split (the pass off and
the pass on), so every pixel but the divider's is what the split promises, exactly."""

import math

import bpy

import numpy as np
import pytest

import helpers
from conftest import extension_module

pass_spec = extension_module("node_groups.color_pass")
pass_params = extension_module("addon.params.color_pass")
color_pass = extension_module("addon.scene.color_pass")
split_labels = extension_module("addon.maths.split_labels")

WIDTH, HEIGHT = 64, 16
SETTINGS = dict(encoding="LINEAR", deficiency="DEUTAN")
"""A pass that changes every colour of the scene below (so the halves tell themselves apart)."""


def random_colors(width=WIDTH, height=HEIGHT):
    rng = np.random.default_rng(15)
    return rng.uniform(0.05, 0.95, size=(height, width, 3))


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



@pytest.mark.parametrize("settings, position, size", [
    (dict(deficiency="DEUTAN", method="VIENOT1999"), 0.5, (WIDTH, HEIGHT)),
    (dict(deficiency="PROTAN", severity=0.6), 0.3, (WIDTH, HEIGHT)),
    (dict(encoding="GAMMA", storage_bits=4), 0.4, (960, 24)),  # font scale 2: 2 x 2 pixels a font pixel
])
def test_the_labels_name_each_side_and_are_the_rasterised_text(api, scene, settings, position, size):
    """Every pixel is the reference overlay of the rasterised labels (addon/maths/split_labels.py)
    over the two halves, exactly: the text's own pixels where it is, the image elsewhere."""
    helpers.known_colors_scene(scene, random_colors(*size))
    without = codes(scene, "labels-without")
    api.color_pass(scene, **settings)
    with_pass = codes(scene, "labels-with")
    api.color_pass(scene, compare=position, split_labels=True, **settings)
    labelled = codes(scene, "labels")
    column = math.ceil(position * size[0])
    halves = np.concatenate([without[:, :column], with_pass[:, column:]], axis=1) / 255.0
    texts = pass_params.split_label_texts(color_pass.state(scene)["settings"])
    expected = np.floor(split_labels.overlay(halves, texts, column) * 255.0 + 0.5)
    dark, light = pass_spec.DIVIDER_CODES
    expected[:, column - 1], expected[:, column] = dark, light
    mismatch = np.argwhere(np.any(labelled != expected, axis=-1))
    assert mismatch.size == 0, f"{len(mismatch)} pixels differ, first at (row, column) {mismatch[:5].tolist()}"
    assert np.any(labelled[:, :column - 1] != without[:, :column - 1]), "the left label shows"
    assert np.any(labelled[:, column + 1:] != with_pass[:, column + 1:]), "the right label shows"


def test_a_saved_file_renders_the_labels_and_divider_without_the_addon(api, scene, tmp_path):
    """The labels' image is packed in the file and the graph needs no Python: a farm (a fresh
    Blender without the add-on, auto-run off; tests/scripts/render_file.py) renders it the same."""
    helpers.exact_cycles(scene, WIDTH, HEIGHT)
    material, tree = helpers.new_material("Green")
    emission = tree.nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (0.1, 0.6, 0.2, 1.0)
    tree.links.new(emission.outputs[0], tree.nodes.new("ShaderNodeOutputMaterial").inputs["Surface"])
    helpers.add_plane(scene, material, size=4.0)
    helpers.add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=2.0)
    api.color_pass(scene, deficiency="DEUTAN", compare=0.5, split_labels=True)
    ours, _ = helpers.render_codes(scene, "labels-ours")
    assert color_pass.state(scene) and scene[color_pass.LABELS_KEY].packed_file is not None
    blend = tmp_path / "labels.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(blend), copy=True)
    farm = tmp_path / "labels-farm.png"
    helpers.run_blender("render_file.py", blend, farm)
    assert np.array_equal(helpers.load_pixels(farm)[..., :3], ours)
    assert np.any(ours[:, :WIDTH // 2 - 1] != ours[0, 0]), "the left label is in the image (the top left is clear)"


def images():
    """The file's images but Blender's own (4.5 makes a "Viewer Node" image when a compositor is updated)."""
    return {image for image in bpy.data.images if image.type not in ("COMPOSITING", "RENDER_RESULT")}


def test_the_labels_image_comes_and_goes_with_the_labels(api, scene):
    helpers.known_colors_scene(scene, random_colors())
    before = images()
    api.color_pass(scene, compare=0.5, split_labels=True)
    (added,) = images() - before
    assert scene[color_pass.LABELS_KEY] == added and added.packed_file is not None
    api.color_pass(scene, compare=0.5, split_labels=False)
    assert images() == before and color_pass.LABELS_KEY not in scene
    api.color_pass(scene, compare=0.5, split_labels=True, deficiency="TRITAN")
    api.color_pass(scene, compare=None, split_labels=True)  # no split: nothing to label
    assert images() == before
    api.color_pass(scene, compare=0.5, split_labels=True)
    api.remove_color_pass(scene)
    assert images() == before and color_pass.LABELS_KEY not in scene


def test_a_record_saved_before_split_labels_still_applies(api, scene):
    """A 0.2.0 file's pass record has no split_labels; the batch re-applies records as they are."""
    import json

    helpers.known_colors_scene(scene, random_colors())
    api.color_pass(scene, compare=0.5, deficiency="DEUTAN")
    record = color_pass.state(scene)
    del record["settings"]["split_labels"]
    scene[color_pass.STATE_KEY] = json.dumps(record)
    color_pass.apply(scene, record["settings"])
    assert color_pass.state(scene)["settings"]["split_labels"] is False
    assert color_pass.LABELS_KEY not in scene
