"""Tests for addon/maths/cvd.py (bpy-free maths)."""

import os
import subprocess
import sys
import textwrap
import warnings

import importlib

import numpy as np
import pytest

import bad_input
from cvd_reference import (BRETTEL_VS_DALTONLENS_0_1_5, CODES, LINEAR, TOLERANCE_CODES_BRETTEL_VS_DALTONLENS,
                           TOLERANCE_CODES_VIENOT_VS_DALTONLENS, daltonlens_linear)

from shading_lab.addon.maths import cvd, srgb, colour_science, cone_model, srgb_colour_space

TOLERANCE_LINEAR_BRETTEL_VS_DALTONLENS_0_1_5 = 0.012
TOLERANCE_CHECK_VALUE = 5e-6  # check values printed with 5 decimals
TOLERANCE_XY_4_DECIMALS = 5e-5
TOLERANCE_VIENOT_PAPER = 1e-3
TOLERANCE_BRETTEL_CHECK_VALUE = 5e-4
TOLERANCE_BRETTEL_NORMAL = 1e-2
TOLERANCE_MATRIX = 1e-12
TOLERANCE_IDEMPOTENT = 1e-6
TOLERANCE_WHITE = 1e-4

DICHROMACIES = ("PROTAN", "DEUTAN", "TRITAN")
MACHADO2009_NAMES = {"PROTAN": "Protanomaly", "DEUTAN": "Deuteranomaly",
                     "TRITAN": "Tritanomaly"}
# Every (deficiency, method) pair that simulate_linear accepts.
SUPPORTED = [(deficiency, method) for deficiency in DICHROMACIES
             for method in cvd.METHODS
             if (deficiency, method) != ("TRITAN", "VIENOT1999")] + [("ACHROMAT", "AUTO")]


@pytest.fixture(scope="module")
def colour():
    """colour-science as cvd imports it (Brettel and Machado need it)."""
    return colour_science.import_colour()


@pytest.fixture(scope="module")
def daltonlens_simulate():
    return importlib.import_module("daltonlens.simulate")


def as_codes(linear):
    return srgb.code8(srgb.srgb_encode(np.clip(linear, 0.0, 1.0)))


def code_difference(ours, theirs):
    return np.abs(ours.astype(int) - theirs.astype(int)).max(axis=-1)


def test_lms_model_reproduces_vienot_1999_and_daltonlens_check_values():
    vienot_xy = [[0.6384, 0.3326], [0.3018, 0.6008], [0.1530, 0.0682], [0.3157, 0.3345]]
    ours_xy = cone_model.judd_vos_xy(np.vstack([srgb_colour_space.SRGB_PRIMARIES_XY, srgb_colour_space.D65_WHITE_XY]))
    np.testing.assert_allclose(ours_xy, vienot_xy, rtol=0, atol=TOLERANCE_XY_4_DECIMALS)
    vienot_xyz_from_rgb = [[40.9568, 35.5041, 17.9167], [21.3389, 70.6743, 7.98680],
                           [1.86297, 11.4620, 91.2367]]
    np.testing.assert_allclose(100 * cone_model.XYZ_JUDD_VOS_FROM_LINEAR_RGB, vienot_xyz_from_rgb,
                               rtol=0, atol=TOLERANCE_VIENOT_PAPER)
    for deficiency, row in {"PROTAN": (0.11238, 0.88762, 0.0),
                            "DEUTAN": (0.29275, 0.70725, 0.0)}.items():
        np.testing.assert_allclose(cvd.vienot1999_matrix(deficiency)[0], row,
                                   rtol=0, atol=TOLERANCE_CHECK_VALUE)
    np.testing.assert_allclose(cone_model.LINEAR_RGB_FROM_LMS @ cone_model.LMS_FROM_LINEAR_RGB,
                               np.eye(3), rtol=0, atol=TOLERANCE_MATRIX)


