"""The UI in bpy (4.5, 5.0; also run on 5.2): every panel's draw on scenes with and without
the add-on's materials (through a layout that checks each property, operator and menu it is
given exists), every operator's poll and execute, the presets, convert and switch back."""

import inspect
import os
import types

import bpy
import pytest

import bad_input
import helpers
from conftest import extension_module

panels = extension_module("addon.ui.panels")
operators = extension_module("addon.ui.operators")
node_group_operators = extension_module("addon.ui.node_group_operators")
menus = extension_module("addon.ui.menus")
materials = extension_module("addon.scene.materials")
compat = extension_module("addon.compat")
properties = extension_module("addon.ui.properties")
preferences = extension_module("addon.ui.preferences")
viewport_ui = extension_module("addon.ui.viewport_ui")
lecture_ui = extension_module("addon.ui.lecture_ui")
color_matching_ui = extension_module("addon.ui.color_matching_ui")
lecture = extension_module("addon.scene.lecture")
fitting = extension_module("addon.ui.fitting")


class CheckingLayout:
    """Stands in for UILayout: records what is drawn and fails on anything that does not exist."""

    def __init__(self, log=None, props=None):
        self.log = [] if log is None else log
        self.props = [] if props is None else props  # (data, path, text) of each prop drawn
        self.use_property_split = self.use_property_decorate = self.active = self.enabled = True
        self.operator_context = "INVOKE_DEFAULT"

    def _child(self, *_args, **_keywords):
        return CheckingLayout(self.log, self.props)

    row = column = split = box = column_flow = grid_flow = _child

    def prop(self, data, path, **keywords):
        if path.startswith("["):
            data.path_resolve(path)  # raises ValueError for a missing custom property
        else:
            assert path in data.bl_rna.properties, f"{data!r} has no property {path!r}"
            getattr(data, path)
        self.log.append(("prop", path, keywords.get("text")))
        self.props.append((data, path, keywords.get("text")))

    def operator(self, idname, **keywords):
        module, name = idname.split(".")
        rna = getattr(getattr(bpy.ops, module), name).get_rna_type()
        self.log.append(("operator", idname, keywords.get("text")))
        return _Properties(rna)

    def menu(self, name, **keywords):
        assert hasattr(bpy.types, name), name
        self.log.append(("menu", name, keywords.get("text")))

    def label(self, text="", **_keywords):
        self.log.append(("label", text))

    def template_icon(self, icon_value, **_keywords):
        assert isinstance(icon_value, int), icon_value  # 0 in background: no UI, so Blender makes no icons
        self.log.append(("icon", icon_value))

    def separator(self, **_keywords):
        pass

    def progress(self, *, factor=0.0, type="BAR", text=""):  # noqa: A002 (UILayout.progress's keyword)
        assert 0.0 <= factor <= 1.0 and type in {"BAR", "RING"}, (factor, type)
        self.log.append(("progress", round(factor, 6), text))


class _Properties:
    def __init__(self, rna):
        object.__setattr__(self, "_names", set(rna.properties.keys()))

    def __setattr__(self, name, value):
        assert name in self._names, f"the operator has no property {name!r}"


SIDEBAR_WIDTH = 300  # pixels, about the 3D view sidebar's default width at UI scale 1


def context_for(scene, *, obj=None, material=None, light=None, space=None, region=None):
    return types.SimpleNamespace(scene=scene, object=obj, material=material, light=light, space_data=space,
                                 region=region, preferences=bpy.context.preferences,
                                 view_layer=bpy.context.view_layer)


def draw(panel_class, context):
    if not panel_class.poll(context):
        return None
    panel = types.SimpleNamespace(layout=CheckingLayout())
    panel_class.draw(panel, context)
    return panel.layout.log


def demo(api, scene):
    """A Blinn-Phong sphere, a user's own material on a cube, a point light and a sun."""
    material = api.blinn_phong_material("BP", scene=scene)
    sphere = helpers.add_sphere(scene, material)
    user = bpy.data.materials.new("User")
    cube = helpers.add_plane(scene, user, name="Cube")
    point = helpers.add_light(scene, "POINT", name="Point", location=(2, -2, 2))
    sun = helpers.add_light(scene, "SUN", name="Sun")
    bpy.context.view_layer.update()
    return material, sphere, user, cube, point, sun


