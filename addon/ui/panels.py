"""Shading Lab's panels: Material tab, Light (Object Data) tab, Render tab and the compositor's
sidebar. Panels only draw: material settings are the Blinn-Phong group node's own input
sockets, light settings the light datablock's custom properties, colour pass settings the
scene's pass record (through addon/properties.py); every change goes through a button."""

import os

import bpy

from ..scene import color_pass, lights, materials
from ..scene import reflectance as reflectance_setup
from ..scene import spectral as spectral_setup
from . import properties, spectrum_previews, words
from .fitting import draw_refusal, field, is_narrow
from ..maths import checks, daltonize
from ..params import material as material_params
from .operators import (SHADING_LAB_MT_material_presets, SHADING_LAB_OT_color_pass_add,
                        SHADING_LAB_OT_color_pass_remove, SHADING_LAB_OT_light_classic_settings,
                        SHADING_LAB_OT_light_select, SHADING_LAB_OT_material_convert, SHADING_LAB_OT_material_new,
                        SHADING_LAB_OT_material_new_from,
                        SHADING_LAB_OT_material_preset_add, SHADING_LAB_OT_material_restore, active_material)
from .spectral_operators import (TERM_LABELS, SHADING_LAB_OT_light_color_from_spectrum,
                                 SHADING_LAB_OT_material_color_from_spectrum, SHADING_LAB_OT_relight_from_scene_light)
from ...node_groups import blinn_phong as bp_spec

COEFFICIENTS = tuple(row for row in material_params.MATERIAL if row.draw in ("color", "slider"))
TERMS = material_params.BY_KEYWORD["terms"]
SWITCHES = tuple(row for row in material_params.MATERIAL if row.draw == "either_or")
FLAGS = tuple(row for row in material_params.MATERIAL if row.draw == "option")
"""The rows of addon/params/material.py each subpanel draws (with their labels)."""
CLASSIC_LABELS = {
    "intensity": "Intensity (I)",
    "constant": "Constant (k0)",
    "linear": "Linear (k1, 1/m)",
    "quadratic": "Quadratic (k2, 1/m²)",
}
TOP_OF_TAB = {"HIDE_HEADER"}
"""bl_options of the panels shown near the top of their tab: Blender places a header-less
panel with the tab's other header-less ones (the slot list, the render engine), before every
panel with a header (bl_order cannot: it is >= 0 and Blender's own panels are 0). Such a panel
draws its own title; its subpanels keep their headers."""
LIGHT_SWATCH_UNITS = 1.5
"""The width of a light's color swatch in the Lights list (in UI units)."""
LIGHT_ICONS = {"POINT": "LIGHT_POINT", "SUN": "LIGHT_SUN", "SPOT": "LIGHT_SPOT", "AREA": "LIGHT_AREA"}


def blinn_phong_node(context):
    material = active_material(context)
    return materials.group_node(material) if material is not None else None


def _socket(layout, node, name, text, *, narrow=False, **keywords):
    field(layout, node.inputs[name], "default_value", narrow=narrow, text=text, **keywords)


def _either_or(layout, socket, heading, off_text, on_text):
    """A boolean socket drawn as two exclusive buttons (like an enum)."""
    row = layout.row(heading=heading, align=True)
    row.prop(socket, "default_value", text=off_text, toggle=True, invert_checkbox=True)
    row.prop(socket, "default_value", text=on_text, toggle=True)


