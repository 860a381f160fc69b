"""Run in a fresh Blender process by bench_enable_time.py; prints one JSON line "PROBE{...}".

    enable_probe.py -- enable     the first addon_enable of the add-on (its import included)
    enable_probe.py -- register   import the package, then time its register() (cold: its
                                  first call imports addon/), then warm register() calls
"""

import importlib
import json
import os
import pathlib
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "dev"))
from scratch import scratch_dir  # noqa: E402

if "BLENDER_USER_RESOURCES" not in os.environ:
    os.environ["BLENDER_USER_RESOURCES"] = scratch_dir("shading-lab-bench-user-")
started = time.perf_counter()
import bpy  # noqa: E402

bpy_import = time.perf_counter() - started
import extension_loader  # noqa: E402

mode = sys.argv[sys.argv.index("--") + 1]
extension_loader.add_checkout_repository()
report = {"mode": mode, "blender": bpy.app.version_string, "import_bpy_seconds": bpy_import}
if mode == "enable":
    before = set(sys.modules)
    start = time.perf_counter()
    extension_loader.enable()
    report["enable_seconds"] = time.perf_counter() - start
    report["modules_imported"] = len(set(sys.modules) - before)
    report["colour_imported"] = "colour" in sys.modules
    extension_loader.disable()
elif mode == "register":
    start = time.perf_counter()
    package = importlib.import_module(extension_loader.PACKAGE)
    report["package_import_seconds"] = time.perf_counter() - start
    start = time.perf_counter()
    package.register()
    report["register_seconds"] = time.perf_counter() - start
    package.unregister()
    warm = []
    for _ in range(5):
        start = time.perf_counter()
        package.register()
        warm.append(time.perf_counter() - start)
        package.unregister()
    report["warm_register_seconds"] = warm
else:
    raise SystemExit(f"unknown mode {mode!r}")
print("PROBE" + json.dumps(report), flush=True)
