"""Color from Spectrum in the Material tab (addon/ui/spectral_operators.py, panels.py,
spectrum_previews.py): the button sets the coefficient the API sets and says so in the UI's words,
the panel shows each coefficient set from a spectrum with its color and the reflectance's
picture (addon/maths/spectrum_plot.py's, as an icon, not a datablock). Undo and the greyed-out
reasons are in tests/test_undo.py and tests/test_operators.py with every other button."""

import types

import bpy
import numpy as np
import pytest

from conftest import extension_module
from test_ui import context_for, draw
import helpers

panels = extension_module("addon.ui.panels")
spectral_operators = extension_module("addon.ui.spectral_operators")
spectrum_previews = extension_module("addon.ui.spectrum_previews")
spectrum_plot = extension_module("addon.maths.spectrum_plot")
colour_science = extension_module("addon.maths.colour_science")
materials = extension_module("addon.scene.materials")
material_params = extension_module("addon.params.material")

OHTA = "ColorChecker N Ohta"
TOLERANCE_FLOAT32 = 1e-6  # colour sockets hold float32
TOLERANCE_CODE = 1  # a preview keeps 8-bit pixels: Blender's float -> byte rounding may differ by one code


@pytest.fixture
def sphere(api, scene):
    material = api.blinn_phong_material("BP", scene=scene)
    obj = helpers.add_sphere(scene, material, name="Sphere")
    bpy.context.view_layer.objects.active = obj
    return obj, material


def run(**properties):
    return bpy.ops.shading_lab.material_color_from_spectrum("EXEC_DEFAULT", **properties)


def diffuse(material):
    socket = material_params.BY_KEYWORD["diffuse"].socket
    return tuple(materials.group_node(material).inputs[socket].default_value)[:3]


def test_the_checkers_are_colour_sciences_with_the_lecture_s_first(sphere):
    items = spectral_operators._checker_items(None, None)
    assert [item[0] for item in items][0] == OHTA
    assert sorted(item[0] for item in items) == sorted(colour_science.import_colour().SDS_COLOURCHECKERS)


def test_a_patch_sets_the_api_s_colour(api, sphere):
    _obj, material = sphere
    assert run(checker=OHTA, patch="purple", illuminant="FL2") == {"FINISHED"}
    expected = api.reflectance_color(f"{OHTA}/purple", illuminant="FL2")
    np.testing.assert_allclose(diffuse(material), expected, rtol=0, atol=TOLERANCE_FLOAT32)


def test_a_csv_file_sets_the_colour_clipped_at_zero(api, sphere, tmp_path):
    _obj, material = sphere
    path = tmp_path / "green.csv"
    path.write_text("wavelength,reflectance\n380,0\n519,0\n520,1\n540,1\n541,0\n780,0\n")
    assert run(source="CSV", filepath=str(path), term="DIFFUSE") == {"FINISHED"}
    exact = api.reflectance_color(str(path))
    np.testing.assert_allclose(diffuse(material), (0.0, exact[1], 0.0), rtol=0, atol=TOLERANCE_FLOAT32)


@pytest.mark.parametrize("text, said", [
    ("380,0.5\n780,1.5\n", "Cannot use 'bad.csv': "),
    ("780,0.5\n380,0.5\n", "Cannot use 'bad.csv': "),
])
def test_a_bad_csv_file_changes_nothing_and_says_why(sphere, tmp_path, text, said):
    _obj, material = sphere
    path = tmp_path / "bad.csv"
    path.write_text(text)
    before = diffuse(material), dict(material.items()).keys()
    with pytest.raises(RuntimeError, match="Error: " + said):
        run(source="CSV", filepath=str(path))
    assert (diffuse(material), dict(material.items()).keys()) == before


def test_no_csv_file_chosen_says_so(sphere):
    with pytest.raises(RuntimeError, match="Error: Choose a CSV file"):
        run(source="CSV", filepath="")


def test_the_panel_shows_each_coefficient_with_its_colour_and_spectrum(api, scene, sphere):
    obj, material = sphere
    api.material_color_from_spectrum(material, reflectance=f"{OHTA}/orange", illuminant="A")
    api.material_color_from_spectrum(material, reflectance=f"{OHTA}/cyan", term="SPECULAR")
    log = draw(panels.SHADING_LAB_PT_material_spectrum, context_for(scene, obj=obj, material=material))
    assert log[0] == ("operator", "shading_lab.material_color_from_spectrum", None)
    assert ("label", "Diffuse (kd): orange under A") in log and ("label", "Specular (ks): cyan under D65") in log
    assert [entry[1] for entry in log if entry[0] == "prop"] == ["default_value", "default_value"]
    assert [entry[0] for entry in log].count("icon") == 2
    assert {f"{material.name_full}/DIFFUSE", f"{material.name_full}/SPECULAR"} <= set(spectrum_previews._collection)
    preview = spectrum_previews._collection[f"{material.name_full}/DIFFUSE"]
    sd = colour_science.import_colour().SDS_COLOURCHECKERS[OHTA]["orange"]
    expected = spectrum_plot.labelled_spectrum_plot(sd.wavelengths, sd.values, diffuse(material))
    assert tuple(preview.image_size) == (expected.shape[1], expected.shape[0])
    stored = np.array(preview.image_pixels_float).reshape(expected.shape)
    assert np.abs(np.round(stored * 255) - np.round(expected[::-1] * 255)).max() <= TOLERANCE_CODE


def test_the_panel_is_not_shown_for_a_material_without_blinn_phong(scene):
    user = bpy.data.materials.new("User")
    obj = helpers.add_plane(scene, user, name="Cube")
    assert draw(panels.SHADING_LAB_PT_material_spectrum, context_for(scene, obj=obj, material=user)) is None


@pytest.mark.parametrize("cls", spectral_operators.DIALOGS, ids=lambda cls: cls.bl_idname)
def test_each_dialog_draws_the_fields_of_its_source(cls):
    """The dialog shows the source, that source's own fields, then the rest, each a property
    of the operator; every source of the Source menu has its fields."""
    properties = getattr(bpy.ops.shading_lab, cls.bl_idname.split(".")[1]).get_rna_type().properties
    sources = [item.identifier for item in properties["source"].enum_items]
    assert sorted(cls.FIELDS) == sorted(sources)
    for source in sources:
        drawn = []
        layout = types.SimpleNamespace(prop=lambda _data, name: drawn.append(name), use_property_split=False)
        # the fields part every spectrum dialog shares (the light's adds its preview and note below it)
        spectral_operators._SpectrumDialog.draw(
            types.SimpleNamespace(layout=layout, source=source, FIELDS=cls.FIELDS, AFTER=cls.AFTER), None)
        assert drawn[0] == "source" and all(name in properties for name in drawn)
        assert set(cls.FIELDS[source]) <= set(drawn) and not set(drawn) & (
            {field for other in sources if other != source for field in cls.FIELDS[other]} - set(cls.FIELDS[source]))
