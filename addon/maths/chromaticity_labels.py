"""
Chromaticity Diagram Labels
===========================

What a reader needs on :mod:`chromaticity_diagram`'s picture, drawn with the
built-in bitmap font of :mod:`sheet` (no plotting library: the extension stays
self-contained inside Blender):

-   :func:`labelled_diagram`: the diagram with tick values under the x axis
    and left of the y axis at every 0.1, the axis titles, and the spectral
    locus marked (a tick and its wavelength) every 20 nm from 460 to 620 nm.

Texts are drawn at :data:`TEXT_SCALE` image pixels a font pixel in
``COLORS["axes"]``; a wavelength's label sits :data:`MARK_LENGTH` +
:data:`LABEL_GAP` pixels out from the locus along its outward normal (away
from the equal-energy white; inward where it would cross an axis), centred there.
"""

from __future__ import annotations

import numpy as np

from . import sheet
from .chromaticity import spectral_locus_xy
from .chromaticity_diagram import COLORS, Frame, diagram

__all__ = ["TEXT_SCALE", "LOCUS_MARKS", "MARK_LENGTH", "LABEL_GAP", "TICKS", "X_TITLE", "Y_TITLE", "text_box", "mark_label", "locus_marks",
           "labelled_diagram"]

TEXT_SCALE = 2
LOCUS_MARKS = tuple(range(460, 621, 20))  # nm
MARK_LENGTH, LABEL_GAP = 6.0, 3.0  # pixels
TICKS = tuple(np.round(np.arange(0, 10) / 10, 1))
TICK_GAP = 4  # pixels between an axis and its tick values
X_TITLE, Y_TITLE = "x = X/(X+Y+Z)", "y = Y/(X+Y+Z)"


def text_box(text: str, centre) -> tuple[int, int, int, int]:
    """(top, left, height, width) of text drawn centred on (column, row) pixel coordinates."""
    width, height = sheet.text_size([text], TEXT_SCALE)
    return int(round(centre[1] - height / 2)), int(round(centre[0] - width / 2)), height, width


def _write(canvas, text: str, top: int, left: int) -> None:
    mask = sheet.text_mask([text], TEXT_SCALE, lower_case=True)
    region = canvas[max(top, 0):top + mask.shape[0], max(left, 0):left + mask.shape[1]]
    region[mask[max(-top, 0):, max(-left, 0):][:region.shape[0], :region.shape[1]]] = COLORS["axes"]


def mark_label(wavelength: int) -> str:
    """A locus mark's text: the wavelength, with its unit after the last."""
    return f"{wavelength} nm" if wavelength == LOCUS_MARKS[-1] else str(wavelength)


def locus_marks(frame: Frame) -> list:
    """For each wavelength of LOCUS_MARKS: (wavelength, its point on the locus, the tick's outer
    end and its label's centre), in continuous (column, row) pixel coordinates."""
    wavelengths, xy = spectral_locus_xy()
    points = frame.to_pixel(xy)
    white = frame.to_pixel(np.array([1 / 3, 1 / 3]))
    marks = []
    for wavelength in LOCUS_MARKS:
        index = int(np.searchsorted(wavelengths, wavelength))
        tangent = points[index + 1] - points[index - 1]
        normal = np.array([tangent[1], -tangent[0]]) / np.hypot(*tangent)
        if np.dot(normal, points[index] - white) < 0:
            normal = -normal
        label_width, label_height = sheet.text_size([mark_label(wavelength)], TEXT_SCALE)
        # the label's half extent along the normal, so its box clears the tick's end
        reach = abs(normal[0]) * label_width / 2 + abs(normal[1]) * label_height / 2
        centre = points[index] + (MARK_LENGTH + LABEL_GAP + reach) * normal
        axis_column, axis_row = frame.to_pixel(np.array([frame.x_range[0], frame.y_range[0]]))
        if centre[0] - label_width / 2 < axis_column + 1 or centre[1] + label_height / 2 > axis_row - 1:
            normal = -normal  # the label would cross an axis (500, 460 nm): put it inside the locus
            centre = points[index] + (MARK_LENGTH + LABEL_GAP + reach) * normal
        marks.append((wavelength, points[index], points[index] + MARK_LENGTH * normal, centre))
    return marks


def labelled_diagram(rgb=None, alpha=None, *, color_space: str = "sRGB", frame: Frame | None = None) -> np.ndarray:
    """
    Return :func:`chromaticity_diagram.diagram` with its labels: tick values
    0.0, 0.1 ... within the frame's ranges under the x axis and left of the
    y axis, the axis titles (x's under its tick values at the right, y's at
    the top right of its axis) and the locus marks (:func:`locus_marks`:
    a line from the locus to the tick's end, the wavelength in nm at its
    label's centre; "nm" after the last).
    """

    frame = frame or Frame()
    canvas = diagram(rgb, alpha, color_space=color_space, frame=frame)
    for wavelength, point, end, centre in locus_marks(frame):
        samples = np.linspace(point, end, 16)
        rows, columns = np.floor(samples[:, 1]).astype(int), np.floor(samples[:, 0]).astype(int)
        canvas[rows, columns] = COLORS["locus"]
        _write(canvas, mark_label(wavelength), *text_box(mark_label(wavelength), centre)[:2])
    axis_row, axis_column = frame.to_pixel(np.array([frame.x_range[0], frame.y_range[0]]))[::-1]
    _, text_height = sheet.text_size(["0"], TEXT_SCALE)
    for tick in TICKS:
        if frame.x_range[0] <= tick <= frame.x_range[1]:
            column = frame.to_pixel(np.array([tick, frame.y_range[0]]))[0]
            _write(canvas, f"{tick:.1f}", *text_box(f"{tick:.1f}", (column, axis_row + TICK_GAP + text_height / 2))[:2])
        if frame.y_range[0] < tick <= frame.y_range[1]:  # 0.0 once, under the x axis
            row = frame.to_pixel(np.array([frame.x_range[0], tick]))[1]
            width, _ = sheet.text_size([f"{tick:.1f}"], TEXT_SCALE)
            _write(canvas, f"{tick:.1f}", *text_box(f"{tick:.1f}", (axis_column - TICK_GAP - width / 2, row))[:2])
    title_width, _ = sheet.text_size([X_TITLE], TEXT_SCALE)
    right = frame.to_pixel(np.array([frame.x_range[1], frame.y_range[0]]))[0]
    _write(canvas, X_TITLE, int(axis_row + 2 * TICK_GAP + text_height), int(right - title_width))
    top = frame.to_pixel(np.array([frame.x_range[0], frame.y_range[1]]))[1]
    _write(canvas, Y_TITLE, int(top), int(axis_column + 2 * TICK_GAP))
    return canvas