ALL_PANELS = panels.CLASSES + tuple(cls for cls in viewport_ui.CLASSES + lecture_ui.CLASSES
                                    + color_matching_ui.CLASSES if issubclass(cls, bpy.types.Panel))


def test_every_panel_draws_on_an_empty_scene(scene):
    context = context_for(scene)
    for panel_class in ALL_PANELS:
        draw(panel_class, context)
    log = draw(panels.SHADING_LAB_PT_color_pass, context)
    assert ("operator", "shading_lab.color_pass_add", None) in log


def test_every_panel_draws_with_and_without_blinn_phong_materials(api, scene):
    material, sphere, user, cube, point, sun = demo(api, scene)
    drawn = set()
    for obj, mat in ((sphere, material), (cube, user), (cube, None)):
        context = context_for(scene, obj=obj, material=mat)
        for panel_class in ALL_PANELS:
            if draw(panel_class, context) is not None:
                drawn.add(panel_class.__name__)
    assert {"SHADING_LAB_PT_material", "SHADING_LAB_PT_material_coefficients", "SHADING_LAB_PT_material_lights",
            "SHADING_LAB_PT_material_options", "SHADING_LAB_PT_material_terms"} <= drawn
    log = draw(panels.SHADING_LAB_PT_material_coefficients, context_for(scene, obj=sphere, material=material))
    assert [entry[2] for entry in log] == ["Ambient (ka)", "Ambient Light (Ia)", "Diffuse (kd)", "Specular (ks)",
                                           "Shininess (p)", "Emission"]
    lights_log = draw(panels.SHADING_LAB_PT_material_lights, context_for(scene, obj=sphere, material=material))
    assert ("operator", "shading_lab.light_select", "Point") in lights_log
    assert ("prop", '["shading_lab_linear"]', "k1") in lights_log
    user_log = draw(panels.SHADING_LAB_PT_material, context_for(scene, obj=cube, material=user))
    assert ("operator", "shading_lab.material_convert", None) in user_log
    for light in (point, sun):
        log = draw(panels.SHADING_LAB_PT_light, context_for(scene, obj=light, light=light.data))
        assert ("prop", '["shading_lab_intensity"]', "Intensity (I)") in log
    bare = bpy.data.lights.new("Bare", "SPOT")
    log = draw(panels.SHADING_LAB_PT_light, context_for(scene, light=bare))
    assert ("operator", "shading_lab.light_classic_settings", "Add Classic Settings") in log


def test_the_lecture_panel_offers_the_command_and_shows_a_lecture_scenes_note(api, scene):
    log = draw(lecture_ui.SHADING_LAB_PT_view3d_lecture, context_for(scene))
    assert log == [("operator", "shading_lab.lecture_scenes", None)]  # a user's scene: no note
    (made,) = api.lecture_scenes(["phong"])
    sidebar = context_for(made, region=types.SimpleNamespace(width=SIDEBAR_WIDTH))
    log = draw(lecture_ui.SHADING_LAB_PT_view3d_lecture, sidebar)
    lines = [entry[1] for entry in log[1:]]
    assert log[0] == ("operator", "shading_lab.lecture_scenes", None) and len(lines) > 1
    assert " ".join(lines) == made[lecture.NOTE]  # the whole note, wrapped to the sidebar
    room = fitting.row_width(sidebar) - lecture_ui.NOTE_INDENT * fitting.ui_scale(sidebar)
    assert all(fitting.text_width(sidebar, line) <= room for line in lines)


