"""Shared pieces of the benchmarks: starting Blender with the extension loaded from the
checkout, the benchmark scene, timing renders side by side, statistics and result files.

Every benchmark module has ``run(quick: bool) -> dict`` and can also be run on its own:

    .venv/bin/python bench/<module>.py [--quick] [--out FILE]
"""

from __future__ import annotations

import argparse
import datetime
import importlib
import json
import math
import os
import pathlib
import platform
import statistics
import sys
import tempfile
import time

BENCH = pathlib.Path(__file__).resolve().parent
ROOT = BENCH.parent
DEV = ROOT / "dev"
RESULTS = BENCH / "results"

sys.path.insert(0, str(DEV))  # the checkout's loader, scene builders and scratch folders (shared with tests/)
from scratch import scratch_dir  # noqa: E402

# Isolate the Blender user profile before bpy starts (as tests/conftest.py does).
if "BLENDER_USER_RESOURCES" not in os.environ:
    os.environ["BLENDER_USER_RESOURCES"] = scratch_dir("shading-lab-bench-user-")

import bpy  # noqa: E402
import extension_loader  # noqa: E402
import scenes  # noqa: E402

PACKAGE = extension_loader.PACKAGE
_loaded = False


def load_extension():
    """Enable the add-on from the checkout (once per process); return its api module."""
    global _loaded
    if not _loaded:
        extension_loader.add_checkout_repository()
        extension_loader.enable()
        _loaded = True
    return importlib.import_module(f"{PACKAGE}.api")


def spec_module():
    return importlib.import_module(f"{PACKAGE}.node_groups.blinn_phong")


# -- the scene -----------------------------------------------------------------------------------
WIDTH = HEIGHT = 512
SAMPLES = 16


def empty_scene():
    bpy.ops.wm.read_homefile(use_factory_startup=True, use_empty=True)
    return bpy.context.scene


def render_settings(scene, width=WIDTH, height=HEIGHT, samples=SAMPLES):
    """Cycles CPU, adaptive sampling and denoising off; the same for every variant."""
    scenes.exact_cycles(scene, width, height)  # CPU, no adaptive sampling, no denoising, no world
    scene.cycles.samples = samples
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    if hasattr(scene.cycles, "use_preview_denoising"):
        scene.cycles.use_preview_denoising = False
    scene.render.use_persistent_data = False  # every render syncs and compiles the scene again
    scene.render.threads_mode = "AUTO"
    scene.render.use_compositing = False
    scene.render.use_sequencer = False


def add_scene_geometry(scene):
    """Camera, a ground plane and three spheres on it. Returns the mesh objects."""
    scenes.add_camera(scene, (0.0, -6.5, 5.0), (math.radians(52.0), 0.0, 0.0), lens=32.0)
    objects = [scenes.add_plane(scene, location=(0.0, 0.0, 0.0), size=14.0, name="Ground")]
    for index, (x, radius) in enumerate(((-2.3, 0.9), (0.0, 1.1), (2.3, 0.9))):
        objects.append(scenes.add_sphere(scene, location=(x, 0.6 * (index % 2), radius), radius=radius,
                                          name=f"Sphere {index}"))
    return objects


THREE_LIGHTS = (
    ("SUN", dict(rotation=(math.radians(40.0), math.radians(-20.0), math.radians(30.0)), energy=1.2,
                 color=(1.0, 0.95, 0.9))),
    ("POINT", dict(location=(3.0, -2.5, 3.5), energy=250.0, color=(0.9, 0.9, 1.0))),
    ("SPOT", dict(location=(-3.0, -3.0, 5.0), rotation=(math.radians(35.0), 0.0, math.radians(-40.0)),
                  energy=500.0, spot_size=math.radians(50.0), spot_blend=0.3, color=(1.0, 0.8, 0.6))),
)


CLASSIC_INTENSITY = 0.35
"""Classic intensity I of each of the three lights (their sum stays below 1)."""


def add_three_lights(scene):
    lights = [scenes.add_light(scene, kind, name=f"{kind.title()} Light", **settings)
              for kind, settings in THREE_LIGHTS]
    classic(lights, CLASSIC_INTENSITY)
    return lights