def draw_classic_light(layout, light_data, *, compact=False):
    """The classic intensity and attenuation of a light datablock (or the button that adds them)."""
    keys = bp_spec.CLASSIC_KEYS
    if any(prop not in light_data for prop in keys.values()):
        layout.operator(SHADING_LAB_OT_light_classic_settings.bl_idname, text="Add Classic Settings", icon="ADD")
        return
    if compact:
        row = layout.row(align=True)
        row.prop(light_data, f'["{keys["intensity"]}"]', text="I")
        if light_data.type != "SUN":
            for key, text in (("constant", "k0"), ("linear", "k1"), ("quadratic", "k2")):
                row.prop(light_data, f'["{keys[key]}"]', text=text)
    else:
        layout.prop(light_data, f'["{keys["intensity"]}"]', text=CLASSIC_LABELS["intensity"])
        column = layout.column(align=True)
        column.active = light_data.type != "SUN"
        for key in ("constant", "linear", "quadratic"):
            column.prop(light_data, f'["{keys[key]}"]', text=CLASSIC_LABELS[key])
    if light_data.type == "SUN":
        if not compact:
            layout.label(text="A sun is not attenuated", icon="INFO")
    elif not _attenuates(light_data):
        layout.label(text="Constant, Linear and Quadratic are all 0: set one above 0", icon="ERROR")


def _attenuates(light_data) -> bool:
    keys = bp_spec.CLASSIC_KEYS
    try:
        checks.attenuation(**{key: light_data[keys[key]] for key in ("constant", "linear", "quadratic")})
    except ValueError:
        return False
    return True


# -- Material tab -------------------------------------------------------------------------------
class SHADING_LAB_PT_material(bpy.types.Panel):
    """Shading Lab's classic Blinn-Phong material"""

    bl_label = "Shading Lab"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "material"
    bl_options = TOP_OF_TAB

    @classmethod
    def poll(cls, context):
        return context.object is not None or active_material(context) is not None

    def draw(self, context):
        layout = self.layout
        layout.label(text="Shading Lab", icon="SHADING_RENDERED")
        material = active_material(context)
        node = materials.group_node(material) if material is not None else None
        if node is None:
            column = layout.column()
            column.operator(SHADING_LAB_OT_material_new.bl_idname, icon="ADD")
            if material is not None:
                column.operator(SHADING_LAB_OT_material_new_from.bl_idname, text=f"New from {material.name}",
                                icon="DUPLICATE")
                column.operator(SHADING_LAB_OT_material_convert.bl_idname, icon="SHADING_RENDERED")
                column.label(text="Convert keeps the material's nodes: Switch Back restores them", icon="INFO")
            return
        row = layout.row(align=True)
        row.menu(SHADING_LAB_MT_material_presets.__name__, text=SHADING_LAB_MT_material_presets.bl_label,
                 icon="PRESET")
        row.operator(SHADING_LAB_OT_material_preset_add.bl_idname, text="", icon="ADD")
        row.operator(SHADING_LAB_OT_material_preset_add.bl_idname, text="", icon="REMOVE").remove_active = True
        if materials.is_converted(material):
            layout.operator(SHADING_LAB_OT_material_restore.bl_idname, icon="LOOP_BACK")
        layout.label(text="L = ka Ia + Σ kd I max(0, n·l) + ks I max(0, n·h)^p")


class _MaterialSubpanel:
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "material"
    bl_parent_id = SHADING_LAB_PT_material.__name__

    @classmethod
    def poll(cls, context):
        return blinn_phong_node(context) is not None


class SHADING_LAB_PT_material_coefficients(_MaterialSubpanel, bpy.types.Panel):
    """The material's coefficients ka, Ia, kd, ks and exponent p"""

    bl_label = "Coefficients"

    def draw(self, context):
        draw_coefficients(self.layout, blinn_phong_node(context), context)


def draw_coefficients(layout, node, context):
    """The Blinn-Phong node's coefficients (the Material tab and the 3D view's sidebar)."""
    narrow = is_narrow(context, [row.label for row in COEFFICIENTS])
    layout.use_property_split = not narrow
    column = layout.column(align=narrow)
    for row in COEFFICIENTS:
        _socket(column, node, row.socket, row.label, narrow=narrow, slider=row.draw == "slider")


