"""The legibility check in the UI: Properties -> Render -> Legibility, a Check Legibility
button that runs the check step by step with a progress bar (and the step in the status bar),
then lists the confusable pairs (click one to select its objects), a suggested fix for each
and its Apply button (undoable; Apply All Fixes for every pair). The last result is kept for
the session only: the check changes nothing in the file, Apply only the colour it names."""

import bpy
from bpy.props import StringProperty

from . import operators, words
from .. import api
from ..scene import region_passes
from ..scene import legibility_fixes as fix_targets

RESULTS = {}
"""scene.name_full: the last api.legibility_report of that scene (this session only)."""
PROGRESS = {}
"""scene.name_full: (done, text) of the check running on that scene (the panel's bar)."""
CHECK_TIMER_SECONDS = 0.05
"""How often a running check takes its next step (each redraws the panel in between)."""


def _poll_check(cls, context):
    scene = context.scene
    if scene is None:
        cls.poll_message_set("No scene")
        return False
    if scene.name_full in PROGRESS:
        cls.poll_message_set("The check is running")
        return False
    if scene.camera is None:
        cls.poll_message_set("The scene has no camera")
        return False
    if scene.render.engine not in region_passes.PASSES:
        cls.poll_message_set("The check renders with Cycles or EEVEE")
        return False
    return True


class SHADING_LAB_OT_legibility_check(bpy.types.Operator):
    """Render the scene once (Cycles or EEVEE) and list the pairs of materials that a protan, deutan or tritan viewer may confuse, with a fix for each; changes nothing in the scene (Esc stops it)"""  # noqa: E501

    bl_idname = "shading_lab.legibility_check"
    bl_label = "Check Legibility"
    bl_options = {"REGISTER"}

    @classmethod
    def poll(cls, context):
        return _poll_check(cls, context)

    def _start(self, context):
        """Make the check's steps and take the first (which checks the arguments): _advance's state."""
        self._scene_key = context.scene.name_full
        self._steps = api.legibility_report_steps(context.scene, fixes=True)
        return self._advance(context)

    def _advance(self, context):
        """Take the next step: "RUNNING" (PROGRESS says which), "FINISHED" or "CANCELLED"."""
        try:
            _step, done, text = next(self._steps)
        except StopIteration as finished:
            self._finish(context, finished.value)
            return "FINISHED"
        except ValueError as error:
            self.report({"ERROR"}, words.users_words(error))
            return "CANCELLED"
        PROGRESS[self._scene_key] = (done, text)
        context.window_manager.progress_update(done)
        return "RUNNING"

    def _finish(self, context, result):
        RESULTS[self._scene_key] = result
        confusable = sum(any(pair["confusable"].values()) for pair in result["pairs"])
        self.report({"WARNING" if confusable else "INFO"},
                    f"{confusable} confusable pairs" if confusable else "Legible: no pair is confusable")

    def _end(self, context):
        PROGRESS.pop(self._scene_key, None)
        context.window_manager.progress_end()

    def execute(self, context):  # a script's call: the steps one after the other, the cursor's progress
        context.window_manager.progress_begin(0, 1)
        try:
            state = self._start(context)
            while state == "RUNNING":
                state = self._advance(context)
        finally:
            self._end(context)
        return {state}

    def invoke(self, context, _event):  # the button: a step per timer tick, the panel redrawn in between
        context.window_manager.progress_begin(0, 1)
        state = self._start(context)
        if state != "RUNNING":
            self._end(context)
            return {state}
        self._timer = context.window_manager.event_timer_add(CHECK_TIMER_SECONDS, window=context.window)
        context.window_manager.modal_handler_add(self)
        self._show(context)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        if event.type == "ESC":
            self._steps.close()  # the render's settings are put back by the step that changed them
            self._stop(context)
            self.report({"WARNING"}, "Check Legibility stopped")
            return {"CANCELLED"}
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        try:
            state = self._advance(context)
        except Exception:
            self._stop(context)
            raise
        if state != "RUNNING":
            self._stop(context)
            return {state}
        self._show(context)
        return {"RUNNING_MODAL"}

    def cancel(self, context):  # Blender ends the modal check (the window closes, a file is opened)
        self._steps.close()
        self._stop(context)

    def _show(self, context):
        """The step in the status bar and the panel's bar (redrawn)."""
        done, text = PROGRESS[self._scene_key]
        context.workspace.status_text_set(f"Check Legibility: {text} ({done:.0%})")
        _redraw_properties(context)

    def _stop(self, context):
        context.window_manager.event_timer_remove(self._timer)
        self._end(context)
        context.workspace.status_text_set(None)
        _redraw_properties(context)


