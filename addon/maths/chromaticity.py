"""
CIE 1931 Chromaticity Diagram
=============================

Draws the *CIE 1931* xy chromaticity diagram with numpy into an RGBA canvas
and plots an image's pixel chromaticities on it:

-   :func:`xyz_to_xy`, :func:`spectral_locus_xy`, :func:`cie_rgb_primaries_xy`,
    :func:`gamut_triangle_xy`: the colorimetry.
-   :func:`linear_pixels`, :func:`pixel_chromaticities`: pixels to xy.
-   :class:`Frame`: the mapping from xy to canvas pixels.
-   :func:`new_canvas`, :func:`draw_polyline`, :func:`draw_disc`,
    :func:`polygon_mask`, :func:`locus_fill`, :func:`chromaticity_histogram`,
    :func:`draw_points`: the rasteriser.
-   :func:`diagram`: all of it, the canvas a PNG is written from.

Canvases are float64 arrays of shape (height, width, 4), row 0 at the top,
holding *display-encoded* (sRGB) values in [0, 1]: what an 8-bit PNG stores,
divided by 255.

The matrices are the lecture's: *CIE RGB* to *XYZ* (``CIE_RGB_TO_XYZ``,
1931, unnormalised: its middle row is the luminance of the 700, 546.1 and
435.8 nm primaries, 0.17697 : 0.81240 : 0.01063; colour-science's
``RGB_COLOURSPACES["CIE RGB"]`` matrix is this one divided by 0.17697), and
*XYZ* to linear sRGB (``XYZ_TO_LINEAR_SRGB``, IEC 61966-2-1, 4 decimals,
which is colour-science's sRGB matrix); linear sRGB to *XYZ* is its inverse.
The chromaticity is (x, y) = (X, Y) / (X + Y + Z).

References
----------
-   :cite:`CIE1932` : CIE. (1932). Commission internationale de l'Eclairage
    proceedings, 1931 (the 2 degree standard observer, CIE RGB primaries at
    700, 546.1 and 435.8 nm).
-   :cite:`CIE2004` : CIE. (2004). CIE 15:2004 Colorimetry, 3rd edition,
    section 7.3 (chromaticity coordinates).
-   :cite:`IEC1999` : IEC 61966-2-1:1999, sRGB (primaries, D65 white and the
    *XYZ* to linear sRGB matrix).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .checks import as_float_array, choice
from .spectral import XYZ_TO_LINEAR_SRGB, cmfs_cie1931
from .srgb import srgb_decode, srgb_encode

__all__ = [
    "COLOR_SPACES",
    "TRANSFERS",
    "CIE_RGB_TO_XYZ",
    "CIE_RGB_PRIMARY_WAVELENGTHS",
    "XYZ_TO_LINEAR_SRGB",
    "LINEAR_SRGB_TO_XYZ",
    "SRGB_PRIMARIES_XY",
    "D65_WHITE_XY",
    "COLORS",
    "FILL_BRIGHTNESS",
    "Frame",
    "xyz_to_xy",
    "spectral_locus_xy",
    "cie_rgb_primaries_xy",
    "gamut_triangle_xy",
    "white_point_xy",
    "linear_pixels",
    "pixel_chromaticities",
    "new_canvas",
    "draw_polyline",
    "draw_disc",
    "polygon_mask",
    "locus_fill",
    "chromaticity_histogram",
    "draw_points",
    "diagram",
]

COLOR_SPACES = ("sRGB",)
TRANSFERS = ("SRGB", "LINEAR")

# The lecture's CIE RGB -> XYZ matrix (CIE 1931).
CIE_RGB_TO_XYZ = np.array([
    [0.49000, 0.31000, 0.20000],
    [0.17697, 0.81240, 0.01063],
    [0.00000, 0.01000, 0.99000],
])
CIE_RGB_PRIMARY_WAVELENGTHS = (700.0, 546.1, 435.8)

LINEAR_SRGB_TO_XYZ = np.linalg.inv(XYZ_TO_LINEAR_SRGB)

SRGB_PRIMARIES_XY = np.array([[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]])
D65_WHITE_XY = np.array([0.3127, 0.3290])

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


def xyz_to_xy(xyz) -> np.ndarray:
    """
    Return the chromaticity (x, y) = (X, Y) / (X + Y + Z) of *XYZ* values.

    Parameters
    ----------
    xyz
        Shape (..., 3).

    Returns
    -------
    numpy.ndarray
        Shape (..., 2); NaN where X + Y + Z <= 0 (no chromaticity).

    References
    ----------
    :cite:`CIE2004`

    Examples
    --------
    >>> xyz_to_xy([0.95047, 1.0, 1.08883]).round(4)
    array([0.3127, 0.329 ])
    """

    xyz = as_float_array(xyz, "xyz")
    if xyz.ndim == 0 or xyz.shape[-1] != 3:
        raise ValueError(f"xyz has shape {xyz.shape}: expected shape (..., 3)")
    total = xyz.sum(axis=-1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(total > 0, xyz[..., :2] / np.where(total > 0, total, 1.0), np.nan)


def spectral_locus_xy() -> tuple[np.ndarray, np.ndarray]:
    """
    Return the spectral locus: the chromaticities of monochromatic light.

    Returns
    -------
    tuple
        ``(wavelengths, xy)``: 360 - 830 nm at 1 nm and the chromaticities of
        the *CIE 1931 2 Degree Standard Observer* colour matching functions,
        shape (471, 2).

    References
    ----------
    :cite:`CIE1932`
    """

    wavelengths, xyz_bar = cmfs_cie1931()
    return wavelengths, xyz_to_xy(xyz_bar)


def cie_rgb_primaries_xy() -> np.ndarray:
    """
    Return the chromaticities of the *CIE RGB* primaries, the columns of the
    lecture's *CIE RGB* to *XYZ* matrix: on the spectral locus at 700, 546.1
    and 435.8 nm. Shape (3, 2).
    """

    return xyz_to_xy(CIE_RGB_TO_XYZ.T)


def gamut_triangle_xy(color_space: str = "sRGB") -> np.ndarray:
    """
    Return the chromaticities of a colour space's primaries, shape (3, 2):
    for ``"sRGB"`` (0.64, 0.33), (0.30, 0.60), (0.15, 0.06).
    """

    choice(color_space, "color_space", COLOR_SPACES)
    return SRGB_PRIMARIES_XY.copy()


def white_point_xy(color_space: str = "sRGB") -> np.ndarray:
    """Return a colour space's white point, for ``"sRGB"`` D65 (0.3127, 0.3290)."""

    choice(color_space, "color_space", COLOR_SPACES)
    return D65_WHITE_XY.copy()


