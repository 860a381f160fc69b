"""
Fix Suggestions for Confusable Colours
======================================

For a pair of colours that :mod:`legibility` finds confusable, finds the
smallest change to one of them that makes the pair distinct for every
selected deficiency, inside the display gamut:

-   :func:`is_distinct`: the condition a fix must meet.
-   :func:`suggest_fix`: the smallest change to one colour.
-   :func:`suggest_fixes`: one suggestion per confusable pair of a report
    (:func:`iter_fixes`: the same, one pair at a time).
-   :func:`input_for_color`: the colour input that gives a region a
    suggested colour, for a region whose colour is linear in that input.

Definitions
-----------
-   *Distinct*: CIEDE2000 at least ``distinct_at`` under normal vision and
    under each selected deficiency (simulated as :func:`legibility.
    simulate_display` does). A fix aims at "clearly distinct", not just at
    "not confusable" (``confusable_below``), so that the verdict does not
    hang on a boundary that a re-render's noise could cross.
-   *Change*: CIEDE2000 between the original colour and the suggestion
    (normal vision); *smallest* is over the colours of the first stage
    that has any solution, stages keeping as much of the colour as they
    can, in the CIELAB cylinder L*, C*ab, h_ab:

    1.  *LIGHTNESS*: L* only (a* and b* kept),
    2.  *LIGHTNESS_CHROMA*: L* and C*ab (hue angle kept),
    3.  *LIGHTNESS_CHROMA_HUE*: all three.

    Either colour of the pair may change; the earlier stage wins, then the
    smaller change.
-   *Gamut*: display-linear sRGB in [0, 1] on every channel.

The search is a grid over the stage's coordinates (steps
:data:`COARSE_STEPS`) refined around the best solution found
(:data:`REFINEMENTS` times, each step divided by :data:`REFINE_FACTOR`), so
the change is the smallest to within about the last step,
:data:`SEARCH_TOLERANCE` in L* and C*ab. Solutions thinner than a coarse
step can be missed.

References
----------
-   :cite:`Sharma2005` : CIEDE2000, as in :mod:`legibility`.
-   :cite:`CIE2004` : CIE. (2004). CIE 15:2004 Colorimetry, 3rd edition
    (CIELAB and its cylindrical coordinates L*, C*ab, h_ab).
"""

from __future__ import annotations

import numpy as np

from . import cvd
from .checks import as_float_array, describe
from .colour_science import import_colour
from .legibility import (DISTINCT_DELTA_E, NORMAL, check_deficiencies, check_thresholds, cielab,
                         simulate_display, xyz_from_linear_srgb)
from .srgb_colour_space import D65_WHITE_XY

__all__ = [
    "STAGES",
    "COARSE_STEPS",
    "MAX_CHROMA",
    "REFINEMENTS",
    "REFINE_FACTOR",
    "SEARCH_TOLERANCE",
    "is_distinct",
    "suggest_fix",
    "suggest_fixes",
    "iter_fixes",
    "input_for_color",
]

STAGES = ("LIGHTNESS", "LIGHTNESS_CHROMA", "LIGHTNESS_CHROMA_HUE")
# Which of (L*, C*ab, h_ab) each stage may change.
_FREE = {"LIGHTNESS": (True, False, False), "LIGHTNESS_CHROMA": (True, True, False),
         "LIGHTNESS_CHROMA_HUE": (True, True, True)}
# Coarse grid steps (L*, C*ab, degrees of h_ab) per stage: fine where the grid is small.
COARSE_STEPS = {"LIGHTNESS": (0.25, 0.0, 0.0), "LIGHTNESS_CHROMA": (1.0, 2.0, 0.0),
                "LIGHTNESS_CHROMA_HUE": (2.5, 5.0, 10.0)}
# Above the largest C*ab of the sRGB gamut (about 134, the blue primary).
MAX_CHROMA = 140.0
REFINEMENTS = 5
REFINE_FACTOR = 4.0
SEARCH_TOLERANCE = COARSE_STEPS["LIGHTNESS_CHROMA_HUE"][0] / REFINE_FACTOR**REFINEMENTS


def _lch(lab: np.ndarray) -> np.ndarray:
    return np.stack([lab[..., 0], np.hypot(lab[..., 1], lab[..., 2]),
                     np.degrees(np.arctan2(lab[..., 2], lab[..., 1])) % 360], axis=-1)


def _lab(lch: np.ndarray) -> np.ndarray:
    hue = np.radians(lch[..., 2])
    return np.stack([lch[..., 0], lch[..., 1] * np.cos(hue), lch[..., 1] * np.sin(hue)], axis=-1)


