"""api.legibility_report (issue #14): one Cycles render, each material's or object's pixels from
its index pass, the verdicts for each deficiency; scenes with known answers, CIEDE2000 against
colour-science on the rendered region colours, WCAG 2 contrast by hand, the scene put back."""

import json
import math

import colour
import numpy as np
import pytest

import bad_input
import helpers
from conftest import extension_module

# An orange and a green of similar lightness that protan and deutan simulations map to nearly
# one colour (CIEDE2000 25.8 apart in normal vision, 3.7 for PROTAN, 2.0 for DEUTAN, 30.4 for TRITAN).
ORANGE, GREEN = (0.9, 0.5, 0.05), (0.36, 0.67, 0.05)
BLACK, WHITE = (0.0, 0.0, 0.0), (1.0, 1.0, 1.0)
SIZE = (48, 24)
# The check reads 16-bit PNG codes: half a code step is up to 1.7e-5 of linear light (at 1.0,
# where sRGB decoding is steepest), plus the view transform's float error; measured on 4.5.17
# and 5.0.1: 1.9e-5 (orange's 0.9), 5.2e-6 (green), 0 (black, white).
COLOR_TOLERANCE = 3e-5
DELTA_E_TOLERANCE = 1e-3  # the issue's; measured: 0 (the same colours, the same function)


def two_plane_scene(scene, left, right):
    """Two flat-coloured planes side by side filling the view, each its own material."""
    helpers.exact_cycles(scene, *SIZE)
    helpers.add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=4.0)
    planes = []
    for x, (name, rgb) in zip((-1.0, 1.0), (left, right)):
        planes.append(helpers.add_plane(scene, helpers.emission_material(name, rgb), location=(x, 0.0, 0.0), size=2.0,
                                        name=f"{name} plane"))
    return planes


def independent_delta_e(rgb_1, rgb_2):
    """CIEDE2000 of two linear sRGB colours, by colour-science alone (no extension code)."""
    lab = [colour.XYZ_to_Lab(colour.RGB_to_XYZ(np.asarray(rgb), colour.RGB_COLOURSPACES["sRGB"],
                                              apply_cctf_decoding=False),
                             colour.RGB_COLOURSPACES["sRGB"].whitepoint) for rgb in (rgb_1, rgb_2)]
    return float(colour.delta_E(*lab, method="CIE 2000"))


def wcag_by_hand(rgb_1, rgb_2):
    luminances = sorted(0.2126 * r + 0.7152 * g + 0.0722 * b for r, g, b in (rgb_1, rgb_2))
    return (luminances[1] + 0.05) / (luminances[0] + 0.05)


def test_orange_and_green_confusable_for_protan_and_deutan_not_tritan(api, scene, tmp_path):
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    path = tmp_path / "report.json"
    report = api.legibility_report(scene, filepath=str(path))
    regions = {region["name"]: region for region in report["regions"]}
    assert set(regions) == {"Orange", "Green"}
    for name, rgb in (("Orange", ORANGE), ("Green", GREEN)):
        assert regions[name]["status"] == "OK"
        assert regions[name]["pixel_count"] == SIZE[0] * SIZE[1] // 2
        np.testing.assert_allclose(regions[name]["color"], rgb, atol=COLOR_TOLERANCE)
    (pair,) = report["pairs"]
    assert {pair["a"], pair["b"]} == {"Orange", "Green"}
    assert pair["confusable"] == {"PROTAN": True, "DEUTAN": True, "TRITAN": False}
    assert report["confusable"] is True
    orange, green = regions["Orange"]["color"], regions["Green"]["color"]
    assert pair["delta_e"]["NORMAL"] == pytest.approx(independent_delta_e(orange, green), abs=DELTA_E_TOLERANCE)
    assert pair["contrast_ratio"]["NORMAL"] == pytest.approx(wcag_by_hand(orange, green), rel=1e-12)
    assert json.loads(path.read_text()) == report


def test_black_and_white_never_confusable_and_contrast_21(api, scene):
    two_plane_scene(scene, ("Black", BLACK), ("White", WHITE))
    report = api.legibility_report(scene, deficiencies=("PROTAN", "DEUTAN", "TRITAN", "ACHROMAT"))
    (pair,) = report["pairs"]
    assert report["confusable"] is False
    assert not any(pair["confusable"].values())
    for vision in ("NORMAL", "PROTAN", "DEUTAN", "TRITAN", "ACHROMAT"):
        # measured: 21 to 1e-14; CIEDE2000 100.0000007 (the published sRGB matrix's white, L* 100.0000007)
        assert pair["contrast_ratio"][vision] == pytest.approx(21.0, abs=1e-12)
        assert pair["delta_e"][vision] == pytest.approx(100.0, abs=1e-5)


def test_hidden_and_too_small_regions_are_reported(api, scene):
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    behind = helpers.add_plane(scene, helpers.emission_material("Behind", WHITE), location=(0.0, 0.0, -1.0), size=1.0)
    tiny = helpers.add_plane(scene, helpers.emission_material("Tiny", WHITE), location=(0.0, 0.0, 0.5), size=0.2)
    report = api.legibility_report(scene, by="OBJECT", min_pixels=10)
    regions = {region["name"]: region for region in report["regions"]}
    assert regions[behind.name]["status"] == "HIDDEN" and regions[behind.name]["pixel_count"] == 0
    assert regions[tiny.name]["status"] == "TOO_SMALL"
    assert 0 < regions[tiny.name]["pixel_count"] < 10
    assert {frozenset((pair["a"], pair["b"])) for pair in report["pairs"]} == {
        frozenset(("Orange plane", "Green plane"))}


