"""The README's quick start in the UI, promise by promise where test_ui.py does not already
hold it: the Lights list (every light that shades the material, a click on its name selects
it), Presets with + / −, Terms and Options offering every switch, and the preferences as the
defaults of what the buttons make while the scripting API keeps its own."""

import os

import bpy
import pytest

import helpers
from conftest import extension_module
from test_ui import CheckingLayout, context_for

panels = extension_module("addon.ui.panels")
operators = extension_module("addon.ui.operators")
materials = extension_module("addon.scene.materials")
preferences = extension_module("addon.ui.preferences")
color_pass = extension_module("addon.scene.color_pass")


class RecordingLayout(CheckingLayout):
    """A CheckingLayout that also keeps what each prop shows and what each button will run with:
    log entries ("prop", path, text, data) and ("operator", idname, text, properties set)."""

    def _child(self, *_args, **_keywords):
        return RecordingLayout(self.log)

    row = column = split = box = column_flow = grid_flow = _child

    def prop(self, data, path, **keywords):
        super().prop(data, path, **keywords)
        self.log[-1] = (*self.log[-1], data)

    def operator(self, idname, **keywords):
        checked = super().operator(idname, **keywords)
        button = _Button(checked)
        self.log[-1] = (*self.log[-1], button.values)
        return button


class _Button:
    def __init__(self, checked):
        object.__setattr__(self, "checked", checked)
        object.__setattr__(self, "values", {})

    def __setattr__(self, name, value):
        setattr(self.checked, name, value)  # fails for a property the operator does not have
        self.values[name] = value


def drawn(panel_class, context):
    assert panel_class.poll(context)
    panel = type("Panel", (), {"layout": RecordingLayout()})()
    panel_class.draw(panel, context)
    return panel.layout.log


@pytest.fixture
def lit(api, scene):
    """A Blinn-Phong sphere; a point, a sun, a spot hidden from renders (its driver zeroes it);
    a light in an excluded collection and one in a collection disabled for renders (neither
    shades the material)."""
    material = api.blinn_phong_material("BP", scene=scene)
    sphere = helpers.add_sphere(scene, material)
    point = helpers.add_light(scene, "POINT", name="Point", location=(2, -2, 2))
    api.set_classic_light(point, intensity=2.0, constant=0.5, linear=0.25, quadratic=0.125)
    api.set_classic_light(helpers.add_light(scene, "SUN", name="Sun"), intensity=1.5)
    helpers.add_light(scene, "SPOT", name="Hidden Spot").hide_render = True
    for name, switch_off in (("Excluded", "exclude"), ("Not Rendered", "hide_render")):
        collection = bpy.data.collections.new(name)
        scene.collection.children.link(collection)
        light = helpers.add_light(scene, "POINT", name=f"{name} Light")
        scene.collection.objects.unlink(light)
        collection.objects.link(light)
        if switch_off == "exclude":
            bpy.context.view_layer.layer_collection.children[name].exclude = True
        else:
            collection.hide_render = True
    bpy.context.view_layer.objects.active = sphere
    return material, sphere


def test_the_lights_list_names_every_light_that_shades_the_material_and_a_click_selects_it(lit):
    material, sphere = lit
    scene = bpy.context.scene
    log = drawn(panels.SHADING_LAB_PT_material_lights, context_for(scene, obj=sphere, material=material))
    buttons = [entry for entry in log if entry[:2] == ("operator", "shading_lab.light_select")]
    assert [text for _kind, _idname, text, _values in buttons] == ["Hidden Spot", "Point", "Sun"]
    point_row = [(entry[2], entry[1]) for entry in log if entry[0] == "prop" and entry[3] == bpy.data.lights["Point"]]
    assert point_row == [("", "color"), ("I", '["shading_lab_intensity"]'), ("k0", '["shading_lab_constant"]'),
                         ("k1", '["shading_lab_linear"]'), ("k2", '["shading_lab_quadratic"]')]
    sun_row = [entry[2] for entry in log if entry[0] == "prop" and entry[3] == bpy.data.lights["Sun"]]
    assert sun_row == ["", "I"], "a sun has no attenuation"
    for _kind, _idname, text, values in buttons:  # click each name, as the button would run
        assert bpy.ops.shading_lab.light_select(**values) == {"FINISHED"}
        assert bpy.context.view_layer.objects.active == bpy.data.objects[text]
        assert [obj.name for obj in bpy.context.view_layer.objects.selected] == [text]


