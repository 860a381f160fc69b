"""The colour pass in the 3D viewport: the sidebar's Shading Lab tab (the pass's controls and
the active material's coefficients, drawn by the same functions as the Properties editor's
panels), and the header note of a 3D view that does not show an active pass, with the button
that shows it (addon/scene/viewport.py keeps the views and the scene's record)."""

import bpy

from . import panels
from ..scene import viewport
from .operators import poll_active_pass


class SHADING_LAB_OT_viewport_show(bpy.types.Operator):
    """Show the color pass in this 3D view: turn on its viewport compositor (Show in Viewport off or Remove Color Pass puts its own setting back)"""  # noqa: E501

    bl_idname = "shading_lab.viewport_show"
    bl_label = "Show Color Pass in This View"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        if not poll_active_pass(cls, context):
            return False
        space = context.space_data
        if space is None or space.type != "VIEW_3D":
            cls.poll_message_set("Needs a 3D view")
            return False
        if viewport.shows_compositor(space, context.region_data):
            cls.poll_message_set("This 3D view already shows the color pass")
            return False
        return True

    def execute(self, context):
        key = viewport.area_key(context.screen, context.area)
        if key in {(view["screen"], view["area"]) for view in viewport.records(context.scene)}:
            context.space_data.shading.use_compositor = viewport.SHOWN  # recorded, then set otherwise
        else:
            viewport.show(context.scene, only=key)
        return {"FINISHED"}


def draw_header_note(self, context):
    """In a 3D view's header: why it does not show the scene's active colour pass, as a button
    that shows it."""
    space = context.space_data
    reason = viewport.hidden_reason(context.scene, space, context.region_data) if space is not None else None
    if reason:
        self.layout.operator(SHADING_LAB_OT_viewport_show.bl_idname, text=reason, icon="ERROR")


class _SidebarPanel:
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Shading Lab"


class SHADING_LAB_PT_view3d_color_pass(_SidebarPanel, bpy.types.Panel):
    """Shading Lab's colour pass, in the 3D view's sidebar"""

    bl_label = "Color Pass"

    @classmethod
    def poll(cls, context):
        return context.scene is not None

    def draw(self, context):
        panels.draw_color_pass(self.layout, context.scene, context)


class SHADING_LAB_PT_view3d_material(_SidebarPanel, bpy.types.Panel):
    """The active object's Blinn-Phong material, in the 3D view's sidebar"""

    bl_label = "Material"

    @classmethod
    def poll(cls, context):
        return panels.blinn_phong_node(context) is not None

    def draw_header(self, context):
        self.layout.label(text=panels.active_material(context).name)

    def draw(self, context):
        panels.draw_coefficients(self.layout, panels.blinn_phong_node(context), context)


CLASSES = (SHADING_LAB_OT_viewport_show, SHADING_LAB_PT_view3d_color_pass, SHADING_LAB_PT_view3d_material)


def register():
    bpy.types.VIEW3D_HT_header.prepend(draw_header_note)  # at its start: the end is often cut off


def unregister():
    bpy.types.VIEW3D_HT_header.remove(draw_header_note)