class SHADING_LAB_PT_material_spectrum(_MaterialSubpanel, bpy.types.Panel):
    """Colors from reflectance spectra: the button, and for each coefficient set from a spectrum
    its color and the reflectance curve"""

    bl_label = "Color from Spectrum"

    def draw(self, context):
        layout = self.layout
        layout.operator(SHADING_LAB_OT_material_color_from_spectrum.bl_idname, icon="COLOR")
        layout.operator(SHADING_LAB_OT_relight_from_scene_light.bl_idname, icon="LIGHT")
        material = active_material(context)
        node = blinn_phong_node(context)
        records = spectral_setup.remembered(material) or {}
        for term, record in records.items():
            box = layout.box()
            reflectance, illuminant = record["reflectance"], record["illuminant"]
            source = reflectance["source"] if reflectance["source"] is not None else "a spectrum"
            lit = illuminant["source"] if illuminant["source"] is not None else "a spectrum"
            box.label(text=f"{TERM_LABELS[term]}: {os.path.basename(str(source))} under {lit}")
            keyword = reflectance_setup.TERMS[term]
            socket = material_params.BY_KEYWORD[keyword].socket
            color = tuple(node.inputs[socket].default_value)[:3]
            row = box.row()
            row.template_icon(icon_value=spectrum_previews.icon_id(
                f"{material.name_full}/{term}", reflectance["wavelengths"], reflectance["values"], color), scale=6.0)
            _socket(row.column(), node, socket, "")


class SHADING_LAB_PT_material_terms(_MaterialSubpanel, bpy.types.Panel):
    """Which terms of the model are shown"""

    bl_label = "Terms"

    def draw(self, context):
        node = blinn_phong_node(context)
        row = self.layout.row(align=True)
        for item in TERMS.items:
            _socket(row, node, item.socket, item.label, toggle=True)


class SHADING_LAB_PT_material_options(_MaterialSubpanel, bpy.types.Panel):
    """The model's switches: specular model, light units, gating, normalization and more"""

    bl_label = "Options"

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        node = blinn_phong_node(context)
        for row in SWITCHES:
            off, on = row.off_on
            _either_or(layout, node.inputs[row.socket], row.label, off.label, on.label)
        column = layout.column(heading="Options")
        for row in FLAGS:
            _socket(column, node, row.socket, row.label)


class SHADING_LAB_PT_material_lights(_MaterialSubpanel, bpy.types.Panel):
    """The lights that shade the material: every light the scene renders"""

    bl_label = "Lights"

    def draw(self, context):
        layout = self.layout
        found = lights.rendered_lights(context.scene)
        if not found:
            layout.label(text="No lights: the material shows its ambient term only", icon="INFO")
            return
        physical = blinn_phong_node(context).inputs[material_params.BY_KEYWORD["units"].socket].default_value
        if physical:
            layout.label(text="Physical units: the lights' Power (W) is used", icon="INFO")
        for obj in found:
            column = layout.column(align=True)
            row = column.row()
            row.alignment = "LEFT"  # the swatch and the name at their own width, from the left
            swatch = row.row()
            swatch.ui_units_x = LIGHT_SWATCH_UNITS
            swatch.prop(obj.data, "color", text="")
            row.operator(SHADING_LAB_OT_light_select.bl_idname, text=obj.name,
                         icon=LIGHT_ICONS.get(obj.data.type, "LIGHT"), emboss=False).name = obj.name
            if physical:
                column.prop(obj.data, "energy", text="Power")
            else:
                draw_classic_light(column, obj.data, compact=True)


# -- Light tab ----------------------------------------------------------------------------------
class SHADING_LAB_PT_light(bpy.types.Panel):
    """The classic intensity and attenuation Shading Lab's materials use for this light"""

    bl_label = "Shading Lab"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "data"

    @classmethod
    def poll(cls, context):
        return getattr(context, "light", None) is not None

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        draw_classic_light(layout, context.light)
        layout.label(text="Attenuation 1 / (k0 + k1 d + k2 d²), d in m")
        layout.operator(SHADING_LAB_OT_light_color_from_spectrum.bl_idname, icon="LIGHT")


