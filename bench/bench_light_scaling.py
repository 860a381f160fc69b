"""Benchmark 2: Blinn-Phong render time against the number of lights.

The scene of benchmark 1 (three spheres on a plane, Blinn-Phong on every object) with 1, 4,
16 and 64 lights (the first three: the sun, point and spot of benchmark 1; then points and
spots on rings), each count in its own scene of one file, rendered in rotating order. Goal:
near-linear growth (a linear fit of time against light count with R^2 >= 0.98, and the cost
of an added light, between consecutive counts, the same within a factor 1.5; the largest
relative deviation from the fitted line is reported too, but at one light it is mostly the
line's intercept) and every count renders: a shader Cycles cannot compile ("out of SVM
stack space") renders black, so each count is also checked by its Cycles errors and by a
small render's mean colour.
"""

import pathlib
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

NAME = "light_scaling"
COUNTS = (1, 4, 16, 64)
BUDGET_SECONDS = 150.0
"""Timed repeats stop being added when they would take the run past this (warm-ups included)."""
TAG = "shading_lab_group"
GOALS = {"r_squared_min": 0.98, "added_light_cost_spread_max": 1.5}


def build(counts):
    """One scene per light count, each with its own Blinn-Phong material and groups (the
    assertion below checks that each scene's lights group has its own lights)."""
    api = common.load_extension()
    base = common.empty_scene()
    scenes = {}
    for count in counts:
        scene = common.bpy.data.scenes.new(f"{count} lights")
        common.render_settings(scene)
        objects = common.add_scene_geometry(scene)
        common.add_many_lights(scene, count)
        material = api.blinn_phong_material(f"Blinn-Phong {count}", scene=scene)
        common.assign(objects, material)
        scenes[count] = scene
    common.bpy.data.scenes.remove(base)
    for count, scene in scenes.items():
        lights_groups = [n.node_tree for m in common.bpy.data.materials if m.name == f"Blinn-Phong {count}"
                         for g in m.node_tree.nodes if g.bl_idname == "ShaderNodeGroup"
                         for n in g.node_tree.nodes if n.bl_idname == "ShaderNodeGroup"
                         and n.node_tree.get(TAG) == "scene_lights"]
        light_nodes = [n for n in lights_groups[0].nodes if "shading_lab_light" in n]  # the slots holding a light
        assert len(lights_groups) == 1 and len(light_nodes) == count, (count, lights_groups, len(light_nodes))
    return scenes


def run(quick=False):
    started = time.perf_counter()
    scenes = build(COUNTS)
    wanted = 2 if quick else 5

    def repeats(warm):
        per_repeat = sum(warm.values())
        left = BUDGET_SECONDS * (0.6 if quick else 1.0) - (time.perf_counter() - started)
        return max(0, min(wanted, int(left // per_repeat)))

    names = {f"{count}": scenes[count] for count in COUNTS}
    times, errors, warm = common.side_by_side(None, names, repeats, lambda scene: scene)
    medians = [common.median(times[f"{count}"]) for count in COUNTS]
    cpu_medians = [common.median(times.cpu[f"{count}"]) for count in COUNTS]
    checks = {f"{count}": common.check_render(scenes[count], f"bench-lights-{count}") for count in COUNTS}
    works = {key: not errors[key] and not checks[key]["errors"] and max(checks[key]["mean_rgb"]) > 0.05
             for key in names}
    # The fit is over the counts that render: a shader that fails to compile renders black, fast.
    fitted = [(count, t, c) for count, t, c in zip(COUNTS, medians, cpu_medians) if works[f"{count}"]]
    if len(fitted) >= 3:
        fit = common.linear_fit([f[0] for f in fitted], [f[1] for f in fitted])
        fit["cpu"] = common.linear_fit([f[0] for f in fitted], [f[2] for f in fitted])
    else:
        fit = {"intercept_s": float("nan"), "slope_s_per_light": float("nan"), "r_squared": float("nan"),
               "max_relative_deviation": float("nan"), "fitted": []}
    fit["counts"] = [f[0] for f in fitted]
    added = {f"{a[0]}-{b[0]}": (b[1] - a[1]) / (b[0] - a[0]) for a, b in zip(fitted, fitted[1:])}
    spread = max(added.values()) / min(added.values()) if len(added) >= 2 else float("nan")
    nodes = common.light_group_node_count()
    return {
        "settings": {"resolution": [common.WIDTH, common.HEIGHT], "samples": common.SAMPLES, "device": "CPU",
                     "light_counts": list(COUNTS), "repeats": len(times["1"]),
                     "order": "rotating over the counts after one warm-up each"},
        "seconds": {key: common.summary(values) for key, values in times.items()},
        "cpu_seconds": {key: common.summary(values) for key, values in times.cpu.items()},
        "median_seconds": dict(zip(names, medians)),
        "median_cpu_seconds": dict(zip(names, cpu_medians)),
        "seconds_per_added_light": fit["slope_s_per_light"],
        "seconds_per_added_light_between_counts": added,
        "added_light_cost_spread": spread,
        "linear_fit": fit,
        "goals": GOALS,
        "every_count_renders": all(works.values()),
        "renders": works,
        "meets_goals": {
            "every_count_renders": all(works.values()),
            "r_squared_min": bool(fit["r_squared"] >= GOALS["r_squared_min"]),
            "added_light_cost_spread_max": bool(spread <= GOALS["added_light_cost_spread_max"]),
        },
        "light_group_nodes": nodes,
        "light_group_nodes_per_scene": {key: nodes["functional"] * int(key) for key in names},
        "warmup_seconds": warm,
        "cycles_errors": errors,
        "check_renders": checks,
    }


if __name__ == "__main__":
    common.main(NAME, run)
