"""Tests for addon/maths/daltonize.py (bpy-free): the published matrices, the correction against a
numpy reference written here from Fidaner, Lin & Ozguven's (2005) definition, greys unchanged."""


import numpy as np
import pytest

import bad_input
import legibility_cases as cases

from shading_lab.addon.maths import daltonize, legibility, cvd

# Fidaner et al.'s MATLAB (doc/conv_img.m of joergdietrich/daltonize): err2mod = [0 0 0; .7 1 0; .7 0 1].
PUBLISHED_ERR2MOD = np.array([[0, 0, 0], [0.7, 1, 0], [0.7, 0, 1]])
# The tritan variant of open implementations: the blue error into red and green.
TRITAN_VARIANT = np.array([[1, 0, 0.7], [0, 1, 0.7], [0, 0, 0]])
TOLERANCE_REFERENCE = 1e-12
TOLERANCE_MATRIX_FORM = 1e-12
# Greys are fixed points of Viénot and Brettel to rounding; Machado's table, printed to 6
# decimals, moves white by up to 7.2e-7 (its error, times 1.7 through the matrix): measured 1.2e-6.
TOLERANCE_GREY = 2e-6
SUPPORTED = [(d, m) for d in daltonize.DALTONIZE_DEFICIENCIES for m in cvd.METHODS
             if (d, m) != ("TRITAN", "VIENOT1999")]


def reference_daltonize(rgb, deficiency, severity, method):
    """The published definition, pixel by pixel: dtn = rgb + err2mod * (rgb - sim), then clipped."""
    modification = PUBLISHED_ERR2MOD if deficiency != "TRITAN" else TRITAN_VARIANT
    out = np.empty_like(rgb)
    for index, pixel in enumerate(rgb):
        error = pixel - cvd.simulate_linear(pixel, deficiency, severity, method)
        out[index] = np.clip(pixel + modification @ error, 0.0, 1.0)
    return out


def test_error_modification_matrices_are_the_published_ones():
    for deficiency in ("PROTAN", "DEUTAN"):
        np.testing.assert_array_equal(daltonize.ERROR_MODIFICATION[deficiency], PUBLISHED_ERR2MOD)
    np.testing.assert_array_equal(daltonize.ERROR_MODIFICATION["TRITAN"], TRITAN_VARIANT)


@pytest.mark.parametrize("severity", (0.5, 1.0))
@pytest.mark.parametrize("deficiency, method", SUPPORTED)
def test_daltonize_matches_the_published_definition(deficiency, method, severity):
    rgb = np.random.default_rng(2005).random((300, 3))
    np.testing.assert_allclose(daltonize.daltonize_linear(rgb, deficiency, severity, method),
                               reference_daltonize(rgb, deficiency, severity, method),
                               rtol=0, atol=TOLERANCE_REFERENCE)


@pytest.mark.parametrize("deficiency, method", SUPPORTED)
def test_matrix_form_equals_the_correction_before_clipping(deficiency, method):
    rgb = np.random.default_rng(7).random((300, 3))
    matrix_1, matrix_2, normal = daltonize.daltonize_parameters(deficiency, 1.0, method)
    if normal is None:
        corrected = rgb @ matrix_1.T
    else:
        corrected = np.where((rgb @ normal >= 0)[:, None], rgb @ matrix_1.T, rgb @ matrix_2.T)
    np.testing.assert_allclose(np.clip(corrected, 0, 1), daltonize.daltonize_linear(rgb, deficiency, 1.0, method),
                               rtol=0, atol=TOLERANCE_MATRIX_FORM)


@pytest.mark.parametrize("severity", (0.3, 1.0))
@pytest.mark.parametrize("deficiency, method", SUPPORTED)
def test_greys_are_unchanged(deficiency, method, severity):
    greys = np.repeat(np.linspace(0, 1, 21)[:, None], 3, axis=1)
    np.testing.assert_allclose(daltonize.daltonize_linear(greys, deficiency, severity, method), greys,
                               rtol=0, atol=TOLERANCE_GREY)


@pytest.mark.parametrize("deficiency, pair", [
    ("PROTAN", (cases.RED, cases.GREEN)),  # CIEDE2000 for the protan 3.14 -> 9.35
    ("DEUTAN", (cases.RED, cases.GREEN)),  # 1.93 -> 8.61
    ("TRITAN", (cases.TEAL_GREEN, cases.TRITAN_BLUE)),  # 0.00 -> 24.6
])
def test_daltonizing_separates_the_constructed_confusable_pairs_for_their_viewer(deficiency, pair):
    daltonized = np.array([daltonize.daltonize_linear(color, deficiency) for color in pair])
    for colors, below in ((np.array(pair), True), (daltonized, False)):
        _, delta_e, _ = legibility.pairwise_measures(colors, deficiencies=[deficiency])
        assert bool(delta_e[deficiency][0] < legibility.CONFUSABLE_DELTA_E) is below


@pytest.mark.parametrize("deficiency, allowed", [("ACHROMAT", "remaining colour channels"),
                                                 ("GREEN", "PROTAN, DEUTAN, TRITAN")])
def test_bad_deficiency_raises_value_error_naming_it(deficiency, allowed):
    with pytest.raises(ValueError, match=bad_input.named("deficiency", deficiency, allowed)):
        daltonize.daltonize_linear(cases.RED, deficiency)
    with pytest.raises(ValueError, match=bad_input.named("deficiency", deficiency, allowed)):
        daltonize.daltonize_parameters(deficiency)


def test_bad_shape_names_the_array():
    with pytest.raises(ValueError, match=r"rgb has shape \(2,\): expected shape \(\.\.\., 3\)"):
        daltonize.daltonize_linear([0.1, 0.2], "PROTAN")
