"""Bad input raises ValueError naming the parameter, and leaves bpy.data exactly as it was."""

import math

import bpy
import pytest

import helpers

NAN, INF = math.nan, math.inf


def snapshot():
    """Every datablock's name, and every light's and group node's custom and input values."""
    state = {}
    for attribute in dir(bpy.data):
        collection = getattr(bpy.data, attribute, None)
        if isinstance(collection, bpy.types.bpy_prop_collection) and attribute not in ("window_managers", "screens",
                                                                                         "workspaces"):
            state[attribute] = sorted(item.name for item in collection)
    state["light props"] = {light.name: dict(light.items()) for light in bpy.data.lights}
    state["materials"] = {
        material.name: [(n.name, [(s.name, tuple(s.default_value) if hasattr(s.default_value, "__len__")
                                   else s.default_value) for s in n.inputs if hasattr(s, "default_value")])
                        for n in material.node_tree.nodes] if material.node_tree else None
        for material in bpy.data.materials
    }
    return state


BAD_MATERIAL_KEYWORDS = [
    ("shininess", -1.0), ("shininess", NAN), ("shininess", INF), ("shininess", "32"),
    ("diffuse", (NAN, 0.5, 0.5)), ("diffuse", (INF, 0.5, 0.5)), ("ambient", (-0.1, 0.0, 0.0)),
    ("specular", (0.5, 0.5)), ("ambient_light", (1, 1, 1, 1)), ("emission", "red"), ("diffuse", 0.5),
    ("units", "WATTS"), ("specular_model", "COOK_TORRANCE"), ("shading_space", "sRGB"),
    ("viewer", "ORTHO"), ("terms", ("AMBIENT", "GLOW")), ("terms", "AMBIENT"), ("two_sided", 1),
    ("gate_specular", "yes"), ("normalize", None),
]


@pytest.fixture
def lit_scene(scene):
    helpers.add_light(scene, "POINT", location=(1.0, 1.0, 1.0))
    return scene


@pytest.mark.parametrize("keyword,value", BAD_MATERIAL_KEYWORDS)
def test_blinn_phong_material_rejects(api, lit_scene, keyword, value):
    before = snapshot()
    with pytest.raises(ValueError, match=keyword):
        api.blinn_phong_material(scene=lit_scene, **{keyword: value})
    assert snapshot() == before


@pytest.mark.parametrize("keyword,value", BAD_MATERIAL_KEYWORDS)
def test_update_rejects(api, lit_scene, keyword, value):
    material = api.blinn_phong_material(scene=lit_scene)
    before = snapshot()
    with pytest.raises(ValueError, match=keyword):
        api.update_blinn_phong_material(material, **{keyword: value})
    assert snapshot() == before


def test_update_needs_a_blinn_phong_material(api, lit_scene):
    plain = bpy.data.materials.new("Plain")
    with pytest.raises(ValueError, match="material"):
        api.update_blinn_phong_material(plain, shininess=4.0)


BAD_LIGHT_KEYWORDS = [
    ("intensity", -1.0), ("intensity", NAN), ("intensity", INF), ("constant", -0.5), ("linear", INF),
    ("quadratic", NAN), ("intensity", "1"),
]


@pytest.mark.parametrize("keyword,value", BAD_LIGHT_KEYWORDS)
def test_set_classic_light_rejects(api, lit_scene, keyword, value):
    light = lit_scene.objects["Point"]
    before = snapshot()
    with pytest.raises(ValueError, match=keyword):
        api.set_classic_light(light, **{keyword: value})
    assert snapshot() == before


def test_set_classic_light_rejects_zero_attenuation_and_non_lights(api, lit_scene):
    light = lit_scene.objects["Point"]
    mesh = helpers.add_plane(lit_scene)
    before = snapshot()
    with pytest.raises(ValueError, match="constant=linear=quadratic=0"):
        api.set_classic_light(light, constant=0.0, linear=0.0, quadratic=0.0)
    with pytest.raises(ValueError, match="light_object"):
        api.set_classic_light(mesh)
    with pytest.raises(ValueError, match="light_object"):
        api.set_classic_light(None)
    assert snapshot() == before


def test_linked_material_and_scene_are_refused(api, lit_scene, tmp_path):
    library = tmp_path / "library.blend"
    api.blinn_phong_material("Library Material", scene=lit_scene).use_fake_user = True
    bpy.ops.wm.save_as_mainfile(filepath=str(library), copy=True)
    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    with bpy.data.libraries.load(str(library), link=True) as (source, target):
        target.materials = ["Library Material"]
        target.scenes = [source.scenes[0]]
    linked_material = bpy.data.materials["Library Material"]
    linked_scene = next(s for s in bpy.data.scenes if s.library is not None)
    before = snapshot()
    with pytest.raises(ValueError, match="material.*linked"):
        api.update_blinn_phong_material(linked_material, shininess=2.0)
    with pytest.raises(ValueError, match="scene.*linked"):
        api.blinn_phong_material(scene=linked_scene)
    assert snapshot() == before
