"""Run every Shading Lab benchmark; write bench/results/<name>.json and bench/results/README.md.

    .venv/bin/python bench/run.py [--quick] [--only NAME ...] [--results DIR]

Each benchmark runs in its own fresh process of the Blender whose Python runs this script
(.venv: bpy 5.0.1, .venv-4.5: bpy 4.5.17); benchmarks 1 and 7 also run on the other supported
Blenders that are installed (OTHER_BLENDERS; --results must then be inside the checkout).
Ratios are measured side by side within one run.
"""

import argparse
import datetime
import json
import os
import pathlib
import subprocess
import sys
import time

BENCH = pathlib.Path(__file__).resolve().parent
BENCHMARKS = (
    ("material_cost", "bench_material_cost.py"),
    ("light_scaling", "bench_light_scaling.py"),
    ("enable_time", "bench_enable_time.py"),
    ("color_pass", "bench_color_pass.py"),
    ("eevee_first_render", "bench_eevee.py"),
    ("node_costs", "bench_node_costs.py"),
    ("legibility_maths", "bench_legibility_maths.py"),
    ("light_add", "bench_light_add.py"),
    ("legibility", "bench_legibility.py"),
    ("light_counts", "bench_light_counts.py"),
)
OTHER_BLENDERS = (
    ("4.5", [str(BENCH.parent / ".venv-4.5" / "bin" / "python")], BENCH.parent / ".venv-4.5" / "bin" / "python"),
    ("5.2", ["bash", str(BENCH.parent / ".ci" / "blender-5.2.sh")], pathlib.Path("/opt/sid/usr/bin/blender")),
)
"""Benchmarks 1 and 7 also run on these Blenders where they are installed (make test sets
them up): (series, command that runs a script, file that must exist)."""
ON_EVERY_BLENDER = ("material_cost", "node_costs")
ON_OTHER_BLENDERS = tuple(f"{name}_{series}" for series, _command, _needs in OTHER_BLENDERS
                          for name in ON_EVERY_BLENDER)
RESULT_NAMES = tuple(name for name, _module in BENCHMARKS) + ON_OTHER_BLENDERS


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="fewer repeats (a smoke run)")
    parser.add_argument("--only", nargs="*", choices=RESULT_NAMES, help="run only these")
    parser.add_argument("--results", type=pathlib.Path, default=BENCH / "results")
    parser.add_argument("--readme-only", action="store_true", help="rewrite README.md from the JSON files")
    args = parser.parse_args()
    if args.readme_only:
        args.only = ["none"]
    args.results.mkdir(parents=True, exist_ok=True)
    failed = []
    runs = [(name, [sys.executable, str(BENCH / module)]) for name, module in BENCHMARKS]
    modules = dict(BENCHMARKS)
    runs += [(f"{name}_{series}", command + [f"bench/{modules[name]}"])
             for series, command, needs in OTHER_BLENDERS if needs.exists() for name in ON_EVERY_BLENDER]
    for name, command in runs:
        if args.only and name not in args.only:
            continue
        out = args.results / f"{name}.json"
        # relative to the checkout: the 5.2 Blender sees it at another path inside its chroot
        command += ["--out", os.path.relpath(out.resolve(), BENCH.parent)] + (["--quick"] if args.quick else [])
        print(f"== {name} ({' '.join(command[-4:])})", flush=True)
        start = time.perf_counter()
        result = subprocess.run(command, capture_output=True, text=True, cwd=BENCH.parent)
        print(f"   {time.perf_counter() - start:.0f} s, exit {result.returncode}", flush=True)
        if result.returncode != 0:
            failed.append(name)
            (args.results / f"{name}.log").write_text(result.stdout + "\n--- stderr ---\n" + result.stderr)
            print(result.stderr[-3000:], file=sys.stderr)
    results = {}
    for name in RESULT_NAMES:
        path = args.results / f"{name}.json"
        if path.exists():
            results[name] = json.loads(path.read_text())
    (args.results / "README.md").write_text(readme(results))
    print((args.results / "README.md").read_text())
    return 1 if failed else 0


def _status(ok):
    return "meets goal" if ok else "**misses goal**"