def linear_pixels(pixels, transfer: str) -> np.ndarray:
    """
    Return linear RGB from pixel values, shape (..., 3) from (..., 3 or 4).

    Parameters
    ----------
    pixels
        Pixel values as Blender holds them: codes / 255 for 8-bit images,
        scene-linear floats for float images.
    transfer
        ``"SRGB"``: decode with the sRGB EOTF (8-bit sRGB images);
        ``"LINEAR"``: as they are.
    """

    transfer = choice(transfer, "transfer", TRANSFERS)
    pixels = as_float_array(pixels, "pixels")
    if pixels.ndim == 0 or pixels.shape[-1] not in (3, 4):
        raise ValueError(f"pixels has shape {pixels.shape}: expected shape (..., 3) or (..., 4)")
    rgb = pixels[..., :3]
    return srgb_decode(rgb) if transfer == "SRGB" else rgb


def pixel_chromaticities(rgb, alpha=None, color_space: str = "sRGB") -> np.ndarray:
    """
    Return the chromaticities of linear RGB pixels, shape (n, 2).

    Pixels without a chromaticity are left out: black ones (X + Y + Z <= 0),
    non-finite ones and, when ``alpha`` is given, fully transparent ones.
    Values outside [0, 1] (float images) are used as they are.

    Parameters
    ----------
    rgb
        Linear RGB in ``color_space``, shape (..., 3).
    alpha
        Optional alpha, shape (...).
    color_space
        ``"sRGB"`` (Rec.709 primaries, D65).

    Examples
    --------
    >>> pixel_chromaticities([[1.0, 0.0, 0.0], [0.0, 0.0, 0.0]]).round(3)
    array([[0.64, 0.33]])
    """

    choice(color_space, "color_space", COLOR_SPACES)
    rgb = as_float_array(rgb, "rgb")
    if rgb.ndim == 0 or rgb.shape[-1] != 3:
        raise ValueError(f"rgb has shape {rgb.shape}: expected shape (..., 3)")
    rgb = rgb.reshape(-1, 3)
    keep = np.all(np.isfinite(rgb), axis=-1)
    if alpha is not None:
        alpha = as_float_array(alpha, "alpha").reshape(-1)
        if alpha.shape[0] != rgb.shape[0]:
            raise ValueError(f"alpha has {alpha.shape[0]} values: expected one a pixel ({rgb.shape[0]})")
        keep &= alpha > 0
    xy = xyz_to_xy(np.where(keep[:, None], rgb, 0.0) @ LINEAR_SRGB_TO_XYZ.T)
    keep &= np.all(np.isfinite(xy), axis=-1)
    return xy[keep]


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

    xy = frame.pixel_centres_xy()[mask]
    x, y = xy[:, 0], xy[:, 1]
    xyz = np.stack([x / y, np.ones_like(x), (1 - x - y) / y], axis=-1)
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
