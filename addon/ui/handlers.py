"""Application handlers: keep every scene's lights group in sync, upgrade groups from files
made by older releases. Files never need these at render time (drivers do the live work);
they only catch what drivers cannot (see lights.py). A handler never raises: an error is
reported once on the console and the render goes on."""

import bpy
from bpy.app.handlers import persistent

from ..scene import lights

_LOG_PREFIX = "Shading Lab:"


def _guarded(work):
    try:
        work()
    except Exception as error:  # a handler must not break the user's render or edit
        print(_LOG_PREFIX, "could not update the lights groups:", type(error).__name__, error)


@persistent
def on_scene_change(scene, _depsgraph=None):
    """After an edit and before a render: the scene's lights group follows its set of lights."""
    if scene.library is None:
        _guarded(lambda: lights.sync_scene(scene))


@persistent
def on_load_post(_filepath=None, _unused=None):
    _guarded(lights.upgrade_all)


HANDLERS = (
    (bpy.app.handlers.depsgraph_update_post, on_scene_change),
    (bpy.app.handlers.render_init, on_scene_change),
    (bpy.app.handlers.render_pre, on_scene_change),
    (bpy.app.handlers.load_post, on_load_post),
)


def register():
    for handler_list, function in HANDLERS:
        if function not in handler_list:
            handler_list.append(function)


def unregister():
    for handler_list, function in reversed(HANDLERS):
        while function in handler_list:
            handler_list.remove(function)
