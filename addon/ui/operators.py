"""Shading Lab's operators: one class per job. Each docstring is the button's tooltip; each
poll says (with poll_message_set) why a button is greyed out; bad input ends in a report,
never a traceback. Operators that change data are REGISTER + UNDO, so Ctrl+Z puts back the
state from before them."""

import os

import bpy
from bl_operators.presets import AddPresetBase
from bpy.props import FloatProperty, StringProperty

from ..scene import color_pass, lights, materials, viewport
from . import preferences
from .words import report_error
from ..maths import checks
from ..params import material as material_params
from ...node_groups import blinn_phong as bp_spec

PRESET_SUBDIR = os.path.join("shading_lab", "material")
PRESETS_ROOT = os.path.dirname(os.path.abspath(__file__))
"""Holds presets/shading_lab/material/*.py (registered with bpy.utils.register_preset_path)."""
PRESET_DEFINES = [
    "material = getattr(bpy.context, 'material', None) or bpy.context.object.active_material",
    "node = next(n for n in material.node_tree.nodes if n.bl_idname == 'ShaderNodeGroup' and n.node_tree"
    " and n.node_tree.get('shading_lab_group') == 'blinn_phong')",
]
_PARAMETER_OF_SOCKET = material_params.by_socket()
PRESET_SOCKETS = tuple(socket.name for socket in bp_spec.MATERIAL_INPUTS if socket.name in _PARAMETER_OF_SOCKET
                       and not _PARAMETER_OF_SOCKET[socket.name].preset_exclusion)
"""What a preset stores: the group inputs of the parameters presets keep, in the group's order."""


# -- what the polls need ------------------------------------------------------------------------
def active_material(context):
    """The material the Properties editor shows (pinned or the active object's)."""
    material = getattr(context, "material", None)
    if material is None and context.object is not None:
        material = context.object.active_material
    return material


def is_linked(datablock) -> bool:
    return datablock is not None and datablock.library is not None


def _poll_object_with_materials(cls, context):
    obj = context.object
    if obj is None:
        cls.poll_message_set("No active object")
        return False
    if is_linked(obj) or is_linked(getattr(obj, "data", None)):
        cls.poll_message_set(f"Object {obj.name!r} or its data is linked from a library")
        return False
    if not hasattr(obj.data, "materials"):
        cls.poll_message_set(f"Object {obj.name!r} ({obj.type.title()}) cannot have materials")
        return False
    return True


def _preference_values(context) -> dict:
    """{group input: value} of the preferences' material defaults (ValueError if one is not valid)."""
    try:
        return material_params.socket_values(**preferences.material_keywords(context))
    except ValueError as error:
        raise ValueError(f"The add-on preferences are not valid: {error}") from None


def _convert(operator, material, context, done):
    """Convert material (the preferences fill what it does not have); report done and what was
    not carried (a warning then)."""
    not_carried = []
    materials.convert(material, context.scene, {}, fallback=_preference_values(context), report=not_carried)
    carried = f"; not carried: {', '.join(not_carried)}" if not_carried else ""
    operator.report({"WARNING"} if not_carried else {"INFO"}, done + carried)


def poll_editable_material(cls, context, *, converted=None, blinn_phong=None):
    material = active_material(context)
    if material is None:
        cls.poll_message_set("No active material")
        return False
    if is_linked(material):
        cls.poll_message_set(f"Material {material.name!r} is linked from a library: make it local first")
        return False
    if blinn_phong is not None and (materials.group_node(material) is not None) != blinn_phong:
        cls.poll_message_set(f"Material {material.name!r} is already Blinn-Phong" if not blinn_phong
                             else f"Material {material.name!r} has no Shading Lab Blinn-Phong node")
        return False
    if converted is not None and materials.is_converted(material) != converted:
        cls.poll_message_set(f"Material {material.name!r} was not converted: it has no original to switch back to")
        return False
    return True


