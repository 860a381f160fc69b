"""Add-on preferences: the defaults of materials and colour passes made from the UI.

The scripting API keeps its own documented defaults; these only seed what the UI's buttons
make (New Blinn-Phong Material, Convert to Blinn-Phong, Add Color Pass).
"""

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, FloatVectorProperty, IntProperty

from ..scene import color_pass
from ..params import color_pass as pass_params
from ..params import material as material_params
from ..params import parameter

ADDON_PACKAGE = __package__.rsplit(".", 2)[0]
"""The extension's package (``bl_ext.<repo>.shading_lab``): the preferences' bl_idname."""

NEW_MATERIALS = tuple(row for row in material_params.MATERIAL if row.preference)
NEW_COLOR_PASSES = tuple(row for row in pass_params.COLOR_PASS if row.preference)
"""The parameters whose defaults the user sets here (the rows addon/params marks ``preference``)."""


def _preference(row, what):
    """The property holding the default of one parameter for new materials / colour passes."""
    description = f"{row.tooltip} (new {what})"
    if row.kind == parameter.CHOICE:
        default = parameter.NONE if row.default is None else row.default
        return EnumProperty(name=row.label, description=description, items=parameter.enum_items(row), default=default)
    if row.kind == parameter.COLOR:
        return FloatVectorProperty(name=row.label, description=description, subtype="COLOR", size=3, min=0.0,
                                   soft_max=1.0, default=row.default)
    if row.kind == parameter.FLAG:
        return BoolProperty(name=row.label, description=description, default=row.default)
    kind = IntProperty if row.kind == parameter.INTEGER else FloatProperty
    return kind(name=row.label, description=description, default=row.default,
                **({"min": row.minimum} if row.minimum is not None else {}) | row.ui_options)


def _annotations():
    annotations = {row.keyword: _preference(row, "materials") for row in NEW_MATERIALS}
    annotations |= {row.keyword: _preference(row, "color passes") for row in NEW_COLOR_PASSES}
    annotations["use_compare"] = BoolProperty(name="Comparison Split", default=False,
                                              description="Show the image without the pass on the left")
    return annotations


class SHADING_LAB_AddonPreferences(bpy.types.AddonPreferences):
    """Defaults for the materials and colour passes the Shading Lab UI makes."""

    bl_idname = ADDON_PACKAGE

    __annotations__ = _annotations()

    def draw(self, _context):
        layout = self.layout
        layout.use_property_split = True
        split = layout.split()
        column = split.column(heading="New Materials")
        for row in NEW_MATERIALS:
            column.prop(self, row.keyword)
        column = split.column(heading="New Color Passes")
        for key in [row.keyword for row in NEW_COLOR_PASSES] + ["use_compare"]:
            column.prop(self, key)

    # -- what the operators use ----------------------------------------------------------------
    def material_keywords(self) -> dict:
        return {row.keyword: tuple(value) if row.kind == parameter.COLOR else value
                for row in NEW_MATERIALS for value in (getattr(self, row.keyword),)}

    def pass_settings(self) -> dict:
        chosen = {row.keyword: getattr(self, row.keyword) for row in NEW_COLOR_PASSES}
        if chosen["deficiency"] == parameter.NONE:
            chosen["deficiency"] = None
        return dict(color_pass.DEFAULTS, **chosen, compare=0.5 if self.use_compare else None)


def get(context):
    """The add-on's preferences, or None when it was registered without being enabled."""
    addon = context.preferences.addons.get(ADDON_PACKAGE)
    return addon.preferences if addon is not None else None


def material_keywords(context) -> dict:
    prefs = get(context)
    return prefs.material_keywords() if prefs is not None else {}


def pass_settings(context) -> dict:
    prefs = get(context)
    return prefs.pass_settings() if prefs is not None else dict(color_pass.DEFAULTS)


CLASSES = (SHADING_LAB_AddonPreferences,)