class AligningLayout(RecordingLayout):
    """A RecordingLayout whose entries also say how their row aligns and whether they are embossed."""

    def _child(self, *_args, **_keywords):
        return AligningLayout(self.log)

    row = column = split = box = column_flow = grid_flow = _child

    def prop(self, data, path, **keywords):
        super().prop(data, path, **keywords)
        self.log[-1] = (*self.log[-1], getattr(self, "alignment", "EXPAND"), keywords.get("emboss", True))

    def operator(self, idname, **keywords):
        button = super().operator(idname, **keywords)
        self.log[-1] = (*self.log[-1], getattr(self, "alignment", "EXPAND"), keywords.get("emboss", True))
        return button


def test_the_lights_list_shows_each_lights_color_and_its_name_left_aligned(lit):
    material, sphere = lit
    panel = type("Panel", (), {"layout": AligningLayout()})()
    panels.SHADING_LAB_PT_material_lights.draw(panel, context_for(bpy.context.scene, obj=sphere, material=material))
    log = panel.layout.log
    swatches = [(entry[3].name, entry[2], entry[5]) for entry in log if entry[:2] == ("prop", "color")]
    assert swatches == [("Hidden Spot", "", True), ("Point", "", True), ("Sun", "", True)]
    names = [(entry[2], entry[4], entry[5]) for entry in log if entry[:2] == ("operator", "shading_lab.light_select")]
    assert names == [(name, "LEFT", False) for name in ("Hidden Spot", "Point", "Sun")]


def test_presets_menu_with_plus_and_minus(lit):
    material, sphere = lit
    log = drawn(panels.SHADING_LAB_PT_material, context_for(bpy.context.scene, obj=sphere, material=material))
    assert [entry[1] for entry in log if entry[0] == "menu"] == ["SHADING_LAB_MT_material_presets"]
    presets = [entry[3] for entry in log if entry[:2] == ("operator", "shading_lab.material_preset_add")]
    assert presets == [{}, {"remove_active": True}], "+ saves a preset, − removes the chosen one"
    folder = os.path.join(operators.PRESETS_ROOT, "presets", operators.PRESET_SUBDIR)
    bundled = {name[:-3] for name in os.listdir(folder) if name.endswith(".py")}
    assert {"Plastic", "Metal", "Matte"} <= bundled and len({n for n in bundled if n.startswith("Lecture_")}) >= 4


def test_terms_and_options_offer_every_switch_of_the_group(lit):
    material, sphere = lit
    context = context_for(bpy.context.scene, obj=sphere, material=material)
    node = materials.group_node(material)
    offered = set()
    for panel_class in (panels.SHADING_LAB_PT_material_terms, panels.SHADING_LAB_PT_material_options):
        offered |= {entry[3].name for entry in drawn(panel_class, context) if entry[0] == "prop"}
    switches = {socket.name for socket in node.inputs if socket.type == "BOOLEAN"}
    assert switches and switches == offered


# -- the preferences: defaults of what the buttons make --------------------------------------------
MATERIAL_PREFERENCES = {  # preference: (value, the group node input it seeds, the input's value)
    "ambient": ((0.3, 0.2, 0.1), "Ambient", (0.3, 0.2, 0.1)),
    "ambient_light": ((0.5, 0.6, 0.7), "Ambient Light", (0.5, 0.6, 0.7)),
    "diffuse": ((0.2, 0.4, 0.6), "Diffuse", (0.2, 0.4, 0.6)),
    "specular": ((0.9, 0.1, 0.3), "Specular", (0.9, 0.1, 0.3)),
    "shininess": (12.0, "Shininess", 12.0),
    "specular_model": ("PHONG", "Phong", True),
    "units": ("PHYSICAL", "Physical Units", True),
    "gate_specular": (True, "Gate Specular", True),
    "normalize": (True, "Normalize", True),
}
PASS_PREFERENCES = {  # preference: (value, the pass setting it seeds, the setting's value)
    "encoding": ("GAMMA", "encoding", "GAMMA"),
    "gamma": (1.8, "gamma", 1.8),
    "storage_bits": (5, "storage_bits", 5),
    "storage_encoding": ("LINEAR", "storage_encoding", "LINEAR"),
    "deficiency": ("TRITAN", "deficiency", "TRITAN"),
    "severity": (0.5, "severity", 0.5),
    "method": ("MACHADO2009", "method", "MACHADO2009"),
    "use_compare": (True, "compare", 0.5),
}
API_PASS_DEFAULTS = dict(encoding="SRGB", gamma=2.2, difference_gain=10.0, storage_bits=0, storage_encoding="SRGB",
                         compare=None, deficiency=None, severity=1.0, method="AUTO")
"""color_pass's defaults, copied from the README's API table."""


def test_the_tables_cover_every_preference():
    prefs = preferences.get(bpy.context)
    assert set(prefs.bl_rna.properties.keys()) - {"rna_type", "bl_idname"} == {*MATERIAL_PREFERENCES,
                                                                              *PASS_PREFERENCES}