def test_rgb_to_xyz_matrix_matches_colour_science(colour):
    expected = colour.normalised_primary_matrix(srgb_colour_space.SRGB_PRIMARIES_XY, srgb_colour_space.D65_WHITE_XY)
    ours = srgb_colour_space.rgb_to_xyz_matrix(srgb_colour_space.SRGB_PRIMARIES_XY, srgb_colour_space.D65_WHITE_XY)
    np.testing.assert_allclose(ours, expected, rtol=0, atol=TOLERANCE_MATRIX)


@pytest.mark.parametrize("deficiency", ["PROTAN", "DEUTAN"])
def test_vienot_matches_daltonlens_0_1_5(daltonlens_simulate, deficiency):
    # DaltonLens 0.1.5 puts CIE 1931 XYZ into the Smith & Pokorny matrix; the
    # Judd-Vos correction (DaltonLens after 0.1.5, and here) barely moves
    # Viénot's plane: at most 2 codes, mostly 0 or 1.
    simulator = daltonlens_simulate.Simulator_Vienot1999()
    theirs = as_codes(daltonlens_linear(simulator, deficiency))
    ours = cvd.simulate_srgb8(CODES, deficiency, 1.0, "VIENOT1999")
    assert code_difference(ours, theirs).max() <= TOLERANCE_CODES_VIENOT_VS_DALTONLENS


@pytest.mark.parametrize("deficiency", DICHROMACIES)
def test_brettel_stays_close_to_daltonlens_0_1_5(colour, daltonlens_simulate, deficiency):
    # The gap is the Judd-Vos fix (DaltonLens commit 8903697, after 0.1.5):
    # 0.1.5 applies the Smith & Pokorny matrix to CIE 1931 XYZ, for the
    # primaries and the 475/575/485/660 nm anchors alike, which tilts the
    # half-planes. In linear light the two agree within 0.011 everywhere; the
    # large code differences are dark channels, where sRGB's slope is
    # 12.92 * 255 = 3300 codes per unit, e.g. protan (238, 68, 204): red
    # 0.0061 against 0.0016 linear is code 18 against 5. Against DaltonLens
    # at that commit (not on PyPI) the difference is at most 1 code.
    theirs_linear = daltonlens_linear(daltonlens_simulate.Simulator_Brettel1997(), deficiency)
    ours_linear = cvd.simulate_linear(LINEAR, deficiency, 1.0, "BRETTEL1997")
    assert np.abs(ours_linear - theirs_linear).max() <= TOLERANCE_LINEAR_BRETTEL_VS_DALTONLENS_0_1_5
    difference = code_difference(cvd.simulate_srgb8(CODES, deficiency, 1.0, "BRETTEL1997"),
                                 as_codes(theirs_linear))
    minimum_share, largest = BRETTEL_VS_DALTONLENS_0_1_5[deficiency]
    assert np.mean(difference <= TOLERANCE_CODES_BRETTEL_VS_DALTONLENS) >= minimum_share
    assert difference.max() <= largest


# libDaltonLens.c (DaltonLens after the Judd-Vos fix): first rows of the
# short- and long-wavelength half-plane matrices and the separation normal,
# reordered and oriented to this module's convention.
BRETTEL_FIXED_DALTONLENS = {
    "PROTAN": ((0.14570, 1.16172, -0.30742), (0.14980, 1.19548, -0.34528),
               (-0.00048, -0.00393, 0.00441)),
    "DEUTAN": ((0.36477, 0.86381, -0.22858), (0.37298, 0.88166, -0.25464),
               (-0.00281, -0.00611, 0.00892)),
    "TRITAN": ((0.93678, 0.18979, -0.12657), (1.01277, 0.13548, -0.14826),
               (-0.03901, 0.02788, 0.01113)),
}


@pytest.mark.parametrize("deficiency", DICHROMACIES)
def test_brettel_matches_fixed_daltonlens_check_values(colour, deficiency):
    # Our anchors: CIE 1931 CMFs moved by Vos (1978); theirs: the Judd-Vos CMF table.
    row_1, row_2, normal = BRETTEL_FIXED_DALTONLENS[deficiency]
    matrix_1, matrix_2, separation_normal = cvd.brettel1997_parameters(deficiency)
    np.testing.assert_allclose(matrix_1[0], row_1, rtol=0, atol=TOLERANCE_BRETTEL_CHECK_VALUE)
    np.testing.assert_allclose(matrix_2[0], row_2, rtol=0, atol=TOLERANCE_BRETTEL_CHECK_VALUE)
    np.testing.assert_allclose(separation_normal, normal / np.linalg.norm(normal),
                               rtol=0, atol=TOLERANCE_BRETTEL_NORMAL)


