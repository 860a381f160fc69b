"""Undo in bpy: after each operator, run as a button runs it (with an undo step), and after each
colour-pass setting changed in the panel, Ctrl+Z's ed.undo puts back the exact prior state (a
dump of the materials' nodes, the compositor and the pass record, the lights' settings, the
images, the selection) and Ctrl+Shift+Z's ed.redo the exact state after it. (The real GUI
run, tests/test_gui.py on 5.2, checks the same in the application.) bpy's background window
has an undo stack: ed.undo_push and ed.undo work."""

import json
import os
import re

import bpy
import numpy as np
import pytest

import helpers
from conftest import extension_module

color_pass = extension_module("addon.scene.color_pass")
operators = extension_module("addon.ui.operators")


DRIVEN_INPUT = re.compile(r'nodes\["(?P<node>.+)"\]\.inputs\[(?P<index>\d+)\]\.default_value')


def dump_group(group):
    """A node group's dump with each driven input's driver in place of its value: a driven value
    is a cache that Blender refreshes when it evaluates (renders do), not the user's data."""
    dump = helpers.dump_tree(group)
    for curve in group.animation_data.drivers if group.animation_data else ():
        found = DRIVEN_INPUT.fullmatch(curve.data_path)
        assert found, curve.data_path
        socket = dump["nodes"][found["node"]]["inputs"][int(found["index"])]
        socket["default_value"] = (curve.driver.expression, [
            (variable.name, variable.type, [(target.id.name if target.id else None, target.data_path,
                                             target.transform_type) for target in variable.targets])
            for variable in curve.driver.variables])
    return dump


def custom_properties(datablock):
    """Its custom properties as plain values (4.5 keeps Cycles' settings there as a group)."""
    return sorted((key, value.to_dict() if hasattr(value, "to_dict") else value) for key, value in datablock.items())


def snapshot():
    scene = bpy.data.scenes[0]
    view_layer = bpy.context.view_layer
    return {
        "materials": {m.name: (helpers.dump_tree(m.node_tree), custom_properties(m)) for m in bpy.data.materials},
        "slots": {o.name: [s.material.name if s.material else None for s in o.material_slots]
                  for o in bpy.data.objects},
        "compositing": helpers.dump_compositing(scene),
        "node groups": {group.name: dump_group(group) for group in bpy.data.node_groups},
        "pass": json.dumps(color_pass.state(scene), sort_keys=True),
        "lights": {o.name: (helpers.dump_rna(o.data), custom_properties(o.data))
                   for o in bpy.data.objects if o.type == "LIGHT"},
        "images": sorted((image.name, image.filepath) for image in bpy.data.images),
        "active": view_layer.objects.active.name if view_layer.objects.active else None,
        "3D views' compositor": {(screen.name, index): space.shading.use_compositor  # screens are not undone
                                 for screen in bpy.data.screens for index, area in enumerate(screen.areas)
                                 for space in area.spaces if space.type == "VIEW_3D"},
        "selected": sorted(o.name for o in view_layer.objects.selected),
    }


@pytest.fixture
def stage(api, scene):
    helpers.standard_view(scene)
    material = api.blinn_phong_material("BP", scene=scene)
    helpers.add_sphere(scene, material, name="Sphere")
    helpers.add_plane(scene, bpy.data.materials.new("User"), name="Cube")
    helpers.add_light(scene, "POINT", name="Point", location=(2, -2, 2))
    bpy.context.view_layer.objects.active = bpy.data.objects["Cube"]
    bpy.ops.ed.undo_push(message="stage")
    return scene


def largest_area():
    window = bpy.context.window_manager.windows[0]
    return window, max(window.screen.areas, key=lambda a: a.width * a.height)


@pytest.fixture
def editor():
    """editor(kind, **space settings): context members for the window's largest area turned
    into that editor (turned back afterwards; editors are not undone)."""
    window, area = largest_area()
    kind = area.type

    def open_editor(new_kind, **settings):
        area.type = new_kind
        space = area.spaces.active
        for key, value in settings.items():
            setattr(space, key, value)
        region = next(r for r in area.regions if r.type == "WINDOW")
        return dict(window=window, area=area, region=region, space_data=space)

    yield open_editor
    area.type = kind


