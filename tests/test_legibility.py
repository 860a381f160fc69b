"""api.legibility_report (issue #14): one render, in Cycles (regions from its index pass) and in
EEVEE (from its Cryptomatte pass; rendered in a fresh process, tests/scripts/legibility_eevee.py),
each material's or object's pixels, the verdicts for each deficiency; scenes with known answers
(tests/legibility_scenes.py), CIEDE2000 against colour-science on the rendered region colours,
WCAG 2 contrast by hand, the scene put back."""

import json
import math

import colour
import numpy as np
import pytest

import bad_input
import helpers
import legibility_scenes as scenes
from conftest import extension_module
from legibility_scenes import BLACK, ENGINES, GREEN, ORANGE, SIZE, WHITE, scene_state, two_plane_scene
from maths import cryptomatte_reference

# Cycles: the check reads 16-bit PNG codes: half a code step is up to 1.7e-5 of linear light (at
# 1.0, where sRGB decoding is steepest), plus the view transform's float error; measured on 4.5.17
# and 5.0.1: 1.9e-5 (orange's 0.9), 5.2e-6 (green), 0 (black, white).
COLOR_TOLERANCE = 3e-5
# EEVEE: its film is half float (llvmpipe rounds toward zero: up to 2^-10 relative), then the
# same 16-bit codes; measured at most 3.1e-4 on 4.5.17, 5.0.1 and 5.2.2 (RED's 0.70 reads 0.69969).
EEVEE_COLOR_TOLERANCE = 2.0**-10 + COLOR_TOLERANCE
COLOR_TOLERANCES = {"CYCLES": COLOR_TOLERANCE, "EEVEE": EEVEE_COLOR_TOLERANCE}
EIGHT_BIT_ROUNDING = 0.5 + 1e-3  # half an 8-bit code, plus the 16-bit colour's own rounding
DELTA_E_TOLERANCE = 1e-3  # the issue's; measured: 0 (the same colours, the same function)


@pytest.fixture(scope="module")
def eevee_results(tmp_path_factory):
    """Every case of legibility_scenes checked in one fresh EEVEE process, or the reason it failed."""
    out = tmp_path_factory.mktemp("legibility-eevee")
    try:
        helpers.run_blender("legibility_eevee.py", out, *scenes.CASES, timeout=1500)
    except Exception as error:  # noqa: BLE001 - each EEVEE test fails with it (never a skip)
        return None, f"EEVEE could not check the scenes in a fresh process: {error}"
    return json.loads((out / "report.json").read_text()), None


@pytest.fixture
def checked(request, api, scene, tmp_path):
    """checked(engine, case): legibility_scenes.run_case's result, here for Cycles, from the EEVEE
    process for EEVEE."""
    def run(engine, case):
        if engine == "CYCLES":
            return scenes.run_case(api, scene, engine, case, tmp_path / f"{case}.json")
        results, error = request.getfixturevalue("eevee_results")
        if results is None:
            pytest.fail(error)
        assert results["engine"] == results["compat_engine"] == helpers.EEVEE_ENGINE
        return results["cases"][case]
    return run


def independent_delta_e(rgb_1, rgb_2):
    """CIEDE2000 of two linear sRGB colours, by colour-science alone (no extension code)."""
    lab = [colour.XYZ_to_Lab(colour.RGB_to_XYZ(np.asarray(rgb), colour.RGB_COLOURSPACES["sRGB"],
                                              apply_cctf_decoding=False),
                             colour.RGB_COLOURSPACES["sRGB"].whitepoint) for rgb in (rgb_1, rgb_2)]
    return float(colour.delta_E(*lab, method="CIE 2000"))


def wcag_by_hand(rgb_1, rgb_2):
    luminances = sorted(0.2126 * r + 0.7152 * g + 0.0722 * b for r, g, b in (rgb_1, rgb_2))
    return (luminances[1] + 0.05) / (luminances[0] + 0.05)


