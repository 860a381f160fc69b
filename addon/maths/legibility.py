"""
Legibility for Colour-Vision Deficiencies
=========================================

Decides which regions of an image (a render's materials or objects, whose
colours :func:`regions.region_statistics` finds) become confusable for a
viewer with a colour-vision deficiency:

-   :func:`cielab`, :func:`relative_luminance`, :func:`contrast_ratio`,
    :func:`simulate_display`: the measures.
-   :func:`pairwise_measures`: CIEDE2000 and the WCAG 2 contrast ratio of
    every pair of colours, under normal vision and each deficiency.
-   :func:`legibility_report`: the verdicts, as a JSON-ready dict.

Colours are *display-linear* sRGB / Rec.709 in [0, 1]: the light the display
emits, which is what the simulations of :mod:`cvd` model.

Definitions
-----------
-   *Representative colour*: the per-channel median of the region's pixels in
    linear RGB (:func:`regions.region_statistics` says why).
-   *Simulated colour*: the deficiency is simulated on the representative
    colour, then clipped to [0, 1] as a display would show it. Viénot and
    Machado are linear, Brettel is linear on each side of its plane, so for
    a flat region this equals the representative of the simulated pixels;
    it costs one colour per region instead of one simulation of the whole
    image per deficiency, and a suggested fix (a changed representative
    colour, :mod:`legibility_fixes`) is checked by exactly the same
    computation as the render it replaces.
-   *Colour difference*: CIEDE2000, colour-science's
    ``delta_E(..., method="CIE 2000")``, on CIELAB under the D65 white of
    sRGB (the display's white, to which the viewer adapts).
-   *Contrast ratio*: WCAG 2's (L1 + 0.05) / (L2 + 0.05), L1 the lighter
    relative luminance, L = 0.2126 R + 0.7152 G + 0.0722 B of linear RGB.
    WCAG 2.x linearises sRGB codes with the threshold 0.03928 (from a draft
    of sRGB) where IEC 61966-2-1 has 0.04045; no 8-bit code lies between
    the two (10/255 = 0.03922, 11/255 = 0.04314), and the colours here are
    already linear, so no linearisation is needed.
-   *Confusable*: a pair is confusable for a deficiency when its CIEDE2000
    is at least ``distinct_at`` in normal vision and below
    ``confusable_below`` under the deficiency.

Thresholds
----------
-   :data:`DISTINCT_DELTA_E` = 10: "clearly distinct". One CIEDE2000 unit is
    about one just noticeable difference (JND) of large samples in the
    laboratory; 10 is several JNDs even for the uncontrolled displays and
    small marks that :cite:`Stone2014` measured.
-   :data:`CONFUSABLE_DELTA_E` = 5: below it two colours are hard to tell
    apart in practice: about twice the CIELAB JND of 2.3 :cite:`Mahy1994`,
    and within the range that :cite:`Stone2014`'s crowdsourced viewers
    needed before they reliably saw two patches as different.
-   :data:`WCAG_NON_TEXT_CONTRAST` = 3: WCAG 2's minimum contrast ratio for
    large text and graphical objects (success criteria 1.4.3 and 1.4.11),
    reported in ``"thresholds"`` for tools that gate on contrast as well.

References
----------
-   :cite:`Sharma2005` : Sharma, G., Wu, W., & Dalal, E. N. (2005). The
    CIEDE2000 color-difference formula: Implementation notes, supplementary
    test data, and mathematical observations. Color Research & Application,
    30(1), 21-30.
-   :cite:`Mahy1994` : Mahy, M., Van Eycken, L., & Oosterlinck, A. (1994).
    Evaluation of uniform color spaces developed after the adoption of
    CIELAB and CIELUV. Color Research & Application, 19(2), 105-121.
-   :cite:`Stone2014` : Stone, M., Szafir, D. A., & Setlur, V. (2014). An
    Engineering Model for Color Difference as a Function of Size. Color and
    Imaging Conference, 22, 253-258.
-   :cite:`W3C2008` : W3C. (2008). Web Content Accessibility Guidelines
    (WCAG) 2.0, definitions of "contrast ratio" and "relative luminance";
    WCAG 2.1 (2018), success criterion 1.4.11 Non-text Contrast.
-   :cite:`IEC1999` : IEC 61966-2-1:1999, sRGB.
"""