# Brettel et al. (1997), section 2: the monochromatic anchors a dichromat sees as a normal
# observer does, written out here from the paper rather than read from the module.
BRETTEL1997_PAPER_ANCHORS_NM = {"PROTAN": (475, 575), "DEUTAN": (475, 575), "TRITAN": (485, 660)}
TOLERANCE_ANCHOR_FIXED = 1e-12
"""An anchor's linear RGB (luminance 1) against its simulation: measured at most 1.8e-15 (float64
rounding); moving any anchor by 1 nm leaves at least 2.1e-3 (660 nm, where the locus barely moves)."""


@pytest.mark.parametrize("deficiency", DICHROMACIES)
def test_brettel_leaves_the_papers_anchor_wavelengths_unchanged(colour, deficiency):
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    for wavelength in BRETTEL1997_PAPER_ANCHORS_NM[deficiency]:
        xyz = cmfs[wavelength]
        x, y = cone_model.judd_vos_xy(xyz[:2] / np.sum(xyz))
        anchor = np.linalg.solve(cone_model.XYZ_JUDD_VOS_FROM_LINEAR_RGB, [x / y, 1.0, (1.0 - x - y) / y])
        np.testing.assert_allclose(cvd.simulate_linear(anchor, deficiency, 1.0, "BRETTEL1997"), anchor,
                                   rtol=0, atol=TOLERANCE_ANCHOR_FIXED, err_msg=f"{wavelength} nm")


@pytest.mark.parametrize("deficiency, positive, negative", [
    ("PROTAN", (0, 0, 1), (1, 1, 0)),
    ("DEUTAN", (0, 0, 1), (1, 1, 0)),
    ("TRITAN", (0, 1, 1), (1, 0, 0)),
])
def test_brettel_sign_convention_and_continuity(colour, deficiency, positive, negative):
    matrix_1, matrix_2, separation_normal = cvd.brettel1997_parameters(deficiency)
    assert np.linalg.norm(separation_normal) == pytest.approx(1.0)
    assert np.dot(separation_normal, positive) > 0 > np.dot(separation_normal, negative)
    # Both half-plane matrices agree on the separation plane (white lies in it).
    white = np.ones(3)
    assert np.dot(separation_normal, white) == pytest.approx(0.0, abs=TOLERANCE_MATRIX)
    for in_plane in (white, np.cross(separation_normal, white)):
        np.testing.assert_allclose(matrix_1 @ in_plane, matrix_2 @ in_plane,
                                   rtol=0, atol=TOLERANCE_MATRIX)


@pytest.mark.parametrize("deficiency", DICHROMACIES)
def test_machado_matches_colour_science_at_table_steps(colour, deficiency):
    for step in range(11):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # tritanomaly usage warning
            expected = colour.blindness.matrix_cvd_Machado2009(
                MACHADO2009_NAMES[deficiency], step / 10)
        np.testing.assert_allclose(cvd.machado2009_matrix(deficiency, step / 10), expected,
                                   rtol=0, atol=TOLERANCE_MATRIX)


@pytest.mark.parametrize("deficiency", DICHROMACIES)
@pytest.mark.parametrize("severity", [0.25, 0.55, 0.95])
def test_machado_interpolates_between_table_steps(colour, deficiency, severity):
    table = colour.blindness.CVD_MATRICES_MACHADO2010[MACHADO2009_NAMES[deficiency]]
    severities = np.array(sorted(table))
    stacked = np.array([table[key] for key in severities])
    expected = np.array([np.interp(severity, severities, stacked[:, row, column])
                         for row, column in np.ndindex(3, 3)]).reshape(3, 3)
    np.testing.assert_allclose(cvd.machado2009_matrix(deficiency, severity), expected,
                               rtol=0, atol=TOLERANCE_MATRIX)


