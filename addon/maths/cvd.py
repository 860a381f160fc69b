"""
Colour-Vision-Deficiency Simulation
===================================

Simulates colour-vision deficiencies on *linear* sRGB / Rec.709 values
(decode sRGB first, encode after, clip only at the end):

-   :func:`vienot1999_matrix`: protanopia and deuteranopia, one 3x3 matrix.
-   :func:`brettel1997_parameters`: dichromacies including tritanopia, two
    3x3 matrices chosen by the side of a separation plane.
-   :func:`machado2009_matrix`: anomalous trichromacy at any severity.
-   :func:`achromat_matrix`: achromatopsia as Rec.709 luminance.
-   :func:`resolve_method`, :func:`simulate_linear`, :func:`simulate_srgb8`.

The LMS model is :mod:`.cone_model`'s (*DaltonLens*'s default, *Smith &
Pokorny (1975)* on *Judd-Vos* XYZ). Only numpy is imported at module import
time; colour-science is imported lazily by the *Brettel* and *Machado*
functions.

References
----------
-   :cite:`Brettel1997` : Brettel, H., Viénot, F., & Mollon, J. D. (1997).
    Computerized simulation of color appearance for dichromats. Journal of
    the Optical Society of America A, 14(10), 2647-2655.
-   :cite:`Vienot1999` : Viénot, F., Brettel, H., & Mollon, J. D. (1999).
    Digital video colourmaps for checking the legibility of displays by
    dichromats. Color Research & Application, 24(4), 243-252.
-   :cite:`Machado2009` : Machado, G. M., Oliveira, M. M., & Fernandes, L.
    A. F. (2009). A Physiologically-based Model for Simulation of Color Vision
    Deficiency. IEEE Transactions on Visualization and Computer Graphics,
    15(6), 1291-1298.
-   :cite:`Burrus2021` : Burrus, N. DaltonLens-Python,
    https://github.com/DaltonLens/DaltonLens-Python (the reference
    implementation these functions are checked against).
"""

from __future__ import annotations

import numpy as np

from .checks import as_float_array, check_last_axis, choice, describe, real
from .colour_science import import_colour
from .cone_model import LINEAR_RGB_FROM_LMS, LMS_FROM_LINEAR_RGB, LMS_FROM_XYZ_JUDD_VOS_SMITH_POKORNY_1975, judd_vos_xy
from .srgb import code8, srgb_decode, srgb_encode
from .srgb_colour_space import REC709_LUMINANCE_WEIGHTS, xyz_from_xy

__all__ = [
    "DEFICIENCIES",
    "METHODS",
    "LUMINANCE_METHOD",
    "BRETTEL1997_ANCHOR_WAVELENGTHS",
    "vienot1999_matrix",
    "brettel1997_parameters",
    "machado2009_matrix",
    "achromat_matrix",
    "resolve_method",
    "simulate_linear",
    "simulate_srgb8",
]

DEFICIENCIES = ("PROTAN", "DEUTAN", "TRITAN", "ACHROMAT")
METHODS = ("AUTO", "VIENOT1999", "BRETTEL1997", "MACHADO2009")
# What "AUTO" resolves to for ACHROMAT (no explicit method models it).
LUMINANCE_METHOD = "LUMINANCE"

# Wavelengths (nm) whose colours a dichromat sees unchanged, short one first.
BRETTEL1997_ANCHOR_WAVELENGTHS = {
    "PROTAN": (475, 575),
    "DEUTAN": (475, 575),
    "TRITAN": (485, 660),
}

_CONE_INDEX = {"PROTAN": 0, "DEUTAN": 1, "TRITAN": 2}
_MACHADO2009_NAMES = {
    "PROTAN": "Protanomaly",
    "DEUTAN": "Deuteranomaly",
    "TRITAN": "Tritanomaly",
}


def _check_severity(severity) -> float:
    return real(severity, "severity", 0.0, 1.0)


def _check_deficiency(deficiency, method: str, modelled: tuple, *,
                      method_is_a_parameter: bool = False) -> str:
    """The deficiency, if ``method`` models it. The parameter at fault is the method when the
    caller chose it (resolve_method), else the deficiency (a function that is one method)."""
    deficiency = choice(deficiency, "deficiency", DEFICIENCIES)
    if deficiency not in modelled:
        if method_is_a_parameter:
            use = ("method='BRETTEL1997', 'MACHADO2009' or 'AUTO'" if deficiency == "TRITAN"
                   else "method='AUTO'")
            raise ValueError(
                f"method={method!r} does not model deficiency={deficiency!r} (it "
                f"models {', '.join(modelled)}); use {use}"
            )
        use = {"TRITAN": "brettel1997_parameters or machado2009_matrix",
               "ACHROMAT": "achromat_matrix"}[deficiency]
        raise ValueError(
            f"deficiency={deficiency!r}: expected one of {', '.join(modelled)}, "
            f"which {method} models; use {use}"
        )
    return deficiency


