"""Bad input raises ValueError naming the parameter and its value (``name=repr(value)``) and
what is allowed, and leaves bpy.data exactly as it was; an unknown keyword is a TypeError."""

import math

import bpy
import pytest

import bad_input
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
    with pytest.raises(ValueError, match=bad_input.named(keyword, value, "expected")):
        api.blinn_phong_material(scene=lit_scene, **{keyword: value})
    assert snapshot() == before


@pytest.mark.parametrize("keyword,value", BAD_MATERIAL_KEYWORDS)
def test_update_rejects(api, lit_scene, keyword, value):
    material = api.blinn_phong_material(scene=lit_scene)
    before = snapshot()
    with pytest.raises(ValueError, match=bad_input.named(keyword, value, "expected")):
        api.update_blinn_phong_material(material, **{keyword: value})
    assert snapshot() == before


def test_update_needs_a_blinn_phong_material(api, lit_scene):
    plain = bpy.data.materials.new("Plain")
    with pytest.raises(ValueError, match=bad_input.named("material", "Plain", "has no Shading Lab Blinn-Phong node")):
        api.update_blinn_phong_material(plain, shininess=4.0)


ALLOWED_KEYWORDS = ("ambient, ambient_light, diffuse, specular, shininess, emission, units, specular_model, "
                    "gate_specular, normalize, shading_space, viewer, two_sided, terms")


def test_unknown_keyword_is_a_type_error_listing_the_keywords_and_changes_nothing(api, lit_scene):
    material = api.blinn_phong_material(scene=lit_scene, shininess=8.0)
    plain = bpy.data.materials.new("Plain")
    tree_before, before = helpers.dump_tree(material.node_tree), snapshot()
    message = "unknown keyword argument\\(s\\) 'shine'; the keywords are " + ALLOWED_KEYWORDS + "$"
    with pytest.raises(TypeError, match=message):
        api.update_blinn_phong_material(material, shininess=64.0, shine=64.0)
    with pytest.raises(TypeError, match="unknown keyword argument\\(s\\) 'colour', 'gloss'; the keywords are"):
        api.update_blinn_phong_material(material, gloss=2, colour=(1, 0, 0))
    with pytest.raises(TypeError, match="unexpected keyword argument 'colour'"):  # Python's own: named keywords
        api.blinn_phong_material(scene=lit_scene, colour=(1, 0, 0))
    with pytest.raises(TypeError, match=message):
        api.convert_material(plain, scene=lit_scene, shine=1.0)
    assert helpers.dump_tree(material.node_tree) == tree_before
    assert snapshot() == before


BAD_LIGHT_KEYWORDS = [
    ("intensity", -1.0), ("intensity", NAN), ("intensity", INF), ("constant", -0.5), ("linear", INF),
    ("quadratic", NAN), ("intensity", "1"),
]


@pytest.fixture(params=helpers.LIGHT_TYPES)
def light(request, scene):
    """A light of each type."""
    return helpers.add_stage_light(scene, request.param)


@pytest.mark.parametrize("keyword,value", BAD_LIGHT_KEYWORDS)
def test_set_classic_light_rejects(api, scene, light, keyword, value):
    api.blinn_phong_material(scene=scene)
    before = snapshot()
    with pytest.raises(ValueError, match=bad_input.named(keyword, value, "expected a finite real number >= 0")):
        api.set_classic_light(light, **{keyword: value})
    assert snapshot() == before


def test_set_classic_light_rejects_zero_attenuation_and_non_lights(api, scene, light):
    api.blinn_phong_material(scene=scene)
    mesh = helpers.add_plane(scene)
    before = snapshot()
    with pytest.raises(ValueError, match=bad_input.named("constant", 0.0) + ", " + bad_input.named("linear", 0)
                       + ", " + bad_input.named("quadratic", 0.0, "expected at least one attenuation constant > 0")):
        api.set_classic_light(light, constant=0.0, linear=0, quadratic=0.0)
    with pytest.raises(ValueError, match=bad_input.named("light_object", mesh.name, "is a MESH, expected a light")):
        api.set_classic_light(mesh)
    with pytest.raises(ValueError, match=bad_input.named("light_object", light.data.name,
                                                         f"is a {light.data.type}, expected a light object")):
        api.set_classic_light(light.data)
    with pytest.raises(ValueError, match=bad_input.named("light_object", None, "is a NoneType")):
        api.set_classic_light(None)
    assert snapshot() == before


@pytest.mark.parametrize("keywords,param", [
    ({"temperature": -1.0}, "temperature"), ({"illuminant": "D99"}, "illuminant"),
    ({"illuminant": "A", "scale": "MIN"}, "scale"),
])
def test_light_color_from_spectrum_rejects(api, scene, light, keywords, param):
    before = snapshot()
    with pytest.raises(ValueError, match=bad_input.named(param, keywords[param], "expected")):
        api.light_color_from_spectrum(light, **keywords)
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
    with pytest.raises(ValueError, match=bad_input.named("material", "Library Material", "is linked from library")):
        api.update_blinn_phong_material(linked_material, shininess=2.0)
    with pytest.raises(ValueError, match=bad_input.named("scene", linked_scene.name, "is linked from library")):
        api.blinn_phong_material(scene=linked_scene)
    assert snapshot() == before