# -- Render tab and the compositor's sidebar ------------------------------------------------------
STORAGE_BITS_TEXT = "Storage Bits (0: Off)"
PASS_FIELDS = ("show_in_viewport", "encoding", "gamma", "difference_gain", "storage_bits", "storage_encoding",
               "deficiency", "severity", "method", "daltonize", "use_compare", "compare", "split_labels")
"""The settings the pass's panels draw (their labels decide whether a split fits)."""


def _pass_labels(settings):
    names = {name: settings.bl_rna.properties[name].name for name in PASS_FIELDS}
    return [STORAGE_BITS_TEXT if name == "storage_bits" else label for name, label in names.items()]


def draw_color_pass(layout, scene, context):
    record = color_pass.state(scene)
    if record is None:
        layout.operator(SHADING_LAB_OT_color_pass_add.bl_idname, icon="ADD")
        layout.label(text="Settings from the add-on preferences", icon="INFO")
        return
    settings = scene.shading_lab_pass_settings
    narrow = is_narrow(context, _pass_labels(settings))
    layout.use_property_split = not narrow
    layout.use_property_decorate = False
    column = layout.column()

    def prop(where, name, **keywords):
        field(where, settings, name, narrow=narrow, **keywords)

    prop(column, "show_in_viewport")
    prop(column, "encoding")
    sub = column.column()
    sub.active = settings.encoding in ("GAMMA", "DIFFERENCE")
    prop(sub, "gamma")
    if settings.encoding == "DIFFERENCE":
        prop(column, "difference_gain")
    column.separator()
    prop(column, "storage_bits", text=STORAGE_BITS_TEXT)
    sub = column.column()
    sub.active = settings.storage_bits > 0
    prop(sub, "storage_encoding")
    column.separator()
    prop(column, "deficiency")
    sub = column.column()
    sub.active = settings.deficiency != "NONE"
    prop(sub, "severity", slider=True)
    prop(sub, "method")
    sub = column.column()
    sub.active = settings.deficiency in daltonize.DALTONIZE_DEFICIENCIES
    prop(sub, "daltonize")
    column.separator()
    prop(column, "use_compare")
    sub = column.column()
    sub.active = settings.use_compare
    prop(sub, "compare", slider=True)
    prop(sub, "split_labels")
    error = properties.LAST_ERROR.get(scene.name_full)
    if error:
        draw_refusal(layout.box(), context, f"Not applied: {words.users_words(error)}")
    layout.operator(SHADING_LAB_OT_color_pass_remove.bl_idname, icon="X")


class SHADING_LAB_PT_color_pass(bpy.types.Panel):
    """Shading Lab's colour pass: encodings, storage, colour-vision deficiencies, comparison"""

    bl_label = "Color Pass"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"
    bl_options = TOP_OF_TAB

    @classmethod
    def poll(cls, context):
        return context.scene is not None

    def draw(self, context):
        self.layout.label(text="Shading Lab Color Pass", icon="SHADING_RENDERED")
        draw_color_pass(self.layout, context.scene, context)


class SHADING_LAB_PT_color_pass_compositor(bpy.types.Panel):
    """Shading Lab's colour pass, in the compositor's sidebar"""

    bl_label = "Color Pass"
    bl_space_type = "NODE_EDITOR"
    bl_region_type = "UI"
    bl_category = "Shading Lab"

    @classmethod
    def poll(cls, context):
        space = context.space_data
        return space is not None and space.type == "NODE_EDITOR" and space.tree_type == "CompositorNodeTree" \
            and context.scene is not None

    def draw(self, context):
        draw_color_pass(self.layout, context.scene, context)


CLASSES = (
    SHADING_LAB_PT_material,
    SHADING_LAB_PT_material_coefficients,
    SHADING_LAB_PT_material_spectrum,
    SHADING_LAB_PT_material_terms,
    SHADING_LAB_PT_material_options,
    SHADING_LAB_PT_material_lights,
    SHADING_LAB_PT_light,
    SHADING_LAB_PT_color_pass,
    SHADING_LAB_PT_color_pass_compositor,
)