@pytest.mark.parametrize("engine", ENGINES)
def test_orange_and_green_confusable_for_protan_and_deutan_not_tritan(checked, engine):
    result = checked(engine, "orange-green")
    report = result["report"]
    regions = {region["name"]: region for region in report["regions"]}
    assert set(regions) == {"Orange", "Green"}
    for name, rgb in (("Orange", ORANGE), ("Green", GREEN)):
        assert regions[name]["status"] == "OK"
        assert regions[name]["pixel_count"] == SIZE[0] * SIZE[1] // 2
        np.testing.assert_allclose(regions[name]["color"], rgb, atol=COLOR_TOLERANCES[engine])
    (pair,) = report["pairs"]
    assert {pair["a"], pair["b"]} == {"Orange", "Green"}
    assert pair["confusable"] == {"PROTAN": True, "DEUTAN": True, "TRITAN": False}
    assert report["confusable"] is True
    assert report["settings"]["engine"] == (helpers.EEVEE_ENGINE if engine == "EEVEE" else "CYCLES")
    orange, green = regions["Orange"]["color"], regions["Green"]["color"]
    assert pair["delta_e"]["NORMAL"] == pytest.approx(independent_delta_e(orange, green), abs=DELTA_E_TOLERANCE)
    assert pair["contrast_ratio"]["NORMAL"] == pytest.approx(wcag_by_hand(orange, green), rel=1e-12)
    assert result["file_is_report"]


@pytest.mark.parametrize("engine", ENGINES)
def test_black_and_white_never_confusable_and_contrast_21(checked, engine):
    report = checked(engine, "black-white")["report"]
    (pair,) = report["pairs"]
    assert report["confusable"] is False
    assert not any(pair["confusable"].values())
    for vision in ("NORMAL", "PROTAN", "DEUTAN", "TRITAN", "ACHROMAT"):
        # measured: 21 to 1e-14; CIEDE2000 100.0000007 (the published sRGB matrix's white, L* 100.0000007)
        assert pair["contrast_ratio"][vision] == pytest.approx(21.0, abs=1e-12)
        assert pair["delta_e"][vision] == pytest.approx(100.0, abs=1e-5)


@pytest.mark.parametrize("engine", ENGINES)
def test_a_scene_without_a_problem_is_legible(checked, engine):
    from maths import legibility_cases as cases

    report = checked(engine, "no-problem")["report"]
    assert [region["status"] for region in report["regions"]] == ["OK"] * len(cases.NO_PROBLEM)
    for region in report["regions"]:
        np.testing.assert_allclose(region["color"], cases.NO_PROBLEM[region["name"].lower()],
                                   atol=COLOR_TOLERANCES[engine])
    assert len(report["pairs"]) == len(cases.NO_PROBLEM) * (len(cases.NO_PROBLEM) - 1) // 2
    assert report["confusable"] is False


@pytest.mark.parametrize("engine", ENGINES)
def test_hidden_and_too_small_regions_are_reported(checked, engine):
    report = checked(engine, "hidden-tiny")["report"]
    regions = {region["name"]: region for region in report["regions"]}
    assert regions["Behind"]["status"] == "HIDDEN" and regions["Behind"]["pixel_count"] == 0
    assert regions["Tiny"]["status"] == "TOO_SMALL"
    assert 0 < regions["Tiny"]["pixel_count"] < 10
    assert {frozenset((pair["a"], pair["b"])) for pair in report["pairs"]} == {
        frozenset(("Orange plane", "Green plane"))}


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("by", ["MATERIAL", "OBJECT"])
def test_the_scene_is_put_back_exactly(checked, engine, by):
    result = checked(engine, f"put-back-{by}")
    assert result["report"]["confusable"] is True  # the colour pass's simulation was not measured
    assert result["not_put_back"] == []


