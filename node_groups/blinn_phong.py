"""The Blinn-Phong shader node groups: one light's contribution, and the material.

    L = ka Ia + sum_i [ kd I_i max(0, n.l_i) + ks I_i max(0, n.h_i)^p ],  h_i = normalize(v + l_i)

The material group ("Shading Lab Blinn-Phong") holds the surface maths; it contains a group
node of its scene's lights group (built by addon/lights.py from :data:`LIGHT`, one node per
light, driven by the light datablocks). Switches are inputs with constant values, so Cycles
folds the branches that are not taken away at compile time.
"""

import math

from ..addon.params import material as material_params
from ..addon.params import parameter
from .builder import Driver, GroupSpec, Socket, Var
from .srgb import DECODE_NAME, ENCODE_NAME

LIGHT_NAME = ".Shading Lab Light"
"""Internal groups have a leading dot: Blender leaves them out of the Add menu and of
data-block lists (unless Preferences > File Paths shows hidden data-blocks)."""
BLINN_PHONG_NAME = "Shading Lab Blinn-Phong"

LIGHT_TYPE_CODES = {"POINT": 0.0, "SUN": 1.0, "SPOT": 2.0, "AREA": 4.0}
"""What a driver reading ``Light.type`` gives: the enum's values in Blender's DNA (LA_LOCAL 0,
LA_SUN 1, LA_SPOT 2, LA_AREA 4; 3 was the removed Hemi light), not the enum's positions."""

# Physical units: radiance the classic formula needs so that kd I n.l equals Cycles' Diffuse
# BSDF (colour kd) under the same light: sun c S cos / pi; point and spot c P cos / (4 pi^2 d^2).
PHYSICAL_SCALE_SUN = 1.0 / math.pi
PHYSICAL_SCALE_LOCAL = 1.0 / (4.0 * math.pi**2)
# Area: Cycles gives an area light of power P and area A the uniform radiance P / (pi A)
# (kernel/light/area.h, eval_fac = invarea / pi), so from afar it is a point of intensity
# P cos(theta) / pi: c P cos(theta) cos / (pi^2 d^2), whatever its shape, size or scale.
PHYSICAL_SCALE_AREA = 1.0 / math.pi**2

SHININESS_UI_MAX = material_params.SHININESS_UI_MAX
_P = material_params.BY_KEYWORD  # the material's parameters: their group inputs' names

CHANNELS = (("R", "X"), ("G", "Y"), ("B", "Z"))
"""The colour channels, and the Separate/Combine XYZ sockets that carry them."""

# The shared surface inputs every light needs, passed down from the material group.
SURFACE_INPUTS = (
    Socket("Position", "VECTOR", hide_value=True, description="Shaded point, world space", panel="Surface"),
    Socket("Normal", "VECTOR", hide_value=True, description="Unit normal n, world space", panel="Surface"),
    Socket("Specular Axis", "VECTOR", hide_value=True, panel="Surface",
           description="a: n for Blinn-Phong; the view vector mirrored about n for Phong"),
    Socket("Specular Offset", "VECTOR", hide_value=True, panel="Surface",
           description="o: v for Blinn-Phong (h = normalize(l + v)); zero for Phong"),
    Socket("Axis Dot Offset", "FLOAT", 0.0, description="a.o (n.v for Blinn-Phong)", panel="Surface"),
    Socket("Offset Term", "FLOAT", 2.0, description="1 + o.o, so that |l + o|^2 = 2 l.o + 1 + o.o",
           panel="Surface"),
    Socket(_P["shininess"].socket, "FLOAT", 32.0, 0.0, SHININESS_UI_MAX, "Specular exponent p", panel="Surface"),
    Socket(_P["units"].socket, "BOOL", False, description="Use Blender's Watts instead of the classic intensity",
           panel="Surface"),
    Socket(_P["shading_space"].socket, "BOOL", False, description="Replace light colours c by srgb(c)",
           panel="Surface"),
    Socket(_P["gate_specular"].socket, "BOOL", False, description="No highlight where n.l <= 0", panel="Surface"),
)

# The material's kd and ks (with its term switches and normalisation), as every light uses them.
COEFFICIENT_INPUTS = (
    Socket("Diffuse Color", "COLOR", (0.0, 0.0, 0.0, 1.0), hide_value=True, panel="Sums",
           description="kd"),
    Socket("Specular Color", "COLOR", (0.0, 0.0, 0.0, 1.0), hide_value=True, panel="Sums",
           description="ks"),
)

