"""
Daltonization: Error Redistribution for Dichromats
==================================================

Moves the colour differences a dichromat cannot see into channels they can,
the method of *Fidaner, Lin & Ozguven (2005)* used by Vischeck-style tools,
on *linear* sRGB / Rec.709 with the simulations of :mod:`cvd`:

-   :data:`ERROR_MODIFICATION`: the error-redistribution matrices.
-   :func:`daltonize_parameters`: the whole correction as linear maps.
-   :func:`daltonize_linear`: the correction of colours.

Definition
----------
With S the simulation of the deficiency (:func:`cvd.simulate_linear`) and M
the deficiency's matrix of :data:`ERROR_MODIFICATION`:

    err = rgb - S(rgb),    daltonized = clip(rgb + M err, 0, 1)

For *PROTAN* and *DEUTAN*, M = [[0, 0, 0], [0.7, 1, 0], [0.7, 0, 1]], the
published matrix: the red error is dropped and added, 0.7 of it, to green
and blue, with the green and blue errors kept. The report gives no matrix
for tritans; *TRITAN* uses the variant common in open implementations,
[[1, 0, 0.7], [0, 1, 0.7], [0, 0, 0]], which moves the blue error into red
and green. It is not from a peer-reviewed source. *ACHROMAT* is refused:
there is no channel left to move the error into.

What it can do: colours that a dichromat sees correctly (err = 0: greys,
and for Viénot's model the blues and yellows of its plane) are unchanged;
a difference lost along the missing cone's axis, such as red against green
for a protanope, comes back as a difference of lightness and blue that they
see, so regions that the simulation merges can become distinct again.

What it cannot do: it cannot give back the missing dimension of colour, so
it can make another pair confusable as it separates one (two colours whose
corrections land on one point); the weight 0.7 is a heuristic of the
report, not a model of perception, and it is not tuned to the severity or
to the image; changes pushed outside [0, 1] are clipped, so saturated
colours gain less; and it changes the image for every viewer, so it is a
viewing aid, not a fix of the scene (see :mod:`legibility_fixes`).

References
----------
-   :cite:`Fidaner2005` : Fidaner, O., Lin, P., & Ozguven, N. (2005).
    Analysis of Color Blindness. Stanford University, Psych 221 project
    report (with its MATLAB code, as kept in
    https://github.com/joergdietrich/daltonize, doc/conv_img.m).
-   :cite:`Dietrich2015` : Dietrich, J. daltonize,
    https://github.com/joergdietrich/daltonize (the same definition in
    Python).
"""

from __future__ import annotations

import numpy as np

from . import cvd
from .checks import as_float_array, choice

__all__ = [
    "DALTONIZE_DEFICIENCIES",
    "ERROR_MODIFICATION",
    "daltonize_parameters",
    "daltonize_linear",
]

DALTONIZE_DEFICIENCIES = ("PROTAN", "DEUTAN", "TRITAN")
_RED_GREEN_ERROR_TO_GREEN_BLUE = np.array([[0.0, 0.0, 0.0], [0.7, 1.0, 0.0], [0.7, 0.0, 1.0]])
ERROR_MODIFICATION = {
    "PROTAN": _RED_GREEN_ERROR_TO_GREEN_BLUE,
    "DEUTAN": _RED_GREEN_ERROR_TO_GREEN_BLUE,
    "TRITAN": np.array([[1.0, 0.0, 0.7], [0.0, 1.0, 0.7], [0.0, 0.0, 0.0]]),
}


def _check_deficiency(deficiency) -> str:
    if deficiency == "ACHROMAT":
        raise ValueError(
            "deficiency='ACHROMAT': daltonizing needs a dichromat's remaining colour "
            f"channels; expected one of {', '.join(DALTONIZE_DEFICIENCIES)}"
        )
    return choice(deficiency, "deficiency", DALTONIZE_DEFICIENCIES)


def daltonize_parameters(deficiency, severity=1.0, method="AUTO"):
    """
    Return the daltonization (before clipping) as linear-RGB maps, in the
    form of :func:`cvd.simulation_parameters`: ``(matrix_1, matrix_2,
    separation_normal)``, each matrix I + M (I - S) for a simulation matrix
    S. A colour c becomes ``matrix_1 @ c`` where ``separation_normal . c >=
    0`` (always, when ``separation_normal`` is None) and ``matrix_2 @ c``
    elsewhere (the two half-planes of *Brettel et al. (1997)*).

    Parameters
    ----------
    deficiency
        One of :data:`DALTONIZE_DEFICIENCIES`.
    severity, method
        As :func:`cvd.simulate_linear`.

    Returns
    -------
    tuple
        (3x3 array, 3x3 array or None, (3,) array or None).

    References
    ----------
    :cite:`Fidaner2005`
    """

    modification = ERROR_MODIFICATION[_check_deficiency(deficiency)]
    matrix_1, matrix_2, normal = cvd.simulation_parameters(deficiency, severity, method)

    def correction(simulation):
        return np.eye(3) + modification @ (np.eye(3) - simulation)

    return correction(matrix_1), None if matrix_2 is None else correction(matrix_2), normal


def daltonize_linear(rgb, deficiency, severity=1.0, method="AUTO"):
    """
    Daltonize display-linear sRGB: rgb + M (rgb - S(rgb)), clipped to [0, 1].

    Parameters
    ----------
    rgb
        Display-linear sRGB, shape (..., 3).
    deficiency, severity, method
        As :func:`daltonize_parameters`.

    Returns
    -------
    :class:`numpy.ndarray`
        Daltonized linear RGB in [0, 1], shape (..., 3).

    References
    ----------
    :cite:`Fidaner2005`, :cite:`Dietrich2015`
    """

    rgb = as_float_array(rgb, "rgb")
    modification = ERROR_MODIFICATION[_check_deficiency(deficiency)]
    error = rgb - cvd.simulate_linear(rgb, deficiency, severity, method)
    return np.clip(rgb + error @ modification.T, 0.0, 1.0)