def _rgb_projection_matrix(plane_normal_lms: np.ndarray, cone: int) -> np.ndarray:
    """Linear-RGB matrix projecting LMS along ``cone`` onto a plane through 0."""
    projection = np.eye(3)
    projection[cone] = -plane_normal_lms / plane_normal_lms[cone]
    projection[cone, cone] = 0.0
    return LINEAR_RGB_FROM_LMS @ projection @ LMS_FROM_LINEAR_RGB


def vienot1999_matrix(deficiency):
    """
    Return the *Viénot et al. (1999)* dichromacy matrix in linear RGB.

    The LMS colour is projected along the missing cone's axis onto the plane
    through black, blue (0, 0, 1) and yellow (1, 1, 0), which a protanope or
    deuteranope sees unchanged. The matrix has rank 2 and is idempotent.

    Parameters
    ----------
    deficiency
        *PROTAN* or *DEUTAN*; Viénot's plane does not model *TRITAN*.

    Returns
    -------
    :class:`numpy.ndarray`
        Matrix M of shape (3, 3), simulated = M @ rgb.

    References
    ----------
    :cite:`Vienot1999`, :cite:`Burrus2021`

    Examples
    --------
    >>> vienot1999_matrix("PROTAN")[0, :2].round(5).tolist()
    [0.11238, 0.88762]
    """

    deficiency = _check_deficiency(deficiency, "VIENOT1999", ("PROTAN", "DEUTAN"))
    blue = LMS_FROM_LINEAR_RGB @ [0.0, 0.0, 1.0]
    yellow = LMS_FROM_LINEAR_RGB @ [1.0, 1.0, 0.0]
    return _rgb_projection_matrix(np.cross(yellow, blue), _CONE_INDEX[deficiency])


def _spectral_lms(wavelength: float) -> np.ndarray:
    """LMS direction of a monochromatic light, from the CIE 1931 2° CMFs."""
    cmfs = import_colour().MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    xyz = cmfs[wavelength]
    xy_judd_vos = judd_vos_xy(xyz[:2] / np.sum(xyz))
    return LMS_FROM_XYZ_JUDD_VOS_SMITH_POKORNY_1975 @ xyz_from_xy(xy_judd_vos)


def brettel1997_parameters(deficiency):
    """
    Return the *Brettel et al. (1997)* dichromacy simulation as two linear-RGB
    matrices and the normal of the plane that chooses between them.

    In LMS, colours are projected along the missing cone's axis onto one of
    two half-planes through the neutral axis (RGB white, as *DaltonLens*
    does by default, so that white stays white) and a monochromatic anchor:
    475 and 575 nm for *PROTAN* and *DEUTAN*, 485 and 660 nm for *TRITAN*
    (CIE 1931 2° CMFs, moved to *Judd-Vos* chromaticities like the primaries).
    The separation plane contains the neutral and the missing cone's axis.

    Sign convention: ``separation_normal`` n is a unit vector in *linear RGB*
    oriented so that the short-wavelength anchor (475 or 485 nm) lies on its
    positive side. A colour c uses ``matrix_1`` (the short-wavelength
    half-plane) where dot(n, c) >= 0 and ``matrix_2`` otherwise. Both
    matrices agree on the separation plane, so the choice there is immaterial.

    Parameters
    ----------
    deficiency
        *PROTAN*, *DEUTAN* or *TRITAN*.

    Returns
    -------
    tuple
        (matrix_1, matrix_2, separation_normal): two (3, 3) matrices M with
        simulated = M @ rgb and a (3,) vector.

    References
    ----------
    :cite:`Brettel1997`, :cite:`Smith1975`, :cite:`Vos1978`,
    :cite:`Burrus2021`
    """

    deficiency = _check_deficiency(
        deficiency, "BRETTEL1997", ("PROTAN", "DEUTAN", "TRITAN")
    )
    cone = _CONE_INDEX[deficiency]
    neutral = LMS_FROM_LINEAR_RGB @ np.ones(3)
    anchor_1, anchor_2 = (
        _spectral_lms(wavelength)
        for wavelength in BRETTEL1997_ANCHOR_WAVELENGTHS[deficiency]
    )
    separation_lms = np.cross(neutral, np.eye(3)[cone])
    if np.dot(separation_lms, anchor_1) < 0:
        separation_lms = -separation_lms
    # dot(n_lms, LMS c) == dot(LMS^T n_lms, c): the same test in RGB.
    separation_normal = LMS_FROM_LINEAR_RGB.T @ separation_lms
    return (
        _rgb_projection_matrix(np.cross(neutral, anchor_1), cone),
        _rgb_projection_matrix(np.cross(neutral, anchor_2), cone),
        separation_normal / np.linalg.norm(separation_normal),
    )