@pytest.mark.parametrize("keyword, value, allowed", [
    ("deficiencies", ("DEUTAN", "COLOURBLIND"), "PROTAN"),
    ("deficiencies", (), "non-empty"),
    ("severity", 1.5, r"\[0, 1\]"),
    ("by", "LIGHT", "MATERIAL"),
    ("threshold", -1.0, r"\[0, 10\]"),
    ("distinct_at", float("nan"), ">= 0"),
    ("min_pixels", -1, ""),
    ("filepath", "report.txt", ".json"),
    ("figure", "figure.jpg", ".png"),
    ("fixes", "yes", ""),
])
def test_bad_input_names_the_parameter_and_changes_nothing(api, scene, keyword, value, allowed):
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    before = scene_state(scene)
    with pytest.raises(ValueError, match=bad_input.named(keyword, value, allowed)):
        api.legibility_report(scene, **{keyword: value})
    assert scene_state(scene) == before


def test_a_scene_without_camera_is_refused(api, scene):
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    scene.camera = None
    with pytest.raises(ValueError, match=bad_input.named("scene", scene.name, "no camera")):
        api.legibility_report(scene)


# -- the batch check: blender -c shading_lab check ... / api.batch(["check", ...]) ----------------
def saved(scene, tmp_path, left, right):
    two_plane_scene(scene, left, right)
    path = tmp_path / "scene.blend"
    helpers.bpy.ops.wm.save_as_mainfile(filepath=str(path), copy=True)
    return path


def test_check_command_exits_3_when_confusable_and_writes_the_report(api, scene, tmp_path, capsys):
    blend = saved(scene, tmp_path, ("Orange", ORANGE), ("Green", GREEN))
    out = tmp_path / "check"
    capsys.readouterr()  # the save's message
    assert api.batch(["check", "--blend", str(blend), "--out", str(out), "--json"]) == 3
    printed = json.loads(capsys.readouterr().out)
    written = json.loads((out / "legibility.json").read_text())
    assert printed == written
    figure = extension_module("addon.maths.png_io").read_png(written["figure"])
    srgb = extension_module("addon.maths.srgb")  # anchored by hand in tests/maths/test_legibility_figure.py
    normal = np.all(figure == srgb.code8(srgb.srgb_encode(np.array(ORANGE))), axis=-1)  # the normal panel's half
    assert normal.sum() == SIZE[0] * SIZE[1] // 2
    assert np.all(figure == extension_module("addon.maths.legibility_figure").OUTLINE, axis=-1).any()
    assert written["pairs"][0]["confusable"] == {"PROTAN": True, "DEUTAN": True, "TRITAN": False}
    assert api.batch(["check", "--blend", str(blend), "--out", str(out), "--deficiencies", "TRITAN"]) == 0


def test_check_command_exits_0_when_legible_one_report_per_frame(api, scene, tmp_path):
    blend = saved(scene, tmp_path, ("Black", BLACK), ("White", WHITE))
    out = tmp_path / "check"
    assert api.batch(["check", "--blend", str(blend), "--out", str(out), "--frames", "1-2"]) == 0
    for frame in (1, 2):
        assert json.loads((out / f"legibility-frame-{frame}.json").read_text())["confusable"] is False


def test_check_command_failures(api, scene, tmp_path, capsys):
    assert api.batch(["check", "--blend", str(tmp_path / "missing.blend")]) == 1
    assert "missing.blend: no such file" in capsys.readouterr().err
    blend = saved(scene, tmp_path, ("Black", BLACK), ("White", WHITE))
    assert api.batch(["check", "--blend", str(blend), "--out", str(tmp_path), "--severity", "2"]) == 2
    assert "severity=2.0: expected a finite real number in [0, 1]" in capsys.readouterr().err


@pytest.mark.parametrize("setting, value, allowed", [
    ("engine", "BLENDER_WORKBENCH", f"render with 'CYCLES' or '{helpers.EEVEE_ENGINE}'"),
    ("display", "Display P3", "sRGB"),
])
def test_other_engines_and_displays_are_refused(api, scene, setting, value, allowed):
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    if setting == "engine":
        scene.render.engine = value
        name = "scene.render.engine"
    else:
        scene.display_settings.display_device = value
        name = "scene.display_settings.display_device"
    before = scene_state(scene)
    with pytest.raises(ValueError, match=bad_input.named(name, value, allowed)):
        api.legibility_report(scene)
    assert scene_state(scene) == before


