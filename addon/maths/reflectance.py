"""
Reflectance Colours
===================

Defines the colour of a surface from its spectral reflectance, lit by a
light of known spectrum, for the classic model's componentwise product
``kd * I``:

-   :func:`reflectance_spectrum`: a reflectance from a pair, a CSV file or a
    colour-science ColorChecker patch (``"ColorChecker N Ohta/dark skin"``).
-   :func:`illuminant_source`: an illuminant from a name, a temperature or a
    pair.
-   :func:`summation_wavelengths`: where a reflectance and its illuminants
    are summed.
-   :func:`weighted_cmfs`: the colour matching functions weighted by an
    illuminant, normalised so that a white reflectance has *Y* = 1.
-   :func:`reflectance_xyz`: *CIE 1931* tristimulus values of a reflectance.
-   :func:`reflectance_color`: the linear *Rec.709* ``kd`` making
    ``kd * I`` exact for that illuminant.

Definitions
-----------
A reflectance R(l) takes values in [0, 1]; an illuminant S(l) is any
non-negative spectral power. Both are interpolated linearly
(``numpy.interp``) onto the *CIE 1931 2 Degree Standard Observer*'s whole
nanometres that lie within *both* ranges (the overlap; nothing is
extrapolated) and summed there, as :mod:`spectral` sums an emitter
(*CIE 15:2004* section 7):

    XYZ(R, S) = k sum_l R(l) S(l) [x(l), y(l), z(l)],
    k = 1 / sum_l S(l) y(l),

so that the perfect white R = 1 has *Y* = 1 and *XYZ* = the light's colour
of :func:`spectral.emitter_xyz` (summed over the same wavelengths).
Linear *Rec.709* values come from *XYZ* with the lecture's 4-decimal matrix
and no chromatic adaptation, as the light colours do. The reflectance's
colour under S is then, channel c by channel,

    kd_c = rgb_c(R S) / rgb_c(S),   and kd_c = 0 where rgb_c(S) <= 0

(a light's colour has no negative components: :func:`spectral.light_color`
clips them to 0), so ``kd * light_color(S)`` is the colour of the reflected
light R S at the light's scale, exactly, for every light inside the gamut.
``kd`` is not clipped: a saturated reflectance can give components below 0
or above 1 (its reflected light lies outside the Rec.709 gamut).

colour-science is imported lazily, only for its datasets.

References
----------
-   :cite:`CIE2004` : CIE. (2004). CIE 15:2004 Colorimetry, 3rd edition:
    section 7.1 (tristimulus values of object colours, k = 100 / sum S y;
    here 1 / sum S y).
-   :cite:`Ohta1997` : Ohta, N. (1997). The basis of color reproduction
    engineering (the ColorChecker reflectances of
    ``colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"]``).
-   :cite:`Mansencal2024` : Mansencal, T., et al. colour-science 0.4.x,
    ``colour.SDS_COLOURCHECKERS``, ``colour.sd_to_XYZ`` (the implementation
    these functions are checked against).
"""

from __future__ import annotations

import numbers
import os

import numpy as np

from .checks import describe, real
from .colour_science import import_colour
from .spectra import (blackbody_spectrum, check_spectrum, cmfs_at, illuminant_spectrum, observer_wavelengths,
                      read_spectrum_csv)
from .spectral import linear_rec709_from_xyz

__all__ = [
    "DATASET_SEPARATOR",
    "colourchecker_names",
    "reflectance_spectrum",
    "illuminant_source",
    "summation_wavelengths",
    "weighted_cmfs",
    "reflectance_xyz",
    "reflectance_color",
]

DATASET_SEPARATOR = "/"


def colourchecker_names() -> tuple[str, ...]:
    """Return the ColorCheckers of ``colour.SDS_COLOURCHECKERS``, sorted."""

    return tuple(sorted(import_colour().SDS_COLOURCHECKERS))


def _pair(value, parameter: str, maximum: float) -> tuple[np.ndarray, np.ndarray]:
    name = f"{parameter}={describe(value)}"
    if not isinstance(value, (tuple, list)) or len(value) != 2:
        raise ValueError(f"{name}: expected a pair (wavelengths, values)")
    return check_spectrum(value[0], value[1], name, maximum)