def _on_every_blender(results: dict, name: str):
    """(result, label suffix: "" on this script's Blender, else " (Blender <version>)") of
    benchmark name on every Blender it ran on."""
    for key in (name,) + tuple(other for other in ON_OTHER_BLENDERS if other.startswith(f"{name}_")):
        if key in results:
            yield results[key], "" if key == name else f" (Blender {results[key].get('blender', '?')})"


def _material_rows(material: dict, other_blender: str) -> list:
    label_of = "1. material cost" + other_blender
    s = material["seconds"]
    lines = []
    for key, label in (("blinn_phong_over_principled", "Blinn-Phong / Principled BSDF"),
                       ("blinn_phong_over_emission", "Blinn-Phong / flat Emission")):
        r = material["ratios"][key]
        lines.append(f"| {label_of} | {label} render time | {r['ratio_of_medians']:.2f} "
                     f"({r['median_pair_ratio']:.2f}, {r['min_pair_ratio']:.2f}-{r['max_pair_ratio']:.2f}; "
                     f"CPU time {r.get('cpu_ratio_of_medians', float('nan')):.2f}) "
                     f"| <= {material['goals'][key]} | {_status(material['meets_goals'][key])} |")
    c = material.get("cpu_seconds", s)
    lines.append(f"| {label_of} | median seconds: Blinn-Phong / Principled / Emission "
                 f"(n = {s['blinn_phong']['n']}) | wall {s['blinn_phong']['median']:.3f} / "
                 f"{s['principled']['median']:.3f} / {s['emission']['median']:.3f}; CPU "
                 f"{c['blinn_phong']['median']:.3f} / {c['principled']['median']:.3f} / "
                 f"{c['emission']['median']:.3f} | | |")
    if not other_blender:
        nodes = material["light_group_nodes"]
        lines.append(f"| {label_of} | nodes per light (\".Shading Lab Light\") | {nodes['functional']} "
                     f"functional ({nodes['total']} with frames and group in/out; +{nodes['nested_group_nodes']} "
                     f"in its nested sRGB group; Cycles folds what the light's settings make constant) | | |")
    errors = sorted({e.split('|', 1)[-1].strip() for v in material["cycles_errors"].values() for e in v})
    if errors:
        lines.append(f"| {label_of} | Cycles errors | {'; '.join(errors)} | none | **fails** |")
    return lines


def _node_cost_rows(costs: dict, other_blender: str) -> list:
    label_of = "7. node costs" + other_blender
    per = ", ".join(f"{kind.replace('_', ' ')} {c['ns_per_shading_point']:.1f}"
                    for kind, c in costs["node_cost_ms_per_render"].items())
    floor, ours, against = (costs["ratios"][key] for key in
                            ("floor_over_emission", "blinn_phong_over_emission", "blinn_phong_over_floor"))
    return [
        f"| {label_of} | ns per shading point of one node ({costs['settings']['shading_points']:,} shading "
        f"points per render) | {per} | | |",
        f"| {label_of} | hand-written floor (the formula for these three lights, constants baked) / "
        f"flat Emission | {floor['ratio_of_medians']:.2f} (CPU time {floor['cpu_ratio_of_medians']:.2f}) | | |",
        f"| {label_of} | Blinn-Phong / floor (the price of the group's generality) | "
        f"{against['ratio_of_medians']:.2f} (CPU time {against['cpu_ratio_of_medians']:.2f}; Blinn-Phong / "
        f"Emission {ours['ratio_of_medians']:.2f}; pixels of the two within "
        f"{costs['floor_vs_blinn_phong_max_abs_difference']:.1e}) | | |",
    ]


def _legibility_rows(legibility: dict) -> list:
    label = "8. legibility maths"
    settings, total = legibility["settings"], legibility["statistics_plus_report_s"]
    row = {key: f"wall {legibility[key]['wall_s']['median'] * 1000:.0f} ms, CPU "
                f"{legibility[key]['cpu_s']['median'] * 1000:.0f} ms"
           for key in ("region_statistics", "legibility_report", "suggest_fixes")}
    goal = legibility["goals"]["statistics_plus_report_s_max"]
    return [
        f"| {label} | region statistics, {settings['image'][0]}x{settings['image'][1]}, "
        f"{settings['regions']} regions | {row['region_statistics']} | | |",
        f"| {label} | report, {settings['pairs']} pairs x (normal + {len(settings['deficiencies'])} "
        f"deficiencies) | {row['legibility_report']} | | |",
        f"| {label} | statistics + report | wall {total['wall']:.2f} s (CPU {total['cpu']:.2f} s) | "
        f"<= {goal:.0f} s | {_status(legibility['meets_goals']['statistics_plus_report'])} |",
        f"| {label} | fix suggestions for {legibility['suggest_fixes']['confusable_pairs']} confusable "
        f"pairs | {row['suggest_fixes']} | | |",
    ]