def test_colors_are_the_view_transforms_output_on_the_rendered_pixels(api, scene, tmp_path):
    """Under AgX with a look and exposure (not a per-channel sRGB curve), a flat region's colour
    is what the render itself saves through the view transform: an 8-bit PNG written by Blender
    (read by png_io, anchored by hand in tests/unit), compared in sRGB codes by colour-science."""
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    scene.view_settings.view_transform, scene.view_settings.look = "AgX", "AgX - Punchy"
    scene.view_settings.exposure = 0.5
    report = api.legibility_report(scene)
    image_settings = scene.render.image_settings
    image_settings.file_format, image_settings.color_mode, image_settings.color_depth = "PNG", "RGB", "8"
    scene.render.filepath = str(tmp_path / "render.png")
    helpers.bpy.ops.render.render(write_still=True, scene=scene.name)
    codes = extension_module("addon.maths.png_io").read_png(tmp_path / "render.png").astype(float)
    regions = {region["name"]: region["color"] for region in report["regions"]}
    for name, column, standard in (("Orange", 0, ORANGE), ("Green", -1, GREEN)):
        assert np.ptp(codes[:, column], axis=0).max() == 0  # a flat region
        checked_codes = colour.cctf_encoding(np.asarray(regions[name]), function="sRGB") * 255
        np.testing.assert_allclose(checked_codes, codes[0, column], atol=EIGHT_BIT_ROUNDING)
        assert np.abs(np.asarray(regions[name]) - standard).max() > 0.02  # not what Standard shows


def test_blenders_cryptomatte_ids_are_the_reference_murmurhash(api, scene, tmp_path):
    """The anchor of the EEVEE regions: Cycles writes the same Cryptomatte pass; its manifest's
    hashes are MurmurHash3_x86_32 of the names (tests/maths/cryptomatte_reference.py) and each
    plane's pixels hold the specification's float id of its name."""
    exr_io = extension_module("addon.maths.exr_io")
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    layer = scene.view_layers[0]
    layer.use_pass_cryptomatte_object = layer.use_pass_cryptomatte_material = True
    extension_module("addon.compat").set_multilayer_exr_output(scene.render.image_settings)
    scene.render.image_settings.color_depth, scene.render.image_settings.exr_codec = "32", "NONE"
    scene.render.filepath = str(tmp_path / "render.exr")
    helpers.bpy.ops.render.render(write_still=True, scene=scene.name)
    strings = exr_io.read_exr_strings(tmp_path / "render.exr")
    channels = exr_io.read_exr(tmp_path / "render.exr")
    names = {"CryptoObject": ("Orange plane", "Green plane"), "CryptoMaterial": ("Orange", "Green")}
    for kind, (left, right) in names.items():
        (key,) = [name[:-len("/name")] for name, value in strings.items() if value == f"{layer.name}.{kind}"]
        manifest = json.loads(strings[f"{key}/manifest"])
        assert {left, right} <= set(manifest)  # Cycles lists its default materials too: more anchors
        assert manifest == {name: f"{cryptomatte_reference.name_hash(name):08x}" for name in manifest}
        ids = channels[f"{layer.name}.{kind}00.r"]
        assert set(ids[:, 0]) == {np.float32(cryptomatte_reference.float_id(left))}
        assert set(ids[:, -1]) == {np.float32(cryptomatte_reference.float_id(right))}


def test_the_tests_and_the_extension_agree_on_eevees_engine_id(api):
    assert extension_module("addon.compat").EEVEE_ENGINE == helpers.EEVEE_ENGINE


def test_applying_the_suggested_fixes_makes_the_scene_pass(api, scene):
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    report = api.legibility_report(scene, fixes=True)
    (fix,) = report["fixes"]
    assert {fix["a"], fix["b"]} == {"Orange", "Green"} and fix["change"] in ("Orange", "Green")
    assert all(0.0 <= value <= 1.0 for value in fix["color"])
    kept = ({"Orange", "Green"} - {fix["change"]}).pop()
    assert independent_delta_e(fix["color"], next(r["color"] for r in report["regions"] if r["name"] == kept)) \
        >= report["thresholds"]["distinct_at"]
    # Flat emission under the Standard view: the display-linear colour is the emission colour.
    node = helpers.bpy.data.materials[fix["change"]].node_tree.nodes["Emission"]
    node.inputs["Color"].default_value = (*fix["color"], 1.0)
    fixed = api.legibility_report(scene, fixes=True)
    assert fixed["confusable"] is False and fixed["fixes"] == []


