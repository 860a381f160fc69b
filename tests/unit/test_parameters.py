"""The parameter tables (addon/params), without Blender: every row is complete and
consistent, its check refuses a bad value with the README's ``name=repr(value): ...``
message, and the bpy-free consumers know every row: the batch axes and their help, and the
bundled material presets. tests/test_parameter_table.py checks the Blender consumers."""

import pathlib
import re

import pytest

import bad_input
from shading_lab.addon.batch import arguments, grid
from shading_lab.addon.maths import cvd, srgb
from shading_lab.addon.params import color_pass, material, parameter

PRESETS = pathlib.Path(__file__).resolve().parents[2] / "addon" / "ui" / "presets" / "shading_lab" / "material"
MATERIAL_ROWS = material.MATERIAL
PASS_ROWS = color_pass.COLOR_PASS
ALL_ROWS = MATERIAL_ROWS + PASS_ROWS

# What the API documents (README's API table and api.py's signatures in 0.2.0), typed here by
# hand so that the tables cannot drift from the contract.
API_MATERIAL_DEFAULTS = {
    "ambient": (0.1, 0.1, 0.1), "ambient_light": (1.0, 1.0, 1.0), "diffuse": (0.8, 0.8, 0.8),
    "specular": (0.5, 0.5, 0.5), "shininess": 32.0, "emission": (0.0, 0.0, 0.0), "units": "CLASSIC",
    "specular_model": "BLINN_PHONG", "gate_specular": False, "normalize": False, "shading_space": "LINEAR",
    "viewer": "LOCAL", "two_sided": True, "terms": ("AMBIENT", "DIFFUSE", "SPECULAR"),
}
API_PASS_DEFAULTS = {
    "encoding": "SRGB", "gamma": 2.2, "difference_gain": 10.0, "storage_bits": 0, "storage_encoding": "SRGB",
    "compare": None, "deficiency": None, "severity": 1.0, "method": "AUTO", "split_labels": False,
    "daltonize": False,
}


def ids(rows):
    return [row.keyword for row in rows]


def token(row, value):
    """How the batch command line spells a value of the row."""
    if value is None:
        return "none"
    if row.kind == parameter.COLOR:
        return ":".join(f"{c:g}" for c in value)
    if row.kind == parameter.FLAG:
        return "on" if value else "off"
    if row.kind == parameter.TERMS:
        return "+".join(value) or "none"
    return str(value)


def test_the_tables_hold_the_apis_keywords_in_order_with_their_documented_defaults():
    assert material.DEFAULTS == API_MATERIAL_DEFAULTS
    assert list(material.DEFAULTS) == list(API_MATERIAL_DEFAULTS)  # the TypeError lists them in this order
    assert color_pass.DEFAULTS == API_PASS_DEFAULTS
    assert list(color_pass.DEFAULTS) == list(API_PASS_DEFAULTS)


@pytest.mark.parametrize("row", ALL_ROWS, ids=ids(ALL_ROWS))
def test_every_row_is_complete_and_its_default_passes_its_own_check(row):
    assert row.label and row.tooltip and row.help
    assert row.check(row.default) == (set(row.default) if row.kind == parameter.TERMS else row.default)
    if row.kind in (parameter.CHOICE, parameter.TERMS):
        identifiers = [item.identifier for item in row.items]
        assert len(set(identifiers)) == len(identifiers) and all(item.label and item.description for item in row.items)
        assert set(identifiers) - {parameter.NONE} == set(row.allowed)
        assert (parameter.NONE in identifiers) == row.optional


@pytest.mark.parametrize("row", ALL_ROWS, ids=ids(ALL_ROWS))
def test_every_row_refuses_a_bad_value_naming_it(row):
    assert set(bad_input.OF_KIND) == set(parameter.KINDS)
    bad = bad_input.OF_KIND[row.kind]
    with pytest.raises(ValueError, match="^" + bad_input.named(row.keyword, bad, "expected")):
        row.check(bad)


