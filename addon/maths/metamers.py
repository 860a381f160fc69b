"""
Metamers
========

Defines reflectances that match under one illuminant and differ under
another ("physically, only spectra exist"):

-   :func:`metameric_black`: the part of a reflectance no observer sees
    under an illuminant (*Cohen & Kappauf*'s matrix R).
-   :func:`metamer`: a different physically valid reflectance with the same
    *XYZ* under a reference illuminant.
-   :func:`color_difference`: CIEDE2000 between two reflectances under an
    illuminant.
-   :func:`metamerism_index`: the metamerism index of a pair for a change of
    illuminant (*ISO 18314-4*, colour-science's implementation).

Definitions
-----------
On the wavelengths l_1 ... l_N a reflectance and its illuminants share
(:func:`reflectance.summation_wavelengths`), with W the colour matching
functions weighted by the reference illuminant (N x 3,
:func:`reflectance.weighted_cmfs`), *XYZ* = W^T r. *Cohen & Kappauf*'s
projector onto the "fundamental" space is R = W (W^T W)^-1 W^T; every
reflectance splits into its fundamental R r, which alone sets *XYZ*, and its
metameric black (I - R) r, which *XYZ* does not see. Any r + b with b a
black and r + b in [0, 1] is a metamer of r.

``method="BLACK"`` (the default) adds the black that a second (``test``)
illuminant shows most: with V the test illuminant's weighted colour
matching functions, the blacks that change the test *XYZ* are the columns'
span of B = (I - R) V (the test *XYZ* change of any black b is
V^T b = B^T b). Over 4096 directions c (a *Fibonacci* sphere) the black
d = B c is scaled by the largest s >= 0 keeping r + s d in [0, 1], and the
direction with the largest CIEDE2000 from r under the test illuminant wins.
The result is exactly metameric (to rounding, about 1e-16) and touches 0 or
1 at some wavelength.

``method="OTSU2018"`` recovers a smooth reflectance from the reference
*XYZ* with colour-science's *Otsu et al. (2018)* basis (the recovery
methods of ``colour.XYZ_to_sd`` that run without SciPy are *Otsu 2018*,
*Mallett 2019* and *Smits 1999*; *Jakob 2019* and *Meng 2015* import SciPy's
optimiser). Its 380 - 730 nm at 10 nm are sampled at the shared 1 nm
wavelengths (linearly, held constant beyond 730 nm) and corrected into the exact metamers by alternating projections onto
{r : W^T r = XYZ} and [0, 1]. It does not maximise the difference under
``test``.

Colour differences are CIEDE2000 between CIELAB values under the
illuminant, its white the perfect white under it (*XYZ* with *Y* = 1).

References
----------
-   :cite:`Cohen1982` : Cohen, J. B., & Kappauf, W. E. (1982). Metameric
    color stimuli, fundamental metamers, and Wyszecki's metameric blacks.
    American Journal of Psychology, 95(4), 537-564.
-   :cite:`Wyszecki1982` : Wyszecki, G., & Stiles, W. S. (1982). Color
    Science, 2nd edition, section 3.8 (metamerism, metameric blacks).
-   :cite:`Otsu2018` : Otsu, H., Yamamoto, M., & Hachisuka, T. (2018).
    Reproducing Spectral Reflectances From Tristimulus Colours. Computer
    Graphics Forum, 37(6), 370-381.
-   :cite:`ISO2024` : ISO 18314-4:2024, Analytical colorimetry, part 4:
    metamerism index for pairs of samples for change of illuminant.
-   :cite:`Sharma2005` : Sharma, G., Wu, W., & Dalal, E. N. (2005). The
    CIEDE2000 color-difference formula. Color Research & Application, 30(1).
-   :cite:`Mansencal2024` : Mansencal, T., et al. colour-science 0.4.x,
    ``colour.XYZ_to_sd``, ``colour.difference.XYZ_to_metamerism_index``,
    ``colour.delta_E``.
"""

from __future__ import annotations

import warnings

import numpy as np

from .checks import choice, describe
from .chromaticity import xyz_to_xy
from .colour_science import import_colour
from .reflectance import illuminant_source, reflectance_spectrum, summation_wavelengths, weighted_cmfs

__all__ = [
    "METHODS",
    "DIRECTIONS",
    "metameric_black",
    "metamer",
    "color_difference",
    "metamerism_index",
]

