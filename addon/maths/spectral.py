"""
Spectral Light Colours
======================

Defines the colour of a light from its spectral distribution, the way a
*D65* sRGB display shows that light:

-   :func:`illuminant_spectrum`: a CIE (or other) illuminant tabulated by
    colour-science, ``colour.SDS_ILLUMINANTS[name]``.
-   :func:`blackbody_spectrum`: *Planck*'s law at a temperature in kelvin.
-   :func:`read_spectrum_csv`: a two-column CSV file (wavelength in nm, value).
    These three, the colour matching functions and the checks are defined in
    :mod:`.spectra` and importable from here too.
-   :func:`emitter_xyz`: *CIE 1931* tristimulus values of an emitter.
-   :func:`linear_rec709_from_xyz`: linear *Rec.709* / sRGB values.
-   :func:`light_color`: all of the above, scaled to a light colour.

A spectrum is a pair ``(wavelengths, values)`` of 1-D float64 arrays, the
wavelengths in nm and strictly increasing, the values non-negative spectral
power in any unit (only the shape of the distribution matters).

Integration
-----------
As *CIE 15:2004* (section 7) computes tristimulus values, by summation at
the colour matching functions' 1 nm interval: the distribution is first
interpolated linearly (``numpy.interp``) onto the 1 nm wavelengths of the
*CIE 1931 2 Degree Standard Observer* (360 - 830 nm) that lie within its own
range, and

    XYZ = sum_l S(l) [x(l), y(l), z(l)],   l = the whole nanometres from
          max(360, ceil(first wavelength)) to min(830, floor(last)),

normalised to *Y* = 1. Data on any grid (irregular, 10 or 20 nm, denser than
1 nm) is integrated the same way, the tabulated illuminants (5 nm) and
blackbodies (1 nm, where the interpolation changes nothing) too. Nothing is
assumed outside the wavelengths the data gives (no extrapolation).
*CIE 15:2004* asks for coarser data to be interpolated but does not make it
linear; linear interpolation is used because it needs no SciPy and never
leaves the range of the data: Sprague's interpolation (colour-science's
default for uniform data) gives negative spectral power beside the lines of
FL11 sampled at 10 nm and of LED-B3 at 20 nm, and light colours up to 1.2e-2
away from linear's for a 20 nm FL2 (which of the two is nearer the true
spectrum depends on what happened between the samples).
The result is colour-science's ``sd_to_XYZ(..., method="Integration")`` of
the distribution interpolated with ``LinearInterpolator`` to 1 nm, as an
emitter (under illuminant *E*, normalised by *Y*), which the tests check.
``colour.sd_to_XYZ`` treats its argument as a reflectance by default, which
is why it is not called directly.

Linear Rec.709 values come from *XYZ* with the lecture's (and *IEC
61966-2-1*'s) 4-decimal *XYZ* to sRGB matrix, without chromatic adaptation:
the light's colour as a *D65* display shows it, so illuminant *A* is
orange and *D65* is white. Light colours cannot be negative: components of
out-of-gamut lights (for example blackbodies below about 1600 K) are clipped
to 0 before scaling.

colour-science is imported lazily, only by :func:`illuminant_spectrum` and
the colour matching functions (:func:`cmfs_cie1931`).

References
----------
-   :cite:`CIE2004` : CIE. (2004). CIE 15:2004 Colorimetry, 3rd edition:
    section 7 (tristimulus values of emitters, summation at 1 nm or 5 nm),
    table T.1 (illuminant *A*), T.8 (fluorescent illuminants), and the
    *Planck* radiation law with c2 = 1.4388e-2 m K (section 3.1).
-   :cite:`CIE1932` : CIE. (1932). Commission internationale de l'Eclairage
    proceedings, 1931 (the 2 degree standard observer).
-   :cite:`IEC1999` : IEC 61966-2-1:1999, sRGB (*XYZ* to linear sRGB matrix).
-   :cite:`Mansencal2024` : Mansencal, T., et al. colour-science 0.4.x,
    ``colour.SDS_ILLUMINANTS``, ``colour.sd_blackbody``,
    ``colour.sd_to_XYZ``, ``colour.XYZ_to_RGB`` (the implementations these
    functions are checked against).
"""

from __future__ import annotations

import os

import numpy as np

from . import spectra
from .checks import choice, describe
from .spectra import (CMFS_NAME, CMFS_RANGE, PLANCK_C1, PLANCK_C2, blackbody_spectrum, check_spectrum, cmfs_at,  # noqa: F401
                      cmfs_cie1931, illuminant_names, illuminant_spectrum, observer_wavelengths, read_spectrum_csv)
from .srgb_colour_space import XYZ_TO_LINEAR_SRGB

__all__ = [
    *spectra.__all__,  # re-exported: where the spectra come from
    "SCALES",
    "emitter_xyz",
    "linear_rec709_from_xyz",
    "light_source",
    "light_color",
]

SCALES = ("MAX", "Y")


