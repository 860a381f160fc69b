"""The split labels' bitmap text (addon/maths/split_labels.py), against pixels drawn by hand."""

import numpy as np
import pytest

from shading_lab.addon.maths import split_labels

I_ALPHA = np.array([  # "I" (###, .#., .#., .#., ###) padded by one, its outline one pixel around
    [1, 1, 1, 1, 1],
    [1, 1, 1, 1, 1],
    [1, 1, 1, 1, 1],
    [0, 1, 1, 1, 0],
    [1, 1, 1, 1, 1],
    [1, 1, 1, 1, 1],
    [1, 1, 1, 1, 1],
], dtype=bool)
I_INK = np.zeros((7, 5), dtype=bool)
I_INK[1, 1:4] = I_INK[5, 1:4] = I_INK[1:6, 2] = True


@pytest.mark.parametrize("width, scale", [(64, 1), (959, 1), (960, 2), (1920, 4), (3840, 8)])
def test_the_font_grows_with_the_image_width(width, scale):
    assert split_labels.font_scale(width) == scale


def test_a_label_is_white_ink_in_a_black_outline_on_transparent():
    image = split_labels.label_image("I")
    assert image.shape == (7, 5, 4)
    assert np.array_equal(image[..., 3] == 1.0, I_ALPHA) and np.all(image[~I_ALPHA] == 0.0)
    assert np.all(image[I_INK] == 1.0)
    assert np.all(image[I_ALPHA & ~I_INK][:, :3] == 0.0)


def test_lower_case_and_the_accent_of_vienot_are_drawn():
    accented = split_labels.label_image("é")
    assert np.array_equal(accented, split_labels.label_image("É"))
    assert np.array_equal(accented[1:6, 1:4, 0] == 1.0, [[0, 0, 1], [1, 1, 1], [1, 1, 0], [1, 0, 0], [1, 1, 1]])
    assert not np.array_equal(accented, split_labels.label_image("?"))  # not the unknown-character glyph


def test_the_atlas_holds_both_labels_side_by_side():
    atlas, boxes = split_labels.atlas(("I", "II"))
    assert boxes == [(0, 5), (5, 9)]  # "II": two glyphs, one column between, padded by one
    assert np.array_equal(atlas[:, :5], split_labels.label_image("I"))


def test_the_overlay_puts_the_labels_in_the_bottom_corners_clipped_to_their_sides():
    background = np.full((10, 20, 3), 0.5)
    out = split_labels.overlay(background, ("I", "I"), split_column=9)
    # each label 7 rows x 5 columns, 2 in from the bottom (rows 10 - 2 - 7 = 1 to 8) and its side
    left, right = (slice(1, 8), slice(2, 7)), (slice(1, 8), slice(13, 18))
    assert np.array_equal(out[left][..., 0] == 1.0, I_INK)
    assert np.array_equal(out[right][..., 0] == 1.0, I_INK)
    assert np.all(out[left][I_ALPHA & ~I_INK] == 0.0)
    covered = np.zeros((10, 20), dtype=bool)
    covered[left], covered[right] = I_ALPHA, I_ALPHA
    assert np.all(out[~covered] == 0.5)
    clipped = split_labels.overlay(background, ("I", "I"), split_column=5)
    assert np.all(clipped[:, 5:7] == 0.5), "the left label stops at the split"
    assert np.array_equal(clipped[:, :5], out[:, :5])


def test_the_text_scales_by_whole_pixels():
    background = np.zeros((40, 960, 3))
    out = split_labels.overlay(background, ("I", "I"), split_column=480)
    top = 40 - 2 * (split_labels.MARGIN + 7)  # 7 font rows and the margin below them, 2 pixels each
    assert np.array_equal(out[top:top + 14, 4:14, 0] == 1.0, np.kron(I_INK, np.ones((2, 2), dtype=bool)))
    assert np.all(out[:top] == 0.0) and np.all(out[top + 14:] == 0.0), "nothing above or below the label"
