"""Applying the legibility check's suggested fixes (issue #14's "Apply") to the scene.

Each suggestion is the display-linear colour a region should show; what Apply changes is one
colour input of the region's material, the one its surface's colour is proportional to:

- a Shading Lab Blinn-Phong material: Diffuse (kd), with Emission and, with the Ambient term
  on, Ambient (ka) x Ambient Light (Ia) as the part of the colour kd does not scale;
- a Principled BSDF: Base Color (Emission Color x Emission Strength is the part it does not);
- an Emission shader or a Diffuse BSDF: Color.

The input's new value comes from maths.legibility_fixes.input_for_color: the region's colour
is taken to be offset + input x shading per channel, the shading solved from the rendered
colour. That holds exactly for flat or diffuse shading under the Standard view without
clipping; highlights at the median pixel, another view transform or Filmic/AgX's curve make it
approximate, so the check is to be run again after Apply. by="OBJECT": the object's only
material (refused when it has several, or shares it with another region). A colour that comes
from a link (a texture), a material in Gamma Space (sRGB-encoded before shading) or a surface
of another kind is refused, with the reason in the report.

The check computes where each fix goes (``fix["apply"]``) and Apply writes exactly that value,
after checking that the input still holds the value the check saw (so a fix is not applied
twice, nor over the user's later edit).
"""

import bpy
import numpy as np

from . import materials
from .. import compat
from ..maths import checks, legibility_fixes
from ..params import material as material_params

BLINN_PHONG_DIFFUSE = material_params.BY_KEYWORD["diffuse"].socket
_BLINN_PHONG = material_params.BY_KEYWORD
_TERM_SOCKETS = {item.identifier: item.socket for item in _BLINN_PHONG["terms"].items}
SURFACE_INPUTS = {"ShaderNodeBsdfPrincipled": "Base Color", "ShaderNodeEmission": "Color",
                  "ShaderNodeBsdfDiffuse": "Color"}
"""Blender's surface nodes whose colour Apply sets, and the input (the UI's name)."""
STATES = ("READY", "APPLIED", "CHANGED", "NOT_APPLICABLE")
"""A fix's state now: its input holds the value the check saw, the fix's value, another value;
or the fix cannot be applied (fix["apply_refused"] says why)."""


class NotApplicable(Exception):
    """Why a fix cannot be applied to its region (the text the report and the UI show)."""


def _rgb(socket):
    return [float(value) for value in socket.default_value[:3]]


def _unlinked(node, name, material):
    socket = node.inputs[name]
    if socket.is_linked:
        raise NotApplicable(f"the {name} of {material.name!r} comes from a link (a texture): set it by hand")
    return socket


def _material_of(scene, name, by):
    if by == "MATERIAL":
        return bpy.data.materials[name]
    obj = scene.objects[name]
    found = {slot.material for slot in obj.material_slots if slot.material is not None}
    if len(found) != 1:
        raise NotApplicable(f"{name!r} has {len(found)} materials: Apply changes an object's only material")
    (material,) = found
    sharing = sorted(other.name for other in scene.objects if other != obj and any(
        slot.material == material for slot in getattr(other, "material_slots", ())))
    if sharing:
        raise NotApplicable(f"{name!r}'s material {material.name!r} is also on {', '.join(sharing)}")
    return material


def _surface(material):
    """(node, input name, offset): the input Apply sets and the colour that does not scale with it."""
    if not compat.material_uses_nodes(material):
        raise NotApplicable(f"{material.name!r} does not use nodes: set its color by hand")
    node = materials.group_node(material)
    output = material.node_tree.get_output_node("CYCLES")
    surface = output.inputs["Surface"] if output is not None else None
    if surface is None or not surface.is_linked:
        raise NotApplicable(f"{material.name!r} has no surface shader")
    shader = surface.links[0].from_node
    if node is not None and shader == node:
        if node.inputs[_BLINN_PHONG["shading_space"].socket].default_value:
            raise NotApplicable(f"{material.name!r} shades in Gamma Space: its colors are not linear")
        if not node.inputs[_TERM_SOCKETS["DIFFUSE"]].default_value:
            raise NotApplicable(f"{material.name!r} does not show its Diffuse term")
        offset = _rgb(_unlinked(node, _BLINN_PHONG["emission"].socket, material))
        if node.inputs[_TERM_SOCKETS["AMBIENT"]].default_value:
            ambient = _rgb(_unlinked(node, _BLINN_PHONG["ambient"].socket, material))
            light = _rgb(_unlinked(node, _BLINN_PHONG["ambient_light"].socket, material))
            offset = [e + a * i for e, a, i in zip(offset, ambient, light)]
        return node, BLINN_PHONG_DIFFUSE, offset
    if shader.bl_idname not in SURFACE_INPUTS:
        raise NotApplicable(f"{material.name!r}'s surface is a {shader.bl_label} node: Apply sets a Blinn-Phong "
                            "Diffuse, a Principled Base Color or an Emission or Diffuse Color")
    offset = [0.0, 0.0, 0.0]
    if shader.bl_idname == "ShaderNodeBsdfPrincipled":
        strength = _unlinked(shader, "Emission Strength", material).default_value
        offset = [strength * value for value in _rgb(_unlinked(shader, "Emission Color", material))]
    return shader, SURFACE_INPUTS[shader.bl_idname], offset


