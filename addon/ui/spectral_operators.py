"""The operators for spectral colours: a light's colour from a spectrum (Light properties) and
a material's colour from a reflectance spectrum (Material properties). Registration and panels
are wired elsewhere: register the classes in CLASSES."""

import os

import bpy

from .. import api
from ..maths import reflectance as reflectance_maths
from ..maths import spectral
from ..maths.colour_science import import_colour
from ..scene import reflectance as reflectance_setup
from . import fitting
from .operators import poll_editable_material, active_material
from .words import operator_fields, report_error, users_words

# colour-science 0.4.7's SDS_ILLUMINANTS keys, sorted (the enum cannot import colour-science
# when the add-on registers; tests check this list against it).
ILLUMINANTS = (
    "A", "B", "C", "D50", "D55", "D60", "D65", "D75", "E",
    "FL1", "FL10", "FL11", "FL12", "FL2", "FL3", "FL3.1", "FL3.10", "FL3.11", "FL3.12", "FL3.13",
    "FL3.14", "FL3.15", "FL3.2", "FL3.3", "FL3.4", "FL3.5", "FL3.6", "FL3.7", "FL3.8", "FL3.9",
    "FL4", "FL5", "FL6", "FL7", "FL8", "FL9", "HP1", "HP2", "HP3", "HP4", "HP5", "ID50", "ID65",
    "ISO 7589 Photoflood", "ISO 7589 Photographic Daylight", "ISO 7589 Sensitometric Daylight",
    "ISO 7589 Sensitometric Photoflood", "ISO 7589 Sensitometric Printer",
    "ISO 7589 Sensitometric Studio Tungsten", "ISO 7589 Studio Tungsten",
    "LED-B1", "LED-B2", "LED-B3", "LED-B4", "LED-B5", "LED-BH1", "LED-RGB1", "LED-V1", "LED-V2",
)
_DESCRIPTIONS = {
    "A": "CIE illuminant A: incandescent (tungsten) light, 2856 K",
    "B": "CIE illuminant B: noon sunlight (obsolete)",
    "C": "CIE illuminant C: average daylight (obsolete)",
    "D50": "CIE illuminant D50: horizon daylight, 5003 K",
    "D65": "CIE illuminant D65: noon daylight, 6504 K (the sRGB white)",
    "E": "Equal-energy illuminant",
    "FL2": "CIE FL2: cool white fluorescent",
    "FL7": "CIE FL7: broadband daylight fluorescent",
    "FL11": "CIE FL11: narrow tri-band fluorescent",
}
ILLUMINANT_ITEMS = [(name, name, _DESCRIPTIONS.get(name, f"Illuminant {name} (colour-science SDS_ILLUMINANTS)"))
                    for name in ILLUMINANTS]
SOURCE_ITEMS = [
    ("ILLUMINANT", "Illuminant", "A CIE (or other) standard illuminant"),
    ("TEMPERATURE", "Temperature", "A blackbody at a temperature in kelvin"),
    ("CSV", "CSV File", "A spectral distribution from a two-column CSV file: wavelength (nm), value"),
]
SCALE_ITEMS = [
    ("MAX", "Max", "Scale the color so that its largest component is 1"),
    ("Y", "Luminance", "Scale the color so that its luminance Y is 1"),
]


TEMPERATURE_NOTE = ("Sets the light's Color from the spectrum. Blender's own Temperature toggle (Light "
                    "properties) multiplies Color, then called Tint, by a blackbody's color, so OK turns "
                    "Temperature off: the light renders this color.")
"""How the dialog relates to Blender's Temperature (4.5, 5.0, 5.2: a Cycles render of a light with
both is Color x temperature_color, channel by channel; Shading Lab's materials do the same)."""
DIALOG_WIDTH = 360
"""The dialog's width in pixels at UI scale 1 (Blender's default is 300)."""
CSV_ALIASES = {"spd_csv": "filepath"}
"""The API keyword the dialog's CSV File field sets."""


def _spectrum(properties) -> dict:
    """The API keywords of the spectrum the dialog's fields choose."""
    return {
        "ILLUMINANT": {"illuminant": properties.illuminant},
        "TEMPERATURE": {"temperature": properties.temperature},
        "CSV": {"spd_csv": bpy.path.abspath(properties.filepath) if properties.filepath else ""},
    }[properties.source]


def preview(properties):
    """(the color the dialog's fields give, None) or (None, why not): the function the operator
    sets the light with, on the fields' current values."""
    try:
        return spectral.light_color(scale=properties.scale, **_spectrum(properties)), None
    except ValueError as error:
        return None, error


def _get_preview(properties):
    return preview(properties)[0] or (0.0, 0.0, 0.0)


def _dialog_row_width(context):
    return (DIALOG_WIDTH - fitting.PANEL_PADDING) * fitting.ui_scale(context)