def test_color_pass_panels_draw_every_setting_and_the_compositor_sidebar(api, scene):
    helpers.standard_view(scene)
    api.color_pass(scene, encoding="DIFFERENCE", deficiency="DEUTAN", compare=0.3)
    space = types.SimpleNamespace(type="NODE_EDITOR", tree_type="CompositorNodeTree")
    for panel_class in (panels.SHADING_LAB_PT_color_pass, panels.SHADING_LAB_PT_color_pass_compositor,
                        viewport_ui.SHADING_LAB_PT_view3d_color_pass):
        log = draw(panel_class, context_for(scene, space=space))
        drawn = {entry[1] for entry in log if entry[0] == "prop"}
        assert drawn == {"show_in_viewport", "encoding", "gamma", "difference_gain", "storage_bits", "storage_encoding", "deficiency",
                         "severity", "method", "daltonize", "use_compare", "compare", "split_labels"}
    shader_space = types.SimpleNamespace(type="NODE_EDITOR", tree_type="ShaderNodeTree")
    assert not panels.SHADING_LAB_PT_color_pass_compositor.poll(context_for(scene, space=shader_space))


SIDEBAR_WIDTHS = (220, 291)
"""A sidebar's width in pixels at UI scale 1: Blender's UI_SIDEBAR_PANEL_WIDTH, and the 3D view
sidebar's region as measured in 5.2.2's GUI (its tabs included)."""
PROPERTIES_WIDTH = 600
"""A Properties editor as wide as the default layout's, enlarged (pixels)."""
VALUE_WIDTH = 40
"""Pixels a number button keeps for its value beside its label ("0.50", "10")."""
SIDEBAR_PANELS = (panels.SHADING_LAB_PT_color_pass_compositor, viewport_ui.SHADING_LAB_PT_view3d_color_pass,
                  viewport_ui.SHADING_LAB_PT_view3d_material)


def drawn_texts(layout):
    """(text, kind) of each label row ("label") and each property's own label ("number",
    "checkbox", or "menu" for a menu or color, whose label is beside it) drawn."""
    texts = [(entry[1], "label") for entry in layout.log if entry[0] == "label" and entry[1]]
    for data, path, text in layout.props:
        rna = data.bl_rna.properties[path]
        if text != "":
            kind = "menu" if rna.type == "ENUM" or getattr(rna, "is_array", False) else \
                "checkbox" if rna.type == "BOOLEAN" else "number"
            texts.append((rna.name if text is None else text, kind))
    return texts


@pytest.mark.parametrize("panel_class", SIDEBAR_PANELS, ids=lambda cls: cls.__name__)
def test_a_sidebar_at_its_default_width_cuts_no_label(api, scene, panel_class):
    """At a sidebar's default width no property split (its label column would cut labels): a
    label fits its row, a number's label fits beside its value, a checkbox's beside the box,
    and no menu or color has its label beside it; in a wide Properties editor the split, each
    label in its column."""
    material, sphere, *_ = demo(api, scene)
    helpers.standard_view(scene)
    api.color_pass(scene, encoding="DIFFERENCE", deficiency="TRITAN", method="BRETTEL1997", compare=0.3)
    settings = scene.shading_lab_pass_settings
    settings.method = "VIENOT1999"  # refused: the box says why
    space = types.SimpleNamespace(type="NODE_EDITOR", tree_type="CompositorNodeTree")
    for width, split in [(width, False) for width in SIDEBAR_WIDTHS] + [(PROPERTIES_WIDTH, True)]:
        context = context_for(scene, obj=sphere, material=material, space=space,
                              region=types.SimpleNamespace(width=width))
        panel = types.SimpleNamespace(layout=CheckingLayout())
        panel_class.draw(panel, context)
        assert panel.layout.use_property_split == split
        row = fitting.row_width(context)
        room = {"label": row, "number": row - VALUE_WIDTH, "checkbox": row - fitting.ICON_WIDTH,
                "menu": fitting.split_label_width(context, row) if split else 0}
        if split:
            room["number"] = room["checkbox"] = room["menu"]
        texts = drawn_texts(panel.layout)
        for text, kind in texts:
            icon = fitting.ICON_WIDTH if text.startswith("Not applied") else 0
            assert fitting.text_width(context, text) + icon <= room[kind], (width, kind, text)
        if panel_class is not viewport_ui.SHADING_LAB_PT_view3d_material:
            assert refusal_text(panel.layout.log).startswith("Not applied: Method Viénot 1999 does not model")


