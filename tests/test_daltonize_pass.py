"""Daltonize in the colour pass (daltonize=True), on rendered pixels: the 16x16x16 cube of 8-bit
sRGB codes plus the greys (tests/cvd_reference.py) rendered through the pass to EXR and 8-bit
PNG, against addon/maths/daltonize.py (itself held to Fidaner, Lin & Ozguven's published
definition by tests/maths/test_daltonize.py) and, for Machado's table steps, against the
definition applied to colour-science's copy of the published table; greys unchanged; the split
with daltonize; combinations refused before anything changes."""

import math

import numpy as np
import pytest

import helpers
from conftest import extension_module
from cvd_reference import CODES, LINEAR
from pass_renders import codes_of, render

cvd = extension_module("addon.maths.cvd")
daltonize = extension_module("addon.maths.daltonize")
pass_params = extension_module("addon.params.color_pass")
color_pass = extension_module("addon.scene.color_pass")
pass_spec = extension_module("node_groups.color_pass")
split_labels = extension_module("addon.maths.split_labels")
words = extension_module("addon.ui.words")
runner = extension_module("addon.batch.runner")
grid = extension_module("addon.batch.grid")
properties = extension_module("addon.ui.properties")
colour = extension_module("addon.maths.colour_science").import_colour()

TOLERANCE_LINEAR = 1e-6
"""EXR values against the float64 numpy model, as tests/test_cvd_pass.py: the graph is the
simulation's, with the daltonization's matrices I + M (I - S) (float32 products)."""
TOLERANCE_CODES = 1
"""8-bit codes against the float64 model, as tests/test_cvd_pass.py (float32 at half-code boundaries)."""
WIDTH, HEIGHT = 68, 64  # 4096 cube colours + 256 greys
GREYS = np.all(CODES == CODES[:, :1], axis=-1)
PUBLISHED_ERR2MOD = np.array([[0, 0, 0], [0.7, 1, 0], [0.7, 0, 1]])  # Fidaner et al. 2005, typed from the report
TRITAN_VARIANT = np.array([[1, 0, 0.7], [0, 1, 0.7], [0, 0, 0]])
MACHADO_NAMES = {"PROTAN": "Protanomaly", "DEUTAN": "Deuteranomaly", "TRITAN": "Tritanomaly"}
MEASURED = {}
"""(what, case) -> max difference, printed at the end of the module (the report's figures)."""

CASES = [("PROTAN", 1.0, "VIENOT1999"), ("DEUTAN", 1.0, "VIENOT1999"), ("TRITAN", 1.0, "BRETTEL1997"),
         ("PROTAN", 0.6, "MACHADO2009"), ("DEUTAN", 0.5, "AUTO"), ("TRITAN", 0.4, "BRETTEL1997"),
         ("TRITAN", 0.7, "MACHADO2009"), ("DEUTAN", 0.3, "BRETTEL1997")]


@pytest.fixture
def cube_scene(scene):
    helpers.known_colors_scene(scene, LINEAR.reshape(HEIGHT, WIDTH, 3))
    return scene


@pytest.fixture(scope="module", autouse=True)
def report_measured():
    yield
    for (what, case), value in sorted(MEASURED.items()):
        print(f"daltonize pass, {what} {case}: max {value:.3g}")


@pytest.mark.parametrize("deficiency,severity,method", CASES)
def test_exr_output_is_the_daltonized_image(api, cube_scene, deficiency, severity, method):
    ours = render(api, cube_scene, f"dalt-{deficiency}-{severity}-{method}", exr=True, deficiency=deficiency,
                  severity=severity, method=method, daltonize=True)
    expected = daltonize.daltonize_linear(LINEAR, deficiency, severity, method)
    difference = np.abs(ours - expected).max()
    MEASURED["EXR vs daltonize_linear", f"{deficiency} {severity} {method}"] = difference
    assert difference <= TOLERANCE_LINEAR
    simulated = np.clip(cvd.simulate_linear(LINEAR, deficiency, severity, method), 0.0, 1.0)
    assert np.abs(ours - simulated).max() > 0.05, "the pass daltonizes, it does not simulate"


