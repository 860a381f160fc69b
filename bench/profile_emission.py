"""Profile benchmark 1's Blinn-Phong / Emission ratio on COPIES of the node groups.

    .venv/bin/python bench/profile_emission.py [--quick] [--samples 16] [--out FILE]
        [--blend /tmp/shading-lab-profile.blend] [--lights 3]

Builds the scene of benchmark 1, makes variant copies of the "Shading Lab Blinn-Phong",
"Shading Lab Lights" and "Shading Lab Light" groups (untagged, so the add-on's sync never
touches them), each in its own material, saves everything to a scratch .blend and times all
variants side by side (rotating order, medians), at 16 samples and at 1 sample (what a
render costs before sampling: sync, shader compile). The add-on's own groups are not changed.
Variants whose maths is unchanged are also compared pixel by pixel with the original.

A record of one profiling session, not part of bench/run.py: it edits the groups as they were
at commit a38ebd2 (two parallel Diffuse/Specular sums, before the per-light graph was made to
fold and to add into one Total chain). Run it on that checkout to reproduce
bench/results/profile_emission_round*.json; the current groups have other sockets.
"""

import argparse
import json
import pathlib
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

bpy = common.bpy
TAG = "shading_lab_group"


# -- copies of the groups ------------------------------------------------------------------------
def copy_tree(tree, name):
    copy = tree.copy()
    copy.name = name
    for key in (TAG, "shading_lab_version"):
        if key in copy:
            del copy[key]
    return copy


def group_nodes(tree, tree_name_part):
    return [n for n in tree.nodes if n.bl_idname == "ShaderNodeGroup" and n.node_tree
            and tree_name_part in n.node_tree.name]


def material_with(base_material, bp_tree, name):
    material = base_material.copy()
    material.name = name
    group_node = next(n for n in material.node_tree.nodes if n.bl_idname == "ShaderNodeGroup")
    group_node.node_tree = bp_tree
    return material


class Groups:
    def __init__(self, material):
        self.material = material
        self.bp = next(n for n in material.node_tree.nodes if n.bl_idname == "ShaderNodeGroup").node_tree
        self.lights_node = group_nodes(self.bp, "Shading Lab Lights")[0]
        self.lights = self.lights_node.node_tree
        self.light = group_nodes(self.lights, "Shading Lab Light")[0].node_tree

    def variant(self, name, *, bp=None, lights=None, light=None):
        """A material using copies: bp(tree), lights(tree), light(tree) edit them in place."""
        bp_tree = copy_tree(self.bp, f"BP {name}")
        lights_tree = copy_tree(self.lights, f"Lights {name}")
        light_tree = copy_tree(self.light, f"Light {name}") if light else self.light
        for node in group_nodes(lights_tree, "Shading Lab Light"):
            node.node_tree = light_tree
        group_nodes(bp_tree, "Shading Lab Lights")[0].node_tree = lights_tree
        if light:
            light(light_tree)
        if lights:
            lights(lights_tree)
        if bp:
            bp(bp_tree)
        return material_with(self.material, bp_tree, name)


# -- graph edits ---------------------------------------------------------------------------------
def builder():
    return common.importlib.import_module(f"{common.PACKAGE}.node_groups.builder")


def rebuild(tree, graph_function):
    """Replace a group's nodes by graph_function(g) recorded with the add-on's builder (the
    interface, and so every group node's driven inputs, are kept)."""
    b = builder()
    graph = b.Graph(None)
    graph_function(graph)
    b.realise(tree, graph)


def empty_lights(tree):
    for node in list(tree.nodes):
        if node.bl_idname == "ShaderNodeGroup":
            tree.nodes.remove(node)


def keep_lights(count):
    def edit(tree):
        lights = [n for n in tree.nodes if n.bl_idname == "ShaderNodeGroup"]
        for node in lights[count:]:
            tree.nodes.remove(node)
        # the sums of removed lights now lack an input (0): still one ADD per light removed
    return edit