def _dataset(name: str, parameter: str) -> tuple[np.ndarray, np.ndarray]:
    checker, _, patch = name.partition(DATASET_SEPARATOR)
    patches = import_colour().SDS_COLOURCHECKERS[checker]
    if patch not in patches:
        raise ValueError(f"{parameter}={name!r}: {checker!r} has no patch {patch!r}; expected one of "
                         f"{', '.join(patches)}")
    sd = patches[patch]
    return check_spectrum(sd.wavelengths, sd.values, f"{parameter}={name!r}", 1.0)


def reflectance_spectrum(reflectance, parameter: str = "reflectance") -> tuple[np.ndarray, np.ndarray]:
    """
    Return a spectral reflectance as ``(wavelengths, values)`` float64 arrays.

    Parameters
    ----------
    reflectance
        A pair ``(wavelengths, values)`` (nm, strictly increasing; values in
        [0, 1]); the path of an existing two-column CSV file (wavelength in
        nm, reflectance, see :func:`spectral.read_spectrum_csv`); or a dataset
        name ``"<ColorChecker>/<patch>"``, ``<ColorChecker>`` a key of
        ``colour.SDS_COLOURCHECKERS`` (:func:`colourchecker_names`), e.g.
        ``"ColorChecker N Ohta/dark skin"``. A string is a file if one
        exists at that path, else a dataset name.

    Raises
    ------
    ValueError
        ``reflectance=repr(value): ...`` if it is none of the above, a value
        is outside [0, 1], the wavelengths do not increase strictly, the file
        cannot be read or the dataset or patch is unknown.

    Examples
    --------
    >>> wavelengths, values = reflectance_spectrum("ColorChecker N Ohta/white 9.5 (.05 D)")
    >>> float(wavelengths[0]), float(wavelengths[-1])
    (380.0, 780.0)
    """

    if isinstance(reflectance, os.PathLike) or (isinstance(reflectance, str) and os.path.isfile(reflectance)):
        return read_spectrum_csv(reflectance, parameter, 1.0)
    if isinstance(reflectance, str):
        if reflectance.partition(DATASET_SEPARATOR)[0] not in colourchecker_names():
            raise ValueError(
                f"{parameter}={reflectance!r}: expected the path of an existing CSV file or a dataset "
                f"'<ColorChecker>/<patch>' with <ColorChecker> one of {', '.join(colourchecker_names())}")
        return _dataset(reflectance, parameter)
    return _pair(reflectance, parameter, 1.0)


def illuminant_source(illuminant, parameter: str = "illuminant") -> tuple[np.ndarray, np.ndarray]:
    """
    Return an illuminant's spectral distribution as ``(wavelengths, values)``.

    Parameters
    ----------
    illuminant
        A key of ``colour.SDS_ILLUMINANTS`` (``"D65"``, ``"A"``, ``"FL2"``...);
        a blackbody temperature in kelvin (a real number > 0); or a pair
        ``(wavelengths, values)`` of spectral power (values >= 0).
    parameter
        The parameter error messages name.

    Raises
    ------
    ValueError
        ``<parameter>=repr(value): ...`` for an unknown name, a temperature
        that is not > 0, or a malformed pair.
    """

    if isinstance(illuminant, str):
        try:
            return illuminant_spectrum(illuminant)
        except ValueError as error:
            raise ValueError(str(error).replace("illuminant=", f"{parameter}=", 1)) from None
    if isinstance(illuminant, numbers.Real) and not isinstance(illuminant, bool):
        return blackbody_spectrum(real(illuminant, parameter, 0.0, above_minimum=True))
    if isinstance(illuminant, (tuple, list)):
        return _pair(illuminant, parameter, np.inf)
    raise ValueError(f"{parameter}={describe(illuminant)}: expected a key of colour.SDS_ILLUMINANTS, "
                     "a temperature in kelvin or a pair (wavelengths, values)")


