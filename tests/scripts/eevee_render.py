"""Render Shading Lab scenes in EEVEE, in a fresh Blender process (EEVEE can abort the process
where EGL is missing, so the test suite never renders EEVEE in its own process):

    eevee_render.py -- OUT_DIR [--probes] [--low-quality-normals] CASE...
    eevee_render.py -- OUT_DIR --bench blinn_phong|principled|emission

Each CASE is a key of :data:`CASES`; its scene is made by :func:`build`, the same function the
test uses for the Cycles side (it imports this file). Writes OUT_DIR/CASE.exr (32-bit float,
scene linear) and OUT_DIR/report.json (Blender version, engine id, render times).

--probes also writes EEVEE's own Geometry Position / Normal / Incoming for each case, split in
a coarse and a fine part (CASE-probe-Normal-hi.exr, -lo.exr) so that the half-float film does
not round them: value + OFFSET = (hi + lo / SPLIT) with hi a multiple of 1 / SPLIT.

--bench renders one scene once (BENCH_CASE: sun + point + spot, perspective) with the named
material and reports the time of that first render, shader compilation included (run it in a fresh process
with Mesa's shader disk cache disabled for a cold figure).
"""

import json
import math
import pathlib
import sys
import time

import bpy

TESTS = pathlib.Path(__file__).resolve().parents[1]
for folder in (TESTS, TESTS.parent / "dev"):
    if str(folder) not in sys.path:
        sys.path.insert(0, str(folder))

import helpers  # noqa: E402

# -- The cases: the same scene for Cycles (in the test's process) and EEVEE (here) ----------------
SPECULAR_MATERIAL = dict(specular=(0.9, 0.9, 0.9), diffuse=(0.2, 0.2, 0.2))
COLOURED = helpers.COLOURED_LIGHTS_MATERIAL

CASES = {
    "sun-point": dict(lights="sun-point", material=dict(shininess=32.0)),
    "sun-point-ortho": dict(lights="sun-point", material=dict(shininess=32.0), ortho=True),
    "coloured-lights": dict(lights="coloured", material=COLOURED),
    "coloured-lights-ortho": dict(lights="coloured", material=COLOURED, ortho=True),
    "shininess-1": dict(lights="stage", material=dict(SPECULAR_MATERIAL, shininess=1.0)),
    "shininess-8": dict(lights="stage", material=dict(SPECULAR_MATERIAL, shininess=8.0)),
    "shininess-32": dict(lights="stage", material=dict(SPECULAR_MATERIAL, shininess=32.0)),
    "shininess-32-ortho": dict(lights="stage", material=dict(SPECULAR_MATERIAL, shininess=32.0), ortho=True),
    "many-lights": dict(lights="many", material=dict(shininess=16.0)),
}
"""Every light type is in the coloured-lights and shininess cases (one light of each at once)."""

BENCH_CASE = dict(lights="sun-point-spot", material=COLOURED)
"""The benchmark's scene (bench/bench_eevee.py): the coloured lights without the area light."""


def add_lights(api, scene, kind):
    """The lights of a case (the ones of tests/test_blinn_phong.py)."""
    if kind == "stage":
        for light_type in helpers.LIGHT_TYPES:
            helpers.add_stage_light(scene, light_type)
        return
    if kind == "sun-point":
        helpers.add_light(scene, "SUN", rotation=(0.4, 0.7, 0.0), color=(1.0, 0.9, 0.8))
        point = helpers.add_light(scene, "POINT", location=(-1.5, 1.0, 2.5), color=(0.6, 0.8, 1.0))
        api.set_classic_light(point, intensity=2.0, quadratic=0.1)
        return
    if kind == "many":  # 32 points and spots: as many Emission shaders and cones for EEVEE
        helpers.add_light_ring(api, scene, 32)
        return
    if kind == "coloured":
        helpers.add_coloured_lights(api, scene)
        return
    assert kind == "sun-point-spot", kind
    for light_type in ("SUN", "POINT", "SPOT"):
        light = helpers.add_light(scene, light_type, **helpers.COLOURED_LIGHTS[light_type])
        if light_type in helpers.COLOURED_LIGHTS_CLASSIC:
            api.set_classic_light(light, **helpers.COLOURED_LIGHTS_CLASSIC[light_type])


def build(api, scene, case, material=None):
    """Build CASE (a key of CASES, or BENCH_CASE itself) in an empty scene with exact Cycles
    settings; return the material keywords. material: a Material to use instead of a
    Blinn-Phong one (benchmarks)."""
    spec = case if isinstance(case, dict) else CASES[case]
    helpers.stage(scene, ortho=spec.get("ortho", False))
    add_lights(api, scene, spec["lights"])
    if material is None:
        helpers.make(api, scene, **spec["material"])
    else:
        helpers.add_sphere(scene, material, radius=1.2)
        plane = helpers.add_plane(scene, material, location=(0.0, 0.0, -1.5), size=8.0)
        plane.rotation_euler = (math.pi, 0.0, 0.0)
    return spec["material"]