@pytest.mark.parametrize("deficiency, method", SUPPORTED)
def test_severity_zero_is_identity(colour, deficiency, method):
    np.testing.assert_array_equal(cvd.simulate_linear(LINEAR, deficiency, 0.0, method), LINEAR)


@pytest.mark.parametrize("deficiency, method", [
    ("PROTAN", "VIENOT1999"), ("DEUTAN", "VIENOT1999"),
    ("PROTAN", "BRETTEL1997"), ("DEUTAN", "BRETTEL1997"), ("TRITAN", "BRETTEL1997"),
])
def test_dichromat_projections_are_idempotent(colour, deficiency, method):
    once = cvd.simulate_linear(LINEAR, deficiency, 1.0, method)
    twice = cvd.simulate_linear(once, deficiency, 1.0, method)
    np.testing.assert_allclose(twice, once, rtol=0, atol=TOLERANCE_IDEMPOTENT)


@pytest.mark.parametrize("severity", [1.0, 0.55])
@pytest.mark.parametrize("deficiency, method", SUPPORTED)
def test_black_white_and_greys_are_unchanged(colour, deficiency, method, severity):
    # Viénot, Brettel and luminance keep white to ~1e-15 (white is on every
    # projection plane); Machado's rows sum to 1 within its 6 decimals (1e-6).
    greys = np.linspace(0.0, 1.0, 11)[:, np.newaxis] * np.ones(3)
    simulated = cvd.simulate_linear(greys, deficiency, severity, method)
    np.testing.assert_array_equal(simulated[0], 0.0)
    np.testing.assert_allclose(simulated, greys, rtol=0, atol=TOLERANCE_WHITE)


@pytest.mark.parametrize("deficiency", ["PROTAN", "DEUTAN"])
def test_vienot_matrices_are_rank_2_projections(deficiency):
    matrix = cvd.vienot1999_matrix(deficiency)
    assert np.linalg.matrix_rank(matrix) == 2
    np.testing.assert_allclose(matrix @ matrix, matrix, rtol=0, atol=TOLERANCE_MATRIX)


def test_achromat_is_encoded_rec709_luminance():
    luminance = LINEAR @ np.array([0.2126, 0.7152, 0.0722])
    expected = np.floor(255 * srgb.srgb_encode(np.clip(luminance, 0, 1)) + 0.5)
    simulated = cvd.simulate_srgb8(CODES, "ACHROMAT")
    assert simulated.dtype == np.uint8
    np.testing.assert_array_equal(simulated, np.repeat(expected[:, np.newaxis], 3, axis=1))
    np.testing.assert_array_equal(cvd.achromat_matrix(), [[0.2126, 0.7152, 0.0722]] * 3)


@pytest.mark.parametrize("deficiency, severity, method, resolved", [
    ("PROTAN", 1.0, "AUTO", "VIENOT1999"),
    ("DEUTAN", 0.999, "AUTO", "MACHADO2009"),
    ("DEUTAN", 0.0, "AUTO", "MACHADO2009"),
    ("TRITAN", 0.5, "AUTO", "BRETTEL1997"),
    ("TRITAN", 1.0, "MACHADO2009", "MACHADO2009"),
    ("PROTAN", 0.3, "BRETTEL1997", "BRETTEL1997"),
    ("PROTAN", 0.3, "VIENOT1999", "VIENOT1999"),
    ("ACHROMAT", 0.5, "AUTO", cvd.LUMINANCE_METHOD),
])
def test_resolve_method(deficiency, severity, method, resolved):
    assert cvd.resolve_method(deficiency, severity, method) == resolved


