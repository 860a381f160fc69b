"""The API's errors in the UI's words. The API's ValueErrors name parameters as code does
(``method='VIENOT1999' does not model deficiency='TRITAN'``); a report in the UI names what
the user sees instead: the field's label and the chosen item's label ("Method Viénot 1999
does not model Deficiency Tritanopia"). The labels come from addon/params (and, for an
operator's own fields, from its properties), never typed again here (bpy-free)."""

import re

from ..params import color_pass as pass_params
from ..params import material as material_params
from ..params.parameter import NONE

DATABLOCKS = {"scene": "Scene", "material": "Material", "image": "Image", "light_object": "Light"}
"""The API's datablock parameters, as the UI calls the datablock (they have no field)."""

_ASSIGNMENT = re.compile(r"\b([a-z][a-z0-9_]*)=('(?:[^'\\]|\\.)*'|\"(?:[^\"\\]|\\.)*\"|[^\s,:;)]+)")
_IDENTIFIER = re.compile(r"'([A-Z][A-Z0-9_.]*)'|\b([A-Z][A-Z0-9_]+)\b")


def table_fields(rows) -> dict:
    """{keyword: (label, {item identifier: item label})} of parameter table rows."""
    return {row.keyword: (row.label, {item.identifier: item.label for item in row.items}) for row in rows}


PARAMETER_FIELDS = table_fields(material_params.MATERIAL + pass_params.COLOR_PASS)
"""Every material and colour pass parameter, as the panels and preferences label it."""


def users_words(error, fields=PARAMETER_FIELDS) -> str:
    """The text of an API error with each ``keyword=value`` of a known field written as the UI
    shows it (its label and the item's label), and the other identifiers of those fields'
    items that the text lists (``it models PROTAN, DEUTAN``) as their labels."""
    items_named = {}

    def assignment(match):
        keyword, value = match.groups()
        if keyword in DATABLOCKS and keyword not in fields:
            return f"{DATABLOCKS[keyword]} {value}"
        if keyword not in fields:
            return match.group()
        label, items = fields[keyword]
        items_named.update(items)
        identifier = NONE if value == "None" else value.strip("'\"")
        return f"{label} {items[identifier]}" if identifier in items else f"{label} {value}"

    text = _ASSIGNMENT.sub(assignment, str(error))
    if not items_named:
        return text
    return _IDENTIFIER.sub(lambda match: items_named.get(match.group(1) or match.group(2), match.group()), text)


def operator_fields(operator, aliases=None) -> dict:
    """The table's fields and the operator's own (its properties' names and enum item names);
    aliases: {API keyword: the operator property that sets it}."""
    properties = operator.properties.bl_rna.properties if hasattr(operator, "properties") else ()  # a stand-in's
    own = {prop.identifier: (prop.name, {item.identifier: item.name for item in getattr(prop, "enum_items", ())})
           for prop in properties if prop.identifier != "rna_type" and prop.name}
    own |= {keyword: own[name] for keyword, name in (aliases or {}).items()}
    return PARAMETER_FIELDS | own


def report_error(operator, error, aliases=None):
    """Report an error in the UI's words and cancel the operator."""
    operator.report({"ERROR"}, users_words(error, operator_fields(operator, aliases)))
    return {"CANCELLED"}