def emitter_xyz(wavelengths, values, name: str = "spectrum") -> np.ndarray:
    """
    Return the *CIE 1931* tristimulus values of an emitter, normalised to
    *Y* = 1.

    Parameters
    ----------
    wavelengths, values
        The spectral distribution (see :func:`check_spectrum`).
    name
        What error messages call the spectrum.

    Returns
    -------
    numpy.ndarray
        *XYZ*, shape (3,), with *Y* = 1.

    Raises
    ------
    ValueError
        If the spectrum is malformed or emits nothing the observer sees.

    Notes
    -----
    The spectrum is interpolated linearly onto the observer's 1 nm
    wavelengths within its range and summed there (module docstring,
    "Integration"); the relative values of *XYZ* (and so the chromaticity) do
    not depend on the spectrum's unit.

    References
    ----------
    :cite:`CIE2004` (section 7: summation at 1 nm after interpolating coarser
    data)

    Examples
    --------
    >>> emitter_xyz(*illuminant_spectrum("D65")).round(4)
    array([0.9505, 1.    , 1.0888])
    """

    wavelengths, values = check_spectrum(wavelengths, values, name)
    summed = observer_wavelengths(wavelengths)
    xyz = np.interp(summed, wavelengths, values) @ cmfs_at(summed)
    if not xyz[1] > 0:
        raise ValueError(f"{name}: emits nothing within 360 - 830 nm (Y = 0)")
    return xyz / xyz[1]


def linear_rec709_from_xyz(xyz) -> np.ndarray:
    """
    Convert *CIE XYZ* to linear *Rec.709* / sRGB values, without chromatic
    adaptation.

    Parameters
    ----------
    xyz
        *XYZ* values, shape (..., 3).

    Returns
    -------
    numpy.ndarray
        Linear RGB, shape (..., 3); out-of-gamut colours have negative
        components (not clipped here).

    References
    ----------
    :cite:`IEC1999`

    Examples
    --------
    >>> linear_rec709_from_xyz([0.9505, 1.0, 1.0888]).round(3)
    array([1., 1., 1.])
    """

    xyz = np.asarray(xyz, dtype=np.float64)
    if xyz.ndim == 0 or xyz.shape[-1] != 3:
        raise ValueError(f"xyz has shape {xyz.shape}: expected shape (..., 3)")
    return xyz @ XYZ_TO_LINEAR_SRGB.T


def light_source(*, illuminant=None, temperature=None, spd_csv=None,
                 spectrum=None) -> tuple:
    """
    Return the spectrum of exactly one of :func:`light_color`'s sources as
    ``(wavelengths, values, name)``, ``name`` what error messages call it
    (``"illuminant='A'"``); a pair given as ``spectrum`` is returned as it
    is (checked where it is summed).

    Raises
    ------
    ValueError
        Naming the parameter if not exactly one source is given or it is bad.
    """

    given = {key: value for key, value in (("illuminant", illuminant), ("temperature", temperature),
                                            ("spd_csv", spd_csv), ("spectrum", spectrum))
             if value is not None}
    if len(given) != 1:
        allowed = "expected exactly one of illuminant, temperature or spd_csv"
        if not given:
            raise ValueError(f"{allowed}; got none")
        raise ValueError(", ".join(f"{key}={describe(value)}" for key, value in given.items()) + f": {allowed}")
    name = "spectrum"
    if illuminant is not None:
        wavelengths, values = illuminant_spectrum(illuminant)
        name = f"illuminant={illuminant!r}"
    elif temperature is not None:
        wavelengths, values = blackbody_spectrum(temperature)
        name = f"temperature={temperature!r}"
    elif spd_csv is not None:
        wavelengths, values = read_spectrum_csv(spd_csv)
        name = f"spd_csv={os.fspath(spd_csv)!r}"
    else:
        if not isinstance(spectrum, (tuple, list)) or len(spectrum) != 2:
            raise ValueError(f"spectrum={describe(spectrum)}: expected a pair (wavelengths, values)")
        wavelengths, values = spectrum
    return wavelengths, values, name


def light_color(*, illuminant=None, temperature=None, spd_csv=None, spectrum=None,
                scale: str = "MAX") -> tuple[float, float, float]:
    """
    Return the linear *Rec.709* colour of a light from exactly one source.

    Parameters
    ----------
    illuminant
        A name for :func:`illuminant_spectrum` (``"A"``, ``"D65"``, ``"FL2"``...).
    temperature
        A blackbody temperature in kelvin, > 0 (:func:`blackbody_spectrum`).
    spd_csv
        The path of a two-column CSV file (:func:`read_spectrum_csv`).
    spectrum
        A pair ``(wavelengths, values)`` (:func:`check_spectrum`).
    scale
        ``"MAX"``: the largest component is 1. ``"Y"``: the light's luminance
        *Y* is 1 (its *XYZ* is normalised to *Y* = 1 before conversion, so
        0.2126 R + 0.7152 G + 0.0722 B = 1 up to the matrix's 4-decimal
        rounding, for colours inside the gamut).

    Returns
    -------
    tuple
        ``(R, G, B)`` floats >= 0: negative (out-of-gamut) components are
        clipped to 0 before scaling.

    Raises
    ------
    ValueError
        Naming the parameter if not exactly one source is given, a source is
        bad (see the functions above) or ``scale`` is unknown.

    Examples
    --------
    >>> [round(c, 4) for c in light_color(illuminant="A")]
    [1.0, 0.4478, 0.1265]
    >>> [round(c, 4) for c in light_color(temperature=4000)]
    [1.0, 0.6536, 0.3773]
    """

    scale = choice(scale, "scale", SCALES)
    wavelengths, values, name = light_source(illuminant=illuminant, temperature=temperature, spd_csv=spd_csv,
                                             spectrum=spectrum)
    rgb = np.maximum(linear_rec709_from_xyz(emitter_xyz(wavelengths, values, name)), 0.0)
    if scale == "MAX":
        rgb = rgb / rgb.max()
    return tuple(float(c) for c in rgb)
