"""Benchmark 6: EEVEE's first render (shader compilation included) with the Blinn-Phong
material over the same scene with Blender's default Principled BSDF. Goal <= 1.0.

Each render runs in a fresh process (tests/scripts/eevee_render.py --bench) with Mesa's
shader disk cache off, alternating the two materials; medians of the first-render times, and
of the second render (the material's cost once compiled).
"""

import json
import os
import pathlib
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

NAME = "eevee_first_render"
SCRIPT = common.ROOT / "tests" / "scripts" / "eevee_render.py"  # run, not imported: its --bench mode
GOAL = 1.0


def one_render(which):
    out = pathlib.Path(common.scratch_dir("shading-lab-bench-eevee-"))
    env = dict(os.environ, MESA_SHADER_CACHE_DISABLE="true")
    subprocess.run([sys.executable, str(SCRIPT), "--", str(out), "--bench", which], check=True, env=env,
                   capture_output=True, text=True, timeout=600)
    report = json.loads((out / "report.json").read_text())
    return report["bench"][which]


def run(quick=False):
    repeats = 1 if quick else 3
    times = {"blinn_phong": [], "principled": []}
    for _ in range(repeats):
        for which in times:
            times[which].append(one_render(which))
    first = {k: common.median([t["first"] for t in v]) for k, v in times.items()}
    second = {k: common.median([t["second"] for t in v]) for k, v in times.items()}
    ratio = first["blinn_phong"] / first["principled"]
    return {
        "settings": {"scene": "tests/scripts/eevee_render.py --bench (BENCH_CASE: sun + point + spot, 48x48, one TAA sample)",
                     "repeats": repeats, "mesa_shader_cache": "disabled", "process": "fresh per render"},
        "first_render_seconds": first,
        "second_render_seconds": second,
        "first_render_ratio": ratio,
        "second_render_ratio": second["blinn_phong"] / second["principled"],
        "all": times,
        "goals": {"first_render_ratio": GOAL},
        "meets_goals": {"first_render_ratio": ratio <= GOAL},
    }


if __name__ == "__main__":
    common.main(NAME, run)
