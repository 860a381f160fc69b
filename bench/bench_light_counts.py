"""Benchmark 11: EEVEE's shader compiles, first render (compile included) and steady render
at 1, 4, 16 and 64 lights, Shading Lab over Principled, and before against after: with
SHADING_LAB_BENCH_BASE set to another checkout (an older release, e.g. a `git worktree` of
it), that checkout's Shading Lab is measured in the same run, alternating with this one.

Each measurement runs in a fresh process (bench/light_counts_probe.py) with Mesa's shader
disk cache off; medians over the processes of process CPU seconds (all threads, llvmpipe
included). The shader count is the number of distinct GLSL sources Mesa was handed during the
first render (2 per program: vertex and fragment), and during the steady renders (0: nothing
recompiles).

At 48x48 the steady render hardly shades: it measures EEVEE preparing the material again for
each F12 render (GPU_material_from_nodetree). For every Add and Mix Shader of the flattened
tree Blender adds Math nodes, each named through BLI_uniquename's scan of all nodes
(ntree_shader_weight_tree_invert): with three per light slot, a cost cubic in the lights,
which the Blinn-Phong group's engine switch (EEVEE takes L as a value) removes.
"""

import os
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

NAME = "light_counts"
PROBE = common.BENCH / "light_counts_probe.py"
COUNTS = (1, 4, 16, 64)
BASE_VARIABLE = "SHADING_LAB_BENCH_BASE"


def variants() -> dict:
    """Variant name -> (material, checkout)."""
    found = {"shading_lab": ("blinn_phong", common.ROOT), "principled": ("principled", common.ROOT)}
    base = os.environ.get(BASE_VARIABLE)
    if base:
        found["shading_lab_base"] = ("blinn_phong", pathlib.Path(base).resolve())
    return found


def commit(checkout: pathlib.Path) -> str:
    found = subprocess.run(["git", "-C", str(checkout), "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    return found.stdout.strip() or "?"


def probe(which, count, checkout):
    env = dict(os.environ, MESA_SHADER_CACHE_DISABLE="true",
               MESA_SHADER_DUMP_PATH=common.scratch_dir("shading-lab-bench-shaders-"),
               BLENDER_USER_RESOURCES=common.scratch_dir("shading-lab-bench-fresh-"))
    return common.run_probe([sys.executable, str(PROBE), "--", which, str(count), str(checkout)], env,
                            timeout=1800)


def figures(probes: list) -> dict:
    """Medians over the processes of one variant and count."""
    first = [p["steps"][0] for p in probes]
    steady = [step for p in probes for step in p["steps"][1:]]
    return {
        "first_cpu_seconds": common.summary([step["cpu_seconds"] for step in first]),
        "steady_cpu_seconds": common.summary([step["cpu_seconds"] for step in steady]),
        "first_glsl_sources": sorted({step["glsl_sources"] for step in first}),
        "steady_glsl_sources": sorted({step["glsl_sources"] for step in steady}),
        "light_nodes": probes[0]["light_nodes"],
    }


def paired_ratios(over: list, under: list) -> dict:
    """Median and range over the repeats of over / under (a repeat's two processes ran one after
    the other, so drift in the machine's speed cancels), for the first and the steady render."""
    def steady(found):
        return common.median([step["cpu_seconds"] for step in found["steps"][1:]])

    ratios = {"first": [a["steps"][0]["cpu_seconds"] / b["steps"][0]["cpu_seconds"] for a, b in zip(over, under)],
              "steady": [steady(a) / steady(b) for a, b in zip(over, under)]}
    return {clock: {"median": common.median(values), "min": min(values), "max": max(values)}
            for clock, values in ratios.items()}


def summarise(chosen: dict, probes: dict) -> dict:
    """The figures of the probes {(variant, count): [probe of each repeat]}."""
    comparisons = [(name, "principled") for name in chosen if name != "principled"]
    if "shading_lab_base" in chosen:
        comparisons.append(("shading_lab", "shading_lab_base"))
    return {
        "results": {name: {str(count): figures(probes[name, count]) for count in COUNTS} for name in chosen},
        "ratios": {f"{over}/{under}": {str(count): paired_ratios(probes[over, count], probes[under, count])
                                        for count in COUNTS} for over, under in comparisons},
    }


def run(quick=False):
    repeats = 1 if quick else 3
    chosen = variants()
    probes = {(name, count): [] for name in chosen for count in COUNTS}
    names = list(chosen)
    for repeat in range(repeats):
        for count in COUNTS:
            shift = repeat % len(names)
            for name in names[shift:] + names[:shift]:
                which, checkout = chosen[name]
                probes[name, count].append(probe(which, count, checkout))
    return {
        "settings": {"scene": "bench 9's: bench 2's scene with N lights, 48x48, EEVEE, one TAA sample, shadows "
                              "and ray tracing off", "repeats": repeats, "steady_renders_per_process":
                     len(next(iter(probes.values()))[0]["steps"]) - 1, "mesa_shader_cache": "disabled",
                     "process": "fresh per measurement",
                     "checkouts": {name: {"path": str(checkout), "commit": commit(checkout)}
                                   for name, (_which, checkout) in chosen.items()}},
        **summarise(chosen, probes),
        "probes": {f"{name}_{count}": found for (name, count), found in probes.items()},
    }


if __name__ == "__main__":
    common.main(NAME, run)
