"""Re-light Under Scene Light (api.relight_from_scene_light, addon/scene/reflectance.py, the
Material tab's Color from Spectrum subpanel): every coefficient set from a reflectance is
re-evaluated under the spectrum the scene's lights remember, as reflectance_color gives it for
that spectrum; which lights count; bad scenes change nothing; the button's undo. Its greyed-out
reasons are in tests/test_operators.py with every other button's."""

import json

import bpy
import numpy as np
import pytest

import bad_input
import helpers
from conftest import extension_module
from test_undo import assert_undo_and_redo, button

scene_spectral = extension_module("addon.scene.spectral")
materials = extension_module("addon.scene.materials")
material_params = extension_module("addon.params.material")

OHTA = "ColorChecker N Ohta"
TOLERANCE_EXACT = 1e-6  # the bound: colour sockets hold float32 (0.5 ulp of values <= 2 is 1.2e-7)
# (orange under A or FL2 reflects a colour outside Rec.709: its negative blue is set as 0, as
# material_color_from_spectrum sets it, hence np.maximum(..., 0) below)


def socket(material, keyword):
    return tuple(materials.group_node(material).inputs[material_params.BY_KEYWORD[keyword].socket].default_value)[:3]


def light_spectrum(light):
    record = json.loads(light.data[scene_spectral.SPECTRUM_KEY])
    return record["wavelengths"], record["values"]


@pytest.fixture
def spectral_scene(api, scene):
    """Two Blinn-Phong spheres with coefficients from reflectances under D65, and a sun."""
    orange = api.blinn_phong_material("Orange", scene=scene)
    api.material_color_from_spectrum(orange, reflectance=f"{OHTA}/orange")
    api.material_color_from_spectrum(orange, reflectance=f"{OHTA}/cyan", term="SPECULAR")
    purple = api.blinn_phong_material("Purple", scene=scene)
    api.material_color_from_spectrum(purple, reflectance=f"{OHTA}/purple", term="AMBIENT")
    helpers.add_sphere(scene, orange, name="Orange Sphere")
    helpers.add_sphere(scene, purple, name="Purple Sphere", location=(2.5, 0.0, 0.0))
    sun = helpers.add_light(scene, "SUN", name="Sun")
    return scene, sun, orange, purple


@pytest.mark.parametrize("source", [{"illuminant": "A"}, {"illuminant": "FL2"}, {"temperature": 3000.0}, "CSV"])
def test_each_coefficient_is_the_reflectance_color_under_the_lights_spectrum(api, spectral_scene, tmp_path, source):
    scene, sun, orange, purple = spectral_scene
    if source == "CSV":
        path = tmp_path / "led.csv"
        path.write_text("wavelength,power\n380,0\n440,1\n460,0.2\n560,0.6\n700,0.1\n780,0\n")
        source = {"spd_csv": str(path)}
    api.light_color_from_spectrum(sun, **source)
    changed = api.relight_from_scene_light(scene)
    spectrum = light_spectrum(sun)
    expected = {(orange, "DIFFUSE"): f"{OHTA}/orange", (orange, "SPECULAR"): f"{OHTA}/cyan",
                (purple, "AMBIENT"): f"{OHTA}/purple"}
    assert [(material, term) for material, term, _color in changed] == list(expected)
    for (material, term), reflectance in expected.items():
        exact = api.reflectance_color(reflectance, illuminant=spectrum)
        keyword = {"DIFFUSE": "diffuse", "SPECULAR": "specular", "AMBIENT": "ambient"}[term]
        np.testing.assert_allclose(socket(material, keyword), np.maximum(exact, 0), rtol=0, atol=TOLERANCE_EXACT)
        record = json.loads(material[scene_spectral.SPECTRUM_KEY])[term]
        assert record["reflectance"]["source"] == reflectance
        assert record["illuminant"]["source"] == next(iter(source.values()))
        assert (record["illuminant"]["wavelengths"], record["illuminant"]["values"]) == spectrum


def test_a_named_illuminant_gives_what_the_name_gives(api, spectral_scene):
    """The light's remembered spectrum is the illuminant's own: the same kd as asking by name."""
    scene, sun, orange, _purple = spectral_scene
    api.light_color_from_spectrum(sun, illuminant="A")
    api.relight_from_scene_light(scene)
    kd = api.reflectance_color(f"{OHTA}/orange", illuminant="A")
    np.testing.assert_allclose(socket(orange, "diffuse"), np.maximum(kd, 0), rtol=0, atol=TOLERANCE_EXACT)


