"""Shading Lab's UI in the real Blender GUI: panels, Add menu, operators, undo, screenshots.

Runs on the Blender 5.2 binary only (the bpy modules of 4.5 and 5.0 have no GUI). The 5.2
suite already runs inside the sid chroot's Blender; this test starts Xvfb there and a second,
windowed Blender with tests/gui/drive_ui.py, which drives the UI and writes out/ui/*.png and
out/ui/report.json; the test asserts that report. On the bpy modules the same file holds
`test_gui_is_run_by_make_test`, which fails if `make test` stopped running the 5.2 suite (so
the GUI cannot silently drop out of CI); nothing is skipped.
"""

import json
import os
import pathlib
import shutil
import subprocess
import time

import bpy
import pytest
from scratch import scratch_dir

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT = ROOT / "out" / "ui"
IS_BINARY = bool(bpy.app.binary_path)
SCREENSHOTS = ("00-material-before", "01-material-panel", "02-viewport", "03-viewport-light-moved",
               "04-light-panel", "06-color-pass-panel", "07-compositor-sidebar", "09-add-menu-search",
               "10-new-material-panel")
OPERATORS_UNDONE = ("Convert to Blinn-Phong", "Preset Plastic", "Select Light", "Set Classic Light Settings",
                    "Add Color Pass", "Deficiency", "Add menu: Color Pass", "Add menu: SRGB_ENCODE",
                    "Add menu: BLINN_PHONG", "Switch Back to Original", "Remove Color Pass",
                    "New Blinn-Phong Material")


def _free_display():
    for number in range(91, 120):
        if not os.path.exists(f"/tmp/.X11-unix/X{number}") and not os.path.exists(f"/tmp/.X{number}-lock"):
            return number
    raise RuntimeError("no free X display number")


@pytest.fixture(scope="module")
def gui_report():
    if OUT.exists():
        shutil.rmtree(OUT)
    OUT.mkdir(parents=True)
    display = _free_display()
    xvfb = subprocess.Popen(["Xvfb", f":{display}", "-screen", "0", "1600x1200x24", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        for _ in range(50):
            if os.path.exists(f"/tmp/.X11-unix/X{display}"):
                break
            time.sleep(0.1)
        env = dict(os.environ, DISPLAY=f":{display}",
                   BLENDER_USER_RESOURCES=scratch_dir("shading-lab-gui-user-"))
        command = [bpy.app.binary_path, "--factory-startup", "--enable-event-simulate", "--python-use-system-env",
                   "--python", str(ROOT / "tests" / "gui" / "drive_ui.py"), "--", str(OUT)]
        result = subprocess.run(command, capture_output=True, text=True, timeout=400, env=env)
        (OUT / "blender.log").write_text(result.stdout + result.stderr)
    finally:
        xvfb.terminate()
        xvfb.wait(timeout=10)
    report_path = OUT / "report.json"
    assert report_path.exists(), f"the GUI script wrote no report:\n{result.stdout[-3000:]}\n{result.stderr[-3000:]}"
    return json.loads(report_path.read_text())


# Only the binary has a GUI: on the bpy modules these are not defined (not skipped).
if IS_BINARY:
    def test_gui_drives_every_panel_and_operator(gui_report):
        assert gui_report["done"], gui_report["failures"]
        assert gui_report["failures"] == [], "\n".join(gui_report["failures"])
        assert all(check["ok"] for check in gui_report["checks"])


    def test_gui_undo_restores_exactly_after_every_operator(gui_report):
        assert set(OPERATORS_UNDONE) <= set(gui_report["undo"]), sorted(gui_report["undo"])
        assert all(gui_report["undo"].values()), gui_report["undo"]


    def test_gui_screenshots_are_kept(gui_report):
        for name in SCREENSHOTS:
            path = OUT / f"{name}.png"
            assert path.exists() and path.stat().st_size > 5000, path


def test_gui_is_run_by_make_test():
    """On every Blender: `make test` runs the 5.2 suite, whose default TESTS include this file."""
    makefile = (ROOT / "Makefile").read_text()
    assert "for version in 4.5 5.0 5.2" in makefile
    assert "\nTESTS ?= tests\n" in makefile
    assert (ROOT / "tests" / "gui" / "drive_ui.py").exists()
