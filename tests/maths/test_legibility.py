"""Tests for addon/maths/legibility.py (bpy-free): region statistics, CIEDE2000 and the WCAG 2
contrast ratio under each deficiency, the confusability verdicts and the report."""

import itertools
import json

import numpy as np
import pytest

import bad_input
import legibility_cases as cases

from shading_lab.addon.maths import legibility, regions, cvd, colour_science, cone_model

# The issue's bound; measured: 7.1e-14 (colour-science's own sRGB path to the same CIELAB).
TOLERANCE_CIEDE2000_VS_COLOUR_SCIENCE = 1e-3
TOLERANCE_WCAG_TWO_DECIMALS = 5e-3  # published ratios are rounded to 2 decimals
TOLERANCE_DECODE = 1e-15
TOLERANCE_LAB = 1e-9
TOLERANCE_WHITE_OFF_NEUTRAL = 0.01
# The simulations keep white (clipped at 1) to rounding, except Machado's table, printed to 6
# decimals, whose deutan white is 7e-7 darker: measured 1.43e-5 in the ratio.
TOLERANCE_CONTRAST_SIMULATED_WHITE = 2e-5
TOLERANCE_MEDIAN = 1e-15
DEFICIENCIES = ("PROTAN", "DEUTAN", "TRITAN")
SEVERITIES = (0.25, 0.6, 1.0)


@pytest.fixture(scope="module")
def colour():
    return colour_science.import_colour()


SRGB = colour_science.import_colour().RGB_COLOURSPACES["sRGB"]


def reference_delta_e(colour, rgb_1, rgb_2, deficiency):
    """CIEDE2000 of what the deficiency shows, through colour-science's own sRGB path."""
    def lab(rgb):
        seen = rgb if deficiency == "NORMAL" else np.clip(cvd.simulate_linear(rgb, deficiency), 0, 1)
        return colour.XYZ_to_Lab(colour.RGB_to_XYZ(seen, "sRGB"), SRGB.whitepoint)
    return colour.delta_E(lab(rgb_1), lab(rgb_2), method="CIE 2000")


def wcag_decode(code):
    """WCAG 2.x's sRGB linearisation, as published (threshold 0.03928)."""
    v = np.asarray(code) / 255
    return np.where(v <= 0.03928, v / 12.92, ((v + 0.055) / 1.055) ** 2.4)


def hex_linear(hex_code):
    return wcag_decode([int(hex_code[i:i + 2], 16) for i in (1, 3, 5)])


def test_pairwise_ciede2000_matches_colour_science_under_each_deficiency(colour):
    rng = np.random.default_rng(14)
    colors = np.vstack([rng.random((12, 3)), cases.RED, cases.GREEN, cases.TEAL_GREEN,
                        cases.TRITAN_BLUE])
    pairs, delta_e, _ = legibility.pairwise_measures(colors)
    assert set(delta_e) == {"NORMAL", *DEFICIENCIES}
    for vision, ours in delta_e.items():
        expected = reference_delta_e(colour, colors[pairs[:, 0]], colors[pairs[:, 1]], vision)
        np.testing.assert_allclose(ours, expected, rtol=0, atol=TOLERANCE_CIEDE2000_VS_COLOUR_SCIENCE)


def test_cielab_of_white_and_primaries_matches_colour_science(colour):
    rgb = np.vstack([np.eye(3), np.ones(3)])
    expected = colour.XYZ_to_Lab(colour.sRGB_to_XYZ(colour.cctf_encoding(rgb)), SRGB.whitepoint)
    np.testing.assert_allclose(legibility.cielab(rgb), expected, rtol=0, atol=TOLERANCE_LAB)
    # IEC's 4-decimal matrix leaves white slightly off neutral (a* 0.0077, b* 0.0035).
    np.testing.assert_allclose(legibility.cielab(np.ones(3)), [100, 0, 0], rtol=0,
                               atol=TOLERANCE_WHITE_OFF_NEUTRAL)


def test_contrast_ratio_of_black_and_white_is_21_exactly():
    assert legibility.contrast_ratio(cases.WHITE, cases.BLACK) == 21.0
    assert legibility.contrast_ratio(cases.BLACK, cases.WHITE) == 21.0
    assert legibility.contrast_ratio(cases.RED, cases.RED) == 1.0


@pytest.mark.parametrize("foreground, background, published", [
    ("#767676", "#FFFFFF", 4.54),  # WebAIM: the lightest grey that passes AA on white
    ("#777777", "#FFFFFF", 4.48),
    ("#0000FF", "#FFFFFF", 8.59),
    ("#FF0000", "#FFFFFF", 4.00),
    ("#008000", "#FFFFFF", 5.14),
])
def test_contrast_ratio_matches_published_wcag_pairs(foreground, background, published):
    ratio = legibility.contrast_ratio(hex_linear(foreground), hex_linear(background))
    assert ratio == pytest.approx(published, abs=TOLERANCE_WCAG_TWO_DECIMALS)


