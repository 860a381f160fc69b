"""Enable the add-on from the checkout, then disable and enable it again CYCLES times; print a
JSON report of what registration leaves behind and how long enabling takes:

    enable_cycle.py -- CYCLES
"""

import json
import pathlib
import sys
import time

import bpy

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "dev"))
import extension_loader  # noqa: E402


def footprint():
    """Everything registration could leave behind, as comparable names."""
    handlers = sorted(
        f"{name}:{function.__module__}.{function.__name__}"
        for name in dir(bpy.app.handlers)
        if isinstance(getattr(bpy.app.handlers, name), list)
        for function in getattr(bpy.app.handlers, name)
        if "shading_lab" in getattr(function, "__module__", "")
    )
    classes = sorted(name for name in dir(bpy.types) if "SHADING_LAB" in name.upper())
    properties = sorted(
        f"{owner}.{prop}" for owner in ("Scene", "Material", "Light", "Object", "WindowManager", "Image")
        for prop in getattr(bpy.types, owner).bl_rna.properties.keys() if "shading_lab" in prop
    )
    timers = [function for function in TIMERS if bpy.app.timers.is_registered(function)]
    return {"handlers": handlers, "classes": classes, "properties": properties, "timers": len(timers)}


TIMERS = []  # the add-on registers none; keep this list in step if it does


cycles = int(sys.argv[sys.argv.index("--") + 1])
extension_loader.add_checkout_repository()
before = footprint()
enable_times = []
enabled_footprints = []
colour_imported = []
for _ in range(cycles):
    start = time.perf_counter()
    extension_loader.enable()
    enable_times.append(time.perf_counter() - start)
    colour_imported.append("colour" in sys.modules)
    enabled_footprints.append(footprint())
    extension_loader.disable()
after = footprint()
# The add-on's own share: import (cold, first enable) aside, what register() costs. Blender's
# operator also re-extracts the bundled wheels on every enable after a disable (its wheel manager).
package = extension_loader.enable()
extension_loader.disable()
register_times = []
for _ in range(cycles):
    start = time.perf_counter()
    package.register()
    register_times.append(time.perf_counter() - start)
    package.unregister()
after_direct = footprint()
print("REPORT" + json.dumps({
    "register_seconds": register_times,
    "after_direct": after_direct,
    "blender": bpy.app.version_string,
    "before": before,
    "after": after,
    "enabled": enabled_footprints[0],
    "enabled_all_same": all(f == enabled_footprints[0] for f in enabled_footprints),
    "enable_seconds": enable_times,
    "colour_imported_by_enabling": any(colour_imported),
}))
