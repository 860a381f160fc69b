"""
Spectrum Plot
=============

A small picture of a reflectance curve for the material panel (drawn with
numpy, no plotting library: the extension stays self-contained inside
Blender), on :mod:`chromaticity_diagram`'s canvas and polyline:

-   :func:`spectrum_frame`: the canvas and its mapping for wavelengths
    :data:`WAVELENGTH_RANGE` (x) and reflectance 0 - 1 (y).
-   :func:`spectrum_plot`: the curve over a grid (every 100 nm, reflectance
    0.5), the area under it filled with the surface's colour.
-   :func:`labelled_spectrum_plot`: that plot with its tick values in the
    built-in bitmap font of :mod:`sheet`: the grid's wavelengths under it
    ("nm" after the last), reflectance 0, 0.5 and 1 left of it.

The frame maps wavelength l to x = (l - 380) / 400 * :data:`ASPECT` and the
reflectance to y, so one unit of x is ``pixels_per_unit`` pixels as one unit
of reflectance is.
"""

from __future__ import annotations

import numpy as np

from . import sheet
from .chromaticity_diagram import COLORS, Frame, draw_polyline, new_canvas, polygon_mask
from .srgb import srgb_encode

__all__ = ["WAVELENGTH_RANGE", "ASPECT", "LABEL_LEFT", "LABEL_BOTTOM", "spectrum_frame", "to_plot_xy",
           "spectrum_plot", "labelled_spectrum_plot"]

WAVELENGTH_RANGE = (380.0, 780.0)  # the visible range, where ColorChecker data is given
ASPECT = 2.0  # the plot's width / height
GRID_WAVELENGTHS = (400.0, 500.0, 600.0, 700.0)
GRID_REFLECTANCES = (0.5,)
LABELLED_REFLECTANCES = (0.0, 0.5, 1.0)
LABEL_LEFT, LABEL_BOTTOM = 14, 7  # pixels added for the tick values (3 x 5 glyphs, scale 1)


def spectrum_frame(pixels_per_unit: float = 64.0, margin: int = 3) -> Frame:
    return Frame(pixels_per_unit=pixels_per_unit, margin=margin, x_range=(0.0, ASPECT), y_range=(0.0, 1.0))


def to_plot_xy(wavelengths, values) -> np.ndarray:
    """The frame's coordinates of (wavelength, reflectance) points, shape (n, 2)."""
    start, end = WAVELENGTH_RANGE
    x = (np.asarray(wavelengths, dtype=np.float64) - start) / (end - start) * ASPECT
    return np.stack([x, np.asarray(values, dtype=np.float64)], axis=-1)


def spectrum_plot(wavelengths, values, fill=(0.5, 0.5, 0.5), frame: Frame | None = None) -> np.ndarray:
    """
    Return the plot of a reflectance as display-encoded RGBA, shape
    (height, width, 4), row 0 at the top.

    Parameters
    ----------
    wavelengths, values
        The reflectance (nm, 0 - 1), interpolated linearly at the whole
        nanometres it shares with :data:`WAVELENGTH_RANGE`.
    fill
        The linear Rec.709 colour under the curve (clipped to [0, 1] and
        sRGB-encoded).
    """

    frame = frame or spectrum_frame()
    start, end = WAVELENGTH_RANGE
    wavelengths = np.asarray(wavelengths, dtype=np.float64)
    shown = np.arange(max(start, np.ceil(wavelengths[0])), min(end, np.floor(wavelengths[-1])) + 0.5, 1.0)
    curve = to_plot_xy(shown, np.interp(shown, wavelengths, values))
    canvas = new_canvas(frame)
    area = np.concatenate([curve, [[curve[-1, 0], 0.0], [curve[0, 0], 0.0]]])
    canvas[polygon_mask(frame, area)] = (*srgb_encode(np.clip(np.asarray(fill, dtype=np.float64), 0, 1)), 1.0)
    for wavelength in GRID_WAVELENGTHS:
        draw_polyline(canvas, frame, to_plot_xy([wavelength, wavelength], [0.0, 1.0]), COLORS["grid"])
    for reflectance in GRID_REFLECTANCES:
        draw_polyline(canvas, frame, to_plot_xy([start, end], [reflectance, reflectance]), COLORS["grid"])
    draw_polyline(canvas, frame, to_plot_xy([start, end, end, start], [0.0, 0.0, 1.0, 1.0]), COLORS["axes"],
                  closed=True)
    draw_polyline(canvas, frame, curve, COLORS["locus"], width=2.0)
    return canvas


def _write(canvas, text: str, top: int, left: int) -> None:
    mask = sheet.text_mask([text], lower_case=True)
    canvas[top:top + mask.shape[0], left:left + mask.shape[1]][mask] = COLORS["axes"]


def labelled_spectrum_plot(wavelengths, values, fill=(0.5, 0.5, 0.5), frame: Frame | None = None) -> np.ndarray:
    """
    Return :func:`spectrum_plot` with LABEL_LEFT pixels added on the left and
    LABEL_BOTTOM under it (the background's colour), holding the tick values:
    each grid wavelength centred under its line ("nm" after the last) and the
    reflectances of LABELLED_REFLECTANCES right-aligned, centred on their rows.
    """

    frame = frame or spectrum_frame()
    plot = spectrum_plot(wavelengths, values, fill, frame)
    canvas = np.empty((plot.shape[0] + LABEL_BOTTOM, plot.shape[1] + LABEL_LEFT, 4))
    canvas[...] = COLORS["background"]
    canvas[:plot.shape[0], LABEL_LEFT:] = plot
    glyph_height = sheet.GLYPH_HEIGHT
    for wavelength in GRID_WAVELENGTHS:
        column = LABEL_LEFT + frame.to_pixel(to_plot_xy([wavelength], [0.0]))[0, 0]
        width, _ = sheet.text_size([f"{wavelength:.0f}"])
        _write(canvas, f"{wavelength:.0f}", plot.shape[0] + 1, int(round(column - width / 2)))
    right = LABEL_LEFT + frame.to_pixel(to_plot_xy([WAVELENGTH_RANGE[1]], [0.0]))[0, 0]
    _write(canvas, "nm", plot.shape[0] + 1, int(right) - sheet.text_size(["nm"])[0])
    for reflectance in LABELLED_REFLECTANCES:
        row = frame.to_pixel(to_plot_xy([WAVELENGTH_RANGE[0]], [reflectance]))[0, 1]
        text = f"{reflectance:g}"
        width, _ = sheet.text_size([text])
        top = min(max(int(round(row - glyph_height / 2)), 0), plot.shape[0] - glyph_height)
        _write(canvas, text, top, LABEL_LEFT - 2 - width)
    return canvas
