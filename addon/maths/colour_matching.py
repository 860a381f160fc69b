"""
Colour Matching and Cones
=========================

Defines the colour matching experiment with the *CIE 1931* primaries and the
cone fundamentals, for the lecture's figures and its interactive experiment:

-   :func:`wright_guild_rgb_cmfs`: the *CIE 1931 RGB* colour matching
    functions as colour-science tabulates *Wright & Guild*'s data.
-   :func:`primaries_xyz`: *XYZ* of one unit of each monochromatic primary,
    700, 546.1 and 435.8 nm.
-   :func:`cie_rgb_to_xyz_matrix`: the *CIE RGB* to *XYZ* matrix those
    primaries give (the lecture's matrix, derived).
-   :func:`fitted_cie_rgb_to_xyz_matrix`: the matrix that maps
    colour-science's *Wright & Guild* table onto its *CIE 1931* *XYZ* table
    (the lecture's matrix, fitted), and its scale.
-   :func:`cie_rgb_cmfs`: the *CIE 1931 RGB* colour matching functions at
    1 nm, from the *XYZ* ones.
-   :func:`match_weights`: the primaries' amounts matching a test light.
-   :func:`cone_fundamentals`: *Stockman & Sharpe* 2 degree and *Smith &
    Pokorny* 1975 cone fundamentals.

Definitions
-----------
A unit of each primary is monochromatic light at 700, 546.1 and 435.8 nm
(the *CIE 1931* standard observer's values there, interpolated linearly at
546.1 and 435.8 nm), in the amounts for which one unit of each together
matches the equal-energy white *E*, scaled so that the red unit has
luminance 1: the matrix P whose columns are their *XYZ*. Its luminances are
1 : 4.5890 : 0.0603 (the *CIE 1931* units: 1 : 4.5907 : 0.0601) and P,
normalised so that (1, 1, 1) gives (1, 1, 1), is the lecture's matrix::

    0.49000 0.31000 0.20000 / 0.17697 0.81240 0.01063 / 0.00000 0.01000 0.99000

within 1.9e-4 (:func:`cie_rgb_to_xyz_matrix`; the *CIE 1931* tables are
rounded and the primaries' values at 546.1 and 435.8 nm interpolated). Fitted
instead, [x, y, z](l) = s M [r, g, b](l) by least squares over the *Wright &
Guild* table's 81 wavelengths with M's rows summing to 1 (as printed), M is the
lecture's matrix within 4e-5 and s (the *Y* row's sum) = 1 / 0.17697 within
0.002 %: the lecture's 1/0.17697 factor is the *Wright & Guild* units' scale
(:func:`fitted_cie_rgb_to_xyz_matrix`). The *CIE
1931 RGB* colour matching functions are r, g, b (l) = P^-1 [x, y, z](l): the
amounts of the primaries matching unit power at l. They have *Wright &
Guild*'s negative lobe (r < 0 from 436 to 546 nm; 440 to 545 nm in the 5 nm
table): a monochromatic light
there is matched only with red light *added to the test side*, test +
|r| R = g G + b B, the negative weight of :func:`match_weights`. They agree
with colour-science's *Wright & Guild* table (5 nm, five decimals) within
3.6e-4 (the *CIE 1931* *XYZ* table was itself derived from it and rounded).

Cone fundamentals are colour-science's tables, each normalised to a peak of
1: *Stockman & Sharpe* (2000) 2 degree (390 - 830 nm, 1 nm) and *Smith &
Pokorny* (1975) (380 - 780 nm, 5 nm), the fundamentals whose matrix on
*Judd-Vos* XYZ :mod:`cvd` uses.

References
----------
-   :cite:`CIE1932` : CIE. (1932). Commission internationale de l'Eclairage
    proceedings, 1931 (primaries 700, 546.1 and 435.8 nm; the *RGB* to *XYZ*
    transformation).
-   :cite:`Wright1929` : Wright, W. D. (1929). A re-determination of the
    trichromatic coefficients of the spectral colours. Transactions of the
    Optical Society, 30(4), 141-164; :cite:`Guild1931` : Guild, J. (1931).
    The colorimetric properties of the spectrum. Philosophical
    Transactions of the Royal Society of London A, 230, 149-187.
-   :cite:`Stockman2000` : Stockman, A., & Sharpe, L. T. (2000). The
    spectral sensitivities of the middle- and long-wavelength-sensitive
    cones derived from measurements in observers of known genotype. Vision
    Research, 40(13), 1711-1737.
-   :cite:`Smith1975` : Smith, V. C., & Pokorny, J. (1975). Spectral
    sensitivity of the foveal cone photopigments between 400 and 500 nm.
    Vision Research, 15(2), 161-171.
-   :cite:`Mansencal2024` : Mansencal, T., et al. colour-science 0.4.x,
    ``colour.MSDS_CMFS``, ``colour.RGB_COLOURSPACES["CIE RGB"]``.
"""