def refusal_text(log):
    """The refusal box's lines (the labels from "Not applied" to the Remove button), joined."""
    labels = [entry[1] for entry in log if entry[0] == "label"]
    start = next(index for index, text in enumerate(labels) if text.startswith("Not applied"))
    return " ".join(labels[start:])


def test_color_pass_properties_read_and_write_the_pass_record(api, scene):
    helpers.standard_view(scene)
    settings = scene.shading_lab_pass_settings
    assert settings.encoding == "SRGB"
    settings.storage_bits = 3  # no pass: nothing happens
    assert scene.get("shading_lab_color_pass") is None
    api.color_pass(scene)
    settings.storage_bits = 5
    settings.deficiency = "PROTAN"
    settings.severity = 0.5
    settings.use_compare = True
    settings.compare = 0.25
    record = extension_module("addon.scene.color_pass").state(scene)["settings"]
    assert (record["storage_bits"], record["deficiency"], record["severity"], record["compare"]) == (5, "PROTAN", 0.5,
                                                                                                      0.25)
    settings.deficiency = "TRITAN"
    settings.method = "VIENOT1999"  # refused: kept as it was, and the panel says why
    assert settings.method == "AUTO"
    assert "VIENOT1999" in properties.LAST_ERROR[scene.name_full]
    log = draw(panels.SHADING_LAB_PT_color_pass, context_for(scene))
    assert refusal_text(log) == ("Not applied: Method Viénot 1999 does not model Deficiency Tritanopia (it models Protanopia, "
                       "Deuteranopia); use Method Brettel 1997, Machado 2009 or Automatic")
    settings.method = "BRETTEL1997"
    assert scene.name_full not in properties.LAST_ERROR


# -- operators ---------------------------------------------------------------------------------
def run(operator, **context_members):
    with bpy.context.temp_override(**context_members):
        return operator.poll(), (operator() if operator.poll() else None)


def test_material_operators_poll_and_execute(api, scene):
    material, sphere, user, cube, point, sun = demo(api, scene)
    ops = bpy.ops.shading_lab
    assert run(ops.material_new, object=None, active_object=None) == (False, None)
    assert run(ops.material_new, object=point, active_object=point) == (False, None)
    before = len(bpy.data.materials)
    assert run(ops.material_new, object=cube, active_object=cube)[1] == {"FINISHED"}
    assert len(bpy.data.materials) == before + 1 and materials.group_node(cube.active_material) is not None
    cube.material_slots[0].material = user
    assert run(ops.material_restore, object=cube, active_object=cube)[0] is False
    assert run(ops.material_convert, object=sphere, active_object=sphere)[0] is False  # already Blinn-Phong
    assert run(ops.material_convert, object=cube, active_object=cube)[1] == {"FINISHED"}
    assert materials.is_converted(user)
    assert run(ops.material_restore, object=cube, active_object=cube)[1] == {"FINISHED"}
    assert not materials.is_converted(user) and materials.group_node(user) is None


def test_new_from_a_material_puts_a_converted_copy_in_the_slot_and_leaves_the_original(api, scene):
    material, sphere, user, cube, point, sun = demo(api, scene)
    tree = compat.material_node_tree(user)
    tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.8, 0.1, 0.05, 1.0)
    before = helpers.dump_tree(tree)
    ops = bpy.ops.shading_lab
    assert run(ops.material_new_from, object=cube, active_object=cube)[1] == {"FINISHED"}
    copy = cube.active_material
    assert copy is not user and copy.name == "User Blinn-Phong"
    node = materials.group_node(copy)
    assert tuple(node.inputs["Diffuse"].default_value) == pytest.approx((0.8, 0.1, 0.05, 1.0))
    assert helpers.dump_tree(user.node_tree) == before and materials.group_node(user) is None
    assert run(ops.material_new_from, object=cube, active_object=cube)[0] is False  # now Blinn-Phong
    assert run(ops.material_new, object=cube, active_object=cube)[1] == {"FINISHED"}  # New still makes a fresh one
    assert cube.active_material not in (copy, user)
    log = draw(panels.SHADING_LAB_PT_material, context_for(scene, obj=sphere, material=user))
    assert ("operator", "shading_lab.material_new_from", "New from User") in log


