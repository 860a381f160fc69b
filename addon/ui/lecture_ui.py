"""The lecture, live: the Lecture Scenes command (the 3D view's sidebar, tab Shading Lab, and the
3D view's Add menu) builds the lecture figures' scenes in the current file
(addon/scene/lecture.py); the sidebar shows the note of a lecture scene.

Why the Add menu and not File > New: every entry of File > New replaces the open file with a
template, while this command adds scenes to the open file and keeps everything in it, as the
Add menu's entries add to the open scene."""

import bpy

from ..scene import lecture
from . import fitting
from .viewport_ui import _SidebarPanel
from .words import report_error

NOTE_INDENT = 24
"""Pixels (at UI scale 1) of a note line's icon, the room wrapping leaves before the text."""


def poll_adding_scenes(cls, context, added):
    """Whether an operator that adds scenes can run: no render running, Object Mode (undo in
    other modes cannot remove what it added, named by added)."""
    if bpy.app.is_job_running("RENDER"):
        cls.poll_message_set("Wait for the render to finish")
        return False
    if context.mode != "OBJECT":
        cls.poll_message_set(f"Switch to Object Mode first: in other modes undo could not remove {added}")
        return False
    return True


class SHADING_LAB_OT_lecture_scenes(bpy.types.Operator):
    """Add the lecture's scenes to this file (ambient, the three terms, exponents, colored lights, Phong against Blinn-Phong, linear against gamma space, local model against path tracing, the color pass scenes), each with its camera and a note. Running it again rebuilds the scenes it made; your own scenes and the current scene are left alone"""  # noqa: E501

    bl_idname = "shading_lab.lecture_scenes"
    bl_label = "Lecture Scenes"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return poll_adding_scenes(cls, context, "the scenes")

    def execute(self, context):
        keys = [definition.key for definition in lecture.DEFINITIONS]
        try:
            scenes = lecture.make_scenes(keys, current=context.scene)
        except ValueError as error:
            return report_error(self, error)
        kept = [scene.name for scene in scenes if scene == context.scene]
        renamed = [scene.name for scene in scenes if scene.name != lecture.scene_name(lecture.BY_KEY[scene[lecture.MARK]])]
        message = f"Added {len(scenes) - len(kept)} lecture scenes ({lecture.PREFIX} 01 ... {len(scenes):02d})"
        if kept:
            message += f"; kept {kept[0]!r} as it is: it is the current scene"
        if renamed:
            message += f"; {len(renamed)} renamed, as scenes of yours have their names (e.g. {renamed[0]!r})"
        self.report({"INFO"}, message)
        return {"FINISHED"}


class SHADING_LAB_PT_view3d_lecture(_SidebarPanel, bpy.types.Panel):
    """The lecture's scenes, in the 3D view's sidebar: the command, and the note of the lecture
    scene shown"""

    bl_label = "Lecture"

    @classmethod
    def poll(cls, context):
        return context.scene is not None

    def draw(self, context):
        layout = self.layout
        layout.operator(SHADING_LAB_OT_lecture_scenes.bl_idname, icon="SCENE_DATA")
        note = context.scene.get(lecture.NOTE)
        if isinstance(note, str):
            box = layout.box()
            for index, line in enumerate(fitting.wrap(context, note, indent=NOTE_INDENT)):
                box.label(text=line, icon="INFO" if index == 0 else "BLANK1")


def draw_add_menu(self, _context):
    self.layout.separator()
    self.layout.operator(SHADING_LAB_OT_lecture_scenes.bl_idname, icon="SCENE_DATA")


CLASSES = (SHADING_LAB_OT_lecture_scenes, SHADING_LAB_PT_view3d_lecture)


def register():
    bpy.types.VIEW3D_MT_add.append(draw_add_menu)


def unregister():
    bpy.types.VIEW3D_MT_add.remove(draw_add_menu)
