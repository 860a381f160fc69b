"""The node editors' Add menu entries: a Shading Lab node group added to the edited tree (the
menus are in menus.py)."""

import bpy
from bpy.props import EnumProperty

from ..scene import color_pass, lights
from .operators import is_linked
from .words import report_error
from ...node_groups import blinn_phong as bp_spec
from ...node_groups import builder
from ...node_groups import color_pass as pass_spec
from ...node_groups import srgb as srgb_spec

GROUP_NODE_TYPES = {"ShaderNodeTree": "ShaderNodeGroup", "CompositorNodeTree": "CompositorNodeGroup"}
"""The group node's bl_idname for each node tree type."""

NODE_GROUPS = {
    # id: (label, tree type, description)
    "BLINN_PHONG": ("Blinn-Phong", "ShaderNodeTree", bp_spec.BLINN_PHONG.description),
    "SRGB_ENCODE": ("sRGB Encode", "ShaderNodeTree", srgb_spec.ENCODE.description),
    "SRGB_DECODE": ("sRGB Decode", "ShaderNodeTree", srgb_spec.DECODE.description),
    "COLOR_PASS": ("Color Pass", "CompositorNodeTree", pass_spec.COLOR_PASS.description),
}


def node_group_tree(group_id, scene):
    """The node group to add for group_id, built (for scene) if it is not there yet."""
    if group_id == "BLINN_PHONG":
        return lights.ensure_scene_groups(scene)
    if group_id in ("SRGB_ENCODE", "SRGB_DECODE"):
        lights.ensure_static_groups()
        spec = srgb_spec.ENCODE if group_id == "SRGB_ENCODE" else srgb_spec.DECODE
        return builder.find(spec.id, spec.tree_type)
    return color_pass.pass_group(scene)


class SHADING_LAB_OT_node_group_add(bpy.types.Operator):
    """Add a Shading Lab node group to the edited node tree"""

    bl_idname = "shading_lab.node_group_add"
    bl_label = "Add Shading Lab Node Group"
    bl_options = {"REGISTER", "UNDO"}

    group: EnumProperty(name="Group", items=[(key, label, description)
                                             for key, (label, _tree, description) in NODE_GROUPS.items()])

    @classmethod
    def description(cls, _context, properties):
        return NODE_GROUPS[properties.group][2]

    @classmethod
    def poll(cls, context):
        space = context.space_data
        if space is None or space.type != "NODE_EDITOR" or space.edit_tree is None:
            cls.poll_message_set("Needs a node editor with a node tree")
            return False
        if not space.edit_tree.is_editable or is_linked(space.edit_tree):
            cls.poll_message_set(f"Node tree {space.edit_tree.name!r} cannot be edited")
            return False
        return True

    def invoke(self, context, event):
        space = context.space_data
        if context.region is not None and context.region.type == "WINDOW":
            space.cursor_location_from_region(event.mouse_region_x, event.mouse_region_y)
        result = self.execute(context)
        if "FINISHED" in result:
            bpy.ops.node.translate_attach_remove_on_cancel("INVOKE_DEFAULT")
        return result

    def execute(self, context):
        space = context.space_data
        tree = space.edit_tree
        label, tree_type, _description = NODE_GROUPS[self.group]
        if tree.bl_idname != tree_type:
            return report_error(self, f"{label} belongs in a {tree_type.removesuffix('NodeTree').lower()} "
                                       f"node tree, not in {tree.name!r}")
        try:
            group = node_group_tree(self.group, context.scene)
        except ValueError as error:
            return report_error(self, error)
        for node in tree.nodes:
            node.select = False
        node = tree.nodes.new(GROUP_NODE_TYPES[tree_type])
        node.node_tree = group
        node.location = space.cursor_location
        node.select = True
        if self.group == "BLINN_PHONG":
            node.width = 240.0
        tree.nodes.active = node
        return {"FINISHED"}


CLASSES = (SHADING_LAB_OT_node_group_add,)