def test_wcag_and_iec_linearisations_agree_on_every_8_bit_code():
    from shading_lab.addon.maths import srgb
    codes = np.arange(256)
    between = (codes / 255 > 0.03928) & (codes / 255 <= 0.04045)
    assert not between.any()
    np.testing.assert_allclose(srgb.srgb_decode(codes / 255), wcag_decode(codes), rtol=0,
                               atol=TOLERANCE_DECODE)


def verdicts(colors, **settings):
    report = legibility.legibility_report(cases.regions(colors), **settings)
    return {(pair["a"], pair["b"]): pair["confusable"] for pair in report["pairs"]}, report


def test_muted_red_and_green_of_equal_luminance_confuse_protans_and_deuteranopes_only():
    assert cases.RED @ cases.REC709 == pytest.approx(cases.GREEN @ cases.REC709, abs=1e-15)
    found, report = verdicts({"red": cases.RED, "green": cases.GREEN})
    assert found == {("red", "green"): {"PROTAN": True, "DEUTAN": True, "TRITAN": False}}
    assert report["confusable"] is True


def test_green_and_blue_along_the_s_cone_axis_confuse_tritans_only():
    np.testing.assert_allclose(cone_model.LINEAR_RGB_FROM_LMS[:, 2] / cone_model.LINEAR_RGB_FROM_LMS[2, 2],
                               cases.S_CONE_RGB, rtol=0, atol=5e-9)
    found, report = verdicts({"green": cases.TEAL_GREEN, "blue": cases.TRITAN_BLUE})
    assert found == {("green", "blue"): {"PROTAN": False, "DEUTAN": False, "TRITAN": True}}
    assert report["pairs"][0]["delta_e"]["TRITAN"] < 1e-6


@pytest.mark.parametrize("severity", SEVERITIES)
@pytest.mark.parametrize("method", cvd.METHODS)
def test_black_and_white_are_never_confusable(method, severity):
    deficiencies = [d for d in DEFICIENCIES if (d, method) != ("TRITAN", "VIENOT1999")]
    found, report = verdicts({"black": cases.BLACK, "white": cases.WHITE}, deficiencies=deficiencies,
                             severity=severity, method=method)
    assert not any(found[("black", "white")].values())
    ratios = report["pairs"][0]["contrast_ratio"]
    assert ratios["NORMAL"] == 21.0
    assert ratios == {v: pytest.approx(21.0, abs=TOLERANCE_CONTRAST_SIMULATED_WHITE) for v in ratios}


@pytest.mark.parametrize("severity", SEVERITIES)
def test_a_set_without_a_problem_has_no_confusable_pair(severity):
    found, report = verdicts(cases.NO_PROBLEM, severity=severity)
    assert len(found) == 10 and not any(any(v.values()) for v in found.values())
    assert report["confusable"] is False


def test_thresholds_decide_the_verdicts_as_defined():
    """Move the thresholds across the pair's measured values: the verdict follows the definition."""
    _, report = verdicts({"red": cases.RED, "green": cases.GREEN})
    measured = report["pairs"][0]["delta_e"]
    for distinct_at, confusable_below in itertools.product(
            (measured["NORMAL"] - 1, measured["NORMAL"] + 1), (measured["PROTAN"] - 0.1, measured["PROTAN"] + 0.1)):
        found, _ = verdicts({"red": cases.RED, "green": cases.GREEN}, distinct_at=distinct_at,
                            confusable_below=confusable_below)
        expected = measured["NORMAL"] >= distinct_at and measured["PROTAN"] < confusable_below
        assert found[("red", "green")]["PROTAN"] is expected


def shaded_image():
    """Three regions on a background: a shaded red with a highlight and blended edge pixels,
    a small green and a blue (5 x 5)."""
    rng = np.random.default_rng(1)
    image = np.full((40, 60, 3), 0.02)
    labels = np.zeros((40, 60), np.int32)
    shading = rng.uniform(0.2, 1.0, (30, 40))
    image[5:35, 5:45] = shading[..., None] * cases.RED
    labels[5:35, 5:45] = 7
    image[5:35, 5] = 0.5 * cases.RED + 0.5 * image[0, 0]  # anti-aliased edge
    image[10:12, 20:22] = 1.0  # highlight
    image[2:7, 50:55] = cases.TRITAN_BLUE
    labels[2:7, 50:55] = 9
    return image, labels


def test_region_statistics_counts_pixels_and_takes_the_per_channel_median():
    image, labels = shaded_image()
    names = {7: "Red", 9: "Blue", 11: "Hidden"}
    found = regions.region_statistics(image, labels, names)
    assert [r["name"] for r in found] == ["Red", "Blue", "Hidden"]
    for region in found:
        mask = labels == region["label"]
        assert region["pixel_count"] == np.count_nonzero(mask)
        if region["pixel_count"]:
            np.testing.assert_allclose(region["color"], np.median(image[mask], axis=0), rtol=0,
                                       atol=TOLERANCE_MEDIAN)
    assert found[2]["color"] is None
    # The median is a shading of the albedo: highlight and edge pixels do not move its hue.
    red = np.array(found[0]["color"])
    np.testing.assert_allclose(red / red[0], cases.RED / cases.RED[0], rtol=1e-12)


