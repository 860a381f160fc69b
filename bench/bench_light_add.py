"""Benchmark 9: EEVEE time from adding a light to the next finished render, Shading Lab over
Principled, at 4 -> 5 and 16 -> 17 lights. Goal: <= 2x Principled.

Each measurement runs in a fresh process (bench/light_add_probe.py) with Mesa's shader disk
cache off, alternating the two materials; medians over the processes. The steady-render ratio
(the same scene rendered again, nothing changed) is reported beside it: it is the material's
own per-frame cost, the part of the ratio a recompile does not explain. The first render
(shader compilation) and the number of LIGHT group nodes are reported for each count.

Each figure is given in wall seconds and in the process's CPU seconds (all threads, Mesa's
llvmpipe included): on a machine shared with other work, wall time is mostly the others'
load, so the goal is judged on CPU time.
"""

import os
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

NAME = "light_add"
PROBE = common.BENCH / "light_add_probe.py"
COUNTS = (4, 16)
MATERIALS = ("blinn_phong", "principled")
GOAL = 2.0


def probe(which, count):
    env = dict(os.environ, MESA_SHADER_CACHE_DISABLE="true",
               BLENDER_USER_RESOURCES=common.scratch_dir("shading-lab-bench-fresh-"))
    return common.run_probe([sys.executable, str(PROBE), "--", which, str(count)], env, timeout=1200)


def run(quick=False):
    repeats = 1 if quick else 3
    probes = {f"{which}_{count}": [] for count in COUNTS for which in MATERIALS}
    for repeat in range(repeats):
        for count in COUNTS:
            for which in (MATERIALS if repeat % 2 == 0 else MATERIALS[::-1]):
                probes[f"{which}_{count}"].append(probe(which, count))

    def median(key, step, clock="seconds"):
        return common.median([p[clock][step] for p in probes[key]])

    figures, ratios, meets = {"seconds": {}, "cpu_seconds": {}}, {}, {}
    for count in COUNTS:
        case = f"{count}->{count + 1}"
        for clock, table in figures.items():
            table[case] = {which: {step: median(f"{which}_{count}", step, clock)
                                   for step in ("first", "steady", "after_add", "steady_after_add")}
                           for which in MATERIALS}
        ratios[case] = {f"{step}{suffix}": table[case]["blinn_phong"][step] / table[case]["principled"][step]
                        for suffix, table in (("", figures["seconds"]), ("_cpu", figures["cpu_seconds"]))
                        for step in ("after_add", "steady")}
        meets[f"after_add_cpu_ratio_{case}"] = ratios[case]["after_add_cpu"] <= GOAL
    return {
        "settings": {"scene": "bench 2's scene (three spheres on a plane, add_many_lights), 48x48, EEVEE, "
                              "one TAA sample, shadows and ray tracing off; a point light added",
                     "repeats": repeats, "mesa_shader_cache": "disabled", "process": "fresh per measurement"},
        **figures,
        "ratios": ratios,
        "light_nodes": {f"{count}": probes[f"blinn_phong_{count}"][0]["light_nodes"] for count in COUNTS},
        "goals": {"after_add_cpu_ratio": GOAL},
        "meets_goals": meets,
        "probes": probes,
    }


if __name__ == "__main__":
    common.main(NAME, run)