def _target(scene, fix, colors, by):
    """Where the fix goes: {"material", "node", "input", "from", "to", "reached"}; NotApplicable if nowhere."""
    material = _material_of(scene, fix["change"], by)
    if material.library is not None:
        raise NotApplicable(f"{material.name!r} is linked from a library")
    node, name, offset = _surface(material)
    current = _rgb(_unlinked(node, name, material))
    solved = legibility_fixes.input_for_color(current, offset, colors[fix["change"]], fix["color"])
    if solved is None:
        raise NotApplicable(f"the {name} of {material.name!r} is black: the region's shading cannot be told")
    value, reached = solved
    value = [float(np.float32(channel)) for channel in value]  # as the socket stores it: "to" compares exactly
    return {"material": material.name, "node": node.name, "input": name, "from": current, "to": value,
            "reached": reached}


def add_targets(scene, result):
    """Say where each of result["fixes"] goes: fix["apply"] (None when it cannot be applied) and
    fix["apply_refused"] (why, or None)."""
    colors = {region["name"]: region["color"] for region in result["regions"]}
    for fix in result["fixes"]:
        fix["apply"], fix["apply_refused"] = None, None
        if fix["change"] is None:
            fix["apply_refused"] = "no fix was found"
            continue
        try:
            fix["apply"] = _target(scene, fix, colors, result["settings"]["by"])
        except NotApplicable as reason:
            fix["apply_refused"] = str(reason)


def _socket(target):
    material = bpy.data.materials.get(target["material"])
    node = material.node_tree.nodes.get(target["node"]) if material is not None and material.node_tree else None
    return node.inputs[target["input"]] if node is not None and target["input"] in node.inputs else None


def state(fix) -> str:
    """One of STATES: whether Apply can apply the fix now."""
    target = fix.get("apply")
    if target is None:
        return "NOT_APPLICABLE"
    socket = _socket(target)
    if socket is None or socket.is_linked:
        return "CHANGED"
    value = _rgb(socket)
    return "READY" if value == target["from"] else "APPLIED" if value == target["to"] else "CHANGED"


def _chosen(report, pair):
    if not hasattr(report, "get") or not isinstance(report.get("fixes"), list):
        raise ValueError(f"report={checks.describe(report)}: expected a legibility_report made with fixes=True")
    if pair is None:
        return [fix for fix in report["fixes"] if state(fix) == "READY"]
    names = {frozenset((fix["a"], fix["b"])): fix for fix in report["fixes"]}
    if not isinstance(pair, (tuple, list)) or len(pair) != 2 or frozenset(pair) not in names:
        raise ValueError(f"pair={checks.describe(pair)}: expected None or the names (a, b) of a fix of the report: "
                         f"{sorted(tuple(sorted(key)) for key in names)}")
    fix = names[frozenset(pair)]
    found = state(fix)
    if found != "READY":
        target = fix.get("apply") or {}
        reasons = {"NOT_APPLICABLE": fix.get("apply_refused"), "APPLIED": "it is applied already",
                   "CHANGED": f"the {target.get('input')} of {target.get('material')!r} changed since the check: "
                              "check again"}
        raise ValueError(f"pair={checks.describe(pair)}: cannot be applied: {reasons[found]}")
    return [fix]


def apply(scene, report, pair=None) -> list:
    """Apply one fix of the report (pair: its (a, b)) or every one that can be (None); return
    what was applied ({"a", "b", "material", "node", "input", "from", "to", "reached"}), also
    added to report["applied"]. A second fix of the same input is left for the next check."""
    checks.editable(scene, "scene")
    chosen, inputs = [], set()
    for fix in _chosen(report, pair):
        key = (fix["apply"]["material"], fix["apply"]["node"], fix["apply"]["input"])
        if key not in inputs:
            inputs.add(key)
            chosen.append(fix)
    for fix in chosen:
        checks.editable(bpy.data.materials[fix["apply"]["material"]], "material")
    applied = []
    for fix in chosen:
        socket = _socket(fix["apply"])
        socket.default_value = (*fix["apply"]["to"], *socket.default_value[3:])
        applied.append({"a": fix["a"], "b": fix["b"], **fix["apply"]})
    report.setdefault("applied", []).extend(applied)
    return applied