# -- materials ----------------------------------------------------------------------------------
class SHADING_LAB_OT_material_new(bpy.types.Operator):
    """Add a new Blinn-Phong material to the active object (in its active slot, or a new slot)"""

    bl_idname = "shading_lab.material_new"
    bl_label = "New Blinn-Phong Material"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return _poll_object_with_materials(cls, context)

    def execute(self, context):
        obj = context.object
        try:
            values = _preference_values(context)
        except ValueError as error:
            return report_error(self, error)
        material = materials.new_material("Blinn-Phong", context.scene, values)
        if obj.material_slots and obj.active_material_index < len(obj.material_slots):
            obj.material_slots[obj.active_material_index].material = material
        else:
            obj.data.materials.append(material)
            obj.active_material_index = len(obj.material_slots) - 1
        self.report({"INFO"}, f"Added material {material.name!r}")
        return {"FINISHED"}


class SHADING_LAB_OT_material_convert(bpy.types.Operator):
    """Make the active material Blinn-Phong, carrying its colors, textures, normal map, roughness and emission over. Its own nodes are kept, in a frame labelled "Original (Shading Lab)", and Switch Back restores them"""  # noqa: E501

    bl_idname = "shading_lab.material_convert"
    bl_label = "Convert to Blinn-Phong"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return poll_editable_material(cls, context, blinn_phong=False)

    def execute(self, context):
        try:
            material = active_material(context)
            _convert(self, material, context, f"Converted {material.name!r}; its original nodes are in the frame "
                                              f"{materials.FRAME_LABEL!r}")
        except ValueError as error:
            return report_error(self, error)
        return {"FINISHED"}


class SHADING_LAB_OT_material_new_from(bpy.types.Operator):
    """Make a Blinn-Phong copy of the material in the active slot, carrying its colors, textures, normal map, roughness and emission over as Convert does, and put the copy in the slot; the original material is not changed"""  # noqa: E501

    bl_idname = "shading_lab.material_new_from"
    bl_label = "New Blinn-Phong from Material"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        if not _poll_object_with_materials(cls, context):
            return False
        obj = context.object
        material = obj.active_material
        if material is None:
            cls.poll_message_set(f"Object {obj.name!r} has no material in its active slot")
            return False
        if materials.group_node(material) is not None:
            cls.poll_message_set(f"Material {material.name!r} is already Blinn-Phong")
            return False
        return True

    def execute(self, context):
        obj = context.object
        original = obj.active_material
        copy = original.copy()
        copy.name = f"{original.name} Blinn-Phong"
        try:
            _convert(self, copy, context, f"Added material {copy.name!r}, a Blinn-Phong copy of {original.name!r} "
                                          "(which is not changed)")
        except ValueError as error:
            bpy.data.materials.remove(copy)
            return report_error(self, error)
        obj.active_material = copy
        return {"FINISHED"}


class SHADING_LAB_OT_material_restore(bpy.types.Operator):
    """Switch the active material back to the surface it had before it was converted, exactly (the Blinn-Phong nodes are removed)"""  # noqa: E501

    bl_idname = "shading_lab.material_restore"
    bl_label = "Switch Back to Original"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return poll_editable_material(cls, context, converted=True)

    def execute(self, context):
        material = active_material(context)
        try:
            materials.restore(material)
        except ValueError as error:
            return report_error(self, error)
        self.report({"INFO"}, f"Restored the original surface of {material.name!r}")
        return {"FINISHED"}


class SHADING_LAB_OT_material_preset_apply(bpy.types.Operator):
    """Apply a Shading Lab material preset to the active Blinn-Phong material"""

    bl_idname = "shading_lab.material_preset_apply"
    bl_label = "Apply Material Preset"
    bl_options = {"REGISTER", "UNDO", "INTERNAL"}

    filepath: StringProperty(subtype="FILE_PATH", options={"SKIP_SAVE"})
    menu_idname: StringProperty(options={"SKIP_SAVE", "HIDDEN"})

    @classmethod
    def poll(cls, context):
        return poll_editable_material(cls, context, blinn_phong=True)

    def execute(self, context):
        name = bpy.path.display_name(os.path.basename(self.filepath), title_case=False)
        if not self.filepath.endswith(".py") or not os.path.isfile(self.filepath):
            return report_error(self, f"Preset file {self.filepath!r} does not exist or is not a .py preset")
        node = materials.group_node(active_material(context))
        before = {socket.name: _socket_value(socket) for socket in node.inputs if hasattr(socket, "default_value")}
        try:
            bpy.utils.execfile(self.filepath)
        except Exception as error:  # a user's preset file may hold anything: report it, change nothing
            for socket_name, value in before.items():
                node.inputs[socket_name].default_value = value
            return report_error(self, f"Preset {name!r} could not be applied: {type(error).__name__}: {error}")
        menu = getattr(bpy.types, self.menu_idname or SHADING_LAB_MT_material_presets.__name__, None)
        if menu is not None:
            menu.bl_label = name
        return {"FINISHED"}


