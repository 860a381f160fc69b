"""Benchmark 3: how long enabling the add-on takes, each run in a fresh Blender process.

* register: the package imported first, then the add-on's own register() timed (its first
  call in the process, which imports addon/ lazily); budget 100 ms. Warm calls (after an
  unregister) are reported too.
* first enable: bpy.ops.preferences.addon_enable of the add-on from the checkout repository,
  its import included (and whatever Blender's extension machinery does, such as the wheels).

Medians over several processes, alternating the two kinds.
"""

import os
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import common  # noqa: E402

NAME = "enable_time"
PROBE = pathlib.Path(__file__).resolve().parent / "enable_probe.py"
GOALS = {"register_ms": 100.0}


def probe(mode):
    env = dict(os.environ, BLENDER_USER_RESOURCES=common.scratch_dir("shading-lab-bench-fresh-"))
    if common.bpy.app.binary_path:
        command = [common.bpy.app.binary_path, "-b", "--factory-startup", "--python-use-system-env",
                   "-P", str(PROBE), "--", mode]
    else:
        command = [sys.executable, str(PROBE), "--", mode]
    return common.run_probe(command, env, timeout=120)


def run(quick=False):
    runs = 3 if quick else 7
    reports = {"register": [], "enable": []}
    for index in range(runs):
        for mode in (("register", "enable") if index % 2 == 0 else ("enable", "register")):
            reports[mode].append(probe(mode))
    register_ms = [r["register_seconds"] * 1000.0 for r in reports["register"]]
    warm_ms = [common.median(r["warm_register_seconds"]) * 1000.0 for r in reports["register"]]
    import_ms = [r["package_import_seconds"] * 1000.0 for r in reports["register"]]
    enable_ms = [r["enable_seconds"] * 1000.0 for r in reports["enable"]]
    median_register = common.median(register_ms)
    return {
        "settings": {"fresh_processes_per_kind": runs, "python": sys.executable},
        "register_ms": common.summary(register_ms),
        "warm_register_ms": common.summary(warm_ms),
        "package_import_ms": common.summary(import_ms),
        "first_enable_ms": common.summary(enable_ms),
        "modules_imported_by_enable": reports["enable"][0]["modules_imported"],
        "colour_imported_by_enable": any(r["colour_imported"] for r in reports["enable"]),
        "goals": GOALS,
        "ratios": {"register_over_budget": {"ratio_of_medians": median_register / GOALS["register_ms"]}},
        "meets_goals": {"register_ms": median_register <= GOALS["register_ms"]},
        "probes": reports,
    }


if __name__ == "__main__":
    common.main(NAME, run)