def _redraw_properties(context):
    for area in context.window.screen.areas:
        if area.type == "PROPERTIES":
            area.tag_redraw()


class SHADING_LAB_OT_legibility_apply(bpy.types.Operator):
    """Set the color the suggested fix gives this pair (empty: every pair's) on its material: a Blinn-Phong Diffuse, a Principled Base Color, an Emission or Diffuse Color; check again afterwards"""  # noqa: E501

    bl_idname = "shading_lab.legibility_apply"
    bl_label = "Apply Fix"
    bl_options = {"REGISTER", "UNDO"}

    a: StringProperty(name="A", description="The pair's first region (empty: every pair)", options={"SKIP_SAVE"})
    b: StringProperty(name="B", description="The pair's second region", options={"SKIP_SAVE"})

    @classmethod
    def poll(cls, context):
        scene = context.scene
        result = RESULTS.get(scene.name_full) if scene is not None else None
        if result is None:
            cls.poll_message_set("Check Legibility first")
            return False
        if scene.name_full in PROGRESS:
            cls.poll_message_set("The check is running")
            return False
        if not any(fix_targets.state(fix) == "READY" for fix in result["fixes"]):
            cls.poll_message_set("No suggested fix can be applied now (each pair says why)")
            return False
        return True

    def execute(self, context):
        pair = (self.a, self.b) if self.a or self.b else None
        try:
            applied = api.apply_legibility_fix(context.scene, RESULTS[context.scene.name_full], pair)
        except ValueError as error:
            return words.report_error(self, error)
        self.report({"INFO"}, "Applied: " + "; ".join(f"{fix['input']} of {fix['material']}" for fix in applied)
                    + ". Check Legibility again")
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
    progress = PROGRESS.get(scene.name_full)
    if progress is not None:
        done, text = progress
        layout.progress(factor=done, type="BAR", text=f"{text} ({done:.0%})")
        return
    result = RESULTS.get(scene.name_full)
    if result is None:
        layout.label(text="Not checked yet")
        return
    if not result["confusable"]:
        layout.label(text="Legible: no pair is confusable", icon="CHECKMARK")
    fixes = {(fix["a"], fix["b"]): fix for fix in result["fixes"]}
    if any(fix_targets.state(fix) == "READY" for fix in result["fixes"]):
        layout.operator(SHADING_LAB_OT_legibility_apply.bl_idname, text="Apply All Fixes", icon="CHECKMARK")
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
        if fix is not None:
            _draw_apply(box, fix)
    for region in result["regions"]:
        if region["status"] != "OK":
            layout.label(text=f"{region['name']}: {region['status'].replace('_', ' ').lower()}", icon="INFO")


def _draw_apply(box, fix):
    """The pair's Apply button, or why there is none."""
    found = fix_targets.state(fix)
    target = fix["apply"]
    if found == "READY":
        apply = box.operator(SHADING_LAB_OT_legibility_apply.bl_idname,
                             text=f"Apply: {target['input']} of {target['material']}", icon="CHECKMARK")
        apply.a, apply.b = fix["a"], fix["b"]
    elif found == "APPLIED":
        box.label(text=f"Applied to {target['input']} of {target['material']}: check again", icon="CHECKMARK")
    elif found == "CHANGED":
        box.label(text=f"{target['input']} of {target['material']} changed since the check", icon="INFO")
    else:
        box.label(text=f"Cannot apply: {fix['apply_refused']}", icon="INFO")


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


CLASSES = (SHADING_LAB_OT_legibility_check, SHADING_LAB_OT_legibility_apply, SHADING_LAB_OT_legibility_select)
PANELS = (SHADING_LAB_PT_legibility,)
"""Registered after panels.CLASSES, so the panel comes under the Color Pass panel."""