from __future__ import annotations

import numpy as np

from . import cvd
from .checks import as_float_array, describe, integer, real
from .colour_science import import_colour
from .regions import REPRESENTATIVE_STATISTIC
from .srgb_colour_space import D65_WHITE_XY, REC709_LUMINANCE_WEIGHTS

__all__ = [
    "NORMAL",
    "DISTINCT_DELTA_E",
    "CONFUSABLE_DELTA_E",
    "WCAG_NON_TEXT_CONTRAST",
    "DEFAULT_MIN_PIXELS",
    "REGION_STATUSES",
    "xyz_from_linear_srgb",
    "check_deficiencies",
    "check_thresholds",
    "cielab",
    "relative_luminance",
    "contrast_ratio",
    "simulate_display",
    "pairwise_measures",
    "legibility_report",
]

NORMAL = "NORMAL"
DISTINCT_DELTA_E = 10.0
CONFUSABLE_DELTA_E = 5.0
WCAG_NON_TEXT_CONTRAST = 3.0
WCAG_FLARE = 0.05
# An 8 x 8 patch: below it the anti-aliased border is most of the region.
DEFAULT_MIN_PIXELS = 64
MAX_MIN_PIXELS = 2**31 - 1
REGION_STATUSES = ("OK", "TOO_SMALL", "HIDDEN")


def check_deficiencies(deficiencies) -> tuple:
    """Return ``deficiencies`` as a tuple of distinct names of
    :data:`cvd.DEFICIENCIES`, at least one, or raise ValueError."""
    names = tuple(deficiencies) if isinstance(deficiencies, (list, tuple)) else None
    if (not names or len(set(names)) != len(names)
            or not all(isinstance(name, str) and name in cvd.DEFICIENCIES for name in names)):
        raise ValueError(
            f"deficiencies={describe(deficiencies)}: expected a non-empty list of distinct "
            f"names from {', '.join(cvd.DEFICIENCIES)}"
        )
    return names


def check_thresholds(distinct_at, confusable_below) -> tuple:
    """Return the two thresholds as floats: finite, >= 0 and
    ``confusable_below <= distinct_at``, or raise ValueError."""
    distinct_at = real(distinct_at, "distinct_at", 0.0)
    confusable_below = real(confusable_below, "confusable_below", 0.0, distinct_at)
    return distinct_at, confusable_below


def _check_colors(colors, name: str) -> np.ndarray:
    array = as_float_array(colors, name)
    if array.ndim == 0 or array.shape[-1] != 3:
        raise ValueError(f"{name} has shape {array.shape}: expected shape (..., 3)")
    if not np.isfinite(array).all():
        raise ValueError(f"{name}={describe(colors)}: expected finite values")
    return array


def xyz_from_linear_srgb():
    """
    Return the matrix from linear sRGB to CIE XYZ (Y = 1 for white) of
    IEC 61966-2-1, colour-science's ``RGB_COLOURSPACES["sRGB"]``.

    References
    ----------
    :cite:`IEC1999`
    """

    return import_colour().RGB_COLOURSPACES["sRGB"].matrix_RGB_to_XYZ


def cielab(rgb):
    """
    Convert display-linear sRGB to CIELAB under the D65 white of sRGB.

    XYZ comes from :func:`xyz_from_linear_srgb`, IEC 61966-2-1's matrix as
    colour-science has it, so that the CIEDE2000 values are colour-science's
    on the same colours (a matrix derived from the primaries to full
    precision would move them by up to 7e-3; with the published matrix,
    white has a* = 0.008, b* = 0.004).

    Parameters
    ----------
    rgb
        Linear RGB, shape (..., 3).

    Returns
    -------
    :class:`numpy.ndarray`
        L*, a*, b*, shape (..., 3).

    References
    ----------
    :cite:`IEC1999`
    """

    xyz = _check_colors(rgb, "rgb") @ xyz_from_linear_srgb().T
    return import_colour().XYZ_to_Lab(xyz, D65_WHITE_XY)


def relative_luminance(rgb):
    """
    Return WCAG 2's relative luminance of display-linear sRGB,
    L = 0.2126 R + 0.7152 G + 0.0722 B.

    Parameters
    ----------
    rgb
        Display-linear sRGB, shape (..., 3).

    Returns
    -------
    :class:`numpy.ndarray`
        Relative luminance, shape (...).

    References
    ----------
    :cite:`W3C2008`
    """

    return _check_colors(rgb, "rgb") @ REC709_LUMINANCE_WEIGHTS