def classic(lights, intensity):
    api = load_extension()
    for light in lights:
        api.set_classic_light(light, intensity=intensity)


def add_many_lights(scene, count):
    """count lights: the sun, point and spot of the three-light scene, then points and spots on
    rings above the scene (energy scaled so the image stays in range)."""
    lights = []
    for index in range(count):
        if index < len(THREE_LIGHTS):
            kind, settings = THREE_LIGHTS[index]
            settings = dict(settings)
        else:
            kind = "POINT" if index % 2 else "SPOT"
            angle = 2.0 * math.pi * index / max(count, 1) + 0.37 * index
            radius = 3.0 + 1.5 * (index % 3)
            location = (radius * math.cos(angle), radius * math.sin(angle), 3.0 + (index % 4))
            settings = dict(location=location, energy=400.0, color=(0.8 + 0.2 * (index % 2), 0.9, 1.0))
            if kind == "SPOT":
                settings.update(rotation=(math.radians(20.0 + index % 30), 0.0, angle + math.pi / 2),
                                spot_size=math.radians(60.0), spot_blend=0.2)
        if "energy" in settings and count > 3:
            settings["energy"] = settings["energy"] * 3.0 / count
        lights.append(scenes.add_light(scene, kind, name=f"Light {index:02d} {kind.title()}", **settings))
    classic(lights, CLASSIC_INTENSITY * 3.0 / max(count, 3))
    return lights


def principled_material(name="Principled"):
    """A new material with Blender's default Principled BSDF node tree."""
    material, _tree = scenes.new_material(name, empty=False)
    assert any(n.bl_idname == "ShaderNodeBsdfPrincipled" for n in material.node_tree.nodes)
    return material


def emission_material(name="Emission", color=(0.8, 0.8, 0.8)):
    """An Emission shader node of constant colour; like the Blinn-Phong material it is not
    sampled as a light (emission_sampling NONE), so both are pure shader evaluation."""
    material, tree = scenes.new_material(name)
    emission = tree.nodes.new("ShaderNodeEmission")
    emission.inputs["Color"].default_value = (*color, 1.0)
    emission.inputs["Strength"].default_value = 1.0
    out = tree.nodes.new("ShaderNodeOutputMaterial")
    tree.links.new(emission.outputs[0], out.inputs["Surface"])
    material.cycles.emission_sampling = "NONE"
    return material


def eevee_lights_scene(which: str, count: int, size: int):
    """Bench 2's scene with count lights, in EEVEE: size x size, one TAA sample, shadows and
    ray tracing off (the materials are emissions: only the shading is timed), with the
    material which ("blinn_phong" or "principled") on every object."""
    api = load_extension()
    scene = empty_scene()
    render_settings(scene, size, size, 1)
    scene.render.engine = scenes.EEVEE_ENGINE
    scene.eevee.taa_render_samples = 1
    scene.eevee.use_shadows = False
    scene.eevee.use_raytracing = False
    objects = add_scene_geometry(scene)
    add_many_lights(scene, count)
    material = (api.blinn_phong_material("Blinn-Phong", scene=scene) if which == "blinn_phong"
                else principled_material())
    assign(objects, material)
    return scene


def assign(objects, material):
    for obj in objects:
        obj.data.materials.clear()
        obj.data.materials.append(material)


def light_group_node_count():
    """Nodes inside the ".Shading Lab Light" group (one per light in the lights group), with a
    breakdown by type and the total inside the nested sRGB group it uses."""
    spec = spec_module()
    tree = bpy.data.node_groups[spec.LIGHT_NAME]
    by_type: dict[str, int] = {}
    for node in tree.nodes:
        by_type[node.bl_idname] = by_type.get(node.bl_idname, 0) + 1
    functional = sum(c for t, c in by_type.items() if t not in ("NodeFrame", "NodeGroupInput", "NodeGroupOutput"))
    nested = sum(len([n for n in node.node_tree.nodes
                      if n.bl_idname not in ("NodeFrame", "NodeGroupInput", "NodeGroupOutput")])
                 for node in tree.nodes if node.bl_idname == "ShaderNodeGroup" and node.node_tree)
    return {"total": len(tree.nodes), "functional": functional, "nested_group_nodes": nested,
            "by_type": dict(sorted(by_type.items()))}


