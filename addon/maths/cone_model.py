"""
The Cone Model of the Colour-Vision-Deficiency Simulations
==========================================================

*DaltonLens*'s default LMS model, ``LMSModel_sRGB_SmithPokorny75``, as fixed
after its PyPI release 0.1.5 (commit 8903697): the *Smith & Pokorny (1975)*
cone fundamentals, a matrix on *Judd-Vos* corrected XYZ, applied to the sRGB
primaries and D65 white moved to *Judd-Vos* chromaticities with *Vos (1978)*,
as *Viénot et al. (1999)* do (:mod:`.cvd` simulates with it):

-   :func:`judd_vos_xy`: CIE 1931 to *Judd-Vos* chromaticities.
-   :data:`LMS_FROM_LINEAR_RGB`, :data:`LINEAR_RGB_FROM_LMS`: linear sRGB to
    cone responses and back.

References
----------
-   :cite:`Smith1975` : Smith, V. C., & Pokorny, J. (1975). Spectral
    sensitivity of the foveal cone photopigments between 400 and 500 nm.
    Vision Research, 15(2), 161-171.
-   :cite:`Vos1978` : Vos, J. J. (1978). Colorimetric and photometric
    properties of a 2° fundamental observer. Color Research & Application,
    3(3), 125-128.
-   :cite:`Vienot1999` : Viénot, F., Brettel, H., & Mollon, J. D. (1999).
    Digital video colourmaps for checking the legibility of displays by
    dichromats. Color Research & Application, 24(4), 243-252.
"""

from __future__ import annotations

import numpy as np

from .checks import as_float_array, check_last_axis
from .srgb_colour_space import D65_WHITE_XY, SRGB_PRIMARIES_XY, rgb_to_xyz_matrix

__all__ = [
    "LMS_FROM_XYZ_JUDD_VOS_SMITH_POKORNY_1975",
    "XYZ_JUDD_VOS_FROM_LINEAR_RGB",
    "LMS_FROM_LINEAR_RGB",
    "LINEAR_RGB_FROM_LMS",
    "judd_vos_xy",
]

# Cone fundamentals as linear combinations of Judd-Vos XYZ; the S row's scale
# (0.01608, as Viénot et al. and DaltonLens) does not change any simulation.
LMS_FROM_XYZ_JUDD_VOS_SMITH_POKORNY_1975 = np.array([
    [0.15514, 0.54312, -0.03286],
    [-0.15514, 0.45684, 0.03286],
    [0.0, 0.0, 0.01608],
])


def judd_vos_xy(xy):
    """
    Convert CIE 1931 chromaticities to *Judd-Vos* corrected ones.

    Parameters
    ----------
    xy
        CIE 1931 chromaticity coordinates, shape (..., 2).

    Returns
    -------
    :class:`numpy.ndarray`
        *Judd-Vos* chromaticity coordinates, shape (..., 2).

    References
    ----------
    :cite:`Vos1978`

    Examples
    --------
    >>> judd_vos_xy([0.64, 0.33]).round(4).tolist()
    [0.6384, 0.3326]
    """

    xy = as_float_array(xy, "xy")
    check_last_axis(xy, "xy", 2)
    x, y = xy[..., 0], xy[..., 1]
    denominator = 0.03845 * x + 0.01496 * y + 1
    return np.stack([
        (1.0271 * x - 0.00008 * y - 0.00009) / denominator,
        (0.00376 * x + 1.0072 * y + 0.00764) / denominator,
    ], axis=-1)


XYZ_JUDD_VOS_FROM_LINEAR_RGB = rgb_to_xyz_matrix(
    judd_vos_xy(SRGB_PRIMARIES_XY), judd_vos_xy(D65_WHITE_XY)
)
LMS_FROM_LINEAR_RGB = (
    LMS_FROM_XYZ_JUDD_VOS_SMITH_POKORNY_1975 @ XYZ_JUDD_VOS_FROM_LINEAR_RGB
)
LINEAR_RGB_FROM_LMS = np.linalg.inv(LMS_FROM_LINEAR_RGB)