def contrast_ratio(rgb_1, rgb_2):
    """
    Return the WCAG 2 contrast ratio (L1 + 0.05) / (L2 + 0.05), L1 the
    lighter of the two relative luminances: 1 to 21.

    Parameters
    ----------
    rgb_1, rgb_2
        Display-linear sRGB in [0, 1], shape (..., 3).

    Returns
    -------
    :class:`numpy.ndarray`
        Contrast ratios, shape (...).

    References
    ----------
    :cite:`W3C2008`

    Examples
    --------
    >>> float(contrast_ratio([1.0, 1.0, 1.0], [0.0, 0.0, 0.0]))
    21.0
    """

    luminance_1 = relative_luminance(rgb_1)
    luminance_2 = relative_luminance(rgb_2)
    lighter = np.maximum(luminance_1, luminance_2)
    darker = np.minimum(luminance_1, luminance_2)
    return (lighter + WCAG_FLARE) / (darker + WCAG_FLARE)


def simulate_display(rgb, deficiency, severity=1.0, method="AUTO"):
    """
    Return what a viewer with ``deficiency`` sees of display-linear colours:
    :func:`cvd.simulate_linear` clipped to [0, 1], as the display shows it.

    Parameters
    ----------
    rgb
        Linear RGB, shape (..., 3).
    deficiency
        :data:`NORMAL` (``rgb`` unchanged) or one of :data:`cvd.DEFICIENCIES`.
    severity, method
        As :func:`cvd.simulate_linear`.

    Returns
    -------
    :class:`numpy.ndarray`
        Simulated linear RGB in [0, 1], shape (..., 3).
    """

    simulated = cvd.simulate_linear(rgb, None if deficiency == NORMAL else deficiency,
                                    severity, method)
    return np.clip(simulated, 0.0, 1.0)


def pairwise_measures(colors, *, deficiencies=("PROTAN", "DEUTAN", "TRITAN"),
                      severity=1.0, method="AUTO"):
    """
    Return CIEDE2000 and the WCAG 2 contrast ratio of every pair of colours,
    under normal vision and under each deficiency.

    Parameters
    ----------
    colors
        Display-linear sRGB, shape (N, 3).
    deficiencies
        Names from :data:`cvd.DEFICIENCIES`.
    severity, method
        As :func:`cvd.simulate_linear`, the same for every deficiency.

    Returns
    -------
    tuple
        (pairs, delta_e, contrast): ``pairs`` the (P, 2) indices i < j in
        row-major order; ``delta_e`` and ``contrast`` dicts keyed
        :data:`NORMAL` and by deficiency, each value of shape (P,).

    References
    ----------
    :cite:`Sharma2005`, :cite:`W3C2008`
    """

    colors = _check_colors(colors, "colors")
    if colors.ndim != 2:
        raise ValueError(f"colors has shape {colors.shape}: expected shape (N, 3)")
    visions = (NORMAL,) + check_deficiencies(deficiencies)
    pairs = np.stack(np.triu_indices(len(colors), k=1), axis=-1)
    seen = np.stack([simulate_display(colors, vision, severity, method) for vision in visions])
    lab = cielab(seen)
    delta_e = import_colour().delta_E(lab[:, pairs[:, 0]], lab[:, pairs[:, 1]],
                                      method="CIE 2000")
    contrast = contrast_ratio(seen[:, pairs[:, 0]], seen[:, pairs[:, 1]])
    return (pairs, dict(zip(visions, np.reshape(delta_e, (len(visions), -1)))),
            dict(zip(visions, np.reshape(contrast, (len(visions), -1)))))


def _region_status(region: dict, min_pixels: int) -> str:
    if region["pixel_count"] == 0 or region["color"] is None:
        return "HIDDEN"
    return "TOO_SMALL" if region["pixel_count"] < min_pixels else "OK"


