"""Every consumer in Blender knows every row of addon/params (tests/unit/test_parameters.py
checks the bpy-free ones): the Blinn-Phong group has each row's inputs with its default,
range and description; the API takes each keyword and refuses a bad value, changing
nothing; the panels draw each row with its label; the colour pass properties and the
preferences hold the rows they should, with the table's items and defaults; the presets
the UI saves store every row that is not excluded."""

import types

import bpy
import pytest

import bad_input
import helpers
from extension_loader import extension_module

parameter = extension_module("addon.params.parameter")
material_params = extension_module("addon.params.material")
pass_params = extension_module("addon.params.color_pass")
materials = extension_module("addon.scene.materials")
color_pass = extension_module("addon.scene.color_pass")
panels = extension_module("addon.ui.panels")
operators = extension_module("addon.ui.operators")
preferences = extension_module("addon.ui.preferences")

MATERIAL_ROWS = material_params.MATERIAL
PASS_ROWS = pass_params.COLOR_PASS
FLOAT32_TOLERANCE = 1e-7  # interface defaults are float32: 0.1 is stored as 0.10000000149


def ids(rows):
    return [row.keyword for row in rows]


@pytest.fixture
def made(api, scene):
    """A default Blinn-Phong material and its group node."""
    material = api.blinn_phong_material("Table", scene=scene)
    return material, materials.group_node(material)


def group_inputs(tree):
    return {item.name: item for item in tree.interface.items_tree
            if item.item_type == "SOCKET" and item.in_out == "INPUT"}


def inputs_of(node):
    return {socket.name: _value(socket) for socket in node.inputs if hasattr(socket, "default_value")}


def _value(socket):
    value = socket.default_value
    return tuple(value) if hasattr(value, "__len__") else value


@pytest.mark.parametrize("row", MATERIAL_ROWS, ids=ids(MATERIAL_ROWS))
def test_the_group_has_each_rows_inputs_with_its_default_range_and_description(made, row):
    interface = group_inputs(made[1].node_tree)
    expected = material_params.socket_values(**{row.keyword: row.default})
    for name in row.sockets:
        item = interface[name]
        assert _value(item) == pytest.approx(expected[name], abs=FLOAT32_TOLERANCE)
        assert _value(made[1].inputs[name]) == pytest.approx(expected[name], abs=FLOAT32_TOLERANCE)
    if row.kind == parameter.TERMS:
        assert [interface[item.socket].description for item in row.items] == [item.description for item in row.items]
    else:
        assert interface[row.socket].description == row.tooltip
    if row.kind == parameter.REAL:
        item = interface[row.socket]
        assert (item.min_value, item.max_value) == (row.minimum, row.ui_options["soft_max"])


def test_the_group_has_no_input_the_table_does_not_declare_but_the_normal(made):
    declared = {socket for row in MATERIAL_ROWS for socket in row.sockets}
    assert set(group_inputs(made[1].node_tree)) == declared | {"Normal"}


@pytest.mark.parametrize("row", MATERIAL_ROWS, ids=ids(MATERIAL_ROWS))
def test_the_api_takes_each_material_keyword_and_refuses_a_bad_value(api, made, row):
    material, node = made
    api.update_blinn_phong_material(material, **{row.keyword: row.default})
    before = inputs_of(node)
    bad = bad_input.OF_KIND[row.kind]
    with pytest.raises(ValueError, match="^" + bad_input.named(row.keyword, bad, "expected")):
        api.update_blinn_phong_material(material, **{row.keyword: bad})
    with pytest.raises(ValueError, match="^" + bad_input.named(row.keyword, bad, "expected")):
        api.blinn_phong_material("Refused", scene=bpy.context.scene, **{row.keyword: bad})
    assert inputs_of(node) == before
    assert "Refused" not in bpy.data.materials


@pytest.mark.parametrize("row", PASS_ROWS, ids=ids(PASS_ROWS))
def test_the_api_takes_each_pass_keyword_and_refuses_a_bad_value(api, scene, row):
    helpers.standard_view(scene)
    api.color_pass(scene, **{row.keyword: row.default})
    before = dict(color_pass.state(scene)["settings"])
    assert before[row.keyword] == row.default
    bad = bad_input.OF_KIND[row.kind]
    with pytest.raises(ValueError, match="^" + bad_input.named(row.keyword, bad, "expected")):
        api.color_pass(scene, **{row.keyword: bad})
    assert color_pass.state(scene)["settings"] == before


