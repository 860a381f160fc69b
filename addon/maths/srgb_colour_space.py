"""
The sRGB / Rec.709 Colour Space
===============================

The constants every other module takes the sRGB colour space from (its
transfer functions are in :mod:`.srgb`):

-   :data:`SRGB_PRIMARIES_XY`, :data:`D65_WHITE_XY`: the primaries' and the
    white point's CIE 1931 chromaticities.
-   :data:`XYZ_TO_LINEAR_SRGB`, :data:`LINEAR_SRGB_TO_XYZ`: the standard's
    4-decimal matrix and its inverse.
-   :data:`REC709_LUMINANCE_WEIGHTS`: relative luminance Y of linear RGB.
-   :func:`xyz_from_xy`, :func:`rgb_to_xyz_matrix`: chromaticities to XYZ and
    the normalised primary matrix of any RGB space.

References
----------
-   :cite:`IEC1999` : IEC 61966-2-1:1999, sRGB (primaries, D65 white and the
    *XYZ* to linear sRGB matrix).
-   :cite:`ITU2015` : ITU-R BT.709-6 (2015), items 1.3, 1.4 and 3.2
    (primaries, white point, luminance weights).
-   SMPTE RP 177:1993, Derivation of Basic Television Color Equations.
"""

from __future__ import annotations

import numpy as np

from .checks import as_float_array

__all__ = [
    "SRGB_PRIMARIES_XY",
    "D65_WHITE_XY",
    "XYZ_TO_LINEAR_SRGB",
    "LINEAR_SRGB_TO_XYZ",
    "REC709_LUMINANCE_WEIGHTS",
    "xyz_from_xy",
    "rgb_to_xyz_matrix",
]

SRGB_PRIMARIES_XY = np.array([[0.64, 0.33], [0.30, 0.60], [0.15, 0.06]])
D65_WHITE_XY = np.array([0.3127, 0.3290])

# The lecture's XYZ -> linear sRGB matrix (IEC 61966-2-1, 4 decimals); it is
# colour-science's RGB_COLOURSPACES["sRGB"].matrix_XYZ_to_RGB.
XYZ_TO_LINEAR_SRGB = np.array([
    [3.2406, -1.5372, -0.4986],
    [-0.9689, 1.8758, 0.0415],
    [0.0557, -0.2040, 1.0570],
])
LINEAR_SRGB_TO_XYZ = np.linalg.inv(XYZ_TO_LINEAR_SRGB)

# BT.709's published 4-decimal weights (not the NPM's middle row, 0.212639...).
REC709_LUMINANCE_WEIGHTS = np.array([0.2126, 0.7152, 0.0722])


def xyz_from_xy(xy) -> np.ndarray:
    """XYZ with Y = 1 of chromaticities, shape (..., 2) -> (..., 3)."""
    xy = np.asarray(xy)
    x, y = xy[..., 0], xy[..., 1]
    return np.stack([x / y, np.ones_like(x), (1 - x - y) / y], axis=-1)


def rgb_to_xyz_matrix(primaries_xy, white_xy):
    """
    Compute the normalised primary matrix of an RGB space: the 3x3 matrix
    taking linear RGB to XYZ such that RGB white (1, 1, 1) has the white
    point's chromaticity and Y = 1.

    Parameters
    ----------
    primaries_xy
        Chromaticities of the red, green and blue primaries, shape (3, 2).
    white_xy
        Chromaticity of the white point, shape (2,).

    Returns
    -------
    :class:`numpy.ndarray`
        Matrix of shape (3, 3).

    References
    ----------
    SMPTE RP 177:1993, Derivation of Basic Television Color Equations.
    """

    primaries_xy = as_float_array(primaries_xy, "primaries_xy")
    white_xy = as_float_array(white_xy, "white_xy")
    if primaries_xy.shape != (3, 2):
        raise ValueError(
            f"primaries_xy has shape {primaries_xy.shape}: expected shape (3, 2)"
        )
    if white_xy.shape != (2,):
        raise ValueError(f"white_xy has shape {white_xy.shape}: expected shape (2,)")
    primaries_xyz = xyz_from_xy(primaries_xy).T
    return primaries_xyz * np.linalg.solve(primaries_xyz, xyz_from_xy(white_xy))