def test_presets_apply_add_and_remove(api, scene, tmp_path):
    material, sphere, *_ = demo(api, scene)
    node = materials.group_node(material)
    folder = os.path.join(operators.PRESETS_ROOT, "presets", operators.PRESET_SUBDIR)
    names = sorted(name for name in os.listdir(folder) if name.endswith(".py"))
    assert {"Plastic.py", "Metal.py", "Matte.py", "Lecture_Without_Ambient.py"} <= set(names)
    assert folder in bpy.utils.preset_paths(operators.PRESET_SUBDIR)
    for name in names:
        with bpy.context.temp_override(object=sphere, active_object=sphere):
            result = bpy.ops.shading_lab.material_preset_apply(filepath=os.path.join(folder, name))
        assert result == {"FINISHED"}, name
    with bpy.context.temp_override(object=sphere, active_object=sphere):
        bpy.ops.shading_lab.material_preset_apply(filepath=os.path.join(folder, "Matte.py"))
    assert tuple(node.inputs["Specular"].default_value)[:3] == (0.0, 0.0, 0.0)
    broken = tmp_path / "Broken.py"
    broken.write_text("raise RuntimeError('broken preset')\n")
    with bpy.context.temp_override(object=sphere, active_object=sphere):
        with pytest.raises(RuntimeError, match="broken preset"):
            bpy.ops.shading_lab.material_preset_apply(filepath=str(broken))
        with pytest.raises(RuntimeError, match="does not exist"):
            bpy.ops.shading_lab.material_preset_apply(filepath=str(tmp_path / "missing.py"))
        node.inputs["Shininess"].default_value = 7.0
        assert bpy.ops.shading_lab.material_preset_add(name="My Test Preset") == {"FINISHED"}
    saved = bpy.utils.preset_find("My_Test_Preset", operators.PRESET_SUBDIR)
    assert saved and "Shininess'].default_value = 7.0" in open(saved).read()
    node.inputs["Shininess"].default_value = 1.0
    with bpy.context.temp_override(object=sphere, active_object=sphere):
        bpy.ops.shading_lab.material_preset_apply(filepath=saved)
        assert node.inputs["Shininess"].default_value == 7.0
        operators.SHADING_LAB_MT_material_presets.bl_label = "My Test Preset"
        assert bpy.ops.shading_lab.material_preset_add(remove_active=True) == {"FINISHED"}
    assert not os.path.exists(saved)


def test_light_operators_poll_execute_and_refuse_bad_input(api, scene):
    material, sphere, user, cube, point, sun = demo(api, scene)
    ops = bpy.ops.shading_lab
    assert run(ops.light_classic_settings, object=cube, active_object=cube) == (False, None)
    with bpy.context.temp_override(object=point, active_object=point):
        assert ops.light_classic_settings(intensity=2.0, constant=0.5, linear=0.25, quadratic=0.125) == {"FINISHED"}
        with pytest.raises(RuntimeError, match="at least one attenuation"):
            ops.light_classic_settings(constant=0.0, linear=0.0, quadratic=0.0)
    assert (point.data["shading_lab_intensity"], point.data["shading_lab_quadratic"]) == (2.0, 0.125)
    assert ops.light_select(name="Point") == {"FINISHED"}
    assert bpy.context.view_layer.objects.active == point and point.select_get()
    with pytest.raises(RuntimeError, match="No light object"):
        ops.light_select(name="Sphere")


def without_empty_compositor(dump):
    """4.5 cannot delete a scene's compositor tree once made: an empty one counts as none."""
    if dump["compositor"] is not None and not dump["compositor"]["nodes"]:
        dump = dict(dump, compositor=None)
    return dump


def test_color_pass_operators_poll_execute_and_report(api, scene):
    helpers.standard_view(scene)
    ops = bpy.ops.shading_lab
    assert ops.color_pass_remove.poll() is False
    before = helpers.dump_compositing(scene)
    assert ops.color_pass_add() == {"FINISHED"}
    assert ops.color_pass_add.poll() is False
    assert ops.color_pass_remove() == {"FINISHED"}
    assert without_empty_compositor(helpers.dump_compositing(scene)) == without_empty_compositor(before)
    scene.display_settings.display_device = "Display P3"
    with pytest.raises(RuntimeError, match="sRGB display"):
        ops.color_pass_add()
    assert scene.get("shading_lab_color_pass") is None


