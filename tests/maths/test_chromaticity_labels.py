"""The chromaticity diagram's labels (addon/maths/chromaticity_labels.py), bpy-free: its tick
values, axis titles and locus wavelengths are drawn, in the bitmap font, where a reader looks for
them; the positions here come from the frame's definition (560 pixels a unit, a 32-pixel margin)
and colour-science's CIE 1931 tables, not from the module's own placement."""

import numpy as np
import pytest

from shading_lab.addon.maths import chromaticity_diagram, chromaticity_labels, colour_science, sheet

FRAME = chromaticity_diagram.Frame()
INK = np.array(chromaticity_diagram.COLORS["axes"])
SCALE = 2
# How far (pixels) a text may sit from where a reader expects it: tick values centred on their
# tick within 2 pixels (rounding), wavelengths within 26 pixels of the locus point (a 6-pixel
# tick, a 3-pixel gap, half the label's extent along the normal).
TICK_SLACK = 2
MARK_REACH = 26


@pytest.fixture(scope="module")
def canvas():
    return chromaticity_labels.labelled_diagram()


def pixel(xy):
    """(column, row) of a chromaticity: the frame's definition."""
    return 32.5 + xy[0] * 560.0, 32.5 + (0.9 - xy[1]) * 560.0


def find_text(canvas, text, column, row, reach):
    """Top-left corners within reach of (column, row) (the text's centre) where every ink pixel of
    text is drawn in the axes' colour and the pixels around the glyphs are not all ink."""
    mask = sheet.text_mask([text], SCALE, lower_case=True)
    height, width = mask.shape
    ink = np.all(np.abs(canvas[..., :4] - INK) < 1e-9, axis=-1)
    found = []
    for top in range(int(row - height / 2 - reach), int(row - height / 2 + reach) + 1):
        for left in range(int(column - width / 2 - reach), int(column - width / 2 + reach) + 1):
            window = ink[top:top + height, left:left + width]
            if window.shape == mask.shape and np.all(window[mask]) and not np.all(window):
                found.append((top, left))
    return found


@pytest.mark.parametrize("tick", [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8])
def test_x_tick_values_are_under_their_ticks(canvas, tick):
    column, row = pixel((tick, 0.0))
    height = sheet.text_size(["0"], SCALE)[1]
    assert find_text(canvas, f"{tick:.1f}", column, row + chromaticity_labels.TICK_GAP + height / 2, TICK_SLACK)


@pytest.mark.parametrize("tick", [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9])
def test_y_tick_values_are_left_of_their_ticks(canvas, tick):
    column, row = pixel((0.0, tick))
    width = sheet.text_size([f"{tick:.1f}"], SCALE)[0]
    assert find_text(canvas, f"{tick:.1f}", column - chromaticity_labels.TICK_GAP - width / 2, row, TICK_SLACK)


def test_axis_titles_are_drawn(canvas):
    """x's title in the bottom margin (under the tick values), y's at the top: once each."""
    for title, rows in (("x = X/(X+Y+Z)", range(FRAME.height - 32, FRAME.height - 10)), ("y = Y/(X+Y+Z)", range(0, 40))):
        width, height = sheet.text_size([title], SCALE)
        ink = np.all(np.abs(canvas - INK) < 1e-9, axis=-1)
        mask = sheet.text_mask([title], SCALE, lower_case=True)
        hits = [(top, left) for top in rows for left in range(canvas.shape[1] - width)
                if np.all(ink[top:top + height, left:left + width][mask])]
        assert len(hits) == 1, title


@pytest.mark.parametrize("wavelength", list(range(460, 621, 20)))
def test_locus_is_marked_with_its_wavelengths(canvas, wavelength):
    """Each wavelength's label is drawn next to the locus point colour-science's tables give, and
    the mark's tick starts on that point, in the locus's colour."""
    colour = colour_science.import_colour()
    xy = colour.XYZ_to_xy(colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"][wavelength])
    column, row = pixel(xy)
    text = f"{wavelength} nm" if wavelength == 620 else str(wavelength)
    assert find_text(canvas, text, column, row, MARK_REACH), text
    assert np.allclose(canvas[int(row), int(column)], chromaticity_diagram.COLORS["locus"])


def test_labels_leave_the_plot_as_it_was_elsewhere(canvas):
    """Only text, ticks and their pixels change: the gamut, the white point and the locus stay."""
    plain = chromaticity_diagram.diagram()
    changed = np.any(plain != canvas, axis=-1)
    assert 0 < changed.mean() < 0.03
    assert np.all(canvas[~changed] == plain[~changed])