# -- Apply: api.apply_legibility_fix ------------------------------------------------------------
SUN_STRAIGHT_DOWN = dict(location=(0.0, 0.0, 3.0))  # a sun's default direction is -Z: onto the planes
# The Blinn-Phong planes' ka (Ia = 1): the part of their colour kd does not scale. None in blue:
# the suggested orange's blue is 0.0034, below any such offset (kd would be clipped at 0).
AMBIENT = (0.02, 0.02, 0.0)


def lit_planes(api, scene, kind):
    """Orange and green planes whose rendered colours are ORANGE and GREEN (or near them), each
    material of the kind Apply handles, lit straight on by a sun where the kind needs light."""
    planes = two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    if kind == "EMISSION":
        return planes
    sun = helpers.add_light(scene, "SUN", **SUN_STRAIGHT_DOWN, energy=math.pi)  # Lambert: E / pi = 1
    for plane, rgb in zip(planes, (ORANGE, GREEN)):
        if kind.startswith("PRINCIPLED"):
            material = helpers.bpy.data.materials.new(plane.active_material.name + " Principled")
            extension_module("addon.compat").material_node_tree(material)
            principled = material.node_tree.nodes["Principled BSDF"]
            principled.inputs["Base Color"].default_value = (*rgb, 1.0)
            if kind == "PRINCIPLED":
                principled.inputs["Specular IOR Level"].default_value = 0.0  # no highlight: linear in the colour
        else:
            diffuse = tuple(value - ambient for value, ambient in zip(rgb, AMBIENT))
            material = api.blinn_phong_material(plane.active_material.name + " BP", scene=scene, ambient=AMBIENT,
                                                diffuse=diffuse, specular=(0.0, 0.0, 0.0))
        plane.material_slots[0].material = material
    api.set_classic_light(sun, intensity=1.0)
    return planes


@pytest.mark.parametrize("kind, node, socket", [("EMISSION", "Emission", "Color"),
                                                ("PRINCIPLED", "Principled BSDF", "Base Color"),
                                                ("PRINCIPLED_GLOSSY", "Principled BSDF", "Base Color"),
                                                ("BLINN_PHONG", "Blinn-Phong", "Diffuse")])
def test_apply_all_fixes_then_the_check_passes(api, scene, kind, node, socket):
    lit_planes(api, scene, kind)
    report = api.legibility_report(scene, fixes=True)
    assert report["confusable"] is True
    (fix,) = report["fixes"]
    target = fix["apply"]
    assert fix["apply_refused"] is None and (target["node"], target["input"]) == (node, socket)
    assert target["material"] == fix["change"] and target["reached"] is True, (fix, target)
    material = helpers.bpy.data.materials[target["material"]]
    values = material.node_tree.nodes[node].inputs[socket]
    assert list(values.default_value[:3]) == target["from"]
    before = scene_state(scene)
    applied = api.apply_legibility_fix(scene, report)
    assert applied == [{"a": fix["a"], "b": fix["b"], **target}] and report["applied"] == applied
    assert list(values.default_value[:3]) == target["to"] and values.default_value[3] == 1.0
    assert scene_state(scene) == before  # only the colour changed: no pass index, setting or node
    fixed = api.legibility_report(scene, fixes=True)
    assert fixed["confusable"] is False and fixed["fixes"] == []
    # the region now shows the suggested colour: exactly where the colour is linear in the input
    shown = next(region["color"] for region in fixed["regions"] if region["name"] == fix["change"])
    np.testing.assert_allclose(shown, fix["color"], atol=APPLIED_COLOR_TOLERANCE[kind])