def no_light_path(tree):
    """Emission strength 1 - 0 (the Light Path node's input unlinked, set to 0)."""
    for node in list(tree.nodes):
        if node.bl_idname == "ShaderNodeLightPath":
            for link in list(tree.links):
                if link.from_node == node:
                    link.to_socket.default_value = 0.0
            tree.nodes.remove(node)


def minimal_light(g):
    """Lambert only: I c max(0, n.normalize(location - p)); no specular."""
    i = g.input
    l = g.vmath("NORMALIZE", g.vmath("SUBTRACT", i("Location"), i("Position")))
    lit = g.math("MAXIMUM", g.vmath("DOT_PRODUCT", i("Normal"), l), 0.0)
    g.output(Diffuse=g.vmath("SCALE", i("Color"), scale=g.math("MULTIPLY", lit, i("Intensity"))))


def lights_passthrough(tree):
    """No light nodes: the lights group's Diffuse and Specular are its Normal input (a value
    that varies, so the material's own maths after the lights does not fold away)."""
    empty_lights(tree)
    group_input = next(n for n in tree.nodes if n.bl_idname == "NodeGroupInput")
    output = next(n for n in tree.nodes if n.bl_idname == "NodeGroupOutput")
    for term in ("Diffuse", "Specular"):
        tree.links.new(group_input.outputs["Normal"], output.inputs[term])


def single_sum_chain(tree):
    """Stack test only (not the same maths): one running sum of Diffuse + Specular over the
    lights instead of two sums side by side; the group's Specular output is left at zero."""
    lights = [n for n in tree.nodes if n.bl_idname == "ShaderNodeGroup"]
    for node in list(tree.nodes):
        if node.bl_idname == "ShaderNodeVectorMath":
            tree.nodes.remove(node)
    output = next(n for n in tree.nodes if n.bl_idname == "NodeGroupOutput")
    total = None
    for node in lights:
        both = tree.nodes.new("ShaderNodeVectorMath")
        both.operation = "ADD"
        tree.links.new(node.outputs["Diffuse"], both.inputs[0])
        tree.links.new(node.outputs["Specular"], both.inputs[1])
        if total is not None:
            running = tree.nodes.new("ShaderNodeVectorMath")
            running.operation = "ADD"
            tree.links.new(total, running.inputs[0])
            tree.links.new(both.outputs[0], running.inputs[1])
            total = running.outputs[0]
        else:
            total = both.outputs[0]
    tree.links.new(total, output.inputs["Diffuse"])


def light_diffuse_only(tree):
    for link in list(tree.links):
        if link.to_node.bl_idname == "NodeGroupOutput" and link.to_socket.name == "Specular":
            tree.links.remove(link)


def light_specular_only(tree):
    for link in list(tree.links):
        if link.to_node.bl_idname == "NodeGroupOutput" and link.to_socket.name == "Diffuse":
            tree.links.remove(link)