def machado2009_matrix(deficiency, severity):
    """
    Return the *Machado et al. (2009)* anomalous-trichromacy matrix in linear
    RGB, interpolated linearly between the two neighbouring steps of the
    published table (severities 0.0, 0.1, ..., 1.0).

    colour-science 0.4.x's ``matrix_cvd_Machado2009`` extrapolates from the
    two steps above the severity instead (and returns the severity-1 matrix
    for any severity in (0.9, 1)); only its table is used here.

    Parameters
    ----------
    deficiency
        *PROTAN* (protanomaly), *DEUTAN* (deuteranomaly) or *TRITAN*
        (tritanomaly, which the authors model less well).
    severity
        Finite real in [0, 1]; 0 is the identity.

    Returns
    -------
    :class:`numpy.ndarray`
        Matrix M of shape (3, 3), simulated = M @ rgb.

    References
    ----------
    :cite:`Machado2009`
    """

    deficiency = _check_deficiency(
        deficiency, "MACHADO2009", ("PROTAN", "DEUTAN", "TRITAN")
    )
    severity = _check_severity(severity)
    machado_tables = import_colour().blindness.CVD_MATRICES_MACHADO2010
    table = machado_tables[_MACHADO2009_NAMES[deficiency]]
    steps = [table[key] for key in sorted(table)]
    position = severity * (len(steps) - 1)
    lower = min(int(np.floor(position)), len(steps) - 2)
    weight = position - lower
    return (1 - weight) * steps[lower] + weight * steps[lower + 1]


def achromat_matrix():
    """
    Return the achromatopsia matrix: every row holds the Rec.709 luminance
    weights, so each channel becomes Y = 0.2126 R + 0.7152 G + 0.0722 B.

    Returns
    -------
    :class:`numpy.ndarray`
        Matrix of shape (3, 3).

    References
    ----------
    ITU-R BT.709-6, item 3.2; :cite:`IEC1999`
    """

    return np.tile(REC709_LUMINANCE_WEIGHTS, (3, 1))


def resolve_method(deficiency, severity, method):
    """
    Resolve the simulation method, as *DaltonLens*'s ``Simulator_AutoSelect``.

    *AUTO* gives *BRETTEL1997* for *TRITAN*, *MACHADO2009* for severity < 1,
    *VIENOT1999* otherwise, and :data:`LUMINANCE_METHOD` (*LUMINANCE*) for
    *ACHROMAT*, which accepts only *AUTO*. Explicit methods are returned as
    given, except *VIENOT1999* with *TRITAN*, which is refused.

    Parameters
    ----------
    deficiency
        One of :data:`DEFICIENCIES`.
    severity
        Finite real in [0, 1].
    method
        One of :data:`METHODS`.

    Returns
    -------
    str
        *VIENOT1999*, *BRETTEL1997*, *MACHADO2009* or *LUMINANCE*.

    References
    ----------
    :cite:`Burrus2021`
    """

    deficiency = choice(deficiency, "deficiency", DEFICIENCIES)
    severity = _check_severity(severity)
    method = choice(method, "method", METHODS)
    if deficiency == "ACHROMAT":
        if method != "AUTO":
            raise ValueError(
                f"method={method!r} does not model deficiency='ACHROMAT' (simulated "
                f"by Rec.709 luminance); use method='AUTO'"
            )
        return LUMINANCE_METHOD
    if method == "VIENOT1999":
        _check_deficiency(deficiency, "VIENOT1999", ("PROTAN", "DEUTAN"),
                          method_is_a_parameter=True)
    if method != "AUTO":
        return method
    if deficiency == "TRITAN":
        return "BRETTEL1997"
    return "MACHADO2009" if severity < 1 else "VIENOT1999"


