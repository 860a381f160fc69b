"""Undo in bpy: after each operator, run as a button runs it (with an undo step), Ctrl+Z's
ed.undo puts back the exact prior state: a dump of the material's nodes, the compositor and
the light's settings. (The real GUI run, tests/test_gui.py on 5.2, checks the same in the
application.) bpy's background window has an undo stack: ed.undo_push and ed.undo work."""

import bpy
import pytest

import helpers


def snapshot():
    scene = bpy.data.scenes[0]
    return {
        "materials": {m.name: (helpers.dump_tree(m.node_tree), sorted(m.keys())) for m in bpy.data.materials},
        "slots": {o.name: [s.material.name if s.material else None for s in o.material_slots]
                  for o in bpy.data.objects},
        "compositing": helpers.dump_compositing(scene),
        "lights": {o.name: sorted((k, o.data[k]) for k in o.data.keys()) for o in bpy.data.objects
                   if o.type == "LIGHT"},
        "active": bpy.context.view_layer.objects.active.name if bpy.context.view_layer.objects.active else None,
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


CASES = [  # (operator path, properties, active object)
    ("material_convert", {}, "Cube"),
    ("material_new", {}, "Cube"),
    ("light_classic_settings", {"intensity": 3.0, "linear": 0.5}, "Point"),
    ("light_select", {"name": "Point"}, "Cube"),
    ("color_pass_add", {}, "Cube"),
]


@pytest.mark.parametrize("name, properties, active", CASES, ids=[case[0] for case in CASES])
def test_undo_restores_the_exact_prior_state(stage, name, properties, active):
    bpy.context.view_layer.objects.active = bpy.data.objects[active]
    bpy.ops.ed.undo_push(message="active")
    before = snapshot()
    operator = getattr(bpy.ops.shading_lab, name)
    assert operator("EXEC_DEFAULT", True, **properties) == {"FINISHED"}  # True: push undo, as a button does
    after = snapshot()
    assert after != before
    bpy.ops.ed.undo()
    assert snapshot() == before
    bpy.ops.ed.redo()
    assert snapshot() == after


def test_undo_after_switch_back_and_remove(stage):
    bpy.ops.shading_lab.material_convert("EXEC_DEFAULT", True)
    bpy.ops.shading_lab.color_pass_add("EXEC_DEFAULT", True)
    for name in ("material_restore", "color_pass_remove"):
        before = snapshot()
        assert getattr(bpy.ops.shading_lab, name)("EXEC_DEFAULT", True) == {"FINISHED"}
        bpy.ops.ed.undo()
        assert snapshot() == before
        bpy.ops.ed.redo()