def assert_undo_and_redo(run):
    """run() changes the data and pushes an undo step; undo gives back the state before it
    exactly, redo the state after it."""
    before = snapshot()
    run()
    after = snapshot()
    assert after != before
    bpy.ops.ed.undo()
    assert snapshot() == before
    bpy.ops.ed.redo()
    assert snapshot() == after


def button(operator, /, **properties):
    """Run an operator as a button runs it: True pushes an undo step (a Python call pushes none)."""
    assert getattr(bpy.ops.shading_lab, operator)("EXEC_DEFAULT", True, **properties) == {"FINISHED"}


PLASTIC = os.path.join(operators.PRESETS_ROOT, "presets", operators.PRESET_SUBDIR, "Plastic.py")
CASES = [  # (operator path, properties, active object)
    ("material_convert", {}, "Cube"),
    ("material_new", {}, "Cube"),
    ("material_new_from", {}, "Cube"),
    ("material_preset_apply", {"filepath": PLASTIC}, "Sphere"),
    ("light_classic_settings", {"intensity": 3.0, "linear": 0.5}, "Point"),
    ("light_select", {"name": "Point"}, "Cube"),
    ("light_color_from_spectrum", {"source": "TEMPERATURE", "temperature": 3000.0}, "Point"),
    ("light_color_from_spectrum", {"source": "ILLUMINANT", "illuminant": "FL2", "scale": "Y"}, "Point"),
    ("color_pass_add", {}, "Cube"),
    ("material_color_from_spectrum", {"checker": "ColorChecker N Ohta", "patch": "orange", "illuminant": "A",
                                      "term": "SPECULAR"}, "Sphere"),
]


@pytest.mark.parametrize("name, properties, active", CASES, ids=[f"{case[0]}-{i}" for i, case in enumerate(CASES)])
def test_undo_restores_the_exact_prior_state(stage, name, properties, active):
    bpy.context.view_layer.objects.active = bpy.data.objects[active]
    if name == "light_color_from_spectrum" and hasattr(bpy.data.lights["Point"], "use_temperature"):
        bpy.data.lights["Point"].use_temperature = True  # the operator switches it off: undo must put it back
    bpy.ops.ed.undo_push(message="active")
    assert_undo_and_redo(lambda: button(name, **properties))


EDITED_TREES = {  # tree type: (the edited tree, made; found again after undo)
    "ShaderNodeTree": (lambda: helpers.new_material("Edited", empty=False)[1],
                       lambda: bpy.data.materials["Edited"].node_tree),
    "CompositorNodeTree": (lambda: bpy.data.node_groups.new("My Compositor", "CompositorNodeTree"),
                           lambda: bpy.data.node_groups["My Compositor"]),
}


@pytest.mark.parametrize("group, tree_type", [("BLINN_PHONG", "ShaderNodeTree"), ("SRGB_ENCODE", "ShaderNodeTree"),
                                              ("COLOR_PASS", "CompositorNodeTree")])
def test_undo_of_a_node_group_added_from_the_add_menu(stage, editor, group, tree_type):
    make, find = EDITED_TREES[tree_type]
    edited = make()
    context = editor("NODE_EDITOR", tree_type=tree_type)
    context["space_data"].node_tree = edited
    count = len(edited.nodes)
    bpy.ops.ed.undo_push(message="editor")

    def add():
        with bpy.context.temp_override(**context):
            button("node_group_add", group=group)

    assert_undo_and_redo(add)
    assert len(find().nodes) == count + 1


def test_undo_of_the_chromaticity_diagram(stage, editor, tmp_path):
    photo = bpy.data.images.new("Photo", 4, 4)
    photo.pixels.foreach_set(np.tile([0.8, 0.2, 0.1, 1.0], 16).astype(np.float32))
    photo.filepath_raw = str(tmp_path / "photo.png")
    photo.file_format = "PNG"
    photo.save()
    context = editor("IMAGE_EDITOR", image=photo)
    bpy.ops.ed.undo_push(message="image")

    def diagram():
        # Its undo step is pushed after it, outside the editor's context, as the application's
        # operator wrapper does: in background mode an operator that reports, run with an undo
        # step and an area in the context, crashes Blender (4.5.17, 5.0.1).
        with bpy.context.temp_override(**context):
            assert bpy.ops.shading_lab.chromaticity_diagram() == {"FINISHED"}
        bpy.ops.ed.undo_push(message="Chromaticity Diagram")

    assert_undo_and_redo(diagram)
    assert (tmp_path / "photo_chromaticity.png").is_file()


