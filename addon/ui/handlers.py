"""Application handlers: keep every scene's lights group in sync, upgrade groups (the lights',
the Blinn-Phong, the colour pass's) from files made by older releases. Files never need these
at render time (drivers do the live work); they only catch what drivers cannot (see
lights.py). A handler never raises: an error is reported once on the console and the render
goes on."""

import bpy
from bpy.app.handlers import persistent

from ..scene import color_pass, lights, viewport

_LOG_PREFIX = "Shading Lab:"


def _guarded(work, what="update the lights groups"):
    try:
        work()
    except Exception as error:  # a handler must not break the user's render or edit
        print(_LOG_PREFIX, f"could not {what}:", type(error).__name__, error)


@persistent
def on_scene_change(scene, _depsgraph=None):
    """After an edit and before a render: the scene's lights group follows its set of lights."""
    if scene.library is None:
        _guarded(lambda: lights.sync_scene(scene))


@persistent
def on_load_post(_filepath=None, _unused=None):
    _guarded(lights.upgrade_all)
    _guarded(color_pass.upgrade_all, "upgrade the color pass groups")
    _guarded(viewport.adopt_records, "read the 3D views' color pass records")


@persistent
def on_undo_redo(_scene=None, _unused=None):
    """Screens are not part of undo: the 3D views follow the scenes' records again."""
    _guarded(viewport.follow_records, "put the 3D views' color pass settings back")


HANDLERS = (
    (bpy.app.handlers.depsgraph_update_post, on_scene_change),
    (bpy.app.handlers.render_init, on_scene_change),
    (bpy.app.handlers.render_pre, on_scene_change),
    (bpy.app.handlers.load_post, on_load_post),
    (bpy.app.handlers.undo_post, on_undo_redo),
    (bpy.app.handlers.redo_post, on_undo_redo),
)


def register():
    for handler_list, function in HANDLERS:
        if function not in handler_list:
            handler_list.append(function)


def unregister():
    for handler_list, function in reversed(HANDLERS):
        while function in handler_list:
            handler_list.remove(function)