class RecordingLayout:
    """Stands in for UILayout: records (data, property, text) of every prop drawn."""

    def __init__(self, log):
        self.log = log
        self.use_property_split = self.use_property_decorate = self.active = self.enabled = True

    def _child(self, *_args, **_keywords):
        return RecordingLayout(self.log)

    row = column = split = box = _child

    def prop(self, data, path, text=None, **_keywords):
        self.log.append((data, path, text))

    def operator(self, *_args, **_keywords):
        return types.SimpleNamespace()

    def menu(self, *_args, **_keywords):
        pass

    def label(self, **_keywords):
        pass

    def separator(self, **_keywords):
        pass


def drawn(panel_classes, context):
    log = []
    for panel_class in panel_classes:
        assert panel_class.poll(context)
        panel_class.draw(types.SimpleNamespace(layout=RecordingLayout(log)), context)
    return log


def test_the_material_panels_draw_every_row_with_its_label(api, scene, made):
    material, node = made
    context = types.SimpleNamespace(scene=scene, object=helpers.add_sphere(scene, material), material=material)
    log = drawn((panels.SHADING_LAB_PT_material_coefficients, panels.SHADING_LAB_PT_material_terms,
                 panels.SHADING_LAB_PT_material_options), context)
    texts = {}
    for data, path, text in log:
        assert path == "default_value" and data.node == node
        texts.setdefault(data.name, []).append(text)
    for row in MATERIAL_ROWS:
        if row.kind == parameter.TERMS:
            assert {item.socket: texts[item.socket] for item in row.items} == {item.socket: [item.label]
                                                                               for item in row.items}
        elif row.draw == "either_or":
            assert sorted(texts[row.socket]) == sorted(item.label for item in row.items)
        else:
            assert texts[row.socket] == [row.label]
    assert set(texts) == {socket for row in MATERIAL_ROWS for socket in row.sockets}


def test_the_color_pass_panel_and_properties_hold_every_pass_row(api, scene):
    helpers.standard_view(scene)
    api.color_pass(scene, encoding="DIFFERENCE", deficiency="DEUTAN", storage_bits=5, compare=0.3)
    settings = scene.shading_lab_pass_settings
    log = drawn((panels.SHADING_LAB_PT_color_pass,), types.SimpleNamespace(scene=scene))
    assert {path for data, path, _ in log if data == settings} >= set(ids(PASS_ROWS))
    for row in PASS_ROWS:
        rna = settings.bl_rna.properties[row.keyword]
        assert (rna.name, rna.description) == (row.label, row.tooltip)
        if row.kind == parameter.CHOICE:
            assert [(item.identifier, item.name, item.description) for item in rna.enum_items] == \
                   list(parameter.enum_items(row))


def test_the_preferences_hold_the_rows_marked_preference_with_the_tables_defaults():
    rna = preferences.SHADING_LAB_AddonPreferences.bl_rna
    for row in MATERIAL_ROWS + PASS_ROWS:
        assert (row.keyword in rna.properties) == row.preference, row.keyword
        if not row.preference:
            continue
        prop = rna.properties[row.keyword]
        assert prop.name == row.label
        if row.kind == parameter.CHOICE:
            assert prop.default == (parameter.NONE if row.default is None else row.default)
            assert [item.identifier for item in prop.enum_items] == [item.identifier for item in row.items]
        elif row.kind == parameter.COLOR:
            assert tuple(prop.default_array) == pytest.approx(row.default, abs=FLOAT32_TOLERANCE)
        else:
            assert prop.default == pytest.approx(row.default, abs=FLOAT32_TOLERANCE)


def test_fresh_preferences_make_what_the_api_makes():
    prefs = preferences.get(bpy.context)
    keywords = prefs.material_keywords()
    assert list(keywords) == [row.keyword for row in MATERIAL_ROWS if row.preference]
    for row in MATERIAL_ROWS:
        if row.preference:
            assert keywords[row.keyword] == pytest.approx(row.default, abs=FLOAT32_TOLERANCE)
    settings = prefs.pass_settings()
    assert settings.keys() == pass_params.DEFAULTS.keys()
    for key, default in pass_params.DEFAULTS.items():
        assert settings[key] == (default if default is None or isinstance(default, str)
                                 else pytest.approx(default, abs=FLOAT32_TOLERANCE))


def test_the_presets_the_ui_saves_store_every_row_that_is_not_excluded(made):
    order = [socket.name for socket in made[1].inputs]
    kept = [socket for row in MATERIAL_ROWS if not row.preset_exclusion for socket in row.sockets]
    assert list(operators.PRESET_SOCKETS) == sorted(kept, key=order.index)
    assert operators.SHADING_LAB_OT_material_preset_add.preset_values == [
        f"node.inputs[{name!r}].default_value" for name in operators.PRESET_SOCKETS]
