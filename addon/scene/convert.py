"""Convert's Blender glue: read the user's surface shader and carry into the Blinn-Phong group
node what the classic model can hold, by the mapping of addon/maths/material_conversion.py.

A link stays a link: what drives Base Color (an image texture...) drives Diffuse. Where the
classic value is the user's times a factor (ka = fraction x kd, ks = F0 x tint x scale,
e = Emission Color x Strength), a Vector Math Scale node added beside the group carries the
product; it is marked like the other added nodes, so Switch Back removes it with them. The
user's own nodes, links and values are only read, never changed.
"""

from ..maths import material_conversion as mapping
from ...node_groups import blinn_phong as bp_spec

SHADERS = ("BSDF_PRINCIPLED", "BSDF_DIFFUSE", "BSDF_GLOSSY", "EMISSION")
"""The node types (Node.type; Glossy's bl_idname is ShaderNodeBsdfAnisotropic since 4.0) Convert
carries; any other shader on the Surface is reported."""

_PRINCIPLED_NEUTRAL = {
    "Alpha": 1.0, "Diffuse Roughness": 0.0, "Subsurface Weight": 0.0, "Anisotropic": 0.0,
    "Transmission Weight": 0.0, "Coat Weight": 0.0, "Sheen Weight": 0.0, "Thin Film Thickness": 0.0,
}
"""Principled inputs the classic model has no term for, at the value where they do nothing."""
_READ_AS_VALUES = ("Metallic", "Roughness", "IOR", "Specular IOR Level")
"""Inputs read as a number: a link into one is not carried (its own value is used)."""
_BLACK = (0.0, 0.0, 0.0)


def surface_output(tree):
    """The Material Output that renders (the active one, Cycles' or all engines'), or None."""
    outputs = [node for node in tree.nodes if node.bl_idname == "ShaderNodeOutputMaterial"]
    active = [node for node in outputs if node.is_active_output]
    preferred = [node for node in active if node.target in ("ALL", "CYCLES")]
    return (preferred or active or outputs or [None])[0]


def carry(tree, output, node, keep, added_key) -> list[str]:
    """Set node's coefficients from the surface that output renders (sockets named in keep were
    given explicitly and are left alone); return what could not be carried, in the words of
    Blender's UI ("Alpha", "Roughness (linked)", "Surface: Mix Shader")."""
    if output is None:
        return []
    not_carried = [name for name in ("Volume", "Displacement") if _live_link(output.inputs[name]) is not None]
    shader = _upstream(output.inputs["Surface"])
    if shader is None:
        return not_carried
    if shader.type not in SHADERS:
        return not_carried + [f"Surface: {shader.bl_label}"]
    feed = _Feeder(tree, node, keep, added_key)
    inputs = shader.inputs
    kind = shader.type
    if kind == "BSDF_PRINCIPLED":
        not_carried += [name for name, neutral in _PRINCIPLED_NEUTRAL.items()
                        if name in inputs and _differs(inputs[name], neutral)]
        not_carried += [f"{name} (linked)" for name in _READ_AS_VALUES if _live_link(inputs[name]) is not None]
        metallic, ior, level = (inputs[name].default_value for name in ("Metallic", "IOR", "Specular IOR Level"))
        base, tint = _source(inputs["Base Color"]), _source(inputs["Specular Tint"])
        feed("Diffuse", base, 1.0 - metallic)
        feed.shininess(inputs["Roughness"].default_value)
        if metallic == 0.0:  # F0 tint: a linked tint stays linked
            feed("Specular", tint, mapping.dielectric_reflectance(ior, level) * feed.specular_scale())
        elif isinstance(base, tuple) and isinstance(tint, tuple):
            feed("Specular", mapping.principled_reflectance(base, tint, metallic, ior, level), feed.specular_scale())
        else:  # the metal's F0 is a linked Base Color mixed with the tint: the dielectric part alone
            not_carried.append("Metallic (with a linked Base Color or Specular Tint)")
            feed("Specular", tint, (1.0 - metallic) * mapping.dielectric_reflectance(ior, level)
                 * feed.specular_scale())
        feed("Emission", _source(inputs["Emission Color"]), _source(inputs["Emission Strength"]))
    elif kind == "BSDF_DIFFUSE":
        not_carried += ["Roughness"] if _differs(inputs["Roughness"], 0.0) else []
        feed("Diffuse", _source(inputs["Color"]))
        feed("Specular", _BLACK)
        feed("Emission", _BLACK)
    elif kind == "BSDF_GLOSSY":
        not_carried += ["Anisotropy"] if _differs(inputs["Anisotropy"], 0.0) else []
        not_carried += ["Roughness (linked)"] if _live_link(inputs["Roughness"]) is not None else []
        feed("Diffuse", _BLACK)
        feed.shininess(inputs["Roughness"].default_value)
        feed("Specular", _source(inputs["Color"]), feed.specular_scale())
        feed("Emission", _BLACK)
    else:
        feed("Diffuse", _BLACK)
        feed("Specular", _BLACK)
        feed("Emission", _source(inputs["Color"]), _source(inputs["Strength"]))
    if "Normal" in inputs and _live_link(inputs["Normal"]) is not None:  # unlinked: the geometry's normal
        feed("Normal", _source(inputs["Normal"]))
    feed("Ambient", feed.current("Diffuse"), mapping.AMBIENT_FRACTION)
    return not_carried