def _legibility_check_rows(check: dict) -> list:
    label, goal = "10. legibility check", check["goals"]["overhead_s_max"]
    settings = check["settings"]
    lines = []
    for engine, result in check["engines"].items():
        render, whole, overhead = result["render_s"], result["check_s"], result["overhead_s"]
        steps = ", ".join(f"{name} {cpu * 1000:.0f} ms" for name, (_wall, cpu) in
                          result["one_check_by_step_s"]["steps"].items())
        lines.append(f"| {label} | {engine}, {settings['image'][0]}x{settings['image'][1]}, {settings['regions']} "
                     f"regions, {settings['samples'][engine]} samples: whole check - render alone | CPU time "
                     f"{overhead['cpu']:+.2f} s ({whole['cpu']['median']:.2f} / {render['cpu']['median']:.2f} s, "
                     f"ratio {result['check_over_render']['cpu']:.2f}); wall {overhead['wall']:+.2f} s "
                     f"({whole['wall']['median']:.2f} / {render['wall']['median']:.2f} s) | <= +{goal:.0f} s | "
                     f"{_status(check['meets_goals_cpu'][f'overhead_{engine}'])} (CPU), "
                     f"{_status(check['meets_goals'][f'overhead_{engine}'])} (wall) |")
        lines.append(f"| {label} | {engine}: the region pass's own cost to the render (render with the pass - "
                     f"render alone) | CPU time {result['pass_cost_s']['cpu']:+.2f} s (wall "
                     f"{result['pass_cost_s']['wall']:+.2f} s) | | |")
        lines.append(f"| {label} | {engine}: CPU time of the check's steps besides its render and EXR save | "
                     f"{steps} | | |")
    return lines


def _light_add_rows(light_add: dict) -> list:
    label, goal = "9. EEVEE light added", light_add["goals"]["after_add_cpu_ratio"]
    lines = []
    for case, ratios in light_add["ratios"].items():
        cpu = light_add["cpu_seconds"][case]
        lines.append(f"| {label} | {case} lights: next render after the add, Shading Lab / Principled | CPU time "
                     f"{ratios['after_add_cpu']:.2f} ({cpu['blinn_phong']['after_add']:.2f} s / "
                     f"{cpu['principled']['after_add']:.2f} s; wall {ratios['after_add']:.2f}; light nodes "
                     f"{light_add['light_nodes'][case.split('->')[0]]}) | <= {goal:.0f} | "
                     f"{_status(light_add['meets_goals'][f'after_add_cpu_ratio_{case}'])} |")
        lines.append(f"| {label} | {case} lights: steady render (nothing changed), Shading Lab / Principled | "
                     f"CPU time {ratios['steady_cpu']:.2f} (wall {ratios['steady']:.2f}) | | |")
    return lines


def _light_count_rows(counts: dict) -> list:
    label = "11. EEVEE by light count"
    names = {name: f"Shading Lab at {found['commit']}" for name, found in counts["settings"]["checkouts"].items()}
    names["principled"] = "Principled"

    def first(found):
        nodes = "" if found["light_nodes"] is None else f", {found['light_nodes']} light nodes"
        return f"{found['first_cpu_seconds']['median']:.1f} s ({found['first_glsl_sources'][0]} GLSL sources{nodes})"

    lines = []
    for name, by_count in counts["results"].items():
        lines.append(f"| {label} | {names[name]}: first render (shader compiles included), CPU time | "
                     + ", ".join(f"{count}: {first(found)}" for count, found in by_count.items()) + " | | |")
        lines.append(f"| {label} | {names[name]}: steady render, CPU time | "
                     + ", ".join(f"{count}: {found['steady_cpu_seconds']['median']:.2f} s"
                                 for count, found in by_count.items()) + " | | |")
    def paired(ratio):
        return f"{ratio['median']:.2f} ({ratio['min']:.2f}-{ratio['max']:.2f})"

    for name, by_count in counts["ratios"].items():
        over, under = name.split("/")
        lines.append(f"| {label} | {names[over]} / {names[under]}, CPU time (median and range of the repeats' "
                     "ratios) | " + ", ".join(f"{count}: first {paired(ratio['first'])}, steady "
                                              f"{paired(ratio['steady'])}" for count, ratio in by_count.items())
                     + " | | |")
    return lines


