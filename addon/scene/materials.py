"""Blinn-Phong materials: applying the API's keywords (checked by addon/params/material.py) to the group node;
converting a user's material to Blinn-Phong and switching it back exactly.

Converting keeps every node of the user's surface in the material's own tree, so nothing is
lost and the file needs no add-on to keep it: the original nodes go into a frame labelled
"Original (Shading Lab)", their Material Output(s) stay linked but become inactive, and a
Blinn-Phong group node with its own (active) Material Output is added beside the frame. What
convert changed is recorded on the material as a JSON string (``ORIGINAL_KEY``), so
:func:`restore` puts back exactly what was there, after saving and reloading too.
"""

import json

import bpy

from .. import compat
from . import lights
from . import convert as conversion
from ..maths import checks
from ..params import material as material_params
from ...node_groups import blinn_phong as bp_spec

def group_node(material):
    """The material's Blinn-Phong group node, or None."""
    tree = material.node_tree
    if tree is None:
        return None
    for node in tree.nodes:
        if node.bl_idname == "ShaderNodeGroup" and node.node_tree is not None \
                and node.node_tree.get("shading_lab_group") == bp_spec.BLINN_PHONG.id:
            return node
    return None


def apply(node, values: dict):
    for name, value in values.items():
        node.inputs[name].default_value = value


def apply_with_defaults(node, values: dict):
    """A new group node: the API's defaults, then values."""
    apply(node, material_params.socket_values(**material_params.DEFAULTS) | values)


def blinn_phong_node(material):
    """The Blinn-Phong group node of an editable material; ValueError if it has none."""
    checks.editable(material, "material")
    node = group_node(material)
    if node is None:
        raise ValueError(f"material={material.name!r} has no Shading Lab Blinn-Phong node: "
                         "make it with blinn_phong_material or convert_material")
    return node


def update(material, keywords: dict):
    """Change blinn_phong_material's keywords (except name and scene) on a Blinn-Phong material."""
    node = blinn_phong_node(material)
    apply(node, material_params.socket_values(**keywords))


def new_material(name: str, scene, values: dict):
    """A new material whose surface is the scene's Blinn-Phong group (values already checked)."""
    group = lights.ensure_scene_groups(scene)
    material = bpy.data.materials.new(name)
    tree = compat.material_node_tree(material)
    tree.nodes.clear()
    node = tree.nodes.new("ShaderNodeGroup")
    node.node_tree = group
    node.name = node.label = "Blinn-Phong"
    node.width = 240.0
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    output.location = (340.0, 0.0)
    tree.links.new(node.outputs["Shader"], output.inputs["Surface"])
    apply_with_defaults(node, values)
    configure_render_settings(material)
    return material


def configure_render_settings(material):
    """An emission-only material: Cycles must not sample it as a light (no glow on neighbours)."""
    material.cycles.emission_sampling = "NONE"


ORIGINAL_KEY = "shading_lab_original"
"""On a converted material: JSON of what :func:`convert` changed (see :func:`restore`)."""
ADDED_KEY = "shading_lab_added"
"""On the nodes convert added: their role ('group', 'output' or 'frame')."""
FRAME_LABEL = "Original (Shading Lab)"
_GAP = 300.0


def is_converted(material) -> bool:
    return material is not None and bool(material.get(ORIGINAL_KEY))


def convert(material, scene, values: dict, *, fallback=None, report=None):
    """Make an existing material Blinn-Phong, keeping its nodes (values already checked).

    The coefficients come from the user's surface (addon/convert.py), except those in values;
    fallback: values for what the surface does not give (e.g. the add-on's preferences).
    report: a list that gets what could not be carried, in the words of Blender's UI."""
    checks.editable(material, "material")
    if group_node(material) is not None:
        raise ValueError(f"material={material.name!r} is already a Shading Lab Blinn-Phong material")
    group = lights.ensure_scene_groups(scene)
    record = {"uses_nodes": compat.material_uses_nodes(material),
              "emission_sampling": material.cycles.emission_sampling}
    tree = compat.material_node_tree(material)
    compat.set_material_uses_nodes(material, True)
    originals = list(tree.nodes)
    surface = conversion.surface_output(tree) if record["uses_nodes"] else None
    record["active"] = tree.nodes.active.name if tree.nodes.active is not None else None
    record["nodes"] = {node.name: {"location": list(node.location)} for node in originals if node.parent is None}
    record["outputs"] = {node.name: {"active": node.is_active_output, "target": node.target}
                         for node in originals if node.bl_idname == "ShaderNodeOutputMaterial"}
    right = max((node.location.x + node.width for node in originals if node.parent is None), default=0.0)
    top = max((node.location.y for node in originals if node.parent is None), default=0.0)
    frame = None
    if originals:
        frame = tree.nodes.new("NodeFrame")
        frame.label = FRAME_LABEL
        frame.name = FRAME_LABEL
        frame[ADDED_KEY] = "frame"
        for node in originals:
            if node.parent is None:
                node.parent = frame
    node = tree.nodes.new("ShaderNodeGroup")
    node.node_tree = group
    node.name = node.label = "Blinn-Phong"
    node.width = 240.0
    node.location = (right + _GAP, top)
    node[ADDED_KEY] = "group"
    output = tree.nodes.new("ShaderNodeOutputMaterial")
    output.location = (right + 2 * _GAP + 100.0, top)
    output[ADDED_KEY] = "output"
    tree.links.new(node.outputs["Shader"], output.inputs["Surface"])
    # A target-specific output would win over ours for its engine: make the originals 'ALL'.
    for name in record["outputs"]:
        tree.nodes[name].target = "ALL"
    output.is_active_output = True
    tree.nodes.active = node
    record["added"] = {"frame": frame.name if frame else None, "group": node.name, "output": output.name}
    apply_with_defaults(node, (fallback or {}) | values)
    not_carried = conversion.carry(tree, surface, node, set(values), ADDED_KEY)
    if report is not None:
        report.extend(not_carried)
    configure_render_settings(material)
    material[ORIGINAL_KEY] = json.dumps(record)
    return node


def restore(material):
    """Put back the surface convert replaced, exactly; a material convert did not make: ValueError."""
    checks.editable(material, "material")
    if not is_converted(material):
        raise ValueError(f"material={material.name!r} was not converted by Shading Lab: "
                         "there is no original surface to switch back to")
    record = json.loads(material[ORIGINAL_KEY])
    tree = material.node_tree
    for node in [node for node in tree.nodes if ADDED_KEY in node and node.bl_idname != "NodeFrame"]:
        tree.nodes.remove(node)
    for name, saved in record["nodes"].items():
        node = tree.nodes.get(name)
        if node is not None:
            node.parent = None
            node.location = saved["location"]
    for node in [node for node in tree.nodes if node.get(ADDED_KEY) == "frame"]:
        tree.nodes.remove(node)
    for name, saved in record["outputs"].items():
        node = tree.nodes.get(name)
        if node is not None:
            node.target = saved["target"]
    for name, saved in record["outputs"].items():
        node = tree.nodes.get(name)
        if node is not None and saved["active"]:
            node.is_active_output = True
    active = tree.nodes.get(record["active"]) if record["active"] else None
    tree.nodes.active = active
    material.cycles.emission_sampling = record["emission_sampling"]
    compat.set_material_uses_nodes(material, record["uses_nodes"])
    del material[ORIGINAL_KEY]