@pytest.fixture
def stage_with_pass(api, stage):
    api.color_pass(stage, encoding="SRGB", storage_bits=4, deficiency="PROTAN", severity=1.0, compare=0.5)
    bpy.ops.ed.undo_push(message="pass")
    return stage


PANEL_EDITS = [  # every setting the Color Pass panel shows, changed as the panel changes it
    ("encoding", "GAMMA"), ("gamma", 1.8), ("difference_gain", 25.0), ("storage_bits", 6),
    ("storage_encoding", "LINEAR"), ("deficiency", "TRITAN"), ("severity", 0.4), ("method", "BRETTEL1997"),
    ("use_compare", False), ("compare", 0.3), ("split_labels", True), ("show_in_viewport", True),
    ("daltonize", True),
]


def test_the_panel_edits_cover_every_setting_it_draws():
    settings = bpy.types.Scene.bl_rna.properties["shading_lab_pass_settings"].fixed_type.properties
    drawn = set(settings.keys()) - {"rna_type", "name"}
    assert {name for name, _value in PANEL_EDITS} == drawn


@pytest.mark.parametrize("setting, value", PANEL_EDITS, ids=[edit[0] for edit in PANEL_EDITS])
def test_undo_of_a_color_pass_setting_changed_in_the_panel(stage_with_pass, setting, value):
    def panel_value():  # undo replaces the scene: no reference to it is kept
        return getattr(bpy.context.scene.shading_lab_pass_settings, setting)

    def edit():
        setattr(bpy.context.scene.shading_lab_pass_settings, setting, value)
        bpy.ops.ed.undo_push(message=setting)  # what the UI does after a property changes

    assert_undo_and_redo(edit)
    assert panel_value() == pytest.approx(value)
    bpy.ops.ed.undo()
    assert panel_value() != pytest.approx(value)


def test_undo_and_redo_after_switch_back_and_remove(stage):
    button("material_convert")
    button("color_pass_add")
    for name in ("material_restore", "color_pass_remove"):
        assert_undo_and_redo(lambda: button(name))


def without_render_result():
    """snapshot() but for Blender's own image of the last render ("Render Result"), which every
    render makes (F12 too) and undo drops: it holds no data of the file."""
    state = snapshot()
    state["images"] = [image for image in state["images"] if image != ("Render Result", "")]
    return state


@pytest.mark.parametrize("pair", [True, False], ids=["one pair", "all"])
def test_undo_of_apply_legibility_fix(api, scene, pair):
    """Apply (a pair's, and Apply All Fixes) on the Check Legibility result: undo puts the
    Blinn-Phong material's Diffuse back exactly, redo applies it again; the check before it
    changed nothing."""
    import test_legibility

    legibility_ui = extension_module("addon.ui.legibility_ui")
    test_legibility.lit_planes(api, scene, "BLINN_PHONG")
    bpy.ops.ed.undo_push(message="stage")
    before = without_render_result()
    button("legibility_check")
    assert without_render_result() == before
    (fix,) = legibility_ui.RESULTS[bpy.context.scene.name_full]["fixes"]

    def diffuse():  # undo replaces the datablocks: found again each time
        node = bpy.data.materials[fix["apply"]["material"]].node_tree.nodes["Blinn-Phong"]
        return list(node.inputs["Diffuse"].default_value[:3])

    button("legibility_apply", **({"a": fix["a"], "b": fix["b"]} if pair else {}))
    after = without_render_result()
    assert diffuse() == fix["apply"]["to"] and after != before
    bpy.ops.ed.undo()
    assert without_render_result() == before and diffuse() == fix["apply"]["from"]
    bpy.ops.ed.redo()
    assert without_render_result() == after and diffuse() == fix["apply"]["to"]