def test_report_marks_hidden_and_small_regions_and_leaves_them_out_of_the_pairs():
    image, labels = shaded_image()
    found = regions.region_statistics(image, labels, {7: "Red", 9: "Blue", 11: "Hidden"})
    report = legibility.legibility_report(found, min_pixels=26)
    assert [r["status"] for r in report["regions"]] == ["OK", "TOO_SMALL", "HIDDEN"]
    assert report["pairs"] == [] and report["confusable"] is False
    report = legibility.legibility_report(found, min_pixels=25)
    assert [(p["a"], p["b"]) for p in report["pairs"]] == [("Red", "Blue")]


def test_report_has_the_issue_shape_and_is_json():
    report = legibility.legibility_report(cases.regions({"red": cases.RED, "green": cases.GREEN}),
                                          deficiencies=["DEUTAN", "PROTAN"], severity=0.6)
    assert json.loads(json.dumps(report)) == report
    assert set(report) == {"regions", "pairs", "confusable", "settings", "thresholds"}
    pair = report["pairs"][0]
    assert set(pair) == {"a", "b", "delta_e", "contrast_ratio", "confusable"}
    assert set(pair["delta_e"]) == set(pair["contrast_ratio"]) == {"NORMAL", "DEUTAN", "PROTAN"}
    assert set(pair["confusable"]) == {"DEUTAN", "PROTAN"}
    assert report["settings"]["methods"] == {"DEUTAN": "MACHADO2009", "PROTAN": "MACHADO2009"}
    assert report["thresholds"] == {"distinct_at": legibility.DISTINCT_DELTA_E,
                                    "confusable_below": legibility.CONFUSABLE_DELTA_E,
                                    "wcag_non_text_contrast": legibility.WCAG_NON_TEXT_CONTRAST}


REGIONS = cases.regions({"red": cases.RED, "green": cases.GREEN})
BAD_INPUTS = [
    (legibility.legibility_report, (REGIONS,), {"deficiencies": ("PROTAN", "RED")}, "deficiencies", "expected"),
    (legibility.legibility_report, (REGIONS,), {"deficiencies": ()}, "deficiencies", "non-empty"),
    (legibility.legibility_report, (REGIONS,), {"deficiencies": "PROTAN"}, "deficiencies", "list"),
    (legibility.legibility_report, (REGIONS,), {"distinct_at": -1.0}, "distinct_at", ">= 0"),
    (legibility.legibility_report, (REGIONS,), {"confusable_below": -0.5}, "confusable_below", r"in \[0, 10\]"),
    (legibility.legibility_report, (REGIONS,), {"confusable_below": 12.0}, "confusable_below", r"in \[0, 10\]"),
    (legibility.legibility_report, (REGIONS,), {"min_pixels": -1}, "min_pixels", "integer"),
    (legibility.legibility_report, (REGIONS,), {"severity": 1.5}, "severity", r"\[0, 1\]"),
    (legibility.legibility_report, (REGIONS,), {"method": "ISHIHARA"}, "method", "AUTO"),
    (legibility.pairwise_measures, (np.eye(3),), {"deficiencies": ["TRITANOPIA"]}, "deficiencies", "TRITAN"),
    (regions.region_statistics, (np.zeros((2, 2, 3)), np.zeros((2, 2), int), [1]), {}, "names", "mapping"),
]


@pytest.mark.parametrize("function, args, kwargs, param, allowed", BAD_INPUTS)
def test_bad_input_raises_value_error_naming_the_parameter(function, args, kwargs, param, allowed):
    with pytest.raises(ValueError, match=bad_input.named_argument(function, args, kwargs, param, allowed)):
        function(*args, **kwargs)


def test_regions_with_one_name_twice_are_refused():
    with pytest.raises(ValueError, match=r"regions=\[.*: expected distinct names"):
        legibility.legibility_report(REGIONS + REGIONS[:1])


def test_tritan_with_vienot_names_the_method():
    with pytest.raises(ValueError, match=bad_input.named("method", "VIENOT1999", "TRITAN")):
        legibility.legibility_report(REGIONS, method="VIENOT1999")


@pytest.mark.parametrize("labels, message", [
    (np.zeros((2, 3), int), r"labels has shape \(2, 3\): expected the image's \(2, 2\)"),
    (np.zeros((2, 2)), "labels has dtype float64: expected integers"),
])
def test_bad_label_maps_are_refused(labels, message):
    with pytest.raises(ValueError, match=message):
        regions.region_statistics(np.zeros((2, 2, 3)), labels, {1: "a"})
