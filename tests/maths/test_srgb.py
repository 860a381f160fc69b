"""Tests for :mod:`shading_lab.addon.maths.srgb` (bpy-free)."""



import numpy as np
import pytest

import bad_input

from shading_lab.addon.maths import srgb, colour_science

TOLERANCE_CCTF = 1e-12
TOLERANCE_ROUND_TRIP = 1e-12
TOLERANCE_LIGHTNESS = 1e-9
TOLERANCE_NOTES_FIGURE = 5e-5
TOLERANCE_NOTES_TWO_DIGITS = 0.02  # relative, for figures quoted as 3.0e-4
TOLERANCE_NOTES_LOCATION = 0.01
TOLERANCE_TEN_DIGITS = 1e-9  # hand values written to 10 significant digits

THRESHOLD_NEIGHBOURHOOD = 1e-6
# IEC 61966-2-1 prints the decode threshold 0.04045; srgb.py decodes at the linear segment's exact
# end, 0.0031308 * 12.92 = 0.040449936 (as colour-science does; node_groups/srgb.py bakes the same
# constant). Only inputs between the two decode differently: by 2.33e-9 at most (measured), 400
# times below the 1e-6 that renders of one scene differ by across processes (1 float32 ULP).
PRINTED_DECODE_THRESHOLD = 0.04045
TOLERANCE_THRESHOLD_CHOICE = 3e-9


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


def dense_grid(threshold):
    """[0, 1] densely, plus the neighbourhood of a piecewise threshold."""
    return np.concatenate([
        np.linspace(0.0, 1.0, 100_001),
        np.linspace(threshold - THRESHOLD_NEIGHBOURHOOD,
                    threshold + THRESHOLD_NEIGHBOURHOOD, 2001),
        np.nextafter(threshold, [0.0, 1.0]),
        [threshold],
    ])


@pytest.mark.parametrize("ours, theirs, grid", [
    (srgb.srgb_encode, "cctf_encoding", dense_grid(srgb.SRGB_LINEAR_THRESHOLD)),
    (srgb.srgb_decode, "cctf_decoding", dense_grid(srgb.SRGB_ENCODED_THRESHOLD)),
])
def test_srgb_matches_colour_science(colour, ours, theirs, grid):
    expected = getattr(colour, theirs)(grid, function="sRGB")
    np.testing.assert_allclose(ours(grid), expected, rtol=0, atol=TOLERANCE_CCTF)


@pytest.mark.parametrize("ours, theirs", [
    (srgb.gamma_encode, "cctf_encoding"),
    (srgb.gamma_decode, "cctf_decoding"),
])
def test_gamma_22_matches_colour_science(colour, ours, theirs):
    grid = dense_grid(srgb.SRGB_LINEAR_THRESHOLD)
    expected = getattr(colour, theirs)(grid, function="Gamma 2.2")
    np.testing.assert_allclose(ours(grid, 2.2), expected, rtol=0, atol=TOLERANCE_CCTF)


def test_the_printed_threshold_would_change_no_stored_code_and_no_render():
    between = np.linspace(srgb.SRGB_ENCODED_THRESHOLD, PRINTED_DECODE_THRESHOLD, 1001)
    printed = np.where(between <= PRINTED_DECODE_THRESHOLD, between / 12.92, ((between + 0.055) / 1.055) ** 2.4)
    np.testing.assert_allclose(srgb.srgb_decode(between), printed, rtol=0, atol=TOLERANCE_THRESHOLD_CHOICE)
    for bits in range(1, srgb.MAX_STORAGE_BITS + 1):
        codes = np.arange(2**bits) / (2**bits - 1)
        assert not np.any((codes > srgb.SRGB_ENCODED_THRESHOLD) & (codes <= PRINTED_DECODE_THRESHOLD)), bits


def test_round_trips_including_extended_range():
    x = np.linspace(-0.5, 2.0, 25_001)
    np.testing.assert_allclose(srgb.srgb_decode(srgb.srgb_encode(x)), x,
                               rtol=0, atol=TOLERANCE_ROUND_TRIP)
    positive = x[x >= 0]
    np.testing.assert_allclose(srgb.gamma_decode(srgb.gamma_encode(positive, 2.4), 2.4),
                               positive, rtol=0, atol=TOLERANCE_ROUND_TRIP)


def test_negative_values_follow_the_linear_segment_and_gamma_gives_zero():
    assert srgb.srgb_encode(-0.1) == pytest.approx(-1.292)
    assert srgb.srgb_decode(-1.292) == pytest.approx(-0.1)
    assert srgb.gamma_encode(-0.1, 2.2) == 0.0
    assert srgb.gamma_decode(-0.1, 2.2) == 0.0


def test_scalars_give_scalars_and_arrays_keep_their_shape():
    assert isinstance(srgb.srgb_encode(0.5), float)
    assert srgb.srgb_decode(np.zeros((2, 3))).shape == (2, 3)
    assert isinstance(srgb.code8(0.5), int)