class _SpectrumDialog:
    """An operator run from a dialog: its source, that source's fields (FIELDS), then AFTER."""

    FIELDS = {}
    AFTER = ()

    def invoke(self, context, _event):
        return context.window_manager.invoke_props_dialog(self, width=DIALOG_WIDTH)

    def draw(self, context):
        layout = self.layout
        layout.use_property_split = True
        for name in ("source", *self.FIELDS[self.source], *self.AFTER):
            layout.prop(self, name)


def _editable_light(obj) -> bool:
    return (obj is not None and obj.type == "LIGHT" and obj.library is None and obj.data is not None
            and obj.data.library is None)


class SHADING_LAB_OT_light_color_from_spectrum(_SpectrumDialog, bpy.types.Operator):
    """Set the active light's color from a spectrum: a standard illuminant, a blackbody
    temperature or a CSV file, as a D65 sRGB display shows that light"""

    bl_idname = "shading_lab.light_color_from_spectrum"
    bl_label = "Light Color from Spectrum"
    bl_options = {"REGISTER", "UNDO"}
    FIELDS = {"ILLUMINANT": ("illuminant",), "TEMPERATURE": ("temperature",), "CSV": ("filepath",)}
    AFTER = ("scale",)

    source: bpy.props.EnumProperty(name="Source", items=SOURCE_ITEMS, default="ILLUMINANT")
    illuminant: bpy.props.EnumProperty(name="Illuminant", items=ILLUMINANT_ITEMS, default="A")
    temperature: bpy.props.FloatProperty(name="Temperature", description="Blackbody temperature in kelvin",
                                         default=6500.0, min=1.0, soft_min=1000.0, soft_max=12000.0,
                                         step=1000, precision=0)
    filepath: bpy.props.StringProperty(name="CSV File", description="Two columns: wavelength (nm), value",
                                       subtype="FILE_PATH")
    scale: bpy.props.EnumProperty(name="Scale", items=SCALE_ITEMS, default="MAX")
    preview: bpy.props.FloatVectorProperty(name="Preview", description="The light color these settings give",
                                           subtype="COLOR", size=3, get=_get_preview, options={"SKIP_SAVE"})

    @classmethod
    def poll(cls, context):
        if not _editable_light(getattr(context, "active_object", None)):
            cls.poll_message_set("The active object must be a light that can be edited (not linked)")
            return False
        return True


    def draw(self, context):
        _SpectrumDialog.draw(self, context)
        layout = self.layout
        _rgb, error = preview(self)
        if error is None:
            layout.prop(self, "preview")
        else:
            fitting.draw_refusal(layout.box(), context, users_words(error, operator_fields(self, CSV_ALIASES)),
                                 width=_dialog_row_width(context))
        fitting.draw_wrapped(layout, context, TEMPERATURE_NOTE, width=_dialog_row_width(context))

    def execute(self, context):
        try:
            rgb = api.light_color_from_spectrum(context.active_object, scale=self.scale, **_spectrum(self))
        except ValueError as error:
            return report_error(self, error, aliases=CSV_ALIASES)
        self.report({"INFO"}, "Light color set to ({:.4f}, {:.4f}, {:.4f})".format(*rgb))
        return {"FINISHED"}


PREFERRED_CHECKER = "ColorChecker N Ohta"  # listed first, so the default (the lecture's data)
TERM_ITEMS = [("DIFFUSE", "Diffuse (kd)", "Set the diffuse coefficient kd"),
              ("SPECULAR", "Specular (ks)", "Set the specular coefficient ks"),
              ("AMBIENT", "Ambient (ka)", "Set the ambient coefficient ka")]
assert [item[0] for item in TERM_ITEMS] == list(reflectance_setup.TERMS)
TERM_LABELS = {name: label for name, label, _description in TERM_ITEMS}
REFLECTANCE_SOURCE_ITEMS = [
    ("DATASET", "ColorChecker", "A patch of a ColorChecker whose reflectances colour-science ships"),
    ("CSV", "CSV File", "A reflectance from a two-column CSV file: wavelength (nm), reflectance (0 to 1)"),
]
_ENUM_ITEMS = {}  # Blender keeps no copy of a dynamic enum's strings: they must outlive the call


def _checker_items(_self, _context):
    if "checkers" not in _ENUM_ITEMS:
        names = sorted(reflectance_maths.colourchecker_names(), key=lambda name: name != PREFERRED_CHECKER)
        _ENUM_ITEMS["checkers"] = [(name, name, f"The patches of colour-science's {name!r}") for name in names]
    return _ENUM_ITEMS["checkers"]


def _patch_items(self, _context):
    key = ("patches", self.checker)
    if key not in _ENUM_ITEMS:
        patches = import_colour().SDS_COLOURCHECKERS[self.checker]
        _ENUM_ITEMS[key] = [(name, name, f"The reflectance of {name!r} ({self.checker})") for name in patches]
    return _ENUM_ITEMS[key]


def _cannot_use(error: ValueError, label: str) -> str:
    """An API error as the UI says it: the thing at fault by its label, then what is wrong."""
    _parameter, _, problem = str(error).partition(": ")
    return f"Cannot use {label}: {problem or error}"


