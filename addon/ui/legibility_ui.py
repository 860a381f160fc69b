"""The legibility check in the UI: Properties -> Render -> Legibility, a Check Legibility
button that lists the confusable pairs (click one to select its objects) and a suggested fix
for each. The last result is kept for the session only: the check changes nothing in the
file."""

import bpy
from bpy.props import StringProperty

from . import operators
from .. import api
from ..scene import region_passes

RESULTS = {}
"""scene.name_full: the last api.legibility_report of that scene (this session only)."""


def _poll_check(cls, context):
    scene = context.scene
    if scene is None:
        cls.poll_message_set("No scene")
        return False
    if scene.camera is None:
        cls.poll_message_set("The scene has no camera")
        return False
    if scene.render.engine not in region_passes.PASSES:
        cls.poll_message_set("The check renders with Cycles or EEVEE")
        return False
    return True


class SHADING_LAB_OT_legibility_check(bpy.types.Operator):
    """Render the scene once (Cycles or EEVEE) and list the pairs of materials that a protan, deutan or tritan viewer may confuse; changes nothing in the scene"""  # noqa: E501

    bl_idname = "shading_lab.legibility_check"
    bl_label = "Check Legibility"
    bl_options = {"REGISTER"}

    @classmethod
    def poll(cls, context):
        return _poll_check(cls, context)

    def execute(self, context):
        window_manager = context.window_manager
        window_manager.progress_begin(0, 1)
        try:
            result = api.legibility_report(context.scene, fixes=True)
        except ValueError as error:
            self.report({"ERROR"}, str(error))
            return {"CANCELLED"}
        finally:
            window_manager.progress_end()
        RESULTS[context.scene.name_full] = result
        confusable = sum(any(pair["confusable"].values()) for pair in result["pairs"])
        self.report({"WARNING" if confusable else "INFO"},
                    f"{confusable} confusable pairs" if confusable else "Legible: no pair is confusable")
        return {"FINISHED"}


class SHADING_LAB_OT_legibility_select(bpy.types.Operator):
    """Select the objects that show these two materials (or these two objects), the first one active"""

    bl_idname = "shading_lab.legibility_select"
    bl_label = "Select Pair"
    bl_options = {"REGISTER", "UNDO"}

    a: StringProperty(name="A", description="The first region's name", options={"SKIP_SAVE"})
    b: StringProperty(name="B", description="The second region's name", options={"SKIP_SAVE"})
    by: StringProperty(name="By", description="MATERIAL or OBJECT", default="MATERIAL", options={"SKIP_SAVE"})

    @classmethod
    def poll(cls, context):
        return operators.poll_view_layer(cls, context)

    def execute(self, context):
        names = (self.a, self.b)

        def shows(obj):
            if self.by == "OBJECT":
                return obj.name in names
            return any(slot.material is not None and slot.material.name in names
                       for slot in getattr(obj, "material_slots", ()))

        found = [obj for obj in context.view_layer.objects if shows(obj)]
        if not found:
            self.report({"ERROR"}, f"No object in the view layer shows {self.a!r} or {self.b!r}")
            return {"CANCELLED"}
        operators.select_only(context.view_layer, found)
        return {"FINISHED"}


def _color_text(rgb):
    return "(" + ", ".join(f"{value:.3f}" for value in rgb) + ")"


def draw_legibility(layout, scene):
    layout.operator(SHADING_LAB_OT_legibility_check.bl_idname, icon="HIDE_OFF")
    result = RESULTS.get(scene.name_full)
    if result is None:
        layout.label(text="Not checked yet")
        return
    if not result["confusable"]:
        layout.label(text="Legible: no pair is confusable", icon="CHECKMARK")
    fixes = {(fix["a"], fix["b"]): fix for fix in result["fixes"]}
    for number, pair in enumerate(result["pairs"], start=1):
        confused = [name.capitalize() for name, value in pair["confusable"].items() if value]
        if not confused:
            continue
        box = layout.box()
        select = box.operator(SHADING_LAB_OT_legibility_select.bl_idname, text=f"{number}. {pair['a']} / {pair['b']}",
                              icon="RESTRICT_SELECT_OFF")
        select.a, select.b, select.by = pair["a"], pair["b"], result["settings"]["by"]
        box.label(text=f"Confusable: {', '.join(confused)}", icon="ERROR")
        fix = fixes.get((pair["a"], pair["b"]))
        if fix is not None and fix["change"] is not None:
            box.label(text=f"Fix: {fix['change']} to {_color_text(fix['color'])}", icon="COLOR")
    for region in result["regions"]:
        if region["status"] != "OK":
            layout.label(text=f"{region['name']}: {region['status'].replace('_', ' ').lower()}", icon="INFO")


class SHADING_LAB_PT_legibility(bpy.types.Panel):
    """Shading Lab's legibility check: which materials a colour-blind viewer may confuse"""

    bl_label = "Legibility"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"

    @classmethod
    def poll(cls, context):
        return context.scene is not None

    def draw(self, context):
        draw_legibility(self.layout, context.scene)


CLASSES = (SHADING_LAB_OT_legibility_check, SHADING_LAB_OT_legibility_select)
PANELS = (SHADING_LAB_PT_legibility,)
"""Registered after panels.CLASSES, so the panel comes under the Color Pass panel."""