def test_node_group_add_operator_in_shader_and_compositor_trees(api, scene):
    material, sphere, *_ = demo(api, scene)
    tree = material.node_tree
    count = len(tree.nodes)
    space = types.SimpleNamespace(type="NODE_EDITOR", edit_tree=tree, tree_type="ShaderNodeTree",
                                  cursor_location=(10.0, 20.0))
    op = types.SimpleNamespace(report=lambda *_: None)
    for group in ("BLINN_PHONG", "SRGB_ENCODE", "SRGB_DECODE"):
        op.group = group
        result = node_group_operators.SHADING_LAB_OT_node_group_add.execute(op, context_for(scene, space=space))
        assert result == {"FINISHED"}
    assert len(tree.nodes) == count + 3 and tuple(tree.nodes.active.location) == (10.0, 20.0)
    op.group = "COLOR_PASS"
    assert node_group_operators.SHADING_LAB_OT_node_group_add.execute(op, context_for(scene, space=space)) == {"CANCELLED"}
    compositor = bpy.data.node_groups.new("Comp", "CompositorNodeTree")
    space = types.SimpleNamespace(type="NODE_EDITOR", edit_tree=compositor, tree_type="CompositorNodeTree",
                                  cursor_location=(0.0, 0.0))
    assert node_group_operators.SHADING_LAB_OT_node_group_add.execute(op, context_for(scene, space=space)) == {"FINISHED"}
    assert compositor.nodes.active.node_tree.get("shading_lab_group") == "color_pass"
    menu = types.SimpleNamespace(layout=CheckingLayout())
    menus.SHADING_LAB_MT_node_add.draw(menu, context_for(scene, space=space))
    assert [entry[2] for entry in menu.layout.log] == ["Color Pass"]
    assert menus.draw_add_menu in compat_add_menu()._dyn_ui_initialize()


BLINN_PHONG_API_INPUTS = {"ambient": "Ambient", "ambient_light": "Ambient Light", "diffuse": "Diffuse",
                          "specular": "Specular", "shininess": "Shininess", "emission": "Emission"}
"""blinn_phong_material's keywords and the group inputs they set."""


def test_a_blinn_phong_node_from_the_add_menu_starts_at_the_documented_defaults(api, scene):
    """A group node added by hand is not given values by the API: its inputs' own defaults
    must be blinn_phong_material's documented ones (colour alpha is not used)."""
    material = bpy.data.materials.new("Hand-made")
    space = types.SimpleNamespace(type="NODE_EDITOR", edit_tree=compat.material_node_tree(material),
                                  tree_type="ShaderNodeTree", cursor_location=(0.0, 0.0))
    op = types.SimpleNamespace(report=lambda *_: None, group="BLINN_PHONG")
    assert node_group_operators.SHADING_LAB_OT_node_group_add.execute(op, context_for(scene, space=space)) == {"FINISHED"}
    node = space.edit_tree.nodes.active
    documented = inspect.signature(api.blinn_phong_material).parameters
    for keyword, socket in BLINN_PHONG_API_INPUTS.items():
        value = node.inputs[socket].default_value
        shown = tuple(value)[:3] if keyword != "shininess" else value
        assert shown == pytest.approx(documented[keyword].default), socket


def compat_add_menu():
    return menus.node_add_menu()


def test_preferences_seed_the_ui_defaults(scene):
    prefs = preferences.get(bpy.context)
    assert prefs is not None
    prefs.shininess = 12.0
    prefs.deficiency = "TRITAN"
    try:
        bpy.ops.mesh.primitive_plane_add()
        assert bpy.ops.shading_lab.material_new() == {"FINISHED"}
        node = materials.group_node(bpy.context.object.active_material)
        assert node.inputs["Shininess"].default_value == 12.0
        helpers.standard_view(scene)
        bpy.ops.shading_lab.color_pass_add()
        assert scene.shading_lab_pass_settings.deficiency == "TRITAN"
    finally:
        prefs.shininess = 32.0
        prefs.deficiency = "NONE"
    wrapper = types.SimpleNamespace(layout=CheckingLayout(), bl_rna=prefs.bl_rna, **{
        key: getattr(prefs, key) for key in prefs.bl_rna.properties.keys() if key != "rna_type"})
    preferences.SHADING_LAB_AddonPreferences.draw(wrapper, bpy.context)
    assert len(wrapper.layout.log) == 17