# What the lights add up, passed from light to light: L as emission closures (what the
# material renders), L as a value channel by channel (its Color output and Gamma Space), and
# the term sums. Cycles compiles only the sums that are used.
TOTAL_INPUTS = tuple(
    Socket(f"Total {channel} In", "FLOAT", 0.0, hide_value=True, panel="Sums",
           description=f"L before this light, {channel} channel")
    for channel, _axis in CHANNELS
)
SUM_INPUTS = (
    Socket("Shader In", "SHADER", description="The emission of the lights before this one", panel="Sums"),
) + TOTAL_INPUTS + (
    Socket("Diffuse In", "COLOR", (0.0, 0.0, 0.0, 1.0), hide_value=True, panel="Sums",
           description="The diffuse sum of the lights before this one"),
    Socket("Specular In", "COLOR", (0.0, 0.0, 0.0, 1.0), hide_value=True, panel="Sums",
           description="The specular sum of the lights before this one"),
)
LIGHTS_OUTPUTS = (
    Socket("Shader", "SHADER", description="Shader In + emission of I (kd max(0, n.l) + ks max(0, n.h)^p)"),
) + tuple(
    Socket(f"Total {channel}", "FLOAT", description=f"Total In + I (kd max(0, n.l) + ks max(0, n.h)^p), "
           f"{channel} channel")
    for channel, _axis in CHANNELS
) + (
    Socket("Diffuse", "COLOR", description="Diffuse In + I max(0, n.l) (with the light's diffuse factor)"),
    Socket("Specular", "COLOR", description="Specular In + I max(0, n.h)^p (with the light's specular factor)"),
)
SUM_OUTPUTS = LIGHTS_OUTPUTS + (
    Socket("Cosine", "FLOAT", description="max(0, n.l) (in Gamma Space the next light waits for it)"),
)
TOTAL_OUTPUTS = tuple(f"Total {channel}" for channel, _axis in CHANNELS)

LIGHT_INPUTS = (
    Socket("Type", "FLOAT", 0.0, 0.0, 4.0, "0 point, 1 sun, 2 spot, 4 area (Blender's Light.type values)",
           panel="Light"),
    Socket("Location", "VECTOR", hide_value=False, description="Light position, world space", panel="Light"),
    Socket("Axis", "VECTOR", (0.0, 0.0, 1.0), description="The light's local +Z axis in world space "
           "(a sun shines from it, a spot along its opposite)", panel="Light"),
    Socket("Color", "COLOR", (1.0, 1.0, 1.0, 1.0), description="Light colour (with its temperature tint)",
           panel="Light"),
    Socket("Intensity", "FLOAT", 1.0, 0.0, 1e9, "Classic intensity I (unitless)", panel="Light"),
    Socket("Attenuation", "VECTOR", (1.0, 0.0, 0.0), description="k0, k1, k2 of 1 / (k0 + k1 d + k2 d^2)",
           panel="Light"),
    Socket("Power", "FLOAT", 1000.0, 0.0, 1e12, "Blender's power (W) or sun strength (W/m^2)", panel="Light"),
    Socket("Exposure", "FLOAT", 0.0, -32.0, 32.0, "Blender's light exposure (power times 2^exposure)",
           panel="Light"),
    Socket("Spot Size", "FLOAT", math.radians(45.0), 0.0, math.pi, "Spot cone angle", subtype="ANGLE",
           panel="Light"),
    Socket("Spot Blend", "FLOAT", 0.15, 0.0, 1.0, "Spot edge softness", subtype="FACTOR", panel="Light"),
    Socket("Diffuse Factor", "FLOAT", 1.0, 0.0, 1e6, "Blender's per-light diffuse factor", panel="Light"),
    Socket("Specular Factor", "FLOAT", 1.0, 0.0, 1e6, "Blender's per-light specular factor", panel="Light"),
    Socket("Visible", "FLOAT", 1.0, 0.0, 1.0, "0 when the light is disabled in renders", panel="Light"),
)