def lean_light_graph(g, *, attenuation=True, sun_fold=True, gate_fold=True):
    """The same maths as node_groups/blinn_phong.py's _light_graph, arranged so that Cycles'
    constant folding removes what a light's (constant, driven) inputs make unnecessary:

    * sun_fold: to_light = mix(is_sun, location - p, axis) instead of p * (is_sun - 1) + anchor
      (a MULTIPLY_ADD by a constant 0 is not folded): for a sun, l, n.l's input and d fold.
    * attenuation: k0 + k1 d + k2 d^2 in scalar maths from a Separate XYZ of k (a multiply by a
      constant 0 and an add of 0 fold) instead of dot(k, (1, d, d^2)) (never folded): with the
      classic default (1, 0, 0) the denominator folds to 1, the divide and d away.
    * gate_fold: the gate as mix(Gate Specular, 1, n.l > 0) (folds to 1 when off, and its
      multiply with it) instead of n.l > mix(Gate Specular, -2, 0) (a compare at run time).
    """
    spec = common.spec_module()
    i = g.input
    is_sun = g.math("COMPARE", i("Type"), spec.LIGHT_TYPE_CODES["SUN"], 0.5)
    is_spot = g.math("COMPARE", i("Type"), spec.LIGHT_TYPE_CODES["SPOT"], 0.5)
    is_area = g.math("COMPARE", i("Type"), spec.LIGHT_TYPE_CODES["AREA"], 0.5)
    axis = g.vmath("NORMALIZE", i("Axis"))
    if sun_fold:
        to_light = g.mix("VECTOR", is_sun, g.vmath("SUBTRACT", i("Location"), i("Position")), axis)
    else:
        anchor = g.mix("VECTOR", is_sun, i("Location"), axis)
        to_light = g.vmath("MULTIPLY_ADD", i("Position"), g.math("SUBTRACT", is_sun, 1.0), anchor)
    l = g.vmath("NORMALIZE", to_light)
    d_squared = g.vmath("DOT_PRODUCT", to_light, to_light)
    d = g.math("SQRT", d_squared)
    k = g.mix("VECTOR", i("Physical Units"), i("Attenuation"), (0.0, 0.0, 1.0))
    k = g.mix("VECTOR", is_sun, k, (1.0, 0.0, 0.0))
    if attenuation:
        parts = g.add("ShaderNodeSeparateXYZ", {"Vector": k})
        denominator = g.math("ADD", parts["X"], g.math("ADD", g.math("MULTIPLY", parts["Y"], d),
                                                        g.math("MULTIPLY", parts["Z"], d_squared)))
    else:
        denominator = g.vmath("DOT_PRODUCT", k, g.combine_xyz(1.0, d, d_squared).out)
    cos_to_axis = g.vmath("DOT_PRODUCT", l, axis)
    cos_half = g.math("COSINE", g.math("MULTIPLY", i("Spot Size"), 0.5))
    spread = g.math("MULTIPLY", g.math("SUBTRACT", 1.0, cos_half), i("Spot Blend"))
    spot = g.add("ShaderNodeMapRange", {
        "Value": cos_to_axis, "From Min": cos_half,
        "From Max": g.math("ADD", cos_half, g.math("MAXIMUM", spread, 1e-7)),
    }, interpolation_type="SMOOTHSTEP", clamp=True)["Result"]
    cone = g.mix("FLOAT", is_spot, 1.0, spot)
    cone = g.mix("FLOAT", is_area, cone, g.math("MAXIMUM", cos_to_axis, 0.0))
    scale = g.mix("FLOAT", is_sun, spec.PHYSICAL_SCALE_LOCAL, spec.PHYSICAL_SCALE_SUN)
    scale = g.mix("FLOAT", is_area, scale, spec.PHYSICAL_SCALE_AREA)
    watts = g.math("MULTIPLY", i("Power"), g.math("POWER", 2.0, i("Exposure")))
    intensity = g.mix("FLOAT", i("Physical Units"), i("Intensity"), g.math("MULTIPLY", watts, scale))
    falloff = g.math("DIVIDE", g.math("MULTIPLY", g.math("MULTIPLY", intensity, i("Visible")), cone), denominator)
    encoded = g.group(spec.ENCODE_NAME, {"Color": i("Color")}).out
    color = g.mix("RGBA", i("Gamma Space"), i("Color"), encoded)
    n_dot_l = g.vmath("DOT_PRODUCT", i("Normal"), l)
    lit = g.math("MAXIMUM", n_dot_l, 0.0)
    diffuse = g.vmath("SCALE", color, scale=g.math("MULTIPLY", g.math("MULTIPLY", lit, falloff),
                                                      i("Diffuse Factor")))
    h = g.vmath("NORMALIZE", g.vmath("ADD", l, i("Specular Offset")))
    cosine = g.math("MAXIMUM", g.vmath("DOT_PRODUCT", i("Specular Axis"), h), 0.0)
    lobe = g.math("POWER", cosine, i("Shininess"))
    if gate_fold:
        gate = g.mix("FLOAT", i("Gate Specular"), 1.0, g.math("GREATER_THAN", n_dot_l, 0.0))
    else:
        gate = g.math("GREATER_THAN", n_dot_l, g.mix("FLOAT", i("Gate Specular"), -2.0, 0.0))
    weight = g.math("MULTIPLY", g.math("MULTIPLY", lobe, gate), g.math("MULTIPLY", falloff, i("Specular Factor")))
    specular = g.vmath("SCALE", color, scale=weight)
    g.output(Diffuse=diffuse, Specular=specular)


