"""Benchmark 7: what Cycles' SVM charges per node, and the cheapest node material of the formula.

Two measurements in the scene of benchmark 1 (Cycles CPU, 512x512, 16 samples):

* Calibration: an Emission fed by a chain of CHAIN_LENGTH nodes of one kind, over a flat
  Emission; the added time per node (in ms per render and ns per shading point) says what a
  scalar Math node, a vector Dot Product, a vector Multiply Add, a Power, an Emission with a
  linked strength and a Mix Shader with a constant Emission cost.
* Floor: a node material written by hand for exactly the three lights of benchmark 1 (constants
  baked in Python, no drivers, no switches, the fewest nodes found for the exact formula),
  rendered side by side with the Blinn-Phong material and the flat Emission. Its ratio over
  Emission is what any node material of L = ka Ia + sum_i [kd I_i max(0, n.l_i) + ks I_i
  max(0, n.h_i)^p] costs in this scene; the add-on's group against it is the price of its
  generality (switches, units, live lights). Its pixels are checked against the Blinn-Phong
  material's.
"""

import math
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

bpy = common.bpy
NAME = "node_costs"
CHAIN_LENGTH = 40
SHININESS = 32.0
AMBIENT, AMBIENT_LIGHT, DIFFUSE, SPECULAR = (0.1,) * 3, (1.0,) * 3, (0.8,) * 3, (0.5,) * 3
"""The API's defaults, which benchmark 1's Blinn-Phong material uses."""


class Tree:
    """A few shorthands for writing a material's nodes by hand."""

    def __init__(self, name):
        self.material, self.tree = common.scenes.new_material(name)
        self.material.cycles.emission_sampling = "NONE"
        self.geometry = self.node("ShaderNodeNewGeometry")

    def node(self, bl_idname, *inputs, **props):
        made = self.tree.nodes.new(bl_idname)
        for key, value in props.items():
            setattr(made, key, value)
        for index, value in enumerate(inputs):
            if value is None:
                continue
            if isinstance(value, bpy.types.NodeSocket):
                self.tree.links.new(value, made.inputs[index])
            else:
                made.inputs[index].default_value = value
        return made

    def math(self, operation, *inputs, clamp=False):
        return self.node("ShaderNodeMath", *inputs, operation=operation, use_clamp=clamp).outputs[0]

    def vmath(self, operation, a, b=None, c=None):
        made = self.node("ShaderNodeVectorMath", a, b, c, operation=operation)
        return made.outputs["Value" if operation == "DOT_PRODUCT" else "Vector"]

    def emission(self, color, strength=1.0):
        color = color if isinstance(color, bpy.types.NodeSocket) else (*color, 1.0)
        return self.node("ShaderNodeEmission", color, strength).outputs[0]

    def mix_shader(self, factor, a, b):
        return self.node("ShaderNodeMixShader", factor, a, b).outputs[0]

    def add_shader(self, a, b):
        return b if a is None else self.node("ShaderNodeAddShader", a, b).outputs[0]

    def finish(self, shader):
        out = self.node("ShaderNodeOutputMaterial")
        self.tree.links.new(shader, out.inputs["Surface"])
        return self.material


# -- calibration -----------------------------------------------------------------------------------
KINDS = {
    "scalar": "Math Multiply Add",
    "dot": "vector Dot Product (minus a scalar Add)",
    "vector_multiply_add": "vector Multiply Add of a colour by a float (minus a scalar Multiply)",
    "power": "Math Power",
    "emission_strength": "Emission with a linked strength, added (minus a scalar Multiply)",
    "mix_shader": "Mix Shader factor over a constant Emission, added (minus a scalar Multiply)",
}
"""Calibration chains: kind -> what one step adds (steps of the closure and vector kinds
also make their own input with one scalar node, whose cost is subtracted)."""