def readme(results: dict) -> str:
    first = next(iter(results.values()), {})
    lines = [
        "# Shading Lab benchmarks",
        "",
        "Written by `bench/run.py`; the numbers of each benchmark are in `<name>.json` next to this file.",
        "",
        "| | |",
        "|---|---|",
        f"| Date | {first.get('date', datetime.datetime.now().isoformat(timespec='seconds'))} |",
        f"| Blender | {first.get('blender', '?')} (Python {first.get('python', '?')}) |",
        f"| CPU | {first.get('cpu', '?')}, {first.get('cpu_count', os.cpu_count())} logical CPUs |",
        "| Load average at start | "
        + ", ".join(f"{name}: {r['load_average_at_start'][0]:.2f}" for name, r in results.items()
                    if "load_average_at_start" in r) + " |",
        f"| Checkout | {first.get('git_commit', '?')}"
        + (f" + uncommitted changes in {', '.join(first['git_dirty_paths'])}" if first.get("git_dirty_paths") else "")
        + " |",
        f"| Mode | {'quick' if any(r.get('quick') for r in results.values()) else 'full'} |",
        "",
        "Render times: Cycles CPU, 512x512, 16 samples, adaptive sampling and denoising off, F12 render "
        "(scene sync and shader compile included, scene building not); variants rendered in rotating "
        "order in one process; ratio = median(A) / median(B) (the median of per-repeat ratios and its "
        "range in brackets, then the ratio of median process CPU times, which is far less noisy when "
        "the machine is shared with other work).",
        "",
        "| Benchmark | Measure | Measured | Goal | Status |",
        "|---|---|---|---|---|",
    ]
    for material, other_blender in _on_every_blender(results, "material_cost"):
        lines += _material_rows(material, other_blender)
    scaling = results.get("light_scaling")
    if scaling:
        cpu = scaling.get("median_cpu_seconds", {})
        per = ", ".join(f"{k}: {v:.3f} s" + (f" (CPU {cpu[k]:.2f} s)" if k in cpu else "")
                        for k, v in scaling["median_seconds"].items())
        lines.append(f"| 2. light scaling | median render time per light count (n = {scaling['settings']['repeats']}) "
                     f"| {per} | near-linear | |")
        fit = scaling["linear_fit"]
        goals = scaling["goals"]
        lines.append(f"| 2. light scaling | linear fit t = a + b N over N = {fit.get('counts')} (the counts "
                     f"that render) | a = {fit['intercept_s']:.3f} s, "
                     f"b = {fit['slope_s_per_light'] * 1000:.1f} ms/light, R^2 = {fit['r_squared']:.4f} (CPU times: "
                     f"R^2 = {fit['cpu']['r_squared']:.4f}); largest deviation from the line "
                     f"{fit['max_relative_deviation'] * 100:.0f} % | R^2 >= {goals['r_squared_min']} | "
                     f"{_status(fit['r_squared'] >= goals['r_squared_min'])} |")
        added = scaling["seconds_per_added_light_between_counts"]
        lines.append("| 2. light scaling | time per added light between counts | "
                     + ", ".join(f"{k}: {v * 1000:.0f} ms" for k, v in added.items())
                     + f"; largest / smallest {scaling['added_light_cost_spread']:.2f} | <= "
                     f"{goals['added_light_cost_spread_max']} | "
                     f"{_status(scaling['meets_goals']['added_light_cost_spread_max'])} |")
        renders = ", ".join(f"{k}: {'ok' if ok else 'FAILS'}" for k, ok in scaling["renders"].items())
        lines.append(f"| 2. light scaling | every count renders correctly | {renders} | all ok | "
                     f"{_status(scaling['every_count_renders'])} |")
        errors = sorted({e.split('|', 1)[-1].strip() for v in scaling["cycles_errors"].values() for e in v})
        if errors:
            lines.append(f"| 2. light scaling | Cycles errors | {'; '.join(errors)} | none | **fails** |")
    enable = results.get("enable_time")
    if enable:
        r = enable["register_ms"]
        lines.append(f"| 3. enable time | register() (first call, package imported; n = {r['n']} processes) "
                     f"| {r['median']:.1f} ms (min {r['min']:.1f}, max {r['max']:.1f}) | <= "
                     f"{enable['goals']['register_ms']:.0f} ms | {_status(enable['meets_goals']['register_ms'])} |")
        w = enable["warm_register_ms"]
        lines.append(f"| 3. enable time | register() again after unregister | {w['median']:.3f} ms | | |")
        e = enable["first_enable_ms"]
        lines.append(f"| 3. enable time | first addon_enable, import included (n = {e['n']} processes) "
                     f"| {e['median']:.0f} ms (min {e['min']:.0f}, max {e['max']:.0f}) | | |")
    colour = results.get("color_pass")
    if colour:
        for name, mode in colour["modes"].items():
            lines.append(f"| 4-5. colour pass | {name}: added compositing time over numpy (1920x1080) | "
                         f"{mode['pass_over_numpy']:.2f} (pass {mode['added_s'] * 1000:.0f} ms, numpy "
                         f"{mode['numpy_s'] * 1000:.0f} ms) | <= {colour['goals']['pass_over_numpy_max']:.0f} | "
                         f"{_status(mode['pass_over_numpy'] <= colour['goals']['pass_over_numpy_max'])} |")
        lines.append(f"| 5. colour pass | Brettel / Vienot added time | {colour['brettel_over_vienot']:.2f} | <= "
                     f"{colour['goals']['brettel_over_vienot_max']:.0f} | "
                     f"{_status(colour['meets_goals']['brettel_over_vienot'])} |")
        fit = colour["scaling_fit"]
        per = ", ".join(f"{s['megapixels']:.1f} MP: {s['added_s'] * 1000:.0f} ms" for s in colour["scaling"].values())
        lines.append(f"| 4. colour pass | added time against pixel count (GAMMA, 5-bit sRGB storage) | {per}; "
                     f"{fit['seconds_per_megapixel'] * 1000:.0f} ms/MP, R^2 = {fit['r_squared']:.3f} | linear "
                     f"(R^2 >= {colour['goals']['scaling_r_squared_min']}) | "
                     f"{_status(colour['meets_goals']['scaling_linear'])} |")
    eevee = results.get("eevee_first_render")
    if eevee:
        first, second = eevee["first_render_seconds"], eevee["second_render_seconds"]
        lines.append(f"| 6. EEVEE | first render (shader compile included) Blinn-Phong / Principled | "
                     f"{eevee['first_render_ratio']:.2f} ({first['blinn_phong']:.1f} s / {first['principled']:.1f} s, "
                     f"fresh process, Mesa cache off) | <= {eevee['goals']['first_render_ratio']:.1f} | "
                     f"{_status(eevee['meets_goals']['first_render_ratio'])} |")
        lines.append(f"| 6. EEVEE | second render Blinn-Phong / Principled | {eevee['second_render_ratio']:.2f} "
                     f"({second['blinn_phong']:.2f} s / {second['principled']:.2f} s) | | |")
    for costs, other_blender in _on_every_blender(results, "node_costs"):
        lines += _node_cost_rows(costs, other_blender)
    legibility = results.get("legibility_maths")
    if legibility:
        lines += _legibility_rows(legibility)
    light_add = results.get("light_add")
    if light_add:
        lines += _light_add_rows(light_add)
    check = results.get("legibility")
    if check:
        lines += _legibility_check_rows(check)
    counts = results.get("light_counts")
    if counts:
        lines += _light_count_rows(counts)
    lines += ["", "Benchmark wall times: " + ", ".join(
        f"{name} {r.get('benchmark_seconds', 0):.0f} s" for name, r in results.items()), ""]
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
