"""The API's errors in the UI's words (addon/ui/words.py), without Blender: every parameter and
every item of the tables reads as the panels label it, and the API's own ValueErrors are
left as the README documents them."""

import pytest

from shading_lab.addon.params import color_pass, material, parameter
from shading_lab.addon.ui import words

ROWS = material.MATERIAL + color_pass.COLOR_PASS


@pytest.mark.parametrize("row", ROWS, ids=lambda row: row.keyword)
def test_each_parameter_is_named_by_its_label_and_each_item_by_its_label(row):
    for item in row.items:
        value = "None" if item.identifier == parameter.NONE else repr(item.identifier)
        assert words.users_words(f"{row.keyword}={value}: refused") == f"{row.label} {item.label}: refused"
    with pytest.raises(ValueError) as raised:
        row.check("not a value")
    said = words.users_words(raised.value)
    assert str(raised.value).startswith(f"{row.keyword}=")  # the API's wording stays
    assert said.startswith(f"{row.label} ") and f"{row.keyword}=" not in said, said


def test_a_message_listing_identifiers_lists_their_labels():
    said = words.users_words("method='VIENOT1999' does not model deficiency='TRITAN' (it models PROTAN, DEUTAN); "
                             "use method='BRETTEL1997', 'MACHADO2009' or 'AUTO'")
    assert said == ("Method Viénot 1999 does not model Deficiency Tritanopia (it models Protanopia, Deuteranopia); "
                    "use Method Brettel 1997, Machado 2009 or Automatic")


def test_datablocks_are_named_and_unknown_words_are_left_alone():
    assert words.users_words("scene='Scene': its compositor has no connected output to pass through") == \
        "Scene 'Scene': its compositor has no connected output to pass through"
    assert words.users_words("No light object 'X' in scene 'Scene'") == "No light object 'X' in scene 'Scene'"
    assert words.users_words("shape=(3,): SRGB") == "shape=(3,): SRGB"  # no field named: identifiers kept
