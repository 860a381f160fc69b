"""
Spectra: Where They Come From
=============================

The spectral distributions :mod:`.spectral` turns into light colours, and
the colour matching functions it sums them with:

-   :func:`cmfs_cie1931`: the *CIE 1931 2 Degree Standard Observer*.
-   :func:`illuminant_spectrum`, :func:`illuminant_names`: the illuminants
    colour-science tabulates, ``colour.SDS_ILLUMINANTS[name]``.
-   :func:`blackbody_spectrum`: *Planck*'s law at a temperature in kelvin.
-   :func:`read_spectrum_csv`: a two-column CSV file (wavelength in nm, value).
-   :func:`check_spectrum`, :func:`observer_wavelengths`, :func:`cmfs_at`:
    the checks every spectrum passes and the 1 nm wavelengths it is summed
    at (:mod:`.spectral`, "Integration").

A spectrum is a pair ``(wavelengths, values)`` of 1-D float64 arrays, the
wavelengths in nm and strictly increasing, the values non-negative. colour-
science is imported lazily, only by the illuminants and the colour matching
functions.

References
----------
-   :cite:`CIE2004` : CIE. (2004). CIE 15:2004 Colorimetry, 3rd edition:
    table T.1 (illuminant *A*), T.8 (fluorescent illuminants), and the
    *Planck* radiation law with c2 = 1.4388e-2 m K (section 3.1).
-   :cite:`CIE1932` : CIE. (1932). Commission internationale de l'Eclairage
    proceedings, 1931 (the 2 degree standard observer).
-   :cite:`Mansencal2024` : Mansencal, T., et al. colour-science 0.4.x,
    ``colour.SDS_ILLUMINANTS``, ``colour.sd_blackbody`` (the implementations
    these functions are checked against).
"""

from __future__ import annotations

import csv
import os
import re

import numpy as np

from .checks import describe, real
from .colour_science import import_colour

__all__ = [
    "CMFS_NAME",
    "CMFS_RANGE",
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
]

CMFS_NAME = "CIE 1931 2 Degree Standard Observer"
CMFS_RANGE = (360.0, 830.0)  # at 1 nm, the interval the spectra are summed at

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