METHODS = ("BLACK", "OTSU2018")
DIRECTIONS = 4096  # black directions METHOD "BLACK" tries
SMALLEST_DIFFERENCE = 1e-6  # CIEDE2000 under the test illuminant below which "BLACK" found no metamer
# Alternating projections for "OTSU2018": the most rounds, and the box violation accepted.
PROJECTION_ROUNDS = 200
BOX_TOLERANCE = 1e-12


class _Setting:
    """A reflectance and two illuminants on their shared 1 nm wavelengths."""

    def __init__(self, reflectance, illuminant, test):
        wavelengths, values = reflectance_spectrum(reflectance)
        reference_light = illuminant_source(illuminant)
        test_light = illuminant_source(test, "test")
        self.wavelengths = summation_wavelengths(wavelengths, reference_light[0], test_light[0])
        self.values = np.interp(self.wavelengths, wavelengths, values)
        self.reference = weighted_cmfs(reference_light, self.wavelengths)
        self.test = weighted_cmfs(test_light, self.wavelengths, "test")

    def black_projector(self) -> np.ndarray:
        """I - R: the projector onto the reference illuminant's metameric blacks."""
        w = self.reference
        return np.eye(len(w)) - w @ np.linalg.solve(w.T @ w, w.T)


def _lab(xyz, white_xyz):
    return import_colour().XYZ_to_Lab(xyz, xyz_to_xy(white_xyz))


def _delta_e_2000(lab_1, lab_2):
    return import_colour().delta_E(lab_1, lab_2, method="CIE 2000")


def metameric_black(reflectance, illuminant="D65") -> tuple[np.ndarray, np.ndarray]:
    """
    Return the metameric black of a reflectance under an illuminant,
    (I - R) r (module docstring), on the shared 1 nm wavelengths.

    Parameters
    ----------
    reflectance
        See :func:`reflectance.reflectance_spectrum`.
    illuminant
        See :func:`reflectance.illuminant_source`.

    Returns
    -------
    tuple
        ``(wavelengths, black)``; ``black`` can be negative and its *XYZ*
        under ``illuminant`` is 0.

    References
    ----------
    :cite:`Cohen1982`
    """

    setting = _Setting(reflectance, illuminant, illuminant)
    return setting.wavelengths, setting.black_projector() @ setting.values


def _fibonacci_sphere(count: int) -> np.ndarray:
    index = np.arange(count) + 0.5
    z = 1 - 2 * index / count
    angle = np.pi * (1 + 5**0.5) * index
    radius = np.sqrt(1 - z**2)
    return np.stack([radius * np.cos(angle), radius * np.sin(angle), z])


def _largest_scales(values: np.ndarray, directions: np.ndarray) -> np.ndarray:
    """For each column d, the largest s >= 0 with values + s d in [0, 1]."""
    with np.errstate(divide="ignore", invalid="ignore"):
        room = np.where(directions > 0, (1 - values)[:, None] / directions,
                        np.where(directions < 0, -values[:, None] / directions, np.inf))
    return np.maximum(room.min(axis=0), 0.0)


def _black_metamer(setting: _Setting, reflectance) -> np.ndarray:
    blacks = setting.black_projector() @ setting.test @ _fibonacci_sphere(DIRECTIONS)
    candidates = setting.values[:, None] + _largest_scales(setting.values, blacks) * blacks
    test_white = setting.test.sum(axis=0)
    original = _lab(setting.values @ setting.test, test_white)
    differences = _delta_e_2000(_lab(candidates.T @ setting.test, test_white), original)
    if not differences.max() > SMALLEST_DIFFERENCE:
        raise ValueError(f"reflectance={describe(reflectance)}: no black the test illuminant shows keeps it in "
                         "[0, 1] (it is 0 or 1 where every such black would leave the range); "
                         "use method='OTSU2018'")
    return np.clip(candidates[:, int(np.argmax(differences))], 0.0, 1.0)


def _otsu2018_metamer(setting: _Setting) -> np.ndarray:
    target = setting.values @ setting.reference
    with warnings.catch_warnings():  # its notes that it works at 10 nm, 380 - 730 nm
        warnings.filterwarnings("ignore", module=r"colour\.")
        sd = import_colour().XYZ_to_sd(target, method="Otsu 2018")
    values = np.interp(setting.wavelengths, sd.wavelengths, sd.values)
    w = setting.reference
    for _ in range(PROJECTION_ROUNDS):
        values = values + w @ np.linalg.solve(w.T @ w, target - values @ w)
        if values.min() >= -BOX_TOLERANCE and values.max() <= 1 + BOX_TOLERANCE:
            return np.clip(values, 0.0, 1.0)
        values = np.clip(values, 0.0, 1.0)
    raise ValueError("method='OTSU2018' found no metamer in [0, 1] for this reflectance; use method='BLACK'")