def _check_regions(regions) -> list:
    problem = None
    if not isinstance(regions, (list, tuple)):
        problem = "a list"
    elif not all(hasattr(region, "get") and isinstance(region.get("name"), str)
                 and isinstance(region.get("pixel_count"), int) for region in regions):
        problem = "dicts with a 'name' (str), 'pixel_count' (int) and 'color'"
    elif len({region["name"] for region in regions}) != len(regions):
        problem = "distinct names"
    if problem:
        raise ValueError(f"regions={describe(regions)}: expected {problem}")
    for region in regions:
        if region["pixel_count"] and region.get("color") is not None:
            color = _check_colors(region["color"], "regions[...]['color']")
            if color.shape != (3,) or color.min() < 0 or color.max() > 1:
                raise ValueError(f"regions[...]['color']={describe(region['color'])}: "
                                 "expected 3 display-linear values in [0, 1]")
    return list(regions)


def legibility_report(regions, *, deficiencies=("PROTAN", "DEUTAN", "TRITAN"), severity=1.0,
                      method="AUTO", min_pixels=DEFAULT_MIN_PIXELS,
                      distinct_at=DISTINCT_DELTA_E, confusable_below=CONFUSABLE_DELTA_E):
    """
    Return the legibility report of regions, as a JSON-ready dict.

    Parameters
    ----------
    regions
        Dicts with ``"name"``, ``"pixel_count"`` and ``"color"`` (display-
        linear sRGB in [0, 1], or None when hidden), as
        :func:`regions.region_statistics` returns; other keys are kept.
    deficiencies
        Names from :data:`cvd.DEFICIENCIES`.
    severity, method
        As :func:`cvd.simulate_linear`.
    min_pixels
        Regions with fewer visible pixels are reported as *TOO_SMALL* and
        left out of the pairs; an integer >= 0.
    distinct_at, confusable_below
        CIEDE2000 thresholds, finite reals >= 0 with
        ``confusable_below <= distinct_at``, see the module's definitions.

    Returns
    -------
    dict
        ``"regions"`` (each with ``"status"``, one of
        :data:`REGION_STATUSES`), ``"pairs"`` (``"a"``, ``"b"``,
        ``"delta_e"`` and ``"contrast_ratio"`` keyed :data:`NORMAL` and by
        deficiency, ``"confusable"`` keyed by deficiency), ``"confusable"``
        (any pair confusable for any deficiency), ``"settings"`` and
        ``"thresholds"``.

    References
    ----------
    :cite:`Sharma2005`, :cite:`Mahy1994`, :cite:`Stone2014`,
    :cite:`W3C2008`
    """

    regions = _check_regions(regions)
    deficiencies = check_deficiencies(deficiencies)
    methods = {deficiency: cvd.resolve_method(deficiency, severity, method)
               for deficiency in deficiencies}
    min_pixels = integer(min_pixels, "min_pixels", 0, MAX_MIN_PIXELS)
    distinct_at, confusable_below = check_thresholds(distinct_at, confusable_below)

    reported = [dict(region, status=_region_status(region, min_pixels)) for region in regions]
    shown = [region for region in reported if region["status"] == "OK"]
    pairs = []
    if len(shown) > 1:
        indices, delta_e, contrast = pairwise_measures(
            [region["color"] for region in shown], deficiencies=deficiencies,
            severity=severity, method=method)
        for k, (i, j) in enumerate(indices):
            distinct = delta_e[NORMAL][k] >= distinct_at
            pairs.append({
                "a": shown[i]["name"],
                "b": shown[j]["name"],
                "delta_e": {vision: float(values[k]) for vision, values in delta_e.items()},
                "contrast_ratio": {vision: float(values[k]) for vision, values in contrast.items()},
                "confusable": {deficiency: bool(distinct and delta_e[deficiency][k] < confusable_below)
                               for deficiency in deficiencies},
            })
    return {
        "regions": reported,
        "pairs": pairs,
        "confusable": any(any(pair["confusable"].values()) for pair in pairs),
        "settings": {
            "deficiencies": list(deficiencies),
            "severity": float(severity),
            "method": method,
            "methods": methods,
            "min_pixels": min_pixels,
            "statistic": REPRESENTATIVE_STATISTIC,
            "delta_e": "CIE 2000, CIELAB under D65",
            "contrast_ratio": "WCAG 2",
        },
        "thresholds": {
            "distinct_at": distinct_at,
            "confusable_below": confusable_below,
            "wcag_non_text_contrast": WCAG_NON_TEXT_CONTRAST,
        },
    }
