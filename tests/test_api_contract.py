"""The README's API table is a contract: each row's signature is the function's (names, order,
keyword-only marker, the defaults it writes), update_blinn_phong_material changes each keyword
as blinn_phong_material sets it, a material's switches default as the shading model's table
says, and set_classic_light writes the datablock that objects share."""

import ast
import inspect
import pathlib
import re

import bpy
import pytest

import helpers
from conftest import extension_module

materials = extension_module("addon.scene.materials")

README = pathlib.Path(__file__).resolve().parents[1] / "README.md"
SAME_KEYWORDS = ("**the same keywords", "**blinn_phong_material's keywords")
"""How the README writes "the keywords of blinn_phong_material"."""


def readme_api_rows():
    """(name, [parameter text, ...]) for each row of the README's API table."""
    rows = []
    for line in README.read_text().splitlines():
        found = re.fullmatch(r"\| `(\w+)\((.*)\)` \| .* \|", line)
        if found:
            rows.append((found[1], split_parameters(found[2])))
    return rows


def split_parameters(text):
    """Split a parameter list at its top-level commas (defaults may be tuples)."""
    parts, depth, current = [], 0, ""
    for character in text:
        depth += character in "([{"
        depth -= character in ")]}"
        if character == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += character
    return [part for part in [*parts, current.strip()] if part]


def test_the_readme_api_table_lists_every_public_function(api):
    public = {name for name, value in vars(api).items() if inspect.isfunction(value) and not name.startswith("_")}
    assert {name for name, _parameters in readme_api_rows()} == public


@pytest.mark.parametrize("name, parameters", readme_api_rows(), ids=[row[0] for row in readme_api_rows()])
def test_each_readme_signature_is_the_functions(api, name, parameters):
    signature = inspect.signature(getattr(api, name))
    actual = list(signature.parameters.values())
    same = [part for part in parameters if part in SAME_KEYWORDS]
    parameters = [part for part in parameters if part not in SAME_KEYWORDS]
    keyword_only = False
    index = 0
    for part in parameters:
        if part == "*":
            keyword_only = True
            continue
        parameter_name, _, default = part.partition("=")
        assert index < len(actual), f"{name}: the README lists {parameter_name!r}, the function has no more"
        parameter = actual[index]
        index += 1
        assert parameter.name == parameter_name, (name, parameter.name, parameter_name)
        expected_kind = inspect.Parameter.KEYWORD_ONLY if keyword_only else inspect.Parameter.POSITIONAL_OR_KEYWORD
        assert parameter.kind == expected_kind, (name, parameter_name)
        if default:  # a parameter the README writes without one may have any default
            assert parameter.default == ast.literal_eval(default), (name, parameter_name)
    rest = actual[index:]
    if same:
        keywords = [p.name for p in inspect.signature(api.blinn_phong_material).parameters.values()
                    if p.kind == inspect.Parameter.KEYWORD_ONLY and p.name != "scene"]
        named = [p.name for p in rest if p.kind == inspect.Parameter.KEYWORD_ONLY]
        assert named == keywords or [p.kind for p in rest] == [inspect.Parameter.VAR_KEYWORD], (name, rest)
    else:
        assert rest == [], f"{name}: parameters the README does not list: {[p.name for p in rest]}"


NEW_VALUES = dict(ambient=(0.3, 0.2, 0.1), ambient_light=(0.5, 0.6, 0.7), diffuse=(0.1, 0.5, 0.9),
                  specular=(0.9, 0.4, 0.2), shininess=7.5, emission=(0.05, 0.1, 0.0), units="PHYSICAL",
                  specular_model="PHONG", gate_specular=True, normalize=True, shading_space="GAMMA",
                  viewer="INFINITE", two_sided=False, terms=("DIFFUSE",))


def inputs(material):
    node = materials.group_node(material)
    return {socket.name: tuple(socket.default_value) if hasattr(socket.default_value, "__len__")
            else socket.default_value for socket in node.inputs if hasattr(socket, "default_value")}


def test_new_values_cover_every_keyword(api):
    keywords = [p.name for p in inspect.signature(api.blinn_phong_material).parameters.values()
                if p.kind == inspect.Parameter.KEYWORD_ONLY and p.name != "scene"]
    assert sorted(NEW_VALUES) == sorted(keywords)


@pytest.mark.parametrize("keyword", NEW_VALUES)
def test_update_changes_each_keyword_as_a_new_material_sets_it(api, scene, keyword):
    material = api.blinn_phong_material("Updated", scene=scene)
    default = inputs(material)
    api.update_blinn_phong_material(material, **{keyword: NEW_VALUES[keyword]})
    made = api.blinn_phong_material("Made", scene=scene, **{keyword: NEW_VALUES[keyword]})
    assert inputs(material) == inputs(made) != default


SWITCH_DEFAULTS = {  # the shading model's table: group input -> its default
    "Phong": False, "Gate Specular": False, "Normalize": False, "Physical Units": False, "Gamma Space": False,
    "Infinite Viewer": False, "Two-Sided": True, "Use Ambient": True, "Use Diffuse": True, "Use Specular": True,
}


def test_switches_default_as_the_readme_table_says(api, scene):
    made = inputs(api.blinn_phong_material(scene=scene))
    assert {name: made[name] for name in SWITCH_DEFAULTS} == SWITCH_DEFAULTS


def test_set_classic_light_writes_the_datablock_objects_share(api, scene):
    first = helpers.add_light(scene, "POINT", name="First")
    second = bpy.data.objects.new("Second", first.data)
    scene.collection.objects.link(second)
    api.set_classic_light(first, intensity=2.5, constant=0.5, linear=0.25, quadratic=0.125)
    assert {key: second.data[key] for key in ("shading_lab_intensity", "shading_lab_constant", "shading_lab_linear",
                                              "shading_lab_quadratic")} == {
        "shading_lab_intensity": 2.5, "shading_lab_constant": 0.5, "shading_lab_linear": 0.25,
        "shading_lab_quadratic": 0.125}