def _light_graph(g):
    """Written for what Cycles' SVM charges: a shading point pays for every node it runs
    (bench/bench_node_costs.py measures them). The direction l and the half vector h are never
    formed: every cosine is a dot product with the unnormalised to-light vector t times 1/|t|,
    and |l + o| comes from l.o; max(0, x) of a cosine is the Math node's clamp (a cosine is at
    most 1). L is emitted (in Cycles; EEVEE takes L as a value, by the Blinn-Phong group's
    engine switch): each light adds two Emission shaders, under a Mix Shader whose
    factor is the cone, and Cycles skips the nodes behind a zero factor, so a spot costs
    nothing outside its cone. (Only the cone: each Mix Shader with a linked factor holds one
    value of Cycles' shader stack to the end of the shader.) And Cycles folds what a light's
    type and settings make constant: a sun's t (its 1/|t| is exactly 1), the default
    attenuation (1, 0, 0), a cone that is not a spot's, the specular gate when it is off, the
    light's colour times the material's kd and ks. L as a value (the material's Color output
    and Gamma Space) and the Diffuse and Specular sums are compiled only where they are
    linked."""
    i = g.input
    g.frame("Light type")
    is_sun = g.math("COMPARE", i("Type"), LIGHT_TYPE_CODES["SUN"], 0.5)
    is_spot = g.math("COMPARE", i("Type"), LIGHT_TYPE_CODES["SPOT"], 0.5)
    is_area = g.math("COMPARE", i("Type"), LIGHT_TYPE_CODES["AREA"], 0.5)

    g.frame("To the light t (l = t / d) and 1 / d")
    axis = g.vmath("NORMALIZE", i("Axis"))
    to_light = g.mix("VECTOR", is_sun, g.vmath("SUBTRACT", i("Location"), i("Position")), axis)
    d_squared = g.vmath("DOT_PRODUCT", to_light, to_light)
    inverse_d = g.mix("FLOAT", is_sun, g.math("INVERSE_SQRT", d_squared), 1.0)

    g.frame("Attenuation 1 / (k0 + k1 d + k2 d^2) times the cone")
    k = g.mix("VECTOR", i("Physical Units"), i("Attenuation"), (0.0, 0.0, 1.0))
    k = g.add("ShaderNodeSeparateXYZ", {"Vector": g.mix("VECTOR", is_sun, k, (1.0, 0.0, 0.0))})
    d = g.math("MULTIPLY", d_squared, inverse_d)
    denominator = g.math("ADD", g.math("ADD", k["X"], g.math("MULTIPLY", k["Y"], d)),
                         g.math("MULTIPLY", k["Z"], d_squared))
    # l itself here (a vector NORMALIZE, compiled for spots and areas only): the cone's
    # smoothstep multiplies the rounding error of l.axis by up to 1 / (spot blend spread)
    cos_to_axis = g.vmath("DOT_PRODUCT", g.vmath("NORMALIZE", to_light), axis)
    cos_half = g.math("COSINE", g.math("MULTIPLY", i("Spot Size"), 0.5))
    spread = g.math("MULTIPLY", g.math("SUBTRACT", 1.0, cos_half), i("Spot Blend"))
    spot = g.add("ShaderNodeMapRange", {
        "Value": cos_to_axis, "From Min": cos_half,
        "From Max": g.math("ADD", cos_half, g.math("MAXIMUM", spread, 1e-7)),
    }, interpolation_type="SMOOTHSTEP", clamp=True)["Result"]
    cone = g.mix("FLOAT", is_spot, 1.0, spot)
    cone = g.mix("FLOAT", is_area, cone, g.math("MAXIMUM", cos_to_axis, 0.0))
    attenuation = g.math("DIVIDE", 1.0, denominator)
    shape = g.math("MULTIPLY", cone, attenuation)

    g.frame("Intensity I: colour, strength and the light's factors")
    scale = g.mix("FLOAT", is_sun, PHYSICAL_SCALE_LOCAL, PHYSICAL_SCALE_SUN)
    scale = g.mix("FLOAT", is_area, scale, PHYSICAL_SCALE_AREA)
    watts = g.math("MULTIPLY", i("Power"), g.math("POWER", 2.0, i("Exposure")))
    intensity = g.mix("FLOAT", i("Physical Units"), i("Intensity"), g.math("MULTIPLY", watts, scale))
    strength = g.math("MULTIPLY", intensity, i("Visible"))
    encoded = g.group(ENCODE_NAME, {"Color": i("Color")}).out
    color = g.mix("RGBA", i("Gamma Space"), i("Color"), encoded)
    diffuse_light = g.vmath("SCALE", color, scale=g.math("MULTIPLY", strength, i("Diffuse Factor")))
    specular_light = g.vmath("SCALE", color, scale=g.math("MULTIPLY", strength, i("Specular Factor")))

    g.frame("Diffuse max(0, n.l)")
    lit = g.math("MULTIPLY", g.vmath("DOT_PRODUCT", i("Normal"), to_light), inverse_d, clamp=True)
    diffuse_weight = g.math("MULTIPLY", lit, shape)

    g.frame("Specular max(0, a.h)^p, h = (l + o) / |l + o|")
    offset_dot_l = g.math("MULTIPLY", g.vmath("DOT_PRODUCT", i("Specular Offset"), to_light), inverse_d)
    inverse_h = g.math("INVERSE_SQRT", g.math("MULTIPLY_ADD", offset_dot_l, 2.0, i("Offset Term")))
    axis_dot_l = g.vmath("DOT_PRODUCT", i("Specular Axis"), to_light)
    cosine = g.math("MULTIPLY", g.math("MULTIPLY_ADD", axis_dot_l, inverse_d, i("Axis Dot Offset")), inverse_h,
                    clamp=True)
    gate = g.mix("FLOAT", i("Gate Specular"), 1.0, g.math("GREATER_THAN", lit, 0.0))
    lobe = g.math("MULTIPLY", g.math("POWER", cosine, i("Shininess")), gate)
    specular_weight = g.math("MULTIPLY", lobe, shape)

    g.frame("L: I (kd max(0, n.l) + ks max(0, n.h)^p) as emissions added to the sum")
    diffuse_color = g.vmath("MULTIPLY", i("Diffuse Color"), diffuse_light)
    specular_color = g.vmath("MULTIPLY", i("Specular Color"), specular_light)

    def emission(color, weight):
        return g.add("ShaderNodeEmission", {"Color": color, "Strength": g.math("MULTIPLY", weight, attenuation)}).out

    emissions = g.add("ShaderNodeAddShader", {0: emission(diffuse_color, lit), 1: emission(specular_color, lobe)}).out
    coned = g.add("ShaderNodeMixShader", {0: cone, 2: emissions}).out
    shader = g.add("ShaderNodeAddShader", {0: i("Shader In"), 1: coned}).out

    g.frame("L as a value, channel by channel (computed only where linked)")
    diffuse_parts = g.add("ShaderNodeSeparateXYZ", {"Vector": diffuse_color})
    specular_parts = g.add("ShaderNodeSeparateXYZ", {"Vector": specular_color})
    totals = {}
    for channel, axis_socket in CHANNELS:
        with_specular = g.math("MULTIPLY_ADD", specular_weight, specular_parts[axis_socket], i(f"Total {channel} In"))
        totals[f"Total {channel}"] = g.math("MULTIPLY_ADD", diffuse_weight, diffuse_parts[axis_socket], with_specular)

    g.frame("Term sums (computed only where linked)")
    diffuse = g.vmath("MULTIPLY_ADD", diffuse_light, diffuse_weight, i("Diffuse In"))
    specular = g.vmath("MULTIPLY_ADD", specular_light, specular_weight, i("Specular In"))
    g.output(Shader=shader, **totals, Diffuse=diffuse, Specular=specular, Cosine=lit)