def chain(kind):
    t = Tree(f"chain {kind}")
    # a float that varies over the image and stays near 0.5, made once
    start = t.vmath("DOT_PRODUCT", t.geometry.outputs["Position"], (0.01, 0.02, 0.03))
    value = t.math("MULTIPLY_ADD", start, 0.01, 0.5)
    shader = None
    total = None
    for step in range(CHAIN_LENGTH):
        varying = t.math("MULTIPLY", value, 1.0 + 0.001 * step)
        if kind == "scalar":
            value = t.math("MULTIPLY_ADD", value, 0.999, 0.001)
        elif kind == "dot":
            dot = t.vmath("DOT_PRODUCT", t.geometry.outputs["Position"], (0.3, 0.5, 0.7 + 0.001 * step))
            value = t.math("ADD", value, dot)
        elif kind == "vector_multiply_add":
            total = t.vmath("MULTIPLY_ADD", (0.3, 0.2 + 0.01 * step, 0.1), varying, total)
        elif kind == "power":
            value = t.math("POWER", value, 1.001)
        elif kind == "emission_strength":
            shader = t.add_shader(shader, t.emission((0.3, 0.2 + 0.01 * step, 0.1), varying))
        elif kind == "mix_shader":
            shader = t.add_shader(shader, t.mix_shader(varying, None, t.emission((0.3, 0.2 + 0.01 * step, 0.1))))
    if shader is None:
        color = total if total is not None else t.node("ShaderNodeCombineXYZ", value, value, value).outputs[0]
        shader = t.emission(color)
    return t.finish(shader)


# Which calibration chains also pay for a scalar node per step (their input), subtracted.
EXTRA_SCALAR = {"dot": 1, "vector_multiply_add": 1, "emission_strength": 1, "mix_shader": 1}


# -- the floor ---------------------------------------------------------------------------------------
def floor_material(lights):
    """The formula for these lights with every per-light constant computed here."""
    t = Tree("Floor (hand-written for these lights)")
    p, n, v = (t.geometry.outputs[name] for name in ("Position", "Normal", "Incoming"))
    n_dot_v = t.vmath("DOT_PRODUCT", n, v)
    kd, ks = np.array(DIFFUSE), np.array(SPECULAR)
    shader = t.emission(tuple(np.array(AMBIENT) * np.array(AMBIENT_LIGHT)))
    for light in lights:
        data = light.data
        intensity = data["shading_lab_intensity"]
        color = np.array(data.color)
        diffuse_color = tuple(kd * color * intensity * data.diffuse_factor)
        specular_color = tuple(ks * color * intensity * data.specular_factor)
        matrix = light.matrix_world
        axis = tuple(matrix.col[2][:3])
        if data.type == "SUN":
            n_dot_l = t.vmath("DOT_PRODUCT", n, axis)
            v_dot_l = t.vmath("DOT_PRODUCT", v, axis)
        else:
            to_light = t.vmath("SUBTRACT", tuple(matrix.col[3][:3]), p)
            inverse_d = t.math("INVERSE_SQRT", t.vmath("DOT_PRODUCT", to_light, to_light))
            n_dot_l = t.math("MULTIPLY", t.vmath("DOT_PRODUCT", n, to_light), inverse_d)
            v_dot_l = t.math("MULTIPLY", t.vmath("DOT_PRODUCT", v, to_light), inverse_d)
        inverse_h = t.math("INVERSE_SQRT", t.math("MULTIPLY_ADD", v_dot_l, 2.0, 2.0))
        cosine = t.math("MULTIPLY", t.math("ADD", n_dot_l, n_dot_v), inverse_h, clamp=True)
        lobe = t.math("POWER", cosine, SHININESS)
        lit = t.add_shader(t.mix_shader(n_dot_l, None, t.emission(diffuse_color)),
                           t.mix_shader(lobe, None, t.emission(specular_color)))
        if data.type == "SPOT":
            cos_half = math.cos(data.spot_size / 2.0)
            spread = max((1.0 - cos_half) * data.spot_blend, 1e-7)
            cos_to_axis = t.math("MULTIPLY", t.vmath("DOT_PRODUCT", to_light, axis), inverse_d)
            cone = t.node("ShaderNodeMapRange", cos_to_axis, cos_half, cos_half + spread,
                          interpolation_type="SMOOTHSTEP", clamp=True).outputs["Result"]
            lit = t.mix_shader(cone, None, lit)
        shader = t.add_shader(shader, lit)
    light_path = t.node("ShaderNodeLightPath")
    return t.finish(t.mix_shader(light_path.outputs["Is Diffuse Ray"], shader, None))


