"""Registering the add-on: one explicit list of classes, unregistered in reverse."""

import bpy

from . import (chromaticity_operators, cli, color_matching_ui, handlers, lecture_ui, legibility_ui, menus,
               node_group_operators, operators, panels, preferences, properties, spectral_operators, spectrum_previews, viewport_ui)

CLASSES = (
    *preferences.CLASSES,
    *properties.CLASSES,
    *operators.CLASSES,
    *node_group_operators.CLASSES,
    *spectral_operators.CLASSES,
    *chromaticity_operators.CLASSES,
    *legibility_ui.CLASSES,
    *menus.CLASSES,
    *panels.CLASSES,
    *legibility_ui.PANELS,
    *viewport_ui.CLASSES,
    *lecture_ui.CLASSES,
    *color_matching_ui.CLASSES,
)

MODULES = (handlers, properties, operators, menus, cli, viewport_ui, lecture_ui, color_matching_ui, spectrum_previews)
"""Modules with register()/unregister() of their own, run after the classes are registered."""


def register():
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    for module in MODULES:
        module.register()


def unregister():
    for module in reversed(MODULES):
        module.unregister()
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