LIGHT = GroupSpec(
    id="light",
    name=LIGHT_NAME,
    version=6,
    tree_type="ShaderNodeTree",
    inputs=SURFACE_INPUTS + LIGHT_INPUTS + COEFFICIENT_INPUTS + SUM_INPUTS,
    outputs=SUM_OUTPUTS,
    graph=_light_graph,
    description="One light's diffuse and specular contribution (used inside a Shading Lab Lights group)",
)

# Material inputs: API keyword -> socket. Defaults are the API's documented defaults.
_RELEASED_ORDER = ("ambient", "ambient_light", "diffuse", "specular", "shininess", "emission", "terms",
                   "specular_model", "gate_specular", "normalize", "units", "shading_space", "viewer", "two_sided")
"""The order of the inputs 0.2.0 saved (within each panel); a new parameter goes after them."""
_NORMAL = Socket("Normal", "VECTOR", hide_value=True, description="Shading normal (unlinked: the geometry normal)",
                 panel="Material")


def parameter_sockets(row) -> tuple:
    """The group inputs of one row of addon/params/material.py."""
    if row.kind == parameter.TERMS:
        return tuple(Socket(item.socket, "BOOL", item.identifier in row.default, description=item.description,
                            panel=row.group_panel) for item in row.items)
    if row.kind == parameter.COLOR:
        return (Socket(row.socket, "COLOR", (*row.default, 1.0), description=row.tooltip, panel=row.group_panel),)
    if row.kind == parameter.REAL:
        return (Socket(row.socket, "FLOAT", row.default, row.minimum, row.ui_options["soft_max"], row.tooltip,
                       panel=row.group_panel),)
    default = row.default == row.socket_on if row.kind == parameter.CHOICE else row.default
    return (Socket(row.socket, "BOOL", default, description=row.tooltip, panel=row.group_panel),)