@pytest.mark.parametrize("deficiency", ["PROTAN", "DEUTAN", "TRITAN"])
def test_machado_table_steps_follow_the_published_definition(api, cube_scene, deficiency):
    """The definition written here on colour-science's table: nothing of addon/maths between."""
    modification = TRITAN_VARIANT if deficiency == "TRITAN" else PUBLISHED_ERR2MOD
    for severity in (0.6, 1.0):
        simulation = colour.blindness.CVD_MATRICES_MACHADO2010[MACHADO_NAMES[deficiency]][severity]
        expected = np.clip(LINEAR + (LINEAR - LINEAR @ simulation.T) @ modification.T, 0.0, 1.0)
        ours = render(api, cube_scene, f"dalt-table-{deficiency}-{severity}", exr=True, deficiency=deficiency,
                      severity=severity, method="MACHADO2009", daltonize=True)
        difference = np.abs(ours - expected).max()
        MEASURED["EXR vs the definition on the Machado table", f"{deficiency} {severity}"] = difference
        assert difference <= TOLERANCE_LINEAR


@pytest.mark.parametrize("deficiency,severity,method", [("PROTAN", 1.0, "AUTO"), ("DEUTAN", 0.6, "MACHADO2009"),
                                                        ("TRITAN", 1.0, "AUTO")])
def test_png_codes_and_greys_unchanged(api, cube_scene, deficiency, severity, method):
    ours = render(api, cube_scene, f"dalt-png-{deficiency}-{severity}", deficiency=deficiency, severity=severity,
                  method=method, daltonize=True)
    expected = codes_of(daltonize.daltonize_linear(LINEAR, deficiency, severity, method))
    difference = np.abs(ours - expected).max()
    grey_difference = np.abs(ours[GREYS] - CODES[GREYS]).max()
    MEASURED["8-bit codes vs daltonize_linear", f"{deficiency} {severity} {method}"] = difference
    MEASURED["8-bit greys vs their input codes", f"{deficiency} {severity} {method}"] = grey_difference
    assert difference <= TOLERANCE_CODES
    assert grey_difference <= TOLERANCE_CODES, "greys (white and black too) stay"
    assert np.ptp(ours[GREYS], axis=-1).max() == 0, "greys stay grey"


@pytest.mark.parametrize("deficiency,method", [("PROTAN", "VIENOT1999"), ("DEUTAN", "MACHADO2009"),
                                               ("TRITAN", "BRETTEL1997")])
def test_greys_are_unchanged_in_linear(api, cube_scene, deficiency, method):
    ours = render(api, cube_scene, f"dalt-greys-{deficiency}-{method}", exr=True, deficiency=deficiency,
                  severity=0.8, method=method, daltonize=True)
    difference = np.abs(ours[GREYS] - LINEAR[GREYS]).max()
    MEASURED["EXR greys vs their input", f"{deficiency} 0.8 {method}"] = difference
    assert difference <= TOLERANCE_LINEAR


def test_it_comes_before_storage_and_encoding_as_the_simulation_does(api, cube_scene):
    ours = render(api, cube_scene, "dalt-chain", deficiency="DEUTAN", daltonize=True, storage_bits=5,
                  storage_encoding="LINEAR", encoding="GAMMA", gamma=2.2)
    levels = 2**5 - 1
    stored = np.floor(daltonize.daltonize_linear(LINEAR, "DEUTAN") * levels + 0.5) / levels
    expected = np.floor(255.0 * stored ** (1 / 2.2) + 0.5)
    assert np.abs(ours - expected).max() <= TOLERANCE_CODES