class SHADING_LAB_OT_material_color_from_spectrum(_SpectrumDialog, bpy.types.Operator):
    """Set the material's kd, ks or ka from a reflectance spectrum (a ColorChecker patch or a CSV
    file) lit by an illuminant, so that kd times the light's color is the reflected light's color"""

    bl_idname = "shading_lab.material_color_from_spectrum"
    bl_label = "Color from Spectrum"
    bl_options = {"REGISTER", "UNDO"}
    FIELDS = {"DATASET": ("checker", "patch"), "CSV": ("filepath",)}
    AFTER = ("illuminant", "term")

    source: bpy.props.EnumProperty(name="Reflectance", items=REFLECTANCE_SOURCE_ITEMS, default="DATASET")
    checker: bpy.props.EnumProperty(name="ColorChecker", items=_checker_items)
    patch: bpy.props.EnumProperty(name="Patch", items=_patch_items)
    filepath: bpy.props.StringProperty(name="CSV File", subtype="FILE_PATH",
                                       description="Two columns: wavelength (nm), reflectance (0 to 1)")
    illuminant: bpy.props.EnumProperty(name="Illuminant", items=ILLUMINANT_ITEMS, default="D65")
    term: bpy.props.EnumProperty(name="Set", items=TERM_ITEMS, default="DIFFUSE")

    @classmethod
    def poll(cls, context):
        return poll_editable_material(cls, context, blinn_phong=True)


    def execute(self, context):
        if self.source == "DATASET":
            reflectance = f"{self.checker}{reflectance_maths.DATASET_SEPARATOR}{self.patch}"
            label = f"{self.patch!r}"
        else:
            if not self.filepath:
                self.report({"ERROR"}, "Choose a CSV file")
                return {"CANCELLED"}
            reflectance = bpy.path.abspath(self.filepath)
            label = f"{os.path.basename(reflectance)!r}"
        try:
            exact = api.reflectance_color(reflectance, illuminant=self.illuminant)
            color = api.material_color_from_spectrum(active_material(context), reflectance=reflectance,
                                                     illuminant=self.illuminant, term=self.term)
        except ValueError as error:
            self.report({"ERROR"}, _cannot_use(error, label))
            return {"CANCELLED"}
        message = "{} set to ({:.4f}, {:.4f}, {:.4f}) from {} under {}".format(
            TERM_LABELS[self.term], *color, label, self.illuminant)
        clipped = [channel for channel, value in zip(("red", "green", "blue"), exact) if value < 0]
        if clipped:
            message += f"; {' and '.join(clipped)} clipped to 0 (the reflected light is outside the Rec.709 gamut)"
        self.report({"WARNING"} if clipped else {"INFO"}, message)
        return {"FINISHED"}


def relight_refusal(scene):
    """Why Re-light Under Scene Light cannot run in this scene, in the UI's words, or None."""
    found = reflectance_setup.spectral_lights(scene)
    if not found:
        return "No light of this scene has a color from a spectrum: set one with Light Color from Spectrum"
    try:
        light = reflectance_setup.scene_light_spectrum(scene)
    except ValueError:
        names = ", ".join(f"{obj.name!r} ({reflectance_setup.light_source_label(record)})" for obj, record in found)
        return f"The lights {names} have different spectra: a color from a reflectance is exact under one only"
    records = [record for _material, records in reflectance_setup.spectral_materials(scene)
               for record in records.values()]
    if not records:
        return "No material of this scene has a color from a spectrum"
    if all(reflectance_setup.is_under(record, light) for record in records):
        return f"Every color from a spectrum here is already under the light's spectrum " \
               f"({reflectance_setup.light_source_label(light)})"
    return None


class SHADING_LAB_OT_relight_from_scene_light(bpy.types.Operator):
    """Re-evaluate every color of this scene's materials set from a reflectance spectrum under the spectrum of the scene's lights (set with Light Color from Spectrum), so that kd times the light's color is the reflected light's color again"""  # noqa: E501

    bl_idname = "shading_lab.relight_from_scene_light"
    bl_label = "Re-light Under Scene Light"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        reason = relight_refusal(context.scene) if context.scene is not None else "No scene"
        if reason:
            cls.poll_message_set(reason)
            return False
        return True

    def execute(self, context):
        changed = api.relight_from_scene_light(context.scene)
        light = reflectance_setup.light_source_label(reflectance_setup.scene_light_spectrum(context.scene))
        materials_changed = {material.name for material, _term, _color in changed}
        self.report({"INFO"}, f"Re-lit {len(changed)} color(s) of {len(materials_changed)} material(s) under {light}")
        return {"FINISHED"}


DIALOGS = (SHADING_LAB_OT_light_color_from_spectrum, SHADING_LAB_OT_material_color_from_spectrum)
CLASSES = (*DIALOGS, SHADING_LAB_OT_relight_from_scene_light)