def _interface():
    def position(row):
        return (material_params.GROUP_PANELS.index(row.group_panel),
                _RELEASED_ORDER.index(row.keyword) if row.keyword in _RELEASED_ORDER else len(_RELEASED_ORDER))

    sockets = [socket for row in sorted(material_params.MATERIAL, key=position) for socket in parameter_sockets(row)]
    first_not_material = next(index for index, socket in enumerate(sockets) if socket.panel != "Material")
    return (*sockets[:first_not_material], _NORMAL, *sockets[first_not_material:])


MATERIAL_INPUTS = _interface()


EEVEE_ENGINE_VALUE = 0
"""The value of EEVEE in RenderSettings.engine as a driver reads it: Blender registers its own
render engines first, EEVEE first of all (tests check it on every supported Blender)."""


def _blinn_phong_graph(g, lights_tree_name: str):
    """The material group's graph, with the given scene lights group inside it."""
    i = g.input
    geometry = g.add("ShaderNodeNewGeometry")
    g.frame("Normal n and view v")
    linked_normal = g.vmath("NORMALIZE", i("Normal"))
    has_normal = g.math("GREATER_THAN", g.vmath("LENGTH", linked_normal), 0.5)
    normal = g.mix("VECTOR", has_normal, geometry["Normal"], linked_normal)
    one_sided_back = g.math("MULTIPLY", geometry["Backfacing"], g.math("SUBTRACT", 1.0, i("Two-Sided")))
    n = g.vmath("SCALE", normal, scale=g.math("MULTIPLY_ADD", one_sided_back, -2.0, 1.0))
    camera_axis = g.combine_xyz(label="Camera view axis (driven)")
    for index, component in enumerate("XYZ"):
        path = f"camera.matrix_world[2][{index}]"
        camera_axis.drive(component, Driver("axis", (Var("axis", "SCENE_CONTEXT", None, path),)))
    v = g.mix("VECTOR", i("Infinite Viewer"), geometry["Incoming"], g.vmath("NORMALIZE", camera_axis.out))
    mirrored_view = g.vmath("REFLECT", g.vmath("SCALE", v, scale=-1.0), n)
    specular_axis = g.mix("VECTOR", i("Phong"), n, mirrored_view)
    blinn = g.math("SUBTRACT", 1.0, i("Phong"))
    specular_offset = g.vmath("SCALE", v, scale=blinn)
    axis_dot_offset = g.vmath("DOT_PRODUCT", specular_axis, specular_offset)
    offset_term = g.math("MULTIPLY_ADD", blinn, blinn, 1.0, label="1 + o.o (v is a unit vector)")

    g.frame("Material colours (encoded in Gamma Space)")

    def colour(name):
        encoded = g.group(ENCODE_NAME, {"Color": i(name)}).out
        return g.mix("RGBA", i("Gamma Space"), i(name), encoded)

    g.frame("Ambient ka Ia")
    ambient = g.vmath("SCALE", g.vmath("MULTIPLY", colour("Ambient"), colour("Ambient Light")),
                      scale=i("Use Ambient"))
    g.frame("kd and ks as the lights use them (term switches, normalisation)")
    p = i("Shininess")
    blinn_norm = g.math("MULTIPLY_ADD", p, 1.0 / (8.0 * math.pi), 1.0 / math.pi)
    phong_norm = g.math("MULTIPLY_ADD", p, 1.0 / (2.0 * math.pi), 1.0 / math.pi)
    norm = g.mix("FLOAT", i("Normalize"), 1.0, g.mix("FLOAT", i("Phong"), blinn_norm, phong_norm))
    kd = g.vmath("SCALE", colour("Diffuse"), scale=i("Use Diffuse"))
    ks = g.vmath("SCALE", colour("Specular"), scale=g.math("MULTIPLY", norm, i("Use Specular")))

    g.frame("Lights: ambient + emission + sum of kd I max(0, n.l) + ks I max(0, n.h)^p")
    unlit = g.vmath("ADD", ambient, colour("Emission"))
    unlit_channels = g.add("ShaderNodeSeparateXYZ", {"Vector": unlit})
    lights = g.group(lights_tree_name, {
        "Position": geometry["Position"], "Normal": n, "Specular Axis": specular_axis,
        "Specular Offset": specular_offset, "Axis Dot Offset": axis_dot_offset, "Offset Term": offset_term,
        "Shininess": p, "Physical Units": i("Physical Units"), "Gamma Space": i("Gamma Space"),
        "Gate Specular": i("Gate Specular"), "Diffuse Color": kd, "Specular Color": ks,
        **{f"Total {channel} In": unlit_channels[axis] for channel, axis in CHANNELS},
    }, label="Scene lights")
    g.frame("Term outputs (computed only where linked)")
    diffuse = g.vmath("MULTIPLY", kd, lights["Diffuse"])
    specular = g.vmath("MULTIPLY", ks, lights["Specular"])

    g.frame("L = ambient + diffuse + specular + emission")
    total = g.combine_xyz(*(lights[name] for name in TOTAL_OUTPUTS)).out
    clipped = g.vmath("MINIMUM", g.vmath("MAXIMUM", total, (0.0, 0.0, 0.0)), (1.0, 1.0, 1.0))
    shown_as_encoded = g.group(DECODE_NAME, {"Color": clipped}).out
    shown = g.mix("RGBA", i("Gamma Space"), total, shown_as_encoded)

    g.frame("Emitted: L (Cycles, linear: the lights' own emissions; EEVEE: L as a value), not seen by diffuse rays")
    linear = g.add("ShaderNodeAddShader", {0: lights["Shader"], 1: g.add("ShaderNodeEmission", {"Color": unlit}).out})
    emitted_value = g.add("ShaderNodeEmission", {"Color": shown}).out
    as_encoded = g.add("ShaderNodeMixShader", {0: i("Gamma Space"), 1: linear.out, 2: emitted_value})
    # EEVEE, preparing the material for each render, adds Math nodes for every Add and Mix Shader
    # (three per light) and names each by scanning all nodes: a cost cubic in the lights
    # (dev/light_add_cost.md). An unlinked factor of 0 makes it drop the branch of the lights'
    # emissions; Cycles folds the factor of 1 the other way.
    by_engine = g.add("ShaderNodeMixShader", {0: 1.0, 1: emitted_value, 2: as_encoded.out},
                      label="EEVEE: L as a value (factor 0, driven by the render engine)")
    by_engine.drive("Fac", Driver(f"engine != {EEVEE_ENGINE_VALUE}", (Var("engine", "SCENE_CONTEXT", None, "render.engine"),)))
    seen = g.add("ShaderNodeMixShader", {0: g.add("ShaderNodeLightPath")["Is Diffuse Ray"], 1: by_engine.out})
    g.output(Shader=seen.out, Color=shown, Ambient=ambient, Diffuse=diffuse, Specular=specular)