APPLIED_COLOR_TOLERANCE = {"EMISSION": COLOR_TOLERANCE, "BLINN_PHONG": COLOR_TOLERANCE,
                           "PRINCIPLED": COLOR_TOLERANCE, "PRINCIPLED_GLOSSY": 0.1}
"""The applied region's colour against the suggestion: emission, Blinn-Phong without highlight
and Principled with Specular IOR Level 0 are linear in the input, so as exact as the check
reads colours; Principled's default specular lobe adds light that does not scale with Base
Color (the README's "approximate"; measured 0.089 on 5.0.1), and the check passes all the same."""


def test_apply_one_pair_refuses_twice_and_after_an_edit(api, scene):
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    report = api.legibility_report(scene, fixes=True)
    (fix,) = report["fixes"]
    with pytest.raises(ValueError, match=bad_input.named("pair", ("Orange", "Blue"), r"\(a, b\)")):
        api.apply_legibility_fix(scene, report, pair=("Orange", "Blue"))
    with pytest.raises(ValueError, match=bad_input.named("report", {}, "fixes=True")):
        api.apply_legibility_fix(scene, {})
    color = helpers.bpy.data.materials[fix["change"]].node_tree.nodes["Emission"].inputs["Color"]
    color.default_value = (0.5, 0.5, 0.5, 1.0)  # the user's edit after the check
    with pytest.raises(ValueError, match="changed since the check"):
        api.apply_legibility_fix(scene, report, pair=(fix["a"], fix["b"]))
    assert list(color.default_value) == [0.5, 0.5, 0.5, 1.0]
    color.default_value = (*fix["apply"]["from"], 1.0)
    api.apply_legibility_fix(scene, report, pair=(fix["b"], fix["a"]))  # either order names the pair
    with pytest.raises(ValueError, match="applied already"):
        api.apply_legibility_fix(scene, report, pair=(fix["a"], fix["b"]))
    assert api.apply_legibility_fix(scene, report) == []  # nothing left to apply
    assert len(report["applied"]) == 1


def test_fixes_say_why_they_cannot_be_applied(api, scene):
    orange_plane, green_plane = two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    for plane in (orange_plane, green_plane):  # each colour from a link: an RGB node, as a texture would
        tree = plane.active_material.node_tree
        rgb = tree.nodes.new("ShaderNodeRGB")
        rgb.outputs[0].default_value = tree.nodes["Emission"].inputs["Color"].default_value
        tree.links.new(rgb.outputs[0], tree.nodes["Emission"].inputs["Color"])
    report = api.legibility_report(scene, fixes=True)
    (fix,) = report["fixes"]
    assert fix["apply"] is None and "comes from a link" in fix["apply_refused"]
    before = scene_state(scene)
    with pytest.raises(ValueError, match=bad_input.named("pair", (fix["a"], fix["b"]), "comes from a link")):
        api.apply_legibility_fix(scene, report, pair=(fix["a"], fix["b"]))
    assert api.apply_legibility_fix(scene, report) == [] and scene_state(scene) == before
    green_plane.data.materials.append(orange_plane.active_material)  # two materials: refused by="OBJECT"
    orange_plane.data.materials.append(helpers.emission_material("Spare", WHITE))
    report = api.legibility_report(scene, fixes=True, by="OBJECT")
    (fix,) = report["fixes"]
    assert fix["apply"] is None and "2 materials" in fix["apply_refused"]


def gamma_space(api, material_name):
    return api.blinn_phong_material(material_name, shading_space="GAMMA")


def glossy(_api, material_name):
    material, tree = helpers.new_material(material_name)
    tree.links.new(tree.nodes.new("ShaderNodeBsdfGlossy").outputs[0],
                   tree.nodes.new("ShaderNodeOutputMaterial").inputs["Surface"])
    return material


def no_surface(_api, material_name):
    return helpers.new_material(material_name)[0]


def black_emission(_api, material_name):
    return helpers.emission_material(material_name, BLACK)


