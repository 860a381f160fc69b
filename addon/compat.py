"""Every difference between the supported Blender versions (4.5 LTS, 5.0, 5.2 LTS) in one place."""

import bpy

IS_5 = bpy.app.version >= (5, 0, 0)

EEVEE_ENGINE = "BLENDER_EEVEE" if IS_5 else "BLENDER_EEVEE_NEXT"
"""The EEVEE render engine id (4.2-4.5 call EEVEE Next by its own id)."""


def material_node_tree(material):
    """The material's node tree, creating it where Blender does not (4.5's use_nodes)."""
    if material.node_tree is None:
        material.use_nodes = True
    return material.node_tree