BLINN_PHONG = GroupSpec(
    id="blinn_phong",
    name=BLINN_PHONG_NAME,
    version=6,
    tree_type="ShaderNodeTree",
    inputs=MATERIAL_INPUTS,
    outputs=(
        Socket("Shader", "SHADER", description="Emission of L, seen by camera and glossy rays only"),
        Socket("Color", "COLOR", description="L as the material emits it"),
        Socket("Ambient", "COLOR", description="ka Ia"),
        Socket("Diffuse", "COLOR", description="kd sum_i I_i max(0, n.l_i)"),
        Socket("Specular", "COLOR", description="ks sum_i I_i max(0, n.h_i)^p"),
    ),
    graph=_blinn_phong_graph,
    description="Ambient + Lambert + Blinn-Phong (a local model: no shadows, no interreflection)",
)

LIGHTS_NAME = ".Shading Lab Lights"

# Custom properties on a Light datablock: the classic intensity and attenuation constants.
# Plain ID properties, so files keep them without the add-on.
CLASSIC_KEYS = {
    "intensity": "shading_lab_intensity",
    "constant": "shading_lab_constant",
    "linear": "shading_lab_linear",
    "quadratic": "shading_lab_quadratic",
}
CLASSIC_DEFAULTS = {"intensity": 1.0, "constant": 1.0, "linear": 0.0, "quadratic": 0.0}

