"""
The Colour Matching Experiment's Split Disc
===========================================

What the two halves of the experiment's disc show (:mod:`.colour_matching`
holds the primaries and the matching):

-   :func:`matched_weights`: the weights whose mix has the test light's *XYZ*.
-   :func:`sides_xyz`: the *XYZ* of each half for weights of the three
    *CIE 1931* primaries.
-   :func:`display_scale`: the factor the disc is shown at.
-   :func:`disc_colors`: the linear *Rec.709* colour of each half.

Definitions
-----------
The test half shows the test light T plus every primary whose weight is
negative, at the amount |w|; the other half shows the primaries whose weights
are positive, each at its weight (a weight of 0 adds nothing anywhere)::

    test half = T + sum_{w_i < 0} |w_i| P_i,   mix half = sum_{w_i > 0} w_i P_i,

P_i the *XYZ* of one unit of primary i (:func:`colour_matching.primaries_xyz`).
The halves are equal exactly when P w = T, the match of
:func:`colour_matching.match_weights`.

Each half's *XYZ* is shown as linear *Rec.709* with the add-on's 4-decimal
matrix and no adaptation (as light colours are, :mod:`.spectral`), scaled by
:func:`display_scale`, the one factor that makes the matched colour's largest
component 1. The primaries are monochromatic, so outside the *Rec.709* gamut,
and so are most of their mixes and every monochromatic test light: their
negative components are clipped to 0, as a light colour's are. Both halves
go through the same map, so halves of equal *XYZ* show the same colour; two
halves that differ only in what the clipping removes show the same colour too
(the display cannot show the difference).
"""

from __future__ import annotations

import numpy as np

from .checks import as_float_array, describe
from .colour_matching import primaries_xyz
from .spectral import linear_rec709_from_xyz

__all__ = ["check_weights", "matched_weights", "sides_xyz", "display_scale", "disc_colors"]


def check_weights(weights) -> np.ndarray:
    """The weights as a float64 array of 3, or ValueError naming them."""
    array = as_float_array(weights, "weights")
    if array.shape != (3,) or not np.all(np.isfinite(array)):
        raise ValueError(f"weights={describe(weights)}: expected 3 finite real numbers (red, green, blue)")
    return array


def _test_xyz(test_xyz) -> np.ndarray:
    array = as_float_array(test_xyz, "test_xyz")
    if array.shape != (3,) or not np.all(np.isfinite(array)) or not array[1] > 0:
        raise ValueError(f"test_xyz={describe(test_xyz)}: expected the XYZ of a light the observer sees (Y > 0)")
    return array


def matched_weights(test_xyz) -> np.ndarray:
    """
    Return the weights w with P w = test_xyz (P: :func:`colour_matching.primaries_xyz`), the
    match :func:`colour_matching.match_weights` gives for the light of that *XYZ*. Shape (3,).
    """

    return np.linalg.solve(primaries_xyz(), _test_xyz(test_xyz))


def sides_xyz(test_xyz, weights) -> tuple[np.ndarray, np.ndarray]:
    """
    Return the *XYZ* of the test half and of the mix half (module docstring).

    Parameters
    ----------
    test_xyz
        The test light's *XYZ* (:func:`colour_matching.stimulus_xyz`), Y > 0.
    weights
        The amounts of the red, green and blue primaries, any finite reals.

    Examples
    --------
    >>> from shading_lab.addon.maths.colour_matching import match_weights, stimulus_xyz
    >>> test, mix = sides_xyz(stimulus_xyz(500), match_weights(500))
    >>> bool(abs(test - mix).max() < 1e-12)
    True
    """

    test_xyz, weights = _test_xyz(test_xyz), check_weights(weights)
    primaries = primaries_xyz()
    return test_xyz + primaries @ np.maximum(-weights, 0.0), primaries @ np.maximum(weights, 0.0)


def display_scale(test_xyz) -> float:
    """
    Return the factor that makes the largest component of the matched colour
    (the test half at the match, negative components clipped) 1.
    """

    test_xyz = _test_xyz(test_xyz)
    matched, _mix = sides_xyz(test_xyz, matched_weights(test_xyz))
    return float(1.0 / np.maximum(linear_rec709_from_xyz(matched), 0.0).max())


def disc_colors(test_xyz, weights) -> tuple[tuple, tuple]:
    """
    Return the linear *Rec.709* colours of the test half and the mix half:
    display_scale(test_xyz) times each half's *XYZ* in linear *Rec.709*,
    negative components clipped to 0 (module docstring).
    """

    scale = display_scale(test_xyz)
    return tuple(tuple(float(c) for c in scale * np.maximum(linear_rec709_from_xyz(side), 0.0))
                 for side in sides_xyz(test_xyz, weights))

