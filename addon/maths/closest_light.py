"""
Closest Lights
==============

Finds which blackbody and which tabulated CIE illuminant come closest to a
light colour given as 8-bit sRGB codes, for the lecture's incandescent
example, RGB (255, 220, 160):

-   :func:`uv_from_srgb8`: *CIE 1960 UCS* chromaticity of 8-bit sRGB codes.
-   :func:`uv_of_spectrum`: *CIE 1960 UCS* chromaticity of an emitter.
-   :func:`closest_lights`: the nearest blackbody temperature and the
    nearest illuminant of ``colour.SDS_ILLUMINANTS``.

Definitions
-----------
The codes are decoded with the sRGB transfer function (*IEC 61966-2-1*) and
taken to *XYZ* with the inverse of the lecture's 4-decimal matrix, as the
light colours of :mod:`spectral` are made (no chromatic adaptation: the
colour a *D65* display shows). Distances are Euclidean in the *CIE 1960
UCS* (u, v) = (4X, 6Y) / (X + 15Y + 3Z), the space in which correlated
colour temperature is defined (*CIE 15:2004* section 9.5): the nearest
blackbody is the correlated colour temperature, and the distance to it is
|Duv|. The blackbody's chromaticity is :func:`spectral.emitter_xyz` of
:func:`spectral.blackbody_spectrum` (360 - 830 nm at 1 nm); the nearest
temperature is found on a logarithmic grid of 1000 - 25000 K and refined by
golden-section search to 1e-3 K. Illuminants are compared on their own
tabulated spectra, summed as :mod:`spectral` sums them.

References
----------
-   :cite:`CIE2004` : CIE. (2004). CIE 15:2004 Colorimetry, 3rd edition
    (section 9.5, correlated colour temperature in the 1960 UCS).
-   :cite:`IEC1999` : IEC 61966-2-1:1999, sRGB.
-   :cite:`Ohno2014` : Ohno, Y. (2014). Practical Use and Calculation of
    CCT and Duv. LEUKOS, 10(1), 47-55 (``colour.uv_to_CCT``'s "Ohno 2013",
    which the tests compare with).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .checks import describe
from .spectra import blackbody_spectrum, illuminant_names, illuminant_spectrum
from .spectral import emitter_xyz
from .srgb import srgb_decode
from .srgb_colour_space import XYZ_TO_LINEAR_SRGB

__all__ = [
    "LECTURE_INCANDESCENT",
    "TEMPERATURE_RANGE",
    "ClosestLights",
    "uv_from_xyz",
    "uv_from_srgb8",
    "uv_of_spectrum",
    "closest_lights",
]

LECTURE_INCANDESCENT = (255, 220, 160)
TEMPERATURE_RANGE = (1000.0, 25000.0)  # kelvin searched
_GRID_POINTS = 400
_KELVIN_RESOLUTION = 1e-3
_GOLDEN = (5**0.5 - 1) / 2


class ClosestLights(NamedTuple):
    """What :func:`closest_lights` finds."""

    uv: tuple  # the light's CIE 1960 (u, v)
    temperature: float  # the nearest blackbody, K
    temperature_distance: float  # |Duv| to it
    illuminant: str  # the nearest key of colour.SDS_ILLUMINANTS
    illuminant_distance: float  # its distance in (u, v)


def uv_from_xyz(xyz) -> np.ndarray:
    """*CIE 1960 UCS* (u, v) of *XYZ*, shape (..., 3) -> (..., 2)."""
    xyz = np.asarray(xyz, dtype=np.float64)
    denominator = xyz[..., 0] + 15 * xyz[..., 1] + 3 * xyz[..., 2]
    return np.stack([4 * xyz[..., 0], 6 * xyz[..., 1]], axis=-1) / denominator[..., None]


def uv_from_srgb8(codes) -> np.ndarray:
    """
    Return the *CIE 1960 UCS* (u, v) of 8-bit sRGB codes.

    Raises
    ------
    ValueError
        ``codes=repr(value): ...`` unless three integers in [0, 255], not all 0.
    """

    try:
        values = tuple(codes)
    except TypeError:
        values = ()
    if (len(values) != 3 or not all(isinstance(c, (int, np.integer)) and not isinstance(c, bool) and 0 <= c <= 255
                                    for c in values) or not any(values)):
        raise ValueError(f"codes={describe(codes)}: expected 3 integers in [0, 255], not all 0")
    linear = srgb_decode(np.array(values, dtype=np.float64) / 255)
    return uv_from_xyz(np.linalg.solve(XYZ_TO_LINEAR_SRGB, linear))


def uv_of_spectrum(wavelengths, values) -> np.ndarray:
    """*CIE 1960 UCS* (u, v) of an emitter (:func:`spectral.emitter_xyz`)."""
    return uv_from_xyz(emitter_xyz(wavelengths, values))


def _blackbody_distance(uv: np.ndarray, kelvin: float) -> float:
    return float(np.hypot(*(uv_of_spectrum(*blackbody_spectrum(kelvin)) - uv)))


def _nearest_temperature(uv: np.ndarray) -> float:
    grid = np.geomspace(*TEMPERATURE_RANGE, _GRID_POINTS)
    distances = [_blackbody_distance(uv, kelvin) for kelvin in grid]
    best = int(np.argmin(distances))
    low, high = grid[max(best - 1, 0)], grid[min(best + 1, len(grid) - 1)]
    while high - low > _KELVIN_RESOLUTION:
        left, right = high - _GOLDEN * (high - low), low + _GOLDEN * (high - low)
        if _blackbody_distance(uv, left) < _blackbody_distance(uv, right):
            high = right
        else:
            low = left
    return (low + high) / 2


def closest_lights(codes=LECTURE_INCANDESCENT) -> ClosestLights:
    """
    Return the blackbody and the CIE illuminant closest to a light colour.

    Parameters
    ----------
    codes
        8-bit sRGB codes of the light, default the lecture's incandescent
        RGB (255, 220, 160).

    Returns
    -------
    ClosestLights
        The light's (u, v), the nearest blackbody temperature in K and its
        distance |Duv|, the nearest key of ``colour.SDS_ILLUMINANTS`` and its
        distance, all in the *CIE 1960 UCS*.

    References
    ----------
    :cite:`CIE2004`

    Examples
    --------
    >>> lights = closest_lights()
    >>> round(lights.temperature), lights.illuminant
    (4080, 'FL6')
    """

    uv = uv_from_srgb8(codes)
    temperature = _nearest_temperature(uv)
    distances = {name: float(np.hypot(*(uv_of_spectrum(*illuminant_spectrum(name)) - uv)))
                 for name in illuminant_names()}
    illuminant = min(distances, key=distances.get)
    return ClosestLights(tuple(float(c) for c in uv), temperature, _blackbody_distance(uv, temperature),
                         illuminant, distances[illuminant])