def test_the_range_ends_are_checked():
    rows = material.BY_KEYWORD | color_pass.BY_KEYWORD
    cases = [("shininess", -1.0, ">= 0"), ("gamma", 0.0, "> 0"), ("difference_gain", -0.5, ">= 0"),
             ("storage_bits", srgb.MAX_STORAGE_BITS + 1, f"in \\[0, {srgb.MAX_STORAGE_BITS}\\]"),
             ("severity", 1.5, "in \\[0, 1\\]"), ("compare", 0.0, "> 0"),
             ("compare", 1.0, "expected None or a split position in \\(0, 1\\)$")]
    for keyword, value, allowed in cases:
        with pytest.raises(ValueError, match="^" + bad_input.named(keyword, value, allowed)):
            rows[keyword].check(value)
    assert rows["compare"].check(0.999) == 0.999 and rows["severity"].check(1) == 1.0


def test_the_pass_enums_are_the_maths_own():
    rows = color_pass.BY_KEYWORD
    assert rows["encoding"].allowed == srgb.ENCODINGS
    assert rows["storage_encoding"].allowed == srgb.STORAGE_ENCODINGS
    assert rows["deficiency"].allowed == cvd.DEFICIENCIES
    assert rows["method"].allowed == cvd.METHODS


@pytest.mark.parametrize("row", MATERIAL_ROWS, ids=ids(MATERIAL_ROWS))
def test_every_material_row_sets_its_own_group_inputs(row):
    assert row.group_panel in material.GROUP_PANELS and row.draw
    assert row.sockets and all(row.sockets)
    values = material.socket_values(**{row.keyword: row.default})
    assert set(values) == set(row.sockets)
    if row.kind == parameter.CHOICE:
        assert row.socket_on in row.allowed
        assert {material.socket_values(**{row.keyword: value})[row.socket] for value in row.allowed} == {False, True}


def test_no_two_rows_share_a_group_input():
    sockets = [socket for row in MATERIAL_ROWS for socket in row.sockets]
    assert len(sockets) == len(set(sockets))


def test_an_unknown_keyword_is_a_type_error_listing_the_keywords():
    with pytest.raises(TypeError, match="^unknown keyword argument\\(s\\) 'shine'; the keywords are "
                       + ", ".join(API_MATERIAL_DEFAULTS) + "$"):
        material.socket_values(shine=1.0)


@pytest.mark.parametrize("row", ALL_ROWS, ids=ids(ALL_ROWS))
def test_the_batch_knows_every_row_as_an_axis_with_its_help(row):
    axes = grid.MATERIAL_AXES if row in MATERIAL_ROWS else grid.PASS_AXES
    assert axes[row.keyword][1] == row.help
    help_text = arguments.build_parser()[1].format_help()  # what `render --help` prints
    assert re.search(rf"^ +{row.keyword} +{re.escape(row.help)}$", help_text, re.MULTILINE), help_text
    others = [(value,) if row.kind == parameter.TERMS else value for value in row.allowed]
    values = [row.default] + [value for value in others if value != row.default][:1]
    [(key, parsed)] = grid.parse_axes([f"{row.keyword}={','.join(token(row, value) for value in values)}"], None)
    assert key == row.keyword
    for (_, value), expected in zip(parsed, values):
        assert row.check(value) == row.check(expected)


def test_the_batch_axes_are_the_table_the_illuminant_and_the_frame():
    assert list(grid.MATERIAL_AXES) == ids(MATERIAL_ROWS)
    assert list(grid.PASS_AXES) == ids(PASS_ROWS)
    assert set(grid.AXES) == set(ids(ALL_ROWS)) | {"illuminant", "frame"}


def _preset_sockets(path):
    return re.findall(r"^node\.inputs\['([^']+)'\]\.default_value = ", path.read_text(), re.MULTILINE)


@pytest.mark.parametrize("path", sorted(PRESETS.glob("*.py")), ids=lambda path: path.stem)
def test_the_bundled_presets_carry_every_material_parameter_but_the_excluded(path):
    kept = [socket for row in MATERIAL_ROWS if not row.preset_exclusion for socket in row.sockets]
    assert sorted(_preset_sockets(path)) == sorted(kept)


def test_only_the_scene_and_geometry_switches_are_left_out_of_presets_and_each_says_why():
    excluded = {row.keyword: row.preset_exclusion for row in MATERIAL_ROWS if row.preset_exclusion}
    assert set(excluded) == {"units", "viewer", "two_sided"}
    assert all(len(reason) > 20 for reason in excluded.values())