def test_lights_with_one_spectrum_hidden_and_plain_lights(api, spectral_scene):
    """Lights sharing one spectrum are fine; a light hidden from renders, or one without a
    spectrum, does not count."""
    scene, sun, orange, _purple = spectral_scene
    api.light_color_from_spectrum(sun, illuminant="FL2")
    api.light_color_from_spectrum(helpers.add_light(scene, "POINT", name="Lamp"), illuminant="FL2", scale="Y")
    hidden = helpers.add_light(scene, "SPOT", name="Hidden")
    api.light_color_from_spectrum(hidden, illuminant="A")
    hidden.hide_render = True
    helpers.add_light(scene, "AREA", name="Plain", color=(0.2, 0.4, 1.0))
    api.relight_from_scene_light(scene)
    kd = api.reflectance_color(f"{OHTA}/orange", illuminant="FL2")
    np.testing.assert_allclose(socket(orange, "diffuse"), np.maximum(kd, 0), rtol=0, atol=TOLERANCE_EXACT)


def test_a_material_no_object_of_the_scene_uses_is_left_alone(api, spectral_scene):
    scene, sun, _orange, _purple = spectral_scene
    elsewhere = api.blinn_phong_material("Elsewhere", scene=scene)
    api.material_color_from_spectrum(elsewhere, reflectance=f"{OHTA}/orange")
    before = elsewhere[scene_spectral.SPECTRUM_KEY], socket(elsewhere, "diffuse")
    api.light_color_from_spectrum(sun, illuminant="A")
    api.relight_from_scene_light(scene)
    assert (elsewhere[scene_spectral.SPECTRUM_KEY], socket(elsewhere, "diffuse")) == before


def state():
    return {m.name: (m.get(scene_spectral.SPECTRUM_KEY), helpers.dump_tree(m.node_tree)) for m in bpy.data.materials}


@pytest.mark.parametrize("situation, allowed", [
    ("no spectral light", r"no light it renders has a color from a spectrum \(light_color_from_spectrum\)"),
    ("two spectra", r"its lights 'Lamp' \(FL2\), 'Sun' \(A\) have different spectra"),
    ("no material", "none of its Blinn-Phong materials has a color from a reflectance spectrum"),
])
def test_a_scene_that_cannot_be_relit_raises_naming_it_and_changes_nothing(api, spectral_scene, situation, allowed):
    scene, sun, orange, purple = spectral_scene
    if situation != "no spectral light":
        api.light_color_from_spectrum(sun, illuminant="A")
    if situation == "two spectra":
        api.light_color_from_spectrum(helpers.add_light(scene, "POINT", name="Lamp"), illuminant="FL2")
    if situation == "no material":
        for material in (orange, purple):
            del material[scene_spectral.SPECTRUM_KEY]
    before = state()
    with pytest.raises(ValueError, match=bad_input.named("scene", scene.name, allowed)):
        api.relight_from_scene_light(scene)
    assert state() == before


def test_the_button_relights_and_is_undone(api, spectral_scene):
    scene, sun, orange, _purple = spectral_scene
    api.light_color_from_spectrum(sun, illuminant="A")
    bpy.ops.ed.undo_push(message="spectral scene")
    assert bpy.ops.shading_lab.relight_from_scene_light.poll()
    assert_undo_and_redo(lambda: button("relight_from_scene_light"))
    np.testing.assert_allclose(socket(bpy.data.materials["Orange"], "diffuse"),
                               np.maximum(api.reflectance_color(f"{OHTA}/orange", illuminant="A"), 0), rtol=0,
                               atol=TOLERANCE_EXACT)
    assert not bpy.ops.shading_lab.relight_from_scene_light.poll()  # now already under A


def test_the_subpanel_offers_the_button(api, spectral_scene):
    from test_ui import context_for, draw

    scene, _sun, orange, _purple = spectral_scene
    obj = bpy.data.objects["Orange Sphere"]
    log = draw(extension_module("addon.ui.panels").SHADING_LAB_PT_material_spectrum,
               context_for(scene, obj=obj, material=orange))
    assert log[1] == ("operator", "shading_lab.relight_from_scene_light", None)
