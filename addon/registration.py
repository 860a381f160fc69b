"""Registering the add-on: one explicit list of classes, unregistered in reverse."""

import bpy

from . import handlers

CLASSES = ()

MODULES = (handlers,)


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