# -- convert and switch back (the API behind the panel's buttons) -------------------------------
def user_material():
    """A user's material with a frame, two outputs (the active one for Cycles only) and custom names."""
    material = bpy.data.materials.new("Mine")
    material.use_fake_user = True  # saved with the file
    tree = material.node_tree if material.node_tree is not None else (setattr(material, "use_nodes", True)
                                                                      or material.node_tree)
    frame = tree.nodes.new("NodeFrame")
    frame.name = frame.label = "My Frame"
    emission = tree.nodes.new("ShaderNodeEmission")
    emission.location = (-321.5, 45.25)
    emission.parent = frame
    cycles_output = tree.nodes.new("ShaderNodeOutputMaterial")
    cycles_output.target = "CYCLES"
    cycles_output.name = "Cycles Output"
    tree.links.new(emission.outputs[0], cycles_output.inputs["Surface"])
    cycles_output.is_active_output = True
    tree.nodes.active = emission
    return material


def test_convert_and_restore_material_are_exact(api, scene):
    material = user_material()
    before = helpers.dump_tree(material.node_tree)
    parents = {node.name: node.parent.name if node.parent else None for node in material.node_tree.nodes}
    api.convert_material(material, scene=scene, diffuse=(0.1, 0.2, 0.3), shininess=8.0)
    tree = material.node_tree
    node = materials.group_node(material)
    assert tuple(node.inputs["Diffuse"].default_value)[:3] == pytest.approx((0.1, 0.2, 0.3))
    frame = next(n for n in tree.nodes if n.label == materials.FRAME_LABEL)
    assert {n.name for n in tree.nodes if n.parent == frame} >= {"My Frame", "Cycles Output"}
    active_outputs = [n for n in tree.nodes if n.bl_idname == "ShaderNodeOutputMaterial" and n.is_active_output]
    assert active_outputs == [node.outputs["Shader"].links[0].to_node]
    assert all(n.target == "ALL" for n in tree.nodes if n.bl_idname == "ShaderNodeOutputMaterial")
    with pytest.raises(ValueError, match=bad_input.named("material", material.name, "is already")):
        api.convert_material(material)
    api.restore_material(material)
    assert helpers.dump_tree(material.node_tree) == before
    assert {n.name: n.parent.name if n.parent else None for n in material.node_tree.nodes} == parents
    assert material.node_tree.nodes.active.name == "Emission"
    with pytest.raises(ValueError, match=bad_input.named("material", material.name, "was not converted")):
        api.restore_material(material)
    with pytest.raises(ValueError, match=bad_input.named("shininess", -1.0, "expected")):
        api.convert_material(material, shininess=-1.0)
    assert materials.group_node(material) is None and not materials.is_converted(material)


def test_restore_switches_a_switched_off_node_tree_off_again(api, scene):
    """4.5: a material whose tree is switched off (Use Nodes unchecked) must render it while
    converted, and not after Switch Back; 5.x materials always render their tree."""
    material = user_material()
    if not compat.IS_5:
        material.use_nodes = False
    api.convert_material(material, scene=scene)
    assert compat.IS_5 or material.use_nodes is True
    api.restore_material(material)
    assert compat.IS_5 or material.use_nodes is False


def test_converted_material_survives_save_and_reload(api, scene, tmp_path):
    material = user_material()
    before = helpers.dump_tree(material.node_tree)
    api.convert_material(material, scene=scene)
    path = tmp_path / "converted.blend"
    bpy.ops.wm.save_as_mainfile(filepath=str(path))
    bpy.ops.wm.open_mainfile(filepath=str(path))
    material = bpy.data.materials["Mine"]
    api.restore_material(material)
    assert helpers.dump_tree(material.node_tree) == before