def _apply_matrix(matrix: np.ndarray, rgb: np.ndarray) -> np.ndarray:
    return rgb @ matrix.T


def _apply_brettel1997(rgb, matrix_1, matrix_2, separation_normal) -> np.ndarray:
    on_side_1 = (rgb @ separation_normal >= 0)[..., np.newaxis]
    return np.where(
        on_side_1, _apply_matrix(matrix_1, rgb), _apply_matrix(matrix_2, rgb)
    )


def simulation_parameters(deficiency, severity=1.0, method="AUTO"):
    """
    The linear-RGB model at this severity, as a node graph applies it:
    ``(matrix_1, matrix_2, separation_normal)``. A colour c becomes
    ``matrix_1 @ c`` where ``separation_normal . c >= 0`` (always, when
    ``separation_normal`` is None) and ``matrix_2 @ c`` elsewhere.

    The severity blend (1 - s) c + s M c of the dichromat models is folded into
    the matrices; Brettel's plane test is on the unblended colour, so it holds.

    Parameters
    ----------
    deficiency, severity, method
        As :func:`simulate_linear` (deficiency not None).

    Returns
    -------
    tuple
        (3x3 array, 3x3 array or None, (3,) array or None).
    """

    resolved = resolve_method(deficiency, severity, method)
    severity = float(severity)
    if resolved == "MACHADO2009":
        return machado2009_matrix(deficiency, severity), None, None

    def blend(matrix):
        return (1 - severity) * np.eye(3) + severity * matrix

    if resolved == "BRETTEL1997":
        matrix_1, matrix_2, normal = brettel1997_parameters(deficiency)
        return blend(matrix_1), blend(matrix_2), normal
    if resolved == "VIENOT1999":
        return blend(vienot1999_matrix(deficiency)), None, None
    return blend(achromat_matrix()), None, None


def simulate_linear(rgb, deficiency, severity=1.0, method="AUTO"):
    """
    Simulate a colour-vision deficiency on linear sRGB / Rec.709 values.

    *Viénot*, *Brettel* and the luminance simulation are dichromat models;
    severity s blends them linearly with the input, (1 - s) rgb + s sim, as
    *DaltonLens* does. *Machado* uses its own matrix at that severity.

    Parameters
    ----------
    rgb
        Linear RGB values, shape (..., 3).
    deficiency
        One of :data:`DEFICIENCIES`, or None for normal vision (a copy of
        ``rgb`` is returned; ``severity`` and ``method`` are still checked).
    severity
        Finite real in [0, 1].
    method
        One of :data:`METHODS`, see :func:`resolve_method`.

    Returns
    -------
    :class:`numpy.ndarray`
        Simulated linear RGB, float64, shape (..., 3), not clipped.

    References
    ----------
    :cite:`Vienot1999`, :cite:`Brettel1997`, :cite:`Machado2009`,
    :cite:`Burrus2021`
    """

    rgb = as_float_array(rgb, "rgb")
    check_last_axis(rgb, "rgb", 3)
    if deficiency is None:
        _check_severity(severity)
        choice(method, "method", METHODS)
        return rgb
    matrix_1, matrix_2, normal = simulation_parameters(deficiency, severity, method)
    if normal is None:
        return _apply_matrix(matrix_1, rgb)
    return _apply_brettel1997(rgb, matrix_1, matrix_2, normal)


def simulate_srgb8(codes, deficiency, severity=1.0, method="AUTO"):
    """
    Simulate a colour-vision deficiency on 8-bit sRGB codes: decode, simulate
    in linear RGB, clip to [0, 1], encode and round half up.

    Parameters
    ----------
    codes
        Integer sRGB codes in [0, 255] (e.g. uint8), shape (..., 3).
    deficiency, severity, method
        As :func:`simulate_linear`.

    Returns
    -------
    :class:`numpy.ndarray`
        Simulated sRGB codes, uint8, shape (..., 3).

    References
    ----------
    :cite:`IEC1999`, :cite:`Burrus2021`
    """

    array = np.asarray(codes)
    is_integer = array.dtype.kind in "iu"
    if not is_integer or (array.size and (array.min() < 0 or array.max() > 255)):
        raise ValueError(
            f"codes={describe(codes)}: expected integers in [0, 255]"
        )
    check_last_axis(array, "codes", 3)
    linear = simulate_linear(srgb_decode(array / 255), deficiency, severity, method)
    return code8(srgb_encode(np.clip(linear, 0.0, 1.0))).astype(np.uint8)