def enabled_sockets_only(compositing):
    """A Render Layers node keeps a pass's socket, disabled, once the pass was switched on and
    off (as Blender's own checkbox leaves it): compare the sockets the user sees."""
    for node in (compositing["compositor"] or {"nodes": {}})["nodes"].values():
        node["outputs"] = [socket for socket in node["outputs"] if socket.get("enabled", True)]
    return compositing


def render_settings(scene):
    """scene.render's settings, but for 5.x's image_settings.linear_colorspace_settings, which
    Blender fills in ('' to its default 'sRGB', a value it cannot be set back to) at the first
    image saved in a session; it is read only when color_management is 'OVERRIDE'."""
    settings = helpers.dump_rna(scene.render)
    if settings["image_settings"].get("color_management") != "OVERRIDE":
        settings["image_settings"].pop("linear_colorspace_settings", None)
    return settings


def scene_state(scene):
    materials = {material.name: material.pass_index for material in helpers.bpy.data.materials}
    objects = {obj.name: obj.pass_index for obj in scene.objects}
    layers = {layer.name: helpers.dump_rna(layer) for layer in scene.view_layers}
    return (materials, objects, layers, render_settings(scene),
            enabled_sockets_only(helpers.dump_compositing(scene)))


@pytest.mark.parametrize("by", ["MATERIAL", "OBJECT"])
def test_the_scene_is_put_back_exactly(api, scene, tmp_path, by):
    orange_plane, _green = two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    orange_plane.pass_index, orange_plane.active_material.pass_index = 7, 4
    scene.render.filepath = "//frames/shot_"
    scene.render.image_settings.file_format = "JPEG"
    api.color_pass(scene, deficiency="DEUTAN")
    before = scene_state(scene)
    report = api.legibility_report(scene, by=by)
    assert report["confusable"] is True  # the colour pass's simulation was not measured
    assert scene_state(scene) == before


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


@pytest.mark.parametrize("setting, value", [("engine", "EEVEE"), ("display", "Display P3")])
def test_other_engines_and_displays_are_refused(api, scene, setting, value):
    two_plane_scene(scene, ("Orange", ORANGE), ("Green", GREEN))
    if setting == "engine":
        scene.render.engine = value = helpers.EEVEE_ENGINE
        name = "scene.render.engine"
    else:
        scene.display_settings.display_device = value
        name = "scene.display_settings.display_device"
    before = scene_state(scene)
    with pytest.raises(ValueError, match=bad_input.named(name, value, "CYCLES|sRGB")):
        api.legibility_report(scene)
    assert scene_state(scene) == before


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


def test_an_object_seen_only_in_a_mirror_is_hidden_and_the_mirror_shows_it(api, scene):
    helpers.exact_cycles(scene, *SIZE)
    helpers.add_camera(scene, (0.0, 0.0, 5.0), ortho_scale=4.0)
    mirror_material, tree = helpers.new_material("Mirror")
    glossy = tree.nodes.new("ShaderNodeBsdfGlossy")
    glossy.inputs["Roughness"].default_value = 0.0
    glossy.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
    tree.links.new(glossy.outputs[0], tree.nodes.new("ShaderNodeOutputMaterial").inputs["Surface"])
    mirror = helpers.add_plane(scene, mirror_material, size=1.0, name="Mirror")
    mirror.rotation_euler = (0.0, math.radians(45.0), 0.0)  # reflects the view rays (-Z) to +X
    seen = helpers.add_plane(scene, helpers.emission_material("Seen", ORANGE), location=(4.0, 0.0, 0.0), size=4.0,
                             name="Seen")  # outside the frame (x in [-2, 2]), facing the mirror
    seen.rotation_euler = (0.0, math.radians(-90.0), 0.0)
    report = api.legibility_report(scene, min_pixels=1)
    regions = {region["name"]: region for region in report["regions"]}
    assert regions["Seen"]["status"] == "HIDDEN" and regions["Seen"]["pixel_count"] == 0
    assert regions["Mirror"]["status"] == "OK"
    np.testing.assert_allclose(regions["Mirror"]["color"], ORANGE, atol=COLOR_TOLERANCE)


@pytest.mark.parametrize("left, right, expected", [
    ("RED", "GREEN", {"PROTAN": True, "DEUTAN": True, "TRITAN": False}),  # equal luminance
    ("TEAL_GREEN", "TRITAN_BLUE", {"PROTAN": False, "DEUTAN": False, "TRITAN": True}),  # along the S-cone axis
])
def test_the_maths_known_answer_pairs_render_to_the_same_verdicts(api, scene, left, right, expected):
    from maths import legibility_cases as cases  # the colours tests/maths/test_legibility.py derives

    two_plane_scene(scene, (left, getattr(cases, left)), (right, getattr(cases, right)))
    (pair,) = api.legibility_report(scene)["pairs"]
    assert pair["confusable"] == expected