def test_notes_figures_srgb_versus_gamma_22():
    v = np.linspace(0.0, 1.0, 100_001)
    difference = np.abs(srgb.srgb_decode(v) - srgb.gamma_decode(v, 2.2))
    assert difference.max() == pytest.approx(0.0085, abs=TOLERANCE_NOTES_FIGURE)
    assert v[difference.argmax()] == pytest.approx(0.75, abs=TOLERANCE_NOTES_LOCATION)
    assert srgb.srgb_decode(1 / 255) == pytest.approx(3.0e-4, rel=TOLERANCE_NOTES_TWO_DIGITS)
    assert srgb.gamma_decode(1 / 255, 2.2) == pytest.approx(5.1e-6, rel=TOLERANCE_NOTES_TWO_DIGITS)
    # Up to 9 codes apart in the darks, where sRGB is linear.
    codes = np.arange(256)
    as_gamma = srgb.code8(srgb.gamma_encode(srgb.srgb_decode(codes / 255), 2.2))
    assert np.abs(as_gamma - codes).max() == 9


@pytest.mark.parametrize("storage_encoding", srgb.STORAGE_ENCODINGS)
@pytest.mark.parametrize("bits", [1, 5, 8, 10, 16])
def test_quantize_is_idempotent_and_clips(bits, storage_encoding):
    x = np.linspace(-0.25, 1.25, 10_001)
    once = srgb.quantize(x, bits, storage_encoding)
    assert np.array_equal(srgb.quantize(once, bits, storage_encoding), once)
    assert once.min() == 0.0 and once.max() == 1.0
    assert np.unique(once).size <= 2**bits


def test_quantize_codes_round_half_up():
    assert srgb.quantize(0.5, 1, "LINEAR") == 1.0  # numpy.round(0.5) is 0
    assert srgb.quantize(126.5 / 255, 8, "LINEAR") == 127 / 255
    assert srgb.quantize(0.18, 8, "SRGB") == srgb.srgb_decode(118 / 255)


def test_quantize_bits_zero_is_identity():
    x = np.array([-0.5, 0.1234567, 1.5])
    assert np.array_equal(srgb.quantize(x, 0, "SRGB"), x)


def test_display_code_encodings():
    x = np.array([0.0, 0.001, 0.18, 0.5, 1.0])
    q = srgb.quantize(x, 8, "LINEAR")
    expected = {
        "SRGB": srgb.srgb_encode(q),
        "GAMMA": q ** (1 / 2.4),
        "LINEAR": q,
        "DOUBLE": srgb.srgb_encode(srgb.srgb_encode(q)),
        "DIFFERENCE": np.clip(np.abs(srgb.srgb_encode(q) - q ** (1 / 2.4)) * 30, 0, 1),
    }
    for encoding, values in expected.items():
        shown = srgb.display_code(x, encoding=encoding, gamma=2.4, difference_gain=30,
                                  storage_bits=8, storage_encoding="LINEAR")
        np.testing.assert_array_equal(shown, values, err_msg=encoding)


def test_display_code_clips_and_difference_is_zero_at_black_and_white():
    assert srgb.display_code([-1.0, 2.0]).tolist() == [0.0, 1.0]
    difference = srgb.display_code([0.0, 1.0], encoding="DIFFERENCE", difference_gain=1e6)
    assert difference.tolist() == [0.0, 0.0]
    assert srgb.display_code(0.01, encoding="DIFFERENCE", difference_gain=1e6) == 1.0


def test_display_linear_is_written_back_by_the_standard_view():
    x = np.linspace(0.0, 1.0, 1001)
    for encoding in srgb.ENCODINGS:
        settings = {"encoding": encoding, "storage_bits": 6}
        linear = srgb.display_linear(x, **settings)
        np.testing.assert_allclose(srgb.srgb_encode(linear),
                                   srgb.display_code(x, **settings),
                                   rtol=0, atol=TOLERANCE_ROUND_TRIP)


def test_code8_rounds_half_up_and_clips():
    assert srgb.code8([2.5 / 255, 0.5, -0.1, 1.1]).tolist() == [3, 128, 0, 255]
    assert srgb.code8(srgb.srgb_encode(0.18)) == 118


def test_lightness_matches_colour_science(colour):
    y = np.linspace(0.0, 1.0, 10_001)
    expected = colour.colorimetry.lightness_CIE1976(100 * y)
    np.testing.assert_allclose(srgb.lightness_cie1976(y), expected,
                               rtol=0, atol=TOLERANCE_LIGHTNESS)


def test_lecture_figures_on_dark_values():
    # Code 0 (black) counts; L*(46/255) = 49.54 and L*(47/255) = 50.02.
    assert srgb.codes_below_lightness(8, "LINEAR") == 47
    assert srgb.codes_below_lightness(8, "SRGB") == 119
    # 8-bit linear: the largest step is code 0 -> 1, (29/3)^3 / 255 = 3.54.
    assert srgb.max_lightness_step(8, "LINEAR") == pytest.approx(
        srgb.CIE_KAPPA / 255, abs=TOLERANCE_LIGHTNESS)
    assert srgb.CIE_KAPPA / 255 == pytest.approx(3.54, abs=TOLERANCE_NOTES_LOCATION)
    assert 0.50 < srgb.max_lightness_step(8, "SRGB") <= 0.51
    assert srgb.codes_below_lightness(8, "SRGB", lightness=100) == 255