def _linear_rgb(lab: np.ndarray) -> np.ndarray:
    # The exact inverse (not the published 4-decimal one), so that a colour round-trips.
    rgb_from_xyz = np.linalg.inv(xyz_from_linear_srgb())
    return import_colour().Lab_to_XYZ(lab, D65_WHITE_XY) @ rgb_from_xyz.T


def _check_color(color, name: str) -> np.ndarray:
    array = as_float_array(color, name)
    if array.shape != (3,) or not np.isfinite(array).all() or array.min() < 0 or array.max() > 1:
        raise ValueError(f"{name}={describe(color)}: expected 3 display-linear values in [0, 1]")
    return array


def is_distinct(colors, other, *, deficiencies=("PROTAN", "DEUTAN", "TRITAN"), severity=1.0,
                method="AUTO", distinct_at=DISTINCT_DELTA_E):
    """
    Return whether each colour is distinct from ``other``: CIEDE2000 at least
    ``distinct_at`` under normal vision and under every deficiency.

    Parameters
    ----------
    colors
        Display-linear sRGB, shape (..., 3).
    other
        One display-linear sRGB colour, shape (3,).
    deficiencies, severity, method
        As :func:`legibility.pairwise_measures`.
    distinct_at
        CIEDE2000 threshold, a finite real >= 0.

    Returns
    -------
    :class:`numpy.ndarray`
        Booleans, shape (...).

    References
    ----------
    :cite:`Sharma2005`
    """

    distinct_at, _ = check_thresholds(distinct_at, 0.0)
    colors = as_float_array(colors, "colors")
    distinct = np.ones(colors.shape[:-1], dtype=bool)
    for vision in (NORMAL,) + check_deficiencies(deficiencies):
        seen = cielab(simulate_display(colors, vision, severity, method))
        seen_other = cielab(simulate_display(other, vision, severity, method))
        distinct &= import_colour().delta_E(seen, seen_other, method="CIE 2000") >= distinct_at
    return distinct