LIGHT_NODE_KEYS = ("shading_lab_light", "shading_lab_light_data", "shading_lab_light_type")
"""On each light node of a lights group that holds a light: the light object it follows, its
datablock and type (what the node's drivers were made for)."""
SLOT_KEY = "shading_lab_light_slot"
"""On every light node of a lights group: its position in the chain of slots (0, 1, ...)."""
FREE_SLOT_LABEL = "Free light slot"

LIGHT_SLOT_BLOCK = 4
"""A lights group has slots for lights in blocks of this many, always at least one free: a
light added to a scene with a free slot only points that slot's drivers at it, which leaves
the material's node graph as it is. EEVEE (5.0) generates the same shader for it, and so
compiles nothing, when the slot's light type is the same as before: a free slot is a point
light of zero intensity (Blender's first light type), and EEVEE drops the Mix branches the
slot's type value rules out (dev/light_add_cost_probe.py, the shaders it dumps). The light
that takes the last free slot makes the group grow by a block (a recompile); each free slot
costs EEVEE one point light's shading (its values are uniforms), Cycles nothing (they fold)."""

LIGHT_DEFAULTS = {socket.name: (0.0, 0.0, 0.0) if socket.default is None else socket.default
                  for socket in LIGHT_INPUTS}
"""The input values of a light node that its drivers leave alone (a point light's spot cone)."""
FREE_SLOT_VALUES = {
    **LIGHT_DEFAULTS,
    "Location": (0.0, 0.0, 1e9),  # never at a shaded point: no 0 / 0
    "Color": (0.0, 0.0, 0.0, 1.0),
    "Intensity": 0.0,
    "Power": 0.0,
    "Visible": 0.0,
}
"""The inputs of a slot that holds no light: it adds exactly zero."""


def slot_values(light_object) -> dict:
    """The undriven input values of a slot holding light_object (None: a free slot)."""
    return FREE_SLOT_VALUES if light_object is None else LIGHT_DEFAULTS


def light_signature(light_object):
    return (light_object, light_object.data, light_object.data.type)


def _single(name, id_type, target, path, expression=None):
    return Driver(expression or name, (Var(name, id_type, target, path),))


def light_drivers(light_object):
    """(socket, component index, driver) for every input of a light slot holding light_object
    (None: a free slot). Every slot drives the same inputs, so that retargeting a slot only
    changes what its drivers read; what the light does not set (a point light's cone; all of
    a free slot) is driven by a constant, slot_values(light_object)."""
    followed = {} if light_object is None else {(socket, index): driver for socket, index, driver
                                                 in _followed_inputs(light_object)}
    values = slot_values(light_object)
    return [(socket.name, index, followed.get((socket.name, index)) or _constant(values[socket.name], index))
            for socket in LIGHT_INPUTS for index in _COMPONENTS[socket.kind]]


_COMPONENTS = {"FLOAT": (-1,), "VECTOR": (0, 1, 2), "COLOR": (0, 1, 2)}
"""The components of an input a driver sets (a colour's alpha is not used)."""


def _constant(value, index: int) -> Driver:
    return Driver(repr(float(value if index < 0 else value[index])), ())


