"""
CIE 1931 Chromaticity Diagram
=============================

Draws the *CIE 1931* xy chromaticity diagram with numpy into an RGBA canvas
and plots an image's pixel chromaticities (:mod:`.chromaticity`) on it:

-   :class:`Frame`: the mapping from xy to canvas pixels.
-   :func:`new_canvas`, :func:`draw_polyline`, :func:`draw_disc`,
    :func:`polygon_mask`, :func:`locus_fill`, :func:`chromaticity_histogram`,
    :func:`draw_points`: the rasteriser.
-   :func:`diagram`: all of it, the canvas a PNG is written from.

Canvases are float64 arrays of shape (height, width, 4), row 0 at the top,
holding *display-encoded* (sRGB) values in [0, 1]: what an 8-bit PNG stores,
divided by 255.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .checks import choice
from .chromaticity import COLOR_SPACES, gamut_triangle_xy, pixel_chromaticities, spectral_locus_xy, white_point_xy
from .srgb import srgb_encode
from .srgb_colour_space import XYZ_TO_LINEAR_SRGB, xyz_from_xy

__all__ = [
    "COLORS",
    "FILL_BRIGHTNESS",
    "Frame",
    "new_canvas",
    "draw_polyline",
    "draw_disc",
    "polygon_mask",
    "locus_fill",
    "chromaticity_histogram",
    "draw_points",
    "diagram",
]

# Display-encoded RGBA colours of the diagram's parts.
COLORS = {
    "background": (0.08, 0.08, 0.08, 1.0),
    "grid": (0.2, 0.2, 0.2, 1.0),
    "axes": (0.55, 0.55, 0.55, 1.0),
    "locus": (0.9, 0.9, 0.9, 1.0),
    "gamut": (0.0, 0.0, 0.0, 1.0),
    "points": (1.0, 1.0, 1.0, 1.0),
    "white_point_ring": (0.0, 0.0, 0.0, 1.0),
    "white_point": (1.0, 1.0, 1.0, 1.0),
}
# Linear brightness of the chromaticity colours filling the spectral locus.
FILL_BRIGHTNESS = 0.25
# Opacity of a point bin holding one pixel; the fullest bin is opaque.
POINT_MIN_ALPHA = 0.4


@dataclass(frozen=True)
class Frame:
    """
    The canvas and its mapping from chromaticity to pixels: x in ``x_range``
    and y in ``y_range`` at ``pixels_per_unit``, inside a ``margin`` of
    pixels. Pixel (row, column) covers continuous coordinates
    [column, column + 1) x [row, row + 1), row 0 at the top; x = x_range[0]
    and y = y_range[1] fall on the centre of the pixel (margin, margin), so
    chromaticities on the 1/pixels_per_unit grid (0.64, 0.33 ...) fall on
    pixel centres, not on the edges between pixels.
    """

    pixels_per_unit: float = 560.0
    margin: int = 32
    x_range: tuple = (0.0, 0.8)
    y_range: tuple = (0.0, 0.9)

    @property
    def width(self) -> int:
        return int(round(2 * self.margin + 1 + (self.x_range[1] - self.x_range[0]) * self.pixels_per_unit))

    @property
    def height(self) -> int:
        return int(round(2 * self.margin + 1 + (self.y_range[1] - self.y_range[0]) * self.pixels_per_unit))

    def to_pixel(self, xy) -> np.ndarray:
        """Continuous (column, row) coordinates of chromaticities, shape (..., 2)."""
        xy = np.asarray(xy, dtype=np.float64)
        column = self.margin + 0.5 + (xy[..., 0] - self.x_range[0]) * self.pixels_per_unit
        row = self.margin + 0.5 + (self.y_range[1] - xy[..., 1]) * self.pixels_per_unit
        return np.stack([column, row], axis=-1)

    def pixel_index(self, xy) -> tuple:
        """The (row, column) integer indices of the pixels holding chromaticities."""
        coordinates = np.floor(self.to_pixel(xy)).astype(np.int64)
        return coordinates[..., 1], coordinates[..., 0]

    def pixel_centres_xy(self) -> np.ndarray:
        """The chromaticity at every pixel's centre, shape (height, width, 2)."""
        columns = np.arange(self.width)
        rows = np.arange(self.height)
        x = self.x_range[0] + (columns - self.margin) / self.pixels_per_unit
        y = self.y_range[1] - (rows - self.margin) / self.pixels_per_unit
        return np.stack(np.broadcast_arrays(x[None, :], y[:, None]), axis=-1)