def hit_count(scene):
    """Pixels of the full-size image that show geometry (the scene has no world: the rest is black)."""
    saved = scene.cycles.samples
    scene.cycles.samples = 1
    try:
        pixels = common.scenes.render(scene, "node-costs-coverage")[0]
    finally:
        scene.cycles.samples = saved
    return int((pixels[..., :3].max(axis=-1) > 0.0).sum())


def run(quick=False):
    api = common.load_extension()
    repeats = 3 if quick else 7
    scene = common.empty_scene()
    common.render_settings(scene)
    objects = common.add_scene_geometry(scene)
    emission = common.emission_material()

    chains = {f"chain_{kind}": chain(kind) for kind in KINDS}
    times, errors, _warm = common.side_by_side(scene, {"chain_baseline": emission, **chains}, repeats,
                                               lambda m: common.assign(objects, m))
    base = common.median(times.cpu["chain_baseline"])
    per_node = {kind: (common.median(times.cpu[f"chain_{kind}"]) - base) / CHAIN_LENGTH for kind in KINDS}
    scalar = per_node["scalar"]
    cost_ms = {kind: 1000.0 * (value - EXTRA_SCALAR.get(kind, 0) * scalar) for kind, value in per_node.items()}

    lights = common.add_three_lights(scene)
    bpy.context.view_layer.update()  # the lights' world matrices, which the floor bakes in
    materials = {"emission": emission, "floor": floor_material(lights),
                 "blinn_phong": api.blinn_phong_material("Blinn-Phong", scene=scene)}
    checks = {}
    for name in ("floor", "blinn_phong"):
        common.assign(objects, materials[name])
        checks[name] = common.scenes.render(scene, f"node-costs-{name}")[0]
    difference = float(np.abs(checks["floor"][..., :3] - checks["blinn_phong"][..., :3]).max())
    common.assign(objects, materials["emission"])
    points = hit_count(scene) * common.SAMPLES
    floor_times, floor_errors, _ = common.side_by_side(scene, materials, repeats, lambda m: common.assign(objects, m))
    ratios = {
        "floor_over_emission": common.ratio(floor_times, "floor", "emission"),
        "blinn_phong_over_emission": common.ratio(floor_times, "blinn_phong", "emission"),
        "blinn_phong_over_floor": common.ratio(floor_times, "blinn_phong", "floor"),
    }
    return {
        "settings": {"resolution": [common.WIDTH, common.HEIGHT], "samples": common.SAMPLES,
                     "chain_length": CHAIN_LENGTH, "repeats": repeats, "shading_points": points,
                     "lights": ["SUN", "POINT", "SPOT"], "shininess": SHININESS},
        "node_cost_ms_per_render": {kind: {"ms": cost_ms[kind], "what": KINDS[kind],
                                           "ns_per_shading_point": 1e6 * cost_ms[kind] / points}
                                    for kind in KINDS},
        "cpu_seconds": {name: common.summary(values) for name, values in {**times.cpu, **floor_times.cpu}.items()},
        "ratios": ratios,
        "floor_vs_blinn_phong_max_abs_difference": difference,
        "cycles_errors": {**errors, **floor_errors},
    }


if __name__ == "__main__":
    common.main(NAME, run)