def test_simulate_linear_blends_and_does_not_clip(colour):
    matrix = cvd.vienot1999_matrix("DEUTAN")
    expected = 0.7 * LINEAR + 0.3 * LINEAR @ matrix.T
    np.testing.assert_allclose(cvd.simulate_linear(LINEAR, "DEUTAN", 0.3, "VIENOT1999"),
                               expected, rtol=0, atol=TOLERANCE_MATRIX)
    red = cvd.simulate_linear([1.0, 0.0, 0.0], "PROTAN", 1.0, "MACHADO2009")
    assert red.min() < 0.0
    image = np.random.default_rng(1).random((4, 5, 3))
    assert cvd.simulate_linear(image, "TRITAN", 0.5).shape == (4, 5, 3)


def test_severity_defaults_to_full_dichromacy():
    # Viénot et al. (1999) / DaltonLens check value: protanopia sends red to (0.11238, ...).
    assert cvd.simulate_linear([1.0, 0.0, 0.0], "PROTAN")[0] == pytest.approx(0.11238, abs=TOLERANCE_CHECK_VALUE)
    np.testing.assert_allclose(cvd.simulation_parameters("PROTAN")[0][0], (0.11238, 0.88762, 0.0),
                               rtol=0, atol=TOLERANCE_CHECK_VALUE)


def test_srgb8_accepts_codes_without_a_zero():
    codes = np.array([[128, 64, 200], [1, 2, 3]], np.uint8)
    np.testing.assert_array_equal(cvd.simulate_srgb8(codes, None), codes)


def test_no_deficiency_returns_a_copy():
    rgb = np.array([[0.1, 0.2, 0.3]])
    result = cvd.simulate_linear(rgb, None)
    np.testing.assert_array_equal(result, rgb)
    assert result is not rgb and not np.shares_memory(result, rgb)
    np.testing.assert_array_equal(cvd.simulate_srgb8(CODES, None), CODES)


def test_colour_science_is_imported_lazily_and_cleanly(colour):
    # A fresh interpreter loads addon/maths alone, as a package named "maths".
    script = textwrap.dedent(f"""
        import sys, types, numpy
        package = types.ModuleType("maths")
        package.__path__ = [{os.path.dirname(cvd.__file__)!r}]
        sys.modules["maths"] = package
        from maths import cvd
        assert "colour" not in sys.modules and "bpy" not in sys.modules
        cvd.brettel1997_parameters("TRITAN")
        assert "colour" in sys.modules
        assert numpy.get_printoptions()["legacy"] is False
        stand_ins = [name for name, module in sys.modules.items() if type(module).__name__ == "MagicMock"]
        assert not stand_ins, stand_ins  # colour-science's mocks of missing SciPy and Matplotlib
    """)
    environment = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    subprocess.run([sys.executable, "-W", "error", "-c", script],
                   check=True, env=environment, timeout=120)