def metamer(reflectance, illuminant="D65", method: str = "BLACK", test="A") -> tuple[np.ndarray, np.ndarray]:
    """
    Return a metamer of a reflectance: a different reflectance in [0, 1]
    with the same *XYZ* under ``illuminant``.

    Parameters
    ----------
    reflectance
        See :func:`reflectance.reflectance_spectrum`.
    illuminant
        The reference illuminant (:func:`reflectance.illuminant_source`).
    method
        ``"BLACK"``: the reflectance plus the metameric black that differs
        most (CIEDE2000) under ``test``; ``"OTSU2018"``: colour-science's
        *Otsu et al. (2018)* recovery, made exact (module docstring).
    test
        The illuminant ``"BLACK"`` maximises the difference under.

    Returns
    -------
    tuple
        ``(wavelengths, values)``: the 1 nm wavelengths the reflectance and
        both illuminants share, and values in [0, 1].

    Raises
    ------
    ValueError
        Naming ``reflectance``, ``illuminant``, ``test`` or ``method``; for
        ``"BLACK"`` also naming ``reflectance`` if no black keeps it in
        [0, 1] (the perfect white has no metamer).

    References
    ----------
    :cite:`Cohen1982`, :cite:`Otsu2018`

    Examples
    --------
    >>> wavelengths, values = metamer("ColorChecker N Ohta/dark skin")
    >>> round(float(color_difference("ColorChecker N Ohta/dark skin", (wavelengths, values), "A")), 1)
    9.3
    """

    method = choice(method, "method", METHODS)
    setting = _Setting(reflectance, illuminant, test)
    values = _black_metamer(setting, reflectance) if method == "BLACK" else _otsu2018_metamer(setting)
    return setting.wavelengths, values


def _xyz_pair(a, b, illuminant, parameter: str, names=("a", "b")):
    """XYZ of a and b (their parameters called ``names``) and the white, under ``illuminant``, on the
    wavelengths all three share."""
    spectra = reflectance_spectrum(a, names[0]), reflectance_spectrum(b, names[1])
    light = illuminant_source(illuminant, parameter)
    summed = summation_wavelengths(spectra[0][0], spectra[1][0], light[0])
    weights = weighted_cmfs(light, summed, parameter)
    xyz = [np.interp(summed, wavelengths, values) @ weights for wavelengths, values in spectra]
    return xyz[0], xyz[1], weights.sum(axis=0)


def color_difference(a, b, illuminant="D65") -> float:
    """
    Return CIEDE2000 between two reflectances under an illuminant.

    Parameters
    ----------
    a, b
        Reflectances (:func:`reflectance.reflectance_spectrum`).
    illuminant
        See :func:`reflectance.illuminant_source`.

    References
    ----------
    :cite:`Sharma2005`
    """

    xyz_a, xyz_b, white = _xyz_pair(a, b, illuminant, "illuminant")
    return float(_delta_e_2000(_lab(xyz_a, white), _lab(xyz_b, white)))


def metamerism_index(standard, sample, reference="D65", test="A") -> float:
    """
    Return the metamerism index of a pair of reflectances for a change from
    the ``reference`` to the ``test`` illuminant.

    This is
    ``colour.difference.XYZ_to_metamerism_index`` (colour-science 0.4.7's
    defaults: multiplicative correction in *XYZ*, CIEDE2000) on the *XYZ*
    this module sums, with the test illuminant's perfect white as the
    CIELAB white.

    References
    ----------
    :cite:`ISO2024`, :cite:`Mansencal2024`
    """

    names = ("standard", "sample")
    std_r, spl_r, _ = _xyz_pair(standard, sample, reference, "reference", names)
    std_t, spl_t, white_t = _xyz_pair(standard, sample, test, "test", names)
    return float(import_colour().difference.XYZ_to_metamerism_index(
        spl_t, std_t, spl_r, std_r, correction="Multiplicative", method="CIE 2000", illuminant=xyz_to_xy(white_t)))