@pytest.mark.parametrize("make, reason", [
    (gamma_space, "shades in Gamma Space: its colors are not linear"),
    (glossy, "surface is a Glossy BSDF node: Apply sets a Blinn-Phong Diffuse, a Principled Base Color"),
    (no_surface, "has no surface shader"),
    (black_emission, "the Color of 'Orange' is black"),
], ids=["gamma space", "glossy", "no surface", "black"])
def test_where_a_fix_cannot_go_the_report_says_why(api, scene, make, reason):
    """add_targets on a report's fix (no render needed: the region colours are given)."""
    fix_targets = extension_module("addon.scene.legibility_fixes")
    make(api, "Orange")
    result = {"regions": [{"name": "Orange", "color": list(ORANGE)}], "settings": {"by": "MATERIAL"},
              "fixes": [{"a": "Orange", "b": "Green", "change": "Orange", "color": [0.5, 0.3, 0.0]}]}
    fix_targets.add_targets(scene, result)
    (fix,) = result["fixes"]
    assert fix["apply"] is None and reason in fix["apply_refused"], fix["apply_refused"]
    assert fix_targets.state(fix) == "NOT_APPLICABLE"


def test_the_check_reports_its_steps_in_order(api, scene):
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    steps = api.legibility_report_steps(scene, fixes=True)
    seen = []
    while True:
        try:
            seen.append(next(steps))
        except StopIteration as done:
            result = done.value
            break
    assert seen == [("RENDER", 0.0, "Rendering"), ("REGIONS", 0.6, "Measuring regions"),
                    ("PAIRS", 0.65, "Comparing pairs"), ("FIXES", 0.7, "Suggesting fixes 1/1"),
                    ("FILES", 0.95, "Writing files")]
    assert result["confusable"] is True and len(result["fixes"]) == 1
    before = scene_state(scene)
    with pytest.raises(ValueError, match=bad_input.named("by", "LIGHT", "MATERIAL")):
        next(api.legibility_report_steps(scene, by="LIGHT"))
    assert scene_state(scene) == before
    with pytest.raises(TypeError):
        api.legibility_report_steps(scene, colour="RED")


# -- the UI: Properties -> Render -> Legibility ----------------------------------------------------
def test_check_legibility_button_lists_pairs_and_selects_their_objects(api, scene):
    import test_ui  # its CheckingLayout fails on any property or operator that does not exist

    legibility_ui = extension_module("addon.ui.legibility_ui")
    orange_plane, green_plane = two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    context = test_ui.context_for(scene)
    assert ("label", "Not checked yet") in test_ui.draw(legibility_ui.SHADING_LAB_PT_legibility, context)
    before = scene_state(scene)
    assert helpers.bpy.ops.shading_lab.legibility_check() == {"FINISHED"}
    assert scene_state(scene) == before
    log = test_ui.draw(legibility_ui.SHADING_LAB_PT_legibility, context)
    assert ("operator", "shading_lab.legibility_select", "1. Orange / Green") in log
    assert ("label", "Confusable: Protan, Deutan") in log
    (fix,) = legibility_ui.RESULTS[scene.name_full]["fixes"]
    assert ("label", f"Fix: {fix['change']} to {legibility_ui._color_text(fix['color'])}") in log
    assert ("operator", "shading_lab.legibility_apply", f"Apply: Color of {fix['change']}") in log
    assert ("operator", "shading_lab.legibility_apply", "Apply All Fixes") in log
    assert helpers.bpy.ops.shading_lab.legibility_select(a="Orange", b="Green") == {"FINISHED"}
    assert set(helpers.bpy.context.view_layer.objects.selected) == {orange_plane, green_plane}