# -- timing --------------------------------------------------------------------------------------
LAST_CPU_SECONDS = [0.0]


def time_render(scene) -> float:
    """Wall time of one F12 render (Cycles' scene sync, shader compile and sampling). The
    process CPU time of the render (all threads) is left in LAST_CPU_SECONDS[0]: on a machine
    shared with other work it is much less noisy than wall time."""
    cpu = time.process_time()
    start = time.perf_counter()
    result = bpy.ops.render.render(write_still=False, scene=scene.name)
    elapsed = time.perf_counter() - start
    LAST_CPU_SECONDS[0] = time.process_time() - cpu
    if result != {"FINISHED"}:
        raise RuntimeError(f"render failed: {result}")
    return elapsed


class CapturedOutput:
    """Collect what Blender and Cycles print (C level, file descriptors 1 and 2) while active:
    Cycles reports shader compile failures ("out of SVM stack space") only there."""

    def __enter__(self):
        sys.stdout.flush()
        sys.stderr.flush()
        self._file = tempfile.TemporaryFile(mode="w+b")
        self._saved = [os.dup(1), os.dup(2)]
        os.dup2(self._file.fileno(), 1)
        os.dup2(self._file.fileno(), 2)
        return self

    def __exit__(self, *exc):
        sys.stdout.flush()
        sys.stderr.flush()
        for fd, saved in zip((1, 2), self._saved):
            os.dup2(saved, fd)
            os.close(saved)
        self._file.seek(0)
        self.text = self._file.read().decode("utf-8", "replace")
        self._file.close()
        return False

    def errors(self):
        return [line.strip() for line in self.text.splitlines() if "ERROR" in line or "out of SVM" in line]


def time_render_checked(scene):
    """(seconds, Cycles error lines) of one render."""
    with CapturedOutput() as captured:
        seconds = time_render(scene)
    return seconds, captured.errors()


def check_render(scene, name, size=96):
    """A small 1-sample render written to a file: the mean linear RGB of the pixels that hit
    geometry, and the Cycles errors printed while rendering (a shader that fails to compile
    renders black)."""
    saved = (scene.render.resolution_x, scene.render.resolution_y, scene.cycles.samples)
    scene.render.resolution_x = scene.render.resolution_y = size
    scene.cycles.samples = 1
    try:
        with CapturedOutput() as captured:
            pixels, _path = scenes.render(scene, name)
    finally:
        scene.render.resolution_x, scene.render.resolution_y, scene.cycles.samples = saved
    mean = pixels[..., :3].mean(axis=(0, 1))
    return {"mean_rgb": [float(c) for c in mean], "errors": captured.errors()}


def side_by_side(scene, variants: dict, repeats: int, prepare, warmup: int = 1) -> dict:
    """Time renders of every variant in rotating order (ABC, BCA, CAB, ...).

    variants: name -> value passed to prepare(value) before each render (untimed); prepare may
    return the scene to render (default: scene).
    repeats: a number, or a callable taking the warm-up times (name -> seconds) and returning one.
    Returns (name -> list of seconds, name -> Cycles error lines, name -> warm-up seconds); the
    CPU seconds of the same renders are in times.cpu (name -> list).
    """
    names = list(variants)
    times = Times({name: [] for name in names})
    times.cpu = {name: [] for name in names}
    errors = {name: [] for name in names}
    warm = {}
    warm_cpu = {}
    for name in names:
        for _ in range(warmup):
            target = prepare(variants[name]) or scene
            warm[name], found = time_render_checked(target)
            warm_cpu[name] = LAST_CPU_SECONDS[0]
            errors[name] += [e for e in found if e not in errors[name]]
    if callable(repeats):
        repeats = repeats(warm)
    if repeats == 0:  # no time for timed repeats: the warm-ups are the samples
        for name in names:
            times[name].append(warm[name])
            times.cpu[name].append(warm_cpu[name])
    for repeat in range(repeats):
        shift = repeat % len(names)
        for name in names[shift:] + names[:shift]:
            target = prepare(variants[name]) or scene
            seconds, found = time_render_checked(target)
            times[name].append(seconds)
            times.cpu[name].append(LAST_CPU_SECONDS[0])
            errors[name] += [e for e in found if e not in errors[name]]
    return times, errors, warm