def new_canvas(frame: Frame, color=COLORS["background"]) -> np.ndarray:
    """A (height, width, 4) canvas filled with ``color``."""
    canvas = np.empty((frame.height, frame.width, 4))
    canvas[...] = color
    return canvas


def _stamp(canvas, rows, columns, color, radius: float) -> None:
    """Set the pixels within ``radius`` of the given pixels (indices) to ``color``."""
    reach = int(np.floor(radius))
    offsets = [(dr, dc) for dr in range(-reach, reach + 1) for dc in range(-reach, reach + 1)
               if dr * dr + dc * dc <= radius * radius] or [(0, 0)]
    height, width = canvas.shape[:2]
    for dr, dc in offsets:
        r, c = rows + dr, columns + dc
        inside = (r >= 0) & (r < height) & (c >= 0) & (c < width)
        canvas[r[inside], c[inside]] = color


def draw_polyline(canvas, frame: Frame, xy, color, *, width: float = 1.0, closed: bool = False) -> None:
    """
    Draw straight segments through chromaticities ``xy`` (shape (n, 2)) onto
    the canvas, in place: every pixel within ``width / 2`` pixels of a point
    sampled at most every 1/4 pixel along the segments takes ``color``. The
    vertices' own pixels are always drawn.
    """

    points = frame.to_pixel(np.asarray(xy, dtype=np.float64).reshape(-1, 2))
    if closed:
        points = np.concatenate([points, points[:1]])
    samples = [points[:1]]
    for start, end in zip(points[:-1], points[1:]):
        steps = max(1, int(np.ceil(np.abs(end - start).max() * 4)))
        t = np.arange(1, steps + 1)[:, None] / steps
        samples.append(start + t * (end - start))
    samples = np.floor(np.concatenate(samples)).astype(np.int64)
    samples = np.unique(samples, axis=0)
    _stamp(canvas, samples[:, 1], samples[:, 0], color, max(0.0, (width - 1) / 2))


def draw_disc(canvas, frame: Frame, xy, radius: float, color) -> None:
    """Fill the pixels within ``radius`` pixels of the pixel holding ``xy``, in place."""
    row, column = frame.pixel_index(np.asarray(xy, dtype=np.float64))
    _stamp(canvas, np.atleast_1d(row), np.atleast_1d(column), color, radius)


def polygon_mask(frame: Frame, xy) -> np.ndarray:
    """
    Return a (height, width) mask of the pixels whose centres lie inside the
    polygon with vertices ``xy`` (shape (n, 2), closed implicitly), by the
    even-odd rule, one scanline a row.
    """

    vertices = frame.to_pixel(np.asarray(xy, dtype=np.float64).reshape(-1, 2))
    start, end = vertices, np.roll(vertices, -1, axis=0)
    mask = np.zeros((frame.height, frame.width), dtype=bool)
    centres = np.arange(frame.width) + 0.5
    for row in range(frame.height):
        y = row + 0.5
        crosses = (start[:, 1] <= y) != (end[:, 1] <= y)
        if not np.any(crosses):
            continue
        s, e = start[crosses], end[crosses]
        x = s[:, 0] + (y - s[:, 1]) * (e[:, 0] - s[:, 0]) / (e[:, 1] - s[:, 1])
        mask[row] = (np.sum(x[None, :] < centres[:, None], axis=1) % 2) == 1
    return mask


def locus_fill(frame: Frame, mask, brightness: float = FILL_BRIGHTNESS) -> np.ndarray:
    """
    Return display-encoded RGB, shape (height, width, 3), for the pixels in
    ``mask``: the linear sRGB colour of each pixel centre's chromaticity,
    negative components clipped to 0, scaled to a largest component of
    ``brightness`` and sRGB-encoded. Pixels outside the mask are 0.
    """

    xyz = xyz_from_xy(frame.pixel_centres_xy()[mask])
    rgb = np.maximum(xyz @ XYZ_TO_LINEAR_SRGB.T, 0.0)
    rgb = rgb / np.maximum(rgb.max(axis=-1, keepdims=True), 1e-12) * brightness
    fill = np.zeros((frame.height, frame.width, 3))
    fill[mask] = srgb_encode(rgb)
    return fill


