"""
CIE 1931 Chromaticities
=======================

The *CIE 1931* xy chromaticities the diagram (:mod:`.chromaticity_diagram`)
draws, and those of an image's pixels:

-   :func:`xyz_to_xy`, :func:`spectral_locus_xy`, :func:`cie_rgb_primaries_xy`,
    :func:`gamut_triangle_xy`, :func:`white_point_xy`: the colorimetry.
-   :func:`linear_pixels`, :func:`pixel_chromaticities`: pixels to xy.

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

import numpy as np

from .checks import as_float_array, choice
from .spectra import cmfs_cie1931
from .srgb import srgb_decode
from .srgb_colour_space import D65_WHITE_XY, LINEAR_SRGB_TO_XYZ, SRGB_PRIMARIES_XY

__all__ = [
    "COLOR_SPACES",
    "TRANSFERS",
    "CIE_RGB_TO_XYZ",
    "CIE_RGB_PRIMARY_WAVELENGTHS",
    "xyz_to_xy",
    "spectral_locus_xy",
    "cie_rgb_primaries_xy",
    "gamut_triangle_xy",
    "white_point_xy",
    "linear_pixels",
    "pixel_chromaticities",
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