# -- EEVEE as close to "the shader evaluated once at each pixel centre" as it gets --------------
def exact_eevee(scene, engine, *, high_quality_normals=True):
    """EEVEE settings for a comparison with exact Cycles (helpers.exact_cycles)."""
    scene.render.engine = engine
    eevee = scene.eevee
    eevee.taa_render_samples = 1          # one sample: no accumulation over jittered positions
    scene.render.filter_size = 0.0        # that sample lands at the pixel centre, weight 1
    eevee.use_raytracing = False          # no screen-space reflections / refraction
    eevee.use_shadows = False             # the material is an emission: lights must not matter
    eevee.use_volumetric_shadows = False
    eevee.use_overscan = False
    eevee.clamp_surface_direct = 0.0      # 0 = no clamp
    eevee.clamp_surface_indirect = 0.0
    if hasattr(eevee, "use_fast_gi"):
        eevee.use_fast_gi = False
    if hasattr(eevee, "use_gtao"):
        eevee.use_gtao = False
    if hasattr(eevee, "use_bloom"):        # legacy EEVEE only
        eevee.use_bloom = False
    scene.render.use_motion_blur = False
    scene.render.film_transparent = False
    scene.render.dither_intensity = 0.0
    scene.render.use_high_quality_normals = high_quality_normals
    helpers.standard_view(scene)
    scene.world = None


def render_exr(scene, path):
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_depth = "32"
    settings.exr_codec = "ZIP"
    scene.render.filepath = str(path)
    start = time.perf_counter()
    bpy.ops.render.render(write_still=True, scene=scene.name)
    return time.perf_counter() - start


# Split probes: a float v (>= -OFFSET) is written as hi = floor((v + OFFSET) * SPLIT) / SPLIT,
# exact in half float for v + OFFSET < 2048 / SPLIT, and lo = fract((v + OFFSET) * SPLIT).
PROBE_OFFSET = 8.0
PROBE_SPLIT = 128.0


def split_probe_material(output, part):
    material, tree = helpers.new_material(f"Probe {output} {part}")
    geometry = tree.nodes.new("ShaderNodeNewGeometry")
    shifted = tree.nodes.new("ShaderNodeVectorMath")
    shifted.operation = "MULTIPLY_ADD"
    tree.links.new(geometry.outputs[output], shifted.inputs[0])
    shifted.inputs[1].default_value = (PROBE_SPLIT,) * 3
    shifted.inputs[2].default_value = (PROBE_OFFSET * PROBE_SPLIT,) * 3
    split = tree.nodes.new("ShaderNodeVectorMath")
    split.operation = "FLOOR" if part == "hi" else "FRACTION"
    tree.links.new(shifted.outputs[0], split.inputs[0])
    value = split
    if part == "hi":
        value = tree.nodes.new("ShaderNodeVectorMath")
        value.operation = "SCALE"
        value.inputs["Scale"].default_value = 1.0 / PROBE_SPLIT
        tree.links.new(split.outputs[0], value.inputs[0])
    emission = tree.nodes.new("ShaderNodeEmission")
    out = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(value.outputs[0], emission.inputs["Color"])
    tree.links.new(emission.outputs[0], out.inputs["Surface"])
    return material


def decode_split_probe(hi, lo):
    """The probe value from the hi and lo images (as helpers.load_pixels returns them)."""
    return hi[..., :3].astype("float64") + lo[..., :3].astype("float64") / PROBE_SPLIT - PROBE_OFFSET


def render_probes(scene, out_dir, case):
    view_layer = scene.view_layers[0]
    for output in ("Position", "Normal", "Incoming"):
        for part in ("hi", "lo"):
            view_layer.material_override = split_probe_material(output, part)
            render_exr(scene, out_dir / f"{case}-probe-{output}-{part}.exr")
    view_layer.material_override = None


def load_extension():
    import extension_loader
    extension_loader.add_checkout_repository()
    extension_loader.enable()
    api = extension_loader.extension_module("api")
    return api, helpers.EEVEE_ENGINE


def fresh_scene():
    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    return bpy.context.scene


def bench(api, engine, out_dir, which):
    scene = fresh_scene()
    material = None
    if which == "principled":
        material, _tree = helpers.new_material("Principled", empty=False)
        assert any(n.bl_idname == "ShaderNodeBsdfPrincipled" for n in material.node_tree.nodes)
    elif which == "emission":
        material, tree = helpers.new_material("Emission")
        emission = tree.nodes.new("ShaderNodeEmission")
        tree.links.new(emission.outputs[0], tree.nodes.new("ShaderNodeOutputMaterial").inputs["Surface"])
    else:
        assert which == "blinn_phong", which
    build(api, scene, BENCH_CASE, material)
    exact_eevee(scene, engine)
    first = render_exr(scene, out_dir / f"bench-{which}.exr")
    second = render_exr(scene, out_dir / f"bench-{which}-again.exr")
    return {"first": first, "second": second}


def main(argv):
    out_dir = pathlib.Path(argv[0])
    out_dir.mkdir(parents=True, exist_ok=True)
    options = [a for a in argv[1:] if a.startswith("--")]
    names = [a for a in argv[1:] if not a.startswith("--")]
    api, engine = load_extension()
    report = {"version": bpy.app.version_string, "engine": engine, "times": {}}
    if "--bench" in options:
        report["bench"] = {which: bench(api, engine, out_dir, which) for which in names}
    else:
        for case in names:
            scene = fresh_scene()
            build(api, scene, case)
            exact_eevee(scene, engine, high_quality_normals="--low-quality-normals" not in options)
            report["times"][case] = render_exr(scene, out_dir / f"{case}.exr")
            if "--probes" in options:
                render_probes(scene, out_dir, case)
    (out_dir / "report.json").write_text(json.dumps(report, indent=1))
    print("EEVEE-REPORT " + json.dumps(report))


if __name__ == "__main__":
    main(sys.argv[sys.argv.index("--") + 1:])