def _socket_value(socket):
    value = socket.default_value
    return tuple(value) if hasattr(value, "__len__") else value


class SHADING_LAB_MT_material_presets(bpy.types.Menu):
    """Shading Lab material presets: the bundled ones and the user's own"""

    bl_label = "Presets"
    preset_subdir = PRESET_SUBDIR
    preset_operator = SHADING_LAB_OT_material_preset_apply.bl_idname
    preset_operator_defaults = {"menu_idname": "SHADING_LAB_MT_material_presets"}
    draw = bpy.types.Menu.draw_preset


class SHADING_LAB_OT_material_preset_add(AddPresetBase, bpy.types.Operator):
    """Save the active Blinn-Phong material's coefficients, terms and switches as a preset (or remove the chosen one)"""  # noqa: E501

    bl_idname = "shading_lab.material_preset_add"
    bl_label = "Add Material Preset"
    preset_menu = SHADING_LAB_MT_material_presets.__name__
    preset_subdir = PRESET_SUBDIR
    preset_defines = PRESET_DEFINES
    preset_values = [f"node.inputs[{name!r}].default_value" for name in PRESET_SOCKETS]

    @classmethod
    def poll(cls, context):
        return poll_editable_material(cls, context, blinn_phong=True)


# -- lights -------------------------------------------------------------------------------------
def _active_light_object(context):
    obj = context.object
    return obj if obj is not None and obj.type == "LIGHT" else None


class SHADING_LAB_OT_light_classic_settings(bpy.types.Operator):
    """Set the classic intensity I and attenuation 1 / (k0 + k1 d + k2 d²) of the active light, as Shading Lab's materials use them"""  # noqa: E501

    bl_idname = "shading_lab.light_classic_settings"
    bl_label = "Set Classic Light Settings"
    bl_options = {"REGISTER", "UNDO"}

    intensity: FloatProperty(name="Intensity (I)", description="Classic light intensity I (unitless)", min=0.0,
                             soft_max=10.0, default=1.0)
    constant: FloatProperty(name="Constant (k0)", description="Constant attenuation k0", min=0.0, default=1.0)
    linear: FloatProperty(name="Linear (k1, 1/m)", description="Linear attenuation k1 (per metre)", min=0.0,
                          default=0.0)
    quadratic: FloatProperty(name="Quadratic (k2, 1/m²)", description="Quadratic attenuation k2 (per square metre)",
                             min=0.0, default=0.0)

    @classmethod
    def poll(cls, context):
        obj = _active_light_object(context)
        if obj is None:
            cls.poll_message_set("The active object is not a light")
            return False
        if is_linked(obj.data):
            cls.poll_message_set(f"Light {obj.data.name!r} is linked from a library: make it local first")
            return False
        return True

    def invoke(self, context, _event):
        data = _active_light_object(context).data
        for key, prop in bp_spec.CLASSIC_KEYS.items():
            setattr(self, key, data.get(prop, bp_spec.CLASSIC_DEFAULTS[key]))
        return context.window_manager.invoke_props_dialog(self)

    def execute(self, context):
        obj = _active_light_object(context)
        try:
            checks.attenuation(constant=self.constant, linear=self.linear, quadratic=self.quadratic)
        except ValueError as error:
            return report_error(self, error)
        for key in bp_spec.CLASSIC_KEYS:
            lights.set_classic_property(obj.data, key, getattr(self, key))
        return {"FINISHED"}


