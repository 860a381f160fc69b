"""Tests for addon/maths/daltonize.py (bpy-free): the published matrices, the correction against a
numpy reference written here from Fidaner, Lin & Ozguven's (2005) definition (on simulations
that do not come from addon/maths: Machado et al.'s published table as colour-science holds
it, and Viénot et al.'s check values), outputs derived by hand, greys unchanged."""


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
TOLERANCE_MACHADO_TABLE = 2e-6  # the table is printed with 6 decimals; err2mod adds at most 1.7 of that rounding
TOLERANCE_VIENOT_CHECK_VALUES = 2e-5  # check values printed with 5 decimals, times up to 1.7
MACHADO_NAMES = {"PROTAN": "Protanomaly", "DEUTAN": "Deuteranomaly", "TRITAN": "Tritanomaly"}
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


# Machado, Oliveira & Fernandes (2009), severity 1.0, as printed in their table (typed here):
MACHADO_PROTAN_1 = np.array([[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216],
                             [-0.003882, -0.048116, 1.051998]])
MACHADO_TRITAN_1 = np.array([[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602],
                             [0.004733, 0.691367, 0.303900]])
# Viénot, Brettel & Mollon (1999) in linear sRGB, DaltonLens's check values (5 decimals):
VIENOT_PROTAN = np.array([[0.11238, 0.88762, 0.0], [0.11238, 0.88762, 0.0], [0.00401, -0.00401, 1.0]])
VIENOT_DEUTAN = np.array([[0.29275, 0.70725, 0.0], [0.29275, 0.70725, 0.0], [-0.02234, 0.02234, 1.0]])

HAND_DERIVED = [
    # red, protan, Machado: S(red) = column 0 = (0.152286, 0.114503, -0.003882), err = (0.847714, -0.114503,
    # 0.003882); err2mod err = (0, 0.7 * 0.847714 - 0.114503, 0.7 * 0.847714 + 0.003882) = (0, 0.478897, 0.597282).
    ((1.0, 0.0, 0.0), "PROTAN", "MACHADO2009", (1.0, 0.478897, 0.597282)),
    # red, protan, Viénot: S(red) = (0.11238, 0.11238, 0.00401), err = (0.88762, -0.11238, -0.00401);
    # err2mod err = (0, 0.621334 - 0.11238, 0.621334 - 0.00401) = (0, 0.508954, 0.617324).
    ((1.0, 0.0, 0.0), "PROTAN", "VIENOT1999", (1.0, 0.508954, 0.617324)),
    # green, protan, Viénot: S(green) = (0.88762, 0.88762, -0.00401), err = (-0.88762, 0.11238, 0.00401);
    # err2mod err = (0, -0.508954, -0.617324): blue -0.617324 is clipped to 0.
    ((0.0, 1.0, 0.0), "PROTAN", "VIENOT1999", (0.0, 0.491046, 0.0)),
    # blue, tritan, Machado: S(blue) = column 2 = (-0.178779, 0.147602, 0.303900), err = (0.178779, -0.147602,
    # 0.696100); the tritan variant: (0.178779 + 0.7 * 0.6961, -0.147602 + 0.7 * 0.6961, 0) = (0.66605, 0.33967, 0).
    ((0.0, 0.0, 1.0), "TRITAN", "MACHADO2009", (0.666049, 0.339668, 1.0)),
    # a grey: S(grey) = grey, err = 0.
    ((0.5, 0.5, 0.5), "DEUTAN", "VIENOT1999", (0.5, 0.5, 0.5)),
]


def published_daltonize(rgb, simulation, modification):
    """Fidaner et al.'s definition with a simulation matrix given: rgb + err2mod (rgb - S rgb), clipped."""
    rgb = np.asarray(rgb, float)
    return np.clip(rgb + (rgb - rgb @ simulation.T) @ modification.T, 0.0, 1.0)


@pytest.mark.parametrize("rgb, deficiency, method, expected", HAND_DERIVED)
def test_outputs_derived_by_hand_from_the_published_matrices(rgb, deficiency, method, expected):
    tolerance = TOLERANCE_VIENOT_CHECK_VALUES if method == "VIENOT1999" else TOLERANCE_MACHADO_TABLE
    np.testing.assert_allclose(daltonize.daltonize_linear(rgb, deficiency, 1.0, method), expected,
                               rtol=0, atol=tolerance)


def test_the_hand_derivations_follow_from_the_typed_matrices():
    simulations = {("PROTAN", "MACHADO2009"): MACHADO_PROTAN_1, ("PROTAN", "VIENOT1999"): VIENOT_PROTAN,
                   ("TRITAN", "MACHADO2009"): MACHADO_TRITAN_1, ("DEUTAN", "VIENOT1999"): VIENOT_DEUTAN}
    for rgb, deficiency, method, expected in HAND_DERIVED:
        modification = TRITAN_VARIANT if deficiency == "TRITAN" else PUBLISHED_ERR2MOD
        np.testing.assert_allclose(published_daltonize(rgb, simulations[deficiency, method], modification),
                                   expected, rtol=0, atol=1e-6)


@pytest.mark.parametrize("severity", (0.6, 1.0))
@pytest.mark.parametrize("deficiency", daltonize.DALTONIZE_DEFICIENCIES)
def test_machado_daltonization_matches_the_definition_on_colour_sciences_table(deficiency, severity):
    from shading_lab.addon.maths import colour_science

    table = colour_science.import_colour().blindness.CVD_MATRICES_MACHADO2010[MACHADO_NAMES[deficiency]]
    modification = TRITAN_VARIANT if deficiency == "TRITAN" else PUBLISHED_ERR2MOD
    rgb = np.random.default_rng(2009).random((300, 3))
    np.testing.assert_allclose(daltonize.daltonize_linear(rgb, deficiency, severity, "MACHADO2009"),
                               published_daltonize(rgb, table[severity], modification),
                               rtol=0, atol=TOLERANCE_REFERENCE)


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


@pytest.mark.parametrize("deficiency", ("PROTAN", "DEUTAN"))
def test_colours_on_vienots_plane_are_unchanged(deficiency):
    """What the dichromat already sees correctly (err = 0) is left alone: Viénot's simulations
    of colours, inside [0, 1], are on its plane (blues and yellows, greys)."""
    seen = cvd.simulate_linear(np.random.default_rng(1999).random((300, 3)), deficiency, 1.0, "VIENOT1999")
    seen = seen[np.all((seen >= 0) & (seen <= 1), axis=-1)]
    assert len(seen) > 200
    np.testing.assert_allclose(daltonize.daltonize_linear(seen, deficiency, 1.0, "VIENOT1999"), seen,
                               rtol=0, atol=TOLERANCE_GREY)


def test_clipping_can_merge_a_pair_the_viewer_told_apart():
    """The cannot: green and green with a little blue, distinct for a protanope (their blue
    differs by 0.05 in the simulation), both lose their blue to the clip at 0 and become one."""
    pair = np.array([[0.0, 1.0, 0.0], [0.0, 1.0, 0.05]])
    simulated = cvd.simulate_linear(pair, "PROTAN", 1.0, "VIENOT1999")
    assert np.abs(simulated[0] - simulated[1]).max() == pytest.approx(0.05, abs=1e-12)
    daltonized = daltonize.daltonize_linear(pair, "PROTAN", 1.0, "VIENOT1999")
    np.testing.assert_array_equal(daltonized[0], daltonized[1])
