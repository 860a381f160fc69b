"""Menu entries: the node editors' Add menu (Shift+A) gets a "Shading Lab" submenu with the
add-on's node groups (shader editor: Blinn-Phong, sRGB Encode and Decode; compositor: Color
Pass); the Image editor's Image menu gets the chromaticity diagram."""

import bpy

from .node_group_operators import NODE_GROUPS, SHADING_LAB_OT_node_group_add
from .chromaticity_operators import SHADING_LAB_OT_chromaticity_diagram


class SHADING_LAB_MT_node_add(bpy.types.Menu):
    """Shading Lab's node groups"""

    bl_label = "Shading Lab"
    bl_space_type = "NODE_EDITOR"

    @classmethod
    def poll(cls, context):
        return _tree_type(context) in {tree for _label, tree, _description in NODE_GROUPS.values()}

    def draw(self, context):
        layout = self.layout
        layout.operator_context = "INVOKE_REGION_WIN"
        tree_type = _tree_type(context)
        for key, (label, group_tree_type, _description) in NODE_GROUPS.items():
            if group_tree_type == tree_type:
                layout.operator(SHADING_LAB_OT_node_group_add.bl_idname, text=label, icon="NODETREE").group = key


def _tree_type(context):
    space = context.space_data
    return space.tree_type if space is not None and space.type == "NODE_EDITOR" else None


def draw_add_menu(self, context):
    if SHADING_LAB_MT_node_add.poll(context):
        self.layout.separator()
        self.layout.menu(SHADING_LAB_MT_node_add.__name__, icon="SHADING_RENDERED")


def draw_image_menu(self, _context):
    self.layout.separator()
    self.layout.operator(SHADING_LAB_OT_chromaticity_diagram.bl_idname, icon="COLOR")


CLASSES = (SHADING_LAB_MT_node_add,)


def node_add_menu():
    """The node editor's Add (Shift+A) menu class, to which the add-on appends its submenu."""
    return bpy.types.NODE_MT_add


def register():
    node_add_menu().append(draw_add_menu)
    bpy.types.IMAGE_MT_image.append(draw_image_menu)


def unregister():
    bpy.types.IMAGE_MT_image.remove(draw_image_menu)
    node_add_menu().remove(draw_add_menu)