def chromaticity_histogram(frame: Frame, xy) -> tuple[np.ndarray, int]:
    """
    Count chromaticities a canvas pixel.

    Returns
    -------
    tuple
        ``(counts, outside)``: an int64 array (height, width) and the number
        of chromaticities that fall outside the canvas (left out).
    """

    rows, columns = frame.pixel_index(np.asarray(xy, dtype=np.float64).reshape(-1, 2))
    inside = (rows >= 0) & (rows < frame.height) & (columns >= 0) & (columns < frame.width)
    counts = np.bincount(rows[inside] * frame.width + columns[inside], minlength=frame.height * frame.width)
    return counts.reshape(frame.height, frame.width), int((~inside).sum())


def draw_points(canvas, counts, color=COLORS["points"]) -> None:
    """
    Blend ``color`` over the canvas where ``counts`` > 0, in place, with an
    opacity growing with log(1 + count) from ``POINT_MIN_ALPHA`` (one pixel)
    to 1 (the fullest bin).
    """

    occupied = counts > 0
    if not np.any(occupied):
        return
    scale = np.log1p(counts.max())
    alpha = POINT_MIN_ALPHA + (1 - POINT_MIN_ALPHA) * np.log1p(counts[occupied]) / scale
    color = np.asarray(color, dtype=np.float64)
    canvas[occupied] = canvas[occupied] * (1 - alpha[:, None]) + color * alpha[:, None]


def diagram(rgb=None, alpha=None, *, color_space: str = "sRGB", frame: Frame | None = None) -> np.ndarray:
    """
    Draw the *CIE 1931* xy chromaticity diagram, with the chromaticities of
    linear RGB pixels plotted on it.

    Layers, bottom to top: background; a grid at 0.1, 0.2 ... 0.9 strictly
    inside the frame's ranges; the area inside the spectral locus filled with
    its chromaticities' colours (dim); the axes along the ranges' starts
    (x = 0, y = 0 by default); the spectral locus (360 - 830 nm) closed by
    the line of purples; the gamut triangle of ``color_space``; the pixels'
    chromaticity histogram (:func:`draw_points`); the white point (a ring of
    radius 4 px around a disc of radius 2 px).

    Parameters
    ----------
    rgb
        Linear RGB pixels, shape (..., 3), or None for the bare diagram.
    alpha
        Optional alpha (fully transparent pixels are left out).
    color_space
        ``"sRGB"``.
    frame
        The canvas mapping; default :class:`Frame` () (513 x 569 pixels).

    Returns
    -------
    numpy.ndarray
        The canvas, (height, width, 4), display-encoded values, row 0 at the
        top.
    """

    color_space = choice(color_space, "color_space", COLOR_SPACES)
    frame = frame or Frame()
    xy = None if rgb is None else pixel_chromaticities(rgb, alpha, color_space)
    canvas = new_canvas(frame)
    for tick in np.arange(1, 10) / 10:  # chromaticities lie in [0, 1]
        if frame.x_range[0] < tick < frame.x_range[1]:
            draw_polyline(canvas, frame, [(tick, frame.y_range[0]), (tick, frame.y_range[1])], COLORS["grid"])
        if frame.y_range[0] < tick < frame.y_range[1]:
            draw_polyline(canvas, frame, [(frame.x_range[0], tick), (frame.x_range[1], tick)], COLORS["grid"])
    _, locus = spectral_locus_xy()
    inside = polygon_mask(frame, locus)
    canvas[inside, :3] = locus_fill(frame, inside)[inside]
    draw_polyline(canvas, frame, [(frame.x_range[0], frame.y_range[0]), (frame.x_range[1], frame.y_range[0])],
                  COLORS["axes"])
    draw_polyline(canvas, frame, [(frame.x_range[0], frame.y_range[0]), (frame.x_range[0], frame.y_range[1])],
                  COLORS["axes"])
    draw_polyline(canvas, frame, locus, COLORS["locus"], width=2.0, closed=True)
    draw_polyline(canvas, frame, gamut_triangle_xy(color_space), COLORS["gamut"], width=2.0, closed=True)
    if xy is not None:
        counts, _ = chromaticity_histogram(frame, xy)
        draw_points(canvas, counts)
    white = white_point_xy(color_space)
    draw_disc(canvas, frame, white, 4.0, COLORS["white_point_ring"])
    draw_disc(canvas, frame, white, 2.0, COLORS["white_point"])
    return canvas
