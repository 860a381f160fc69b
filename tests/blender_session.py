"""Blender for the test files that need it (all but tests/maths and tests/unit).

Blender is either the bpy module (the venvs: 4.5.17, 5.0.1) or a Blender binary running
tests/run_in_blender.py (5.2). :func:`start` loads the extension from this checkout the way
Blender loads extensions: a temporary local extension repository holds a link to the checkout,
and the add-on is enabled as ``bl_ext.shading_lab_dev.shading_lab``. conftest.py calls it
before pytest imports the first test module that needs Blender.
"""

import os

from scratch import scratch_dir

_started = False


def start():
    """Start Blender and enable the extension (once per process)."""
    global _started
    if _started:
        return
    # Isolate the Blender user profile before bpy starts (the binary gets it from the runner).
    if "BLENDER_USER_RESOURCES" not in os.environ:
        os.environ["BLENDER_USER_RESOURCES"] = scratch_dir("shading-lab-user-")
    import extension_loader

    extension_loader.add_checkout_repository()
    extension_loader.enable()
    _started = True


def started():
    return _started