def test_the_split_shows_the_daltonized_image_right_and_names_it(api, scene):
    """Every pixel is the reference overlay of the labels over the two halves (the render
    without the pass | with the daltonizing pass), with the divider at the split."""
    rng = np.random.default_rng(2005)
    helpers.known_colors_scene(scene, rng.uniform(0.05, 0.95, size=(16, 64, 3)))
    without, _ = helpers.render_codes(scene, "dalt-split-without")
    settings = dict(deficiency="PROTAN", method="VIENOT1999", daltonize=True)
    api.color_pass(scene, **settings)
    with_pass, _ = helpers.render_codes(scene, "dalt-split-with")
    api.color_pass(scene, compare=0.5, split_labels=True, **settings)
    labelled, _ = helpers.render_codes(scene, "dalt-split")
    texts = pass_params.split_label_texts(color_pass.state(scene)["settings"])
    assert texts == ("Normal Vision", "Daltonized for Protanopia, Viénot 1999")
    column = math.ceil(0.5 * 64)
    halves = np.concatenate([without[:, :column], with_pass[:, column:]], axis=1)
    expected = np.floor(split_labels.overlay(halves, texts, column) * 255.0 + 0.5)
    expected[:, column - 1], expected[:, column] = pass_spec.DIVIDER_CODES
    assert np.array_equal(np.floor(labelled * 255.0 + 0.5), expected)
    assert np.any(with_pass != without), "the right half is daltonized"
    assert "daltonized for PROTAN severity 1 (VIENOT1999)" in scene.render.stamp_note_text


@pytest.mark.parametrize("settings, message", [
    (dict(), "daltonize=True: deficiency=None has nothing to correct; choose deficiency='PROTAN', 'DEUTAN' or "
             "'TRITAN'"),
    (dict(deficiency="ACHROMAT"), "daltonize=True: deficiency='ACHROMAT' leaves no colour to move the lost "
                                  "differences into; choose deficiency='PROTAN', 'DEUTAN' or 'TRITAN'"),
])
def test_what_the_maths_refuses_is_refused_before_anything_changes(api, scene, settings, message):
    helpers.standard_view(scene)
    before = helpers.dump_compositing(scene)
    with pytest.raises(ValueError) as error:
        api.color_pass(scene, daltonize=True, **settings)
    assert str(error.value) == message
    assert helpers.dump_compositing(scene) == before and color_pass.state(scene) is None
    api.color_pass(scene, deficiency="DEUTAN", severity=0.6)
    record = color_pass.state(scene)
    with pytest.raises(ValueError, match="^daltonize=True: "):
        api.color_pass(scene, daltonize=True, **settings)
    assert color_pass.state(scene) == record


def test_the_panel_refuses_it_in_the_uis_words(api, scene):
    helpers.standard_view(scene)
    api.color_pass(scene)
    scene.shading_lab_pass_settings.daltonize = True
    assert scene.shading_lab_pass_settings.daltonize is False
    assert words.users_words(properties.LAST_ERROR[scene.name_full]) == (
        "Daltonize True: Deficiency Normal Vision has nothing to correct; choose Deficiency Protanopia, "
        "Deuteranopia or Tritanopia")
    scene.shading_lab_pass_settings.deficiency = "TRITAN"
    scene.shading_lab_pass_settings.daltonize = True
    assert color_pass.state(scene)["settings"]["daltonize"] is True


def test_the_batch_varies_it_and_refuses_it_without_a_deficiency():
    runner.validate(grid.parse_axes(["deficiency=PROTAN,DEUTAN", "daltonize=off,on"], None))
    with pytest.raises(grid.UsageError, match="^--vary deficiency=none daltonize=on: daltonize=True: "):
        runner.validate(grid.parse_axes(["deficiency=none,DEUTAN", "daltonize=on"], None))


def test_the_cvd_sheet_simulates_under_a_daltonizing_pass_and_puts_it_back(api, scene, tmp_path):
    helpers.known_colors_scene(scene, LINEAR[:256].reshape(16, 16, 3))
    api.color_pass(scene, deficiency="DEUTAN", daltonize=True)
    record = color_pass.state(scene)
    path = api.cvd_sheet(scene, tmp_path / "sheet.png", deficiencies=(None, "PROTAN"))
    assert helpers.load_pixels(path).shape[1] >= 32
    assert color_pass.state(scene) == record
