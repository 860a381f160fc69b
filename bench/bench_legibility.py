"""Benchmark: the legibility check (api.legibility_report) against the render it makes, at the
issue's size: 1920x1080 with 20 regions. Goal (issue 14): the whole check costs at most the
render itself plus 1 s.

The scene: 20 planes in a 4 x 5 grid, each its own Emission material, on a black background,
seen by an orthographic camera; Cycles at 4 samples and EEVEE at 1 TAA sample (SAMPLES). For
each engine the plain F12 render (the user's settings, no region pass) and the whole check
alternate in one process, after a warm-up of each (EEVEE compiles its shaders then). The
overhead is median(check) - median(render), in wall seconds and in the process's CPU seconds
(all threads): the machine is shared, and CPU time is far less noisy than wall time. The
render with the check's region pass switched on (and nothing else of the check) is timed in
the same rotation: what the pass itself costs the engine. A last check is split into its steps
(wall / CPU).
"""

import importlib
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

NAME = "legibility"
SIZE = (1920, 1080)
GRID = (4, 5)
SAMPLES = {"CYCLES": 4, "EEVEE": 1}
"""Few samples, so that the render is short and the check's own work shows (EEVEE renders on
Mesa's llvmpipe here: 1080p at 4 TAA samples takes over 20 CPU seconds)."""
GOALS = {"overhead_s_max": 1.0}
STEPS = (("addon.maths.exr_io", "read_exr"), ("addon.maths.exr_io", "read_exr_strings"),
         ("addon.maths.regions", "region_statistics"), ("addon.scene.display_colors", "display_linear_colors"),
         ("addon.maths.legibility", "legibility_report"))
"""The check's steps timed apart (module, function); the render and the EXR's save are the rest."""


def build(engine):
    scene = common.empty_scene()
    common.render_settings(scene, *SIZE, samples=SAMPLES["CYCLES"])
    if engine == "EEVEE":
        scene.render.engine = common.scenes.EEVEE_ENGINE
        scene.eevee.taa_render_samples = SAMPLES["EEVEE"]
    common.scenes.add_camera(scene, (0.0, 0.0, 10.0), ortho_scale=16.0)
    rng = np.random.default_rng(14)
    rows, columns = GRID
    for index in range(rows * columns):
        row, column = divmod(index, columns)
        material = common.emission_material(f"Region {index + 1}", tuple(rng.uniform(0.05, 0.95, 3)))
        common.scenes.add_plane(scene, material, location=(-6.4 + 3.2 * column, 3.3 - 2.2 * row, 0.0), size=2.0,
                                name=f"Region {index + 1}")
    return scene


def clocked(function):
    start_wall, start_cpu = time.perf_counter(), time.process_time()
    result = function()
    return result, time.perf_counter() - start_wall, time.process_time() - start_cpu


def steps(api, scene):
    """One check with its steps timed: {step: [wall, CPU]} and the check's own [wall, CPU]."""
    found = {}
    originals = []
    for module_name, function_name in STEPS:
        module = importlib.import_module(f"{common.PACKAGE}.{module_name}")
        original = getattr(module, function_name)
        originals.append((module, function_name, original))

        def timed(*args, _original=original, _name=function_name, **keywords):
            result, wall, cpu = clocked(lambda: _original(*args, **keywords))
            found.setdefault(_name, [0.0, 0.0])
            found[_name][0] += wall
            found[_name][1] += cpu
            return result

        setattr(module, function_name, timed)
    try:
        _report, wall, cpu = clocked(lambda: api.legibility_report(scene))
    finally:
        for module, function_name, original in originals:
            setattr(module, function_name, original)
    return {"steps": found, "check": [wall, cpu]}


def measure(api, engine, repeats):
    scene = build(engine)
    import bpy

    def render():
        return bpy.ops.render.render(write_still=False, scene=scene.name)

    def check():
        return api.legibility_report(scene)

    region_pass = importlib.import_module(f"{common.PACKAGE}.addon.scene.region_passes").PASSES[
        scene.render.engine](scene.view_layers[0], "MATERIAL", list(bpy.data.materials))

    def render_with_pass():
        """The render the check makes (its region pass on), without the check's own work."""
        region_pass.enable()
        try:
            return render()
        finally:
            setattr(region_pass.view_layer, region_pass.use_pass, False)

    variants = {"render": render, "render_with_pass": render_with_pass, "check": check}
    report = check()  # warm-up: shader compilation, the first imports
    render_with_pass()
    render()
    times = {name: {"wall": [], "cpu": []} for name in variants}
    names = list(variants)
    for repeat in range(repeats):
        for name in names[repeat % 3:] + names[:repeat % 3]:
            _result, wall, cpu = clocked(variants[name])
            times[name]["wall"].append(wall)
            times[name]["cpu"].append(cpu)
    overhead = {clock: common.median(times["check"][clock]) - common.median(times["render"][clock])
                for clock in ("wall", "cpu")}
    pairs = [check - render for check, render in zip(times["check"]["wall"], times["render"]["wall"])]
    return {
        "engine": scene.render.engine,
        "regions": len(report["regions"]),
        "regions_ok": sum(region["status"] == "OK" for region in report["regions"]),
        "render_s": {clock: common.summary(values) for clock, values in times["render"].items()},
        "render_with_pass_s": {clock: common.summary(values) for clock, values in times["render_with_pass"].items()},
        "pass_cost_s": {clock: common.median(times["render_with_pass"][clock]) - common.median(times["render"][clock])
                        for clock in ("wall", "cpu")},
        "check_s": {clock: common.summary(values) for clock, values in times["check"].items()},
        "overhead_s": {**overhead, "median_pair_wall": common.median(pairs)},
        "check_over_render": {clock: common.median(times["check"][clock]) / common.median(times["render"][clock])
                              for clock in ("wall", "cpu")},
        "one_check_by_step_s": steps(api, scene),
    }


def run(quick):
    api = common.load_extension()
    repeats = 2 if quick else 4
    engines = {engine: measure(api, engine, repeats) for engine in ("CYCLES", "EEVEE")}
    return {
        "settings": {"image": list(SIZE), "regions": GRID[0] * GRID[1], "samples": SAMPLES, "repeats": repeats,
                     "scene": "20 emission planes in a 4 x 5 grid, orthographic camera, black background"},
        "engines": engines,
        "goals": GOALS,
        "meets_goals": {f"overhead_{engine}": result["overhead_s"]["wall"] <= GOALS["overhead_s_max"]
                        for engine, result in engines.items()},
        "meets_goals_cpu": {f"overhead_{engine}": result["overhead_s"]["cpu"] <= GOALS["overhead_s_max"]
                            for engine, result in engines.items()},
    }


if __name__ == "__main__":
    common.main(NAME, run)