from __future__ import annotations

import numbers

import numpy as np

from .checks import choice, describe, real
from .chromaticity import CIE_RGB_PRIMARY_WAVELENGTHS, xyz_to_xy
from .colour_science import import_colour
from .spectra import CMFS_RANGE, check_spectrum, cmfs_cie1931, observer_wavelengths
from .srgb_colour_space import rgb_to_xyz_matrix

__all__ = [
    "WRIGHT_GUILD_NAME",
    "CONE_FUNDAMENTALS",
    "EQUAL_ENERGY_WHITE_XY",
    "wright_guild_rgb_cmfs",
    "monochromatic_xyz",
    "primaries_xyz",
    "cie_rgb_to_xyz_matrix",
    "fitted_cie_rgb_to_xyz_matrix",
    "cie_rgb_cmfs",
    "stimulus_xyz",
    "match_weights",
    "cone_fundamentals",
]

WRIGHT_GUILD_NAME = "Wright & Guild 1931 2 Degree RGB CMFs"
CONE_FUNDAMENTALS = {
    "STOCKMAN_SHARPE_2": "Stockman & Sharpe 2 Degree Cone Fundamentals",
    "SMITH_POKORNY_1975": "Smith & Pokorny 1975 Normal Trichromats",
}
EQUAL_ENERGY_WHITE_XY = np.array([1 / 3, 1 / 3])


def _table(name: str) -> tuple[np.ndarray, np.ndarray]:
    msds = import_colour().MSDS_CMFS[name]
    return np.array(msds.wavelengths, dtype=np.float64), np.array(msds.values, dtype=np.float64)


def wright_guild_rgb_cmfs() -> tuple[np.ndarray, np.ndarray]:
    """
    Return colour-science's *Wright & Guild 1931 2 Degree RGB CMFs*.

    Returns
    -------
    tuple
        ``(wavelengths, rgb_bar)``: 380 - 780 nm at 5 nm and r, g, b, shape
        (81, 3), r negative from 440 to 545 nm (the table's wavelengths).

    References
    ----------
    :cite:`Wright1929`, :cite:`Guild1931`
    """

    return _table(WRIGHT_GUILD_NAME)


def _at_wavelength(wavelength, table: np.ndarray, name: str) -> np.ndarray:
    """A table on the observer's 1 nm wavelengths, interpolated linearly at a wavelength."""
    wavelength = real(wavelength, name, *CMFS_RANGE)
    return np.array([np.interp(wavelength, cmfs_cie1931()[0], column) for column in table.T])


def _integrated(test, table: np.ndarray) -> np.ndarray:
    """A table on the observer's 1 nm wavelengths at a test wavelength, or summed with a test
    spectrum at the observer's 1 nm wavelengths within its range (as :mod:`spectral`)."""
    if isinstance(test, numbers.Real):
        return _at_wavelength(test, table, "test")
    if not isinstance(test, (tuple, list)) or len(test) != 2:
        raise ValueError(f"test={describe(test)}: expected a wavelength in nm or a pair (wavelengths, values)")
    wavelengths, values = check_spectrum(test[0], test[1], f"test={describe(test)}")
    summed = observer_wavelengths(wavelengths)
    return np.interp(summed, wavelengths, values) @ table[np.searchsorted(cmfs_cie1931()[0], summed)]


def monochromatic_xyz(wavelength) -> np.ndarray:
    """
    Return the *CIE 1931* *XYZ* of unit power at a wavelength in 360 - 830
    nm, the colour matching functions interpolated linearly. Shape (3,).
    """

    return _at_wavelength(wavelength, cmfs_cie1931()[1], "wavelength")


def primaries_xyz() -> np.ndarray:
    """
    Return the *XYZ* of one unit of each *CIE 1931* primary, as columns:
    one unit of each together matches *E*, the red unit's *Y* is 1
    (module docstring, "Definitions"). Shape (3, 3).

    Examples
    --------
    >>> primaries_xyz()[1].round(4).tolist()
    [1.0, 4.589, 0.0603]
    """

    monochromatic = np.array([monochromatic_xyz(w) for w in CIE_RGB_PRIMARY_WAVELENGTHS])
    matrix = rgb_to_xyz_matrix(xyz_to_xy(monochromatic), EQUAL_ENERGY_WHITE_XY)
    return matrix / matrix[1, 0]


