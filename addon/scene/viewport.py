"""The colour pass live in the 3D views: turning on their viewport compositor and putting each
view's own setting back exactly.

A 3D view runs the scene's compositor (and so the pass) only when its shading's
``use_compositor`` says so. "Show in Viewport" sets it to 'ALWAYS' in every 3D view of the
file's screens (every workspace, shown or not), except screens shown by a window of another
scene (their views show that scene). A view is known by its screen's name and its area's
index in that screen (a SpaceView3D is no datablock and has no name); the views changed and
their own settings are recorded on the scene (a JSON string property), so the record is saved
with the file, and undo puts it back with the scene. Screens are not part of undo, so after an
undo or redo :func:`follow_records` makes the views follow the records again.

Two scenes (a window showing one, then the other) can both show their pass in the same
views. The rule: a view's own setting is recorded once, by whichever scene's pass turns the
view on first; a scene that shows its pass in a view another scene's pass already holds
records that scene's original, not the 'ALWAYS' it finds; and the original is put back only
when the last scene's pass that holds the view lets it go (Remove, or Show in Viewport off),
so removing one scene's pass never switches the views off under another's.

Putting back: each recorded view that still exists and still shows 'ALWAYS' gets its own
setting back; a view the user has set otherwise since is the user's choice and is left; a
view that no longer exists has nothing to put back. Views made after the pass was shown (a
new workspace, a split area) are not changed: while the pass is active their header says that
they do not show it, with a button that turns it on for that view (and records it).
"""

import json

import bpy

from . import color_pass

VIEW_KEY = "shading_lab_viewport"
"""On the scene: JSON list of the views the pass turned on, with their own settings."""
SHOWN = "ALWAYS"
"""The viewport compositor setting that shows the pass in any view (camera view or not)."""

_APPLIED = {}
"""(screen name, area index) -> own setting: the views this session has changed, as the
scenes' records said when last followed (undo rolls the records back, not the screens)."""


def records(scene) -> list:
    """The scene's recorded views: [{"screen", "area", "original"}] (empty if none)."""
    text = scene.get(VIEW_KEY)
    return json.loads(text) if text else []


def _write(scene, views):
    if views:
        scene[VIEW_KEY] = json.dumps(views)
    elif VIEW_KEY in scene:
        del scene[VIEW_KEY]


def view_space(area):
    """The area's 3D view space (also while the area shows another editor), or None."""
    return next((space for space in area.spaces if space.type == "VIEW_3D"), None)


def _other_scenes_screens(scene):
    return {window.screen.name for window in bpy.context.window_manager.windows
            if window.scene != scene and window.screen is not None}


def views(scene):
    """(screen name, area index, SpaceView3D) of every 3D view that shows the scene."""
    skipped = _other_scenes_screens(scene)
    for screen in bpy.data.screens:
        if screen.name in skipped:
            continue
        for index, area in enumerate(screen.areas):
            space = view_space(area)
            if space is not None:
                yield screen.name, index, space


def _find(screen_name, area_index):
    screen = bpy.data.screens.get(screen_name)
    if screen is None or area_index >= len(screen.areas):
        return None
    return view_space(screen.areas[area_index])


def is_shown(scene) -> bool:
    """Whether the pass is shown in the scene's 3D views (some view recorded)."""
    return bool(records(scene))


def _held_by_others(scene) -> dict:
    """{(screen name, area index): the view's own setting} of the views other scenes' passes hold."""
    return {(view["screen"], view["area"]): view["original"]
            for other in bpy.data.scenes if other != scene for view in records(other)}


def show(scene, only=None):
    """Turn the viewport compositor on in every 3D view of the scene (or only in the view
    ``only`` = (screen name, area index)), recording each view's own setting once (the one
    another scene's pass recorded, if it holds the view already)."""
    recorded = records(scene)
    known = {(view["screen"], view["area"]) for view in recorded}
    held = _held_by_others(scene)
    for screen_name, index, space in views(scene):
        key = (screen_name, index)
        if key in known or (only is not None and only != key):
            continue
        recorded.append({"screen": screen_name, "area": index,
                         "original": held.get(key, space.shading.use_compositor)})
        space.shading.use_compositor = SHOWN
        _APPLIED[key] = recorded[-1]["original"]
    _write(scene, recorded)


def _put_back(screen_name, area_index, original):
    space = _find(screen_name, area_index)
    if space is not None and space.shading.use_compositor == SHOWN:
        space.shading.use_compositor = original


def hide(scene):
    """Let go of the scene's recorded views and forget them: each view no other scene's pass
    holds gets its own setting back (see the module's note)."""
    held = _held_by_others(scene)
    for view in records(scene):
        key = (view["screen"], view["area"])
        if key not in held:
            _put_back(*key, view["original"])
            _APPLIED.pop(key, None)
    _write(scene, [])


def remove_pass(scene):
    """Remove the colour pass and put every 3D view it was shown in back."""
    hide(scene)
    color_pass.remove(scene)


def follow_records():
    """Make the views follow the scenes' records after an undo or redo: views changed by this
    session but no longer recorded get their setting back, newly recorded ones are shown."""
    wanted = {(view["screen"], view["area"]): view["original"]
              for scene in bpy.data.scenes for view in records(scene)}
    for key, original in list(_APPLIED.items()):
        if key not in wanted:
            _put_back(*key, original)
    for key in wanted:
        if key not in _APPLIED:
            space = _find(*key)
            if space is not None:
                space.shading.use_compositor = SHOWN
    _APPLIED.clear()
    _APPLIED.update(wanted)


def adopt_records():
    """After a file is loaded: its views are as its records say; remember them as applied."""
    _APPLIED.clear()
    _APPLIED.update({(view["screen"], view["area"]): view["original"]
                     for scene in bpy.data.scenes for view in records(scene)})


def shows_compositor(space, region_3d=None) -> bool:
    """Whether this 3D view runs the scene's compositor now ('CAMERA': in camera view only)."""
    setting = space.shading.use_compositor
    if setting == "CAMERA":
        region_3d = region_3d or space.region_3d
        return region_3d is not None and region_3d.view_perspective == "CAMERA"
    return setting == SHOWN


def hidden_reason(scene, space, region_3d=None):
    """Why this 3D view does not show the scene's active colour pass, or None."""
    if color_pass.state(scene) is None or shows_compositor(space, region_3d):
        return None
    if space.shading.use_compositor == "CAMERA":
        return "Color pass not shown: viewport compositor is on in camera view only"
    return "Color pass not shown: viewport compositor off"


def area_key(screen, area):
    """(screen name, area index) of an area, as the records name views."""
    return screen.name, list(screen.areas).index(area)