def _grid(centre: np.ndarray, half_widths: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """LCh points on a grid around ``centre``; a zero step keeps that coordinate."""
    axes = [np.arange(c - w, c + w + s / 2, s) if s else np.array([c])
            for c, w, s in zip(centre, half_widths, steps)]
    points = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    inside = (points[:, 0] >= 0) & (points[:, 0] <= 100) & (points[:, 1] >= 0)
    return points[inside]


def _best(original_lab, candidates_lch, other, settings):
    """The candidate of smallest change that is in gamut and distinct, or None."""
    lab = _lab(candidates_lch)
    rgb = _linear_rgb(lab)
    in_gamut = np.all((rgb >= 0) & (rgb <= 1), axis=-1)
    lab, rgb, lch = lab[in_gamut], rgb[in_gamut], candidates_lch[in_gamut]
    if not len(rgb):
        return None
    good = is_distinct(rgb, other, **settings)
    if not good.any():
        return None
    change = import_colour().delta_E(original_lab, lab[good], method="CIE 2000")
    k = int(np.argmin(change))
    return lch[good][k], rgb[good][k], float(change[k])


def _search(color, other, stage, settings):
    original_lab = cielab(color)
    original_lch = _lch(original_lab)
    steps = np.array(COARSE_STEPS[stage])
    free = np.array(_FREE[stage])
    whole_range = np.array([50.0, MAX_CHROMA / 2, 180.0])
    centre = np.where(free, whole_range, original_lch)
    found = _best(original_lab, _grid(centre, whole_range * free, steps), other, settings)
    for _ in range(REFINEMENTS):
        if found is None:
            return None
        refined = _best(original_lab, _grid(found[0], steps, steps / REFINE_FACTOR),
                        other, settings)
        found = refined if refined is not None and refined[2] <= found[2] else found
        steps = steps / REFINE_FACTOR
    return found


def suggest_fix(color, other, *, deficiencies=("PROTAN", "DEUTAN", "TRITAN"), severity=1.0,
                method="AUTO", distinct_at=DISTINCT_DELTA_E):
    """
    Return the smallest change to ``color`` that makes it distinct from
    ``other`` for every deficiency and normal vision, in gamut, trying the
    stages of :data:`STAGES` in order.

    Parameters
    ----------
    color
        The colour to change, display-linear sRGB in [0, 1], shape (3,).
    other
        The colour kept, display-linear sRGB in [0, 1], shape (3,).
    deficiencies, severity, method, distinct_at
        As :func:`is_distinct`.

    Returns
    -------
    dict or None
        ``"color"`` (display-linear sRGB, a list of 3 floats), ``"lab"``
        (its L*, a*, b*), ``"delta_e"`` (CIEDE2000 of the change) and
        ``"stage"`` (one of :data:`STAGES`); None when no stage has a
        solution.

    References
    ----------
    :cite:`Sharma2005`, :cite:`CIE2004`
    """

    color = _check_color(color, "color")
    other = _check_color(other, "other")
    settings = {"deficiencies": check_deficiencies(deficiencies), "severity": severity,
                "method": method, "distinct_at": check_thresholds(distinct_at, 0.0)[0]}
    for deficiency in settings["deficiencies"]:
        cvd.resolve_method(deficiency, severity, method)
    for stage in STAGES:
        found = _search(color, other, stage, settings)
        if found is not None:
            lch, rgb, change = found
            return {"color": rgb.tolist(), "lab": _lab(lch).tolist(), "delta_e": change,
                    "stage": stage}
    return None


def suggest_fixes(report):
    """
    Return a suggestion for each confusable pair of a
    :func:`legibility.legibility_report`, with its settings and
    ``distinct_at``: the better of changing ``"a"`` or ``"b"`` (the earlier
    stage, then the smaller change).

    Parameters
    ----------
    report
        A dict as :func:`legibility.legibility_report` returns.

    Returns
    -------
    list
        Dicts with ``"a"``, ``"b"``, ``"change"`` (the name of the region
        to recolour, or None when no fix was found) and, from
        :func:`suggest_fix`, ``"color"``, ``"lab"``, ``"delta_e"`` and
        ``"stage"``.
    """

    return list(iter_fixes(report))


def iter_fixes(report):
    """
    Yield the suggestions of :func:`suggest_fixes` one confusable pair at a
    time (a search each), so that a caller can show its progress.
    """

    if not hasattr(report, "get") or not {"regions", "pairs", "settings", "thresholds"} <= set(report):
        raise ValueError(f"report={describe(report)}: expected a dict from legibility_report")
    colors = {region["name"]: region["color"] for region in report["regions"]}
    settings = {key: report["settings"][key] for key in ("deficiencies", "severity", "method")}
    settings["distinct_at"] = report["thresholds"]["distinct_at"]
    for pair in report["pairs"]:
        if not any(pair["confusable"].values()):
            continue
        candidates = []
        for change, keep in ((pair["a"], pair["b"]), (pair["b"], pair["a"])):
            fix = suggest_fix(colors[change], colors[keep], **settings)
            if fix is not None:
                candidates.append((STAGES.index(fix["stage"]), fix["delta_e"], change, fix))
        if candidates:
            _, _, change, fix = min(candidates, key=lambda candidate: candidate[:2])
            yield {"a": pair["a"], "b": pair["b"], "change": change, **fix}
        else:
            yield {"a": pair["a"], "b": pair["b"], "change": None, "color": None,
                   "lab": None, "delta_e": None, "stage": None}


def input_for_color(value, offset, color, new_color):
    """
    Return the colour input that turns a region's ``color`` into
    ``new_color``, for a region whose colour is, channel by channel,
    ``offset + value * shading``: ``value`` the input (a material's albedo
    or emission colour), ``offset`` what the region shows whatever the
    input (emission, ambient), ``shading`` unknown (the light and geometry
    at the region's median pixel), solved from ``color``.

    A channel whose shading cannot be solved (its input or its lit part,
    ``color - offset``, is 0) takes the mean shading of the channels that
    can (the light taken as white). An input below 0 is clipped to 0 (the
    colour is then not reached).

    Parameters
    ----------
    value, offset, color, new_color
        Linear RGB triples.

    Returns
    -------
    tuple or None
        ``(input, reached)``: the new input (a list of 3 floats) and whether
        no channel was clipped; None when no channel's shading can be solved
        (a black input, or a region that shows only its offset).
    """

    value, offset, color, new_color = (np.asarray(v, dtype=float) for v in (value, offset, color, new_color))
    lit = color - offset
    solvable = (value > 0) & (lit > 0)
    if not solvable.any():
        return None
    shading = np.where(solvable, lit / np.where(solvable, value, 1.0), 0.0)
    shading = np.where(solvable, shading, shading[solvable].mean())
    new_input = (new_color - offset) / shading
    return np.maximum(new_input, 0.0).tolist(), bool(np.all(new_input >= 0))
