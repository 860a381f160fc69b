"""Shading Lab: classic Blinn-Phong shading, sRGB/gamma and colour-vision views for Blender.

The extension's code lives in addon/ (Blender side) and node_groups/ (node group specs);
importing this package does not import bpy, so the numpy maths in addon/maths can be used
anywhere.
"""


def register():
    from .addon.ui import registration

    registration.register()


def unregister():
    from .addon.ui import registration

    registration.unregister()