def _live_link(socket):
    return next((link for link in socket.links if not link.is_muted and link.is_valid), None)


def _source(socket):
    """What drives an input: the output socket linked into it, else its own value (a tuple for
    a colour or vector, a float)."""
    link = _live_link(socket)
    if link is not None:
        return link.from_socket
    value = socket.default_value
    return tuple(value)[:3] if hasattr(value, "__len__") else float(value)


def _upstream(socket):
    """The node that drives socket, through reroutes; None when nothing does."""
    link = _live_link(socket)
    while link is not None and link.from_node.bl_idname == "NodeReroute":
        link = _live_link(link.from_node.inputs[0])
    return link.from_node if link is not None else None


def _differs(socket, neutral) -> bool:
    return _live_link(socket) is not None or socket.default_value != neutral


class _Feeder:
    """Sets the group node's inputs from sources (constants or output sockets) times factors."""

    def __init__(self, tree, node, keep, added_key):
        self.tree, self.node, self.keep, self.added_key = tree, node, keep, added_key
        self.added = 0

    def __call__(self, name, source, factor=1.0):
        if name in self.keep:
            return
        target = self.node.inputs[name]
        if isinstance(source, tuple) and isinstance(factor, float):
            target.default_value = (*(component * factor for component in source), 1.0)
        elif isinstance(factor, float) and factor == 1.0:
            self.tree.links.new(source, target)
        elif isinstance(factor, float) and factor == 0.0:
            target.default_value = (*_BLACK, 1.0)
        else:
            self.tree.links.new(self._product(source, factor), target)

    def shininess(self, roughness):
        if "Shininess" not in self.keep:
            self.node.inputs["Shininess"].default_value = mapping.shininess_from_roughness(
                roughness, bp_spec.SHININESS_UI_MAX)

    def specular_scale(self) -> float:
        inputs = self.node.inputs
        return mapping.specular_scale(inputs["Shininess"].default_value, inputs["Normalize"].default_value)

    def current(self, name):
        """The group input's source as it is now (after explicit values and links)."""
        return _source(self.node.inputs[name])

    def _product(self, source, factor):
        """A Vector Math Scale node computing source x factor (either may be a socket)."""
        scale = self.tree.nodes.new("ShaderNodeVectorMath")
        scale.operation = "SCALE"
        scale[self.added_key] = "conversion"
        scale.label = "Converted"
        scale.location = (self.node.location.x - 220.0, self.node.location.y - 160.0 * self.added)
        self.added += 1
        for socket, value in ((scale.inputs[0], source), (scale.inputs["Scale"], factor)):
            if isinstance(value, (tuple, float)):
                socket.default_value = value
            else:
                self.tree.links.new(value, socket)
        return scale.outputs["Vector"]