class Times(dict):
    """name -> list of wall seconds, with .cpu: name -> list of CPU seconds."""

    cpu: dict


def run_probe(command: list, env: dict, timeout: float) -> dict:
    """Run a probe script in a fresh process; return the JSON of its line "PROBE{...}"."""
    import subprocess

    result = subprocess.run(command, capture_output=True, text=True, timeout=timeout, env=env)
    if result.returncode != 0 or "PROBE" not in result.stdout:
        raise RuntimeError(f"{' '.join(command[-3:])} failed ({result.returncode}):\n{result.stdout[-2000:]}\n"
                           f"{result.stderr[-2000:]}")
    return json.loads(result.stdout.split("PROBE", 1)[1].splitlines()[0])


def median(values):
    return statistics.median(values)


def ratio(times: dict, a: str, b: str) -> dict:
    """a over b: ratio of median wall times, the median and range of the per-repeat ratios,
    and the ratio of median CPU times."""
    pairs = [x / y for x, y in zip(times[a], times[b])]
    result = {"ratio_of_medians": median(times[a]) / median(times[b]), "median_pair_ratio": median(pairs),
              "min_pair_ratio": min(pairs), "max_pair_ratio": max(pairs)}
    cpu = getattr(times, "cpu", None)
    if cpu:
        result["cpu_ratio_of_medians"] = median(cpu[a]) / median(cpu[b])
    return result


def summary(values):
    return {"median": median(values), "min": min(values), "max": max(values), "n": len(values),
            "all": values}


def linear_fit(xs, ys) -> dict:
    """Least squares y = a + b x; R^2 and the largest relative deviation from the line."""
    n = len(xs)
    mean_x = sum(xs) / n
    mean_y = sum(ys) / n
    sxx = sum((x - mean_x) ** 2 for x in xs)
    sxy = sum((x - mean_x) * (y - mean_y) for x, y in zip(xs, ys))
    slope = sxy / sxx
    intercept = mean_y - slope * mean_x
    fitted = [intercept + slope * x for x in xs]
    ss_res = sum((y - f) ** 2 for y, f in zip(ys, fitted))
    ss_tot = sum((y - mean_y) ** 2 for y in ys)
    return {"intercept_s": intercept, "slope_s_per_light": slope,
            "r_squared": 1.0 - ss_res / ss_tot if ss_tot else 1.0,
            "max_relative_deviation": max(abs(y - f) / y for y, f in zip(ys, fitted)),
            "fitted": fitted}


# -- result files --------------------------------------------------------------------------------
def _git(*args):
    import subprocess
    try:
        return subprocess.run(["git", "-C", str(ROOT), *args], capture_output=True, text=True, timeout=10).stdout.rstrip("\n")
    except (OSError, subprocess.SubprocessError):
        return ""


def environment() -> dict:
    return {
        "git_commit": _git("rev-parse", "--short", "HEAD"),
        "git_dirty_paths": [line[3:] for line in _git("status", "--porcelain").splitlines()
                            if not line[3:].startswith("bench/")],
        "load_average_at_start": list(os.getloadavg()),
        "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        "blender": bpy.app.version_string,
        "python": sys.version.split()[0],
        "cpu_count": os.cpu_count(),
        "cpu": _cpu_name(),
        "platform": platform.platform(),
    }


def _cpu_name():
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def main(name: str, run):
    """Command line of one benchmark module: run it, print and write its JSON."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--quick", action="store_true", help="fewer repeats")
    parser.add_argument("--out", type=pathlib.Path, default=RESULTS / f"{name}.json")
    args = parser.parse_args(sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:])
    start = time.perf_counter()
    result = {"name": name, "quick": args.quick, **environment(), **run(args.quick)}
    result["benchmark_seconds"] = time.perf_counter() - start
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps({k: v for k, v in result.items() if k not in ("times",)}, indent=2))
    return result