def test_max_lightness_step_counts_only_the_codes_strictly_below(colour):
    # 8-bit sRGB codes 0-10 are on the linear segment, Y = code / 255 / 12.92, and below L* = 8
    # L* = (29/3)^3 Y: every step starting below L* = 2 (codes 0-7) is (29/3)^3 / (12.92 * 255).
    assert srgb.max_lightness_step(8, "SRGB", below=2.0) == pytest.approx(
        (29 / 3) ** 3 / (12.92 * 255), abs=TOLERANCE_LIGHTNESS)
    # The largest 8-bit sRGB step, 0.509, leaves code 24: it counts only once L*(24) is below the limit.
    lightness = colour.colorimetry.lightness_CIE1976(100 * colour.cctf_decoding(np.arange(256) / 255, "sRGB"))
    steps = np.diff(lightness)
    assert np.argmax(steps) == 24
    at_code_24 = float(srgb.lightness_cie1976(srgb.srgb_decode(24 / 255)))
    assert srgb.max_lightness_step(8, "SRGB", below=at_code_24) == pytest.approx(
        steps[:24].max(), abs=TOLERANCE_LIGHTNESS)
    assert srgb.max_lightness_step(8, "SRGB", below=np.nextafter(at_code_24, 100)) == pytest.approx(
        steps[24], abs=TOLERANCE_LIGHTNESS)


def test_display_code_defaults_and_keyword_only_settings():
    # 0.5^(1/2.2); |sRGB(0.2) - 0.2^(1/2.2)| * 10 = |0.4845292045 - 0.4811565051| * 10.
    assert srgb.display_code(0.5, encoding="GAMMA") == pytest.approx(0.7297400528, abs=TOLERANCE_TEN_DIGITS)
    assert srgb.display_code(0.2, encoding="DIFFERENCE") == pytest.approx(0.03372699429, abs=TOLERANCE_TEN_DIGITS)
    with pytest.raises(TypeError):
        srgb.display_code(0.5, "LINEAR")


# (function, args, kwargs, the parameter at fault, what the message says is allowed)
BAD_INPUTS = [
    (srgb.srgb_encode, ("a",), {}, "x", "expected a real number"),
    (srgb.srgb_decode, (None,), {}, "v", "expected a real number"),
    (srgb.gamma_encode, (0.5, 0), {}, "gamma", "expected a finite real number > 0"),
    (srgb.gamma_decode, (0.5, float("nan")), {}, "gamma", "> 0"),
    (srgb.gamma_encode, (0.5, "2.2"), {}, "gamma", "> 0"),
    (srgb.quantize, (0.5, 17, "SRGB"), {}, "bits", r"expected an integer in \[0, 16\]"),
    (srgb.quantize, (0.5, 8.0, "SRGB"), {}, "bits", "expected an integer"),
    (srgb.quantize, (0.5, True, "SRGB"), {}, "bits", "expected an integer"),
    (srgb.quantize, (0.5, 8, "sRGB"), {}, "storage_encoding", "expected one of LINEAR, SRGB"),
    (srgb.display_code, (0.5,), {"encoding": "GAMMA22"}, "encoding",
     "expected one of SRGB, GAMMA, LINEAR, DOUBLE, DIFFERENCE"),
    (srgb.display_code, (0.5,), {"gamma": -2.2}, "gamma", "> 0"),
    (srgb.display_code, (0.5,), {"difference_gain": -1}, "difference_gain", "expected a finite real number >= 0"),
    (srgb.display_code, (0.5,), {"storage_bits": -1}, "storage_bits", "expected an integer"),
    (srgb.display_code, (0.5,), {"storage_encoding": "GAMMA"}, "storage_encoding", "expected one of LINEAR, SRGB"),
    (srgb.display_linear, ([0.5, "x"],), {}, "x", "expected a real number"),
    (srgb.code8, ([0.5, float("nan")],), {}, "v", "expected no NaN"),
    (srgb.lightness_cie1976, ([[1], [1, 2]],), {}, "y", "expected a real number"),
    (srgb.codes_below_lightness, (0, "SRGB"), {}, "bits", r"expected an integer in \[1, 16\]"),
    (srgb.codes_below_lightness, (8, "SRGB"), {"lightness": 0}, "lightness",
     r"expected a finite real number in \(0, 100\]"),
    (srgb.max_lightness_step, (8, "LINEAR"), {"below": 101}, "below", r"\(0, 100\]"),
    (srgb.max_lightness_step, (8, None), {}, "storage_encoding", "expected one of"),
]


@pytest.mark.parametrize("function, args, kwargs, param, allowed", BAD_INPUTS)
def test_bad_inputs_raise_value_errors_naming_the_parameter(function, args, kwargs, param, allowed):
    with pytest.raises(ValueError, match=bad_input.named_argument(function, args, kwargs, param, allowed)):
        function(*args, **kwargs)
