"""Blinn-Phong materials: validating the API's keywords and applying them to the group node."""

import bpy

from . import compat, errors, lights
from ..node_groups import blinn_phong as bp_spec

DEFAULTS = {
    "ambient": (0.1, 0.1, 0.1),
    "ambient_light": (1.0, 1.0, 1.0),
    "diffuse": (0.8, 0.8, 0.8),
    "specular": (0.5, 0.5, 0.5),
    "shininess": 32.0,
    "emission": (0.0, 0.0, 0.0),
    "units": "CLASSIC",
    "specular_model": "BLINN_PHONG",
    "gate_specular": False,
    "normalize": False,
    "shading_space": "LINEAR",
    "viewer": "LOCAL",
    "two_sided": True,
    "terms": ("AMBIENT", "DIFFUSE", "SPECULAR"),
}

UNITS = ("CLASSIC", "PHYSICAL")
SPECULAR_MODELS = ("BLINN_PHONG", "PHONG")
SHADING_SPACES = ("LINEAR", "GAMMA")
VIEWERS = ("LOCAL", "INFINITE")
TERMS = ("AMBIENT", "DIFFUSE", "SPECULAR")

_COLOR_SOCKETS = {
    "ambient": "Ambient", "ambient_light": "Ambient Light", "diffuse": "Diffuse",
    "specular": "Specular", "emission": "Emission",
}
_CHOICE_SOCKETS = {  # keyword -> (socket, allowed values, the value that sets the socket True)
    "units": ("Physical Units", UNITS, "PHYSICAL"),
    "specular_model": ("Phong", SPECULAR_MODELS, "PHONG"),
    "shading_space": ("Gamma Space", SHADING_SPACES, "GAMMA"),
    "viewer": ("Infinite Viewer", VIEWERS, "INFINITE"),
}
_FLAG_SOCKETS = {"gate_specular": "Gate Specular", "normalize": "Normalize", "two_sided": "Two-Sided"}
_TERM_SOCKETS = {"AMBIENT": "Use Ambient", "DIFFUSE": "Use Diffuse", "SPECULAR": "Use Specular"}


def socket_values(**keywords) -> dict:
    """Validate API keywords; return {socket name: value} for the group node.

    Raises ValueError naming the first bad keyword (and TypeError for an unknown one).
    """
    unknown = set(keywords) - set(DEFAULTS)
    if unknown:
        raise TypeError(f"unknown keyword(s) {', '.join(sorted(unknown))}; allowed: {', '.join(DEFAULTS)}")
    values = {}
    for key, value in keywords.items():
        if key in _COLOR_SOCKETS:
            values[_COLOR_SOCKETS[key]] = (*errors.color(key, value), 1.0)
        elif key in _CHOICE_SOCKETS:
            socket, allowed, true_value = _CHOICE_SOCKETS[key]
            values[socket] = errors.choice(key, value, allowed) == true_value
        elif key in _FLAG_SOCKETS:
            values[_FLAG_SOCKETS[key]] = errors.flag(key, value)
        elif key == "shininess":
            values["Shininess"] = errors.real(key, value, minimum=0.0)
        elif key == "terms":
            chosen = _terms(value)
            values.update({socket: term in chosen for term, socket in _TERM_SOCKETS.items()})
    return values


def _terms(value) -> set:
    if isinstance(value, str):
        raise ValueError(f"terms={value!r}: expected a collection of {', '.join(map(repr, TERMS))}")
    try:
        chosen = set(value)
    except TypeError:
        raise ValueError(f"terms={value!r}: expected a collection of {', '.join(map(repr, TERMS))}") from None
    for term in chosen:
        errors.choice("terms", term, TERMS)
    return chosen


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
    apply(node, socket_values(**DEFAULTS) | values)
    configure_render_settings(material)
    return material


def configure_render_settings(material):
    """An emission-only material: Cycles must not sample it as a light (no glow on neighbours)."""
    material.cycles.emission_sampling = "NONE"