def scalar_light_graph(g, *, weights_out=False):
    """The same model with the direction l never formed: every cosine is a dot product with
    the unnormalised to-light vector t times 1/|t| (one INVERSE_SQRT shared by all of them),
    and the half-vector's length from |l + o|^2 = 1 + 2 l.o + o.o, so the two NORMALIZE and
    the ADD of the original go; the sun's t is constant (folded), so is its 1/|t|. A.o and o.o
    are computed once per material (in the lights group) and passed in. Plus lean_all's folds.

    weights_out: output the scalar diffuse and specular weights and the light's colour (the
    lights group then accumulates colour * weight with one vector MULTIPLY_ADD per term)
    instead of the two coloured terms (SCALE here, then ADD in the lights group).
    """
    spec = common.spec_module()
    i = g.input
    is_sun = g.math("COMPARE", i("Type"), spec.LIGHT_TYPE_CODES["SUN"], 0.5)
    is_spot = g.math("COMPARE", i("Type"), spec.LIGHT_TYPE_CODES["SPOT"], 0.5)
    is_area = g.math("COMPARE", i("Type"), spec.LIGHT_TYPE_CODES["AREA"], 0.5)
    axis = g.vmath("NORMALIZE", i("Axis"))
    t = g.mix("VECTOR", is_sun, g.vmath("SUBTRACT", i("Location"), i("Position")), axis)
    d_squared = g.vmath("DOT_PRODUCT", t, t)
    inverse_d = g.math("INVERSE_SQRT", d_squared)
    d = g.math("MULTIPLY", d_squared, inverse_d)
    k = g.mix("VECTOR", i("Physical Units"), i("Attenuation"), (0.0, 0.0, 1.0))
    k = g.mix("VECTOR", is_sun, k, (1.0, 0.0, 0.0))
    parts = g.add("ShaderNodeSeparateXYZ", {"Vector": k})
    denominator = g.math("ADD", parts["X"], g.math("ADD", g.math("MULTIPLY", parts["Y"], d),
                                                    g.math("MULTIPLY", parts["Z"], d_squared)))
    cos_to_axis = g.math("MULTIPLY", g.vmath("DOT_PRODUCT", t, axis), inverse_d)
    cos_half = g.math("COSINE", g.math("MULTIPLY", i("Spot Size"), 0.5))
    spread = g.math("MULTIPLY", g.math("SUBTRACT", 1.0, cos_half), i("Spot Blend"))
    spot = g.add("ShaderNodeMapRange", {
        "Value": cos_to_axis, "From Min": cos_half,
        "From Max": g.math("ADD", cos_half, g.math("MAXIMUM", spread, 1e-7)),
    }, interpolation_type="SMOOTHSTEP", clamp=True)["Result"]
    cone = g.mix("FLOAT", is_spot, 1.0, spot)
    cone = g.mix("FLOAT", is_area, cone, g.math("MAXIMUM", cos_to_axis, 0.0))
    scale = g.mix("FLOAT", is_sun, spec.PHYSICAL_SCALE_LOCAL, spec.PHYSICAL_SCALE_SUN)
    scale = g.mix("FLOAT", is_area, scale, spec.PHYSICAL_SCALE_AREA)
    watts = g.math("MULTIPLY", i("Power"), g.math("POWER", 2.0, i("Exposure")))
    intensity = g.mix("FLOAT", i("Physical Units"), i("Intensity"), g.math("MULTIPLY", watts, scale))
    falloff = g.math("DIVIDE", g.math("MULTIPLY", g.math("MULTIPLY", intensity, i("Visible")), cone), denominator)
    encoded = g.group(spec.ENCODE_NAME, {"Color": i("Color")}).out
    color = g.mix("RGBA", i("Gamma Space"), i("Color"), encoded)
    n_dot_l = g.math("MULTIPLY", g.vmath("DOT_PRODUCT", i("Normal"), t), inverse_d)
    lit = g.math("MAXIMUM", n_dot_l, 0.0)
    diffuse_weight = g.math("MULTIPLY", g.math("MULTIPLY", lit, falloff), i("Diffuse Factor"))
    a_dot_l = g.math("MULTIPLY", g.vmath("DOT_PRODUCT", i("Specular Axis"), t), inverse_d)
    o_dot_l = g.math("MULTIPLY", g.vmath("DOT_PRODUCT", i("Specular Offset"), t), inverse_d)
    h_squared = g.math("ADD", g.math("MULTIPLY_ADD", o_dot_l, 2.0, 1.0), i("Offset Dot Offset"))
    inverse_h = g.math("INVERSE_SQRT", g.math("MAXIMUM", h_squared, 1e-20))
    cosine = g.math("MAXIMUM", g.math("MULTIPLY", g.math("ADD", a_dot_l, i("Axis Dot Offset")), inverse_h), 0.0)
    lobe = g.math("POWER", cosine, i("Shininess"))
    gate = g.mix("FLOAT", i("Gate Specular"), 1.0, g.math("GREATER_THAN", n_dot_l, 0.0))
    specular_weight = g.math("MULTIPLY", g.math("MULTIPLY", lobe, gate),
                             g.math("MULTIPLY", falloff, i("Specular Factor")))
    if weights_out:
        g.output(**{"Diffuse Weight": diffuse_weight, "Specular Weight": specular_weight, "Light Color": color})
    else:
        g.output(Diffuse=g.vmath("SCALE", color, scale=diffuse_weight),
                 Specular=g.vmath("SCALE", color, scale=specular_weight))