def _followed_inputs(light_object):
    """(socket, component index, driver) for the inputs of a light slot that follow the light."""
    data = light_object.data
    drivers = [("Type", -1, _single("t", "LIGHT", data, "type"))]
    for index in range(3):
        drivers += [
            ("Location", index, _single("m", "OBJECT", light_object, f"matrix_world[3][{index}]")),
            ("Axis", index, _single("m", "OBJECT", light_object, f"matrix_world[2][{index}]")),
            ("Color", index, Driver("c * (1 + u * (t - 1))", (
                Var("c", "LIGHT", data, f"color[{index}]"),
                Var("u", "LIGHT", data, "use_temperature"),
                Var("t", "LIGHT", data, f"temperature_color[{index}]"),
            ))),
        ]
    for index, key in enumerate(("constant", "linear", "quadratic")):
        drivers.append(("Attenuation", index, _single("k", "LIGHT", data, f'["{CLASSIC_KEYS[key]}"]')))
    drivers += [
        ("Intensity", -1, _single("i", "LIGHT", data, f'["{CLASSIC_KEYS["intensity"]}"]')),
        ("Power", -1, _single("e", "LIGHT", data, "energy")),
        ("Exposure", -1, _single("x", "LIGHT", data, "exposure")),
        ("Diffuse Factor", -1, _single("f", "LIGHT", data, "diffuse_factor")),
        ("Specular Factor", -1, _single("f", "LIGHT", data, "specular_factor")),
        ("Visible", -1, _single("h", "OBJECT", light_object, "hide_render", "1 - h")),
    ]
    if data.type == "SPOT":
        drivers += [
            ("Spot Size", -1, _single("s", "LIGHT", data, "spot_size")),
            ("Spot Blend", -1, _single("b", "LIGHT", data, "spot_blend")),
        ]
    return drivers


UNSEQUENCED_LIGHTS = 16
"""Where L is computed as a value (Gamma Space), Cycles' SVM compiler (4.5, 5.0) evaluates
every node whose inputs are ready, so without a dependency all lights' intermediate values
are live at once and about 90 lights overflow its stack ("out of SVM stack space"). In Gamma
Space, lights after the first UNSEQUENCED_LIGHTS therefore take the position through a zero
computed from the previous light's max(0, n.l) (three cheap nodes), which makes Cycles
finish each light before starting the next; in linear space the zero folds away (Cycles
compiles the emissions light by light). Each spot also holds one stack value to the end of
the shader, for its cone's Mix Shader (in linear space 200 lights, half of them spots,
compile)."""


def _lights_graph(g, light_objects):
    """One LIGHT node per slot (light_objects: a light object, or None for a free slot), every
    input of a slot that holds a light driven by it, each adding to the sums the one before it
    passes on (the Total channels start from the material's ambient + emission)."""
    shared = {socket.name: g.input(socket.name) for socket in SURFACE_INPUTS + COEFFICIENT_INPUTS}
    sums = {name: g.input(f"{name} In") for name in TOTAL_OUTPUTS}
    previous = None
    for index, light_object in enumerate(light_objects):
        inputs = {**shared, **{f"{name} In": value for name, value in sums.items()}}
        if index >= UNSEQUENCED_LIGHTS:
            cosine = previous["Cosine"]
            zero = g.math("MULTIPLY", g.math("SUBTRACT", cosine, cosine), shared["Gamma Space"],
                          label="Sequence after the light before (Gamma Space)")
            inputs["Position"] = g.vmath("ADD", shared["Position"], zero)
        if light_object is None:
            inputs.update(FREE_SLOT_VALUES)
        previous = g.group(LIGHT_NAME, inputs, label=slot_label(light_object))
        previous.custom[SLOT_KEY] = index
        if light_object is not None:
            previous.custom.update(zip(LIGHT_NODE_KEYS, light_signature(light_object)))
        for socket, component, driver in light_drivers(light_object):
            previous.drive(socket, driver, component)
        sums = {socket.name: previous[socket.name] for socket in LIGHTS_OUTPUTS}
    g.output(**sums)


def slot_label(light_object) -> str:
    return FREE_SLOT_LABEL if light_object is None else light_object.name


LIGHTS = GroupSpec(
    id="scene_lights",
    name=LIGHTS_NAME,
    version=6,
    tree_type="ShaderNodeTree",
    inputs=SURFACE_INPUTS + COEFFICIENT_INPUTS + TOTAL_INPUTS,
    outputs=LIGHTS_OUTPUTS,
    graph=_lights_graph,
    description="The lights of one scene, each driven by its light datablock (kept in sync by Shading Lab)",
)
