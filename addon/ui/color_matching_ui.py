"""The colour matching experiment in the 3D view's sidebar (tab Shading Lab, panel Color
Matching): the command that adds the experiment's scene, and in that scene the test wavelength,
the three primaries' sliders and Match (addon/scene/color_matching.py keeps the record these
properties read and write; they store nothing of their own)."""

import bpy
from bpy.props import FloatProperty, PointerProperty

from .. import api
from ..maths.chromaticity import CIE_RGB_PRIMARY_WAVELENGTHS
from ..scene import color_matching
from . import fitting
from .operators import is_linked, poll_editable_scene
from .lecture_ui import poll_adding_scenes
from .viewport_ui import _SidebarPanel

WAVELENGTH = dict(name="Test Wavelength", description="The test light: unit power at this wavelength (nm)",
                  min=360.0, max=830.0, soft_min=380.0, soft_max=780.0, step=100, precision=1, subtype="NONE")
WEIGHT_RANGE = dict(soft_min=-0.2, soft_max=0.4, step=0.1, precision=4)
"""The sliders' range: a wavelength's weights lie in -0.1 ... 0.35 (the CIE 1931 RGB functions)."""
PRIMARY_LABELS = tuple(f"{name} ({wavelength:g} nm)" for name, wavelength
                       in zip(color_matching.PRIMARY_NAMES, CIE_RGB_PRIMARY_WAVELENGTHS))


def _experiment(properties):
    scene = properties.id_data
    return scene if color_matching.is_experiment(scene) and not is_linked(scene) else None


def _get_wavelength(self):
    scene = _experiment(self)
    test = color_matching.record(scene)["test"] if scene else {}
    return test.get("wavelength", 550.0)


def _set_wavelength(self, value):
    scene = _experiment(self)
    if scene is not None:
        api.update_color_matching(scene, test=value)


def _weight(index, label):
    def get(self):
        scene = _experiment(self)
        return color_matching.record(scene)["weights"][index] if scene else 0.0

    def set_(self, value):
        scene = _experiment(self)
        if scene is not None:
            weights = color_matching.record(scene)["weights"]
            weights[index] = value
            api.update_color_matching(scene, weights=weights)

    return FloatProperty(name=label, get=get, set=set_, **WEIGHT_RANGE,
                         description=f"The amount of the {label} primary: on the mix half if positive, added "
                                     "to the test half if negative")


class SHADING_LAB_PG_color_matching(bpy.types.PropertyGroup):
    """The experiment's test wavelength and weights, read from and written to its record."""

    wavelength: FloatProperty(get=_get_wavelength, set=_set_wavelength, **WAVELENGTH)
    red: _weight(0, PRIMARY_LABELS[0])
    green: _weight(1, PRIMARY_LABELS[1])
    blue: _weight(2, PRIMARY_LABELS[2])


class SHADING_LAB_OT_color_matching_experiment(bpy.types.Operator):
    """Add a scene with the color matching experiment and open it: a disc whose left half is a test light (a wavelength) and whose right half mixes the CIE 1931 primaries 700, 546.1 and 435.8 nm at weights you move"""  # noqa: E501

    bl_idname = "shading_lab.color_matching_experiment"
    bl_label = "Color Matching Experiment"
    bl_options = {"REGISTER", "UNDO"}

    wavelength: FloatProperty(default=550.0, **WAVELENGTH)

    @classmethod
    def poll(cls, context):
        return poll_adding_scenes(cls, context, "the scene")

    def execute(self, context):
        scene = api.color_matching_experiment(self.wavelength)
        context.window.scene = scene
        self.report({"INFO"}, f"Added the scene {scene.name!r}: move the sliders or press Match")
        return {"FINISHED"}


class SHADING_LAB_OT_color_match(bpy.types.Operator):
    """Set the three weights that match the test light, solved from the CIE 1931 color matching functions; a negative weight adds that primary to the test half"""  # noqa: E501

    bl_idname = "shading_lab.color_match"
    bl_label = "Match"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        if not poll_editable_scene(cls, context):
            return False
        scene = context.scene
        if not color_matching.is_experiment(scene):
            cls.poll_message_set("This scene is not a color matching experiment: add one with Color Matching "
                                 "Experiment")
            return False
        if color_matching.is_matched(scene):
            cls.poll_message_set("The halves already match")
            return False
        return True

    def execute(self, context):
        weights = api.match_colors(context.scene)
        message = "Matched: " + ", ".join(f"{label} {w:.4g}" for label, w in zip(PRIMARY_LABELS, weights))
        added = [name for name, w in zip(color_matching.PRIMARY_NAMES, weights) if w < 0]
        if added:
            message += f"; {' and '.join(added)} added to the test half (negative)"
        self.report({"INFO"}, message)
        return {"FINISHED"}


class SHADING_LAB_PT_view3d_color_matching(_SidebarPanel, bpy.types.Panel):
    """The color matching experiment, in the 3D view's sidebar"""

    bl_label = "Color Matching"

    @classmethod
    def poll(cls, context):
        return context.scene is not None

    def draw(self, context):
        layout = self.layout
        scene = context.scene
        if not color_matching.is_experiment(scene):
            layout.operator(SHADING_LAB_OT_color_matching_experiment.bl_idname, icon="SCENE_DATA")
            return
        record = color_matching.record(scene)
        settings = scene.shading_lab_matching_settings
        column = layout.column()
        column.enabled = not is_linked(scene)
        if "wavelength" not in record["test"]:
            fitting.draw_wrapped(column, context, "The test light is a spectrum (set by a script); a wavelength "
                                                  "here replaces it")
        column.prop(settings, "wavelength")
        sliders = column.column(align=True)
        for name in ("red", "green", "blue"):
            sliders.prop(settings, name, slider=True)
        column.operator(SHADING_LAB_OT_color_match.bl_idname, icon="CHECKMARK")
        test, mix = color_matching.side_labels(record)
        box = layout.box()
        fitting.draw_wrapped(box, context, f"Left: {' + '.join(test)}")
        fitting.draw_wrapped(box, context, f"Right: {' + '.join(mix)}")


CLASSES = (SHADING_LAB_PG_color_matching, SHADING_LAB_OT_color_matching_experiment, SHADING_LAB_OT_color_match,
           SHADING_LAB_PT_view3d_color_matching)


def register():
    bpy.types.Scene.shading_lab_matching_settings = PointerProperty(type=SHADING_LAB_PG_color_matching,
                                                                    name="Shading Lab Color Matching")


def unregister():
    del bpy.types.Scene.shading_lab_matching_settings