class SHADING_LAB_OT_light_select(bpy.types.Operator):
    """Make this light the active, only selected object (to move it and watch the material follow)"""

    bl_idname = "shading_lab.light_select"
    bl_label = "Select Light"
    bl_options = {"REGISTER", "UNDO"}

    name: StringProperty(name="Light", description="The light object's name", options={"SKIP_SAVE"})

    @classmethod
    def poll(cls, context):
        return poll_view_layer(cls, context)

    def execute(self, context):
        obj = context.scene.objects.get(self.name)
        if obj is None or obj.type != "LIGHT":
            return report_error(self, f"No light object {self.name!r} in scene {context.scene.name!r}")
        if obj.name not in context.view_layer.objects:
            return report_error(self, f"Light {obj.name!r} is not in the view layer {context.view_layer.name!r}")
        select_only(context.view_layer, [obj])
        return {"FINISHED"}


def poll_view_layer(cls, context):
    if context.view_layer is None:
        cls.poll_message_set("No view layer")
        return False
    return True


def select_only(view_layer, objects):
    """Make objects the view layer's only selected ones, the first active."""
    for other in view_layer.objects.selected:
        other.select_set(False)
    for obj in objects:
        obj.select_set(True)
    view_layer.objects.active = objects[0]


# -- the colour pass ----------------------------------------------------------------------------
def poll_editable_scene(cls, context):
    """The context's scene exists and is not linked from a library (else why not)."""
    if context.scene is None:
        cls.poll_message_set("No scene")
        return False
    if is_linked(context.scene):
        cls.poll_message_set(f"Scene {context.scene.name!r} is linked from a library")
        return False
    return True


def poll_active_pass(cls, context):
    """The context's scene can be edited and has an active colour pass (else why not)."""
    if not poll_editable_scene(cls, context):
        return False
    if color_pass.state(context.scene) is None:
        cls.poll_message_set("The scene has no color pass")
        return False
    return True


class SHADING_LAB_OT_color_pass_add(bpy.types.Operator):
    """Add the Shading Lab color pass to the scene's compositor (with the add-on preferences' settings and Split Labels on) and show it in the 3D views; Remove puts everything back exactly"""  # noqa: E501

    bl_idname = "shading_lab.color_pass_add"
    bl_label = "Add Color Pass"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        if not poll_editable_scene(cls, context):
            return False
        if color_pass.state(context.scene) is not None:
            cls.poll_message_set("The scene already has a color pass")
            return False
        return True

    def execute(self, context):
        try:
            color_pass.apply(context.scene, dict(preferences.pass_settings(context), split_labels=True))
        except ValueError as error:
            return report_error(self, error)
        viewport.show(context.scene)
        return {"FINISHED"}


class SHADING_LAB_OT_color_pass_remove(bpy.types.Operator):
    """Remove the color pass and put back the scene's compositor, view and stamp settings and the 3D views' compositor settings exactly"""  # noqa: E501

    bl_idname = "shading_lab.color_pass_remove"
    bl_label = "Remove Color Pass"
    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return poll_active_pass(cls, context)

    def execute(self, context):
        try:
            viewport.remove_pass(context.scene)
        except ValueError as error:
            return report_error(self, error)
        return {"FINISHED"}


CLASSES = (
    SHADING_LAB_OT_material_new,
    SHADING_LAB_OT_material_convert,
    SHADING_LAB_OT_material_new_from,
    SHADING_LAB_OT_material_restore,
    SHADING_LAB_OT_material_preset_apply,
    SHADING_LAB_MT_material_presets,
    SHADING_LAB_OT_material_preset_add,
    SHADING_LAB_OT_light_classic_settings,
    SHADING_LAB_OT_light_select,
    SHADING_LAB_OT_color_pass_add,
    SHADING_LAB_OT_color_pass_remove,
)


def register():
    bpy.utils.register_preset_path(PRESETS_ROOT)


def unregister():
    bpy.utils.unregister_preset_path(PRESETS_ROOT)