def test_apply_buttons_apply_a_pair_or_all_and_the_check_then_passes(api, scene):
    import test_ui

    legibility_ui = extension_module("addon.ui.legibility_ui")
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    legibility_ui.RESULTS.pop(scene.name_full, None)  # an earlier test's scene of the same name
    assert not helpers.bpy.ops.shading_lab.legibility_apply.poll()  # before a check
    assert helpers.bpy.ops.shading_lab.legibility_check() == {"FINISHED"}
    (fix,) = legibility_ui.RESULTS[scene.name_full]["fixes"]
    color = helpers.bpy.data.materials[fix["change"]].node_tree.nodes["Emission"].inputs["Color"]
    assert helpers.bpy.ops.shading_lab.legibility_apply(a=fix["a"], b=fix["b"]) == {"FINISHED"}
    assert list(color.default_value[:3]) == fix["apply"]["to"]
    log = test_ui.draw(legibility_ui.SHADING_LAB_PT_legibility, test_ui.context_for(scene))
    assert ("label", f"Applied to Color of {fix['change']}: check again") in log
    assert not [entry for entry in log if entry[1] == "shading_lab.legibility_apply"]
    assert not helpers.bpy.ops.shading_lab.legibility_apply.poll()  # nothing left to apply
    color.default_value = (*fix["apply"]["from"], 1.0)  # back as the check saw it: Apply All applies it
    assert helpers.bpy.ops.shading_lab.legibility_apply() == {"FINISHED"}
    assert list(color.default_value[:3]) == fix["apply"]["to"]
    assert helpers.bpy.ops.shading_lab.legibility_check() == {"FINISHED"}
    log = test_ui.draw(legibility_ui.SHADING_LAB_PT_legibility, test_ui.context_for(scene))
    assert ("label", "Legible: no pair is confusable") in log


def test_the_panel_shows_the_running_check_as_a_bar(api, scene):
    import test_ui

    legibility_ui = extension_module("addon.ui.legibility_ui")
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    legibility_ui.PROGRESS[scene.name_full] = (0.7, "Suggesting fixes 1/1")  # as the running check sets it
    try:
        log = test_ui.draw(legibility_ui.SHADING_LAB_PT_legibility, test_ui.context_for(scene))
        assert ("progress", 0.7, "Suggesting fixes 1/1 (70%)") in log
        assert not helpers.bpy.ops.shading_lab.legibility_check.poll()  # one check at a time
    finally:
        del legibility_ui.PROGRESS[scene.name_full]
    assert helpers.bpy.ops.shading_lab.legibility_check() == {"FINISHED"}
    assert legibility_ui.PROGRESS == {}  # the bar is gone when the check ends


def test_check_legibility_button_says_a_clean_result_and_why_it_cannot_run(api, scene):
    import test_ui

    legibility_ui = extension_module("addon.ui.legibility_ui")
    two_plane_scene(scene, ("Black", BLACK), ("White", WHITE))
    assert helpers.bpy.ops.shading_lab.legibility_check() == {"FINISHED"}
    log = test_ui.draw(legibility_ui.SHADING_LAB_PT_legibility, test_ui.context_for(scene))
    assert ("label", "Legible: no pair is confusable") in log
    assert not [entry for entry in log if entry[1] == "shading_lab.legibility_select"]
    scene.camera = None
    assert not helpers.bpy.ops.shading_lab.legibility_check.poll()


@pytest.mark.parametrize("engine", ENGINES)
def test_an_object_seen_only_in_a_mirror_is_hidden_and_the_mirror_shows_it(checked, engine):
    regions = {region["name"]: region for region in checked(engine, "mirror")["report"]["regions"]}
    assert regions["Seen"]["status"] == "HIDDEN" and regions["Seen"]["pixel_count"] == 0
    assert regions["Mirror"]["status"] == "OK"
    if engine == "CYCLES":  # EEVEE's mirror (no ray tracing) shows the black world, not the plane
        np.testing.assert_allclose(regions["Mirror"]["color"], ORANGE, atol=COLOR_TOLERANCE)


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("case, expected", [
    ("red-green", {"PROTAN": True, "DEUTAN": True, "TRITAN": False}),  # equal luminance
    ("teal-tritan", {"PROTAN": False, "DEUTAN": False, "TRITAN": True}),  # along the S-cone axis
])
def test_the_maths_known_answer_pairs_render_to_the_same_verdicts(checked, engine, case, expected):
    (pair,) = checked(engine, case)["report"]["pairs"]
    assert pair["confusable"] == expected
