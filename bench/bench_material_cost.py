"""Benchmark 1: the cost of the Blinn-Phong material in Cycles.

Cycles CPU, 512x512, 16 samples, adaptive sampling and denoising off: three spheres on a
plane lit by a sun, a point and a spot light. The same scene is rendered with the
Blinn-Phong material on every object, with Blender's default Principled BSDF, and with a flat
Emission material (an Emission node of constant colour), in rotating order; each ratio is
of median render times (F12 render: Cycles' sync and shader compile included, building the
scene not).

Goals: Blinn-Phong / Principled <= 0.5, Blinn-Phong / Emission <= 1.5.
"""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

NAME = "material_cost"
GOALS = {"blinn_phong_over_principled": 0.5, "blinn_phong_over_emission": 1.5}


def build():
    api = common.load_extension()
    scene = common.empty_scene()
    common.render_settings(scene)
    objects = common.add_scene_geometry(scene)
    common.add_three_lights(scene)
    materials = {
        "blinn_phong": api.blinn_phong_material("Blinn-Phong", scene=scene),
        "principled": common.principled_material(),
        "emission": common.emission_material(),
    }
    return scene, objects, materials


def run(quick=False):
    scene, objects, materials = build()
    repeats = 3 if quick else 9
    times, errors, warm = common.side_by_side(scene, materials, repeats, lambda m: common.assign(objects, m))
    checks = {}
    for name, material in materials.items():
        common.assign(objects, material)
        checks[name] = common.check_render(scene, f"bench-material-{name}")
    ratios = {
        "blinn_phong_over_principled": common.ratio(times, "blinn_phong", "principled"),
        "blinn_phong_over_emission": common.ratio(times, "blinn_phong", "emission"),
    }
    return {
        "settings": {"resolution": [common.WIDTH, common.HEIGHT], "samples": common.SAMPLES, "device": "CPU",
                     "adaptive_sampling": False, "denoising": False, "lights": ["SUN", "POINT", "SPOT"],
                     "repeats": repeats, "order": "rotating (ABC, BCA, CAB, ...) after one warm-up each"},
        "seconds": {name: common.summary(values) for name, values in times.items()},
        "cpu_seconds": {name: common.summary(values) for name, values in times.cpu.items()},
        "warmup_seconds": warm,
        "ratios": ratios,
        "goals": GOALS,
        "meets_goals": {key: ratios[key]["ratio_of_medians"] <= goal for key, goal in GOALS.items()},
        "light_group_nodes": common.light_group_node_count(),
        "cycles_errors": errors,
        "check_renders": checks,
    }


if __name__ == "__main__":
    common.main(NAME, run)