def scalar(weights_out=False):
    def edit_light(tree):
        # at the end of the last panel: the lights group's drivers address inputs by index
        last_panel = [item for item in tree.interface.items_tree if item.item_type == "PANEL"][-1]
        for name in ("Axis Dot Offset", "Offset Dot Offset"):
            tree.interface.new_socket(name, in_out="INPUT", socket_type="NodeSocketFloat", parent=last_panel)
        if weights_out:
            for name, kind in (("Diffuse Weight", "NodeSocketFloat"), ("Specular Weight", "NodeSocketFloat"),
                               ("Light Color", "NodeSocketColor")):
                tree.interface.new_socket(name, in_out="OUTPUT", socket_type=kind)
        rebuild(tree, lambda g: scalar_light_graph(g, weights_out=weights_out))

    def edit_lights(tree):
        group_input = next(n for n in tree.nodes if n.bl_idname == "NodeGroupInput")
        output = next(n for n in tree.nodes if n.bl_idname == "NodeGroupOutput")
        a_o = tree.nodes.new("ShaderNodeVectorMath")
        a_o.operation = "DOT_PRODUCT"
        tree.links.new(group_input.outputs["Specular Axis"], a_o.inputs[0])
        tree.links.new(group_input.outputs["Specular Offset"], a_o.inputs[1])
        o_o = tree.nodes.new("ShaderNodeVectorMath")
        o_o.operation = "DOT_PRODUCT"
        tree.links.new(group_input.outputs["Specular Offset"], o_o.inputs[0])
        tree.links.new(group_input.outputs["Specular Offset"], o_o.inputs[1])
        lights = [n for n in tree.nodes if n.bl_idname == "ShaderNodeGroup"]
        for node in lights:
            tree.links.new(a_o.outputs["Value"], node.inputs["Axis Dot Offset"])
            tree.links.new(o_o.outputs["Value"], node.inputs["Offset Dot Offset"])
        if weights_out:
            for node in list(tree.nodes):
                if node.bl_idname == "ShaderNodeVectorMath" and node.operation == "ADD":
                    tree.nodes.remove(node)
            for term in ("Diffuse", "Specular"):
                total = None
                for node in lights:
                    fma = tree.nodes.new("ShaderNodeVectorMath")
                    fma.operation = "MULTIPLY_ADD"
                    tree.links.new(node.outputs["Light Color"], fma.inputs[0])
                    tree.links.new(node.outputs[f"{term} Weight"], fma.inputs[1])
                    if total is None:
                        fma.inputs[2].default_value = (0.0, 0.0, 0.0)
                    else:
                        tree.links.new(total, fma.inputs[2])
                    total = fma.outputs["Vector"]
                tree.links.new(total, output.inputs[term])
    return {"light": edit_light, "lights": edit_lights}