def cie_rgb_to_xyz_matrix() -> np.ndarray:
    """
    Return the *CIE RGB* to *XYZ* matrix of the monochromatic primaries,
    normalised so that *RGB* (1, 1, 1) gives *XYZ* (1, 1, 1), as the
    lecture writes it.

    Examples
    --------
    >>> cie_rgb_to_xyz_matrix().round(5).tolist()
    [[0.49019, 0.30988, 0.19993], [0.17702, 0.81232, 0.01067], [-0.0, 0.01007, 0.98993]]
    """

    return rgb_to_xyz_matrix(xyz_to_xy(primaries_xyz().T), EQUAL_ENERGY_WHITE_XY)


def fitted_cie_rgb_to_xyz_matrix() -> tuple[np.ndarray, float]:
    """
    Return the *CIE RGB* to *XYZ* matrix fitted to colour-science's tables:
    the least-squares map from its *Wright & Guild* r, g, b to its *CIE
    1931* x, y, z at the former's 81 wavelengths, written s M with M's rows
    summing to 1 (the lecture's form).

    Returns
    -------
    tuple
        ``(M, s)``: M, shape (3, 3), and the scale s, the *Y* row's sum
        (1 / 0.17697 in the lecture's convention: the luminance of r's unit).

    Examples
    --------
    >>> matrix, scale = fitted_cie_rgb_to_xyz_matrix()
    >>> matrix.round(5).tolist(), round(1 / scale, 5)
    ([[0.49003, 0.30996, 0.20001], [0.17697, 0.8124, 0.01063], [1e-05, 0.01, 0.98999]], 0.17697)
    """

    wavelengths, rgb_bar = wright_guild_rgb_cmfs()
    xyz_bar = cmfs_cie1931()[1][np.searchsorted(cmfs_cie1931()[0], wavelengths)]
    fit = np.linalg.lstsq(rgb_bar, xyz_bar, rcond=None)[0].T
    scale = float(fit[1].sum())
    return fit / fit.sum(axis=1, keepdims=True), scale


def cie_rgb_cmfs() -> tuple[np.ndarray, np.ndarray]:
    """
    Return the *CIE 1931 RGB* colour matching functions at 1 nm.

    Returns
    -------
    tuple
        ``(wavelengths, rgb_bar)``: 360 - 830 nm at 1 nm and
        P^-1 [x, y, z](l), shape (471, 3) (module docstring).
    """

    wavelengths, xyz_bar = cmfs_cie1931()
    return wavelengths, np.linalg.solve(primaries_xyz(), xyz_bar.T).T


def stimulus_xyz(test) -> np.ndarray:
    """
    Return the *CIE 1931* *XYZ* of a test light: unit power at a wavelength
    in nm, or a spectrum ``(wavelengths, values)`` summed at the observer's
    1 nm wavelengths within its range (as :mod:`spectral`), not normalised.

    Raises
    ------
    ValueError
        ``test=repr(value): ...`` for a wavelength outside 360 - 830 nm or a
        malformed spectrum.
    """

    return _integrated(test, cmfs_cie1931()[1])


def match_weights(test) -> np.ndarray:
    """
    Return the amounts of the three *CIE 1931* primaries that match a test
    light, from the colour matching functions.

    Parameters
    ----------
    test
        A wavelength in nm (unit power there: the weights are the colour
        matching functions' values) or a spectrum ``(wavelengths, values)``
        (the weights are the sums of its product with them, at 1 nm).

    Returns
    -------
    numpy.ndarray
        ``(r, g, b)``, shape (3,): ``primaries_xyz() @ weights`` is the test
        light's *XYZ* (:func:`stimulus_xyz`). A negative weight is that
        primary's light added to the test side: test + |w| primary = the
        other two.

    Raises
    ------
    ValueError
        See :func:`stimulus_xyz`.

    Examples
    --------
    >>> match_weights(500).round(5).tolist()
    [-0.07169, 0.08538, 0.04777]
    """

    return _integrated(test, cie_rgb_cmfs()[1])


def cone_fundamentals(name: str = "STOCKMAN_SHARPE_2") -> tuple[np.ndarray, np.ndarray]:
    """
    Return cone fundamentals for a figure.

    Parameters
    ----------
    name
        ``"STOCKMAN_SHARPE_2"`` (390 - 830 nm, 1 nm) or
        ``"SMITH_POKORNY_1975"`` (380 - 780 nm, 5 nm).

    Returns
    -------
    tuple
        ``(wavelengths, lms_bar)``: l, m, s, shape (n, 3), each with a
        peak of 1.

    References
    ----------
    :cite:`Stockman2000`, :cite:`Smith1975`
    """

    return _table(CONE_FUNDAMENTALS[choice(name, "name", tuple(CONE_FUNDAMENTALS))])