@pytest.fixture
def preference():
    """preference(key, value): set one add-on preference for the test (unset afterwards)."""
    prefs = preferences.get(bpy.context)
    changed = []

    def set_preference(key, value):
        setattr(prefs, key, value)
        changed.append(key)

    yield set_preference
    for key in changed:
        prefs.property_unset(key)


def socket_value(node, name):
    value = node.inputs[name].default_value
    return tuple(value)[:3] if hasattr(value, "__len__") else value


@pytest.mark.parametrize("key", MATERIAL_PREFERENCES)
def test_a_material_preference_seeds_new_and_convert_but_not_the_api(api, scene, preference, key):
    value, socket, expected = MATERIAL_PREFERENCES[key]
    api_default = socket_value(materials.group_node(api.blinn_phong_material("API before", scene=scene)), socket)
    preference(key, value)
    plane = helpers.add_plane(scene, None, name="New")
    # No surface to carry: Convert takes every coefficient from the preferences (tests/test_convert.py:
    # a material's own coefficients win over them).
    cube = helpers.add_plane(scene, helpers.new_material("Mine")[0], name="Mine")
    for obj, name in ((plane, "material_new"), (cube, "material_convert")):
        with bpy.context.temp_override(object=obj, active_object=obj):
            assert getattr(bpy.ops.shading_lab, name)() == {"FINISHED"}
        assert socket_value(materials.group_node(obj.active_material), socket) == pytest.approx(expected), name
    api_made = materials.group_node(api.blinn_phong_material("API after", scene=scene))
    assert socket_value(api_made, socket) == pytest.approx(api_default) != pytest.approx(expected)


@pytest.mark.parametrize("key", PASS_PREFERENCES)
def test_a_pass_preference_seeds_add_color_pass_but_not_the_api(api, scene, preference, key):
    value, setting, expected = PASS_PREFERENCES[key]
    helpers.standard_view(scene)
    preference(key, value)
    assert bpy.ops.shading_lab.color_pass_add() == {"FINISHED"}
    made = color_pass.state(scene)["settings"]
    assert made[setting] == pytest.approx(expected)
    assert bpy.ops.shading_lab.color_pass_remove() == {"FINISHED"}
    api.color_pass(scene)
    by_api = color_pass.state(scene)["settings"]
    assert {k: by_api[k] for k in API_PASS_DEFAULTS} == pytest.approx(API_PASS_DEFAULTS)


def test_the_light_panel_shows_the_classic_settings_with_units_and_the_spectrum_button(lit):
    point = bpy.data.objects["Point"]
    log = drawn(panels.SHADING_LAB_PT_light, context_for(bpy.context.scene, obj=point, light=point.data))
    assert [entry[2] for entry in log if entry[0] == "prop"] == ["Intensity (I)", "Constant (k0)", "Linear (k1, 1/m)",
                                                                  "Quadratic (k2, 1/m²)"]
    assert ("label", "Attenuation 1 / (k0 + k1 d + k2 d²), d in m") in log
    assert [entry[1] for entry in log if entry[0] == "operator"] == ["shading_lab.light_color_from_spectrum"]


PANEL_CHANGES = [("encoding", "DOUBLE"), ("gamma", 1.6), ("difference_gain", 30.0), ("storage_bits", 3),
                 ("storage_encoding", "LINEAR"), ("deficiency", "DEUTAN"), ("severity", 0.3),
                 ("method", "BRETTEL1997"), ("use_compare", True), ("compare", 0.7)]
API_KEYWORD = {"use_compare": ("compare", lambda on: 0.5 if on else None)}


@pytest.mark.parametrize("setting, value", PANEL_CHANGES, ids=[change[0] for change in PANEL_CHANGES])
def test_every_color_pass_change_in_the_panel_applies_at_once(api, scene, setting, value):
    """The compositor after a change in the panel is the one color_pass makes with that setting."""
    helpers.standard_view(scene)
    start = dict(encoding="DIFFERENCE", deficiency="PROTAN", compare=0.4, storage_bits=5)  # every setting in use
    api.color_pass(scene, **start)
    setattr(scene.shading_lab_pass_settings, setting, value)
    from_panel = helpers.dump_compositing(scene)
    api.remove_color_pass(scene)
    keyword, convert = API_KEYWORD.get(setting, (setting, lambda given: given))
    api.color_pass(scene, **dict(start, **{keyword: convert(value)}))
    assert from_panel == helpers.dump_compositing(scene)
    api.remove_color_pass(scene)
    api.color_pass(scene, **start)
    assert from_panel != helpers.dump_compositing(scene), "the change should show in the compositor"
