"""The material panel's reflectance picture (addon/maths/spectrum_plot.py): the curve lies where
the reflectance is, the area under it has the surface's sRGB colour, above it the background."""

import numpy as np
import pytest

from shading_lab.addon.maths import chromaticity_diagram, sheet, spectrum_plot, srgb

COLORS = chromaticity_diagram.COLORS
STEP = ([380.0, 579.0, 581.0, 780.0], [0.2, 0.2, 0.8, 0.8])  # 0.2 up to 579 nm, 0.8 from 581 nm
FILL = (0.8, 0.3, 0.05)


def column_rows(canvas, frame, wavelength, color):
    """The rows of the column at ``wavelength`` that hold ``color``."""
    column = frame.pixel_index(spectrum_plot.to_plot_xy([wavelength], [0.0]))[1][0]
    return np.flatnonzero(np.all(canvas[:, column] == color, axis=-1))


@pytest.mark.parametrize("wavelength, value", [(450.0, 0.2), (530.0, 0.2), (650.0, 0.8), (750.0, 0.8)])
def test_the_curve_is_at_the_reflectance_and_filled_below(wavelength, value):
    frame = spectrum_plot.spectrum_frame()
    canvas = spectrum_plot.spectrum_plot(*STEP, FILL, frame)
    assert canvas.shape == (frame.height, frame.width, 4)
    curve_row = frame.pixel_index(spectrum_plot.to_plot_xy([wavelength], [value]))[0][0]
    # 1 unit of reflectance = 64 pixels here: 0.2 is 12.8 pixels above the axis
    assert curve_row == frame.margin + round((1 - value) * 64)
    curve = column_rows(canvas, frame, wavelength, COLORS["locus"])
    assert curve.min() >= curve_row - 1 and curve.max() <= curve_row + 1 and curve_row in curve
    fill = column_rows(canvas, frame, wavelength, (*srgb.srgb_encode(np.array(FILL)), 1.0))
    assert fill.min() == curve.max() + 1 and fill.max() == frame.pixel_index(
        spectrum_plot.to_plot_xy([wavelength], [0.0]))[0][0] - 1  # down to the axis
    above = np.arange(frame.margin + 1, curve.min())  # between the top of the axes' box and the curve
    unfilled = np.concatenate([column_rows(canvas, frame, wavelength, COLORS[part]) for part in ("background", "grid")])
    assert above.size > 0 and np.isin(above, unfilled).all()


def test_outside_the_visible_range_is_not_drawn():
    frame = spectrum_plot.spectrum_frame()
    wide = spectrum_plot.spectrum_plot([300.0, 900.0], [0.5, 0.5], FILL, frame)
    visible = spectrum_plot.spectrum_plot([380.0, 780.0], [0.5, 0.5], FILL, frame)
    np.testing.assert_array_equal(wide, visible)


# -- the picture's tick values --------------------------------------------------------------------
def ink_at(canvas, text, top, left):
    """Whether every pixel of text's glyphs (3 x 5 font) at (top, left) is in the axes' colour."""
    mask = sheet.text_mask([text], lower_case=True)
    window = canvas[top:top + mask.shape[0], left:left + mask.shape[1]]
    return window.shape[:2] == mask.shape and bool(np.all(window[mask] == COLORS["axes"]))


@pytest.mark.parametrize("wavelength", [400, 500, 600, 700])
def test_wavelengths_are_written_under_their_grid_lines(wavelength):
    """The default frame: 64 pixels a unit, 3 of margin, 2 units for 380 - 780 nm; the labels
    add 14 pixels on the left and start a pixel under the 71-pixel plot."""
    canvas = spectrum_plot.labelled_spectrum_plot(*STEP, FILL)
    column = 14 + 3.5 + (wavelength - 380) / 400 * 128
    assert canvas.shape == (71 + 7, 135 + 14, 4)
    assert ink_at(canvas, str(wavelength), 72, int(round(column - 11 / 2)))
    assert ink_at(canvas, "nm", 72, int(14 + 3.5 + 128) - 7)
    np.testing.assert_array_equal(canvas[:71, 14:], spectrum_plot.spectrum_plot(*STEP, FILL))


@pytest.mark.parametrize("reflectance, text", [(0.0, "0"), (0.5, "0.5"), (1.0, "1")])
def test_reflectances_are_written_left_of_their_rows(reflectance, text):
    canvas = spectrum_plot.labelled_spectrum_plot(*STEP, FILL)
    row = 3.5 + (1 - reflectance) * 64
    width = sheet.text_size([text])[0]
    top = min(max(int(round(row - 2.5)), 0), 71 - 5)
    assert ink_at(canvas, text, top, 14 - 2 - width)
