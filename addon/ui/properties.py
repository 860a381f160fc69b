"""The colour pass's settings as UI properties (``scene.shading_lab_pass_settings``; not named
``shading_lab_color_pass``, the record's own key: in 4.5 both would be one ID property).

The pass's one source of truth is the JSON record addon/color_pass.py keeps on the scene;
these properties store nothing of their own: each getter reads the active pass's settings,
each setter calls :func:`color_pass.apply` with one setting changed. A setting the pass
refuses (say Viénot's method with tritanopia) is not applied: the setter keeps the old
value, and the panel shows why (setters must not raise). Without an active pass the getters
show the preferences' defaults and the setters do nothing (the panel hides them then).
"""

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, PointerProperty

from ..scene import color_pass, viewport
from . import preferences
from ..params import color_pass as pass_params
from ..params import parameter

LAST_ERROR = {}
"""Scene name -> why the last change from the UI was refused (shown in the panel)."""


def settings(scene) -> dict:
    """The active pass's settings, or the preferences' defaults when there is none."""
    record = color_pass.state(scene)
    if record is not None:
        return dict(color_pass.DEFAULTS, **record["settings"])
    return preferences.pass_settings(bpy.context)


def change(scene, **changes):
    """Apply changed settings to the scene's active pass; False (and the reason kept) if refused."""
    if color_pass.state(scene) is None:
        return False
    new = dict(settings(scene), **changes)
    try:
        color_pass.apply(scene, new)
    except ValueError as error:
        LAST_ERROR[scene.name_full] = str(error)
        print("Shading Lab:", error)
        return False
    LAST_ERROR.pop(scene.name_full, None)
    return True


def _items_index(items, value):
    return next(index for index, item in enumerate(items) if item[0] == value)


def _enum(key, items, *, none_value=None, **keywords):
    def get(self):
        value = settings(self.id_data)[key]
        return _items_index(items, none_value if value is None else value)

    def set_(self, index):
        value = items[index][0]
        change(self.id_data, **{key: None if value == none_value else value})

    return EnumProperty(items=items, get=get, set=set_, **keywords)


def _plain(kind, key, **keywords):
    def get(self):
        return settings(self.id_data)[key]

    def set_(self, value):
        change(self.id_data, **{key: value})

    return kind(get=get, set=set_, **keywords)


def _setting(key):
    """The property of one pass parameter, as addon/params/color_pass.py declares it."""
    row = pass_params.BY_KEYWORD[key]
    if row.kind == parameter.CHOICE:
        return _enum(key, parameter.enum_items(row), none_value=parameter.NONE if row.optional else None,
                     name=row.label, description=row.tooltip)
    kind = {parameter.INTEGER: IntProperty, parameter.FLAG: BoolProperty}.get(row.kind, FloatProperty)
    return _plain(kind, key, name=row.label, description=row.tooltip, **row.ui_options)


_COMPARE = pass_params.BY_KEYWORD["compare"]


def _get_use_compare(self):
    return settings(self.id_data)["compare"] is not None


def _set_use_compare(self, value):
    change(self.id_data, compare=0.5 if value else None)


def _get_compare(self):
    compare = settings(self.id_data)["compare"]
    return 0.5 if compare is None else compare


def _set_compare(self, value):
    if settings(self.id_data)["compare"] is not None:
        change(self.id_data, compare=value)


def _get_show_in_viewport(self):
    return viewport.is_shown(self.id_data)


def _set_show_in_viewport(self, value):
    if color_pass.state(self.id_data) is not None:
        (viewport.show if value else viewport.hide)(self.id_data)


class SHADING_LAB_PG_color_pass(bpy.types.PropertyGroup):
    """The scene's colour pass settings, read from and written to its pass record."""

    encoding: _setting("encoding")
    gamma: _setting("gamma")
    difference_gain: _setting("difference_gain")
    storage_bits: _setting("storage_bits")
    storage_encoding: _setting("storage_encoding")
    deficiency: _setting("deficiency")
    severity: _setting("severity")
    method: _setting("method")
    daltonize: _setting("daltonize")
    split_labels: _setting("split_labels")
    use_compare: BoolProperty(name="Comparison Split", get=_get_use_compare, set=_set_use_compare,
                              description="Show the image without the pass on the left of a split")
    show_in_viewport: BoolProperty(
        name="Show in Viewport", get=_get_show_in_viewport, set=_set_show_in_viewport,
        description="Turn on the viewport compositor of the 3D views, so they show the pass live; "
                    "off (or Remove) puts each view's own setting back")
    compare: FloatProperty(name=_COMPARE.label, description=_COMPARE.tooltip, get=_get_compare, set=_set_compare,
                           **_COMPARE.ui_options)


CLASSES = (SHADING_LAB_PG_color_pass,)


def register():
    bpy.types.Scene.shading_lab_pass_settings = PointerProperty(type=SHADING_LAB_PG_color_pass,
                                                             name="Shading Lab Color Pass")


def unregister():
    del bpy.types.Scene.shading_lab_pass_settings
    LAST_ERROR.clear()