def summation_wavelengths(*wavelength_arrays, name: str = "reflectance") -> np.ndarray:
    """
    Return the observer's whole nanometres within the range of every array
    (module docstring, "Definitions").

    Raises
    ------
    ValueError
        Naming ``name`` if fewer than 2 such wavelengths are shared.
    """

    grids = [observer_wavelengths(wavelengths) for wavelengths in wavelength_arrays]
    first = max(grid[0] for grid in grids)
    last = min(grid[-1] for grid in grids)
    if last - first < 1:
        ranges = ", ".join(f"{w[0]:g} - {w[-1]:g}" for w in wavelength_arrays)
        raise ValueError(f"{name}: the spectra share less than 2 whole nanometres of 360 - 830 nm ({ranges} nm)")
    return np.arange(first, last + 0.5, 1.0)


def weighted_cmfs(illuminant: tuple[np.ndarray, np.ndarray], summed: np.ndarray,
                  parameter: str = "illuminant") -> np.ndarray:
    """
    Return the colour matching functions weighted by an illuminant at the
    wavelengths ``summed``: the matrix W, shape (len(summed), 3), with
    *XYZ* = R(summed) @ W and W[:, 1].sum() = 1 (the white's *Y*).

    Raises
    ------
    ValueError
        Naming ``parameter`` if the illuminant gives no light the observer
        sees there (*Y* = 0).
    """

    wavelengths, values = illuminant
    weighted = np.interp(summed, wavelengths, values)[:, None] * cmfs_at(summed)
    luminance = weighted[:, 1].sum()
    if not luminance > 0:
        raise ValueError(f"{parameter}: emits nothing within {summed[0]:g} - {summed[-1]:g} nm (Y = 0)")
    return weighted / luminance


def reflectance_xyz(reflectance, illuminant="D65") -> tuple[np.ndarray, np.ndarray]:
    """
    Return the *CIE 1931* tristimulus values of a reflectance under an
    illuminant, and of the perfect white under it.

    Parameters
    ----------
    reflectance
        See :func:`reflectance_spectrum`.
    illuminant
        See :func:`illuminant_source`.

    Returns
    -------
    tuple
        ``(xyz, white_xyz)``, shape (3,) each, white_xyz with *Y* = 1, both
        summed over the wavelengths the two spectra share.

    References
    ----------
    :cite:`CIE2004`

    Examples
    --------
    >>> xyz, white = reflectance_xyz("ColorChecker N Ohta/dark skin", "D65")
    >>> xyz.round(4).tolist(), white.round(4).tolist()
    ([0.1097, 0.097, 0.0606], [0.9504, 1.0, 1.0886])
    """

    wavelengths, values = reflectance_spectrum(reflectance)
    light = illuminant_source(illuminant)
    summed = summation_wavelengths(wavelengths, light[0])
    weights = weighted_cmfs(light, summed)
    return np.interp(summed, wavelengths, values) @ weights, weights.sum(axis=0)


def reflectance_color(reflectance, illuminant="D65") -> tuple[float, float, float]:
    """
    Return the linear *Rec.709* diffuse colour ``kd`` of a reflectance that
    makes the componentwise product ``kd * I`` exact under an illuminant.

    Parameters
    ----------
    reflectance
        See :func:`reflectance_spectrum`.
    illuminant
        See :func:`illuminant_source`; default *D65*.

    Returns
    -------
    tuple
        ``(r, g, b)`` floats: rgb(R S) / rgb(S) channel by channel, 0 where
        the light's channel rgb(S) is <= 0 (module docstring). (1, 1, 1) for
        the perfect white under any light inside the gamut; not clipped.

    Raises
    ------
    ValueError
        Naming ``reflectance`` or ``illuminant`` (see the functions above).

    References
    ----------
    :cite:`CIE2004`

    Examples
    --------
    >>> [round(c, 4) for c in reflectance_color(([380, 780], [0.5, 0.5]), "A")]
    [0.5, 0.5, 0.5]
    """

    xyz, white_xyz = reflectance_xyz(reflectance, illuminant)
    reflected = linear_rec709_from_xyz(xyz)
    light = linear_rec709_from_xyz(white_xyz)
    lit = light > 0
    kd = np.divide(reflected, light, out=np.zeros(3), where=lit)
    return tuple(float(c) for c in kd)