def lean(**options):
    return lambda tree: rebuild(tree, lambda g: lean_light_graph(g, **options))


def light_without_encode(tree):
    """The per-light sRGB encode group node and its mix removed (Color straight through)."""
    for node in list(tree.nodes):
        if node.bl_idname == "ShaderNodeGroup":
            tree.nodes.remove(node)


def bp_without_encodes(tree):
    """The material group's sRGB encode/decode groups removed (their mixes keep input A)."""
    for node in list(tree.nodes):
        if node.bl_idname == "ShaderNodeGroup" and "sRGB" in node.node_tree.name:
            tree.nodes.remove(node)


CHAIN_LENGTH = 40
CHAINS = ("float_multiply_add", "vector_multiply_add", "vector_add", "vector_scale", "vector_normalize",
          "vector_dot_combine", "float_x3_multiply_add",
          "vector_scale_by_one")


def emission_chain(kind, count=CHAIN_LENGTH):
    """Calibration: an Emission whose colour is a chain of count nodes fed by the position
    (nothing folds): what one node of a kind costs in this scene (minus emission, over count)."""
    material, tree = common.helpers.new_material(f"Emission + {count} {kind}")
    geometry = tree.nodes.new("ShaderNodeNewGeometry")
    value = geometry.outputs["Position"]

    def node(bl_idname, operation=None, *defaults):
        made = tree.nodes.new(bl_idname)
        if operation:
            made.operation = operation
        for index, default in defaults:
            made.inputs[index].default_value = default
        return made

    if kind == "float_x3_multiply_add":
        separate = tree.nodes.new("ShaderNodeSeparateXYZ")
        combine = tree.nodes.new("ShaderNodeCombineXYZ")
        tree.links.new(value, separate.inputs[0])
        for axis in range(3):
            component = separate.outputs[axis]
            for _ in range(count // 3):
                made = node("ShaderNodeMath", "MULTIPLY_ADD", (1, 0.999), (2, 0.001))
                tree.links.new(component, made.inputs[0])
                component = made.outputs[0]
            tree.links.new(component, combine.inputs[axis])
        value = combine.outputs[0]
    else:
        for index in range(count):
            if kind == "float_multiply_add":
                made = node("ShaderNodeMath", "MULTIPLY_ADD", (1, 0.999), (2, 0.001))
                tree.links.new(value, made.inputs[0])
                value = made.outputs[0]
            elif kind == "vector_multiply_add":
                made = node("ShaderNodeVectorMath", "MULTIPLY_ADD", (1, (0.999,) * 3), (2, (0.001,) * 3))
                tree.links.new(value, made.inputs[0])
                value = made.outputs["Vector"]
            elif kind == "vector_add":
                made = node("ShaderNodeVectorMath", "ADD", (1, (0.001,) * 3))
                tree.links.new(value, made.inputs[0])
                value = made.outputs["Vector"]
            elif kind == "vector_scale_by_one":
                made = node("ShaderNodeVectorMath", "SCALE")
                made.inputs["Scale"].default_value = 1.0
                tree.links.new(value, made.inputs[0])
                value = made.outputs["Vector"]
            elif kind == "vector_scale":
                made = node("ShaderNodeVectorMath", "SCALE")
                made.inputs["Scale"].default_value = 0.999
                tree.links.new(value, made.inputs[0])
                value = made.outputs["Vector"]
            elif kind == "vector_normalize":
                made = node("ShaderNodeVectorMath", "NORMALIZE")
                tree.links.new(value, made.inputs[0])
                value = made.outputs["Vector"]
                if index % 2 == 0:  # keep it from being a repeated no-op: alternate with an add
                    add = node("ShaderNodeVectorMath", "ADD", (1, (0.1, 0.2, 0.3)))
                    tree.links.new(value, add.inputs[0])
                    value = add.outputs["Vector"]
            elif kind == "vector_dot_combine":  # half dot products, half combine: a float per step
                if index % 2 == 0:
                    made = node("ShaderNodeVectorMath", "DOT_PRODUCT", (1, (0.3, 0.5, 0.7)))
                    tree.links.new(value, made.inputs[0])
                    value = made.outputs["Value"]
                else:
                    made = node("ShaderNodeCombineXYZ", None, (1, 0.5), (2, 0.25))
                    tree.links.new(value, made.inputs[0])
                    value = made.outputs[0]
    emission = tree.nodes.new("ShaderNodeEmission")
    tree.links.new(value, emission.inputs["Color"])
    out = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(emission.outputs[0], out.inputs["Surface"])
    material.cycles.emission_sampling = "NONE"
    return material


# -- the run -------------------------------------------------------------------------------------
SAME_MATHS = ("lean_all", "lean_sun_fold", "lean_attenuation", "lean_gate", "no_light_path", "scalar_light",
              "scalar_light_fma_sums")


def build(light_count):
    api = common.load_extension()
    scene = common.empty_scene()
    common.render_settings(scene)
    objects = common.add_scene_geometry(scene)
    if light_count == 3:
        common.add_three_lights(scene)
    else:
        common.add_many_lights(scene, light_count)
    original = api.blinn_phong_material("Blinn-Phong", scene=scene)
    groups = Groups(original)
    variants = {
        "blinn_phong": original,
        "emission": common.emission_material(),
        "no_lights": groups.variant("no_lights", lights=empty_lights),
        "one_light": groups.variant("one_light", lights=keep_lights(1)),
        "single_sum_chain": groups.variant("single_sum_chain", lights=single_sum_chain),
        "lights_passthrough": groups.variant("lights_passthrough", lights=lights_passthrough),
        "no_light_path": groups.variant("no_light_path", bp=no_light_path),
        "minimal_light": groups.variant("minimal_light", light=lambda t: rebuild(t, minimal_light)),
        "light_diffuse_only": groups.variant("light_diffuse_only", light=light_diffuse_only),
        "light_specular_only": groups.variant("light_specular_only", light=light_specular_only),
        "light_no_encode": groups.variant("light_no_encode", light=light_without_encode),
        "bp_no_encodes": groups.variant("bp_no_encodes", bp=bp_without_encodes),
        "lean_sun_fold": groups.variant("lean_sun_fold", light=lean(attenuation=False, gate_fold=False)),
        "lean_attenuation": groups.variant("lean_attenuation", light=lean(sun_fold=False, gate_fold=False)),
        "lean_gate": groups.variant("lean_gate", light=lean(sun_fold=False, attenuation=False)),
        "lean_all": groups.variant("lean_all", light=lean()),
        "scalar_light": groups.variant("scalar_light", **scalar()),
        "scalar_light_fma_sums": groups.variant("scalar_light_fma_sums", **scalar(weights_out=True)),
    }
    for kind in CHAINS:
        variants[f"chain_{kind}"] = emission_chain(kind)
    return scene, objects, variants


def compare_pixels(scene, objects, variants):
    """Max |difference| to the original of the variants whose maths is unchanged."""
    renders = {}
    for name in ("blinn_phong", "light_diffuse_only", "single_sum_chain") + SAME_MATHS:
        common.assign(objects, variants[name])
        renders[name] = common.check_render(scene, f"profile-{name}", size=128)
        renders[name]["pixels"] = common.helpers.load_pixels(common.helpers.OUT / f"profile-{name}.exr")
    base = renders["blinn_phong"]["pixels"]
    return {name: {"max_abs_difference": float(abs(renders[name]["pixels"] - base).max()),
                   "mean_rgb": renders[name]["mean_rgb"], "errors": renders[name]["errors"]}
            for name in ("blinn_phong", "light_diffuse_only", "single_sum_chain") + SAME_MATHS}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--samples", type=int, default=common.SAMPLES)
    parser.add_argument("--lights", type=int, default=3)
    parser.add_argument("--only", nargs="*")
    parser.add_argument("--check-only", action="store_true", help="the pixel comparison only")
    parser.add_argument("--out", type=pathlib.Path, default=pathlib.Path("/tmp/shading-lab-profile.json"))
    parser.add_argument("--blend", type=pathlib.Path, default=pathlib.Path("/tmp/shading-lab-profile.blend"))
    args = parser.parse_args()
    started = time.perf_counter()
    scene, objects, variants = build(args.lights)
    if args.only:
        variants = {k: v for k, v in variants.items() if k in args.only or k in ("blinn_phong", "emission")}
    bpy.ops.wm.save_as_mainfile(filepath=str(args.blend), check_existing=False)
    result = {**common.environment(), "lights": args.lights, "blend": str(args.blend)}
    result["pixel_check"] = compare_pixels(scene, objects, variants) if not args.only else {}
    if args.check_only:
        print(json.dumps(result["pixel_check"], indent=1))
        return
    for samples in (args.samples, 1):
        scene.cycles.samples = samples
        repeats = (2 if args.quick else 5) if samples > 1 else (3 if args.quick else 7)
        times, errors, _warm = common.side_by_side(scene, variants, repeats, lambda m: common.assign(objects, m))
        medians = {k: common.median(v) for k, v in times.items()}
        cpu = {k: common.median(v) for k, v in times.cpu.items()}
        result[f"samples_{samples}"] = {
            "median_cpu_seconds": cpu,
            "cpu_over_emission": {k: cpu[k] / cpu["emission"] for k in cpu},
            "cpu_minus_emission_seconds": {k: cpu[k] - cpu["emission"] for k in cpu},
            "all_cpu": times.cpu,
            "median_seconds": medians,
            "over_emission": {k: medians[k] / medians["emission"] for k in medians},
            "over_blinn_phong": {k: medians[k] / medians["blinn_phong"] for k in medians},
            "minus_emission_seconds": {k: medians[k] - medians["emission"] for k in medians},
            "all": times,
            "errors": {k: v for k, v in errors.items() if v},
        }
        print(f"samples {samples}:", flush=True)
        for k in medians:
            print(f"  {k:28s} wall {medians[k]:7.3f} s x{medians[k] / medians['emission']:5.2f} emission | "
                  f"cpu {cpu[k]:7.3f} s x{cpu[k] / cpu['emission']:5.2f} emission "
                  f"x{cpu[k] / cpu['blinn_phong']:5.2f} blinn-phong  +{cpu[k] - cpu['emission']:6.3f} s", flush=True)
    result["seconds"] = time.perf_counter() - started
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result["pixel_check"], indent=1))


if __name__ == "__main__":
    main()