# (function, args, the parameter at fault, what the message says is allowed)
BAD_INPUTS = [
    (cvd.vienot1999_matrix, ("TRITAN",), "deficiency",
     "expected one of PROTAN, DEUTAN, which VIENOT1999 models; use brettel1997_parameters or machado2009_matrix"),
    (cvd.vienot1999_matrix, ("ACHROMAT",), "deficiency", "which VIENOT1999 models; use achromat_matrix"),
    (cvd.vienot1999_matrix, ("protan",), "deficiency", "expected one of PROTAN, DEUTAN, TRITAN, ACHROMAT"),
    (cvd.brettel1997_parameters, ("ACHROMAT",), "deficiency", "which BRETTEL1997 models; use achromat_matrix"),
    (cvd.machado2009_matrix, ("PROTAN", 1.1), "severity", r"expected a finite real number in \[0, 1\]"),
    (cvd.machado2009_matrix, ("PROTAN", -0.1), "severity", r"\[0, 1\]"),
    (cvd.machado2009_matrix, ("PROTAN", float("nan")), "severity", r"\[0, 1\]"),
    (cvd.machado2009_matrix, ("PROTAN", float("inf")), "severity", r"\[0, 1\]"),
    (cvd.machado2009_matrix, ("PROTAN", "0.5"), "severity", r"\[0, 1\]"),
    (cvd.machado2009_matrix, ("PROTAN", None), "severity", r"\[0, 1\]"),
    (cvd.machado2009_matrix, ("ACHROMAT", 0.5), "deficiency", "which MACHADO2009 models; use achromat_matrix"),
    (cvd.resolve_method, ("PROTAN", 0.5, "MACHADO"), "method",
     "expected one of AUTO, VIENOT1999, BRETTEL1997, MACHADO2009"),
    (cvd.resolve_method, ("TRITAN", 1.0, "VIENOT1999"), "method",
     "does not model deficiency='TRITAN' .*; use method='BRETTEL1997', 'MACHADO2009' or 'AUTO'"),
    (cvd.resolve_method, ("ACHROMAT", 1.0, "BRETTEL1997"), "method",
     "does not model deficiency='ACHROMAT' .*; use method='AUTO'"),
    (cvd.resolve_method, ("ACHROMAT", 1.0, "VIENOT1999"), "method", "use method='AUTO'"),
    (cvd.resolve_method, (None, 1.0, "AUTO"), "deficiency", "expected one of"),
    (cvd.resolve_method, ("PROTAN", True, "AUTO"), "severity", r"\[0, 1\]"),
    (cvd.simulate_linear, ([["a", "b", "c"]], "PROTAN"), "rgb", "expected a real number"),
    (cvd.simulate_linear, ([0.1, 0.2, 0.3], None, 2.0), "severity", r"\[0, 1\]"),
    (cvd.simulate_linear, ([0.1, 0.2, 0.3], None, 1.0, "FAST"), "method", "expected one of"),
    (cvd.simulate_srgb8, ([[0.5, 0.5, 0.5]], "PROTAN"), "codes", r"expected integers in \[0, 255\]"),
    (cvd.simulate_srgb8, ([[0, 256, 0]], "PROTAN"), "codes", "expected integers"),
    (cvd.simulate_srgb8, ([[0, -1, 0]], "PROTAN"), "codes", "expected integers"),
]


@pytest.mark.parametrize("function, args, param, allowed", BAD_INPUTS)
def test_bad_inputs_raise_value_errors_naming_the_parameter(function, args, param, allowed):
    with pytest.raises(ValueError, match=bad_input.named_argument(function, args, {}, param, allowed)):
        function(*args)


# Arrays of the wrong shape: the message names the array and its shape (not its values).
BAD_SHAPES = [
    (cvd.simulate_linear, ([0.1, 0.2], "PROTAN"), r"rgb has shape \(2,\): expected shape \(\.\.\., 3\)"),
    (cvd.simulate_srgb8, (np.zeros((2, 4), np.uint8), "PROTAN"), r"codes has shape \(2, 4\): expected shape"),
    (cone_model.judd_vos_xy, ([0.3, 0.3, 0.3],), r"xy has shape \(3,\): expected shape \(\.\.\., 2\)"),
    (srgb_colour_space.rgb_to_xyz_matrix, ([[0.64, 0.33]], [0.3127, 0.329]),
     r"primaries_xy has shape \(1, 2\): expected shape \(3, 2\)"),
    (srgb_colour_space.rgb_to_xyz_matrix, (srgb_colour_space.SRGB_PRIMARIES_XY, [0.3, 0.3, 0.4]),
     r"white_xy has shape \(3,\): expected shape \(2,\)"),
    (cvd.simulate_linear, (0.5, "PROTAN"), r"rgb has shape \(\): expected shape \(\.\.\., 3\)"),
    (srgb_colour_space.rgb_to_xyz_matrix, (np.zeros((4, 2)), [0.3127, 0.329]),
     r"primaries_xy has shape \(4, 2\): expected shape \(3, 2\)"),
    (srgb_colour_space.rgb_to_xyz_matrix, (srgb_colour_space.SRGB_PRIMARIES_XY, [0.3]), r"white_xy has shape \(1,\): expected shape \(2,\)"),
]


@pytest.mark.parametrize("function, args, message", BAD_SHAPES)
def test_arrays_of_the_wrong_shape_raise_value_errors_naming_the_parameter(function, args, message):
    with pytest.raises(ValueError, match=message):
        function(*args)
