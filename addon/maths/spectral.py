"""
Spectral Light Colours
======================

Defines the colour of a light from its spectral distribution, the way a
*D65* sRGB display shows that light:

-   :func:`illuminant_spectrum`: a CIE (or other) illuminant tabulated by
    colour-science, ``colour.SDS_ILLUMINANTS[name]``.
-   :func:`blackbody_spectrum`: *Planck*'s law at a temperature in kelvin.
-   :func:`read_spectrum_csv`: a two-column CSV file (wavelength in nm, value).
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

import csv
import os
import re

import numpy as np

from .colour_science import import_colour
from .checks import choice, describe, real
from .srgb_colour_space import XYZ_TO_LINEAR_SRGB

__all__ = [
    "CMFS_NAME",
    "CMFS_RANGE",
    "SCALES",
    "PLANCK_C1",
    "PLANCK_C2",
    "cmfs_cie1931",
    "illuminant_names",
    "illuminant_spectrum",
    "blackbody_spectrum",
    "read_spectrum_csv",
    "check_spectrum",
    "observer_wavelengths",
    "cmfs_at",
    "emitter_xyz",
    "linear_rec709_from_xyz",
    "light_color",
]

CMFS_NAME = "CIE 1931 2 Degree Standard Observer"
CMFS_RANGE = (360.0, 830.0)  # at 1 nm, the interval the spectra are summed at
SCALES = ("MAX", "Y")

# First and second radiation constants as CIE 15:2004 and colour-science use
# them (c2 = 1.4388e-2 m K is the value that defines illuminant A).
PLANCK_C1 = 3.741771e-16  # W m^2
PLANCK_C2 = 1.4388e-2  # m K

_CSV_DELIMITERS = re.compile(r"[,;\t ]+")


def cmfs_cie1931() -> tuple[np.ndarray, np.ndarray]:
    """
    Return the *CIE 1931 2 Degree Standard Observer* colour matching functions.

    Returns
    -------
    tuple
        ``(wavelengths, xyz_bar)``: 360 - 830 nm at 1 nm, shape (471,), and
        the tabulated x, y, z values, shape (471, 3).

    References
    ----------
    :cite:`CIE1932`, :cite:`CIE2004`
    """

    cmfs = import_colour().MSDS_CMFS[CMFS_NAME]
    return (np.array(cmfs.wavelengths, dtype=np.float64),
            np.array(cmfs.values, dtype=np.float64))


def illuminant_names() -> tuple[str, ...]:
    """Return the names :func:`illuminant_spectrum` accepts, sorted."""

    return tuple(sorted(import_colour().SDS_ILLUMINANTS))


def illuminant_spectrum(name: str) -> tuple[np.ndarray, np.ndarray]:
    """
    Return the spectral distribution of a tabulated illuminant.

    Parameters
    ----------
    name
        A key of ``colour.SDS_ILLUMINANTS``: ``"A"`` (incandescent, 2856 K),
        ``"D65"`` (daylight), ``"FL2"`` (cool white fluorescent), ``"LED-B3"``
        ... (see :func:`illuminant_names`).

    Returns
    -------
    tuple
        ``(wavelengths, values)`` as tabulated (A and D65: 300 - 780 nm at
        5 nm; FL2: 380 - 780 nm at 5 nm).

    Raises
    ------
    ValueError
        If ``name`` is not a known illuminant.

    References
    ----------
    :cite:`CIE2004`, :cite:`Mansencal2024`

    Examples
    --------
    >>> wavelengths, values = illuminant_spectrum("A")
    >>> float(values[wavelengths == 560][0])  # doctest: +ELLIPSIS
    100.0...
    """

    # colour-science's mapping also accepts other letter cases ("a"); the names are exact here.
    illuminants = import_colour().SDS_ILLUMINANTS
    if not isinstance(name, str) or name not in illuminant_names():
        raise ValueError(
            f"illuminant={describe(name)}: expected one of {', '.join(illuminant_names())}"
        )
    sd = illuminants[name]
    return (np.array(sd.wavelengths, dtype=np.float64),
            np.array(sd.values, dtype=np.float64))


def blackbody_spectrum(kelvin: float, wavelengths=None) -> tuple[np.ndarray, np.ndarray]:
    """
    Return the spectral radiance of a blackbody (*Planck*'s law).

    Parameters
    ----------
    kelvin
        Temperature in kelvin, > 0.
    wavelengths
        Wavelengths in nm; default: 360 - 830 nm at 1 nm (the colour matching
        functions' table).

    Returns
    -------
    tuple
        ``(wavelengths, values)``, the values in W sr^-1 m^-2 nm^-1 with
        c1 = 3.741771e-16 W m^2 and c2 = 1.4388e-2 m K, as
        ``colour.sd_blackbody``.

    Raises
    ------
    ValueError
        If ``kelvin`` is not a finite number > 0.

    References
    ----------
    :cite:`CIE2004`

    Examples
    --------
    >>> wavelengths, values = blackbody_spectrum(5000, [500.0])
    >>> float(values[0])  # doctest: +ELLIPSIS
    12106.0645...
    """

    kelvin = real(kelvin, "temperature", 0.0, above_minimum=True)
    if wavelengths is None:
        wavelengths = np.arange(CMFS_RANGE[0], CMFS_RANGE[1] + 0.5, 1.0)
    wavelengths = np.array(wavelengths, dtype=np.float64)
    metres = wavelengths * 1e-9
    with np.errstate(over="ignore"):
        values = PLANCK_C1 / np.pi * metres**-5 / np.expm1(PLANCK_C2 / (metres * kelvin)) * 1e-9
    return wavelengths, values


def check_spectrum(wavelengths, values, name: str = "spectrum",
                   maximum: float = np.inf) -> tuple[np.ndarray, np.ndarray]:
    """
    Check a spectral distribution and return it as float64 arrays.

    ``maximum``: the largest value allowed (1 for a reflectance; default:
    no limit, spectral power).

    Raises
    ------
    ValueError
        Naming ``name`` if the arrays are not 1-D of the same length >= 2,
        not finite, the wavelengths not strictly increasing or not spanning
        at least 2 whole nanometres of 360 - 830 nm, or any value negative
        or above ``maximum``.
    """

    try:
        wavelengths = np.asarray(wavelengths, dtype=np.float64)
        values = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected arrays of real numbers; got "
                         f"{describe(wavelengths)}, {describe(values)}") from None
    if wavelengths.ndim != 1 or wavelengths.shape != values.shape or wavelengths.size < 2:
        raise ValueError(f"{name}: expected two 1-D arrays of the same length >= 2; got shapes "
                         f"{wavelengths.shape} and {values.shape}")
    if not (np.all(np.isfinite(wavelengths)) and np.all(np.isfinite(values))):
        raise ValueError(f"{name}: wavelengths and values must be finite numbers")
    if np.any(np.diff(wavelengths) <= 0):
        at = int(np.argmax(np.diff(wavelengths) <= 0)) + 1
        raise ValueError(f"{name}: wavelengths must be strictly increasing; got {wavelengths[at - 1]:g} "
                         f"then {wavelengths[at]:g} nm")
    outside = (values < 0) | (values > maximum)
    if np.any(outside):
        at = int(np.argmax(outside))
        allowed = ">= 0 (spectral power)" if np.isinf(maximum) else f"in [0, {maximum:g}] (reflectance)"
        raise ValueError(f"{name}: values must be {allowed}; got {values[at]:g} at "
                         f"{wavelengths[at]:g} nm")
    if len(observer_wavelengths(wavelengths)) < 2:
        raise ValueError(f"{name}: needs wavelengths (in nm) spanning at least 2 whole nanometres within "
                         f"{CMFS_RANGE[0]:g} - {CMFS_RANGE[1]:g} nm; got {wavelengths[0]:g} - {wavelengths[-1]:g}")
    return wavelengths, values


def observer_wavelengths(wavelengths) -> np.ndarray:
    """The observer's 1 nm wavelengths within the range of ``wavelengths`` (increasing):
    where a spectrum is summed (module docstring, "Integration")."""
    first = max(CMFS_RANGE[0], np.ceil(wavelengths[0]))
    last = min(CMFS_RANGE[1], np.floor(wavelengths[-1]))
    return np.arange(first, last + 0.5, 1.0)


def cmfs_at(summed) -> np.ndarray:
    """The colour matching functions' rows at whole nanometres ``summed`` (from
    :func:`observer_wavelengths`), shape (len(summed), 3)."""
    table_wavelengths, table = cmfs_cie1931()
    return table[np.searchsorted(table_wavelengths, summed)]


def read_spectrum_csv(path, parameter: str = "spd_csv",
                      maximum: float = np.inf) -> tuple[np.ndarray, np.ndarray]:
    """
    Read a spectral distribution from a two-column CSV file.

    Parameters
    ----------
    path
        A text file, one sample a line: wavelength in nm, value, separated by
        a comma, semicolon, tab or spaces. Blank lines and lines starting with
        ``#`` are skipped; the first other line may be a header of
        non-numeric fields (``wavelength,power``).
    parameter
        The parameter error messages name.
    maximum
        The largest value allowed (see :func:`check_spectrum`).

    Returns
    -------
    tuple
        ``(wavelengths, values)`` as float64 arrays.

    Raises
    ------
    ValueError
        Naming ``parameter``, the file and the line if the file cannot be read,
        a line does not have exactly two numeric fields, the wavelengths do
        not increase strictly, a value is out of range or the data misses
        360 - 830 nm (see :func:`check_spectrum`).
    """

    name = f"{parameter}={os.fspath(path)!r}" if isinstance(path, (str, os.PathLike)) else parameter
    if not isinstance(path, (str, os.PathLike)) or not os.fspath(path):
        raise ValueError(f"{parameter}={describe(path)}: expected the path of a CSV file")
    try:
        with open(path, encoding="utf-8-sig", newline="") as file:
            lines = file.read().splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise ValueError(f"{name}: cannot read the file ({error})") from None
    rows = []
    header_allowed = True
    for number, line in enumerate(lines, start=1):
        text = line.strip()
        if not text or text.startswith("#"):
            continue
        fields = next(csv.reader([text])) if "," in text else _CSV_DELIMITERS.split(text)
        fields = [field.strip() for field in fields]
        numbers = [_parse_float(field) for field in fields]
        if header_allowed and all(value is None for value in numbers):
            header_allowed = False
            continue
        header_allowed = False
        if len(fields) != 2:
            raise ValueError(f"{name}: line {number} has {len(fields)} column(s), expected 2 "
                             f"(wavelength in nm, value): {text!r}")
        if None in numbers:
            raise ValueError(f"{name}: line {number} is not numeric, expected 2 numbers "
                             f"(wavelength in nm, value): {text!r}")
        rows.append(numbers)
    if len(rows) < 2:
        raise ValueError(f"{name}: expected at least 2 lines of 2 columns (wavelength in nm, value); "
                         f"got {len(rows)}")
    data = np.array(rows, dtype=np.float64)
    return check_spectrum(data[:, 0], data[:, 1], name, maximum)


def _parse_float(field: str):
    try:
        return float(field)
    except ValueError:
        return None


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
    rgb = np.maximum(linear_rec709_from_xyz(emitter_xyz(wavelengths, values, name)), 0.0)
    if scale == "MAX":
        rgb = rgb / rgb.max()
    return tuple(float(c) for c in rgb)
